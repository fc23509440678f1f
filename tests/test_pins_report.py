"""Pins from a file and from the library, and the morph's report (issue: morphs a designer
would pick)."""

from __future__ import annotations

import json

import numpy as np
import pytest

import vecblend
from vecblend import CorrespondenceError, read_svg
from vecblend.cli import main
from vecblend.morph.pins import read_pins
from vecblend.testing import assert_drawings_equal

from .conftest import SAMPLES
from pathlib import Path

GOLDEN = Path(__file__).resolve().parent / "data" / "golden"


def _heart_star():
    return read_svg(SAMPLES / "heart.svg"), read_svg(SAMPLES / "star.svg")


def test_pins_from_a_file_reproduce_the_library(tmp_path) -> None:
    pins = {"pins": [{"a": [120, 54], "b": [120, 18]}, {"a": [120, 210], "b": [120, 171]}]}
    (tmp_path / "p.json").write_text(json.dumps(pins))
    out = tmp_path / "mid.svg"
    assert main(["frame", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(out),
                 "--pins", str(tmp_path / "p.json")]) == 0
    a, b = _heart_star()
    lib = vecblend.morph(a, b, pins=pins).at(0.5)
    assert_drawings_equal(vecblend.read_svg(out), vecblend.parse_svg(vecblend.to_svg(lib)), atol=1e-6)
    # and the pins changed the answer: the notch goes to the star's tip
    from vecblend.geometry.polygon import flatten
    from scipy.spatial import cKDTree

    p = flatten(vecblend.morph(a, b).at(0.5).shapes[0].contours[0], 16)
    q = flatten(lib.shapes[0].contours[0], 16)
    assert cKDTree(p).query(q)[0].max() > 5
    assert vecblend.morph(a, b, pins=pins).report().shapes[0].contours[0].pins == 2


def test_node_index_pins_count_the_paths_nodes() -> None:
    a, b = _heart_star()
    # node 3 of the heart is its notch, (120, 54); node 0 of the star its tip, (120, 18)
    by_index = vecblend.morph(a, b, pins=[{"a": 3, "b": 0, "shape": 0, "contour": 0}])
    by_point = vecblend.morph(a, b, pins=[{"a": [120, 54], "b": [120, 18]}])
    assert_drawings_equal(by_index.at(0.5), by_point.at(0.5), atol=1e-9)
    with pytest.raises(CorrespondenceError, match="has 6 nodes"):
        vecblend.morph(a, b, pins=[{"a": 9, "b": 0, "contour": 0}])


def test_a_pin_holds_only_for_the_contour_it_lies_on() -> None:
    ring = read_svg(SAMPLES / "ring.svg")
    square = read_svg(SAMPLES / "square-in-square.svg")
    plain = vecblend.morph(ring, square)
    pinned = vecblend.morph(ring, square, pins=[{"a": [220, 120], "b": [square.bounds()[2], 120]}])
    p_contours, q_contours = plain.plan.shapes[0].contours, pinned.plan.shapes[0].contours
    assert [len(c.pins) for c in q_contours] == [1, 0]
    hole = slice(q_contours[1].start, q_contours[1].stop)
    assert np.array_equal(plain.plan.segments_a[slice(p_contours[1].start, p_contours[1].stop)],
                          pinned.plan.segments_a[hole])  # the hole is as it was


def test_pins_file_errors_name_the_file(tmp_path) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text('{"pins": [{"a": [1, 2]}]}')
    with pytest.raises(CorrespondenceError) as e:
        read_pins(bad)
    assert e.value.source == str(bad) and "keys are 'a', 'b'" in str(e.value)


def test_the_report_of_the_readme_example_is_golden() -> None:
    text = str(vecblend.morph(*_heart_star()).report())
    assert text + "\n" == (GOLDEN / "heart-star-report.txt").read_text()


def test_report_on_the_command_line(tmp_path, capsys) -> None:
    out = tmp_path / "mid.svg"
    assert main(["frame", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(out),
                 "--report", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["shapes"][0]["mirror"] == "vertical" and data["shapes"][0]["contours"][0]["kind"] == "matched"
    assert main(["frame", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(out), "--report"]) == 0
    assert capsys.readouterr().out == (GOLDEN / "heart-star-report.txt").read_text()


def test_a_gradient_turning_a_quarter_turns_instead_of_collapsing() -> None:
    def doc(x2: str, y2: str) -> str:
        return ('<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><defs>'
                f'<linearGradient id="g" x2="{x2}" y2="{y2}"><stop offset="0" stop-color="red"/>'
                '<stop offset="1" stop-color="blue"/></linearGradient></defs>'
                '<rect width="100" height="100" fill="url(#g)"/></svg>')

    m = vecblend.morph(vecblend.parse_svg(doc("1", "0")), vecblend.parse_svg(doc("0", "1")))
    g = m.at(0.5).shapes[0].paint.fill
    length = float(np.hypot(g.x2 - g.x1, g.y2 - g.y1))
    assert abs(length - 1.0) < 1e-9  # lerped ends would give 0.707, the colour half flat
    assert abs(np.degrees(np.arctan2(g.y2 - g.y1, g.x2 - g.x1)) - 45) < 1e-9


def test_caps_and_joins_switch_half_way_in_the_animated_svg() -> None:
    a = vecblend.parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><path d="M10 10H90" '
                           'stroke="red" stroke-width="8" stroke-linecap="round" fill="none"/></svg>')
    b = vecblend.parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><path d="M10 50H90" '
                           'stroke="red" stroke-width="8" stroke-linecap="square" stroke-linejoin="bevel" '
                           'fill="none"/></svg>')
    m = vecblend.morph(a, b)
    assert m.at(0.25).shapes[0].paint.stroke_linecap == "round"
    assert m.at(0.75).shapes[0].paint.stroke_linecap == "square"
    from vecblend.render.animation import animated_svg

    text = animated_svg(m, frames=5)
    assert 'attributeName="stroke-linecap"' in text and 'attributeName="stroke-linejoin"' in text
