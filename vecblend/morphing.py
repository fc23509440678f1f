"""Morphing whole drawings: pair, align, make compatible, then blend on a schedule.

The pipeline of the course notes (Gomes, Darsa, Costa & Velho): a morph is a geometric
alignment followed by a blend of shape and attributes, each on its own timing.

1. Shapes of A pair with shapes of B, and contours within paired shapes with each other
   (:mod:`vecblend.correspondence.pairing`). Contours are oriented first — outlines one way,
   holes the other, as their fill rule makes them — so an outline never pairs with a hole
   and nothing turns inside out.
2. Each contour pair is matched (``method``: least work or circle projection) and rebuilt
   as compatible outlines (:func:`vecblend.correspondence.compatible.make_compatible`).
3. Unmatched contours grow from or shrink to a point: the point where the shape's matched
   contours carry the contour's centroid (the least-squares affine map between the
   matched outlines), so a vanishing hole stays inside its moving outline; a contour with
   no matched sibling uses its own centroid. Unmatched shapes shrink to their centroid
   and fade out (or grow and fade in).
4. ``Morph.at(t)`` interpolates the outlines (``path``: linear or intrinsic) with the
   schedule's shape progress and the paint (OKLab colours, opacities, widths, dashes,
   gradients) with its paint progress.

With ``features`` (corresponding points and lines, :mod:`vecblend.warp.features`) the
morph is driven by them: A is aligned to B by the features' warp before pairing and
matching (so eyes pair with eyes), the feature points pin the correspondence, and at time t
both sides are warped to the features interpolated to t and then blended — the course
notes' warp-then-blend, on the schedule's own warp timing.

Compatible masters (same contours, segment counts, directions and start points: font
masters) blend point for point, with no correspondence at all.

Group opacity is folded into each shape's opacity, and clip groups are not carried
(both noted in :meth:`Morph.report`): exact for the flat drawings icon sets use.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal, Mapping, Sequence

import numpy as np
from numpy.typing import NDArray

from .correspondence.compatible import compatible_pieces, cut
from .correspondence.core import METHODS, _choice
from .correspondence.pairing import ShapeInfo, pair_contours, pair_shapes, shape_info
from .errors import IncompatibleError
from .geometry.polygon import centroid, fit_affine, flatten, signed_area
from .interpolate.paint import blend_paint, fade
from .interpolate.paths import PATHS, intrinsic, linear
from .interpolate.schedule import Schedule
from .model import Contour, Drawing, Paint, Shape, apply_affine

__all__ = ["Morph", "morph"]


@dataclass
class _ContourTrack:
    a: NDArray[np.float64]  # (k, 4, 2) compatible segments
    b: NDArray[np.float64]
    closed: bool
    kind: str  # "matched", "shrinks", "grows"
    cost: float = 0.0
    fast: bool = False  # vanishes by half time (or appears from it): see _contour_progress
    pair: tuple[int | None, int | None] = (None, None)  # contour indices in the two shapes
    # how each side was made from its shape's contour: (index, reversed, pieces or None),
    # or ("point", xy) for a contour collapsed to a point; see Morph.transfer
    recipe_a: tuple = ()
    recipe_b: tuple = ()


@dataclass
class _ShapeTrack:
    a_index: int | None
    b_index: int | None
    paint_a: Paint
    paint_b: Paint
    transform_a: tuple
    transform_b: tuple
    contours: list[_ContourTrack] = field(default_factory=list)
    fade: str | None = None  # "out" (only in A) or "in" (only in B)
    id: str | None = None


def _flat_opacity(d: Drawing, s: Shape) -> Paint:
    """The shape's paint with its groups' opacity folded in."""
    op = 1.0
    for g in s.groups:
        op *= d.groups[g].opacity
    if op == 1.0:
        return s.paint
    from dataclasses import replace

    return replace(s.paint, opacity=s.paint.opacity * op)


def _closed_for_fill(s: Shape) -> Shape:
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
    from dataclasses import replace

    return replace(s, contours=tuple(out))


def _oriented(c: Contour, role: str) -> Contour:
    """Outlines positive (clockwise on screen), holes negative."""
    if not c.closed or role == "open":
        return c
    a = signed_area(flatten(c))
    if (role == "outer" and a < 0) or (role == "hole" and a > 0):
        return c.reversed()
    return c


def _point_contour(c: Contour, p: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.broadcast_to(p, c.segments.shape).copy()


def _ordered(pairs: list[tuple[int | None, int | None]], nb: int) -> list[tuple[int | None, int | None]]:
    """Painting order: A's order, with B-only shapes after the shape that precedes them in B."""
    a_side = sorted([p for p in pairs if p[0] is not None], key=lambda p: p[0])  # type: ignore[arg-type, return-value]
    b_only = sorted([p for p in pairs if p[0] is None], key=lambda p: p[1])  # type: ignore[arg-type, return-value]
    out = list(a_side)
    for p in b_only:
        j = p[1]
        # after the last entry whose B index is below j
        pos = 0
        for k, q in enumerate(out):
            if q[1] is not None and q[1] < j:  # type: ignore[operator]
                pos = k + 1
        out.insert(pos, p)
    return out


