"""Correspondence: the kernels against brute force, the invariants, pins, and compatible
outlines."""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vecblend import Contour, CorrespondenceError, parse_svg
from vecblend.correspondence import correspond
from vecblend.correspondence import _kernels as K
from vecblend.correspondence.compatible import make_compatible
from vecblend.correspondence.merge import align_offset, circle_positions, merge_order, resample
from vecblend.correspondence.work import DEFAULT_PARAMS, PURE_1992, WorkParams
from vecblend.geometry.bezier import evaluate

from . import naive
from .conftest import SAMPLES

RNG_SEEDS = range(6)


def polygon(rng, k: int, noise: float = 0.35) -> np.ndarray:
    """A random star-ish simple polygon."""
    ang = np.sort(rng.uniform(0, 2 * np.pi, k))
    r = 1 + noise * rng.uniform(-1, 1, k)
    return np.column_stack([r * np.cos(ang), r * np.sin(ang)]) + rng.normal(0, 0.2, 2)


def check_path(pairs: np.ndarray, m: int, n: int, closed: bool) -> None:
    """A monotone path of unit steps covering every vertex of both."""
    assert set(pairs[:, 0].tolist()) == set(range(m)) and set(pairs[:, 1].tolist()) == set(range(n))
    if closed:
        nxt = np.roll(pairs, -1, axis=0)
        steps = np.column_stack([(nxt[:, 0] - pairs[:, 0]) % m, (nxt[:, 1] - pairs[:, 1]) % n])
        assert steps.sum(axis=0).tolist() == [m, n]
    else:
        assert pairs[0].tolist() == [0, 0] and pairs[-1].tolist() == [m - 1, n - 1]
        steps = np.diff(pairs, axis=0)
    assert all(tuple(x) in ((1, 1), (1, 0), (0, 1)) for x in steps.tolist())


def oracle_cost(c, a, b, closed: bool, params=DEFAULT_PARAMS) -> float:
    """The brute-force model's work of the path the kernel found (paths may tie)."""
    m, n = len(a), len(b)
    nodes = [tuple(int(v) for v in c.pairs[0])]
    for i, j in c.pairs[1:].tolist() + ([c.pairs[0].tolist()] if closed else []):
        pi, pj = nodes[-1]
        nodes.append((pi + (i - pi) % m, pj + (j - pj) % n))
    return naive.path_cost(a, b, nodes, closed, params)


# --- the bending term --------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(4))
def test_bend_work_matches_both_oracles(seed: int) -> None:
    rng = np.random.default_rng(seed)
    p = DEFAULT_PARAMS
    for _ in range(40):
        v = rng.normal(size=(4, 2))
        zero = rng.integers(-1, 4)
        if zero >= 0:
            v[zero] = 0.0  # a collapsed edge in one shape
        got = K.bend_work(*v.ravel(), p.vector())
        want = naive.bend_exact(v[0], v[1], v[2], v[3], p)
        assert got == pytest.approx(want, rel=1e-9, abs=1e-12)
        dth, over, fold = naive.bend_sampled(v[0], v[1], v[2], v[3], p, samples=4001)
        sampled = p.k_b * (dth + p.m_b * over) ** 2 + (p.p_b if fold else 0.0)
        if abs(got - sampled) > 1e-2 * (1 + sampled):  # sampling resolves angles to ~1e-3
            # only borderline folds (tangent to the zero angle) may disagree
            assert abs((got - sampled) % p.p_b) < 1e-2 or abs(abs(got - sampled) - p.p_b) < 1.0


