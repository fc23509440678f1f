"""Hostile and odd SVG through the whole public API: parse -> render -> morph -> sample ->
write -> parse again. Every outcome is a drawing or a VecblendError, never another
exception, a numpy warning or a hang (hypothesis; the test run is derandomised so that CI
is repeatable).

For a longer campaign: ``python -m tests.test_fuzz 2000`` (random seeds, prints failures).
"""

from __future__ import annotations

import sys
import time
import traceback
import warnings
from pathlib import Path

import pytest

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import vecblend
from vecblend import VecblendError, VecblendWarning

NS = 'xmlns="http://www.w3.org/2000/svg"'
number = st.one_of(
    st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False),
    st.sampled_from([0.0, 1e-300, 1e300, -1e300, 1e308, 5e-324, 1e154, -1e154, 1e38, 3.5e38]),
    st.integers(-1000, 1000).map(float),
)
ARGS = {"M": 2, "L": 2, "H": 1, "V": 1, "C": 6, "S": 4, "Q": 4, "T": 2, "A": 7, "Z": 0}


def _f(v: float) -> str:
    return repr(float(v))


@st.composite
def path_data(draw: st.DrawFn) -> str:
    parts = ["M", _f(draw(number)), _f(draw(number))]
    for _ in range(draw(st.integers(0, 8))):
        c = draw(st.sampled_from(list("MLHVCSQTAZmlhvcsqtaz")))
        parts.append(c)
        for k in range(ARGS[c.upper()]):
            parts.append(draw(st.sampled_from(["0", "1"])) if c.upper() == "A" and k in (3, 4) else _f(draw(number)))
    if draw(st.booleans()):
        parts.append(draw(st.sampled_from(["9O", "1,,2", "!", "1e999", "NaN"])))  # a typo part way
    return " ".join(parts)


@st.composite
def element(draw: st.DrawFn) -> str:
    kind = draw(st.sampled_from(["path", "rect", "circle", "ellipse", "polygon", "use"]))
    fill = draw(st.sampled_from(["red", "none", "#123456", "url(#g)", "url(#missing)"]))
    extra = draw(st.sampled_from(["", ' stroke="blue" stroke-width="3"', ' fill-rule="evenodd"', ' opacity="0.5"',
                                  ' stroke="green" stroke-dasharray="1 2"', ' stroke-width="-1" stroke="red"']))
    m = " ".join(_f(draw(number)) for _ in range(6))
    tr = draw(st.sampled_from(["", f' transform="scale({_f(draw(number))})"', f' transform="rotate({_f(draw(number))})"',
                               f' transform="matrix({m})"']))
    n = lambda: _f(draw(number))  # noqa: E731
    if kind == "path":
        return f'<path d="{draw(path_data())}" fill="{fill}"{extra}{tr}/>'
    if kind == "rect":
        return f'<rect x="{n()}" y="{n()}" width="{n()}" height="{n()}" rx="{n()}" fill="{fill}"{extra}{tr}/>'
    if kind == "circle":
        return f'<circle cx="{n()}" cy="{n()}" r="{n()}" fill="{fill}"{extra}{tr}/>'
    if kind == "ellipse":
        return f'<ellipse cx="{n()}" cy="{n()}" rx="{n()}" ry="{n()}" fill="{fill}"{extra}{tr}/>'
    if kind == "use":
        return f'<use href="#{draw(st.sampled_from(["s0", "s1", "u0", "nothing"]))}" x="{n()}"{tr}/>'
    pts = " ".join(n() for _ in range(2 * draw(st.integers(1, 6))))
    return f'<polygon points="{pts}" fill="{fill}"{extra}{tr}/>'


@st.composite
def document(draw: st.DrawFn) -> str:
    vb = draw(st.sampled_from(["0 0 100 100", "-50 -50 100 100", "0 0 1e-3 1e-3", "0 0 1e6 1e6"]))
    els = draw(st.lists(element(), min_size=0, max_size=4))
    named = "".join(e.replace("<", f'<g id="s{k}"><', 1) + "</g>" for k, e in enumerate(els[:2]))
    return (f'<svg {NS} width="100" height="100" viewBox="{vb}"><defs><linearGradient id="g">'
            '<stop offset="0" stop-color="red"/><stop offset="1" stop-color="blue"/></linearGradient></defs>'
            f'{named}<use id="u0" href="#s0"/>{"".join(els[2:])}</svg>')


def through_the_api(a: str, b: str) -> None:
    """The pipeline; raises anything but VecblendError (numpy warnings as errors)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.simplefilter("ignore", VecblendWarning)
        try:
            da, db = vecblend.parse_svg(a), vecblend.parse_svg(b)
            vecblend.render_png(da, 24)
            m = vecblend.morph(da, db)
            for t in (0.0, 0.3, 1.0):
                mid = m.at(t)
                vecblend.render_array(mid, 24, 24)
                vecblend.parse_svg(vecblend.to_svg(mid))
        except VecblendError:
            pass


@settings(max_examples=60, deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))
@given(document(), document())
def test_odd_documents_through_the_whole_api(a: str, b: str) -> None:
    t0 = time.perf_counter()
    through_the_api(a, b)
    assert time.perf_counter() - t0 < 30, "a document pair took more than 30 s"


if __name__ == "__main__":
    failures: list[tuple[str, str, str]] = []

    @settings(max_examples=int(sys.argv[1]) if len(sys.argv) > 1 else 500, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    @given(document(), document())
    def campaign(a: str, b: str) -> None:
        try:
            through_the_api(a, b)
        except Exception:  # noqa: BLE001 - a campaign lists every failure
            failures.append((a, b, traceback.format_exc()))

    campaign()
    print(f"{len(failures)} failures")
    for a, b, tb in failures[:10]:
        print("----", a, b, tb, sep="\n")


def test_a_rect_too_small_for_any_segment_is_left_out() -> None:
    """Found by the fuzzer: a rounded rect of width 3e-16 and height 1e-300 flattens to no
    segment at all; it draws nothing (as in browsers) instead of failing the document."""
    d = vecblend.parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">'
                           '<rect x="4" y="1" width="3.4298046534476305e-16" height="1e-300" rx="1" fill="red"/>'
                           '<rect x="10" y="10" width="5" height="5"/></svg>')
    assert len(d.shapes) == 1 and d.shapes[0].bounds() == (10, 10, 15, 15)


REGRESSIONS = sorted((Path(__file__).parent / "data" / "fuzz").glob("*.svg"))


@pytest.mark.parametrize("case", REGRESSIONS, ids=[p.stem for p in REGRESSIONS])
def test_every_input_the_fuzzers_ever_failed_on(case: Path) -> None:
    """The inputs kept in tests/data/fuzz/ (the harness's format: one document, or two
    separated by a NUL byte) go through the whole API cleanly, in bounded time. (Twice,
    the faster counted: in a fresh install the first run also compiles the kernels it is
    the first to use, which is not work on the input.)"""
    a, nul, b = case.read_bytes().partition(b"\0")
    partner = (Path(__file__).parent.parent / "svg_samples" / "heart.svg").read_text()
    seconds = []
    for _ in range(2):
        t0 = time.perf_counter()
        through_the_api(a.decode("utf-8", "replace"), b.decode("utf-8", "replace") if nul else partner)
        seconds.append(time.perf_counter() - t0)
        if seconds[-1] < 10:
            break
    assert min(seconds) < 10
