"""Path data parsing: grammar cases, error recovery, and properties against svgpathtools."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from svgpathtools import parse_path

from vecblend import Contour
from vecblend.svg.pathdata import arc_to_cubics, parse_path_data
from vecblend.svg.write import fmt, path_data


def ends(d: str) -> list[list[float]]:
    return [seg[:, 3].tolist() for seg, _ in parse_path_data(d).subpaths]


@pytest.mark.parametrize(
    "d, expected",
    [
        ("M1.5.5l2 2", [[[3.5, 2.5]]]),
        ("M0,0L10-5", [[[10, -5]]]),
        ("M0 0 10 0 10 10", [[[10, 0], [10, 10]]]),  # implicit lineto after moveto
        ("m1 1 2 0 0 2", [[[3, 1], [3, 3]]]),  # relative implicit
        ("M0 0h5v5H0V0", [[[5, 0], [5, 5], [0, 5], [0, 0]]]),
        ("M0 0h1e1v.5e1", [[[10, 0], [10, 5]]]),
        ("M0 0l1-1-1-1", [[[1, -1], [0, -2]]]),
        ("M0 0L1 1M5 5L6 6", [[[1, 1]], [[6, 6]]]),
    ],
)
def test_grammar(d: str, expected: list) -> None:
    assert ends(d) == expected


def test_arc_flags_written_together() -> None:
    spaced = parse_path_data("M0 0a5 5 0 0 1 10 0").subpaths[0][0]
    packed = parse_path_data("M0 0a5 5 0 0110 0").subpaths[0][0]
    assert np.array_equal(spaced, packed)
    assert np.allclose(packed[-1, 3], [10, 0])


def test_close_and_continue() -> None:
    pd = parse_path_data("M0 0h4v4z l1 1")
    (a, ca), (b, cb) = pd.subpaths
    assert ca and not cb
    assert a[-1, 3].tolist() == [0, 0]  # Z drew the closing line
    assert b[0, 0].tolist() == [0, 0] and b[0, 3].tolist() == [1, 1]  # drawing after Z starts at the start


def test_closed_dot() -> None:
    (seg, closed), = parse_path_data("M3 4z").subpaths
    assert closed and seg.shape == (1, 4, 2) and np.all(seg == [3, 4])


def test_smooth_reflection() -> None:
    seg = parse_path_data("M0 0C0 1 1 1 1 0S2 -1 2 0").subpaths[0][0]
    assert seg[1, 1].tolist() == [1, -1]  # reflection of (1, 1) about (1, 0)
    q = parse_path_data("M0 0Q1 1 2 0T4 0").subpaths[0][0]
    # the T control point is (3, -1): the cubic handles are at 2/3 towards it
    assert np.allclose(q[1, 1], [2 + 2 / 3, -2 / 3]) and np.allclose(q[1, 2], [4 - 2 / 3, -2 / 3])


@pytest.mark.parametrize(
    "d, kept, message",
    [
        ("M0 0L10 0L", 1, "expected a number"),
        ("M0 0L10 0 x 5", 1, "expected a number"),
        ("M0 0Z 5 5", 1, "expected a command"),  # the dot before the error stays
        ("L0 0", 0, "must start with a moveto"),
        ("M0 0A1 1 0 2 0 5 5", 0, "arc flag"),
    ],
)
def test_errors_keep_what_came_before(d: str, kept: int, message: str) -> None:
    pd = parse_path_data(d)
    assert message in (pd.error or "")
    assert sum(len(s) for s, _ in pd.subpaths) == kept


def test_arc_is_on_the_ellipse() -> None:
    # a half ellipse rx=10, ry=5 rotated 30°: every cubic point at t in (0, 1) lies on it
    segs = np.array(arc_to_cubics(0, 0, 10, 5, 30, False, True, 17.32050807568877, 10.0)).reshape(-1, 4, 2)
    t = np.linspace(0, 1, 21)[:, None]
    phi = math.radians(30)
    worst = 0.0
    for s in segs:
        p = ((1 - t) ** 3) * s[0] + 3 * ((1 - t) ** 2) * t * s[1] + 3 * (1 - t) * t * t * s[2] + t**3 * s[3]
        c = np.array([8.660254037844386, 5.0])  # the centre: midpoint of the chord here
        d = p - c
        x = d[:, 0] * math.cos(phi) + d[:, 1] * math.sin(phi)
        y = -d[:, 0] * math.sin(phi) + d[:, 1] * math.cos(phi)
        worst = max(worst, float(np.max(np.abs(np.hypot(x / 10, y / 5) - 1))))
    assert worst < 3e-4


def test_arc_radii_scaled_up_and_zero_radius() -> None:
    # radius too small for the chord: scaled so that the arc is a half circle
    segs = np.array(arc_to_cubics(0, 0, 1, 1, 0, False, True, 10, 0)).reshape(-1, 4, 2)
    assert np.allclose(segs[-1, 3], [10, 0])
    assert abs(segs[:, :, 1].min() + 5) < 0.1 or abs(segs[:, :, 1].max() - 5) < 0.1
    line = arc_to_cubics(0, 0, 0, 3, 0, False, True, 6, 0)
    assert line == [[0, 0, 2, 0, 4, 0, 6, 0]]
    assert arc_to_cubics(1, 1, 3, 3, 0, False, True, 1, 1) == []


# --- properties -------------------------------------------------------------------------

coord = st.floats(-1000, 1000, allow_nan=False).map(lambda v: round(v, 3))
point = st.tuples(coord, coord)
command = st.one_of(
    st.tuples(st.just("L"), point),
    st.tuples(st.just("C"), st.tuples(point, point, point)),
    st.tuples(st.just("Q"), st.tuples(point, point)),
    st.tuples(st.just("H"), coord),
    st.tuples(st.just("V"), coord),
)
subpath = st.tuples(point, st.lists(command, min_size=1, max_size=8), st.booleans())


def commands_over(c):
    p = st.tuples(c, c)
    return st.one_of(
        st.tuples(st.just("L"), p),
        st.tuples(st.just("C"), st.tuples(p, p, p)),
        st.tuples(st.just("Q"), st.tuples(p, p)),
        st.tuples(st.just("H"), c),
        st.tuples(st.just("V"), c),
    )


# integer coordinates: relative and absolute forms are then exactly the same numbers
icoord = st.integers(-1000, 1000).map(float)
isubpath = st.tuples(st.tuples(icoord, icoord), st.lists(commands_over(icoord), min_size=1, max_size=8), st.booleans())


def to_text(subpaths, relative: bool) -> str:
    out = []
    for start, cmds, closed in subpaths:
        out.append(f"M{start[0]} {start[1]}")
        cur = start
        for name, args in cmds:
            if name in "HV":
                v = args - (cur[0] if name == "H" else cur[1]) if relative else args
                out.append(f"{name.lower() if relative else name}{v!r}")
                cur = (args, cur[1]) if name == "H" else (cur[0], args)
                continue
            pts = [args] if name == "L" else list(args)
            txt = " ".join(f"{(p[0] - cur[0]) if relative else p[0]!r},{(p[1] - cur[1]) if relative else p[1]!r}" for p in pts)
            out.append(f"{name.lower() if relative else name}{txt}")
            cur = pts[-1]
        if closed:
            out.append("Z")
    return " ".join(out)


@settings(max_examples=150, deadline=None)
@given(st.lists(subpath, min_size=1, max_size=3))
def test_matches_svgpathtools(subpaths) -> None:
    """Every point of our cubics lies on svgpathtools' parse of the same data."""
    d = to_text(subpaths, relative=False)
    ours = parse_path_data(d)
    assert ours.error is None
    ref = parse_path(d)
    ts = np.linspace(0, 1, 5)
    mine = [
        ((1 - t) ** 3) * s[0] + 3 * ((1 - t) ** 2) * t * s[1] + 3 * (1 - t) * t * t * s[2] + t**3 * s[3]
        for seg, _ in ours.subpaths
        for s in seg
        if not np.all(s == s[0])
        for t in ts
    ]
    # svgpathtools drops zero-length closing lines; we drop the same (all points equal)
    theirs = [seg.point(t) for seg in ref if len(set(seg.bpoints())) > 1 for t in ts]
    # svgpathtools drops zero-length closing lines; compare the sets of points in order
    theirs_xy = np.array([[p.real, p.imag] for p in theirs])
    mine_xy = np.array(mine)
    assert len(mine_xy) == len(theirs_xy)
    assert np.allclose(mine_xy, theirs_xy, atol=1e-6)


