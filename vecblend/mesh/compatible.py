"""Compatible triangulations of a shape's two endpoint geometries, out to a convex frame.

Input: the shape's contours flattened to polygons with the same vertices on both sides
(:mod:`.flatten`). Output: a :class:`CompatibleMesh` — one list of triangles over one list
of vertices, each vertex with a position on side A and on side B, every triangle
counterclockwise on both sides, covering a box around both endpoints (the *frame*, the
same four corners on both sides) and holding every contour edge as a mesh edge.

How (Aronov, Seidel & Souvaine 1993, extended to holes with cuts as in Babikov, Souvaine &
Wenger 1997):

1. Both sides must be embeddings of the same plane graph: every contour simple, no two
   touching, each contour turning the same way on both sides and nested in the same
   contour on both sides. Otherwise no intersection-free morph keeps the contours as they
   are, and :class:`MeshError` says which condition fails.
2. The frame and the contours cut the plane into faces: inside each contour (less the
   contours directly inside it) and between the frame and the outermost contours. A face
   with holes is made one polygon by *bridges*: for each hole a straight cut from one of
   its vertices to a vertex already on the face's boundary, chosen so that it crosses
   nothing on either side. The face's boundary walk (the cut traversed both ways) is then
   a weakly simple polygon, the same vertex sequence on both sides.
3. Each side's walk is triangulated (ear clipping). Where one side's triangulation is
   valid on the other side too, it serves both; otherwise the two differ. Both are drawn in one convex polygon (the walk's vertices on a circle, at
   slightly irregular angles so that no three chords meet), where their diagonals are
   chords; the chords' crossings become Steiner vertices and the overlay's faces, convex,
   are split into triangles. Each overlay face lies in one triangle of either side's
   triangulation, and the map from the circle to that side is affine on each triangle, so
   the overlay maps to a valid triangulation of that side: a Steiner vertex on a chord of
   side A sits at the same fraction along the matching diagonal of A, and likewise on B.
4. Every triangle is checked counterclockwise on both sides with exact predicates.

Contours that grow or shrink are a point on one side; there they are replaced by a small
copy of their other side (same turning, a fifth of the clearance around the point), in the
face their other side lies in (inside the copy of a contour that grows or shrinks too, when
that is where the other side lies), so both endpoints stay valid embeddings.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely
from numpy.typing import NDArray

from ..geometry.polygon import corner_bisector, distance_to_edges, inside_even_odd, signed_area
from ..geometry.predicates import box_pairs, crosses_any, orient, point_on_segment

__all__ = ["CompatibleMesh", "MeshError", "MeetError", "NestingError", "compatible_mesh", "is_point", "FRAME_MARGIN",
           "endpoint_rings", "face_walk", "mesh_face", "check_tiles", "CutCount", "vertex_stars"]

#: the frame's margin around both endpoints, a fraction of their joint box's larger side
FRAME_MARGIN = 0.2
#: bridge candidates tried per hole (nearest first) before giving up
BRIDGE_CANDIDATES = 2048
#: for a hole no straight cut frees: pairs of cut ends tried (nearest first) for a bent cut
BENT_CANDIDATES = 64
#: most cuts tried (pairs of ends, each on both sides) for the holes of one face (on 320 icon
#: pairs a face took 6,000 at most; one of 119 holes took 3.7 minutes before this bound)
MAX_CUTS_TRIED = 20_000
#: most cuts tried for one mesh, all its faces and all its tries (:func:`compatible_mesh`
#: tries up to three ways): a drawing of many contours that shrink, every try failing,
#: took seconds per mesh before this bound
MAX_MESH_CUTS = 40_000
#: most Steiner vertices one face's overlay may make (past it: no mesh, said why)
MAX_STEINER = 100_000


class MeshError(Exception):
    """No compatible mesh for these contours; the message says why (a contour that crosses
    itself, contours nested differently on the two sides, ...). ``contours``: the contours
    to blame, when the failure is theirs (a mesh of the others may still exist)."""

    def __init__(self, message: str, contours: tuple[int, ...] = ()):
        super().__init__(message)
        self.contours = contours


class BridgeError(MeshError):
    """No cut joins a hole to its face's boundary on both sides at once. ``hole``: which of
    the face's holes (its index among them), when known."""

    def __init__(self, message: str, contours: tuple[int, ...] = (), hole: int | None = None):
        super().__init__(message, contours)
        self.hole = hole


class MeetError(MeshError):
    """Two contours meet (touch or cross) on one side (``contours``: the pair; ``side``:
    ``"A"`` or ``"B"``): a mesh may hold either with the others, not both."""

    def __init__(self, message: str, contours: tuple[int, ...], side: str):
        super().__init__(message, contours)
        self.side = side


class NestingError(MeshError):
    """The contours nest differently on the two sides (``contours``: those whose innermost
    surrounding contour differs): no morph keeps them whole without crossings."""


@dataclass(frozen=True, eq=False)
class CompatibleMesh:
    """Triangles valid on both sides. ``a``, ``b``: ``(V, 2)`` vertex positions;
    ``triangles``: ``(T, 3)`` vertex indices, counterclockwise on both sides. The first
    ``contour_vertices`` vertices are the flattened contours' (in their order), the next
    four the frame's corners (``frame``), the rest Steiner vertices. ``inside``: per
    triangle whether it lies inside some contour (not between the frame and the shape).
    ``offsets``: contour ``c`` is vertices ``offsets[c]:offsets[c + 1]``, in its order.
    ``mirror``: for a mesh that is its own mirror image (:mod:`.mirrored`), each vertex's
    image."""

    a: NDArray[np.float64]
    b: NDArray[np.float64]
    triangles: NDArray[np.int64]
    contour_vertices: int
    frame: NDArray[np.int64]
    inside: NDArray[np.bool_]
    offsets: NDArray[np.int64]
    mirror: NDArray[np.int64] | None = None

    def constrained(self) -> set[tuple[int, int]]:
        """The edges no flip may remove: the contours' and the frame's, as sorted pairs."""
        out = set()
        rings = [list(range(int(self.offsets[c]), int(self.offsets[c + 1]))) for c in range(len(self.offsets) - 1)]
        for r in rings + [self.frame.tolist()]:
            for i in range(len(r)):
                u, v = r[i], r[(i + 1) % len(r)]
                out.add((min(u, v), max(u, v)))
        return out

    @property
    def interior(self) -> NDArray[np.int64]:
        """Every vertex that is not a frame corner."""
        keep = np.ones(len(self.a), dtype=bool)
        keep[self.frame] = False
        return np.nonzero(keep)[0]


