"""Lattice-path searches: open contours, closed contours (the free start pair), and pins.

Closed contours: the path must start and end at the same vertex pair, which is free. Any
cyclic path visits a node of A's vertex 0, so the exact answer is the best over the n
start pairs ``(0, j)`` (:func:`search_exhaustive`, the oracle). The fast default
(:func:`search_fast`) uses Maes' divide and conquer for cyclic string correction
(Maes 1990): optimal paths from neighbouring start columns do not cross, so the path for
the middle start lies in the band between the paths of its neighbours, giving all n
estimates in O(mn log n). The work model is not exactly additive (the bend at the start
node depends on the last step), so the estimates only *propose* starts; the best few are
rescored exactly. Intervals of starts are divided level by level, and one whose two ends
both estimate far worse than the best so far (``config.WORK_START_PRUNE``) is left
undivided: the starts between two poor ones are rarely the best, and the bands there,
where the optimal paths switch from one way round to the other, are the widest. This
divides the search's nodes by up to three. ``benchmarks/correspond.py`` reports how often
the fast answer differs from the exhaustive one.

Pins (fixed correspondences) are exclusive: pin ``(i, j)`` makes vertex i of A go to
vertex j of B and to no other vertex. A closed search starts at the first pin, so it needs
no start search at all.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..errors import CorrespondenceError
from ..kernel_cache import CORRESPONDENCE_OPT, compile_level

with compile_level(CORRESPONDENCE_OPT):  # the kernels compile as they are defined (signatures)
    from . import _kernels as K
from .work import Prepared, thread_pool


@dataclass
class Path:
    nodes: NDArray[np.int64]  # (k, 2) rows and (doubled-grid) columns
    cost: float


@dataclass
class Record:
    """Per start column of a closed search: the estimated work (``est``) and the first and
    last column of each row on its path (``blo``, ``bhi``), the band its neighbours'
    searches stay in."""

    est: NDArray[np.float64]
    blo: NDArray[np.int64]
    bhi: NDArray[np.int64]

    @classmethod
    def empty(cls, starts: int, rows: int) -> Record:
        """Nothing estimated yet (``inf``)."""
        return cls(np.full(starts, np.inf), np.empty((starts, rows), dtype=np.int64),
                   np.empty((starts, rows), dtype=np.int64))  # fmt: skip


class Lattice:
    """Work buffers for repeated lattice searches over one prepared pair."""

    def __init__(self, prep: Prepared, doubled: bool):
        self.prep = prep
        self.rows = prep.m + 1 if prep.closed else prep.m
        self.cols = prep.n + 1 if prep.closed else prep.n  # columns a path spans
        self.width = (2 * prep.n + 1) if doubled else self.cols
        self.cost = np.empty((2, self.width + 1, 4))  # two rows: work per state, distance
        self.back = np.zeros((self.rows, self.width), dtype=np.uint8)  # packed back-pointers
        self.path = np.empty((self.rows + self.width, 2), dtype=np.int64)
        self.result = np.empty(4)  # work, nodes; between pieces of a search, the band reached
        self.colb = np.empty((prep.n, 4))
        self.lo = np.empty(self.rows, dtype=np.int64)  # bands, for the start estimates
        self.hi = np.empty(self.rows, dtype=np.int64)
        self.queue = np.empty((2 * prep.n + 4, 2), dtype=np.int64)  # intervals, for the start estimates
        m, n = prep.m, prep.n
        if (
            prep.bend.shape != (m, n + 1, 6) or len(prep.ay) != m or len(prep.by) != n or len(prep.la) != m
            or len(prep.lb) != n or len(prep.p) != 8
        ):  # fmt: skip
            raise ValueError("lattice search: a prepared pair of inconsistent sizes")

    def _check(self, first: int, jl: int, jh: int, lo, hi, rec: Record | None, r0: int, r1: int) -> None:
        """The sizes the kernel's loops rely on, which it does not check (nor does numba)."""
        c_top = jl if jh < 0 else jh  # the highest start column the call searches or reads
        c_last = c_top + self.cols - 1  # bounds the last column it reaches
        problems = [
            (len(lo) < self.rows or len(hi) < self.rows, "a band shorter than the rows"),
            (first not in (-1, 0, 1, 2), f"first step {first} is not a direction"),
            (jl < 0 or c_last > 2 * self.prep.n, f"start column {c_top} out of range"),
            (self.cost.shape[1] < c_last + 2 or self.back.shape[1] <= c_last, "work buffers too narrow for the band"),
            (rec is not None and (rec.blo.shape != (len(rec.est), self.rows) or rec.bhi.shape != rec.blo.shape
                                  or len(rec.est) <= c_top), "a record of the wrong size"),
            (jh >= 0 and (rec is None or not self.prep.closed or first >= 0 or (r0, r1) != (0, self.rows)),
             "start estimates need a record, a closed pair with a free first step and every row"),
            (not 0 <= r0 < r1 <= self.rows, f"rows {r0}..{r1} are not a piece of 0..{self.rows}"),
        ]  # fmt: skip
        for bad, what in problems:
            if bad:
                raise ValueError(f"lattice search: {what}")

    def _kernel(
        self, first: int, jl: int, jh: int, lo, hi, rec: Record | None, r0: int = 0, r1: int = -1,
        prune: float = np.inf,
    ) -> int:  # fmt: skip
        r1 = self.rows if r1 < 0 else r1
        self._check(first, jl, jh, lo, hi, rec, r0, r1)
        p = self.prep
        rec = rec or _NO_RECORD
        return K.lattice_path(
            p.ax, p.ay, p.bx, p.by, p.la, p.lb, p.bend, p.p, p.closed, self.rows, self.cols, r0, r1, first, jl, jh,
            prune, lo, hi, self.colb, self.cost, self.back, self.path, rec.est, rec.blo, rec.bhi, self.queue,
            self.result,
        )  # fmt: skip

    def run(
        self, c0: int, lo: NDArray[np.int64], hi: NDArray[np.int64], first: int, rec: Record | None = None,
        pieces: Iterable[int] | None = None,
    ) -> Path | None:  # fmt: skip
        """The best path from start column c0 inside the band ``lo``..``hi``; recorded in
        ``rec`` when given. ``pieces``: rising row numbers, the search run in pieces ending
        there, then in one more to the last row once the tables are complete (an iterator
        may wait, before giving r, until the rows of the tables a piece ending at r reads
        are ready: see :meth:`Prepared.pieces`)."""
        status, r0 = K.OK, 0
        for r1 in pieces or ():
            if r1 >= self.rows:
                break
            status = self._kernel(first, c0, -1, lo, hi, rec, r0, r1)
            r0 = r1
            if status != K.OK:
                break
        if status == K.OK:
            self._wait_for_tables()
            status = self._kernel(first, c0, -1, lo, hi, rec, r0, self.rows)
        if status == K.NO_PATH:
            return None
        if status != K.OK:
            raise CorrespondenceError(f"lattice_path failed with status {status}")
        k = int(self.result[1])
        return Path(self.path[:k][::-1].copy(), float(self.result[0]))  # the kernel writes it end first

    def estimates(self, jl: int, jh: int, rec: Record, prune: float = np.inf) -> int:
        """Maes' divide and conquer over the start columns strictly between jl and jh
        (both recorded already), pruned by ``prune`` (see :func:`search_fast`); returns
        the kernel's status."""
        if not prune >= 1.0:
            raise ValueError(f"prune must be at least 1 (inf: no pruning), got {prune!r}")
        self._wait_for_tables()
        return self._kernel(-1, jl, jh, self.lo, self.hi, rec, prune=prune)

    def _wait_for_tables(self) -> None:
        """Searches that read every row need every row of tables still filling."""
        for _ in self.prep.pieces() or ():
            pass

    def full_band(self, c0: int) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        return (np.full(self.rows, c0, dtype=np.int64), np.full(self.rows, c0 + self.cols - 1, dtype=np.int64))

    def exact_closed(self, c0: int, lo=None, hi=None) -> Path | None:
        """The best closed path from start column c0, the closing bend included."""
        if lo is None:
            lo, hi = self.full_band(c0)
        best = None
        for first in range(3):
            path = self.run(c0, lo, hi, first)
            if path is not None and (best is None or path.cost < best.cost):
                best = path
        return best


