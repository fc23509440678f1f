"""How smoothly the guaranteed path moves: frames sampled densely on the simple-icons pairs
whose default morph puts a shape on the embedded path, the nodes of those shapes followed
from frame to frame (through the public API: ``Morph.at`` and the frames' contours).

usage: python benchmarks/motion.py [--pairs N] [--frames F]

Per meshed shape: the largest step of a node between two neighbouring frames, over the
straight-line blend's largest step (1 for the straight blend, whose nodes move evenly; a
path that bends or speeds up somewhere scores more; a path that jitters scores tens), and
per node the length of its path over the distance between its ends (1 for a straight
line; nodes that barely move are left out). Writes benchmarks/results/motion.md.
"""

from __future__ import annotations

import argparse
import json
import statistics

import numpy as np

from _common import need_shared, write_table


def nodes(drawing, shape: int) -> np.ndarray:
    """The on-curve nodes of one shape of a frame, ``(n, 2)``."""
    return np.concatenate([c.segments[:, 0] for c in drawing.shapes[shape].contours])


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--pairs", type=int, default=40, help="meshed pairs to follow")
    ap.add_argument("--frames", type=int, default=151)
    args = ap.parse_args()
    import vecblend

    icons = need_shared("corpus", "simple-icons", "icons")
    sets = json.loads(need_shared("corpus", "simple-icons", "pairs.json").read_text())
    ts = np.linspace(0.0, 1.0, args.frames)[1:-1]  # the ends are the drawings as given
    steps: list[float] = []
    lengths: list[np.ndarray] = []
    pairs = 0
    for a, b in sets["single"] + sets["multi"]:
        if pairs >= args.pairs:
            break
        m = vecblend.morph(vecblend.read_svg(icons / a), vecblend.read_svg(icons / b))
        meshed = [k for k, s in enumerate(m.report().shapes) if s.path == "embedded"]
        if not meshed:
            continue
        pairs += 1
        frames = [m.at(float(t)) for t in ts]
        for k in meshed:
            got = [nodes(f, k) for f in frames]
            if len({len(p) for p in got}) != 1:  # an end drawn as given, not as planned
                continue
            x = np.stack(got)
            diag = float(np.hypot(*np.ptp(x.reshape(-1, 2), axis=0)))
            step = np.hypot(*np.diff(x, axis=0).transpose(2, 0, 1)).max()
            ends = np.hypot(*(x[-1] - x[0]).T)
            if ends.max() <= 1e-9 * diag:
                continue
            steps.append(float(step / (ends.max() / (len(ts) - 1))))
            moving = ends > 0.02 * diag
            path = np.hypot(*np.diff(x, axis=0).transpose(2, 0, 1)).sum(axis=0)
            if moving.any():
                lengths.append(path[moving] / ends[moving])
    every = np.concatenate(lengths) if lengths else np.zeros(1)
    q = statistics.quantiles(steps, n=10) if len(steps) > 1 else [float("nan")] * 9
    rows = [["embedded (the default's meshed shapes)", pairs, len(steps), f"{statistics.median(steps):.1f}",
             f"{q[8]:.1f}", f"{np.median(every):.2f}", f"{np.percentile(every, 95):.2f}", f"{every.max():.1f}"]]
    write_table("motion", f"How smoothly the embedded path moves ({args.frames} frames a pair)",
                ["path", "pairs", "shapes", "largest step / straight step, median", "p90",
                 "node path / ends' distance, median", "p95", "max"], rows,
                ["Pairs of ../shared/corpus/simple-icons/pairs.json (single, then multi) whose default morph "
                 "puts a shape on the embedded path, in order. A straight-line blend scores 1 in both. "
                 "The same script on the code before the intrinsic fallback weights and the smooth trust "
                 "in the reference's weights (8c28280, run 2026-12-17): 53.2, p90 104.5; node paths "
                 "median 1.72, p95 9.47, max 51.6; with the intrinsic weights alone (e3ebffe): 25.8, "
                 "57.9; 1.31, 8.59, 56.2."])


if __name__ == "__main__":
    main()
