"""Rendering: our samples against the resvg reference renderer and against golden PNGs,
plus the exact pixel behaviour of viewBox mapping, fill rules, layers and strokes."""

from __future__ import annotations

import io
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from vecblend import parse_svg, read_svg, render_array, render_png
from vecblend.testing import assert_images_similar

from .conftest import DATA, SAMPLES

GOLDEN = DATA / "golden"
REGENERATE = os.environ.get("VECBLEND_REGENERATE") == "1"
NS = 'xmlns="http://www.w3.org/2000/svg"'
SAMPLE_NAMES = sorted(p.stem for p in SAMPLES.glob("*.svg"))


def resvg(path, w: int, h: int) -> np.ndarray:
    resvg_py = pytest.importorskip("resvg_py", reason="resvg-py is the reference renderer (pip install .[test])")
    png = bytes(resvg_py.svg_to_bytes(svg_path=str(path), width=w, height=h, skip_system_fonts=True))
    return np.array(Image.open(io.BytesIO(png)).convert("RGBA"))


@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_samples_match_resvg(name: str) -> None:
    path = SAMPLES / f"{name}.svg"
    ours = render_array(read_svg(path), 256, 256)
    assert_images_similar(ours, resvg(path, 256, 256))


@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_samples_match_golden(name: str) -> None:
    golden = GOLDEN / f"{name}.png"
    ours = render_png(read_svg(SAMPLES / f"{name}.svg"), 128, 128)
    if REGENERATE or not golden.exists():
        if not REGENERATE:
            pytest.fail(f"{golden} is missing: run with VECBLEND_REGENERATE=1 to write it")
        golden.parent.mkdir(parents=True, exist_ok=True)
        golden.write_bytes(ours)
    a = np.array(Image.open(io.BytesIO(ours)).convert("RGBA"))
    b = np.array(Image.open(golden).convert("RGBA"))
    assert_images_similar(a, b, threshold=16, max_fraction=0.002)


def px(doc: str, w: int = 10, h: int = 10) -> np.ndarray:
    return render_array(parse_svg(doc), w, h)


def test_viewbox_meet_centres() -> None:
    a = px(f'<svg {NS} viewBox="0 0 10 10"><rect width="10" height="10" fill="red"/></svg>', 20, 10)
    assert a[5, 2, 3] == 0 and a[5, 10].tolist() == [255, 0, 0, 255] and a[5, 17, 3] == 0


def test_fill_rules() -> None:
    ring = 'M0 0H10V10H0Z M3 3H7V7H3Z'  # same winding: nonzero fills the middle
    nz = px(f'<svg {NS} viewBox="0 0 10 10"><path d="{ring}"/></svg>')
    eo = px(f'<svg {NS} viewBox="0 0 10 10"><path d="{ring}" fill-rule="evenodd"/></svg>')
    assert nz[5, 5, 3] == 255 and eo[5, 5, 3] == 0 and eo[1, 1, 3] == 255


def test_group_opacity_is_composited_once() -> None:
    # two overlapping opaque rects in a 50% group: the overlap is 50%, not 75%
    a = px(f'<svg {NS} viewBox="0 0 10 10"><g opacity=".5"><rect width="6" height="10"/><rect x="4" width="6" height="10"/></g></svg>')
    assert abs(int(a[5, 5, 3]) - 128) <= 1 and abs(int(a[5, 1, 3]) - 128) <= 1


def test_element_opacity_with_fill_and_stroke_is_a_layer() -> None:
    a = px(f'<svg {NS} viewBox="0 0 10 10"><rect x="2" y="2" width="6" height="6" fill="red" stroke="red" stroke-width="2" opacity=".5"/></svg>')
    assert abs(int(a[2, 5, 3]) - 128) <= 1  # where stroke covers fill: still 50%


def test_stroke_under_non_uniform_scale() -> None:
    # a 1-unit stroke under scale(1 4) is 4 px thick: strokes live in the element's space
    a = px(f'<svg {NS} viewBox="0 0 20 20"><line x1="0" y1="2.5" x2="20" y2="2.5" stroke="black" '
           'transform="scale(1 4)"/></svg>', 20, 20)
    column = (a[:, 5, 3] > 128).tolist()
    assert column == [False] * 8 + [True] * 4 + [False] * 8


def test_background() -> None:
    a = px(f'<svg {NS} width="4" height="4"/>')
    b = render_array(parse_svg(f'<svg {NS} width="4" height="4"/>'), background="#00ff00")
    assert a[0, 0, 3] == 0 and b[0, 0].tolist() == [0, 255, 0, 255]


def test_size_defaults_follow_aspect_ratio() -> None:
    d = parse_svg(f'<svg {NS} width="40" height="20"/>')
    assert render_array(d).shape == (20, 40, 4)
    assert render_array(d, width=100).shape == (50, 100, 4)
    assert render_array(d, height=10).shape == (10, 20, 4)


coord = st.floats(-1e4, 1e4, allow_nan=False, allow_infinity=False)


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(st.lists(st.tuples(*[coord] * 6), min_size=1, max_size=6), st.booleans()),
                min_size=1, max_size=5), st.sampled_from(["nonzero", "evenodd"]), st.booleans())
def test_paths_read_in_one_call_equal_paths_built_call_by_call(contours, rule, mapped) -> None:
    """skia's serialized path (one call a shape) against the path built segment by segment."""
    from vecblend.model import Contour
    from vecblend.render import raster

    cs = []
    for segs, closed in contours:
        pts = np.array(segs).reshape(-1, 3, 2)
        start = np.zeros((1, 2))
        seg = np.concatenate([np.vstack([start, pts[:-1, 2]])[:, None], pts], axis=1)
        cs.append(Contour(seg, closed))
    m = (0.5, 0.1, -0.2, 2.0, 3.0, -4.0) if mapped else None
    assert raster._serialized_ok()
    fast = raster._path_read(cs, rule, m)
    assert fast is not None and fast == raster._path_calls(cs, rule, m)
