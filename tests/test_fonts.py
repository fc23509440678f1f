"""vecblend.fonts: glyphs in through DrawingPen, out through fontTools' pens, master blends
against fontTools' own VariationModel and instancer, compatible masters checked by
fontTools' varLib.interpolatable, and the fonts_demo scripts end to end."""

from __future__ import annotations

import importlib
import sys

import numpy as np
import pytest
from fontTools.fontBuilder import FontBuilder
from fontTools.pens.recordingPen import RecordingPen
from fontTools.pens.svgPathPen import SVGPathPen
from fontTools.pens.t2CharStringPen import T2CharStringPen
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.ttLib import TTFont
from fontTools.varLib import instancer, interpolatable

from vecblend import Contour, Drawing, IncompatibleError, Shape, parse_svg, render_array
from vecblend.errors import FontError
from vecblend.fonts import (
    blend_masters,
    compatible_glyphs,
    draw,
    glyph_drawing,
    point_compatible,
    tt_glyphs,
)
from vecblend.fonts.build import STRUCTURAL, compatible_fonts
from vecblend.fonts.layout import kerning
from vecblend.fonts.masters import compatible_masters
from vecblend.testing import outline_distance

from .conftest import DATA, ROOT

FONTS = DATA / "fonts"
SANS, BOLD = FONTS / "DejaVuSans-subset.ttf", FONTS / "DejaVuSans-Bold-subset.ttf"
INTER = FONTS / "Inter-roman-subset.var.ttf"
SUBSET_CHARS = ':"+AgQ8o@&D'


def hausdorff(a: Drawing, b: Drawing) -> float:
    return outline_distance(a, b)


# -- glyphs in ---------------------------------------------------------------------------