def _tiny_copy(shape_of: NDArray[np.float64], at: NDArray[np.float64], others: list[NDArray[np.float64]]) -> NDArray[np.float64]:
    """``shape_of`` shrunk to a fifth of the clearance around point ``at`` and put there
    (or, where shrinking rounds it into touching itself, a circle of that size)."""
    clear = float(_clearance(at[None], others)[0])
    c = shape_of.mean(axis=0)
    radius = float(np.hypot(*(shape_of - c).T).max())
    if not np.isfinite(clear):
        clear = 1.0
    if radius <= 0 or clear <= 0:
        raise MeshError("a contour that grows or shrinks sits on another contour")
    scale = 0.2 * clear / radius
    copy = at + (shape_of - c) * scale
    if shapely.LinearRing(copy).is_simple:
        return copy
    # simple by a hair only (a vertex a rounding error from an edge: the B of a logo whose
    # outline doubles back where it closes), which shrinking rounds away: its vertices on a
    # circle instead, in order, spaced as along the contour, turning the same way
    step = np.hypot(*np.diff(np.vstack([shape_of, shape_of[:1]]), axis=0).T)
    if not np.all(step > 0):
        return copy  # (coincident vertices: the checks say so)
    turn = 1.0 if signed_area(shape_of) >= 0 else -1.0
    angle = np.arctan2(*(shape_of[0] - c)[::-1]) + turn * 2.0 * np.pi * np.concatenate([[0.0], np.cumsum(step)[:-1]]) / step.sum()
    return at + radius * scale * np.column_stack([np.cos(angle), np.sin(angle)])


def _innermost(p: NDArray[np.float64], rings: list[NDArray[np.float64]]) -> int:
    """Index of the smallest ring (by area) around point ``p``; -1: none."""
    best, best_area = -1, np.inf
    for j, r in enumerate(rings):
        if inside_even_odd(p[None], r, np.roll(r, -1, axis=0))[0]:
            a = abs(signed_area(r))
            if a < best_area:
                best, best_area = j, a
    return best


def _clearance(points: NDArray[np.float64], rings: list[NDArray[np.float64]]) -> NDArray[np.float64]:
    """Per point its distance to the nearest edge of ``rings`` (infinite with no edge)."""
    rings = [r for r in rings if len(r)]
    if not rings:
        return np.full(len(points), np.inf)
    return distance_to_edges(points, np.vstack(rings), np.vstack([np.roll(r, -1, axis=0) for r in rings]))


def _in_face(p: NDArray[np.float64], parent: int, rings: list[NDArray[np.float64]], ids: list[int],
             search: bool = True, grids: dict[int, _Grid] | None = None) -> NDArray[np.float64] | None:
    """``p`` if it lies inside contour ``parent`` (-1: the outer face) and inside none of the
    other contours there (contour ``ids[i]`` is ``rings[i]``), a thousandth of the contours'
    size clear of them; else (``search``) the point of that face nearest ``p`` among those
    with at least a quarter of its largest clearance (a 32 × 32 grid over the parent's box),
    or (not ``search``) None. ``grids``: per parent the grid of an earlier call whose
    ``rings`` this call's begin with (contours are placed one after another): only the
    rings added since are tested against it."""
    at = ids.index(parent) if parent in ids else -1

    def wall(r: NDArray[np.float64]) -> bool:
        return at < 0 or bool(inside_even_odd(r[:1], rings[at], np.roll(rings[at], -1, axis=0))[0])

    def face_of(q: NDArray[np.float64], since: int = 0) -> NDArray[np.bool_]:
        ok = np.ones(len(q), dtype=bool)
        if at >= 0 and since == 0:
            ok &= inside_even_odd(q, rings[at], np.roll(rings[at], -1, axis=0))
        for i in range(since, len(rings)):
            if i != at and wall(rings[i]):
                ok &= ~inside_even_odd(q, rings[i], np.roll(rings[i], -1, axis=0))
        return ok

    if not rings:
        return p
    everything = np.vstack(rings)
    size = float(np.ptp(everything, axis=0).max())
    if face_of(p[None])[0] and _clearance(p[None], rings)[0] >= 1e-3 * size:
        return p
    if not search:
        return None
    box = rings[at] if at >= 0 else everything
    lo, hi = box.min(axis=0), box.max(axis=0)
    if at < 0:  # the outer face: look around the contours too
        pad = 0.25 * (hi - lo)
        lo, hi = lo - pad, hi + pad
    old = grids.get(parent) if grids is not None else None
    if old is not None and old.count <= len(rings) and np.array_equal(old.lo, lo) and np.array_equal(old.hi, hi):
        keep = face_of(old.points, old.count)
        grid = old.points[keep]
        clear = np.minimum(old.clear[keep], _clearance(grid, rings[old.count:]))
    else:
        g = np.linspace(0.0, 1.0, 34)[1:-1]
        grid = np.stack(np.meshgrid(lo[0] + g * (hi[0] - lo[0]), lo[1] + g * (hi[1] - lo[1])), axis=-1).reshape(-1, 2)
        grid = grid[face_of(grid)]
        clear = _clearance(grid, rings)
    if grids is not None:
        grids[parent] = _Grid(lo, hi, grid, clear, len(rings))
    if not len(grid):
        raise MeshError("no room for a contour that grows or shrinks")
    cand = grid[clear >= 0.25 * clear.max()]
    return cand[np.argmin(np.hypot(cand[:, 0] - p[0], cand[:, 1] - p[1]))]


@dataclass(frozen=True)
class _Grid:
    """One face's grid of :func:`_in_face`: the box it spans, its points inside the face
    and their clearance, as of the first ``count`` rings."""

    lo: NDArray[np.float64]
    hi: NDArray[np.float64]
    points: NDArray[np.float64]
    clear: NDArray[np.float64]
    count: int


