"""Import and rendering fidelity on the resvg test suite (../shared/corpus/resvg).

The pass rule is the suite's: fewer than 1% of pixels differ by more than 64/255 from the
reference PNG, both composited over white. The target is 95% through `vecblend render`;
benchmarks/fidelity.py writes the per-area table with resvg-py and cairosvg beside it.
"""

from __future__ import annotations

import io
import warnings

import numpy as np
from PIL import Image

from vecblend import VecblendError, VecblendWarning, read_svg, render_png

from .conftest import shared_path

# Cases where we knowingly differ from the reference PNG, and why.
EXPECTED_FAILURES = {
    "shapes/rect/rem-values.svg": "we implement CSS rem units, as browsers do; the reference predates them",
    "painting/fill/rgba-0-127-0-50percent.svg": "we implement CSS 4 percentage alpha, as browsers do; the reference "
                                                "predates it",
}


def _score(got: np.ndarray, ref: np.ndarray) -> float:
    def flat(x):
        x = x.astype(float)
        a = x[..., 3:4] / 255
        return x[..., :3] * a + 255 * (1 - a)

    if got.shape != ref.shape:
        return 1.0
    return float((np.abs(flat(got) - flat(ref)).max(-1) > 64).mean())


def run_suite(root) -> dict[str, bool]:
    results = {}
    for svg in sorted(root.rglob("*.svg")):
        ref = np.array(Image.open(svg.with_suffix(".png")).convert("RGBA"))
        h, w = ref.shape[:2]
        try:
            with warnings.catch_warnings():  # the suite has elements we skip with a warning
                warnings.simplefilter("ignore", VecblendWarning)
                drawing = read_svg(svg)
            got = np.array(Image.open(io.BytesIO(render_png(drawing, w, h))).convert("RGBA"))
            ok = _score(got, ref) < 0.01
        except VecblendError:
            ok = False
        results[str(svg.relative_to(root))] = ok
    return results


def test_resvg_suite_pass_rate() -> None:
    root = shared_path("corpus", "resvg")
    results = run_suite(root)
    assert len(results) > 300
    rate = sum(results.values()) / len(results)
    unexpected = sorted(k for k, ok in results.items() if not ok and k not in EXPECTED_FAILURES)
    fixed = sorted(k for k in EXPECTED_FAILURES if results.get(k))
    assert rate >= 0.95, f"pass rate {rate:.1%}; failing: {unexpected}"
    assert not unexpected, f"new failures: {unexpected}"
    assert not fixed, f"now passing, remove from EXPECTED_FAILURES: {fixed}"
