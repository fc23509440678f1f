"""Rendering drawings with skia: anti-aliased fills, strokes, gradients and layers.

The viewBox is mapped onto the canvas as SVG maps a root viewBox (preserveAspectRatio).
Fills are drawn in drawing space; strokes and gradients in the shape's own coordinate
system (``Shape.transform``), so a stroke under a non-uniform scale is as thick as SVG makes
it. Groups with opacity are composited as one layer (``saveLayerAlpha``); nested viewports
clip; an element with both fill and stroke and ``opacity`` below 1 is its own layer.
"""

from __future__ import annotations

import math
import struct
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..color import parse_color
from ..errors import RenderError
from ..model import (
    IDENTITY,
    Affine,
    Color,
    Contour,
    Drawing,
    LinearGradient,
    Paint,
    RadialGradient,
    Shape,
    apply_affine,
    compose,
    invert,
)
from ..svg.values import viewbox_transform

__all__ = ["render_array", "render_png", "canvas_size", "draw_drawing"]


def canvas_size(drawing: Drawing, width: int | None = None, height: int | None = None) -> tuple[int, int]:
    """Pixel size for a render: both given, one given (the other keeps the drawing's
    aspect ratio), or the drawing's own size."""
    for name, v in (("width", width), ("height", height)):
        if v is not None and (not isinstance(v, (int, np.integer)) or v <= 0):
            raise ValueError(f"{name} must be a positive integer, got {v!r}")
    if width is None and height is None:
        w, h = math.ceil(drawing.width), math.ceil(drawing.height)
    elif width is None:
        assert height is not None
        w, h = max(1, round(height * drawing.width / drawing.height)), int(height)
    elif height is None:
        w, h = int(width), max(1, round(width * drawing.height / drawing.width))
    else:
        w, h = int(width), int(height)
    if max(w, h) > config.MAX_RENDER_SIDE:
        raise RenderError(f"canvas {w}x{h} exceeds the limit of {config.MAX_RENDER_SIDE} pixels a side")
    return w, h


def _skia():
    import skia  # heavy: imported only when rendering

    return skia


def _matrix(m: Affine) -> Any:
    skia = _skia()
    a, b, c, d, e, f = m
    return skia.Matrix.MakeAll(a, c, e, b, d, f, 0, 0, 1)


# skia's own path serialization (SkPath::writeToMemory, format 5): a header of four int32
# (version | fill type << 8, point count, conic count, verb count), the points as float32
# pairs, then the verbs as bytes padded to four. Reading it back is one call for a whole
# shape; format 5 is checked once against a path built call by call (_serialized_ok), and
# a skia that writes another format gets the call-by-call builder.
_MOVE, _CUBIC, _CLOSE = b"\x00", b"\x04", b"\x05"
_serialized: bool | None = None


def _serialized_ok() -> bool:
    global _serialized
    if _serialized is None:
        c = Contour(np.array([[[0.5, 1.0], [2.0, 3.0], [4.0, 5.0], [6.0, 7.5]], [[6.0, 7.5], [5.0, 4.0], [3.0, 2.0], [0.5, 1.0]]]))
        o = Contour(np.array([[[9.0, 9.0], [9.5, 9.0], [10.0, 9.5], [10.0, 10.0]]]), closed=False)
        try:
            _serialized = bool(_path_read([c, o], "evenodd", None) == _path_calls([c, o], "evenodd", None))
        except Exception:  # noqa: BLE001 - any failure means: do not use it
            _serialized = False
    return _serialized


def _fill_type(fill_rule: str) -> Any:
    skia = _skia()
    return skia.PathFillType.kEvenOdd if fill_rule == "evenodd" else skia.PathFillType.kWinding


_LAYOUTS: dict[tuple[int, ...], tuple[NDArray[np.intp], bytes, int]] = {}