def _beside(ring: NDArray[np.float64], there: list[NDArray[np.float64]], here: list[NDArray[np.float64]],
            tries: int = 64) -> list[NDArray[np.float64]]:
    """Where a small copy of ``ring`` (a contour on the side where it has its shape; a
    point on the other) can go on the other side so that one straight cut frees it on
    both: beside the other side's place (``here[j][i]``) of the vertex ``there[j][i]``
    nearest the ring that a segment from the ring reaches crossing nothing. Candidates,
    best first: a little way from that vertex along its corner's bisector, either way."""
    rings = [r for r in there if len(r)]
    if not rings or not len(ring):
        return []
    verts = np.vstack(rings)
    owner = np.concatenate([np.full(len(r), j) for j, r in enumerate(there) if len(r)])
    index = np.concatenate([np.arange(len(r)) for r in there if len(r)])
    d = np.hypot(*(verts[:, None, :] - ring[None, :, :]).transpose(2, 0, 1))
    near = np.argmin(d, axis=1)
    ep = np.vstack(rings + [ring])
    eq = np.vstack([np.roll(r, -1, axis=0) for r in rings + [ring]])
    for v in np.argsort(d[np.arange(len(verts)), near], kind="stable")[:tries].tolist():
        a, b = ring[near[v]], verts[v]
        touching = (np.all(ep == a, axis=1) | np.all(eq == a, axis=1) | np.all(ep == b, axis=1) | np.all(eq == b, axis=1))
        if crosses_any(a[None], b[None], ep[~touching], eq[~touching])[0]:
            continue
        r, i = here[int(owner[v])], int(index[v])
        corner = corner_bisector(r, i)
        if corner is None:
            return []
        bis, lu, lw = corner
        o = r[i]
        size = float(np.ptp(np.vstack(here), axis=0).max())
        steps = (0.3 * min(lu, lw), 0.01 * size, 0.003 * size)
        return [o + sgn * f * bis for f in steps for sgn in (1.0, -1.0)]
    return []


def is_point(ring: NDArray[np.float64]) -> bool:
    """Whether all of a ring's vertices coincide (within rounding of its coordinates)."""
    return bool(np.ptp(ring, axis=0).max() <= 1e-12 * max(float(np.abs(ring).max()), 1.0))


def _check_side(rings: list[NDArray[np.float64]], side: str) -> None:
    geoms = [shapely.LinearRing(r) for r in rings]
    for k, g in enumerate(geoms):
        if not g.is_simple:
            raise MeshError(f"contour {k} crosses or touches itself on side {side}", (k,))
    tree = shapely.STRtree(geoms)
    pairs = tree.query(geoms, predicate="intersects")
    for i, j in pairs.T:
        if i < j:
            raise MeetError(f"contours {i} and {j} meet on side {side}", (int(min(i, j)), int(max(i, j))), side)


def _parents(rings: list[NDArray[np.float64]]) -> list[int]:
    """Per contour the innermost contour around it (-1: none). The contours are simple and
    meet nowhere (checked first), so one vertex tells."""
    out = []
    for i in range(len(rings)):
        others = [j for j in range(len(rings)) if j != i]
        k = _innermost(rings[i][0], [rings[j] for j in others])
        out.append(others[k] if k >= 0 else -1)
    return out


def _clear(p: NDArray[np.float64], q: NDArray[np.float64], end_p: NDArray[np.int64], end_q: NDArray[np.int64],
           pos: NDArray[np.float64], edges: NDArray[np.int64], verts: NDArray[np.int64],
           face_edges: NDArray[np.int64]) -> NDArray[np.bool_]:
    """Per segment ``p[i]q[i]`` (its ends vertices ``end_p[i]``, ``end_q[i]``, or -1 for a
    point that is no vertex): whether, at positions ``pos``, it crosses none of ``edges``,
    holds no vertex of ``verts`` but its own ends, and runs inside the face (``face_edges``:
    its boundary and holes)."""
    ok = ~crosses_any(p, q, pos[edges[:, 0]], pos[edges[:, 1]])
    if not ok.any():
        return ok
    pv = pos[verts]
    i, j = box_pairs(np.minimum(p, q), np.maximum(p, q), pv, pv)
    keep = (verts[j] != end_p[i]) & (verts[j] != end_q[i])
    i, j = i[keep], j[keep]
    ok[i[point_on_segment(pv[j], p[i], q[i])]] = False
    return ok & inside_even_odd(0.5 * (p + q), pos[face_edges[:, 0]], pos[face_edges[:, 1]])


def _candidates(hole: list[int], walk: list[int], used: set[int],
                sides: tuple[NDArray[np.float64], NDArray[np.float64]],
                tried: set[int] | frozenset[int] = frozenset()) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Cut ends ``(hole vertex, walk vertex)`` to try, nearest (summed over both sides)
    first; none to a walk vertex of ``tried``."""
    h = np.array([v for v in hole if v not in used], dtype=np.int64)
    o = np.array(sorted({v for v in walk if v not in used and v not in tried}), dtype=np.int64)
    if not len(h) or not len(o):
        raise MeshError("no vertex left to cut a hole free")
    cost = np.zeros((len(h), len(o)))
    for pos in sides:
        d = pos[h][:, None, :] - pos[o][None, :, :]
        cost += np.hypot(d[..., 0], d[..., 1])
    # the nearest pairs first, then for every vertex of the walk its nearest hole vertex (a
    # hole shrunk to a small copy on one side has all its vertices about as near to each
    # walk vertex: the nearest pairs alone may try only a few walk vertices)
    order = np.argsort(cost, axis=None, kind="stable")[:BRIDGE_CANDIDATES]
    hi, oi = np.unravel_index(order, cost.shape)
    best = np.argmin(cost, axis=0)
    spread = np.argsort(cost[best, np.arange(len(o))], kind="stable")[:BRIDGE_CANDIDATES]
    return np.concatenate([h[hi], h[best[spread]]]), np.concatenate([o[oi], o[spread]])


@dataclass
class CutCount:
    """Cuts tried (pairs of ends, each on both sides) while meshing: in the face at hand
    (``face``) and in all of one mesh's faces and tries (``mesh``)."""

    face: int = 0
    mesh: int = 0

    @property
    def spent(self) -> bool:
        return self.face > MAX_CUTS_TRIED or self.mesh > MAX_MESH_CUTS


def _spend(count: CutCount, n: int) -> None:
    """Count ``n`` more cuts tried; past ``MAX_CUTS_TRIED`` in a face or ``MAX_MESH_CUTS``
    in a mesh no mesh is made (a face of a hundred holes, most of which no straight cut
    frees, tried every pair of ends for minutes)."""
    count.face += n
    count.mesh += n
    if count.face > MAX_CUTS_TRIED:
        raise MeshError(f"the cuts that free the holes took more than {MAX_CUTS_TRIED} tries")
    if count.mesh > MAX_MESH_CUTS:
        raise MeshError(f"the cuts that free the holes took more than {MAX_MESH_CUTS} tries in all")


