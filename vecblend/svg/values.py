"""Attribute value syntax: lengths and units, number lists, transforms, viewBox and
preserveAspectRatio (SVG 2 §4.2, §8.5–8.6; CSS Values 4 for units)."""

from __future__ import annotations

import math
import re

from ..model import IDENTITY, Affine, compose

__all__ = [
    "parse_length",
    "parse_number_list",
    "parse_transform",
    "parse_view_box",
    "viewbox_transform",
]

_LENGTH = re.compile(r"\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*(px|mm|cm|in|pt|pc|em|ex|rem|q|%)?\s*$", re.I)
_ABS_UNITS = {"px": 1.0, "mm": 96 / 25.4, "cm": 96 / 2.54, "in": 96.0, "pt": 96 / 72, "pc": 16.0, "q": 96 / 101.6}
_NUM = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")


def parse_length(
    text: str | None,
    reference: float = 0.0,
    font_size: float = 16.0,
    default: float | None = None,
    root_font_size: float = 16.0,
) -> float | None:
    """A length in user units; percentages are of ``reference``. ``default`` when absent
    or invalid.

    >>> round(parse_length("10mm"), 6), parse_length("50%", reference=300), parse_length("2em", font_size=10)
    (37.795276, 150.0, 20.0)
    """
    if text is None:
        return default
    m = _LENGTH.match(text)
    if m is None:
        return default
    v = float(m.group(1))
    if not math.isfinite(v):
        return default
    unit = (m.group(2) or "").lower()
    if unit in ("", "px"):
        return v
    if unit == "%":
        return v * reference / 100.0
    if unit == "em":
        return v * font_size
    if unit == "rem":
        return v * root_font_size
    if unit == "ex":
        return v * font_size / 2
    return v * _ABS_UNITS[unit]


def parse_number_list(text: str | None) -> list[float]:
    """Numbers separated by whitespace and/or commas (``points``, ``viewBox``)."""
    if not text:
        return []
    out = [float(x) for x in _NUM.findall(text)]
    return [v for v in out if math.isfinite(v)] if len(out) else out


_TRANSFORM_FN = re.compile(r"\s*,?\s*(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\)\s*", re.I)


def parse_transform(text: str | None) -> Affine | None:
    """An SVG ``transform`` list as one affine. ``None`` when the text is not valid, in
    which case SVG ignores the attribute.

    >>> parse_transform("translate(10) scale(2)")
    (2.0, 0.0, 0.0, 2.0, 10.0, 0.0)
    """
    if text is None:
        return IDENTITY
    text = text.strip()
    if not text or text == "none":
        return IDENTITY
    m: Affine = IDENTITY
    pos = 0
    while pos < len(text):
        mt = _TRANSFORM_FN.match(text, pos)
        if mt is None:
            return None
        pos = mt.end()
        name = mt.group(1).lower()
        # CSS transforms write units; SVG attributes may not, but accept both
        raw = re.sub(r"(deg|px)\b", "", mt.group(2), flags=re.I)
        args = [float(x) for x in _NUM.findall(raw)]
        if any(not math.isfinite(a) for a in args):
            return None
        n = len(args)
        if name == "matrix" and n == 6:
            t: Affine = tuple(args)  # type: ignore[assignment]
        elif name == "translate" and n in (1, 2):
            t = (1.0, 0.0, 0.0, 1.0, args[0], args[1] if n == 2 else 0.0)
        elif name == "scale" and n in (1, 2):
            t = (args[0], 0.0, 0.0, args[1] if n == 2 else args[0], 0.0, 0.0)
        elif name == "rotate" and n in (1, 3):
            a = math.radians(args[0])
            c, s = math.cos(a), math.sin(a)
            t = (c, s, -s, c, 0.0, 0.0)
            if n == 3:
                cx, cy = args[1], args[2]
                t = compose(compose((1.0, 0.0, 0.0, 1.0, cx, cy), t), (1.0, 0.0, 0.0, 1.0, -cx, -cy))
        elif name == "skewx" and n == 1:
            t = (1.0, 0.0, math.tan(math.radians(args[0])), 1.0, 0.0, 0.0)
        elif name == "skewy" and n == 1:
            t = (1.0, math.tan(math.radians(args[0])), 0.0, 1.0, 0.0, 0.0)
        else:
            return None
        m = compose(m, t)
    return m


def parse_view_box(text: str | None) -> tuple[float, float, float, float] | None:
    """``(x, y, w, h)`` or ``None`` when absent or invalid (w, h must be positive)."""
    if text is None:
        return None
    v = parse_number_list(text)
    if len(v) != 4 or v[2] <= 0 or v[3] <= 0:
        return None
    return (v[0], v[1], v[2], v[3])


def viewbox_transform(
    view_box: tuple[float, float, float, float],
    x: float,
    y: float,
    width: float,
    height: float,
    par: str | None,
) -> Affine:
    """The transform mapping ``view_box`` onto the viewport ``(x, y, width, height)``
    under ``preserveAspectRatio`` (SVG 2 §8.6)."""
    vx, vy, vw, vh = view_box
    sx, sy = width / vw, height / vh
    words = (par or "xMidYMid meet").split()
    if words and words[0] == "defer":
        words = words[1:]
    align = words[0] if words else "xMidYMid"
    slice_ = len(words) > 1 and words[1] == "slice"
    if align == "none":
        return (sx, 0.0, 0.0, sy, x - vx * sx, y - vy * sy)
    s = max(sx, sy) if slice_ else min(sx, sy)
    tx, ty = x - vx * s, y - vy * s
    free_w, free_h = width - vw * s, height - vh * s
    if "xMid" in align:
        tx += free_w / 2
    elif "xMax" in align:
        tx += free_w
    if "YMid" in align:
        ty += free_h / 2
    elif "YMax" in align:
        ty += free_h
    return (s, 0.0, 0.0, s, tx, ty)
