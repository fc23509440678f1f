#!/usr/bin/env python3
"""Two point-compatible master fonts, a designspace and a variable font from two masters
that are not compatible.

example (fontmake refuses this pair: "Compatibility check failed"):
  python fonts_demo/make_compatible.py /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf \\
      /usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf -o out/

Every glyph both masters have by name (--chars / --glyphs to subset). Writes
OUT/<A>-compatible.ttf and OUT/<B>-compatible.ttf (.otf for CFF masters),
OUT/<A>-<B>.designspace, OUT/<A>-<B>-VF.ttf (fontTools' varLib; CFF masters give a CFF2
.otf) and OUT/<A>-<B>-glyphs.jsonl (what became of each glyph), then checks the variable
font with fontTools' varLib.interpolatable and prints a summary. Glyphs already compatible
are kept as they are, composites with the same components stay composites, the others are
rebuilt through vecblend's correspondence; a glyph that cannot be made compatible is left
out and reported. Layout (GDEF, GSUB, GPOS) is carried, GPOS varying between the masters;
hinting is dropped. Exit status 1 when interpolatable finds a structural problem in the
variable font or varLib warns (e.g. skips a glyph); other findings are listed.
"""

from __future__ import annotations

import argparse
import sys
from typing import Sequence

from _common import run


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("font_a", metavar="FONT_A", help="the default master (TrueType or CFF)")
    p.add_argument("font_b", metavar="FONT_B", help="the other master (the same kind)")
    p.add_argument("-o", "--output", required=True, metavar="OUT_DIR", help="folder for the fonts (made if missing)")
    p.add_argument("--chars", help="only these characters (and the components they use; default: every glyph)")
    p.add_argument("--glyphs", nargs="+", metavar="NAME", help="only these glyph names (with --chars: these too)")
    p.add_argument("--axis", default="wght", help="axis tag (default: %(default)s)")
    p.add_argument("--values", nargs=2, type=float, metavar=("A", "B"),
                   help="the masters' places on the axis (default: their OS/2 weight classes)")
    p.add_argument("--max-err", type=float, default=1.0, help="cubic-to-quadratic tolerance, font units (default: %(default)s)")
    p.add_argument("--method", choices=["merge", "work"], default="merge",
                   help="correspondence tried first for incompatible glyphs; the other where fontTools' "
                        "interpolatable finds fewer problems with it (default: %(default)s)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="make the glyphs compatible on this Dask cluster "
                                                        "(the fonts must be readable there under the same paths)")
    p.add_argument("--workers", type=int, metavar="N", help="... or on a local Dask cluster of N processes")
    args = p.parse_args(argv)

    from tqdm import tqdm

    from vecblend.fonts.build import compatible_fonts

    def build(executor=None):
        return compatible_fonts(args.font_a, args.font_b, args.output, chars=args.chars, glyphs=args.glyphs, axis=args.axis,
                                values=tuple(args.values) if args.values else None, max_err=args.max_err,
                                method=args.method, executor=executor,
                                progress=lambda names: tqdm(names, desc="glyphs", unit="glyph", leave=False, disable=None))

    if args.scheduler is not None or args.workers is not None:
        from vecblend.batch.run import connect

        with connect(args.scheduler, args.workers) as client:
            r = build(client.get_executor())
    else:
        r = build()
    print(r.summary())
    for name, g in r.glyphs.items():
        if g.action == "left out":
            print(f"  left out {name}: {'; '.join(g.problems)}")
    for note in r.layout:
        print(f"layout: {note}")
    for path in (*r.masters, r.designspace, r.variable, r.report):
        print(f"wrote {path}")
    structural = r.structural()
    other = {g: ps for g, ps in r.interpolatable.items() if g not in structural}
    shown = sorted(r.interpolatable.items())
    print(f"interpolatable on the variable font: {len(structural)} glyphs with structural problems, "
          f"{len(other)} with others" + "".join(f"\n  {g}: {', '.join(ps)}" for g, ps in shown[:40])
          + (f"\n  ... ({len(shown) - 40} more in {r.report})" if len(shown) > 40 else ""))
    for w in r.varlib:
        print(f"varLib: {w}")
    return 1 if structural or r.varlib else 0


if __name__ == "__main__":
    sys.exit(run(main))
