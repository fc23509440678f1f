"""Parsing and rendering speed, and the cold start of ``vecblend render``.

usage: python benchmarks/foundation.py [--icons N]

* parse time of the simple-icons corpus (3,470 files) with ``vecblend.read_svg``, beside
  svgelements' parser on the same files in the same run (the baseline);
* render throughput at 512 px: ``vecblend.render_array`` against raw skia drawing the same
  paths and paints, built once and replayed onto a fresh surface;
* cold start: wall time of ``vecblend render`` in a fresh process, and whether it imports
  numba (it must not).
Writes benchmarks/results/foundation.md.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path

from _common import ROOT, need_shared, prebuild, raw_skia_pass, write_table


def timed(fn, *args) -> float:
    t = time.perf_counter()
    fn(*args)
    return time.perf_counter() - t


def main() -> None:
    import vecblend

    icons = sorted(need_shared("corpus", "simple-icons", "icons").glob("*.svg"))
    if "--icons" in sys.argv:
        icons = icons[: int(sys.argv[sys.argv.index("--icons") + 1])]
    rows = []
    # --- parsing
    t_ours = timed(lambda: [vecblend.read_svg(p) for p in icons])
    try:
        import svgelements as se

        t_se = timed(lambda: [list(se.SVG.parse(str(p)).elements()) for p in icons])
    except ImportError:
        t_se = float("nan")
    rows.append(["parse all icons (s)", f"{t_ours:.2f}", f"{t_se:.2f} (svgelements)", f"{t_se / t_ours:.2f}x"])
    rows.append(["parse per icon (ms)", f"{1e3 * t_ours / len(icons):.2f}", f"{1e3 * t_se / len(icons):.2f}", ""])
    # --- rendering at 512 px
    drawings = [vecblend.read_svg(p) for p in icons[:300]] + [vecblend.read_svg(p) for p in sorted((ROOT / "svg_samples").glob("*.svg"))]
    prebuilt = prebuild(drawings)

    def raw_once() -> None:
        raw_skia_pass(prebuilt)

    def ours_once(premultiplied: bool) -> None:
        for d in drawings:
            vecblend.render_array(d, 512, 512, premultiplied=premultiplied)

    raw_once(), ours_once(True)  # warm
    raw = min(timed(raw_once) for _ in range(3))
    ours_pm = min(timed(ours_once, True) for _ in range(3))
    ours = min(timed(ours_once, False) for _ in range(3))
    n = len(drawings)
    rows.append(["render 512 px, premultiplied (frames/s)", f"{n / ours_pm:.0f}", f"{n / raw:.0f} (raw skia)",
                 f"{raw / ours_pm:.0%} of raw"])
    rows.append(["render 512 px, straight alpha (frames/s)", f"{n / ours:.0f}", f"{n / raw:.0f} (raw skia)",
                 f"{raw / ours:.0%} of raw"])
    # --- cold start
    sample = ROOT / "svg_samples" / "star.svg"
    out = Path("/tmp/vecblend-bench-star.png")
    colds = []
    for _ in range(5):
        t = time.perf_counter()
        subprocess.run(["vecblend", "render", str(sample), "-o", str(out), "--width", "512"], check=True)
        colds.append(time.perf_counter() - t)
    t_py = min(timed(subprocess.run, [sys.executable, "-c", "pass"]) for _ in range(3))
    probe = subprocess.run(
        [sys.executable, "-c", "import sys, vecblend.cli as c; c.main(['render', sys.argv[1], '-o', sys.argv[2]]);"
         " print('numba' in sys.modules)", str(sample), str(out)], capture_output=True, text=True, check=True)
    rows.append(["`vecblend render` cold start (s)", f"{statistics.median(colds):.2f}", f"{t_py:.2f} (bare python)", ""])
    rows.append(["imports numba", probe.stdout.strip(), "", ""])
    write_table("foundation", "Parsing, rendering and cold start", ["measure", "vecblend", "baseline", "ratio"], rows,
                [f"{len(icons)} icons parsed; {n} drawings rendered per pass (best of 3 passes)."])


if __name__ == "__main__":
    main()
