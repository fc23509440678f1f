"""Running jobs on Dask: a local cluster of worker processes by default, or any running
cluster by its scheduler's address. Jobs go to the workers a few a task (``config.BATCH_GROUP``,
fewer when there are few jobs a worker); each output is written by the worker under a
temporary name and renamed (never half-written); the manifest is written here, a record
as each job finishes. A task whose worker dies is given to another worker up to Dask's
``distributed.scheduler.allowed-failures`` times; then its jobs are tried again one a
task, and a job whose worker dies that often ends as an error."""

from __future__ import annotations

import contextlib
import os
import sys
import time
from typing import Any, Iterator, Sequence

from ..errors import VecblendError
from .jobs import Job, JobError, read_jobs
from .manifest import MANIFEST, Record, append, read_manifest

__all__ = ["run", "run_file", "run_job", "run_jobs", "local_cluster", "connect", "WORKER_ENV"]


def run_job(job: Job, outdir: str) -> Record:
    """Make one job's output (on a worker): ``vecblend morph`` with the job's options,
    one thread inside (the cluster is the parallelism): no table threads, and frames
    compressed in the job's own thread."""
    from .. import config

    threaded, config.THREADED_ENTRIES = config.THREADED_ENTRIES, 10**18  # one core a task: no table threads
    try:
        return _run_job(job, outdir)
    finally:
        config.THREADED_ENTRIES = threaded


def _run_job(job: Job, outdir: str) -> Record:
    from ..api import morph_files, parse_size

    t0 = time.perf_counter()
    out = os.path.join(outdir, job.out)
    opts = dict(job.options)
    try:
        size = opts.pop("size", None)
        frame_format = opts.pop("format", "svg")
        os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
        morph_files(job.a, job.b, out, size=parse_size(str(size)) if size is not None else None,
                    frame_format=frame_format, threads=0, **opts)
        return Record(job.line, job.out, "ok", None, time.perf_counter() - t0, job.text)
    except (VecblendError, ValueError, OSError) as e:
        return Record(job.line, job.out, "error", str(e), time.perf_counter() - t0, job.text)


#: glibc settings for local workers. Dask starts workers with MALLOC_TRIM_THRESHOLD_=65536
#: (memory back to the system early), which also pins the mmap threshold at 128 KiB: every
#: frame buffer is then a fresh mapping, page-faulted in and unmapped (a 256 KiB array took
#: 16 times as long to allocate and fill in a worker as in a plain process, and a batch's
#: jobs ran ~25% slower). glibc reads these once, when the process starts, so they are
#: given to Dask's ``distributed.nanny.pre-spawn-environ`` (set before a worker is spawned);
#: a Nanny's ``env=`` is applied inside the worker, too late for malloc. Keeping up to
#: 256 MiB and mapping only blocks from 32 MiB: a worker's page faults fell from ~53,000 to
#: ~1,800 per 100 jobs. (A job then takes as long in a worker as in a plain loop; what was
#: left is Dask's own cost a task, shared by grouping jobs.)
WORKER_ENV = {"MALLOC_TRIM_THRESHOLD_": str(1 << 28), "MALLOC_MMAP_THRESHOLD_": str(1 << 25)}


def local_cluster(workers: int | None = None) -> Any:
    """A ``distributed.LocalCluster`` for batch work: ``workers`` processes (default: one a
    core) of one thread each, spawned with :data:`WORKER_ENV` (a variable already set in
    this process's environment wins), without Dask's profiler, no dashboard port taken."""
    import dask
    from distributed import LocalCluster

    spawn_env = {**dask.config.get("distributed.nanny.pre-spawn-environ", {}), **WORKER_ENV}
    # Dask's statistical profiler walks the task thread's stack every 10 ms, holding the
    # GIL: jobs ran ~10% faster without it (alternated runs, 80 jobs on one worker)
    with dask.config.set({"distributed.nanny.pre-spawn-environ": spawn_env, "distributed.worker.profile.enabled": False}):
        return LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                            dashboard_address=":0")


def _client(scheduler: str | None, workers: int | None) -> tuple[Any, Any]:
    """A Dask client, and the local cluster made for it (None when connecting to one)."""
    from distributed import Client

    from .. import config

    if scheduler is not None:
        try:
            return Client(scheduler, timeout=f"{config.BATCH_CONNECT_SECONDS}s"), None
        except (OSError, TimeoutError) as e:
            raise VecblendError(f"cannot reach the Dask scheduler ({type(e).__name__}: {e})", scheduler) from None
    cluster = local_cluster(workers)
    return Client(cluster), cluster


