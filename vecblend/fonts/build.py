"""Point-compatible master fonts from two that are not, and a variable font from them.

Whole fonts by default: every glyph both masters have by name (``chars`` or ``glyphs``
take a subset, with the components it uses); glyphs the two name differently for the same
character are paired by it (:mod:`.rename`). Glyph by glyph (:mod:`.glyphs`) a glyph is
kept, kept as a composite, rebuilt through the morph, or left out; one glyph's trouble
never stops the build, and :class:`BuildReport` (with a per-glyph report file) says what
became of each.

Both masters are then cut to the same glyphs by fontTools' subsetter (outlines, metrics,
names and layout; hinting dropped), the second put in the first's glyph order and its
layout tables in the first's structure (:mod:`.otl`). A designspace (fontTools'
``designspaceLib``) names the two masters on one axis and fontTools' ``varLib`` builds
the variable font: TrueType masters make a TrueType (``gvar``) font, CFF masters a CFF2
one. ``varLib.interpolatable`` then checks the variable font itself (:mod:`.check`).
"""

from __future__ import annotations

import io
import json
import logging
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

from ..errors import FontError
from ..io import atomic_write
from .glyphs import Flavour, GlyphResult, align_components, components, flavour, glyph_pair, outline_signature
from .check import STRUCTURAL
from .convert import truetype_to_cff
from .pens import load_font, t2_charstrings
from .rename import pair_by_character, renamed

__all__ = ["ASCII", "STRUCTURAL", "BuildReport", "compatible_fonts"]

ASCII = "".join(chr(c) for c in range(0x20, 0x7F))


@dataclass
class BuildReport:
    """What :func:`compatible_fonts` wrote and found.

    ``glyphs``: every glyph considered, by name, as a :class:`~vecblend.fonts.glyphs.GlyphResult`
    (kept, composite, rebuilt or left out); ``only_a``/``only_b``: glyphs one master has
    and the other lacks (not in the variable font); ``layout``: what became of the layout
    tables (and of the outlines, when a master was converted); ``interpolatable``: ``varLib.interpolatable``'s findings on the variable font,
    per glyph; ``varlib``: varLib's warnings while building."""

    flavour: Flavour
    masters: tuple[Path, Path]
    designspace: Path
    variable: Path
    report: Path
    glyphs: dict[str, GlyphResult] = field(default_factory=dict)
    only_a: list[str] = field(default_factory=list)
    only_b: list[str] = field(default_factory=list)
    layout: list[str] = field(default_factory=list)
    interpolatable: dict[str, list[str]] = field(default_factory=dict)
    varlib: list[str] = field(default_factory=list)

    @property
    def changed(self) -> dict[str, list[str]]:
        """Rebuilt glyphs and the problems fixed in each."""
        return {n: list(r.problems) for n, r in self.glyphs.items() if r.action == "rebuilt"}

    def count(self, action: str) -> int:
        return sum(r.action == action for r in self.glyphs.values())

    @property
    def kept(self) -> int:
        """Glyphs kept as they were (outlines or composites)."""
        return self.count("kept") + self.count("composite")

    def structural(self) -> dict[str, list[str]]:
        """interpolatable's findings that a variable font cannot carry."""
        out = {g: [p for p in ps if p in STRUCTURAL] for g, ps in self.interpolatable.items()}
        return {g: ps for g, ps in out.items() if ps}

    def summary(self) -> str:
        """One line: what was done to how many glyphs."""
        n = len(self.glyphs)
        dec = sum(r.decomposed and r.action == "rebuilt" for r in self.glyphs.values())
        return (f"{n} glyphs: {self.count('kept')} kept, {self.count('composite')} composites kept, "
                f"{self.count('rebuilt')} rebuilt ({dec} decomposed), {self.count('left out')} left out; "
                f"{len(self.only_a)} only in the first master, {len(self.only_b)} only in the second; "
                f"{self.flavour} outlines, hinting dropped")


