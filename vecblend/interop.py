"""Outlines from and to the libraries design tooling holds them in: svgpathtools ``Path``
objects and shapely geometries, so that :func:`vecblend.morph` and
:func:`vecblend.correspond` take them directly.

Curves stay curves from svgpathtools (lines and quadratics become the cubics they are
exactly; arcs become cubics as the SVG reader makes them) and back (every segment a
``CubicBezier``, in drawing coordinates). Shapely's polygons are polygons: each ring a
closed contour, its vertices and orientation as given, holes made holes by the even-odd rule
whatever their orientation; back, a shape's filled region under its own fill rule,
flattened within ``tolerance``.
"""

from __future__ import annotations

from typing import Any, Iterable

import numpy as np

from .color import parse_color
from .errors import VecblendError
from .geometry.polygon import flatten_all, winding_numbers
from .model import IDENTITY, Color, Contour, Drawing, Paint, Shape

__all__ = ["from_svgpathtools", "to_svgpathtools", "from_shapely", "to_shapely", "as_drawing", "InteropError"]


class InteropError(VecblendError):
    """A geometry of another library that has no drawing (wrong type, not finite, empty)."""


def _paint(fill: str | Color, rule: str) -> Paint:
    colour = fill if isinstance(fill, Color) else parse_color(fill)
    if not isinstance(colour, Color):
        raise InteropError(f"fill {fill!r} is not a colour")
    if rule not in ("nonzero", "evenodd"):
        raise InteropError(f"fill rule {rule!r} is not 'nonzero' or 'evenodd'")
    return Paint(fill=colour, fill_rule="evenodd" if rule == "evenodd" else "nonzero")


def _drawing(shapes: list[Shape], width: float | None, height: float | None) -> Drawing:
    pts = [c.segments.reshape(-1, 2) for s in shapes for c in s.contours]
    if not pts:
        raise InteropError("no outline to draw")
    allp = np.vstack(pts)
    if not np.isfinite(allp).all():
        raise InteropError("coordinates that are not finite")
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    w = float(width) if width is not None else max(float(hi[0]), 1e-9)
    h = float(height) if height is not None else max(float(hi[1]), 1e-9)
    x0, y0 = min(0.0, float(lo[0])), min(0.0, float(lo[1]))
    return Drawing(tuple(shapes), width=w - x0, height=h - y0, view_box=(x0, y0, w - x0, h - y0))


def _cubic_rows(seg: Any) -> list[list[float]]:
    """One svgpathtools segment as cubic rows ``[x0, y0, x1, y1, x2, y2, x3, y3]``."""
    from .svg.pathdata import arc_to_cubics

    name = type(seg).__name__
    if name == "Line":
        p, q = seg.start, seg.end
        pts = [p, p + (q - p) / 3, p + 2 * (q - p) / 3, q]
    elif name == "QuadraticBezier":
        p, c, q = seg.start, seg.control, seg.end
        pts = [p, p + 2 * (c - p) / 3, q + 2 * (c - q) / 3, q]
    elif name == "CubicBezier":
        pts = [seg.start, seg.control1, seg.control2, seg.end]
    elif name == "Arc":
        return arc_to_cubics(seg.start.real, seg.start.imag, seg.radius.real, seg.radius.imag, float(seg.rotation),
                             bool(seg.large_arc), bool(seg.sweep), seg.end.real, seg.end.imag)
    else:
        raise InteropError(f"svgpathtools segment of type {name} is not known")
    return [[v for z in pts for v in (float(z.real), float(z.imag))]]


def from_svgpathtools(paths: Any, *, fill: str | Color = "black", fill_rule: str = "nonzero",
                      width: float | None = None, height: float | None = None) -> Drawing:
    """A :class:`Drawing` of svgpathtools ``Path`` objects (one or a sequence): a shape
    each, its continuous subpaths its contours (closed where the subpath is), painted
    ``fill`` under ``fill_rule``. The canvas is ``width`` × ``height`` (default: out to
    the outlines)."""
    try:
        from svgpathtools import Path
    except ImportError as e:  # pragma: no cover - a dependency
        raise InteropError("svgpathtools is not installed") from e
    items = [paths] if isinstance(paths, Path) else list(paths)
    shapes = []
    for k, path in enumerate(items):
        if not isinstance(path, Path):
            raise InteropError(f"item {k} is a {type(path).__name__}, not an svgpathtools Path")
        contours = []
        for sub in path.continuous_subpaths():
            rows = [r for seg in sub for r in _cubic_rows(seg)]
            if rows:
                contours.append(Contour(np.array(rows, dtype=np.float64).reshape(-1, 4, 2), closed=bool(sub.isclosed())))
        if contours:
            shapes.append(Shape(tuple(contours), _paint(fill, fill_rule), IDENTITY, (), None))
    return _drawing(shapes, width, height)


