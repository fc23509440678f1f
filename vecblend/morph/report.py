"""What a morph paired with what, in records a person (``str()``: a table) or a tool
(:meth:`MorphReport.to_dict`: JSON) can read. ``Morph.report()`` makes one;
``vecblend morph/frame --report [json]`` prints it."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from .. import config
from ..correspondence.align import Alignment
from .plan import AtPoint, FromContour, MorphPlan

__all__ = ["ContourReport", "ShapeReport", "MorphReport", "report_of"]


@dataclass(frozen=True)
class ContourReport:
    """One contour pair. ``a``, ``b``: the contour indices in the two shapes (None on the
    side where it is a point). ``method``: ``"as drawn"`` (already compatible, blended point
    for point), the correspondence method, or ``"point"`` (it grows or shrinks).
    ``work``: the correspondence's cost per unit length (both contours scaled to a mean
    perimeter of ``config.WORK_PERIMETER``, so pairs of any size compare); ``pins``: the
    pins that fixed it; ``point``: where it grows from or shrinks to."""

    kind: str
    a: int | None
    b: int | None
    role: str
    method: str
    segments: int
    work: float
    pins: int
    point: tuple[float, float] | None
    early: bool


@dataclass(frozen=True)
class ShapeReport:
    """One shape pair (``a`` or ``b`` None: it fades ``fade``), with its shapes' ids, the
    alignment its contours were matched under, whether the frames blend it as a turn
    (``turns``), the mirror kept, and the vertex path it got (``path``) and why
    (``path_reason``). ``halved_a``, ``halved_b``: a side cut in two along the mirror axis,
    as ``(the contours cut, the pieces' numbers)`` — the rows' contour numbers count the
    pieces (:class:`~vecblend.morph.plan.AxisCut`)."""

    a: int | None
    b: int | None
    id: str | None
    fade: str | None
    alignment: Alignment
    mirror: str | None
    contours: tuple[ContourReport, ...]
    turns: bool = False
    path: str | None = None
    path_reason: str | None = None
    halved_a: tuple[tuple[int, ...], tuple[int, ...]] | None = None
    halved_b: tuple[tuple[int, ...], tuple[int, ...]] | None = None


@dataclass(frozen=True)
class MorphReport:
    """The whole morph: correspondence method, vertex paths, shapes, and what it leaves
    out (``notes``)."""

    method: str
    path: str
    shapes: tuple[ShapeReport, ...]
    notes: tuple[str, ...]

    def to_dict(self) -> dict[str, Any]:
        """Plain data (JSON-ready)."""
        def alignment(al: Alignment) -> dict[str, Any] | None:
            if not al.aligned:
                return None
            return {"matrix": list(al.matrix), "turn_degrees": float(np.degrees(al.angle)),
                    "stretch": list(al.stretch), "residual": al.residual}

        return {
            "method": self.method, "path": self.path, "notes": list(self.notes),
            "shapes": [{
                "a": s.a, "b": s.b, "id": s.id, "fade": s.fade, "alignment": alignment(s.alignment),
                "mirror": s.mirror, "turns": s.turns, "path": s.path, "path_reason": s.path_reason,
                "halved_a": None if s.halved_a is None else {"contours": list(s.halved_a[0]), "halves": list(s.halved_a[1])},
                "halved_b": None if s.halved_b is None else {"contours": list(s.halved_b[0]), "halves": list(s.halved_b[1])},
                "contours": [{
                    "kind": c.kind, "a": c.a, "b": c.b, "role": c.role, "method": c.method,
                    "segments": c.segments, "work": c.work, "pins": c.pins,
                    "point": list(c.point) if c.point is not None else None, "early": c.early,
                } for c in s.contours],
            } for s in self.shapes],
        }

    def __str__(self) -> str:
        def idx(v: int | None) -> str:
            return "-" if v is None else str(v)

        lines = [f"morph: {self.method} correspondence, {self.path} paths, {len(self.shapes)} shapes"]
        for s in self.shapes:
            head = f"shape {idx(s.a)} -> {idx(s.b)}" + (f" #{s.id}" if s.id else "")
            extra = []
            if s.fade:
                extra.append(f"fades {s.fade}")
            al = s.alignment
            if al.aligned:
                extra.append(f"aligned: turn {np.degrees(al.angle):.1f} deg, stretch {al.stretch[0]:.3g} x "
                             f"{al.stretch[1]:.3g} (fit {100 * al.residual:.2f}% of the diagonal)"
                             + (", blended as a turn" if s.turns else ""))
            if s.mirror:
                extra.append(f"kept symmetric ({s.mirror} axis)")
            for side, halved in (("A", s.halved_a), ("B", s.halved_b)):
                if halved is not None:
                    cut, made = (", ".join(map(str, x)) for x in halved)
                    extra.append(f"{side} cut in two at the axis (its contours {cut} are contours {made} below)")
            if s.path and (s.path != self.path or s.path_reason != "asked for"):
                extra.append(f"{s.path} path ({s.path_reason})")
            lines.append(head + (": " + "; ".join(extra) if extra else ""))
            lines.append(f"  {'contour':<10} {'kind':<8} {'role':<6} {'method':<9} {'segments':>8} {'work':>7} {'pins':>5}"
                         "  grows from / shrinks to")
            for c in s.contours:
                where = "" if c.point is None else f"({c.point[0]:.4g}, {c.point[1]:.4g})"
                if c.early and c.point is not None:
                    where += ", in the " + ("first" if c.kind == "shrinks" else "second") + " half"
                work = "-" if c.method in ("point", "as drawn") else f"{c.work:.3g}"
                lines.append(f"  {idx(c.a):>3} -> {idx(c.b):<3} {c.kind:<8} {c.role:<6} {c.method:<9} {c.segments:>8}"
                             f" {work:>7} {c.pins:>5}  {where}".rstrip())
        for n in self.notes:
            lines.append(f"note: {n}")
        return "\n".join(lines)


def report_of(plan: MorphPlan, path: str, turning: frozenset[int] = frozenset(),
              paths: Sequence[Any] = ()) -> MorphReport:
    """The report of a planned morph sampled with vertex paths ``path``; ``turning``: the
    shapes (indices in the plan) whose aligned pose the frames blend as a turn; ``paths``:
    per shape the path it got and why (records with ``path`` and ``reason``)."""
    chosen: dict[int, list[Any]] = {}
    for p in paths:
        chosen.setdefault(p.shape, []).append(p)
    shapes = []
    for k, s in enumerate(plan.shapes):
        cs = []
        for c in s.contours:
            point = None
            for r in (c.recipe_a, c.recipe_b):
                if isinstance(r, AtPoint):
                    point = r.point
            drawn = isinstance(c.recipe_a, FromContour) and isinstance(c.recipe_b, FromContour) and \
                c.recipe_a.pieces is None and c.recipe_b.pieces is None
            method = "point" if point is not None else ("as drawn" if drawn else plan.method)
            cs.append(ContourReport(c.kind, c.pair[0], c.pair[1], c.role, method, c.segments,
                                    float(c.cost) / config.WORK_PERIMETER, len(c.pins), point, c.early))
        got = chosen.get(k, [])
        if len(got) == 1:
            path_of, why = got[0].path, got[0].reason
        elif got:  # groups of contours on their own paths
            path_of = "/".join(sorted({g.path for g in got}))
            why = "; ".join(f"contours {', '.join(map(str, g.contours))}: {g.path}, {g.reason}" for g in got)
        else:
            path_of = why = None
        halves = [None if cut is None else (cut.contours, cut.numbers) for cut in (s.halved_a, s.halved_b)]
        shapes.append(ShapeReport(s.a, s.b, s.id, s.fade, s.alignment, s.mirror, tuple(cs), k in turning,
                                  path_of, why, halves[0], halves[1]))
    return MorphReport(plan.method, path, tuple(shapes), plan.notes)
