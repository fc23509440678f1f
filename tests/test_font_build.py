"""Whole fonts made compatible and built into variable fonts, checked by fontTools' own
tools (interpolatable on the variable font, the instancer, a TTX round trip) and shaped by
HarfBuzz against the original masters.

The masters are subsets of DejaVu Sans and Sans Bold shipped in tests/data/fonts (layout
tables kept: kerning classes, marks, ligatures), with glyphs that are not compatible,
composites in both, composites whose components come in another order (uni01C1), a
composite in one master that is drawn in the other (uni025C), and glyphs one master
lacks. CFF masters are the same fonts converted (vecblend.fonts.convert).
"""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
from fontTools.ttLib import TTFont

from vecblend import morph
from vecblend.errors import FontError
from vecblend.fonts import glyph_drawing
from vecblend.fonts.build import compatible_fonts
from vecblend.fonts.check import glyph_findings, instance_deviation, shape, ttx_round_trip
from vecblend.fonts.convert import truetype_to_cff
from vecblend.fonts.masters import compatible_glyphs
from vecblend.fonts.smooth import kinks
from vecblend.testing import outline_distance

pytest.importorskip("uharfbuzz", reason="uharfbuzz (a test dependency) is not installed")

DATA = Path(__file__).parent / "data" / "fonts"
SANS, BOLD = DATA / "DejaVuSans-layout.ttf", DATA / "DejaVuSans-Bold-layout.ttf"
TEXTS = ["AVATAR office", "T,.Y", "ÀÉéèàÅåñÑ", "a\u0301e\u0308C\u0327U\u0308", "ǁǗɜ fi"]


def _shape(path: Path, text: str, wght: float | None = None) -> list[tuple[str, int, int, int]]:
    return shape(path, text, {"wght": wght} if wght is not None else None)


def _same_shaping(got: list, want: list) -> bool:
    return [g[0] for g in got] == [g[0] for g in want] and all(
        abs(a - b) <= 1 for g, w in zip(got, want) for a, b in zip(g[1:], w[1:]))


@pytest.fixture(scope="module")
def truetype(tmp_path_factory):
    return compatible_fonts(SANS, BOLD, tmp_path_factory.mktemp("tt"))


@pytest.fixture(scope="module")
def cff(tmp_path_factory):
    src = tmp_path_factory.mktemp("cff-src")
    paths = []
    for p in (SANS, BOLD):
        out = src / (p.stem + ".otf")
        truetype_to_cff(TTFont(p)).save(out)
        paths.append(out)
    return paths, compatible_fonts(paths[0], paths[1], tmp_path_factory.mktemp("cff"))


def test_whole_font_every_glyph_accounted_for(truetype) -> None:
    r = truetype
    names_a, names_b = TTFont(SANS).getGlyphOrder(), TTFont(BOLD).getGlyphOrder()
    assert set(r.glyphs) == set(names_a) & set(names_b)
    assert set(r.only_a) == set(names_a) - set(names_b) and "uniF000" in r.only_a
    assert set(r.only_b) == set(names_b) - set(names_a)
    vf = TTFont(r.variable)
    assert set(vf.getGlyphOrder()) == {n for n, g in r.glyphs.items() if g.action != "left out"}
    # composites stay composites, in the masters and in the variable font
    assert r.glyphs["Agrave"].action == "composite" and vf["glyf"]["Agrave"].isComposite()
    # DejaVu Bold builds uni01C1 (two bars) right bar first: kept, its components reordered
    assert r.glyphs["uni01C1"].action == "composite"
    bars = [[c.x for c in TTFont(m)["glyf"]["uni01C1"].components] for m in r.masters]
    assert all(b[0] > b[1] for b in bars)
    # components that differ (uni01D7), or a composite against outlines (uni025C): drawn out
    for name in ("uni01D7", "uni025C"):
        assert r.glyphs[name].action == "rebuilt" and r.glyphs[name].decomposed
        assert not vf["glyf"][name].isComposite()
    # the report file says the same, a line per glyph and per glyph only one master has
    lines = [json.loads(line) for line in r.report.read_text().splitlines()]
    by_glyph = {d["glyph"]: d for d in lines if "glyph" in d}
    assert by_glyph["uni01C1"]["action"] == "composite" and by_glyph["uniF000"]["action"] == "left out"
    assert {d["glyph"] for d in lines if "glyph" in d} == set(r.glyphs) | set(r.only_a) | set(r.only_b)
    assert f"{r.count('composite')} composites kept" in r.summary()


