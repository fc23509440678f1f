"""Meshes and the paths that never knot: exact predicates, compatible triangulations,
the rigid and embedded paths, the knot detector and the continuous-time test, each
against a slow, obviously correct oracle or an invariant."""

from __future__ import annotations

from fractions import Fraction

import warnings

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import vecblend
from vecblend import config
from vecblend.geometry.predicates import orient, segments_cross
from vecblend.knots import knots, linear_contacts, ring_knots
from vecblend.mesh import MeshError, compatible_mesh
from vecblend.mesh.embed import Embedding
from vecblend.mesh.flatten import separate, untie
from vecblend.mesh.rigid import Rigid
from vecblend.mesh.simplify import simplify
from vecblend.testing import outline_distance

from .conftest import DATA, SAMPLES

NS = 'xmlns="http://www.w3.org/2000/svg"'


# ---------- oracles ----------

def exact_orient(a, b, c) -> int:
    ax, ay, bx, by, cx, cy = (Fraction(float(v)) for v in (*a, *b, *c))
    d = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx)
    return (d > 0) - (d < 0)


def edges_of(rings):
    out = []
    for k, r in enumerate(rings):
        for i in range(len(r)):
            out.append((k, i, r[i], r[(i + 1) % len(r)]))
    return out


def crossings(rings) -> int:
    """Every pair of edges (not neighbours on one ring) that meet, by exact predicates:
    properly crossing, or one's end on the other. The slow, obviously correct count."""
    es = edges_of(rings)
    n = 0
    for x in range(len(es)):
        k1, i1, p, q = es[x]
        for y in range(x + 1, len(es)):
            k2, i2, r, s = es[y]
            if k1 == k2 and (abs(i1 - i2) == 1 or abs(i1 - i2) == len(rings[k1]) - 1):
                continue
            o = [exact_orient(p, q, r), exact_orient(p, q, s), exact_orient(r, s, p), exact_orient(r, s, q)]
            if o[0] * o[1] < 0 and o[2] * o[3] < 0:
                n += 1
            elif 0 in o:
                def on(x_, a_, b_):
                    return exact_orient(a_, b_, x_) == 0 and min(a_[0], b_[0]) <= x_[0] <= max(a_[0], b_[0]) \
                        and min(a_[1], b_[1]) <= x_[1] <= max(a_[1], b_[1])
                if on(r, p, q) or on(s, p, q) or on(p, r, s) or on(q, r, s):
                    n += 1
    return n


def star(rng_or_radii, n: int | None = None, centre=(0.0, 0.0), turn=1.0) -> np.ndarray:
    radii = np.asarray(rng_or_radii, dtype=np.float64)
    n = len(radii)
    ang = turn * 2 * np.pi * np.arange(n) / n
    return np.column_stack([centre[0] + radii * np.cos(ang), centre[1] + radii * np.sin(ang)])


radii = st.lists(st.floats(3.0, 10.0), min_size=5, max_size=60)


# ---------- predicates ----------

@settings(deadline=None)  # the first example loads (or compiles) the kernel
@given(st.lists(st.tuples(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3)), min_size=3, max_size=3),
       st.floats(-1.0, 2.0), st.sampled_from([1.0, 1e-100, 1e-130, 1e120, 1e200]))
def test_orient_is_exact(pts, s, scale) -> None:
    """Against rationals, near the line (the hard cases), and at scales where the float
    expansions hold (1e-100, 1e120) and where the wrapper's integers take over."""
    a, b = np.array(pts[0]) * scale, np.array(pts[1]) * scale
    c = a + s * (b - a)  # on the line, up to rounding
    for q in (np.array(pts[2]) * scale, c, a, np.array([a[0], b[1]])):
        assert int(orient(a[None], b[None], q[None])[0]) == exact_orient(a, b, q)


def test_orient_refuses_non_finite() -> None:
    with pytest.raises(ValueError, match="not finite"):
        orient(np.array([[0.0, np.nan]]), np.array([[1.0, 0.0]]), np.array([[0.0, 1.0]]))


@settings(deadline=None)
@given(st.lists(st.tuples(*[st.integers(0, 5)] * 4), min_size=1, max_size=25),
       st.lists(st.tuples(*[st.integers(0, 5)] * 4), min_size=1, max_size=25), st.sampled_from([1.0, 0.1, 1e-130]))
def test_crosses_any_is_every_pair_exactly(segs, edges, scale) -> None:
    """The compiled all-pairs loop, and past it the box pairs found all at once or from the
    spatial index, against every pair in rationals, on grid points (shared ends, collinear
    overlaps, zero-length edges)."""
    import vecblend.geometry.predicates as predicates

    s, e = np.array(segs, float) * scale, np.array(edges, float) * scale

    def crosses(p, q, r, t) -> bool:
        return (exact_orient(p, q, r) * exact_orient(p, q, t) < 0) and (exact_orient(r, t, p) * exact_orient(r, t, q) < 0)

    want = np.array([any(crosses(x[:2], x[2:], y[:2], y[2:]) for y in e) for x in s])
    assert (predicates.crosses_any(s[:, :2], s[:, 2:], e[:, :2], e[:, 2:]) == want).all()
    kernel_pairs, indexed_pairs = predicates.KERNEL_PAIRS, predicates.INDEXED_PAIRS
    try:
        predicates.KERNEL_PAIRS = 0
        assert (predicates.crosses_any(s[:, :2], s[:, 2:], e[:, :2], e[:, 2:]) == want).all()
        predicates.INDEXED_PAIRS = 0
        assert (predicates.crosses_any(s[:, :2], s[:, 2:], e[:, :2], e[:, 2:]) == want).all()
    finally:
        predicates.KERNEL_PAIRS, predicates.INDEXED_PAIRS = kernel_pairs, indexed_pairs


def test_segments_cross_is_proper_crossing_only() -> None:
    p, q = np.array([[0.0, 0.0]]), np.array([[2.0, 2.0]])
    assert segments_cross(p, q, np.array([[0.0, 2.0]]), np.array([[2.0, 0.0]]))[0]
    assert not segments_cross(p, q, np.array([[2.0, 2.0]]), np.array([[3.0, 0.0]]))[0]  # shares an end
    assert not segments_cross(p, q, np.array([[1.0, 1.0]]), np.array([[3.0, 3.0]]))[0]  # collinear


# ---------- knots ----------

@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(0, 10), st.floats(0, 10)), min_size=3, max_size=12))
def test_ring_knots_agree_with_the_exact_count(pts) -> None:
    ring = np.array(pts)
    # a vertex repeating the one before, to rounding (1e-12 of the coordinates), is one
    # vertex to ring_knots (a node computed from two segments differs in its last bits)
    step = np.hypot(*(ring - np.roll(ring, 1, axis=0)).T)
    if np.any(step <= 1e-12 * max(float(np.abs(ring).max()), 1e-300)):
        return
    assert bool(ring_knots([ring])) == (crossings([ring]) > 0)


def test_knots_of_a_drawing_name_shape_contours_and_place() -> None:
    d = vecblend.parse_svg(f'<svg {NS} width="20" height="20"><rect width="4" height="4"/>'
                           '<path fill-rule="evenodd" d="M0 0H10V10H0Z M5 5H15V15H5Z"/>'
                           '<path d="M0 0H10V10H0Z M5 5H15V15H5Z"/></svg>')
    found = knots(d)
    # evenodd: the two squares cross where it changes the fill; nonzero, same winding: they unite
    assert {(k.shape, k.contours) for k in found} == {(1, (0, 1))}
    assert {k.point for k in found} == {(10.0, 5.0), (5.0, 10.0)}


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(radii, st.floats(0.0, 2.0), st.integers(0, 2**31))
def test_linear_contacts_agree_with_dense_sampling(r, squash, seed) -> None:
    """The continuous test against the slow oracle: frames at 2,000 times."""
    rng = np.random.default_rng(seed)
    a = star(r)
    b = star(rng.uniform(1.0, 10.0, len(r))) * [1.0, squash + 0.1] + rng.uniform(-3, 3, 2)
    if ring_knots([a]) or ring_knots([b]):
        return
    contacts = linear_contacts([a], [b])
    some = linear_contacts([a], [b], chunk=3, first=True)  # stops at the first vertices with any
    assert bool(some) == bool(contacts) and set(some) <= set(contacts)
    sampled = [t for t in np.linspace(0, 1, 2002)[1:-1] if ring_knots([(1 - t) * a + t * b])]
    if sampled:
        assert contacts, "sampling found a knot the continuous test missed"
    if contacts:
        t = contacts[0][0]
        assert 0 < t < 1


