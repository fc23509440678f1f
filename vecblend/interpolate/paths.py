"""Vertex paths between compatible contours.

``linear``: every control point moves on a straight line. Simple, exact at the ends, but
a rotating shape shrinks on the way (a square turned 45° passes through a smaller
octagon-ish square).

``intrinsic``: Sederberg, Gao, Wang & Mu, "2-D shape blending: an intrinsic solution to
the vertex path problem" (SIGGRAPH 1993). The polygon of on-curve nodes is described by
its edge lengths and the turning angles between edges; those are interpolated, the
polygon rebuilt from an anchor edge direction, and — for closed contours, which would
not close again — the edge lengths adjusted by the least-squares correction that closes
it, each edge weighted by how much its length changes (plus a floor, so a pure rotation
is not singular; eqs. 5–7 of the paper). The centroid follows a straight line. Curved
segments keep their handles in the frame of their own edge (the chord), so a rotating
curve rotates its handles too. Zero-length edges (collapses) have no frame: their
handles move linearly relative to the node.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..geometry.polygon import centroid

__all__ = ["linear", "intrinsic", "PATHS"]

PATHS = ("linear", "intrinsic")


def linear(sa: NDArray[np.float64], sb: NDArray[np.float64], t: float) -> NDArray[np.float64]:
    """Control points on straight lines. ``sa``, ``sb``: compatible (k, 4, 2) arrays."""
    if t == 0.0:
        return sa.copy()
    if t == 1.0:
        return sb.copy()
    return (1.0 - t) * sa + t * sb


def _wrap(a: NDArray[np.float64]) -> NDArray[np.float64]:
    return (a + np.pi) % (2 * np.pi) - np.pi


def intrinsic(sa: NDArray[np.float64], sb: NDArray[np.float64], t: float, closed: bool) -> NDArray[np.float64]:
    """Intrinsic interpolation of compatible (k, 4, 2) segment arrays."""
    if t == 0.0:
        return sa.copy()
    if t == 1.0:
        return sb.copy()
    na = np.vstack([sa[:, 0], sa[-1:, 3]]) if not closed else sa[:, 0]
    nb = np.vstack([sb[:, 0], sb[-1:, 3]]) if not closed else sb[:, 0]
    ea = sa[:, 3] - sa[:, 0]
    eb = sb[:, 3] - sb[:, 0]
    la = np.hypot(ea[:, 0], ea[:, 1])
    lb = np.hypot(eb[:, 0], eb[:, 1])
    scale = max(float(la.mean() + lb.mean()) * 0.5, 1e-300)
    tiny = 1e-9 * scale
    # edge directions; a zero edge borrows its partner's (or its neighbour's) direction
    aa = np.arctan2(ea[:, 1], ea[:, 0])
    ab = np.arctan2(eb[:, 1], eb[:, 0])
    za, zb = la <= tiny, lb <= tiny
    aa = np.where(za & ~zb, ab, aa)
    ab = np.where(zb & ~za, aa, ab)
    both = za & zb
    if both.all():
        return linear(sa, sb, t)
    # turning angles between consecutive edges, interpolated; the first edge's direction too
    da = np.diff(np.unwrap(aa))
    db = np.diff(np.unwrap(ab))
    turn = (1 - t) * _wrap(da) + t * _wrap(db)
    first = aa[0] + t * _wrap(ab[0] - aa[0])
    ang = first + np.concatenate([[0.0], np.cumsum(turn)])
    length = (1 - t) * la + t * lb
    u = np.column_stack([np.cos(ang), np.sin(ang)])
    if closed:
        # close the polygon: min Σ δ²/w subject to Σ (L + δ) u = 0
        w = np.abs(la - lb) + config.INTRINSIC_WEIGHT_FLOOR * scale
        gap = (length[:, None] * u).sum(axis=0)
        M = (u.T * w) @ u
        try:
            lam = np.linalg.solve(M, gap)
        except np.linalg.LinAlgError:
            lam = np.linalg.lstsq(M, gap, rcond=None)[0]
        length = length - w * (u @ lam)
    edges = length[:, None] * u
    nodes = np.vstack([[0.0, 0.0], np.cumsum(edges, axis=0)])
    # anchor: the node polygon's centroid moves on a straight line
    if closed:
        target = (1 - t) * centroid(na) + t * centroid(nb)
        nodes = nodes + (target - centroid(nodes[:-1]))
    else:
        target = (1 - t) * na.mean(axis=0) + t * nb.mean(axis=0)
        nodes = nodes + (target - nodes.mean(axis=0))
    out = np.empty_like(sa)
    out[:, 0] = nodes[:-1]
    out[:, 3] = nodes[1:]
    if closed:
        out[-1, 3] = out[0, 0]
    # handles in the frame of their chord: (along, across) / length
    for h in (1, 2):
        rel_a = sa[:, h] - sa[:, 0]
        rel_b = sb[:, h] - sb[:, 0]
        loc_a = _to_frame(rel_a, aa, la)
        loc_b = _to_frame(rel_b, ab, lb)
        loc = (1 - t) * loc_a + t * loc_b
        framed = _from_frame(loc, ang, length)
        plain = (1 - t) * rel_a + t * rel_b
        use_plain = (za | zb)[:, None] | (length[:, None] <= tiny)
        out[:, h] = out[:, 0] + np.where(use_plain, plain, framed)
    return out


def _to_frame(rel: NDArray[np.float64], ang: NDArray[np.float64], length: NDArray[np.float64]) -> NDArray[np.float64]:
    c, s = np.cos(ang), np.sin(ang)
    L = np.where(length > 0, length, 1.0)
    return np.column_stack([(rel[:, 0] * c + rel[:, 1] * s) / L, (-rel[:, 0] * s + rel[:, 1] * c) / L])


def _from_frame(loc: NDArray[np.float64], ang: NDArray[np.float64], length: NDArray[np.float64]) -> NDArray[np.float64]:
    c, s = np.cos(ang), np.sin(ang)
    x = loc[:, 0] * length
    y = loc[:, 1] * length
    return np.column_stack([x * c - y * s, x * s + y * c])
