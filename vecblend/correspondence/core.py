"""``correspond``: which point of one contour becomes which point of the other.

Two methods, one result type. ``method="work"`` is the least-work lattice path
(:mod:`.work`, :mod:`.cyclic`); ``method="merge"`` is circle-projection structure merging
(:mod:`.merge`). Both give a :class:`Correspondence` whose ``pairs`` are a monotone path of
unit steps over vertex pairs, and whose ``matches`` say where on the *other* contour each
vertex goes, which :func:`vecblend.make_compatible` turns into compatible Bézier outlines.

Contours (curves) are sampled first (:func:`vecblend.geometry.bezier.sample_contour`):
every node is a sample and curved segments get more, each sample knowing its segment and
parameter; the "vertices" of the correspondence are then those samples.
"""

from __future__ import annotations

from typing import Any, Iterable, Literal, cast

import numpy as np
from numpy.typing import NDArray

from ..errors import CorrespondenceError
from ..options import choice
from ..geometry.bezier import Samples, sample_contour, with_places
from ..model import Contour
from .result import Correspondence
from .cyclic import Lattice, pin_band, search_exhaustive, search_fast, search_open
from .work import DEFAULT_PARAMS, WorkParams, as_points, prepare

__all__ = ["Correspondence", "correspond", "METHODS", "START_SEARCHES"]

METHODS = ("work", "merge")
START_SEARCHES = ("fast", "exact")


def _vertices(x: object, name: str, closed: bool, tolerance: float | None) -> tuple[NDArray[np.float64], Samples | None]:
    if isinstance(x, Contour):
        s = sample_contour(x, tolerance=tolerance)
        return s.points, s
    return as_points(x, name), None


def _pins(pins: object, a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.int64] | None:
    """Pins as vertex-index pairs; points are snapped to the nearest vertex."""
    if pins is None:
        return None
    out = []
    for k, pin in enumerate(cast(Iterable[Any], pins)):
        if len(pin) != 2:
            raise ValueError(f"pin {k} must be a pair, got {pin!r}")
        ends = []
        for val, pts in ((pin[0], a), (pin[1], b)):
            arr = np.asarray(val)
            if arr.shape == ():
                idx = int(arr)
                if not 0 <= idx < len(pts):
                    raise CorrespondenceError(f"pin {k}: vertex {idx} is out of range (0..{len(pts) - 1})")
            elif arr.shape == (2,):
                idx = int(np.argmin(np.hypot(*(pts - arr.astype(float)).T)))
            else:
                raise ValueError(f"pin {k}: expected a vertex index or an (x, y) point, got {val!r}")
            ends.append(idx)
        out.append(ends)
    return np.array(out, dtype=np.int64).reshape(-1, 2)


def correspond(
    a: object,
    b: object,
    *,
    method: Literal["work", "merge"] = "work",
    closed: bool = True,
    pins: object = None,
    start: Literal["fast", "exact"] = "fast",
    allow_reverse: bool = False,
    tolerance: float | None = None,
    overlaid: bool = False,
    **params: Any,
) -> Correspondence:
    """Vertex correspondence between two contours.

    Parameters
    ----------
    a, b : (n, 2) arrays of polygon vertices, or :class:`~vecblend.Contour` s (sampled).
    method : ``"work"`` (Sederberg–Greenwood least work) or ``"merge"`` (circle projection).
    closed : whether the polygons are closed (Contours say so themselves).
    pins : pairs fixed by the caller, each ``(i, j)`` of vertex indices or of points
        (snapped to the nearest vertex); the path passes through them.
    start : closed contours, ``"work"``: ``"fast"`` (divide and conquer, rescored) or
        ``"exact"`` (every start pair).
    allow_reverse : open contours: also try B backwards and keep the better.
    tolerance : sampling flatness for Contours, relative to their size.
    overlaid : Contours laid over each other (B, and A carried onto B by an alignment):
        each is also sampled at the places nearest the other's nodes, so that a node of
        one can go exactly where it lies on the other.
    **params : :class:`~vecblend.correspondence.work.WorkParams` fields (``k_s``, ``k_d``, ...)
        for ``"work"``; ``samples``/``mapping`` for ``"merge"``.

    Examples
    --------
    >>> sq = [(0, 0), (1, 0), (1, 1), (0, 1)]
    >>> c = correspond(sq, sq)
    >>> c.pairs.tolist(), c.cost
    ([[0, 0], [1, 1], [2, 2], [3, 3]], 0.0)
    """
    choice("method", method, METHODS)
    choice("start search", start, START_SEARCHES)
    if isinstance(a, Contour) or isinstance(b, Contour):
        if not (isinstance(a, Contour) and isinstance(b, Contour)):
            raise TypeError("give two Contours or two point arrays, not one of each")
        if a.closed != b.closed:
            raise CorrespondenceError("an open contour cannot correspond to a closed one")
        closed = a.closed
    pa, sa = _vertices(a, "a", closed, tolerance)
    pb, sb = _vertices(b, "b", closed, tolerance)
    if overlaid and isinstance(a, Contour) and isinstance(b, Contour):
        assert sa is not None and sb is not None
        sa, sb = with_places(a, sa, b.segments[:, 0]), with_places(b, sb, a.segments[:, 0])
        pa, pb = sa.points, sb.points
    pin_idx = _pins(pins, pa, pb)
    if method == "merge":
        from .merge import merge_correspond

        corr = merge_correspond(pa, pb, closed=closed, pins=pin_idx, **params)
    else:
        wp = WorkParams.from_kwargs(DEFAULT_PARAMS, **params)
        corr = _work(pa, pb, closed, pin_idx, start, allow_reverse, wp)
    return Correspondence(corr.pairs, corr.cost, corr.method, closed, corr.reversed, sa, sb, corr.positions)