def test_linear_contacts_find_a_vertex_passing_an_edge() -> None:
    sq = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])
    through = sq.copy()
    through[2] = [-5.0, -5.0]  # vertex 2 sweeps across vertex 0 at t = 2/3
    assert not linear_contacts([sq], [sq * 2])
    assert any(abs(t - 2 / 3) < 1e-9 for t, *_ in linear_contacts([sq], [through]))



@pytest.mark.parametrize("scale", [1e-120, 1e-3, 1e3, 1e100, 1e150])
def test_linear_contacts_do_not_depend_on_scale_or_place(scale: float) -> None:
    """The times of contact of a drawing moved and scaled (by 1e150 too: the quadratics'
    coefficients are coordinates to the fourth power, which overflowed; found by the
    fuzzer) are the drawing's own, without a numpy warning."""
    sq = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])
    through = sq.copy()
    through[2] = [-5.0, -5.0]
    want = linear_contacts([sq], [through])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = linear_contacts([sq * scale + 7 * scale], [through * scale + 7 * scale])
    assert [c[1:] for c in got] == [c[1:] for c in want]
    assert np.allclose([c[0] for c in got], [c[0] for c in want], atol=1e-9)


# ---------- compatible meshes ----------

def check_mesh(mesh, rings_a, rings_b) -> None:
    t = mesh.triangles
    for pos in (mesh.a, mesh.b):
        o = orient(pos[t[:, 0]], pos[t[:, 1]], pos[t[:, 2]])
        assert np.all(o > 0), "a triangle is not counterclockwise"
    edges = {tuple(sorted(e)) for tri in t.tolist() for e in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0]))}
    off = mesh.offsets
    for c in range(len(off) - 1):
        ids = list(range(off[c], off[c + 1]))
        for i in range(len(ids)):
            assert tuple(sorted((ids[i], ids[(i + 1) % len(ids)]))) in edges, "a contour edge is not a mesh edge"
    np.testing.assert_array_equal(mesh.a[:mesh.contour_vertices], np.vstack(rings_a))
    np.testing.assert_array_equal(mesh.b[:mesh.contour_vertices], np.vstack(rings_b))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(radii, st.integers(0, 2**31), st.booleans())
def test_compatible_meshes_are_valid_on_both_sides(r, seed, hole) -> None:
    rng = np.random.default_rng(seed)
    n = len(r)
    a = star(r)
    shear, shift = np.array([[1.0, 0.3], [0.0, 0.7]]), rng.uniform(-5, 5, 2)
    b = star(rng.uniform(3.0, 10.0, n)) @ shear + shift
    ra, rb = [a], [b]
    if hole:  # a hole well inside both outlines (radii ≥ 3, squashed to ≥ 2), turning the other way
        ra.append(star(np.full(7, 1.5))[::-1] + [0.3, 0.0])
        rb.append(star(rng.uniform(0.8, 1.4, 7))[::-1] @ shear + shift)
    if ring_knots(rb) or ring_knots(ra):
        return
    try:
        mesh = compatible_mesh(ra, rb)
    except MeshError as e:  # only for the reasons it names: here the nesting may differ
        assert "nest" in str(e) or "cut" in str(e)
        return
    check_mesh(mesh, ra, rb)
    small = simplify(mesh)
    check_mesh(small, ra, rb)
    assert len(small.a) <= len(mesh.a)


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(radii, st.integers(0, 2**31))
def test_smoothing_is_the_loop_written_out(r, seed) -> None:
    """The compiled smoothing against :func:`naive.smooth`, bit for bit, on the overlay of
    a star and another (the Steiner vertices as the overlay made them)."""
    from vecblend.mesh.simplify import smooth

    from . import naive

    rng = np.random.default_rng(seed)
    a, b = star(r), star(rng.uniform(3.0, 10.0, len(r))) * [1.0, rng.uniform(0.3, 1.5)]
    try:
        mesh = compatible_mesh([a], [b])
    except MeshError:
        return
    got = smooth(mesh)
    want = naive.smooth(mesh.a, mesh.b, mesh.triangles, mesh.contour_vertices + len(mesh.frame))
    assert np.array_equal(got.a, want[0]) and np.array_equal(got.b, want[1])
    check_mesh(got, [a], [b])


def test_mesh_refuses_what_no_morph_can_keep() -> None:
    sq = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])
    bow = np.array([[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]])
    with pytest.raises(MeshError, match="crosses or touches itself on side B"):
        compatible_mesh([sq], [bow])
    with pytest.raises(MeshError, match="turns the other way"):
        compatible_mesh([sq], [sq[::-1].copy()])
    inner = sq * 0.2 + 4
    outside = sq * 0.2 + 20
    with pytest.raises(MeshError, match="nest differently"):
        compatible_mesh([sq, inner[::-1]], [sq, outside[::-1]])


# ---------- the paths ----------

@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(radii, st.integers(0, 2**31), st.booleans())
def test_embedded_frames_never_knot(r, seed, hole) -> None:
    """The guarantee, under exact predicates, at 50 times; the ends reproduce the inputs."""
    rng = np.random.default_rng(seed)
    a = star(r)
    shift = rng.uniform(-8, 8, 2)
    b = star(rng.uniform(3.0, 10.0, len(r))) * [1.0, rng.uniform(0.3, 1.5)] + shift
    ra, rb = [a], [b]
    if hole:  # inside both: radii ≥ 3, squashed by ≥ 0.3 about the star's centre
        ra.append(star(np.full(6, 1.5))[::-1])
        rb.append(star(np.full(6, 0.6))[::-1] + shift)
    if any(ring_knots(x) for x in (ra, rb)) or crossings(rb) or crossings(ra):
        return
    try:
        mesh = simplify(compatible_mesh(ra, rb))
    except MeshError:
        return
    emb = Embedding(mesh)
    off = mesh.offsets
    np.testing.assert_array_equal(emb.at(0.0), mesh.a)
    np.testing.assert_array_equal(emb.at(1.0), mesh.b)
    for t in np.linspace(0, 1, 52)[1:-1]:
        pos = emb.at(float(t))
        tri = mesh.triangles
        assert np.all(orient(pos[tri[:, 0]], pos[tri[:, 1]], pos[tri[:, 2]]) > 0)
        rings = [pos[off[c]:off[c + 1]] for c in range(len(off) - 1)]
        assert crossings(rings) == 0, f"a knot at t={t}"


def _star_embedding(r, seed):
    """A star and a squashed star of other radii, meshed and embedded (None: no mesh)."""
    rng = np.random.default_rng(seed)
    a = star(r)
    b = star(rng.uniform(3.0, 10.0, len(r))) * [1.0, rng.uniform(0.3, 1.5)]
    try:
        mesh = simplify(compatible_mesh([a], [b]))
    except MeshError:
        return None, None, None
    return rng, mesh, Embedding(mesh)


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(radii, st.integers(0, 2**31))
def test_steps_towards_the_reference_match_the_oracle_and_keep_the_mesh_valid(r, seed) -> None:
    """The kernel's guarded steps against the bisection oracle (tests/naive.py); every
    triangle stays counterclockwise, and no vertex ends farther from its goal."""
    from vecblend.mesh.embed import colour_classes

    from .naive import relax_toward_naive

    rng, mesh, emb = _star_embedding(r, seed)
    if mesh is None:
        return
    t = float(rng.uniform(0.2, 0.8))
    start = emb.solve(emb.interpolated(t))
    goal = (1 - t) * mesh.a + t * mesh.b  # the straight-line frame, tangled or not
    goal[mesh.frame] = mesh.a[mesh.frame]
    fast = emb.toward(start, goal, rounds=3)
    tri = mesh.triangles
    assert np.all(orient(fast[tri[:, 0]], fast[tri[:, 1]], fast[tri[:, 2]]) > 0)
    assert np.all(np.hypot(*(fast - goal).T) <= np.hypot(*(start - goal).T) + 1e-9)
    class_ptr, verts, *_ = colour_classes(tri, len(mesh.a), np.isin(np.arange(len(mesh.a)), mesh.frame))
    classes = [verts[class_ptr[c]:class_ptr[c + 1]].tolist() for c in range(len(class_ptr) - 1)]
    floor = 1e-9 * float(np.ptp(mesh.a[mesh.frame], axis=0).prod())
    slow = relax_toward_naive(start, goal, tri, classes, 3, vecblend.config.EMBED_KEEP, floor)
    scale = float(np.ptp(mesh.a, axis=0).max())
    np.testing.assert_allclose(fast, slow, atol=1e-6 * scale)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(radii, st.integers(0, 2**31))
