"""From a correspondence to compatible outlines: both contours rebuilt with the same number
of cubic segments, so that blending is a plain interpolation of control points.

Both correspondence methods end in a monotone sequence of matched locations — a place on A
(segment, parameter) with its place on B. Consecutive matches bound one piece of each
contour; because every node of both contours is a match, each piece lies inside a single
original segment and is cut from it exactly by de Casteljau (:func:`~vecblend.geometry.
bezier.subcurve`). Where A stays put while B advances the piece of A is a point: an edge
collapsing, as the correspondence says. Consecutive pieces that lie in the same pair of
original segments are joined again (``simplify``), so the result has about as many
segments as the two inputs together, curves stay curves, and the pieces of each side
trace its input exactly: the blend at t=0 and t=1 reproduces the inputs.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..errors import IncompatibleError
from ..geometry.bezier import Samples, subcurves
from ..model import Contour
from .core import correspond
from .result import Correspondence

__all__ = ["compatible_pieces", "cut", "make_compatible", "matched_locations", "pieces_from_locations", "Loc"]

Loc = tuple[int, float]


def _norm(loc: Loc, nseg: int, closed: bool) -> Loc:
    """Write the end of a segment as the start of the next, so equal places compare equal."""
    s, t = loc
    if t >= 1.0:
        if s + 1 < nseg:
            return (s + 1, 0.0)
        if closed:
            return (0, 0.0)
    return (int(s), float(t))


def _between(samples: Samples, nseg: int, k: int, f: float) -> Loc:
    """The place a fraction f of the way along the sampled polygon's edge k."""
    n = len(samples)
    s0, t0 = int(samples.segment[k]), float(samples.t[k])
    k1 = (k + 1) % n
    s1, t1 = int(samples.segment[k1]), float(samples.t[k1])
    if s1 != s0 or t1 < t0:
        t1 = 1.0  # the next sample starts the next segment
    return _norm((s0, t0 + f * (t1 - t0)), nseg, samples.closed)


def _locate_sorted(samples: Samples, nseg: int, order: NDArray[np.int64], pos: NDArray[np.float64], q: float) -> Loc:
    """The place at position q on a contour whose samples, taken in ``order``, sit at the
    non-decreasing positions ``pos``; the closed contour's last edge ends at pos[0] + 1."""
    n = len(order)
    k = int(np.clip(np.searchsorted(pos, q, side="right") - 1, 0, n - 1))
    if not samples.closed and k == n - 1:
        j = int(order[k])
        return _norm((int(samples.segment[j]), float(samples.t[j])), nseg, False)
    end = pos[k + 1] if k + 1 < n else pos[0] + 1.0
    f = 0.0 if end <= pos[k] else (q - pos[k]) / (end - pos[k])
    return _between(samples, nseg, int(order[k]), min(max(f, 0.0), 1.0))


def matched_locations(corr: Correspondence, nseg_a: int, nseg_b: int) -> list[tuple[Loc, Loc]]:
    """The monotone sequence of matched places (A, B) a correspondence describes."""
    sa, sb = corr.samples_a, corr.samples_b
    if sa is None or sb is None:
        raise IncompatibleError("the correspondence was made from point arrays; give Contours to correspond()")
    closed = corr.closed

    def at(samples: Samples, k: int, nseg: int) -> Loc:
        return _norm((int(samples.segment[k]), float(samples.t[k])), nseg, samples.closed)

    if corr.method == "merge" and corr.positions is not None:
        u, v = corr.positions
        na_, nb_ = len(sa), len(sb)
        # A in its own order from position 0; B from its cyclically first vertex after A's
        # start, so that both position lists are non-decreasing (ties: zero-length edges)
        ua = np.maximum.accumulate(np.asarray(u, dtype=np.float64))
        order_a = np.arange(na_)
        if closed:
            rel = np.mod(np.asarray(v, dtype=np.float64) - ua[0], 1.0)
            low = np.flatnonzero(rel == rel.min())
            jfirst = int(next((j for j in low if (j - 1) % nb_ not in set(low.tolist())), low[0]))
            order_b = (np.arange(nb_) + jfirst) % nb_
            wb = np.maximum.accumulate(rel[order_b]) + ua[0]
        else:
            order_b = np.arange(nb_)
            wb = np.maximum.accumulate(np.asarray(v, dtype=np.float64))
        events: list[tuple[float, int, int, Loc, Loc]] = []
        for i in range(na_):
            q = float(ua[i])
            qb = q if not closed or q >= wb[0] else q + 1.0
            events.append((q, 0, i, at(sa, i, nseg_a), _locate_sorted(sb, nseg_b, order_b, wb, qb)))
        for k in range(nb_):
            q = float(wb[k])  # in [ua[0], ua[0] + 1): already in A's frame, in B's order
            events.append((q, 1, k, _locate_sorted(sa, nseg_a, order_a, ua, q), at(sb, int(order_b[k]), nseg_b)))
        events.sort(key=lambda e: (e[0], e[1], e[2]))
        out: list[tuple[Loc, Loc]] = []
        for _pos, _side, _rank, la, lb in events:
            if not out or out[-1] != (la, lb):
                out.append((la, lb))
        return out
    si, ti = _locations(sa.segment[corr.pairs[:, 0]], sa.t[corr.pairs[:, 0]], nseg_a, sa.closed)
    sj, tj = _locations(sb.segment[corr.pairs[:, 1]], sb.t[corr.pairs[:, 1]], nseg_b, sb.closed)
    if corr.reversed:  # the same place on B traversed backwards
        sj, tj = _locations(nseg_b - 1 - sj, 1.0 - tj, nseg_b, False)
    return list(zip(zip(si.tolist(), ti.tolist()), zip(sj.tolist(), tj.tolist())))


