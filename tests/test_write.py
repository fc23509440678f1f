"""SVG export: parse_svg(to_svg(d)) reproduces d, for parsed documents and random drawings."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from vecblend import Color, Contour, Drawing, GradientStop, Group, LinearGradient, Paint, RadialGradient, Shape
from vecblend import parse_svg, to_svg, write_svg
from vecblend.testing import assert_drawings_equal

from .conftest import SAMPLES

finite = st.floats(-1e4, 1e4, allow_nan=False)
unit = st.floats(0, 1)
colour = st.builds(Color, unit, unit, unit).map(lambda c: Color(*(round(v * 255) / 255 for v in (c.r, c.g, c.b))))
stops = st.lists(st.tuples(unit, colour, unit), min_size=2, max_size=4).map(
    lambda ss: tuple(GradientStop(o, c.with_alpha(a)) for o, c, a in sorted(ss, key=lambda s: s[0]))
)
affine = st.tuples(*[st.floats(-3, 3)] * 6).filter(lambda m: abs(m[0] * m[3] - m[1] * m[2]) > 0.1)
linear = st.builds(LinearGradient, finite, finite, finite, finite, stops, st.sampled_from(["objectBoundingBox", "userSpaceOnUse"]),
                   affine, st.sampled_from(["pad", "reflect", "repeat"]))
radial = st.builds(RadialGradient, finite, finite, st.floats(0.1, 100), finite, finite, stops, st.floats(0, 5),
                   st.sampled_from(["objectBoundingBox", "userSpaceOnUse"]), affine, st.sampled_from(["pad", "reflect", "repeat"]))
source = st.one_of(st.none(), colour, linear, radial)
paint = st.builds(
    Paint,
    fill=source,
    fill_opacity=unit,
    fill_rule=st.sampled_from(["nonzero", "evenodd"]),
    stroke=source,
    stroke_opacity=unit,
    stroke_width=st.floats(0.01, 50),
    stroke_linejoin=st.sampled_from(["miter", "round", "bevel"]),
    stroke_linecap=st.sampled_from(["butt", "round", "square"]),
    stroke_miterlimit=st.floats(1, 20),
    stroke_dasharray=st.lists(st.floats(0.5, 10), min_size=0, max_size=3).map(lambda v: tuple(v * 2)),
    stroke_dashoffset=st.floats(-5, 5),
    opacity=unit,
).filter(lambda p: p.visible)
segments = st.lists(st.tuples(*[finite] * 8), min_size=1, max_size=6).map(lambda rows: np.array(rows).reshape(-1, 4, 2))


@st.composite
def contours(draw) -> Contour:
    seg = draw(segments).copy()
    seg[1:, 0] = seg[:-1, 3]  # chain
    closed = draw(st.booleans())
    if closed:
        seg[-1, 3] = seg[0, 0]
    return Contour(seg, closed)


@st.composite
def drawings(draw) -> Drawing:
    n_groups = draw(st.integers(0, 2))
    groups = tuple(Group(opacity=draw(st.floats(0.05, 0.95)), parent=i - 1 if i else None) for i in range(n_groups))
    shapes = []
    for _ in range(draw(st.integers(1, 3))):
        depth = draw(st.integers(0, n_groups))
        p = draw(paint)
        t = draw(st.one_of(st.just((1.0, 0.0, 0.0, 1.0, 0.0, 0.0)), affine)) if p.stroke is not None or not isinstance(p.fill, (Color, type(None))) else (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
        shapes.append(Shape(tuple(draw(st.lists(contours(), min_size=1, max_size=3))), p, t, tuple(range(depth))))
    return Drawing(tuple(shapes), width=draw(st.floats(1, 1000)), height=draw(st.floats(1, 1000)), groups=groups)


@settings(max_examples=100, deadline=None)
@given(drawings())
def test_round_trip_random_drawings(d: Drawing) -> None:
    for s in d.shapes:
        # SVG paints nothing with a bounding-box gradient on a shape whose box is flat
        if any(getattr(src, "units", None) == "objectBoundingBox" for src in (s.paint.fill, s.paint.stroke)):
            x0, y0, x1, y1 = s.bounds()
            assume(x1 - x0 > 1e-3 and y1 - y0 > 1e-3)
    back = parse_svg(to_svg(d))
    # geometry under a stroke transform goes through the inverse and back: float round-off
    assert_drawings_equal(d, back, atol=1e-6 * max(1.0, max(abs(v) for v in (d.bounds() or (0,)))))


def test_round_trip_is_exact_without_transforms() -> None:
    d = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">'
                  '<path d="M.1 .2C.3 .4 .5 .6 .7 .8L.9 1Z" fill="#123456" stroke="red" stroke-dasharray="1 2"/>'
                  '<circle cx="5" cy="5" r="3" fill-opacity=".5"/></svg>')
    assert_drawings_equal(d, parse_svg(to_svg(d)), atol=0)


@pytest.mark.parametrize("name", sorted(p.name for p in SAMPLES.glob("*.svg")))
def test_round_trip_samples(name: str) -> None:
    d = parse_svg((SAMPLES / name).read_bytes())
    assert_drawings_equal(d, parse_svg(to_svg(d)), atol=1e-9 * 1000)


def test_output_is_compact() -> None:
    d = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4"><rect x="0.5" width="1" height="1"/></svg>')
    assert '<path d="M.5 0L1.5 0L1.5 1L.5 1Z"/>' in to_svg(d)


def test_write_svg(tmp_path) -> None:
    d = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4"><rect width="1" height="1"/></svg>')
    write_svg(d, tmp_path / "x.svg")
    assert_drawings_equal(d, parse_svg((tmp_path / "x.svg").read_bytes()))


def test_in_betweens_of_equal_sizes_carry_no_float_noise() -> None:
    import vecblend

    from .conftest import SAMPLES

    m = vecblend.morph(vecblend.read_svg(SAMPLES / "heart.svg"), vecblend.read_svg(SAMPLES / "star.svg"))
    text = vecblend.to_svg(m.at(0.3))
    assert 'width="240"' in text and 'height="240"' in text and 'viewBox="0 0 240 240"' in text


def test_frames_on_one_page_keep_their_gradient_ids_apart() -> None:
    import re

    import vecblend
    from vecblend.render.animation import html_page

    from .conftest import SAMPLES

    m = vecblend.morph(vecblend.read_svg(SAMPLES / "heart.svg"), vecblend.read_svg(SAMPLES / "star.svg"))
    page = html_page(m, frames=4)
    ids = re.findall(r'id=\\"([^"\\]+)\\"', page)  # inside the page's JSON: id=\\"...\\"
    assert ids and len(ids) == len(set(ids)), ids
