"""Glyph outlines as drawings, and drawings back into fonts, through fontTools' pens.

A glyph becomes a :class:`~vecblend.model.Drawing` with one black, nonzero-filled shape,
in font units with the y axis turned down (``y = -font_y``, exact in floating point) so
that it renders and writes as SVG the right way up: the baseline is ``y = 0`` and the
viewBox spans the font's descender to ascender and the glyph's advance. Drawing it back
(:func:`draw`) turns y up again.

- :class:`DrawingPen` is a fontTools pen (``BasePen``): TrueType quadratics become exact
  cubics, CFF cubics stay as they are, composites are decomposed through the glyph set.
- :func:`glyph_drawing` loads one glyph of a TTF/OTF, or of a variable font at a location.
- :func:`draw` replays a drawing into any fontTools pen (``SVGPathPen``, ``T2CharStringPen``,
  a ``Cu2QuPen`` around a ``TTGlyphPen``, ...); :func:`tt_glyphs` converts compatible
  masters to TrueType glyphs together, so that their quadratic splines stay compatible;
  :func:`t2_charstrings` writes them as CFF charstrings with the same operators in each.
"""

from __future__ import annotations

import os
from struct import error as struct_error
from typing import Any, Mapping, Sequence

import numpy as np
from fontTools.pens.basePen import BasePen

from ..errors import FontError, IncompatibleError
from ..io import read_input
from ..model import Contour, Drawing, Paint, Shape, lines_to_cubics

__all__ = [
    "DrawingPen",
    "advance_width",
    "draw",
    "glyph_drawing",
    "glyph_name",
    "load_font",
    "point_compatible",
    "record_compatible",
    "t2_charstrings",
    "tt_glyphs",
]

# a segment whose handles sit this close to its chord (relative to the chord) is a line
_LINE_TOLERANCE = 1e-9


class DrawingPen(BasePen):
    """A fontTools pen that collects contours for a :class:`Drawing`.

    >>> from fontTools.pens.recordingPen import RecordingPen
    >>> pen = DrawingPen()
    >>> pen.moveTo((0, 0)); pen.lineTo((100, 0)); pen.qCurveTo((100, 100), (0, 100)); pen.closePath()
    >>> [len(c) for c in pen.contours]
    [3]
    """

    def __init__(self, glyphSet: Any = None) -> None:
        super().__init__(glyphSet)
        self.contours: list[Contour] = []
        self._segments: list[tuple[float, ...]] = []  # x0, y0, ..., x3, y3 (y down), as floats

    def _start(self) -> tuple[float, float]:
        x, y = self._getCurrentPoint()
        return float(x), -float(y)

    def _moveTo(self, pt: Sequence[float]) -> None:
        self._segments = []

    def _lineTo(self, pt: Sequence[float]) -> None:
        # handles at thirds, computed as lines_to_cubics does
        x0, y0 = self._start()
        x1, y1 = float(pt[0]), -float(pt[1])
        self._segments.append((x0, y0, (2 * x0 + x1) / 3, (2 * y0 + y1) / 3, (x0 + 2 * x1) / 3, (y0 + 2 * y1) / 3, x1, y1))

    def _curveToOne(self, pt1: Sequence[float], pt2: Sequence[float], pt3: Sequence[float]) -> None:
        x0, y0 = self._start()
        self._segments.append((x0, y0, float(pt1[0]), -float(pt1[1]), float(pt2[0]), -float(pt2[1]),
                               float(pt3[0]), -float(pt3[1])))

    def _qCurveToOne(self, pt1: Sequence[float], pt2: Sequence[float]) -> None:
        # the exact cubic of a quadratic: handles two thirds of the way to the control point
        x0, y0 = self._start()
        qx, qy = float(pt1[0]), -float(pt1[1])
        x2, y2 = float(pt2[0]), -float(pt2[1])
        self._segments.append((x0, y0, x0 + 2 / 3 * (qx - x0), y0 + 2 / 3 * (qy - y0),
                               x2 + 2 / 3 * (qx - x2), y2 + 2 / 3 * (qy - y2), x2, y2))

    def _finish(self, closed: bool) -> None:
        segs = self._segments
        self._segments = []
        if not segs:
            return
        arr = np.array(segs, dtype=np.float64).reshape(-1, 4, 2)
        if closed and not np.array_equal(arr[-1, 3], arr[0, 0]):
            arr = np.concatenate([arr, lines_to_cubics(arr[-1:, 3], arr[:1, 0])])
        self.contours.append(Contour(arr, closed))

    def _closePath(self) -> None:
        self._finish(True)

    def _endPath(self) -> None:
        self._finish(False)

    def drawing(self, *, advance: float = 0.0, ascender: float = 800.0, descender: float = -200.0) -> Drawing:
        """The collected contours as a drawing whose viewBox spans descender to ascender
        and the advance (widened to the outline where it reaches further)."""
        x0, x1 = 0.0, max(float(advance), 1.0)
        if self.contours:
            b = np.array([c.bounds() for c in self.contours])
            x0, x1 = min(x0, float(b[:, 0].min())), max(x1, float(b[:, 2].max()))
        h = max(float(ascender - descender), 1.0)
        shapes = (Shape(tuple(self.contours), Paint()),) if self.contours else ()
        return Drawing(shapes, width=x1 - x0, height=h, view_box=(x0, -float(ascender), x1 - x0, h))


