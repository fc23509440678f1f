"""Glyph outlines as drawings: compatible masters blend exactly as fontTools' instancer
computes; incompatible masters (DejaVu Sans <-> Bold) blend without knots or collapse.
Uses the font subsets shipped in tests/data/fonts, through the SVG API as a script would."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from fontTools.misc.fixedTools import fixedToFloat, floatToFixed
from fontTools.pens.svgPathPen import SVGPathPen
from fontTools.ttLib import TTFont
from fontTools.varLib import instancer

from vecblend import morph, parse_svg, render_array
from vecblend.geometry.polygon import flatten

from .conftest import DATA

FONTS = DATA / "fonts"
VIEW = "-500 -1500 4000 4000"


def glyph_svg(glyphset, name: str) -> str:
    pen = SVGPathPen(glyphset)
    glyphset[name].draw(pen)
    return f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{VIEW}"><path d="{pen.getCommands()}"/></svg>'


@pytest.mark.parametrize("char", list(":+AgQ8o"))
def test_compatible_masters_match_the_instancer(char: str) -> None:
    vf = TTFont(FONTS / "Inter-roman-subset.var.ttf")
    wght = next(a for a in vf["fvar"].axes if a.axisTag == "wght")
    name = vf.getBestCmap()[ord(char)]
    a = parse_svg(glyph_svg(vf.getGlyphSet(), name))
    b = parse_svg(glyph_svg(vf.getGlyphSet(location={"wght": wght.maxValue}), name))
    m = morph(a, b)
    for t in (0.25, 0.5, 0.75):
        t = fixedToFloat(floatToFixed(t, 14), 14)  # the instancer's F2Dot14 location
        w = wght.defaultValue + t * (wght.maxValue - wght.defaultValue)
        static = instancer.instantiateVariableFont(TTFont(FONTS / "Inter-roman-subset.var.ttf"), {"wght": w})
        want = parse_svg(glyph_svg(static.getGlyphSet(), name))
        got = m.at(t)
        # the same contours, segments and start points; the instancer rounds to whole units
        # (off-curve points too, so implied on-curve midpoints may move by half a unit)
        for sw, sg in zip(want.shapes, got.shapes):
            assert [len(c) for c in sw.contours] == [len(c) for c in sg.contours]
            for cw, cg in zip(sw.contours, sg.contours):
                assert np.abs(cw.segments - cg.segments).max() <= 0.5 + 1e-9


def frame_rings(d) -> list[np.ndarray]:
    return [flatten(c) for s in d.shapes for c in s.contours]


def ink(d) -> int:
    """Pixels the glyph covers as rendered (nonzero fill: a hole wound the wrong way fills)."""
    return int((render_array(d, 400, 400)[..., 3] > 127).sum())


@pytest.mark.parametrize("char", list(':"+AgQ8o@&D'))
def test_incompatible_masters_blend_cleanly(char: str) -> None:
    fa, fb = TTFont(FONTS / "DejaVuSans-subset.ttf"), TTFont(FONTS / "DejaVuSans-Bold-subset.ttf")
    na, nb = fa.getBestCmap()[ord(char)], fb.getBestCmap()[ord(char)]
    a = parse_svg(glyph_svg(fa.getGlyphSet(), na))
    b = parse_svg(glyph_svg(fb.getGlyphSet(), nb))
    m = morph(a, b)
    assert m.at(0) is a and m.at(1) is b
    for t in (0.25, 0.5, 0.75):
        f = m.at(t)
        for r in frame_rings(f):
            assert shapely.LinearRing(r).is_simple, f"{char!r} at t={t}: a contour crosses itself"
        lerp = (1 - t) * ink(a) + t * ink(b)
        assert 0.75 * lerp <= ink(f) <= 1.25 * lerp, f"{char!r} at t={t}: weight off (holes filled?)"
