"""The morph plan: what pairs with what, and both sides rebuilt compatible, as arrays.

The alignment half of the course notes' morph (Gomes, Darsa, Costa & Velho): everything a
blend needs, computed once, so that sampling a frame is arithmetic on arrays.

1. Shapes of A pair with shapes of B, and contours within paired shapes with each other
   (:mod:`vecblend.correspondence.pairing`). Contours are oriented first — outlines one way,
   holes the other, as their fill rule makes them — so an outline never pairs with a hole
   and nothing turns inside out.
2. Each contour pair is matched (``method``: least work or circle projection) and rebuilt
   as compatible outlines (:func:`vecblend.correspondence.compatible.cut`); point pins
   (the caller's, or a feature morph's feature points) fix the correspondence of the
   contours they lie on.
3. Unmatched contours grow from or shrink to a point: the point where the shape's matched
   contours carry the contour's centroid (the least-squares affine map between the
   matched outlines), so a vanishing hole stays inside its moving outline — moved inside
   the partner shape's outline when it falls outside (never outside both drawings'
   boxes), and kept on the mirror axis of symmetric shapes; a contour with no matched
   sibling uses its own centroid. Unmatched shapes shrink to their centroid and fade out
   (or grow and fade in).

Compatible masters (same contours, segment counts, directions and start points: font
masters) keep their points as drawn, with no correspondence at all.

The result, :class:`MorphPlan`, holds every control point of every compatible contour
stacked per side in one ``(S, 4, 2)`` array, with offsets per contour and per shape
(shapely's ragged arrays), and small records per shape and contour saying where each came
from. :mod:`vecblend.morph.sample` samples it; :mod:`vecblend.morph.transfer` rebuilds
other masters by its recipes; renderers, font tools and reports read it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Callable, Collection, Iterable, Literal, Mapping, Sequence, Union

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..correspondence.align import ALIGNMENTS, NO_ALIGNMENT, Alignment, estimate_alignment
from ..correspondence.compatible import Piece, compatible_pieces, cut, matched_locations, pieces_from_locations
from ..correspondence.pairing import (ShapeInfo, contour_costs, pair_contours, pair_shapes, points_correspond,
                                      shape_info)
from ..correspondence.result import Correspondence
from ..correspondence.symmetry import (Mirror, axis_halves, joined, mirror_cuts, mirror_of, mirror_partners,
                                       symmetric_locations, symmetric_pairs)
from ..errors import CorrespondenceError, IncompatibleError
from ..geometry.bezier import straightened
from ..geometry.polygon import area_moments, centroid, fit_affine, flatten, flatten_all, signed_area, winding_numbers
from ..model import Affine, Contour, Drawing, Paint, Shape, apply_affine
from .pins import Pin, as_pins

__all__ = [
    "ContourKind",
    "FadeKind",
    "FromContour",
    "AtPoint",
    "Recipe",
    "ContourPlan",
    "ShapePlan",
    "AxisCut",
    "MorphPlan",
    "plan_morph",
    "closed_for_fill",
]

ContourKind = Literal["matched", "grows", "shrinks"]
FadeKind = Literal["in", "out"]
Pins = NDArray[np.float64]  # (k, 2, 2): k pairs of points, A's then B's


@dataclass(frozen=True)
class FromContour:
    """One side of a planned contour made from contour ``index`` of its shape: reversed
    first when ``reversed``, then cut into ``pieces`` (``(segment, t0, t1)`` each, see
    :func:`vecblend.correspondence.compatible.cut`), or taken as it is when ``pieces`` is
    ``None``."""

    index: int
    reversed: bool
    pieces: tuple[Piece, ...] | None


@dataclass(frozen=True)
class AtPoint:
    """One side of a planned contour that is a point: where a contour without a partner
    grows from or shrinks to (in that side's drawing coordinates)."""

    point: tuple[float, float]


Recipe = Union[FromContour, AtPoint]


@dataclass(frozen=True)
class ContourPlan:
    """One compatible contour pair of a shape.

    ``kind``: ``"matched"`` (a contour of A with one of B), ``"shrinks"`` (A's contour to a
    point) or ``"grows"`` (from a point to B's). ``pair``: the contour indices in the two
    shapes (``None`` on the point's side). ``cost``: the correspondence's cost (0 for
    contours already compatible). ``early``: the contour vanishes by half time (or appears
    from it) so that it cannot drift across its moving siblings (unmatched holes, and any
    unmatched contour under evenodd). ``pins``: the point pins that fixed its
    correspondence, ``(k, 2, 2)``. ``start``, ``stop``: its segments in the plan's stacked
    arrays. ``role``: ``"outer"``, ``"hole"`` or ``"open"`` (as its side's fill makes it).
    """

    kind: ContourKind
    closed: bool
    pair: tuple[int | None, int | None]
    cost: float
    early: bool
    pins: Pins
    recipe_a: Recipe
    recipe_b: Recipe
    start: int
    stop: int
    role: str = "outer"

    @property
    def segments(self) -> int:
        return self.stop - self.start


@dataclass(frozen=True)
class AxisCut:
    """A shape cut in two along its mirror axis before matching
    (:func:`vecblend.correspondence.symmetry.axis_halves`): its contours ``contours`` (on
    the axis) replaced by the pieces ``halves``, each a closed contour made of arcs of
    those contours ``(contour, from, to)`` (places ``(segment, t)``) joined by straight
    segments along the axis (:func:`~vecblend.correspondence.symmetry.joined`). The
    shape's contour list is then its other contours, in order, and the halves after them;
    the recipes' contour indices count that list."""

    contours: tuple[int, ...]
    halves: tuple[tuple[tuple[int, tuple[int, float], tuple[int, float]], ...], ...]
    count: int  # the shape's contours before the cut

    @property
    def numbers(self) -> tuple[int, ...]:
        """The halves' indices in the cut contour list."""
        first = self.count - len(self.contours)
        return tuple(range(first, first + len(self.halves)))

    def apply(self, contours: Sequence[Contour], m: Mirror | None = None) -> tuple[Contour, ...]:
        """The cut contour list of a shape with ``contours`` (with ``m``: the halves' ends
        put on its axis exactly)."""
        kept = [c for k, c in enumerate(contours) if k not in self.contours]
        return tuple(kept) + tuple(joined(contours, h, m) for h in self.halves)


@dataclass(frozen=True)
class ShapePlan:
    """One shape of the morph: shape ``a`` of A with shape ``b`` of B (``None``: it has no
    partner and fades ``"in"`` or ``"out"``), both sides' paint (group opacity folded in)
    and stroke space, and its contours (``start``, ``stop``: their indices in the plan).
    ``alignment``: the map carrying A's shape onto B's that its contours were paired and
    matched under (:mod:`vecblend.correspondence.align`). ``mirror``: the axis
    (``"vertical"``, ``"horizontal"``) both shapes are mirror-symmetric about, when their
    correspondence was made symmetric (:mod:`vecblend.correspondence.symmetry`);
    ``mirror_knots``: its straight-line frames knot (kept for a mesh path, whose frames are
    made symmetric: :mod:`vecblend.morph.mirror`). ``halved_a``, ``halved_b``: the side
    cut in two along the axis (:class:`AxisCut`), where one side's outlines lie on the
    axis and the other's mirror each other in couples."""

    a: int | None
    b: int | None
    paint_a: Paint
    paint_b: Paint
    transform_a: Affine
    transform_b: Affine
    fade: FadeKind | None
    id: str | None
    contours: tuple[ContourPlan, ...]
    start: int
    stop: int
    alignment: Alignment = NO_ALIGNMENT
    mirror: str | None = None
    mirror_knots: bool = False
    halved_a: AxisCut | None = None
    halved_b: AxisCut | None = None


def _frozen(x: NDArray[Any]) -> NDArray[Any]:
    x = np.ascontiguousarray(x)
    x.flags.writeable = False
    return x


@dataclass(frozen=True, eq=False)
class MorphPlan:
    """Everything a blend of A and B needs, computed once (see the module docstring).

    ``segments_a``, ``segments_b``: ``(S, 4, 2)`` control points of all compatible contours
    of all shapes, stacked in painting order; contour ``c`` is rows
    ``contour_offsets[c]:contour_offsets[c + 1]``, and shape ``k`` is contours
    ``shape_offsets[k]:shape_offsets[k + 1]``. ``closed`` and ``early`` hold per contour
    what its record says, as arrays. ``method``: the correspondence method. ``notes``: what
    the morph leaves out.

    >>> from vecblend import parse_svg
    >>> sq = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><rect width="8" height="8"/></svg>')
    >>> p = plan_morph(sq, sq)
    >>> p.segments_a.shape, [c.kind for c in p.contours]
    ((4, 4, 2), ['matched'])
    """

    shapes: tuple[ShapePlan, ...]
    segments_a: NDArray[np.float64]
    segments_b: NDArray[np.float64]
    contour_offsets: NDArray[np.int64]
    shape_offsets: NDArray[np.int64]
    closed: NDArray[np.bool_]
    early: NDArray[np.bool_]
    method: str
    notes: tuple[str, ...] = ()

    @property
    def contours(self) -> tuple[ContourPlan, ...]:
        """All contour records, in the order of the stacked arrays."""
        return tuple(c for s in self.shapes for c in s.contours)

    def side(self, which: int) -> NDArray[np.float64]:
        """``segments_a`` (0) or ``segments_b`` (1)."""
        return self.segments_b if which else self.segments_a


def _assemble(shapes: list[tuple[dict[str, Any], list[tuple[NDArray[np.float64], NDArray[np.float64], dict[str, Any]]]]],
              method: str, notes: list[str]) -> MorphPlan:
    """Stack the per-contour arrays and number the records."""
    seg_a: list[NDArray[np.float64]] = []
    seg_b: list[NDArray[np.float64]] = []
    records = []
    row = 0
    ncont = 0
    for shape, contours in shapes:
        cps = []
        for xa, xb, rec in contours:
            seg_a.append(xa)
            seg_b.append(xb)
            cps.append(ContourPlan(**rec, start=row, stop=row + len(xa)))
            row += len(xa)
        records.append(ShapePlan(**shape, contours=tuple(cps), start=ncont, stop=ncont + len(cps)))
        ncont += len(cps)
    empty = np.zeros((0, 4, 2))
    cs = [c for s in records for c in s.contours]
    return MorphPlan(
        shapes=tuple(records),
        segments_a=_frozen(np.concatenate(seg_a) if seg_a else empty),
        segments_b=_frozen(np.concatenate(seg_b) if seg_b else empty),
        contour_offsets=_frozen(np.array([0] + [c.stop for c in cs], dtype=np.int64)),
        shape_offsets=_frozen(np.array([0] + [s.stop for s in records], dtype=np.int64)),
        closed=_frozen(np.array([c.closed for c in cs], dtype=bool)),
        early=_frozen(np.array([c.early for c in cs], dtype=bool)),
        method=method,
        notes=tuple(notes),
    )


def subdivided(plan: MorphPlan, counts: NDArray[np.int64]) -> MorphPlan:
    """``plan`` with segment row ``r`` split into ``counts[r]`` pieces at ``u = i/counts[r]``
    on both sides, the records' rows renumbered: the same curves, more nodes."""
    from ..geometry.bezier import subcurves

    counts = np.asarray(counts, dtype=np.int64)
    rows = np.repeat(np.arange(len(counts)), counts)
    first = np.cumsum(counts) - counts
    i = np.arange(len(rows)) - first[rows]
    t0 = i / counts[rows]
    t1 = (i + 1) / counts[rows]
    t1[i == counts[rows] - 1] = 1.0
    new_row = np.concatenate([first, [len(rows)]])

    def split(x: NDArray[np.float64]) -> NDArray[np.float64]:
        return _frozen(subcurves(x[rows], t0, t1))

    shapes = []
    for s in plan.shapes:
        cs = tuple(replace(c, start=int(new_row[c.start]), stop=int(new_row[c.stop])) for c in s.contours)
        shapes.append(replace(s, contours=cs))
    return replace(plan, shapes=tuple(shapes), segments_a=split(plan.segments_a), segments_b=split(plan.segments_b),
                   contour_offsets=_frozen(new_row[plan.contour_offsets]))


def unpaired(plan: MorphPlan, contours: Iterable[int]) -> MorphPlan:
    """``plan`` with each of the matched ``contours`` (indices in ``plan.contours``) made
    two: A's side shrinking to the centre of B's, and B's side growing from the centre of
    A's (for a contour that lies inside other contours on one side and not on the other:
    nothing keeps it whole without crossing them)."""
    split = {int(c) for c in contours}
    seg_a, seg_b = plan.segments_a, plan.segments_b
    rows_a: list[NDArray[np.float64]] = []
    rows_b: list[NDArray[np.float64]] = []
    shapes = []
    row = ncont = 0
    index = 0
    for s in plan.shapes:
        records = []
        for c in s.contours:
            xa, xb = seg_a[c.start:c.stop], seg_b[c.start:c.stop]
            if index in split and c.kind == "matched":
                ca, cb = xa.reshape(-1, 2).mean(axis=0), xb.reshape(-1, 2).mean(axis=0)
                halves = [(xa, np.broadcast_to(cb, xb.shape), replace(c, kind="shrinks", pair=(c.pair[0], None),
                                                                       recipe_b=AtPoint(_point(cb)), cost=0.0)),
                          (np.broadcast_to(ca, xa.shape), xb, replace(c, kind="grows", pair=(None, c.pair[1]),
                                                                       recipe_a=AtPoint(_point(ca)), cost=0.0))]
            else:
                halves = [(xa, xb, c)]
            for ya, yb, rec in halves:
                rows_a.append(ya)
                rows_b.append(yb)
                records.append(replace(rec, start=row, stop=row + len(ya)))
                row += len(ya)
            index += 1
        shapes.append(replace(s, contours=tuple(records), start=ncont, stop=ncont + len(records)))
        ncont += len(records)
    cs = [c for s in shapes for c in s.contours]
    empty = np.zeros((0, 4, 2))
    return replace(
        plan, shapes=tuple(shapes),
        segments_a=_frozen(np.concatenate(rows_a) if rows_a else empty),
        segments_b=_frozen(np.concatenate(rows_b) if rows_b else empty),
        contour_offsets=_frozen(np.array([0] + [c.stop for c in cs], dtype=np.int64)),
        shape_offsets=_frozen(np.array([0] + [s.stop for s in shapes], dtype=np.int64)),
        closed=_frozen(np.array([c.closed for c in cs], dtype=bool)),
        early=_frozen(np.array([c.early for c in cs], dtype=bool)))


def flat_opacity(d: Drawing, s: Shape) -> Paint:
    """The shape's paint with its groups' opacity folded in."""
    op = 1.0
    for g in s.groups:
        op *= d.groups[g].opacity
    if op == 1.0:
        return s.paint
    return replace(s.paint, opacity=s.paint.opacity * op)


def closed_for_fill(s: Shape) -> Shape:
    """A filled, unstroked shape with open subpaths: fill closes them implicitly, so the
    morph treats them as closed contours (a closing line where the ends differ)."""
    if s.paint.fill is None or s.paint.stroke is not None or all(c.closed for c in s.contours):
        return s
    out = []
    for c in s.contours:
        if c.closed:
            out.append(c)
            continue
        seg = c.segments
        start, end = seg[0, 0], seg[-1, 3]
        if np.array_equal(start, end):
            out.append(Contour(seg, True))
        else:
            line = np.array([[end, end + (start - end) / 3, start - (start - end) / 3, start]])
            out.append(Contour(np.concatenate([seg, line]), True))
    return replace(s, contours=tuple(out))


def _oriented(c: Contour, role: str, poly: NDArray[np.float64]) -> tuple[Contour, bool]:
    """Outlines positive (clockwise on screen), holes negative (``poly``: ``c`` flattened),
    and whether that reversed it."""
    if not c.closed or role == "open":
        return c, False
    a = signed_area(poly)
    if (role == "outer" and a < 0) or (role == "hole" and a > 0):
        return c.reversed(), True
    return c, False


def _union_box(a: Drawing, b: Drawing) -> tuple[float, float, float, float]:
    """The box around both drawings' contents (their viewBoxes where they have none)."""
    boxes = []
    for d in (a, b):
        x, y, w, h = d.view_box or (0.0, 0.0, d.width, d.height)
        boxes.append(d.bounds() or (x, y, x + w, y + h))
    return (min(x[0] for x in boxes), min(x[1] for x in boxes), max(x[2] for x in boxes), max(x[3] for x in boxes))


def _inside(p: NDArray[np.float64], polys: list[NDArray[np.float64]], fallback: bool = True,
            axis: Mirror | None = None) -> NDArray[np.float64]:
    """``p`` if it lies inside one of the outlines ``polys``; else the point inside them
    nearest it, found on a grid over their box (of two equally near, their middle if it is
    inside; else, unless ``fallback``, ``p`` itself). A contour that grows from, or shrinks to, a
    point does so inside its partner shape's outline, never off the canvas: the affine fit
    that carries it may be made from one small matched pair, and extrapolate far. (Inside
    the outline, not the fill: a hole may well vanish into another hole.)"""
    closed = [q for q in polys if len(q) >= 3]
    if not closed:
        return p

    def filled(pts: NDArray[np.float64]) -> NDArray[np.bool_]:
        return np.asarray((winding_numbers(pts, closed) != 0).any(axis=1))

    if filled(p[None])[0]:
        return p
    allp = np.vstack(closed)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    n = config.LEFTOVER_GRID
    if axis is not None:  # a point on a mirror axis stays on it, if the axis crosses the outlines
        k = 0 if axis.axis == "vertical" else 1
        line = np.tile(p, (4 * n, 1))
        line[:, 1 - k] = np.linspace(lo[1 - k], hi[1 - k], 4 * n + 2)[1:-1]
        line = line[filled(line)]
        if len(line):
            return line[int(np.argmin(np.abs(line[:, 1 - k] - p[1 - k])))]
    gx, gy = np.meshgrid(np.linspace(lo[0], hi[0], n + 2)[1:-1], np.linspace(lo[1], hi[1], n + 2)[1:-1])
    grid = np.column_stack([gx.ravel(), gy.ravel()])
    grid = grid[filled(grid)]
    if not len(grid):
        return centroid(max(closed, key=lambda q: abs(signed_area(q))))
    d = np.hypot(*(grid - p).T)
    near = grid[d <= d.min() * (1 + 1e-9) + 1e-12 * float(np.hypot(*(hi - lo)))]
    if len(near) == 1:
        return near[0]
    # ties: a point on a mirror axis has two nearest, one each side; their middle if it is
    # inside, else none of them (``fallback``: picking one side would break the symmetry)
    mid = near.mean(axis=0)
    return mid if filled(mid[None])[0] else (near[0] if fallback else p)


def _straight(c: Contour) -> Contour:
    """:func:`vecblend.geometry.bezier.straightened`, as a contour."""
    seg = straightened(c.segments, 1e-3)
    return c if seg is c.segments else Contour(seg, c.closed)


def _point_contour(c: Contour, p: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.broadcast_to(p, c.segments.shape).copy()


def _ordered(pairs: list[tuple[int | None, int | None]]) -> list[tuple[int | None, int | None]]:
    """Painting order: A's order, with B-only shapes after the shape that precedes them in B."""
    a_side = sorted([p for p in pairs if p[0] is not None], key=lambda p: p[0] or 0)
    b_only = sorted([p for p in pairs if p[0] is None], key=lambda p: p[1] or 0)
    out = list(a_side)
    for p in b_only:
        j = p[1]
        assert j is not None
        # after the last entry whose B index is below j
        pos = 0
        for k, q in enumerate(out):
            if q[1] is not None and q[1] < j:
                pos = k + 1
        out.insert(pos, p)
    return out


def plan_morph(
    a: Drawing,
    b: Drawing,
    *,
    method: Literal["work", "merge"] = "work",
    pairing: Sequence[tuple[int | None, int | None]] | None = None,
    contour_pairing: Mapping[tuple[int, int], Sequence[tuple[int | None, int | None]]] | None = None,
    pins: object = None,
    align: Any = None,
    alignment: Literal["auto", "match", "none"] = "auto",
    symmetry: Literal["auto", "none"] = "auto",
    as_drawn: bool = True,
    meshes: bool = False,
    plain_mirrors: Collection[tuple[int, int]] = (),
    **params: Any,
) -> MorphPlan:
    """Plan the morph from ``a`` to ``b`` (see :func:`vecblend.morph` for the arguments).

    ``align``: a warp carrying A onto B (a feature morph's full warp): pairing and matching
    see A so carried, and ``pins`` are then in B's coordinates on both sides. Otherwise,
    with ``alignment="auto"`` or ``"match"``, each shape pair's contours are paired and
    matched with A's shape carried onto B's by the affine map that fits them, when one does
    (:func:`vecblend.correspondence.align.estimate_alignment`); ``"none"`` matches them
    where they are drawn. ``symmetry="auto"`` keeps shapes that are both mirror-symmetric
    about the same axis so in every frame (:mod:`vecblend.correspondence.symmetry`).
    ``as_drawn``: contour pairs whose nodes already correspond
    (:func:`~vecblend.correspondence.pairing.points_correspond`) are kept point for point;
    ``False`` matches them like any other pair. ``meshes``: the frames will move on meshes
    (a mesh path): a symmetric correspondence whose straight-line frames knot is kept, and
    marked (``ShapePlan.mirror_knots``), for its mesh's frames to be made symmetric
    (:mod:`vecblend.morph.mirror`); otherwise, and for the shape pairs ``(a, b)`` in
    ``plain_mirrors`` (whose symmetric frames knot more), the search's own correspondence
    replaces it."""
    from ..options import choice

    choice("alignment", alignment, ALIGNMENTS)
    choice("symmetry", symmetry, ("auto", "none"))
    pin_list = as_pins(pins)
    used: set[int] = set()
    notes: list[str] = []
    if any(s.groups for s in a.shapes) or any(s.groups for s in b.shapes):
        notes.append("group opacity folded into each shape's opacity; clip groups dropped")
    a = a.replace(shapes=tuple(closed_for_fill(s) for s in a.shapes))
    b = b.replace(shapes=tuple(closed_for_fill(s) for s in b.shapes))
    if align is not None:
        from ..warp.apply import warp_compatible

        def carried(c: Contour) -> Contour:
            return Contour(warp_compatible(c.segments, align), c.closed)
    else:
        def carried(c: Contour) -> Contour:
            return c
    a_seen = a if align is None else a.replace(shapes=tuple(
        Shape(tuple(carried(c) for c in s.contours), s.paint, s.transform, s.groups, s.id) for s in a.shapes))
    flat_a = [flatten_all(s.contours) for s in a.shapes]
    flat_b = [flatten_all(s.contours) for s in b.shapes]
    seen_flat = flat_a if align is None else [flatten_all(s.contours) for s in a_seen.shapes]
    infos_a = [shape_info(a_seen, s, f) for s, f in zip(a_seen.shapes, seen_flat)]
    infos_b = [shape_info(b, s, f) for s, f in zip(b.shapes, flat_b)]
    pairs = _shape_pairs(a, b, infos_a, infos_b, pairing)
    overrides = _contour_overrides(contour_pairing, pairs, a, b)
    shapes = []
    box: list[tuple[float, float, float, float]] = []  # both drawings' box, when a leftover needs it

    def union_box() -> tuple[float, float, float, float]:
        if not box:
            box.append(_union_box(a, b))
        return box[0]

    for i, j in _ordered(pairs):
        if i is not None and j is not None:
            shapes.append(_pair_shape(a, b, i, j, infos_a[i], infos_b[j], method, params, pin_list, used, carried,
                                      overrides.get((i, j)), a_seen.shapes[i], flat_a[i], flat_b[j],
                                      alignment != "none" and align is None, symmetry == "auto", union_box,
                                      as_drawn, meshes and (i, j) not in plain_mirrors))
        elif i is not None:
            shapes.append(_lone_shape(a, i, True, infos_a[i].roles))
        else:
            assert j is not None
            shapes.append(_lone_shape(b, j, False, infos_b[j].roles))
    for pin in pin_list:
        if pin.required and pin.index not in used:
            raise CorrespondenceError(f"{pin.describe()} lies on no matched contour of A")
    return _assemble(shapes, method, notes)


def _shape_pairs(a: Drawing, b: Drawing, infos_a: list[ShapeInfo], infos_b: list[ShapeInfo],
                 pairing: Sequence[tuple[int | None, int | None]] | None) -> list[tuple[int | None, int | None]]:
    """The caller's pairs, then automatic pairs among the shapes they leave out."""
    m, n = len(a.shapes), len(b.shapes)
    fixed: list[tuple[int | None, int | None]] = []
    used_a: set[int] = set()
    used_b: set[int] = set()
    for p in pairing or ():
        i, j = p
        if (i is not None and not 0 <= i < m) or (j is not None and not 0 <= j < n):
            raise ValueError(f"pairing {p!r} names a shape that does not exist (A has {m}, B has {n})")
        if i in used_a or j in used_b:
            raise ValueError(f"pairing {p!r} uses a shape twice")
        fixed.append((i, j))
        if i is not None:
            used_a.add(i)
        if j is not None:
            used_b.add(j)
    rest_a = [i for i in range(m) if i not in used_a]
    rest_b = [j for j in range(n) if j not in used_b]
    sub = pair_shapes([a.shapes[i] for i in rest_a], [b.shapes[j] for j in rest_b],
                      [infos_a[i] for i in rest_a], [infos_b[j] for j in rest_b])
    auto: list[tuple[int | None, int | None]] = [(rest_a[i], rest_b[j]) for i, j in sub]
    paired_a = {i for i, _ in auto} | used_a
    paired_b = {j for _, j in auto} | used_b
    out = fixed + auto
    out += [(i, None) for i in range(m) if i not in paired_a]
    out += [(None, j) for j in range(n) if j not in paired_b]
    return out


def _pinned_correspondence(ca: Contour, cb: Contour, method: Literal["work", "merge"], kw: dict[str, Any],
                           pins: Pins, required: bool) -> tuple[Correspondence, Pins]:
    """The correspondence of two contours through the pins (``(k, 2, 2)`` points, A's then
    B's, chosen for this pair); pins that cannot all be kept (they cross) are an error when
    ``required`` (the caller's), else dropped (feature points). Also the pins kept."""
    from ..correspondence.core import correspond

    if len(pins):
        try:
            corr = correspond(ca, cb, method=method, pins=[(tuple(p[0]), tuple(p[1])) for p in pins], **kw)
            return corr, pins
        except CorrespondenceError:
            if required:
                raise
    return correspond(ca, cb, method=method, **kw), _NO_PINS


def _contour_pins(pins: list[Pin], i: int, sa: Shape, flat_seen: list[NDArray[np.float64]],
                  used: set[int]) -> dict[int, list[tuple[Pin, NDArray[np.float64]]]]:
    """The pins of shape ``i`` of A, by the contour of A each applies to (see
    :mod:`vecblend.morph.pins`), each with its A point (node indices resolved)."""
    out: dict[int, list[tuple[Pin, NDArray[np.float64]]]] = {}
    for pin in pins:
        if pin.shape is not None and pin.shape != i:
            continue
        if pin.contour is not None:
            if pin.shape is None and i != 0:
                continue  # a contour named without its shape: shape 0
            if pin.contour >= len(sa.contours):
                raise CorrespondenceError(f"{pin.describe()}: shape {i} of A has {len(sa.contours)} contours")
            p = pin.contour
        else:
            pt = np.array(pin.a, dtype=np.float64)
            best = None
            for k, f in enumerate(flat_seen):
                lo, hi = f.min(axis=0), f.max(axis=0)
                reach = 0.03 * float(np.hypot(*(hi - lo))) or 1.0
                d = float(np.hypot(*(f - pt).T).min())
                if d <= reach and (best is None or d < best[0]):
                    best = (d, k)
            if best is None:
                continue
            p = best[1]
        if isinstance(pin.a, int):
            nodes = sa.contours[p].segments[:, 0]
            if pin.a >= len(nodes):
                raise CorrespondenceError(f"{pin.describe()}: contour {p} of shape {i} of A has {len(nodes)} nodes")
            a_pt = nodes[pin.a].copy()
        else:
            a_pt = np.array(pin.a, dtype=np.float64)
        out.setdefault(p, []).append((pin, a_pt))
        used.add(pin.index)
    return out


def _b_point(pin: Pin, cb: Contour, q: int, j: int) -> NDArray[np.float64]:
    """A pin's B point on contour ``q`` of shape ``j`` of B (a node index resolved)."""
    if isinstance(pin.b, int):
        nodes = cb.segments[:, 0]
        if pin.b >= len(nodes):
            raise CorrespondenceError(f"{pin.describe()}: contour {q} of shape {j} of B, its partner, has "
                                      f"{len(nodes)} nodes")
        return nodes[pin.b].copy()
    return np.array(pin.b, dtype=np.float64)


def _axis_crossings(ring: NDArray[np.float64], m: Mirror) -> NDArray[np.float64]:
    """Where a closed polygon crosses the mirror's axis: its first and last crossing along
    the axis, ``(2, 2)`` (empty when it does not cross)."""
    k = 0 if m.axis == "vertical" else 1  # the coordinate the axis fixes
    p, q = ring, np.roll(ring, -1, axis=0)
    dp, dq = p[:, k] - m.at, q[:, k] - m.at
    hit = (dp * dq <= 0) & (dp != dq)
    if not hit.any():
        return np.zeros((0, 2))
    f = dp[hit] / (dp[hit] - dq[hit])
    pts = p[hit] + f[:, None] * (q[hit] - p[hit])
    along = pts[:, 1 - k]
    return pts[[int(np.argmin(along)), int(np.argmax(along))]]


def _axis_pins(ra: NDArray[np.float64], rb: NDArray[np.float64], ma: Mirror, mb: Mirror) -> Pins:
    """Pins from a self-symmetric contour's axis crossings in A to its partner's in B, the
    first along the axis to the first and the last to the last (none when either does
    not cross it twice)."""
    xa, xb = _axis_crossings(ra, ma), _axis_crossings(rb, mb)
    if len(xa) != 2 or len(xb) != 2 or np.allclose(xa[0], xa[1]) or np.allclose(xb[0], xb[1]):
        return _NO_PINS
    return np.stack([xa, xb], axis=1)


def _symmetry(flat_a: list[NDArray[np.float64]], flat_b: list[NDArray[np.float64]], closed_a: list[bool],
              closed_b: list[bool], moments_a: Any, moments_b: Any) -> tuple[Mirror, Mirror, list[int], list[int]] | None:
    """The mirror both shapes share (the same axis through each one's box) and, per
    contour, the contour that is its mirror image; None when they share none."""
    if not (all(closed_a) and all(closed_b)) or not flat_a or not flat_b:
        return None
    for axis in ("vertical", "horizontal"):
        ma = mirror_of(flat_a, axis, moments_a)
        mb = mirror_of(flat_b, axis, moments_b) if ma is not None else None
        if ma is None or mb is None:
            continue
        perm_a, perm_b = mirror_partners(flat_a, ma), mirror_partners(flat_b, mb)
        if perm_a is not None and perm_b is not None:
            return ma, mb, perm_a, perm_b
    return None


def _contour_overrides(contour_pairing: Mapping[tuple[int, int], Sequence[tuple[int | None, int | None]]] | None,
                       pairs: list[tuple[int | None, int | None]], a: Drawing,
                       b: Drawing) -> dict[tuple[int, int], list[tuple[int, int]]]:
    """The caller's contour pairs per shape pair, checked."""
    out: dict[tuple[int, int], list[tuple[int, int]]] = {}
    if not contour_pairing:
        return out
    paired = {(i, j) for i, j in pairs if i is not None and j is not None}
    for key, cps in contour_pairing.items():
        i, j = key
        if (i, j) not in paired:
            raise ValueError(f"contour_pairing names shapes {key!r}, which are not paired (pairs: {sorted(paired)})")
        m, n = len(a.shapes[i].contours), len(b.shapes[j].contours)
        seen_a: set[int] = set()
        seen_b: set[int] = set()
        chosen = []
        for p, q in cps:
            if (p is not None and not 0 <= p < m) or (q is not None and not 0 <= q < n):
                raise ValueError(f"contour pair {(p, q)!r} of shapes {key!r}: shape {i} of A has {m} contours, "
                                 f"shape {j} of B has {n}")
            if p in seen_a or q in seen_b:
                raise ValueError(f"contour pair {(p, q)!r} of shapes {key!r} uses a contour twice")
            if p is not None:
                seen_a.add(p)
            if q is not None:
                seen_b.add(q)
            if p is not None and q is not None:
                if a.shapes[i].contours[p].closed != b.shapes[j].contours[q].closed:
                    raise ValueError(f"contour pair {(p, q)!r} of shapes {key!r} pairs an open contour with a closed one")
                chosen.append((p, q))
        out[(i, j)] = chosen
    return out


def _leaves_early(role: str, fill_rule: str) -> bool:
    """Unmatched holes (and, under evenodd, any unmatched contour) cross their moving
    siblings if they take the whole morph to vanish; they go in the first half instead."""
    return role == "hole" or fill_rule == "evenodd"


def _point(p: NDArray[np.float64]) -> tuple[float, float]:
    return (float(p[0]), float(p[1]))


_Planned = tuple[NDArray[np.float64], NDArray[np.float64], dict[str, Any]]
_NO_PINS = np.zeros((0, 2, 2))
_NO_PINS.flags.writeable = False


def _pair_shape(a: Drawing, b: Drawing, i: int, j: int, ia: ShapeInfo, ib: ShapeInfo, method: Literal["work", "merge"],
                params: dict[str, Any], pins: list[Pin], used: set[int], carried: Any,
                override: list[tuple[int, int]] | None,
                seen: Shape, flat_a: list[NDArray[np.float64]],
                flat_b: list[NDArray[np.float64]], auto_align: bool,
                keep_symmetry: bool,
                union_box: Callable[[], tuple[float, float, float, float]],
                trust_nodes: bool = True, keep_knotted_mirror: bool = False,
                halving: bool = True) -> tuple[dict[str, Any], list[_Planned]]:
    """The contours of one shape pair. ``carried`` takes a contour of A to where pairing
    and matching see it (with features: aligned onto B), and ``seen`` is shape i of A so
    carried. With ``auto_align``, the alignment of the two shapes is estimated and A's
    contours are carried by it too. ``trust_nodes``: pairs whose nodes already correspond
    are kept as drawn (else matched like any other). ``keep_knotted_mirror``: a symmetric
    correspondence whose straight-line frames knot is kept (a mesh path follows).
    ``halving``: symmetric shapes whose contours cannot pair symmetrically may have their
    outlines on the axis cut in two (:func:`_halved`; the plan made again with them)."""
    sa, sb = a.shapes[i], b.shapes[j]
    oa = [_oriented(c, r, f) for c, r, f in zip(sa.contours, ia.roles, flat_a)]
    ob = [_oriented(c, r, f) for c, r, f in zip(sb.contours, ib.roles, flat_b)]
    ca, cb = [c for c, _ in oa], [c for c, _ in ob]
    rev_a, rev_b = [r for _, r in oa], [r for _, r in ob]
    al = NO_ALIGNMENT
    signs_a = [-1.0 if r == "hole" else 1.0 for r in ia.roles]
    signs_b = [-1.0 if r == "hole" else 1.0 for r in ib.roles]
    # both shapes' area moments, for the alignment and the symmetry test alike
    moments = (area_moments(flat_a, signs_a), area_moments(flat_b, signs_b)) if auto_align or keep_symmetry else None
    if auto_align:
        al = estimate_alignment(flat_a, flat_b, signs_a, signs_b, [c.closed for c in sa.contours],
                                [c.closed for c in sb.contours], moments)
    if al.aligned:
        m = al.matrix
        feature_carried = carried

        def carried(c: Contour) -> Contour:
            return feature_carried(c).transformed(m)

        seen = Shape(tuple(carried(c) for c in sa.contours), sa.paint, sa.transform, sa.groups, sa.id)
        ia = replace(shape_info(b, seen, [apply_affine(m, f) for f in flat_a]), roles=ia.roles)
    # the pins, by the contour of A they hold (found where A's contours are drawn, or, with
    # features, where the features carry them: the feature pins are in those coordinates)
    featured = carried(sa.contours[0]) is not sa.contours[0] and not al.aligned
    by_contour = _contour_pins(pins, i, seen if featured else sa,
                               flatten_all(list(seen.contours)) if featured else flat_a, used)
    sym = None
    if keep_symmetry and override is None and not al.aligned and carried(sa.contours[0]) is sa.contours[0]:
        assert moments is not None
        sym = _symmetry(flat_a, flat_b, [c.closed for c in sa.contours], [c.closed for c in sb.contours], *moments)
    if sym is not None:
        # straight segments traced evenly (editors write lines with handles off the thirds,
        # and a blend pairs points by parameter: the uneven side would bend, the other not)
        ca, cb = [_straight(c) for c in ca], [_straight(c) for c in cb]
        cpairs = symmetric_pairs(contour_costs(ia, ib), sym[2], sym[3], config.PAIR_UNMATCHED)
        if not any(ia.roles[p] == "outer" for p, _ in cpairs) and "outer" in ia.roles and "outer" in ib.roles:
            # the outlines cannot pair symmetrically: on the axis on one side, in couples on
            # the other, unless the ones on the axis are cut in two
            halved = _halved(a, b, i, j, ia, ib, sym) if halving and not pins else None
            if halved is not None:
                a2, b2, ia2, ib2, flat_a2, flat_b2, cuts_a, cuts_b = halved
                made = _pair_shape(a2, b2, i, j, ia2, ib2, method, params, pins, used, carried, override,
                                   a2.shapes[i], flat_a2, flat_b2, auto_align, keep_symmetry, union_box, trust_nodes,
                                   keep_knotted_mirror, halving=False)
                made[0].update(halved_a=cuts_a, halved_b=cuts_b)
                return made
            sym, cpairs = None, pair_contours(ia, ib)
    else:
        cpairs = pair_contours(ia, ib) if override is None else list(override)
    cpairs = sorted(cpairs)  # A's contour order
    planned: list[_Planned] = []
    # compatible masters keep their contours as drawn (direction and start), but only all
    # together: turning some contours and not others would break the fill's winding
    as_drawn = trust_nodes and len(sa.contours) == len(sb.contours) == len(cpairs) and all(
        points_correspond(seen.contours[p], sb.contours[q]) for p, q in cpairs)
    matched: dict[tuple[int, int], tuple[Correspondence, Pins]] = {}
    axis_matched: dict[tuple[int, int], dict[str, Any]] = {}  # matched through the axis: their options
    for p, q in cpairs:
        # (a pair whose nodes happen to correspond is kept as drawn, except in a symmetric
        # shape: its nodes' correspondence need not commute with the mirror, and the
        # symmetric averaging below makes one that does)
        if not as_drawn and not (trust_nodes and sym is None and points_correspond(carried(ca[p]), cb[q])):
            kw = dict(params)
            if not ca[p].closed:
                kw.setdefault("allow_reverse", True)
            if al.aligned:
                kw["overlaid"] = True
            mine = by_contour.get(p, [])
            pts = np.zeros((len(mine), 2, 2))
            for k, (pin, a_pt) in enumerate(mine):
                pts[k, 0] = apply_affine(al.matrix, a_pt) if al.aligned else a_pt
                pts[k, 1] = _b_point(pin, sb.contours[q], q, j)
            required = any(pin.required for pin, _ in mine)
            if sym is not None and not len(pts) and sym[2][p] == p and sym[3][q] == q:
                # a contour that is its own mirror image, on both sides: matched through
                # its crossings of the axis, so that its two halves match as mirror images
                # of each other (then averaged with their mirror image, they agree)
                corr, _ = _pinned_correspondence(carried(ca[p]), cb[q], method, kw,
                                                 _axis_pins(flat_a[p], flat_b[q], sym[0], sym[1]), False)
                matched[(p, q)] = (corr, _NO_PINS)  # (no pins of the caller's)
                axis_matched[(p, q)] = kw
                continue
            matched[(p, q)] = _pinned_correspondence(carried(ca[p]), cb[q], method, kw, pts, required)
    mirrored = _mirrored_pieces(matched, ca, cb, sym) if sym is not None else {}

    def build(mirrored: dict[tuple[int, int], tuple[list[Piece], list[Piece]]]) -> list[_Planned]:
        out: list[_Planned] = []
        for p, q in cpairs:
            flip_a, flip_b = rev_a[p], rev_b[q]
            cost = 0.0  # compatible already: no correspondence to pay for
            used = _NO_PINS
            ra: Recipe
            rb: Recipe
            if as_drawn:
                # compatible masters: the points already correspond, as drawn (direction and
                # start kept, so the in-between has the masters' structure)
                xa, xb = sa.contours[p], sb.contours[q]
                ra, rb = FromContour(p, False, None), FromContour(q, False, None)
            elif (p, q) not in matched:
                xa, xb = ca[p], cb[q]
                ra, rb = FromContour(p, flip_a, None), FromContour(q, flip_b, None)
            else:
                # matched where A is aligned to B (same segments, so the pieces cut A itself)
                corr, used = matched[(p, q)]
                cost = float(corr.cost)
                if (p, q) in mirrored:
                    pa, pb = mirrored[(p, q)]
                    rev = False
                else:
                    pa, pb, rev = compatible_pieces(carried(ca[p]), cb[q], corr)
                xa, xb = cut(ca[p], pa), cut(cb[q].reversed() if rev else cb[q], pb)
                ra, rb = FromContour(p, flip_a, tuple(pa)), FromContour(q, flip_b != rev, tuple(pb))
            out.append((xa.segments, xb.segments, dict(kind="matched", closed=xa.closed, pair=(p, q), cost=cost,
                                                       early=False, pins=used, recipe_a=ra, recipe_b=rb,
                                                       role=ia.roles[p])))
        return out

    # where leftover contours may grow from or shrink to: inside the other side's outlines
    outlines_a = [f for f, r in zip(flat_a, ia.roles) if r == "outer"]
    outlines_b = [f for f, r in zip(flat_b, ib.roles) if r == "outer"]

    # and never outside both drawings' boxes together (computed once per plan, when needed:
    # the bounds of every shape of both drawings)
    def place(p: NDArray[np.float64], outlines: list[NDArray[np.float64]], inside: bool,
              axis: Mirror | None = None) -> NDArray[np.float64]:
        box = union_box()
        out_of_box = not (box[0] <= p[0] <= box[2] and box[1] <= p[1] <= box[3])
        return _inside(p, outlines, fallback=out_of_box, axis=axis) if inside or out_of_box else p

    def with_leftovers(planned: list[_Planned], inside: bool = True,
                       mirror: tuple[Mirror, Mirror, list[int], list[int]] | None = None) -> list[_Planned]:
        """``planned`` (the matched contours) with the leftover ones; with ``mirror``, a
        leftover on the axis stays on it and mirror-image leftovers go to mirror-image
        points."""
        planned = list(planned)
        fwd = back = None
        done_a = {p for p, _ in cpairs}
        done_b = {q for _, q in cpairs}
        if planned and (len(done_a) < len(ca) or len(done_b) < len(cb)):  # only unmatched contours need it
            src = np.vstack([x[0][:, 0] for x in planned])
            dst = np.vstack([x[1][:, 0] for x in planned])
            fwd, back = fit_affine(src, dst), fit_affine(dst, src)

        def point(fit: Affine | None, c: Contour, k: int, outlines: list[NDArray[np.float64]], done: dict[int, Any],
                  side: int) -> NDArray[np.float64]:
            cen = centroid(flatten(c))
            if fit is None:
                return cen
            if mirror is None:
                return place(apply_affine(fit, cen), outlines, inside)
            m_other, perm = (mirror[1], mirror[2]) if side == 0 else (mirror[0], mirror[3])
            if perm[k] in done:  # the mirror image of its partner's point
                return apply_affine(m_other.matrix, done[perm[k]])
            target = apply_affine(fit, cen)
            if perm[k] == k:  # on the axis: on the other side's axis too
                target = np.array(target, dtype=np.float64)
                target[0 if m_other.axis == "vertical" else 1] = m_other.at
                return place(target, outlines, inside, m_other)
            return place(target, outlines, inside)

        # mirror images' nodes within the drawings' symmetry are one node (mirror_cuts)
        mirror_tol = config.SYMMETRY_TOLERANCE * max(
            float(np.hypot(*np.ptp(np.vstack(f), axis=0))) for f in (flat_a, flat_b)) if mirror is not None else 0.0
        # A's leftovers shrink to a point of B's shape, B's grow from a point of A's
        for side, (cs, done, fit, outlines, info, paint, rev) in enumerate((
                (ca, done_a, fwd, outlines_b, ia, sa.paint, rev_a), (cb, done_b, back, outlines_a, ib, sb.paint, rev_b))):
            placed: dict[int, Any] = {}
            for k, c in enumerate(cs):
                if k in done:
                    continue
                at = point(fit, c, k, outlines, placed, side)
                placed[k] = at
                pieces = None
                if mirror is not None and c.closed:  # cut at its mirror image's nodes too
                    perm, m_side = (mirror[2], mirror[0]) if side == 0 else (mirror[3], mirror[1])
                    pieces = tuple(mirror_cuts(c, cs[perm[k]], m_side, mirror_tol))
                    c = cut(c, list(pieces))
                own, dot = FromContour(k, rev[k], pieces), AtPoint(_point(at))
                rec = dict(closed=c.closed, cost=0.0, role=info.roles[k], pins=_NO_PINS,
                           early=_leaves_early(info.roles[k], paint.fill_rule))
                if side == 0:
                    planned.append((c.segments, _point_contour(c, at), dict(
                        rec, kind="shrinks", pair=(k, None), recipe_a=own, recipe_b=dot)))
                else:
                    planned.append((_point_contour(c, at), c.segments, dict(
                        rec, kind="grows", pair=(None, k), recipe_a=dot, recipe_b=own)))
        return planned

    rule = sa.paint.fill_rule
    knotted = None

    def tangles(planned: list[_Planned]) -> int:
        nonlocal knotted
        if knotted is None:  # the more knotted of the two drawings, as drawn
            knotted = max(_knots([_ring_points(c.segments) for c in ca if c.closed], rule),
                          _knots([_ring_points(c.segments) for c in cb if c.closed], sb.paint.fill_rule))
        return _tangles(planned, rule, knotted)

    matched_planned = build(mirrored)
    planned = with_leftovers(matched_planned, mirror=sym if mirrored else None)
    mirror_knots = False
    if mirrored:
        # averaging two good correspondences can make a worse one (a fold, or a contour
        # crossing its sibling, where the two disagree most): the symmetric contours are
        # kept only when their straight frames do not knot: a symmetric shape keeps the
        # straight path, where the search's own contours can take a mesh that never knots —
        # unless a mesh path follows, whose frames are then made symmetric themselves
        mirror_knots = tangles(planned) > 0
        if mirror_knots and not keep_knotted_mirror:
            for (p, q), kw in axis_matched.items():  # the search's own correspondence, unpinned
                matched[(p, q)] = _pinned_correspondence(carried(ca[p]), cb[q], method, kw, _NO_PINS, False)
            plain = with_leftovers(build({}))
            planned, matched_planned = plain, plain[:len(matched_planned)]
            sym = None
    moved = [x for x in planned[len(matched_planned):]]
    # a contour shrinking to (or growing from) a point is a scaled copy of itself at every
    # t: it crosses nothing new unless windings differ (holes) or the rule is evenodd
    one_winding = sa.paint.fill_rule == sb.paint.fill_rule == "nonzero" and "hole" not in ia.roles + ib.roles
    if moved and not one_winding:
        # a leftover moved inside its partner's outline may cross what it did not cross
        # before: moved only where that knots no more often (or it would leave the canvas)
        free = with_leftovers(matched_planned, inside=False, mirror=sym if mirrored else None)
        if any(not np.array_equal(x[0], y[0]) or not np.array_equal(x[1], y[1]) for x, y in zip(moved, free[
                len(matched_planned):])) and tangles(planned) > tangles(free):
            planned = free
    shape = dict(a=i, b=j, paint_a=flat_opacity(a, sa), paint_b=flat_opacity(b, sb), transform_a=sa.transform,
                 transform_b=sb.transform, fade=None, id=sa.id or sb.id, alignment=al,
                 mirror=sym[0].axis if sym is not None and mirrored else None,
                 mirror_knots=sym is not None and bool(mirrored) and mirror_knots)
    return shape, planned


def _halved(a: Drawing, b: Drawing, i: int, j: int, ia: ShapeInfo, ib: ShapeInfo,
            sym: tuple[Mirror, Mirror, list[int], list[int]]) -> tuple[
                Drawing, Drawing, ShapeInfo, ShapeInfo, list[NDArray[np.float64]], list[NDArray[np.float64]],
                AxisCut | None, AxisCut | None] | None:
    """Shapes ``a.shapes[i]`` and ``b.shapes[j]`` (symmetric about ``sym``'s axes) with the
    side whose outlines lie on the axis, when the other side has none there, cut in two
    along it (:class:`AxisCut`): the drawings so changed, the shapes' pairing features and
    flattened contours, and the cut per side. None when that does not let the outlines
    pair symmetrically, when a contour on the axis crosses it other than twice, or the
    shape is stroked (its cuts would show)."""
    sides = [(a, i, ia, sym[0], sym[2]), (b, j, ib, sym[1], sym[3])]
    on_axis = [[c for c, q in enumerate(perm) if q == c] for _, _, _, _, perm in sides]
    outer = [any(info.roles[c] == "outer" for c in on_axis[n]) for n, (_, _, info, _, _) in enumerate(sides)]
    out: list[tuple[Drawing, ShapeInfo, list[NDArray[np.float64]], AxisCut | None]] = []
    for side, (d, k, info, m, _) in enumerate(sides):
        shape = d.shapes[k]
        if not outer[side] or outer[1 - side]:
            out.append((d, info, flatten_all(shape.contours), None))
            continue
        if shape.paint.stroke is not None:
            return None
        halves = axis_halves(shape.contours, on_axis[side], m)
        if halves is None:
            return None
        cut = AxisCut(tuple(on_axis[side]), tuple(halves), len(shape.contours))
        cut_shape = replace(shape, contours=cut.apply(shape.contours, m))
        drawing = d.replace(shapes=d.shapes[:k] + (cut_shape,) + d.shapes[k + 1:])
        flat = flatten_all(cut_shape.contours)
        before = sum(signed_area(flatten(shape.contours[c])) for c in on_axis[side])
        after = sum(signed_area(f) for f in flat[len(flat) - len(halves):])
        if abs(after - before) > 1e-6 * max(abs(before), 1e-300):
            return None  # (the pieces would not fill what the contours filled)
        out.append((drawing, shape_info(drawing, cut_shape, flat), flat, cut))
    (a2, ia2, fa, cut_a), (b2, ib2, fb, cut_b) = out
    if cut_a is None and cut_b is None:
        return None
    signs = [[-1.0 if r == "hole" else 1.0 for r in info.roles] for info in (ia2, ib2)]
    sym2 = _symmetry(fa, fb, [True] * len(fa), [True] * len(fb), area_moments(fa, signs[0]),
                     area_moments(fb, signs[1]))
    if sym2 is None:
        return None
    cpairs = symmetric_pairs(contour_costs(ia2, ib2), sym2[2], sym2[3], config.PAIR_UNMATCHED)
    if not any(ia2.roles[p] == "outer" for p, _ in cpairs):
        return None
    return a2, b2, ia2, ib2, fa, fb, cut_a, cut_b


def _mirrored_pieces(matched: dict[tuple[int, int], tuple[Correspondence, Pins]], ca: list[Contour],
                     cb: list[Contour], sym: tuple[Mirror, Mirror, list[int], list[int]]) -> dict[
                         tuple[int, int], tuple[list[Piece], list[Piece]]]:
    """Pieces for the matched contour pairs whose correspondence is made to commute with
    the shapes' mirror (:func:`vecblend.correspondence.symmetry.symmetric_locations`): each
    pair with its mirror-image pair (itself, on the axis). Pairs with pins, or whose
    positions do not mirror, keep their own."""
    ma, mb, perm_a, perm_b = sym
    out: dict[tuple[int, int], tuple[list[Piece], list[Piece]]] = {}
    for (p, q), (corr, used) in matched.items():
        partner = (perm_a[p], perm_b[q])
        if (p, q) in out or partner not in matched or len(used) or len(matched[partner][1]):
            continue
        if not ca[p].closed or corr.reversed or matched[partner][0].reversed:
            continue
        try:
            locs1 = matched_locations(corr, len(ca[p]), len(cb[q]))
            locs2 = matched_locations(matched[partner][0], len(ca[partner[0]]), len(cb[partner[1]]))
        except IncompatibleError:
            continue
        got = None
        for repair in (True, False):  # (places repaired to mirror one another; else as found)
            both = symmetric_locations(locs1, locs2, ca[p], cb[q], ca[partner[0]], cb[partner[1]], ma, mb, repair)
            if both is None:
                break
            try:  # (not simplified: joining pieces greedily would not join mirror images alike)
                got = (pieces_from_locations(both[0], len(ca[p]), len(cb[q]), True, simplify=False),
                       pieces_from_locations(both[1], len(ca[partner[0]]), len(cb[partner[1]]), True, simplify=False))
                break
            except IncompatibleError:
                continue
        if got is None:
            continue
        first, second = got
        out[(p, q)] = first
        out[partner] = second if partner != (p, q) else first
    return out


def _ring_points(seg: NDArray[np.float64]) -> NDArray[np.float64]:
    """Eight points per segment of a (k, 4, 2) contour, in order."""
    t = np.arange(8)[:, None, None] / 8.0
    u = 1.0 - t
    pts = u**3 * seg[:, 0] + 3 * u * u * t * seg[:, 1] + 3 * u * t * t * seg[:, 2] + t**3 * seg[:, 3]
    return pts.transpose(1, 0, 2).reshape(-1, 2)


def _knots(rings: list[NDArray[np.float64]], fill_rule: str) -> int:
    """Rings crossing themselves, and two crossing where it changes what is filled (under
    evenodd always, under nonzero when their windings differ)."""
    import shapely

    if not rings:
        return 0
    eps = 1e-9 * max(float(np.ptp(np.vstack(rings), axis=0).max()), 1e-300)
    rings = [r for r in (_distinct(r, eps) for r in rings) if len(r) >= 3]  # points are not rings
    geoms = [shapely.LinearRing(r) for r in rings]
    areas = [signed_area(r) for r in rings]
    n = sum(not g.is_simple for g in geoms)
    for i in range(len(geoms)):
        for j in range(i + 1, len(geoms)):
            if (fill_rule == "evenodd" or (areas[i] > 0) != (areas[j] > 0)) and geoms[i].crosses(geoms[j]):
                n += 1
    return n


def _tangles(planned: list[_Planned], fill_rule: str, base: int) -> int:
    """How many of the linear frames t = 0.1, ..., 0.9 of a shape's planned contours have
    more knots (:func:`_knots`) than ``base``, the more knotted of the two drawings."""
    ends = [(_ring_points(xa), _ring_points(xb), rec) for xa, xb, rec in planned if rec["closed"]]

    def local(w: float, rec: dict[str, Any]) -> float:  # the early contours' own time (as sampled)
        if rec["early"]:
            return min(1.0, 2.0 * w) if rec["kind"] == "shrinks" else max(0.0, 2.0 * w - 1.0)
        return w

    return sum(_knots([(1 - local(w, rec)) * fa + local(w, rec) * fb for fa, fb, rec in ends], fill_rule) > base
               for w in np.linspace(0.1, 0.9, 9))


def _distinct(ring: NDArray[np.float64], eps: float) -> NDArray[np.float64]:
    """A ring without its runs of points within ``eps`` of each other: the pieces that
    collapse to a point would otherwise make rounding-size zigzags that count as crossings."""
    step = np.hypot(*np.diff(np.vstack([ring[-1:], ring]), axis=0).T)
    keep = step > eps
    return ring[keep] if keep.any() else ring[:1]


def _lone_shape(d: Drawing, k: int, in_a: bool, roles: list[str]) -> tuple[dict[str, Any], list[_Planned]]:
    """A shape without a partner: it shrinks to its contours' centroids and fades out (in
    A), or grows from them and fades in (in B)."""
    s = d.shapes[k]
    planned: list[_Planned] = []
    for k2, c in enumerate(s.contours):
        cen = centroid(flatten(c))
        pt = _point_contour(c, cen)
        own: Recipe = FromContour(k2, False, None)
        point: Recipe = AtPoint(_point(cen))
        planned.append((c.segments if in_a else pt, pt if in_a else c.segments, dict(
            kind="shrinks" if in_a else "grows", closed=c.closed, pair=(k2, None) if in_a else (None, k2), cost=0.0,
            role=roles[k2],
            early=False, pins=_NO_PINS, recipe_a=own if in_a else point, recipe_b=point if in_a else own)))
    p = flat_opacity(d, s)
    shape = dict(a=k if in_a else None, b=None if in_a else k, paint_a=p, paint_b=p, transform_a=s.transform,
                 transform_b=s.transform, fade="out" if in_a else "in", id=s.id)
    return shape, planned
