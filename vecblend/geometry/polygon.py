"""Polygon measures on arrays: flattening, signed area, centroid, winding numbers, and which
contours of a filled shape are outlines and which are holes.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..model import Contour

__all__ = ["flatten", "signed_area", "centroid", "winding_number", "contour_roles", "fit_affine"]


def flatten(c: Contour, per_segment: int = 8) -> NDArray[np.float64]:
    """Points along a contour: segment starts, and ``per_segment - 1`` more on each curve."""
    seg = c.segments
    n = np.where(c.is_line, 1, per_segment)
    idx = np.repeat(np.arange(len(seg)), n)
    t = (np.arange(len(idx)) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
    t = t[:, None]
    u = 1.0 - t
    s = seg[idx]
    pts = u**3 * s[:, 0] + 3 * u * u * t * s[:, 1] + 3 * u * t * t * s[:, 2] + t**3 * s[:, 3]
    return pts if c.closed else np.vstack([pts, seg[-1:, 3]])


def signed_area(p: NDArray[np.float64]) -> float:
    """Shoelace area; positive when the polygon turns counter-clockwise in y-up axes
    (clockwise on screen, where y points down)."""
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def centroid(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """Area centroid of a polygon (the vertex mean when the area vanishes)."""
    x, y = p[:, 0], p[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cr = x * yn - xn * y
    a = cr.sum() / 2
    if abs(a) <= 1e-12 * max(1.0, float(np.abs(p).max()) ** 2):
        return p.mean(axis=0)
    return np.array([((x + xn) * cr).sum() / (6 * a), ((y + yn) * cr).sum() / (6 * a)])


def winding_number(points: NDArray[np.float64], poly: NDArray[np.float64]) -> NDArray[np.int64]:
    """Winding number of each point about a closed polygon (crossing rule, vectorised)."""
    pts = np.atleast_2d(points)
    x0, y0 = poly[:, 0], poly[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    px = pts[:, 0:1]
    py = pts[:, 1:2]
    side = (x1 - x0) * (py - y0) - (px - x0) * (y1 - y0)
    up = (y0 <= py) & (y1 > py) & (side > 0)
    down = (y0 > py) & (y1 <= py) & (side < 0)
    return up.sum(axis=1) - down.sum(axis=1)


def contour_roles(contours: tuple[Contour, ...] | list[Contour], fill_rule: str) -> list[str]:
    """``"outer"``, ``"hole"`` or ``"open"`` for each contour of one filled shape.

    A closed contour is an outline when the region just inside it (on its left or right,
    whichever its orientation makes the inside) is filled under the shape's fill rule, and
    a hole when that region is empty.
    """
    polys = [flatten(c) for c in contours]
    roles = []
    for c, p in zip(contours, polys):
        if not c.closed or len(p) < 3 or abs(signed_area(p)) == 0:
            roles.append("open" if not c.closed else "outer")
            continue
        # a probe point just inside, near the middle of the longest edge
        e = np.roll(p, -1, axis=0) - p
        k = int(np.argmax(np.hypot(e[:, 0], e[:, 1])))
        mid = p[k] + 0.5 * e[k]
        normal = np.array([-e[k, 1], e[k, 0]]) / max(np.hypot(*e[k]), 1e-300)
        inward = normal if signed_area(p) > 0 else -normal
        size = float(np.ptp(p, axis=0).max())
        probe = mid + inward * 1e-4 * size
        w = sum(int(winding_number(probe, q)[0]) for q, cc in zip(polys, contours) if cc.closed and len(q) >= 3)
        filled = (w % 2 == 1) if fill_rule == "evenodd" else (w != 0)
        roles.append("outer" if filled else "hole")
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
