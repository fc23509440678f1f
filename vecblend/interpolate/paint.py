"""Blending paint: colours in OKLab, opacities, stroke widths and dashes, gradients.

Colours are blended in OKLab (Ottosson 2020), where equal steps look equal and a blend of
two saturated colours does not pass through grey mud the way sRGB blending does.
``none`` ↔ colour goes through alpha (the missing side takes the other's colour at zero
opacity); colour ↔ gradient treats the colour as a gradient of one colour; two gradients
of one kind blend their geometry and their stops (merged at the union of offsets); a
linear ↔ radial change passes through the solid mean colour at t = 0.5. Discrete
properties (joins, caps, fill rule) switch at t = 0.5.
"""

from __future__ import annotations

import math

import numpy as np

from ..color import color_to_oklab, oklab_to_color, oklab_to_srgb, srgb_to_oklab
from ..model import Color, GradientStop, LinearGradient, Paint, RadialGradient

__all__ = ["blend_color", "blend_paint", "fade", "stop_color"]


def _lerp(a: float, b: float, t: float) -> float:
    return a if t == 0.0 else b if t == 1.0 else (1.0 - t) * a + t * b


def blend_color(a: Color, b: Color, t: float) -> Color:
    """OKLab blend of two colours (alpha linearly)."""
    if t == 0.0:
        return a
    if t == 1.0:
        return b
    la, lb = color_to_oklab(a.with_alpha(1.0)), color_to_oklab(b.with_alpha(1.0))
    return oklab_to_color(tuple((1 - t) * x + t * y for x, y in zip(la, lb)), _lerp(a.a, b.a, t))  # type: ignore[arg-type]


def _mean_color(src) -> Color:
    if isinstance(src, Color):
        return src
    lab = np.mean([srgb_to_oklab(np.array([s.color.r, s.color.g, s.color.b])) for s in src.stops], axis=0)
    r, g, b = np.clip(oklab_to_srgb(lab), 0, 1)
    return Color(float(r), float(g), float(b), float(np.mean([s.color.a for s in src.stops])))


def stop_color(stops: tuple[GradientStop, ...], x: float) -> Color:
    """The colour a gradient's stops give at offset x (linear between stops, as SVG)."""
    if x <= stops[0].offset:
        return stops[0].color
    for s0, s1 in zip(stops, stops[1:]):
        if x <= s1.offset:
            f = 0.0 if s1.offset == s0.offset else (x - s0.offset) / (s1.offset - s0.offset)
            c0, c1 = s0.color, s1.color
            return Color(*(float(_lerp(u, v, f)) for u, v in zip((c0.r, c0.g, c0.b, c0.a), (c1.r, c1.g, c1.b, c1.a))))
    return stops[-1].color


def _merge_stops(a: tuple[GradientStop, ...], b: tuple[GradientStop, ...], t: float) -> tuple[GradientStop, ...]:
    offsets = sorted({s.offset for s in a} | {s.offset for s in b})
    return tuple(GradientStop(o, blend_color(stop_color(a, o), stop_color(b, o), t)) for o in offsets)


def _as_gradient(src, like):
    """A colour as a gradient shaped like ``like`` (so that geometry is kept)."""
    stops = (GradientStop(0.0, src), GradientStop(1.0, src))
    if isinstance(like, LinearGradient):
        return LinearGradient(like.x1, like.y1, like.x2, like.y2, stops, like.units, like.transform, like.spread)
    return RadialGradient(like.cx, like.cy, like.r, like.fx, like.fy, stops, like.fr, like.units, like.transform, like.spread)


def _blend_source(a, b, t: float):
    if t == 0.0:
        return a
    if t == 1.0:
        return b
    if a is None and b is None:
        return None
    # a missing side takes the other's colour; its opacity (lerped to 0 by blend_paint)
    # does the fading, once
    if a is None:
        a = _mean_color(b)
    if b is None:
        b = _mean_color(a)
    if isinstance(a, Color) and isinstance(b, Color):
        return blend_color(a, b, t)
    if isinstance(a, Color):
        a = _as_gradient(a, b)
    if isinstance(b, Color):
        b = _as_gradient(b, a)
    if type(a) is not type(b) or a.units != b.units:
        # different kinds: each fades to the common mean colour, meeting at t = 0.5
        mean = blend_color(_mean_color(a), _mean_color(b), 0.5)
        side, f = (a, 2 * t) if t < 0.5 else (b, 2 * (1 - t))
        stops = tuple(GradientStop(s.offset, blend_color(s.color, mean, f)) for s in side.stops)
        return mean if f >= 1.0 else _with_stops(side, stops)
    stops = _merge_stops(a.stops, b.stops, t)
    tr = tuple(_lerp(u, v, t) for u, v in zip(a.transform, b.transform))
    spread = a.spread if t < 0.5 else b.spread
    if isinstance(a, LinearGradient):
        x1, y1, x2, y2 = _blend_vector((a.x1, a.y1, a.x2, a.y2), (b.x1, b.y1, b.x2, b.y2), t)
        return LinearGradient(x1, y1, x2, y2, stops, a.units, tr, spread)  # type: ignore[arg-type]
    return RadialGradient(_lerp(a.cx, b.cx, t), _lerp(a.cy, b.cy, t), _lerp(a.r, b.r, t), _lerp(a.fx, b.fx, t),
                          _lerp(a.fy, b.fy, t), stops, _lerp(a.fr, b.fr, t), a.units, tr, spread)  # type: ignore[arg-type]


