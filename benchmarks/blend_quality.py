"""Blend quality on the simple-icons pairs for every vertex path, against flubber run under
node in the same run, with a gallery of the worst pairs before and after.

usage: python benchmarks/blend_quality.py [--method work|merge] [--paths P,Q,...] [--no-flubber] [--limit N]

Runs ../shared/tools/blend_quality.py (the outside measurement) for vecblend once per vertex
path (default: linear, intrinsic, rigid, embedded, auto) and, when node and flubber@0.4.2
are available (``npm install flubber@0.4.2`` in a folder named by FLUBBER_NODE_PATH, default
./node_modules), for flubber; writes one table to
benchmarks/results/blend_quality_<method>.md and frame strips of the pairs worst under the
first path, drawn with the first and the last path, to benchmarks/results/gallery/.
"""

from __future__ import annotations

import io
import json
import os
import re
import subprocess
import sys
import tempfile

from _common import RESULTS, need_shared, write_table

FIELDS = ("PAIRS_OK", "SELFX", "UNDER", "STALL", "JUMPS", "ENDPOINT_FAIL", "ERRORS", "SETUP_MS_MED")
PATHS = ("linear", "intrinsic", "rigid", "embedded", "auto")


def run_tool(engine: str, extra: list[str], env: dict) -> tuple[dict, dict, str]:
    tool = need_shared("tools", "blend_quality.py")
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "r.json")
        r = subprocess.run([sys.executable, str(tool), engine, "--json", out, *extra], capture_output=True, text=True,
                           env=env, check=True)
        per_pair = json.load(open(out))
    last = r.stdout.strip().splitlines()[-1]
    summary = {k: v for k, v in re.findall(r"([A-Z_]+) ([-\d.]+)%?", last)}
    return summary, per_pair, r.stdout


def gallery(per_pair: dict, method: str, paths: tuple[str, str], count: int = 8) -> list[str]:
    from PIL import Image

    import vecblend

    icons = need_shared("corpus", "simple-icons", "icons")
    worst = sorted((v.get("bad_frames", 99), k) for k, v in per_pair.items())[::-1][:count]
    folder = RESULTS / "gallery"
    folder.mkdir(parents=True, exist_ok=True)
    names = []
    for bad, pid in worst:
        an, bn = pid.split(">")
        a, b = vecblend.read_svg(icons / an), vecblend.read_svg(icons / bn)
        strip = Image.new("RGB", (96 * 7, 96 * len(paths)), "white")
        for row, path in enumerate(paths):  # before (top) and after (bottom)
            m = vecblend.morph(a, b, method=method, path=path)
            for k, t in enumerate((0, 0.2, 0.4, 0.5, 0.6, 0.8, 1)):
                png = vecblend.render_png(m.at(t), 96, 96, background="white")
                strip.paste(Image.open(io.BytesIO(png)).convert("RGB"), (96 * k, 96 * row))
        name = f"{an[:-4]}--{bn[:-4]}.png"
        strip.save(folder / name)
        names.append(f"- `gallery/{name}`: {bad} defective frames of 9 with {paths[0]} (top), {paths[1]} below")
    return names


def main() -> None:
    method = sys.argv[sys.argv.index("--method") + 1] if "--method" in sys.argv else "work"
    paths = tuple(sys.argv[sys.argv.index("--paths") + 1].split(",")) if "--paths" in sys.argv else PATHS
    extra = ["--method", method]
    if "--limit" in sys.argv:
        extra += ["--limit", sys.argv[sys.argv.index("--limit") + 1]]
    env = dict(os.environ)
    rows, texts, pairs = [], [], {}
    for path in paths:
        ours, per_pair, text = run_tool("vecblend", extra + ["--path", path], env)
        rows.append([f"vecblend {method}, {path}"] + [ours.get(k, "?") for k in FIELDS])
        texts += [f"{path}:", *text.strip().splitlines()]
        pairs[path] = per_pair
    node_path = os.environ.get("FLUBBER_NODE_PATH", os.path.abspath("node_modules"))
    if "--no-flubber" not in sys.argv and os.path.isdir(os.path.join(node_path, "flubber")):
        theirs, _, _ = run_tool("flubber", extra[2:], dict(env, NODE_PATH=node_path))
        rows.append(["flubber 0.4.2"] + [theirs.get(k, "?") for k in FIELDS])
    notes = ["PAIRS_OK (pairs with no bad frame), SELFX (frames with new knots), UNDER (underweight "
             "frames) in %; JUMPS: steps between frames bunched at one moment; SETUP_MS_MED: median "
             "`morph()` in ms. Targets (issue 13): embedded SELFX 0.0%, UNDER ≤ 3%, clean ≥ 90%; "
             "auto clean ≥ 85%, SELFX ≤ 5%, UNDER ≤ 3%, setup no worse than flubber's.", "",
             "Per set:", "", "```", *texts, "```", "", "Worst pairs:",
             *gallery(pairs[paths[0]], method, (paths[0], paths[-1]))]
    write_table(f"blend_quality_{method}", f"Blend quality on simple-icons pairs ({method}), per vertex path",
                ["engine", *FIELDS], rows, notes)


if __name__ == "__main__":
    main()
