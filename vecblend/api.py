"""File-level operations: what each CLI verb does, callable from Python too."""

from __future__ import annotations

import os
from typing import Any

from .io import atomic_write
from .kernel_cache import kernels_cached
from .model import Color, Drawing, LinearGradient, RadialGradient
from .render.raster import render_png
from .svg.read import read_svg
from .svg.write import fmt

__all__ = [
    "render_file", "describe", "read_svg", "frame_file", "morph_files", "parse_size", "warp_file", "write_picture",
    "kernels_cached", "morph_of_files",
]


def render_file(
    src: str | os.PathLike[str],
    dst: str | os.PathLike[str],
    width: int | None = None,
    height: int | None = None,
    background: str | None = None,
) -> None:
    """Read ``src``, render it and write the PNG to ``dst`` atomically."""
    png = render_png(read_svg(src), width=width, height=height, background=background)
    atomic_write(dst, png)


def _paint_source(src) -> str:
    if src is None:
        return "none"
    if isinstance(src, Color):
        return src.to_hex()
    if isinstance(src, LinearGradient):
        return f"linear-gradient({len(src.stops)} stops)"
    if isinstance(src, RadialGradient):
        return f"radial-gradient({len(src.stops)} stops)"
    return str(src)


def _bounds(b) -> str:
    return "empty" if b is None else "[" + ", ".join(fmt(round(v, 4)) for v in b) + "]"


def describe(d: Drawing) -> str:
    """A human-readable summary: size, viewBox, and per shape its structure and paint."""
    lines = [
        f"size {fmt(d.width)} x {fmt(d.height)}, viewBox {' '.join(fmt(v) for v in d.view_box or ())}",
        f"{len(d.shapes)} shapes, {sum(len(s.contours) for s in d.shapes)} contours, "
        f"{d.segment_count} segments, bounds {_bounds(d.bounds())}",
    ]
    for i, s in enumerate(d.shapes):
        p = s.paint
        closed = sum(c.closed for c in s.contours)
        paint = f"fill {_paint_source(p.fill)}"
        if p.fill is not None and p.fill_opacity != 1:
            paint += f" @{fmt(round(p.fill_opacity, 4))}"
        if p.fill_rule != "nonzero":
            paint += " evenodd"
        if p.stroke is not None:
            paint += f", stroke {_paint_source(p.stroke)} width {fmt(round(p.stroke_width, 4))}"
        if p.opacity != 1:
            paint += f", opacity {fmt(round(p.opacity, 4))}"
        name = f" #{s.id}" if s.id else ""
        lines.append(
            f"  shape {i}{name}: {len(s.contours)} contours ({closed} closed), {s.segment_count} segments, "
            f"bounds {_bounds(s.bounds())}, {paint}"
        )
    return "\n".join(lines)


def parse_size(text: str | None) -> tuple[int | None, int | None] | None:
    """``"512"`` (width; height keeps the aspect ratio) or ``"640x480"``."""
    if text is None:
        return None
    parts = text.lower().split("x")
    try:
        vals = [int(p) for p in parts]
    except ValueError:
        raise ValueError(f"size must be W or WxH in pixels, got {text!r}") from None
    if len(vals) not in (1, 2) or any(v <= 0 for v in vals):
        raise ValueError(f"size must be W or WxH in positive pixels, got {text!r}")
    return (vals[0], vals[1] if len(vals) == 2 else None)


def morph_of_files(a_path, b_path, method: str = "work", path: str = "auto", ease: str | None = None,
                   paint_ease: str | None = None, features=None, warp_ease: str | None = None, pins=None):
    """The morph of two SVG files, with the CLI's timing options (``paint_ease="template"``:
    the course notes' template); a feature file's or pins file's errors name it. ``pins``:
    a pins file (:func:`vecblend.morph.pins.read_pins`) or pins as ``morph`` takes them."""
    from .interpolate.schedule import TEMPLATE, Schedule
    from .morph.sample import morph

    if paint_ease == "template":
        schedule = Schedule(shape=ease or TEMPLATE.shape, paint=TEMPLATE.paint, warp=warp_ease)
    else:
        schedule = Schedule(shape=ease or "linear", paint=paint_ease or ease or "linear", warp=warp_ease)
    kw = {}
    if features is not None:
        kw["features"] = features
    pins_file = None
    if isinstance(pins, (str, os.PathLike)):
        from .morph.pins import read_pins

        pins_file, pins = os.fspath(pins), read_pins(pins)
    a, b = read_svg(a_path), read_svg(b_path)
    from .errors import CorrespondenceError, WarpError

    try:
        return morph(a, b, method=method, path=path, schedule=schedule, pins=pins, **kw)  # type: ignore[arg-type]
    except WarpError as e:
        if features is None:
            raise
        raise e.with_source(os.fspath(features)) from None
    except CorrespondenceError as e:
        if pins_file is None:
            raise
        raise e.with_source(pins_file) from None


PICTURE_FORMATS = (".svg", ".png", ".pdf")


def write_picture(d: Drawing, out, *, size=None, background: str | None = None) -> None:
    """Write a drawing as SVG, PNG (skia raster) or PDF (skia vectors), by the output's
    extension, atomically. ``size`` is ``(width, height)`` in pixels, either may be None."""
    from .errors import OutputError
    from .render.raster import render_pdf
    from .svg.write import to_svg

    ext = os.path.splitext(os.fspath(out))[1].lower()
    if ext not in PICTURE_FORMATS:
        raise OutputError(f"unknown picture format {ext or '(none)'!r}: use {', '.join(PICTURE_FORMATS)}", os.fspath(out))
    w, h = size or (None, None)
    if ext == ".png":
        atomic_write(out, render_png(d, w, h, background=background))
    elif ext == ".pdf":
        atomic_write(out, render_pdf(d, w, h))
    else:
        atomic_write(out, to_svg(d).encode())


