"""Point-compatible master fonts from two incompatible ones, and a variable font from them.

The masters are subset to the same characters (fontTools' subsetter: outlines, metrics and
names; no hinting, no layout tables, which the masters rarely share), then glyph by glyph:

- glyphs whose TrueType outlines are already compatible (the same contour ends and the same
  on/off-curve flags) are kept exactly as they are;
- the others are made compatible (:func:`~vecblend.fonts.masters.compatible_glyphs`) and
  written back as TrueType glyphs converted together (:func:`~vecblend.fonts.pens.tt_glyphs`),
  composites decomposed.

A designspace file (fontTools' ``designspaceLib``) names the two masters on one axis, and
fontTools' ``varLib.build`` makes the variable font. fontTools' ``varLib.interpolatable``
then checks the two masters; its findings are returned with ours.
"""

from __future__ import annotations

import functools
import logging
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

from ..errors import FontError, VecblendError
from ..io import atomic_write
from .masters import compatible_glyphs
from .pens import glyph_drawing, load_font, tt_glyphs

__all__ = ["ASCII", "STRUCTURAL", "BuildReport", "compatible_fonts", "glyph_pair"]

ASCII = "".join(chr(c) for c in range(0x20, 0x7F))
# interpolatable's findings that make masters unusable for a variable font
STRUCTURAL = ("path_count", "node_count", "node_incompatibility", "contour_order", "wrong_start_point", "open_path", "missing")


@dataclass
class BuildReport:
    """What :func:`compatible_fonts` wrote and found."""

    masters: tuple[Path, Path]
    designspace: Path
    variable: Path
    changed: dict[str, list[str]] = field(default_factory=dict)  # glyph -> problems we fixed
    kept: int = 0  # glyphs already compatible, kept as they were
    interpolatable: dict[str, list[str]] = field(default_factory=dict)  # glyph -> interpolatable's findings
    varlib: list[str] = field(default_factory=list)  # varLib's warnings while building (e.g. a glyph skipped)

    def structural(self) -> dict[str, list[str]]:
        """interpolatable's findings that a variable font cannot carry."""
        out = {g: [p for p in ps if p in STRUCTURAL] for g, ps in self.interpolatable.items()}
        return {g: ps for g, ps in out.items() if ps}


