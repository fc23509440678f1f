"""Colours: CSS colour syntax in, sRGB out, and the OKLab space for perceptual blending.

CSS Color 4 parsing is tinycss2's (named colours, hex with alpha, ``rgb()``/``hsl()``/
``hwb()`` in both comma and space syntax); ``oklab()``/``oklch()`` are converted here with
Björn Ottosson's published matrices (the same that CSS Color 4 §9 uses).
"""

from __future__ import annotations

import functools
import math

import numpy as np
import tinycss2.color4 as _c4

from .model import Color

__all__ = ["parse_color", "srgb_to_oklab", "oklab_to_srgb", "color_to_oklab", "oklab_to_color"]

CURRENT_COLOR = "currentcolor"


def _clamp01(v: float) -> float:
    return 0.0 if v < 0 else 1.0 if v > 1 else float(v)


def parse_color(text: str) -> Color | str | None:
    """Parse a CSS colour. Returns a :class:`Color`, the string ``"currentcolor"``, or
    ``None`` when the text is not a colour.

    >>> parse_color("rgb(255 0 0 / 50%)")
    Color(r=1.0, g=0.0, b=0.0, a=0.5)
    >>> parse_color("currentColor")
    'currentcolor'
    """
    c = _c4.parse_color(text.strip())
    if c is None:
        return None
    if isinstance(c, str):
        return CURRENT_COLOR if c.lower() == CURRENT_COLOR else None
    alpha = _clamp01(c.alpha)
    if c.space in ("srgb", "hsl", "hwb"):
        r, g, b = c.to("srgb").coordinates
    elif c.space in ("oklab", "oklch"):
        L, a, b_ = c.coordinates
        if c.space == "oklch":
            L, ch, h = c.coordinates
            a, b_ = ch * math.cos(math.radians(h)), ch * math.sin(math.radians(h))
        r, g, b = oklab_to_srgb(np.array([L, a, b_]))
    else:
        return None
    return Color(_clamp01(r), _clamp01(g), _clamp01(b), alpha)


def _to_linear(c: np.ndarray) -> np.ndarray:
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _to_gamma(c: np.ndarray) -> np.ndarray:
    c = np.asarray(c, dtype=np.float64)
    a = np.abs(c)
    return np.sign(c) * np.where(a <= 0.0031308, 12.92 * a, 1.055 * a ** (1 / 2.4) - 0.055)


_M1 = np.array(
    [
        [0.4122214708, 0.5363325363, 0.0514459929],
        [0.2119034982, 0.6806995451, 0.1073969566],
        [0.0883024619, 0.2817188376, 0.6299787005],
    ]
)
_M2 = np.array(
    [
        [0.2104542553, 0.7936177850, -0.0040720468],
        [1.9779984951, -2.4285922050, 0.4505937099],
        [0.0259040371, 0.7827717662, -0.8086757660],
    ]
)
_M1_INV = np.linalg.inv(_M1)
_M2_INV = np.linalg.inv(_M2)


def srgb_to_oklab(rgb: np.ndarray) -> np.ndarray:
    """sRGB (gamma-encoded, [..., 3]) to OKLab ([..., 3])."""
    lms = _to_linear(rgb) @ _M1.T
    return np.cbrt(lms) @ _M2.T


def oklab_to_srgb(lab: np.ndarray) -> np.ndarray:
    """OKLab ([..., 3]) to gamma-encoded sRGB ([..., 3]), not clipped."""
    lms = (np.asarray(lab, dtype=np.float64) @ _M2_INV.T) ** 3
    return _to_gamma(lms @ _M1_INV.T)


# --- one colour at a time (blending frames): plain floats, no array overhead ----------------


def _lin(c: float) -> float:
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def _gam(c: float) -> float:
    a = abs(c)
    v = 12.92 * a if a <= 0.0031308 else 1.055 * a ** (1 / 2.4) - 0.055
    return v if c >= 0 else -v


_M1L = _M1.tolist()
_M2L = _M2.tolist()
_M1IL = _M1_INV.tolist()
_M2IL = _M2_INV.tolist()


@functools.lru_cache(maxsize=4096)
def color_to_oklab(c: Color) -> tuple[float, float, float]:
    """OKLab of one colour (cached: a morph blends the same few colours every frame)."""
    r, g, b = _lin(c.r), _lin(c.g), _lin(c.b)
    lms = [math.copysign(abs(m[0] * r + m[1] * g + m[2] * b) ** (1 / 3), m[0] * r + m[1] * g + m[2] * b) for m in _M1L]
    return tuple(m[0] * lms[0] + m[1] * lms[1] + m[2] * lms[2] for m in _M2L)


def oklab_to_color(lab: tuple[float, float, float], alpha: float = 1.0) -> Color:
    """The sRGB colour of an OKLab triple, clipped into gamut."""
    lms = [(m[0] * lab[0] + m[1] * lab[1] + m[2] * lab[2]) ** 3 for m in _M2IL]
    rgb = [_clamp01(_gam(m[0] * lms[0] + m[1] * lms[1] + m[2] * lms[2])) for m in _M1IL]
    return Color(rgb[0], rgb[1], rgb[2], alpha)