def _layout(contours: tuple[Contour, ...] | list[Contour]) -> tuple[NDArray[np.intp], bytes, int]:
    """For contours of these segment counts and closings: which rows of their stacked
    ``(4·S, 2)`` control points make the path's points (each contour's first point, then
    three a segment), and the verbs. Kept per structure: a morph's frames share one."""
    key = tuple(len(c) * 2 + c.closed for c in contours)
    hit = _LAYOUTS.get(key)
    if hit is not None:
        return hit
    idx = []
    verbs = []
    row = 0
    for c in contours:
        k = len(c)
        idx.append(np.concatenate([[4 * row], (4 * (row + np.arange(k))[:, None] + [1, 2, 3]).ravel()]))
        verbs.append(_MOVE + _CUBIC * k + (_CLOSE if c.closed else b""))
        row += k
    vb = b"".join(verbs)
    out = (np.concatenate(idx).astype(np.intp), vb + b"\x00" * (-len(vb) % 4), len(vb))
    if len(_LAYOUTS) > 4096:
        _LAYOUTS.clear()
    _LAYOUTS[key] = out
    return out


def _path_read(contours: tuple[Contour, ...] | list[Contour], fill_rule: str, m: Affine | None) -> Any:
    """The path of ``contours`` read from skia's serialized form (None: skia refused it)."""
    skia = _skia()
    idx, verbs, nverbs = _layout(contours)
    seg = contours[0].segments if len(contours) == 1 else np.concatenate([c.segments for c in contours])
    # each point as one complex number: gathering whole 16-byte points is several times
    # faster than gathering rows of two floats
    pts = np.ascontiguousarray(seg).reshape(-1, 2).view(np.complex128).ravel().take(idx).view(np.float64).reshape(-1, 2)
    if m is not None:
        pts = apply_affine(m, pts)
    head = struct.pack("<iiii", 5 | ((1 if fill_rule == "evenodd" else 0) << 8), len(pts), 0, nverbs)
    with np.errstate(over="ignore"):  # beyond float32: skia refuses it below, the slow path draws what it can
        f32 = pts.astype(np.float32)
    data = head + f32.tobytes() + verbs
    p = skia.Path()
    if p.readFromMemory(data) != len(data):
        return None
    return p


def _path_calls(contours: tuple[Contour, ...] | list[Contour], fill_rule: str, m: Affine | None) -> Any:
    """The path of ``contours``, one skia call a segment."""
    skia = _skia()
    p = skia.Path()
    move, cubic, close = p.moveTo, p.cubicTo, p.close
    for c in contours:
        seg = c.segments if m is None else apply_affine(m, c.segments)
        rows = seg.reshape(len(seg), 8).tolist()
        move(rows[0][0], rows[0][1])
        for r in rows:
            cubic(r[2], r[3], r[4], r[5], r[6], r[7])
        if c.closed:
            close()
    p.setFillType(_fill_type(fill_rule))
    return p


def _path(contours: tuple[Contour, ...] | list[Contour], fill_rule: str = "nonzero", m: Affine | None = None) -> Any:
    """One skia path of all of a shape's contours; every segment is a cubic (a straight one,
    handles at thirds, is drawn, stroked and joined as the line it is). ``m`` maps the
    points first."""
    if _serialized_ok():
        p = _path_read(contours, fill_rule, m)
        if p is not None:
            return p
    return _path_calls(contours, fill_rule, m)


def _argb(c: Color, alpha: float = 1.0) -> int:
    skia = _skia()
    r, g, b, a = c.to_rgba8()
    return skia.ColorSetARGB(round(a * alpha), r, g, b)


