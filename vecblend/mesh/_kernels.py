"""numba kernel of the compatible mesh: ear clipping of a weakly simple polygon.

Private: arrays in, a status code out; :mod:`.compatible` validates what it gets back
(every triangle counterclockwise under exact predicates, areas summing to the polygon's)
and raises. Compiled on first use and cached (``cache=True``): the morph path that never
builds a mesh never pays for it.
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["ear_clip"]


@numba.njit(cache=True, nogil=True)
def _orient(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> float:
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


@numba.njit(cache=True, nogil=True)
def ear_clip(x: np.ndarray, y: np.ndarray, out: np.ndarray) -> int:  # pragma: no cover - numba
    """Triangulate the counterclockwise polygon ``x, y`` (``n ≥ 3`` vertices; a vertex may
    repeat where the polygon is cut along a slit) into ``out`` (``(n - 2, 3)`` vertex
    indices, each triangle counterclockwise). An ear is a strictly convex corner whose
    triangle holds no other remaining vertex, on its boundary included, except copies of
    its own corners (the other side of a slit). Returns the triangle count, or ``-1`` when
    no ear is left (a polygon that is not simple)."""
    n = x.shape[0]
    prv = np.empty(n, np.int64)
    nxt = np.empty(n, np.int64)
    for i in range(n):
        prv[i] = i - 1 if i > 0 else n - 1
        nxt[i] = i + 1 if i < n - 1 else 0
    scale = 0.0
    for i in range(n):
        scale = max(scale, abs(x[i]), abs(y[i]))
    eps = 1e-14 * scale * scale
    remaining = n
    count = 0
    i = 0
    stall = 0
    while remaining > 3:
        a = prv[i]
        c = nxt[i]
        ax, ay, bx, by, cx, cy = x[a], y[a], x[i], y[i], x[c], y[c]
        ear = _orient(ax, ay, bx, by, cx, cy) > eps
        if ear:
            j = nxt[c]
            while j != a:
                px, py = x[j], y[j]
                corner = (px == ax and py == ay) or (px == bx and py == by) or (px == cx and py == cy)
                if not corner:
                    if (_orient(ax, ay, bx, by, px, py) >= -eps and _orient(bx, by, cx, cy, px, py) >= -eps
                            and _orient(cx, cy, ax, ay, px, py) >= -eps):
                        ear = False
                        break
                j = nxt[j]
        if ear:
            out[count, 0] = a
            out[count, 1] = i
            out[count, 2] = c
            count += 1
            nxt[a] = c
            prv[c] = a
            remaining -= 1
            i = a if remaining > 3 else c
            stall = 0
        else:
            i = c
            stall += 1
            if stall > remaining:
                return -1
    a = prv[i]
    c = nxt[i]
    if _orient(x[a], y[a], x[i], y[i], x[c], y[c]) <= eps:
        return -1
    out[count, 0] = a
    out[count, 1] = i
    out[count, 2] = c
    return count + 1