@contextlib.contextmanager
def connect(scheduler: str | None = None, workers: int | None = None) -> Iterator[Any]:
    """A Dask client for the cluster at ``scheduler``, or for a local cluster of
    ``workers`` processes made for the block and closed after it."""
    client, cluster = _client(scheduler, workers)
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def run(jobs: Sequence[Job | JobError], outdir: str | os.PathLike[str], *, client: Any = None,
        scheduler: str | None = None, workers: int | None = None, resume: bool = False,
        progress: bool = False) -> list[Record]:
    """Run ``jobs`` (from :func:`~vecblend.batch.jobs.read_jobs`) into ``outdir`` on Dask and
    return a record per job, in line order.

    ``client``: a ``distributed.Client`` of yours; else ``scheduler`` (an address such as
    ``tcp://host:8786``: inputs and ``outdir`` must then be on storage the workers share);
    else a ``LocalCluster`` of ``workers`` processes (default: one a core). ``resume``:
    jobs whose output exists and whose last manifest record, for the same job line, says
    ok are not run again (their old record is returned). Every finished job is appended to
    ``outdir/manifest.jsonl`` as it finishes."""
    outdir = os.path.abspath(os.fspath(outdir))
    try:
        os.makedirs(outdir, exist_ok=True)
    except OSError as e:
        raise VecblendError(f"cannot make the output folder: {e.strerror or e}", outdir) from None
    done: dict[str, Record] = {}
    if resume:
        for r in read_manifest(outdir):
            done[r.job] = r  # the last record of a job line wins
    results: dict[int, Record] = {}
    todo: list[Job] = []
    for j in jobs:
        if isinstance(j, JobError):
            results[j.line] = Record(j.line, "", "error", str(j), 0.0, j.text)
            continue
        old = done.get(j.text)
        if old is not None and old.status == "ok" and os.path.exists(os.path.join(outdir, j.out)):
            results[j.line] = old
            continue
        todo.append(j)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(todo), desc="jobs", unit="job", file=sys.stderr, leave=False)
    with open(os.path.join(outdir, MANIFEST), "a", encoding="utf-8") as manifest:
        for j in jobs:
            if isinstance(j, JobError):
                append(manifest, results[j.line])
        if todo:
            own = client is None
            cluster = None
            if own:
                client, cluster = _client(scheduler, workers)
            started = time.time()
            try:
                _gather(client, todo, outdir, results, manifest, bar)
            finally:
                if own:
                    client.close()
                    if cluster is not None:
                        cluster.close()
                _remove_orphans(outdir, todo, started)
    if bar is not None:
        bar.close()
    return [results[k] for k in sorted(results)]


def run_jobs(jobs: Sequence[Job], outdir: str) -> list[Record]:
    """:func:`run_job` for each of ``jobs`` in turn (one task on a worker)."""
    return [run_job(j, outdir) for j in jobs]


def _groups(todo: list[Job], threads: int) -> list[list[Job]]:
    """The jobs in tasks of up to ``config.BATCH_GROUP`` consecutive jobs, small enough to
    leave every worker thread at least ``config.BATCH_TASKS_PER_THREAD`` tasks (so that the
    last tasks do not leave workers idle for long)."""
    from .. import config

    size = max(1, min(config.BATCH_GROUP, len(todo) // max(1, threads * config.BATCH_TASKS_PER_THREAD)))
    return [todo[k:k + size] for k in range(0, len(todo), size)]


def _gather(client: Any, todo: list[Job], outdir: str, results: dict[int, Record], manifest: Any, bar: Any) -> None:
    """Run ``todo`` a group of jobs a task (Dask's own cost, a few milliseconds of the
    scheduler's and the client's time a task, is then shared by the group's jobs); a
    group whose workers died too many times is run again a job a task, so that a job that
    kills its worker fails alone."""
    from distributed import as_completed

    threads = sum(w.get("nthreads", 1) for w in client.scheduler_info().get("workers", {}).values()) or 1
    groups = _groups(todo, threads)
    futures = client.map(run_jobs, groups, outdir=outdir, pure=False)
    group_of = {f.key: g for f, g in zip(futures, groups)}
    # as_completed waits on the default client's event loop unless told: with another
    # client made later in this process (the default then), tasks here ran three times
    # as long, the workers idle between them
    pending = as_completed(futures, loop=client.loop)
    for fut in pending:
        group = group_of.pop(fut.key)
        try:
            records = fut.result()
        except Exception as e:  # noqa: BLE001 - a worker that died, or Dask itself: these jobs fail, not the batch
            name = type(e).__name__
            if name == "KilledWorker" and len(group) > 1:
                again = client.map(run_jobs, [[j] for j in group], outdir=outdir, pure=False)
                group_of.update({f.key: [j] for f, j in zip(again, group)})
                pending.update(again)
                fut.release()
                continue
            why = "its workers died, too many times" if name == "KilledWorker" else f"{name}: {e}"
            records = [Record(j.line, j.out, "error", f"{j.a}: {why}", 0.0, j.text) for j in group]
        for rec in records:
            results[rec.line] = rec
            append(manifest, rec)
        fut.release()
        if bar is not None:
            bar.update(len(records))


def _remove_orphans(outdir: str, jobs: list[Job], since: float) -> None:
    """The temporary files of outputs whose worker was killed mid-write (every job has
    ended, so nothing writes them any more); made during this run, in the jobs' folders."""
    import shutil

    folders = {os.path.dirname(os.path.join(outdir, j.out)) for j in jobs}
    for folder in folders:
        try:
            names = os.listdir(folder)
        except OSError:
            continue
        for name in names:
            path = os.path.join(folder, name)
            try:
                if name.startswith(".vecblend-") and os.path.getmtime(path) >= since - 1:
                    shutil.rmtree(path) if os.path.isdir(path) else os.unlink(path)
            except OSError:
                pass


def run_file(jobs_file: str | os.PathLike[str], outdir: str | os.PathLike[str], **kw: Any) -> list[Record]:
    """:func:`run` of the jobs of a JOBS file."""
    return run(read_jobs(jobs_file), outdir, **kw)
