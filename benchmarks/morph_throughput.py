"""Morph throughput: setup and frames of a drawing of about 2,000 vertices, against raw skia
drawing the same precomputed frames in the same run, and a 300-frame 512 px GIF of two
icons end to end (the whole ``vecblend morph`` process).

usage: python benchmarks/morph_throughput.py

The drawing pair is built from the bundled samples repeated on a grid (filled, stroked
outlines, some with gradients), so that it needs no corpus. Every figure is the best of
three (these machines share their cores). Writes benchmarks/results/morph_throughput.md.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from _common import ROOT, StealMeter, best, prebuild, raw_skia_pass, timed, write_table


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


def gif_seconds() -> float:
    """The whole process: ``vecblend morph heart.svg star.svg -o x.gif --frames 300 --size 512``."""
    with tempfile.TemporaryDirectory() as d:
        cmd = [sys.executable, "-m", "vecblend.cli", "morph", str(ROOT / "svg_samples" / "heart.svg"),
               str(ROOT / "svg_samples" / "star.svg"), "-o", str(Path(d) / "x.gif"), "--frames", "300", "--size", "512"]
        return best(lambda: subprocess.run(cmd, check=True, capture_output=True))


def main() -> None:
    import vecblend

    a = grid(["heart", "star", "ring"], 12)
    b = grid(["star", "ring", "heart"], 12)
    vertices = sum(len(c) for s in a.shapes for c in s.contours)
    with StealMeter() as steal:
        first = timed(lambda: vecblend.morph(a, b))  # loads the kernels (compiled before, or now)
        setup = best(lambda: vecblend.morph(a, b))
        m = vecblend.morph(a, b)
        ts = np.linspace(0, 1, 60)[1:-1]

        def ours() -> None:
            for t in ts:
                vecblend.render_array(m.at(float(t)), 512, 512, premultiplied=True)

        # the same skia paths and paints (fills, strokes, gradients) built ahead of time
        pre = prebuild([m.at(float(t)) for t in ts])

        def at_only() -> None:
            for t in ts:
                m.at(float(t))

        t_ours, t_raw, t_at = best(ours), best(lambda: raw_skia_pass(pre)), best(at_only)
        gif = gif_seconds()
    n = len(ts)
    write_table("morph_throughput", "Morph throughput at 512 px", ["measure", "value"], [
        ["vertices (A)", vertices],
        ["compatible segments", len(m.plan.segments_a)],
        ["first morph in the process (ms, kernels loaded)", f"{first * 1e3:.0f}"],
        ["morph setup (ms)", f"{setup * 1e3:.0f}"],
        ["Morph.at alone (frames/s)", f"{n / t_at:.0f}"],
        ["Morph.at + render (frames/s)", f"{n / t_ours:.0f}"],
        ["raw skia, precomputed frames (frames/s)", f"{n / t_raw:.0f}"],
        ["ratio", f"{t_raw / t_ours:.0%} of raw"],
        ["300-frame 512 px GIF of heart -> star, whole process (s)", f"{gif:.2f}"],
    ], [steal.note(), "The raw pass replays paths and paints prebuilt once and drawn three times (skia keeps "
                      "what it computed about a path); ours builds them every frame."])


if __name__ == "__main__":
    main()