class _Collect(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.messages: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.messages.append(record.getMessage())


def _subset(font: Any, chars: str) -> Any:
    from fontTools import subset

    opts = subset.Options()
    opts.hinting = False
    opts.layout_features = []
    opts.notdef_outline = True
    opts.glyph_names = True
    opts.name_IDs = ["*"]
    opts.name_languages = ["*"]
    opts.drop_tables += ["GSUB", "GPOS", "GDEF", "kern", "hdmx", "VDMX", "LTSH", "BASE", "JSTF", "MATH"]
    sub = subset.Subsetter(opts)
    sub.populate(unicodes=[ord(c) for c in chars])
    log = logging.getLogger("fontTools.subset")
    level = log.level
    log.setLevel(logging.ERROR)  # "FFTM NOT subset; dropped" and the like
    try:
        sub.subset(font)
    finally:
        log.setLevel(level)
    return font


def _modern_os2(font: Any) -> None:
    """varLib's MVAR reads the OS/2 fields of version 2 and later (x-height, cap height):
    old fonts (DejaVu has version 1) get them, measured from 'x' and 'H'."""
    os2 = font["OS/2"] if "OS/2" in font else None
    if os2 is None or os2.version >= 2:
        return
    glyf, cmap = font["glyf"], font.getBestCmap()

    def top(ch: str) -> int:
        name = cmap.get(ord(ch))
        if name is None:
            return 0
        g = glyf[name]
        g.recalcBounds(glyf)
        return int(getattr(g, "yMax", 0))

    os2.version = 4
    os2.sxHeight, os2.sCapHeight = top("x"), top("H")
    os2.usDefaultChar, os2.usBreakChar, os2.usMaxContext = 0, 32, 0


def _same_structure(ga: Any, gb: Any) -> bool:
    if ga.isComposite() or gb.isComposite():
        return False
    if ga.numberOfContours != gb.numberOfContours:
        return False
    if ga.numberOfContours == 0:
        return True
    return list(ga.endPtsOfContours) == list(gb.endPtsOfContours) and [f & 1 for f in ga.flags] == [f & 1 for f in gb.flags]


def _font_bytes(font: Any) -> bytes:
    import io

    buf = io.BytesIO()
    font.save(buf)
    return buf.getvalue()


def _weight(font: Any, fallback: float) -> float:
    return float(font["OS/2"].usWeightClass) if "OS/2" in font else fallback


def _font(path: str) -> Any:
    """A font read once per process while the file is unchanged (a worker builds many
    glyphs of the same masters)."""
    st = os.stat(path)
    return _font_at(path, st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=8)
def _font_at(path: str, _mtime: int, _size: int) -> Any:
    return load_font(path)


def glyph_pair(paths: tuple[str, str], name: str, same: bool, max_err: float,
               params: dict[str, Any]) -> tuple[list[str], Any, Any] | None:
    """One glyph of two masters made compatible: ``None`` when it already is (``same``:
    its TrueType structures agree) and nothing needs changing; else the problems fixed and
    the two new TrueType glyphs. Runs anywhere the font files are (a pool's worker)."""
    da, db = glyph_drawing(_font(paths[0]), name), glyph_drawing(_font(paths[1]), name)
    cg = compatible_glyphs(da, db, **params)
    if not cg.problems and same:
        return None
    na, nb = tt_glyphs([cg.a, cg.b], max_err=max_err)
    return [p["type"] for p in cg.problems] or ["components"], na, nb


def compatible_fonts(
    font_a: Any,
    font_b: Any,
    out_dir: str | os.PathLike[str],
    *,
    chars: str = ASCII,
    axis: str = "wght",
    values: tuple[float, float] | None = None,
    max_err: float = 1.0,
    progress: Callable[[Sequence[str]], Any] | None = None,
    executor: Any = None,
    **params: Any,
) -> BuildReport:
    """Write two point-compatible master fonts, a designspace and a variable font.

    ``font_a`` is the default master. ``values`` are the masters' positions on ``axis``
    (default: their OS/2 weight classes). ``progress`` wraps the glyph list (e.g. ``tqdm``).
    ``executor``: a ``concurrent.futures.Executor`` (a process pool, or a Dask client's
    ``get_executor()``) the glyphs are made compatible on, each with :func:`glyph_pair`
    (the font files must be readable there under the same paths); the fonts written are the
    same. ``params`` go to the morph. Returns a :class:`BuildReport`."""
    from fontTools.designspaceLib import AxisDescriptor, DesignSpaceDocument, SourceDescriptor
    from fontTools.varLib import build as varlib_build
    from fontTools.varLib import interpolatable

    paths = []
    fonts = []
    for f in (font_a, font_b):
        src = os.fspath(f)
        ft = load_font(src)
        if "glyf" not in ft:
            raise FontError("compatible_fonts writes TrueType masters; this font has no glyf table", src)
        paths.append(src)
        fonts.append(_subset(ft, chars))
    fa, fb = fonts
    order = fa.getGlyphOrder()
    missing = [g for g in order if g not in fb.getGlyphOrder()]
    if missing:
        raise FontError(f"the second master has no glyphs named {', '.join(missing[:8])}", paths[1])
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    report_changed: dict[str, list[str]] = {}
    kept = 0
    glyf_a, glyf_b = fa["glyf"], fb["glyf"]
    # drawn from the unsubset fonts (drawing needs every component)
    pair = (os.path.abspath(paths[0]), os.path.abspath(paths[1]))
    same = [_same_structure(glyf_a[name], glyf_b[name]) for name in order]
    if executor is None:
        results: Any = map(glyph_pair, [pair] * len(order), order, same, [max_err] * len(order), [params] * len(order))
    else:
        results = executor.map(glyph_pair, [pair] * len(order), order, same, [max_err] * len(order),
                               [params] * len(order))
    names = iter(progress(order) if progress else order)
    try:
        for name, result in zip(names, results):
            if result is None:
                kept += 1  # compatible already, start points and contour order included
                continue
            problems, na, nb = result
            glyf_a[name], glyf_b[name] = na, nb
            report_changed[name] = problems
    except VecblendError as e:
        raise FontError(f"glyph {name!r}: {e}", paths[0]) from None
    for ft in fonts:
        _modern_os2(ft)
        glyf, hmtx = ft["glyf"], ft["hmtx"]
        for name in order:
            g = glyf[name]
            g.recalcBounds(glyf)
            adv = hmtx[name][0]
            hmtx[name] = (adv, getattr(g, "xMin", 0) if g.numberOfContours else 0)
    stems = [Path(p).stem for p in paths]
    master_paths = (out / f"{stems[0]}-compatible.ttf", out / f"{stems[1]}-compatible.ttf")
    for ft, p in zip(fonts, master_paths):
        atomic_write(p, _font_bytes(ft))
    va, vb = values if values is not None else (_weight(fa, 400.0), _weight(fb, 700.0))
    if va == vb:
        raise FontError(f"both masters sit at {axis}={va}; give values=(a, b)", paths[1])
    doc = DesignSpaceDocument()
    ax = AxisDescriptor()
    ax.tag, ax.name = axis, {"wght": "Weight", "wdth": "Width"}.get(axis, axis)
    ax.minimum, ax.default, ax.maximum = min(va, vb), va, max(va, vb)
    doc.addAxis(ax)
    for p, v in zip(master_paths, (va, vb)):
        s = SourceDescriptor()
        s.path, s.filename = str(p.resolve()), p.name
        s.location = {ax.name: v}
        doc.addSource(s)
    ds_path = out / f"{stems[0]}-{stems[1]}.designspace"
    doc.write(str(ds_path))
    warnings = _Collect()
    varlib_log = logging.getLogger("fontTools.varLib")
    varlib_log.addHandler(warnings)
    try:
        vf, _model, _masters = varlib_build(str(ds_path))
    except Exception as e:  # varLib raises many kinds (VarLibError, KeyError, ...)
        raise FontError(f"fontTools' varLib could not build the variable font ({e})", str(ds_path)) from None
    finally:
        varlib_log.removeHandler(warnings)
    vf_path = out / f"{stems[0]}-{stems[1]}-VF.ttf"
    atomic_write(vf_path, _font_bytes(vf))
    sets = [load_font(p).getGlyphSet() for p in master_paths]
    found = interpolatable.test(sets, glyphs=order, names=[p.name for p in master_paths])
    interp = {g: sorted({p["type"] for p in ps}) for g, ps in found.items() if ps}
    return BuildReport(master_paths, ds_path, vf_path, report_changed, kept, interp, warnings.messages)