@pytest.mark.parametrize("closed", [True, False])
@pytest.mark.parametrize("e_b, e_s", [(2.0, 2.0), (1.5, 2.0), (2.0, 1.5)])
@pytest.mark.parametrize("threaded", [False, True])
def test_fast_bend_tables_match_the_general_ones(closed: bool, e_b: float, e_s: float, threaded: bool,
                                                 monkeypatch) -> None:  # fmt: skip
    """bend_tables (edge angles computed once; zero-edge pairs patched by bend_general)
    against bend_general on every entry, on random polygons with repeated vertices
    (zero-length edges) and straight runs, for the default exponents (the fast kernel's)
    and others (taken from the general kernel), in one thread or split over two. (A vertex
    whose edges lie exactly on each other, a spike, sits on the fold boundary: there the
    two may differ by p_b.)"""
    from vecblend import config
    from vecblend.correspondence.work import WorkParams, bend_tables

    monkeypatch.setattr(config, "THREADED_ENTRIES", 1 if threaded else 10**12)
    params = WorkParams.from_kwargs(DEFAULT_PARAMS, e_b=e_b, e_s=e_s)
    p = params.vector()
    rng = np.random.default_rng(11)
    for m, n in ((7, 9), (13, 6), (30, 30)):
        a = rng.normal(size=(m, 2))
        b = rng.normal(size=(n, 2))
        a[3] = a[2]  # a zero edge
        b[1] = (b[0] + b[2]) / 2  # a straight vertex
        ax, ay, bx, by = a[:, 0].copy(), a[:, 1].copy(), b[:, 0].copy(), b[:, 1].copy()
        la = np.hypot(np.roll(ax, -1) - ax, np.roll(ay, -1) - ay)
        lb = np.hypot(np.roll(bx, -1) - bx, np.roll(by, -1) - by)
        if not closed:
            la[-1] = lb[-1] = 0.0
        fast, _ = bend_tables(ax, ay, bx, by, la, lb, closed, p)
        ref = np.full((m, n + 1, 6), np.nan)
        everything = np.ones(m, bool), np.ones(n, bool)
        assert K.bend_general(ax, ay, bx, by, closed, p, *everything, ref) == K.OK
        np.testing.assert_allclose(fast[..., :5], ref[..., :5], rtol=1e-9, atol=1e-9)
        # column 0 repeats column n: pair (i, j) sits in column j + 1
        np.testing.assert_array_equal(fast[:, 0], fast[:, n])
        np.testing.assert_allclose(fast[..., 5], ref[..., 5], rtol=1e-12, atol=1e-15)
        # table 5: the stretching work of matching A's forward edge i with B's edge j
        for i in range(m - (0 if closed else 1)):
            for j in range(n - (0 if closed else 1)):
                assert fast[i, j + 1, 5] == pytest.approx(naive.stretch(la[i], lb[j], params), rel=1e-12, abs=1e-15)


finite = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e150, max_value=1e150)


def _ulps_apart(got: float, want: float) -> float:
    return abs(got - want) / math.ulp(abs(want)) if want != 0.0 else (0.0 if got == 0.0 else math.inf)


@given(finite, finite)
@settings(max_examples=2000, deadline=None)
def test_own_arctangent_matches_the_c_library(y: float, x: float) -> None:
    """The bend tables' arctangent against math.atan2: within 4 ulp, signed zeros alike."""
    got, want = K._atan2(y, x), math.atan2(y, x)
    assert _ulps_apart(got, want) <= 4, (y, x, got, want)
    assert math.copysign(1.0, got) == math.copysign(1.0, want)


def test_own_arctangent_on_every_octant_and_its_edges() -> None:
    rng = np.random.default_rng(3)
    angles = np.concatenate([rng.uniform(-math.pi, math.pi, 20000), np.arange(-8, 9) * math.pi / 8])
    radii = 10.0 ** rng.uniform(-30, 30, angles.size)
    worst = max(_ulps_apart(K._atan2(r * math.sin(a), r * math.cos(a)), math.atan2(r * math.sin(a), r * math.cos(a)))
                for a, r in zip(angles, radii))  # fmt: skip
    assert worst <= 4
    for y, x in ((0.0, 0.0), (-0.0, 0.0), (0.0, -0.0), (-0.0, -0.0), (1.0, 0.0), (-1.0, -0.0), (0.0, -2.0)):
        got = K._atan2(y, x)
        assert got == math.atan2(y, x) and math.copysign(1.0, got) == math.copysign(1.0, math.atan2(y, x))


@given(finite, finite, finite)
@settings(max_examples=1000, deadline=None)
def test_bernstein_roots_are_the_roots_inside_the_unit_interval(g0: float, g1: float, g2: float) -> None:
    """Every root reported lies in (0, 1) and zeroes the polynomial (relative to its
    coefficients); where numpy finds a root well inside (0, 1), it is reported."""
    scale = max(abs(g0), abs(g1), abs(g2))
    if scale == 0.0 or scale < 1e-100:
        return
    g0, g1, g2 = g0 / scale, g1 / scale, g2 / scale
    r1, r2 = K._bernstein_roots(g0, g1, g2)
    found = [r for r in (r1, r2) if r <= 1.0]
    for t in found:
        assert 0.0 < t < 1.0
        assert abs(g0 * (1 - t) ** 2 + 2 * g1 * t * (1 - t) + g2 * t * t) <= 1e-9
    a, h = g0 - 2 * g1 + g2, g0 - g1
    for t in np.roots([a, -2 * h, g0]) if abs(a) > 1e-6 else ([g0 / (2 * h)] if abs(h) > 1e-6 else []):
        if abs(np.imag(t)) < 1e-12 and 1e-6 < np.real(t) < 1 - 1e-6 and abs(g1 * g1 - g0 * g2) > 1e-9:
            assert any(abs(f - np.real(t)) < 1e-6 for f in found), (g0, g1, g2, t, found)


