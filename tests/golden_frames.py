"""The morph cases whose in-between frames are kept as golden files.

``tests/data/golden/morph_frames.pkl`` holds, per case, the frames the morph code gave
before the morph plan (vecblend/morph/) replaced it, so that the redesign is checked to
change no behaviour: ``python tests/golden_frames.py`` rewrites the file from the code
as it is now (do that only for a change of behaviour you mean, and say so in the commit).
"""

from __future__ import annotations

import pickle
import sys
from pathlib import Path
from typing import Any, Callable, Iterator

ROOT = Path(__file__).resolve().parent.parent
SAMPLES = ROOT / "svg_samples"
FONTS = ROOT / "tests" / "data" / "fonts"
GOLDEN = ROOT / "tests" / "data" / "golden" / "morph_frames.pkl"
TIMES = (0.0, 0.2, 0.5, 0.7, 1.0)


def grid(names: list[str], k: int, seed_shift: int = 0):
    """A drawing of k x k copies of samples' first shapes, each its own colour."""
    import vecblend
    from vecblend.model import Color, Drawing, Paint, Shape

    src = [vecblend.read_svg(SAMPLES / f"{n}.svg") for n in names]
    shapes = []
    for r in range(k):
        for c in range(k):
            s = src[(r * k + c + seed_shift) % len(src)].shapes[0]
            cell = 240 / k
            m = (cell / 240, 0.0, 0.0, cell / 240, c * cell, r * cell)
            colour = Color(((r * 7 + c * 3) % 10) / 10, ((r + c) % 5) / 5, 0.5)
            shapes.append(Shape(tuple(ct.transformed(m) for ct in s.contours), Paint(fill=colour), m))
    return Drawing(tuple(shapes), width=240, height=240)


def cases() -> Iterator[tuple[str, Callable[[], Any]]]:
    """(name, a function returning the morph) per case."""
    import vecblend
    from vecblend.interpolate.schedule import TEMPLATE

    read = lambda n: vecblend.read_svg(SAMPLES / f"{n}.svg")  # noqa: E731
    for a, b in (("heart", "star"), ("ring", "square-in-square"), ("badge", "heart"), ("star", "ring"),
                 ("square-in-square", "badge")):
        for method in ("work", "merge"):
            for path in ("linear", "intrinsic"):
                yield f"{a}-{b}-{method}-{path}", (lambda a=a, b=b, method=method, path=path:
                                                    vecblend.morph(read(a), read(b), method=method, path=path))
    yield "heart-star-template", lambda: vecblend.morph(read("heart"), read("star"), schedule=TEMPLATE)
    yield "faces-features", lambda: vecblend.morph(read("face_a"), read("face_b"),
                                                   features=SAMPLES / "faces.features.json")
    yield "grid-uneven", lambda: vecblend.morph(grid(["heart", "star", "ring"], 3), grid(["star", "ring"], 4, 1))
    yield "grid-intrinsic", lambda: vecblend.morph(grid(["heart", "ring"], 3), grid(["ring", "star"], 3),
                                                   path="intrinsic")


def font_cases() -> Iterator[tuple[str, Callable[[], Any]]]:
    """Glyph masters: point-compatible ones blend point for point, others are rebuilt."""
    from vecblend.fonts import glyph_drawing

    for g in ("A", "g", "Q", "ampersand", "at"):
        yield f"glyph-{g}", (lambda g=g: (glyph_drawing(FONTS / "DejaVuSans-subset.ttf", g),
                                          glyph_drawing(FONTS / "DejaVuSans-Bold-subset.ttf", g)))


def snapshot() -> dict[str, Any]:
    """Every case's frames, compatible shapes and (fonts) compatible masters."""
    import vecblend
    from vecblend.fonts import compatible_glyphs
    from vecblend.fonts.masters import compatible_masters

    out: dict[str, Any] = {}
    for name, make in cases():
        m = make()
        out[name] = {"frames": [m.at(t) for t in TIMES], "compatible": m.compatible_shapes()}
    for name, make in font_cases():
        a, b = make()
        m = vecblend.morph(a, b)
        cg = compatible_glyphs(a, b)
        out[name] = {"frames": [m.at(t) for t in TIMES], "compatible": (cg.a.shapes, cg.b.shapes),
                     "masters": compatible_masters([a, b, a])}
    return out


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    GOLDEN.write_bytes(pickle.dumps(snapshot(), protocol=4))
    print(f"wrote {GOLDEN}")