def load_font(font: Any) -> Any:
    """A ``TTFont`` from a path (TTF, OTF, variable) or an already open ``TTFont``. The
    file is read whole (at most ``config.MAX_FONT_BYTES``) and closed at once."""
    import io

    from fontTools.ttLib import TTFont, TTLibError

    from ..config import MAX_FONT_BYTES

    if isinstance(font, TTFont):
        return font
    path = os.fspath(font)
    data = read_input(path, MAX_FONT_BYTES, FontError, "a font")
    try:
        ft = TTFont(io.BytesIO(data))
        ft.getGlyphOrder()  # reads maxp/post: a broken font fails here, not later
    except (TTLibError, OSError, AssertionError, KeyError, ValueError, struct_error, TypeError, IndexError) as e:
        raise FontError(f"not a font fontTools can read ({e})", path) from None
    ft.vecblend_source = path
    return ft


def _source(font: Any) -> str:
    return str(getattr(font, "vecblend_source", None) or "<font>")


def glyph_name(font: Any, glyph: str) -> str:
    """The glyph's name: ``glyph`` itself when the font has a glyph of that name, otherwise
    the glyph the character maps to (a one-character string)."""
    font = load_font(font)
    if glyph in font.getGlyphOrder() and len(glyph) != 1:
        return glyph
    if len(glyph) == 1:
        name = font.getBestCmap().get(ord(glyph))
        if name is not None:
            return name
    if glyph in font.getGlyphOrder():
        return glyph
    raise FontError(f"no glyph for {glyph!r}", _source(font))


def _metrics(font: Any) -> tuple[float, float]:
    if "hhea" in font:
        return float(font["hhea"].ascent), float(font["hhea"].descent)
    if "OS/2" in font:
        return float(font["OS/2"].sTypoAscender), float(font["OS/2"].sTypoDescender)
    upm = float(font["head"].unitsPerEm)
    return 0.8 * upm, -0.2 * upm


def glyph_drawing(font: Any, glyph: str, *, location: Mapping[str, float] | None = None) -> Drawing:
    """One glyph as a drawing (see the module notes for its coordinates).

    ``glyph`` is a glyph name or a character; ``location`` is a design-space location of a
    variable font, e.g. ``{"wght": 700}`` (the default instance when ``None``)."""
    font = load_font(font)
    name = glyph_name(font, glyph)
    try:
        gs = font.getGlyphSet(location=dict(location) if location else None)
        g = gs[name]
        pen = DrawingPen(gs)
        g.draw(pen)
    except (KeyError, ValueError, AssertionError) as e:
        raise FontError(f"cannot draw glyph {name!r} ({e})", _source(font)) from None
    asc, desc = _metrics(font)
    return pen.drawing(advance=float(g.width), ascender=asc, descender=desc)


def advance_width(font: Any, glyph: str, *, location: Mapping[str, float] | None = None) -> float:
    """The glyph's advance width at ``location`` (interpolated by HVAR/gvar in a variable font)."""
    font = load_font(font)
    return float(font.getGlyphSet(location=dict(location) if location else None)[glyph_name(font, glyph)].width)