def _work(
    a: NDArray[np.float64], b: NDArray[np.float64], closed: bool, pins, start: str, allow_reverse: bool, wp: WorkParams
) -> Correspondence:
    m, n = len(a), len(b)
    if not closed:
        best = _work_open(a, b, pins, wp)
        if allow_reverse:
            rpins = None if pins is None else np.column_stack([pins[:, 0], n - 1 - pins[:, 1]])
            rev = _work_open(a, b[::-1].copy(), rpins, wp)
            if rev.cost < best.cost:
                pairs = rev.pairs.copy()
                pairs[:, 1] = n - 1 - pairs[:, 1]
                return Correspondence(pairs, rev.cost, "work", False, True)
        return best
    if pins is not None and len(pins):
        # start at the first pin: no start search is needed
        i0, j0 = (int(v) for v in pins[0])
        a2, b2 = np.roll(a, -i0, axis=0), np.roll(b, -j0, axis=0)
        rolled = np.column_stack([(pins[:, 0] - i0) % m, (pins[:, 1] - j0) % n])
        order = np.argsort(rolled[:, 0], kind="stable")
        rolled = rolled[order]
        if np.any(np.diff(rolled[:, 1]) <= 0) or np.any(np.diff(rolled[:, 0]) <= 0):
            raise CorrespondenceError("the pins are not in the same cyclic order on both contours")
        prep = prepare(a2, b2, True, wp)
        band = np.vstack([rolled, [[m, n]]])
        lo, hi = pin_band(band, m + 1, n + 1)
        path = Lattice(prep, doubled=False).exact_closed(0, lo, hi)
        if path is None:
            raise CorrespondenceError("no monotone path satisfies the pins")
        nodes = path.nodes[:-1]
        pairs = np.column_stack([(nodes[:, 0] + i0) % m, (nodes[:, 1] + j0) % n])
        return Correspondence(pairs, path.cost, "work", True)
    prep = prepare(a, b, True, wp, background=start == "fast")  # its first search runs behind the tables
    path = search_exhaustive(prep) if start == "exact" else search_fast(prep)
    nodes = path.nodes[:-1]
    pairs = np.column_stack([nodes[:, 0] % m, nodes[:, 1] % n])
    return Correspondence(pairs, path.cost, "work", True)


def _work_open(a, b, pins, wp: WorkParams) -> Correspondence:
    prep = prepare(a, b, False, wp, background=True)  # one search: it runs behind the tables
    lo = hi = None
    if pins is not None and len(pins):
        lo, hi = pin_band(pins[np.argsort(pins[:, 0], kind="stable")], len(a), len(b))
    path = search_open(prep, lo, hi)
    return Correspondence(path.nodes.copy(), path.cost, "work", False)
