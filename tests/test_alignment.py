"""Alignment before matching and mirror symmetry (issue: morphs a designer would pick)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

from vecblend import morph, parse_svg, read_svg
from vecblend.geometry.polygon import flatten
from vecblend.knots import knots
from vecblend.model import Contour, Drawing, apply_affine
from vecblend.geometry.bezier import split

SAMPLES = Path(__file__).resolve().parent.parent / "svg_samples"


def _points(d: Drawing, per: int = 24) -> np.ndarray:
    return np.vstack([flatten(c, per) for s in d.shapes for c in s.contours])


def _hausdorff(p: np.ndarray, q: np.ndarray) -> float:
    return float(max(cKDTree(q).query(p)[0].max(), cKDTree(p).query(q)[0].max()))


def _diag(p: np.ndarray) -> float:
    return float(np.hypot(*np.ptp(p, axis=0)))


def _moved(d: Drawing, m: tuple[float, ...], seed: int) -> Drawing:
    """``d`` moved by the affine ``m`` and re-noded: a segment split, the start rotated."""
    rng = np.random.default_rng(seed)
    shapes = []
    for s in d.shapes:
        cs = []
        for c in s.contours:
            seg = [x for x in apply_affine(m, c.segments)]
            k = int(rng.integers(len(seg)))
            seg[k:k + 1] = list(split(seg[k], float(rng.uniform(0.3, 0.7))))
            r = int(rng.integers(len(seg)))
            cs.append(Contour(np.array(seg[r:] + seg[:r]), c.closed))
        shapes.append(s.__class__(tuple(cs), s.paint, s.transform, s.groups, s.id))
    return d.replace(shapes=tuple(shapes))


def test_an_affine_copy_blends_as_the_map_halfway() -> None:
    a = read_svg(SAMPLES / "heart.svg")
    th = np.radians(35)
    lin = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]]) @ np.array([[1.2, 0.1], [0.0, 0.85]])
    c = np.array([120.0, 120.0])
    off = c - lin @ c + [7, -4]
    m = (lin[0, 0], lin[1, 0], lin[0, 1], lin[1, 1], off[0], off[1])
    b = _moved(a, m, 1)
    mo = morph(a, b, alignment="match")  # aligned to match, blended as drawn
    assert mo.plan.shapes[0].alignment.aligned
    half = tuple((np.array(m) + np.array([1, 0, 0, 1, 0, 0])) / 2)
    ideal = apply_affine(half, _points(a))
    err = _hausdorff(_points(mo.at(0.5)), ideal) / _diag(ideal)
    assert err < 0.01
    # by default the turn is blended as a turn: the polar half way, R(th/2) (I + S) / 2
    u, sv, vt = np.linalg.svd(lin)
    stretch = vt.T @ np.diag(sv) @ vt
    c2, s2 = np.cos(th / 2), np.sin(th / 2)
    turned = np.array([[c2, -s2], [s2, c2]]) @ (np.eye(2) + stretch) / 2
    got = _points(morph(a, b).at(0.5), 96)
    want = _points(a, 96) @ turned.T
    centred = lambda p: p - (p.min(axis=0) + p.max(axis=0)) / 2  # noqa: E731
    assert _hausdorff(centred(got), centred(want)) / _diag(want) < 0.01
    # the same drawings matched where they are drawn are further off
    plain = morph(a, b, alignment="none")
    assert not plain.plan.shapes[0].alignment.aligned
    assert _hausdorff(_points(plain.at(0.5)), ideal) / _diag(ideal) > 2 * err


def test_different_drawings_are_not_aligned() -> None:
    mo = morph(read_svg(SAMPLES / "heart.svg"), read_svg(SAMPLES / "star.svg"))
    assert not mo.plan.shapes[0].alignment.aligned


def test_heart_to_star_stays_symmetric() -> None:
    mo = morph(read_svg(SAMPLES / "heart.svg"), read_svg(SAMPLES / "star.svg"))
    for t in (0.25, 0.5, 0.75):
        p = _points(mo.at(t))
        lo, hi = p.min(axis=0), p.max(axis=0)
        mirrored = p * [-1, 1] + [lo[0] + hi[0], 0]
        assert _hausdorff(p, mirrored) / _diag(p) < 0.01, t


def _bar(x: float, y: float, w: float, h: float) -> Drawing:
    return parse_svg(f'<svg xmlns="http://www.w3.org/2000/svg" width="200" height="200">'
                     f'<rect x="{x}" y="{y}" width="{w}" height="{h}"/></svg>')


def test_a_bar_turned_a_quarter_turns_with_the_intrinsic_path() -> None:
    a, b = _bar(50, 90, 100, 20), _bar(90, 50, 20, 100)
    mo = morph(a, b, path="intrinsic")
    assert abs(abs(mo.plan.shapes[0].alignment.angle) - np.pi / 2) < 0.05
    p = _points(mo.at(0.5))
    # turned rigidly, the bar keeps its length (the diagonal of 100 x 20); squashed, it
    # would pass through a square of about 60 x 60
    span = max(np.hypot(*(p - q).T).max() for q in p)
    assert abs(span - np.hypot(100, 20)) < 3


def test_symmetric_pairs_pair_mirror_images() -> None:
    # A: one dot on the axis; B: two dots mirroring each other: neither B dot may take the
    # A dot alone (the in-between would lean); both grow and the A dot shrinks
    a = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">'
                  '<path d="M10 10H90V90H10Z M45 45H55V55H45Z" fill-rule="evenodd"/></svg>')
    b = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">'
                  '<path d="M10 10H90V90H10Z M25 45H35V55H25Z M65 45H75V55H65Z" fill-rule="evenodd"/></svg>')
    mo = morph(a, b)
    p = _points(mo.at(0.5))
    assert _hausdorff(p, p * [-1, 1] + [100, 0]) / _diag(p) < 0.01


def test_leftover_contours_shrink_inside_their_partner() -> None:
    """Three squares in one path to one drop: the two squares left over shrink to points
    inside the drop, and no frame leaves the two drawings' boxes (the affine fit from the
    one matched pair used to carry one of them to y = -155)."""
    a = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="240" height="240">'
                  '<path d="M20 20H80V80H20Z M160 20H220V80H160Z M90 150H150V210H90Z"/></svg>')
    b = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="240" height="240">'
                  '<path d="M120 20C120 20 190 110 190 150A70 70 0 0 1 50 150C50 110 120 20 120 20Z"/></svg>')
    mo = morph(a, b)
    left = [c for c in mo.plan.contours if c.kind == "shrinks"]
    assert len(left) == 2
    from vecblend.geometry.polygon import winding_numbers

    drop = flatten(b.shapes[0].contours[0], 32)
    for c in left:
        assert winding_numbers(np.array([c.recipe_b.point]), [drop])[0, 0] != 0
    box = np.array([min(a.bounds()[0], b.bounds()[0]), min(a.bounds()[1], b.bounds()[1]),
                    max(a.bounds()[2], b.bounds()[2]), max(a.bounds()[3], b.bounds()[3])])
    for t in np.linspace(0, 1, 21):
        x0, y0, x1, y1 = mo.at(float(t)).bounds()
        assert x0 >= box[0] - 1e-9 and y0 >= box[1] - 1e-9 and x1 <= box[2] + 1e-9 and y1 <= box[3] + 1e-9


def test_a_moved_copy_is_aligned_by_its_shift_and_proved_knot_free() -> None:
    """A shape that only moves (unchanged parts of a drawing, clones of a symbol) is aligned
    by exactly its shift, without the turn search, and its straight path is a move: proved
    knot-free at every t; its frames are A moved."""
    a = read_svg(SAMPLES / "ring.svg")
    shift = (37.5, -12.25)
    b = a.replace(shapes=tuple(dataclasses.replace(s, contours=tuple(c.transformed((1, 0, 0, 1, *shift))
                                                                     for c in s.contours)) for s in a.shapes))
    mo = morph(a, b)
    al = mo.plan.shapes[0].alignment
    assert al.aligned and np.allclose(al.matrix, (1, 0, 0, 1, *shift), atol=1e-12) and al.residual == 0.0
    assert [p.path for p in mo.paths] == ["linear"] * len(mo.paths)
    assert all(p.reason == "proved knot-free" for p in mo.paths)
    for t in (0.25, 0.5, 0.8):
        got = _points(mo.at(t))
        want = _points(a) + t * np.array(shift)
        assert _hausdorff(got, want) < 1e-9 * _diag(want)


def test_a_correspondence_that_stands_still_at_a_node_keeps_the_mirror() -> None:
    """Where the symmetric correspondence stands still at a node of one drawing while the
    other moves, both ends of that stand-still are matched places: the mirror image of a
    stand-still's first end is the last end of its image, and taking the first end alone
    left a place without its image (rows that did not pair; 20% and 3% lopsided halfway)."""
    icons = Path(__file__).resolve().parent / "data" / "icons"
    for a, b in (("audiobookshelf", "mitsubishi"), ("observable", "instapaper")):
        p = _points(morph(read_svg(icons / f"{a}.svg"), read_svg(icons / f"{b}.svg")).at(0.5))
        lo, hi = p.min(axis=0), p.max(axis=0)
        mirrored = p * [-1, 1] + [lo[0] + hi[0], 0]
        assert _hausdorff(p, mirrored) / _diag(p) < 0.01, (a, b)


def test_outlines_on_the_axis_are_cut_in_two_to_pair_with_mirrored_couples() -> None:
    """Outlines on the mirror axis on one side, mirrored couples on the other: no pairing
    of mirror orbits exists, and the plain pairing left the middle frame 17% lopsided (the
    drop's partner bar taken, the other bar grown from a point beside it). The outlines on the axis are cut in two along it; the halves pair with the
    couples, and the in-betweens stay symmetric. Other masters are cut alike (transfer)."""
    icons = Path(__file__).resolve().parent / "data" / "icons"
    ns = 'xmlns="http://www.w3.org/2000/svg" width="100" height="100"'
    drop = parse_svg(f'<svg {ns}><path d="M50 10C80 40 80 90 50 90C20 90 20 40 50 10Z"/></svg>')
    bars = parse_svg(f'<svg {ns}><path d="M20 20H40V80H20Z M60 20H80V80H60Z"/></svg>')
    framed = parse_svg(f'<svg {ns}><path d="M10 10H90V90H10Z M30 30V70H70V30Z M40 40H60V60H40Z"/></svg>')
    squares = parse_svg(f'<svg {ns}><path d="M5 20H45V60H5Z M55 20H95V60H55Z"/></svg>')
    for a_name, b_name, a, b in (("viblo", "tablecheck", read_svg(icons / "viblo.svg"), read_svg(icons / "tablecheck.svg")),
                                 ("drop", "bars", drop, bars), ("frame, hole and island", "squares", framed, squares)):
        m = morph(a, b)
        shape = m.plan.shapes[0]
        assert (shape.halved_a or shape.halved_b) and shape.mirror == "vertical", (a_name, b_name)
        for t in (0.25, 0.5, 0.75):
            # every segment evaluated along it (flatten keeps only a line's ends: its mirror
            # image's nodes along the same line would look far away)
            seg = np.vstack([c.segments for s in m.at(t).shapes for c in s.contours])
            u = np.linspace(0.0, 1.0, 24)[None, :, None]
            p = ((1 - u) ** 3 * seg[:, None, 0] + 3 * (1 - u) ** 2 * u * seg[:, None, 1]
                 + 3 * (1 - u) * u * u * seg[:, None, 2] + u ** 3 * seg[:, None, 3]).reshape(-1, 2)
            lo, hi = p.min(axis=0), p.max(axis=0)
            assert _hausdorff(p, p * [-1, 1] + [lo[0] + hi[0], 0]) / _diag(p) < 0.01, (a_name, b_name, t)
        for t in np.linspace(0.0, 1.0, 17)[1:-1]:
            assert knots(m.at(float(t))) == [], (a_name, b_name, t)
        for side, d in ((0, a), (1, b)):
            for x, y in zip(m.transfer(d, side), m.compatible_shapes()[side]):
                assert len(x.contours) == len(y.contours)
                for cx, cy in zip(x.contours, y.contours):
                    np.testing.assert_allclose(cx.segments, cy.segments, atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(1.0, 10.0), min_size=2, max_size=12), st.floats(-5.0, 5.0), st.booleans(),
       st.sampled_from([0.0, 0.3, 0.6]))
def test_a_shape_cut_in_two_at_its_axis_fills_what_it_filled(radii, at, node_on_axis, hole) -> None:
    """A star symmetric about the vertical line x = at (its nodes on the axis or not), with
    a hole across the axis or not: the pieces on either side (a C each, with the hole)
    keep the direction, split the area evenly, mirror each other and meet the axis
    exactly."""
    from vecblend.correspondence.symmetry import Mirror, axis_halves, joined
    from vecblend.geometry.polygon import signed_area

    n = len(radii)
    # angles on the right half-turn, mirrored onto the left; top and bottom on the axis
    ang = np.pi / 2 - np.pi * (np.arange(1, n + 1) / (n + 1))
    right = np.column_stack([np.cos(ang), np.sin(ang)]) * np.array(radii)[:, None]
    half = np.vstack([[[0.0, 12.0]], right, [[0.0, -12.0]]]) if node_on_axis else right
    left = (half * [-1, 1])[::-1][1:-1] if node_on_axis else (half * [-1, 1])[::-1]
    poly = np.vstack([half, left]) + [at, 0.0]
    contours = [Contour.polygon(poly[::-1])]  # counterclockwise
    if hole:  # a diamond well inside (the star holds a disc of half its least radius), turning the other way
        contours.append(Contour.polygon(np.array([[0, -1], [-1, 0], [0, 1], [1, 0]]) * hole * 0.5 * min(radii) + [at, 0.0]))
    m = Mirror("vertical", at)
    halves = axis_halves(contours, list(range(len(contours))), m)
    assert halves is not None and len(halves) == 2
    h1, h2 = (joined(contours, h, m) for h in halves)
    area = sum(signed_area(flatten(c)) for c in contours)
    a1, a2 = signed_area(flatten(h1)), signed_area(flatten(h2))
    assert np.sign(a1) == np.sign(a2) == np.sign(area)
    np.testing.assert_allclose([a1 + a2, a1 - a2], [area, 0.0], atol=1e-9 * abs(area))
    assert flatten(h1)[:, 0].max() <= at and flatten(h2)[:, 0].min() >= at  # the first on the low side
    for h in (h1, h2):
        on = np.isclose(h.segments[:, 0, 0], at, atol=1e-9)
        assert np.all(h.segments[on, 0, 0] == at)
    p1, p2 = flatten(h1), flatten(h2)
    assert _hausdorff(p1 * [-1, 1] + [2 * at, 0], p2) < 1e-9 * _diag(poly)


def test_crossings_at_one_place_leave_the_shape_whole() -> None:
    """A hole touching its outline where both cross the axis: which stretches of the axis
    run through the fill is not told by the crossings' order, so no cut."""
    from vecblend.correspondence.symmetry import Mirror, axis_halves

    square = Contour.polygon([(0, 0), (4, 0), (4, 4), (0, 4)])
    hole = Contour.polygon([(2, 4), (1, 3), (2, 2), (3, 3)][::-1])
    m = Mirror("vertical", 2.0)
    assert axis_halves([square, hole], [0, 1], m) is None
    assert axis_halves([square, Contour.polygon([(2, 3.5), (1, 3), (2, 2), (3, 3)][::-1])], [0, 1], m) is not None


def test_contours_whose_nodes_happen_to_correspond_keep_the_mirror() -> None:
    """In a symmetric pair, a contour pair with the same node count and start is no longer
    kept as drawn: its nodes' correspondence need not commute with the mirror (instructure
    → substack: 3.5% lopsided halfway), and the symmetric averaging makes one that does."""
    icons = Path(__file__).resolve().parent / "data" / "icons"
    m = morph(read_svg(icons / "instructure.svg"), read_svg(icons / "substack.svg"))
    assert m.plan.shapes[0].mirror == "vertical"
    seg = np.vstack([c.segments for s in m.at(0.5).shapes for c in s.contours])
    u = np.linspace(0.0, 1.0, 24)[None, :, None]
    p = ((1 - u) ** 3 * seg[:, None, 0] + 3 * (1 - u) ** 2 * u * seg[:, None, 1]
         + 3 * (1 - u) * u * u * seg[:, None, 2] + u ** 3 * seg[:, None, 3]).reshape(-1, 2)
    lo, hi = p.min(axis=0), p.max(axis=0)
    assert _hausdorff(p, p * [-1, 1] + [lo[0] + hi[0], 0]) / _diag(p) < 0.01
