"""The streaming animation writers: every frame of a GIF, APNG and WebP decodes (Pillow) to
the frame that was rendered, with the delay and looping asked for."""

from __future__ import annotations

import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image, ImageSequence

from vecblend.render.containers import ApngWriter, GifWriter, WebpWriter, gif_palette_image


def _frames(n: int, h: int = 24, w: int = 32, alpha: bool = True) -> list[np.ndarray]:
    rng = np.random.default_rng(n)
    out = []
    for k in range(n):
        a = np.zeros((h, w, 4), np.uint8)
        a[..., 3] = 255
        a[: 4 + k, :, 0] = 200  # a band that grows
        a[:, : 3 + 2 * k, 2] = rng.integers(0, 255)
        if alpha:
            a[-3:, :, 3] = 0
            a[-3:, :, :3] = 0
        out.append(a)
    return out


def _decode(data: bytes) -> tuple[Image.Image, list[np.ndarray]]:
    im = Image.open(io.BytesIO(data))
    return im, [np.array(f.convert("RGBA")) for f in ImageSequence.Iterator(im)]


@pytest.mark.parametrize("loop", [True, False])
def test_apng_frames_exact(loop: bool) -> None:
    frames = _frames(5)
    buf = io.BytesIO()
    w = ApngWriter(buf, len(frames), 40, loop)
    for f in frames:
        w.add(f)
    w.close()
    im, got = _decode(buf.getvalue())
    assert im.format == "PNG" and im.n_frames == 5
    assert im.info.get("loop") == (0 if loop else 1) and im.info.get("duration") == 40
    for a, b in zip(frames, got):
        assert np.array_equal(a, b)


def test_apng_refuses_a_wrong_frame_count() -> None:
    w = ApngWriter(io.BytesIO(), 2, 40, True)
    w.add(_frames(1)[0])
    with pytest.raises(ValueError, match="got 1"):
        w.close()


@pytest.mark.parametrize("loop", [True, False])
def test_webp_frames_exact(loop: bool, tmp_path) -> None:
    frames = _frames(4)
    path = tmp_path / "x.webp"
    with open(path, "wb") as f:
        w = WebpWriter(f, 50, loop)
        for fr in frames:
            w.add(fr)
        w.close()
    im, got = _decode(path.read_bytes())
    assert im.format == "WEBP" and im.n_frames == 4
    assert im.info.get("loop") == (0 if loop else 1)
    for a, b in zip(frames, got):
        assert np.array_equal(a, b)


@pytest.mark.parametrize("loop", [True, False])
def test_gif_frames_exact_for_flat_art(loop: bool) -> None:
    frames = [f[..., :3] for f in _frames(6, alpha=False)]
    buf = io.BytesIO()
    w = GifWriter(buf, 50, loop)
    for f in frames:
        w.add(f)
    w.close()
    im, got = _decode(buf.getvalue())
    assert im.format == "GIF" and im.n_frames == 6 and im.info.get("duration") == 50
    assert ("loop" in im.info) == loop
    for a, b in zip(frames, got):
        assert np.array_equal(a, b[..., :3])


def test_gif_many_colours_stay_close() -> None:
    """More than 256 colours (a smooth ramp): quantized, each pixel near its own colour."""
    y, x = np.mgrid[0:64, 0:64]
    rgb = np.stack([x * 4, y * 4, (x + y) * 2], axis=-1).astype(np.uint8)
    buf = io.BytesIO()
    w = GifWriter(buf, 40, True)
    w.add(rgb)
    w.add(rgb[::-1].copy())
    w.close()
    im, got = _decode(buf.getvalue())
    assert im.n_frames == 2
    err = np.abs(got[1][..., :3].astype(int) - rgb[::-1]).max(axis=-1)
    assert np.percentile(err, 99) <= 16


@settings(max_examples=30, deadline=None)
@given(st.integers(1, 256), st.integers(1, 9), st.integers(1, 9))
def test_palette_is_exact_up_to_256_colours(k: int, h: int, w: int) -> None:
    rng = np.random.default_rng(k * 100 + h * 10 + w)
    palette = rng.integers(0, 256, (k, 3), dtype=np.uint8)
    rgb = palette[rng.integers(0, k, (h, w))]
    p = gif_palette_image(rgb)
    assert np.array_equal(np.array(p.convert("RGB")), rgb)


def test_animation_memory_does_not_grow_with_frames(tmp_path) -> None:
    """Frames are rendered, compressed and dropped: 80 frames need no more memory than 16."""
    import tracemalloc

    import vecblend
    from vecblend.render.animation import write_animation

    from .conftest import SAMPLES

    m = vecblend.morph(vecblend.read_svg(SAMPLES / "heart.svg"), vecblend.read_svg(SAMPLES / "star.svg"))
    peaks = []
    for n in (16, 80):
        tracemalloc.start()
        write_animation(m, str(tmp_path / f"x{n}.webp"), frames=n, size=(96, None))
        peaks.append(tracemalloc.get_traced_memory()[1])
        tracemalloc.stop()
    frame = 96 * 96 * 4
    assert peaks[1] < peaks[0] + 8 * frame, peaks


def test_one_progress_bar_over_planning_and_frames(tmp_path, capsys) -> None:
    from vecblend.api import morph_files

    from .conftest import SAMPLES

    morph_files(SAMPLES / "heart.svg", SAMPLES / "star.svg", str(tmp_path / "x.gif"), frames=5, size=(32, None),
                progress=True)
    err = capsys.readouterr().err
    assert "planning" in err and "rendering" in err
    # one bar: 1 step to plan, one a frame, one to finish
    assert "7/7" in err


@pytest.mark.parametrize("threads", [0, 1, 3])
def test_frames_compressed_in_a_pool_or_in_this_thread_make_the_same_file(tmp_path, monkeypatch, threads: int) -> None:
    """``threads=0`` (a batch job's: one core) compresses each frame where it is rendered;
    the file is byte for byte the pool's."""
    import threading

    import vecblend
    from vecblend.render import containers
    from vecblend.render.animation import write_animation

    from .conftest import SAMPLES

    m = vecblend.morph(vecblend.read_svg(SAMPLES / "heart.svg"), vecblend.read_svg(SAMPLES / "star.svg"))
    write_animation(m, str(tmp_path / "ref.gif"), frames=6, size=(40, None), threads=2)
    where: set[str] = set()
    compress = containers.GifWriter.compress

    def spy(frame):
        where.add(threading.current_thread().name)
        return compress(frame)

    monkeypatch.setattr(containers.GifWriter, "compress", staticmethod(spy))
    write_animation(m, str(tmp_path / "x.gif"), frames=6, size=(40, None), threads=threads)
    assert (tmp_path / "x.gif").read_bytes() == (tmp_path / "ref.gif").read_bytes()
    assert len(where) >= 1 and (where == {threading.current_thread().name}) == (threads == 0)