def _locations(seg: NDArray[np.int64], t: NDArray[np.float64], nseg: int,
               closed: bool) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """:func:`_norm` of many places at once: a segment's end written as the next one's start."""
    seg = np.asarray(seg, dtype=np.int64)
    t = np.asarray(t, dtype=np.float64)
    end = t >= 1.0
    nxt = end & (seg + 1 < nseg)
    wrap = end & ~nxt & closed
    seg = np.where(nxt, seg + 1, np.where(wrap, 0, seg))
    t = np.where(nxt | wrap, 0.0, t)
    return seg, t


def _piece_labels(l0: Loc, l1: Loc, nseg: int, closed: bool) -> list[tuple[int, float, float]]:
    """The ways of writing the piece from l0 to l1 as (segment, t0, t1) of one segment."""
    s0, t0 = l0
    s1, t1 = l1
    if l0 == l1:
        opts = [(s0, t0, t0)]
        if t0 == 0.0:
            prev = s0 - 1 if s0 > 0 else (nseg - 1 if closed else None)
            if prev is not None:
                opts.append((prev, 1.0, 1.0))
        return opts
    if s1 == s0 and t1 >= t0:
        return [(s0, t0, t1)]
    nxt = s0 + 1 if s0 + 1 < nseg else (0 if closed else None)
    if nxt == s1 and t1 == 0.0:
        return [(s0, t0, 1.0)]
    if not closed and s1 == nseg - 1 and t1 == 1.0 and s0 == s1:
        return [(s0, t0, 1.0)]
    raise IncompatibleError(f"the correspondence skips a node between {l0} and {l1}")


Piece = tuple[int, float, float]  # (segment, t0, t1): a piece cut from one input segment


def compatible_pieces(
    ca: Contour, cb: Contour, corr: Correspondence | None = None, *, simplify: bool = True, **kw: object
) -> tuple[list[Piece], list[Piece], bool]:
    """The recipe behind :func:`make_compatible`: for each output segment, the piece of
    A and the piece of B it is cut from, and whether B is traversed backwards (the pieces
    of B then refer to ``cb.reversed()``). :func:`cut` applies a recipe, to these contours
    or to any contour with the same segment count (another master of the same glyph)."""
    if not isinstance(ca, Contour) or not isinstance(cb, Contour):
        raise TypeError("make_compatible takes two Contours")
    if ca.closed != cb.closed:
        raise IncompatibleError("an open contour cannot be made compatible with a closed one")
    if corr is None:
        corr = correspond(ca, cb, **kw)  # type: ignore[arg-type]
    na, nb = len(ca), len(cb)
    pa, pb = pieces_from_locations(matched_locations(corr, na, nb), na, nb, ca.closed, simplify)
    return pa, pb, bool(corr.reversed)


