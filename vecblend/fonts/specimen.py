"""Specimens: text set at blends of master fonts — a weight ramp of two masters, or a
grid over two axes of several masters (weight × width from four, say). Labels are set in
the first master, and left out when it lacks the digits.

Every glyph is a blend of its masters: two masters go through :func:`vecblend.morph`
(exact point interpolation where they are compatible, the correspondence machinery where
they are not); more go through :func:`~vecblend.fonts.masters.compatible_masters` and
fontTools' ``VariationModel``. Advance widths and kerning are blended with the same
weights. A label set in the first master names each row or cell.
"""

from __future__ import annotations

from typing import Any, Callable, Iterable, Mapping, Sequence

from ..errors import FontError
from ..model import Drawing, Shape
from .layout import kerning, set_line
from .masters import blend_masters, compatible_masters
from .pens import advance_width, glyph_drawing, glyph_name, load_font

__all__ = ["Blender", "MasterSet", "grid", "ramp"]


class _Fonts:
    """What blending text needs from a set of master fonts; subclasses say how a glyph
    is blended and with which weight each master's metrics count."""

    def __init__(self, fonts: Sequence[Any], **params: Any) -> None:
        self.fonts = tuple(load_font(f) for f in fonts)
        self.kern = tuple(kerning(f) for f in self.fonts)
        self.params = params
        self._names: dict[str, tuple[str, ...]] = {}
        self._advances: dict[str, tuple[float, ...]] = {}

    def names(self, ch: str) -> tuple[str, ...]:
        if ch not in self._names:
            self._names[ch] = tuple(glyph_name(f, ch) for f in self.fonts)
        return self._names[ch]

    def can_set(self, text: str) -> bool:
        """Whether every master has a glyph for every character of ``text``."""
        return all(ord(ch) in f.getBestCmap() for f in self.fonts for ch in set(text))

    def masters(self, ch: str) -> list[Drawing]:
        return [glyph_drawing(f, n) for f, n in zip(self.fonts, self.names(ch))]

    def weights(self, where: Any) -> Sequence[float]:
        raise NotImplementedError

    def glyph(self, ch: str, where: Any) -> Drawing:
        raise NotImplementedError

    def advance(self, ch: str, where: Any) -> float:
        if ch not in self._advances:  # each master's advance, read once per character
            self._advances[ch] = tuple(advance_width(f, n) for f, n in zip(self.fonts, self.names(ch), strict=True))
        return sum(wi * a for wi, a in zip(self.weights(where), self._advances[ch], strict=True))

    def kerning(self, left: str, right: str, where: Any) -> float:
        w = self.weights(where)
        return sum(wi * k(a, b) for wi, k, a, b in zip(w, self.kern, self.names(left), self.names(right)))

    def line(self, text: str, where: Any, *, scale: float, origin: tuple[float, float]) -> tuple[list[Shape], float]:
        glyphs = [self.glyph(ch, where) for ch in text]
        advances = [self.advance(ch, where) for ch in text]
        kerns = [self.kerning(text[i], text[i + 1], where) for i in range(len(text) - 1)] + [0.0]
        return set_line(glyphs, advances, kerns, scale=scale, origin=origin)


class Blender(_Fonts):
    """Blends of two master fonts at ``t`` in [0, 1]: one morph per glyph, made once."""

    def __init__(self, font_a: Any, font_b: Any, **params: Any) -> None:
        super().__init__((font_a, font_b), **params)
        self._morphs: dict[str, Any] = {}

    def weights(self, t: float) -> Sequence[float]:
        return (1.0 - t, t)

    def glyph(self, ch: str, t: float) -> Drawing:
        from ..morph.sample import morph

        if ch not in self._morphs:
            a, b = self.masters(ch)
            self._morphs[ch] = morph(a, b, **self.params)
        return self._morphs[ch].at(t)


class MasterSet(_Fonts):
    """Blends of any number of master fonts at normalised design-space locations
    (``{"wght": 1}`` for the bold master, say; 0 is the default, the first master)."""

    def __init__(self, fonts: Sequence[Any], locations: Sequence[Mapping[str, float]], **params: Any) -> None:
        from fontTools.varLib.models import VariationModel

        if len(fonts) != len(locations):
            raise ValueError(f"{len(fonts)} fonts but {len(locations)} locations")
        super().__init__(fonts, **params)
        self.locations = [dict(loc) for loc in locations]
        self.model = VariationModel(self.locations)
        self._compatible: dict[str, list[Drawing]] = {}

    def weights(self, where: Mapping[str, float]) -> Sequence[float]:
        return self.model.getMasterScalars(dict(where))

    def glyph(self, ch: str, where: Mapping[str, float]) -> Drawing:
        if ch not in self._compatible:
            self._compatible[ch] = compatible_masters(self.masters(ch), **self.params)
        return blend_masters(self._compatible[ch], self.locations, where)


