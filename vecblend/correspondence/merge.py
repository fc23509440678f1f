"""Circle-projection structure merging: the 2D form of Kent, Carlson & Parent (1992).

Each contour is mapped onto the unit circle — by normalised arc length (default), or by the
angle around an interior point for star-shaped contours — the two circles are aligned by
the rotation that best matches them, and the two sets of breakpoints are merged: every
vertex of either contour gets a partner on the other at the same circle position.

Alignment: both contours are sampled at ``samples`` equal steps of the circle parameter
and the rotation minimising the mean squared distance between corresponding samples is
found over all ``samples`` offsets at once by FFT cross-correlation,
``Σ|a_k − b_{k+q}|² = Σ|a|² + Σ|b|² − 2·Re Σ a_k·conj(b_{k+q})``, O(K log K); the merge is
linear after that. Open contours are not rotated (ends map to ends).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..errors import CorrespondenceError
from ..geometry.bezier import arc_lengths
from .result import Correspondence

__all__ = ["circle_positions", "align_offset", "merge_order", "merge_correspond", "resample"]

MAPPINGS = ("arclength", "angle")


def circle_positions(
    points: NDArray[np.float64], closed: bool, mapping: str = "arclength", center: object = None
) -> NDArray[np.float64]:
    """Each vertex's position on the unit circle, as a fraction of a turn in [0, 1)."""
    if mapping not in MAPPINGS:
        raise ValueError(f"{mapping!r} is not a valid mapping, must be one of {', '.join(map(repr, MAPPINGS))}")
    if mapping == "arclength":
        s = arc_lengths(points, closed)
        total = s[-1]
        if total <= 0:
            raise CorrespondenceError("contour has zero length")
        return s[: len(points)] / total
    if not closed:
        raise CorrespondenceError("the angle mapping needs a closed contour")
    c = _area_centroid(points) if center is None else np.asarray(center, dtype=np.float64)
    ang = np.arctan2(points[:, 1] - c[1], points[:, 0] - c[0])
    step = np.angle(np.exp(1j * (np.roll(ang, -1) - ang)))  # the turn of each edge, seen from c
    total = step.sum()
    if abs(abs(total) - 2 * np.pi) > 1e-6 or np.any(step * np.sign(total) <= 0):
        raise CorrespondenceError(f"contour is not star-shaped from the point ({c[0]:g}, {c[1]:g})")
    return np.concatenate([[0.0], np.cumsum(step)[:-1]]) / total