def to_svgpathtools(drawing: Drawing) -> list[Any]:
    """Per shape of ``drawing`` an svgpathtools ``Path`` of ``CubicBezier`` segments, in
    drawing coordinates (its contours one after another; a closed contour ends where it
    starts)."""
    from svgpathtools import CubicBezier, Path

    out = []
    for s in drawing.shapes:
        segs = []
        for c in s.contours:
            z = c.segments[..., 0] + 1j * c.segments[..., 1]
            segs += [CubicBezier(*row) for row in z.tolist()]
        out.append(Path(*segs))
    return out


def _polygons(geom: Any) -> Iterable[Any]:
    kind = geom.geom_type
    if kind == "Polygon":
        yield geom
    elif kind in ("MultiPolygon", "GeometryCollection"):
        for g in geom.geoms:
            yield from _polygons(g)
    else:
        raise InteropError(f"a shapely {kind} has no filled region (polygons only)")


def from_shapely(geom: Any, *, fill: str | Color = "black", width: float | None = None,
                 height: float | None = None) -> Drawing:
    """A :class:`Drawing` of a shapely polygon or multipolygon (or a sequence of them, a
    shape each): every ring a closed contour with its vertices and orientation as given,
    under the even-odd rule (so holes are holes whichever way they wind)."""
    items = list(geom) if isinstance(geom, (list, tuple)) else [geom]
    shapes = []
    for g in items:
        if not hasattr(g, "geom_type"):
            raise InteropError(f"a {type(g).__name__} is not a shapely geometry")
        rings = []
        for poly in _polygons(g):
            if poly.is_empty:
                continue
            for ring in [poly.exterior, *poly.interiors]:
                pts = np.asarray(ring.coords, dtype=np.float64)[:-1, :2]
                if len(pts) >= 3:
                    rings.append(Contour.polygon(pts))
        if rings:
            shapes.append(Shape(tuple(rings), _paint(fill, "evenodd"), IDENTITY, (), None))
    return _drawing(shapes, width, height)


def to_shapely(drawing: Drawing, tolerance: float | None = None) -> list[Any]:
    """Per shape of ``drawing`` its filled region as a shapely (Multi)Polygon: its closed
    contours flattened (``tolerance`` in drawing units; default 0.1% of the shape's
    diagonal), the faces of their arrangement kept where the shape's fill rule fills them."""
    import shapely

    out = []
    for s in drawing.shapes:
        closed = [c for c in s.contours if c.closed]
        if not closed:
            out.append(shapely.MultiPolygon())
            continue
        pts = np.vstack([c.segments.reshape(-1, 2) for c in closed])
        diag = float(np.hypot(*np.ptp(pts, axis=0)))
        tol = tolerance if tolerance is not None else 1e-3 * max(diag, 1e-300)
        per = max(8, int(np.ceil(np.sqrt(max(diag, 1e-300) / max(tol, 1e-300)))))
        rings = [r for r in flatten_all(closed, per_segment=min(per, 256)) if len(r) >= 3]
        lines = shapely.unary_union([shapely.LinearRing(r) for r in rings])
        faces = list(shapely.get_parts(shapely.polygonize([lines])))
        keep = []
        if faces:
            probes = np.array([f.representative_point().coords[0] for f in faces])
            wn = winding_numbers(probes, rings).sum(axis=1)
            filled = (wn % 2 == 1) if s.paint.fill_rule == "evenodd" else (wn != 0)
            keep = [f for f, k in zip(faces, filled) if k]
        region = shapely.unary_union(keep) if keep else shapely.MultiPolygon()
        out.append(region)
    return out


def as_drawing(x: Any) -> Drawing | None:
    """``x`` as a :class:`Drawing`: itself, or converted from an svgpathtools ``Path`` (or a
    list of them) or a shapely geometry; None when it is none of these."""
    if isinstance(x, Drawing):
        return x
    items = list(x) if isinstance(x, (list, tuple)) and x else [x]
    kinds = {type(i).__module__.split(".")[0] for i in items}
    if kinds == {"svgpathtools"}:
        return from_svgpathtools(x)
    if kinds == {"shapely"}:
        return from_shapely(x)
    return None
