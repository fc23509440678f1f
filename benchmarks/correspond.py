"""Least-work correspondence: time against size, fast against exhaustive start search, and
cold start.

usage: python benchmarks/correspond.py [--quick]

Contours are random star-shaped polygons (and, for the cost gap, sampled simple-icons
contours). Timings are warm (kernels compiled), best of 3. The exhaustive start search is
measured directly up to 1000 × 1000. Cold start is the wall time of a fresh process
that imports vecblend and morphs two samples, with an empty numba cache (compiling) and
then with the cache filled, less the same process without the morph.
Writes benchmarks/results/correspond.md.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time

import numpy as np

from _common import ROOT, SHARED, write_table


def poly(k: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    ang = np.sort(rng.uniform(0, 2 * np.pi, k))
    r = 1 + 0.3 * rng.uniform(-1, 1, k)
    return np.column_stack([r * np.cos(ang), r * np.sin(ang)])


def best(fn, reps: int = 3) -> float:
    out = []
    for _ in range(reps):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return min(out)


def cold_start() -> list[list[object]]:
    code = ("import vecblend;a=vecblend.read_svg('{s}/heart.svg');b=vecblend.read_svg('{s}/star.svg');"
            "vecblend.morph(a,b).at(0.5)").format(s=ROOT / "svg_samples")
    base = "import vecblend;a=vecblend.read_svg('{s}/heart.svg')".format(s=ROOT / "svg_samples")
    rows = []
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)

        def run(c: str) -> float:
            t = time.perf_counter()
            subprocess.run([sys.executable, "-c", c], check=True, env=env)
            return time.perf_counter() - t

        t_base = min(run(base) for _ in range(2))
        t_cold = run(code)
        t_warm = min(run(code) for _ in range(3))
    rows.append(["first morph, empty numba cache (s)", f"{t_cold - t_base:.2f}", "≤ 5"])
    rows.append(["first morph, cache filled (s)", f"{t_warm - t_base:.2f}", "≤ 0.5"])
    return rows


def main() -> None:
    from vecblend.correspondence import correspond
    from vecblend.correspondence.cyclic import search_exhaustive, search_fast
    from vecblend.correspondence.work import DEFAULT_PARAMS, prepare

    quick = "--quick" in sys.argv
    correspond(poly(8, 0), poly(9, 1))  # compile / load the kernels
    sizes = [(50, 50), (200, 300), (500, 500), (1000, 1000)] + ([] if quick else [(2000, 2000)])
    rows = []
    for m, n in sizes:
        a, b = poly(m, m), poly(n, n + 1)
        t_open = best(lambda: correspond(a, b, closed=False))
        t_fast = best(lambda: correspond(a, b))
        if m <= (500 if quick else 1000):
            prep = prepare(a, b, True, DEFAULT_PARAMS)
            t0 = time.perf_counter()
            exact = search_exhaustive(prep)
            t_exh = time.perf_counter() - t0
            gap = search_fast(prep).cost / exact.cost - 1
            exh = f"{t_exh * 1e3:.0f}"
            ratio = f"{t_exh / t_fast:.0f}x"
            gap_s = f"{gap:.2e}"
        else:
            exh, ratio, gap_s = "—", "—", "—"
        rows.append([f"{m}×{n}", f"{t_open * 1e3:.1f}", f"{t_fast * 1e3:.1f}", exh, ratio, gap_s])
    notes = ["Targets (issue 3): open 1000×1000 ≤ 40 ms; closed 1000×1000 fast ≤ 400 ms and ≥ 20× faster than "
             "exhaustive; closed 200×300 ≤ 10 ms."]
    # the fast search against the exhaustive one on real contours
    icons = SHARED / "corpus" / "simple-icons" / "icons"
    if icons.exists():
        import json

        import vecblend
        from vecblend.geometry.bezier import sample_contour

        pairs = json.load(open(SHARED / "corpus" / "simple-icons" / "pairs.json"))["single"][: 10 if quick else 40]
        worse, gaps = 0, []
        for an, bn in pairs:
            ca = vecblend.read_svg(icons / an).shapes[0].contours[0]
            cb = vecblend.read_svg(icons / bn).shapes[0].contours[0]
            if not (ca.closed and cb.closed):
                continue
            prep = prepare(sample_contour(ca).points, sample_contour(cb).points, True, DEFAULT_PARAMS)
            e, f = search_exhaustive(prep).cost, search_fast(prep).cost
            gaps.append(f / e - 1)
            worse += f > e * (1 + 1e-12)
        if gaps:
            notes.append(f"Fast against exhaustive on {len(gaps)} sampled icon contour pairs: worse in {worse}, "
                         f"mean excess {np.mean(gaps):.2e}, worst {max(gaps):.2e}.")
    rows_cold = cold_start()
    write_table("correspond", "Least-work correspondence", ["m×n", "open (ms)", "closed fast (ms)",
                "closed exhaustive (ms)", "fast speed-up", "fast cost excess"], rows + [["", "", "", "", "", ""]]
                + [[r[0], r[1], "target " + r[2], "", "", ""] for r in rows_cold], notes)


if __name__ == "__main__":
    main()
