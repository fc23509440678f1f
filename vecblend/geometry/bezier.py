"""Cubic Bézier segments on arrays: evaluation, de Casteljau splitting, sub-curves, and
adaptive sampling with provenance.

A segment is a ``(4, 2)`` array of control points; a chain of them ``(k, 4, 2)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..model import Contour
from .polygon import nearest_on_edges

__all__ = ["evaluate", "split", "subcurve", "subcurves", "flatness", "subdivisions", "Samples", "sample_contour", "arc_lengths"]


def evaluate(seg: NDArray[np.float64], t: NDArray[np.float64] | float) -> NDArray[np.float64]:
    """Points of one cubic at parameters ``t`` (Bernstein form)."""
    t = np.asarray(t, dtype=np.float64)[..., None]
    u = 1.0 - t
    return u**3 * seg[0] + 3 * u * u * t * seg[1] + 3 * u * t * t * seg[2] + t**3 * seg[3]


def split(seg: NDArray[np.float64], t: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """de Casteljau: the two halves of a cubic at ``t``; they meet exactly."""
    left, right = _split_many(np.asarray(seg, dtype=np.float64)[None], np.array([float(t)]))
    return left[0], right[0]


def subcurve(seg: NDArray[np.float64], t0: float, t1: float) -> NDArray[np.float64]:
    """The piece of a cubic between ``t0 <= t1``, as a cubic. Ends at 0 and 1 are the
    original end points exactly."""
    if t0 <= 0.0 and t1 >= 1.0:
        return seg.copy()
    if t1 <= t0:
        p = seg[0] if t0 <= 0 else seg[3] if t0 >= 1 else evaluate(seg, t0)
        return np.repeat(p[None], 4, axis=0)
    right = split(seg, t0)[1] if t0 > 0 else seg
    if t1 >= 1.0:
        return right
    piece = split(right, (t1 - t0) / (1.0 - t0))[0]
    return piece


def _split_many(seg: NDArray[np.float64], t: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """:func:`split` of cubics ``seg[k]`` at ``t[k]``, the same arithmetic for all at once."""
    t = t[:, None]
    p0, p1, p2, p3 = seg[:, 0], seg[:, 1], seg[:, 2], seg[:, 3]
    a = p0 + (p1 - p0) * t
    b = p1 + (p2 - p1) * t
    c = p2 + (p3 - p2) * t
    d = a + (b - a) * t
    e = b + (c - b) * t
    f = d + (e - d) * t
    return np.stack([p0, a, d, f], axis=1), np.stack([f, e, c, p3], axis=1)


def subcurves(seg: NDArray[np.float64], t0: NDArray[np.float64], t1: NDArray[np.float64]) -> NDArray[np.float64]:
    """:func:`subcurve` of cubics ``seg[k]`` between ``t0[k]`` and ``t1[k]``, for all at once
    (the same arithmetic, so the same pieces to the last bit)."""
    seg = np.asarray(seg, dtype=np.float64)
    t0 = np.asarray(t0, dtype=np.float64)
    t1 = np.asarray(t1, dtype=np.float64)
    out = seg.copy()
    point = t1 <= t0
    inner = t0 > 0.0
    if np.any(inner & ~point):
        k = np.flatnonzero(inner & ~point)
        out[k] = _split_many(seg[k], t0[k])[1]
    rest = ~point & (t1 < 1.0)
    if np.any(rest):
        k = np.flatnonzero(rest)
        out[k] = _split_many(out[k], (t1[k] - t0[k]) / (1.0 - t0[k]))[0]
    if np.any(point):
        k = np.flatnonzero(point)
        tk = t0[k]
        mid = _evaluate_many(seg[k], np.clip(tk, 0.0, 1.0))
        p = np.where((tk <= 0)[:, None], seg[k, 0], np.where((tk >= 1)[:, None], seg[k, 3], mid))
        out[k] = p[:, None, :]
    return out


def flatness(seg: NDArray[np.float64]) -> float:
    """Largest distance of the handles from the chord (a bound on the curve's distance)."""
    p0, p1, p2, p3 = seg
    d = p3 - p0
    L = float(np.hypot(*d))
    if L == 0.0:
        return float(max(np.hypot(*(p1 - p0)), np.hypot(*(p2 - p0))))
    cr = np.abs(d[0] * (np.array([p1[1], p2[1]]) - p0[1]) - d[1] * (np.array([p1[0], p2[0]]) - p0[0])) / L
    return float(cr.max())


@dataclass(frozen=True)
class Samples:
    """Points sampled on a contour, each knowing where it came from.

    ``segment[k]`` and ``t[k]`` locate sample k on the contour; every node of the contour is
    a sample with ``t == 0`` (and an open contour's end is ``(last segment, 1)``).
    ``is_node[k]`` marks those.
    """

    points: NDArray[np.float64]
    segment: NDArray[np.int64]
    t: NDArray[np.float64]
    is_node: NDArray[np.bool_]
    closed: bool

    def __len__(self) -> int:
        return len(self.points)


def subdivisions(segments: NDArray[np.float64], tol: float, most: int = 64) -> NDArray[np.int64]:
    """Per segment, how many equal parameter steps keep every chord within ``tol`` of the
    curve (Wang's formula: n = sqrt(3/4 · max |second difference| / tol)); lines need 1."""
    d2 = np.maximum(
        np.hypot(*(segments[:, 0] - 2 * segments[:, 1] + segments[:, 2]).T),
        np.hypot(*(segments[:, 1] - 2 * segments[:, 2] + segments[:, 3]).T),
    )
    n = np.ceil(np.sqrt(0.75 * d2 / tol))
    return np.clip(n, 1, most).astype(np.int64)


def sample_contour(c: Contour, tolerance: float | None = None) -> Samples:
    """Sample a contour for matching: every node, plus equal parameter steps on curved
    segments until each chord is within ``tolerance`` × the contour's size of the curve.

    >>> s = sample_contour(Contour.polygon([(0, 0), (1, 0), (1, 1)]))
    >>> s.segment.tolist(), s.t.tolist()
    ([0, 1, 2], [0.0, 0.0, 0.0])
    """
    tol_rel = config.SAMPLE_TOLERANCE if tolerance is None else tolerance
    if tol_rel <= 0:
        raise ValueError(f"tolerance must be positive, got {tol_rel!r}")
    x0, y0, x1, y1 = c.bounds()
    size = max(x1 - x0, y1 - y0)
    tol = tol_rel * size if size > 0 else 1.0
    seg = c.segments
    n = np.where(c.is_line, 1, subdivisions(seg, tol))
    segs = np.repeat(np.arange(len(seg)), n)
    starts = np.repeat(np.cumsum(n) - n, n)
    ts = (np.arange(len(segs)) - starts) / np.repeat(n, n)
    if not c.closed:
        segs = np.append(segs, len(seg) - 1)
        ts = np.append(ts, 1.0)
    pts = _evaluate_many(seg[segs], ts)
    return Samples(pts, segs.astype(np.int64), ts.astype(np.float64), ts == 0.0 if c.closed else (ts == 0.0) | (ts == 1.0), c.closed)


def straightened(segments: NDArray[np.float64], tol: float = 1e-9) -> NDArray[np.float64]:
    """The segments with every straight one written with its handles at the thirds of its
    chord: a cubic whose handles lie on its chord, in order, traces that line at an uneven
    speed (editors write lines so), and a blend pairs points by parameter, so the uneven
    speed bends the in-between. The same points, traced evenly; ``tol`` is relative to each
    chord's length. Returns the input itself when nothing changes."""
    p0, p1, p2, p3 = segments[:, 0], segments[:, 1], segments[:, 2], segments[:, 3]
    d = p3 - p0
    ln2 = (d * d).sum(axis=1)
    ok = ln2 > 0
    safe = np.where(ok, ln2, 1.0)
    s1 = ((p1 - p0) * d).sum(axis=1) / safe
    s2 = ((p2 - p0) * d).sum(axis=1) / safe
    off1 = np.abs((p1 - p0)[:, 0] * d[:, 1] - (p1 - p0)[:, 1] * d[:, 0]) / np.sqrt(safe)
    off2 = np.abs((p2 - p0)[:, 0] * d[:, 1] - (p2 - p0)[:, 1] * d[:, 0]) / np.sqrt(safe)
    line = ok & (off1 <= tol * np.sqrt(safe)) & (off2 <= tol * np.sqrt(safe)) & (s1 >= 0) & (s2 <= 1) & (s1 <= s2 + tol)
    thirds_1, thirds_2 = p0 + d / 3, p0 + 2 * d / 3
    line &= ~(np.all(np.abs(p1 - thirds_1) <= 1e-12 * (1 + np.abs(p1)), axis=1)
              & np.all(np.abs(p2 - thirds_2) <= 1e-12 * (1 + np.abs(p2)), axis=1))
    if not line.any():
        return segments
    out = segments.copy()
    out[line, 1] = thirds_1[line]
    out[line, 2] = thirds_2[line]
    return out


def with_places(c: Contour, s: Samples, points: NDArray[np.float64]) -> Samples:
    """``s`` (samples of ``c``) with the places of ``c`` nearest each of ``points`` added:
    the nodes of another contour laid over this one (an aligned partner), so that a
    correspondence can match each of them exactly. A place is found on the sampled polygon
    and its parameter interpolated between the two samples about it; places that fall on a
    sample already there add nothing."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    n = len(s)
    if n < 2 or not len(pts):
        return s
    nxt = np.arange(1, n + 1) % n if s.closed else np.minimum(np.arange(1, n + 1), n - 1)
    p0, p1 = s.points, s.points[nxt]
    k, f = nearest_on_edges(pts, p0, p1)
    dd = ((p1 - p0) ** 2).sum(axis=1)
    seg0, t0 = s.segment[k], s.t[k]
    seg1, t1 = s.segment[nxt[k]], s.t[nxt[k]]
    t1 = np.where((seg1 != seg0) | (t1 < t0), 1.0, t1)  # the next sample starts the next segment
    t = t0 + f * (t1 - t0)
    x0, y0, x1, y1 = c.bounds()
    eps = 1e-6 * max(x1 - x0, y1 - y0, 1e-300)
    new_seg = np.concatenate([s.segment, seg0])
    new_t = np.concatenate([s.t, t])
    keep = (t < 1.0) & (f * np.sqrt(dd[k]) > eps) & ((1.0 - f) * np.sqrt(dd[k]) > eps)
    keep = np.concatenate([np.ones(n, dtype=bool), keep])
    new_seg, new_t = new_seg[keep], new_t[keep]
    node = np.concatenate([s.is_node, np.zeros(len(pts), dtype=bool)])[keep]
    order = np.lexsort((new_t, new_seg))
    if not s.closed:  # the open end (last segment, t = 1) stays last
        order = np.concatenate([order[order != n - 1], [n - 1]])
    new_seg, new_t, node = new_seg[order], new_t[order], node[order]
    dup = np.concatenate([[False], (np.diff(new_seg) == 0) & (np.diff(new_t) <= 0)])
    new_seg, new_t, node = new_seg[~dup], new_t[~dup], node[~dup]
    return Samples(_evaluate_many(c.segments[new_seg], new_t), new_seg.astype(np.int64), new_t, node, s.closed)


def _evaluate_many(segs: NDArray[np.float64], t: NDArray[np.float64]) -> NDArray[np.float64]:
    """Point k of cubic ``segs[k]`` at ``t[k]``."""
    t = t[:, None]
    u = 1.0 - t
    return u**3 * segs[:, 0] + 3 * u * u * t * segs[:, 1] + 3 * u * t * t * segs[:, 2] + t**3 * segs[:, 3]


def arc_lengths(points: NDArray[np.float64], closed: bool) -> NDArray[np.float64]:
    """Cumulative polygon length at each vertex (starting at 0), and the total last."""
    q = np.concatenate([points[1:], points[:1]]) if closed else points[1:]
    base = points if closed else points[:-1]
    d = np.hypot(*(q - base).T)
    return np.concatenate([[0.0], np.cumsum(d)])
