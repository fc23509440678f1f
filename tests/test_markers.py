"""Markers (marker-start/mid/end): placed, turned and scaled as resvg draws them (resvg-py,
the reference renderer, in the same test), and never recursive."""

from __future__ import annotations

import pytest

from vecblend import parse_svg, render_array

from .conftest import differing, resvg_pixels

NS = 'xmlns="http://www.w3.org/2000/svg"'
ARROW = ('<marker id="a" viewBox="0 0 10 10" refX="5" refY="5" markerWidth="6" markerHeight="6" orient="auto">'
         '<path d="M0 0L10 5L0 10z" fill="red"/></marker>')
DOCS = {
    "orient auto, start mid end": f'<defs>{ARROW}</defs><path d="M20 20L180 100L40 180" stroke="black" '
                                  'stroke-width="4" fill="none" marker-start="url(#a)" marker-mid="url(#a)" marker-end="url(#a)"/>',
    "auto-start-reverse on a line": '<defs><marker id="a" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="5" '
                                    'markerHeight="5" orient="auto-start-reverse"><path d="M0 0L10 5L0 10z" fill="blue"/>'
                                    '</marker></defs><line x1="30" y1="150" x2="170" y2="50" stroke="black" '
                                    'stroke-width="3" marker-start="url(#a)" marker-end="url(#a)"/>',
    "user-space units, the marker shorthand, a closed polygon":
        '<defs><marker id="d" markerWidth="10" markerHeight="10" refX="5" refY="5" markerUnits="userSpaceOnUse">'
        '<circle cx="5" cy="5" r="4" fill="green"/></marker></defs><polygon points="40,40 160,50 120,160 30,120" '
        'fill="none" stroke="gray" stroke-width="2" style="marker: url(#d)"/>',
    "curve tangents, overflow visible": '<defs><marker id="a" viewBox="-5 -5 10 10" markerWidth="4" markerHeight="4" '
                                        'orient="auto" overflow="visible"><path d="M-5 -5L5 0L-5 5z" fill="purple"/>'
                                        '</marker></defs><path d="M20 180C20 20 180 20 180 180" stroke="black" '
                                        'stroke-width="5" fill="none" marker-end="url(#a)" marker-start="url(#a)"/>',
    "a fixed angle, clipped to the marker box": '<defs><marker id="a" markerWidth="20" markerHeight="8" refX="0" refY="4" '
                                                'orient="45"><rect width="30" height="8" fill="orange"/></marker></defs>'
                                                '<polyline points="30,30 100,170 170,30" stroke="black" fill="none" '
                                                'stroke-width="2" marker-mid="url(#a)"/>',
    "inherited from a group, under a transform": f'<defs>{ARROW}</defs><g marker-end="url(#a)" transform="rotate(20 100 100)">'
                                                 '<path d="M30 100H170" stroke="black" stroke-width="3"/></g>',
}


@pytest.mark.parametrize("name", list(DOCS))
def test_markers_as_resvg_draws_them(name: str) -> None:
    doc = f'<svg {NS} width="200" height="200">{DOCS[name]}</svg>'
    ours = render_array(parse_svg(doc), 200, 200, background="white")[..., :3]
    assert differing(resvg_pixels(doc, 200), ours) < 0.005
    # and the markers are there: more ink than the bare line
    bare = render_array(parse_svg(doc.replace("url(#", "url(#none-")), 200, 200, background="white")[..., :3]
    assert (ours.min(-1) < 200).sum() > (bare.min(-1) < 200).sum()


def test_marker_content_draws_no_markers_of_its_own() -> None:
    doc = (f'<svg {NS} width="100" height="100"><defs><marker id="m" markerWidth="10" markerHeight="10" '
           'overflow="visible"><path d="M0 0L5 5L10 0" stroke="red" fill="none" marker-mid="url(#m)"/></marker></defs>'
           '<path d="M10 10L50 50L90 10" stroke="black" fill="none" marker-mid="url(#m)" marker-end="url(#m)"/></svg>')
    d = parse_svg(doc)
    assert len(d.shapes) == 3  # the path, and its two markers (whose own marker-mid is not drawn)


def test_markers_morph_as_shapes() -> None:
    import vecblend

    a = parse_svg(f'<svg {NS} width="200" height="200"><defs>{ARROW}</defs><path d="M20 100H180" stroke="black" '
                  'stroke-width="4" marker-end="url(#a)"/></svg>')
    b = parse_svg(f'<svg {NS} width="200" height="200"><defs>{ARROW}</defs><path d="M100 20V180" stroke="black" '
                  'stroke-width="4" marker-end="url(#a)"/></svg>')
    mid = vecblend.morph(a, b).at(0.5)
    assert len(mid.shapes) == 2
