"""One long sequence on a Dask cluster: the morph sent to every worker once (scattered),
its frames rendered and compressed there in chunks, and put into the animation's container
here, in order, with a bounded number of chunks in flight (memory stays flat)."""

from __future__ import annotations

import os
from typing import Any

from ..io import atomic_output
from ..progress import Progress
from ..render.animation import COMPRESSORS, default_background, frame_times, output_kind, raster_writer
from ..render.containers import in_order
from ..render.raster import render_array

__all__ = ["write_animation_on", "render_chunk", "morph_files_on"]


def render_chunk(morph: Any, ts: list[float], size: tuple[int | None, int | None] | None, background: str | None,
                 kind: str) -> list[Any]:
    """Frames at ``ts`` rendered and compressed for a ``kind`` container (on a worker)."""
    compress = COMPRESSORS[kind]
    w, h = size or (None, None)
    return [compress(render_array(morph.at(t), w, h, background=background)) for t in ts]


def write_animation_on(client: Any, morph: Any, path: str, *, frames: int = 30,
                       size: tuple[int | None, int | None] | None = None, fps: float = 30.0, loop: bool = True,
                       pingpong: bool = False, background: str | None = None, chunk: int = 8,
                       progress: bool | Progress = False) -> str:
    """:func:`vecblend.render.animation.write_animation` with the frames made on the cluster
    behind ``client`` (GIF, APNG or WebP); the file is the same, byte for byte."""
    if frames < 2:
        raise ValueError(f"frames must be at least 2, got {frames}")
    if fps <= 0:
        raise ValueError(f"fps must be positive, got {fps}")
    kind = output_kind(path)
    if kind not in COMPRESSORS:
        raise ValueError(f"frames are made on a cluster for GIF, APNG and WebP output, not {kind}")
    ts = frame_times(frames, pingpong)
    bg = default_background(kind, background)
    bar = progress if isinstance(progress, Progress) else Progress(0, bool(progress))
    try:
        bar.stage("rendering on the cluster", len(ts) + 1)
        remote = client.scatter(morph, broadcast=True)
        pieces = [ts[i:i + chunk] for i in range(0, len(ts), max(1, chunk))]
        ahead = 2 * max(1, len(client.scheduler_info().get("workers", {})))
        with atomic_output(path) as f:
            writer = raster_writer(kind, f, len(ts), fps, loop, os.fspath(path))
            chunks = (client.submit(render_chunk, remote, piece, size, bg, kind, pure=False) for piece in pieces)
            in_order(chunks, ahead, lambda frames_: _put(writer, frames_, bar))
            bar.stage("encoding")
            writer.close()
            bar.advance()
        return kind
    finally:
        if bar is not progress:
            bar.close()


def _put(writer: Any, frames: list[Any], bar: Progress) -> None:
    for frame in frames:
        writer.put(frame)
        bar.advance()


def morph_files_on(a_path: str, b_path: str, out: str, *, scheduler: str | None = None, workers: int | None = None,
                   method: str = "work", path: str = "auto", ease: str | None = None,
                   paint_ease: str | None = None, features: str | None = None, warp_ease: str | None = None,
                   frames: int = 30, size: tuple[int | None, int | None] | None = None, fps: float = 30.0,
                   loop: bool = True, pingpong: bool = False, background: str | None = None,
                   progress: bool = False, pins: Any = None, report: Any = None) -> str:
    """:func:`vecblend.api.morph_files` with the frames made on a Dask cluster: the one at
    ``scheduler``, or a local one of ``workers`` processes. GIF, APNG or WebP."""
    from ..api import morph_of_files
    from .run import connect

    kind = output_kind(os.fspath(out))
    if kind not in COMPRESSORS:
        raise ValueError(f"frames are made on a cluster for GIF, APNG and WebP output, not {kind}")
    with Progress(1, progress) as bar:
        bar.stage("planning")
        m = morph_of_files(a_path, b_path, method, path, ease, paint_ease, features, warp_ease, pins)
        if report is not None:
            report(m.report())
        bar.advance()
        with connect(scheduler, workers) as client:
            return write_animation_on(client, m, os.fspath(out), frames=frames, size=size, fps=fps, loop=loop,
                                      pingpong=pingpong, background=background, progress=bar)
