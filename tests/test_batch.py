"""Batch work on real Dask: a LocalCluster of worker processes, and a scheduler with two
workers started as separate processes (one killed half-way)."""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from vecblend.batch import Job, JobError, read_jobs, run, run_file
from vecblend.batch.manifest import read_manifest
from vecblend.cli import main

from .conftest import SAMPLES

pytest.importorskip("distributed")
# distributed leaves probing sockets to the garbage collector: not ours to fix
pytestmark = pytest.mark.filterwarnings("ignore::ResourceWarning", "ignore::pytest.PytestUnraisableExceptionWarning")


def _jobs(tmp_path: Path, lines: list[object]) -> Path:
    for name in ("heart", "star", "ring"):
        shutil.copy(SAMPLES / f"{name}.svg", tmp_path / f"{name}.svg")
    p = tmp_path / "jobs.jsonl"
    p.write_text("\n".join(x if isinstance(x, str) else json.dumps(x) for x in lines) + "\n")
    return p


def test_reading_jobs(tmp_path) -> None:
    p = _jobs(tmp_path, [{"a": "heart.svg", "b": "star.svg", "out": "x.gif", "frames": 5, "paint-ease": "template"},
                         "not json", {"a": "heart.svg", "out": "y.gif"}, {"a": "a", "b": "b", "out": "../up.gif"},
                         {"a": "a", "b": "b", "out": "z.gif", "frames": "5"}, "", {"a": "a", "b": "b", "out": "w.gif", "oops": 1}])
    jobs = read_jobs(p)
    assert isinstance(jobs[0], Job) and jobs[0].a == str(tmp_path / "heart.svg") and jobs[0].options == {
        "frames": 5, "paint_ease": "template"}
    errors = [j for j in jobs if isinstance(j, JobError)]
    assert [e.line for e in errors] == [2, 3, 4, 5, 7]  # the blank line 6 is no job
    assert str(errors[0]).startswith(f"{p}: line 2: not JSON")
    assert "'b'" in errors[1].message and "inside the output folder" in errors[2].message
    assert "wrong type" in errors[3].message and "unknown option 'oops'" in errors[4].message


@pytest.fixture(scope="module")
def client():
    from distributed import Client

    from vecblend.batch.run import local_cluster

    with local_cluster(2) as cluster:
        with Client(cluster) as c:
            yield c


def _start_environment() -> dict[str, str]:
    """The environment this process was started with (what glibc's malloc read), not
    ``os.environ`` as changed since."""
    raw = Path("/proc/self/environ").read_bytes()
    return dict(item.split("=", 1) for item in raw.decode(errors="replace").split("\0") if "=" in item)


@pytest.mark.skipif(not Path("/proc/self/environ").exists(), reason="needs /proc (Linux)")
def test_local_workers_start_with_the_malloc_settings_and_no_profiler(client) -> None:
    from vecblend.batch.run import WORKER_ENV

    for env in client.run(_start_environment).values():
        assert {k: env.get(k) for k in WORKER_ENV} == WORKER_ENV
    assert set(client.run(lambda: __import__("dask").config.get("distributed.worker.profile.enabled")).values()) == {False}


