"""Polygon measures on arrays: flattening, signed area, centroid, winding numbers, and which
contours of a filled shape are outlines and which are holes.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.typing import NDArray

from ..model import Contour

__all__ = ["flatten", "flatten_all", "signed_area", "centroid", "winding_number", "winding_numbers", "contour_roles",
           "fit_affine", "area_moments", "shifted_copy",
           "corner_bisector", "nearest_on_edges", "distance_to_edges", "even_points", "inside_even_odd"]


def flatten(c: Contour, per_segment: int = 8) -> NDArray[np.float64]:
    """Points along a contour: segment starts, and ``per_segment - 1`` more on each curve."""
    return flatten_all([c], per_segment)[0]


def flatten_all(contours: Sequence[Contour], per_segment: int = 8) -> list[NDArray[np.float64]]:
    """:func:`flatten` of many contours, evaluated together (one pass over all segments)."""
    if not contours:
        return []
    seg = contours[0].segments if len(contours) == 1 else np.concatenate([c.segments for c in contours])
    p0, p3 = seg[:, 0], seg[:, 3]
    third = np.abs(seg[:, 1] - (2 * p0 + p3) / 3) <= 1e-9 * (1 + np.abs(seg[:, 1]))
    third &= np.abs(seg[:, 2] - (p0 + 2 * p3) / 3) <= 1e-9 * (1 + np.abs(seg[:, 2]))
    line = third.all(axis=1)  # the handles at thirds of the chord: an exact line (Contour.is_line)
    n = np.where(line, 1, per_segment)
    idx = np.repeat(np.arange(len(seg)), n)
    t = (np.arange(len(idx)) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
    t = t[:, None]
    u = 1.0 - t
    s = seg[idx]
    pts = u**3 * s[:, 0] + 3 * u * u * t * s[:, 1] + 3 * u * t * t * s[:, 2] + t**3 * s[:, 3]
    ends = np.cumsum(n)[np.cumsum([len(c) for c in contours]) - 1]
    out = np.split(pts, ends[:-1])
    return [p if c.closed else np.vstack([p, c.segments[-1:, 3]]) for p, c in zip(out, contours)]


def signed_area(p: NDArray[np.float64]) -> float:
    """Shoelace area; positive when the polygon turns counter-clockwise in y-up axes
    (clockwise on screen, where y points down). Summed about the first vertex, so that a
    small polygon far from the origin keeps its area (products of large coordinates
    would cancel it away)."""
    if len(p) == 0:
        return 0.0
    x, y = p[:, 0] - p[0, 0], p[:, 1] - p[0, 1]
    return 0.5 * float(x[:-1] @ y[1:] + x[-1] * y[0] - (y[:-1] @ x[1:] + y[-1] * x[0]))


def centroid(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """Area centroid of a polygon (the vertex mean when the area vanishes)."""
    x, y = p[:, 0], p[:, 1]
    xn, yn = np.concatenate([x[1:], x[:1]]), np.concatenate([y[1:], y[:1]])
    cr = x * yn - xn * y
    a = cr.sum() / 2
    if abs(a) <= 1e-12 * max(1.0, float(np.abs(p).max()) ** 2):
        return p.mean(axis=0)
    return np.array([((x + xn) * cr).sum() / (6 * a), ((y + yn) * cr).sum() / (6 * a)])


def winding_number(points: NDArray[np.float64], poly: NDArray[np.float64]) -> NDArray[np.int64]:
    """Winding number of each point about a closed polygon (crossing rule, vectorised)."""
    return winding_numbers(points, [poly])[:, 0]


def winding_numbers(points: NDArray[np.float64], polys: Sequence[NDArray[np.float64]]) -> NDArray[np.int64]:
    """``(points, polygons)`` winding numbers of each point about each closed polygon (the
    crossing rule of :func:`winding_number`; a compiled loop over every point and edge)."""
    from ._kernels import winding_rows

    pts = np.atleast_2d(np.asarray(points, dtype=np.float64))
    out = np.zeros((len(pts), len(polys)), dtype=np.int64)
    if not polys or not len(pts):
        return out
    rings = [np.asarray(q, dtype=np.float64).reshape(-1, 2) for q in polys]
    p0 = np.concatenate(rings)
    p1 = np.concatenate([part for q in rings for part in (q[1:], q[:1])])
    starts = np.concatenate([[0], np.cumsum([len(q) for q in rings])]).astype(np.int64)
    winding_rows(*_columns(pts, p0, p1), starts, out)
    return out


def inside_even_odd(points: NDArray[np.float64], p0: NDArray[np.float64], p1: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Whether each of ``points`` (n, 2) is inside the edges ``p0[e] -> p1[e]`` (m, 2) by
    the even-odd rule (a compiled loop over every point and edge)."""
    from ._kernels import even_odd_rows

    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    out = np.zeros(len(pts), dtype=np.bool_)
    if len(pts) and len(p0):
        even_odd_rows(*_columns(pts, p0, p1), out)
    return out


_Columns = tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64],
                 NDArray[np.float64], NDArray[np.float64]]


