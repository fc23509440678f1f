"""Corners of the SVG spec, each against resvg (resvg-py) in the same test: sizing from one
side and the viewBox, the root's opacity, a singular gradientTransform, a focal circle
outside its radial gradient (SVG 2: a cone), comments in style."""

from __future__ import annotations

import pytest

from vecblend import parse_svg, render_array

from .conftest import differing, resvg_pixels

NS = 'xmlns="http://www.w3.org/2000/svg"'
GRAD = '<stop offset="0" stop-color="red"/><stop offset="1" stop-color="blue"/>'
DOCS = {
    "width only: height from the viewBox": f'<svg {NS} width="200" viewBox="0 0 20 10"><rect width="10" height="10" fill="green"/></svg>',
    "height only: width from the viewBox": f'<svg {NS} height="50" viewBox="0 0 20 10"><rect width="10" height="10" fill="green"/></svg>',
    "opacity on the root": f'<svg {NS} width="100" height="100" opacity="0.5"><rect width="100" height="100" fill="blue"/>'
                           '<circle cx="50" cy="50" r="30" fill="red"/></svg>',
    "a comment inside a style attribute": f'<svg {NS} width="100" height="100"><rect width="100" height="100" '
                                          'style="fill: /* red */ green"/></svg>',
    "a singular gradientTransform is ignored": f'<svg {NS} width="100" height="100"><linearGradient id="g" '
                                               f'gradientTransform="matrix(0 0 0 0 0 0)">{GRAD}</linearGradient>'
                                               '<rect width="100" height="100" fill="url(#g)"/></svg>',
    "focal point outside the circle: a cone": f'<svg {NS} width="100" height="100"><radialGradient id="g" cx="0.5" '
                                              'cy="0.5" r="0.3" fx="0.95" fy="0.5"><stop offset="0" stop-color="yellow"/>'
                                              '<stop offset="1" stop-color="blue"/></radialGradient>'
                                              '<rect width="100" height="100" fill="url(#g)"/></svg>',
    "an ICC colour falls back to its sRGB colour": f'<svg {NS} width="100" height="100"><rect width="100" height="100" '
                                                   'fill="#CD853F icc-color(acmecmyk, 0.11, 0.48, 0.83, 0.00)"/></svg>',
}


@pytest.mark.parametrize("name", list(DOCS))
def test_as_resvg_draws_it(name: str) -> None:
    doc = DOCS[name]
    ref = resvg_pixels(doc)
    ours = render_array(parse_svg(doc), background="white")[..., :3]
    assert ours.shape == ref.shape  # the same intrinsic size
    assert differing(ref, ours) < 0.005