def _is_line(seg: np.ndarray) -> bool:
    p0, p3 = seg[0], seg[3]
    d = p3 - p0
    n = float(np.hypot(*d))
    if n == 0.0:
        return bool(np.all(seg == p0))
    for h in (seg[1], seg[2]):
        w = h - p0
        cross = abs(d[0] * w[1] - d[1] * w[0]) / n
        along = float(np.dot(w, d)) / (n * n)
        if cross > _LINE_TOLERANCE * n or not -1e-12 <= along <= 1 + 1e-12:
            return False
    return True


def _up(p: np.ndarray) -> tuple[float, float]:
    return (float(p[0]), float(-p[1]))


def _contours(drawing: Drawing) -> list[Contour]:
    return [c for s in drawing.shapes for c in s.contours]


def draw(drawing: Drawing, pen: Any) -> None:
    """Replay a drawing's contours into a fontTools pen, y turned up again: straight
    segments as ``lineTo``, curves as ``curveTo`` (wrap a ``TTGlyphPen`` in fontTools'
    ``Cu2QuPen`` for TrueType, or use :func:`tt_glyphs` for compatible masters)."""
    for c in _contours(drawing):
        _draw_contour(c.segments, c.closed, [_is_line(s) for s in c.segments], pen)


def _draw_contour(seg: np.ndarray, closed: bool, lines: Sequence[bool], pen: Any) -> None:
    pen.moveTo(_up(seg[0, 0]))
    # a closing line is implied by closePath, as fonts store it
    last = len(seg) - 1 if closed and len(seg) > 1 and lines[-1] else len(seg)
    for k, s in enumerate(seg[:last]):
        if lines[k]:
            pen.lineTo(_up(s[3]))
        else:
            pen.curveTo(_up(s[1]), _up(s[2]), _up(s[3]))
    if closed:
        pen.closePath()
    else:
        pen.endPath()


def point_compatible(drawings: Sequence[Drawing]) -> bool:
    """Whether the drawings have the same structure: contour count, and per contour the
    segment count and closedness (their blend is then a plain interpolation of points)."""
    shapes = [[(len(c), c.closed) for c in _contours(d)] for d in drawings]
    return all(s == shapes[0] for s in shapes[1:])


def _require_compatible(drawings: Sequence[Drawing], what: str) -> None:
    if not drawings:
        raise ValueError(f"{what} needs at least one master")
    if not point_compatible(drawings):
        raise IncompatibleError(f"{what}: the masters are not point-compatible (see compatible_glyphs)")


def tt_glyphs(masters: Sequence[Drawing], *, max_err: float = 1.0) -> list[Any]:
    """TrueType glyphs (``glyf`` entries) for point-compatible masters, converted from
    cubics to quadratics together (fontTools' ``cu2qu.curves_to_quadratic``), so that the
    glyphs stay point-compatible: a segment is a line in all masters or a spline of the
    same length in all, and every master gets the same points and flags (a glyph is
    built point by point, not through ``TTGlyphPen``, which drops a contour's last point
    when it happens to fall on the first, in one master and not another). ``max_err`` is
    the conversion tolerance in font units; coordinates are rounded to whole units.

    >>> from vecblend import Contour, Shape, Drawing
    >>> tri = lambda s: Drawing((Shape((Contour.polygon([(0, 0), (s, 0), (0, -s)]),)),))
    >>> [list(g.coordinates) for g in tt_glyphs([tri(10), tri(20)])]
    [[(0, 0), (10, 0), (0, 10)], [(0, 0), (20, 0), (0, 20)]]
    """
    from fontTools.cu2qu import curves_to_quadratic
    from fontTools.misc.roundTools import otRound
    from fontTools.ttLib.tables import ttProgram
    from fontTools.ttLib.tables._g_l_y_f import Glyph, GlyphCoordinates

    _require_compatible(masters, "tt_glyphs")
    per_master = [_contours(d) for d in masters]
    points: list[list[tuple[int, int]]] = [[] for _ in masters]
    flags: list[int] = []
    ends: list[int] = []
    lines = _joint_lines(per_master)
    for k in range(len(per_master[0])):
        cs = [p[k] for p in per_master]
        for i in range(len(cs[0])):
            if lines[k][i]:
                splines = [[_up(c.segments[i, 0]), _up(c.segments[i, 3])] for c in cs]
            else:
                curves = [[_up(p) for p in c.segments[i]] for c in cs]
                splines = [list(sp) for sp in curves_to_quadratic(curves, [max_err] * len(cs))]
            # each segment gives its start (on-curve) and its off-curve points; its end is
            # the next segment's start, and the last end is the contour's own start
            for m, sp in enumerate(splines):
                points[m].extend((otRound(q[0]), otRound(q[1])) for q in sp[:-1])
            flags.extend([1] + [0] * (len(splines[0]) - 2))
        ends.append(len(flags) - 1)
    out = []
    for pts in points:
        g = Glyph()
        g.numberOfContours = len(ends)
        g.coordinates = GlyphCoordinates(pts)
        g.flags = bytearray(flags)
        g.endPtsOfContours = list(ends)
        g.program = ttProgram.Program()
        g.program.fromBytecode(b"")
        out.append(g)
    return out


