"""Outlines from and to svgpathtools and shapely (vecblend/interop.py), checked with each
library's own measures: lengths and points at t, areas and regions."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

import vecblend
from vecblend.interop import InteropError, as_drawing, from_shapely, from_svgpathtools, to_shapely, to_svgpathtools

svgpathtools = pytest.importorskip("svgpathtools")

D = ("M10 10 L90 10 Q95 50 90 90 C60 95 40 95 10 90 A20 30 15 0 1 10 10 Z "
     "M30 30 L30 60 L60 60 L60 30 Z M100 100 L120 110")


def test_svgpathtools_round_trip_keeps_lengths_and_points() -> None:
    path = svgpathtools.parse_path(D)
    d = from_svgpathtools(path)
    assert [c.closed for c in d.shapes[0].contours] == [True, True, False]
    back = to_svgpathtools(d)[0]
    assert back.length() == pytest.approx(path.length(), rel=1e-6)
    # every segment but the arc is carried exactly: its points at t are the original's
    for seg in path:
        if type(seg).__name__ == "Arc":
            continue
        ours = [s for s in back if abs(s.start - seg.start) < 1e-9 and abs(s.end - seg.end) < 1e-9]
        assert ours, seg
        for t in (0.1, 0.5, 0.9):
            assert abs(ours[0].point(t) - seg.point(t)) < 1e-9


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(st.floats(-50, 50), st.floats(-50, 50)), min_size=3, max_size=8, unique=True),
       st.floats(0.1, 0.4))
def test_shapely_round_trip_keeps_area_orientation_and_holes(pts, hole) -> None:
    outer = shapely.Polygon(pts).convex_hull
    if outer.geom_type != "Polygon" or outer.area < 1.0:
        return
    inner = shapely.affinity.scale(outer, hole, hole)
    poly = shapely.Polygon(outer.exterior.coords, [inner.exterior.coords])
    d = from_shapely(poly)
    rings = d.shapes[0].contours
    assert len(rings) == 2
    # vertices and orientation as given
    assert np.allclose(rings[0].segments[:, 0], np.asarray(poly.exterior.coords)[:-1])
    assert np.allclose(rings[1].segments[:, 0], np.asarray(poly.interiors[0].coords)[:-1])
    region = to_shapely(d)[0]
    assert region.area == pytest.approx(poly.area, rel=1e-9)
    assert region.symmetric_difference(poly).area < 1e-9 * poly.area


def test_to_shapely_follows_the_fill_rule() -> None:
    """Two squares wound the same way, one inside the other: nonzero fills the inner one,
    evenodd makes it a hole."""
    doc = ('<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">'
           '<path fill-rule="{}" d="M0 0H100V100H0Z M25 25H75V75H25Z"/></svg>')
    nonzero, evenodd = (to_shapely(vecblend.parse_svg(doc.format(r)))[0] for r in ("nonzero", "evenodd"))
    assert nonzero.area == pytest.approx(10000.0)
    assert evenodd.area == pytest.approx(7500.0)


def test_morph_takes_them_directly() -> None:
    a = shapely.Polygon([(0, 0), (10, 0), (10, 10), (0, 10)])
    b = svgpathtools.parse_path("M5 0 A5 5 0 1 1 5 10 A5 5 0 1 1 5 0 Z")
    m = vecblend.morph(a, b)
    mid = to_shapely(m.at(0.5))[0]
    assert 78.0 < mid.area < 100.0  # between the circle's 78.5 and the square's 100
    assert as_drawing(3) is None
    with pytest.raises(TypeError, match="svgpathtools Paths or shapely"):
        vecblend.morph(a, "not a drawing")
    with pytest.raises(InteropError, match="LineString"):
        from_shapely(shapely.LineString([(0, 0), (1, 1)]))