def pieces_from_locations(locs: list[tuple[Loc, Loc]], na: int, nb: int, closed: bool,
                          simplify: bool = True) -> tuple[list[Piece], list[Piece]]:
    """The pieces of A and of B between consecutive matched places ``locs`` (monotone,
    each ``((segment, t), (segment, t))``, every node of both contours among them; see
    :func:`matched_locations`), consecutive pieces in the same pair of segments joined
    when ``simplify``. ``na``, ``nb``: the contours' segment counts."""
    if closed:
        spans = [(locs[k], locs[(k + 1) % len(locs)]) for k in range(len(locs))]
    else:
        if locs[-1] != ((na - 1, 1.0), (nb - 1, 1.0)):
            locs.append(((na - 1, 1.0), (nb - 1, 1.0)))
        spans = [(locs[k], locs[k + 1]) for k in range(len(locs) - 1)]
        spans = [s for s in spans if s[0] != s[1]]
    labelled = [
        (_piece_labels(a0, a1, na, closed), _piece_labels(b0, b1, nb, closed)) for (a0, b0), (a1, b1) in spans
    ]
    groups = _group(labelled, closed) if simplify else [[k] for k in range(len(labelled))]
    pieces: tuple[list[Piece], list[Piece]] = ([], [])
    for g in groups:
        for side in (0, 1):
            if all(len(labelled[k][side]) == 1 for k in g):  # the common case: one way to write each
                s0, t0, _ = labelled[g[0]][side][0]
                pieces[side].append((int(s0), float(t0), float(labelled[g[-1]][side][0][2])))
                continue
            options = [set(o[0] for o in labelled[k][side]) for k in g]
            common = set.intersection(*options)
            s = min(common, key=lambda x: (x != labelled[g[0]][side][0][0], x))
            first = next(o for o in labelled[g[0]][side] if o[0] == s)
            last = next(o for o in labelled[g[-1]][side] if o[0] == s)
            pieces[side].append((int(s), float(first[1]), float(last[2])))
    if not pieces[0]:
        raise IncompatibleError("the correspondence is empty")
    return pieces[0], pieces[1]


def cut(c: Contour, pieces: list[Piece]) -> Contour:
    """The contour rebuilt from ``pieces`` of its segments (see :func:`compatible_pieces`)."""
    if any(not 0 <= s < len(c) for s, _, _ in pieces):
        raise IncompatibleError(f"the recipe names a segment the contour does not have ({len(c)} segments)")
    if not pieces:
        raise IncompatibleError("the recipe is empty")
    idx = np.array([s for s, _, _ in pieces], dtype=np.intp)
    t = np.array([(t0, t1) for _, t0, t1 in pieces], dtype=np.float64).reshape(-1, 2)
    return _snap(subcurves(c.segments[idx], t[:, 0], t[:, 1]), c.closed)


def make_compatible(
    ca: Contour, cb: Contour, corr: Correspondence | None = None, *, simplify: bool = True, **kw: object
) -> tuple[Contour, Contour]:
    """Rebuild two contours with the same number of cubic segments, following ``corr``
    (computed with ``correspond(ca, cb, **kw)`` when not given).

    >>> sq = Contour.polygon([(0, 0), (2, 0), (2, 2), (0, 2)])
    >>> tri = Contour.polygon([(0, 0), (2, 0), (1, 2)])
    >>> a, b = make_compatible(sq, tri)
    >>> len(a) == len(b)
    True
    """
    pa, pb, rev = compatible_pieces(ca, cb, corr, simplify=simplify, **kw)
    return cut(ca, pa), cut(cb.reversed() if rev else cb, pb)


def _group(labelled: list, closed: bool) -> list[list[int]]:
    """Greedy runs of consecutive pieces that share a segment on each side."""
    def run_from(start: int, order: list[int]) -> list[list[int]]:
        groups: list[list[int]] = []
        cur: list[int] = []
        ca_set: set[int] = set()
        cb_set: set[int] = set()
        for k in order:
            la = {o[0] for o in labelled[k][0]}
            lb = {o[0] for o in labelled[k][1]}
            if cur and (ca_set & la) and (cb_set & lb):
                cur.append(k)
                ca_set &= la
                cb_set &= lb
            else:
                if cur:
                    groups.append(cur)
                cur, ca_set, cb_set = [k], set(la), set(lb)
        if cur:
            groups.append(cur)
        return groups

    n = len(labelled)
    groups = run_from(0, list(range(n)))
    if closed and len(groups) > 1:
        # start at a boundary that is real: rotate the first group's start after the last
        last, first = groups[-1], groups[0]
        la = set.intersection(*[{o[0] for o in labelled[k][0]} for k in last + first])
        lb = set.intersection(*[{o[0] for o in labelled[k][1]} for k in last + first])
        if la and lb:
            groups = [last + first] + groups[1:-1]
    return groups


def _snap(seg: NDArray[np.float64], closed: bool) -> Contour:
    """Make consecutive pieces meet exactly (de Casteljau ends can differ in the last bit)."""
    seg[1:, 0] = seg[:-1, 3]
    if closed:
        seg[0, 0] = seg[-1, 3]
    return Contour(seg, closed)
