"""Orientation tests that do not lie: a float filter with an exact fallback.

``orient(a, b, c)`` is the sign of the doubled signed area of triangle abc (+1: c lies
to the left of the line a→b, counterclockwise in x-right/y-up axes; 0: collinear). Most
answers are decided in floating point: the computed determinant is compared with a bound
on its rounding error (Shewchuk's "orient2d" filter, ε = 3.33e-16 · the permanent). The few
within that bound (near-collinear points: flattened straight runs, vertices on edges) are
recomputed exactly, in floating-point expansions (:mod:`._kernels`, numba) or, for
coordinates too large or small for those, in integers (every float is a rational), so the
sign is always the true sign for the coordinates given.

>>> import numpy as np
>>> a, b = np.array([[0.0, 0.0]]), np.array([[1.0, 0.0]])
>>> int(orient(a, b, np.array([[0.5, 1e-300]]))[0]), int(orient(a, b, np.array([[0.5, 0.0]]))[0])
(1, 0)
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["orient", "segments_cross", "box_pairs", "crosses_any", "point_on_segment"]


def orient(a: NDArray[np.float64], b: NDArray[np.float64], c: NDArray[np.float64]) -> NDArray[np.int8]:
    """Signs of orient2d for rows of ``(n, 2)`` arrays (broadcasting), exactly. Finite
    coordinates only (``ValueError`` otherwise)."""
    from ._kernels import orient_rows  # compiled (or loaded from numba's cache) on first use

    a, b, c = np.broadcast_arrays(np.asarray(a, np.float64), np.asarray(b, np.float64), np.asarray(c, np.float64))
    shape = a.shape[:-1]
    a, b, c = (np.ascontiguousarray(x).reshape(-1, 2) for x in (a, b, c))
    sign = np.empty(len(a), dtype=np.int8)
    if orient_rows(a, b, c, sign):
        for i in np.nonzero(sign == 2)[0]:
            row = tuple(map(float, (*a[i], *b[i], *c[i])))
            if not all(map(np.isfinite, row)):
                raise ValueError(f"orient: a coordinate is not finite: {row}")
            sign[i] = _exact_sign(*row)
    return sign.reshape(shape)


def _exact_sign(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> int:
    """The sign of orient2d in integers: each double is an integer over a power of two, so
    all six scaled by the largest denominator are integers exactly (Python's ints have no
    bound), and so is the determinant. (Fractions give the same, several times slower.)"""
    ratios = [v.as_integer_ratio() for v in (ax, ay, bx, by, cx, cy)]
    den = max(d for _, d in ratios)
    ix, iy, jx, jy, kx, ky = (n * (den // d) for n, d in ratios)
    d = (ix - kx) * (jy - ky) - (iy - ky) * (jx - kx)
    return (d > 0) - (d < 0)


def segments_cross(p: NDArray[np.float64], q: NDArray[np.float64], r: NDArray[np.float64],
                   s: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Whether segments pq and rs meet at a point inside both (a proper crossing), exactly;
    broadcasting over rows. Touching at an end or lying collinear is not a crossing here
    (:func:`point_on_segment` tells those)."""
    o1, o2 = orient(p, q, r), orient(p, q, s)
    o3, o4 = orient(r, s, p), orient(r, s, q)
    return (o1 * o2 < 0) & (o3 * o4 < 0)


#: past this many segment pairs, the pairs whose boxes meet are found with a spatial index
INDEXED_PAIRS = 16384
#: up to this many segment pairs, :func:`crosses_any` tries every pair in one compiled loop
#: (a box test, then exact signs: ~2 ns a pair whose boxes miss); past it, the spatial index
KERNEL_PAIRS = 4_000_000


def box_pairs(lo_a: NDArray[np.float64], hi_a: NDArray[np.float64], lo_b: NDArray[np.float64],
              hi_b: NDArray[np.float64]) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Every ``(i, j)`` whose boxes ``lo_a[i]..hi_a[i]`` and ``lo_b[j]..hi_b[j]`` meet (on
    their edges too): all pairs at once when there are few, else from shapely's STRtree
    over the second boxes (the same pairs, in another order)."""
    if len(lo_a) * len(lo_b) <= INDEXED_PAIRS:
        i, j = np.nonzero(np.all((lo_a[:, None] <= hi_b[None]) & (hi_a[:, None] >= lo_b[None]), axis=2))
        return i, j
    import shapely

    tree = shapely.STRtree(shapely.box(lo_b[:, 0], lo_b[:, 1], hi_b[:, 0], hi_b[:, 1]))
    i, j = tree.query(shapely.box(lo_a[:, 0], lo_a[:, 1], hi_a[:, 0], hi_a[:, 1]))
    return i.astype(np.intp), j.astype(np.intp)


def crosses_any(p: NDArray[np.float64], q: NDArray[np.float64], e0: NDArray[np.float64],
                e1: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Per segment ``p[i]q[i]``: whether it properly crosses any of the segments ``e0[j]e1[j]``
    (exactly, as :func:`segments_cross`), testing only the pairs whose boxes meet: in one
    compiled loop over all pairs (up to :data:`KERNEL_PAIRS`), else those :func:`box_pairs`
    finds."""
    from ._kernels import crosses_rows

    p, q, e0, e1 = (np.ascontiguousarray(x, np.float64).reshape(-1, 2) for x in (p, q, e0, e1))
    out = np.zeros(len(p), dtype=bool)
    if not len(p) or not len(e0):
        return out
    if len(p) * len(e0) <= KERNEL_PAIRS and not crosses_rows(p, q, e0, e1, out):
        return out
    out[:] = False
    i, j = box_pairs(np.minimum(p, q), np.maximum(p, q), np.minimum(e0, e1), np.maximum(e0, e1))
    if len(i):
        hit = segments_cross(p[i], q[i], e0[j], e1[j])
        out[i[hit]] = True
    return out


def point_on_segment(x: NDArray[np.float64], p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Whether point ``x`` lies on the closed segment pq (exactly; broadcasting)."""
    x, p, q = np.broadcast_arrays(np.asarray(x, np.float64), np.asarray(p, np.float64), np.asarray(q, np.float64))
    on_line = orient(p, q, x) == 0
    lo, hi = np.minimum(p, q), np.maximum(p, q)
    inside = np.all((x >= lo) & (x <= hi), axis=-1)
    return on_line & inside
