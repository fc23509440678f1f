#!/usr/bin/env python3
"""A weight ramp: text set at several blends of two master fonts, as PNG, SVG or PDF.

example:
  python fonts_demo/specimen.py /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf \\
      /usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf --text Hamburgefonstiv --steps 7 -o ramp.png

Glyphs whose masters are point-compatible blend point for point; the others (25 of the
94 ASCII glyphs for DejaVu Sans -> Bold) are made compatible by vecblend's correspondence.
Advance widths and kerning are interpolated too.
"""

from __future__ import annotations

import argparse
import sys
from typing import Sequence

from _common import run


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("font_a", metavar="FONT_A", help="the first master (TTF/OTF), t=0")
    p.add_argument("font_b", metavar="FONT_B", help="the second master, t=1")
    p.add_argument("--text", default="Hamburgefonstiv", help="the text of each row (default: %(default)s)")
    p.add_argument("--steps", type=int, default=7, help="rows from FONT_A to FONT_B inclusive (default: %(default)s)")
    p.add_argument("--size", type=float, default=72.0, help="pixels per em (default: %(default)s)")
    p.add_argument("--method", choices=["work", "merge"], default="work", help="correspondence for incompatible glyphs")
    p.add_argument("--no-labels", action="store_true", help="leave out the t labels")
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="specimen.png, .svg or .pdf")
    args = p.parse_args(argv)

    from tqdm import tqdm

    from vecblend.api import write_picture
    from vecblend.fonts.specimen import ramp

    d = ramp(args.font_a, args.font_b, args.text, args.steps, size=args.size, labels=not args.no_labels,
             method=args.method, progress=lambda ts: tqdm(ts, desc="rows", unit="row", leave=False, disable=None))
    write_picture(d, args.output, background="white")
    print(f"wrote {args.output}: {args.steps} rows of {args.text!r}")
    return 0


if __name__ == "__main__":
    sys.exit(run(main))
