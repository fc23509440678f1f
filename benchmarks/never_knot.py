"""What the guaranteed paths cost: mesh building, mesh sizes, frames, and the mesh kernels'
cold start, on the simple-icons pairs, beside the straight-line path in the same run.

usage: python benchmarks/never_knot.py [--limit N]

Per pair (both sets of ../shared/corpus/simple-icons/pairs.json): ``morph()`` with
``path="embedded"`` and with ``path="linear"`` (the difference is the mesh: flattening,
compatible triangulation, simplification, weights), one frame of each at t = 0.37, the
mesh's vertices (and, for the record, the overlay's Steiner vertices before
simplification). The kernels' cold start is timed in a fresh process with an empty numba
cache folder. Writes benchmarks/results/never_knot.md.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile

from _common import best, need_shared, write_table


def main() -> None:
    import json

    import vecblend
    import vecblend.mesh.compatible as compatible

    limit = int(sys.argv[sys.argv.index("--limit") + 1]) if "--limit" in sys.argv else 0
    icons = need_shared("corpus", "simple-icons", "icons")
    pairs = json.loads(need_shared("corpus", "simple-icons", "pairs.json").read_text())
    steiner: list[int] = []
    overlay = compatible.overlay

    def counting(n, ta, tb):  # the overlay's size, before simplification
        out = overlay(n, ta, tb)
        steiner.append(len(out[1]))
        return out

    compatible.overlay = counting
    rows = []
    first = pairs[next(iter(pairs))][0]
    vecblend.morph(vecblend.read_svg(icons / first[0]), vecblend.read_svg(icons / first[1]), path="embedded")  # warm
    for name, plist in pairs.items():
        setup_e, setup_l, frame_e, frame_l, verts, meshed = [], [], [], [], [], 0
        for an, bn in plist[:limit or None]:
            a, b = vecblend.read_svg(icons / an), vecblend.read_svg(icons / bn)
            m = vecblend.morph(a, b, path="embedded")
            if not m.meshes:
                continue
            meshed += 1
            verts.append(sum(len(x.a) for x in m.meshes))
            setup_e.append(best(lambda a=a, b=b: vecblend.morph(a, b, path="embedded"), 1) * 1e3)
            setup_l.append(best(lambda a=a, b=b: vecblend.morph(a, b, path="linear")) * 1e3)
            lin = vecblend.morph(a, b, path="linear")
            frame_e.append(best(lambda m=m: m.at(0.37)) * 1e3)
            frame_l.append(best(lambda lin=lin: lin.at(0.37)) * 1e3)
        med = statistics.median
        rows.append([name, f"{meshed}/{len(plist[:limit or None])}", f"{med(setup_e):.1f}", f"{med(setup_l):.2f}",
                     f"{med(setup_e) - med(setup_l):.1f}", f"{max(setup_e):.0f}", f"{med(frame_e):.2f}",
                     f"{med(frame_l):.3f}", f"{med(verts):.0f}", f"{max(verts)}"])
    compatible.overlay = overlay
    with tempfile.TemporaryDirectory() as cache:
        samples = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "svg_samples")
        code = ("import time; t0 = time.perf_counter(); import vecblend; "
                f"a = vecblend.read_svg({os.path.join(samples, 'heart.svg')!r}); "
                f"b = vecblend.read_svg({os.path.join(samples, 'star.svg')!r}); "
                "vecblend.morph(a, b, path='embedded').at(0.37); print(time.perf_counter() - t0)")
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        cold = float(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                                    check=True).stdout)
        warm = float(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                                    check=True).stdout)
    notes = [
        "Per set, over the pairs that got at least one mesh with `path=\"embedded\"`: `morph()` median with the "
        "embedded path and with the linear path (same pair, same run; the difference is the mesh), the slowest, "
        "one frame at t = 0.37 (embedded: two sparse solves per group, the reference and the embedding, then the "
        "guarded steps towards the reference; linear: the fused lerp), and the meshes' vertices after simplification.",
        f"The overlay's Steiner vertices before simplification: median {statistics.median(steiner):.0f}, "
        f"largest {max(steiner)} (over {len(steiner)} faces).",
        f"A first embedded frame (heart -> star, `path='embedded'`) in a fresh process: {cold:.2f} s with an empty "
        f"numba cache (compiling every kernel it uses, the correspondence's too), {warm:.2f} s with it filled "
        "(imports included).",
        "Targets (issue 13): mesh ≤ 50 ms median per icon pair, a guaranteed frame ≤ 3 ms.",
    ]
    write_table("never_knot", "The guaranteed path's cost on simple-icons pairs",
                ["set", "meshed pairs", "setup embedded ms", "setup linear ms", "mesh ms", "slowest ms",
                 "frame embedded ms", "frame linear ms", "mesh vertices", "largest"], rows, notes)


if __name__ == "__main__":
    main()
