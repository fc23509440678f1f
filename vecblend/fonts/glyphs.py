"""One glyph of two masters: what it needs to become compatible, and the work itself.

A glyph is

- **kept** when its outlines are compatible already (TrueType: the same contour ends and
  on/off-curve flags; CFF: the same moves, lines and curves), the morph finds nothing to
  change (no contour turned, reordered or started elsewhere) and ``varLib.interpolatable``
  finds nothing in it either;
- kept as a **composite** when both masters build it from the same components with the
  same transforms, in any order (:func:`align_components`; TrueType): only the
  components' offsets vary, and the components are made compatible once, as glyphs of
  their own;
- **rebuilt** otherwise: drawn (composites decomposed), made compatible by the morph
  (:func:`~vecblend.fonts.masters.compatible_glyphs`) and written back as TrueType glyphs
  (:func:`~vecblend.fonts.pens.tt_glyphs`) or CFF charstrings
  (:func:`~vecblend.fonts.pens.t2_charstrings`). interpolatable is the referee between
  candidates: each correspondence (:data:`METHODS`), then each with unpaired nodes
  (:data:`UNPAIR`), then interpolatable's own contour pairing, then other start points —
  the first that leaves it nothing to find, or the one that leaves it least, judged as
  the font will store the glyph;
- **left out** when one master lacks it, or the morph cannot make it compatible.

:func:`glyph_pair` does one glyph's work where the font files are (a pool's or a Dask
worker's process) and never raises for the glyph itself: a failure comes back as a
:class:`GlyphResult` saying why.
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass
from typing import Any, Callable, Literal

import numpy as np

from ..errors import FontError, VecblendError
from ..model import Contour, Drawing, Shape
from .check import STRUCTURAL, glyph_findings, glyph_problems
from .masters import CompatibleGlyphs, compatible_glyphs
from .pens import glyph_drawing, load_font, tt_glyphs

__all__ = ["METHODS", "UNPAIR", "Action", "Flavour", "GlyphResult", "align_components", "components", "flavour", "glyph_pair",
           "outline_signature"]

Action = Literal["kept", "composite", "rebuilt", "left out"]
# the correspondences tried for a glyph, the first first: circle-projection merging
# (merge) pairs a weight's nodes as a designer would far more often than least work
# (DejaVu Sans + Bold: interpolatable finds problems in 13 rebuilt glyphs against 66)
METHODS = ("merge", "work")
# handle ratio differences above which nodes both masters drew are unpaired, in the order tried
UNPAIR = (0.15, 0.05)
Flavour = Literal["TrueType", "CFF"]

# component flags that change where a component lands (the rest: metrics, overlap hints)
_PLACEMENT_FLAGS = 0x0002 | 0x0004 | 0x0800 | 0x1000  # ARGS_ARE_XY_VALUES, ROUND_XY_TO_GRID, (UN)SCALED_COMPONENT_OFFSET


@dataclass(frozen=True)
class GlyphResult:
    """What became of one glyph: ``action``, the problems fixed in ``varLib.interpolatable``'s
    words (``path_count``, ``node_count``, ``contour_order``, ...; ``components`` when a
    composite was decomposed) or, when left out, why; ``decomposed``: a composite in either
    master now drawn as outlines; ``method``: the correspondence that rebuilt it;
    ``unpaired``: when smooth nodes both masters drew were re-paired with cuts, the handle
    ratio difference above which they were (``compatible_glyphs``' ``unpair``), else
    ``None``; ``as_drawn``: ``False`` when contour pairs of the same node count were
    matched all the same rather than kept node to node (``morph``'s ``as_drawn``);
    ``symmetry``: ``"auto"`` when rebuilt keeping mirror symmetry (tried where nothing
    else leaves interpolatable nothing to find), else ``"none"``."""

    name: str
    action: Action
    problems: tuple[str, ...] = ()
    decomposed: bool = False
    glyphs: tuple[Any, Any] | None = None  # the two new glyphs (TrueType) or drawings (CFF), when rebuilt
    method: str = ""  # the correspondence that rebuilt it
    unpaired: float | None = None  # nodes both masters drew re-paired with cuts, for smoothness
    as_drawn: bool = True  # False: contours whose nodes seemed to correspond were matched all the same
    symmetry: str = "none"  # "auto": rebuilt keeping mirror symmetry (morph's symmetry), where that helped


def flavour(font: Any) -> Flavour:
    """``"TrueType"`` (a ``glyf`` table) or ``"CFF"`` (a ``CFF`` table); a variable font,
    a CFF2 or a bitmap-only font is refused."""
    if "fvar" in font:
        raise FontError("cannot use a variable font as a master; take an instance of it first "
                        "(fontTools' varLib.instancer)", str(getattr(font, "vecblend_source", "<font>")))
    if "glyf" in font:
        return "TrueType"
    if "CFF " in font:
        return "CFF"
    what = "a CFF2 (variable) font" if "CFF2" in font else "a font without outlines (no glyf or CFF table)"
    raise FontError(f"cannot use {what} as a master", str(getattr(font, "vecblend_source", "<font>")))


def components(font: Any, name: str) -> tuple[tuple[str, Any, int], ...] | None:
    """A TrueType composite's components as (glyph, 2×2 transform or ``None``, placement
    flags), in order; ``None`` for a simple glyph, an empty one or a CFF glyph."""
    if "glyf" not in font:
        return None
    g = font["glyf"][name]
    if not g.isComposite():
        return None
    out = []
    for c in g.components:
        t = getattr(c, "transform", None)
        out.append((c.glyphName, None if t is None else tuple(map(tuple, t)), c.flags & _PLACEMENT_FLAGS))
    return tuple(out)


def align_components(fa: Any, fb: Any, name: str) -> bool:
    """Put the second master's components of a TrueType composite in the order of the
    first's, where both use the same components in another order (DejaVu Sans builds
    ``uni01C1`` from two bars right then left, Bold left then right: kept in that order,
    the bars would cross over each other). Identical components pair by the nearest
    offsets. Returns whether both now use the same components in the same order."""
    ca, cb = components(fa, name), components(fb, name)
    if ca is None or cb is None or len(ca) != len(cb) or sorted(map(repr, ca)) != sorted(map(repr, cb)):
        return False
    if ca == cb and len(set(map(repr, ca))) == len(ca):
        return True
    import numpy as np
    from scipy.optimize import linear_sum_assignment

    ga, gb = fa["glyf"][name], fb["glyf"][name]
    order = [0] * len(cb)
    for key in dict.fromkeys(map(repr, ca)):
        ia = [i for i, c in enumerate(ca) if repr(c) == key]
        ib = [i for i, c in enumerate(cb) if repr(c) == key]
        pa = np.array([(ga.components[i].x, ga.components[i].y) for i in ia], dtype=float)
        pb = np.array([(gb.components[i].x, gb.components[i].y) for i in ib], dtype=float)
        rows, cols = linear_sum_assignment(((pa[:, None] - pb[None]) ** 2).sum(axis=2))
        for r, c in zip(rows, cols):
            order[ia[r]] = ib[c]
    gb.components = [gb.components[i] for i in order]
    return True


def outline_signature(font: Any, name: str) -> tuple[Any, ...]:
    """What must agree for a glyph's outlines to interpolate point for point as they are:
    TrueType, the contour ends and on/off-curve flags; CFF, the sequence of pen operations
    and their point counts. Composites have none (``("composite",)``)."""
    if "glyf" in font:
        g = font["glyf"][name]
        if g.isComposite():
            return ("composite",)
        if g.numberOfContours <= 0:
            return ()
        return tuple(g.endPtsOfContours), bytes(f & 1 for f in g.flags)
    from fontTools.pens.recordingPen import RecordingPen

    pen = RecordingPen()
    font.getGlyphSet()[name].draw(pen)
    return tuple((op, len(args)) for op, args in pen.value)


def _font(path: str) -> Any:
    """A font read once per process while the file is unchanged (a worker builds many
    glyphs of the same masters)."""
    st = os.stat(path)
    return _font_at(path, st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=8)
def _font_at(path: str, _mtime: int, _size: int) -> Any:
    return load_font(path)


def _problems_of(cg: CompatibleGlyphs, kind: Flavour, max_err: float, upem: int) -> list[dict[str, Any]]:
    """interpolatable's problems with a candidate as the font will store it: TrueType
    glyphs (their quadratic points, after conversion) or the rounded cubics of CFF."""
    if kind == "TrueType":
        return glyph_problems(tt_glyphs([cg.a, cg.b], max_err=max_err), upem=upem)
    return glyph_problems([cg.a, cg.b], upem=upem)


def _judge(cg: CompatibleGlyphs, kind: Flavour, max_err: float, upem: int) -> tuple[int, int]:
    return _score(sorted({p["type"] for p in _problems_of(cg, kind, max_err, upem)}))


def _score(findings: list[str]) -> tuple[int, int]:
    """Structural findings first (a variable font cannot carry them), then the others."""
    return sum(f in STRUCTURAL for f in findings), len(findings)


def _reorder(cg: CompatibleGlyphs, found: tuple[int, int], judge: Callable[[CompatibleGlyphs], tuple[int, int]],
             da: Drawing, db: Drawing, params: dict[str, Any]) -> tuple[CompatibleGlyphs, tuple[int, int]]:
    """Where interpolatable would pair the contours otherwise (a ligature with one contour
    in one master and two in the other, say), the morph is run again with its pairing and
    kept if interpolatable finds less."""
    if len(da.shapes) != 1 or len(db.shapes) != 1 or not cg.contours:
        return cg, found
    for p in glyph_problems([cg.a, cg.b]):
        if p["type"] != "contour_order" or len(p.get("value_2", ())) != len(cg.contours):
            continue
        order = list(p["value_2"])
        pairs = [(cg.contours[k][0], cg.contours[order[k]][1]) for k in range(len(order))]
        pairs = [(x, y) for x, y in pairs if x is not None or y is not None]
        tried = _paired(da, db, pairs, params, judge)
        if tried is not None and tried[1] < found:
            return tried
        break
    return cg, found


def _paired(da: Drawing, db: Drawing, pairs: list[tuple[int | None, int | None]], params: dict[str, Any],
            judge: Callable[[CompatibleGlyphs], tuple[int, int]]) -> tuple[CompatibleGlyphs, tuple[int, int]] | None:
    """The glyph rebuilt with its one shape's contours paired as ``pairs``, and
    interpolatable's verdict on it; None when the morph refuses that pairing."""
    try:
        alt = compatible_glyphs(da, db, contour_pairing={(0, 0): pairs}, **params)
    except (VecblendError, ValueError):
        return None
    return alt, judge(alt)