class Morph:
    """A morph between two drawings; sample it at any t in [0, 1] with :meth:`at`."""

    def __init__(self, a: Drawing, b: Drawing, tracks: list[_ShapeTrack], path: str, schedule: Schedule, notes: list[str],
                 features: Any = None):
        self.a = a
        self.b = b
        self.tracks = tracks
        self.path = path
        self.schedule = schedule
        self.notes = notes
        self.features = features
        self._warp_cache: tuple[float, Any, Any] | None = None

    def warps_at(self, t: float) -> tuple[Any, Any] | None:
        """With features: the warps taking A's and B's features to the features at time t
        (on the schedule's warp timing); ``None`` for a plain morph."""
        if self.features is None:
            return None
        if self._warp_cache is None or self._warp_cache[0] != t:
            tw = self.schedule.warp_t(t)
            self._warp_cache = (t, self.features.warp(0, tw), self.features.warp(1, tw))
        return self._warp_cache[1], self._warp_cache[2]

    def at(self, t: float) -> Drawing:
        """The in-between drawing at time t (0 gives A, 1 gives B)."""
        t = float(t)
        if not 0.0 <= t <= 1.0:
            raise ValueError(f"t must be in [0, 1], got {t!r}")
        # the key drawings themselves at the ends: the compatible outlines trace them
        # exactly, but the originals keep their own segments, groups and clips
        if t == 0.0:
            return self.a
        if t == 1.0:
            return self.b
        shapes = []
        for tr in self.tracks:
            contours, paint, transform = self.track_at(tr, t)
            contours = [c for c in contours if not np.all(c.segments == c.segments[0, 0])]  # collapsed
            if contours and paint.visible:
                shapes.append(Shape(tuple(contours), paint, transform, (), tr.id))
        return Drawing(tuple(shapes), **self.frame_at(t))

    def frame_at(self, t: float) -> dict[str, Any]:
        """The drawing's size, viewBox and aspect rule at time t."""
        lerp = lambda u, v: u if t == 0 else v if t == 1 else (1 - t) * u + t * v  # noqa: E731
        return dict(
            width=lerp(self.a.width, self.b.width),
            height=lerp(self.a.height, self.b.height),
            view_box=tuple(lerp(u, v) for u, v in zip(self.a.view_box, self.b.view_box)),  # type: ignore[arg-type]
            preserve_aspect_ratio=self.a.preserve_aspect_ratio if t < 0.5 else self.b.preserve_aspect_ratio,
        )

    def track_at(self, tr: _ShapeTrack, t: float) -> tuple[list[Contour], Paint, tuple]:
        """One shape at time t: all its contours (collapsed ones too), paint, stroke space."""
        ts = self.schedule.shape_t(t)
        tp = self.schedule.paint_t(t)
        step = intrinsic if self.path == "intrinsic" else None
        warps = self.warps_at(t) if 0.0 < t < 1.0 else None
        contours = []
        for c in tr.contours:
            tc = _contour_progress(c.kind, ts) if c.fast else ts
            ca, cb = c.a, c.b
            if warps is not None:  # warp then blend: both sides carried to the features at t
                ca, cb = _warp_compatible(ca, warps[0]), _warp_compatible(cb, warps[1])
            contours.append(Contour(step(ca, cb, tc, c.closed) if step else linear(ca, cb, tc), c.closed))
        paint = blend_paint(tr.paint_a, tr.paint_b, tp)
        if tr.fade == "out":
            paint = fade(paint, 1.0 - tp)
        elif tr.fade == "in":
            paint = fade(paint, tp)
        if ts <= 0:
            transform = tr.transform_a
        elif ts >= 1:
            transform = tr.transform_b
        else:
            transform = tuple((1 - ts) * u + ts * v for u, v in zip(tr.transform_a, tr.transform_b))
        return contours, paint, transform

    def compatible_shapes(self) -> tuple[tuple[Shape, ...], tuple[Shape, ...]]:
        """Both drawings' shapes rebuilt with one structure: the same shapes, contours and
        segment counts on both sides (a contour or shape without a partner is a contour
        collapsed to the point it grows from or shrinks to), so that interpolating their
        points is the morph's linear blend. Paint is each side's own."""
        sides: tuple[list[Shape], list[Shape]] = ([], [])
        for tr in self.tracks:
            for side, paint, transform in ((0, tr.paint_a, tr.transform_a), (1, tr.paint_b, tr.transform_b)):
                cs = tuple(Contour(c.b if side else c.a, c.closed) for c in tr.contours)
                sides[side].append(Shape(cs, paint, transform, (), tr.id))
        return tuple(sides[0]), tuple(sides[1])

    def transfer(self, x: Drawing, side: int = 0) -> tuple[Shape, ...]:
        """Rebuild ``x`` — a drawing with the same structure as A (``side=0``) or B
        (``side=1``): the same shapes with the same contour and segment counts, such as
        another master of the same glyph — exactly as that side was rebuilt for
        :meth:`compatible_shapes`: the same contours reversed, the same pieces cut, the
        same collapsed contours (placed by the affine map that best takes the side's
        nodes to ``x``'s). Masters transferred this way stay compatible with each other."""
        ref = self.a if side == 0 else self.b
        ref = ref.replace(shapes=tuple(_closed_for_fill(s) for s in ref.shapes))
        x = x.replace(shapes=tuple(_closed_for_fill(s) for s in x.shapes))
        if [[len(c) for c in s.contours] for s in ref.shapes] != [[len(c) for c in s.contours] for s in x.shapes]:
            raise IncompatibleError("transfer needs a drawing with the same structure as the morph's "
                                    + ("first" if side == 0 else "second") + " drawing")
        nodes_r = [c.segments[:, 0] for s in ref.shapes for c in s.contours]
        nodes_x = [c.segments[:, 0] for s in x.shapes for c in s.contours]
        m = fit_affine(np.vstack(nodes_r), np.vstack(nodes_x)) if nodes_r else None
        out = []
        for tr in self.tracks:
            k = tr.a_index if side == 0 else tr.b_index
            paint = tr.paint_a if side == 0 else tr.paint_b
            shape = x.shapes[k] if k is not None else None
            cs = []
            for c in tr.contours:
                recipe = c.recipe_a if side == 0 else c.recipe_b
                if recipe[0] == "point":
                    pt = apply_affine(m, np.asarray(recipe[1])) if m is not None else np.asarray(recipe[1])
                    cs.append(Contour(np.broadcast_to(pt, c.a.shape).copy(), c.closed))
                    continue
                assert shape is not None
                idx, flip, pieces = recipe
                src = shape.contours[idx].reversed() if flip else shape.contours[idx]
                cs.append(cut(src, pieces) if pieces is not None else src)
            transform = shape.transform if shape is not None else (tr.transform_a if side == 0 else tr.transform_b)
            out.append(Shape(tuple(cs), shape.paint if shape is not None else paint, transform, (), tr.id))
        return tuple(out)

    def frames(self, n: int) -> list[Drawing]:
        """``n`` drawings at evenly spaced t from 0 to 1 inclusive."""
        if n < 2:
            raise ValueError(f"a morph needs at least 2 frames, got {n}")
        return [self.at(k / (n - 1)) for k in range(n)]

    def report(self) -> dict[str, Any]:
        """What was paired with what, at what cost, and what grew or vanished."""
        shapes = []
        for tr in self.tracks:
            shapes.append(
                {
                    "a": tr.a_index,
                    "b": tr.b_index,
                    "fade": tr.fade,
                    "contours": [{"kind": c.kind, "segments": len(c.a), "cost": c.cost} for c in tr.contours],
                }
            )
        return {"path": self.path, "shapes": shapes, "notes": list(self.notes)}


