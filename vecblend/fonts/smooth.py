"""Smooth stays smooth: where the compatible masters cut a glyph's segments, choose the
cuts so that a node smooth in both masters stays smooth at every blend.

At a node whose in- and out-handles are collinear in both masters, a linear blend keeps
them collinear only when the handles' length ratio agrees in both (otherwise the blended
node is a corner: ``varLib.interpolatable``'s ``kink``). The ratio cannot change at a node
whose adjacent segments are the masters' own, without changing the outline. But making
masters compatible cuts segments (a master with fewer nodes gets new ones), and a cut is
free: cutting an original segment (a cubic) at parameters ``σ₁ < σ₂ < ...`` gives pieces
that trace it exactly, whatever the parameters, and at the cut between pieces ``i`` and
``i+1`` the handle ratio is their parameter lengths' ratio ``g[i] / g[i+1]``. A cut falls
on one master's segment while the other master has a node of its own there, so each run
of pieces takes the other master's ratios at its cuts, and its parameter lengths follow in
closed form. The outlines do not move; only where along them the cuts fall. (Nodes that
are the masters' own on both sides keep what the designers gave them.)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..geometry.bezier import subcurves
from ..model import Contour, Drawing, Shape

__all__ = ["SMOOTH_SINE", "keep_smooth", "kinks"]

# a node is smooth when the sine of the angle between its handles is at most this
# (varLib.interpolatable considers nodes up to 0.1 and reports the visible ones)
SMOOTH_SINE = 0.1


@dataclass
class _Run:
    """Consecutive compatible segments ``start .. start+len(gaps)-1`` of one master that
    are pieces of one original segment ``original``, with their parameter lengths."""

    start: int
    original: NDArray[np.float64]
    gaps: NDArray[np.float64]


def _handles(seg: NDArray[np.float64], j: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    p = seg[j, 0]
    return p - seg[j - 1, 2], seg[j, 1] - p


def _smooth(seg: NDArray[np.float64], j: int) -> bool:
    a, b = _handles(seg, j)
    la, lb = float(np.hypot(*a)), float(np.hypot(*b))
    if la == 0.0 or lb == 0.0:
        return False
    return abs(float(a[0] * b[1] - a[1] * b[0])) <= SMOOTH_SINE * la * lb and float(a @ b) > 0.0


def _log_ratio(seg: NDArray[np.float64], j: int) -> float:
    a, b = _handles(seg, j)
    return float(np.log(np.hypot(*a)) - np.log(np.hypot(*b)))


def _runs(c: Contour, original: dict[tuple[float, float], list[NDArray[np.float64]]]) -> list[_Run] | None:
    """The runs of pieces of ``c`` (a closed compatible contour), or ``None`` when its
    nodes cannot all be traced to the original segments they cut."""
    seg = c.segments
    n = len(seg)
    starts = [j for j in range(n) if (float(seg[j, 0, 0]), float(seg[j, 0, 1])) in original]
    if not starts:
        return None
    runs = []
    for k, j0 in enumerate(starts):
        j1 = starts[(k + 1) % len(starts)] if len(starts) > 1 else j0 + n
        m = (j1 - j0) % n or n
        end = seg[(j0 + m - 1) % n, 3]
        cands = [o for o in original[float(seg[j0, 0, 0]), float(seg[j0, 0, 1])] if np.array_equal(o[3], end)]
        if m == 1 and not cands and np.all(seg[j0] == seg[j0, 0]):
            cands = [seg[j0]]  # a node of the other master met by a point here: nothing to cut
        if len(cands) != 1:
            return None
        if m == 1:
            runs.append(_Run(j0, cands[0], np.ones(1)))
            continue
        # the pieces' parameter lengths from the ratios at the cuts (exact for exact cuts)
        idx = [(j0 + i) % n for i in range(m)]
        logs = np.zeros(m)
        for i in range(1, m):
            if not _smooth(seg, idx[i]):
                return None  # a cut that is not smooth is not a cut of one curve
            logs[i] = logs[i - 1] - _log_ratio(seg, idx[i])
        g = np.exp(logs - logs.max())
        g /= g.sum()
        edges = np.concatenate([[0.0], np.cumsum(g)])
        pieces = subcurves(np.repeat(cands[0][None], m, axis=0), edges[:-1], np.minimum(edges[1:], 1.0))
        scale = max(float(np.ptp(cands[0], axis=0).max()), 1.0)
        if np.abs(pieces - seg[idx]).max() > 1e-6 * scale:
            return None  # not cuts of this segment (e.g. a contour grown from a point)
        runs.append(_Run(j0, cands[0], g))
    return runs


def _original_segments(d: Drawing) -> dict[tuple[float, float], list[NDArray[np.float64]]]:
    out: dict[tuple[float, float], list[NDArray[np.float64]]] = {}
    for s in d.shapes:
        for c in s.contours:
            for seg in c.segments:  # either way round: the morph may have turned a contour
                out.setdefault((float(seg[0, 0]), float(seg[0, 1])), []).append(seg)
                out.setdefault((float(seg[3, 0]), float(seg[3, 1])), []).append(seg[::-1])
    return out


def _recut(c: Contour, runs: list[_Run], other: NDArray[np.float64]) -> Contour:
    """``c`` with each run's cuts moved so that the handle ratio at every cut node where
    ``other`` (the other master's compatible segments) is smooth equals the other's; at a
    cut where the other is not smooth the current ratio stays. Gaps follow in closed form:
    at the cut between pieces ``i`` and ``i+1`` the ratio is ``g[i] / g[i+1]``."""
    seg = c.segments.copy()
    n = len(seg)
    for run in runs:
        m = len(run.gaps)
        if m == 1:
            continue
        logs = np.zeros(m)
        for i in range(1, m):
            j = (run.start + i) % n
            target = _log_ratio(other, j) if _smooth(other, j) else float(np.log(run.gaps[i - 1] / run.gaps[i]))
            logs[i] = logs[i - 1] - target
        g = np.exp(logs - logs.max())
        g /= g.sum()
        if np.array_equal(g, run.gaps):
            continue
        edges = np.concatenate([[0.0], np.cumsum(g)])
        edges[-1] = 1.0
        pieces = subcurves(np.repeat(run.original[None], m, axis=0), edges[:-1], edges[1:])
        # the pieces meet exactly, and end where the original segment does
        pieces[1:, 0] = pieces[:-1, 3]
        pieces[0, 0], pieces[-1, 3] = run.original[0], run.original[3]
        for i in range(m):
            seg[(run.start + i) % n] = pieces[i]
    return Contour(seg, c.closed)


def _pair(ca: Contour, cb: Contour, oa: dict, ob: dict) -> tuple[Contour, Contour]:
    n = len(ca.segments)
    if not (ca.closed and cb.closed) or n < 2 or len(cb.segments) != n:
        return ca, cb
    runs_a, runs_b = _runs(ca, oa), _runs(cb, ob)
    # a cut is on one side only (the other side's node is its own there), so each side's
    # cuts follow the other side's ratios as they are
    if runs_a is not None:
        ca = _recut(ca, runs_a, cb.segments)
    if runs_b is not None:
        cb = _recut(cb, runs_b, ca.segments)
    return ca, cb


def keep_smooth(a: Drawing, b: Drawing, original_a: Drawing, original_b: Drawing) -> tuple[Drawing, Drawing]:
    """Compatible masters ``a`` and ``b`` (from ``original_a`` and ``original_b``) with
    their cuts moved along the outlines so that nodes smooth in both masters have the same
    handle ratio in both wherever a cut can make it so. The outlines are unchanged."""
    oa, ob = _original_segments(original_a), _original_segments(original_b)
    shapes_a, shapes_b = [], []
    for sa, sb in zip(a.shapes, b.shapes):
        pairs = [_pair(x, y, oa, ob) for x, y in zip(sa.contours, sb.contours)]
        shapes_a.append(Shape(tuple(p[0] for p in pairs), sa.paint, sa.transform, sa.groups, sa.id))
        shapes_b.append(Shape(tuple(p[1] for p in pairs), sb.paint, sb.transform, sb.groups, sb.id))
    return a.replace(shapes=tuple(shapes_a)), b.replace(shapes=tuple(shapes_b))


def kinks(a: Drawing, b: Drawing, tolerance: float = 0.05) -> list[tuple[int, int]]:
    """(contour, node) of compatible masters where a node smooth in both has handle
    ratios (in over in plus out) differing by more than ``tolerance``: a corner in the
    blend unless both masters' handles point the same way."""
    out = []
    k = 0
    for sa, sb in zip(a.shapes, b.shapes):
        for ca, cb in zip(sa.contours, sb.contours):
            for j in range(len(ca.segments)):
                if ca.closed and _smooth(ca.segments, j) and _smooth(cb.segments, j):
                    ra = 1 / (1 + np.exp(-_log_ratio(ca.segments, j)))
                    rb = 1 / (1 + np.exp(-_log_ratio(cb.segments, j)))
                    if abs(ra - rb) > tolerance:
                        out.append((k, j))
            k += 1
    return out