def _sized(shapes: list[Shape], width: float, height: float) -> Drawing:
    if width <= 0 or height <= 0:
        raise FontError("the specimen is empty")
    return Drawing(tuple(shapes), width=width, height=height)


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
    labels = labels and bl.can_set("0123456789.")  # labels are set in the masters themselves
    scale = size / float(bl.fonts[0]["head"].unitsPerEm)
    row, margin = 1.3 * size, 0.4 * size
    label_w = 2.2 * size if labels else 0.0
    ts: Sequence[float] = [k / (steps - 1) for k in range(steps)]
    shapes: list[Shape] = []
    width = 0.0
    for k, t in enumerate(progress(ts) if progress else ts):
        base = margin + row * k + size
        if labels:
            shapes += bl.line(f"{t:.2f}", 0.0, scale=0.35 * scale, origin=(margin, base))[0]
        line, w = bl.line(text, t, scale=scale, origin=(margin + label_w, base))
        shapes += line
        width = max(width, w)
    return _sized(shapes, 2 * margin + label_w + width, 2 * margin + row * (steps - 1) + 1.35 * size)


def grid(
    fonts: Sequence[Any],
    locations: Sequence[Mapping[str, float]],
    text: str,
    rows: Sequence[Mapping[str, float]],
    columns: Sequence[Mapping[str, float]],
    *,
    size: float = 72.0,
    labels: bool = True,
    progress: Callable[[Iterable[int]], Iterable[int]] | None = None,
    **params: Any,
) -> Drawing:
    """The text in a table: cell (r, c) set at the location ``rows[r] | columns[c]``
    (normalised, as for :class:`MasterSet`). Each column is as wide as its widest cell."""
    if not text:
        raise ValueError("the specimen text is empty")
    if not rows or not columns:
        raise ValueError("a grid needs at least one row and one column")
    ms = MasterSet(fonts, locations, **params)
    labels = labels and ms.can_set("0123456789.+-" + "".join(k for loc in [*rows, *columns] for k in loc))
    scale = size / float(ms.fonts[0]["head"].unitsPerEm)
    row_h, margin, gap = 1.4 * size, 0.4 * size, 0.5 * size
    label_w = 2.6 * size if labels else 0.0
    cells: list[list[tuple[list[Shape], float]]] = []
    for r in progress(range(len(rows))) if progress else range(len(rows)):
        cells.append([ms.line(text, {**rows[r], **columns[c]}, scale=scale, origin=(0.0, 0.0)) for c in range(len(columns))])
    col_w = [max(cells[r][c][1] for r in range(len(rows))) for c in range(len(columns))]
    shapes: list[Shape] = []
    top = margin + (0.5 * size if labels else 0.0)

    def label(where: Mapping[str, float]) -> str:
        return " ".join(f"{k}{v:+.2f}" for k, v in sorted(where.items())) or "default"

    if labels:
        x = margin + label_w
        for c in range(len(columns)):
            shapes += ms.line(label(columns[c]), {}, scale=0.25 * scale, origin=(x, margin + 0.3 * size))[0]
            x += col_w[c] + gap
    for r in range(len(rows)):
        base = top + row_h * r + size
        if labels:
            shapes += ms.line(label(rows[r]), {}, scale=0.25 * scale, origin=(margin, base))[0]
        x = margin + label_w
        for c in range(len(columns)):
            placed, _ = cells[r][c]
            shapes += [_moved(s, x, base) for s in placed]
            x += col_w[c] + gap
    width = 2 * margin + label_w + sum(col_w) + gap * (len(columns) - 1)
    return _sized(shapes, width, top + row_h * (len(rows) - 1) + 1.4 * size + margin)


def _moved(s: Shape, dx: float, dy: float) -> Shape:
    return Shape(tuple(c.transformed((1.0, 0.0, 0.0, 1.0, dx, dy)) for c in s.contours), s.paint, s.transform, (), s.id)