def frame_file(a_path, b_path, t: float, out, *, method="work", path="auto", ease=None, paint_ease=None, **kw) -> None:
    """Write the in-between at t as SVG (or PNG, by the output's extension). ``pins`` and
    ``report`` as for :func:`morph_files`."""
    from .svg.write import to_svg

    m = morph_of_files(a_path, b_path, method, path, ease, paint_ease, kw.get("features"), kw.get("warp_ease"),
                       kw.get("pins"))
    if kw.get("report") is not None:
        kw["report"](m.report())
    d = m.at(t)
    if os.fspath(out).lower().endswith(".png"):
        write_picture(d, out, size=kw.get("size"), background=kw.get("background"))
    else:
        atomic_write(out, to_svg(d).encode())


def morph_files(a_path, b_path, out, *, method="work", path="auto", ease=None, paint_ease=None, frames=30,
                size=None, fps=30.0, loop=True, pingpong=False, background=None, frame_format="svg",
                progress=False, features=None, warp_ease=None, threads=None, pins=None, report=None) -> str:
    """Morph two SVG files and write the animation; returns the kind of output written.
    ``threads``: how many threads compress frames (default: one a core; 0: none, each frame
    compressed after it is rendered). ``pins``: see
    :func:`morph_of_files`; ``report``: called with the morph's
    :class:`~vecblend.morph.report.MorphReport` once it is planned. (On a Dask cluster:
    :func:`vecblend.batch.frames.morph_files_on`.)"""
    from .progress import Progress
    from .render.animation import output_kind, write_animation

    output_kind(os.fspath(out))  # refuse an unknown extension before any work
    with Progress(1, progress) as bar:  # one bar: planning, then each frame, then the end
        bar.stage("planning")
        m = morph_of_files(a_path, b_path, method, path, ease, paint_ease, features, warp_ease, pins)
        if report is not None:
            report(m.report())
        bar.advance()
        return write_animation(m, os.fspath(out), frames=frames, size=size, fps=fps, loop=loop, pingpong=pingpong,
                               background=background, frame_format=frame_format, progress=bar, threads=threads)


def _lattice(path, d: Drawing):
    """A free-form deformation from a lattice file: ``{"rows": R, "cols": C, "box": [x, y,
    w, h] (default: the drawing's bounds), "points": [[x, y], ...] or "offsets": [[dx, dy],
    ...]}``, R x C entries row by row (rows along y)."""
    import numpy as np

    from .config import MAX_JSON_BYTES
    from .errors import WarpError
    from .io import read_json
    from .warp import FreeFormDeformation

    src = os.fspath(path)
    doc: Any = read_json(src, MAX_JSON_BYTES, WarpError, "a lattice file")
    try:
        rows, cols = int(doc["rows"]), int(doc["cols"])
        b = d.bounds() or (0.0, 0.0, 1.0, 1.0)
        box = tuple(float(v) for v in doc.get("box", (b[0], b[1], b[2] - b[0], b[3] - b[1])))
        base = FreeFormDeformation.lattice(box, rows, cols)  # type: ignore[arg-type]
        if "points" in doc:
            pts = np.asarray(doc["points"], dtype=np.float64).reshape(rows, cols, 2)
        else:
            pts = base + np.asarray(doc["offsets"], dtype=np.float64).reshape(rows, cols, 2)
        return FreeFormDeformation(box, pts)  # type: ignore[arg-type]
    except WarpError as e:
        raise e.with_source(src) from None
    except (KeyError, TypeError, ValueError, AttributeError) as e:
        raise WarpError(f'a lattice file needs "rows", "cols" and R x C "points" or "offsets" ({e})', src) from None


def warp_file(src, dst, *, features=None, taper=None, twist=None, bend=None, lattice=None, tolerance=None,
              scale_strokes=False, size=None, background=None) -> None:
    """Read ``src``, warp it by exactly one of the options, write ``dst`` (SVG, PNG or PDF)."""
    from .warp import Bend, Taper, Twist, read_features, warp_drawing

    chosen = [k for k, v in dict(features=features, taper=taper, twist=twist, bend=bend, lattice=lattice).items()
              if v is not None]
    if len(chosen) != 1:
        raise ValueError(f"give exactly one warp (features, taper, twist, bend or lattice), got {chosen or 'none'}")
    d = read_svg(src)
    b = d.bounds() or (0.0, 0.0, 1.0, 1.0)
    centre, extent = ((b[0] + b[2]) / 2, (b[1] + b[3]) / 2), (max(b[2] - b[0], 1e-9), max(b[3] - b[1], 1e-9))
    if features is not None:
        w = read_features(features).warp(0, 1.0)
    elif lattice is not None:
        w = _lattice(lattice, d)
    else:
        kind, amount = {"taper": (Taper, taper), "twist": (Twist, twist), "bend": (Bend, bend)}[chosen[0]]
        w = kind(amount, centre, extent)
    from .errors import WarpError

    try:
        out = warp_drawing(d, w, tolerance=tolerance, scale_strokes=scale_strokes)
    except WarpError as e:
        raise e.with_source(os.fspath(src)) from None
    write_picture(out, dst, size=size, background=background)
