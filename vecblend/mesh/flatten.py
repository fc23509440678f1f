"""Compatible contours flattened with provenance: one polygon per contour and side, with
the same vertex count on both sides, each vertex knowing its segment and parameter.

A segment is sampled at ``u = i/m`` (``i = 0 … m-1``; its end is the next segment's start),
``m`` the larger of the two sides' needs for the flatness tolerance (uniform subdivision
of a cubic into m pieces strays at most ``0.75·d / m²`` from it, d the largest second
difference of its control points). Lines get ``m = 1``. (Cutting curves further, until
each piece bulged at most 5% of its length, made the meshes larger and the embedded
blends worse on icon pairs: 72.5% of 80 pairs clean against 80%; a frame keeps each
piece's curve within its own part of the mesh instead, :mod:`vecblend.morph.meshpaths`.)

Compatible outlines hold segments collapsed to a point on one side (a node of A that B
matched to a stretch of its outline); their samples coincide there. A polygon with
repeated points has no triangulation, so a run of coincident vertices is spread across a
small chamfer of the corner it sits in (:func:`chamfer`): the points move by at most
``CHAMFER`` of the shape's diagonal, along the two edges that meet there.

Drawn outlines often cross themselves in a tiny loop where they close (the last node a
hair past the first) or at a cusp: no mesh holds a polygon that is not simple, so such a
loop, up to ``config.MESH_UNTIE`` of the shape's diagonal across, is collapsed onto the
point where it closes before the chamfer (:func:`untie`). The frames then draw no loop
there; the key drawings themselves are written as given. Likewise two contours that touch
at a point, or overlap by less than the chamfer (a node of one on the other's outline, two
nodes a rounding error apart), have the vertices there moved into their own insides by the
chamfer's size, and a contour that passes through one node twice has its two vertices
there moved apart by as much (:func:`separate`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

from ..geometry.polygon import corner_bisector

__all__ = ["Flattening", "flatten_pair", "chamfer", "untie", "separate", "bezier_points", "CHAMFER"]

#: how far (a fraction of the shape's diagonal) coincident vertices are spread at most
CHAMFER = 2e-4
#: most places where one contour touches itself that :func:`separate` opens (past it, the
#: contour is left as drawn, and no mesh takes it)
MAX_PINCHES = 64
#: rings meeting themselves more often than this are not untied (:func:`untie`)
UNTIE_MEETS = 16


@dataclass(frozen=True, eq=False)
class Flattening:
    """Polygons of compatible contours. ``a``, ``b``: ``(n, 2)`` vertices of all contours,
    stacked; contour ``c`` is rows ``offsets[c]:offsets[c + 1]`` (closed: the last vertex
    joins the first). ``segment``: per vertex its segment row in the plan's arrays;
    ``u``: its parameter on that segment; ``counts``: per segment row its sample count."""

    a: NDArray[np.float64]
    b: NDArray[np.float64]
    offsets: NDArray[np.int64]
    segment: NDArray[np.int64]
    u: NDArray[np.float64]
    counts: NDArray[np.int64]

    def side(self, which: int) -> NDArray[np.float64]:
        return self.b if which else self.a


def bezier_points(seg: NDArray[np.float64], which: NDArray[np.int64], u: NDArray[np.float64]) -> NDArray[np.float64]:
    """Points of cubic segments ``seg[which]`` at parameters ``u`` (vectorised)."""
    p = seg[which]
    v = 1.0 - u
    w = np.stack([v ** 3, 3 * v * v * u, 3 * v * u * u, u ** 3], axis=1)
    return np.einsum("nk,nkd->nd", w, p)


def _needs(seg: NDArray[np.float64], tol: float) -> NDArray[np.int64]:
    d1 = seg[:, 0] - 2 * seg[:, 1] + seg[:, 2]
    d2 = seg[:, 1] - 2 * seg[:, 2] + seg[:, 3]
    d = np.maximum(np.hypot(d1[:, 0], d1[:, 1]), np.hypot(d2[:, 0], d2[:, 1]))
    return np.maximum(1, np.ceil(np.sqrt(0.75 * d / tol))).astype(np.int64)


def flatten_pair(sa: NDArray[np.float64], sb: NDArray[np.float64], offsets: NDArray[np.int64],
                 tol: float, max_vertices: int, partner: NDArray[np.int64] | None = None) -> Flattening:
    """Flatten compatible closed contours (segment rows ``offsets[c]:offsets[c+1]`` of the
    ``(S, 4, 2)`` arrays ``sa``, ``sb``) within ``tol``; the tolerance is raised until the
    polygons hold at most ``max_vertices`` vertices in all. ``partner``: per row (counted
    from ``offsets[0]``) a row flattened with as many pieces (its mirror image); a row that
    is its own partner gets an even number (its middle, on the mirror axis, a vertex)."""
    rows = np.arange(offsets[0], offsets[-1])
    need = np.maximum(_needs(sa[rows], tol), _needs(sb[rows], tol))
    if partner is not None:
        need = np.maximum(need, need[partner])
    while need.sum() > max_vertices and need.max() > 1:
        need = np.maximum(1, need // 2)
    if partner is not None:  # a row that is its own mirror image: a vertex in its middle, on the axis
        need = np.where(partner == np.arange(len(need)), need + need % 2, need)
    counts = need
    seg = np.repeat(rows, counts)
    start = np.repeat(np.cumsum(counts) - counts, counts)
    u = (np.arange(len(seg)) - start) / np.repeat(counts, counts)
    a = bezier_points(sa, seg, u)
    b = bezier_points(sb, seg, u)
    vert_off = np.concatenate([[0], np.cumsum([counts[(offsets[c] - offsets[0]):(offsets[c + 1] - offsets[0])].sum()
                                                for c in range(len(offsets) - 1)])]).astype(np.int64)
    return Flattening(a, b, vert_off, seg.astype(np.int64), u, counts.astype(np.int64))


def chamfer(ring: NDArray[np.float64], size: float) -> NDArray[np.float64]:
    """``ring`` (a closed polygon, ``(n, 2)``) with each run of coincident consecutive
    vertices (closer than a millionth of ``size``: the same node computed from two
    segments) spread evenly along a chamfer across its corner: from ``size`` along the edge
    before the run to ``size`` along the edge after it (less where those edges are short).
    A ring whose vertices all coincide is returned as it is."""
    n = len(ring)
    if n < 2:
        return ring
    nxt = np.roll(ring, -1, axis=0)
    gap = np.hypot(*(nxt - ring).T)
    same = gap <= 1e-6 * size  # vertex i coincides with vertex i + 1
    if not same.any() or same.all():
        return ring
    out = ring.copy()
    # runs: maximal cyclic stretches i, i+1, ... with same[i] true, plus their last vertex
    start = int(np.nonzero(~same)[0][0]) + 1  # a vertex that does not repeat its predecessor… begins a scan
    i = 0
    order = (np.arange(n) + start) % n
    while i < n:
        k = order[i]
        if not same[k]:
            i += 1
            continue
        j = i
        while j < n and same[order[j]]:
            j += 1
        run = order[i:j + 1] if j < n else order[i:j]  # the vertices that coincide
        p = ring[run[0]]
        before = ring[(run[0] - 1) % n]
        after = ring[(run[-1] + 1) % n]
        la, lb = float(np.hypot(*(before - p))), float(np.hypot(*(after - p)))
        r = len(run)
        if la > 0 and lb > 0:
            s = min(size, 0.25 * la, 0.25 * lb)
            pa = p + s * (before - p) / la
            pb = p + s * (after - p) / lb
            w = (np.arange(r) + 1.0) / (r + 1.0)
            out[run] = pa + w[:, None] * (pb - pa)
        i = j + 1
    return out


def _self_meets(ring: NDArray[np.float64], most: int) -> list[tuple[int, int, NDArray[np.float64]]] | None:
    """Where edges of a closed polygon that are not neighbours meet: ``(i, j, point)``
    with ``i < j`` (edge ``i`` runs from vertex ``i`` to ``i + 1``); None when more than
    ``most`` pairs do."""
    n = len(ring)
    nxt = np.roll(ring, -1, axis=0)
    edges = shapely.linestrings(np.stack([ring, nxt], axis=1))
    tree = shapely.STRtree(edges)
    i, j = tree.query(edges, predicate="intersects")
    keep = (i < j) & (j - i != 1) & ~((i == 0) & (j == n - 1))
    if np.count_nonzero(keep) > most:
        return None
    out = []
    for a, b in zip(i[keep].tolist(), j[keep].tolist()):
        where = shapely.get_coordinates(shapely.intersection(edges[a], edges[b]))
        if len(where):  # (edges of no length may intersect and meet nowhere)
            out.append((a, b, np.asarray(where).mean(axis=0)))
    return out


def untie(ring: NDArray[np.float64], limit: float) -> NDArray[np.float64]:
    """``ring`` (a closed polygon) with each loop it makes by crossing or touching itself
    that spans at most ``limit`` (its vertices' box, the larger side) collapsed onto the
    point where it closes, smallest first; a ring that is simple, whose loops are all
    larger, or that meets itself more than ``UNTIE_MEETS`` times, is returned as it is
    (a mesh then refuses it)."""
    if len(ring) < 4 or shapely.LinearRing(ring).is_simple:
        return ring
    out = ring.copy()
    n = len(ring)
    for _ in range(UNTIE_MEETS):
        meets = _self_meets(out, UNTIE_MEETS)
        if meets is None:  # a tangle, not a loop or two: left to the mesh to refuse
            return ring
        best = None
        for i, j, meet in meets:
            inner = np.arange(i + 1, j + 1)
            outer = np.concatenate([np.arange(j + 1, n), np.arange(0, i + 1)])
            loop = inner if len(inner) <= len(outer) else outer
            if np.all(out[loop] == meet):  # collapsed already
                continue
            span = float(np.ptp(np.vstack([out[loop], meet[None]]), axis=0).max())
            if span <= limit and (best is None or span < best[0]):
                best = (span, loop, meet)
        if best is None:
            return out
        out[best[1]] = best[2]
        if shapely.LinearRing(out).is_simple:
            return out
    return out


def _open_pinch(ring: NDArray[np.float64], u: int, v: int, size: float) -> NDArray[np.float64] | None:
    """``ring`` with its vertices ``u`` and ``v`` (where it touches itself) moved apart,
    each by up to ``size`` along its corner's bisector, whichever way round leaves the ring
    simple: into the corners' insides where the ring's two ends meet there from inside (a
    C closed at its tips), out of them where two lobes meet at a point (a figure 8, joined
    then by a thin neck); None when neither does."""
    moves = []
    for w in (u, v):
        corner = corner_bisector(ring, w)
        if corner is None:
            return None
        bis, lu, lw = corner
        moves.append(min(size, 0.25 * lu, 0.25 * lw) * bis)
    n = len(ring)
    near = [(w - 1) % n for w in (u, v)] + [u, v]  # the edges (w, w + 1) at the two vertices
    for su, sv in ((1.0, 1.0), (-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0)):
        out = ring.copy()
        out[u] += su * moves[0]
        out[v] += sv * moves[1]
        nxt = np.roll(out, -1, axis=0)
        edges = shapely.linestrings(np.stack([out, nxt], axis=1))
        ok = True
        for e in near:  # (the other pinches of the ring may still touch: only these four edges tell)
            others = [f for f in range(n) if f not in ((e - 1) % n, e, (e + 1) % n)]
            if shapely.intersects(edges[e], shapely.multilinestrings(edges[others])):
                ok = False
                break
        if ok:
            return out
    return None


def separate(rings: list[NDArray[np.float64]], size: float) -> list[NDArray[np.float64]]:
    """``rings`` (closed polygons; a ring of one repeated point is left alone) with the
    vertices where two of them touch — within ``size`` of a point the two have in common,
    or of a vertex of the other within a millionth of ``size`` — moved ``size`` into their
    own ring's inside along their corner's bisector; and where one touches itself (two of
    its vertices, not neighbours, within a millionth of ``size``: a node it passes through
    twice), those two moved apart (:func:`_open_pinch`). A ring still not simple after
    the moves, or still meeting another, is given back as drawn (it really crosses itself
    or overlaps: a mesh then refuses it, and the others may still mesh); ``rings`` itself
    is returned when no ring changes."""
    from scipy.spatial import cKDTree

    solid = [k for k, r in enumerate(rings) if len(r) >= 3 and np.ptp(r, axis=0).max() > 0]
    if not solid:
        return rings
    geoms = [shapely.LinearRing(rings[k]) for k in solid]
    tree = shapely.STRtree(geoms)
    i, j = tree.query(geoms, predicate="dwithin", distance=1e-6 * size)
    touch: dict[int, list[NDArray[np.float64]]] = {}  # per ring, the points where it touches
    partners: dict[int, list[int]] = {}  # per ring, the rings it touches
    for a, b in zip(i.tolist(), j.tolist()):
        if a < b:
            meet = shapely.get_coordinates(shapely.intersection(geoms[a], geoms[b]))
            near = shapely.get_coordinates(shapely.shortest_line(geoms[a], geoms[b]))
            for k, other in ((solid[a], solid[b]), (solid[b], solid[a])):
                touch.setdefault(k, []).extend([meet, near])
                partners.setdefault(k, []).append(other)
    out = [r.copy() for r in rings]
    moved: set[int] = set()  # the rings changed
    for k in solid:  # a ring that passes through one node twice (a pinch) touches itself there
        n = len(rings[k])
        pinches = [(u, v) for u, v in cKDTree(rings[k]).query_pairs(1e-6 * size, output_type="ndarray").tolist()
                   if min(v - u, u + n - v) > 1]  # (not neighbours: those are the chamfer's)
        for u, v in pinches if len(pinches) <= MAX_PINCHES else []:  # (bounded work; past it, as drawn)
                opened = _open_pinch(out[k], u, v, size)
                if opened is not None:
                    out[k] = opened
                    moved.add(k)
    for k, found in touch.items():
        points = np.vstack(found)
        r = rings[k]
        d = np.min(np.hypot(*(r[:, None, :] - points[None, :, :]).transpose(2, 0, 1)), axis=1)
        poly = shapely.Polygon(r)
        for v in np.nonzero(d <= size)[0].tolist():
            corner = corner_bisector(r, v)
            if corner is None:
                continue
            bis, lu, lw = corner
            step = min(size, 0.25 * lu, 0.25 * lw)
            for p in (r[v] + step * bis, r[v] - step * bis):
                # (into its own inside, its edges' halves beside it clear of the rings it
                # touches: an outline's inward corner where a hole's corner touches it would
                # move into the hole, as the hole's corner moves, and they would still meet)
                edges = shapely.LineString([0.5 * (out[k][v - 1] + p), p, 0.5 * (p + out[k][(v + 1) % len(r)])])
                if poly.contains(shapely.Point(p)) and not any(
                        edges.intersects(shapely.LinearRing(out[o])) for o in partners[k]):
                    out[k][v] = p
                    moved.add(k)
                    break
    # a ring the moves leave not simple, or meeting another still, is given back as drawn
    # (it really crosses itself or overlaps: the mesh refuses it, and the others may mesh)
    for k in sorted(moved):
        if not shapely.LinearRing(out[k]).is_simple:
            out[k] = rings[k]
            moved.discard(k)
    while moved:
        after = [shapely.LinearRing(out[k]) for k in solid]
        x, y = shapely.STRtree(after).query(after, predicate="intersects")
        back = {solid[i] for i, j in zip(x.tolist(), y.tolist()) if i != j} & moved
        if not back:
            break
        for k in back:
            out[k] = rings[k]
        moved -= back
    return out if moved else rings