def _swap_leftovers(cg: CompatibleGlyphs, found: tuple[int, int],
                    judge: Callable[[CompatibleGlyphs], tuple[int, int]], da: Drawing, db: Drawing,
                    params: dict[str, Any]) -> tuple[CompatibleGlyphs, tuple[int, int]]:
    """Where a master has a contour more (the other master's hole cut in two, say), the
    leftover that grows or shrinks is swapped in turn with each paired contour of its
    master, and the pairing interpolatable finds least with kept (the pairing found is by
    shape alone, and the one that thins mid-way is not always the one left over)."""
    if len(da.shapes) != 1 or len(db.shapes) != 1 or not cg.contours or len(cg.contours) > 12:
        return cg, found
    pairs = [(p, q) for p, q in cg.contours]
    best = None
    for side in (0, 1):
        leftovers = [k for k, pq in enumerate(pairs) if pq[side] is not None and pq[1 - side] is None]
        matched = [k for k, pq in enumerate(pairs) if pq[0] is not None and pq[1] is not None]
        for x in leftovers:
            for m in matched:
                alt_pairs = list(pairs)
                keep, mine = pairs[m][1 - side], pairs[x][side]
                alt_pairs[m] = (keep, mine) if side == 1 else (mine, keep)
                alt_pairs[x] = (None, pairs[m][1]) if side == 1 else (pairs[m][0], None)
                tried = _paired(da, db, alt_pairs, params, judge)
                if tried is not None and tried[1] < found:
                    best, found = tried
    return (best, found) if best is not None else (cg, found)