def _shader(src: LinearGradient | RadialGradient, bbox: Any, to_canvas: Affine, alpha: float) -> Any:
    """A skia shader for a gradient; ``to_canvas`` maps gradient user space to the space
    the path is drawn in."""
    skia = _skia()
    m = to_canvas
    if src.units == "objectBoundingBox":
        x, y, w, h = bbox.left(), bbox.top(), bbox.width(), bbox.height()
        if w <= 0 or h <= 0:
            return None
        m = compose(m, (w, 0.0, 0.0, h, x, y))
    m = compose(m, src.transform)
    if invert(m) is None:
        return None
    colors = [_argb(s.color, alpha) for s in src.stops]
    pos = [s.offset for s in src.stops]
    mode = {"pad": skia.TileMode.kClamp, "reflect": skia.TileMode.kMirror, "repeat": skia.TileMode.kRepeat}[src.spread]
    local = _matrix(m)
    if isinstance(src, LinearGradient):
        if (src.x1, src.y1) == (src.x2, src.y2):
            return ("solid", src.stops[-1].color)
        return skia.GradientShader.MakeLinear(
            [skia.Point(src.x1, src.y1), skia.Point(src.x2, src.y2)], colors, pos, mode, 0, local
        )
    # SVG 2: a focal circle outside the end circle makes a cone, the rest left unpainted
    # (what skia's two-point conical gradient draws; SVG 1.1 moved the focus onto the edge)
    fx, fy, fr = src.fx, src.fy, src.fr
    return skia.GradientShader.MakeTwoPointConical(
        skia.Point(fx, fy), fr, skia.Point(src.cx, src.cy), src.r, colors, pos, mode, 0, local
    )


def _set_source(p: Any, src: Any, alpha: float, bbox: Any, to_canvas: Affine) -> bool:
    skia = _skia()
    if isinstance(src, Color):
        p.setColor4f(skia.Color4f(src.r, src.g, src.b, src.a * alpha))
        return True
    sh = _shader(src, bbox, to_canvas, alpha)
    if sh is None:
        return False
    if isinstance(sh, tuple):
        c = sh[1]
        p.setColor4f(skia.Color4f(c.r, c.g, c.b, c.a * alpha))
        return True
    p.setShader(sh)
    return True


_JOIN = {"miter": "kMiter_Join", "miter-clip": "kMiter_Join", "arcs": "kMiter_Join", "round": "kRound_Join", "bevel": "kBevel_Join"}
_CAP = {"butt": "kButt_Cap", "round": "kRound_Cap", "square": "kSquare_Cap"}


_PAINTS: dict[tuple[Any, ...], Any] = {}


def _cached(key: tuple[Any, ...], make: Any) -> Any:
    """A skia paint made once per distinct key: a morph draws the same few paints every
    frame (skia paints are not changed once made, so they can be shared)."""
    p = _PAINTS.get(key)
    if p is None:
        if len(_PAINTS) > 4096:
            _PAINTS.clear()
        p = _PAINTS[key] = make()
    return p


def _solid_fill(c: Color, alpha: float) -> Any:
    skia = _skia()
    p = skia.Paint(AntiAlias=True)
    p.setColor4f(skia.Color4f(c.r, c.g, c.b, c.a * alpha))
    return p


def _stroke_paint(paint: Paint) -> Any:
    skia = _skia()
    p = skia.Paint(AntiAlias=True, Style=skia.Paint.kStroke_Style)
    p.setStrokeWidth(paint.stroke_width)
    p.setStrokeJoin(getattr(skia.Paint, _JOIN[paint.stroke_linejoin]))
    p.setStrokeCap(getattr(skia.Paint, _CAP[paint.stroke_linecap]))
    p.setStrokeMiter(paint.stroke_miterlimit)
    if paint.stroke_dasharray:
        p.setPathEffect(skia.DashPathEffect.Make(list(paint.stroke_dasharray), paint.stroke_dashoffset))
    return p


def _solid_stroke(paint: Paint, alpha: float) -> Any:
    skia = _skia()
    p = _stroke_paint(paint)
    c = paint.stroke
    assert isinstance(c, Color)
    p.setColor4f(skia.Color4f(c.r, c.g, c.b, c.a * alpha))
    return p


def _gradient_paint(key: tuple[Any, ...], make: Any, src: Any, alpha: float, bbox: Any) -> Any:
    """A paint with a gradient shader, or None when the gradient paints nothing. A
    gradient in user space does not depend on the shape's box, so its paint is made once;
    one in the shape's bounding box is made for the box at hand."""
    def build() -> Any:
        p = make()
        return p if _set_source(p, src, alpha, bbox, IDENTITY) else None

    if getattr(src, "units", None) == "userSpaceOnUse":
        return _cached(key, build)
    return build()


