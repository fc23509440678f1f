"""Mesh paths kept mirror-symmetric (vecblend.morph.mirror, mirror_cuts): rows paired with
their mirror images, moves averaged with their mirror image, leftovers cut alike."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

import vecblend
from vecblend.correspondence.compatible import cut
from vecblend.correspondence.symmetry import Mirror, mirror_cuts
from vecblend.knots import knots
from vecblend.model import Contour
from vecblend.morph.mirror import asymmetry, mirror_rows, split_mirror, symmetrize
from vecblend.morph.plan import plan_morph, subdivided

ROOT = Path(__file__).resolve().parent.parent
ICONS = ROOT / "tests" / "data" / "icons"


def _heart_star():
    a, b = (vecblend.read_svg(ROOT / "svg_samples" / n) for n in ("heart.svg", "star.svg"))
    return plan_morph(a, b)


def _reflected_back(seg: np.ndarray) -> np.ndarray:
    """Rows reflected about the vertical line through their box's centre, backwards."""
    pts = seg.reshape(-1, 2)
    out = seg[:, ::-1].copy()
    out[..., 0] = pts[:, 0].min() + pts[:, 0].max() - out[..., 0]
    return out


def test_a_symmetric_plan_pairs_its_rows_with_their_mirror_images() -> None:
    plan = _heart_star()
    assert plan.shapes[0].mirror == "vertical"
    sa, sb, off = plan.segments_a, plan.segments_b, plan.contour_offsets
    sigma = mirror_rows(sa, sb, off, "vertical", 1e-3)
    assert sigma is not None
    assert np.array_equal(sigma[sigma], np.arange(len(sigma)))  # an involution
    for side in (sa, sb):  # each row reflected and reversed is its partner, ends within the tolerance
        far = np.hypot(*(_reflected_back(side)[:, [0, 3]] - side[sigma][:, [0, 3]]).T)
        assert far.max() < 1e-3
    # a drawing that is not symmetric has no such pairing
    lop = sa.copy()
    lop[0, 3] += 0.3 * float(np.ptp(sa[..., 0]))
    lop[1, 0] = lop[0, 3]
    assert mirror_rows(lop, sb, off, "vertical", 1e-3) is None


def test_rows_cut_alike_pair_as_split_mirror_says() -> None:
    """The oracle: rows found anew on the subdivided plan, by geometry."""
    plan = _heart_star()
    sigma = mirror_rows(plan.segments_a, plan.segments_b, plan.contour_offsets, "vertical", 1e-3)
    assert sigma is not None
    rng = np.random.default_rng(3)
    counts = rng.integers(1, 5, len(sigma))
    counts = np.maximum(counts, counts[sigma])  # mirror images cut alike
    sub = subdivided(plan, counts)
    found = mirror_rows(sub.segments_a, sub.segments_b, sub.contour_offsets, "vertical", 1e-3)
    assert found is not None
    assert np.array_equal(split_mirror(sigma, counts), found)


