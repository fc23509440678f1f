#!/usr/bin/env python3
"""The worked example of a feature-driven morph: face_a.svg -> face_b.svg, plain (top row)
and with the features in faces.features.json (bottom row), as a frame sheet.

usage: python svg_samples/faces_sheet.py [-o faces-sheet.png] [--frames 6] [--size 160]
"""

from __future__ import annotations

import argparse
from pathlib import Path

HERE = Path(__file__).resolve().parent


def write_sheet(morphs, output, frames: int, size: int) -> None:
    """A PNG sheet: one row per morph, ``frames`` frames from t = 0 to 1, ``size`` px each."""
    import io

    import numpy as np
    from PIL import Image

    import vecblend
    from vecblend.io import atomic_write

    n, s = frames, size
    sheet = np.full((len(morphs) * s, n * s, 4), 255, dtype=np.uint8)
    for r, m in enumerate(morphs):
        for k, d in enumerate(m.frames(n)):
            sheet[r * s:(r + 1) * s, k * s:(k + 1) * s] = vecblend.render_array(d, s, s, background="white")
    buf = io.BytesIO()
    Image.fromarray(sheet).save(buf, format="PNG")
    atomic_write(output, buf.getvalue())


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--output", default=str(HERE / "faces-sheet.png"))
    p.add_argument("--frames", type=int, default=6)
    p.add_argument("--size", type=int, default=160)
    args = p.parse_args(argv)

    import vecblend

    a, b = vecblend.read_svg(HERE / "face_a.svg"), vecblend.read_svg(HERE / "face_b.svg")
    rows = [vecblend.morph(a, b), vecblend.morph(a, b, features=HERE / "faces.features.json")]
    n = args.frames
    write_sheet(rows, args.output, n, args.size)
    print(f"wrote {args.output}: plain morph (top), feature-driven (bottom), {n} frames")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