@pytest.mark.parametrize("char", list(SUBSET_CHARS))
def test_drawing_pen_matches_the_glyph_as_svg(char: str) -> None:
    """The same outline as fontTools' SVGPathPen gives, read by our SVG parser, y down."""
    font = TTFont(SANS)
    gs = font.getGlyphSet()
    pen = SVGPathPen(gs)
    gs[font.getBestCmap()[ord(char)]].draw(pen)
    svg = parse_svg(f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 9 9"><path d="{pen.getCommands()}"/></svg>')
    got = glyph_drawing(font, char)
    want = [c.segments * np.array([1.0, -1.0]) for c in svg.shapes[0].contours]
    assert [len(c) for c in got.shapes[0].contours] == [len(w) for w in want]
    for c, w in zip(got.shapes[0].contours, want):
        np.testing.assert_allclose(c.segments, w, atol=1e-9)


def test_lines_round_trip_point_for_point() -> None:
    font = TTFont(SANS)
    before = RecordingPen()
    font.getGlyphSet()["A"].draw(before)
    after = RecordingPen()
    draw(glyph_drawing(font, "A"), after)
    assert after.value == before.value


def _tt_font(glyphs: dict, order: list[str], cmap: dict, fea: str | None = None) -> TTFont:
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap(cmap)
    fb.setupGlyf(glyphs)
    fb.setupHorizontalMetrics({n: (600, 0) for n in order})
    fb.setupHorizontalHeader(ascent=800, descent=-200)
    fb.setupNameTable({"familyName": "Test", "styleName": "Regular"})
    fb.setupOS2()
    fb.setupPost()
    if fea:
        fb.addOpenTypeFeatures(fea)
    return fb.font


def _square(pen, x: float = 0) -> None:
    pen.moveTo((x, 0))
    pen.lineTo((x + 100, 0))
    pen.lineTo((x + 100, 100))
    pen.lineTo((x, 100))
    pen.closePath()


def test_composites_are_decomposed() -> None:
    sq = TTGlyphPen(None)
    _square(sq)
    square = sq.glyph()
    comp = TTGlyphPen({"sq": square})
    comp.addComponent("sq", (1, 0, 0, 1, 300, 50))
    comp.addComponent("sq", (1.5, 0, 0, 1, 0, 0))
    empty = TTGlyphPen(None).glyph()
    font = _tt_font({".notdef": empty, "sq": square, "two": comp.glyph()}, [".notdef", "sq", "two"], {0x41: "two"})
    d = glyph_drawing(font, "A")
    boxes = sorted(c.bounds() for c in d.shapes[0].contours)
    assert boxes == [(0.0, -100.0, 150.0, 0.0), (300.0, -150.0, 400.0, -50.0)]


def test_cff_cubics_stay_cubics_and_round_trip() -> None:
    cs_pen = T2CharStringPen(500, None)
    cs_pen.moveTo((10, 10))
    cs_pen.curveTo((10, 200), (300, 250), (400, 10))
    cs_pen.closePath()
    fb = FontBuilder(1000, isTTF=False)
    fb.setupGlyphOrder([".notdef", "c"])
    fb.setupCharacterMap({0x63: "c"})
    notdef = T2CharStringPen(500, None).getCharString()
    fb.setupCFF("Test-Regular", {"FullName": "Test"}, {".notdef": notdef, "c": cs_pen.getCharString()}, {})
    fb.setupHorizontalMetrics({".notdef": (500, 0), "c": (500, 10)})
    fb.setupHorizontalHeader(ascent=800, descent=-200)
    fb.setupNameTable({"familyName": "Test", "styleName": "Regular"})
    fb.setupOS2()
    fb.setupPost()
    d = glyph_drawing(fb.font, "c")
    seg = d.shapes[0].contours[0].segments
    np.testing.assert_array_equal(seg[0], [[10, -10], [10, -200], [300, -250], [400, -10]])
    back = RecordingPen()
    draw(d, back)
    want = RecordingPen()
    fb.font.getGlyphSet()["c"].draw(want)
    assert back.value == want.value


def test_bad_fonts_and_glyphs_name_the_problem(tmp_path) -> None:
    with pytest.raises(FontError, match="no such file"):
        glyph_drawing(tmp_path / "missing.ttf", "A")
    junk = tmp_path / "junk.ttf"
    junk.write_bytes(b"this is not a font")
    with pytest.raises(FontError, match="junk.ttf"):
        glyph_drawing(junk, "A")
    with pytest.raises(FontError, match="no glyph"):
        glyph_drawing(SANS, "\u4e00")


def test_kerning_reads_gpos_pairs_and_classes() -> None:
    pens = {}
    for n in (".notdef", "A", "V", "T", "o", "a"):
        p = TTGlyphPen(None)
        if n != ".notdef":
            _square(p)
        pens[n] = p.glyph()
    fea = "languagesystem DFLT dflt;\nfeature kern {\n  pos A V -80;\n  @L = [T];\n  @R = [o a];\n  pos @L @R -50;\n} kern;\n"
    order = list(pens)
    font = _tt_font(pens, order, {ord(n): n for n in order[1:]}, fea)
    k = kerning(font)
    assert (k("A", "V"), k("T", "o"), k("T", "a"), k("A", "T"), k("V", "A")) == (-80, -50, -50, 0, 0)


# -- master blends -----------------------------------------------------------------------

@pytest.mark.parametrize("char", list(":+AgQ8o"))
def test_three_masters_blend_as_the_variable_font(char: str) -> None:
    """Inter's three masters (wght 100, 400, 900) through VariationModel equal the
    variable font's own outline at any weight (gvar applied by fontTools, unrounded)."""
    vf = TTFont(INTER)
    masters = [glyph_drawing(vf, char, location={"wght": w}) for w in (100, 400, 900)]
    axes = {"wght": (100.0, 400.0, 900.0)}
    for w in (150, 250, 600, 850):
        got = blend_masters(masters, [{"wght": 100}, {"wght": 400}, {"wght": 900}], {"wght": w}, axes=axes)
        want = glyph_drawing(vf, char, location={"wght": w})
        for c, e in zip(got.shapes[0].contours, want.shapes[0].contours):
            np.testing.assert_allclose(c.segments, e.segments, atol=1e-9)


def test_blend_masters_refuses_incompatible_masters() -> None:
    a, b = glyph_drawing(SANS, "A"), glyph_drawing(BOLD, "A")
    assert not point_compatible([a, b]) or compatible_glyphs(a, b).problems
    sq = Drawing((Shape((Contour.polygon([(0, 0), (1, 0), (1, 1), (0, 1)]),)),))
    tri = Drawing((Shape((Contour.polygon([(0, 0), (1, 0), (1, 1)]),)),))
    with pytest.raises(IncompatibleError):
        blend_masters([sq, tri], [{}, {"wght": 1}], {"wght": 0.5})
    with pytest.raises(ValueError):
        blend_masters([sq, sq], [{}], {"wght": 0.5})


def _interpolatable_structural(font_a, font_b, names) -> dict[str, set[str]]:
    found = interpolatable.test([TTFont(font_a).getGlyphSet(), TTFont(font_b).getGlyphSet()], glyphs=names)
    return {g: {p["type"] for p in ps} & set(STRUCTURAL) for g, ps in found.items() if {p["type"] for p in ps} & set(STRUCTURAL)}


@pytest.mark.parametrize("char", list(SUBSET_CHARS))
def test_compatible_glyphs_keep_the_masters_and_report_like_interpolatable(char: str) -> None:
    a, b = glyph_drawing(SANS, char), glyph_drawing(BOLD, char)
    cg = compatible_glyphs(a, b)
    assert point_compatible([cg.a, cg.b])
    # each still traces its master (to the flattening error: pieces flatten at other points)
    assert hausdorff(cg.a, a) < 0.05 and hausdorff(cg.b, b) < 0.05
    name = TTFont(SANS).getBestCmap()[ord(char)]
    theirs = _interpolatable_structural(SANS, BOLD, [name]).get(name, set())
    assert bool(cg.problems) == bool(theirs), (cg.problems, theirs)
    # and the TrueType glyphs carry the same points and flags in both masters
    ga, gb = tt_glyphs([cg.a, cg.b])
    assert list(ga.endPtsOfContours) == list(gb.endPtsOfContours) and ga.flags == gb.flags


def test_compatible_masters_carry_compatible_classes_together() -> None:
    """Four masters, two of them affine copies of the other two (as Condensed is of Sans,
    roughly): cutting commutes with affine maps, so the rebuilt copies are exactly the
    affine images of the rebuilt originals, and all four are compatible."""
    m = (0.8, 0.0, 0.1, 1.0, 5.0, 0.0)
    squeeze = lambda d: d.replace(shapes=tuple(  # noqa: E731
        Shape(tuple(c.transformed(m) for c in s.contours), s.paint) for s in d.shapes))
    for char in "AgQ&@":
        a, b = glyph_drawing(SANS, char), glyph_drawing(BOLD, char)
        out = compatible_masters([a, b, squeeze(a), squeeze(b)])
        assert point_compatible(out)
        for got, src in zip(out, [a, b, squeeze(a), squeeze(b)]):
            assert hausdorff(got, src) < 0.05
        for orig, copy in ((out[0], out[2]), (out[1], out[3])):
            for c, d in zip(squeeze(orig).shapes[0].contours, copy.shapes[0].contours):
                np.testing.assert_allclose(c.segments, d.segments, atol=1e-9)


# -- compatible fonts and a variable font --------------------------------------------------

@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("compatible")
    return compatible_fonts(SANS, BOLD, out, chars=SUBSET_CHARS)


def test_compatible_fonts_pass_interpolatable(built) -> None:
    assert built.structural() == {}
    assert built.varlib == []
    assert built.changed  # the subset's incompatible glyphs were rebuilt...
    # ...and interpolatable itself, run on the files, agrees
    names = TTFont(built.masters[0]).getGlyphOrder()
    assert _interpolatable_structural(*built.masters, names) == {}
    assert _interpolatable_structural(SANS, BOLD, names)  # where the originals fail


@pytest.mark.parametrize("t", [0.25, 0.5, 0.75])
def test_variable_font_instances_match_our_blend(built, t: float) -> None:
    fa, fb = TTFont(SANS), TTFont(BOLD)
    inst = instancer.instantiateVariableFont(TTFont(built.variable), {"wght": 400 + t * 300})
    for char in SUBSET_CHARS:
        # the blend of the compatible masters: the morph's correspondence, its cuts moved
        # along the outlines where that keeps smooth nodes smooth
        name = fa.getBestCmap()[ord(char)]
        r = built.glyphs[name]
        cg = compatible_glyphs(glyph_drawing(fa, char), glyph_drawing(fb, char), method=r.method or "work",
                               unpair=r.unpaired, as_drawn=r.as_drawn, symmetry=r.symmetry)
        want = blend_masters([cg.a, cg.b], [{}, {"wght": 1}], {"wght": t})
        got = glyph_drawing(inst, char)
        # quadratic conversion within 1 unit, coordinates rounded to whole units
        assert hausdorff(got, want) <= 1.5, char
        # and the same fill: contours wound as ours (a hole turned the wrong way fills in)
        cover = lambda d, want=want: render_array(d.replace(view_box=want.view_box), 300, 300)[..., 3] > 127  # noqa: E731
        cg, cw = cover(got), cover(want)
        assert (cg ^ cw).sum() <= 0.02 * cw.sum(), char
        # both against the masters themselves: the instance's weight lies between theirs
        lerp = (1 - t) * cover(glyph_drawing(fa, char)).sum() + t * cover(glyph_drawing(fb, char)).sum()
        assert 0.9 * lerp <= cg.sum() <= 1.1 * lerp, char


def test_compatible_fonts_refuse_masters_at_one_place(tmp_path) -> None:
    fb = FontBuilder(1000, isTTF=False)
    fb.setupGlyphOrder([".notdef"])
    fb.setupCharacterMap({})
    fb.setupCFF("T-R", {}, {".notdef": T2CharStringPen(500, None).getCharString()}, {})
    fb.setupHorizontalMetrics({".notdef": (500, 0)})
    fb.setupHorizontalHeader(ascent=800, descent=-200)
    fb.setupNameTable({"familyName": "T", "styleName": "R"})
    fb.setupOS2()
    fb.setupPost()
    path = tmp_path / "t.otf"
    fb.font.save(path)
    with pytest.raises(FontError, match="both masters sit at"):
        compatible_fonts(path, path, tmp_path / "out")
    assert not (tmp_path / "out").exists()  # refused before anything is written


# -- the fonts_demo scripts ----------------------------------------------------------------

def _script(name: str):
    sys.path.insert(0, str(ROOT / "fonts_demo"))
    try:
        return importlib.import_module(name)
    finally:
        sys.path.pop(0)


def test_specimen_script_writes_png_svg_pdf(tmp_path) -> None:
    from vecblend.api import read_svg

    specimen = _script("specimen")
    run = _script("_common").run
    for ext in ("png", "svg", "pdf"):
        out = tmp_path / f"ramp.{ext}"
        assert run(specimen.main, [str(SANS), str(BOLD), "--text", "Ag&", "--steps", "3", "-o", str(out)]) == 0
        assert out.stat().st_size > 0
    assert (tmp_path / "ramp.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "ramp.pdf").read_bytes()[:4] == b"%PDF"
    d = read_svg(tmp_path / "ramp.svg")
    # three rows of three glyphs (no labels: the subset has no digits to set them in)
    assert len(d.shapes) == 3 * 3


def test_scripts_fail_in_one_line(tmp_path, capsys) -> None:
    specimen = _script("specimen")
    run = _script("_common").run
    out = tmp_path / "x.png"
    assert run(specimen.main, [str(SANS), str(BOLD), "--text", "Z", "-o", str(out)]) == 1  # Z is not in the subset
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "no glyph for 'Z'" in err
    assert not out.exists()
    assert run(specimen.main, [str(SANS), str(tmp_path / "none.ttf"), "-o", str(out)]) == 1
    assert "none.ttf: no such file" in capsys.readouterr().err


def test_make_compatible_and_multi_axis_scripts(tmp_path) -> None:
    run = _script("_common").run
    mc = _script("make_compatible")
    assert run(mc.main, [str(SANS), str(BOLD), "-o", str(tmp_path / "out"), "--chars", SUBSET_CHARS]) == 0
    assert sorted(p.suffix for p in (tmp_path / "out").iterdir()) == [".designspace", ".jsonl", ".ttf", ".ttf", ".ttf"]
    ma = _script("multi_axis")
    out = tmp_path / "grid.png"
    args = ["--regular", str(SANS), "--bold", str(BOLD), "--condensed", str(SANS), "--condensed-bold", str(BOLD),
            "--text", "Ag", "--weights", "2", "--widths", "2", "-o", str(out)]
    assert run(ma.main, args) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
