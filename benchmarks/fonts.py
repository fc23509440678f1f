"""Fonts: how long blending and compatibility take, beside fontTools doing its own work on
the same glyphs in the same run, and what fontTools says of the result.

usage: python benchmarks/fonts.py [FONT_A FONT_B]   (default: DejaVu Sans -> Sans Bold)

* glyph loading: ``glyph_drawing`` for every printable ASCII glyph of both masters, beside
  fontTools drawing the same glyphs into a ``RecordingPen`` (the baseline);
* making the masters compatible: ``compatible_glyphs`` over all glyphs, beside fontTools'
  ``varLib.interpolatable`` merely checking the original masters;
* the whole ``compatible_fonts`` build (subset, rebuild, designspace, varLib, check), and
  what interpolatable finds in its output;
* the built variable font's instances at wght 475/550/625 against vecblend's own blend of
  the original masters: worst Hausdorff distance in font units.
Writes benchmarks/results/fonts.md.
"""

from __future__ import annotations

import sys
import tempfile
import time

from _common import write_table

DEJAVU = "/usr/share/fonts/truetype/dejavu/"
CHARS = "".join(chr(c) for c in range(0x21, 0x7F))


def timed(fn):
    t = time.perf_counter()
    out = fn()
    return time.perf_counter() - t, out


def main() -> None:
    from fontTools.pens.recordingPen import RecordingPen
    from fontTools.ttLib import TTFont
    from fontTools.varLib import instancer, interpolatable

    from vecblend import morph
    from vecblend.fonts import compatible_glyphs, glyph_drawing, load_font
    from vecblend.fonts.build import compatible_fonts
    from vecblend.testing import outline_distance

    paths = sys.argv[1:3] if len(sys.argv) >= 3 else [DEJAVU + "DejaVuSans.ttf", DEJAVU + "DejaVuSans-Bold.ttf"]
    fa, fb = load_font(paths[0]), load_font(paths[1])
    names = [fa.getBestCmap()[ord(c)] for c in CHARS if ord(c) in fa.getBestCmap()]
    rows = []

    def draw_all():
        for f in (fa, fb):
            gs = f.getGlyphSet()
            for n in names:
                gs[n].draw(RecordingPen())

    draw_all()  # both timings below see decompiled glyph tables
    t_rec, _ = timed(draw_all)
    t_load, drawings = timed(lambda: [(glyph_drawing(fa, n), glyph_drawing(fb, n)) for n in names])
    rows.append(["load every glyph of both masters", f"{t_load * 1e3:.0f} ms", "fontTools RecordingPen",
                 f"{t_rec * 1e3:.0f} ms", f"{t_load / t_rec:.1f}x"])
    compatible_glyphs(*drawings[0])  # numba kernels loaded from the cache, once
    t_cg, results = timed(lambda: [compatible_glyphs(a, b) for a, b in drawings])
    t_int, found = timed(lambda: interpolatable.test([fa.getGlyphSet(), fb.getGlyphSet()], glyphs=names))
    changed = sum(bool(r.problems) for r in results)
    rows.append([f"compatible_glyphs, {len(names)} glyphs ({changed} needed changes)", f"{t_cg * 1e3:.0f} ms",
                 "interpolatable checking the originals", f"{t_int * 1e3:.0f} ms", f"{t_cg / t_int:.1f}x"])
    with tempfile.TemporaryDirectory() as tmp:
        t_build, report = timed(lambda: compatible_fonts(paths[0], paths[1], tmp, chars=CHARS))
        rows.append(["compatible_fonts (subset, rebuild, designspace, varLib, interpolatable)",
                     f"{t_build:.2f} s", "", "", ""])
        worst, where = 0.0, ""
        for w in (475, 550, 625):
            t = (w - 400) / 300
            inst = instancer.instantiateVariableFont(TTFont(report.variable), {"wght": w})
            for n, (a, b) in zip(names, drawings, strict=True):
                h = outline_distance(glyph_drawing(inst, n), morph(a, b).at(t))
                if h > worst:
                    worst, where = h, f"{n} at wght {w}"
        structural = report.structural()
        others = {g: p for g, p in report.interpolatable.items() if g not in structural}
    orig_struct = sum(1 for ps in found.values() if {p["type"] for p in ps} & {
        "path_count", "node_count", "node_incompatibility", "contour_order", "wrong_start_point"})
    notes = [
        f"Masters: `{paths[0]}` and `{paths[1]}`, {len(names)} printable ASCII glyphs.",
        f"interpolatable on the original masters: {orig_struct} glyphs with structural problems; "
        f"on vecblend's compatible masters: {len(structural)} structural, {len(others)} other findings; "
        f"varLib warnings: {len(report.varlib)}.",
        f"{len(report.changed)} glyphs rebuilt, {report.kept} kept as they were.",
        f"Variable font instances against vecblend's blend of the original masters: worst Hausdorff "
        f"{worst:.2f} font units ({where}); quadratic conversion tolerance 1 unit, coordinates rounded.",
    ]
    write_table("fonts", "Fonts: loading, compatibility, variable font", ["what", "vecblend", "baseline", "baseline time", "ratio"],
                rows, notes)


if __name__ == "__main__":
    main()
