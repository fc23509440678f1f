"""Blend quality on the simple-icons pairs, against flubber run under node in the same run,
with a gallery of the worst pairs.

usage: python benchmarks/blend_quality.py [--method work|merge] [--no-flubber] [--limit N]

Runs ../shared/tools/blend_quality.py (the outside measurement) for vecblend and, when node
and flubber@0.4.2 are available (``npm install flubber@0.4.2`` in a folder named by
FLUBBER_NODE_PATH, default ./node_modules), for flubber; writes the comparison to
benchmarks/results/blend_quality.md and frame strips of the worst pairs to
benchmarks/results/gallery/.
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

FIELDS = ("PAIRS_OK", "SELFX", "UNDER", "STALL", "ENDPOINT_FAIL", "ERRORS", "SETUP_MS_MED")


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


def gallery(per_pair: dict, method: str, count: int = 8) -> list[str]:
    from PIL import Image

    import vecblend

    icons = need_shared("corpus", "simple-icons", "icons")
    worst = sorted((v.get("bad_frames", 99), k) for k, v in per_pair.items())[::-1][:count]
    folder = RESULTS / "gallery"
    folder.mkdir(parents=True, exist_ok=True)
    names = []
    for bad, pid in worst:
        an, bn = pid.split(">")
        m = vecblend.morph(vecblend.read_svg(icons / an), vecblend.read_svg(icons / bn), method=method)
        strip = Image.new("RGB", (96 * 7, 96), "white")
        for k, t in enumerate((0, 0.2, 0.4, 0.5, 0.6, 0.8, 1)):
            png = vecblend.render_png(m.at(t), 96, 96, background="white")
            strip.paste(Image.open(io.BytesIO(png)).convert("RGB"), (96 * k, 0))
        name = f"{an[:-4]}--{bn[:-4]}.png"
        strip.save(folder / name)
        names.append(f"- `gallery/{name}`: {bad} defective frames of 9")
    return names


def main() -> None:
    method = sys.argv[sys.argv.index("--method") + 1] if "--method" in sys.argv else "work"
    extra = ["--method", method]
    if "--limit" in sys.argv:
        extra += ["--limit", sys.argv[sys.argv.index("--limit") + 1]]
    env = dict(os.environ)
    ours, per_pair, text = run_tool("vecblend", extra, env)
    rows = [["vecblend " + method] + [ours.get(k, "?") for k in FIELDS]]
    node_path = os.environ.get("FLUBBER_NODE_PATH", os.path.abspath("node_modules"))
    if "--no-flubber" not in sys.argv and os.path.isdir(os.path.join(node_path, "flubber")):
        theirs, _, _ = run_tool("flubber", extra[2:], dict(env, NODE_PATH=node_path))
        rows.append(["flubber 0.4.2"] + [theirs.get(k, "?") for k in FIELDS])
        ratio = float(ours["PAIRS_OK"]) / max(float(theirs["PAIRS_OK"]), 1e-9)
        rows.append(["vecblend / flubber"] + [f"{ratio:.2f}x"] + [""] * (len(FIELDS) - 1))
    notes = ["PAIRS_OK, SELFX (frames with new knots), UNDER (underweight frames) in %; "
             "targets (issue 4): PAIRS_OK ≥ 3× flubber (≥ 55%), SELFX below flubber, UNDER ≤ a third of "
             "flubber's, no pair rejected, median setup below flubber's.", "", "Per set (vecblend):", "",
             "```", *text.strip().splitlines(), "```", "", "Worst pairs:", *gallery(per_pair, method)]
    write_table(f"blend_quality_{method}", f"Blend quality on simple-icons pairs ({method})",
                ["engine", *FIELDS], rows, notes)


if __name__ == "__main__":
    main()