def _columns(pts: NDArray[np.float64], p0: NDArray[np.float64], p1: NDArray[np.float64]) -> _Columns:
    """The points' and edges' coordinates as the six contiguous columns the kernels take."""
    p0, p1 = (np.asarray(x, dtype=np.float64).reshape(-1, 2) for x in (p0, p1))
    c = [np.ascontiguousarray(a[:, k]) for a in (pts, p0, p1) for k in (0, 1)]
    return c[0], c[1], c[2], c[3], c[4], c[5]


def contour_roles(contours: tuple[Contour, ...] | list[Contour], fill_rule: str,
                  polys: Sequence[NDArray[np.float64]] | None = None) -> list[str]:
    """``"outer"``, ``"hole"`` or ``"open"`` for each contour of one filled shape.

    A closed contour is an outline when the region just inside it (on its left or right,
    whichever its orientation makes the inside) is filled under the shape's fill rule, and
    a hole when that region is empty. ``polys``: the contours already flattened.
    """
    if polys is None:
        polys = flatten_all(contours)
    roles = []
    probes = []
    for c, p in zip(contours, polys):
        area = signed_area(p) if c.closed and len(p) >= 3 else 0.0
        if not c.closed or area == 0:
            roles.append("open" if not c.closed else "outer")
            continue
        # a probe point just inside, near the middle of the longest edge
        e = np.concatenate([p[1:], p[:1]]) - p
        k = int(np.argmax(np.hypot(e[:, 0], e[:, 1])))
        mid = p[k] + 0.5 * e[k]
        normal = np.array([-e[k, 1], e[k, 0]]) / max(np.hypot(*e[k]), 1e-300)
        inward = normal if area > 0 else -normal
        size = float(np.ptp(p, axis=0).max())
        probes.append(mid + inward * 1e-4 * size)
        roles.append("")
    if probes:
        rings = [q for q, cc in zip(polys, contours) if cc.closed and len(q) >= 3]
        w = winding_numbers(np.array(probes), rings).sum(axis=1).tolist()
        it = iter(w)
        for k, r in enumerate(roles):
            if r == "":
                wk = next(it)
                filled = (wk % 2 == 1) if fill_rule == "evenodd" else (wk != 0)
                roles[k] = "outer" if filled else "hole"
    return roles


def fit_affine(src: NDArray[np.float64], dst: NDArray[np.float64]) -> tuple[float, float, float, float, float, float]:
    """Least-squares affine ``(a, b, c, d, e, f)`` mapping src points onto dst points;
    a translation when fewer than three points are given or they are collinear."""
    src = np.asarray(src, float)
    dst = np.asarray(dst, float)
    t = dst.mean(axis=0) - src.mean(axis=0)
    if len(src) >= 3:
        X = np.column_stack([src, np.ones(len(src))])
        sol, _res, rank, _sv = np.linalg.lstsq(X, dst, rcond=None)
        if rank == 3:
            (a, b), (c, d), (e, f) = sol
            return (float(a), float(b), float(c), float(d), float(e), float(f))
    return (1.0, 0.0, 0.0, 1.0, float(t[0]), float(t[1]))


def area_moments(polys: Sequence[NDArray[np.float64]], signs: Sequence[float]) -> tuple[float, NDArray, NDArray]:
    """Total signed area, centroid and covariance of the region the polygons bound (each
    counted with its sign: outlines +1, holes -1), by Green's theorem."""
    polys = [p for p in polys if len(p) >= 3]
    signs = [sg for p, sg in zip(polys, signs) if len(p) >= 3]
    if not polys:
        return 0.0, np.zeros(2), np.zeros((2, 2))
    p = np.concatenate(polys)
    ends = np.cumsum([len(q) for q in polys])
    nxt = np.arange(1, len(p) + 1)
    nxt[ends - 1] = ends - np.array([len(q) for q in polys])  # each polygon closes on itself
    x, y = p[:, 0], p[:, 1]
    xn, yn = x[nxt], y[nxt]
    cr = x * yn - xn * y
    owner = np.repeat(np.arange(len(polys)), [len(q) for q in polys])
    raw = np.bincount(owner, cr, len(polys)) / 2
    f = np.asarray(signs, dtype=np.float64) * np.sign(raw)  # the sign the role gives, whatever the winding
    w = f[owner] * cr
    area = float(np.sum(f * raw))
    if area == 0:
        return 0.0, np.zeros(2), np.zeros((2, 2))
    c = np.array([((x + xn) * w).sum(), ((y + yn) * w).sum()]) / 6 / area
    sxx = ((x * x + x * xn + xn * xn) * w).sum() / 12
    syy = ((y * y + y * yn + yn * yn) * w).sum() / 12
    sxy = ((x * yn + 2 * x * y + 2 * xn * yn + xn * y) * w).sum() / 24
    return area, c, np.array([[sxx, sxy], [sxy, syy]]) / area - np.outer(c, c)


