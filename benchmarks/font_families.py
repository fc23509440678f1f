"""Whole font families made compatible and built into variable fonts, checked by fontTools
and HarfBuzz, beside fontTools' own check of the original masters in the same run.

usage: python benchmarks/font_families.py [NAME ...]   (default: every family installed)

For each pair of masters (every glyph both have by name):

* the build (``compatible_fonts``: glyphs made compatible, layout carried, varLib, and
  ``varLib.interpolatable`` on the variable font), its time, and what it did;
* the baseline: ``varLib.interpolatable`` on the original masters (what a type designer
  would have to fix by hand before fontmake accepts them), its time;
* fontTools' instancer at each master's location against the compatible master (largest
  deviation, font units) and a TTX round trip of the variable font;
* HarfBuzz shaping with the variable font at each master's location against the original
  master: every pair of a set of letters and punctuation, and bases with combining marks —
  glyphs, advances and offsets within 1 unit.

Families (Debian packages): DejaVu Sans + Bold (fonts-dejavu-core, TrueType); from
fonts-urw-base35 (CFF): C059 Roman + Bold, Nimbus Mono PS Regular + Bold (monospace), P052
Roman + Bold, URW Bookman Light + Demi; from fonts-liberation2 (TrueType): Liberation Serif
and Liberation Mono Regular + Bold; and Liberation Sans Regular (TrueType) against Nimbus
Sans Bold (CFF): two designs, mixed outlines.
Writes benchmarks/results/font_families.md.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from collections import Counter

from _common import write_table

FAMILIES = {
    "DejaVu Sans": ("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                    "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf"),
    "C059": ("/usr/share/fonts/opentype/urw-base35/C059-Roman.otf",
             "/usr/share/fonts/opentype/urw-base35/C059-Bold.otf"),
    "Nimbus Mono PS": ("/usr/share/fonts/opentype/urw-base35/NimbusMonoPS-Regular.otf",
                       "/usr/share/fonts/opentype/urw-base35/NimbusMonoPS-Bold.otf"),
    "Liberation Serif": ("/usr/share/fonts/truetype/liberation/LiberationSerif-Regular.ttf",
                         "/usr/share/fonts/truetype/liberation/LiberationSerif-Bold.ttf"),
    "Liberation Mono": ("/usr/share/fonts/truetype/liberation/LiberationMono-Regular.ttf",
                        "/usr/share/fonts/truetype/liberation/LiberationMono-Bold.ttf"),
    "P052": ("/usr/share/fonts/opentype/urw-base35/P052-Roman.otf",
             "/usr/share/fonts/opentype/urw-base35/P052-Bold.otf"),
    "URW Bookman": ("/usr/share/fonts/opentype/urw-base35/URWBookman-Light.otf",
                    "/usr/share/fonts/opentype/urw-base35/URWBookman-Demi.otf"),
    # two designs and two kinds of outline: Liberation Sans (TrueType) to Nimbus Sans Bold (CFF)
    "Liberation Sans → Nimbus Sans Bold": ("/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
                                           "/usr/share/fonts/opentype/urw-base35/NimbusSans-Bold.otf"),
}
LETTERS = "AVTWYLPFKRXOCGQDEHIJMNSUZavtwyrfkoecdgqsxz.,:;-'\"()ÀÉÖçñ"
MARKS = "\u0301\u0300\u0308\u0302\u0323\u0327"
BASES = "aeoAEOiuIUnNsS"


def shaping(variable: str, originals: tuple[str, str], values: tuple[float, float]) -> tuple[int, int, list[str]]:
    """(tests, mismatches, examples) of HarfBuzz on the variable font at each master's
    location against the original master."""
    from fontTools.ttLib import TTFont

    from vecblend.fonts.check import shape
    from vecblend.fonts.rename import pair_by_character

    # the second master's glyphs the build named as the first names them (two families)
    names = [{}, pair_by_character(TTFont(originals[0]), TTFont(originals[1]))]
    texts = [x + y for x in LETTERS for y in LETTERS] + [b + m for b in BASES for m in MARKS]
    bad, examples, n = 0, [], 0
    for src, w, rename in zip(originals, values, names):
        for t in texts:
            n += 1
            o, v = shape(src, t), shape(variable, t, {"wght": w})
            o = [(rename.get(g[0], g[0]), *g[1:]) for g in o]
            same = [g[0] for g in o] == [g[0] for g in v] and all(
                abs(a - b) <= 1 for g, h in zip(o, v) for a, b in zip(g[1:], h[1:]))
            if not same:
                bad += 1
                if len(examples) < 3:
                    examples.append(f"`{t}` at {w:g}")
    return n, bad, examples


def main() -> None:
    from fontTools.ttLib import TTFont
    from fontTools.varLib import interpolatable

    from vecblend.fonts.build import compatible_fonts
    from vecblend.fonts.check import instance_deviation, ttx_round_trip

    wanted = sys.argv[1:] or list(FAMILIES)
    rows, notes = [], []
    for name in wanted:
        paths = FAMILIES[name]
        if not all(os.path.exists(p) for p in paths):
            notes.append(f"{name}: not installed ({paths[0]}), skipped.")
            continue
        fa, fb = TTFont(paths[0]), TTFont(paths[1])
        shared = [g for g in fa.getGlyphOrder() if g in set(fb.getGlyphOrder())]
        t0 = time.perf_counter()
        found = interpolatable.test([fa.getGlyphSet(), fb.getGlyphSet()], glyphs=shared)
        t_base = time.perf_counter() - t0
        orig = sum(1 for ps in found.values() if ps)
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            r = compatible_fonts(paths[0], paths[1], tmp)
            t_build = time.perf_counter() - t0
            values = (float(fa["OS/2"].usWeightClass), float(fb["OS/2"].usWeightClass))
            worst, where = instance_deviation(r.variable, [TTFont(p) for p in r.masters],
                                              [{"wght": values[0]}, {"wght": values[1]}])
            try:
                ttx_round_trip(r.variable)
                ttx = "ok"
            except Exception as e:  # noqa: BLE001 (a report: whatever fontTools raises)
                ttx = f"failed ({type(e).__name__})"
            n, bad, examples = shaping(str(r.variable), paths, values)
            kinds = Counter(k for ks in r.interpolatable.values() for k in ks)
            in_vf = len(TTFont(r.variable).getGlyphOrder())
        paired = len(r.glyphs)  # by name, and by character where the names differ
        rows.append([name, r.flavour, f"{paired}", f"{in_vf} ({in_vf / paired:.1%})",
                     f"{t_build:.1f} s", f"{orig} ({t_base:.1f} s)",
                     f"{len(r.interpolatable)}" + (f" ({', '.join(f'{k} {v}' for k, v in kinds.most_common())})"
                                                   if kinds else ""),
                     f"{len(r.varlib)}", f"{worst:.2f}", ttx, f"{bad} of {n}"])
        notes.append(f"{name}: {r.summary()}. Layout: {' '.join(r.layout)}"
                     + (f" Shaping differs at {', '.join(examples)}." if examples else ""))
    write_table("font_families", "Whole font families: compatible masters and a variable font",
                ["family", "outlines", "glyphs both have", "glyphs in the VF", "build", "interpolatable on the originals "
                 "(glyphs; its time)", "interpolatable on the VF (glyphs)", "varLib warnings",
                 "instancer vs masters (units)", "ttx round trip", "HarfBuzz mismatches"], rows, notes)


if __name__ == "__main__":
    main()
