"""Drawings to SVG text.

Compact output with shortest round-trip number formatting (``repr`` of a float, trimmed),
closed contours written with ``Z``, straight cubics as ``L``. Every shape becomes one
``<path>``; gradients go to ``<defs>``; groups with opacity or a clip become ``<g>``.
Geometry is written in drawing coordinates, so a shape's stroke space is written as a
``transform`` on the path with the geometry mapped back into it; ``parse_svg(to_svg(d))``
reproduces ``d`` (coordinates to float round-off when a transform is involved).
"""

from __future__ import annotations

import os
from xml.sax.saxutils import quoteattr

import numpy as np

from ..io import atomic_write
from ..model import IDENTITY, Color, Contour, Drawing, LinearGradient, Paint, RadialGradient, Shape, apply_affine, invert

__all__ = ["to_svg", "write_svg", "path_data", "fmt", "Defs"]


def fmt(v: float) -> str:
    """Shortest text that parses back to the same float (``-0`` becomes ``0``).

    >>> fmt(1.0), fmt(0.5), fmt(-0.0), fmt(1e-7), fmt(123456789.0)
    ('1', '.5', '0', '1e-07', '123456789')
    """
    v = float(v)
    if v == 0:
        return "0"
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    s = repr(v)
    if "e" not in s:
        if s.startswith("0."):
            s = s[1:]
        elif s.startswith("-0."):
            s = "-" + s[2:]
    return s


def path_data(contours: tuple[Contour, ...] | list[Contour], m=None) -> str:
    """SVG path data for contours (optionally mapped by the affine ``m``)."""
    out: list[str] = []
    for c in contours:
        seg = c.segments if m is None else apply_affine(m, c.segments)
        lines = c.is_line
        out.append(f"M{fmt(seg[0, 0, 0])} {fmt(seg[0, 0, 1])}")
        n = len(seg)
        for i, (s, is_line) in enumerate(zip(seg, lines)):
            if c.closed and i == n - 1 and is_line and n > 1 and not np.array_equal(s[0], s[3]):
                break  # Z draws the closing line (but not a zero-length one: keep it explicit)
            if is_line:
                out.append(f"L{fmt(s[3, 0])} {fmt(s[3, 1])}")
            else:
                out.append("C" + " ".join(fmt(v) for v in s[1:].reshape(-1)))
        if c.closed:
            out.append("Z")
    return "".join(out)


def _color(c: Color) -> str:
    return c.to_hex()


def _gradient(g: LinearGradient | RadialGradient, gid: str) -> str:
    attrs = [f'id="{gid}"']
    if g.units != "objectBoundingBox":
        attrs.append('gradientUnits="userSpaceOnUse"')
    if g.transform != IDENTITY:
        attrs.append(f'gradientTransform="matrix({" ".join(fmt(v) for v in g.transform)})"')
    if g.spread != "pad":
        attrs.append(f'spreadMethod="{g.spread}"')
    if isinstance(g, LinearGradient):
        tag = "linearGradient"
        attrs += [f'x1="{fmt(g.x1)}"', f'y1="{fmt(g.y1)}"', f'x2="{fmt(g.x2)}"', f'y2="{fmt(g.y2)}"']
    else:
        tag = "radialGradient"
        attrs += [f'cx="{fmt(g.cx)}"', f'cy="{fmt(g.cy)}"', f'r="{fmt(g.r)}"', f'fx="{fmt(g.fx)}"', f'fy="{fmt(g.fy)}"']
        if g.fr:
            attrs.append(f'fr="{fmt(g.fr)}"')
    stops = "".join(
        f'<stop offset="{fmt(s.offset)}" stop-color="{_color(s.color)}"'
        + (f' stop-opacity="{fmt(s.color.a)}"' if s.color.a != 1 else "")
        + "/>"
        for s in g.stops
    )
    return f"<{tag} {' '.join(attrs)}>{stops}</{tag}>"


class Defs:
    """The gradients one document refers to, each written once under its own id
    (``ref`` gives the ``url(#id)``; ``items`` the elements for ``<defs>``). Ids are
    ``prefix`` and a number: documents that share a page need prefixes of their own."""

    def __init__(self, prefix: str = "g") -> None:
        self.prefix = prefix
        self.items: list[str] = []
        self.ids: dict[object, str] = {}

    def ref(self, g: LinearGradient | RadialGradient) -> str:
        key = g
        if key not in self.ids:
            gid = f"{self.prefix}{len(self.ids)}"
            self.ids[key] = gid
            self.items.append(_gradient(g, gid))
        return f"url(#{self.ids[key]})"


