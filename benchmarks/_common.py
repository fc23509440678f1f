"""Helpers shared by the benchmark scripts: where the shared corpus is, and writing tables."""

from __future__ import annotations

import datetime
import os
import platform
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SHARED = Path(os.environ.get("VECBLEND_SHARED", ROOT.parent / "shared"))
RESULTS = ROOT / "benchmarks" / "results"


def timed(f) -> float:
    """Seconds one call of ``f()`` takes."""
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def best(f, n: int = 3) -> float:
    """The fastest of ``n`` calls of ``f()``, in seconds (these machines are noisy)."""
    return min(timed(f) for _ in range(n))


def need_shared(*parts: str) -> Path:
    p = SHARED.joinpath(*parts)
    if not p.exists():
        sys.exit(f"{p} is not present: the shared corpus sits beside the checkout (set VECBLEND_SHARED)")
    return p


def write_table(name: str, title: str, header: list[str], rows: list[list[object]], notes: list[str] = ()) -> Path:
    """Write a Markdown results table to benchmarks/results/NAME.md and print it."""
    RESULTS.mkdir(parents=True, exist_ok=True)
    lines = [f"# {title}", "", f"Measured {datetime.date.today()} on {platform.machine()}, "
             f"{os.cpu_count()} cores, Python {platform.python_version()}.", ""]
    lines.append("| " + " | ".join(header) + " |")
    lines.append("|" + "---|" * len(header))
    for r in rows:
        lines.append("| " + " | ".join(str(v) for v in r) + " |")
    if notes:
        lines.append("")
        lines.extend(notes)
    text = "\n".join(lines) + "\n"
    path = RESULTS / f"{name}.md"
    path.write_text(text)
    print(text)
    return path


class StealMeter:
    """The share of CPU time the hypervisor took from this virtual machine ("steal" in
    /proc/stat) between start and stop: these machines share their cores, and threaded
    timings suffer first. None where /proc/stat is absent."""

    @staticmethod
    def _read() -> list[int] | None:
        try:
            return [int(v) for v in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
        except (OSError, ValueError):
            return None

    def __enter__(self) -> StealMeter:
        self.start, self.share = self._read(), None
        return self

    def __exit__(self, *exc: object) -> None:
        end = self._read()
        if self.start and end and len(end) > 7:
            delta = [b - a for a, b in zip(self.start, end)]
            self.share = delta[7] / max(1, sum(delta[:8]))

    def note(self) -> str:
        if self.share is None:
            return "CPU steal during the run: not measured."
        return f"CPU steal during the run (time the host took from this VM's cores): {100 * self.share:.0f}%."


def prebuild(drawings, size: int = 512) -> list:
    """Each drawing's skia draws (paths, paints, layers) built ahead of time, for a raw
    skia baseline that pays only for drawing."""
    import skia

    from vecblend.render import raster
    from vecblend.svg.values import viewbox_transform

    out = []
    for d in drawings:
        a, b, c, dd, e, f = viewbox_transform(d.view_box, 0, 0, size, size, d.preserve_aspect_ratio)
        out.append((skia.Matrix.MakeAll(a, c, e, b, dd, f, 0, 0, 1), [raster.shape_ops(s) for s in d.shapes]))
    return out


def raw_skia_pass(prebuilt: list, size: int = 512) -> None:
    """The fastest plain skia: replay prebuilt draws onto fresh numpy-backed surfaces."""
    import numpy as np
    import skia

    from vecblend.render.raster import replay

    for m, shapes in prebuilt:
        px = np.zeros((size, size, 4), dtype=np.uint8)
        surf = skia.Surface(px, colorType=skia.ColorType.kRGBA_8888_ColorType, alphaType=skia.AlphaType.kPremul_AlphaType)
        canvas = surf.getCanvas()
        canvas.clear(skia.ColorTRANSPARENT)
        canvas.concat(m)
        for layer, ops in shapes:
            replay(canvas, layer, ops)
        del surf