@settings(max_examples=150, deadline=None)
@given(st.lists(isubpath, min_size=1, max_size=3))
def test_relative_equals_absolute(subpaths) -> None:
    a = parse_path_data(to_text(subpaths, relative=False))
    r = parse_path_data(to_text(subpaths, relative=True))
    assert len(a.subpaths) == len(r.subpaths)
    for (x, cx), (y, cy) in zip(a.subpaths, r.subpaths):
        assert cx == cy and np.allclose(x, y, atol=1e-6)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.lists(st.tuples(st.floats(-1e6, 1e6), st.floats(-1e6, 1e6)), min_size=2, max_size=12), st.booleans()), min_size=1, max_size=3))
def test_write_then_parse_is_exact(polys) -> None:
    contours = [Contour.polygon(np.array(p), closed=c) for p, c in polys]
    back = parse_path_data(path_data(contours))
    assert back.error is None and len(back.subpaths) == len(contours)
    for c, (seg, closed) in zip(contours, back.subpaths):
        assert closed == c.closed
        # the nodes are exact (shortest round-trip formatting); handles recomputed at thirds
        assert np.array_equal(seg[:, 0], c.segments[:, 0]) and np.array_equal(seg[:, 3], c.segments[:, 3])


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_fmt_round_trips(v: float) -> None:
    assert float(fmt(v)) == v or (v == 0 and float(fmt(v)) == 0)