def test_sparse_lu_solve_matches_the_dense_solve(r, seed) -> None:
    """The embedding's sparse LU on fixed patterns (no pivoting, a minimum-degree order)
    against a dense solve with partial pivoting of the same system, written out from the
    definition "each free vertex is its weights' combination of its neighbours"; and the
    fill pattern of its factors against the elimination graph's."""
    from vecblend.mesh._kernels import elimination_rows
    from vecblend.mesh.embed import mean_value_weights

    from .naive import fill_rows_naive, solve_dense_naive

    rng, mesh, emb = _star_embedding(r, seed)
    if mesh is None:
        return
    t = float(rng.uniform(0.05, 0.95))
    lam = emb.interpolated(t)
    fast = emb.solve(lam)
    i, j, _ = mean_value_weights(mesh.a, mesh.triangles)
    fixed = np.isin(np.arange(len(mesh.a)), mesh.frame)
    keep = ~fixed[i]
    i, j = i[keep], j[keep]
    free = np.nonzero(~fixed)[0]
    index = {int(v): k for k, v in enumerate(free)}
    m = np.eye(len(free))
    rhs = np.zeros((len(free), 2))
    for a_, b_, w in zip(i.tolist(), j.tolist(), lam.tolist()):
        if b_ in index:
            m[index[a_], index[b_]] -= w
        else:
            rhs[index[a_]] += w * mesh.a[b_]
    slow = solve_dense_naive(m, rhs)
    scale = float(np.ptp(mesh.a, axis=0).max())
    np.testing.assert_allclose(fast[free], slow, atol=1e-9 * scale)
    # the symbolic factorisation on a random order of the same graph
    order = rng.permutation(len(free))
    rank = np.argsort(order)
    edges = {(int(rank[index[a_]]), int(rank[index[b_]])) for a_, b_ in zip(i.tolist(), j.tolist()) if b_ in index}
    edges |= {(v, u) for u, v in edges} | {(k, k) for k in range(len(free))}
    keys = np.array(sorted(u * len(free) + v for u, v in edges), dtype=np.int64)
    ptr = np.searchsorted(keys, np.arange(len(free) + 1) * len(free)).astype(np.int64)
    l_ptr, l_col = elimination_rows(ptr, keys % len(free))
    want = fill_rows_naive(len(free), edges)
    assert [l_col[l_ptr[k]:l_ptr[k + 1]].tolist() for k in range(len(free))] == want


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(radii, st.integers(0, 2**31))
def test_frame_weights_match_the_oracle(r, seed) -> None:
    """The weights of an embedded frame from a reference that may be tangled (the
    straight-line frame): the kernel against the per-vertex definition."""
    from .naive import embedding_weights_naive

    rng, mesh, emb = _star_embedding(r, seed)
    if mesh is None:
        return
    t = float(rng.uniform(0.05, 0.95))
    ref = (1 - t) * mesh.a + t * mesh.b
    ref[mesh.frame] = mesh.a[mesh.frame]
    fixed = np.isin(np.arange(len(mesh.a)), mesh.frame)
    fast = emb.weights(t, ref)
    slow = embedding_weights_naive(ref, mesh.triangles, fixed, emb.intrinsic(t), config.EMBED_TRUST)
    np.testing.assert_allclose(fast, slow, rtol=1e-9, atol=1e-12)
    # a reference tangled for sure: a contour vertex thrown far out of its star
    ref[0] += 10 * np.ptp(mesh.a, axis=0)
    fast = emb.weights(t, ref)
    slow = embedding_weights_naive(ref, mesh.triangles, fixed, emb.intrinsic(t), config.EMBED_TRUST)
    np.testing.assert_allclose(fast, slow, rtol=1e-9, atol=1e-12)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(radii, st.integers(0, 2**31))
