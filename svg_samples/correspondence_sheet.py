#!/usr/bin/env python3
"""Getting the correspondence you want, as frame sheets: for each pair, the morph matched
where the drawings are drawn and by the search alone (top row: ``alignment="none",
symmetry="none"``), then as vecblend does it by default (bottom row: aligned first,
symmetry kept).

usage: python svg_samples/correspondence_sheet.py [-o correspondence-sheet.png] [--frames 6] [--size 120]
"""

from __future__ import annotations

import argparse
from pathlib import Path

HERE = Path(__file__).resolve().parent
PAIRS = [("heart.svg", "star.svg", "linear"), ("ring.svg", "square-in-square.svg", "linear"),
         ("bar_a.svg", "bar_b.svg", "linear")]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--output", default=str(HERE / "correspondence-sheet.png"))
    p.add_argument("--frames", type=int, default=6)
    p.add_argument("--size", type=int, default=120)
    args = p.parse_args(argv)

    import vecblend
    from faces_sheet import write_sheet  # beside this script

    n = args.frames
    rows = []
    for fa, fb, path in PAIRS:
        a, b = vecblend.read_svg(HERE / fa), vecblend.read_svg(HERE / fb)
        rows += [vecblend.morph(a, b, path=path, alignment="none", symmetry="none"), vecblend.morph(a, b, path=path)]
    write_sheet(rows, args.output, n, args.size)
    print(f"wrote {args.output}: {len(PAIRS)} pairs, before (upper row) and after (lower row), {n} frames")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