def shape_ops(shape: Shape) -> tuple[float | None, list[tuple[Any, Any, Any]]]:
    """The skia draws one shape makes: ``(layer alpha or None, [(matrix or None, path,
    paint)])``. Solid fills draw in drawing space; strokes and gradient fills in the
    shape's own space (``Shape.transform``), where SVG defines them: the drawing-space path
    mapped there by skia."""
    paint: Paint = shape.paint
    fill = paint.fill is not None and paint.fill_opacity > 0
    stroke = paint.stroke is not None and paint.stroke_opacity > 0 and paint.stroke_width > 0
    layer = paint.opacity < 1.0 and fill and stroke
    alpha = 1.0 if layer else paint.opacity
    ops: list[tuple[Any, Any, Any]] = []
    path = _path(shape.contours, paint.fill_rule)
    local_path = local = None
    if stroke or (fill and not isinstance(paint.fill, Color)):
        if shape.transform == IDENTITY:
            local_path = path
        else:
            inv = invert(shape.transform)
            if inv is not None:
                local_path = _skia().Path(path)
                local_path.transform(_matrix(inv))
                local = _matrix(shape.transform)
    bbox = local_path.computeTightBounds() if local_path is not None else None
    if fill:
        if isinstance(paint.fill, Color):
            a = paint.fill_opacity * alpha
            ops.append((None, path, _cached(("fill", paint.fill, a), lambda: _solid_fill(paint.fill, a))))
        elif local_path is not None:
            a = paint.fill_opacity * alpha
            fp = _gradient_paint(("fill", paint.fill, a), lambda: _skia().Paint(AntiAlias=True), paint.fill, a, bbox)
            if fp is not None:
                ops.append((local, local_path, fp))
    if stroke and local_path is not None:
        a = paint.stroke_opacity * alpha
        key: tuple[Any, ...]
        if isinstance(paint.stroke, Color):
            key = ("stroke", paint.stroke, a, paint.stroke_width, paint.stroke_linejoin, paint.stroke_linecap,
                   paint.stroke_miterlimit, paint.stroke_dasharray, paint.stroke_dashoffset)
            ops.append((local, local_path, _cached(key, lambda: _solid_stroke(paint, a))))
        else:
            key = ("stroke", paint.stroke, a, paint.stroke_width, paint.stroke_linejoin, paint.stroke_linecap,
                   paint.stroke_miterlimit, paint.stroke_dasharray, paint.stroke_dashoffset)
            sp = _gradient_paint(key, lambda: _stroke_paint(paint), paint.stroke, a, bbox)
            if sp is not None:
                ops.append((local, local_path, sp))
    return (paint.opacity if layer else None), ops


def replay(canvas: Any, layer: float | None, ops: list[tuple[Any, Any, Any]]) -> None:
    """Draw what :func:`shape_ops` made."""
    if layer is not None:
        canvas.saveLayerAlpha(None, round(layer * 255))
    for m, path, p in ops:
        if m is None:
            canvas.drawPath(path, p)
        else:
            canvas.save()
            canvas.concat(m)
            canvas.drawPath(path, p)
            canvas.restore()
    if layer is not None:
        canvas.restore()


def draw_drawing(canvas: Any, drawing: Drawing, width: int, height: int) -> None:
    """Draw ``drawing`` onto a skia canvas of ``width`` × ``height`` pixels."""
    skia = _skia()
    vb = drawing.view_box
    assert vb is not None
    canvas.save()
    canvas.concat(_matrix(viewbox_transform(vb, 0, 0, width, height, drawing.preserve_aspect_ratio)))
    saves: list[int] = []
    for close, opened, shape in drawing.layers():
        for _ in range(close):
            canvas.restoreToCount(saves.pop())
        for gid in opened:
            g = drawing.groups[gid]
            saves.append(canvas.getSaveCount())
            canvas.save()
            if g.clip is not None:
                canvas.clipPath(_path(g.clip), skia.ClipOp.kIntersect, True)
            if g.opacity < 1.0:
                canvas.saveLayerAlpha(None, round(g.opacity * 255))
        if shape is not None:
            replay(canvas, *shape_ops(shape))
    canvas.restore()