_NO_RECORD = Record.empty(0, 1)  # the kernel records nothing into an empty record


def search_open(prep: Prepared, lo=None, hi=None) -> Path:
    """The best path of an open pair (ends to ends); behind the filling of the tables when
    they are still filling (``prep.pieces``)."""
    lat = Lattice(prep, doubled=False)
    if lo is None:
        lo, hi = lat.full_band(0)
    path = lat.run(0, lo, hi, -1, pieces=prep.pieces())
    if path is None:
        raise CorrespondenceError("no monotone path satisfies the pins")
    return path


def search_exhaustive(prep: Prepared) -> Path:
    """Exact: every start column, each with the exact closing bend."""
    lat = Lattice(prep, doubled=True)
    best = None
    for c0 in range(prep.n):
        path = lat.exact_closed(c0)
        if path is not None and (best is None or path.cost < best.cost):
            best = path
    assert best is not None
    return best


def search_fast(
    prep: Prepared, candidates: int = config.WORK_START_CANDIDATES, prune: float = config.WORK_START_PRUNE
) -> Path:
    """Maes' divide and conquer (in the kernel) to estimate the starts, then exact
    rescoring of the best few, each inside the band between the paths of its nearest
    estimated neighbours. Intervals are taken level by level, and one whose two ends both
    estimate more than ``prune`` times the best estimate so far is not divided further
    (``prune=inf``: every start is estimated). After the first two levels the two halves
    are independent: large ones run in two threads."""
    n = prep.n
    lat = Lattice(prep, doubled=True)
    rec = Record.empty(n + 1, lat.rows)

    def search(c0: int, lo: NDArray[np.int64], hi: NDArray[np.int64], pieces=None) -> None:
        if lat.run(c0, lo, hi, -1, rec, pieces) is None:  # pragma: no cover - the band always holds a path
            raise CorrespondenceError(f"no lattice path from start column {c0}")

    # start 0 over the whole doubled grid (behind the tables, if they are still filling);
    # start n is the same path shifted by n
    search(0, np.zeros(lat.rows, dtype=np.int64), np.full(lat.rows, n, dtype=np.int64), prep.pieces())
    rec.est[n], rec.blo[n], rec.bhi[n] = rec.est[0], rec.blo[0] + n, rec.bhi[0] + n
    halves = [(0, n)]
    if n >= 4:
        mid = n // 2
        search(mid, rec.blo[0], rec.bhi[n])
        halves = [(0, mid), (mid, n)]
    if len(halves) == 2 and prep.m * n >= config.THREADED_ENTRIES:
        work = (lat, Lattice(prep, doubled=True))
        statuses = list(thread_pool().map(lambda h, buf: buf.estimates(*h, rec, prune), halves, work))
    else:
        statuses = [lat.estimates(jl, jh, rec, prune) for jl, jh in halves]
    if any(st != K.OK for st in statuses):  # pragma: no cover - the band always holds a path
        raise CorrespondenceError(f"start estimates failed with status {statuses}")
    known = np.flatnonzero(np.isfinite(rec.est))  # the starts estimated (0 and n among them)
    best = None
    for c0 in np.argsort(rec.est[:n], kind="stable")[: max(1, candidates)]:
        c0 = int(c0)
        if not np.isfinite(rec.est[c0]):
            break  # fewer starts estimated than candidates asked for
        if c0 == 0:
            c0 = n  # start column n is B's vertex 0 too, and has neighbours on both sides
        left = known[np.searchsorted(known, c0) - 1]
        if c0 < n:
            right = rec.bhi[known[np.searchsorted(known, c0, side="right")]]
        else:  # past n: the first estimated start after 0, one period on
            right = np.minimum(rec.bhi[known[1]] + n, 2 * n)
        path = lat.exact_closed(c0, rec.blo[left], np.ascontiguousarray(right))
        if path is not None and (best is None or path.cost < best.cost):
            best = path
    assert best is not None
    return best


def pin_band(
    pins: NDArray[np.int64], rows: int, cols: int
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Row bounds forcing the path through each pin (r, c) exclusively: rows before it
    stay left of c, rows after it right of c, row r holds only c."""
    lo = np.zeros(rows, dtype=np.int64)
    hi = np.full(rows, cols - 1, dtype=np.int64)
    for r, c in pins:
        lo[r] = max(lo[r], c)
        hi[r] = min(hi[r], c)
        hi[:r] = np.minimum(hi[:r], c - 1)
        lo[r + 1 :] = np.maximum(lo[r + 1 :], c + 1)
    if np.any(lo > hi):
        raise CorrespondenceError("the pins cannot all lie on one monotone path (they cross or crowd)")
    return lo, hi
