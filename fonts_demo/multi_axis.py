#!/usr/bin/env python3
"""Weight x width from four masters, as a grid image (PNG, SVG or PDF).

example (DejaVu's four: Sans, Sans Bold, Sans Condensed, Sans Condensed Bold):
  python fonts_demo/multi_axis.py --text Ag --weights 5 --widths 4 -o grid.png

The masters sit at the corners of a normalised design space: REGULAR at the default,
BOLD at wght=1, CONDENSED at wdth=-1, CONDENSED_BOLD at both. Each glyph's four masters
are made point-compatible together (compatible ones stay point for point what they were)
and every cell is fontTools' VariationModel blend of them, advances and kerning included.
"""

from __future__ import annotations

import argparse
import sys
from typing import Sequence

from _common import run

DEJAVU = "/usr/share/fonts/truetype/dejavu/"


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--regular", default=DEJAVU + "DejaVuSans.ttf", help="default master (default: %(default)s)")
    p.add_argument("--bold", default=DEJAVU + "DejaVuSans-Bold.ttf", help="wght=1 master (default: %(default)s)")
    p.add_argument("--condensed", default=DEJAVU + "DejaVuSansCondensed.ttf", help="wdth=-1 master (default: %(default)s)")
    p.add_argument("--condensed-bold", default=DEJAVU + "DejaVuSansCondensed-Bold.ttf",
                   help="wght=1, wdth=-1 master (default: %(default)s)")
    p.add_argument("--text", default="Ag", help="the text of each cell (default: %(default)s)")
    p.add_argument("--weights", type=int, default=5, help="rows, regular to bold (default: %(default)s)")
    p.add_argument("--widths", type=int, default=4, help="columns, condensed to normal (default: %(default)s)")
    p.add_argument("--size", type=float, default=72.0, help="pixels per em (default: %(default)s)")
    p.add_argument("--no-labels", action="store_true", help="leave out the axis labels")
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="grid.png, .svg or .pdf")
    args = p.parse_args(argv)
    if args.weights < 1 or args.widths < 1:
        raise ValueError("--weights and --widths must be at least 1")

    from tqdm import tqdm

    from vecblend.api import write_picture
    from vecblend.fonts.specimen import grid

    def steps(n: int, lo: float, hi: float) -> list[float]:
        return [lo] if n == 1 else [lo + (hi - lo) * k / (n - 1) for k in range(n)]

    d = grid([args.regular, args.bold, args.condensed, args.condensed_bold],
             [{}, {"wght": 1.0}, {"wdth": -1.0}, {"wght": 1.0, "wdth": -1.0}], args.text,
             rows=[{"wght": w} for w in steps(args.weights, 0.0, 1.0)],
             columns=[{"wdth": w} for w in steps(args.widths, -1.0, 0.0)],
             size=args.size, labels=not args.no_labels,
             progress=lambda rs: tqdm(rs, desc="rows", unit="row", leave=False, disable=None))
    write_picture(d, args.output, background="white")
    print(f"wrote {args.output}: {args.weights} weights x {args.widths} widths of {args.text!r}")
    return 0


if __name__ == "__main__":
    sys.exit(run(main))
