"""Batch throughput on Dask: 200 shared icon pairs x 24 frames at 256 px (GIF), as a plain
loop in this process, then through `vecblend.batch.run` on a LocalCluster of 1 and of 2
worker processes and on a cluster started from the command line (`dask scheduler` and two
`dask worker` processes, as one is deployed), in the same run, the runs taking turns a
chunk of jobs at a time. Each job runs single-threaded inside (the correspondence's table
threads off, frames compressed in the job's own thread), so the figures measure the engine,
not our threads.

usage: python benchmarks/batch.py [--pairs N] [--repeats R] [--chunk C]
Writes benchmarks/results/batch.md.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import multiprocessing
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from _common import StealMeter, need_shared, write_table


def jobs_file(folder: Path, n: int) -> Path:
    icons = need_shared("corpus", "simple-icons", "icons")
    pairs = json.loads(need_shared("corpus", "simple-icons", "pairs.json").read_text())
    ps = (pairs["single"] + pairs["multi"])[:n]
    lines = [json.dumps({"a": str(icons / a), "b": str(icons / b), "out": f"{k:03d}.gif", "frames": 24, "size": 256})
             for k, (a, b) in enumerate(ps)]
    path = folder / "jobs.jsonl"
    path.write_text("\n".join(lines) + "\n")
    return path


@contextlib.contextmanager
def real_cluster(workers: int):
    """The address of a running cluster as one is deployed: a ``dask scheduler`` process and
    ``workers`` ``dask worker`` processes of one thread each, started from the command line
    with the environment the README asks of remote workers, stopped after the block."""
    from vecblend.batch.run import WORKER_ENV

    dask = shutil.which("dask") or str(Path(sys.executable).parent / "dask")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    address = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, **WORKER_ENV, "DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED": "False"}
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "env": env}
    procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                              **quiet)]
    try:
        procs += [subprocess.Popen([dask, "worker", address, "--nthreads", "1", "--nworkers", "1", "--no-dashboard"],
                                   **quiet) for _ in range(workers)]
        yield address
    finally:
        for p in procs:
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()


def nothing(k: int) -> int:
    """An empty task."""
    return k


def task_cost(client, n: int = 200) -> float:
    """Milliseconds of wall time an empty task takes through ``client`` (mapped, waited
    for as they finish, results fetched, as a batch does): Dask's own cost a task."""
    from distributed import as_completed

    best_ms = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        futures = client.map(nothing, range(n), pure=False)
        for f in as_completed(futures, loop=client.loop):
            f.result()
            f.release()
        best_ms = min(best_ms, 1e3 * (time.perf_counter() - t0) / n)
    return best_ms