def _source(src, defs: Defs) -> str:
    if src is None:
        return "none"
    if isinstance(src, Color):
        return _color(src)
    return defs.ref(src)


def paint_attributes(p: Paint, defs: Defs) -> list[str]:
    """Attributes for a paint, leaving out SVG's initial values."""
    a: list[str] = []
    fill = _source(p.fill, defs)
    if fill != "#000000":
        a.append(f'fill="{fill}"')
    fill_alpha = p.fill_opacity * (p.fill.a if isinstance(p.fill, Color) else 1.0)
    if p.fill is not None and fill_alpha != 1:
        a.append(f'fill-opacity="{fmt(fill_alpha)}"')
    if p.fill_rule != "nonzero":
        a.append('fill-rule="evenodd"')
    if p.stroke is not None:
        a.append(f'stroke="{_source(p.stroke, defs)}"')
        stroke_alpha = p.stroke_opacity * (p.stroke.a if isinstance(p.stroke, Color) else 1.0)
        if stroke_alpha != 1:
            a.append(f'stroke-opacity="{fmt(stroke_alpha)}"')
        if p.stroke_width != 1:
            a.append(f'stroke-width="{fmt(p.stroke_width)}"')
        if p.stroke_linejoin != "miter":
            a.append(f'stroke-linejoin="{p.stroke_linejoin}"')
        if p.stroke_linecap != "butt":
            a.append(f'stroke-linecap="{p.stroke_linecap}"')
        if p.stroke_miterlimit != 4:
            a.append(f'stroke-miterlimit="{fmt(p.stroke_miterlimit)}"')
        if p.stroke_dasharray:
            a.append(f'stroke-dasharray="{" ".join(fmt(v) for v in p.stroke_dasharray)}"')
        if p.stroke_dashoffset:
            a.append(f'stroke-dashoffset="{fmt(p.stroke_dashoffset)}"')
    if p.opacity != 1:
        a.append(f'opacity="{fmt(p.opacity)}"')
    return a


def shape_element(shape: Shape, defs: Defs) -> str:
    attrs = []
    if shape.id:
        attrs.append(f"id={quoteattr(shape.id)}")
    m = None
    if shape.transform != IDENTITY:
        m = invert(shape.transform)
        attrs.append(f'transform="matrix({" ".join(fmt(v) for v in shape.transform)})"')
    attrs.append(f'd="{path_data(shape.contours, m)}"')
    attrs += paint_attributes(shape.paint, defs)
    return f"<path {' '.join(attrs)}/>"


def to_svg(drawing: Drawing, id_prefix: str = "g") -> str:
    """The drawing as a standalone SVG document.

    >>> from vecblend import parse_svg
    >>> to_svg(parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4">'
    ...                  '<rect width="2" height="2" fill="red"/></svg>'))  # doctest: +NORMALIZE_WHITESPACE
    '<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4" viewBox="0 0 4 4">\\n<path d="M0 0L2 0L2 2L0 2Z" fill="#ff0000"/>\\n</svg>\\n'
    """
    defs = Defs(id_prefix)
    body: list[str] = []
    clip_defs: list[str] = []
    for close, opened, shape in drawing.layers():
        body.extend("</g>" for _ in range(close))
        for gid in opened:
            g = drawing.groups[gid]
            attrs = []
            if g.opacity != 1:
                attrs.append(f'opacity="{fmt(g.opacity)}"')
            if g.clip is not None:
                cid = f"c{gid}"
                clip_defs.append(f'<clipPath id="{cid}"><path d="{path_data(g.clip)}"/></clipPath>')
                attrs.append(f'clip-path="url(#{cid})"')
            body.append(f"<g {' '.join(attrs)}>" if attrs else "<g>")
        if shape is not None:
            body.append(shape_element(shape, defs))
    vb = drawing.view_box
    assert vb is not None
    head = (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{fmt(drawing.width)}" height="{fmt(drawing.height)}" '
        f'viewBox="{" ".join(fmt(v) for v in vb)}"'
    )
    if drawing.preserve_aspect_ratio != "xMidYMid meet":
        head += f' preserveAspectRatio="{drawing.preserve_aspect_ratio}"'
    parts = [head + ">"]
    if defs.items or clip_defs:
        parts.append("<defs>" + "".join(defs.items) + "".join(clip_defs) + "</defs>")
    parts.extend(body)
    parts.append("</svg>")
    return "\n".join(parts) + "\n"


def write_svg(drawing: Drawing, path: str | os.PathLike[str]) -> None:
    """Write :func:`to_svg` output to ``path`` atomically (a failed write leaves any old
    file untouched)."""
    atomic_write(path, to_svg(drawing).encode("utf-8"))