def _warp_compatible(seg: NDArray[np.float64], warp: Any) -> NDArray[np.float64]:
    """Compatible segments warped without refinement (the structure must stay): warped
    end points, handles through the Jacobian."""
    from .warp.apply import _fit

    out = _fit(seg, warp)
    out[1:, 0] = out[:-1, 3]
    return out


def _leaves_early(role: str, fill_rule: str) -> bool:
    """Unmatched holes (and, under evenodd, any unmatched contour) cross their moving
    siblings if they take the whole morph to vanish; they go in the first half instead."""
    return role == "hole" or fill_rule == "evenodd"


def _contour_progress(kind: str, t: float) -> float:
    """Progress of a contour that vanishes by half time, or appears from it."""
    if kind == "shrinks":
        return min(1.0, 2.0 * t)
    return max(0.0, 2.0 * t - 1.0)


def _affine_between(tracks: list[_ContourTrack]) -> tuple | None:
    src = [c.a[:, 0] for c in tracks if c.kind == "matched"]
    dst = [c.b[:, 0] for c in tracks if c.kind == "matched"]
    if not src:
        return None
    return fit_affine(np.vstack(src), np.vstack(dst))


def morph(
    a: Drawing,
    b: Drawing,
    *,
    method: Literal["work", "merge"] = "work",
    path: Literal["linear", "intrinsic"] = "linear",
    schedule: Schedule | None = None,
    pairing: Sequence[tuple[int | None, int | None]] | None = None,
    contour_pairing: Mapping[tuple[int, int], Sequence[tuple[int | None, int | None]]] | None = None,
    features: Any = None,
    **params: Any,
) -> Morph:
    """Prepare a morph from drawing ``a`` to drawing ``b``.

    Parameters
    ----------
    method : correspondence method, ``"work"`` or ``"merge"``.
    path : vertex paths, ``"linear"`` or ``"intrinsic"``.
    schedule : :class:`~vecblend.interpolate.schedule.Schedule` (shape and paint easing).
    pairing : explicit shape pairs ``(i, j)``; ``(i, None)`` makes shape i of A vanish and
        ``(None, j)`` makes shape j of B appear. Shapes not named are paired automatically.
    contour_pairing : for a pair of shapes ``(i, j)``, its contour pairs ``[(p, q), ...]``
        in place of the automatic ones (roles may then mix: an outline may become a hole);
        a contour not named, or named with ``None``, shrinks or grows.
    features : corresponding points and line segments on A and B
        (:class:`vecblend.warp.Features`, or the path of a feature file): a feature-driven
        morph. At time t both drawings are warped to the features interpolated to t (A
        forwards, B backwards) and the warped drawings blended; the features also pin
        the correspondence of the contours they lie on. ``schedule.warp`` times the warp.
    **params : passed to :func:`vecblend.correspondence.correspond` (work constants, tolerance).

    Examples
    --------
    >>> from vecblend import parse_svg
    >>> sq = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><rect width="8" height="8"/></svg>')
    >>> ci = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><circle cx="5" cy="5" r="4"/></svg>')
    >>> m = morph(sq, ci)
    >>> len(m.at(0.5).shapes)
    1
    """
    _choice("method", method, METHODS)
    _choice("vertex path", path, PATHS)
    if not isinstance(a, Drawing) or not isinstance(b, Drawing):
        raise TypeError("morph takes two Drawings (see vecblend.read_svg)")
    schedule = schedule or Schedule()
    notes: list[str] = []
    if features is not None:
        from .warp.features import Features, read_features

        if not isinstance(features, Features):
            features = read_features(features)
        full = features.warp(0, 1.0)  # A's features onto B's: pairing and matching see A aligned
        pins = features.pin_points().copy()
        pins[:, 0] = full(pins[:, 0])
        params = dict(params, _pins=pins)
        align = lambda c: Contour(_warp_compatible(c.segments, full), c.closed)  # noqa: E731
    else:
        align = None
    if any(s.groups for s in a.shapes) or any(s.groups for s in b.shapes):
        notes.append("group opacity folded into each shape's opacity; clip groups dropped")
    a0, b0 = a, b
    a = a.replace(shapes=tuple(_closed_for_fill(s) for s in a.shapes))
    b = b.replace(shapes=tuple(_closed_for_fill(s) for s in b.shapes))
    a_seen = a if align is None else a.replace(shapes=tuple(
        Shape(tuple(align(c) for c in s.contours), s.paint, s.transform, s.groups, s.id) for s in a.shapes))
    infos_a = [shape_info(a_seen, s) for s in a_seen.shapes]
    infos_b = [shape_info(b, s) for s in b.shapes]
    pairs = _shape_pairs(a, b, infos_a, infos_b, pairing)
    overrides = _contour_overrides(contour_pairing, pairs, a, b)
    tracks = []
    for i, j in _ordered(pairs, len(b.shapes)):
        sa = a.shapes[i] if i is not None else None
        sb = b.shapes[j] if j is not None else None
        if sa is not None and sb is not None:
            tracks.append(_pair_track(a, b, i, j, infos_a[i], infos_b[j], method, params, align,
                                      overrides.get((i, j)), a_seen.shapes[i]))  # type: ignore[index]
        else:
            tracks.append(_lone_track(a if sa is not None else b, i if sa is not None else j, sa is not None))  # type: ignore[arg-type]
    return Morph(a0, b0, tracks, path, schedule, notes, features)