def _bridge(hole: list[int], walk: list[int], used: set[int], edges: NDArray[np.int64],
            sides: tuple[NDArray[np.float64], NDArray[np.float64]], face_edges: NDArray[np.int64],
            spent: CutCount, tried: set[int] | frozenset[int] = frozenset()) -> tuple[int, int]:
    """A cut from a vertex of ``hole`` to a vertex of ``walk`` crossing nothing on either
    side; not to the walk vertices of ``tried`` (a cut that failed stays failed: later cuts
    only add obstacles). ``spent``: the cuts tried so far (:func:`_spend`)."""
    try:
        ch, co = _candidates(hole, walk, used, sides, tried)
    except MeshError:
        if not tried:
            raise
        raise BridgeError("no straight cut frees a hole on both sides") from None
    verts = np.unique(edges)
    k0, batch = 0, 64  # the nearest first; batches growing, so that a hole no cut frees costs a few passes
    while k0 < len(ch):
        bh, bo = ch[k0:k0 + batch], co[k0:k0 + batch]
        k0, batch = k0 + batch, 4 * batch
        _spend(spent, len(bh))
        ok = np.ones(len(bh), dtype=bool)
        for pos in sides:
            ok &= _clear(pos[bh], pos[bo], bh, bo, pos, edges, verts, face_edges)
            if not ok.any():
                break
        if ok.any():
            k = int(np.argmax(ok))
            return int(bh[k]), int(bo[k])
    raise BridgeError("no straight cut frees a hole on both sides")


def _face_triangles(pos: NDArray[np.float64], rings: list[list[int]]) -> NDArray[np.int64]:
    """A constrained Delaunay triangulation (GEOS, through shapely) of the face bounded by
    ``rings[0]`` with holes ``rings[1:]`` (vertex indices into ``pos``), as ``(T, 3)``
    vertex indices."""
    face = shapely.Polygon(pos[rings[0]], [pos[r] for r in rings[1:]])
    corners = shapely.get_coordinates(shapely.get_parts(shapely.constrained_delaunay_triangles(face)))
    if not len(corners):
        return np.empty((0, 3), dtype=np.int64)
    index = {(float(x), float(y)): v for r in rings for v, (x, y) in zip(r, pos[r].tolist())}
    try:
        ids = np.array([index[(float(x), float(y))] for x, y in corners.tolist()], dtype=np.int64)
    except KeyError:  # a corner that is no vertex of the face
        return np.empty((0, 3), dtype=np.int64)
    return ids.reshape(-1, 4)[:, :3]


def _dual(pos: NDArray[np.float64], tris: NDArray[np.int64], rings: list[list[int]]) -> tuple[
        Any, NDArray[np.float64], dict[tuple[int, int], NDArray[np.float64]]]:
    """The graph of the face's triangles ``tris``, two joined where they share a side that
    is no side of ``rings`` (each step costing one, and a millionth of the way between their
    centroids: the fewest triangles, then the shortest way), their centroids, and the
    midpoints of those shared sides (by the pair of triangles)."""
    from scipy.sparse import coo_matrix

    n = len(tris)
    boundary = {(min(r[i], r[(i + 1) % len(r)]), max(r[i], r[(i + 1) % len(r)])) for r in rings for i in range(len(r))}
    side_of: dict[tuple[int, int], list[int]] = {}
    for t, (x, y, z) in enumerate(tris.tolist()):
        for u, v in ((x, y), (y, z), (z, x)):
            side_of.setdefault((min(u, v), max(u, v)), []).append(t)
    cen = pos[tris].mean(axis=1) if n else np.empty((0, 2))
    rows, cols, cost, mids = [], [], [], {}
    for e, ts in side_of.items():
        if len(ts) == 2 and e not in boundary:
            t0, t1 = ts
            rows += [t0, t1]
            cols += [t1, t0]
            step = 1.0 + 1e-6 * float(np.hypot(*(cen[t0] - cen[t1])))
            cost += [step, step]
            mids[(t0, t1)] = mids[(t1, t0)] = 0.5 * (pos[e[0]] + pos[e[1]])
    return coo_matrix((cost, (rows, cols)), shape=(n, n)).tocsr(), cen, mids


def _way_through(tris: NDArray[np.int64], dual: tuple[Any, NDArray[np.float64], dict[tuple[int, int], NDArray[np.float64]]],
                 h: int, o: int) -> NDArray[np.float64] | None:
    """The places of a path inside the face from vertex ``h`` to vertex ``o`` (both left
    out): through the triangles of ``tris`` (the face's triangulation; ``dual``: their graph,
    :func:`_dual`), from one with a corner at ``h`` to one with a corner at ``o``, across
    their shared sides that are no side of the face: each triangle's centroid and each
    crossed side's midpoint. Every piece lies in one triangle, so the path crosses nothing;
    the fewest triangles (then the shortest way) are taken. None when no such path exists."""
    from scipy.sparse.csgraph import dijkstra

    graph, cen, mids = dual
    start = np.nonzero(np.any(tris == h, axis=1))[0]
    goal = np.nonzero(np.any(tris == o, axis=1))[0]
    if not len(start) or not len(goal):
        return None
    dist, pred, _ = dijkstra(graph, indices=start, return_predecessors=True, min_only=True)
    end = goal[np.argmin(dist[goal])]
    if not np.isfinite(dist[end]):
        return None
    chain = [int(end)]
    first = set(start.tolist())
    while chain[-1] not in first:
        chain.append(int(pred[chain[-1]]))
    chain.reverse()
    out = [cen[chain[0]]]
    for t0, t1 in zip(chain[:-1], chain[1:]):
        out += [mids[(t0, t1)], cen[t1]]
    return np.array(out)


def _even_out(path: NDArray[np.float64], start: NDArray[np.float64], end: NDArray[np.float64],
              k: int) -> NDArray[np.float64]:
    """``path`` (places between ``start`` and ``end``) with places added, each at the middle
    of the longest piece, until it has ``k``: the same polyline."""
    pts = [start, *path, end]
    while len(pts) - 2 < k:
        steps = [float(np.hypot(*(q - p))) for p, q in zip(pts[:-1], pts[1:])]
        i = int(np.argmax(steps))
        pts.insert(i + 1, 0.5 * (pts[i] + pts[i + 1]))
    return np.array(pts[1:-1])