def _area_centroid(p: NDArray[np.float64]) -> NDArray[np.float64]:
    x, y = p[:, 0], p[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cr = x * yn - xn * y
    a = cr.sum() / 2
    if abs(a) < 1e-300:
        return p.mean(axis=0)
    return np.array([((x + xn) * cr).sum() / (6 * a), ((y + yn) * cr).sum() / (6 * a)])


def resample(points: NDArray[np.float64], pos: NDArray[np.float64], closed: bool, k: int) -> NDArray[np.float64]:
    """Points at k equal steps of the circle parameter (linear between vertices)."""
    q = np.arange(k) / k
    if closed:
        xs = np.append(pos, 1.0)
        pts = np.vstack([points, points[:1]])
    else:
        xs = pos if pos[-1] == 1.0 else np.append(pos, 1.0)
        pts = points if len(xs) == len(points) else np.vstack([points, points[-1:]])
        q = np.linspace(0.0, 1.0, k)
    return np.column_stack([np.interp(q, xs, pts[:, 0]), np.interp(q, xs, pts[:, 1])])


def align_offset(sa: NDArray[np.float64], sb: NDArray[np.float64]) -> tuple[int, float]:
    """The offset q minimising mean |sa[k] − sb[(k + q) mod K]|², and that minimum."""
    a = sa[:, 0] + 1j * sa[:, 1]
    b = sb[:, 0] + 1j * sb[:, 1]
    k = len(a)
    corr = np.fft.ifft(np.conj(np.fft.fft(a)) * np.fft.fft(b))
    d = (np.sum(np.abs(a) ** 2) + np.sum(np.abs(b) ** 2) - 2 * corr.real) / k
    q = int(np.argmin(d))
    return q, float(max(0.0, d[q]))


def merge_order(u: NDArray[np.float64], v: NDArray[np.float64], closed: bool) -> NDArray[np.int64]:
    """The monotone vertex-pair path from merging positions ``u`` (A) and ``v`` (B, already
    aligned to A's circle). A vertex meets the B vertex at or before it; coincident
    positions make a diagonal step."""
    m, n = len(u), len(v)
    eps = 1e-12
    if closed:
        vv = np.mod(v, 1.0)
        # the B vertex at or cyclically before A's vertex 0
        j0 = int(np.argmax(np.where(vv <= eps, vv, vv - 1.0)))
        vrel = np.mod(vv - vv[j0], 1.0)
        vrel[vrel > 1.0 - eps] = 0.0
        order_b = (np.arange(n) + j0) % n
        bpos = np.append(vrel[order_b][1:], 1.0) + (vv[j0] if vv[j0] <= eps else vv[j0] - 1.0)
        arr = _walk(np.append(u[1:], 1.0), bpos, eps)[:-1]
        return np.column_stack([arr[:, 0] % m, (arr[:, 1] + j0) % n])
    return _walk(u[1:], v[1:], eps)


def _walk(apos: NDArray[np.float64], bpos: NDArray[np.float64], eps: float) -> NDArray[np.int64]:
    """Nodes of the path that advances A or B, whichever's next vertex comes first (both
    when they coincide), from (0, 0) until both lists are used up."""
    m, n = len(apos), len(bpos)
    i = j = 0
    nodes = [(0, 0)]
    while i < m or j < n:
        na = apos[i] if i < m else np.inf
        nb = bpos[j] if j < n else np.inf
        if abs(na - nb) <= eps:
            i, j = i + 1, j + 1
        elif na < nb:
            i += 1
        else:
            j += 1
        nodes.append((i, j))
    return np.array(nodes, dtype=np.int64)


def merge_correspond(
    a: NDArray[np.float64],
    b: NDArray[np.float64],
    *,
    closed: bool = True,
    pins: NDArray[np.int64] | None = None,
    samples: int = config.MERGE_SAMPLES,
    mapping: str = "arclength",
    center_a: object = None,
    center_b: object = None,
):
    """Correspondence by circle projection; see the module docstring."""
    if samples < 8:
        raise ValueError(f"samples must be at least 8, got {samples}")
    u = circle_positions(a, closed, mapping, center_a)
    v = circle_positions(b, closed, mapping, center_b)
    if pins is not None and len(pins):
        # pins fix the alignment: B's circle is warped piecewise linearly onto A's
        v = _warp_to_pins(u, v, pins, closed)
        sa = resample(a, u, closed, samples)
        sb = _resample_aligned(b, v, samples) if closed else resample(b, v, False, samples)
        cost = float(np.mean(np.sum((sa - sb) ** 2, axis=1)))
    elif closed:
        sa = resample(a, u, True, samples)
        sb = resample(b, v, True, samples)
        q, cost = align_offset(sa, sb)
        v = v - q / samples
    else:
        sa = resample(a, u, False, samples)
        sb = resample(b, v, False, samples)
        cost = float(np.mean(np.sum((sa - sb) ** 2, axis=1)))
    pairs = merge_order(u, v, closed)
    return Correspondence(pairs, cost, "merge", closed, positions=(u, np.mod(v, 1.0) if closed else v))


def _resample_aligned(b: NDArray[np.float64], v: NDArray[np.float64], k: int) -> NDArray[np.float64]:
    """B sampled at A's circle positions, given B's (unwrapped, increasing) aligned positions."""
    q = np.arange(k) / k
    vv = np.append(v, v[0] + 1.0)
    pts = np.vstack([b, b[:1]])
    qq = np.mod(q - vv[0], 1.0) + vv[0]
    return np.column_stack([np.interp(qq, vv, pts[:, 0]), np.interp(qq, vv, pts[:, 1])])


def _warp_to_pins(u: NDArray[np.float64], v: NDArray[np.float64], pins: NDArray[np.int64], closed: bool) -> NDArray[np.float64]:
    """B's positions warped piecewise linearly so that each pinned B vertex lands on its A
    vertex's position. Returns increasing positions (unwrapped for closed contours)."""
    pins = pins[np.argsort(pins[:, 0], kind="stable")]
    if closed:
        i0, j0 = pins[0]
        vr = np.mod(v - v[j0], 1.0)  # B positions relative to its first pin
        ur = np.mod(u[pins[:, 0]] - u[i0], 1.0)
        vp = np.mod(v[pins[:, 1]] - v[j0], 1.0)
        if np.any(np.diff(vp) <= 0):
            raise CorrespondenceError("the pins are not in the same cyclic order on both contours")
        xs = np.append(vp, 1.0)
        ys = np.append(ur, 1.0)
        return np.interp(vr, xs, ys) + u[i0]
    anchors_b = np.concatenate([[0.0], v[pins[:, 1]], [1.0]])
    anchors_a = np.concatenate([[0.0], u[pins[:, 0]], [1.0]])
    if np.any(np.diff(anchors_b) < 0) or np.any(np.diff(anchors_a) < 0):
        raise CorrespondenceError("the pins are not in the same order on both contours")
    return np.interp(v, anchors_b, anchors_a)