def test_intrinsic_weights_are_the_interpolated_stars_and_embed_validly(r, seed) -> None:
    """The fallback weights (Surazhsky & Gotsman's intrinsic stars): the ends' mean-value
    weights at 0 and 1; in between positive, reproducing each vertex from its star built
    explicitly of the blended corner angles and edge lengths (mean-value coordinates'
    linear precision); and the embedding they solve is valid."""
    from vecblend.mesh.embed import mean_value_weights

    from .naive import intrinsic_star_naive

    rng, mesh, emb = _star_embedding(r, seed)
    if mesh is None:
        return
    np.testing.assert_allclose(emb.intrinsic(0.0), emb.weights(0.0, mesh.a), rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(emb.intrinsic(1.0), emb.weights(1.0, mesh.b), rtol=1e-9, atol=1e-12)
    t = float(rng.uniform(0.05, 0.95))
    w = emb.intrinsic(t)
    assert np.all(w > 0)
    i, j, _ = mean_value_weights(mesh.a, mesh.triangles)
    keep = ~np.isin(i, mesh.frame)
    i, j = i[keep], j[keep]
    for v in rng.choice(np.unique(i), size=min(5, len(np.unique(i))), replace=False):
        star_pos = intrinsic_star_naive(mesh.a, mesh.b, mesh.triangles, int(v), t)
        mine = i == v
        assert abs(w[mine].sum() - 1) < 1e-9
        centre = sum(wk * np.array(star_pos[int(jk)]) for wk, jk in zip(w[mine], j[mine]))
        scale = max(np.hypot(*p) for p in star_pos.values())
        assert np.hypot(*centre) < 1e-9 * scale
    pos = emb.solve(w)
    tri = mesh.triangles
    assert np.all(orient(pos[tri[:, 0]], pos[tri[:, 1]], pos[tri[:, 2]]) > 0)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(radii, st.integers(0, 2**31))
def test_pieces_placed_on_the_mesh_match_the_oracle(r, seed) -> None:
    """A meshed frame's pieces (random Béziers along the contour, some with a chord that
    is a point) placed onto an embedded frame: the kernel against the per-piece
    complex-number oracle."""
    from vecblend.morph.meshpaths import MeshPath

    from .naive import place_naive

    rng, mesh, emb = _star_embedding(r, seed)
    if mesh is None:
        return
    n = len(r)
    mp = MeshPath(np.arange(n, dtype=np.int64), np.array([0, n], dtype=np.int64), emb)
    ring = star(r)
    base = np.empty((n, 4, 2))
    base[:, 0], base[:, 3] = ring, np.roll(ring, -1, axis=0)
    base[:, 1:3] = base[:, :1] + rng.normal(0.0, 2.0, (n, 2, 2))
    point = rng.random(n) < 0.1
    base[point, 3] = base[point, 0]
    t = float(rng.uniform(0.05, 0.95))
    every = emb.at(t)
    nxt = (np.arange(n) + 1) % n
    third = {}
    for tri in mesh.triangles.tolist():
        for k in range(3):
            third[(tri[k], tri[(k + 1) % 3])] = tri[(k + 2) % 3]
    left = np.array([third[(k, int(nxt[k]))] for k in range(n)])
    right = np.array([third[(int(nxt[k]), k)] for k in range(n)])
    slow = place_naive(base, every, nxt, left, right, vecblend.config.MESH_CURVE_ROOM)
    fast = base.copy()
    mp.place(t, fast)
    scale = float(np.ptp(mesh.a, axis=0).max())
    np.testing.assert_allclose(fast, slow, atol=1e-9 * scale)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(radii, st.integers(0, 2**31), st.booleans())
def test_edge_flips_match_the_oracle(r, seed, hole) -> None:
    """The flip kernel against the plain-Python flips edge by edge, triangle for triangle,
    on the overlay of star pairs (with a hole, some): the same flips in the same order."""
    from vecblend.mesh.simplify import flip

    from .naive import flip_naive

    rng = np.random.default_rng(seed)
    a = [star(r)]
    b = [star(rng.uniform(3.0, 10.0, len(r))) * [1.0, rng.uniform(0.3, 1.5)]]
    if hole:
        a.append(star(np.full(6, 1.0))[::-1].copy())
        b.append(star(np.full(6, 1.5))[::-1].copy())
    try:
        mesh = compatible_mesh(a, b)
    except MeshError:
        return
    assert np.array_equal(flip(mesh).triangles, flip_naive(mesh))


@settings(max_examples=20, deadline=None)
@given(st.integers(0, 2**31))
def test_faces_of_a_planar_graph_match_the_oracle(seed) -> None:
    """The face-walk kernel of the overlay against the plain-Python walk, on the half-edges
    of a Delaunay triangulation of random points with some edges dropped (faces of more
    than three sides, fanned)."""
    from scipy.spatial import Delaunay

    from vecblend.mesh._kernels import fan_faces

    from .naive import fan_faces_naive

    rng = np.random.default_rng(seed)
    pts = rng.uniform(0, 10, (int(rng.integers(4, 40)), 2))
    tri = Delaunay(pts).simplices
    edges = {tuple(sorted((int(t[k]), int(t[(k + 1) % 3])))) for t in tri for k in range(3)}
    hull = {tuple(sorted(e)) for e in Delaunay(pts).convex_hull.tolist()}
    inner = sorted(edges - hull)
    drop = set(map(tuple, rng.permutation(np.array(inner, dtype=np.int64).reshape(-1, 2))[:len(inner) // 5].tolist()))
    e = np.array(sorted(edges - drop), dtype=np.int64)
    src, dst = np.concatenate([e[:, 0], e[:, 1]]), np.concatenate([e[:, 1], e[:, 0]])
    order = np.lexsort((np.arctan2(pts[dst, 1] - pts[src, 1], pts[dst, 0] - pts[src, 0]), src))
    src, dst = src[order], dst[order]
    first = np.searchsorted(src, np.arange(len(pts)))
    last = np.searchsorted(src, np.arange(len(pts)), side="right")
    key = {(int(x), int(y)): h for h, (x, y) in enumerate(zip(src, dst))}
    twin = np.array([key[(int(y), int(x))] for x, y in zip(src, dst)])
    nxt = np.where(twin > first[dst], twin - 1, last[dst] - 1).astype(np.int64)
    px, py = np.ascontiguousarray(pts[:, 0]), np.ascontiguousarray(pts[:, 1])
    got = fan_faces(nxt, src.astype(np.int64), px, py)
    assert np.array_equal(got, fan_faces_naive(nxt, src, px, py))
    assert len(got) >= len(tri) - 2 * len(drop)  # every bounded face fanned


def test_rigid_path_turns_a_turned_shape() -> None:
    """A bar turned a quarter: the rigid frame halfway is the bar turned an eighth."""
    bar = np.array([[-10.0, -2.0], [0.0, -2.0], [10.0, -2.0], [10.0, 2.0], [0.0, 2.0], [-10.0, 2.0]])
    q = np.array([[0.0, -1.0], [1.0, 0.0]])
    mesh = simplify(compatible_mesh([bar], [bar @ q.T]))
    mid = Rigid(mesh).at(0.5)[:6]
    c = np.sqrt(0.5)
    want = bar @ np.array([[c, -c], [c, c]]).T
    assert np.abs(mid - want).max() < 0.05 * 20  # within 5% of its length; the frame stands still
    lengths = np.hypot(*(mid[2] - mid[0]))
    assert abs(lengths - 20.0) < 1.0  # no squash: a linear blend passes through length 14


def _pair(name_a: str, name_b: str):
    return vecblend.read_svg(SAMPLES / name_a), vecblend.read_svg(SAMPLES / name_b)


@pytest.mark.parametrize("path", ["rigid", "embedded", "auto"])
def test_mesh_paths_keep_the_ends_and_write_curves(path) -> None:
    a, b = _pair("heart.svg", "star.svg")
    m = vecblend.morph(a, b, path=path)
    assert m.at(0.0) is a and m.at(1.0) is b
    frame = m.sample(1e-9).segments  # A, but for the chamfer of its collapsed segments
    np.testing.assert_allclose(frame[:, 0], m.plan.segments_a[:, 0], atol=1e-3 * 200)
    mid = m.at(0.5)
    curved = np.abs(mid.shapes[0].contours[0].segments[:, 1:3].mean(axis=1)
                    - mid.shapes[0].contours[0].segments[:, [0, 3]].mean(axis=1)).max()
    assert curved > 1e-3  # Béziers, not a polyline
    rep = m.report().to_dict()
    assert rep["shapes"][0]["path"] in ("linear", "rigid", "embedded") and rep["shapes"][0]["path_reason"]


def test_embedded_heart_to_star_is_knot_free_on_a_finer_flattening() -> None:
    a, b = _pair("heart.svg", "star.svg")
    m = vecblend.morph(a, b, path="embedded")
    assert [p.path for p in m.paths] == ["embedded"]
    for t in np.linspace(0, 1, 50):
        assert knots(m.at(float(t)), per_segment=24) == [], t


@pytest.mark.parametrize("names", [("spigotmc.svg", "nfc.svg"), ("curseforge.svg", "onestream.svg"),
                                   ("dictionarydotcom.svg", "vscodium.svg")])
def test_embedded_curves_stay_apart_at_hairpins(names) -> None:
    """Icons whose mesh polygon has thin hairpins and sharp spikes: the Béziers written
    (flattened finer than the mesh) cross nothing either, at any of 40 times."""
    a, b = (vecblend.read_svg(DATA / "icons" / n) for n in names)
    m = vecblend.morph(a, b, path="embedded")
    assert {p.path for p in m.paths} == {"embedded"}
    for t in np.linspace(0, 1, 42)[1:-1]:
        assert knots(m.at(float(t)), per_segment=16) == [], t


def test_a_tiny_loop_where_a_contour_closes_is_untied_for_the_mesh() -> None:
    """The last node a hair past the first (a loop 0.05 across in a 10-unit square, as drawn
    outlines often have): the contour still gets its mesh, and no in-between draws the loop."""
    a = vecblend.parse_svg(f'<svg {NS} width="20" height="20"><path d="M0 0H10V10H0.05V-0.05Z"/></svg>')
    b = vecblend.parse_svg(f'<svg {NS} width="20" height="20"><path d="M2 6C2 1 14 1 14 6S2 11 2 6Z"/></svg>')
    assert knots(a)  # the drawing as given crosses itself
    m = vecblend.morph(a, b, path="embedded")
    assert [p.path for p in m.paths] == ["embedded"]
    for t in np.linspace(0, 1, 22)[1:-1]:
        assert knots(m.at(float(t)), per_segment=16) == [], t


def test_an_island_in_a_closing_hole_shrinks_with_it_instead_of_crossing_it() -> None:
    """A: a frame with a hole and an island in the hole; B: two squares side by side (not
    level: mirror-symmetric, the frame would be cut in two instead). The island lies
    inside the hole on one side only, so no morph keeps it whole without the hole
    crossing it: embedded lets it shrink (inside the hole's closing copy) while its partner
    grows, all in one mesh, and no frame knots."""
    a = vecblend.parse_svg(f'<svg {NS} width="100" height="100"><path d="M10 10H90V90H10Z M30 30V70H70V30Z '
                           f'M40 40H60V60H40Z"/></svg>')
    b = vecblend.parse_svg(f'<svg {NS} width="100" height="100"><path d="M5 20H45V60H5Z M55 24H95V64H55Z"/></svg>')
    assert knots(a) == [] and knots(b) == []
    m = vecblend.morph(a, b, path="embedded")
    assert [p.path for p in m.paths] == ["embedded"]
    assert sorted(c.kind for c in m.report().shapes[0].contours).count("grows") >= 1
    for t in np.linspace(0, 1, 32)[1:-1]:
        assert knots(m.at(float(t)), per_segment=16) == [], t


def test_unpaired_contours_leave_the_later_shapes_meshes_in_their_own_rows() -> None:
    """The island of the test above, with a second, meshed shape after it: once the island
    is made a contour that shrinks and one that grows, the contours after it are numbered
    anew, and the second shape's mesh must move the second shape's rows. Every shape stays
    near the box of its two ends at every t (the first shape's copies in the mesh's frame
    a little outside), and neither reaches the other's side of the canvas."""
    a = vecblend.parse_svg(f'<svg {NS} width="300" height="100"><path d="M10 10H90V90H10Z M30 30V70H70V30Z '
                           f'M40 40H60V60H40Z"/><path fill="red" d="M200 20H260V80H200Z"/></svg>')
    b = vecblend.parse_svg(f'<svg {NS} width="300" height="100"><path d="M5 20H45V60H5Z M55 24H95V64H55Z"/>'
                           f'<path fill="red" d="M210 30L280 50L210 70L240 50Z"/></svg>')
    m = vecblend.morph(a, b, path="embedded")
    assert [p.path for p in m.paths] == ["embedded", "embedded"]
    assert "grows" in [c.kind for c in m.report().shapes[0].contours]
    boxes = [(min(sa.bounds()[0], sb.bounds()[0]), max(sa.bounds()[2], sb.bounds()[2])) for sa, sb in zip(a.shapes, b.shapes)]
    for t in (1e-9, 0.25, 0.5, 0.75, 1 - 1e-9):
        for s, (lo, hi) in zip(m.at(t).shapes, boxes):
            x = np.vstack([c.segments.reshape(-1, 2) for c in s.contours])[:, 0]
            assert lo - 10 <= x.min() and x.max() <= hi + 10, (t, lo, hi, x.min(), x.max())


def test_untie_collapses_small_loops_only() -> None:
    ring = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.05, 10.0], [0.05, -0.05]])
    out = untie(ring, 0.1)
    assert out.shape == ring.shape and np.all(out[[1, 2, 3]] == ring[[1, 2, 3]])
    assert np.abs(out - ring).max() <= 0.1 and not np.array_equal(out, ring)
    np.testing.assert_array_equal(untie(ring, 0.01), ring)  # a loop larger than the limit stays
    square = ring[:4].copy()
    assert untie(square, 0.1) is square  # simple: as it is
    bow = np.array([[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]])
    np.testing.assert_array_equal(untie(bow, 1.0), bow)  # a figure eight is no tiny loop


def test_separate_moves_touching_contours_apart_and_leaves_overlaps() -> None:
    import shapely

    a = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])
    b = a + 10.0  # touches a at (10, 10)
    out = separate([a, b], 0.05)
    assert not shapely.LinearRing(out[0]).intersects(shapely.LinearRing(out[1]))
    assert max(np.abs(x - y).max() for x, y in zip(out, [a, b])) <= 0.05 + 1e-12
    apart = [a, a + 20.0]
    assert separate(apart, 0.05) is apart  # nothing touches: as given
    overlap = [a, a + 5.0]
    assert separate(overlap, 0.05) is overlap  # a real overlap: left for the mesh to refuse