@settings(max_examples=60, deadline=None)
@given(st.integers(2, 12), st.integers(0, 2**31 - 1))
def test_symmetrize_makes_any_move_commute_with_the_mirror(half: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    # a symmetric closed polygon as straight cubic rows: half the nodes and their mirror images
    x = rng.uniform(0.2, 3.0, half)
    y = np.sort(rng.uniform(-2.0, 2.0, half))
    nodes = np.vstack([np.column_stack([x, y]), np.column_stack([-x[::-1], y[::-1]])])
    c = Contour.polygon(nodes)
    straight = c.segments.copy()
    sigma = mirror_rows(straight, straight, np.array([0, len(straight)]), "vertical", 1e-9)
    assert sigma is not None
    # a move that keeps the contour joined: each node moved once, handles their own way
    nodes_move, handles = rng.normal(0.0, 0.3, (len(straight), 2)), rng.normal(0.0, 0.3, (len(straight), 2, 2))
    out = straight + np.concatenate([nodes_move[:, None], handles, np.roll(nodes_move, -1, axis=0)[:, None]], axis=1)
    symmetrize(out, straight, sigma, "vertical")
    move = out - straight
    assert np.allclose(move, move[sigma][:, ::-1] * [-1.0, 1.0], atol=1e-12)
    again = out.copy()
    symmetrize(again, straight, sigma, "vertical")  # a symmetric move is left as it is
    assert np.allclose(again, out, atol=1e-12)
    assert asymmetry(out, "vertical") < 1e-9


@settings(max_examples=60, deadline=None)
@given(st.integers(3, 14), st.integers(0, 2**31 - 1))
def test_mirror_images_drawn_apart_are_cut_alike(n: int, seed: int) -> None:
    """A star and its mirror image drawn another way (start moved, nodes a little off, a
    segment split on one only): each cut at the other's mirrored nodes, the two have as many
    segments and pair row for row."""
    rng = np.random.default_rng(seed)
    ang = np.sort(rng.uniform(0, 2 * np.pi, n)) + 0.1
    r = rng.uniform(1.0, 3.0, n)
    pts = np.column_stack([r * np.cos(ang), r * np.sin(ang)]) + [10.0, 0.0]
    m = Mirror("vertical", 0.0)
    mirrored = pts[::-1] * [-1.0, 1.0] + rng.normal(0.0, 1e-4, pts.shape)
    mirrored = np.roll(mirrored, int(rng.integers(n)), axis=0)
    p, q = Contour.polygon(pts), Contour.polygon(mirrored)
    k = int(rng.integers(n))  # one segment of q split in two
    seg = q.segments
    mid = 0.5 * (seg[k, 0] + seg[k, 3])
    first = np.array([seg[k, 0], seg[k, 0] + (mid - seg[k, 0]) / 3, seg[k, 0] + 2 * (mid - seg[k, 0]) / 3, mid])
    second = np.array([mid, mid + (seg[k, 3] - mid) / 3, mid + 2 * (seg[k, 3] - mid) / 3, seg[k, 3]])
    q = Contour(np.concatenate([seg[:k], first[None], second[None], seg[k + 1:]]), True)
    tol = 1e-3
    cp, cq = cut(p, mirror_cuts(p, q, m, tol)), cut(q, mirror_cuts(q, p, m, tol))
    assert len(cp) == len(cq) == n + 1
    both = np.concatenate([cp.segments, cq.segments])
    # (the pair's box is centred on the axis: the two are mirror images about x = 0)
    assert mirror_rows(both, both, np.array([0, len(cp), 2 * len(cp)]), "vertical", 1e-2) is not None


def test_a_symmetric_pair_whose_straight_frames_knot_keeps_the_mirror_on_a_mesh() -> None:
    """Binance's and ARK's icons (CC0) are both mirror-symmetric and their symmetric
    correspondence's straight in-betweens knot (and contours grow and shrink on the axis).
    The default path meshes the group on a mesh that is its own mirror image: every
    in-between keeps the mirror, and the meshed contours never knot; the embedded path asked
    for takes the same mesh; without symmetry, the search's own correspondence on an
    ordinary mesh leans."""
    a, b = (vecblend.read_svg(ICONS / f"{n}.svg") for n in ("binance", "arkecosystem"))
    m = vecblend.morph(a, b)
    assert m.plan.shapes[0].mirror == "vertical" and m.plan.shapes[0].mirror_knots
    meshed = [p for p in m.paths if p.path in ("rigid", "embedded")]
    assert meshed and all("mirror-symmetric mesh" in p.reason for p in meshed)
    assert "mirror-symmetric mesh" in str(m.report())
    mesh = m.meshes[0]
    assert mesh.mirror is not None
    for side in (mesh.a, mesh.b):  # exact mirror images (centred on the axis)
        assert np.array_equal(side[mesh.mirror] * [-1.0, 1.0], side)
    for t in (0.25, 0.5, 0.75):
        assert asymmetry(m.sample(t).segments, "vertical") < 0.005, t
    group = {c for p in meshed for c in p.contours}
    for t in np.linspace(0.05, 0.95, 19):
        assert not [k for k in knots(m.at(float(t))) if set(k.contours) <= group], t
    assert np.array_equal(m.sample(0.0).segments, m.plan.segments_a)
    assert np.array_equal(m.sample(1.0).segments, m.plan.segments_b)
    guaranteed = vecblend.morph(a, b, path="embedded")  # the same mesh: symmetric, and guaranteed
    assert all("mirror-symmetric mesh" in p.reason for p in guaranteed.paths if p.path == "embedded")
    assert max(asymmetry(guaranteed.sample(t).segments, "vertical") for t in (0.25, 0.5, 0.75)) < 0.005
    lean = vecblend.morph(a, b, symmetry="none")  # the search's own correspondence, an ordinary mesh
    assert max(asymmetry(lean.sample(t).segments, "vertical") for t in (0.25, 0.5, 0.75)) > 0.05


def _symmetric_rings(rng: np.random.Generator, n: int, shift: float) -> list[np.ndarray]:
    """An outline mirror-symmetric about x = shift (its two axis vertices on top and at the
    bottom, n vertices on each side between), a symmetric hole round the centre and a
    mirrored couple of small square holes (holes clockwise)."""
    def star(radii: np.ndarray, top: float, bottom: float) -> np.ndarray:
        gap = np.pi / (n + 1)  # (evenly spread, jittered: the outline keeps its room inside)
        ang = np.pi / 2 + gap * (np.arange(1, n + 1) + rng.uniform(-0.3, 0.3, n))
        left = np.column_stack([radii * np.cos(ang), radii * np.sin(ang)])
        return np.vstack([[0.0, top], left, [0.0, -bottom], left[::-1] * [-1.0, 1.0]])

    outer = star(rng.uniform(2.5, 3.0, n), rng.uniform(2.5, 3.0), rng.uniform(2.5, 3.0))
    hole = star(rng.uniform(0.3, 0.6, n), rng.uniform(0.3, 0.6), rng.uniform(0.3, 0.6))[::-1]
    sq = np.array([[-0.1, -0.1], [-0.1, 0.1], [0.1, 0.1], [0.1, -0.1]]) + [-1.0, rng.uniform(-0.2, 0.2)]
    return [r + [shift, 0.0] for r in (outer, hole, sq, (sq * [-1.0, 1.0])[::-1])]


def _mirror_of(rings: list[np.ndarray], shift: float) -> np.ndarray:
    pts = np.vstack(rings)
    reflected = pts * [-1.0, 1.0] + [2 * shift, 0.0]
    return np.array([int(np.argmin(np.hypot(*(pts - q).T))) for q in reflected])


@settings(max_examples=25, deadline=None)
@given(st.integers(3, 12), st.integers(0, 2**31 - 1))
def test_a_mirrored_mesh_is_its_own_mirror_image_and_so_are_its_frames(n: int, seed: int) -> None:
    from vecblend.geometry.predicates import orient
    from vecblend.mesh.embed import Embedding
    from vecblend.mesh.mirrored import Centred, mirrored_mesh

    rng = np.random.default_rng(seed)
    ra, rb = _symmetric_rings(rng, n, 5.0), _symmetric_rings(rng, n, -2.0)
    sigma = _mirror_of(ra, 5.0)
    assert np.array_equal(sigma, _mirror_of(rb, -2.0))
    mesh, shift_a, shift_b = mirrored_mesh(ra, rb, sigma, "vertical")
    assert mesh.mirror is not None
    for side in (mesh.a, mesh.b):
        assert np.array_equal(side[mesh.mirror] * [-1.0, 1.0], side)
    # the triangles are the mirror images of each other, turned back to counterclockwise
    tri = {tuple(np.roll(t, -int(np.argmin(t)))) for t in mesh.triangles.tolist()}
    images = {tuple(np.roll(t, -int(np.argmin(t)))) for t in mesh.mirror[mesh.triangles][:, [0, 2, 1]].tolist()}
    assert tri == images
    path = Centred(Embedding(mesh), shift_a, shift_b)
    for t in (0.0, 0.3, 0.7, 1.0):
        x = path.at(t)
        centre = (1 - t) * 5.0 + t * -2.0
        assert np.allclose(x[mesh.mirror] * [-1.0, 1.0] + [2 * centre, 0.0], x, atol=1e-7)
        tris = mesh.triangles
        assert np.all(orient(x[tris[:, 0]], x[tris[:, 1]], x[tris[:, 2]]) > 0), t
    assert np.allclose(path.at(0.0)[:mesh.contour_vertices], np.vstack(ra), atol=1e-12)
    assert np.allclose(path.at(1.0)[:mesh.contour_vertices], np.vstack(rb), atol=1e-12)


@settings(max_examples=30, deadline=None)
@given(st.integers(4, 9), st.floats(0.0, 0.01), st.integers(0, 2**31))
def test_concentric_rings_are_each_their_own_mirror_image(n, wobble, seed) -> None:
    """Rings about one centre (KDE neon's icon: five): each is its own mirror image. The
    candidates were taken by centre alone, and among rings that share a centre a ring's
    own image could be left out of the first few (the pair then lost its symmetry)."""
    from vecblend.correspondence.symmetry import mirror_of, mirror_partners

    rng = np.random.default_rng(seed)
    th = np.linspace(0, 2 * np.pi, 48, endpoint=False)
    radii = np.sort(rng.uniform(2, 12, n))[::-1]
    rings = [np.column_stack([12 + r * np.cos(th), 12 + r * np.sin(th)]) + [rng.uniform(-wobble, wobble), 0]
             for r in radii]
    m = mirror_of(rings, "vertical")
    assert m is not None
    assert mirror_partners(rings, m) == list(range(n))
    # and a mirrored couple among them keeps its pairing
    pair = [np.column_stack([5 + np.cos(th), 12 + np.sin(th)]), np.column_stack([19 + np.cos(th), 12 + np.sin(th)])]
    assert mirror_partners(rings + pair, m) == list(range(n)) + [n + 1, n]


@settings(max_examples=25, deadline=None)
@given(st.integers(3, 9), st.floats(0.15, 1.0), st.floats(0.2, 0.8), st.integers(0, 2**31 - 1))
def test_a_point_placed_across_an_axis_crossing_is_moved_into_its_face(n: int, depth: float, y: float,
                                                                     seed: int) -> None:
    """On side B the outline has a notch from the top down to just above its bottom, and
    the centre hole closes to a point in the notch (outside the outline): its small copy
    is put inside the outline beside the notch, off the axis, and made symmetric it would
    sit on the axis across the outline's crossings. The mirrored mesh puts it back on the
    axis in its face (the stretch below the notch), and is its own mirror image."""
    from vecblend.geometry.predicates import orient
    from vecblend.mesh.mirrored import mirrored_mesh

    rng = np.random.default_rng(seed)
    ra = _symmetric_rings(rng, n, 0.0)[:2]  # (the outline and the centre hole)
    rb = [r.copy() for r in ra]
    bottom = ra[0][n + 1]
    rb[0][0] = bottom + [0.0, depth]
    assert shapely.LinearRing(rb[0]).is_simple
    at = bottom[1] + depth + y * (ra[0][0, 1] - bottom[1] - depth)  # (in the notch)
    rb[1] = np.repeat([[0.0, at]], len(ra[1]), axis=0)
    mesh, _, _ = mirrored_mesh(ra, rb, _mirror_of(ra, 0.0), "vertical")
    for side in (mesh.a, mesh.b):
        assert np.array_equal(side[mesh.mirror] * [-1.0, 1.0], side)
        tris = mesh.triangles
        assert np.all(orient(side[tris[:, 0]], side[tris[:, 1]], side[tris[:, 2]]) > 0)
    start = len(ra[0])
    copy = mesh.b[start:start + len(ra[1])]
    assert shapely.Polygon(mesh.b[:start]).contains(shapely.Polygon(copy))
    assert bottom[1] < copy[:, 1].min() and copy[:, 1].max() < bottom[1] + depth


@pytest.mark.parametrize("pair", [("mainwp", "tqdm"), ("expo", "kdeneon")])
def test_leftovers_placed_across_crossings_keep_the_mirror_on_a_mesh(pair: tuple[str, str]) -> None:
    """MainWP → tqdm and Expo → KDE neon (icons, CC0): mirror-symmetric, the straight
    in-betweens of the symmetric correspondence knot, and the plan's points for the
    leftovers put their small copies across the outline's axis crossing (and across each
    other; in Expo → KDE neon contours close and others open in one face). The default path
    still meshes them on a mesh that is its own mirror image: every in-between symmetric,
    none knotted."""
    a, b = (vecblend.read_svg(ICONS / f"{n}.svg") for n in pair)
    m = vecblend.morph(a, b)
    assert m.plan.shapes[0].mirror == "vertical"
    meshed = [p for p in m.paths if p.path in ("rigid", "embedded")]
    assert meshed and all("mirror-symmetric mesh" in p.reason for p in meshed)
    for t in (0.25, 0.5, 0.75):
        assert asymmetry(m.sample(t).segments, "vertical") < 0.002, t
    for t in np.linspace(0.05, 0.95, 19):
        assert not knots(m.at(float(t))), t


def _star(rng: np.random.Generator, n: int, radius: tuple[float, float], centre: float,
          clockwise: bool) -> np.ndarray:
    """A ring mirror-symmetric about x = 0 round (0, ``centre``): a vertex on the axis at
    its top and bottom, n jittered ones on each side between."""
    gap = np.pi / (n + 1)
    ang = np.pi / 2 + gap * (np.arange(1, n + 1) + rng.uniform(-0.3, 0.3, n))
    radii = rng.uniform(*radius, n)
    left = np.column_stack([radii * np.cos(ang), radii * np.sin(ang)])
    ring = np.vstack([[0.0, rng.uniform(*radius)], left, [0.0, -rng.uniform(*radius)], left[::-1] * [-1.0, 1.0]])
    return (ring[::-1] if clockwise else ring) + [0.0, centre]


def _own_mirror(rings: list[np.ndarray]) -> np.ndarray:
    """Each vertex's mirror image about x = 0 within its own ring, numbered through the rings."""
    out, start = [], 0
    for r in rings:
        reflected = r * [-1.0, 1.0]
        out.append(start + np.array([int(np.argmin(np.hypot(*(r - q).T))) for q in reflected]))
        start += len(r)
    return np.concatenate(out)


@settings(max_examples=25, deadline=None)
@given(st.integers(3, 8), st.integers(0, 2**31 - 1))
def test_a_hole_that_closes_and_one_that_opens_on_the_axis_keep_their_order(n: int, seed: int) -> None:
    """One face, both sides with a copy: a hole low on the axis closes, and another, high on
    the axis with an island inside it, opens. Each side's points lie inside the other's
    hole, so their copies are put beside it and, made symmetric, would sit across it on the
    axis. The copies are put back in the stretch of the axis the order leaves them (the
    island's copy inside its hole's), and the mesh is its own mirror image."""
    from vecblend.geometry.predicates import orient
    from vecblend.mesh.mirrored import mirrored_mesh

    rng = np.random.default_rng(seed)
    outer = _star(rng, n, (2.6, 3.0), 0.0, False)
    low = _star(rng, n, (0.5, 0.7), -1.1, True)
    high = _star(rng, n, (0.6, 0.8), 1.2, True)
    island = _star(rng, n, (0.15, 0.25), 1.2, False)
    sigma = _own_mirror([outer, low, high, island])

    def point(ring: np.ndarray, y: float) -> np.ndarray:
        return np.repeat([[0.0, y]], len(ring), axis=0)

    ra = [outer, low, point(high, -1.1), point(island, -1.1)]  # (the opening ones: inside the low hole)
    rb = [outer, point(low, 1.2), high, island]  # (the closing one: inside the island)
    mesh, _, _ = mirrored_mesh(ra, rb, sigma, "vertical")
    for side in (mesh.a, mesh.b):
        assert np.array_equal(side[mesh.mirror] * [-1.0, 1.0], side)
        tris = mesh.triangles
        assert np.all(orient(side[tris[:, 0]], side[tris[:, 1]], side[tris[:, 2]]) > 0)
    off = np.cumsum([0] + [len(r) for r in ra])
    a, b = ([shapely.Polygon(side[off[k]:off[k + 1]]) for k in range(4)] for side in (mesh.a, mesh.b))
    assert a[0].contains(a[2]) and a[2].contains(a[3]) and not a[1].intersects(a[2])
    assert a[1].bounds[3] < a[2].bounds[1]  # (the opening hole's copy above the closing one)
    assert b[0].contains(b[1]) and not b[1].intersects(b[2]) and b[1].bounds[3] < b[2].bounds[1]


def _circle_path(n: int, start: int, r: float = 12.0, c: float = 12.0) -> str:
    """A circle of n cubic arcs (its top a node when ``start`` is 0), starting at node
    ``start`` counted clockwise on screen from the top."""
    k = 4.0 / 3.0 * np.tan(np.pi / (2 * n))
    out = []
    for i in range(start, start + n):
        a0, a1 = -np.pi / 2 + 2 * np.pi * i / n, -np.pi / 2 + 2 * np.pi * (i + 1) / n
        p0, p3 = c + r * np.array([np.cos(a0), np.sin(a0)]), c + r * np.array([np.cos(a1), np.sin(a1)])
        p1 = p0 + k * r * np.array([-np.sin(a0), np.cos(a0)])
        p2 = p3 - k * r * np.array([-np.sin(a1), np.cos(a1)])
        if not out:
            out.append(f"M{p0[0]:.9f} {p0[1]:.9f}")
        out.append("C" + " ".join(f"{v:.9f}" for v in (*p1, *p2, *p3)))
    return "".join(out) + "Z"


@settings(max_examples=30, deadline=None)
@given(st.integers(3, 16), st.integers(0, 15), st.booleans())
def test_a_triangle_and_a_circle_correspond_symmetrically(n: int, start: int, swap: bool) -> None:
    """An upright equilateral triangle and a circle of n arcs: the least-work
    correspondence stands still at the triangle's corners while the circle's nodes pass,
    and the averaged one's places once came out fewer on one side of the axis (a
    stand-still's end found on one side only, a node's image a rounding error off): the
    in-betweens leaned by up to 5%. Its places now mirror one another one for one."""
    svg = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24"><path d="{}"/></svg>'
    tri = vecblend.parse_svg(svg.format("M12 1.608 0 22.392h24z"))
    circle = vecblend.parse_svg(svg.format(_circle_path(n, start % n)))
    a, b = (circle, tri) if swap else (tri, circle)
    m = vecblend.morph(a, b, path="linear")
    assert m.plan.shapes[0].mirror == "vertical"
    for t in (0.25, 0.5, 0.75):
        assert asymmetry(m.sample(t).segments, "vertical") < 1e-3, t


def test_arc_tables_place_many_as_they_place_one() -> None:
    """ArcTable.positions / places (the vectorised forms) against position / place."""
    from vecblend.correspondence.symmetry import ArcTable

    c = vecblend.read_svg(ROOT / "svg_samples" / "heart.svg").shapes[0].contours[0]
    table = ArcTable(c)
    rng = np.random.default_rng(5)
    locs = [(int(s), float(t)) for s, t in zip(rng.integers(0, len(c), 300),
                                                np.where(rng.random(300) < 0.3, 0.0, rng.random(300)))]
    assert np.array_equal(table.positions(locs), [table.position(loc) for loc in locs])
    u = rng.uniform(-1.0, 2.0, 500)
    assert table.places(u) == [table.place(float(x)) for x in u]