def _blend_vector(a: tuple[float, float, float, float], b: tuple[float, float, float, float],
                  t: float) -> tuple[float, float, float, float]:
    """A linear gradient's vector (x1, y1, x2, y2) at t, by its centre, angle and length —
    as the feature lines move — so that a horizontal gradient turning vertical turns (its
    ends lerped would meet half way, and the gradient would collapse to a flat colour)."""
    ca = ((a[0] + a[2]) / 2, (a[1] + a[3]) / 2)
    cb = ((b[0] + b[2]) / 2, (b[1] + b[3]) / 2)
    la, lb = math.hypot(a[2] - a[0], a[3] - a[1]), math.hypot(b[2] - b[0], b[3] - b[1])
    if la == 0 or lb == 0:  # no direction to turn: the ends lerped
        return (_lerp(a[0], b[0], t), _lerp(a[1], b[1], t), _lerp(a[2], b[2], t), _lerp(a[3], b[3], t))
    ta, tb = math.atan2(a[3] - a[1], a[2] - a[0]), math.atan2(b[3] - b[1], b[2] - b[0])
    turn = (tb - ta + math.pi) % (2 * math.pi) - math.pi  # the shorter way round
    if abs(turn) < 1e-12:  # not turning: the ends lerped are exact (and free of rounding)
        return (_lerp(a[0], b[0], t), _lerp(a[1], b[1], t), _lerp(a[2], b[2], t), _lerp(a[3], b[3], t))
    ang, ln = ta + t * turn, _lerp(la, lb, t)
    cx, cy = _lerp(ca[0], cb[0], t), _lerp(ca[1], cb[1], t)
    dx, dy = 0.5 * ln * math.cos(ang), 0.5 * ln * math.sin(ang)
    return (cx - dx, cy - dy, cx + dx, cy + dy)


def _with_stops(g, stops):
    if isinstance(g, LinearGradient):
        return LinearGradient(g.x1, g.y1, g.x2, g.y2, stops, g.units, g.transform, g.spread)
    return RadialGradient(g.cx, g.cy, g.r, g.fx, g.fy, stops, g.fr, g.units, g.transform, g.spread)


def _blend_dashes(a: tuple[float, ...], b: tuple[float, ...], t: float) -> tuple[float, ...]:
    if not a and not b:
        return ()
    if not a or not b:
        # dashing appears: from (or to) dashes whose gaps are zero
        base = a or b
        solid = tuple(v if i % 2 == 0 else 0.0 for i, v in enumerate(base))
        a, b = (solid, b) if not a else (a, solid)
    n = int(np.lcm(len(a), len(b)))
    aa, bb = (a * (n // len(a))), (b * (n // len(b)))
    out = tuple(_lerp(x, y, t) for x, y in zip(aa, bb))
    return out if sum(out) > 0 else ()


def blend_paint(a: Paint, b: Paint, t: float) -> Paint:
    """The paint at time t (0 gives ``a``, 1 gives ``b``, exactly)."""
    if t == 0.0:
        return a
    if t == 1.0:
        return b
    half = t < 0.5
    fill_op_a = a.fill_opacity if a.fill is not None else 0.0
    fill_op_b = b.fill_opacity if b.fill is not None else 0.0
    stroke_op_a = a.stroke_opacity if a.stroke is not None else 0.0
    stroke_op_b = b.stroke_opacity if b.stroke is not None else 0.0
    width_a = a.stroke_width if a.stroke is not None else b.stroke_width
    width_b = b.stroke_width if b.stroke is not None else a.stroke_width
    return Paint(
        fill=_blend_source(a.fill, b.fill, t),
        fill_opacity=_lerp(fill_op_a, fill_op_b, t),
        fill_rule=a.fill_rule if half else b.fill_rule,
        stroke=_blend_source(a.stroke, b.stroke, t),
        stroke_opacity=_lerp(stroke_op_a, stroke_op_b, t),
        stroke_width=_lerp(width_a, width_b, t),
        stroke_linejoin=a.stroke_linejoin if half else b.stroke_linejoin,
        stroke_linecap=a.stroke_linecap if half else b.stroke_linecap,
        stroke_miterlimit=_lerp(a.stroke_miterlimit, b.stroke_miterlimit, t),
        stroke_dasharray=_blend_dashes(a.stroke_dasharray, b.stroke_dasharray, t),
        stroke_dashoffset=_lerp(a.stroke_dashoffset, b.stroke_dashoffset, t),
        opacity=_lerp(a.opacity, b.opacity, t),
    )


def fade(p: Paint, alpha: float) -> Paint:
    """The paint with its opacity scaled by ``alpha`` (for shapes that appear or vanish)."""
    from dataclasses import replace

    return replace(p, opacity=p.opacity * alpha)