def test_a_batch_on_a_local_cluster(tmp_path, client) -> None:
    p = _jobs(tmp_path, [{"a": "heart.svg", "b": "star.svg", "out": "hs.gif", "frames": 4, "size": 48},
                         {"a": "ring.svg", "b": "heart.svg", "out": "sub/rh.webp", "frames": 3, "size": "40x30"},
                         {"a": "missing.svg", "b": "star.svg", "out": "m.gif"}, "[1, 2]"])
    out = tmp_path / "out"
    records = run_file(p, out, client=client)
    assert [(r.line, r.status) for r in records] == [(1, "ok"), (2, "ok"), (3, "error"), (4, "error")]
    assert records[2].error == f"{tmp_path / 'missing.svg'}: no such file"
    assert (out / "hs.gif").stat().st_size > 0 and (out / "sub" / "rh.webp").stat().st_size > 0
    assert not list(out.rglob(".vecblend-*")) and not (out / "m.gif").exists()
    assert sorted(r.line for r in read_manifest(out)) == [1, 2, 3, 4]
    # resuming runs only what is not done (the two errors again)
    again = run_file(p, out, client=client, resume=True)
    assert [r.status for r in again] == ["ok", "ok", "error", "error"]
    assert len(read_manifest(out)) == 6
    # a changed job line is a new job
    lines = p.read_text().splitlines()
    lines[0] = lines[0].replace('"frames": 4', '"frames": 5')
    p.write_text("\n".join(lines) + "\n")
    run_file(p, out, client=client, resume=True)
    assert [r.line for r in read_manifest(out)].count(1) == 2


def test_a_batch_waits_on_the_client_it_is_given(tmp_path, client, monkeypatch) -> None:
    """Design tooling may hold several clients; the default one (the last made) is not the
    one given: waiting on its event loop left the workers idle between tasks (a batch three
    times as long). With no default client at all, a batch still runs on the one given."""
    import distributed.client

    def no_default(*_a: object) -> None:
        raise AssertionError("the batch asked for the default client")

    monkeypatch.setattr(distributed.client, "default_client", no_default)
    p = _jobs(tmp_path, [{"a": "heart.svg", "b": "star.svg", "out": f"j{k}.gif", "frames": 3, "size": 32}
                         for k in range(3)])
    records = run_file(p, tmp_path / "out", client=client)
    assert [r.status for r in records] == ["ok"] * 3


