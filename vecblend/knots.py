"""Knots: where a drawing's outlines cross in a way that changes what is filled, and a
continuous-time test that the straight-line path between two sets of polygons never
makes one.

A *knot* (as ``../shared/tools/blend_quality.py`` counts them, and as a designer sees
them) is a contour that crosses itself, or two contours of one shape that cross where that
changes the picture: always under ``evenodd``, and under ``nonzero`` when they wind
opposite ways (a hole leaving its outline). Two outlines winding the same way only unite
where they overlap, and separate shapes may overlap freely.

:func:`linear_contacts` decides, without sampling frames, whether polygons moving on
straight lines (``(1 - t)·A + t·B``, every vertex) ever touch in between: a knot can only
appear when some vertex meets some edge, and vertex ``p(t)`` is on the line of edge
``q(t)r(t)`` exactly when ``cross(r - q, p - q)``, a quadratic in t, vanishes. Its roots in
(0, 1) are checked for the vertex lying within the edge then. The test is conservative: a
grazing touch counts, so "no contact" proves the path clean for those polygons.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import shapely
from numpy.typing import NDArray

from .geometry.polygon import flatten, signed_area
from .model import Drawing, apply_affine

__all__ = ["Knot", "knots", "ring_knots", "linear_contacts", "relevant_pairs"]


@dataclass(frozen=True)
class Knot:
    """One crossing: in ``shape`` (its index in the drawing), between contours ``contours``
    (the same index twice for a contour crossing itself), at ``point`` (drawing
    coordinates, the shape's transform applied)."""

    shape: int
    contours: tuple[int, int]
    point: tuple[float, float]


def relevant_pairs(windings: Sequence[float], fill_rule: str) -> NDArray[np.bool_]:
    """``(n, n)``: whether contours i and j crossing changes the fill (the diagonal: always)."""
    w = np.sign(np.asarray(windings, dtype=np.float64))
    rel = np.ones((len(w), len(w)), dtype=bool) if fill_rule == "evenodd" else (w[:, None] != w[None, :])
    np.fill_diagonal(rel, True)
    return rel


def ring_knots(rings: Sequence[NDArray[np.float64]], fill_rule: str = "nonzero") -> list[tuple[int, int, tuple[float, float]]]:
    """Knots among closed polygons: ``(i, j, point)`` per crossing of two edges (not
    neighbours on one ring) that meet in a point inside both or overlap along a stretch,
    kept when contours i and j crossing changes the fill (:func:`relevant_pairs`)."""
    index = [k for k, r in enumerate(rings) if len(r) >= 2]
    rings = [_distinct(np.asarray(rings[k], np.float64)) for k in index]
    if not rings:
        return []
    rel = relevant_pairs([signed_area(r) for r in rings], fill_rule)
    owner = np.concatenate([np.full(len(r), k) for k, r in enumerate(rings)])
    local = np.concatenate([np.arange(len(r)) for r in rings])
    size = np.concatenate([np.full(len(r), len(r)) for r in rings])
    p = np.vstack(rings)
    q = np.vstack([np.roll(r, -1, axis=0) for r in rings])
    idx = np.nonzero(np.any(p != q, axis=1))[0]  # a one-point ring has no edge
    segs = shapely.linestrings(np.stack([p[idx], q[idx]], axis=1))
    tree = shapely.STRtree(segs)
    a, b = tree.query(segs, predicate="intersects")
    a, b = idx[a], idx[b]
    sel = a < b
    a, b = a[sel], b[sel]
    same = owner[a] == owner[b]
    gap = np.abs(local[a] - local[b])
    neighbours = same & ((gap == 1) | (gap == size[a] - 1))
    a, b = a[~neighbours], b[~neighbours]
    rel_ab = rel[owner[a], owner[b]]
    a, b = a[rel_ab], b[rel_ab]
    if not len(a):
        return []
    at = np.full(len(p), -1, dtype=np.intp)  # edge -> its segment in the tree
    at[idx] = np.arange(len(idx))
    pts = shapely.intersection(segs[at[a]], segs[at[b]])
    out = []
    for i, j, g in zip(owner[a].tolist(), owner[b].tolist(), pts):
        c = g.centroid if not g.is_empty else None
        out.append((index[i], index[j], (float(c.x), float(c.y)) if c is not None else (float("nan"), float("nan"))))
    return out


def _distinct(ring: NDArray[np.float64]) -> NDArray[np.float64]:
    """``ring`` without vertices that repeat the one before (cyclically), to rounding (a
    node computed from two segments differs in its last bits)."""
    step = np.hypot(*(ring - np.roll(ring, 1, axis=0)).T)
    keep = step > 1e-12 * max(float(np.abs(ring).max()), 1e-300)
    return ring[keep] if keep.any() else ring[:1]


def knots(drawing: Drawing, per_segment: int = 16) -> list[Knot]:
    """Every knot of ``drawing``: per shape, contours that cross themselves and crossings
    between its contours that change what is filled (each curve flattened into
    ``per_segment`` pieces). Open contours (strokes) are left out.

    >>> from vecblend import parse_svg
    >>> bow = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">'
    ...                 '<path d="M0 0L10 10L10 0L0 10Z"/></svg>')
    >>> [(k.contours, k.point) for k in knots(bow)]
    [((0, 0), (5.0, 5.0))]
    """
    out = []
    for k, shape in enumerate(drawing.shapes):
        closed = [(c, i) for i, c in enumerate(shape.contours) if c.closed]
        rings = [apply_affine(shape.transform, flatten(c, per_segment)) for c, _ in closed]
        for i, j, pt in ring_knots(rings, shape.paint.fill_rule):
            out.append(Knot(k, (closed[i][1], closed[j][1]), pt))
    return out


def _cross(x: NDArray[np.float64], y: NDArray[np.float64]) -> NDArray[np.float64]:
    return x[:, 0] * y[:, 1] - x[:, 1] * y[:, 0]


def linear_contacts(rings_a: Sequence[NDArray[np.float64]], rings_b: Sequence[NDArray[np.float64]],
                    fill_rule: str = "nonzero", chunk: int = 256, first: bool = False
                    ) -> list[tuple[float, int, int, int, int]]:
    """Contacts of closed polygons moving on straight lines from ``rings_a[i]`` to
    ``rings_b[i]`` (the same vertex count each) at some t in (0, 1): ``(t, ring, vertex,
    ring, edge)`` per vertex meeting an edge (edge e joins vertices e and e + 1), only for
    contour pairs whose crossing changes the fill on both sides (a pair winding the same
    way at one end and not at the other counts as touching). Empty: the straight-line
    path has no knot the ends do not have. ``first``: the contacts of the first vertices
    (``chunk`` at a time) that have any, not necessarily the earliest — enough to tell
    whether there is one."""
    ra = [np.asarray(r, np.float64) for r in rings_a]
    rb = [np.asarray(r, np.float64) for r in rings_b]
    wa = [signed_area(r) for r in ra]
    wb = [signed_area(r) for r in rb]
    rel = relevant_pairs(wa, fill_rule) | relevant_pairs(wb, fill_rule)
    owner = np.concatenate([np.full(len(r), k) for k, r in enumerate(ra)])
    local = np.concatenate([np.arange(len(r)) for r in ra])
    size = np.concatenate([np.full(len(r), len(r)) for r in ra])
    p0, p1 = np.vstack(ra), np.vstack(rb)
    # in units of the motion's box from its corner: the times of contact do not change, and
    # the quadratics' coefficients (coordinates to the fourth power) cannot overflow
    both = np.vstack([p0, p1])
    corner = both.min(axis=0)
    extent = float(np.ptp(both, axis=0).max())
    if not extent > 0 or not np.isfinite(extent):
        extent = 1.0
    p0, p1 = (p0 - corner) / extent, (p1 - corner) / extent
    q0, q1 = p0, p1
    r0 = (np.vstack([np.roll(r, -1, axis=0) for r in ra]) - corner) / extent
    r1 = (np.vstack([np.roll(r, -1, axis=0) for r in rb]) - corner) / extent
    eps = 1e-12  # the box is 1 across
    # swept boxes: a vertex can only meet an edge whose box over the motion meets its own
    elo = np.minimum.reduce([q0, q1, r0, r1])
    ehi = np.maximum.reduce([q0, q1, r0, r1])
    vlo, vhi = np.minimum(p0, p1), np.maximum(p0, p1)
    out: list[tuple[float, int, int, int, int]] = []
    n = len(p0)
    for v0 in range(0, n, chunk):
        v = np.arange(v0, min(n, v0 + chunk))
        near = np.all((vlo[v, None] <= ehi[None] + 1e-9) & (vhi[v, None] >= elo[None] - 1e-9), axis=2)
        vi, ei = np.nonzero(near)
        vi = v[vi]
        same = owner[vi] == owner[ei]
        own = same & ((local[vi] == local[ei]) | (local[vi] == (local[ei] + 1) % size[ei]))
        ok = ~own & rel[owner[vi], owner[ei]]
        vi, ei = vi[ok], ei[ok]
        if not len(vi):
            continue
        e0, de = r0[ei] - q0[ei], (r1[ei] - q1[ei]) - (r0[ei] - q0[ei])
        w0, dw = p0[vi] - q0[ei], (p1[vi] - q1[ei]) - (p0[vi] - q0[ei])

        c0 = _cross(e0, w0)
        c1 = _cross(e0, dw) + _cross(de, w0)
        c2 = _cross(de, dw)
        roots = []
        flat = np.abs(c2) <= eps
        lin = flat & (np.abs(c1) > eps)
        with np.errstate(divide="ignore", invalid="ignore"):
            roots.append(np.where(lin, -c0 / c1, np.nan))
            disc = c1 * c1 - 4 * c2 * c0
            sq = np.sqrt(np.maximum(disc, 0.0))
            quad = ~flat & (disc >= -eps * eps)
            roots.append(np.where(quad, (-c1 - sq) / (2 * c2), np.nan))
            roots.append(np.where(quad, (-c1 + sq) / (2 * c2), np.nan))
        # identically collinear all along: touching if the vertex is within the edge midway
        always = flat & (np.abs(c1) <= eps) & (np.abs(c0) <= eps)
        roots.append(np.where(always, 0.5, np.nan))
        for t in roots:
            t = np.where((t > 1e-9) & (t < 1 - 1e-9), t, np.nan)
            hit = ~np.isnan(t)
            if not hit.any():
                continue
            th = t[hit]
            e = e0[hit] + th[:, None] * de[hit]
            w = w0[hit] + th[:, None] * dw[hit]
            ee = (e * e).sum(axis=1)
            s = np.where(ee > 0, (e * w).sum(axis=1) / np.where(ee > 0, ee, 1.0), np.hypot(w[:, 0], w[:, 1]) <= 1e-9)
            inside = (s >= -1e-9) & (s <= 1 + 1e-9)
            for tt, a_, b_ in zip(th[inside].tolist(), vi[hit][inside].tolist(), ei[hit][inside].tolist()):
                out.append((tt, int(owner[a_]), int(local[a_]), int(owner[b_]), int(local[b_])))
        if first and out:
            break
    out.sort()
    return out
