"""Morph throughput: frames per second of ``Morph.at`` + rendering at 512 px for a drawing
of about 2,000 vertices, against raw skia drawing precomputed frames in the same run.

usage: python benchmarks/morph_throughput.py

The drawing pair is built from the bundled samples repeated on a grid (every shape a
filled outline), so that it needs no corpus. Writes benchmarks/results/morph_throughput.md.
"""

from __future__ import annotations

import time

import numpy as np

from _common import ROOT, prebuild, raw_skia_pass, write_table


def grid(names: list[str], k: int):
    """A drawing of k × k copies of the samples' shapes, scaled into cells."""
    import vecblend
    from vecblend.model import Drawing, Shape

    shapes = []
    src = [vecblend.read_svg(ROOT / "svg_samples" / f"{n}.svg") for n in names]
    for r in range(k):
        for c in range(k):
            d = src[(r * k + c) % len(src)]
            s = d.shapes[0]
            cell = 240 / k
            m = (cell / 240, 0.0, 0.0, cell / 240, c * cell, r * cell)
            shapes.append(Shape(tuple(ct.transformed(m) for ct in s.contours), s.paint, m))
    return Drawing(tuple(shapes), width=240, height=240)


def main() -> None:
    import vecblend

    a = grid(["heart", "star", "ring"], 12)
    b = grid(["star", "ring", "heart"], 12)
    vertices = sum(len(c) for s in a.shapes for c in s.contours)
    t0 = time.perf_counter()
    m = vecblend.morph(a, b)
    setup = time.perf_counter() - t0
    compat = len(m.plan.segments_a)
    ts = np.linspace(0, 1, 60)[1:-1]

    def ours() -> None:
        for t in ts:
            vecblend.render_array(m.at(float(t)), 512, 512, premultiplied=True)

    # the same skia paths and paints (fills, strokes, gradients) built ahead of time
    pre = prebuild([m.at(float(t)) for t in ts])

    def raw() -> None:
        raw_skia_pass(pre)

    def at_only() -> None:
        for t in ts:
            m.at(float(t))

    best = lambda f: min(_timed(f) for _ in range(3))  # noqa: E731
    t_ours, t_raw, t_at = best(ours), best(raw), best(at_only)
    n = len(ts)
    write_table("morph_throughput", "Morph throughput at 512 px", ["measure", "value"], [
        ["vertices (A)", vertices],
        ["compatible segments", compat],
        ["morph setup (ms)", f"{setup * 1e3:.0f}"],
        ["Morph.at alone (frames/s)", f"{n / t_at:.0f}"],
        ["Morph.at + render (frames/s)", f"{n / t_ours:.0f}"],
        ["raw skia, precomputed frames (frames/s)", f"{n / t_raw:.0f}"],
        ["ratio", f"{t_raw / t_ours:.0%} of raw"],
    ])


def _timed(f) -> float:
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


if __name__ == "__main__":
    main()