def test_the_command(tmp_path, capsys) -> None:
    p = _jobs(tmp_path, [{"a": "heart.svg", "b": "star.svg", "out": "hs.png", "frames": 3, "size": 32}, "oops"])
    assert main(["batch", str(p), "-o", str(tmp_path / "out"), "--workers", "1"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1] == "1 ok, 1 failed" and err[0].startswith("vecblend: error: ") and "line 2: not JSON" in err[0]


def test_an_unreachable_scheduler_is_one_line(tmp_path, capsys, monkeypatch) -> None:
    from vecblend import config

    monkeypatch.setattr(config, "BATCH_CONNECT_SECONDS", 2)
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]  # nothing listens there once closed
    p = _jobs(tmp_path, [{"a": "heart.svg", "b": "star.svg", "out": "hs.gif", "frames": 3}])
    t0 = time.monotonic()
    assert main(["batch", str(p), "-o", str(tmp_path / "out"), "--scheduler", f"tcp://127.0.0.1:{port}"]) == 1
    assert time.monotonic() - t0 < 30
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "cannot reach the Dask scheduler" in err[0]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("group", [1, 2])
def test_a_real_scheduler_and_workers_and_one_dies(tmp_path, monkeypatch, group) -> None:
    """`dask scheduler` and two `dask worker` processes; one worker is killed half-way: its
    jobs go to the other, every job ends ok or as a clear error, no file is half-written.
    With jobs two a task and a scheduler that gives a task no second chance, the killed
    worker's group is run again a job a task: no job fails for its group-mate."""
    from vecblend import config

    monkeypatch.setattr(config, "BATCH_GROUP", group)
    monkeypatch.setattr(config, "BATCH_TASKS_PER_THREAD", 1)
    dask = shutil.which("dask") or str(Path(sys.executable).parent / "dask")
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = dict(os.environ, DASK_DISTRIBUTED__WORKER__DAEMON="False")
    scheduler_env = dict(env, DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES="0") if group > 1 else env
    procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=scheduler_env)]
    try:
        for _ in range(2):
            procs.append(subprocess.Popen([dask, "worker", address, "--nthreads", "1", "--nworkers", "1",
                                           "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                          env=env))
        from distributed import Client

        with Client(address, timeout="30s") as c:
            c.wait_for_workers(2, timeout=60)
            n = 8 * group
            jobs = [{"a": "heart.svg", "b": "star.svg", "out": f"j{k}.gif", "frames": 40, "size": 160} for k in range(n)]
            p = _jobs(tmp_path, jobs)
            out = tmp_path / "out"
            result: dict[str, object] = {}
            t = threading.Thread(target=lambda: result.update(records=run(read_jobs(p), out, client=c)))
            t.start()
            deadline = time.monotonic() + 120
            while not read_manifest(out) and time.monotonic() < deadline:
                time.sleep(0.1)
            procs[1].kill()  # a worker dies half-way
            t.join(timeout=300)
            records = result["records"]
        assert len(records) == n  # type: ignore[arg-type]
        for r in records:  # type: ignore[attr-defined]
            assert r.status == "ok" or (r.error and "died" in r.error), r
            if r.status == "ok":
                assert (out / r.out).stat().st_size > 0
        assert not list(out.rglob(".vecblend-*"))
        oks = sum(r.status == "ok" for r in records)  # type: ignore[attr-defined]
        assert oks == n if group > 1 else oks >= 6
    finally:
        for pr in procs:
            pr.kill()
            pr.wait(timeout=30)


@pytest.mark.parametrize("ext", ["gif", "png", "webp"])
def test_a_long_sequence_on_the_cluster_is_the_same_file(tmp_path, client, ext) -> None:
    """The morph scattered once, frames made on the workers in chunks, put in order here:
    byte for byte the file one process writes."""
    from vecblend import morph, read_svg
    from vecblend.batch.frames import write_animation_on
    from vecblend.render.animation import write_animation

    m = morph(read_svg(SAMPLES / "heart.svg"), read_svg(SAMPLES / "star.svg"))
    here, there = tmp_path / f"here.{ext}", tmp_path / f"there.{ext}"
    write_animation(m, str(here), frames=21, size=(64, None), pingpong=True)
    write_animation_on(client, m, str(there), frames=21, size=(64, None), pingpong=True, chunk=4)
    assert here.read_bytes() == there.read_bytes()


def test_morph_on_a_local_cluster_from_the_command_line(tmp_path, capsys) -> None:
    out = tmp_path / "x.webp"
    assert main(["morph", str(SAMPLES / "heart.svg"), str(SAMPLES / "ring.svg"), "-o", str(out), "--frames", "6",
                 "--size", "48", "--workers", "2"]) == 0
    assert out.stat().st_size > 0
    assert main(["morph", str(SAMPLES / "heart.svg"), str(SAMPLES / "ring.svg"), "-o", str(tmp_path / "x.svg"),
                 "--workers", "1"]) == 1
    assert "for GIF, APNG and WebP output" in capsys.readouterr().err


def test_fonts_made_compatible_on_the_cluster_are_the_same(tmp_path, client) -> None:
    """The glyphs made compatible on the workers: the masters have the same glyphs and
    tables as the ones built in one process (timestamps aside)."""
    from fontTools.ttLib import TTFont

    from vecblend.fonts.build import compatible_fonts

    fonts = Path(__file__).parent / "data" / "fonts"
    a, b = fonts / "DejaVuSans-subset.ttf", fonts / "DejaVuSans-Bold-subset.ttf"
    chars = ':"+AgQ8o@&D'
    here = compatible_fonts(a, b, tmp_path / "here", chars=chars)
    there = compatible_fonts(a, b, tmp_path / "there", chars=chars, executor=client.get_executor())
    assert here.changed == there.changed and here.kept == there.kept and here.changed
    for p, q in zip(here.masters, there.masters):
        fa, fb = TTFont(p), TTFont(q)
        assert sorted(fa.keys()) == sorted(fb.keys())
        for tag in fa.keys():
            if tag not in ("head", "GlyphOrder"):  # (its timestamps; not a table)
                assert fa[tag].compile(fa) == fb[tag].compile(fb), tag
