"""fontTools' own checks of a built variable font.

- :func:`interpolatable_findings`: ``fonttools varLib.interpolatable`` run on the variable
  font itself (its masters read back from ``gvar``/``CFF2``), every kind of finding;
- :func:`glyph_findings`: the same checks on one glyph's compatible masters, before any
  font is written (the build uses it to choose between correspondences);
- :func:`instance_deviation`: fontTools' instancer at each master's location against that
  master, point for point, in font units;
- :func:`ttx_round_trip`: the font written as TTX (XML), read back and compiled again;
- :func:`shape`: a line of text shaped by HarfBuzz (``uharfbuzz``, installed with the
  tests), to hold a variable font's layout against its masters'.
"""

from __future__ import annotations

import contextlib
import io
import json
import logging
import os
from typing import Any, Mapping, Sequence

__all__ = ["STRUCTURAL", "glyph_findings", "glyph_problems", "instance_deviation", "interpolatable_findings", "shape",
           "ttx_round_trip"]

# interpolatable's findings that make masters unusable for a variable font
STRUCTURAL = ("path_count", "node_count", "node_incompatibility", "contour_order", "wrong_start_point", "open_path",
              "missing")


def interpolatable_findings(variable: str | os.PathLike[str], *, jobs: int = 1) -> dict[str, list[str]]:
    """``varLib.interpolatable`` on the variable font, as its command line runs it: per
    glyph with a finding, the kinds found (``kink``, ``underweight``, ``wrong_start_point``,
    ...)."""
    from fontTools.varLib import interpolatable

    out = io.StringIO()  # not --output: interpolatable leaves that file open
    log = logging.getLogger("fontTools")
    level = log.level
    try:
        with contextlib.redirect_stdout(out):
            interpolatable.main([os.fspath(variable), "--json", "--jobs", str(jobs)])
    finally:
        log.setLevel(level)
    text = out.getvalue().strip()
    found = json.loads(text) if text else {}
    return {g: sorted({p["type"] for p in ps}) for g, ps in found.items() if ps}


class _Recorded:
    """A glyph for interpolatable's glyph sets: a recording, replayed."""

    def __init__(self, recording: Any, width: float) -> None:
        self.recording, self.width = recording, width

    def draw(self, pen: Any) -> None:
        self.recording.replay(pen)

    def drawPoints(self, pen: Any) -> None:  # noqa: N802 (fontTools' name)
        from fontTools.pens.pointPen import SegmentToPointPen

        self.recording.replay(SegmentToPointPen(pen))


def glyph_findings(masters: Sequence[Any], *, upem: int = 1000) -> list[str]:
    """``varLib.interpolatable``'s findings (kinds, sorted) on point-compatible glyph
    masters (drawings, e.g. :class:`~vecblend.fonts.masters.CompatibleGlyphs`' ``a`` and
    ``b``, drawn with the same pen operations in each as the fonts will have them; or
    TrueType glyphs)."""
    return sorted({p["type"] for p in glyph_problems(masters, upem=upem)})


def glyph_problems(masters: Sequence[Any], *, upem: int = 1000) -> list[dict[str, Any]]:
    """:func:`glyph_findings` in full: interpolatable's problem records (``type``,
    ``contour``, ...). ``masters`` are drawings, or TrueType ``Glyph`` objects (simple
    glyphs, e.g. from :func:`~vecblend.fonts.pens.tt_glyphs`: their quadratic points are
    what a TrueType variable font interpolates)."""
    from fontTools.pens.recordingPen import RecordingPen
    from fontTools.ttLib.tables._g_l_y_f import Glyph
    from fontTools.varLib import interpolatable

    from .pens import record_compatible

    if masters and isinstance(masters[0], Glyph):
        recs = []
        for g in masters:
            rec = RecordingPen()
            g.draw(rec, None)
            recs.append(rec)
    else:
        # rounded to whole units, as the fonts will store them
        recs = record_compatible(masters, whole_units=True)
    sets = [{"g": _Recorded(r, 0.0)} for r in recs]
    return list(interpolatable.test(sets, glyphs=["g"], upem=upem).get("g", []))


def _points(glyphset: Any, name: str) -> list[tuple[float, float]]:
    from fontTools.pens.recordingPen import DecomposingRecordingPen

    pen = DecomposingRecordingPen(glyphset)
    glyphset[name].draw(pen)
    return [tuple(p) for _op, args in pen.value for p in args if p is not None]  # None: an all-off-curve contour


def instance_deviation(variable: Any, masters: Sequence[Any], locations: Sequence[Mapping[str, float]],
                       glyphs: Sequence[str] | None = None) -> tuple[float, str]:
    """The largest distance (font units, per coordinate) between a point of fontTools'
    instance at each master's location and the same point of that master, and the glyph
    where it is (``""`` when none differs). Where the instance has fewer points (the
    instancer joins a CFF2 glyph's collinear lines) the outlines are compared instead
    (:func:`vecblend.testing.outline_distance`). ``variable`` and ``masters`` are
    ``TTFont`` objects or paths."""
    from fontTools.ttLib import TTFont
    from fontTools.varLib import instancer

    from ..testing import outline_distance
    from .pens import glyph_drawing

    def font(f: Any) -> Any:
        return f if isinstance(f, TTFont) else TTFont(os.fspath(f))

    worst, where = 0.0, ""
    for master, loc in zip(masters, locations):
        inst = instancer.instantiateVariableFont(font(variable), dict(loc))
        mf = font(master)
        gi, gm = inst.getGlyphSet(), mf.getGlyphSet()
        for name in glyphs or mf.getGlyphOrder():
            pi, pm = _points(gi, name), _points(gm, name)
            if len(pi) == len(pm):
                d = max((max(abs(a[0] - b[0]), abs(a[1] - b[1])) for a, b in zip(pi, pm)), default=0.0)
            else:
                d = outline_distance(glyph_drawing(inst, name), glyph_drawing(mf, name))
            if gi[name].width != gm[name].width:
                d = max(d, abs(gi[name].width - gm[name].width))
            if d > worst:
                worst, where = d, name
    return worst, where


def ttx_round_trip(font: Any) -> Any:
    """The font (a ``TTFont`` or path) written as TTX, read back and compiled again (a
    ``TTFont``); fontTools raises where a table does not survive."""
    from fontTools.ttLib import TTFont

    ft = font if isinstance(font, TTFont) else TTFont(os.fspath(font))
    xml = io.StringIO()
    ft.saveXML(xml)
    back = TTFont()
    back.importXML(io.StringIO(xml.getvalue()))
    buf = io.BytesIO()
    back.save(buf)
    buf.seek(0)
    return TTFont(buf)


def shape(font: str | os.PathLike[str], text: str,
          location: Mapping[str, float] | None = None) -> list[tuple[str, int, int, int]]:
    """HarfBuzz's shaping of ``text`` with the font file at ``location`` (a variable font's
    axes, e.g. ``{"wght": 700}``): per glyph, its name, advance and x and y offsets, in
    font units. Needs ``uharfbuzz``."""
    import uharfbuzz as hb

    f = hb.Font(hb.Face(hb.Blob.from_file_path(os.fspath(font))))
    if location:
        f.set_variations(dict(location))
    buf = hb.Buffer()
    buf.add_str(text)
    buf.guess_segment_properties()
    hb.shape(f, buf, {})
    return [(f.glyph_to_string(i.codepoint), p.x_advance, p.x_offset, p.y_offset)
            for i, p in zip(buf.glyph_infos, buf.glyph_positions)]
