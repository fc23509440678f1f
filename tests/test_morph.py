"""Morphing whole drawings: invariants, holes, unequal contour counts, strokes, paint,
vertex paths, timing, golden frames and every output form of the CLI."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest
from PIL import Image

from vecblend import Color, LinearGradient, Schedule, morph, parse_svg, read_svg, render_array
from vecblend.cli import main
from vecblend.interpolate.paint import blend_color
from vecblend.interpolate.schedule import easing
from vecblend.testing import assert_images_similar

from .conftest import DATA, SAMPLES

NS = 'xmlns="http://www.w3.org/2000/svg"'
GOLDEN = DATA / "golden"
REGENERATE = os.environ.get("VECBLEND_REGENERATE") == "1"
METHODS = ["work", "merge"]
PATHS = ["linear", "intrinsic"]


def doc(body: str, size: int = 100) -> str:
    return f'<svg {NS} viewBox="0 0 {size} {size}">{body}</svg>'


def coverage(d, px: int = 128) -> np.ndarray:
    return render_array(d, px, px)[..., 3] > 127


def iou(a: np.ndarray, b: np.ndarray) -> float:
    u = (a | b).sum()
    return 1.0 if u == 0 else float((a & b).sum() / u)


def sample(name: str):
    return read_svg(SAMPLES / f"{name}.svg")


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("path", PATHS)
def test_endpoints_are_the_inputs(method: str, path: str) -> None:
    a, b = sample("heart"), sample("star")
    m = morph(a, b, method=method, path=path)
    assert m.at(0) is a and m.at(1) is b
    # and the compatible outlines themselves reproduce the inputs as pictures
    near0, near1 = m.at(1e-9), m.at(1 - 1e-9)
    assert iou(coverage(near0), coverage(a)) > 0.995
    assert iou(coverage(near1), coverage(b)) > 0.995


@pytest.mark.parametrize("method", METHODS)
def test_swapping_reverses_the_morph(method: str) -> None:
    a, b = sample("heart"), sample("ring")
    fwd, back = morph(a, b, method=method), morph(b, a, method=method)
    for t in (0.25, 0.5, 0.75):
        assert iou(coverage(fwd.at(t)), coverage(back.at(1 - t))) > 0.97


def test_in_betweens_lie_between() -> None:
    a, b = sample("heart"), sample("star")
    m = morph(a, b)
    ca, cb = coverage(a), coverage(b)
    for t in (0.2, 0.5, 0.8):
        c = coverage(m.at(t))
        # closer to A early, closer to B late
        da, db = (c ^ ca).sum(), (c ^ cb).sum()
        assert (da < db) == (t < 0.5) or t == 0.5


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("path", PATHS)
def test_a_ring_stays_a_ring(method: str, path: str) -> None:
    ring_a = doc('<path fill-rule="evenodd" d="M10 50a40 40 0 1 0 80 0a40 40 0 1 0-80 0zM35 50a15 15 0 1 0 30 0a15 15 0 1 0-30 0z"/>')
    ring_b = doc('<path d="M10 10H90V90H10Z M30 30V70H70V30Z"/>')  # nonzero, hole wound the other way
    m = morph(parse_svg(ring_a), parse_svg(ring_b), method=method, path=path)
    for t in np.linspace(0, 1, 9):
        cov = coverage(m.at(float(t)), 100)
        assert not cov[50, 50], f"the hole filled in at t={t}"
        assert cov[50, 12] or cov[50, 14], f"the outline vanished at t={t}"


def test_holes_pair_with_holes() -> None:
    a = parse_svg(doc('<path fill-rule="evenodd" d="M0 0H100V100H0Z M20 20H40V40H20Z"/>'))
    b = parse_svg(doc('<path fill-rule="evenodd" d="M60 60H80V80H60Z M0 0H100V100H0Z"/>'))  # hole first
    kinds = [c.kind for c in morph(a, b).report().shapes[0].contours]
    assert kinds == ["matched", "matched"]
    mid = coverage(morph(a, b).at(0.5), 100)
    assert not mid[50, 50] and mid[5, 5]  # the hole moved half way, the outline stayed


@pytest.mark.parametrize("counts", [(1, 3), (3, 1)])
def test_unequal_contour_counts(counts: tuple[int, int]) -> None:
    one = '<path d="M10 10H90V90H10Z"/>'
    three = '<path d="M5 5H30V30H5Z M40 40H60V60H40Z M70 70H95V95H70Z"/>'
    a = parse_svg(doc(one if counts[0] == 1 else three))
    b = parse_svg(doc(three if counts[1] == 3 else one))
    m = morph(a, b)
    kinds = sorted(c.kind for c in m.report().shapes[0].contours)
    assert kinds == (["grows", "grows", "matched"] if counts == (1, 3) else ["matched", "shrinks", "shrinks"])
    for t in (0.25, 0.5, 0.75):
        assert coverage(m.at(t)).sum() > 0.3 * min(coverage(a).sum(), coverage(b).sum())
    assert len(m.at(0.5).shapes[0].contours) == 3


def test_shape_counts_and_fading() -> None:
    a = parse_svg(doc('<rect x="10" y="10" width="30" height="30" fill="red"/>'))
    b = parse_svg(doc('<rect x="10" y="10" width="30" height="30" fill="red"/><circle cx="75" cy="75" r="15" fill="blue"/>'))
    m = morph(a, b)
    rep = m.report().shapes
    assert [s.fade for s in rep] == [None, "in"]
    ops = [s.paint.opacity for s in m.at(0.5).shapes]
    assert ops[0] == 1 and 0 < ops[1] < 1


def test_explicit_pairing() -> None:
    a = parse_svg(doc('<rect width="10" height="10"/><rect x="80" y="80" width="10" height="10"/>'))
    b = parse_svg(doc('<rect width="10" height="10"/><rect x="80" y="80" width="10" height="10"/>'))
    crossed = morph(a, b, pairing=[(0, 1), (1, 0)])
    mid = crossed.at(0.5)
    assert all(abs(s.bounds()[0] - 40) < 1 for s in mid.shapes)  # both met in the middle
    with pytest.raises(ValueError, match="does not exist"):
        morph(a, b, pairing=[(5, 0)])


def test_open_paths_and_strokes() -> None:
    a = parse_svg(doc('<path d="M10 50L50 10L90 50" fill="none" stroke="black" stroke-width="4"/>'))
    b = parse_svg(doc('<path d="M90 50Q50 90 10 50" fill="none" stroke="red" stroke-width="8" stroke-dasharray="5 5"/>'))
    m = morph(a, b)
    mid = m.at(0.5)
    (s,) = mid.shapes
    assert not s.contours[0].closed and s.paint.fill is None
    assert s.paint.stroke_width == pytest.approx(6) and len(s.paint.stroke_dasharray) == 2
    # the open contour was matched end to end in the better direction (b runs backwards)
    seg = s.contours[0].segments
    assert abs(seg[0, 0, 0] - 10) < 1e-6 and abs(seg[-1, 3, 0] - 90) < 1e-6


def test_gradients_and_colours() -> None:
    a = parse_svg(doc('<linearGradient id="g"><stop stop-color="red"/><stop offset="1" stop-color="blue"/></linearGradient>'
                      '<rect width="50" height="50" fill="url(#g)"/>'))
    b = parse_svg(doc('<rect width="50" height="50" fill="#00ff00"/>'))
    fill = morph(a, b).at(0.5).shapes[0].paint.fill
    assert isinstance(fill, LinearGradient) and len(fill.stops) == 2
    # CSS color-mix(in oklab, red, blue) is rgb(140 83 162), lighter than sRGB's (128 0 128)
    c = blend_color(Color(1, 0, 0), Color(0, 0, 1), 0.5)
    assert c.to_rgba8()[:3] == (140, 83, 162)
    # none -> colour goes through alpha
    n = morph(parse_svg(doc('<rect width="50" height="50" fill="none" stroke="black"/>')),
              parse_svg(doc('<rect width="50" height="50" fill="red" stroke="black"/>'))).at(0.5)
    assert n.shapes[0].paint.fill.to_hex() == "#ff0000" and n.shapes[0].paint.fill_opacity == pytest.approx(0.5)


def test_rotated_square_keeps_its_size_under_intrinsic() -> None:
    sq = parse_svg(doc('<path d="M30 30H70V70H30Z"/>'))
    rot = parse_svg(doc('<path d="M30 30H70V70H30Z" transform="rotate(45 50 50)"/>'))
    area = lambda d: coverage(d, 200).sum()  # noqa: E731
    a0 = area(sq)
    lin = morph(sq, rot, path="linear", alignment="match").at(0.5)
    intr = morph(sq, rot, path="intrinsic", alignment="match").at(0.5)
    assert area(intr) == pytest.approx(a0, rel=0.02)
    assert area(lin) < 0.95 * a0  # straight lines cut the corners
    # by default the turn found by the alignment is blended as a turn, whatever the path
    turned = morph(sq, rot, path="linear").at(0.5)
    assert area(turned) == pytest.approx(a0, rel=0.02)


def test_schedules() -> None:
    a = parse_svg(doc('<rect width="10" height="10" fill="red"/>'))
    b = parse_svg(doc('<rect x="90" width="10" height="10" fill="blue"/>'))
    m = morph(a, b, schedule=Schedule(shape="linear", paint="steps(2)"))
    s = m.at(0.25).shapes[0]
    assert s.bounds()[0] == pytest.approx(22.5) and s.paint.fill.to_hex() == "#ff0000"
    ease = morph(a, b, schedule=Schedule(shape="ease-in")).at(0.25).shapes[0]
    assert ease.bounds()[0] < 22.5
    assert easing("cubic-bezier(0, 0, 1, 1)")(0.3) == pytest.approx(0.3, abs=1e-6)
    with pytest.raises(ValueError, match="not a valid easing"):
        easing("wobble")


def test_bad_arguments() -> None:
    a = sample("heart")
    with pytest.raises(ValueError, match="not a valid vertex path"):
        morph(a, a, path="spline")
    with pytest.raises(ValueError, match="t must be in"):
        morph(a, a).at(1.5)
    with pytest.raises(TypeError):
        morph("heart.svg", a)


def test_golden_middle_frame() -> None:
    m = morph(sample("heart"), sample("star"))
    png = render_array(m.at(0.5), 128, 128)
    golden = GOLDEN / "heart-star-0.5.png"
    if REGENERATE:
        Image.fromarray(png, "RGBA").save(golden)
    if not golden.exists():
        pytest.fail(f"{golden} is missing: run with VECBLEND_REGENERATE=1 to write it")
    with Image.open(golden) as im:
        assert_images_similar(png, np.array(im.convert("RGBA")), threshold=16, max_fraction=0.003)


# --- the CLI --------------------------------------------------------------------------------


@pytest.mark.parametrize("name, check", [
    ("out.gif", lambda im: im.format == "GIF" and im.n_frames == 8),
    ("out.png", lambda im: im.format == "PNG" and getattr(im, "n_frames", 1) == 8),
    ("out.webp", lambda im: im.format == "WEBP" and im.n_frames == 8),
])
def test_cli_raster_animations(tmp_path, name: str, check) -> None:
    out = tmp_path / name
    assert main(["morph", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(out), "--frames", "8",
                 "--size", "64"]) == 0
    with Image.open(out) as im:
        assert check(im) and im.size == (64, 64)


def test_cli_pingpong_frames_folder(tmp_path) -> None:
    out = tmp_path / "frames"
    assert main(["morph", str(SAMPLES / "ring.svg"), str(SAMPLES / "square-in-square.svg"), "-o", str(out),
                 "--frames", "5", "--pingpong", "--format", "png", "--size", "32"]) == 0
    files = sorted(p.name for p in out.iterdir())
    assert files == [f"frame_{k:03d}.png" for k in range(8)]
    svgs = tmp_path / "svgs"
    assert main(["morph", str(SAMPLES / "ring.svg"), str(SAMPLES / "heart.svg"), "-o", str(svgs), "--frames", "3"]) == 0
    first = parse_svg((svgs / "frame_000.svg").read_bytes())
    assert len(first.shapes) == len(read_svg(SAMPLES / "ring.svg").shapes)


def test_cli_animated_svg_and_html(tmp_path) -> None:
    svg = tmp_path / "m.svg"
    assert main(["morph", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(svg), "--frames", "6"]) == 0
    text = svg.read_text()
    assert text.count('attributeName="d"') == 1 and 'repeatCount="indefinite"' in text
    d_values = text.split('attributeName="d" values="')[1].split('"')[0].split(";")
    assert len(d_values) == 6
    # every frame has the same commands, as SMIL needs to interpolate them
    commands = {"".join(ch for ch in v if ch.isalpha()) for v in d_values}
    assert len(commands) == 1
    html = tmp_path / "m.html"
    assert main(["morph", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(html), "--frames", "4"]) == 0
    page = html.read_text()
    assert 'type="range"' in page and len(json.loads(page.split("const frames = ")[1].split(";\n")[0])) == 4


def test_cli_frame(tmp_path, capsys) -> None:
    out = tmp_path / "mid.svg"
    assert main(["frame", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "--t", "0.25", "-o", str(out),
                 "--method", "merge", "--path", "intrinsic", "--ease", "ease-in-out"]) == 0
    assert len(parse_svg(out.read_bytes()).shapes) == 1
    png = tmp_path / "mid.png"
    assert main(["frame", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(png), "--size", "40x20"]) == 0
    with Image.open(png) as im:
        assert im.size == (40, 20)


def test_cli_errors(tmp_path, capsys) -> None:
    out = tmp_path / "x.gif"
    assert main(["morph", str(SAMPLES / "heart.svg"), str(tmp_path / "none.svg"), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert "none.svg: no such file" in err and err.count("\n") == 1 and not out.exists()
    assert main(["morph", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(tmp_path / "x.doc")]) == 1
    assert "unknown output type '.doc'" in capsys.readouterr().err
    assert main(["morph", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(out), "--frames", "1"]) == 1
    assert "at least 2" in capsys.readouterr().err
    assert main(["frame", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(out), "--t", "2"]) == 1
    assert "t must be in" in capsys.readouterr().err
    assert main(["morph", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(out), "--ease", "wobble"]) == 1
    assert "not a valid easing" in capsys.readouterr().err


@pytest.mark.parametrize("ext", [".mp4", ".webm"])
def test_cli_video(tmp_path, ext: str) -> None:
    ffmpeg = pytest.importorskip("imageio_ffmpeg", reason="video output needs imageio-ffmpeg (pip install '.[video]')")
    out = tmp_path / f"m{ext}"
    assert main(["morph", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "-o", str(out), "--frames", "12",
                 "--size", "63", "--fps", "12"]) == 0
    frames, seconds = ffmpeg.count_frames_and_secs(str(out))
    assert frames == 12 and abs(seconds - 1.0) < 0.2


def test_contour_pairing_override() -> None:
    """The caller can pair contours inside a shape pair; unnamed contours shrink or grow."""
    two = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 50"><path d="M5 5h30v30h-30z M60 5h30v30h-30z"/></svg>'
    a = parse_svg(two)
    b = parse_svg(two)
    auto = [c.pair for t in morph(a, b).plan.shapes for c in t.contours]
    assert sorted(auto) == [(0, 0), (1, 1)]
    swapped = morph(a, b, contour_pairing={(0, 0): [(0, 1), (1, 0)]})
    assert sorted(c.pair for t in swapped.plan.shapes for c in t.contours) == [(0, 1), (1, 0)]
    mid = swapped.at(0.5).shapes[0].contours
    assert all(abs(c.bounds()[0] - 32.5) < 1e-9 for c in mid)  # both squares meet in the middle
    partial = morph(a, b, contour_pairing={(0, 0): [(0, 0), (1, None)]})
    kinds = sorted((c.kind, c.pair) for t in partial.plan.shapes for c in t.contours)
    assert kinds == [("grows", (None, 1)), ("matched", (0, 0)), ("shrinks", (1, None))]
    with pytest.raises(ValueError, match="not paired"):
        morph(a, b, contour_pairing={(0, 1): [(0, 0)]})
    with pytest.raises(ValueError, match="has 2 contours"):
        morph(a, b, contour_pairing={(0, 0): [(0, 5)]})
    with pytest.raises(ValueError, match="twice"):
        morph(a, b, contour_pairing={(0, 0): [(0, 0), (1, 0)]})


def test_report_gives_the_correspondence_cost() -> None:
    heart, star = read_svg(SAMPLES / "heart.svg"), read_svg(SAMPLES / "star.svg")
    rep = morph(heart, star).report()
    costs = [c.work for s in rep.shapes for c in s.contours]
    assert costs and all(c > 0 for c in costs) and rep.shapes[0].contours[0].method == "work"
    same = morph(heart, heart).report()
    assert [c.work for s in same.shapes for c in s.contours] == [0.0]  # compatible already: nothing to pay
    assert same.shapes[0].contours[0].method == "as drawn"
