"""The physically based least-work correspondence (Sederberg & Greenwood, SIGGRAPH 1992).

Each polygon is a wire; the correspondence is the monotone lattice path over vertex pairs
that bends and stretches one wire into the other with the least work (eqs. 1–3 of the
paper, in the form the issue gives), plus an optional *travel* term that ties each vertex
to where its partner is: ``k_d · Σ step length × squared displacement / perimeter²``.
Without it (``k_d=0``, the pure 1992 model) a square against a rotated copy of itself
costs nothing for every rotation of the correspondence.

Scale: both polygons are scaled together so that their mean perimeter is
``params.perimeter``; stretching work grows with scale and bending work does not, so this
sets their balance, and the answer does not depend on the drawing's units. Translation is
irrelevant: both are centred on their joint centroid first.

Zero-length edges need a policy: a step that does not advance a shape gives it a zero
edge, and the angle at a vertex next to a zero edge is its limit from inside the blend
(the zero edge takes the direction of its partner). Zero-length edges of the input
(repeated points) are treated the same way. See :mod:`._kernels`.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from concurrent.futures import Future
from dataclasses import dataclass, field, fields, replace

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..errors import CorrespondenceError
from ..kernel_cache import CORRESPONDENCE_OPT, compile_level

with compile_level(CORRESPONDENCE_OPT):  # the kernels compile as they are defined (signatures)
    from . import _kernels as K

__all__ = ["WorkParams", "Prepared", "prepare", "DEFAULT_PARAMS", "PURE_1992"]


@dataclass(frozen=True)
class WorkParams:
    """Constants of the work model. Defaults set by measured blend quality (README)."""

    k_s: float = 1.0  #: stretching stiffness
    c_s: float = 0.5  #: collapse resistance: 0 makes collapsing an edge very expensive
    e_s: float = 2.0  #: stretching exponent
    k_b: float = config.WORK_BENDING  #: bending stiffness
    e_b: float = 2.0  #: bending exponent
    m_b: float = 10.0  #: weight of angle overshoot
    p_b: float = 1000.0  #: penalty for a vertex passing through zero angle (a fold)
    k_d: float = config.WORK_TRAVEL  #: travel weight (0: the pure 1992 model)
    perimeter: float = config.WORK_PERIMETER  #: mean perimeter after scale normalisation

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if not np.isfinite(v) or v < 0:
                raise ValueError(f"{f.name} must be a finite non-negative number, got {v!r}")
        if not 0 < self.c_s <= 1:
            raise ValueError(f"c_s must be in (0, 1], got {self.c_s!r}")
        if self.perimeter <= 0:
            raise ValueError(f"perimeter must be positive, got {self.perimeter!r}")

    def vector(self) -> NDArray[np.float64]:
        """The kernel's parameter vector (travel weight divided by perimeter²)."""
        return np.array(
            [self.k_s, self.c_s, self.e_s, self.k_b, self.e_b, self.m_b, self.p_b, self.k_d / self.perimeter**2],
            dtype=np.float64,
        )

    @classmethod
    def from_kwargs(cls, base: WorkParams | None = None, **kw: float) -> WorkParams:
        names = {f.name for f in fields(cls)}
        bad = sorted(set(kw) - names)
        if bad:
            raise TypeError(f"unknown work parameter(s) {bad}; valid: {sorted(names)}")
        return replace(base or cls(), **kw)


DEFAULT_PARAMS = WorkParams()
PURE_1992 = WorkParams(k_b=1.0, k_d=0.0, perimeter=1.0)


def _next(x: NDArray) -> NDArray:
    """x shifted cyclically by one: element i + 1 at i (np.roll, without its overhead)."""
    return np.concatenate((x[1:], x[:1]))


def _prev(x: NDArray) -> NDArray:
    """x shifted cyclically the other way: element i - 1 at i."""
    return np.concatenate((x[-1:], x[:-1]))


def _perimeter(p: NDArray[np.float64], closed: bool) -> float:
    q = _next(p) if closed else p[1:]
    base = p if closed else p[:-1]
    return float(np.hypot(*(q - base).T).sum())