def _shape_pairs(a, b, infos_a, infos_b, pairing) -> list[tuple[int | None, int | None]]:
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
    auto = [(rest_a[i], rest_b[j]) for i, j in sub]
    paired_a = {i for i, _ in auto} | used_a
    paired_b = {j for _, j in auto} | used_b
    out = fixed + auto
    out += [(i, None) for i in range(m) if i not in paired_a]
    out += [(None, j) for j in range(n) if j not in paired_b]
    return out


def _point_compatible(c: Contour, d: Contour) -> bool:
    """Whether two contours already correspond point for point, as font masters do: the same
    segment count, wound the same way, and the start point where its partner's is (no other
    cyclic shift of the nodes matches clearly better). Their blend is then a plain
    interpolation of the points, exactly what font tools compute."""
    if len(c) != len(d) or c.closed != d.closed:
        return False
    if not c.closed:
        return True
    pa = c.segments[:, 0] - c.segments[:, 0].mean(axis=0)
    pb = d.segments[:, 0] - d.segments[:, 0].mean(axis=0)
    if len(pa) >= 3 and signed_area(pa) * signed_area(pb) < 0:
        return False
    cost = np.array([np.sum((pa - np.roll(pb, -k, axis=0)) ** 2) for k in range(len(pb))])
    return bool(cost[0] <= 1.1 * cost.min() + 1e-12 * max(1.0, float(np.abs(pa).max()) ** 2))