def test_variable_font_passes_fonttools_checks(truetype) -> None:
    r = truetype
    assert r.varlib == []
    assert r.interpolatable == {}  # no finding of any kind, on the variable font itself
    masters = [TTFont(p) for p in r.masters]
    worst, where = instance_deviation(r.variable, masters, [{"wght": 400}, {"wght": 700}])
    assert worst <= 1, where
    back = ttx_round_trip(r.variable)
    assert back.getGlyphOrder() == TTFont(r.variable).getGlyphOrder()
    assert {"fvar", "gvar", "GSUB", "GPOS", "GDEF", "HVAR"} <= set(back.keys())
    assert not {"fpgm", "prep", "cvt "} & set(back.keys())  # hinting is dropped


@pytest.mark.parametrize("text", TEXTS)
def test_variable_font_shapes_as_each_master(truetype, text: str) -> None:
    """HarfBuzz on the variable font at each master's location: the glyphs (ligatures
    included), advances (kerning included) and mark offsets of the original master; in
    between, each advance between the masters'."""
    for src, w in ((SANS, 400), (BOLD, 700)):
        assert _same_shaping(_shape(truetype.variable, text, w), _shape(src, text)), (text, w)
    lo, hi, mid = _shape(SANS, text), _shape(BOLD, text), _shape(truetype.variable, text, 550)
    assert [g[0] for g in mid] == [g[0] for g in lo]
    for a, b, m in zip(lo, hi, mid):
        assert min(a[1], b[1]) - 1 <= m[1] <= max(a[1], b[1]) + 1


def test_kerning_the_first_masters_classes_lack_is_carried(truetype) -> None:
    """Bold kerns T-comma by -292; Sans's kerning classes have no such cell: the pair goes
    into both masters as an exception, so each master location kerns as its master."""
    want = _shape(BOLD, "T,")[0][1]
    assert want < TTFont(BOLD)["hmtx"]["T"][0]  # Bold does kern it
    assert _shape(truetype.variable, "T,", 700)[0][1] == want
    assert _shape(truetype.variable, "T,", 400)[0][1] == _shape(SANS, "T,")[0][1]


def test_cff_masters_make_a_cff2_variable_font(cff) -> None:
    (src_a, src_b), r = cff
    assert r.flavour == "CFF" and r.variable.suffix == ".otf"
    vf = TTFont(r.variable)
    assert "CFF2" in vf and "glyf" not in vf
    assert r.varlib == [] and r.structural() == {}
    worst, where = instance_deviation(r.variable, [TTFont(p) for p in r.masters], [{"wght": 400}, {"wght": 700}])
    assert worst <= 1, where
    for text in TEXTS:
        for src, w in ((src_a, 400), (src_b, 700)):
            assert _same_shaping(_shape(r.variable, text, w), _shape(src, text)), (text, w)
    ttx_round_trip(r.variable)


def test_mixed_masters_convert_truetype_to_cff(cff, tmp_path) -> None:
    (_, bold_cff), _ = cff
    r = compatible_fonts(SANS, bold_cff, tmp_path)
    assert r.flavour == "CFF" and "CFF2" in TTFont(r.variable)
    assert any("converted to CFF" in note for note in r.layout)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # the converted copy is gone
    assert r.structural() == {}


def test_truetype_to_cff_keeps_the_outlines() -> None:
    tt = TTFont(SANS)
    cff = truetype_to_cff(tt)
    assert "CFF " in cff and "glyf" not in cff and cff.getGlyphOrder() == tt.getGlyphOrder()
    for name in ("A", "g", "Agrave", "at"):
        a, b = glyph_drawing(tt, name), glyph_drawing(cff, name)
        assert [len(c) for s in a.shapes for c in s.contours] == [len(c) for s in b.shapes for c in s.contours]
        assert outline_distance(a, b) < 1.0  # handles rounded to whole units


def test_subsets_by_characters_and_names(tmp_path) -> None:
    r = compatible_fonts(SANS, BOLD, tmp_path / "chars", chars="Àf")
    # the characters' glyphs, the components they use, and .notdef
    parts = {c.glyphName for c in TTFont(SANS)["glyf"]["Agrave"].components}
    assert set(r.glyphs) == {".notdef", "Agrave", "f"} | parts and "A" in parts
    assert r.interpolatable == {} and r.varlib == []
    r = compatible_fonts(SANS, BOLD, tmp_path / "unmapped", chars="A\u4e00")  # no CJK in DejaVu
    assert set(r.glyphs) == {".notdef", "A"} and any("U+4E00" in n for n in r.layout)
    r = compatible_fonts(SANS, BOLD, tmp_path / "names", glyphs=["fi"])
    assert set(r.glyphs) == {".notdef", "fi"}
    with pytest.raises(FontError, match="no glyphs named nonesuch"):
        compatible_fonts(SANS, BOLD, tmp_path / "bad", glyphs=["nonesuch"])