@dataclass(frozen=True)
class Prepared:
    """Two polygons scaled and centred for the kernels, with their edge lengths and the
    tables every start's search reads (``bend``: (m, n + 1, 6), see :func:`bend_tables`)."""

    ax: NDArray[np.float64]
    ay: NDArray[np.float64]
    bx: NDArray[np.float64]
    by: NDArray[np.float64]
    la: NDArray[np.float64]
    lb: NDArray[np.float64]
    bend: NDArray[np.float64]
    p: NDArray[np.float64]
    closed: bool
    #: while the tables fill in the background: blocks of rows (the row each ends before, its future)
    filling: tuple[tuple[int, Future], ...] | None = field(default=None, repr=False, compare=False)

    def pieces(self) -> Iterator[int] | None:
        """None when the tables are complete; else, block by block as each is filled
        (waiting for it), the row below which every row is, ending with the last."""
        filling = self.filling
        if filling is None:
            return None

        def ready() -> Iterator[int]:
            for i1, block in filling:
                _table_status(block.result())
                yield i1

        return ready()

    @property
    def m(self) -> int:
        return len(self.ax)

    @property
    def n(self) -> int:
        return len(self.bx)


def as_points(a: object, name: str) -> NDArray[np.float64]:
    arr = np.asarray(a, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{name} must be an (n, 2) array of points, got shape {arr.shape}")
    if len(arr) < 2:
        raise CorrespondenceError(f"{name} needs at least 2 vertices, got {len(arr)}")
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} holds NaN or infinite coordinates")
    return arr


def prepare(
    a: NDArray[np.float64], b: NDArray[np.float64], closed: bool, params: WorkParams, background: bool = False
) -> Prepared:
    """Centre, scale and tabulate: the per-pair work of every start shares this. With
    ``background`` the tables of a large pair may still be filling on return (see
    :func:`bend_tables`): ``Prepared.pieces`` then gives the rows as they get ready, for a
    search to run behind the filling."""
    per = 0.5 * (_perimeter(a, closed) + _perimeter(b, closed))
    if per <= 0:
        raise CorrespondenceError("both contours have zero length")
    centre = np.vstack([a, b]).mean(axis=0)
    s = params.perimeter / per
    a2 = (a - centre) * s
    b2 = (b - centre) * s
    ax, ay = np.ascontiguousarray(a2[:, 0]), np.ascontiguousarray(a2[:, 1])
    bx, by = np.ascontiguousarray(b2[:, 0]), np.ascontiguousarray(b2[:, 1])

    def lengths(x: NDArray[np.float64], y: NDArray[np.float64]) -> NDArray[np.float64]:
        d = np.hypot(_next(x) - x, _next(y) - y)
        if not closed:
            d[-1] = 0.0
        return np.ascontiguousarray(d)

    p = params.vector()
    la, lb = lengths(ax, ay), lengths(bx, by)
    bend, filling = bend_tables(ax, ay, bx, by, la, lb, closed, p, background)
    return Prepared(ax, ay, bx, by, la, lb, bend, p, closed, filling)


def _zero_edge_neighbours(lengths: NDArray[np.float64], closed: bool) -> NDArray[np.bool_]:
    """Vertices with an input edge of zero length before or after them."""
    zero = lengths == 0.0
    if not closed:
        zero[-1] = False  # the open end's missing edge is not an edge
    return zero | _prev(zero) if closed else zero | np.concatenate([[False], zero[:-1]])


_POOL = None


def _forget_pool() -> None:
    global _POOL
    _POOL = None


# a forked child inherits the pool but not its threads: work sent to it would wait forever
os.register_at_fork(after_in_child=_forget_pool)


def thread_pool():
    """Two worker threads, started on first use and kept: the kernels release the GIL, and
    a pool per call would cost a fraction of a millisecond each time."""
    global _POOL
    if _POOL is None:
        from concurrent.futures import ThreadPoolExecutor

        _POOL = ThreadPoolExecutor(2, thread_name_prefix="vecblend")
    return _POOL


