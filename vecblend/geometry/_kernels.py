"""numba kernels of the geometry: :func:`vecblend.geometry.predicates.orient` and
``crosses_any`` (Shewchuk's float filter, and where it is unsure the determinant's exact
sign from floating-point expansions), and the every-point-against-every-edge loops of
:mod:`.polygon` (winding numbers, even-odd insideness, distances to edges), each the same
floating-point operations as the numpy expression it replaces.

The determinant (ax - cx)(by - cy) - (ay - cy)(bx - cx) multiplied out is six products of
coordinates (the cx·cy terms cancel). Each product is exactly the sum of two doubles
(Dekker's split: the rounded product and its rounding error), and a sum of doubles is kept
exactly as a non-overlapping expansion (Shewchuk's Grow-Expansion, built from Knuth's
Two-Sum); the sign of such an expansion is the sign of its largest non-zero component.
Both steps are exact only while no product overflows or loses its error term below the
normal range, so rows with a non-zero coordinate outside 2^-400..2^400 (or not finite) get
status 2 and are left to the wrapper's rational arithmetic.

Private: arrays in, results and a status out; the wrappers in :mod:`.predicates` and
:mod:`.polygon` broadcast, validate and finish the rows marked 2.
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["orient_rows", "crosses_rows", "winding_rows", "even_odd_rows", "edge_distance_rows"]

# Shewchuk's ccwerrboundA: (3 + 16ε)ε with ε = 2^-53
_BOUND = (3.0 + 16.0 * 2.0 ** -53) * 2.0 ** -53
_SPLITTER = 134217729.0  # 2^27 + 1
_TINY, _HUGE = 2.0 ** -400, 2.0 ** 400


@numba.njit(cache=True, nogil=True)
def _two_sum(a: float, b: float) -> tuple[float, float]:  # pragma: no cover
    x = a + b
    bv = x - a
    av = x - bv
    return x, (a - av) + (b - bv)


@numba.njit(cache=True, nogil=True)
def _two_product(a: float, b: float) -> tuple[float, float]:  # pragma: no cover
    x = a * b
    c = _SPLITTER * a
    ahi = c - (c - a)
    alo = a - ahi
    c = _SPLITTER * b
    bhi = c - (c - b)
    blo = b - bhi
    err = x - ahi * bhi
    err -= alo * bhi
    err -= ahi * blo
    return x, alo * blo - err


@numba.njit(cache=True, nogil=True)
def _in_range(v: float) -> bool:  # pragma: no cover
    a = abs(v)
    return v == 0.0 or (_TINY <= a <= _HUGE)


@numba.njit(cache=True, nogil=True)
def _grow(e: np.ndarray, m: int, v: float) -> int:  # pragma: no cover
    """Add ``v`` to the expansion ``e[:m]`` in place (Grow-Expansion); its new length."""
    q = v
    for k in range(m):
        q, h = _two_sum(q, e[k])
        e[k] = h
    e[m] = q
    return m + 1


@numba.njit(cache=True, nogil=True)
def _exact_sign(ax: float, ay: float, bx: float, by: float, cx: float, cy: float, e: np.ndarray) -> int:  # pragma: no cover
    m = 0
    for p, q, s in ((ax, by, 1.0), (ax, cy, -1.0), (cx, by, -1.0), (ay, bx, -1.0), (ay, cx, 1.0), (cy, bx, 1.0)):
        hi, lo = _two_product(p, q)
        m = _grow(e, m, s * lo)
        m = _grow(e, m, s * hi)
    for k in range(m - 1, -1, -1):
        if e[k] > 0.0:
            return 1
        if e[k] < 0.0:
            return -1
    return 0


@numba.njit(cache=True, nogil=True)
def _sign(ax: float, ay: float, bx: float, by: float, cx: float, cy: float, e: np.ndarray) -> int:  # pragma: no cover
    """One row of :func:`orient_rows`."""
    left = (ax - cx) * (by - cy)
    right = (ay - cy) * (bx - cx)
    det = left - right
    bound = _BOUND * (abs(left) + abs(right))
    if det > bound:
        return 1
    if -det > bound:
        return -1
    if _in_range(ax) and _in_range(ay) and _in_range(bx) and _in_range(by) and _in_range(cx) and _in_range(cy):
        return _exact_sign(ax, ay, bx, by, cx, cy, e)
    return 2


@numba.njit(cache=True, nogil=True)
def orient_rows(a: np.ndarray, b: np.ndarray, c: np.ndarray, out: np.ndarray) -> int:  # pragma: no cover
    """Signs of orient2d for rows of ``(n, 2)`` float64 arrays into ``out`` (int8: 1, 0,
    -1, or 2 where the row is left to the caller); returns how many rows got 2."""
    e = np.empty(12)
    left_over = 0
    for i in range(a.shape[0]):
        out[i] = _sign(a[i, 0], a[i, 1], b[i, 0], b[i, 1], c[i, 0], c[i, 1], e)
        if out[i] == 2:
            left_over += 1
    return left_over


@numba.njit(cache=True, nogil=True)
def crosses_rows(p: np.ndarray, q: np.ndarray, e0: np.ndarray, e1: np.ndarray, out: np.ndarray) -> int:  # pragma: no cover
    """Per segment ``p[i]q[i]``, whether it properly crosses a segment ``e0[j]e1[j]`` (the
    two segments' boxes meet, and each one's ends lie strictly on both sides of the other's
    line), into ``out``. Returns 0, or 1 when a sign was left to the caller (coordinates out
    of the expansions' range; ``out`` is then incomplete)."""
    e = np.empty(12)
    for i in range(p.shape[0]):
        px, py, qx, qy = p[i, 0], p[i, 1], q[i, 0], q[i, 1]
        lox, hix, loy, hiy = min(px, qx), max(px, qx), min(py, qy), max(py, qy)
        out[i] = False
        for j in range(e0.shape[0]):
            rx, ry, sx, sy = e0[j, 0], e0[j, 1], e1[j, 0], e1[j, 1]
            if (max(rx, sx) < lox or min(rx, sx) > hix or max(ry, sy) < loy or min(ry, sy) > hiy):
                continue
            o1 = _sign(px, py, qx, qy, rx, ry, e)
            o2 = _sign(px, py, qx, qy, sx, sy, e)
            if o1 == 2 or o2 == 2:
                return 1
            if o1 * o2 >= 0:
                continue
            o3 = _sign(rx, ry, sx, sy, px, py, e)
            o4 = _sign(rx, ry, sx, sy, qx, qy, e)
            if o3 == 2 or o4 == 2:
                return 1
            if o3 * o4 < 0:
                out[i] = True
                break
    return 0


@numba.njit(cache=True, nogil=True)
def winding_rows(px: np.ndarray, py: np.ndarray, x0: np.ndarray, y0: np.ndarray, x1: np.ndarray, y1: np.ndarray,
                 starts: np.ndarray, out: np.ndarray) -> int:  # pragma: no cover
    """Winding number of each point ``(px[i], py[i])`` about each closed polygon ``k``, whose
    edges are ``x0[e], y0[e] -> x1[e], y1[e]`` for ``starts[k] <= e < starts[k + 1]``, into
    ``out[i, k]`` (the crossing rule: an edge going up past the point's height with the
    point on its left counts +1, going down with it on its right -1). Returns 0."""
    for i in range(px.shape[0]):
        x, y = px[i], py[i]
        for k in range(starts.shape[0] - 1):
            w = 0
            for e in range(starts[k], starts[k + 1]):
                side = (x1[e] - x0[e]) * (y - y0[e]) - (x - x0[e]) * (y1[e] - y0[e])
                if y0[e] <= y:
                    if y1[e] > y and side > 0:
                        w += 1
                elif y1[e] <= y and side < 0:
                    w -= 1
            out[i, k] = w
    return 0


@numba.njit(cache=True, nogil=True)
def even_odd_rows(px: np.ndarray, py: np.ndarray, x0: np.ndarray, y0: np.ndarray, x1: np.ndarray, y1: np.ndarray,
                  out: np.ndarray) -> int:  # pragma: no cover
    """Whether each point ``(px[i], py[i])`` is inside the edges ``x0[e], y0[e] -> x1[e],
    y1[e]`` by the even-odd rule (the edges straddling its height whose crossing lies to its
    right, counted), into ``out``. Returns 0."""
    for i in range(px.shape[0]):
        x, y = px[i], py[i]
        inside = False
        for e in range(x0.shape[0]):
            if (y0[e] > y) != (y1[e] > y):
                if x0[e] + (y - y0[e]) * (x1[e] - x0[e]) / (y1[e] - y0[e]) > x:
                    inside = not inside
        out[i] = inside
    return 0


@numba.njit(cache=True, nogil=True)
def edge_distance_rows(px: np.ndarray, py: np.ndarray, x0: np.ndarray, y0: np.ndarray, x1: np.ndarray,
                       y1: np.ndarray, out: np.ndarray) -> int:  # pragma: no cover
    """Each point's distance to the nearest of the edges ``x0[e], y0[e] -> x1[e], y1[e]``,
    into ``out`` (infinite with no edge): to the nearer end where the point's projection
    falls outside the edge, else the perpendicular distance (GEOS's point-to-segment
    arithmetic, operation for operation, so that the index and this loop agree to the
    bit). Returns 0."""
    for i in range(px.shape[0]):
        x, y = px[i], py[i]
        best = np.inf
        for e in range(x0.shape[0]):
            ax, ay, bx, by = x0[e], y0[e], x1[e], y1[e]
            if ax == bx and ay == by:
                d = np.sqrt((x - ax) * (x - ax) + (y - ay) * (y - ay))
            else:
                len2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay)
                r = ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / len2
                if r <= 0.0:
                    d = np.sqrt((x - ax) * (x - ax) + (y - ay) * (y - ay))
                elif r >= 1.0:
                    d = np.sqrt((x - bx) * (x - bx) + (y - by) * (y - by))
                else:
                    d = abs(((ay - y) * (bx - ax) - (ax - x) * (by - ay)) / len2) * np.sqrt(len2)
            if d < best:
                best = d
        out[i] = best
    return 0