def shifted_copy(polys_a: Sequence[NDArray[np.float64]],
                 polys_b: Sequence[NDArray[np.float64]]) -> NDArray[np.float64] | None:
    """The shift ``(dx, dy)`` when ``polys_b`` are ``polys_a`` moved — as many polygons,
    each the same vertices from the same start, up to rounding (``1e-9`` of the largest
    coordinate and the shift) — else None. The parts of a drawing that stay as they are
    or only move, and clones of one symbol (``<use>``), pair so."""
    if len(polys_a) != len(polys_b) or not len(polys_a):
        return None
    if any(pa.shape != pb.shape or not len(pa) for pa, pb in zip(polys_a, polys_b)):
        return None
    shift = polys_b[0][0] - polys_a[0][0]
    # (rounding scales with the coordinates themselves: every polygon's, not the first's
    # extent, which is nought for a polygon of one repeated point)
    size = max(max(float(np.abs(pa).max()) for pa in polys_a), float(np.abs(shift).max()), 1e-300)
    for pa, pb in zip(polys_a, polys_b):
        if float(np.abs(pb - pa - shift).max()) > 1e-9 * size:
            return None
    return shift


def corner_bisector(ring: NDArray[np.float64], i: int) -> tuple[NDArray[np.float64], float, float] | None:
    """At vertex ``i`` of closed polygon ``ring``: the unit vector halving the angle between
    its two edges (perpendicular to them where they run straight on), and the two edges'
    lengths (to the previous vertex, to the next); None where an edge has no length."""
    o = ring[i]
    u, w = ring[i - 1] - o, ring[(i + 1) % len(ring)] - o
    lu, lw = float(np.hypot(*u)), float(np.hypot(*w))
    if lu <= 0 or lw <= 0:
        return None
    bis = u / lu + w / lw
    if not np.any(bis):
        bis = np.array([-u[1], u[0]]) / lu
    return bis / float(np.hypot(*bis)), lu, lw


def nearest_on_edges(points: NDArray[np.float64], p0: NDArray[np.float64],
                     p1: NDArray[np.float64]) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """For each of ``points`` (k, 2), the edge ``p0[e] -> p1[e]`` whose nearest point is
    nearest it, and how far along that edge (0 to 1) that point lies: every point against
    every edge at once."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    d = p1 - p0
    dd = np.maximum((d * d).sum(axis=1), 1e-300)
    f = np.clip(((pts[:, None, :] - p0[None]) * d[None]).sum(axis=2) / dd[None], 0.0, 1.0)
    k = np.argmin(((pts[:, None, :] - p0[None] - f[..., None] * d[None]) ** 2).sum(axis=2), axis=1)
    return k, f[np.arange(len(pts)), k]


#: up to this many point-edge pairs, :func:`distance_to_edges` measures every pair in one
#: compiled loop (~2 ns a pair); past it, the edges go in a spatial index
DISTANCE_PAIRS = 4_000_000


def distance_to_edges(points: NDArray[np.float64], p0: NDArray[np.float64],
                      p1: NDArray[np.float64]) -> NDArray[np.float64]:
    """For each of ``points`` (k, 2), its distance to the nearest of the edges ``p0[e] ->
    p1[e]`` (infinite with no edge): every pair in a compiled loop while there are few
    (:data:`DISTANCE_PAIRS`), else the edges in a spatial index (shapely's STRtree), so
    that many points against many edges cost about ``k log e``, not ``k e``."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    out = np.full(len(pts), np.inf)
    if not len(p0) or not len(pts):
        return out
    if len(pts) * len(p0) <= DISTANCE_PAIRS:
        from ._kernels import edge_distance_rows

        edge_distance_rows(*_columns(pts, p0, p1), out)
        return out
    import shapely

    tree = shapely.STRtree(shapely.linestrings(np.stack([p0, p1], axis=1)))
    (which, _), dist = tree.query_nearest(shapely.points(pts), return_distance=True, all_matches=False)
    out[which] = dist
    return out


def even_points(polys: Sequence[NDArray[np.float64]], closed: Sequence[bool], *, count: int | None = None,
                step: float | None = None) -> NDArray[np.float64]:
    """Points spaced evenly along the polygons (by arc length, each from its first vertex):
    ``step`` apart on each, or about ``count`` in all, shared by length (at least two a
    polygon). A polygon of no length gives its first vertex."""
    if (count is None) == (step is None):
        raise ValueError("give count or step")
    walks = []
    for p, c in zip(polys, closed):
        q = np.vstack([p, p[:1]]) if c else p
        seg = np.hypot(*np.diff(q, axis=0).T)
        walks.append((q, np.concatenate([[0.0], np.cumsum(seg)]), float(seg.sum())))
    total = sum(ln for _, _, ln in walks)
    if count is not None and total <= 0:
        return np.vstack(polys)
    out = []
    for q, cum, ln in walks:
        if count is None:
            ln = float(cum[-1])  # stepping runs to the end of the walk itself
        if ln <= 0:
            out.append(q[:1])
            continue
        if count is not None:
            at = np.linspace(0.0, ln, max(2, int(round(count * ln / total))), endpoint=False)
        else:
            at = np.arange(0.0, ln, step)
        out.append(np.column_stack([np.interp(at, cum, q[:, 0]), np.interp(at, cum, q[:, 1])]))
    return np.vstack(out)
