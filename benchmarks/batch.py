"""Batch throughput on Dask: 200 shared icon pairs x 24 frames at 256 px (GIF), as a plain
loop in this process, then through `vecblend.batch.run` on a LocalCluster of 1 and of 2
worker processes, in the same run. Each job runs single-threaded inside (the
correspondence's table threads off, one thread compressing frames), so the figures measure
the engine, not our threads.

usage: python benchmarks/batch.py [--pairs N]
Writes benchmarks/results/batch.md.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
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


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--pairs", type=int, default=200)
    args = ap.parse_args()
    from distributed import Client

    from vecblend.batch import read_jobs, run
    from vecblend.batch.run import local_cluster, run_job

    rows = []
    with tempfile.TemporaryDirectory() as d, StealMeter() as steal:
        folder = Path(d)
        jobs = read_jobs(jobs_file(folder, args.pairs))
        run_job(jobs[0], str(folder / "warm"))  # kernels loaded, as in every worker
        t0 = time.perf_counter()
        plain = [run_job(j, str(folder / "plain")) for j in jobs]
        t_plain = time.perf_counter() - t0
        ok = sum(r.status == "ok" for r in plain)
        rows.append(["plain loop, this process", f"{t_plain:.1f}", "1.00x", ok])
        times = {}
        for workers in (1, 2):
            with local_cluster(workers) as cl, Client(cl) as client:
                client.run(lambda: run_job(jobs[0], str(folder / "warm")))  # each worker loads the kernels
                t0 = time.perf_counter()
                records = run(jobs, folder / f"dask{workers}", client=client)
                times[workers] = time.perf_counter() - t0
            ok = sum(r.status == "ok" for r in records)
            rows.append([f"vecblend.batch.run, {workers} worker(s)", f"{times[workers]:.1f}",
                         f"{t_plain / times[workers]:.2f}x", ok])
        per_job = [r.seconds for r in plain if r.status == "ok"]
    write_table("batch", f"Batch of {len(jobs)} icon pairs x 24 frames at 256 px (GIF)",
                ["run", "seconds", "speed-up over the plain loop", "jobs ok"], rows,
                [f"A job takes {sum(per_job) / max(1, len(per_job)) * 1e3:.0f} ms on average in the plain loop "
                 "(read, plan, 24 frames rendered and compressed, written); what travels to a worker is the job's "
                 "line (paths and options), and back its record: a few hundred bytes each way.",
                 "Targets (issue 15): 2 workers >= 1.7x the plain loop; 1 worker within 15% of it.", steal.note()])


if __name__ == "__main__":
    main()
