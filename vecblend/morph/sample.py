"""Sampling a morph plan: the in-between at any t, as arithmetic on the plan's arrays.

The blend half of the course notes' morph: vertex paths on the schedule's shape timing,
paint (OKLab colours, opacities, widths, dashes, gradients) on its paint timing, each
shape's stroke space linearly. All compatible contours are sampled at once: a linear frame
is one fused lerp of the plan's two stacked arrays (contours that vanish by half time, or
appear from it, only change the per-contour progress); other vertex-path models fill their
group of contours (:data:`PATH_MODELS`: intrinsic, per contour); the paths on meshes
(``rigid``, ``embedded``, and ``auto``, the default, which picks per shape:
:mod:`vecblend.morph.meshpaths`) then move each meshed group's pieces from their
straight-line blend onto the mesh at t. With features the frame is warp-then-blend: both sides are first carried to the
features at t.

``Morph.at(t)`` returns a :class:`~vecblend.model.Drawing` whose contours are read-only
views into the frame's one array (no copies); ``Morph.sample(t)`` returns that raw
:class:`Frame` for writers that want the arrays themselves (the animated SVG).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Callable, Collection, Iterator, Literal, Mapping, Sequence

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..interpolate.paint import blend_paint, fade
from ..interpolate.paths import PATHS, intrinsic
from ..interpolate.schedule import Schedule
from ..model import Affine, Color, Contour, Drawing, Paint, Shape
from ..options import choice
from .meshpaths import MESH_PATHS, MIRRORED_PATHS, MeshPath, ShapePath, choose_paths
from .mirror import asymmetry, symmetrize
from .pins import Pin, as_pins
from .report import MorphReport, report_of
from .plan import MorphPlan, plan_morph, subdivided, unpaired

__all__ = ["Frame", "Morph", "morph", "PATH_MODELS", "ALL_PATHS"]

#: every vertex-path model by name: the per-contour ones and those on meshes
ALL_PATHS = PATHS + MESH_PATHS


@dataclass(frozen=True, eq=False)
class Frame:
    """A plan sampled at one time ``t``: every compatible contour's control points, the
    collapsed ones too (``segments``, ``(S, 4, 2)``, laid out as the plan's), and per shape
    its paint and stroke space."""

    t: float
    segments: NDArray[np.float64]
    paints: tuple[Paint, ...]
    transforms: tuple[Affine, ...]


_NO_COLOUR = Color(0.0, 0.0, 0.0, 0.0)
#: points per segment where a mirrored shape's frames are checked for knots
_CHECK_POINTS = 8


def _solid(src: object) -> Color:
    return src if isinstance(src, Color) else _NO_COLOUR


class _ColourLerp:
    """The paints of all shapes whose two paints differ only in solid colours and numbers
    (the common case: a shape changing colour, width or opacity), blended at once: the
    colours in OKLab as :func:`~vecblend.interpolate.paint.blend_paint` blends them, the
    numbers linearly, the discrete properties switching at half time. Every other paint
    pair goes through ``blend_paint`` itself."""

    def __init__(self, pairs: list[tuple[Paint, Paint]]) -> None:
        from ..color import srgb_to_oklab

        self.pairs = pairs
        sides = []
        for side in (0, 1):
            ps = [pair[side] for pair in pairs]
            colours = [_solid(p.fill) for p in ps] + [_solid(p.stroke) for p in ps]
            rgb = np.array([[c.r, c.g, c.b] for c in colours], dtype=np.float64).reshape(-1, 3)
            alpha = np.array([c.a for c in colours], dtype=np.float64)
            numbers = np.array([self._numbers(p, q) for p, q in (pair if side == 0 else pair[::-1] for pair in pairs)],
                               dtype=np.float64).reshape(-1, 6)
            sides.append((srgb_to_oklab(rgb).reshape(-1, 3), alpha, numbers))
        self.a, self.b = sides

    @staticmethod
    def simple(a: Paint, b: Paint) -> bool:
        def kinds(p: Paint) -> tuple[bool, bool]:
            return (p.fill is None or isinstance(p.fill, Color), p.stroke is None or isinstance(p.stroke, Color))

        return (all(kinds(a)) and all(kinds(b)) and (a.fill is None) == (b.fill is None)
                and (a.stroke is None) == (b.stroke is None) and a.stroke_dasharray == b.stroke_dasharray)

    @staticmethod
    def _numbers(p: Paint, other: Paint) -> list[float]:
        # as blend_paint: a side that paints nothing has opacity 0; a missing stroke the other's width
        return [p.fill_opacity if p.fill is not None else 0.0, p.stroke_opacity if p.stroke is not None else 0.0,
                p.stroke_width if p.stroke is not None else other.stroke_width, p.stroke_miterlimit,
                p.stroke_dashoffset, p.opacity]

    def at(self, t: float) -> list[Paint]:
        from ..color import oklab_to_srgb

        (la, aa, na), (lb, ab, nb) = self.a, self.b
        rgb = np.clip(oklab_to_srgb((1 - t) * la + t * lb), 0.0, 1.0).tolist()
        alpha = ((1 - t) * aa + t * ab).tolist()
        numbers = ((1 - t) * na + t * nb).tolist()
        n = len(self.pairs)
        out = []
        for k, (pa, pb) in enumerate(self.pairs):
            near = pa if t < 0.5 else pb
            (r, g, b), (rs, gs, bs) = rgb[k], rgb[n + k]
            fill = None if pa.fill is None else Color(r, g, b, alpha[k])
            stroke = None if pa.stroke is None else Color(rs, gs, bs, alpha[n + k])
            fo, so, width, miter, dash_offset, opacity = numbers[k]
            out.append(Paint(fill, fo, near.fill_rule, stroke, so, width, near.stroke_linejoin, near.stroke_linecap,
                             miter, pa.stroke_dasharray, dash_offset, opacity))
        return out


# A path model fills ``out[rows]`` for a group of contours from the two sides' arrays and
# each contour's progress: (plan, A, B, contour indices, progress per contour, out).
PathModel = Callable[[MorphPlan, NDArray[np.float64], NDArray[np.float64], NDArray[np.int64],
                      NDArray[np.float64], NDArray[np.float64]], None]


def _linear(plan: MorphPlan, sa: NDArray[np.float64], sb: NDArray[np.float64], group: NDArray[np.int64],
            tc: NDArray[np.float64], out: NDArray[np.float64]) -> None:
    """Every control point on a straight line: one fused lerp over the group's rows."""
    off = plan.contour_offsets
    if len(group) == len(off) - 1:  # the whole plan: no gather
        if len(tc) and np.all(tc == tc[0]):
            t = float(tc[0])
            np.multiply(sa, 1.0 - t, out=out)
            out += t * sb
            return
        tseg = np.repeat(tc, 8 * np.diff(off)).reshape(out.shape)  # contiguous: no broadcasting
        np.multiply(sa, 1.0 - tseg, out=out)
        out += tseg * sb
        return
    for c in group:  # a part of the plan: contour by contour
        s0, s1 = off[c], off[c + 1]
        t = float(tc[c])
        out[s0:s1] = (1.0 - t) * sa[s0:s1] + t * sb[s0:s1]


def _intrinsic(plan: MorphPlan, sa: NDArray[np.float64], sb: NDArray[np.float64], group: NDArray[np.int64],
               tc: NDArray[np.float64], out: NDArray[np.float64]) -> None:
    """Edge lengths and turning angles interpolated (Sederberg et al. 1993), per contour."""
    off = plan.contour_offsets
    for c in group:
        s0, s1 = off[c], off[c + 1]
        out[s0:s1] = intrinsic(sa[s0:s1], sb[s0:s1], float(tc[c]), bool(plan.closed[c]))


#: vertex-path models by name; each fills its group of contours
PATH_MODELS: dict[str, PathModel] = {"linear": _linear, "intrinsic": _intrinsic}


class Morph:
    """A morph between two drawings; sample it at any t in [0, 1] with :meth:`at`.

    ``plan`` is the :class:`~vecblend.morph.plan.MorphPlan` it samples; ``path`` the
    vertex-path model, ``schedule`` the timing, ``features`` the features of a
    feature-driven morph (or ``None``). ``paths``: per shape the path it got and why
    (:class:`~vecblend.morph.meshpaths.ShapePath`). When a shape gets a mesh, ``plan`` is
    the given plan with that shape's segments cut at the mesh's vertices
    (:func:`~vecblend.morph.plan.subdivided`: the same curves, more nodes)."""

    def __init__(self, a: Drawing, b: Drawing, plan: MorphPlan, path: str = "auto",
                 schedule: Schedule | None = None, features: Any = None, turn: bool = True):
        choice("vertex path", path, ALL_PATHS)
        self.a = a
        self.b = b
        self.plan = plan
        self._recipes = plan  # the plan as made: what transfer() rebuilds other masters by
        self._reported = plan  # ... and as the report tells it (contours made to shrink and grow)
        self.path = path
        self.schedule = schedule or Schedule()
        self.features = features
        self._warp_cache: tuple[float, Any, Any] | None = None
        shapes = plan.shapes
        self._constant_paint = [s.paint_a == s.paint_b for s in shapes]
        simple = [k for k, s in enumerate(shapes) if not self._constant_paint[k]
                  and _ColourLerp.simple(s.paint_a, s.paint_b)]
        self._simple = np.array(simple, dtype=np.int64)
        self._colours = _ColourLerp([(shapes[k].paint_a, shapes[k].paint_b) for k in simple]) if simple else None
        self._transforms = (np.array([s.transform_a for s in shapes], dtype=np.float64).reshape(-1, 6),
                            np.array([s.transform_b for s in shapes], dtype=np.float64).reshape(-1, 6))
        self._still = [s.transform_a == s.transform_b for s in shapes]
        self._turns, self._segments_b = self._turning(plan) if turn else ([], plan.segments_b)
        self._meshes: list[MeshPath] = []
        self._mirrors: list[tuple[int, int, int, NDArray[np.int64], str, NDArray[np.bool_] | None]] = []
        #: mirrored shapes on a mesh whose symmetric moves were dropped (their frames knot more)
        self.unmirrored: tuple[int, ...] = ()
        self._meshed_shapes: set[int] = set()
        self.paths: tuple[ShapePath, ...]
        if path in MESH_PATHS:
            if features is not None:  # the sides change with t: no mesh of the ends holds
                self.paths = tuple(ShapePath(k, "linear", "a feature-driven morph has no mesh")
                                   for k in range(len(shapes)))
            else:
                memo: dict[tuple[object, ...], object] = {}
                chosen, meshed_shapes, unpair, mirrored = choose_paths(plan, plan.segments_a, self._segments_b,
                                                                       path, memo)
                if unpair:  # contours nested differently on the two sides: each shrinks and grows
                    plan = self.plan = self._reported = unpaired(plan, unpair)
                    shapes = plan.shapes  # the same shapes, their contours numbered anew
                    self._turns, self._segments_b = self._turning(plan) if turn else ([], plan.segments_b)
                    chosen, meshed_shapes, _, mirrored = choose_paths(plan, plan.segments_a, self._segments_b,
                                                                      path, memo)
                self.paths = tuple(chosen)
                if meshed_shapes:  # their shapes' segments split at the flattening's vertices
                    counts = np.ones(len(plan.segments_a), dtype=np.int64)
                    off = plan.contour_offsets
                    for ms in meshed_shapes:
                        s0 = int(off[shapes[ms.shape].start])
                        counts[s0:s0 + len(ms.flat.counts)] = ms.flat.counts
                    plan = self.plan = subdivided(plan, counts)
                    self._turns, self._segments_b = self._turning(plan) if turn else ([], plan.segments_b)
                    off = plan.contour_offsets
                    for ms in meshed_shapes:
                        first = int(off[shapes[ms.shape].start])
                        self._meshes.append(MeshPath(first + ms.vertices, ms.offsets, ms.mover))
                        self._meshed_shapes.add(ms.shape)
                    for mi in mirrored:
                        r0 = int(off[shapes[mi.shape].start])
                        if mi.sigma is None:  # its rows do not pair: no symmetric moves
                            self.unmirrored += (mi.shape,)
                        else:
                            self._mirrors.append((mi.shape, r0, r0 + len(mi.sigma), mi.sigma, mi.axis, mi.rows))
            self._groups = {"linear": np.arange(len(plan.contours), dtype=np.int64)}
        else:
            self.paths = tuple(ShapePath(k, path, "asked for") for k in range(len(shapes)))
            self._groups = {path: np.arange(len(plan.contours), dtype=np.int64)}
        contours, off = plan.contours, plan.contour_offsets
        meshed = np.zeros(len(contours), dtype=bool)
        for k in self._meshed_shapes:  # a meshed shape moves as one: no early contours
            meshed[shapes[k].start:shapes[k].stop] = True
        shrinks = np.array([c.kind == "shrinks" for c in contours], dtype=bool) & ~meshed
        early = plan.early & ~meshed
        self._shrink_early = early & shrinks
        self._grow_early = early & ~shrinks  # an early contour that does not shrink grows
        self._starts = off[:-1]
        self._rows = [(int(off[c]), int(off[c + 1]), bool(plan.closed[c])) for c in range(len(contours))]
        self._shape_rows = [[(c, *self._rows[c]) for c in range(s.start, s.stop)] for s in shapes]
        point = [not (np.any(side[s0:s1] != side[s0, 0])) for side in (plan.segments_a, plan.segments_b)
                 for s0, s1, _ in self._rows]
        n = len(contours)
        self._may_collapse = [c for c in range(n) if point[c] or point[n + c]]
        self._always_moving = [True] * n
        spans = [range(self._rows[c][0], self._rows[c][1]) for c in self._may_collapse]
        self._collapse_rows = (np.array([r for sp in spans for r in sp], dtype=np.intp),
                               np.array([sp.start for sp in spans for _ in sp], dtype=np.intp),
                               np.cumsum([0] + [len(sp) for sp in spans[:-1]]).astype(np.intp))
        if self._mirrors:
            self.paths = tuple(self._keep_mirrors(plan))

    def _keep_mirrors(self, plan: MorphPlan) -> list[ShapePath]:
        """Keep the mirrored shapes' symmetric moves (:mod:`vecblend.morph.mirror`) where
        their frames at ``config.RIGID_CHECKS`` times knot no more often than without
        (:func:`vecblend.knots.ring_knots`), and say so in the paths' reasons; drop them
        elsewhere."""
        from ..knots import ring_knots
        from ..mesh.flatten import bezier_points

        ts = np.linspace(0.0, 1.0, config.RIGID_CHECKS + 2)[1:-1]
        off = plan.contour_offsets
        rings: dict[int, tuple[str, list[tuple[int, int]]]] = {}
        for k, r0, _, _, _, _ in self._mirrors:
            s = plan.shapes[k]
            rule = "evenodd" if "evenodd" in (s.paint_a.fill_rule, s.paint_b.fill_rule) else "nonzero"
            rows = [(int(off[c]) - r0, int(off[c + 1]) - r0) for c in range(s.start, s.stop) if plan.closed[c]]
            rings[k] = (rule, rows)

        def knotted(frames: list[NDArray[np.float64]], k: int) -> list[int]:
            rule, rows = rings[k]
            per = np.arange(_CHECK_POINTS) / _CHECK_POINTS
            out = []
            for seg in frames:
                rs = []
                for c0, c1 in rows:
                    which = np.repeat(np.arange(c0, c1), _CHECK_POINTS)
                    rs.append(bezier_points(seg, which, np.tile(per, c1 - c0)))
                out.append(len(ring_knots(rs, rule)))
            return out

        kept: set[int] = set()
        mirrors = self._mirrors
        self._mirrors = []
        plain = [self.sample(float(t)).segments for t in ts]  # (each frame once, for all the shapes)
        self._mirrors = mirrors
        made = [self.sample(float(t)).segments for t in ts]
        for k, r0, r1, _, _, _ in mirrors:
            if all(x <= y for x, y in zip(knotted([f[r0:r1] for f in made], k), knotted([f[r0:r1] for f in plain], k))):
                kept.add(k)
        self._mirrors = [m for m in mirrors if m[0] in kept]
        self.unmirrored += tuple(k for k, _, _, _, _, _ in mirrors if k not in kept)
        note = (f"; moves made mirror-symmetric (frames at {config.RIGID_CHECKS} times knot no more than without)",
                "; moves not made mirror-symmetric (their frames would knot more)")
        return [replace(p, reason=p.reason + note[0 if p.shape in kept else 1])
                if p.shape in rings and p.path != "linear" else p for p in self.paths]

    @staticmethod
    def _turning(plan: MorphPlan) -> tuple[list[tuple[int, int, int, NDArray[np.float64], float,
                                                       NDArray[np.float64], NDArray[np.float64]]], NDArray[np.float64]]:
        """The shapes whose alignment turns (by a degree or more), each as its index, its
        rows, A's centre, the turn, the stretch and where the centre goes; and B's segments with those
        rows taken back into A's frame. A frame blends such a shape there and then moves it
        by the alignment's pose at t (its turn and stretch interpolated: the polar
        decomposition), so a turned shape turns instead of passing through a squashed one."""
        from ..correspondence.align import polar

        turns = []
        sb = plan.segments_b
        off = plan.contour_offsets
        for k, s in enumerate(plan.shapes):
            al = s.alignment
            if not al.aligned or abs(al.angle) < np.radians(config.ALIGN_TURN_DEGREES):
                continue
            r0, r1 = int(off[s.start]), int(off[s.stop])
            a_, b_, c_, d_, e_, f_ = al.matrix
            m = np.array([[a_, c_], [b_, d_]])
            shift = np.array([e_, f_])
            if sb is plan.segments_b:
                sb = sb.copy()
            sb[r0:r1] = (sb[r0:r1] - shift) @ np.linalg.inv(m).T
            centre = plan.segments_a[r0:r1, 0].mean(axis=0)
            theta, stretch = polar(m)
            turns.append((k, r0, r1, centre, theta, stretch, m @ centre + shift))
        if sb is not plan.segments_b:
            sb.flags.writeable = False
        return turns, sb

    @property
    def meshes(self) -> tuple[Any, ...]:
        """The :class:`~vecblend.mesh.compatible.CompatibleMesh` of each group of contours
        on a mesh path (rigid or embedded), in the order of :attr:`paths`' meshed entries."""
        return tuple(mp.mover.mesh for mp in self._meshes)

    @property
    def notes(self) -> list[str]:
        return list(self.plan.notes)

    def warps_at(self, t: float) -> tuple[Any, Any] | None:
        """With features: the warps taking A's and B's features to the features at time t
        (on the schedule's warp timing); ``None`` for a plain morph."""
        if self.features is None:
            return None
        if self._warp_cache is None or self._warp_cache[0] != t:
            tw = self.schedule.warp_t(t)
            self._warp_cache = (t, self.features.warp(0, tw), self.features.warp(1, tw))
        return self._warp_cache[1], self._warp_cache[2]

    def _progress(self, ts: float) -> NDArray[np.float64]:
        tc = np.full(len(self._starts), ts)
        if self._shrink_early.any():
            tc[self._shrink_early] = min(1.0, 2.0 * ts)
        if self._grow_early.any():
            tc[self._grow_early] = max(0.0, 2.0 * ts - 1.0)
        return tc

    def _warped(self, seg: NDArray[np.float64], warp: Any) -> NDArray[np.float64]:
        """Each contour's segments carried by ``warp`` (contour by contour: an inverse warp
        found by Newton's method converges per batch, so batches are kept as they were)."""
        from ..warp.apply import warp_compatible

        off = self.plan.contour_offsets
        out = np.empty_like(seg)
        for s0, s1 in zip(off[:-1], off[1:]):
            out[s0:s1] = warp_compatible(seg[s0:s1], warp)
        return out

    def sample(self, t: float) -> Frame:
        """The plan at time t: all contours (collapsed ones too), paints and stroke spaces."""
        t = float(t)
        if not 0.0 <= t <= 1.0:
            raise ValueError(f"t must be in [0, 1], got {t!r}")
        plan = self.plan
        ts = self.schedule.shape_t(t)
        tp = self.schedule.paint_t(t)
        sa, sb = plan.segments_a, self._segments_b
        warps = self.warps_at(t) if 0.0 < t < 1.0 else None
        if warps is not None:  # warp then blend: both sides carried to the features at t
            sa, sb = self._warped(sa, warps[0]), self._warped(sb, warps[1])
        tc = self._progress(ts)
        out = np.empty_like(sa)
        for name, group in self._groups.items():
            PATH_MODELS[name](plan, sa, sb, group, tc, out)
        if 0.0 < ts < 1.0:
            straight = [out[r0:r1].copy() for _, r0, r1, _, _, _ in self._mirrors]
            for mp in self._meshes:  # the meshed groups: moved onto their meshes
                mp.place(ts, out)
            for (_, r0, r1, sigma, axis, rows), line in zip(self._mirrors, straight):  # their moves made symmetric
                symmetrize(out[r0:r1], line, sigma, axis, rows)
        for _, r0, r1, centre, theta, stretch, goes in self._turns:  # the pose at ts, on top
            c, s_ = np.cos(ts * theta), np.sin(ts * theta)
            pose = np.array([[c, -s_], [s_, c]]) @ ((1.0 - ts) * np.eye(2) + ts * stretch)
            out[r0:r1] = (out[r0:r1] - centre) @ pose.T + centre + ts * (goes - centre)
        if not np.isfinite(out).all():
            raise ValueError(f"the morph's frame at t={t} holds NaN or infinite coordinates")
        out.flags.writeable = False
        paints: list[Paint | None] = [None] * len(plan.shapes)
        if self._colours is not None and 0.0 < tp < 1.0:
            for k, p in zip(self._simple.tolist(), self._colours.at(tp)):
                paints[k] = p
        for k, (s, constant) in enumerate(zip(plan.shapes, self._constant_paint)):
            p = paints[k] or (s.paint_a if constant else blend_paint(s.paint_a, s.paint_b, tp))
            if s.fade == "out":
                p = fade(p, 1.0 - tp)
            elif s.fade == "in":
                p = fade(p, tp)
            paints[k] = p
        if ts <= 0:
            transforms = tuple(s.transform_a for s in plan.shapes)
        elif ts >= 1:
            transforms = tuple(s.transform_b for s in plan.shapes)
        else:
            ta, tb = self._transforms
            lerped = ((1 - ts) * ta + ts * tb).tolist()
            transforms = tuple(s.transform_a if still else tuple(row)
                               for s, still, row in zip(plan.shapes, self._still, lerped))
        return Frame(t, out, tuple(paints), transforms)  # type: ignore[arg-type]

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
        f = self.sample(t)
        seg = f.segments
        # contours collapsed to a point draw nothing (all their points equal their first);
        # only a contour that is a point on one side (grows, shrinks, a dot) can be one
        moving = self._always_moving
        if len(self._may_collapse):
            moving = moving.copy()
            which, firsts, starts = self._collapse_rows
            moves = np.any((seg[which] != seg[firsts, 0][:, None, :]).reshape(len(which), 8), axis=1)
            for c, m in zip(self._may_collapse, np.logical_or.reduceat(moves, starts).tolist()):
                moving[c] = m
        trusted = Contour.trusted
        shapes = []
        for k, (s, rows) in enumerate(zip(self.plan.shapes, self._shape_rows)):
            paint = f.paints[k]
            if not paint.visible:
                continue
            contours = tuple([trusted(seg[s0:s1], closed) for c, s0, s1, closed in rows if moving[c]])
            if contours:
                shapes.append(Shape(contours, paint, f.transforms[k], (), s.id))
        return Drawing(tuple(shapes), **self.canvas_at(t))

    def canvas_at(self, t: float) -> dict[str, Any]:
        """The drawing's size, viewBox and aspect rule at time t."""
        def lerp(u: float, v: float) -> float:  # equal ends stay exact (no 240.00000000000003)
            return u if t == 0 or u == v else v if t == 1 else (1 - t) * u + t * v

        va, vb = self.a.view_box, self.b.view_box
        assert va is not None and vb is not None
        return dict(
            width=lerp(self.a.width, self.b.width),
            height=lerp(self.a.height, self.b.height),
            view_box=tuple(lerp(u, v) for u, v in zip(va, vb)),
            preserve_aspect_ratio=self.a.preserve_aspect_ratio if t < 0.5 else self.b.preserve_aspect_ratio,
        )

    def compatible_shapes(self) -> tuple[tuple[Shape, ...], tuple[Shape, ...]]:
        """Both drawings' shapes rebuilt with one structure: the same shapes, contours and
        segment counts on both sides (a contour or shape without a partner is a contour
        collapsed to the point it grows from or shrinks to), so that interpolating their
        points is the morph's linear blend. Paint is each side's own. (The plan as made: a
        shape on a mesh path is not cut at its mesh's vertices here.)"""
        plan = self._recipes
        off = plan.contour_offsets
        sides: tuple[list[Shape], list[Shape]] = ([], [])
        for s in plan.shapes:
            for side, paint, transform in ((0, s.paint_a, s.transform_a), (1, s.paint_b, s.transform_b)):
                arr = plan.side(side)
                cs = tuple(Contour(arr[off[c]:off[c + 1]], bool(plan.closed[c])) for c in range(s.start, s.stop))
                sides[side].append(Shape(cs, paint, transform, (), s.id))
        return tuple(sides[0]), tuple(sides[1])

    def transfer(self, x: Drawing, side: int = 0) -> tuple[Shape, ...]:
        """Rebuild ``x`` — a drawing with the same structure as A (``side=0``) or B
        (``side=1``), such as another master of the same glyph — exactly as that side was
        rebuilt for :meth:`compatible_shapes` (:func:`vecblend.morph.transfer.transfer`)."""
        from .transfer import transfer

        return transfer(self._recipes, self.a if side == 0 else self.b, x, side)

    def iter_frames(self, n: int) -> Iterator[Drawing]:
        """The drawings at ``n`` evenly spaced t from 0 to 1 inclusive, one at a time."""
        if n < 2:
            raise ValueError(f"a morph needs at least 2 frames, got {n}")
        return (self.at(k / (n - 1)) for k in range(n))

    def frames(self, n: int) -> list[Drawing]:
        """``n`` drawings at evenly spaced t from 0 to 1 inclusive."""
        return list(self.iter_frames(n))

    def report(self) -> MorphReport:
        """What was paired with what, how, at what cost, and what grew or vanished where
        (:class:`~vecblend.morph.report.MorphReport`; ``str()`` of it is a table)."""
        return report_of(self._reported, self.path, frozenset(k for k, *_ in self._turns), self.paths)


def morph(
    a: Drawing,
    b: Drawing,
    *,
    method: Literal["work", "merge"] = "work",
    path: Literal["auto", "linear", "intrinsic", "rigid", "embedded"] = "auto",
    schedule: Schedule | None = None,
    pairing: Sequence[tuple[int | None, int | None]] | None = None,
    contour_pairing: Mapping[tuple[int, int], Sequence[tuple[int | None, int | None]]] | None = None,
    pins: Any = None,
    features: Any = None,
    alignment: Literal["auto", "match", "none"] = "auto",
    symmetry: Literal["auto", "none"] = "auto",
    as_drawn: bool = True,
    **params: Any,
) -> Morph:
    """Prepare a morph from drawing ``a`` to drawing ``b``.

    Parameters
    ----------
    method : correspondence method, ``"work"`` or ``"merge"``.
    path : vertex paths. ``"auto"`` (default): per shape the cheapest that does not knot —
        straight lines when they are proved knot-free, else rigid when its frames check
        clean, else embedded (``Morph.paths`` and the report say which and why).
        ``"linear"``: every control point on a straight line. ``"intrinsic"``: edge lengths
        and angles interpolated (Sederberg et al. 1993). ``"rigid"``: as rigid as possible
        on a compatible mesh of the shape and its surroundings (Alexa et al. 2000).
        ``"embedded"``: guaranteed — no contour of a shape crosses itself or another
        contour of its shape at any t (Floater & Gotsman 1999; :mod:`vecblend.mesh`).
        Shapes a mesh cannot take (strokes; ends that knot already) blend in straight lines.
    schedule : :class:`~vecblend.interpolate.schedule.Schedule` (shape and paint easing).
    pairing : explicit shape pairs ``(i, j)``; ``(i, None)`` makes shape i of A vanish and
        ``(None, j)`` makes shape j of B appear. Shapes not named are paired automatically.
    contour_pairing : for a pair of shapes ``(i, j)``, its contour pairs ``[(p, q), ...]``
        in place of the automatic ones (roles may then mix: an outline may become a hole);
        a contour not named, or named with ``None``, shrinks or grows.
    pins : places of A that go to places of B (:mod:`vecblend.morph.pins`, the same format
        as ``--pins P.json``): ``{"a": [x, y], "b": [x, y]}`` in A's and B's drawing
        coordinates, or node indices of the path as drawn, optionally with ``"shape"`` and
        ``"contour"`` (A's); pairs ``((xa, ya), (xb, yb))`` work too. Each pin holds for one
        contour: the one named, or the one of A its point lies on (within 3% of that
        contour's diagonal), and that contour's partner in B. A pin that lies on no matched
        contour, or pins that cross (not in the same order along both contours), are an error.
    features : corresponding points and line segments on A and B
        (:class:`vecblend.warp.Features`, or the path of a feature file): a feature-driven
        morph. At time t both drawings are warped to the features interpolated to t (A
        forwards, B backwards) and the warped drawings blended; the feature points also
        pin the correspondence of the contours they lie on. ``schedule.warp`` times the warp.
    alignment : ``"auto"``: when a shape of B is its partner in A moved by an affine map
        (turned up to 95°, stretched, sheared, shifted), that map is found first and the
        contours are paired and matched with A carried onto B, so that each point goes
        where it belongs rather than to whatever lies nearest on the canvas (the map is in
        the report, :attr:`ShapePlan.alignment`), and a shape so aligned that turns (by a
        degree or more) is blended as a turn: matched in A's frame, moved by the map's turn
        and stretch interpolated (its polar decomposition). Drawings that differ are matched
        where they are drawn. ``"match"``: aligned for matching only, blended as drawn.
        ``"none"``: always where they are drawn.
    symmetry : ``"auto"``: when both shapes of a pair are mirror-symmetric about the same
        axis (the vertical or horizontal line through each one's box), their contours pair
        mirror image with mirror image and their correspondence is made symmetric, so every
        in-between is symmetric too. ``"none"``: as the search finds it.
    as_drawn : ``True`` (default): a contour pair whose nodes already correspond — the same
        segment count, wound the same way, the start where its partner's is and no other
        turn of the nodes clearly closer, as font masters are drawn — blends node to node.
        ``False``: such pairs are matched like any other (nodes of the same count that do
        not belong together: a tiny extra segment in one master, say).
    **params : passed to :func:`vecblend.correspond` (work constants, tolerance).

    Examples
    --------
    >>> from vecblend import parse_svg
    >>> sq = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><rect width="8" height="8"/></svg>')
    >>> ci = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><circle cx="5" cy="5" r="4"/></svg>')
    >>> m = morph(sq, ci)
    >>> len(m.at(0.5).shapes)
    1
    """
    from ..correspondence.core import METHODS

    choice("method", method, METHODS)
    choice("vertex path", path, ALL_PATHS)
    if not isinstance(a, Drawing) or not isinstance(b, Drawing):
        from ..interop import as_drawing

        a_, b_ = as_drawing(a), as_drawing(b)
        if a_ is None or b_ is None:
            raise TypeError("morph takes two Drawings (see vecblend.read_svg), svgpathtools Paths or shapely "
                            "polygons (vecblend.interop)")
        a, b = a_, b_
    if "pins" in params or "_pins" in params:
        raise TypeError("pins are morph's own argument")
    align = None
    pin_list = as_pins(pins)
    if features is not None:
        from ..warp.features import Features, read_features

        if not isinstance(features, Features):
            features = read_features(features)
        align = features.warp(0, 1.0)  # A's features onto B's: pairing and matching see A aligned
        fp = features.pin_points().reshape(-1, 2, 2)
        carried_a = align(fp[:, 0]) if len(fp) else fp[:, 0]
        # the feature points pin the contours they lie on (they need not lie on any)
        feature_pins = [Pin((float(x[0]), float(x[1])), (float(y[0]), float(y[1])), required=False)
                        for x, y in zip(carried_a, fp[:, 1])]
        # the caller's point pins seen where the features carry A, like everything else
        moved = []
        for pin in pin_list:
            if not isinstance(pin.a, int):
                q = align(np.array([pin.a], dtype=np.float64))[0]
                pin = replace(pin, a=(float(q[0]), float(q[1])))
            moved.append(pin)
        pin_list = feature_pins + moved
    def made(plain: Collection[tuple[int, int]]) -> Morph:
        plan = plan_morph(a, b, method=method, pairing=pairing, contour_pairing=contour_pairing, pins=pin_list,
                          align=align, alignment=alignment, symmetry=symmetry, as_drawn=as_drawn,
                          meshes=path in MIRRORED_PATHS and features is None, plain_mirrors=plain, **params)
        return Morph(a, b, plan, path, schedule, features, turn=alignment == "auto")

    m = made(())
    if m.unmirrored:
        # symmetric shapes whose moves could not be made symmetric: planned again with the
        # search's own correspondence, and the morph whose frames lean less kept
        pairs = {(m.plan.shapes[k].a, m.plan.shapes[k].b) for k in m.unmirrored}
        other = made({(int(x), int(y)) for x, y in pairs if x is not None and y is not None})
        axes = {k: str(m.plan.shapes[k].mirror) for k in m.unmirrored}
        if _lean(other, axes) < _lean(m, axes):
            return other
    return m


def _lean(m: Morph, axes: dict[int, str]) -> float:
    """How far the shapes ``axes`` (index: mirror axis) of ``m``'s frames at a quarter, half
    and three quarters are from symmetric, at worst (:func:`vecblend.morph.mirror.asymmetry`)."""
    off, shapes = m.plan.contour_offsets, m.plan.shapes
    worst = 0.0
    for t in (0.25, 0.5, 0.75):
        seg = m.sample(t).segments
        for k, axis in axes.items():
            worst = max(worst, asymmetry(seg[int(off[shapes[k].start]):int(off[shapes[k].stop])], axis))
    return worst
