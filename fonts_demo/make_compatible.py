#!/usr/bin/env python3
"""Two point-compatible master fonts, a designspace and a variable font from two masters
that are not compatible.

example (fontmake refuses this pair: "Compatibility check failed"):
  python fonts_demo/make_compatible.py /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf \\
      /usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf -o out/

Writes OUT/<A>-compatible.ttf, OUT/<B>-compatible.ttf, OUT/<A>-<B>.designspace and
OUT/<A>-<B>-VF.ttf (fontTools' varLib), then checks the masters with fontTools'
varLib.interpolatable and prints what it finds. Glyphs already compatible are kept as
they are; the others are rebuilt through vecblend's correspondence. Hinting and layout
tables (GSUB/GPOS/kern) are left out. Exit status 1 when interpolatable still finds a
structural problem or varLib warns (e.g. skips a glyph).
"""

from __future__ import annotations

import argparse
import sys
from typing import Sequence

from _common import run


def main(argv: Sequence[str] | None = None) -> int:
    from vecblend.fonts.build import ASCII

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("font_a", metavar="FONT_A", help="the default master (TrueType)")
    p.add_argument("font_b", metavar="FONT_B", help="the other master (TrueType)")
    p.add_argument("-o", "--output", required=True, metavar="OUT_DIR", help="folder for the fonts (made if missing)")
    p.add_argument("--chars", default=ASCII, help="characters to keep (default: printable ASCII)")
    p.add_argument("--axis", default="wght", help="axis tag (default: %(default)s)")
    p.add_argument("--values", nargs=2, type=float, metavar=("A", "B"),
                   help="the masters' places on the axis (default: their OS/2 weight classes)")
    p.add_argument("--max-err", type=float, default=1.0, help="cubic-to-quadratic tolerance, font units (default: %(default)s)")
    p.add_argument("--method", choices=["work", "merge"], default="work", help="correspondence for incompatible glyphs")
    p.add_argument("--scheduler", metavar="ADDRESS", help="make the glyphs compatible on this Dask cluster "
                                                        "(the fonts must be readable there under the same paths)")
    p.add_argument("--workers", type=int, metavar="N", help="... or on a local Dask cluster of N processes")
    args = p.parse_args(argv)

    from tqdm import tqdm

    from vecblend.fonts.build import compatible_fonts

    def build(executor=None):
        return compatible_fonts(args.font_a, args.font_b, args.output, chars=args.chars, axis=args.axis,
                                values=tuple(args.values) if args.values else None, max_err=args.max_err,
                                method=args.method, executor=executor,
                                progress=lambda names: tqdm(names, desc="glyphs", unit="glyph", leave=False, disable=None))

    if args.scheduler is not None or args.workers is not None:
        from vecblend.batch.run import connect

        with connect(args.scheduler, args.workers) as client:
            r = build(client.get_executor())
    else:
        r = build()
    print(f"{len(r.changed)} glyphs made compatible, {r.kept} kept as they were")
    for name, probs in sorted(r.changed.items()):
        print(f"  {name}: {', '.join(sorted(set(probs)))}")
    for path in (*r.masters, r.designspace, r.variable):
        print(f"wrote {path}")
    structural = r.structural()
    other = {g: ps for g, ps in r.interpolatable.items() if g not in structural}
    print(f"interpolatable: {len(structural)} glyphs with structural problems, {len(other)} with others"
          + "".join(f"\n  {g}: {', '.join(ps)}" for g, ps in sorted(r.interpolatable.items())))
    for w in r.varlib:
        print(f"varLib: {w}")
    return 1 if structural or r.varlib else 0


if __name__ == "__main__":
    sys.exit(run(main))
