"""Lines of text from glyph drawings: advance widths and pair kerning, as a specimen needs.

This is plain left-to-right placement, glyph by glyph through the cmap, with the pair
kerning of the font's ``kern`` feature (GPOS PairPos, formats 1 and 2) or its legacy
``kern`` table: enough for a weight ramp of Latin text, not a shaping engine (use
HarfBuzz for that).
"""

from __future__ import annotations

from typing import Any, Callable, Sequence

import numpy as np

from ..model import Contour, Drawing, Shape

__all__ = ["kerning", "set_line"]


def _pairpos_value(sub: Any, left: str, right: str) -> float | None:
    cov = sub.Coverage.glyphs
    if left not in cov:
        return None
    if sub.Format == 1:
        for rec in sub.PairSet[cov.index(left)].PairValueRecord:
            if rec.SecondGlyph == right:
                v = rec.Value1
                return float(getattr(v, "XAdvance", 0) or 0) if v is not None else 0.0
        return None
    c1 = sub.ClassDef1.classDefs.get(left, 0)
    c2 = sub.ClassDef2.classDefs.get(right, 0)
    v = sub.Class1Record[c1].Class2Record[c2].Value1
    x = float(getattr(v, "XAdvance", 0) or 0) if v is not None else 0.0
    return x if x else None


def kerning(font: Any) -> Callable[[str, str], float]:
    """A function giving the kerning (font units) between two glyph names: the GPOS
    ``kern`` feature's pair adjustments, else the ``kern`` table's format-0 pairs."""
    lookups: list[Any] = []
    if "GPOS" in font and font["GPOS"].table.FeatureList is not None:
        gpos = font["GPOS"].table
        idx = sorted({i for fr in gpos.FeatureList.FeatureRecord if fr.FeatureTag == "kern"
                      for i in fr.Feature.LookupListIndex})
        for i in idx:
            lk = gpos.LookupList.Lookup[i]
            subs = lk.SubTable
            if lk.LookupType == 9:  # extension
                subs = [s.ExtSubTable for s in subs]
            lookups.extend(s for s in subs if getattr(s, "LookupType", 2) == 2 or hasattr(s, "PairSet") or hasattr(s, "Class1Record"))
    table: dict[tuple[str, str], float] = {}
    if not lookups and "kern" in font:
        for st in font["kern"].kernTables:
            if getattr(st, "format", 0) == 0:
                table.update({k: float(v) for k, v in st.kernTable.items()})

    cache: dict[tuple[str, str], float] = {}

    def kern(left: str, right: str) -> float:
        key = (left, right)
        if key not in cache:
            value = 0.0
            for sub in lookups:
                v = _pairpos_value(sub, left, right)
                if v is not None:
                    value = v
                    break
            else:
                value = table.get(key, 0.0)
            cache[key] = value
        return cache[key]

    return kern


def set_line(
    glyphs: Sequence[Drawing],
    advances: Sequence[float],
    kerns: Sequence[float],
    *,
    scale: float = 1.0,
    origin: tuple[float, float] = (0.0, 0.0),
) -> tuple[list[Shape], float]:
    """Place glyph drawings (font units, y down, baseline 0) along a line: glyph ``i``
    at the pen position, the pen then moving by ``advances[i] + kerns[i]`` (the kerning
    between glyph ``i`` and the next). Returns the placed shapes, scaled by ``scale`` with
    the first glyph's origin at ``origin``, and the line's width.

    >>> sq = Drawing((Shape((Contour.polygon([(0, 0), (10, 0), (10, -10)]),)),))
    >>> shapes, width = set_line([sq, sq], [12, 12], [-2, 0], scale=0.5)
    >>> float(shapes[1].contours[0].segments[0, 0, 0]), width
    (5.0, 11.0)
    """
    if not len(glyphs) == len(advances) == len(kerns):
        raise ValueError("set_line needs one advance and one kerning value per glyph")
    ox, oy = origin
    x = 0.0
    out: list[Shape] = []
    for g, adv, k in zip(glyphs, advances, kerns):
        for s in g.shapes:
            cs = tuple(Contour(c.segments * scale + np.array([ox + x * scale, oy]), c.closed) for c in s.contours)
            out.append(Shape(cs, s.paint, s.transform, (), s.id))
        x += float(adv) + float(k)
    return out, x * scale