def _bent_bridge(hole: list[int], walk: list[int], used: set[int], edges: NDArray[np.int64],
                 sides: tuple[NDArray[np.float64], NDArray[np.float64]], face_edges: NDArray[np.int64],
                 rings: list[list[int]], spent: CutCount) -> tuple[int, int, NDArray[np.float64], NDArray[np.float64]]:
    """A cut that bends, for a hole no straight cut frees: from a vertex ``h`` of ``hole``
    to a vertex ``o`` of ``walk`` through new vertices (Steiner vertices of the mesh, each
    with a place of its own on each side), on each side a path through the triangles of a
    constrained Delaunay triangulation of the face (:func:`_way_through`), the shorter path
    given more places along it so that both have as many. The nearest ends are tried first;
    a path that crosses a cut already made (or comes within a rounding of a vertex) is not
    taken. Returns ``(h, o)`` and the new vertices' places on side A and B, from ``h``'s
    end."""
    ch, co = _candidates(hole, walk, used, sides)
    tris = [_face_triangles(pos, rings) for pos in sides]
    duals = [_dual(pos, t, rings) for pos, t in zip(sides, tris)]
    verts = np.unique(edges)
    for h, o in list(zip(ch.tolist(), co.tolist()))[:BENT_CANDIDATES]:
        _spend(spent, 1)
        way_a, way_b = (_way_through(t, d, h, o) for t, d in zip(tris, duals))
        if way_a is None or way_b is None:
            continue
        k = max(len(way_a), len(way_b))
        ways = [_even_out(w, pos[h], pos[o], k) for w, pos in zip((way_a, way_b), sides)]
        ok = True
        for w, pos in zip(ways, sides):
            line = np.vstack([pos[h], w, pos[o]])
            ends = np.full(len(line) - 1, -1, dtype=np.int64)
            first, last = ends.copy(), ends.copy()
            first[0], last[-1] = h, o
            ok &= bool(_clear(line[:-1], line[1:], first, last, pos, edges, verts, face_edges).all())
        if ok:
            return h, o, ways[0], ways[1]
    raise BridgeError("no straight or bent cut frees a hole on both sides")


def face_walk(outer: list[int], holes: list[list[int]], sides: tuple[NDArray[np.float64], NDArray[np.float64]],
          bend: bool = False, count: CutCount | None = None
          ) -> tuple[list[int], tuple[NDArray[np.float64], NDArray[np.float64]]]:
    """The face's boundary as one weakly simple polygon: ``outer`` with each hole spliced in
    along a cut (the hole's vertices in its own order, starting and ending at the cut); and
    the sides' positions, with new vertices at the end for the cuts that had to bend (with
    ``bend``, for a hole no straight cut frees: :func:`_bent_bridge`; those holes are cut
    first, and the walk made again, so that the straight cuts go round their paths).
    ``count``: the mesh's cuts tried so far (:class:`CutCount`; this face's count starts
    at nought)."""
    first: list[int] = []
    spent = count if count is not None else CutCount()
    spent.face = 0
    while True:
        try:
            return _walk_once(outer, holes, sides, first, spent)
        except BridgeError as e:
            if not bend or e.hole is None or e.hole in first:
                raise
            first.append(e.hole)


def _walk_once(outer: list[int], holes: list[list[int]], sides: tuple[NDArray[np.float64], NDArray[np.float64]],
               bent: list[int], spent: CutCount) -> tuple[list[int], tuple[NDArray[np.float64], NDArray[np.float64]]]:
    walk = list(outer)
    used: set[int] = set()
    rings = [outer] + holes
    face_edges = np.array([(r[i], r[(i + 1) % len(r)]) for r in rings for i in range(len(r))], dtype=np.int64)
    edges = face_edges
    # the holes that need a bent cut first (in the order found); then the holes nearest the
    # boundary first: each later one may be cut to an earlier one
    remaining = list(bent) + [i for i in range(len(holes)) if i not in bent]
    to_bend = len(bent)
    stuck = 0
    tried: dict[int, set[int]] = {}  # per hole, the walk vertices its cuts were tried to
    while remaining:
        index = remaining.pop(0)
        hole = holes[index]
        if to_bend:
            to_bend -= 1
            h, o, at_a, at_b = _bent_bridge(hole, walk, used, edges, sides, face_edges, rings, spent)
            new = list(range(len(sides[0]), len(sides[0]) + len(at_a)))
            sides = (np.vstack([sides[0], at_a]), np.vstack([sides[1], at_b]))
        else:
            try:
                h, o = _bridge(hole, walk, used, edges, sides, face_edges, spent, tried.get(index, set()))
            except MeshError as e:  # perhaps once another hole is in: it may be cut to that one
                if spent.spent:  # the tries are spent: no retry
                    raise
                tried[index] = set(walk)
                if stuck >= len(remaining):
                    if isinstance(e, BridgeError):
                        raise BridgeError(str(e), hole=index) from None
                    raise
                remaining.append(index)
                stuck += 1
                continue
            new = []
        stuck = 0
        used.update((h, o, *new))  # (a bent cut's vertices are in the walk twice, once on each side of
        # the cut: a later cut to one would need the same side on both sides of the mesh)
        k = hole.index(h)
        loop = hole[k:] + hole[:k] + [h]
        at = walk.index(o)
        walk = walk[:at + 1] + new[::-1] + loop + new + walk[at:]
        chain = [h, *new, o]
        edges = np.vstack([edges, np.column_stack([chain[:-1], chain[1:]])])
    return walk, sides


def _triangulate(poly: NDArray[np.float64]) -> NDArray[np.int64]:
    from ._kernels import ear_clip

    if len(poly) < 3 or not np.isfinite(poly).all():  # the kernel checks no bounds
        raise MeshError("a face's boundary has fewer than three vertices")
    out = np.empty((max(len(poly) - 2, 1), 3), dtype=np.int64)
    n = ear_clip(np.ascontiguousarray(poly[:, 0]), np.ascontiguousarray(poly[:, 1]), out)
    if n != len(poly) - 2:
        raise MeshError("a face's boundary is not a simple polygon (ear clipping stalled)")
    return out


def _valid(poly: NDArray[np.float64], tris: NDArray[np.int64]) -> bool:
    return bool(np.all(orient(poly[tris[:, 0]], poly[tris[:, 1]], poly[tris[:, 2]]) > 0))


def _in_wedge(poly: NDArray[np.float64], at: NDArray[np.int64], to: NDArray[np.int64]) -> NDArray[np.bool_]:
    """Whether the segment from vertex ``at`` towards vertex ``to`` leaves ``at`` into the
    polygon's inside (strictly between its two sides there), per pair."""
    n = len(poly)
    p = poly[at]
    dn = poly[(at + 1) % n] - p
    dp = poly[(at - 1) % n] - p
    d = poly[to] - p

    def cross(u: NDArray[np.float64], v: NDArray[np.float64]) -> NDArray[np.float64]:
        return u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]

    convex = cross(dn, dp) > 0
    inside_convex = (cross(dn, d) > 0) & (cross(d, dp) > 0)
    inside_reflex = ~((cross(dp, d) >= 0) & (cross(d, dn) >= 0))
    return np.where(convex, inside_convex, inside_reflex)


