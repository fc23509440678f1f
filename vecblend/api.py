"""File-level operations: what each CLI verb does, callable from Python too."""

from __future__ import annotations

import os

from .io import atomic_write
from .model import Color, Drawing, LinearGradient, RadialGradient
from .render.raster import render_png
from .svg.read import read_svg
from .svg.write import fmt

__all__ = ["render_file", "describe", "read_svg"]


def render_file(
    src: str | os.PathLike[str],
    dst: str | os.PathLike[str],
    width: int | None = None,
    height: int | None = None,
    background: str | None = None,
) -> None:
    """Read ``src``, render it and write the PNG to ``dst`` atomically."""
    png = render_png(read_svg(src), width=width, height=height, background=background)
    atomic_write(dst, png)


def _paint_source(src) -> str:
    if src is None:
        return "none"
    if isinstance(src, Color):
        return src.to_hex()
    if isinstance(src, LinearGradient):
        return f"linear-gradient({len(src.stops)} stops)"
    if isinstance(src, RadialGradient):
        return f"radial-gradient({len(src.stops)} stops)"
    return str(src)


def _bounds(b) -> str:
    return "empty" if b is None else "[" + ", ".join(fmt(round(v, 4)) for v in b) + "]"


def describe(d: Drawing) -> str:
    """A human-readable summary: size, viewBox, and per shape its structure and paint."""
    lines = [
        f"size {fmt(d.width)} x {fmt(d.height)}, viewBox {' '.join(fmt(v) for v in d.view_box or ())}",
        f"{len(d.shapes)} shapes, {sum(len(s.contours) for s in d.shapes)} contours, "
        f"{d.segment_count} segments, bounds {_bounds(d.bounds())}",
    ]
    for i, s in enumerate(d.shapes):
        p = s.paint
        closed = sum(c.closed for c in s.contours)
        paint = f"fill {_paint_source(p.fill)}"
        if p.fill is not None and p.fill_opacity != 1:
            paint += f" @{fmt(round(p.fill_opacity, 4))}"
        if p.fill_rule != "nonzero":
            paint += " evenodd"
        if p.stroke is not None:
            paint += f", stroke {_paint_source(p.stroke)} width {fmt(round(p.stroke_width, 4))}"
        if p.opacity != 1:
            paint += f", opacity {fmt(round(p.opacity, 4))}"
        name = f" #{s.id}" if s.id else ""
        lines.append(
            f"  shape {i}{name}: {len(s.contours)} contours ({closed} closed), {s.segment_count} segments, "
            f"bounds {_bounds(s.bounds())}, {paint}"
        )
    return "\n".join(lines)