@pytest.mark.parametrize("apart", [0.0, 3.5e-15])
def test_separate_opens_a_contour_that_passes_through_a_node_twice(apart) -> None:
    """Two triangles drawn as one contour through their common corner (a pinch), there
    exactly or a rounding error apart (org's icon: the mesh then held triangles of no
    float area, which folded): the two corners are moved into the contour's inside, so
    that it is simple, by at most the chamfer's size."""
    import shapely

    pinch = np.array([[0.0, 0.0], [10.0, 0.0], [5.0, 5.0], [10.0, 10.0], [0.0, 10.0], [5.0 + apart, 5.0]])
    assert not shapely.LinearRing(pinch).is_simple or apart > 0
    (out,) = separate([pinch], 0.05)
    assert shapely.LinearRing(out).is_simple
    assert np.abs(out - pinch).max() <= 0.05 + 1e-12
    assert np.hypot(*(out[2] - out[5])) > 0.05
    assert np.array_equal(out[[0, 1, 3, 4]], pinch[[0, 1, 3, 4]])


def test_separate_gives_back_only_the_rings_it_cannot_mend() -> None:
    """A pinched contour beside one that really crosses itself (a bow tie): the pinch is
    opened, the bow tie given back as drawn (both were, once: the whole shape then went
    without a mesh, googledataproc → alltrails)."""
    import shapely

    pinch = np.array([[0.0, 0.0], [10.0, 0.0], [5.0, 5.0], [10.0, 10.0], [0.0, 10.0], [5.0, 5.0]])
    bow = np.array([[20.0, 0.0], [30.0, 10.0], [30.0, 0.0], [20.0, 10.0]])
    out = separate([pinch, bow], 0.05)
    assert shapely.LinearRing(out[0]).is_simple
    assert out[1] is bow or np.array_equal(out[1], bow)


def test_a_contour_through_a_node_twice_gets_a_mesh_and_never_knots() -> None:
    """The pinched contour morphed to a square on the embedded path: meshed (not left to
    straight lines, which cross it over itself), every in-between knot-free, the ends as
    drawn."""
    a = vecblend.parse_svg(f'<svg {NS} width="100" height="100"><path d="M10 10H90L50 50L90 90H10L50 50Z"/></svg>')
    b = vecblend.parse_svg(f'<svg {NS} width="100" height="100"><path d="M30 20H70V80H30Z"/></svg>')
    m = vecblend.morph(a, b, path="embedded")
    assert {p.path for p in m.paths} == {"embedded"}, m.paths
    for t in np.linspace(0, 1, 12)[1:-1]:
        assert knots(m.at(float(t)), per_segment=16) == [], t
    assert outline_distance(m.at(0.0), a) < 1e-9 and outline_distance(m.at(1.0), b) < 1e-9


def test_of_two_contours_that_meet_only_the_smaller_is_meshed_apart() -> None:
    """An outline with a hole, and a small square overlapping the outline's edge (the two
    meet: no mesh holds both): the small square alone is meshed apart, the outline keeps
    its hole on one mesh (split from both, the hole crossed the outline in the frames of
    quicklook → remark), and the report says so."""
    ring = "M10 10H90V90H10Z M30 30V70H70V30Z M80 40H100V60H80Z"
    a = vecblend.parse_svg(f'<svg {NS} width="110" height="100"><path d="{ring}"/></svg>')
    b = vecblend.parse_svg(f'<svg {NS} width="110" height="100"><path d="{ring}" transform="translate(3 4)"/>'
                           '</svg>')
    m = vecblend.morph(a, b, path="embedded")
    groups = sorted(m.paths, key=lambda p: len(p.contours))
    assert [len(p.contours) for p in groups] == [1, 2], m.paths
    assert {p.path for p in groups} == {"embedded"}
    import re

    said = re.search(r"; meshed apart from contour (\d+), which meets contour (\d+) on side [AB]$", groups[1].reason)
    assert said, groups[1].reason
    assert (int(said[1]),) == groups[0].contours and int(said[2]) in groups[1].contours


def _curved(ring: np.ndarray) -> str:
    """A closed path through ``ring``'s vertices, smooth (Catmull-Rom turned into cubics)."""
    n = len(ring)
    d = [f"M{ring[0, 0]:.6f} {ring[0, 1]:.6f}"]
    for i in range(n):
        p0, p1, p2, p3 = ring[i - 1], ring[i], ring[(i + 1) % n], ring[(i + 2) % n]
        c1, c2 = p1 + (p2 - p0) / 6.0, p2 - (p3 - p1) / 6.0
        d.append(f"C{c1[0]:.6f} {c1[1]:.6f} {c2[0]:.6f} {c2[1]:.6f} {p2[0]:.6f} {p2[1]:.6f}")
    return " ".join(d) + "Z"


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.floats(1.0, 10.0), min_size=5, max_size=40), st.integers(0, 2**31))
def test_embedded_bezier_frames_never_knot(r, seed) -> None:
    """Curved star-shaped outlines with deep, narrow spikes, blended to others: wherever
    the drawings themselves are simple, no frame's curves cross (flattened finer than the
    mesh), at 30 times."""
    rng = np.random.default_rng(seed)
    a = star(r)
    b = star(rng.uniform(1.0, 10.0, len(r)), turn=-1.0)[::-1] * [1.0, rng.uniform(0.4, 1.4)] + rng.uniform(-5, 5, 2)
    svg = '<svg {} width="40" height="40" viewBox="-20 -20 40 40"><path d="{}"/></svg>'
    da, db = (vecblend.parse_svg(svg.format(NS, _curved(x))) for x in (a, b))
    if knots(da, per_segment=16) or knots(db, per_segment=16):
        return
    m = vecblend.morph(da, db, path="embedded")
    if {p.path for p in m.paths} != {"embedded"}:
        return
    for t in np.linspace(0, 1, 32)[1:-1]:
        assert knots(m.at(float(t)), per_segment=16) == [], t


def test_auto_proves_easy_pairs_and_meshes_knotted_ones() -> None:
    a, b = _pair("heart.svg", "star.svg")  # both symmetric: the straight path keeps the mirror
    assert [(p.path, p.reason) for p in vecblend.morph(a, b).paths] == [("linear", "straight lines keep the mirror and check clean")]
    bar_a, bar_b = _pair("bar_a.svg", "bar_b.svg")
    assert [p.reason for p in vecblend.morph(bar_a, bar_b, symmetry="none").paths] == ["proved knot-free"]
    # two simple-icons (CC0) whose straight-line blend knots
    a, b = (vecblend.read_svg(DATA / "icons" / n) for n in ("autodesk.svg", "wattpad.svg"))
    lin = vecblend.morph(a, b, path="linear")
    assert any(knots(lin.at(float(t))) for t in np.linspace(0.05, 0.95, 19))
    auto = vecblend.morph(a, b)
    assert auto.paths[0].path in ("rigid", "embedded"), auto.paths
    assert not any(knots(auto.at(float(t)), per_segment=24) for t in np.linspace(0.05, 0.95, 19))
    assert f"{auto.paths[0].path} path" in str(auto.report())