def _keeping(poly: NDArray[np.float64], tris: NDArray[np.int64]) -> NDArray[np.int64]:
    """A triangulation of polygon ``poly`` that keeps every diagonal of ``tris`` (a
    triangulation of the same vertex sequence) that is a diagonal of ``poly`` too — inside
    it, crossing none of its sides — and ear-clips the pieces between them. Two diagonals of
    one triangulation never interleave, so those kept never cross."""
    n = len(poly)
    chords = _pairs(_chord_keys(tris, n), n)
    scale = float(np.ptp(poly, axis=0).max())
    if len(chords):
        i, j = chords[:, 0], chords[:, 1]
        ok = _in_wedge(poly, i, j) & _in_wedge(poly, j, i)
        ok &= ~crosses_any(poly[i], poly[j], poly, np.roll(poly, -1, axis=0))  # its box pairs bound the work
        # a vertex on the chord, or within rounding of it, makes a piece too thin to cut
        from ._kernels import chords_clear

        clear = np.empty(len(chords), dtype=np.bool_)
        chords_clear(np.ascontiguousarray(poly[:, 0]), np.ascontiguousarray(poly[:, 1]), i, j, 1e-9 * scale, clear)
        chords = chords[ok & clear]
    pieces = [list(range(n))]
    holding: list[set[int]] = [{0} for _ in range(n)]  # per vertex the pieces it lies on
    for a, b in chords.tolist():
        both = holding[a] & holding[b]  # the piece the chord cuts (the first, were there two)
        if not both:
            continue
        k = min(both)
        piece = pieces[k]
        ia, ib = sorted((piece.index(a), piece.index(b)))
        pieces[k] = piece[ia:ib + 1]
        pieces.append(piece[ib:] + piece[:ia + 1])
        for v in pieces[-1]:
            holding[v].add(len(pieces) - 1)
        for v in piece[ib + 1:] + piece[:ia]:
            holding[v].discard(k)
    # most pieces are triangles: as ear clipping makes them ((2, 0, 1), counterclockwise
    # beyond its rounding bound, else refused), all at once
    threes = np.array([piece for piece in pieces if len(piece) == 3], dtype=np.int64).reshape(-1, 3)
    corners = poly[threes]  # (m, 3, 2)
    finite = np.asarray(np.isfinite(corners).all(axis=(1, 2)), dtype=bool)
    size = np.abs(corners).max(axis=(1, 2)) if len(threes) else np.zeros(0)
    (ax, ay), (bx, by), (cx, cy) = corners[:, 2].T, corners[:, 0].T, corners[:, 1].T
    with np.errstate(invalid="ignore", over="ignore"):
        turns = np.asarray((bx - ax) * (cy - ay) - (by - ay) * (cx - ax) > 1e-14 * size * size, dtype=bool)
    if not finite.all():
        raise MeshError("a face's boundary has fewer than three vertices")
    if not turns.all():
        raise MeshError("a face's boundary is not a simple polygon (ear clipping stalled)")
    made = threes[:, [2, 0, 1]]
    out = []
    k = 0  # the triangles of the pieces since the last larger one, in the pieces' order
    for piece in pieces:
        if len(piece) > 3:
            out.append(made[:k])
            made, k = made[k:], 0
            idx = np.array(piece, dtype=np.int64)
            out.append(idx[_triangulate(poly[idx])])
        else:
            k += 1
    out.append(made)
    return np.vstack(out)