def _near(points: NDArray[np.float64], c: Contour, radius: float) -> NDArray[np.bool_]:
    nodes = flatten(c)
    d = np.hypot(*(points[:, None, :] - nodes[None]).transpose(2, 0, 1)).min(axis=1)
    return d <= radius


def _pieces_pinned(ca: Contour, cb: Contour, method: str, kw: dict):
    """The correspondence's cost and its compatible_pieces, with the feature points that lie
    on both contours as pins; if the pins cannot all be kept (they cross), without them."""
    from .correspondence.core import correspond
    from .errors import CorrespondenceError

    pins = kw.pop("_pins", None)
    corr = None
    if pins is not None and len(pins):
        ba, bb = np.array(ca.bounds()), np.array(cb.bounds())
        ra = 0.03 * float(np.hypot(*(ba[2:] - ba[:2]))) or 1.0
        rb = 0.03 * float(np.hypot(*(bb[2:] - bb[:2]))) or 1.0
        keep = _near(pins[:, 0], ca, ra) & _near(pins[:, 1], cb, rb)
        chosen = [(tuple(p[0]), tuple(p[1])) for p in pins[keep]]
        if chosen:
            try:
                corr = correspond(ca, cb, method=method, pins=chosen, **kw)
            except CorrespondenceError:
                corr = None
    if corr is None:
        corr = correspond(ca, cb, method=method, **kw)
    return float(corr.cost), *compatible_pieces(ca, cb, corr)


def _contour_overrides(contour_pairing, pairs, a: Drawing, b: Drawing) -> dict[tuple[int, int], list[tuple[int, int]]]:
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


