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
closed form. The outlines do not move; only where along them the cuts fall.

A node both masters drew, paired as drawn, keeps the ratios the designers gave it, and no
cut can change them. With ``unpair``, such a node whose ratios differ is met by a cut
beside its partner instead (:func:`_unpair`: one node more in each master), and then all
cuts of both masters are placed together by least squares (:func:`_solve`; the log ratios
are linear in the pieces' log parameter lengths).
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
# how strongly the least-squares cuts stay where they were (against the ratios agreeing)
_STAY = 1e-3


@dataclass
class _Run:
    """Consecutive compatible segments ``start .. start+len(gaps)-1`` of one master that
    are pieces of one original segment ``original``, with their parameter lengths."""

    start: int
    original: NDArray[np.float64]
    gaps: NDArray[np.float64]


def _nodes(seg: NDArray[np.float64]) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
    """Per node of a closed contour's segments: whether it is smooth (its handles collinear
    within :data:`SMOOTH_SINE` and pointing away from each other), and the log of its
    in-handle's length over its out-handle's."""
    a = seg[:, 0] - np.roll(seg[:, 2], 1, axis=0)
    b = seg[:, 1] - seg[:, 0]
    la, lb = np.hypot(a[:, 0], a[:, 1]), np.hypot(b[:, 0], b[:, 1])
    cross = np.abs(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])
    smooth = (la > 0) & (lb > 0) & (cross <= SMOOTH_SINE * la * lb) & (np.einsum("ij,ij->i", a, b) > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return smooth, np.log(la) - np.log(lb)


def _share(log_ratio: NDArray[np.float64] | float) -> NDArray[np.float64]:
    """A node's in-handle length over both handles' (from the log of in over out)."""
    with np.errstate(over="ignore"):  # a handle of next to no length: a share of 0 or 1
        return 1 / (1 + np.exp(-np.asarray(log_ratio)))


def _gaps(log_ratios: NDArray[np.float64]) -> NDArray[np.float64]:
    """A run's parameter lengths (summing to one) from the log handle ratios at its
    cuts: at the cut between pieces ``i`` and ``i+1`` the ratio is ``g[i] / g[i+1]``."""
    logs = -np.concatenate([[0.0], np.cumsum(log_ratios)])
    g = np.exp(logs - logs.max())
    return g / g.sum()


def _runs(c: Contour, original: dict[tuple[float, float], list[NDArray[np.float64]]]) -> list[_Run] | None:
    """The runs of pieces of ``c`` (a closed compatible contour), or ``None`` when its
    nodes cannot all be traced to the original segments they cut."""
    seg = c.segments
    n = len(seg)
    smooth, log_ratio = _nodes(seg)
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
        cuts = (j0 + np.arange(1, m)) % n
        if not smooth[cuts].all():
            return None  # a cut that is not smooth is not a cut of one curve
        runs.append(_Run(j0, cands[0], _gaps(log_ratio[cuts])))
    # the pieces must be cuts of their segments where the ratios say (not, say, a contour
    # grown from a point that happens to start at a node)
    cut = [(r, r.gaps) for r in runs if len(r.gaps) > 1]
    for (r, _g), pieces in zip(cut, _pieces(cut)):
        scale = max(float(np.ptp(r.original, axis=0).max()), 1.0)
        if np.abs(pieces - seg[(r.start + np.arange(len(pieces))) % n]).max() > 1e-6 * scale:
            return None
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
    smooth, log_ratio = _nodes(other)
    todo = []
    for run in runs:
        m = len(run.gaps)
        if m == 1:
            continue
        cuts = (run.start + np.arange(1, m)) % n
        own = np.log(run.gaps[:-1] / run.gaps[1:])
        todo.append((run, _gaps(np.where(smooth[cuts], log_ratio[cuts], own))))
    _cut_all(seg, todo)
    return Contour(seg, c.closed)


def _pieces(runs: list[tuple[_Run, NDArray[np.float64]]]) -> list[NDArray[np.float64]]:
    """Each run's original segment cut into pieces of the given parameter lengths, all in
    one call; the pieces meet exactly and end where the original segment does."""
    if not runs:
        return []
    originals = np.concatenate([np.repeat(run.original[None], len(g), axis=0) for run, g in runs])
    t0, t1 = [], []
    for _run, g in runs:
        edges = np.concatenate([[0.0], np.cumsum(g)])
        edges[-1] = 1.0
        t0.append(edges[:-1])
        t1.append(edges[1:])
    cut = subcurves(originals, np.concatenate(t0), np.concatenate(t1))
    out, k = [], 0
    for run, g in runs:
        pieces = cut[k:k + len(g)]
        k += len(g)
        pieces[1:, 0] = pieces[:-1, 3]
        pieces[0, 0], pieces[-1, 3] = run.original[0], run.original[3]
        out.append(pieces)
    return out


def _cut_all(seg: NDArray[np.float64], runs: list[tuple[_Run, NDArray[np.float64]]]) -> None:
    """Cut each run's original segment anew into pieces of the given parameter lengths
    (in place); a run whose lengths are where they were (to rounding) stays exactly as it
    was."""
    n = len(seg)
    moved = [(run, g) for run, g in runs if len(g) > 1 and not np.allclose(g, run.gaps, rtol=1e-12, atol=0.0)]
    for (run, _g), pieces in zip(moved, _pieces(moved)):
        seg[(run.start + np.arange(len(pieces))) % n] = pieces


def _unpair(ca: Contour, cb: Contour, oa: dict, ob: dict, tolerance: float) -> tuple[Contour, Contour]:
    """Nodes both masters drew, smooth in both, whose handle ratios differ by more than
    ``tolerance``: re-paired each with a cut beside its partner (one more node in each
    master). With ``c`` a node's in/out handle ratio: where ``c_A < c_B`` A's next segment
    and B's previous one are cut, so that A's node meets B's cut and A's cut meets B's node
    (the other way round otherwise); :func:`_solve` then places the cuts."""
    from ..geometry.bezier import split

    sa, sb = ca.segments, cb.segments
    for _ in range(len(sa)):
        n = len(sa)
        (sm_a, lr_a), (sm_b, lr_b) = _nodes(sa), _nodes(sb)
        apart = sm_a & sm_b & (np.abs(_share(lr_a) - _share(lr_b)) > tolerance)
        todo = next((j for j in np.flatnonzero(apart)
                     if (float(sa[j, 0, 0]), float(sa[j, 0, 1])) in oa
                     and (float(sb[j, 0, 0]), float(sb[j, 0, 1])) in ob), None)
        if todo is None:
            break
        j = int(todo)
        ahead = lr_a[j] < lr_b[j]
        ka, kb = (j, (j - 1) % n) if ahead else ((j - 1) % n, j)
        if np.all(sa[ka] == sa[ka, 0]) or np.all(sb[kb] == sb[kb, 0]):
            break  # a point segment beside it: nothing to cut
        halves_a, halves_b = split(sa[ka], 0.5), split(sb[kb], 0.5)
        sa = np.concatenate([sa[:ka], halves_a[0][None], halves_a[1][None], sa[ka + 1:]])
        sb = np.concatenate([sb[:kb], halves_b[0][None], halves_b[1][None], sb[kb + 1:]])
        # the closing segment cut: its second half now ends the list; the lists must
        # still start at paired nodes, so the side that cut its last segment turns by one
        if ka == n - 1 and kb != n - 1:
            sa = np.roll(sa, 1, axis=0)
        if kb == n - 1 and ka != n - 1:
            sb = np.roll(sb, 1, axis=0)
    return Contour(sa, ca.closed), Contour(sb, cb.closed)


def _solve(ca: Contour, cb: Contour, oa: dict, ob: dict) -> tuple[Contour, Contour]:
    """Every run's cuts, both masters at once, placed by least squares so that the log
    handle ratios of the two masters agree at every node smooth in both (linear in the
    log parameter lengths; each run's lengths a softmax, so they stay positive and sum to
    one), near where they are."""
    from scipy.optimize import least_squares

    runs_a, runs_b = _runs(ca, oa), _runs(cb, ob)
    if runs_a is None or runs_b is None:
        return ca, cb
    n = len(ca.segments)
    (sm_a, lr_a), (sm_b, lr_b) = _nodes(ca.segments), _nodes(cb.segments)
    nodes = np.flatnonzero(sm_a & sm_b)
    free = [[r for r in rs if len(r.gaps) > 1] for rs in (runs_a, runs_b)]
    if not len(nodes) or not (free[0] or free[1]):
        return ca, cb
    base = lr_a[nodes] - lr_b[nodes]
    slots = []  # (side, run, slice of x, segment indices)
    k = 0
    for side in (0, 1):
        for run in free[side]:
            m = len(run.gaps)
            slots.append((side, run, slice(k, k + m), (run.start + np.arange(m)) % n))
            k += m
    x0 = np.concatenate([np.log(run.gaps) for _s, run, _sl, _i in slots])

    def log_gaps(x: NDArray[np.float64]) -> NDArray[np.float64]:
        du = np.zeros((2, n))
        for side, _run, sl, idx in slots:
            z, z0 = x[sl], x0[sl]
            du[side, idx] = (z - z.max() - np.log(np.exp(z - z.max()).sum())) - (
                z0 - z0.max() - np.log(np.exp(z0 - z0.max()).sum()))
        return du

    # the residuals are linear in the log gaps: d residual / d du, one row per node
    lin = np.zeros((len(nodes), 2 * n))
    rows = np.arange(len(nodes))
    np.add.at(lin, (rows, (nodes - 1) % n), 1.0)
    np.add.at(lin, (rows, nodes), -1.0)
    np.add.at(lin, (rows, n + (nodes - 1) % n), -1.0)
    np.add.at(lin, (rows, n + nodes), 1.0)

    def residuals(x: NDArray[np.float64]) -> NDArray[np.float64]:
        du = log_gaps(x)
        change = (du[:, (nodes - 1) % n] - du[:, nodes])
        return np.concatenate([base + change[0] - change[1], _STAY * (x - x0)])

    def jacobian(x: NDArray[np.float64]) -> NDArray[np.float64]:
        # d log softmax(z)_i / d z_k = [i = k] - softmax(z)_k, per run
        d = np.zeros((2 * n, len(x)))
        for side, _run, sl, idx in slots:
            z = x[sl]
            p = np.exp(z - z.max())
            p /= p.sum()
            d[side * n + idx, sl] = np.eye(len(z)) - p[None, :]
        return np.vstack([lin @ d, _STAY * np.eye(len(x))])

    fit = least_squares(residuals, x0, jac=jacobian, method="lm")
    out = []
    for side, c in enumerate((ca, cb)):
        seg = c.segments.copy()
        todo = []
        for s, run, sl, _idx in slots:
            if s == side:
                z = fit.x[sl]
                g = np.exp(z - z.max())
                todo.append((run, g / g.sum()))
        _cut_all(seg, todo)
        out.append(Contour(seg, c.closed))
    return out[0], out[1]


def _disagree(sa: NDArray[np.float64], sb: NDArray[np.float64]) -> bool:
    """Whether any node is smooth in both and its log handle ratios differ (most contours
    of compatible glyphs have none, and need no more work)."""
    (sm_a, lr_a), (sm_b, lr_b) = _nodes(sa), _nodes(sb)
    both = sm_a & sm_b
    return bool(np.any(np.abs(lr_a[both] - lr_b[both]) > 1e-9))


def _pair(ca: Contour, cb: Contour, oa: dict, ob: dict) -> tuple[Contour, Contour]:
    n = len(ca.segments)
    if not (ca.closed and cb.closed) or n < 2 or len(cb.segments) != n:
        return ca, cb
    if not _disagree(ca.segments, cb.segments):
        return ca, cb
    runs_a, runs_b = _runs(ca, oa), _runs(cb, ob)
    # a cut is on one side only (the other side's node is its own there), so each side's
    # cuts follow the other side's ratios as they are
    if runs_a is not None:
        ca = _recut(ca, runs_a, cb.segments)
    if runs_b is not None:
        cb = _recut(cb, runs_b, ca.segments)
    return ca, cb


def keep_smooth(a: Drawing, b: Drawing, original_a: Drawing, original_b: Drawing, *,
                unpair: float | None = None) -> tuple[Drawing, Drawing]:
    """Compatible masters ``a`` and ``b`` (from ``original_a`` and ``original_b``) with
    their cuts moved along the outlines so that nodes smooth in both masters have the same
    handle ratio in both wherever a cut can make it so. The outlines are unchanged.

    ``unpair``: also nodes both masters drew (paired as drawn, their ratios fixed by the
    designers): each whose ratios (in over in plus out) differ by more than this is met
    by a cut beside its partner instead (one more node in each master, :func:`_unpair`),
    and all cuts are placed together (:func:`_solve`)."""
    oa, ob = _original_segments(original_a), _original_segments(original_b)

    def pair(x: Contour, y: Contour) -> tuple[Contour, Contour]:
        if unpair is None or not (x.closed and y.closed) or len(x) != len(y) or len(x) < 2:
            return _pair(x, y, oa, ob)
        ux, uy = _unpair(x, y, oa, ob, unpair)
        return _solve(*_pair(ux, uy, oa, ob), oa, ob)

    shapes_a, shapes_b = [], []
    for sa, sb in zip(a.shapes, b.shapes):
        pairs = [pair(x, y) for x, y in zip(sa.contours, sb.contours)]
        shapes_a.append(Shape(tuple(p[0] for p in pairs), sa.paint, sa.transform, sa.groups, sa.id))
        shapes_b.append(Shape(tuple(p[1] for p in pairs), sb.paint, sb.transform, sb.groups, sb.id))
    return a.replace(shapes=tuple(shapes_a)), b.replace(shapes=tuple(shapes_b))


def kinks(a: Drawing, b: Drawing, tolerance: float = 0.05) -> list[tuple[int, int]]:
    """(contour, node) of compatible masters where a node smooth in both has handle
    ratios (in over in plus out) differing by more than ``tolerance``: a corner in the
    blend unless both masters' handles point the same way."""
    out: list[tuple[int, int]] = []
    k = 0
    for sa, sb in zip(a.shapes, b.shapes):
        for ca, cb in zip(sa.contours, sb.contours):
            if ca.closed:
                (sm_a, lr_a), (sm_b, lr_b) = _nodes(ca.segments), _nodes(cb.segments)
                apart = sm_a & sm_b & (np.abs(_share(lr_a) - _share(lr_b)) > tolerance)
                out.extend((k, int(j)) for j in np.flatnonzero(apart))
            k += 1
    return out
