"""The morph's behaviour against frames saved before the morph plan replaced the old code
(``tests/golden_frames.py`` lists the cases and rewrites the file): every frame, every
compatible-shapes rebuild and every font master transfer must come out the same."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from vecblend.model import Drawing
from vecblend.testing import assert_drawings_equal

from . import golden_frames

ATOL = 1e-9


@pytest.fixture(scope="module")
def saved() -> dict:
    if not golden_frames.GOLDEN.exists():
        pytest.fail(f"{golden_frames.GOLDEN} is missing: run python tests/golden_frames.py")
    return pickle.loads(golden_frames.GOLDEN.read_bytes())


@pytest.fixture(scope="module")
def now() -> dict:
    return golden_frames.snapshot()


def _shapes(shapes: tuple) -> Drawing:
    return Drawing(tuple(shapes), width=1, height=1)


def test_every_case_is_kept(saved: dict, now: dict) -> None:
    assert sorted(saved) == sorted(now)


@pytest.mark.parametrize("name", [n for n, _ in golden_frames.cases()] + [n for n, _ in golden_frames.font_cases()])
def test_frames_unchanged(name: str, saved: dict, now: dict) -> None:
    old, new = saved[name], now[name]
    assert len(old["frames"]) == len(new["frames"])
    for t, x, y in zip(golden_frames.TIMES, old["frames"], new["frames"]):
        try:
            # the canvas within rounding: equal ends no longer pick up float noise in between
            assert_drawings_equal(y, x, atol=ATOL, check_size=False)
            assert y.preserve_aspect_ratio == x.preserve_aspect_ratio
            assert np.allclose((y.width, y.height, *y.view_box), (x.width, x.height, *x.view_box), rtol=1e-12, atol=0)
        except AssertionError as e:
            raise AssertionError(f"{name} at t={t}: {e}") from None
    for side in (0, 1):
        assert_drawings_equal(_shapes(new["compatible"][side]), _shapes(old["compatible"][side]), atol=ATOL)
    for x, y in zip(old.get("masters", ()), new.get("masters", ())):
        assert_drawings_equal(y, x, atol=ATOL)


def test_gradients_compare_within_rounding_and_no_further() -> None:
    """The golden frames' gradients are compared field by field: colours within a step of
    8 bits (the last bits of an OKLab conversion differ between builds of libm), offsets
    within the tolerance; a real change still fails."""
    import dataclasses

    from vecblend.model import Color, Contour, GradientStop, LinearGradient, Paint, Shape

    def drawing(r: float, offset: float) -> Drawing:
        grad = LinearGradient(0.0, 0.0, 0.0, 1.0, (GradientStop(0.0, Color(r, 0.3, 0.2, 1.0)),
                                                   GradientStop(offset, Color(0.9, 0.2, 0.1, 1.0))))
        sq = Contour.polygon([(0, 0), (1, 0), (1, 1), (0, 1)])
        return _shapes((Shape((sq,), dataclasses.replace(Paint(), fill=grad)),))

    assert_drawings_equal(drawing(0.9301417506571227, 1.0), drawing(0.930141750657123, 1.0), atol=ATOL)
    for changed in (drawing(0.95, 1.0), drawing(0.9301417506571227, 0.9)):
        with pytest.raises(AssertionError, match="fill"):
            assert_drawings_equal(changed, drawing(0.9301417506571227, 1.0), atol=ATOL)
