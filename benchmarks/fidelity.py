"""SVG import and rendering fidelity on the resvg test suite, beside resvg-py and cairosvg.

usage: python benchmarks/fidelity.py [--cli]

A test passes when fewer than 1% of pixels differ by more than 64/255 from the reference
PNG, both composited over white (the suite's rule, as in ../shared/tools/fidelity.py).
``--cli`` renders through the ``vecblend render`` command (one process per file, as a user
runs it) instead of the Python API. Writes benchmarks/results/fidelity.md.
"""

from __future__ import annotations

import collections
import io
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from PIL import Image

from _common import need_shared, write_table


def flat(x: np.ndarray) -> np.ndarray:
    x = x.astype(float)
    a = x[..., 3:4] / 255
    return x[..., :3] * a + 255 * (1 - a)


def passes(png: bytes, ref: np.ndarray) -> bool:
    got = np.array(Image.open(io.BytesIO(png)).convert("RGBA"))
    return got.shape == ref.shape and float((np.abs(flat(got) - flat(ref)).max(-1) > 64).mean()) < 0.01


def render(kind: str, svg: str, w: int, h: int) -> bytes:
    if kind == "vecblend":
        import vecblend

        return vecblend.render_png(vecblend.read_svg(svg), width=w, height=h)
    if kind == "vecblend-cli":
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "o.png")
            subprocess.run(["vecblend", "render", svg, "-o", out, "--width", str(w), "--height", str(h)],
                           check=True, capture_output=True, timeout=60)
            return open(out, "rb").read()
    if kind == "resvg-py":
        import resvg_py

        return bytes(resvg_py.svg_to_bytes(svg_path=svg, width=w, height=h, skip_system_fonts=True))
    if kind == "cairosvg":
        import cairosvg

        return cairosvg.svg2png(url=svg, output_width=w, output_height=h)
    raise ValueError(kind)


def main() -> None:
    root = need_shared("corpus", "resvg")
    files = sorted(str(p) for p in root.rglob("*.svg"))
    engines = ["vecblend-cli" if "--cli" in sys.argv else "vecblend", "resvg-py", "cairosvg"]
    table: dict[str, dict[str, collections.Counter]] = collections.defaultdict(lambda: collections.defaultdict(collections.Counter))
    seconds = {}
    failures = []
    for eng in engines:
        try:
            render(eng, files[0], 10, 10)
        except ImportError:
            print(f"skipping {eng}: not installed")
            continue
        except Exception:
            pass
        t0 = time.perf_counter()
        for f in files:
            ref = np.array(Image.open(f[:-4] + ".png").convert("RGBA"))
            h, w = ref.shape[:2]
            area = "/".join(os.path.relpath(f, root).split("/")[:2])
            try:
                ok = passes(render(eng, f, w, h), ref)
            except Exception:
                ok = False
            table[area][eng]["pass" if ok else "fail"] += 1
            if not ok and eng.startswith("vecblend"):
                failures.append(os.path.relpath(f, root))
        seconds[eng] = time.perf_counter() - t0
    present = [e for e in engines if e in seconds]
    rows = []
    totals = collections.Counter()
    for area in sorted(table):
        row = [area]
        for e in present:
            c = table[area][e]
            row.append(f"{c['pass']}/{c['pass'] + c['fail']}")
            totals[e] += c["pass"]
        rows.append(row)
    n = len(files)
    rows.append(["**all**"] + [f"**{totals[e]}/{n} ({100 * totals[e] / n:.1f}%)**" for e in present])
    rows.append(["seconds"] + [f"{seconds[e]:.1f}" for e in present])
    write_table("fidelity", "Import and rendering fidelity on the resvg test suite", ["area"] + present, rows,
                ["vecblend failures: " + ", ".join(failures)])


if __name__ == "__main__":
    main()