def test_bend_examples() -> None:
    p = PURE_1992.vector()  # k_b = 1, the paper's constants
    # the same right angle in both shapes: no work
    assert K.bend_work(1, 0, 0, 1, 1, 0, 0, 1, p) == 0.0
    # a right angle opening to a straight line: (π/2)² and no fold
    assert K.bend_work(1, 0, 0, 1, 1, 0, -1, 0, p) == pytest.approx((math.pi / 2) ** 2)
    # turning one way round into the mirror image: the angle passes through zero: a fold
    w = K.bend_work(1, 0, 0.2, 1, 1, 0, 0.2, -1, p)
    assert w > 1000


@given(st.floats(0, 1e6), st.floats(0, 1e6), st.floats(0.01, 1.0), st.floats(0, 100))
def test_square_stretch_is_stretch_work_for_exponent_two(l0: float, l1: float, c_s: float, k_s: float) -> None:
    """The fast tables' branch-free stretching work against the general one at e_s = 2,
    to the last bit."""
    p = WorkParams.from_kwargs(DEFAULT_PARAMS, c_s=c_s, k_s=k_s).vector()
    assert K._square_stretch(l0, l1, p[K.K_S], p[K.C_S]) == K.stretch_work(l0, l1, p)


def test_stretch_work() -> None:
    p = DEFAULT_PARAMS.vector()
    assert K.stretch_work(1.0, 1.0, p) == 0.0
    assert K.stretch_work(1.0, 3.0, p) == pytest.approx(4 / 2)  # |2|² / (0.5·1 + 0.5·3)
    assert K.stretch_work(2.0, 0.0, p) == pytest.approx(4 / 1)  # a collapse: L0² / (c·L0)
    assert K.stretch_work(0.0, 0.0, p) == 0.0


# --- the least-work programme against brute force ---------------------------------------


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_open_matches_brute_force(seed: int) -> None:
    rng = np.random.default_rng(seed)
    m, n = int(rng.integers(2, 6)), int(rng.integers(2, 6))
    a, b = rng.normal(size=(m, 2)), rng.normal(size=(n, 2)) + 0.5
    for params in (DEFAULT_PARAMS, PURE_1992):
        kw = dataclasses.asdict(params)
        c = correspond(a, b, closed=False, **kw)
        cost, nodes = naive.best_work(a, b, False, params)
        assert c.cost == pytest.approx(cost, rel=1e-9)
        assert oracle_cost(c, a, b, False, params) == pytest.approx(cost, rel=1e-9)
        check_path(c.pairs, m, n, closed=False)


def test_open_seven_by_seven() -> None:
    rng = np.random.default_rng(42)
    a, b = polygon(rng, 7)[:7], polygon(rng, 6)
    c = correspond(a, b, closed=False)
    cost, nodes = naive.best_work(a, b, False, DEFAULT_PARAMS)
    assert c.cost == pytest.approx(cost, rel=1e-9) and oracle_cost(c, a, b, False) == pytest.approx(cost, rel=1e-9)


@functools.lru_cache(maxsize=None)
def closed_case(seed: int):
    rng = np.random.default_rng(100 + seed)
    m, n = int(rng.integers(3, 5)), int(rng.integers(3, 5))
    a, b = polygon(rng, m), polygon(rng, n)
    return a, b, naive.best_work(a, b, True, DEFAULT_PARAMS)


@pytest.mark.parametrize("seed", RNG_SEEDS)
@pytest.mark.parametrize("start", ["exact", "fast"])
def test_closed_matches_brute_force(seed: int, start: str) -> None:
    a, b, (cost, nodes) = closed_case(seed)
    m, n = len(a), len(b)
    c = correspond(a, b, closed=True, start=start)
    if start == "exact":
        assert c.cost == pytest.approx(cost, rel=1e-9)
    else:
        assert c.cost >= cost * (1 - 1e-9)  # the fast search can only be worse, and here it is not
        assert c.cost == pytest.approx(cost, rel=1e-9)
    # the path the kernel found has that work in the brute-force model too
    assert oracle_cost(c, a, b, True) == pytest.approx(cost, rel=1e-9)
    check_path(c.pairs, m, n, closed=True)


@pytest.mark.parametrize("n", [4, 5, 37])
def test_threaded_start_search_matches_the_sequential_one(n: int, monkeypatch) -> None:
    """The start search's two halves in two threads give the very path one thread gives,
    and neither beats the exhaustive search."""
    from vecblend import config
    from vecblend.correspondence.cyclic import search_exhaustive, search_fast
    from vecblend.correspondence.work import prepare

    rng = np.random.default_rng(n)
    prep = prepare(polygon(rng, 41), polygon(rng, n), True, DEFAULT_PARAMS)
    found = []
    for threshold in (10**12, 1):
        monkeypatch.setattr(config, "THREADED_ENTRIES", threshold)
        found.append(search_fast(prep))
    assert found[0].cost == found[1].cost
    np.testing.assert_array_equal(found[0].nodes, found[1].nodes)
    assert found[0].cost >= search_exhaustive(prep).cost * (1 - 1e-12)