def _background(background: str | Color | None) -> Color | None:
    """The background colour asked for (a CSS colour or a Color), or None."""
    if background is None or isinstance(background, Color):
        return background
    bg = parse_color(background)
    if not isinstance(bg, Color):
        raise ValueError(f"background {background!r} is not a colour")
    return bg


def _surface(drawing: Drawing, width: int | None, height: int | None, background: str | Color | None, pixels=None):
    """Draw onto a new raster surface (onto ``pixels``, a zeroed premultiplied RGBA array of
    the right size, when given)."""
    skia = _skia()
    w, h = canvas_size(drawing, width, height)
    if pixels is None:
        surface = skia.Surface(w, h)
    else:
        surface = skia.Surface(pixels, colorType=skia.ColorType.kRGBA_8888_ColorType, alphaType=skia.AlphaType.kPremul_AlphaType)
    canvas = surface.getCanvas()
    bg = _background(background)
    if bg is not None:
        canvas.clear(skia.Color4f(bg.r, bg.g, bg.b, bg.a))
    elif pixels is None:  # given pixels are zeros already: transparent
        canvas.clear(skia.ColorTRANSPARENT)
    draw_drawing(canvas, drawing, w, h)
    return surface


def render_array(
    drawing: Drawing,
    width: int | None = None,
    height: int | None = None,
    background: str | Color | None = None,
    premultiplied: bool = False,
) -> NDArray[np.uint8]:
    """Render to an ``(h, w, 4)`` uint8 RGBA array: straight alpha, or skia's own
    premultiplied pixels with ``premultiplied=True`` (no conversion: faster).

    >>> from vecblend import parse_svg
    >>> d = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 2 2">'
    ...               '<rect width="1" height="2" fill="red"/></svg>')
    >>> render_array(d, 4, 4)[0, :, 0].tolist()
    [255, 255, 0, 0]
    """
    w, h = canvas_size(drawing, width, height)
    px = np.zeros((h, w, 4), dtype=np.uint8)
    bg = _background(background)
    surface = _surface(drawing, w, h, bg, px)
    del surface
    if premultiplied or (bg is not None and bg.a >= 1.0):
        return px  # (over an opaque background every pixel is opaque: nothing to divide)
    # skia draws premultiplied; only partly covered pixels need dividing by their alpha
    flat = px.reshape(-1, 4)
    edge = np.flatnonzero((flat[:, 3] - np.uint8(1)) < np.uint8(254))  # 1 <= alpha <= 254
    if len(edge):
        rgba = flat[edge].astype(np.uint32)
        al = rgba[:, 3:4]
        flat[edge, :3] = np.minimum(255, (rgba[:, :3] * 255 + al // 2) // al).astype(np.uint8)
    return px




def render_png(
    drawing: Drawing, width: int | None = None, height: int | None = None, background: str | Color | None = None
) -> bytes:
    """Render to PNG bytes. ``width``/``height`` in pixels (see :func:`canvas_size`);
    ``background`` a CSS colour, transparent when ``None``."""
    skia = _skia()
    img = _surface(drawing, width, height, background).makeImageSnapshot()
    data = img.encodeToData(skia.EncodedImageFormat.kPNG, 100)
    if data is None:
        raise RenderError("skia could not encode the PNG")
    return bytes(data)


def render_pdf(drawing: Drawing, width: int | None = None, height: int | None = None) -> bytes:
    """One PDF page of the drawing, in vectors (skia's PDF backend); ``width``/``height``
    in PDF points, as for :func:`canvas_size`."""
    skia = _skia()
    w, h = canvas_size(drawing, width, height)
    stream = skia.DynamicMemoryWStream()
    document = skia.PDF.MakeDocument(stream)
    canvas = document.beginPage(w, h)
    draw_drawing(canvas, drawing, w, h)
    document.endPage()
    document.close()
    data = stream.detachAsData()
    out = bytes(data) if data is not None else b""
    if not out.startswith(b"%PDF"):
        raise RenderError("skia could not write the PDF")
    return out