def _restart(cg: CompatibleGlyphs, found: tuple[int, int],
             judge: Callable[[CompatibleGlyphs], tuple[int, int]]) -> tuple[CompatibleGlyphs, tuple[int, int]]:
    """Where interpolatable still says a contour of the second master would start better
    elsewhere, every other start (its segments turned by whole nodes) is tried and the best
    kept, by interpolatable's verdict on the whole glyph."""
    flagged = sorted({p["contour"] for p in glyph_problems([cg.a, cg.b])
                      if p["type"] == "wrong_start_point" and "contour" in p})
    for ix in flagged:
        where = [(i, j) for i, s in enumerate(cg.b.shapes) for j in range(len(s.contours))]
        if ix >= len(where):
            continue
        i, j = where[ix]
        c = cg.b.shapes[i].contours[j]
        if not c.closed:
            continue
        best = None
        for k in range(1, len(c)):
            s = cg.b.shapes[i]
            cs = list(s.contours)
            cs[j] = Contour(np.roll(c.segments, -k, axis=0), True)
            shapes = list(cg.b.shapes)
            shapes[i] = Shape(tuple(cs), s.paint, s.transform, s.groups, s.id)
            alt = CompatibleGlyphs(cg.a, cg.b.replace(shapes=tuple(shapes)), cg.problems, cg.contours)
            score = judge(alt)
            if score < found:
                best, found = alt, score
        if best is not None:
            cg = best
    return cg, found