def test_lattice_search_refuses_bad_buffers_and_bands() -> None:
    """numba does not check bounds: the wrapper refuses, before the kernel runs, buffers too
    small for the band and calls the kernel cannot serve; the kernel itself reports bands
    whose edges go backwards (its sentinel scheme needs them monotone) and starts outside
    the band."""
    from vecblend.correspondence.cyclic import Lattice, Record
    from vecblend.correspondence.work import prepare

    rng = np.random.default_rng(5)
    prep = prepare(polygon(rng, 9), polygon(rng, 7), True, DEFAULT_PARAMS)
    n = prep.n
    lat = Lattice(prep, doubled=True)
    lo, hi = lat.full_band(3)
    assert lat.run(3, lo, hi, -1) is not None

    def refused(what: str, c0=3, lo=lo, hi=hi, first=-1, rec=None, buf=lat) -> None:
        with pytest.raises(ValueError, match=what):
            buf.run(c0, lo, hi, first, rec)

    refused("band shorter", lo=lo[:-1])
    refused("not a direction", first=3)
    refused("out of range", c0=-1)
    refused("out of range", c0=n + 1)
    narrow = Lattice(prep, doubled=False)  # one period of columns: no room for a start past 0
    refused("too narrow", c0=1, lo=np.full(lat.rows, 1), hi=np.full(lat.rows, n + 1), buf=narrow)
    refused("record of the wrong size", rec=Record.empty(3, lat.rows))
    with pytest.raises(ValueError, match="need a record"):
        lat.estimates(0, n, None)
    backwards = hi.copy()
    backwards[4] = backwards[3] - 1
    with pytest.raises(CorrespondenceError, match="status"):
        lat.run(3, lo, backwards, -1)  # K.BAD_INPUT from the kernel
    off = lo.copy()
    off[0] = 4  # the start column lies outside row 0's band
    assert lat.run(3, off, hi, -1) is None  # K.NO_PATH
    # start estimates fill every start between two recorded ones
    rec = Record.empty(n + 1, lat.rows)
    assert lat.run(0, np.zeros(lat.rows, dtype=np.int64), np.full(lat.rows, n, dtype=np.int64), -1, rec)
    rec.est[n], rec.blo[n], rec.bhi[n] = rec.est[0], rec.blo[0] + n, rec.bhi[0] + n
    assert lat.estimates(0, n, rec) == K.OK and np.isfinite(rec.est).all()


def test_pruned_start_search_leaves_out_only_poor_intervals() -> None:
    """Without pruning every start is estimated (Maes' algorithm); pruned, the starts left
    out all lie in intervals whose ends both estimate more than the factor times the best,
    and on these pairs the answer is the one of the unpruned search and of the exhaustive
    one. A factor below 1 would prune the best interval itself: refused."""
    from vecblend.correspondence.cyclic import Lattice, Record, search_exhaustive, search_fast
    from vecblend.correspondence.work import prepare

    rng = np.random.default_rng(21)
    left_out = 0
    for _ in range(8):
        prep = prepare(polygon(rng, 60), polygon(rng, 45), True, DEFAULT_PARAMS)
        n = prep.n
        lat = Lattice(prep, doubled=True)
        records = {}
        for prune in (np.inf, 1.5):
            rec = Record.empty(n + 1, lat.rows)
            lat.run(0, np.zeros(lat.rows, dtype=np.int64), np.full(lat.rows, n, dtype=np.int64), -1, rec)
            rec.est[n], rec.blo[n], rec.bhi[n] = rec.est[0], rec.blo[0] + n, rec.bhi[0] + n
            assert lat.estimates(0, n, rec, prune) == K.OK
            records[prune] = rec.est.copy()
        full, pruned = records[np.inf], records[1.5]
        assert np.isfinite(full).all()
        known = np.isfinite(pruned)
        np.testing.assert_array_equal(pruned[known], full[known])  # what is estimated is the same
        best = full.min()
        for c in np.flatnonzero(~known):  # each start left out: both nearest estimated ends are poor
            lo_end = np.flatnonzero(known[:c]).max()
            hi_end = c + 1 + np.flatnonzero(known[c + 1 :]).min()
            assert min(pruned[lo_end], pruned[hi_end]) > 1.5 * best
        left_out += int((~known).sum())
        fast = search_fast(prep)
        assert fast.cost == search_fast(prep, prune=np.inf).cost == search_exhaustive(prep).cost
    assert left_out > 0  # the pruning did prune
    with pytest.raises(ValueError, match="prune"):
        lat.estimates(0, n, Record.empty(n + 1, lat.rows), 0.9)