def test_embedded_is_translation_equivariant() -> None:
    a, b = _pair("heart.svg", "star.svg")
    shift = 'transform="translate(37 -11)"'
    ta = vecblend.parse_svg((SAMPLES / "heart.svg").read_text().replace("<path", f"<path {shift}", 1))
    tb = vecblend.parse_svg((SAMPLES / "star.svg").read_text().replace("<path", f"<path {shift}", 1))
    m0 = vecblend.morph(a, b, path="embedded").sample(0.4).segments
    m1 = vecblend.morph(ta, tb, path="embedded").sample(0.4).segments
    np.testing.assert_allclose(m0 + [37.0, -11.0], m1, atol=1e-6 * 200)


def test_cli_takes_every_path(tmp_path) -> None:
    from vecblend.cli import main

    for path in ("auto", "linear", "intrinsic", "rigid", "embedded"):
        out = tmp_path / f"{path}.svg"
        assert main(["frame", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(out),
                     "--path", path]) == 0
        assert out.read_text().startswith("<svg")


def test_orient_is_exact_on_a_grid_of_collinear_points() -> None:
    """Points on a 0.1 grid: many exact zeros, shared points and near-collinear triples that
    rounding gets wrong (0.1 is not a float), all against rational arithmetic."""
    rng = np.random.default_rng(1)
    pts = rng.integers(-3, 4, (3000, 3, 2)).astype(np.float64) * 0.1
    got = orient(pts[:, 0], pts[:, 1], pts[:, 2])
    assert [int(g) for g in got] == [exact_orient(*p) for p in pts]


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**31))
def test_distance_to_edges_is_the_all_pairs_distance(seed) -> None:
    """The compiled loop and the spatial index against every point measured to every edge
    (some edges points)."""
    from vecblend.geometry import polygon
    from vecblend.geometry.polygon import distance_to_edges

    rng = np.random.default_rng(seed)
    p0 = rng.integers(0, 8, (int(rng.integers(1, 30)), 2)).astype(np.float64)
    p1 = np.where(rng.random((len(p0), 1)) < 0.2, p0, rng.integers(0, 8, p0.shape).astype(np.float64))
    pts = rng.uniform(-2, 10, (25, 2))
    want = []
    for x in pts:
        best = np.inf
        for a, b in zip(p0, p1):
            d = b - a
            f = 0.0 if not d.any() else min(max(float((x - a) @ d / (d @ d)), 0.0), 1.0)
            best = min(best, float(np.hypot(*(a + f * d - x))))
        want.append(best)
    np.testing.assert_allclose(distance_to_edges(pts, p0, p1), want, rtol=1e-12, atol=1e-12)
    assert np.all(np.isinf(distance_to_edges(pts, p0[:0], p1[:0])))
    keep = polygon.DISTANCE_PAIRS
    try:
        polygon.DISTANCE_PAIRS = 0
        np.testing.assert_allclose(distance_to_edges(pts, p0, p1), want, rtol=1e-12, atol=1e-12)
    finally:
        polygon.DISTANCE_PAIRS = keep


def test_an_overlay_past_its_bound_is_refused(monkeypatch) -> None:
    """No face may make more Steiner vertices than the bound: past it, no mesh (and the
    morph says so and blends in straight lines)."""
    import vecblend.mesh.compatible as compatible

    t = np.linspace(0, 2 * np.pi, 60, endpoint=False)
    a = np.column_stack([np.cos(t), np.sin(t)]) * (5 + np.cos(7 * t))[:, None]
    b = np.column_stack([np.cos(t), np.sin(t)]) * (5 + np.sin(5 * t))[:, None]
    assert len(compatible_mesh([a], [b]).a) > 64  # unbounded, this pair needs Steiner vertices
    monkeypatch.setattr(compatible, "MAX_STEINER", 0)
    with pytest.raises(MeshError, match="cross"):
        compatible_mesh([a], [b])
    m = vecblend.morph(*_pair("heart.svg", "star.svg"), path="embedded", symmetry="none")
    assert [p.path for p in m.paths] == ["linear"] and "cross" in m.paths[0].reason
    assert m.at(0.5).shapes


def test_what_a_mesh_cannot_take_keeps_straight_lines_and_says_why() -> None:
    line_a = vecblend.parse_svg(f'<svg {NS} width="100" height="100"><path d="M10 10L90 90" stroke="black"/></svg>')
    line_b = vecblend.parse_svg(f'<svg {NS} width="100" height="100"><path d="M10 90L90 10" stroke="black"/></svg>')
    m = vecblend.morph(line_a, line_b, path="embedded")
    assert [(p.path, p.reason) for p in m.paths] == [("linear", "open contours (strokes) have no mesh")]
    a, b = _pair("face_a.svg", "face_b.svg")
    m = vecblend.morph(a, b, path="embedded", features=SAMPLES / "faces.features.json")
    assert {p.reason for p in m.paths} == {"a feature-driven morph has no mesh"}
    assert m.at(0.5).shapes


def test_compatible_shapes_and_transfer_are_those_of_the_plan_as_made() -> None:
    a, b = (vecblend.read_svg(DATA / "icons" / n) for n in ("autodesk.svg", "wattpad.svg"))
    lin, emb = vecblend.morph(a, b, path="linear"), vecblend.morph(a, b, path="embedded")
    assert len(emb.plan.segments_a) > len(lin.plan.segments_a)  # cut at the mesh's vertices
    for x, y in zip(lin.compatible_shapes()[0], emb.compatible_shapes()[0]):
        for cx, cy in zip(x.contours, y.contours):
            np.testing.assert_array_equal(cx.segments, cy.segments)
    for x, y in zip(lin.transfer(a, 0), emb.transfer(a, 0)):
        for cx, cy in zip(x.contours, y.contours):
            np.testing.assert_array_equal(cx.segments, cy.segments)


def test_the_report_counts_the_contours_own_segments() -> None:
    a, b = _pair("heart.svg", "star.svg")
    plain = vecblend.morph(a, b, path="linear").report().to_dict()
    meshed = vecblend.morph(a, b, path="embedded").report().to_dict()
    count = [[c["segments"] for c in s["contours"]] for s in plain["shapes"]]
    assert [[c["segments"] for c in s["contours"]] for s in meshed["shapes"]] == count
    assert meshed["shapes"][0]["path"] == "embedded"


def test_a_solve_the_kernel_refuses_falls_back_to_superlu(monkeypatch) -> None:
    """Were rounding ever to make a pivot non-positive, the kernel says so and the same
    system is solved by SuperLU with pivoting: the same positions."""
    import vecblend.mesh._kernels as kernels

    th = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    a = np.c_[np.cos(th), np.sin(th)] * 5
    emb = Embedding(simplify(compatible_mesh([a], [a * [1.0, 0.5] + [1.0, 0.0]])))
    want = emb.solve(emb.interpolated(0.4))
    monkeypatch.setattr(kernels, "system_solve", lambda *args: -1)
    np.testing.assert_allclose(emb.solve(emb.interpolated(0.4)), want, atol=1e-12)


@settings(max_examples=80, deadline=None)
@given(st.integers(0, 10**6))
def test_chords_clear_kernel_matches_the_oracle(seed) -> None:
    """Vertices on a chord (exactly, within the tolerance, or just past it), copies of its
    ends, and chords of every kind: the kernel says what the one-vertex-at-a-time oracle says."""
    from vecblend.mesh._kernels import chords_clear

    from .naive import chords_clear_naive

    rng = np.random.default_rng(seed)
    n = int(rng.integers(4, 30))
    poly = np.round(rng.uniform(0, 10, (n, 2)), int(rng.integers(0, 3)))
    ci = rng.integers(0, n, 25)
    cj = rng.integers(0, n, 25)
    for k in range(0, 25, 3):  # put some vertex on, or beside, a chord
        v = int(rng.integers(n))
        f = float(rng.choice([0.0, 0.3, 0.5, 1.0]))
        off = float(rng.choice([0.0, 5e-10, 2e-9]))
        poly[v] = poly[ci[k]] + f * (poly[cj[k]] - poly[ci[k]]) + off
    tol = 1e-9 * float(np.ptp(poly, axis=0).max())
    got = np.empty(25, dtype=np.bool_)
    chords_clear(np.ascontiguousarray(poly[:, 0]), np.ascontiguousarray(poly[:, 1]), ci.astype(np.int64),
                 cj.astype(np.int64), tol, got)
    assert np.array_equal(got, chords_clear_naive(poly, ci, cj, tol))


