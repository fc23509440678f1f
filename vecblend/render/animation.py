"""Writing a morph out: frame folders, GIF, APNG, WebP, MP4/WebM, animated SVG, HTML.

Raster animations are streamed: each frame is sampled, rendered and compressed, then
dropped. GIF, APNG and WebP go into their containers frame by frame
(:mod:`vecblend.render.containers`, compressing with Pillow), MP4 and WebM through
imageio-ffmpeg's bundled ffmpeg (optional, ``pip install vecblend[video]``). Every output
is written to a temporary name beside the target and renamed at the end, so a failed run
leaves no half-written file; a frame folder is filled in a temporary folder and renamed
likewise.

The animated SVG uses SMIL: per shape one ``<path>`` whose ``d`` is animated through the
sampled compatible outlines (same commands in every frame, as SMIL requires), and whose
fill, stroke, widths and opacity are animated alongside. It plays in any browser.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from typing import Any, BinaryIO, Iterable, Iterator

import numpy as np

from ..errors import OutputError
from ..interpolate.paint import stop_color
from ..io import atomic_output, atomic_write
from ..model import IDENTITY, Color, Drawing, LinearGradient, RadialGradient
from ..progress import Progress
from ..svg.write import Defs, fmt, to_svg
from .containers import ApngWriter, GifWriter, WebpWriter, write_frames
from .raster import render_array

__all__ = ["FORMATS", "output_kind", "write_animation", "animated_svg", "html_page", "frame_times", "raster_writer",
           "COMPRESSORS", "default_background"]

FORMATS = {
    ".gif": "gif",
    ".png": "apng",
    ".apng": "apng",
    ".webp": "webp",
    ".mp4": "video",
    ".webm": "video",
    ".svg": "svg",
    ".html": "html",
    ".htm": "html",
}


def output_kind(path: str) -> str:
    """What to write for an output path: a folder (no known extension) or a file format."""
    ext = os.path.splitext(path)[1].lower()
    if ext in FORMATS:
        return FORMATS[ext]
    if ext:
        raise OutputError(f"unknown output type {ext!r}; use a folder or one of {', '.join(sorted(FORMATS))}", path)
    return "folder"


def frame_times(frames: int, pingpong: bool) -> list[float]:
    """The t of every frame written, in order (forwards, then back without repeating the ends)."""
    ts = [k / (frames - 1) for k in range(frames)]
    return ts + ts[-2:0:-1] if pingpong and frames > 2 else ts


def _drawings(morph, ts: list[float]) -> Iterator[Drawing]:
    return (morph.at(t) for t in ts)


def write_animation(
    morph,
    path: str,
    *,
    frames: int = 30,
    size: tuple[int | None, int | None] | None = None,
    fps: float = 30.0,
    loop: bool = True,
    pingpong: bool = False,
    background: str | None = None,
    frame_format: str = "svg",
    progress: bool | Progress = False,
    threads: int | None = None,
) -> str:
    """Write a morph to ``path``; the output type comes from its extension (no extension:
    a folder of numbered frames, SVG or PNG). Returns the kind written.

    Frames are sampled, rendered and encoded one at a time, so memory does not grow with
    their number. ``progress``: show a bar (or advance the caller's
    :class:`~vecblend.progress.Progress`, one step a frame and one to finish). ``threads``
    compress frames while the next are rendered (default: one a core; 0: each frame
    compressed in this thread after it is rendered)."""
    if frames < 2:
        raise ValueError(f"frames must be at least 2, got {frames}")
    if fps <= 0:
        raise ValueError(f"fps must be positive, got {fps}")
    kind = output_kind(path)
    ts = frame_times(frames, pingpong)
    bar = progress if isinstance(progress, Progress) else Progress(0, bool(progress))
    try:
        if kind in ("svg", "html"):
            bar.stage("writing", 1)
            text = (animated_svg(morph, frames=frames, fps=fps, loop=loop, pingpong=pingpong) if kind == "svg"
                    else html_page(morph, frames=frames, fps=fps, pingpong=pingpong))
            atomic_write(path, text.encode())
            bar.advance()
            return kind
        if kind == "folder":
            bar.stage("writing frames", len(ts) + 1)
            _write_folder(path, _drawings(morph, ts), len(ts), frame_format, size, background, bar)
            return kind
        bg = default_background(kind, background)
        bar.stage("rendering", len(ts) + 1)
        rasters = (render_array(d, *(size or (None, None)), background=bg) for d in _drawings(morph, ts))
        with atomic_output(path) as f:
            writer = raster_writer(kind, f, len(ts), fps, loop, path)
            if kind == "video":
                for a in rasters:
                    writer.add(a)
                    bar.advance()
            else:
                write_frames(writer, rasters, workers=threads if threads is not None else os.cpu_count() or 1,
                             done=bar.advance)
            bar.stage("encoding")
            writer.close()
            bar.advance()
        return kind
    finally:
        if bar is not progress:
            bar.close()


def default_background(kind: str, background: str | None) -> str | None:
    """``background``, or white for the kinds without alpha (GIF, video)."""
    return "white" if background is None and kind in ("gif", "video") else background


#: the raster animation kinds whose frames compress on their own (in any thread or process)
COMPRESSORS = {"gif": GifWriter.compress, "apng": ApngWriter.compress, "webp": WebpWriter.compress}


def raster_writer(kind: str, f: BinaryIO, count: int, fps: float, loop: bool, path: str) -> Any:
    """The writer of a raster animation of ``count`` frames onto ``f``: ``add`` a frame (or
    ``put`` one :data:`COMPRESSORS` made), then ``close``."""
    delay = round(1000 / fps)
    if kind == "video":
        return _VideoWriter(f, fps, os.path.splitext(path)[1].lower(), path)
    if kind == "gif":
        return GifWriter(f, delay, loop)
    if kind == "apng":
        return ApngWriter(f, count, delay, loop)
    return WebpWriter(f, delay, loop)


def _write_folder(path: str, drawings: Iterable[Drawing], count: int, frame_format: str, size, background,
                  bar: Progress) -> None:
    if frame_format not in ("svg", "png"):
        raise ValueError(f"{frame_format!r} is not a valid frame format, must be one of 'svg', 'png'")
    path = os.path.abspath(path)
    parent = os.path.dirname(path)
    if not os.path.isdir(parent):
        raise OutputError(f"folder {parent} does not exist", path)
    if os.path.exists(path) and not os.path.isdir(path):
        raise OutputError("exists and is not a folder", path)
    try:
        tmp = tempfile.mkdtemp(prefix=".vecblend-", dir=parent)
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o777 & ~mask)
    except OSError as e:
        raise OutputError(f"cannot write: {e.strerror or e}", path) from None
    try:
        digits = max(3, len(str(count - 1)))
        for k, d in enumerate(drawings):
            name = os.path.join(tmp, f"frame_{k:0{digits}d}.{frame_format}")
            if frame_format == "svg":
                data = to_svg(d).encode()
            else:
                from .raster import render_png

                w, h = size or (None, None)
                data = render_png(d, w, h, background=background)
            with open(name, "wb") as f:
                f.write(data)
            bar.advance()
        if os.path.isdir(path):
            # replace old frames only once the new set is complete
            old = path + ".old-vecblend"
            os.replace(path, old)
            os.replace(tmp, path)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, path)
        bar.advance()
    except OSError as e:
        shutil.rmtree(tmp, ignore_errors=True)
        raise OutputError(f"cannot write: {e.strerror or e}", path) from None
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


class _VideoWriter:
    """MP4 or WebM through imageio-ffmpeg's ffmpeg, fed one frame at a time; the file is
    copied onto ``f`` when ffmpeg is done."""

    def __init__(self, f: BinaryIO, fps: float, ext: str, path: str) -> None:
        try:
            import imageio_ffmpeg
        except ImportError:
            raise OutputError("video output needs imageio-ffmpeg (pip install 'vecblend[video]')", path) from None
        self.f, self.fps, self.ext, self.module = f, fps, ext, imageio_ffmpeg
        self.dir = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.dir.name, "out" + ext)
        self.writer: Any = None

    def add(self, a: np.ndarray) -> None:
        h, w = a.shape[:2]
        W, H = w + (w % 2), h + (h % 2)  # yuv420p needs even sides
        if self.writer is None:
            codec = "libx264" if self.ext == ".mp4" else "libvpx-vp9"
            self.writer = self.module.write_frames(self.out, (W, H), fps=self.fps, codec=codec, pix_fmt_out="yuv420p",
                                                   macro_block_size=1, ffmpeg_log_level="error")
            self.writer.send(None)
        rgb = np.full((H, W, 3), 255, dtype=np.uint8)
        al = a[..., 3:4].astype(np.float32) / 255
        rgb[:h, :w] = (a[..., :3] * al + 255 * (1 - al)).astype(np.uint8)
        self.writer.send(rgb.tobytes())

    def close(self) -> None:
        try:
            if self.writer is not None:
                self.writer.close()
                with open(self.out, "rb") as src:
                    shutil.copyfileobj(src, self.f)
        finally:
            self.dir.cleanup()


# --- animated SVG and HTML -------------------------------------------------------------------


def _d_all_cubic(contours: Iterable[tuple[np.ndarray, bool]]) -> str:
    """Path data with the same commands in every frame: M, then C for every segment, Z
    (``contours``: each one's segments and whether it is closed)."""
    out = []
    for s, closed in contours:
        out.append(f"M{fmt(s[0, 0, 0])} {fmt(s[0, 0, 1])}")
        out.append("C" + " ".join(fmt(round(v, 4)) for v in s[:, 1:].reshape(-1)))
        if closed:
            out.append("Z")
    return "".join(out)


def _fill_gaps(values: list) -> list:
    """``None`` entries replaced by the nearest earlier value (or, at the start, later one)."""
    out = list(values)
    for k in range(1, len(out)):
        if out[k] is None:
            out[k] = out[k - 1]
    for k in range(len(out) - 2, -1, -1):
        if out[k] is None:
            out[k] = out[k + 1]
    return out


def _colour(src) -> str | None:
    if src is None:
        return "none"
    if isinstance(src, Color):
        return src.to_hex()
    return None  # a gradient


_GEOMETRY = {LinearGradient: ("x1", "y1", "x2", "y2"), RadialGradient: ("cx", "cy", "r", "fx", "fy", "fr")}


def _animated_gradient(sources: list, gid: str, key_times: str, dur: float, rep: str) -> str | None:
    """One gradient element for a paint that is a gradient in some frames (a colour in the
    others: a gradient of that one colour): its stops at every offset any frame uses, their
    colours and the gradient's geometry animated frame by frame. ``None`` when the frames
    hold gradients of different kinds (linear and radial, or different units), which no
    one element can be."""
    grads = [g for g in sources if isinstance(g, (LinearGradient, RadialGradient))]
    kinds = {(type(g), g.units) for g in grads}
    if len(kinds) != 1:
        return None
    (kind, units), = kinds
    # a colour frame takes the geometry of the nearest gradient frame
    shaped = _fill_gaps([g if isinstance(g, (LinearGradient, RadialGradient)) else None for g in sources])
    offsets = sorted({s.offset for g in grads for s in g.stops})
    colours = [[src if isinstance(src, Color) else stop_color(src.stops, x) for x in offsets] for src in sources]

    def anim(attr: str, values: list[str]) -> str:
        if len(set(values)) == 1:
            return ""
        return f'<animate attributeName="{attr}" values="{";".join(values)}" keyTimes="{key_times}" dur="{fmt(dur)}s" {rep}/>'

    first = shaped[0]
    attrs = [f'id="{gid}"']
    if units != "objectBoundingBox":
        attrs.append('gradientUnits="userSpaceOnUse"')
    if first.transform != IDENTITY:  # SMIL cannot animate a matrix: the first frame's
        attrs.append(f'gradientTransform="matrix({" ".join(fmt(v) for v in first.transform)})"')
    if first.spread != "pad":
        attrs.append(f'spreadMethod="{first.spread}"')
    moves = []
    for name in _GEOMETRY[kind]:
        vals = [fmt(round(getattr(g, name), 6)) for g in shaped]
        attrs.append(f'{name}="{vals[0]}"')
        moves.append(anim(name, vals))
    stops = []
    for j, x in enumerate(offsets):
        cs = [row[j] for row in colours]
        hexes = [c.to_hex() for c in cs]
        alphas = [fmt(round(c.a, 4)) for c in cs]
        stops.append(f'<stop offset="{fmt(x)}" stop-color="{hexes[0]}" stop-opacity="{alphas[0]}">'
                     f'{anim("stop-color", hexes)}{anim("stop-opacity", alphas)}</stop>')
    tag = "linearGradient" if kind is LinearGradient else "radialGradient"
    return f"<{tag} {' '.join(attrs)}>{''.join(moves)}{''.join(stops)}</{tag}>"


def animated_svg(morph, *, frames: int = 30, fps: float = 30.0, loop: bool = True, pingpong: bool = False) -> str:
    """One self-contained SVG that plays the morph with SMIL ``<animate>``."""
    seq = frame_times(frames, pingpong)
    dur = len(seq) / fps
    key_times = ";".join(fmt(round(k / (len(seq) - 1), 6)) for k in range(len(seq)))
    rep = 'repeatCount="indefinite"' if loop else 'fill="freeze"'
    first = morph.canvas_at(0.0)
    vbs = [morph.canvas_at(t)["view_box"] for t in seq]
    defs = Defs()
    body = []
    plan = morph.plan
    off = plan.contour_offsets
    samples = [morph.sample(t) for t in seq]
    for k, shape in enumerate(plan.shapes):
        rows = [(int(off[c]), int(off[c + 1]), bool(plan.closed[c])) for c in range(shape.start, shape.stop)]
        ds = [_d_all_cubic((f.segments[s0:s1], closed) for s0, s1, closed in rows) for f in samples]
        paints = [f.paints[k] for f in samples]
        anims = [f'<animate attributeName="d" values="{";".join(ds)}" keyTimes="{key_times}" dur="{fmt(dur)}s" {rep}/>']

        def animate(attr: str, values: list[str], discrete: bool = False, anims: list[str] = anims) -> None:
            if len(set(values)) > 1:
                mode = ' calcMode="discrete"' if discrete else ""
                anims.append(
                    f'<animate attributeName="{attr}" values="{";".join(values)}" keyTimes="{key_times}"'
                    f' dur="{fmt(dur)}s"{mode} {rep}/>'
                )

        starts: dict[str, str] = {}
        for name, get, op in (("fill", lambda p: p.fill, lambda p: p.fill_opacity), ("stroke", lambda p: p.stroke, lambda p: p.stroke_opacity)):
            sources = [get(p) for p in paints]
            if all(src is None for src in sources):
                continue
            # where a side paints nothing, show the nearest colour at zero opacity, as the
            # blend does, so that the colour can be interpolated
            filled = _fill_gaps(sources)
            cols = [_colour(src) for src in filled]
            if all(c is not None for c in cols):
                animate(name, cols)  # type: ignore[arg-type]
            else:
                grad = _animated_gradient(filled, f"a{k}{name[0]}", key_times, dur, rep)
                if grad is not None:  # one gradient whose stops and geometry move (browsers animate those)
                    defs.items.append(grad)
                    starts[name] = f"url(#a{k}{name[0]})"
                else:  # linear <-> radial: each end's own, switching half way
                    refs = [defs.ref(src) if _colour(src) is None else _colour(src) for src in filled]
                    animate(name, refs, discrete=True)  # type: ignore[arg-type]
            animate(f"{name}-opacity", [fmt(round(op(p) if get(p) is not None else 0.0, 4)) for p in paints])
        animate("stroke-width", [fmt(round(p.stroke_width, 4)) for p in paints])
        animate("opacity", [fmt(round(p.opacity, 4)) for p in paints])
        animate("fill-rule", [p.fill_rule for p in paints], discrete=True)
        # caps, joins and miter limits as the frames have them (switching half way)
        animate("stroke-linecap", [p.stroke_linecap for p in paints], discrete=True)
        animate("stroke-linejoin", [p.stroke_linejoin for p in paints], discrete=True)
        animate("stroke-miterlimit", [fmt(round(p.stroke_miterlimit, 4)) for p in paints])
        p0 = paints[0]
        f0 = starts.get("fill") or _colour(p0.fill) or defs.ref(p0.fill)
        s0 = starts.get("stroke") or _colour(p0.stroke) or defs.ref(p0.stroke)
        fo0 = p0.fill_opacity if p0.fill is not None else 0.0
        so0 = p0.stroke_opacity if p0.stroke is not None else 0.0
        attrs = (
            f'd="{ds[0]}" fill="{f0}" fill-opacity="{fmt(round(fo0, 4))}" stroke="{s0}"'
            f' stroke-opacity="{fmt(round(so0, 4))}" stroke-width="{fmt(round(p0.stroke_width, 4))}"'
            f' stroke-linejoin="{p0.stroke_linejoin}" stroke-linecap="{p0.stroke_linecap}"'
            f' stroke-miterlimit="{fmt(round(p0.stroke_miterlimit, 4))}"'
            f' opacity="{fmt(round(p0.opacity, 4))}" fill-rule="{p0.fill_rule}"'
        )
        body.append(f"<path {attrs}>{''.join(anims)}</path>")
    vb0 = " ".join(fmt(v) for v in first["view_box"])
    vb_anim = ""
    if len({tuple(v) for v in vbs}) > 1:
        vals = ";".join(" ".join(fmt(round(x, 4)) for x in v) for v in vbs)
        vb_anim = f'<animate attributeName="viewBox" values="{vals}" keyTimes="{key_times}" dur="{fmt(dur)}s" {rep}/>'
    head = (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{fmt(first["width"])}" height="{fmt(first["height"])}"'
        f' viewBox="{vb0}">'
    )
    defs_text = f"<defs>{''.join(defs.items)}</defs>" if defs.items else ""
    return head + vb_anim + defs_text + "\n" + "\n".join(body) + "\n</svg>\n"


_HTML = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>vecblend morph</title>
<style>
body {{ font-family: system-ui, sans-serif; margin: 2em; }}
#stage svg {{ width: {w}px; height: {h}px; border: 1px solid #ddd; }}
.controls {{ margin-top: 1em; display: flex; gap: 1em; align-items: center; }}
input[type=range] {{ width: {w}px; }}
</style></head>
<body>
<div id="stage"></div>
<div class="controls">
  <button id="play">Pause</button>
  <label>t <input id="t" type="range" min="0" max="{last}" value="0" step="1"></label>
  <output id="tv">0.00</output>
</div>
<script>
const frames = {frames};
const stage = document.getElementById("stage");
const slider = document.getElementById("t");
const out = document.getElementById("tv");
const button = document.getElementById("play");
const order = {order};
let playing = true, k = 0, last = 0;
function show(i) {{
  stage.innerHTML = frames[i];
  slider.value = i;
  out.textContent = (i / {last}).toFixed(2);
}}
slider.addEventListener("input", () => {{ playing = false; button.textContent = "Play"; show(+slider.value); }});
button.addEventListener("click", () => {{ playing = !playing; button.textContent = playing ? "Pause" : "Play"; }});
function tick(now) {{
  if (playing && now - last > {ms}) {{ k = (k + 1) % order.length; show(order[k]); last = now; }}
  requestAnimationFrame(tick);
}}
show(0);
requestAnimationFrame(tick);
</script>
</body></html>
"""


def html_page(morph, *, frames: int = 30, fps: float = 30.0, pingpong: bool = True, size: int = 400) -> str:
    """A page that plays the morph and has a t slider (one SVG per frame, no dependencies)."""
    drawings = morph.frames(frames)
    svgs = [to_svg(d, id_prefix=f"f{k}g") for k, d in enumerate(drawings)]  # one page: ids apart
    order = list(range(frames)) + (list(range(frames - 2, 0, -1)) if pingpong else [])
    a = drawings[0]
    w = size
    h = max(1, round(size * a.height / a.width))
    return _HTML.format(w=w, h=h, last=frames - 1, frames=json.dumps(svgs), order=json.dumps(order), ms=round(1000 / fps))

