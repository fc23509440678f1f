"""Least-work correspondence: time against size, fast against exhaustive start search, and
cold start.

usage: python benchmarks/correspond.py [--quick]

Contours are random star-shaped polygons (and, for the cost gap, sampled simple-icons
contours). Timings are warm (kernels compiled), best of 7 (3 for 2000 × 2000). The exhaustive start search is
measured directly up to 1000 × 1000. Cold start is the wall time of a fresh process
that imports vecblend and morphs two samples, with an empty numba cache (compiling) and
then with the cache filled, less the same process without the morph (best of 2 and of 5);
beside it, the floor numba itself sets: importing it and loading one cached kernel.
Writes benchmarks/results/correspond.md.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from _common import ROOT, SHARED, StealMeter, best, write_table


def poly(k: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    ang = np.sort(rng.uniform(0, 2 * np.pi, k))
    r = 1 + 0.3 * rng.uniform(-1, 1, k)
    return np.column_stack([r * np.cos(ang), r * np.sin(ang)])


FLOOR_MODULE = """
import numba, numpy as np

@numba.njit("float64(float64[::1])", cache=True)
def total(x):
    s = 0.0
    for v in x:
        s += v
    return s
"""


def cold_start() -> list[list[object]]:
    code = ("import vecblend;a=vecblend.read_svg('{s}/heart.svg');b=vecblend.read_svg('{s}/star.svg');"
            "vecblend.morph(a,b).at(0.5)").format(s=ROOT / "svg_samples")
    base = "import vecblend;a=vecblend.read_svg('{s}/heart.svg')".format(s=ROOT / "svg_samples")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "floor_kernel.py").write_text(FLOOR_MODULE)
        floor = f"import sys;sys.path.insert(0,{tmp!r});{base};import floor_kernel"

        def run(c: str, cache: str) -> float:
            env = dict(os.environ, NUMBA_CACHE_DIR=cache)
            t = time.perf_counter()
            subprocess.run([sys.executable, "-c", c], check=True, env=env)
            return time.perf_counter() - t

        caches = [tempfile.mkdtemp(dir=tmp) for _ in range(3)]
        t_base = min(run(base, caches[0]) for _ in range(3))
        # twice from an empty cache (the machine is noisy), then from the filled one
        t_cold = min(run(code, caches[0]), run(code, caches[1]))
        t_warm = min(run(code, caches[0]) for _ in range(5))
        run(floor, caches[2])
        t_floor = min(run(floor, caches[2]) for _ in range(5))
    rows.append(["first morph, empty numba cache (s)", f"{t_cold - t_base:.2f}", "target ≤ 5"])
    rows.append(["first morph, cache filled (s)", f"{t_warm - t_base:.2f}", "target ≤ 0.5"])
    rows.append(["numba floor: import + one cached kernel (s)", f"{t_floor - t_base:.2f}", "numba's own share"])
    return rows


def main() -> None:
    from vecblend import config
    from vecblend.correspondence import correspond
    from vecblend.correspondence.cyclic import search_exhaustive, search_fast
    from vecblend.correspondence.work import DEFAULT_PARAMS, prepare

    quick = "--quick" in sys.argv
    correspond(poly(8, 0), poly(9, 1))  # compile / load the kernels
    sizes = [(50, 50), (200, 300), (500, 500), (1000, 1000)] + ([] if quick else [(2000, 2000)])
    rows = []
    with StealMeter() as steal:
        for m, n in sizes:
            a, b = poly(m, m), poly(n, n + 1)
            reps = 3 if m * n > 10**6 else 7
            t_open = best(lambda a=a, b=b: correspond(a, b, closed=False), reps)
            t_fast = best(lambda a=a, b=b: correspond(a, b), reps)
            threshold, config.THREADED_ENTRIES = config.THREADED_ENTRIES, 10**18
            t_one = best(lambda a=a, b=b: correspond(a, b), reps)
            config.THREADED_ENTRIES = threshold
            if m <= (500 if quick else 1000):
                prep = prepare(a, b, True, DEFAULT_PARAMS)
                t0 = time.perf_counter()
                exact = search_exhaustive(prep)
                t_exh = time.perf_counter() - t0
                gap = search_fast(prep).cost / exact.cost - 1
                exh = f"{t_exh * 1e3:.0f}"
                ratio = f"{t_exh / t_fast:.0f}x ({t_exh / t_one:.0f}x)"
                gap_s = f"{gap:.2e}"
            else:
                exh, ratio, gap_s = "—", "—", "—"
            rows.append([f"{m}×{n}", f"{t_open * 1e3:.1f}", f"{t_fast * 1e3:.1f}", f"{t_one * 1e3:.1f}", exh, ratio,
                         gap_s])
    notes = ["Targets (issue 3): open 1000×1000 ≤ 40 ms; closed 1000×1000 fast ≤ 400 ms and ≥ 20× faster than "
             "exhaustive; closed 200×300 ≤ 10 ms. The exhaustive search and the speed-up are single-threaded; "
             "\"1 thread\" is the fast search with threads turned off (config.THREADED_ENTRIES).", steal.note()]
    # the fast search against the exhaustive one on real contours
    icons = SHARED / "corpus" / "simple-icons" / "icons"
    if icons.exists():
        import json

        import vecblend
        from vecblend.geometry.bezier import sample_contour

        pairs = json.load(open(SHARED / "corpus" / "simple-icons" / "pairs.json"))["single"][: 10 if quick else 260]
        worse, worse_unpruned, gaps = 0, 0, []
        for an, bn in pairs:
            ca = vecblend.read_svg(icons / an).shapes[0].contours[0]
            cb = vecblend.read_svg(icons / bn).shapes[0].contours[0]
            if not (ca.closed and cb.closed):
                continue
            prep = prepare(sample_contour(ca).points, sample_contour(cb).points, True, DEFAULT_PARAMS)
            e, f = search_exhaustive(prep).cost, search_fast(prep).cost
            gaps.append(f / e - 1)
            worse += f > e * (1 + 1e-12)
            worse_unpruned += search_fast(prep, prune=np.inf).cost > e * (1 + 1e-12)
        if gaps:
            notes.append(f"Fast against exhaustive on the {len(gaps)} closed pairs among the first {len(pairs)} icon "
                         f"pairs: worse in {worse} (without the start search's pruning: {worse_unpruned}), "
                         f"mean excess {np.mean(gaps):.2e}, worst {max(gaps):.2e}.")
    rows_cold = cold_start()
    write_table("correspond", "Least-work correspondence", ["m×n", "open (ms)", "closed fast (ms)",
                "closed fast, 1 thread (ms)", "closed exhaustive (ms)", "fast speed-up (1 thread)",
                "fast cost excess"], rows + [[""] * 7] + [[r[0], r[1], r[2], "", "", "", ""] for r in rows_cold], notes)


if __name__ == "__main__":
    main()