def vertex_stars(tris: NDArray[np.int64], nv: int) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """Each vertex's triangles as CSR arrays: vertex ``v``'s are ``tri[ptr[v]:ptr[v + 1]]``,
    where it is corner ``corner[...]`` (by corner, then by triangle)."""
    corner_of = np.concatenate([tris[:, 0], tris[:, 1], tris[:, 2]])
    by_vertex = np.argsort(corner_of, kind="stable")
    ptr = np.searchsorted(corner_of[by_vertex], np.arange(nv + 1)).astype(np.int64)
    return ptr, (by_vertex % len(tris)).astype(np.int64), (by_vertex // len(tris)).astype(np.int64)


def _chord_keys(tris: NDArray[np.int64], n: int) -> NDArray[np.int64]:
    """The diagonals of a triangulation of an n-gon (its edges that are not the polygon's
    sides), each ``(i, j)`` with ``i < j`` as the key ``i·n + j``: sorted, unique."""
    tris = np.asarray(tris, dtype=np.int64).reshape(-1, 3)
    e0 = np.concatenate([tris[:, 0], tris[:, 1], tris[:, 2]])
    e1 = np.concatenate([tris[:, 1], tris[:, 2], tris[:, 0]])
    lo, hi = np.minimum(e0, e1), np.maximum(e0, e1)
    keep = (hi - lo != 1) & ~((lo == 0) & (hi == n - 1))
    return np.unique(lo[keep] * n + hi[keep])


def _pairs(keys: NDArray[np.int64], n: int) -> NDArray[np.int64]:
    return np.column_stack([keys // n, keys % n]).astype(np.int64).reshape(-1, 2)


def overlay(n: int, tri_a: NDArray[np.int64], tri_b: NDArray[np.int64]) -> tuple[
        NDArray[np.int64], NDArray[np.int64], NDArray[np.float64], NDArray[np.int64], NDArray[np.float64]]:
    """Overlay two triangulations of one n-gon (vertex indices in boundary order) drawn in a
    convex polygon. Returns the overlay's triangles (indices below ``n`` are the polygon's
    vertices, ``n + k`` the k-th crossing) and per crossing the chord of each side it lies
    on with its fraction along it: ``(triangles, chords_a, s, chords_b, u)``, chords as
    ``(k, 2)`` vertex pairs."""
    rng = np.random.default_rng(n)
    phi = 2 * np.pi * (np.arange(n) + 0.5 + rng.uniform(-0.25, 0.25, n)) / n
    dom = np.column_stack([np.cos(phi), np.sin(phi)])
    ka, kb = _chord_keys(tri_a, n), _chord_keys(tri_b, n)
    shared = _pairs(np.intersect1d(ka, kb), n)
    a_only = _pairs(np.setdiff1d(ka, kb), n)
    b_only = _pairs(np.setdiff1d(kb, ka), n)
    i, j = a_only[:, None, 0], a_only[:, None, 1]
    k, m_ = b_only[None, :, 0], b_only[None, :, 1]
    cross = ((i < k) & (k < j) & (j < m_)) | ((k < i) & (i < m_) & (m_ < j))
    xa, xb = np.nonzero(cross)
    if len(xa) > MAX_STEINER:  # bounded work: a quadratic overlay of two big, unlike polygons
        raise MeshError(f"the two sides' triangulations cross {len(xa)} times (more than {MAX_STEINER})")
    p, q = dom[a_only[xa, 0]], dom[a_only[xa, 1]]
    r, w = dom[b_only[xb, 0]], dom[b_only[xb, 1]]
    d1, d2, d0 = q - p, w - r, r - p
    den = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    s = (d0[:, 0] * d2[:, 1] - d0[:, 1] * d2[:, 0]) / den
    u = (d0[:, 0] * d1[:, 1] - d0[:, 1] * d1[:, 0]) / den
    pts = np.vstack([dom, p + s[:, None] * d1])
    # the overlay's edges: the polygon's sides, the shared chords, each chord cut at its crossings
    sides = np.arange(n, dtype=np.int64)
    edges = [np.column_stack([sides, (sides + 1) % n]), shared]
    for chords, which, frac in ((a_only, xa, s), (b_only, xb, u)):
        # each chord as the chain of its end, its crossings in order along it, its other end
        order = np.lexsort((frac, which))
        count = np.bincount(which, minlength=len(chords)).astype(np.int64)
        first = (np.cumsum(count + 2) - (count + 2)).astype(np.int64)
        chain = np.empty(int((count + 2).sum()), dtype=np.int64)
        chain[first] = chords[:, 0]
        chain[first + count + 1] = chords[:, 1]
        inner = np.ones(len(chain), dtype=bool)
        inner[first] = inner[first + count + 1] = False
        chain[inner] = n + order  # crossings sorted by chord, then along it
        link = np.ones(len(chain) - 1, dtype=bool) if len(chain) else np.zeros(0, dtype=bool)
        link[(first + count + 1)[:-1]] = False  # no link from a chord's end to the next chord
        edges.append(np.column_stack([chain[:-1][link], chain[1:][link]]))
    e = np.concatenate(edges).astype(np.int64)
    src = np.concatenate([e[:, 0], e[:, 1]])
    dst = np.concatenate([e[:, 1], e[:, 0]])
    ang = np.arctan2(pts[dst, 1] - pts[src, 1], pts[dst, 0] - pts[src, 0])
    order = np.lexsort((ang, src))
    src, dst = src[order], dst[order]
    first = np.searchsorted(src, np.arange(len(pts)))
    last = np.searchsorted(src, np.arange(len(pts)), side="right")
    # each half-edge's twin: (u→v) -> (v→u), found by its key among the sorted keys
    size = len(pts)
    keys = src * size + dst
    by_key = np.argsort(keys, kind="stable")
    twin = by_key[np.searchsorted(keys[by_key], dst * size + src)]
    # next half-edge of (u→v): out of v, just before (v→u) in v's counterclockwise order
    nxt = np.where(twin > first[dst], twin - 1, last[dst] - 1).astype(np.int64)
    from ._kernels import fan_faces

    tris = fan_faces(nxt, src.astype(np.int64), np.ascontiguousarray(pts[:, 0]), np.ascontiguousarray(pts[:, 1]))
    return (tris, a_only[xa], s, b_only[xb], u)


def compatible_mesh(rings_a: list[NDArray[np.float64]], rings_b: list[NDArray[np.float64]],
                    margin: float = FRAME_MARGIN) -> CompatibleMesh:
    """A :class:`CompatibleMesh` for closed polygons ``rings_a[i]`` ↔ ``rings_b[i]`` (the
    same vertex count each). Raises :class:`MeshError` when there is none.

    Contours that grow or shrink get their small copy where the plan put their point (or
    the nearest roomy place of the right face); when no straight cut then frees one of
    them on both sides, they are placed again, beside the place of the vertex their shape
    reaches first on the other side (:func:`_beside`: the cut is then short), and the mesh
    is tried once more. (Beside a vertex is the fallback only: the copies there are
    smaller and the mesh around them finer, which makes the embedded frames grow the
    contour later: more underweight frames on icon pairs.) When no straight cut frees a
    hole at all, its cut bends, through the face's triangles, at Steiner vertices of its
    own (:func:`_bent_bridge`)."""
    cuts = CutCount()  # (one bound for all three tries)
    try:
        return _compatible_mesh(rings_a, rings_b, margin, False, False, cuts)
    except BridgeError:
        pass
    if any(is_point(r) for r in list(rings_a) + list(rings_b)):
        try:
            return _compatible_mesh(rings_a, rings_b, margin, True, False, cuts)
        except BridgeError:
            pass
    return _compatible_mesh(rings_a, rings_b, margin, False, True, cuts)


def _compatible_mesh(rings_a: list[NDArray[np.float64]], rings_b: list[NDArray[np.float64]], margin: float,
                     beside: bool, bend: bool, cuts: CutCount) -> CompatibleMesh:
    ra, rb, parents = endpoint_rings(rings_a, rings_b, beside)
    turn_a = [signed_area(r) for r in ra]
    offsets = np.cumsum([0] + [len(r) for r in ra])
    nv = int(offsets[-1])
    pa = np.vstack(ra)
    pb = np.vstack(rb)
    lo = np.minimum(pa.min(axis=0), pb.min(axis=0))
    hi = np.maximum(pa.max(axis=0), pb.max(axis=0))
    pad = margin * float(max(hi - lo)) + 1e-9 * float(max(np.abs(hi).max(), np.abs(lo).max(), 1.0))
    lo, hi = lo - pad, hi + pad
    corners = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
    pa = np.vstack([pa, corners])
    pb = np.vstack([pb, corners])
    frame = np.arange(nv, nv + 4)

    def ids(k: int, positive: bool) -> list[int]:
        v = list(range(int(offsets[k]), int(offsets[k + 1])))
        return v if (turn_a[k] > 0) == positive else v[::-1]

    faces = [(frame.tolist(), [ids(k, False) for k, p in enumerate(parents) if p == -1])]
    faces += [(ids(c, True), [ids(k, False) for k, p in enumerate(parents) if p == c]) for c in range(len(ra))]
    walks = []
    for outer, holes in faces:  # (a cut that bends adds a vertex to both sides)
        walk, (pa, pb) = face_walk(outer, holes, (pa, pb), bend, cuts)
        walks.append(walk)
    all_a, all_b, all_t, all_in = [pa], [pb], [], []
    count = len(pa)
    for f, walk in enumerate(walks):
        tri, sa_, sb_ = mesh_face(walk, pa, pb, count)
        all_a.append(sa_)
        all_b.append(sb_)
        all_t.append(tri)
        all_in.append(np.full(len(tri), f > 0))
        count += len(sa_)
    a, b = np.vstack(all_a), np.vstack(all_b)
    tris = np.vstack(all_t)
    check_tiles(a, b, tris, float(np.prod(hi - lo)))
    return CompatibleMesh(a, b, tris, nv, frame, np.concatenate(all_in), offsets.astype(np.int64))


def endpoint_rings(rings_a: list[NDArray[np.float64]], rings_b: list[NDArray[np.float64]], beside: bool = False
                   ) -> tuple[list[NDArray[np.float64]], list[NDArray[np.float64]], list[int]]:
    """Both sides' polygons made embeddings of one plane graph, or :class:`MeshError`
    saying which condition fails (step 1 of the module docstring): contours that are a
    point on one side replaced by their small copy (``beside``: beside the vertex their
    shape reaches first, :func:`_beside`); and each contour's parent (the contour it lies
    directly inside, -1 for none), the same on both sides."""
    if len(rings_a) != len(rings_b) or not rings_a:
        raise MeshError("the two sides need the same contours, at least one")
    ra, rb = [np.asarray(r, np.float64) for r in rings_a], [np.asarray(r, np.float64) for r in rings_b]
    for k, (x, y) in enumerate(zip(ra, rb)):
        if x.shape != y.shape or len(x) < 3:
            raise MeshError(f"contour {k} has no polygon on both sides", (k,))
    # contours that are a point on one side: a small copy of the other side there, in the
    # same face as the other side's contour (inside the same contour, outside its siblings)
    point_a = [is_point(r) for r in ra]
    point_b = [is_point(r) for r in rb]
    # (cheap, so before the work; every contour to blame at once, so that the caller meshes
    # the others in one more try, not one try per contour; one of no area is left to the
    # checks below, which say why: it crosses itself, say)
    other_way = tuple(k for k, (x, y, xp, yp) in enumerate(zip(ra, rb, point_a, point_b))
                      if not (xp or yp) and signed_area(x) * signed_area(y) < 0)
    if other_way:
        raise MeshError(f"contour {other_way[0]} turns the other way on side B" if len(other_way) == 1 else
                        f"contours {', '.join(map(str, other_way))} turn the other way on side B", other_way)
    # (outermost first, so that a contour inside one that also grows or shrinks — an island
    # in a hole that closes — is put inside that one's copy)
    for side, other, here, there in ((ra, rb, point_a, point_b), (rb, ra, point_b, point_a)):
        placed = [k for k in range(len(side)) if not here[k]]
        todo = [k for k in range(len(side)) if here[k]]
        for k in todo:
            if there[k]:
                raise MeshError(f"contour {k} is a point on both sides")
        around = [j for j in range(len(side)) if not there[j]]
        depth = [sum(int(inside_even_odd(other[k][:1], other[j], np.roll(other[j], -1, axis=0))[0]) for j in around if j != k)
                 for k in todo]
        grids: dict[int, _Grid] = {}
        for _, k in sorted(zip(depth, todo)):
            peers = [j for j in placed if not there[j]]
            parent = _innermost(other[k][0], [other[j] for j in peers])
            parent = peers[parent] if parent >= 0 else -1
            at = None
            for p in (_beside(other[k], [other[j] for j in peers], [side[j] for j in peers]) if beside else []):
                at = _in_face(p, parent, [side[j] for j in placed], placed, search=False)
                if at is not None:
                    break
            if at is None:
                at = _in_face(side[k][0], parent, [side[j] for j in placed], placed, grids=grids)
                assert at is not None  # (a search finds a point or raises)
            side[k] = _tiny_copy(other[k], at, [side[j] for j in placed])
            placed.append(k)
    _check_side(ra, "A")
    _check_side(rb, "B")
    turn_a = [signed_area(r) for r in ra]
    for k, (wa, r) in enumerate(zip(turn_a, rb)):
        wb = signed_area(r)
        if wa == 0 or wb == 0 or (wa > 0) != (wb > 0):
            raise MeshError(f"contour {k} turns the other way on side B", (k,))
    parents = _parents(ra)
    parents_b = _parents(rb)
    if parents != parents_b:
        moved = tuple(k for k, (x, y) in enumerate(zip(parents, parents_b)) if x != y)
        raise NestingError("the contours nest differently on the two sides", moved)
    return ra, rb, parents


def mesh_face(walk: list[int], pa: NDArray[np.float64], pb: NDArray[np.float64], first: int) -> tuple[
        NDArray[np.int64], NDArray[np.float64], NDArray[np.float64]]:
    """Triangles of one face, given as its boundary ``walk`` (a weakly simple polygon of
    vertex indices into both sides' positions ``pa``, ``pb``), valid on both sides (steps
    3 of the module docstring); and the Steiner vertices made (on A, on B), numbered from
    ``first`` on."""
    w = np.array(walk, dtype=np.int64)
    ta, tb = _triangulate(pa[w]), _triangulate(pb[w])
    if _valid(pb[w], ta):  # one side's triangulation fits the other: no overlay needed
        tb = ta
    elif _valid(pa[w], tb):
        ta = tb
    else:  # one side triangulated keeping the other's diagonals that are its own: few crossings
        n = len(w)
        best = None
        for keep_a in (True, False):
            try:
                pair = (ta, _keeping(pb[w], ta)) if keep_a else (_keeping(pa[w], tb), tb)
            except MeshError:  # a piece ear clipping cannot take: the plain overlay then
                continue
            differ = len(np.setxor1d(_chord_keys(pair[0], n), _chord_keys(pair[1], n)))
            if best is None or differ < best[0]:
                best = (differ, pair)
        if best is not None:
            ta, tb = best[1]
    tri, chords_a, s, chords_b, u = overlay(len(w), ta, tb)
    sa_ = pa[w[chords_a[:, 0]]] + s[:, None] * (pa[w[chords_a[:, 1]]] - pa[w[chords_a[:, 0]]])
    sb_ = pb[w[chords_b[:, 0]]] + u[:, None] * (pb[w[chords_b[:, 1]]] - pb[w[chords_b[:, 0]]])
    glob = np.concatenate([w, first + np.arange(len(s))])
    return glob[tri], sa_, sb_


def check_tiles(a: NDArray[np.float64], b: NDArray[np.float64], tris: NDArray[np.int64], area: float) -> None:
    """:class:`MeshError` unless every triangle is counterclockwise on both sides (exact
    predicates) and the triangles' areas add up to the frame's ``area`` on each."""
    for pos, label in ((a, "A"), (b, "B")):
        o = orient(pos[tris[:, 0]], pos[tris[:, 1]], pos[tris[:, 2]])
        if np.any(o <= 0):
            raise MeshError(f"{int(np.count_nonzero(o <= 0))} triangles fold over on side {label} (rounding)")
        u, v = pos[tris[:, 1]] - pos[tris[:, 0]], pos[tris[:, 2]] - pos[tris[:, 0]]
        got = 0.5 * np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]).sum()
        if abs(got - area) > 1e-6 * area:
            raise MeshError(f"the triangles do not tile the frame on side {label}")