def test_bend_tables_kernel_refuses_scratch_too_small() -> None:
    """numba does not check bounds: the table kernel checks its own sizes (a scratch
    buffer too small once corrupted the heap of a script calling it directly)."""
    rng = np.random.default_rng(1)
    ea = rng.normal(size=(9, 6))
    out = np.empty((6, 7, 6))
    p = DEFAULT_PARAMS.vector()
    hard, row = np.empty(6, dtype=np.int64), np.empty((10, 6))
    assert K.bend_tables(ea, ea, p, 0, 6, out, hard, row) == K.OK
    assert K.bend_tables(ea, ea, p, 0, 6, out, hard, np.empty((3, 6))) == K.BAD_INPUT
    assert K.bend_tables(ea, ea, p, 0, 6, out, np.empty(2, dtype=np.int64), row) == K.BAD_INPUT
    assert K.bend_tables(ea, ea, p, 0, 7, out, hard, row) == K.BAD_INPUT
    assert K.bend_tables(ea, ea, p, 0, 6, np.empty((6, 6, 6)), hard, row) == K.BAD_INPUT


@pytest.mark.parametrize("closed", [False, True])
def test_a_search_in_pieces_is_the_search_in_one(closed: bool) -> None:
    """Run in pieces of rows (each starting from what the last left), a search finds the
    same path and work as in one; pieces must rise."""
    from vecblend.correspondence.cyclic import Lattice
    from vecblend.correspondence.work import prepare

    rng = np.random.default_rng(8)
    prep = prepare(polygon(rng, 37), polygon(rng, 29), closed, DEFAULT_PARAMS)
    lat = Lattice(prep, doubled=False)
    lo, hi = lat.full_band(0)
    first = 0 if closed else -1
    whole = lat.run(0, lo, hi, first)
    for pieces in ([1, lat.rows], [5, 6, 20], list(range(1, lat.rows + 1)), [lat.rows - 1]):
        part = lat.run(0, lo, hi, first, pieces=iter(pieces))
        assert part.cost == whole.cost
        np.testing.assert_array_equal(part.nodes, whole.nodes)
    with pytest.raises(ValueError, match="not a piece"):
        lat.run(0, lo, hi, first, pieces=[5, 5, lat.rows])


def test_search_behind_the_tables_is_the_search_after_them(monkeypatch) -> None:
    """Pairs large enough for two threads: the search that runs behind the filling of the
    tables finds what the search after them finds, open (with and without pins) and
    closed (the start search's first path)."""
    from vecblend import config
    from vecblend.correspondence import work

    rng = np.random.default_rng(4)
    a, b = polygon(rng, 300), polygon(rng, 260)
    monkeypatch.setattr(config, "THREADED_ENTRIES", 1000)
    monkeypatch.setattr(work, "BLOCK_ROWS", 7)
    prep = work.prepare(a, b, False, DEFAULT_PARAMS, background=True)
    assert prep.filling is not None and len(prep.filling) > 40
    behind = correspond(a, b, closed=False)
    pinned = correspond(a, b, closed=False, pins=[(100, 90), (200, 170)])
    monkeypatch.setattr(config, "THREADED_ENTRIES", 10**12)
    after = correspond(a, b, closed=False)
    assert behind.cost == after.cost
    np.testing.assert_array_equal(behind.pairs, after.pairs)
    again = correspond(a, b, closed=False, pins=[(100, 90), (200, 170)])
    assert pinned.cost == again.cost
    np.testing.assert_array_equal(pinned.pairs, again.pairs)
    # every search on a pair whose tables are still filling waits for what it reads
    monkeypatch.setattr(config, "THREADED_ENTRIES", 1000)
    prep = work.prepare(a, b, False, DEFAULT_PARAMS, background=True)
    from vecblend.correspondence.cyclic import search_exhaustive, search_fast, search_open

    assert search_open(prep).cost == after.cost and search_open(prep).cost == after.cost
    # closed: the start search's first path runs behind the tables
    a, b = polygon(rng, 120), polygon(rng, 90)
    still = work.prepare(a, b, True, DEFAULT_PARAMS, background=True)
    assert still.filling is not None
    fast = search_fast(still)
    complete = work.prepare(a, b, True, DEFAULT_PARAMS)
    assert complete.filling is None
    assert fast.cost == search_fast(complete).cost and search_exhaustive(still).cost == search_exhaustive(complete).cost


def _correspond_large_pair(queue) -> None:
    rng = np.random.default_rng(2)
    queue.put(correspond(polygon(rng, 160), polygon(rng, 150)).cost)


def test_threads_work_in_a_forked_child() -> None:
    """A child forked after the parent started the worker threads gets threads of its own
    (it inherits the pool object but not its threads: without care it would wait forever)."""
    import multiprocessing

    rng = np.random.default_rng(2)
    cost = correspond(polygon(rng, 160), polygon(rng, 150)).cost  # starts the parent's pool
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    child = ctx.Process(target=_correspond_large_pair, args=(queue,))
    child.start()
    child.join(timeout=120)
    if child.is_alive():
        child.kill()
        pytest.fail("the forked child hung on the thread pool")
    assert child.exitcode == 0 and queue.get(timeout=5) == cost


