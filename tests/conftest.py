"""Shared fixtures: where the read-only corpus lives, and the project's own samples."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

# Property tests draw the same examples on every run, so that a run (CI's above all) is
# repeatable; VECBLEND_HYPOTHESIS=explore draws new ones each time, to look for failures
# (keep what they find as an @example beside the test).
settings.register_profile("repeatable", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("VECBLEND_HYPOTHESIS", "repeatable"))

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"
SAMPLES = ROOT / "svg_samples"
SHARED = Path(os.environ.get("VECBLEND_SHARED", ROOT.parent / "shared"))
# the fuzz harness is a libFuzzer script (python -m tests.fuzz.harness), not tests: the
# inputs it ever failed on run in test_fuzz.py
collect_ignore = ["fuzz"]


def shared_path(*parts: str) -> Path:
    """A path inside ../shared, or skip the test with the reason when it is absent."""
    p = SHARED.joinpath(*parts)
    if not p.exists():
        pytest.skip(f"{p} is not present (the shared corpus sits beside the checkout on developer machines and CI)")
    return p


def resvg_pixels(doc: str, size: int | None = None):
    """resvg's rendering of an SVG document over white (resvg-py, the reference renderer),
    ``(h, w, 3)`` ints; at ``size`` x ``size`` pixels, or the document's own size."""
    import io

    import numpy as np
    from PIL import Image

    resvg_py = pytest.importorskip("resvg_py")
    kw = {"width": size, "height": size} if size else {}
    png = bytes(resvg_py.svg_to_bytes(svg_string=doc, background="#ffffff", **kw))
    return np.array(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def differing(a, b, threshold: int = 64) -> float:
    """The share of pixels whose channels differ by more than ``threshold`` (the resvg suite's rule)."""
    import numpy as np

    return float((np.abs(np.asarray(a, dtype=int) - np.asarray(b, dtype=int)).max(-1) > threshold).mean())