def _pair_track(a: Drawing, b: Drawing, i: int, j: int, ia: ShapeInfo, ib: ShapeInfo, method: str, params,
                align=None, override: list[tuple[int, int]] | None = None, seen: Shape | None = None) -> _ShapeTrack:
    """The tracks of one shape pair. With features, ``align`` carries a contour of A onto
    B and ``seen`` is shape i of A so carried (as pairing saw it)."""
    sa, sb = a.shapes[i], b.shapes[j]
    ca = [_oriented(c, r) for c, r in zip(sa.contours, ia.roles)]
    cb = [_oriented(c, r) for c, r in zip(sb.contours, ib.roles)]
    cpairs = sorted(override if override is not None else pair_contours(ia, ib))  # A's contour order
    tracks: list[_ContourTrack] = []
    # compatible masters keep their contours as drawn (direction and start), but only all
    # together: turning some contours and not others would break the fill's winding
    al = align or (lambda c: c)  # with features: compared where A is aligned to B
    seen_a = (seen or sa).contours
    as_drawn = len(sa.contours) == len(sb.contours) == len(cpairs) and all(
        _point_compatible(seen_a[p], sb.contours[q]) for p, q in cpairs)
    for p, q in cpairs:
        kw = dict(params)
        if not ca[p].closed:
            kw.setdefault("allow_reverse", True)
        flip_a, flip_b = ca[p] is not sa.contours[p], cb[q] is not sb.contours[q]
        cost = 0.0  # compatible already: no correspondence to pay for
        if as_drawn:
            # compatible masters: the points already correspond, as drawn (direction and
            # start kept, so the in-between has the masters' structure)
            xa, xb = sa.contours[p], sb.contours[q]
            ra, rb = (p, False, None), (q, False, None)
        elif _point_compatible(aligned := al(ca[p]), cb[q]):
            xa, xb = ca[p], cb[q]
            ra, rb = (p, flip_a, None), (q, flip_b, None)
        else:
            # matched where A is aligned to B by the features (same segments, so the
            # pieces cut A itself)
            cost, pa, pb, rev = _pieces_pinned(aligned, cb[q], method, kw)
            xa, xb = cut(ca[p], pa), cut(cb[q].reversed() if rev else cb[q], pb)
            ra, rb = (p, flip_a, pa), (q, flip_b != rev, pb)
        tracks.append(_ContourTrack(xa.segments.copy(), xb.segments.copy(), xa.closed, "matched", cost=cost,
                                    pair=(p, q), recipe_a=ra, recipe_b=rb))
    fwd = _affine_between(tracks)
    back = None
    if fwd is not None:
        src = np.vstack([c.b[:, 0] for c in tracks])
        dst = np.vstack([c.a[:, 0] for c in tracks])
        back = fit_affine(src, dst)
    done_a = {p for p, _ in cpairs}
    done_b = {q for _, q in cpairs}
    for p, c in enumerate(ca):
        if p in done_a:
            continue
        cen = centroid(flatten(c))
        target = apply_affine(fwd, cen) if fwd is not None else cen
        tracks.append(_ContourTrack(c.segments.copy(), _point_contour(c, target), c.closed, "shrinks",
                                    fast=_leaves_early(ia.roles[p], sa.paint.fill_rule), pair=(p, None),
                                    recipe_a=(p, c is not sa.contours[p], None), recipe_b=("point", target)))
    for q, c in enumerate(cb):
        if q in done_b:
            continue
        cen = centroid(flatten(c))
        source = apply_affine(back, cen) if back is not None else cen
        tracks.append(_ContourTrack(_point_contour(c, source), c.segments.copy(), c.closed, "grows",
                                    fast=_leaves_early(ib.roles[q], sb.paint.fill_rule), pair=(None, q),
                                    recipe_a=("point", source), recipe_b=(q, c is not sb.contours[q], None)))
    return _ShapeTrack(i, j, _flat_opacity(a, sa), _flat_opacity(b, sb), sa.transform, sb.transform, tracks, None, sa.id or sb.id)


def _lone_track(d: Drawing, k: int, in_a: bool) -> _ShapeTrack:
    s = d.shapes[k]
    tracks = []
    for k2, c in enumerate(s.contours):
        cen = centroid(flatten(c))
        pt = _point_contour(c, cen)
        seg = c.segments.copy()
        own, point = (k2, False, None), ("point", cen)
        tracks.append(_ContourTrack(seg if in_a else pt, pt if in_a else seg, c.closed, "shrinks" if in_a else "grows",
                                    recipe_a=own if in_a else point, recipe_b=point if in_a else own))
    p = _flat_opacity(d, s)
    return _ShapeTrack(
        k if in_a else None, None if in_a else k, p, p, s.transform, s.transform, tracks, "out" if in_a else "in", s.id
    )