@pytest.mark.parametrize("seed", range(12))
def test_overlay_is_made_of_the_chords_and_crossings_of_both_sides(seed) -> None:
    """The overlay of two triangulations of one n-gon, against sets of chords built one
    triangle at a time: its crossings are exactly the pairs of chords that interleave,
    and its triangles use exactly the sides, shared chords and cut chords as edges."""
    from vecblend.mesh._kernels import ear_clip
    from vecblend.mesh.compatible import overlay

    from .naive import overlay_edges_naive

    rng = np.random.default_rng(seed)
    n = int(rng.integers(5, 40))
    tris = []
    for _ in range(2):  # two triangulations of a convex n-gon, from random ear orders
        phi = np.sort(rng.uniform(0, 2 * np.pi, n))
        hull = np.column_stack([np.cos(phi), np.sin(phi)])
        out = np.empty((n - 2, 3), dtype=np.int64)
        shift = int(rng.integers(n))
        order = np.roll(np.arange(n), shift)
        assert ear_clip(np.ascontiguousarray(hull[order, 0]), np.ascontiguousarray(hull[order, 1]), out) == n - 2
        tris.append(order[out])
    tri, chords_a, s, chords_b, u = overlay(n, tris[0], tris[1])
    edges, a_only, b_only, crossings = overlay_edges_naive(n, tris[0], tris[1])
    assert sorted(map(tuple, chords_a.tolist())) == sorted(a_only[x] for x, _ in crossings)
    assert sorted(map(tuple, chords_b.tolist())) == sorted(b_only[y] for _, y in crossings)
    assert np.all((s > 0) & (s < 1) & (u > 0) & (u < 1))
    got = {tuple(sorted((int(t[k]), int(t[(k + 1) % 3])))) for t in tri for k in range(3)}
    sides_and_shared = {tuple(sorted(e)) for e in edges}
    assert sides_and_shared <= got  # every side and shared chord is an overlay edge
    assert len(tri) == n - 2 + 2 * len(crossings)  # Euler: each crossing adds two triangles


def _fraction_area(poly) -> Fraction:
    pts = [(Fraction(float(x)), Fraction(float(y))) for x, y in poly]
    return sum((pts[i][0] * pts[(i + 1) % len(pts)][1] - pts[(i + 1) % len(pts)][0] * pts[i][1]
                for i in range(len(pts))), Fraction(0)) / 2


@settings(max_examples=60, deadline=None)
@given(st.integers(5, 40), st.integers(0, 2 ** 32 - 1), st.sampled_from([1.0, 1e-4, 1e-7]),
       st.sampled_from([0.0, 14.0, 3000.0]))
def test_ear_clip_triangulates_faces_of_any_size_anywhere(n, seed, size, offset) -> None:
    """Ear clipping a star-shaped polygon, however small against its coordinates (a detail
    1e-7 across at 14 units stalled it, its margin being relative to the coordinates), and
    with three corners on one line: n - 2 triangles of its own vertices, each
    counterclockwise under exact predicates, their areas summing exactly to the polygon's."""
    from vecblend.mesh._kernels import ear_clip

    rng = np.random.default_rng(seed)
    phi = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.3, 1.0, n)
    poly = np.column_stack([r * np.cos(phi), r * np.sin(phi)])
    k = int(rng.integers(n))  # a corner put on the line of its neighbours: a flat corner
    poly[k] = 0.5 * (poly[k - 1] + poly[(k + 1) % n])
    poly = offset + size * poly
    if _fraction_area(poly) <= 0 or not shapely.Polygon(poly).is_valid:
        return
    out = np.empty((n - 2, 3), dtype=np.int64)
    assert ear_clip(np.ascontiguousarray(poly[:, 0]), np.ascontiguousarray(poly[:, 1]), out) == n - 2
    assert np.all(orient(poly[out[:, 0]], poly[out[:, 1]], poly[out[:, 2]]) > 0)
    assert sum((_fraction_area(poly[t]) for t in out), Fraction(0)) == _fraction_area(poly)


def test_a_hole_no_straight_cut_frees_is_cut_along_a_bent_path() -> None:
    """producthunt → airplayaudio (CC0): a contour that grows sits where, on one side or
    the other, every straight cut to the face's boundary crosses something; the cut bends
    through the face's triangles instead, at Steiner vertices of its own. The mesh is valid
    on both sides (exactly), and every embedded frame is free of knots."""
    from vecblend.mesh import compatible

    a, b = (vecblend.read_svg(DATA / "icons" / n) for n in ("producthunt.svg", "airplayaudio.svg"))
    bent = []
    original = compatible._bent_bridge

    def spy(*args):
        got = original(*args)
        bent.append(got)
        return got

    compatible._bent_bridge = spy
    try:
        m = vecblend.morph(a, b, path="embedded")
    finally:
        compatible._bent_bridge = original
    assert bent and all(len(at_a) == len(at_b) >= 1 for _, _, at_a, at_b in bent)
    assert [p.path for p in m.paths] and {p.path for p in m.paths} == {"embedded"}, m.paths
    for mesh in m.meshes:
        tri = mesh.triangles
        for pos in (mesh.a, mesh.b):
            assert np.all(orient(pos[tri[:, 0]], pos[tri[:, 1]], pos[tri[:, 2]]) > 0)
        assert len(mesh.a) > mesh.contour_vertices + 4  # the bends are Steiner vertices
    for t in np.linspace(0, 1, 12)[1:-1]:
        assert knots(m.at(float(t)), per_segment=16) == [], t


def test_the_cuts_of_a_face_are_bounded(monkeypatch) -> None:
    """A face whose holes need more cut tries than ``MAX_CUTS_TRIED`` gets no mesh, said
    why, instead of minutes of tries (a face of 119 holes took 3.7 minutes)."""
    from vecblend.mesh import compatible

    a, b = (vecblend.read_svg(DATA / "icons" / n) for n in ("producthunt.svg", "airplayaudio.svg"))
    monkeypatch.setattr(compatible, "MAX_CUTS_TRIED", 10)
    m = vecblend.morph(a, b, path="embedded")
    assert any("took more than 10 tries" in p.reason for p in m.paths), m.paths


def test_the_cuts_of_all_a_meshs_tries_are_bounded_together(monkeypatch) -> None:
    """The bound on cut tries holds for a whole mesh too, all its faces and all the ways
    :func:`compatible_mesh` tries (a drawing of 23 contours into one, every try failing,
    took 16 s before)."""
    from vecblend.mesh import compatible

    a, b = (vecblend.read_svg(DATA / "icons" / n) for n in ("producthunt.svg", "airplayaudio.svg"))
    monkeypatch.setattr(compatible, "MAX_MESH_CUTS", 10)
    m = vecblend.morph(a, b, path="embedded")
    assert any("took more than 10 tries in all" in p.reason for p in m.paths), m.paths


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-1, 1), st.floats(-1, 1)), min_size=3, max_size=12, unique=True),
       st.floats(-1e3, 1e3), st.floats(-1e3, 1e3), st.sampled_from([1e-7, 1e-3, 1.0, 1e3]))
def test_signed_area_does_not_depend_on_where_the_polygon_is(pts, dx, dy, size) -> None:
    """A polygon's area is the same wherever it is: a contour's small copy a millionth
    across, 80 units from the origin, once came out of no area (the shoelace's products
    of large coordinates cancelled it away)."""
    from vecblend.geometry.polygon import signed_area

    p = np.array(pts) * size
    here = signed_area(p)
    there = signed_area(p + [dx, dy])
    moved = (p + [dx, dy]) - [dx, dy]  # (the coordinates as rounding leaves them there)
    assert there == pytest.approx(signed_area(moved), rel=1e-9, abs=1e-300)
    assert abs(there - here) <= 1e-14 * (abs(dx) + abs(dy) + size) * size * len(pts)  # (the coordinates' rounding)


def test_every_contour_turning_the_other_way_is_blamed_at_once() -> None:
    """Contours that turn the other way on side B are all named in one error, so that the
    caller meshes the others in one more try, not one try each."""
    sq = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    rings_a = [sq * 20, sq + 2, sq + [5, 2], sq + [8, 2], sq + [11, 2]]
    rings_b = [sq * 20, (sq + 2)[::-1].copy(), sq + [5, 2], (sq + [8, 2])[::-1].copy(), sq + [11, 2]]
    with pytest.raises(MeshError) as e:
        compatible_mesh(rings_a, rings_b)
    assert e.value.contours == (1, 3), e.value
    assert str(e.value) == "contours 1, 3 turn the other way on side B"
    rings_b[3] = sq + [8, 2]
    with pytest.raises(MeshError, match="^contour 1 turns the other way on side B$"):
        compatible_mesh(rings_a, rings_b)