@pytest.mark.parametrize("name", ["R", "Ntilde", "uniFB00", "fi", "Tilde"])
def test_cuts_keep_smooth_nodes_smooth(name: str) -> None:
    """Where making the masters compatible cuts a segment, the cut falls where its handle
    ratio is the other master's at that node: the node stays smooth in every blend
    (no kink for interpolatable), and the outlines do not move."""
    a, b = glyph_drawing(TTFont(SANS), name), glyph_drawing(TTFont(BOLD), name)
    plain = morph(a, b, path="linear", alignment="none", method="merge").compatible_shapes()  # cuts as matched
    assert kinks(a.replace(shapes=plain[0]), b.replace(shapes=plain[1]))
    cg = compatible_glyphs(a, b, method="merge")
    assert kinks(cg.a, cg.b) == []
    assert "kink" not in glyph_findings([cg.a, cg.b], upem=2048)
    assert outline_distance(cg.a, a) < 0.02 and outline_distance(cg.b, b) < 0.02  # the sampling's own error


@pytest.mark.parametrize("name, method", [("a", "merge"), ("aring", "work"), ("g", "work")])
def test_unpaired_nodes_keep_smooth_nodes_smooth(name: str, method: str) -> None:
    """Nodes both masters drew, paired as drawn with handle ratios that differ, kink in
    every blend whatever the cuts do; met each by a cut beside its partner instead, with
    all cuts placed together, none kinks — the outlines still where they were, a node more
    in each master per such node."""
    a, b = glyph_drawing(TTFont(SANS), name), glyph_drawing(TTFont(BOLD), name)
    plain, unpaired = compatible_glyphs(a, b, method=method), compatible_glyphs(a, b, method=method, unpair=True)
    assert kinks(plain.a, plain.b)
    assert kinks(unpaired.a, unpaired.b) == []
    assert not {"kink", "underweight"} & set(glyph_findings([unpaired.a, unpaired.b], upem=2048))
    for got, want in ((unpaired.a, a), (unpaired.b, b)):
        assert outline_distance(got, want) < 0.02
    count = lambda d: sum(len(c) for s in d.shapes for c in s.contours)  # noqa: E731
    assert count(plain.a) < count(unpaired.a) == count(unpaired.b)


