"""The morph plan (vecblend/morph/plan.py) and the vectorised pieces under it, each against
its plain, slow counterpart."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

import vecblend
from vecblend.correspondence.pairing import points_correspond
from vecblend.geometry.bezier import subcurve, subcurves
from vecblend.geometry.polygon import flatten, flatten_all, winding_number, winding_numbers
from vecblend.model import Contour
from vecblend.morph import MorphPlan

from .conftest import SAMPLES
from .naive import points_correspond_naive, winding_naive

coord = st.floats(-100, 100, allow_nan=False, allow_infinity=False)


def _read(name: str) -> vecblend.Drawing:
    return vecblend.read_svg(SAMPLES / f"{name}.svg")


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(*[coord] * 8), min_size=1, max_size=12),
       st.lists(st.tuples(st.floats(0, 1), st.floats(0, 1)), min_size=1, max_size=12))
def test_subcurves_is_subcurve_for_all_at_once(segs, ts) -> None:
    seg = np.array(segs, dtype=np.float64).reshape(-1, 4, 2)
    n = min(len(seg), len(ts))
    t = np.array(ts[:n])
    t[::3, 0] = 0.0  # ends exactly at 0 and 1 are special cases
    t[1::4, 1] = 1.0
    t0 = np.minimum(t[:, 0], t[:, 1]) if n > 1 else t[:, 0]
    t1 = np.maximum(t[:, 0], t[:, 1]) if n > 1 else t[:, 1]
    if n > 2:
        t1[2] = t0[2]  # a point
    got = subcurves(seg[:n], t0, t1)
    want = np.array([subcurve(seg[k], float(t0[k]), float(t1[k])) for k in range(n)])
    assert np.array_equal(got, want)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.lists(st.tuples(coord, coord), min_size=1, max_size=7), min_size=1, max_size=4),
       st.lists(st.booleans(), min_size=4, max_size=4))
def test_flatten_all_is_flatten_of_each(polys, closed) -> None:
    contours = [Contour.polygon(p, closed=c) if len(p) > 1 else Contour.polygon(p) for p, c in zip(polys, closed)]
    # curved segments too: pull every second handle off the chord
    contours = [Contour(np.where(np.arange(len(c))[:, None, None] % 2 == 0, c.segments + [[0, 0], [3, -2], [1, 4], [0, 0]],
                                 c.segments), c.closed) for c in contours]
    got = flatten_all(contours)
    for g, c in zip(got, contours):
        assert np.array_equal(g, flatten(c)) or np.allclose(g, flatten(c), rtol=0, atol=1e-12)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.lists(st.tuples(st.integers(0, 6), st.integers(0, 6)), min_size=0, max_size=9), min_size=1, max_size=4),
       st.lists(st.tuples(st.integers(0, 6), st.integers(0, 6)), min_size=1, max_size=12))
def test_winding_and_even_odd_kernels_against_the_edge_by_edge_rule(polys, points) -> None:
    """On a small grid (points on edges and vertices, horizontal edges, empty polygons)."""
    from vecblend.geometry.polygon import inside_even_odd

    from . import naive

    polys = [np.array(p, float).reshape(-1, 2) * 0.1 for p in polys]
    pts = np.array(points, float) * 0.1
    assert np.array_equal(winding_numbers(pts, polys), naive.winding_numbers(pts, polys))
    ring = polys[0]
    assert np.array_equal(inside_even_odd(pts, ring, np.roll(ring, -1, axis=0)),
                          naive.inside_even_odd(pts, ring, np.roll(ring, -1, axis=0)))


@settings(max_examples=100, deadline=None)
@given(st.lists(st.lists(st.tuples(coord, coord), min_size=3, max_size=9), min_size=1, max_size=4),
       st.lists(st.tuples(coord, coord), min_size=1, max_size=6))
def test_winding_numbers_against_the_angle_sum(polys, points) -> None:
    polys = [np.array(p) for p in polys]
    pts = np.array(points)
    got = winding_numbers(pts, polys)
    for j, poly in enumerate(polys):
        assert np.array_equal(got[:, j], winding_number(pts, poly))
        for i, p in enumerate(pts):
            # the crossing rule and the angle sum agree away from the edges themselves
            d = poly - p
            assume(np.min(np.hypot(d[:, 0], d[:, 1])) > 1e-3)
            e = np.roll(poly, -1, axis=0) - poly
            tt = np.clip(((p - poly) * e).sum(1) / np.maximum((e * e).sum(1), 1e-300), 0, 1)
            assume(np.min(np.hypot(*(poly + tt[:, None] * e - p).T)) > 1e-3)
            assert got[i, j] == winding_naive(p, poly)


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(coord, coord), min_size=3, max_size=40), st.integers(0, 39), st.booleans(),
       st.floats(-0.5, 0.5))
def test_points_correspond_against_every_roll(pts, shift, flip, noise) -> None:
    a = Contour.polygon(pts)
    p = np.roll(np.array(pts), -(shift % len(pts)), axis=0) * (1 + noise)
    b = Contour.polygon(p[::-1] if flip else p)
    assert points_correspond(a, b) == points_correspond_naive(a, b)
    assert points_correspond(a, a) and points_correspond_naive(a, a)


def test_long_contours_use_the_fft_and_agree() -> None:
    rng = np.random.default_rng(4)
    ang = np.sort(rng.uniform(0, 2 * np.pi, 600))
    pts = np.column_stack([np.cos(ang), np.sin(ang)]) * (50 + rng.uniform(0, 5, 600))[:, None]
    a = Contour.polygon(pts)
    for k in (0, 1, 250):
        b = Contour.polygon(np.roll(pts, -k, axis=0))
        assert points_correspond(a, b) == points_correspond_naive(a, b) == (k == 0)


@pytest.mark.parametrize("pair", [("heart", "star"), ("ring", "square-in-square"), ("badge", "heart")])
def test_plan_is_stacked_arrays_with_consistent_records(pair) -> None:
    a, b = (_read(n) for n in pair)
    m = vecblend.morph(a, b)
    plan = m.plan
    assert isinstance(plan, MorphPlan)
    assert not plan.segments_a.flags.writeable and not plan.segments_b.flags.writeable
    assert plan.segments_a.shape == plan.segments_b.shape and plan.segments_a.shape[1:] == (4, 2)
    cs = plan.contours
    assert plan.contour_offsets[0] == 0 and plan.contour_offsets[-1] == len(plan.segments_a)
    assert [c.start for c in cs] == plan.contour_offsets[:-1].tolist()
    assert [c.stop for c in cs] == plan.contour_offsets[1:].tolist()
    assert [s.start for s in plan.shapes] == plan.shape_offsets[:-1].tolist()
    assert plan.closed.tolist() == [c.closed for c in cs]
    for c in cs:
        assert c.kind in ("matched", "grows", "shrinks")
        rows_a, rows_b = plan.segments_a[c.start:c.stop], plan.segments_b[c.start:c.stop]
        if c.kind == "grows":
            assert np.all(rows_a == rows_a[0, 0])  # from a point
        if c.kind == "shrinks":
            assert np.all(rows_b == rows_b[0, 0])  # to a point
    # sampling at the ends gives the stacked arrays themselves
    assert np.array_equal(m.sample(0.0).segments, plan.segments_a)
    assert np.array_equal(m.sample(1.0).segments, plan.segments_b)


def test_frames_are_views_into_one_read_only_array() -> None:
    m = vecblend.morph(_read("ring"), _read("square-in-square"))
    d = m.at(0.4)
    bases = {id(c.segments.base) for s in d.shapes for c in s.contours}
    assert len(bases) == 1
    with pytest.raises(ValueError):
        d.shapes[0].contours[0].segments[0, 0, 0] = 1.0
    # and they do not change when the morph is sampled again
    before = d.shapes[0].contours[0].segments.copy()
    m.at(0.9)
    assert np.array_equal(d.shapes[0].contours[0].segments, before)


def test_point_pins_hold_for_the_contours_they_lie_on() -> None:
    """A pin takes the place of A nearest its first point to the place of B nearest its
    second: half way, the in-between passes through the pin's midpoint."""
    heart, star = _read("heart"), _read("star")
    ha = heart.shapes[0].contours[0].segments[:, 0]
    sb = star.shapes[0].contours[0].segments[:, 0]
    pa, pb = ha[len(ha) // 2], sb[3]
    plain = vecblend.morph(heart, star).at(0.5)
    pinned = vecblend.morph(heart, star, pins=[(tuple(pa), tuple(pb))])
    mid = pinned.at(0.5)
    target = (pa + pb) / 2
    dist = lambda d: float(np.min(np.hypot(*(d.shapes[0].contours[0].segments[:, 0] - target).T)))  # noqa: E731
    assert dist(mid) < 1e-6 < dist(plain)
    kept = [c.pins for s in pinned.plan.shapes for c in s.contours]
    assert len(kept) == 1 and kept[0].shape == (1, 2, 2)


def test_pins_are_checked() -> None:
    heart, star = _read("heart"), _read("star")
    with pytest.raises(vecblend.CorrespondenceError, match="pin 0 'a' must be a point"):
        vecblend.morph(heart, star, pins=[((0, 0, 0), (1, 1))])
    with pytest.raises(vecblend.CorrespondenceError, match="needs the 'contour'"):
        vecblend.morph(heart, star, pins=[{"a": 3, "b": 4}])
    with pytest.raises(vecblend.CorrespondenceError, match=r"pin 0 \(\(500, 500\) -> \(120, 18\)\) lies on no matched contour"):
        vecblend.morph(heart, star, pins=[{"a": [500, 500], "b": [120, 18]}])
    with pytest.raises(TypeError):
        vecblend.morph(heart, star, _pins=[])


def test_shape_pairing_costs_match_the_pair_by_pair_definition() -> None:
    """The shape pairing's cost matrix, all pairs at once, against the definition pair by
    pair (centroids apart + size term + colour term; refused when one is filled and the
    other not, unless both are stroked): the same pairs on a mixed drawing."""
    import random

    from vecblend import config, parse_svg
    from vecblend.correspondence.pairing import BIG, assign, pair_shapes, shape_info

    rng = random.Random(5)
    ns = 'xmlns="http://www.w3.org/2000/svg"'

    def drawing(k):
        parts = []
        for _ in range(k):
            x, y, r = rng.uniform(10, 190), rng.uniform(10, 190), rng.uniform(3, 20)
            fill = rng.choice(["#d33", "#3d3", "#33d", "none"])
            stroke = rng.choice(["none", "#000"]) if fill != "none" else "#000"
            parts.append(f'<circle cx="{x:.2f}" cy="{y:.2f}" r="{r:.2f}" fill="{fill}" stroke="{stroke}"/>')
        return parse_svg(f'<svg {ns} width="200" height="200">{"".join(parts)}</svg>')

    a, b = drawing(9), drawing(7)
    ia, ib = [shape_info(a, s) for s in a.shapes], [shape_info(b, s) for s in b.shapes]
    cost = np.zeros((len(ia), len(ib)))
    for i, x in enumerate(ia):
        for j, y in enumerate(ib):
            pa, pb = a.shapes[i].paint, b.shapes[j].paint
            if (pa.fill is not None) != (pb.fill is not None) and not (pa.stroke is not None and pb.stroke is not None):
                cost[i, j] = BIG
                continue
            c = float(np.hypot(*(x.centroid - y.centroid))) + config.PAIR_SIZE_WEIGHT * abs(np.log(x.area / y.area))
            if x.colour is not None and y.colour is not None:
                c += config.PAIR_COLOUR_WEIGHT * float(np.linalg.norm(x.colour - y.colour))
            cost[i, j] = c
    assert pair_shapes(list(a.shapes), list(b.shapes), ia, ib) == assign(cost, config.PAIR_UNMATCHED)


@settings(max_examples=150, deadline=None)
@given(st.lists(st.lists(st.tuples(coord, coord), min_size=2, max_size=9), min_size=1, max_size=4),
       st.tuples(coord, coord), st.integers(0, 10**6), st.floats(1e-6, 5.0))
@example(polys=[[(0.0, 0.0), (0.0, 0.0)], [(0.0, 0.0), (0.0, 1.0)]], shift=(0.0, 9.882124549039874e-301), pick=0,
         nudge=1.0)  # (found in CI: the first polygon, one repeated point, set the rounding's scale)
def test_shifted_copy_finds_exactly_the_moved_copies(polys, shift, pick, nudge) -> None:
    from vecblend.geometry.polygon import shifted_copy

    a = [np.array(p, dtype=np.float64) for p in polys]
    b = [p + np.array(shift) for p in a]
    got = shifted_copy(a, b)
    assert got is not None and np.allclose(got, shift, atol=1e-9 * (1 + np.abs(shift).max()))
    # one vertex nudged off by more than rounding: not a moved copy
    k = pick % len(b)
    bad = [p.copy() for p in b]
    bad[k][pick % len(bad[k]), pick % 2] += nudge * (1 + float(np.abs(np.vstack(a)).max()) + float(np.abs(shift).max()))
    assert shifted_copy(a, bad) is None
    # another count of polygons or of vertices: not one either
    assert shifted_copy(a, b[:-1]) is None or len(a) == 1 and shifted_copy(a, []) is None
    assert shifted_copy(a, b[:k] + [np.vstack([b[k], b[k][:1]])] + b[k + 1:]) is None



def _circle(start_degrees: float) -> str:
    """A circle of radius 40 about (50, 50) in four cubic quarters from ``start_degrees``."""
    k = 4.0 / 3.0 * np.tan(np.pi / 8.0) * 40.0  # the handles' length
    th = np.radians(start_degrees + 90.0 * np.arange(5))
    pts = np.stack([50 + 40 * np.cos(th), 50 + 40 * np.sin(th)], axis=1)
    tan = np.stack([-np.sin(th), np.cos(th)], axis=1)
    d = f"M{pts[0, 0]:.6f} {pts[0, 1]:.6f}" + "".join(
        "C" + " ".join(f"{v:.6f}" for v in (*(pts[i] + k * tan[i]), *(pts[i + 1] - k * tan[i + 1]), *pts[i + 1]))
        for i in range(4)) + "Z"
    return f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><path d="{d}"/></svg>'


def test_nodes_of_the_same_count_that_do_not_belong_together_are_matched_when_asked() -> None:
    """The same circle drawn with four nodes, at 0/90/180/270 degrees in A and at 45/135/...
    in B: the same node count, wound alike, no turn of the nodes clearly closer, so by default
    they blend node to node — each node along a chord, and the middle frame is a smaller,
    squarish ring (font masters so drawn thin mid-way: interpolatable's "underweight"). With
    ``as_drawn=False`` they are matched like any pair, and the middle frame is the circle."""
    a, b = vecblend.parse_svg(_circle(0.0)), vecblend.parse_svg(_circle(45.0))
    ca, cb = a.shapes[0].contours[0], b.shapes[0].contours[0]
    assert len(ca) == len(cb) == 4 and points_correspond(ca, cb)  # what the default trusts

    def radii(m: vecblend.Morph) -> NDArray[np.float64]:
        ring = flatten_all(m.at(0.5).shapes[0].contours)[0]
        return np.hypot(*(ring - 50.0).T)

    kept, matched = (vecblend.morph(a, b, path="linear", **kw) for kw in ({}, {"as_drawn": False}))
    assert radii(kept).min() < 38.0  # the chords' middles: 40·cos 22.5° = 37.0
    assert np.abs(radii(matched) - 40.0).max() < 0.5
    for m in (kept, matched):  # the ends are the drawings either way
        assert m.at(0.0) is a and m.at(1.0) is b
        for side in m.compatible_shapes():
            assert np.abs(np.hypot(*(flatten_all(side[0].contours)[0] - 50.0).T) - 40.0).max() < 0.1


def _axis_top(ring: NDArray[np.float64], at: float) -> float:
    """The least y where a polygon crosses the vertical line x = at (the top in SVG)."""
    p, q = ring, np.roll(ring, -1, axis=0)
    hit = (p[:, 0] - at) * (q[:, 0] - at) <= 0
    f = (at - p[hit, 0]) / np.where(q[hit, 0] != p[hit, 0], q[hit, 0] - p[hit, 0], 1.0)
    return float(np.min(p[hit, 1] + f * (q[hit, 1] - p[hit, 1])))


def test_a_symmetric_contour_is_matched_through_its_axis() -> None:
    """Heart and star are both mirror-symmetric about the vertical line through their boxes:
    the heart's notch (its top crossing of the axis) goes to the star's top point, so the
    middle frame crosses the axis halfway between them, and the frame is symmetric."""
    a, b = _read("heart"), _read("star")
    m = vecblend.morph(a, b)
    assert m.plan.shapes[0].mirror == "vertical"
    ra, rb = flatten_all(a.shapes[0].contours)[0], flatten_all(b.shapes[0].contours)[0]
    xa, xb = (ra[:, 0].min() + ra[:, 0].max()) / 2, (rb[:, 0].min() + rb[:, 0].max()) / 2
    mid = flatten_all(m.at(0.5).shapes[0].contours)[0]
    xm = (xa + xb) / 2
    want = (_axis_top(ra, xa) + _axis_top(rb, xb)) / 2
    assert abs(_axis_top(mid, xm) - want) < 0.01 * float(np.ptp(rb[:, 1]))
    mirrored = mid * [-1.0, 1.0] + [2 * xm, 0.0]
    from scipy.spatial import cKDTree
    assert cKDTree(mirrored).query(mid)[0].max() < 1e-6 * float(np.ptp(mid))


def test_a_symmetric_correspondence_whose_straight_frames_knot_is_not_kept() -> None:
    """Data.ai's and Broadcom's icons are both mirror-symmetric, but the symmetric
    correspondence's straight in-betweens knot: on the straight-line path the plan takes
    the search's own correspondence, and no in-between knots; when a mesh path follows
    (the default) the symmetric one is kept, marked, for a mirror-symmetric mesh."""
    from vecblend.knots import knots

    icons = SAMPLES.parent / "tests" / "data" / "icons"
    a, b = (vecblend.read_svg(icons / f"{n}.svg") for n in ("datadotai", "broadcom"))
    m = vecblend.morph(a, b, path="linear")
    assert m.plan.shapes[0].mirror is None
    assert not any(knots(m.at(t)) for t in np.linspace(0.1, 0.9, 9))
    kept = vecblend.morph(a, b).plan.shapes[0]
    assert kept.mirror == "vertical" and kept.mirror_knots
