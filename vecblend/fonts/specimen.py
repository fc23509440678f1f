"""Specimens: a line of text set at several blends of two masters (a weight ramp).

Each row is the text at one blend ``t``: every glyph is the blend of its two masters
(:func:`vecblend.morph`: exact point interpolation where the masters are compatible, the
correspondence machinery where they are not), advances and kerning are interpolated
the same way, and a label set in the first master gives ``t``.
"""

from __future__ import annotations

from typing import Any, Callable, Iterable, Sequence

from ..errors import FontError
from ..model import Drawing, Shape
from .layout import kerning, set_line
from .pens import advance_width, glyph_drawing, glyph_name, load_font

__all__ = ["Blender", "ramp"]


class Blender:
    """Glyph blends of two master fonts, one morph per glyph, prepared once and cached."""

    def __init__(self, font_a: Any, font_b: Any, **params: Any) -> None:
        self.fonts = (load_font(font_a), load_font(font_b))
        self.kern = tuple(kerning(f) for f in self.fonts)
        self.params = params
        self._morphs: dict[str, Any] = {}
        self._names: dict[str, tuple[str, str]] = {}

    def names(self, ch: str) -> tuple[str, str]:
        if ch not in self._names:
            self._names[ch] = (glyph_name(self.fonts[0], ch), glyph_name(self.fonts[1], ch))
        return self._names[ch]

    def glyph(self, ch: str, t: float) -> Drawing:
        from ..morph import morph

        if ch not in self._morphs:
            na, nb = self.names(ch)
            self._morphs[ch] = morph(glyph_drawing(self.fonts[0], na), glyph_drawing(self.fonts[1], nb), **self.params)
        return self._morphs[ch].at(t)

    def advance(self, ch: str, t: float) -> float:
        na, nb = self.names(ch)
        return (1 - t) * advance_width(self.fonts[0], na) + t * advance_width(self.fonts[1], nb)

    def kerning(self, left: str, right: str, t: float) -> float:
        (la, lb), (ra, rb) = self.names(left), self.names(right)
        return (1 - t) * self.kern[0](la, ra) + t * self.kern[1](lb, rb)

    def line(self, text: str, t: float, *, scale: float, origin: tuple[float, float]) -> tuple[list[Shape], float]:
        glyphs = [self.glyph(ch, t) for ch in text]
        advances = [self.advance(ch, t) for ch in text]
        kerns = [self.kerning(text[i], text[i + 1], t) for i in range(len(text) - 1)] + [0.0]
        return set_line(glyphs, advances, kerns, scale=scale, origin=origin)


def ramp(
    font_a: Any,
    font_b: Any,
    text: str,
    steps: int = 7,
    *,
    size: float = 72.0,
    labels: bool = True,
    progress: Callable[[Iterable[float]], Iterable[float]] | None = None,
    **params: Any,
) -> Drawing:
    """The text at ``steps`` blends from ``font_a`` (t=0) to ``font_b`` (t=1), one row
    each, ``size`` pixels to the em. ``params`` go to the morph.

    A character missing from either font raises :class:`~vecblend.errors.FontError`."""
    if not text:
        raise ValueError("the specimen text is empty")
    if steps < 2:
        raise ValueError(f"a ramp needs at least 2 steps, got {steps}")
    bl = Blender(font_a, font_b, **params)
    upm = float(bl.fonts[0]["head"].unitsPerEm)
    scale = size / upm
    row = 1.3 * size
    margin = 0.4 * size
    label_w = 2.2 * size if labels else 0.0
    ts: Sequence[float] = [k / (steps - 1) for k in range(steps)]
    shapes: list[Shape] = []
    width = 0.0
    for k, t in enumerate(progress(ts) if progress else ts):
        base = margin + row * k + size
        if labels:
            lab, _ = bl.line(f"{t:.2f}", 0.0, scale=0.35 * scale, origin=(margin, base))
            shapes += lab
        line, w = bl.line(text, t, scale=scale, origin=(margin + label_w, base))
        shapes += line
        width = max(width, w)
    W = 2 * margin + label_w + width
    H = 2 * margin + row * (steps - 1) + 1.35 * size
    if W <= 0 or H <= 0:
        raise FontError("the specimen is empty")
    return Drawing(tuple(shapes), width=W, height=H)