def test_refuses_a_variable_font_as_a_master(tmp_path) -> None:
    with pytest.raises(FontError, match="variable font"):
        compatible_fonts(DATA / "Inter-roman-subset.var.ttf", BOLD, tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_glyphs_named_differently_pair_by_character(tmp_path) -> None:
    """A second master naming its glyphs otherwise (here: DejaVu Bold with its 'A' renamed)
    still pairs them by character: renamed as the first names them, outlines unchanged."""
    from vecblend.fonts.rename import pair_by_character, renamed

    bold = TTFont(BOLD)
    odd = TTFont(io.BytesIO(renamed(BOLD.read_bytes(), {"A": "capitalA"})))
    assert "capitalA" in odd.getGlyphOrder() and "A" not in odd.getGlyphOrder()
    assert odd.getBestCmap()[ord("A")] == "capitalA"
    assert outline_distance(glyph_drawing(odd, "capitalA"), glyph_drawing(bold, "A")) == 0
    assert pair_by_character(TTFont(SANS), odd) == {"capitalA": "A"}
    path = tmp_path / "DejaVuSans-Bold-odd.ttf"
    odd.save(path)
    r = compatible_fonts(SANS, path, tmp_path / "out")
    assert "A" in r.glyphs and "capitalA" not in r.only_b and any(n.startswith("names:") for n in r.layout)
    assert r.structural() == {} and not [p for p in (tmp_path / "out").iterdir() if p.name.startswith(".")]
    for text in ("AVATAR office", "ÀÅ"):
        want = [("A" if g == "capitalA" else g, *rest) for g, *rest in _shape(path, text)]
        assert _same_shaping(_shape(r.variable, text, 700), want)


NIMBUS_MONO = Path("/usr/share/fonts/opentype/urw-base35")


@pytest.mark.skipif(not (NIMBUS_MONO / "NimbusMonoPS-Bold.otf").exists(),
                    reason="Nimbus Mono PS (Debian's fonts-urw-base35, which .ci/run installs) is not installed")
def test_referee_mends_ligatures_whose_contours_join(tmp_path) -> None:
    """Nimbus Mono PS draws `fl` and `ffl` with the f and l apart in Regular and joined in
    Bold. Every correspondence on its own leaves interpolatable a structural finding
    (contours paired or started otherwise than it would); the referee's last steps — its
    own contour pairing, other start points — leave none in the variable font."""
    from vecblend.fonts.check import STRUCTURAL

    a_path, b_path = NIMBUS_MONO / "NimbusMonoPS-Regular.otf", NIMBUS_MONO / "NimbusMonoPS-Bold.otf"
    for name in ("fl", "ffl"):
        a, b = glyph_drawing(TTFont(a_path), name), glyph_drawing(TTFont(b_path), name)
        plain = [compatible_glyphs(a, b, method=m) for m in ("merge", "work")]
        assert all(set(glyph_findings([cg.a, cg.b])) & set(STRUCTURAL) for cg in plain), name
    r = compatible_fonts(a_path, b_path, tmp_path, glyphs=["fl", "ffl"])
    assert r.interpolatable == {} and r.varlib == []


@pytest.mark.skipif(not (NIMBUS_MONO / "P052-Bold.otf").exists(),
                    reason="P052 (Debian's fonts-urw-base35, which .ci/run installs) is not installed")
def test_referee_matches_contours_whose_equal_node_counts_mislead(tmp_path) -> None:
    """P052's `e` counter has six nodes in Roman and in Bold, but Bold's bottom side starts
    with a 4-unit line where Roman has none: kept node to node (as font masters usually
    correspond), the bottom-right corner goes to the bottom middle and the counter thins
    mid-way, whatever the correspondence method. The referee's last tries match such
    contours like any other pair (``as_drawn=False``), and interpolatable finds nothing."""
    a_path, b_path = NIMBUS_MONO / "P052-Roman.otf", NIMBUS_MONO / "P052-Bold.otf"
    a, b = glyph_drawing(TTFont(a_path), "e"), glyph_drawing(TTFont(b_path), "e")
    drawn = [compatible_glyphs(a, b, method=m) for m in ("merge", "work")]
    assert all("underweight" in glyph_findings([cg.a, cg.b]) for cg in drawn)
    r = compatible_fonts(a_path, b_path, tmp_path, glyphs=["e"])
    assert r.interpolatable == {} and r.varlib == []
    assert r.glyphs["e"].action == "rebuilt" and r.glyphs["e"].as_drawn is False


DEJAVU = Path("/usr/share/fonts/truetype/dejavu")


@pytest.mark.skipif(not (DEJAVU / "DejaVuSans-Bold.ttf").exists(),
                    reason="DejaVu Sans (Debian's fonts-dejavu-core) is not installed")
def test_referee_swaps_the_contour_left_over(tmp_path) -> None:
    """DejaVu Sans draws ∳ (uni2233) with two holes in Book and three in Bold, where the
    arrow cuts the right hole in two. Paired by shape, one half takes the Book hole and the
    other grows, and interpolatable finds the paired hole thinning mid-way; the referee
    swaps the leftover with each paired contour of its master and keeps what interpolatable
    finds nothing in."""
    a_path, b_path = DEJAVU / "DejaVuSans.ttf", DEJAVU / "DejaVuSans-Bold.ttf"
    a, b = glyph_drawing(TTFont(a_path), "uni2233"), glyph_drawing(TTFont(b_path), "uni2233")
    assert [len(s.contours) for s in a.shapes] == [3] and [len(s.contours) for s in b.shapes] == [4]
    drawn = [compatible_glyphs(a, b, method=m) for m in ("merge", "work")]
    assert all("underweight" in glyph_findings([cg.a, cg.b]) for cg in drawn)
    r = compatible_fonts(a_path, b_path, tmp_path, glyphs=["uni2233"])
    assert r.interpolatable == {} and r.varlib == []


@pytest.mark.skipif(not (DEJAVU / "DejaVuSans-Bold.ttf").exists(),
                    reason="DejaVu Sans (Debian's fonts-dejavu-core) is not installed")
def test_referee_gives_up_the_mirror_where_interpolatable_wants(tmp_path) -> None:
    """DejaVu's Џ (uni040F) is mirror-symmetric in both masters; matched symmetrically
    (through its axis) its outline starts and thins otherwise than interpolatable wants.
    The referee rebuilds glyphs without keeping the mirror first, and interpolatable finds
    nothing."""
    a_path, b_path = DEJAVU / "DejaVuSans.ttf", DEJAVU / "DejaVuSans-Bold.ttf"
    a, b = glyph_drawing(TTFont(a_path), "uni040F"), glyph_drawing(TTFont(b_path), "uni040F")
    assert glyph_findings([(cg := compatible_glyphs(a, b, method="work")).a, cg.b])
    r = compatible_fonts(a_path, b_path, tmp_path, glyphs=["uni040F"])
    assert r.interpolatable == {} and r.glyphs["uni040F"].symmetry == "none"