def _joint_lines(per_master: Sequence[Sequence[Contour]]) -> list[list[bool]]:
    """Per contour and segment: straight in every master (drawn as a line in all of them)."""
    return [[all(_is_line(c.segments[i]) for c in cs) for i in range(len(cs[0]))] for cs in zip(*per_master)]


def record_compatible(masters: Sequence[Drawing], *, whole_units: bool = False) -> list[Any]:
    """Point-compatible masters drawn into fontTools ``RecordingPen`` s, y up, with the
    same pen operations in each: a segment is a ``lineTo`` in all of them only when it is
    straight in all, else a ``curveTo`` in all. ``whole_units``: coordinates rounded, and
    a segment that rounding makes a point in every master left out of all (a CFF2 merge
    drops such a segment, and the variable font would no longer match its masters)."""
    from fontTools.misc.roundTools import otRound
    from fontTools.pens.recordingPen import RecordingPen

    _require_compatible(masters, "record_compatible")
    per_master = [_contours(d) for d in masters]
    if whole_units:
        rounded = [[np.vectorize(otRound)(c.segments).astype(np.float64) for c in cs] for cs in per_master]
        keep = [~np.all([np.all(r[k] == r[k][:, :1], axis=(1, 2)) for r in rounded], axis=0)
                for k in range(len(per_master[0]))]
        per_master = [[Contour(r[k][keep[k]] if keep[k].any() else r[k], c.closed) for k, c in enumerate(cs)]
                      for cs, r in zip(per_master, rounded)]
    lines = _joint_lines(per_master)
    out = []
    for contours in per_master:
        pen = RecordingPen()
        for c, ls in zip(contours, lines):
            _draw_contour(c.segments, c.closed, ls, pen)
        out.append(pen)
    return out


def t2_charstrings(masters: Sequence[Drawing], widths: Sequence[float | None], privates: Sequence[Any],
                   global_subrs: Sequence[Any]) -> list[Any]:
    """CFF charstrings (``T2CharString``) for point-compatible masters, with the same
    operators in each (:func:`record_compatible`: ``rlineto`` where a segment is straight
    in all masters, else ``rrcurveto``), so that varLib can merge them into one CFF2
    charstring. ``widths`` are the charstrings' encoded widths (the advance less the
    private dict's ``nominalWidthX``; ``None`` leaves the width out); ``privates`` and
    ``global_subrs`` are each master's. Coordinates are rounded to whole units; no hints.

    >>> from vecblend import Contour, Shape, Drawing
    >>> tri = lambda s: Drawing((Shape((Contour.polygon([(0, 0), (s, 0), (0, -s)]),)),))
    >>> [cs.program for cs in t2_charstrings([tri(10), tri(20)], [None, None], [None, None], [[], []])]
    [[0, 0, 'rmoveto', 10, 0, 'rlineto', -10, 10, 'rlineto', 'endchar'], [0, 0, 'rmoveto', 20, 0, 'rlineto', -20, 20, 'rlineto', 'endchar']]
    """
    from fontTools.pens.t2CharStringPen import T2CharStringPen

    out = []
    for rec, width, private, subrs in zip(record_compatible(masters, whole_units=True), widths, privates, global_subrs):
        pen = T2CharStringPen(width, None)
        rec.replay(pen)
        # not specialised: the specialiser turns a curve that rounding made degenerate into
        # a line in one master and not the other (varLib re-specialises the merged CFF2)
        out.append(pen.getCharString(private=private, globalSubrs=subrs, optimize=False))
    return out