class _Collect(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.messages: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.messages.append(record.getMessage())


def _glyph_names(fa: Any, fb: Any, chars: str | None, glyphs: Sequence[str] | None,
                 source: str) -> tuple[list[str], list[str], list[str]]:
    """The glyphs to build (in the first master's order), and those only one master has."""
    order_a, in_b = fa.getGlyphOrder(), set(fb.getGlyphOrder())
    if chars is None and glyphs is None:
        in_a = set(order_a)
        return ([g for g in order_a if g in in_b], [g for g in order_a if g not in in_b],
                [g for g in fb.getGlyphOrder() if g not in in_a])
    cmap = fa.getBestCmap() or {}
    wanted = {".notdef"} | {cmap[ord(c)] for c in chars or "" if ord(c) in cmap}
    unknown = [g for g in glyphs or () if g not in fa.getGlyphOrder()]
    if unknown:
        raise FontError(f"no glyphs named {', '.join(unknown[:8])}", source)
    wanted |= set(glyphs or ())
    todo = list(wanted)
    while todo:  # the components the wanted glyphs are built from, in either master
        g = todo.pop()
        for font in (fa, fb):
            if g in font.getGlyphOrder():
                for c in components(font, g) or ():
                    if c[0] not in wanted:
                        wanted.add(c[0])
                        todo.append(c[0])
    ordered = [g for g in order_a if g in wanted]
    return [g for g in ordered if g in in_b], [g for g in ordered if g not in in_b], []


def _subset(font: Any, names: Iterable[str]) -> None:
    """Keep ``names`` (and nothing GSUB reaches from them), their outlines, metrics,
    names and layout; drop hinting and tables that index glyphs we cannot vary."""
    from fontTools import subset

    opts = subset.Options()
    opts.hinting = False
    opts.desubroutinize = True
    opts.layout_features = ["*"]
    opts.layout_scripts = ["*"]
    opts.layout_closure = False
    opts.legacy_kern = True
    opts.notdef_outline = True
    opts.glyph_names = True
    opts.name_IDs = ["*"]
    opts.name_languages = ["*"]
    opts.name_legacy = True
    # MATH's variants and assemblies would pull in glyphs; varLib does not vary it
    opts.drop_tables += ["FFTM", "hdmx", "VDMX", "LTSH", "MATH"]
    sub = subset.Subsetter(opts)
    sub.populate(glyphs=list(names))
    log = logging.getLogger("fontTools.subset")
    level = log.level
    log.setLevel(logging.ERROR)  # "FFTM NOT subset; dropped" and the like
    try:
        sub.subset(font)
    finally:
        log.setLevel(level)


def _bounds(font: Any, name: str) -> tuple[float, float, float, float] | None:
    if "glyf" in font:
        glyf = font["glyf"]
        g = glyf[name]
        g.recalcBounds(glyf)
        return (g.xMin, g.yMin, g.xMax, g.yMax) if g.numberOfContours else None
    cs = font["CFF "].cff.topDictIndex[0].CharStrings
    return cs[name].calcBounds(cs)


def _metrics(font: Any) -> None:
    """Left side bearings from the outlines as they are now, and the OS/2 fields of
    version 2 and later that varLib's MVAR reads (old fonts, DejaVu's version 1, lack
    x-height and cap height: measured from 'x' and 'H')."""
    hmtx = font["hmtx"]
    for name in font.getGlyphOrder():
        b = _bounds(font, name)
        hmtx[name] = (hmtx[name][0], int(b[0]) if b else 0)
    os2 = font["OS/2"] if "OS/2" in font else None
    if os2 is None or os2.version >= 2:
        return
    cmap = font.getBestCmap() or {}  # none when no glyph kept has a character

    def top(ch: str) -> int:
        name = cmap.get(ord(ch))
        b = _bounds(font, name) if name is not None else None
        return int(b[3]) if b else 0

    os2.version = 4
    os2.sxHeight, os2.sCapHeight = top("x"), top("H")
    os2.usDefaultChar, os2.usBreakChar, os2.usMaxContext = 0, 32, 0


def _put(fonts: Sequence[Any], kind: Flavour, r: GlyphResult) -> None:
    """A rebuilt glyph into both (whole, unsubset) masters."""
    assert r.glyphs is not None
    if kind == "TrueType":
        for ft, g in zip(fonts, r.glyphs):
            ft["glyf"][r.name] = g
        return
    tops = [ft["CFF "].cff.topDictIndex[0] for ft in fonts]
    olds = [t.CharStrings[r.name] for t in tops]
    privates = [o.private for o in olds]
    widths = [ft["hmtx"][r.name][0] - getattr(p, "nominalWidthX", 0) for ft, p in zip(fonts, privates)]
    new = t2_charstrings(list(r.glyphs), widths, privates, [ft["CFF "].cff.GlobalSubrs for ft in fonts])
    for t, cs in zip(tops, new):
        t.CharStrings[r.name] = cs


def _font_bytes(font: Any) -> bytes:
    buf = io.BytesIO()
    font.save(buf)
    return buf.getvalue()


def _weight(font: Any, fallback: float) -> float:
    return float(font["OS/2"].usWeightClass) if "OS/2" in font else fallback


def _glyph_work(paths: tuple[str, str], fonts: Sequence[Any], names: Sequence[str], kind: Flavour, max_err: float,
                params: dict[str, Any], executor: Any, progress: Callable[[Sequence[str]], Any] | None
                ) -> dict[str, GlyphResult]:
    same = [outline_signature(fonts[0], n) == outline_signature(fonts[1], n) != ("composite",) for n in names]
    n = len(names)
    args = ([paths] * n, names, same, [kind] * n, [max_err] * n, [params] * n)
    results = map(glyph_pair, *args) if executor is None else executor.map(glyph_pair, *args)
    wrapped = progress(names) if progress else names
    return {name: r for name, r in zip(wrapped, results)}


def compatible_fonts(
    font_a: Any,
    font_b: Any,
    out_dir: str | os.PathLike[str],
    *,
    chars: str | None = None,
    glyphs: Sequence[str] | None = None,
    axis: str = "wght",
    values: tuple[float, float] | None = None,
    max_err: float = 1.0,
    progress: Callable[[Sequence[str]], Any] | None = None,
    executor: Any = None,
    **params: Any,
) -> BuildReport:
    """Write two point-compatible master fonts, a designspace, a variable font and a
    per-glyph report (JSON lines) into ``out_dir``.

    ``font_a`` is the default master; both are paths, TrueType or CFF (a TrueType master
    meeting a CFF one is converted to CFF first: :mod:`.convert`).
    ``chars``/``glyphs``: build only these characters / glyph names (and the components
    they use); default, every glyph both masters have. ``values`` are the masters'
    positions on ``axis`` (default: their OS/2 weight classes). ``progress`` wraps the
    glyph list (e.g. ``tqdm``). ``executor``: a ``concurrent.futures.Executor`` (a process
    pool, or a Dask client's ``get_executor()``) the glyphs are made compatible on, each
    with :func:`~vecblend.fonts.glyphs.glyph_pair` (the font files must be readable there
    under the same paths); the fonts written are the same. ``params`` go to the morph."""
    paths = (os.path.abspath(os.fspath(font_a)), os.path.abspath(os.fspath(font_b)))
    fonts = [load_font(p) for p in paths]
    kinds = [flavour(f) for f in fonts]
    va, vb = values if values is not None else (_weight(fonts[0], 400.0), _weight(fonts[1], 700.0))
    if va == vb:
        raise FontError(f"both masters sit at {axis}={va}; give values=(a, b)", paths[1])
    out = Path(out_dir)
    stems = (Path(paths[0]).stem, Path(paths[1]).stem)
    notes: list[str] = []
    temporary: list[Path] = []  # beside the output, where workers can read them
    try:
        if kinds[0] != kinds[1]:
            # TrueType to CFF loses nothing a curve can show (quadratics are cubics); the
            # other way would approximate every curve
            k = kinds.index("TrueType")
            out.mkdir(parents=True, exist_ok=True)
            tmp = out / f".{stems[k]}-as-cff.otf"
            temporary.append(tmp)
            atomic_write(tmp, _font_bytes(truetype_to_cff(fonts[k])))
            fonts[k] = load_font(tmp)
            notes.append(f"outlines: the {('first', 'second')[k]} master's TrueType outlines converted to CFF "
                         "(quadratics as cubics, handles rounded to whole units)")
            paths = (str(tmp), paths[1]) if k == 0 else (paths[0], str(tmp))
        mapping = pair_by_character(fonts[0], fonts[1])
        if mapping:
            out.mkdir(parents=True, exist_ok=True)
            tmp = out / f".{stems[1]}-renamed{Path(paths[1]).suffix}"
            temporary.append(tmp)
            atomic_write(tmp, renamed(_font_bytes(fonts[1]), mapping))
            fonts[1] = load_font(tmp)
            paths = (paths[0], str(tmp))
            shown = ", ".join(f"{b} as {a}" for b, a in list(mapping.items())[:4])
            notes.append(f"names: {len(mapping)} glyphs of the second master paired by character and named as "
                         f"the first names them ({shown}{', ...' if len(mapping) > 4 else ''})")
        return _build(fonts, paths, stems, out, notes, chars=chars, glyphs=glyphs, axis=axis, values=(va, vb),
                      max_err=max_err, progress=progress, executor=executor, params=params)
    finally:
        for tmp in temporary:
            tmp.unlink(missing_ok=True)


def _build(fonts: list[Any], paths: tuple[str, str], stems: tuple[str, str], out: Path, notes: list[str], *,
           chars: str | None, glyphs: Sequence[str] | None, axis: str, values: tuple[float, float], max_err: float,
           progress: Callable[[Sequence[str]], Any] | None, executor: Any, params: dict[str, Any]) -> BuildReport:
    from fontTools.ttLib.reorderGlyphs import reorderGlyphs

    from .check import interpolatable_findings
    from .otl import align_layout

    kind = flavour(fonts[0])
    names, only_a, only_b = _glyph_names(fonts[0], fonts[1], chars, glyphs, paths[0])
    cmap = fonts[0].getBestCmap() or {}
    unmapped = [c for c in dict.fromkeys(chars or "") if ord(c) not in cmap]
    if unmapped:
        shown = " ".join(f"U+{ord(c):04X}" for c in unmapped[:8])
        notes = notes + [f"characters: {len(unmapped)} the first master does not map, left out "
                         f"({shown}{' ...' if len(unmapped) > 8 else ''})"]
    known = set(names)
    composite = {n for n in names if align_components(fonts[0], fonts[1], n)}
    comps = {n: components(fonts[0], n) for n in names}
    results = _glyph_work(paths, fonts, [n for n in names if n not in composite], kind, max_err, params,
                          executor, progress)
    while True:  # a composite is kept only while all its components are
        left = {n for n, r in results.items() if r.action == "left out"}
        broken = sorted(n for n in composite if any(c[0] in left or c[0] not in known for c in comps[n] or ()))
        if not broken:
            break
        composite -= set(broken)
        results.update(_glyph_work(paths, fonts, broken, kind, max_err, params, None, None))
    results.update({n: GlyphResult(n, "composite") for n in composite})
    for r in results.values():
        if r.action == "rebuilt":
            _put(fonts, kind, r)
    final = [n for n in names if results[n].action != "left out"]
    dropped = [t for t in ("MATH",) if any(t in ft for ft in fonts)]
    for ft, path in zip(fonts, paths):
        try:
            _subset(ft, final)
        except Exception as e:  # the subsetter raises many kinds on fonts it cannot cut
            raise FontError(f"fontTools' subsetter could not keep the glyphs both masters have ({e})", path) from None
    sets = [set(ft.getGlyphOrder()) for ft in fonts]
    if sets[0] != sets[1]:  # the subsetter's closure reached a glyph one master lacks
        extra = sorted(sets[0] ^ sets[1])
        raise FontError(f"the masters' glyphs differ after subsetting ({', '.join(extra[:8])})", paths[0])
    try:
        reorderGlyphs(fonts[1], fonts[0].getGlyphOrder())
        layout = notes + align_layout(fonts[0], fonts[1]) + [f"{t}: left out (varLib does not vary it)" for t in dropped]
    except Exception as e:  # a layout table fontTools cannot read or write back
        raise FontError(f"could not carry the layout tables ({type(e).__name__}: {e})", paths[1]) from None
    for ft in fonts:
        _metrics(ft)
    out.mkdir(parents=True, exist_ok=True)
    ext = ".ttf" if kind == "TrueType" else ".otf"
    master_paths = (out / f"{stems[0]}-compatible{ext}", out / f"{stems[1]}-compatible{ext}")
    for ft, p in zip(fonts, master_paths):
        atomic_write(p, _font_bytes(ft))
    ds_path = out / f"{stems[0]}-{stems[1]}.designspace"
    _designspace(ds_path, master_paths, axis, values)
    vf_path = out / f"{stems[0]}-{stems[1]}-VF{ext}"
    warnings = _build_variable(ds_path, vf_path)
    found = interpolatable_findings(vf_path)
    report_path = out / f"{stems[0]}-{stems[1]}-glyphs.jsonl"
    report = BuildReport(kind, master_paths, ds_path, vf_path, report_path, {n: results[n] for n in names},
                         only_a, only_b, layout, found, warnings)
    _write_report(report)
    return report


def _designspace(path: Path, masters: Sequence[Path], axis: str, values: tuple[float, float]) -> None:
    from fontTools.designspaceLib import AxisDescriptor, DesignSpaceDocument, SourceDescriptor

    doc = DesignSpaceDocument()
    ax = AxisDescriptor()
    ax.tag, ax.name = axis, {"wght": "Weight", "wdth": "Width"}.get(axis, axis)
    ax.minimum, ax.default, ax.maximum = min(values), values[0], max(values)
    doc.addAxis(ax)
    for p, v in zip(masters, values):
        s = SourceDescriptor()
        s.path, s.filename = str(p.resolve()), p.name
        s.location = {ax.name: v}
        doc.addSource(s)
    doc.write(str(path))


def _build_variable(ds_path: Path, vf_path: Path) -> list[str]:
    """fontTools' varLib on the designspace; its warnings (e.g. a glyph skipped)."""
    from fontTools.varLib import build as varlib_build

    warnings = _Collect()
    varlib_log = logging.getLogger("fontTools.varLib")
    varlib_log.addHandler(warnings)
    try:
        vf, _model, _masters = varlib_build(str(ds_path))
    except Exception as e:  # varLib raises many kinds (VarLibError, KeyError, ...)
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise FontError(f"fontTools' varLib could not build the variable font ({first})", str(ds_path)) from None
    finally:
        varlib_log.removeHandler(warnings)
    atomic_write(vf_path, _font_bytes(vf))
    return warnings.messages


def _write_report(report: BuildReport) -> None:
    lines = []
    for name, r in report.glyphs.items():
        lines.append(json.dumps({"glyph": name, "action": r.action, "problems": list(r.problems),
                                 "decomposed": r.decomposed, "method": r.method, "unpaired": r.unpaired,
                                 "as_drawn": r.as_drawn, "symmetry": r.symmetry,
                                 "interpolatable": report.interpolatable.get(name, [])}))
    lines += [json.dumps({"glyph": g, "action": "left out", "problems": [f"only in {which} master"]})
              for which, gs in (("the first", report.only_a), ("the second", report.only_b)) for g in gs]
    lines += [json.dumps({"layout": note}) for note in report.layout]
    atomic_write(report.report, ("\n".join(lines) + "\n").encode())
