"""Bad and hostile input: every case raises a VecblendError naming the source, the CLI
prints one line and exits 1, and no output file is left behind or clobbered."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import numpy as np
import pytest

from vecblend import OutputError, SVGError, config, parse_svg, read_svg
from vecblend.cli import main

NS = 'xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'
OK = f'<svg {NS} width="10" height="10"><rect width="5" height="5"/></svg>'

LAUGHS = (
    '<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa">'
    + "".join(f'<!ENTITY {chr(98 + i)} "{("&" + chr(97 + i) + ";") * 10}">' for i in range(8))
    + f']><svg {NS}><desc>&i;</desc></svg>'
)
WIDE = f'<!DOCTYPE svg [<!ENTITY a "{"x" * 10000}">]><svg {NS}><desc>{"&a;" * 200}</desc></svg>'
EXTERNAL = f'<!DOCTYPE svg [<!ENTITY x SYSTEM "file:///etc/passwd">]><svg {NS}><desc>&x;</desc></svg>'
PARAMETER = f'<!DOCTYPE svg [<!ENTITY % p SYSTEM "http://example.com/evil.dtd"> %p;]><svg {NS}/>'

# (name, document, what the message says)
HOSTILE = [
    ("malformed", f"<svg {NS}><rect></svg>", "malformed XML"),
    ("not svg", "<html/>", "not <svg>"),
    ("empty", "", "empty document"),
    ("billion laughs", LAUGHS, "refers to other entities"),
    ("wide entity", WIDE, "entity expansion"),
    ("external entity", EXTERNAL, "external entity"),
    ("parameter entity", PARAMETER, "parameter entities"),
    ("use bomb", f'<svg {NS}><defs><rect id="l0" width="1" height="1"/>'
     + "".join(f'<g id="l{k}">' + f'<use href="#l{k - 1}"/>' * 10 + "</g>" for k in range(1, 10))
     + '</defs><use href="#l9"/></svg>', "once <use> is expanded"),
    ("deep nesting", f"<svg {NS}>" + "<g>" * 300 + "</g>" * 300 + "</svg>", "deeper than"),
    ("huge coordinates", f'<svg {NS}><path d="M0 0L1e308 0" transform="scale(10)"/></svg>', "too large"),
]


@pytest.mark.parametrize("name, doc, message", HOSTILE, ids=[h[0] for h in HOSTILE])
def test_hostile_documents(name: str, doc: str, message: str) -> None:
    with pytest.raises(SVGError) as e:
        parse_svg(doc, source="evil.svg")
    assert message in str(e.value) and str(e.value).startswith("evil.svg: ")


def test_many_elements(monkeypatch) -> None:
    monkeypatch.setattr(config, "MAX_ELEMENTS", 100)
    with pytest.raises(SVGError, match="more than 100 elements"):
        parse_svg(f"<svg {NS}>" + "<rect/>" * 200 + "</svg>")


def test_huge_file(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(config, "MAX_SVG_BYTES", 1000)
    p = tmp_path / "big.svg"
    p.write_text(OK[:-6] + " " * 2000 + "</svg>")
    with pytest.raises(SVGError, match="limit"):
        read_svg(p)


@pytest.mark.parametrize("expanded, message", [(None, "once <use> is expanded"), (10**12, "path segments")])
def test_exponential_use_is_bounded(monkeypatch, expanded, message) -> None:
    # each level uses the previous one twice: 2**30 rects unless bounded; refused from the
    # tree before anything is drawn, and (were that bound lifted) by the segment bound
    monkeypatch.setattr(config, "MAX_SEGMENTS", 10_000)
    if expanded is not None:
        monkeypatch.setattr(config, "MAX_EXPANDED", expanded)
    levels = ['<rect id="l0" width="1" height="1"/>'] + [
        f'<g id="l{i}"><use href="#l{i - 1}"/><use href="#l{i - 1}"/></g>' for i in range(1, 31)
    ]
    with pytest.raises(SVGError, match=message):
        parse_svg(f"<svg {NS}><defs>{''.join(levels)}</defs><use href='#l30'/></svg>")


@pytest.mark.parametrize("d", ["M0 0LNaN 0", "M0 0Linf 5", "M0 0L1e999 0", "M ! @ #", "M0 0 L 1,,2"])
def test_garbage_path_data_is_not_fatal(d: str) -> None:
    # as in browsers: the path renders up to the error; nothing non-finite gets in
    from vecblend import VecblendWarning

    with pytest.warns(VecblendWarning, match="drawn up to there"):
        doc = parse_svg(f'<svg {NS}><path d="{d}"/><rect width="1" height="1"/></svg>')
    assert doc.shapes[-1].bounds() == (0, 0, 1, 1)
    for s in doc.shapes:
        for c in s.contours:
            assert (abs(c.segments) < 1e300).all()


def test_missing_file() -> None:
    with pytest.raises(SVGError, match="nope.svg: no such file"):
        read_svg("nope.svg")


def test_directory(tmp_path: Path) -> None:
    with pytest.raises(SVGError, match="is a directory"):
        read_svg(tmp_path)


def test_no_network_or_file_access(tmp_path: Path) -> None:
    secret = tmp_path / "secret.svg"
    secret.write_text(OK)
    doc = (f'<svg {NS}><style>@import url("{secret}");</style><use href="{secret}#r"/>'
           f'<image href="{secret}"/><rect width="1" height="1" fill="url({secret}#g)"/></svg>')
    d = parse_svg(doc)
    assert len(d.shapes) == 0  # the fill's external reference paints nothing; nothing was read


# --- the CLI --------------------------------------------------------------------------


def run(argv, capsys) -> tuple[int, str]:
    code = main([str(a) for a in argv])
    err = capsys.readouterr().err
    return code, err


@pytest.mark.parametrize("name, doc, message", HOSTILE[:8], ids=[h[0] for h in HOSTILE[:8]])
def test_cli_one_line_and_exit_1(tmp_path: Path, capsys, name: str, doc: str, message: str) -> None:
    src = tmp_path / "in.svg"
    src.write_text(doc)
    out = tmp_path / "out.png"
    code, err = run(["render", src, "-o", out], capsys)
    assert code == 1 and err.count("\n") == 1 and message in err and str(src) in err
    assert not out.exists() and list(tmp_path.iterdir()) == [src]


def test_cli_failed_render_keeps_old_output(tmp_path: Path, capsys) -> None:
    src = tmp_path / "bad.svg"
    src.write_text("<svg")
    out = tmp_path / "out.png"
    out.write_bytes(b"old")
    code, err = run(["render", src, "-o", out], capsys)
    assert code == 1 and out.read_bytes() == b"old"


@pytest.mark.skipif(os.geteuid() == 0, reason="root can write to read-only folders")
def test_unwritable_output_folder(tmp_path: Path, capsys) -> None:  # pragma: no cover - root in CI
    src = tmp_path / "ok.svg"
    src.write_text(OK)
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(stat.S_IRUSR | stat.S_IXUSR)
    code, err = run(["render", src, "-o", ro / "x.png"], capsys)
    assert code == 1 and "cannot write" in err


def test_output_folder_missing_and_output_is_directory(tmp_path: Path, capsys) -> None:
    src = tmp_path / "ok.svg"
    src.write_text(OK)
    code, err = run(["render", src, "-o", tmp_path / "no" / "x.png"], capsys)
    assert code == 1 and "does not exist" in err and err.count("\n") == 1
    code, err = run(["render", src, "-o", tmp_path], capsys)
    assert code == 1 and "is a directory" in err


def test_atomic_write_cleans_up_on_failure(tmp_path: Path, monkeypatch) -> None:
    from vecblend import io as vio

    target = tmp_path / "x.svg"
    target.write_text("old")

    def boom(*a, **k):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(vio.os, "replace", boom)
    with pytest.raises(OutputError, match="No space left"):
        vio.atomic_write(target, b"new")
    assert target.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["x.svg"]


def test_cli_bad_arguments(tmp_path: Path, capsys) -> None:
    src = tmp_path / "ok.svg"
    src.write_text(OK)
    code, err = run(["render", src, "-o", tmp_path / "x.png", "--width", "-3"], capsys)
    assert code == 1 and "width must be a positive integer" in err
    code, err = run(["render", src, "-o", tmp_path / "x.png", "--background", "notacolour"], capsys)
    assert code == 1 and "not a colour" in err
    code, err = run(["render", src, "-o", tmp_path / "x.png", "--width", "100000"], capsys)
    assert code == 1 and "exceeds the limit" in err


CYCLIC = [
    ("self use", f'<svg {NS}><rect width="2" height="2"/><use id="u" href="#u"/></svg>'),
    ("indirect use", f'<svg {NS}><rect width="2" height="2"/><g id="g"><use href="#v"/></g><use id="v" href="#g"/></svg>'),
    ("use of ancestor", f'<svg {NS}><g id="g"><rect width="2" height="2"/><use href="#g"/></g></svg>'),
]


@pytest.mark.parametrize("name, doc", CYCLIC, ids=[c[0] for c in CYCLIC])
def test_cyclic_use_is_skipped_with_a_warning(name: str, doc: str) -> None:
    """As browsers and resvg do: the cyclic reference draws nothing, the rest is drawn."""
    from vecblend import VecblendWarning

    with pytest.warns(VecblendWarning, match=r"^evil.svg: <use> of #\w+ refers back to itself"):
        d = parse_svg(doc, source="evil.svg")
    assert len(d.shapes) >= 1 and d.shapes[0].bounds() == (0.0, 0.0, 2.0, 2.0)


def test_use_of_a_use_is_not_a_cycle() -> None:
    doc = (f'<svg {NS} width="200" height="200"><defs><circle id="dot" r="15"/></defs>'
           '<use id="u1" href="#dot" x="40" y="40"/><use href="#u1" x="50" y="50"/></svg>')
    d = parse_svg(doc)
    centres = sorted(tuple(round(v) for v in np.mean(s.contours[0].segments[:, 0], axis=0)) for s in d.shapes)
    assert centres == [(40, 40), (90, 90)]


def test_cli_warns_in_one_line_and_goes_on(tmp_path, capsys) -> None:
    from vecblend.cli import main

    src = tmp_path / "c.svg"
    src.write_text(CYCLIC[0][1])
    assert main(["render", str(src), "-o", str(tmp_path / "c.png")]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("vecblend: warning: ") and "cyclic use" in err[0]