def job_costs(jobs: list, sample: int = 50) -> tuple[float, float, float]:
    """Mean milliseconds a job spends on its plan (reading both files and ``morph``), on its
    24 frames (``Morph.at`` and ``render_array`` at 256 px) and on the rest (compressing and
    writing the GIF), over the first ``sample`` jobs: the plan and the frames timed alone,
    the rest as the whole job less both."""
    import os

    from vecblend import render_array
    from vecblend.api import morph_of_files
    from vecblend.batch.run import run_job

    plan = frames = whole = 0.0
    n = 0
    with tempfile.TemporaryDirectory() as d:
        for j in jobs[:sample]:
            t0 = time.perf_counter()
            m = morph_of_files(j.a, j.b)
            t1 = time.perf_counter()
            for k in range(24):
                render_array(m.at(k / 23), width=256)
            t2 = time.perf_counter()
            r = run_job(j, os.path.join(d, "out"))
            if r.status == "ok":
                plan += t1 - t0
                frames += t2 - t1
                whole += r.seconds
                n += 1
    n = max(n, 1)
    return 1e3 * plan / n, 1e3 * frames / n, 1e3 * max(whole - plan - frames, 0.0) / n


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--pairs", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=2, help="passes over the jobs")
    ap.add_argument("--chunk", type=int, default=100, help="jobs each run takes in its turn")
    args = ap.parse_args()
    from distributed import Client

    from vecblend import config
    from vecblend.batch import read_jobs, run
    from vecblend.batch.run import local_cluster, run_job, run_jobs

    rows = []
    with tempfile.TemporaryDirectory() as d, StealMeter() as steal, contextlib.ExitStack() as stack:
        folder = Path(d)
        jobs = read_jobs(jobs_file(folder, args.pairs))
        run_job(jobs[0], str(folder / "warm"))  # kernels loaded, as in every worker
        clients = {}
        for workers in (1, 2):
            clients[workers] = stack.enter_context(Client(stack.enter_context(local_cluster(workers))))
        clients[3] = stack.enter_context(Client(stack.enter_context(real_cluster(2)), timeout="30s"))
        clients[3].wait_for_workers(2, timeout=60)
        # the plain loop in a process of its own (this one holds the clients and the local
        # clusters' schedulers, whose threads would slow it), and the machine's ceiling:
        # two plain processes taking the jobs one at a time, no Dask
        spawn = multiprocessing.get_context("spawn")
        alone = stack.enter_context(ProcessPoolExecutor(1, mp_context=spawn))
        pool = stack.enter_context(ProcessPoolExecutor(2, mp_context=spawn))
        alone.submit(run_job, jobs[0], str(folder / "warm")).result()
        list(pool.map(run_job, [jobs[0]] * 2, [str(folder / "warm")] * 2))
        for c in clients.values():
            c.run(lambda: run_job(jobs[0], str(folder / "warm")))  # each worker loads the kernels
        # the runs take turns a chunk of jobs at a time (plain, two plain processes, 1 worker,
        # 2 workers, the deployed cluster, then the next chunk): on this machine the same loop's time moves
        # by a fifth from one minute to the next, and every run sees the same minutes
        times = dict.fromkeys((0, 1, 2, 3, 4), 0.0)
        oks = dict.fromkeys((0, 1, 2, 3, 4), 0)
        plain: list = []
        for _ in range(args.repeats):
            for k in range(0, len(jobs), args.chunk):
                chunk = jobs[k:k + args.chunk]
                t0 = time.perf_counter()
                records = alone.submit(run_jobs, chunk, str(folder / "plain")).result()
                times[0] += time.perf_counter() - t0
                plain += records
                oks[0] += sum(r.status == "ok" for r in records)
                t0 = time.perf_counter()
                records = list(pool.map(run_job, chunk, [str(folder / "pool")] * len(chunk)))
                times[4] += time.perf_counter() - t0
                oks[4] += sum(r.status == "ok" for r in records)
                for key, client in clients.items():
                    t0 = time.perf_counter()
                    records = run(chunk, folder / f"dask{key}", client=client)
                    times[key] += time.perf_counter() - t0
                    oks[key] += sum(r.status == "ok" for r in records)
        times = {k: v / args.repeats for k, v in times.items()}
        empty_ms = task_cost(clients[2])
        oks = {k: v // args.repeats for k, v in oks.items()}
        t_plain = times[0]
        rows.append(["plain loop, one process", f"{t_plain:.1f}", "1.00x", oks[0]])
        for workers in (1, 2):
            rows.append([f"vecblend.batch.run, {workers} worker(s)", f"{times[workers]:.1f}",
                         f"{t_plain / times[workers]:.2f}x", oks[workers]])
        rows.append(["vecblend.batch.run on `dask scheduler` + 2 `dask worker` processes", f"{times[3]:.1f}",
                     f"{t_plain / times[3]:.2f}x", oks[3]])
        rows.append(["two plain processes taking jobs one at a time (no Dask: this machine's ceiling)",
                     f"{times[4]:.1f}", f"{t_plain / times[4]:.2f}x", oks[4]])
        per_job = [r.seconds for r in plain if r.status == "ok"]  # as the plain loop timed them
        plan_ms, frames_ms, rest_ms = job_costs(jobs)
    write_table("batch", f"Batch of {len(jobs)} icon pairs x 24 frames at 256 px (GIF)",
                ["run", "seconds", "speed-up over the plain loop", "jobs ok"], rows,
                [f"A job takes {sum(per_job) / max(1, len(per_job)) * 1e3:.0f} ms on average in the plain loop "
                 f"(read, plan, 24 frames rendered and compressed, written): on the first 50 jobs, the plan "
                 f"{plan_ms:.0f} ms, the frames {frames_ms:.0f} ms, compressing and writing {rest_ms:.0f} ms. What "
                 "travels to a worker is the job's line (paths and options), and back its record: a few hundred "
                 f"bytes each way. Dask's own cost: {empty_ms:.1f} ms of wall time an empty task on the two local "
                 f"workers (the scheduler's, the client's and the workers' time), so jobs go up to "
                 f"{config.BATCH_GROUP} a task. No job waits on another, so throughput grows with workers until the "
                 "shared storage or the scheduler is the limit.",
                 "Targets (issue 15): 2 workers >= 1.7x the plain loop; 1 worker within 15% of it.", steal.note()])


if __name__ == "__main__":
    main()