def test_pins_match_brute_force() -> None:
    rng = np.random.default_rng(7)
    a, b = rng.normal(size=(5, 2)), rng.normal(size=(5, 2))
    pins = [(2, 3)]
    c = correspond(a, b, closed=False, pins=pins)
    cost, nodes = naive.best_work(a, b, False, DEFAULT_PARAMS, pins=pins)
    assert c.cost == pytest.approx(cost, rel=1e-9) and oracle_cost(c, a, b, False) == pytest.approx(cost, rel=1e-9)
    a, b = polygon(rng, 4), polygon(rng, 4)
    pins = [(1, 3), (3, 1)]
    c = correspond(a, b, closed=True, pins=pins)
    cost, nodes = naive.best_work(a, b, True, DEFAULT_PARAMS, pins=pins)
    assert c.cost == pytest.approx(cost, rel=1e-9) and oracle_cost(c, a, b, True) == pytest.approx(cost, rel=1e-9)


def test_pins_are_honoured_on_large_inputs() -> None:
    rng = np.random.default_rng(3)
    a, b = polygon(rng, 60), polygon(rng, 45)
    pins = [(5, 40), (30, 10)]
    c = correspond(a, b, pins=pins)
    for i, j in pins:
        assert {int(y) for x, y in c.pairs if x == i} == {j}
    # a point snaps to its nearest vertex
    c2 = correspond(a, b, pins=[(a[5] + 1e-3, b[40])])
    assert {int(y) for x, y in c2.pairs if x == 5} == {40}


def test_pins_that_cross_are_refused() -> None:
    rng = np.random.default_rng(4)
    a, b = polygon(rng, 8), polygon(rng, 8)
    with pytest.raises(CorrespondenceError, match="order"):
        correspond(a, b, pins=[(1, 1), (3, 6), (5, 3)])
    with pytest.raises(CorrespondenceError):
        correspond(a, b, closed=False, pins=[(2, 5), (4, 1)])
    with pytest.raises(CorrespondenceError, match="out of range"):
        correspond(a, b, pins=[(20, 1)])


# --- invariants ---------------------------------------------------------------------------


def rotate(p: np.ndarray, ang: float) -> np.ndarray:
    c, s = math.cos(ang), math.sin(ang)
    return p @ np.array([[c, s], [-s, c]])


@pytest.mark.parametrize("method", ["work", "merge"])
@pytest.mark.parametrize("closed", [True, False])
def test_rigid_motion_and_swap(method: str, closed: bool) -> None:
    rng = np.random.default_rng(11)
    a, b = polygon(rng, 23), polygon(rng, 17) * 1.3
    base = correspond(a, b, method=method, closed=closed)
    moved = correspond(rotate(a, 0.7) + [40, -3], rotate(b, 0.7) + [40, -3], method=method, closed=closed)
    assert moved.cost == pytest.approx(base.cost, rel=1e-7)
    assert {tuple(x) for x in moved.pairs.tolist()} == {tuple(x) for x in base.pairs.tolist()}
    swapped = correspond(b, a, method=method, closed=closed)
    assert swapped.cost == pytest.approx(base.cost, rel=1e-7)
    if method == "work":
        assert {tuple(x) for x in swapped.pairs[:, ::-1].tolist()} == {tuple(x) for x in base.pairs.tolist()}


@pytest.mark.parametrize("method", ["work", "merge"])
def test_self_correspondence_is_free_and_identity(method: str) -> None:
    rng = np.random.default_rng(5)
    a = polygon(rng, 30)
    c = correspond(a, a, method=method)
    assert c.cost == pytest.approx(0.0, abs=1e-12)
    assert c.pairs.tolist() == [[i, i] for i in range(30)]


@pytest.mark.parametrize("method", ["work", "merge"])
def test_rolling_the_start_vertex(method: str) -> None:
    rng = np.random.default_rng(6)
    a, b = polygon(rng, 20), polygon(rng, 26)
    base = correspond(a, b, method=method, start="exact") if method == "work" else correspond(a, b, method=method)
    for k in (1, 7, 19):
        rolled = (correspond(np.roll(a, k, axis=0), b, method=method, start="exact") if method == "work"
                  else correspond(np.roll(a, k, axis=0), b, method=method))
        if method == "work":
            assert rolled.cost == pytest.approx(base.cost, rel=1e-9)
            back = {((i - k) % 20, j) for i, j in rolled.pairs.tolist()}
            assert back == {tuple(x) for x in base.pairs.tolist()}
        else:
            # the sampled alignment moves by whole samples: the cost agrees to sampling accuracy
            assert rolled.cost == pytest.approx(base.cost, rel=0.05, abs=1e-3)