def glyph_pair(paths: tuple[str, str], name: str, same: bool, kind: Flavour, max_err: float,
               params: dict[str, Any]) -> GlyphResult:
    """One glyph of two masters made compatible: kept when it already is (``same``: its
    outline signatures agree), the morph changes nothing and interpolatable finds nothing
    (a compatible glyph whose own smooth nodes kink is rebuilt when that cures it); else
    rebuilt, its two new glyphs (TrueType ``Glyph`` objects, or compatible drawings for
    CFF) in ``glyphs``; or left out, with the reason. Runs anywhere the font files are."""
    fa, fb = _font(paths[0]), _font(paths[1])
    decomposed = components(fa, name) is not None or components(fb, name) is not None
    params = dict(params)
    first = params.pop("method", METHODS[0])
    upem = int(fa["head"].unitsPerEm)
    try:
        da, db = glyph_drawing(fa, name), glyph_drawing(fb, name)
        # interpolatable is the referee: each correspondence in turn (the first first),
        # then each again with the nodes both masters drew re-paired with cuts beside
        # their partners (a node more per master: their handle ratios are then free to
        # agree), until one leaves nothing for interpolatable to find
        order = [first] + [m for m in METHODS if m != first]
        # unpaired nodes: first only those whose ratios differ much, then all that differ;
        # then contours whose nodes seem to correspond as drawn matched all the same (the
        # same node count is not always the same nodes: a tiny extra segment in one master);
        # and all of it first without, then with mirror symmetry kept (masters of one design
        # are drawn in one frame: a symmetric glyph's halves matched through its axis can
        # start or thin otherwise than interpolatable wants, and that search costs a
        # quarter of a whole font's build)
        syms = (str(params.pop("symmetry")),) if "symmetry" in params else ("none", "auto")
        tries: list[tuple[str, float | None, bool, str]] = [(m, u, d, sym) for sym in syms
                                                            for d in (True, False) for u in (None, *UNPAIR)
                                                            for m in order]
        judge = functools.partial(_judge, kind=kind, max_err=max_err, upem=upem)
        cg = compatible_glyphs(da, db, method=first, symmetry=syms[0], **params)
        found = judge(cg)
        unpaired: float | None = None
        as_drawn, symmetry = True, syms[0]
        if not cg.problems and same:
            # compatible as drawn: kept, unless the designers' own nodes kink or thin
            own = [f["glyf"][name] for f in (fa, fb)] if kind == "TrueType" else [da, db]
            own_kinds = glyph_findings(own, upem=upem)
            if not own_kinds:
                return GlyphResult(name, "kept")
            found, kept_as_is = _score(own_kinds), True
        else:
            own_kinds, kept_as_is = [], False
        for method, unpair, drawn, sym in tries[1:] if not kept_as_is else tries[len(order):]:
            if found == (0, 0):
                break
            alt = compatible_glyphs(da, db, method=method, unpair=unpair, as_drawn=drawn, symmetry=sym, **params)
            alt_found = judge(alt)
            if alt_found < found:
                cg, found, first, unpaired, as_drawn, symmetry, kept_as_is = (alt, alt_found, method, unpair, drawn,
                                                                              sym, False)
        if kept_as_is:
            return GlyphResult(name, "kept")
        if found > (0, 0):
            cg, found = _reorder(cg, found, judge, da, db, dict(params, method=first, unpair=unpaired,
                                                                as_drawn=as_drawn, symmetry=symmetry))
        if found > (0, 0):
            cg, found = _swap_leftovers(cg, found, judge, da, db, dict(params, method=first, unpair=unpaired,
                                                                        as_drawn=as_drawn, symmetry=symmetry))
        if found > (0, 0):
            cg, found = _restart(cg, found, judge)
        # what was fixed: the correspondence's changes, or the compatible glyph's own kinks
        problems = tuple(dict.fromkeys([p["type"] for p in cg.problems] + own_kinds))
        if decomposed:
            problems += ("components",)
        if kind == "TrueType":
            ga, gb = tt_glyphs([cg.a, cg.b], max_err=max_err)
            pair: tuple[Any, Any] = (ga, gb)
        else:
            pair = (cg.a, cg.b)
    except VecblendError as e:
        return GlyphResult(name, "left out", (str(e).splitlines()[0],), decomposed)
    # a glyph whose flags differ (a curve straight in one master) needs no other change
    return GlyphResult(name, "rebuilt", problems or ("node_incompatibility",), decomposed, pair, first, unpaired,
                       as_drawn, symmetry)