def edge_table(x: NDArray[np.float64], y: NDArray[np.float64]) -> NDArray[np.float64]:
    """Per vertex of a polygon (taken as closed): the direction of its backward and of its
    forward edge, those edges as vectors (x, y each), their squared lengths and the
    forward edge's length; (9, k), the layout ``_kernels.bend_tables`` reads."""
    fx, fy = _next(x) - x, _next(y) - y
    fwd = np.arctan2(fy, fx)
    back = _prev(fwd) + np.pi
    back = np.where(back > np.pi, back - 2 * np.pi, back)
    bx, by = -_prev(fx), -_prev(fy)
    return np.ascontiguousarray(
        np.stack([back, fwd, bx, by, fx, fy, bx * bx + by * by, fx * fx + fy * fy, np.hypot(fx, fy)])
    )


def _open_ends(bend: NDArray[np.float64], i0: int, i1: int) -> None:
    """Rows i0..i1 of an open pair's tables: the entries that see an edge beyond an end
    (K.EDGES) are zero, never used: A's first vertex has no backward edge, its last no
    forward one; likewise B's (columns 1 and n)."""
    m, n = bend.shape[0], bend.shape[1] - 1
    a_back, a_fwd, b_back, b_fwd = (np.flatnonzero(K.EDGES[:, e]) for e in range(4))
    if i0 == 0:
        bend[0, :, a_back] = 0.0
    if i1 == m:
        bend[m - 1, :, a_fwd] = 0.0
    rows = bend[i0:i1]
    rows[:, 1, b_back] = 0.0
    rows[:, n, b_fwd] = 0.0
    rows[:, 0] = rows[:, n]


# rows of the tables filled at a time, when a search runs behind the filling
BLOCK_ROWS = 64


def _table_status(status: int, kernel: str = "bend_tables") -> None:
    if status != K.OK:  # pragma: no cover - shapes are built by the wrapper
        raise CorrespondenceError(f"{kernel} failed with status {status}")


def bend_tables(
    ax, ay, bx, by, la, lb, closed: bool, p: NDArray[np.float64], background: bool = False
) -> tuple[NDArray[np.float64], tuple[tuple[int, Future], ...] | None]:
    """The bending tables (layout of ``_kernels.bend_tables``), and, with ``background``,
    the rows as they get ready. Rows are split over two threads when the table is large
    (the kernel releases the GIL); the pairs next to a zero-length input edge come from
    the general bend work, and every entry when an exponent is not 2 (the fast kernel's;
    the general one is slower and compiles on first use); for open contours, the entries
    needing an edge beyond an end are zero (never used).

    ``background`` (large tables of the fast kernel only): the rows are filled in blocks
    by the two threads while the caller goes on, and the blocks are returned, each as the
    row it ends before and its future (see :meth:`Prepared.pieces`). Otherwise the tables
    are complete on return, and the blocks None."""
    m, n = len(ax), len(bx)
    if len(p) != 8 or len(ay) != m or len(by) != n:  # numba does not check bounds
        raise ValueError(f"bend tables: sizes do not agree (params {len(p)}, A {m}/{len(ay)}, B {n}/{len(by)})")
    bend = np.empty((m, n + 1, 6))  # five bending tables and the diagonal stretching work
    ea, eb = edge_table(ax, ay), edge_table(bx, by)  # (9, m) and (9, n), as the kernel reads them

    def fill(i0: int, i1: int) -> int:  # scratch of its own: rows may be filled by two threads
        status = K.bend_tables(ea, eb, p, i0, i1, bend, np.empty(n, dtype=np.int64), np.empty((10, n)))
        if not closed:
            _open_ends(bend, i0, i1)
        return status

    square = p[K.E_B] == 2.0 and p[K.E_S] == 2.0  # the fast tables' exponents
    rows, cols = _zero_edge_neighbours(la, closed), _zero_edge_neighbours(lb, closed)
    threaded = m * n >= config.THREADED_ENTRIES and m >= 2
    if background and square and threaded and not (rows.any() or cols.any()):
        starts = list(range(0, m, BLOCK_ROWS)) + [m]
        return bend, tuple((i1, thread_pool().submit(fill, i0, i1)) for i0, i1 in zip(starts, starts[1:]))
    if not square:
        rows[:] = True  # every entry from the general kernel, below
    elif threaded:
        for status in thread_pool().map(fill, (0, m // 2), (m // 2, m)):
            _table_status(status)
    else:
        _table_status(fill(0, m))
    if rows.any() or cols.any():
        _table_status(K.bend_general(ax, ay, bx, by, closed, p, rows, cols, bend), "bend_general")
    return bend, None