def test_shared_part_stays_still() -> None:
    """Sederberg & Greenwood's "the feet stay still": a part both shapes share maps onto
    itself. A house whose roof changes keeps its walls and floor."""
    walls = [(0, 0), (4, 0), (4, 3)]
    a = np.array(walls + [(2, 5), (0, 3)], float)  # pointed roof
    b = np.array(walls + [(3, 3.8), (1, 3.8), (0, 3)], float)  # flat-topped roof
    c = correspond(a, b)
    pairs = {tuple(x) for x in c.pairs.tolist()}
    assert {(0, 0), (1, 1), (2, 2)} <= pairs
    assert (4, 5) in pairs


def test_travel_term_prevents_spinning() -> None:
    """A square against itself rotated a quarter turn in place: the pure model is blind to
    position and happily spins; the travel term keeps vertices near their partners."""
    sq = np.array([(0, 0), (1, 0), (1, 1), (0, 1)], float)
    moved = np.roll(sq, 1, axis=0)  # the same square, start vertex rolled
    c = correspond(sq, moved)
    assert {tuple(x) for x in c.pairs.tolist()} == {(0, 1), (1, 2), (2, 3), (3, 0)}


def test_open_reverse() -> None:
    a = np.array([(0, 0), (1, 0.2), (2, 0), (3, 0.3)], float)
    b = a[::-1].copy() + [0, 0.1]
    fwd = correspond(a, b, closed=False)
    both = correspond(a, b, closed=False, allow_reverse=True)
    assert both.reversed and both.cost < fwd.cost
    assert both.pairs[0].tolist() == [0, 3] and both.pairs[-1].tolist() == [3, 0]


def test_bad_arguments() -> None:
    sq = np.zeros((4, 2))
    with pytest.raises(ValueError, match="not a valid method"):
        correspond(sq, sq, method="magic")
    with pytest.raises(ValueError, match="shape"):
        correspond(np.zeros(4), sq)
    with pytest.raises(TypeError, match="unknown work parameter"):
        correspond([(0, 0), (1, 0)], [(0, 0), (1, 1)], spring=3)
    with pytest.raises(CorrespondenceError, match="zero length"):
        correspond(sq, sq)
    with pytest.raises(ValueError, match="c_s"):
        WorkParams(c_s=0)


# --- circle projection --------------------------------------------------------------------


@pytest.mark.parametrize("seed", RNG_SEEDS)
@pytest.mark.parametrize("closed", [True, False])
def test_merge_matches_brute_force(seed: int, closed: bool) -> None:
    rng = np.random.default_rng(200 + seed)
    a, b = polygon(rng, int(rng.integers(3, 8))), polygon(rng, int(rng.integers(3, 8)))
    k = 64
    c = correspond(a, b, method="merge", closed=closed, samples=k)
    u, v, cost = naive.merge_naive(a, b, closed, k)
    assert c.cost == pytest.approx(cost, rel=1e-9, abs=1e-12)
    np.testing.assert_allclose(c.positions[0], u, atol=1e-12)
    np.testing.assert_allclose(c.positions[1], v, atol=1e-12)
    # the merged path: every vertex of both, in order of circle position
    check_path(c.pairs, len(a), len(b), closed)


def test_merge_offset_is_the_brute_force_minimum() -> None:
    rng = np.random.default_rng(9)
    sa, sb = rng.normal(size=(50, 2)), rng.normal(size=(50, 2))
    q, d = align_offset(sa, sb)
    brute = [np.mean(np.sum((sa - np.roll(sb, -s, axis=0)) ** 2, axis=1)) for s in range(50)]
    assert q == int(np.argmin(brute)) and d == pytest.approx(min(brute))


