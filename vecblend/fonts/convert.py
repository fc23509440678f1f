"""TrueType outlines to CFF: every quadratic is a cubic (its handles two thirds of the way
to the control point), so a TrueType master can meet a CFF master in a CFF2 variable font.
On-curve points stay exactly where they are; handles are rounded to whole units (CFF's
fractions are 16.16 fixed-point deltas, whose sum would miss a contour's start), which
moves a curve by less than a unit. Everything else the font has (cmap, metrics,
names, layout) is kept; hinting (``fpgm``, ``prep``, ``cvt``, ``gasp``) goes with the
``glyf`` table it belongs to.
"""

from __future__ import annotations

from typing import Any

__all__ = ["truetype_to_cff"]

_TRUETYPE_ONLY = ("glyf", "loca", "fpgm", "prep", "cvt ", "gasp", "hdmx", "LTSH", "VDMX", "gvar", "cvar")


def truetype_to_cff(font: Any) -> Any:
    """The same font with CFF outlines instead of ``glyf`` (a new ``TTFont``; ``font`` is
    a ``TTFont`` with a ``glyf`` table, left as it is). Composites are drawn out."""
    import copy

    from fontTools.fontBuilder import FontBuilder
    from fontTools.pens.t2CharStringPen import T2CharStringPen
    from fontTools.ttLib import newTable

    gs = font.getGlyphSet()
    hmtx = font["hmtx"]
    order = font.getGlyphOrder()
    charstrings = {}
    for name in order:
        pen = T2CharStringPen(hmtx[name][0], gs)
        gs[name].draw(pen)
        charstrings[name] = pen.getCharString()
    out = copy.deepcopy(font)
    for tag in _TRUETYPE_ONLY:
        if tag in out:
            del out[tag]
    fb = FontBuilder(font=out)
    names = font["name"]
    ps_name = names.getDebugName(6) or "Converted"
    fb.setupCFF(ps_name, {"FullName": names.getDebugName(4) or ps_name, "FamilyName": names.getDebugName(1) or ps_name},
                charstrings, {})
    maxp = newTable("maxp")
    maxp.tableVersion = 0x00005000
    maxp.numGlyphs = len(order)
    out["maxp"] = maxp
    out["head"].glyphDataFormat = 0
    out.sfntVersion = "OTTO"
    return out
