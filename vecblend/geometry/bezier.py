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

__all__ = ["evaluate", "split", "subcurve", "flatness", "Samples", "sample_contour", "arc_lengths"]


def evaluate(seg: NDArray[np.float64], t: NDArray[np.float64] | float) -> NDArray[np.float64]:
    """Points of one cubic at parameters ``t`` (Bernstein form)."""
    t = np.asarray(t, dtype=np.float64)[..., None]
    u = 1.0 - t
    return u**3 * seg[0] + 3 * u * u * t * seg[1] + 3 * u * t * t * seg[2] + t**3 * seg[3]


def split(seg: NDArray[np.float64], t: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """de Casteljau: the two halves of a cubic at ``t``; they meet exactly."""
    p0, p1, p2, p3 = seg
    a = p0 + (p1 - p0) * t
    b = p1 + (p2 - p1) * t
    c = p2 + (p3 - p2) * t
    d = a + (b - a) * t
    e = b + (c - b) * t
    f = d + (e - d) * t
    return np.array([p0, a, d, f]), np.array([f, e, c, p3])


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


def _sample_segment(seg: NDArray[np.float64], tol: float, max_depth: int) -> list[float]:
    """Interior parameters where the segment is split until each piece is flat."""
    out: list[float] = []

    def rec(piece: NDArray[np.float64], t0: float, t1: float, depth: int) -> None:
        if depth >= max_depth or flatness(piece) <= tol:
            return
        left, right = split(piece, 0.5)
        tm = 0.5 * (t0 + t1)
        rec(left, t0, tm, depth + 1)
        out.append(tm)
        rec(right, tm, t1, depth + 1)

    rec(seg, 0.0, 1.0, 0)
    return out


def sample_contour(c: Contour, tolerance: float | None = None, max_depth: int = 6) -> Samples:
    """Sample a contour for matching: every node, plus adaptive samples on curved segments
    until each piece is within ``tolerance`` × the contour's size of its chord.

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
    lines = c.is_line
    pts, segs, ts, nodes = [], [], [], []
    for k, seg in enumerate(c.segments):
        pts.append(seg[0])
        segs.append(k)
        ts.append(0.0)
        nodes.append(True)
        if not lines[k]:
            for t in _sample_segment(seg, tol, max_depth):
                pts.append(evaluate(seg, t))
                segs.append(k)
                ts.append(t)
                nodes.append(False)
    if not c.closed:
        pts.append(c.segments[-1, 3])
        segs.append(len(c) - 1)
        ts.append(1.0)
        nodes.append(True)
    return Samples(
        np.array(pts, dtype=np.float64).reshape(-1, 2),
        np.array(segs, dtype=np.int64),
        np.array(ts, dtype=np.float64),
        np.array(nodes, dtype=bool),
        c.closed,
    )


def arc_lengths(points: NDArray[np.float64], closed: bool) -> NDArray[np.float64]:
    """Cumulative polygon length at each vertex (starting at 0), and the total last."""
    q = np.roll(points, -1, axis=0) if closed else points[1:]
    base = points if closed else points[:-1]
    d = np.hypot(*(q - base).T)
    return np.concatenate([[0.0], np.cumsum(d)])