def test_angle_mapping_and_star_shape_check() -> None:
    sq = np.array([(0, 0), (2, 0), (2, 2), (0, 2)], float)
    assert circle_positions(sq, True, "angle").tolist() == pytest.approx([0, 0.25, 0.5, 0.75])
    c_shape = np.array([(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (3, 2), (3, 3), (0, 3)], float)
    # a C has no point that sees all of it (its kernel is empty)
    with pytest.raises(CorrespondenceError, match="not star-shaped"):
        circle_positions(c_shape, True, "angle")
    # an L is star-shaped from points near its corner, not from its far ends
    ell = np.array([(0, 0), (3, 0), (3, 1), (1, 1), (1, 3), (0, 3)], float)
    assert np.all(np.diff(circle_positions(ell, True, "angle", center=(0.5, 0.5))) > 0)
    with pytest.raises(CorrespondenceError, match=r"\(2.8, 0.2\)"):
        circle_positions(ell, True, "angle", center=(2.8, 0.2))


def test_merge_order_is_monotone() -> None:
    u = np.array([0.0, 0.3, 0.6])
    v = np.array([0.1, 0.3, 0.9])
    assert merge_order(u, v, False).tolist() == [[0, 0], [1, 1], [2, 1], [2, 2]]
    # closed: A's vertex 0 meets the B vertex cyclically before it (at 0.9), 0.3 meets 0.3,
    # and B's vertex at 0.9 also meets A's vertex at 0.6 before the path closes
    assert merge_order(u, v, True).tolist() == [[0, 2], [0, 0], [1, 1], [2, 1], [2, 2]]
    pts = np.array([(0, 0), (1, 0), (1, 1)], float)
    assert resample(pts, circle_positions(pts, False), False, 3).tolist() == [[0, 0], [1, 0], [1, 1]]


# --- compatible outlines --------------------------------------------------------------------


def sample_points(c: Contour, k: int = 9) -> np.ndarray:
    ts = np.linspace(0, 1, k)
    return np.vstack([evaluate(s, ts) for s in c.segments])


def distance_to(points: np.ndarray, c: Contour) -> float:
    """Largest distance from the points to the curve (a dense polyline: error ~ sagitta)."""
    dense = sample_points(c, 200)
    p0, p1 = dense[:-1], dense[1:]
    d = p1 - p0
    L2 = np.maximum((d**2).sum(-1), 1e-300)
    rel = points[:, None, :] - p0[None]
    t = np.clip((rel * d[None]).sum(-1) / L2[None], 0, 1)
    near = p0[None] + t[..., None] * d[None]
    return float(np.sqrt(((points[:, None, :] - near) ** 2).sum(-1)).min(axis=1).max())


def sample_contours() -> dict[str, Contour]:
    out = {}
    for name in ("heart", "star", "ring", "square-in-square"):
        d = parse_svg((SAMPLES / f"{name}.svg").read_bytes())
        out[name] = d.shapes[0].contours[0]
    return out


@pytest.mark.parametrize("method", ["work", "merge"])
@pytest.mark.parametrize("pair", [("heart", "star"), ("ring", "star"), ("square-in-square", "heart"), ("star", "star")])
def test_make_compatible_reproduces_inputs(method: str, pair: tuple[str, str]) -> None:
    cs = sample_contours()
    ca, cb = cs[pair[0]], cs[pair[1]]
    a, b = make_compatible(ca, cb, method=method)
    assert len(a) == len(b) and a.closed == b.closed
    # the pieces trace the inputs exactly: every point of a piece lies on the input
    size = max(np.ptp(ca.segments.reshape(-1, 2), axis=0).max(), np.ptp(cb.segments.reshape(-1, 2), axis=0).max())
    assert distance_to(sample_points(a), ca) < 1e-3 * size
    assert distance_to(sample_points(b), cb) < 1e-3 * size
    # and cover them: every point of the input lies on the pieces
    assert distance_to(sample_points(ca), a) < 1e-3 * size
    assert distance_to(sample_points(cb), b) < 1e-3 * size
    # curves stay curves, and unsplit segments are the input's own, bit for bit
    if pair[0] == pair[1]:
        assert np.array_equal(a.segments, ca.segments) and np.array_equal(b.segments, cb.segments)
    # segment count stays near the inputs' total
    assert len(a) <= len(ca) + len(cb) + 4
    # consecutive pieces meet exactly
    for c in (a, b):
        assert np.array_equal(c.segments[1:, 0], c.segments[:-1, 3])


def test_make_compatible_open_and_reversed() -> None:
    a = Contour.polygon([(0, 0), (1, 1), (2, 0), (3, 1)], closed=False)
    b = Contour(np.array([[[3, 0], [2, 2], [1, 2], [0, 0]]], float), closed=False)
    ra, rb = make_compatible(a, b, allow_reverse=True)
    assert len(ra) == len(rb) and not ra.closed
    assert ra.segments[0, 0].tolist() == [0, 0] and ra.segments[-1, 3].tolist() == [3, 1]
    # b was matched backwards: its pieces run from (0, 0) to (3, 0)
    assert rb.segments[0, 0].tolist() == [0, 0] and rb.segments[-1, 3].tolist() == [3, 0]


@settings(max_examples=30, deadline=None)
@given(st.integers(3, 12), st.integers(3, 12), st.integers(0, 10_000), st.sampled_from(["work", "merge"]))
def test_make_compatible_property(m: int, n: int, seed: int, method: str) -> None:
    rng = np.random.default_rng(seed)
    ca = Contour.polygon(polygon(rng, m))
    cb = Contour.polygon(polygon(rng, n) * 3 + 2)
    a, b = make_compatible(ca, cb, method=method)
    assert len(a) == len(b)
    assert distance_to(sample_points(a, 5), ca) < 1e-9 * 10
    assert distance_to(sample_points(ca, 5), a) < 1e-9 * 10
    assert distance_to(sample_points(b, 5), cb) < 1e-9 * 50
    assert distance_to(sample_points(cb, 5), b) < 1e-9 * 50
