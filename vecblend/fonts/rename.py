"""Glyphs of two fonts paired by character where their names differ, and the second font's
glyphs renamed to the first's, so that everything after pairs by name.

Masters of one family name their glyphs alike; fonts of two families often do not
(Liberation names its `;` ``uni037E``, Nimbus ``semicolon``; C059 names Cyrillic
``afii10017``, DejaVu ``uni0410``). A glyph is renamed only where both fonts map the same
character to glyphs whose names the other font does not use, one to one.

Renaming needs no table but the names' own: every other table (cmap, glyf, hmtx, GSUB,
GPOS...) refers to glyphs by index. The font is read anew, its glyph order renamed before
any other table is read, and written back with those tables as they were (``post`` and a
CFF charset carry the new names).
"""

from __future__ import annotations

import io
from typing import Any

__all__ = ["pair_by_character", "renamed"]


def pair_by_character(first: Any, second: Any) -> dict[str, str]:
    """The second font's glyph names to rename, each to the first font's name for the
    same character (``TTFont`` objects; only names neither font already shares)."""
    cmap_a, cmap_b = first.getBestCmap() or {}, second.getBestCmap() or {}
    names_a, names_b = set(first.getGlyphOrder()), set(second.getGlyphOrder())
    proposals: dict[str, set[str]] = {}
    for cp, nb in cmap_b.items():
        na = cmap_a.get(cp)
        if na is None or na == nb or na in names_b or nb in names_a:
            continue
        proposals.setdefault(nb, set()).add(na)
    out: dict[str, str] = {}
    taken: dict[str, int] = {}
    for nb, nas in proposals.items():
        if len(nas) == 1:
            na = next(iter(nas))
            taken[na] = taken.get(na, 0) + 1
            out[nb] = na
    # a name of the first font claimed by two glyphs of the second: neither is renamed
    return {nb: na for nb, na in out.items() if taken[na] == 1}


def renamed(data: bytes, mapping: dict[str, str]) -> bytes:
    """The font file ``data`` with its glyphs renamed by ``mapping`` (old name → new)."""
    from fontTools.ttLib import TTFont

    font = TTFont(io.BytesIO(data))  # lazy: no table read but the glyph order's own
    order = [mapping.get(n, n) for n in font.getGlyphOrder()]
    if "CFF " in font:
        top = font["CFF "].cff.topDictIndex[0]
        top.charset = [mapping.get(n, n) for n in top.charset]
        cs = top.CharStrings
        cs.charStrings = {mapping.get(n, n): v for n, v in cs.charStrings.items()}
    font.setGlyphOrder(order)
    if "post" in font and font["post"].formatType == 2.0:
        post = font["post"]
        post.extraNames, post.mapping = [], {}  # rebuilt from the glyph order when written
    buf = io.BytesIO()
    font.save(buf)
    return buf.getvalue()
