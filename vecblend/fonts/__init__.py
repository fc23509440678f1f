"""Fonts: glyphs in and out through fontTools' pens, master blending, compatible fonts.

- :mod:`.pens` — :class:`DrawingPen`, glyph loading, drawing back into any pen, TrueType
  glyphs for compatible masters.
- :mod:`.masters` — exact blends of compatible masters, compatibility for incompatible ones.
- :mod:`.build` — point-compatible master fonts and a variable font built from them.
- :mod:`.layout` — a line of text from advance widths and kerning, for specimens.
"""

from __future__ import annotations

from .masters import CompatibleGlyphs, blend_masters, compatible_glyphs
from .pens import DrawingPen, advance_width, draw, glyph_drawing, glyph_name, load_font, point_compatible, tt_glyphs

__all__ = [
    "CompatibleGlyphs",
    "DrawingPen",
    "advance_width",
    "blend_masters",
    "compatible_glyphs",
    "draw",
    "glyph_drawing",
    "glyph_name",
    "load_font",
    "point_compatible",
    "tt_glyphs",
]