def test_copies_placed_with_the_grid_kept_between_them_match_a_grid_made_anew(monkeypatch) -> None:
    """Contours that shrink are placed one after another; the grid of room each search
    uses is kept and brought up to date with the copies placed since. The oracle: a grid
    made anew for every search gives the very same places."""
    from vecblend.mesh import compatible
    from vecblend.mesh.compatible import endpoint_rings

    rng = np.random.default_rng(7)
    heart = 40 * np.array([[np.cos(a), np.sin(a)] for a in np.linspace(0, 2 * np.pi, 24, endpoint=False)])
    star = np.array([[np.cos(a), np.sin(a)] for a in np.linspace(0, 2 * np.pi, 10, endpoint=False)])
    star *= np.where(np.arange(10) % 2, 0.5, 1.0)[:, None]
    rings_a = [heart] + [star * rng.uniform(1, 3) + rng.uniform(-25, 25, 2) for _ in range(12)]
    # (on side B every small contour is a point, four of them on each of three places)
    places = np.array([[0.0, 0.0], [10.0, -5.0], [-12.0, 8.0]])
    rings_b = [heart * 1.1] + [np.repeat(places[k % 3][None], 10, axis=0) for k in range(12)]
    kept = endpoint_rings(rings_a, rings_b)
    original = compatible._in_face
    monkeypatch.setattr(compatible, "_in_face", lambda *a, grids=None, **k: original(*a, **k))
    anew = endpoint_rings(rings_a, rings_b)
    for x, y in zip(kept[1], anew[1]):
        assert np.array_equal(x, y)
    assert kept[2] == anew[2]
    # (and the grid was used: copies on one place cannot all sit on it)
    assert len({tuple(np.round(r.mean(axis=0), 6)) for r in kept[1][1:]}) > 3


def _post_and_flag(turn: float) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """A post and a square flag beside it that swings ``turn`` (a part of π) about the
    post's middle, over its top."""
    post = np.array([[-1.0, 0.0], [1.0, 0.0], [1.0, 10.0], [-1.0, 10.0]])
    square = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
    flag = [square + [0.0, 5.0] + 6.0 * np.array([np.cos(a), np.sin(a)]) for a in (0.0, np.pi * turn)]
    return [post, flag[0]], [post, flag[1]]


@pytest.mark.parametrize("turn", [0.9, 0.95, 1.0])
def test_no_cut_ends_on_a_cut_that_bends(turn) -> None:
    """The flag that swung over the post needs a cut that bends; a later straight cut (the
    post's) had ended on one of its vertices, which the walk passes twice, once on each
    side of the bent cut: on side A the post lay on one side of it, on side B on the other,
    and ear clipping stalled on A's walk. Such vertices take no later cut."""
    ra, rb = _post_and_flag(turn)
    mesh = compatible_mesh(ra, rb)  # (checked counterclockwise on both sides inside)
    tri = mesh.triangles
    for pos in (mesh.a, mesh.b):
        assert np.all(orient(pos[tri[:, 0]], pos[tri[:, 1]], pos[tri[:, 2]]) > 0)


def test_an_embedding_follows_the_reference_it_strays_from_least() -> None:
    """Swung by straight lines, the flag passes through the post, and the embedding,
    kept untangled, squeezes both; the rigid frame swings it over the post, and the
    embedding following it keeps more of each. ``closest_reference`` takes the one it
    strays from less; on a pair whose straight blend is untangled, straight lines."""
    from vecblend.geometry.polygon import signed_area
    from vecblend.mesh.embed import closest_reference

    mesh = simplify(compatible_mesh(*_post_and_flag(0.95)))
    linear, rigid = Embedding(mesh), Embedding(mesh, reference="rigid")
    chosen = closest_reference(mesh)
    assert chosen.reference == "rigid" and rigid.departure(0.5) < linear.departure(0.5)
    off = mesh.offsets

    def kept(emb: Embedding) -> list[float]:
        x = emb.at(0.5)
        return [signed_area(x[off[c]:off[c + 1]]) / signed_area(mesh.a[off[c]:off[c + 1]]) for c in range(2)]

    assert all(r > s for r, s in zip(kept(chosen), kept(linear)))
    assert min(kept(chosen)) > 0.6
    tri = mesh.triangles
    for t in np.linspace(0, 1, 21)[1:-1]:
        x = chosen.at(float(t))
        assert np.all(orient(x[tri[:, 0]], x[tri[:, 1]], x[tri[:, 2]]) > 0)
    a = star(np.array([5.0, 8.0, 6.0, 9.0, 5.5, 7.0]))
    easy = simplify(compatible_mesh([a], [a * [1.2, 0.8] + [3.0, 1.0]]))
    chosen = closest_reference(easy)
    assert chosen.reference == "linear" and chosen.departure(0.5) == 0.0


@pytest.mark.parametrize("hair", [4e-15, 1e-15])
def test_a_contour_simple_by_a_hair_grows_from_a_copy_that_is_simple(hair) -> None:
    """A contour whose last vertex lies a rounding error from its first edge (the B of a
    logo, doubling back where it closes) is simple, but shrunk to the small copy it grows
    from, the hair rounds away and the copy touched itself: no mesh. The copy is then a
    circle of its size, its vertices in order; the mesh holds and its frames are valid."""
    ring = np.array([[11.77, 11.24], [9.956, 11.24], [9.956, 8.202], [12.108, 8.202], [13.94, 9.668],
                     [12.7, 11.136], [11.768, 11.24 - hair]])
    assert shapely.LinearRing(ring).is_simple
    mesh = simplify(compatible_mesh([np.repeat([[12.6, 8.96]], len(ring), axis=0)], [ring]))
    assert shapely.LinearRing(mesh.a[:len(ring)]).is_simple
    np.testing.assert_array_equal(mesh.b[:len(ring)], ring)
    emb, tri = Embedding(mesh), mesh.triangles
    for t in np.linspace(0, 1, 11):
        x = emb.at(float(t))
        assert np.all(orient(x[tri[:, 0]], x[tri[:, 1]], x[tri[:, 2]]) > 0)


def test_a_hole_touching_its_outlines_inward_corner_is_moved_apart_from_it() -> None:
    """A logo's window (a hole) whose corner touches its outline's inward corner: both
    corners' bisectors point into the hole, so both moved inwards met again and the rings
    were given back touching (the hole then meshed apart and crossed the others). The
    outline's corner now stays, the hole's moves; the mesh takes both and no frame knots."""
    outline = np.array([[24.0, 20.5], [3.5, 20.5], [3.5, 17.0], [0.0, 17.0], [0.0, 3.5], [24.0, 3.5]])[::-1]
    window = np.array([[3.5, 17.0], [20.5, 17.0], [20.5, 7.0], [3.5, 7.0]])
    out = separate([outline, window], 0.05)
    assert not shapely.LinearRing(out[0]).intersects(shapely.LinearRing(out[1]))
    assert all(shapely.LinearRing(r).is_simple for r in out)
    np.testing.assert_array_equal(out[0], outline)  # (the outline's inward corner kept)
    mesh = simplify(compatible_mesh(out, [out[0] * [1.0, 0.9], out[1] * [0.8, 0.9] + [2.0, 0.5]]))
    assert len(mesh.offsets) == 3


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**31))
def test_unwrap_along_a_tree_is_the_plain_walk(seed) -> None:
    """The compiled unwrapping against the walk written out: random trees, angles anywhere
    in (-π, π] and some already a turn or two off."""
    from vecblend.mesh._kernels import unwrap_along

    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 60))
    order = rng.permutation(n)
    pred = np.full(n, -9999, dtype=np.int64)
    for k in range(1, n):
        pred[order[k]] = order[rng.integers(0, k)]
    theta = rng.uniform(-np.pi, np.pi, n) + 2 * np.pi * rng.integers(-2, 3, n) * (rng.random(n) < 0.2)
    want = theta.copy()
    for c in order[1:]:
        want[c] += 2 * np.pi * np.round((want[pred[c]] - want[c]) / (2 * np.pi))
    got = theta.copy()
    unwrap_along(order.astype(np.int64), pred, got)
    assert np.array_equal(got, want)
    assert np.all(np.abs(got[order[1:]] - got[pred[order[1:]]]) <= np.pi + 1e-12)
