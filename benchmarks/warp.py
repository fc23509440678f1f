"""Warping a large drawing: a 10,000-segment drawing and 20 line features.

usage: python benchmarks/warp.py [--segments N] [--features K]

The drawing is a grid of small curved cells (quarter-circle arcs and lines) over 1000 x
1000 units; the features are K random segments, each moved by a few percent. Measured in
the same run:

* ``warp_drawing`` (Hermite fits refined to the default tolerance, 0.05% of the diagonal):
  time and segments out;
* the floor: the same field warp evaluated once on every control point (what an unrefined
  warp costs), as the baseline for the ratio;
* the polyline alternative: flattening every segment until it is within the same
  tolerance and warping the points — how many points that takes instead.
Writes benchmarks/results/warp.md.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from _common import write_table


def drawing(n_segments: int):
    from vecblend import Contour, Drawing, Shape

    cells = max(1, n_segments // 4)
    side = int(np.ceil(np.sqrt(cells)))
    step = 1000.0 / side
    contours = []
    k = 0.5523 * 0.35 * step
    for i in range(side):
        for j in range(side):
            if len(contours) >= cells:
                break
            cx, cy, r = (i + 0.5) * step, (j + 0.5) * step, 0.35 * step
            p = np.array([[cx + r, cy], [cx, cy + r], [cx - r, cy], [cx, cy - r]])
            seg = []
            for q in range(4):
                a, b = p[q], p[(q + 1) % 4]
                if q % 2:  # a straight side
                    seg.append([a, a + (b - a) / 3, a + 2 * (b - a) / 3, b])
                else:  # a quarter circle
                    ta = np.array([-(a[1] - cy), a[0] - cx]) / r
                    tb = np.array([-(b[1] - cy), b[0] - cx]) / r
                    seg.append([a, a + k * ta, b - k * tb, b])
            contours.append(Contour(np.array(seg), True))
    return Drawing((Shape(tuple(contours)),), width=1000, height=1000, view_box=(0, 0, 1000, 1000))


def main() -> None:
    from vecblend.config import WARP_TOLERANCE
    from vecblend.warp import FieldWarp, warp_drawing

    n = int(sys.argv[sys.argv.index("--segments") + 1]) if "--segments" in sys.argv else 10_000
    k = int(sys.argv[sys.argv.index("--features") + 1]) if "--features" in sys.argv else 20
    d = drawing(n)
    rng = np.random.default_rng(1)
    src = rng.uniform(50, 950, (k, 2, 2))
    dst = src + rng.normal(0, 25, (k, 2, 2))
    w = FieldWarp(src, dst)
    pts = np.vstack([c.segments.reshape(-1, 2) for c in d.shapes[0].contours])
    w(pts[:10])  # warm
    t0 = time.perf_counter()
    w(pts)
    t_floor = time.perf_counter() - t0
    t0 = time.perf_counter()
    out = warp_drawing(d, w)
    t_warp = time.perf_counter() - t0
    tol = WARP_TOLERANCE * float(np.hypot(1000, 1000))
    # polyline alternative: chords within tol of each cubic (flatness bound per segment)
    seg = np.concatenate([c.segments for c in d.shapes[0].contours])
    dd = np.maximum(np.abs(seg[:, 0] - 2 * seg[:, 1] + seg[:, 2]).max(axis=1),
                    np.abs(seg[:, 1] - 2 * seg[:, 2] + seg[:, 3]).max(axis=1))
    pieces = np.maximum(1, np.ceil(np.sqrt(3 * np.sqrt(2) * dd / (4 * tol))))  # Wang's formula
    rows = [
        ["segments in", d.segment_count, ""],
        ["segments out (refined)", out.segment_count, f"{out.segment_count / d.segment_count:.2f}x"],
        ["warp_drawing time", f"{t_warp * 1e3:.0f} ms", f"{t_warp / t_floor:.1f}x the floor"],
        ["floor: the warp on every control point once", f"{t_floor * 1e3:.1f} ms", "1.0x"],
        ["polyline alternative: points at the same tolerance (before the warp bends lines)",
         int(pieces.sum()), f"{pieces.sum() / out.segment_count:.1f}x our segments"],
    ]
    write_table("warp", f"Warping {d.segment_count} segments with {k} line features (Beier-Neely)",
                ["what", "value", "ratio"], rows,
                [f"Tolerance {tol:.3f} units (0.05% of the diagonal); refinement by halving, at most "
                 "12 times per segment."])


if __name__ == "__main__":
    main()
