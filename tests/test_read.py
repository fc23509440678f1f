"""The SVG document layer: elements, the cascade, units, use, viewports, gradients."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vecblend
from vecblend import Color, LinearGradient, RadialGradient, parse_svg

NS = 'xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'


def svg(body: str, attrs: str = 'width="100" height="100"') -> str:
    return f"<svg {NS} {attrs}>{body}</svg>"


def only(body: str, attrs: str = 'width="100" height="100"'):
    d = parse_svg(svg(body, attrs))
    assert len(d.shapes) == 1, d.shapes
    return d.shapes[0]


def nodes(shape) -> list[list[float]]:
    return [np.round(c.nodes, 9).tolist() for c in shape.contours]


def test_rect_and_transform() -> None:
    s = only('<g transform="translate(10 20)"><rect x="1" y="2" width="3" height="4" transform="scale(2)"/></g>')
    assert nodes(s) == [[[12, 24], [18, 24], [18, 32], [12, 32]]]
    assert s.transform == (2, 0, 0, 2, 10, 20)


def test_rect_rounded_corners_auto_and_clamped() -> None:
    s = only('<rect width="10" height="4" rx="5"/>')  # ry = rx, both clamped to half the sides
    b = s.bounds()
    assert b == (0, 0, 10, 4)
    assert s.contours[0].nodes[0].tolist() == [5, 0]  # starts at (x + rx, y), rx clamped to 5


def test_circle_and_ellipse_are_exact_at_quadrants() -> None:
    s = only('<circle cx="5" cy="5" r="2"/>')
    assert nodes(s) == [[[7, 5], [5, 7], [3, 5], [5, 3]]]
    e = only('<ellipse cx="0" cy="0" rx="4" ry="1"/>')
    assert e.bounds() == (-4, -1, 4, 1)
    assert only('<ellipse rx="3"/>').bounds() == (-3, -3, 3, 3)  # ry auto = rx (SVG 2)


def test_skew_keeps_arcs_exact() -> None:
    # a circle under skewX: control points are transformed, so every curve point is exact
    s = only('<circle r="10" transform="skewX(30) scale(1 3)"/>')
    seg = s.contours[0].segments
    t = 0.37
    p = ((1 - t) ** 3) * seg[0, 0] + 3 * (1 - t) ** 2 * t * seg[0, 1] + 3 * (1 - t) * t * t * seg[0, 2] + t**3 * seg[0, 3]
    # undo the transform: the point is on the circle of radius 10 (to the arc tolerance)
    y = p[1] / 3
    x = p[0] - math.tan(math.radians(30)) * p[1]
    assert abs(math.hypot(x, y) - 10) < 3e-3


def test_polyline_polygon_line() -> None:
    assert nodes(only('<polyline points="0,0 1,0 1,1 7" fill="none" stroke="red"/>')) == [[[0, 0], [1, 0], [1, 1]]]
    pg = only('<polygon points="0 0 1 0 1 1"/>')
    assert pg.contours[0].closed and len(pg.contours[0]) == 3
    ln = only('<line x1="1" y1="2" x2="3" y2="4" stroke="black"/>')
    assert not ln.contours[0].closed


@pytest.mark.parametrize(
    "value, expected",
    [("red", (1, 0, 0)), ("#0f08", (0, 1, 0)), ("rgb(0 0 255 / 50%)", (0, 0, 1)), ("hsl(120, 100%, 50%)", (0, 1, 0)),
     ("rebeccapurple", (0.4, 0.2, 0.6)), ("transparent", (0, 0, 0))],
)
def test_css_colours(value: str, expected: tuple) -> None:
    s = parse_svg(svg(f'<rect width="1" height="1" fill="{value}"/>')).shapes
    if value == "transparent":
        assert s == ()  # fully transparent fill: nothing to paint
        return
    c = s[0].paint.fill
    assert isinstance(c, Color) and np.allclose((c.r, c.g, c.b), expected)


def test_colour_alpha_goes_to_opacity() -> None:
    p = only('<rect width="1" height="1" fill="#0f08" fill-opacity="0.5"/>').paint
    assert p.fill.a == 1 and abs(p.fill_opacity - 0.5 * 0x88 / 255) < 1e-12


def test_cascade_order() -> None:
    body = (
        "<style>rect { fill: blue } .c { fill: yellow } #r { fill: green } .imp { stroke: red !important }</style>"
        '<rect id="r" class="c imp" width="1" height="1" fill="black" style="stroke: blue"/>'
        '<rect class="c" width="1" height="1" fill="black" style="fill: purple"/>'
        '<rect width="1" height="1" fill="black"/>'
    )
    d = parse_svg(svg(body))
    assert [s.paint.fill.to_hex() for s in d.shapes] == ["#008000", "#800080", "#0000ff"]
    assert d.shapes[0].paint.stroke.to_hex() == "#ff0000"  # !important beats the style attribute


def test_style_type_and_import_ignored() -> None:
    d = parse_svg(svg('<style type="text/foo">rect{fill:red}</style><style>@import "x.css"; rect{fill:lime}</style>'
                      '<rect width="1" height="1"/>'))
    assert d.shapes[0].paint.fill.to_hex() == "#00ff00"


def test_inheritance_and_current_color() -> None:
    s = only('<g color="red" fill="currentColor" stroke-width="3"><g stroke="green"><rect width="1" height="1"/></g></g>')
    assert s.paint.fill.to_hex() == "#ff0000" and s.paint.stroke.to_hex() == "#008000" and s.paint.stroke_width == 3
    s = only('<g fill="red"><rect width="1" height="1" fill="inherit" opacity="0.5"/></g>')
    assert s.paint.fill.to_hex() == "#ff0000" and s.paint.opacity == 0.5


@pytest.mark.parametrize(
    "attrs, width",
    [('width="10mm" height="1in"', 96 / 25.4 * 10), ('width="2em" height="1pt"', 32), ('width="3cm" height="1pc"', 96 / 2.54 * 3)],
)
def test_units(attrs: str, width: float) -> None:
    d = parse_svg(svg("", attrs))
    assert abs(d.width - width) < 1e-9


def test_percentages_of_the_viewport() -> None:
    s = only('<rect width="50%" height="25%"/>', 'viewBox="0 0 200 100"')
    assert s.bounds() == (0, 0, 100, 25)
    c = only('<circle r="10%"/>', 'viewBox="0 0 300 400"')  # % of the normalised diagonal
    assert abs(c.bounds()[2] - 0.1 * math.hypot(300, 400) / math.sqrt(2)) < 1e-9


def test_display_and_visibility() -> None:
    d = parse_svg(svg('<g display="none"><rect width="1" height="1"/></g>'
                      '<g visibility="hidden"><rect width="2" height="2"/><rect width="3" height="3" visibility="visible"/></g>'))
    assert [s.bounds()[2] for s in d.shapes] == [3]


def test_use_symbol_and_nested_svg() -> None:
    body = (
        '<defs><rect id="r" width="10" height="10"/></defs>'
        '<symbol id="s" viewBox="0 0 10 10"><rect width="10" height="10"/></symbol>'
        '<use href="#r" x="5" y="6"/>'
        '<use xlink:href="#s" x="20" width="20" height="20"/>'
        '<svg x="50" y="50" width="10" height="10" viewBox="0 0 100 100"><rect width="100" height="100"/></svg>'
    )
    d = parse_svg(svg(body))
    assert [s.bounds() for s in d.shapes] == [(5, 6, 15, 16), (20, 0, 40, 20), (50, 50, 60, 60)]
    # symbol and inner svg clip to their viewport, the plain use does not
    assert [bool(s.groups) for s in d.shapes] == [False, True, True]


def test_preserve_aspect_ratio_on_nested_svg() -> None:
    body = '<svg width="100" height="50" viewBox="0 0 10 10" preserveAspectRatio="xMaxYMid meet"><rect width="10" height="10"/></svg>'
    assert only(body).bounds() == (50, 0, 100, 50)
    body = body.replace("xMaxYMid meet", "none")
    assert only(body).bounds() == (0, 0, 100, 50)


def test_group_opacity_is_a_layer() -> None:
    d = parse_svg(svg('<g opacity="0.5"><g opacity="50%"><rect width="1" height="1"/></g><rect width="2" height="2"/></g>'))
    a, b = d.shapes
    assert [d.groups[g].opacity for g in a.groups] == [0.5, 0.5]
    assert [d.groups[g].opacity for g in b.groups] == [0.5]
    assert a.paint.opacity == 1  # not multiplied into the shape: composited as a layer


def test_gradients() -> None:
    body = (
        '<linearGradient id="a" x1="0" x2="0" y2="1" gradientTransform="rotate(10)" spreadMethod="reflect">'
        '<stop offset="10%" stop-color="red"/><stop offset="0.05" stop-color="blue" stop-opacity=".5"/></linearGradient>'
        '<linearGradient id="b" href="#a" gradientUnits="userSpaceOnUse" x2="50"/>'
        '<radialGradient id="c" fx="0.2"><stop stop-color="lime"/><stop offset="1" stop-color="red"/></radialGradient>'
        '<linearGradient id="one"><stop stop-color="red"/></linearGradient>'
        '<rect width="1" height="1" fill="url(#a)"/><rect width="1" height="1" fill="url(#b)"/>'
        '<rect width="1" height="1" fill="url(#c)"/><rect width="1" height="1" fill="url(#one)"/>'
        '<rect width="1" height="1" fill="url(#missing) green"/>'
    )
    a, b, c, one, missing = (s.paint.fill for s in parse_svg(svg(body)).shapes)
    assert isinstance(a, LinearGradient) and a.spread == "reflect" and a.units == "objectBoundingBox"
    assert [s.offset for s in a.stops] == [0.1, 0.1]  # offsets never go backwards
    assert a.stops[1].color.a == 0.5
    assert isinstance(b, LinearGradient) and b.units == "userSpaceOnUse" and b.x2 == 50 and b.stops == a.stops
    assert b.spread == "reflect" and b.transform == a.transform  # inherited through href
    assert isinstance(c, RadialGradient) and (c.cx, c.fx, c.fy) == (0.5, 0.2, 0.5)
    assert one == Color(1, 0, 0) and missing.to_hex() == "#008000"


def test_stroke_properties() -> None:
    p = only('<path d="M0 0L10 0" stroke="red" stroke-width="2" stroke-linejoin="round" stroke-linecap="square" '
             'stroke-miterlimit="7" stroke-dasharray="1 2 3" stroke-dashoffset="1"/>').paint
    assert (p.stroke_width, p.stroke_linejoin, p.stroke_linecap, p.stroke_miterlimit) == (2, "round", "square", 7)
    assert p.stroke_dasharray == (1, 2, 3, 1, 2, 3) and p.stroke_dashoffset == 1
    bad = only('<path d="M0 0L10 0" stroke="red" stroke-dasharray="1 -2"/>').paint
    assert bad.stroke_dasharray == ()  # a negative dash disables dashing


def test_entities_internal_allowed() -> None:
    doc = f'<!DOCTYPE svg [<!ENTITY c "green">]><svg {NS}><rect width="1" height="1" fill="&c;"/></svg>'
    assert parse_svg(doc).shapes[0].paint.fill.to_hex() == "#008000"


def test_path_with_error_renders_up_to_it() -> None:
    """As browsers do, with one warning naming the element and the place."""
    from vecblend import VecblendWarning

    with pytest.warns(VecblendWarning, match=r'<path> \(id "p"\): expected a number .* position 17; drawn up to there'):
        s = only('<path id="p" d="M0 0L10 0L10 10L oops"/>')
    assert len(s.contours[0]) == 2


def test_the_issue_example_of_a_path_data_typo() -> None:
    from vecblend import VecblendWarning

    with pytest.warns(VecblendWarning, match="expected a number for 'L'"):
        s = only('<path d="M10 10 L 90 10 L 9O 90 Z"/>')
    assert len(s.contours[0]) == 1


def test_unknown_and_foreign_elements_skipped() -> None:
    d = parse_svg(svg('<text>hi</text><foo:bar xmlns:foo="urn:x"><rect width="1" height="1"/></foo:bar>'
                      '<rect width="1" height="1"/>'))
    assert len(d.shapes) == 1


def test_transform_origin() -> None:
    s = only('<rect width="10" height="10" transform="scale(2)" transform-origin="5 5"/>')
    assert s.bounds() == (-5, -5, 15, 15)


def test_root_viewbox_and_size() -> None:
    d = parse_svg(svg("", 'viewBox="10 20 30 40"'))
    assert (d.width, d.height, d.view_box) == (30, 40, (10, 20, 30, 40))


def test_an_unclosed_url_paint_ends_at_the_end_of_the_value() -> None:
    """Found by the fuzzer (it recursed without end): ``url(#g`` names #g, as CSS reads an
    unclosed url() at the end of its value; a name that is missing paints nothing."""
    import vecblend

    head = '<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><defs><linearGradient id="g">' \
           '<stop offset="0" stop-color="red"/><stop offset="1" stop-color="blue"/></linearGradient></defs>'
    d = vecblend.parse_svg(head + '<rect width="5" height="5" fill="url(#g"/></svg>')
    assert type(d.shapes[0].paint.fill).__name__ == "LinearGradient"
    d = vecblend.parse_svg(head + '<rect width="5" height="5" fill="url(#g!"/><rect width="1" height="1"/></svg>')
    assert len(d.shapes) == 1 and d.shapes[0].bounds() == (0, 0, 1, 1)  # the first paints nothing


def test_an_invalid_focus_is_the_centre() -> None:
    """Found by the fuzzer (a ValueError): ``fx="0z6"`` is invalid, so the focus is where
    it is when fx is not given, at the centre; a valid fy still counts."""
    import vecblend

    for units, fx, cx in (("", '"0z6"', 0.5), (' gradientUnits="userSpaceOnUse"', '"0z6"', 40.0)):
        c = "0.5" if not units else "40"
        d = vecblend.parse_svg(f'<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><radialGradient '
                               f'id="g" cx="{c}" cy="{c}" r="{c}" fx={fx} fy="{"0.6" if not units else "45"}"{units}>'
                               '<stop offset="0" stop-color="red"/><stop offset="1" stop-color="blue"/>'
                               '</radialGradient><rect width="80" height="80" fill="url(#g)"/></svg>')
        g = d.shapes[0].paint.fill
        assert g.fx == cx and g.fy == (0.6 if not units else 45.0)


@pytest.mark.parametrize("size", ['width="0" height="10"', 'width="0" height="0"', 'width="-50" height="-100"'])
def test_a_zero_or_negative_root_size_draws_nothing_with_a_warning(size: str) -> None:
    """A zero size draws nothing, and a negative one is an error of the document (SVG 1.1):
    browsers and resvg draw nothing. Read as an empty drawing (the default size), with a
    warning naming the file."""
    from vecblend import VecblendWarning

    doc = f'<svg xmlns="http://www.w3.org/2000/svg" {size}><rect width="50" height="50"/></svg>'
    with pytest.warns(VecblendWarning, match=r"^tiny\.svg: the root <svg> has a zero or negative"):
        d = parse_svg(doc, source="tiny.svg")
    assert d.shapes == () and d.width > 0 and d.height > 0
    px = vecblend.render_array(d, 20, 20)
    assert px.shape == (20, 20, 4) and not px.any()


def test_the_root_css_background_color_is_painted_under_the_picture() -> None:
    """The root's CSS background-color (style attribute or style sheet) fills the whole
    viewport, letterboxed margins too, under the picture and inside the root's opacity; the
    presentation attribute of that name does not exist and is ignored."""
    doc = ('<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100" viewBox="0 0 10 10" {}>'
           '<rect x="2" y="2" width="6" height="6" fill="#00ff00"/></svg>')
    d = parse_svg(doc.format('style="background-color: #0000ff80"'))
    assert len(d.shapes) == 2 and d.shapes[0].paint.fill == Color(0.0, 0.0, 1.0, 128 / 255)
    px = vecblend.render_array(d, 200, 100)
    assert tuple(px[50, 5]) == (0, 0, 255, 128)  # a letterboxed margin: the viewport's, not the viewBox's
    assert tuple(px[50, 100]) == (0, 255, 0, 255)  # the picture over it
    sheet = parse_svg(doc.format('id="r"').replace("<rect", "<style>#r { background-color: red }</style><rect"))
    assert sheet.shapes[0].paint.fill == Color(1.0, 0.0, 0.0, 1.0)
    faded = parse_svg(doc.format('style="background-color: red; opacity: .5"'))
    assert faded.shapes[0].groups and faded.groups[faded.shapes[0].groups[0]].opacity == 0.5
    assert len(parse_svg(doc.format('background-color="red"')).shapes) == 1
    assert len(parse_svg(doc.format('style="background-color: transparent"')).shapes) == 1
