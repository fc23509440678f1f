"""Fonts: glyphs in and out through fontTools' pens, master blending, compatible fonts.

- :mod:`.pens` — :class:`DrawingPen`, glyph loading, drawing back into any pen, TrueType
  glyphs for compatible masters.
- :mod:`.masters` — exact blends of compatible masters, compatibility for incompatible ones.
- :mod:`.smooth` — cuts made for compatibility placed so that smooth nodes stay smooth.
- :mod:`.glyphs` — one glyph of two masters: kept, kept as a composite, rebuilt, left out.
- :mod:`.otl` — the second master's layout tables in the first master's structure.
- :mod:`.convert` — TrueType outlines to CFF, for masters of both kinds.
- :mod:`.rename` — glyphs two fonts name differently, paired by character.
- :mod:`.build` — point-compatible master fonts from whole fonts, and a variable font.
- :mod:`.check` — fontTools' own checks of a variable font (interpolatable, instancer, TTX).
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
