"""Animated GIF, APNG and WebP written a frame at a time.

Pillow's writers for these formats gather every frame before they write (they compare
frames to crop and merge them), so a long sequence at a large size holds all of it in
memory. These writers keep nothing but the frame at hand: each frame is compressed by
Pillow on its own (its LZW, zlib or WebP lossless encoder, in C) and the compressed data
is put into the animation's container as it comes, following the formats' own specs:

- GIF89a (W3C/CompuServe 1990): a header without a global colour table, the NETSCAPE2.0
  looping extension, then per frame a graphic control extension (delay, disposal) and an
  image with its own local colour table (the palette its single-frame file had).
- APNG (Mozilla's APNG specification 1.0): ``acTL`` after ``IHDR``; per frame ``fcTL``
  then its ``IDAT`` chunks (the first frame) or the same data as ``fdAT`` chunks.
- WebP (Google's RIFF container specification): ``VP8X`` with the animation flag,
  ``ANIM``, then per frame an ``ANMF`` chunk around the frame's ``VP8L`` (and ``ALPH``)
  chunks; the RIFF size is written last (the output is a seekable file).
"""

from __future__ import annotations

import io
import struct
import threading
import zlib
from collections import deque
from concurrent.futures import ThreadPoolExecutor
from typing import Any, BinaryIO, Callable, Iterable, Protocol

import numpy as np
from numpy.typing import NDArray

__all__ = ["FrameWriter", "GifWriter", "ApngWriter", "WebpWriter", "gif_palette_image", "in_order", "write_frames"]


_LOCAL = threading.local()  # each thread's colour table (frames are compressed in parallel)


def gif_palette_image(rgb: NDArray[np.uint8]) -> object:
    """A palette ("P") image of an opaque frame, ``(h, w, 3)`` RGB or ``(h, w, 4)`` RGBA
    (alpha ignored): its own colours exactly when it has at most 256 of them (flat art),
    else 255 found by Pillow's median cut (the fast octree shifts flat colours by a few
    levels; median cut keeps them)."""
    from PIL import Image

    rgb = np.ascontiguousarray(rgb)
    if rgb.shape[-1] == 4:
        im = Image.fromarray(rgb, "RGBA").convert("RGB")
        rgb = np.asarray(im)
    else:
        im = Image.fromarray(rgb, "RGB")
    colours = im.getcolors(256)
    if colours is None:
        return im.quantize(colors=255, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    # exact: each pixel's index through a table of all 2^24 colours (Pillow's own mapping
    # onto a given palette picks a near colour, not always the same one)
    lut = getattr(_LOCAL, "lut", None)
    if lut is None:
        lut = _LOCAL.lut = np.zeros(1 << 24, dtype=np.uint8)
    pal = np.array([c for _n, c in colours], dtype=np.uint32).reshape(-1, 3)
    lut[(pal[:, 0] << 16) | (pal[:, 1] << 8) | pal[:, 2]] = np.arange(len(pal), dtype=np.uint8)
    r, g, b = (rgb[..., k].astype(np.uint32) for k in range(3))
    out = Image.fromarray(lut[(r << 16) | (g << 8) | b], "P")
    out.putpalette(pal.astype(np.uint8).ravel().tolist())
    return out


def _skip_sub_blocks(data: bytes, pos: int) -> int:
    while data[pos]:
        pos += data[pos] + 1
    return pos + 1


class GifWriter:
    """An animated GIF onto ``f``: ``add`` one opaque ``(h, w, 3)`` (or RGBA) frame at a time, then
    ``close``. ``delay_ms`` per frame; ``loop``: forever (else played once)."""

    def __init__(self, f: BinaryIO, delay_ms: int, loop: bool) -> None:
        self.f = f
        self.delay = max(1, round(delay_ms / 10))  # GIF counts hundredths of a second
        self.loop = loop
        self.started = False

    def add(self, rgb: NDArray[np.uint8]) -> None:
        self.put(self.compress(rgb))

    @staticmethod
    def compress(rgb: NDArray[np.uint8]) -> bytes:
        """One frame as a single-frame GIF (any thread)."""
        im = gif_palette_image(rgb)
        buf = io.BytesIO()
        im.save(buf, format="GIF", optimize=False)  # type: ignore[attr-defined]
        return buf.getvalue()

    def put(self, data: bytes) -> None:
        """Append a frame :meth:`compress` made, in order."""
        w, h, packed = struct.unpack("<HHB", data[6:11])
        pos = 13
        table = b""
        bits = packed & 7
        if packed & 0x80:
            table = data[pos:pos + (3 << (bits + 1))]
            pos += len(table)
        while data[pos] == 0x21:  # extensions Pillow wrote for a single frame: not needed
            pos = _skip_sub_blocks(data, pos + 2)
        if data[pos] != 0x2C:
            raise ValueError("Pillow wrote a GIF without an image")
        desc = bytearray(data[pos:pos + 10])
        pos += 10
        if desc[9] & 0x80:  # a local table already
            bits = desc[9] & 7
            table = data[pos:pos + (3 << (bits + 1))]
            pos += len(table)
        start = pos
        pos = _skip_sub_blocks(data, pos + 1)  # LZW minimum code size, then the data
        if not self.started:
            head = b"GIF89a" + struct.pack("<HHBBB", w, h, 0x70, 0, 0)
            if self.loop:
                head += b"\x21\xff\x0bNETSCAPE2.0\x03\x01\x00\x00\x00"
            self.f.write(head)
            self.started = True
        # disposal 2 (restore to background), the delay, no transparency
        self.f.write(b"\x21\xf9\x04\x08" + struct.pack("<H", self.delay) + b"\x00\x00")
        desc[9] = (desc[9] & 0x40) | 0x80 | bits  # interlace kept; a local table of the frame's palette
        self.f.write(bytes(desc) + table + data[start:pos])

    def close(self) -> None:
        self.f.write(b"\x3b")


def _png_chunks(data: bytes) -> list[tuple[bytes, bytes]]:
    out = []
    pos = 8
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        out.append((data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]))
        pos += 12 + n
    return out


def _chunk(kind: bytes, body: bytes) -> bytes:
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


class ApngWriter:
    """An animated PNG of ``frames`` RGBA frames onto ``f``, one ``add`` at a time."""

    def __init__(self, f: BinaryIO, frames: int, delay_ms: int, loop: bool) -> None:
        self.f = f
        self.frames = frames
        self.delay = max(1, int(delay_ms))
        self.plays = 0 if loop else 1
        self.seq = 0
        self.count = 0

    def add(self, rgba: NDArray[np.uint8]) -> None:
        self.put(self.compress(rgba))

    @staticmethod
    def compress(rgba: NDArray[np.uint8]) -> tuple[int, int, bytes]:
        """One frame as a PNG (any thread)."""
        from PIL import Image

        buf = io.BytesIO()
        Image.fromarray(np.ascontiguousarray(rgba), "RGBA").save(buf, format="PNG", compress_level=6)
        h, w = rgba.shape[:2]
        return w, h, buf.getvalue()

    def put(self, frame: tuple[int, int, bytes]) -> None:
        """Append a frame :meth:`compress` made, in order."""
        if self.count >= self.frames:
            raise ValueError(f"an APNG of {self.frames} frames got more")
        w, h, png = frame
        chunks = _png_chunks(png)
        if self.count == 0:
            ihdr = next(body for kind, body in chunks if kind == b"IHDR")
            self.f.write(b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr)
                         + _chunk(b"acTL", struct.pack(">II", self.frames, self.plays)))
        # dispose to background (1), draw over nothing (blend 0: source)
        self.f.write(_chunk(b"fcTL", struct.pack(">IIIIIHHBB", self.seq, w, h, 0, 0, self.delay, 1000, 1, 0)))
        self.seq += 1
        for kind, body in chunks:
            if kind != b"IDAT":
                continue
            if self.count == 0:
                self.f.write(_chunk(b"IDAT", body))
            else:
                self.f.write(_chunk(b"fdAT", struct.pack(">I", self.seq) + body))
                self.seq += 1
        self.count += 1

    def close(self) -> None:
        if self.count != self.frames:
            raise ValueError(f"an APNG of {self.frames} frames got {self.count}")
        self.f.write(_chunk(b"IEND", b""))


def _riff_chunks(data: bytes, pos: int) -> list[tuple[bytes, bytes]]:
    out = []
    while pos + 8 <= len(data):
        kind = data[pos:pos + 4]
        (n,) = struct.unpack("<I", data[pos + 4:pos + 8])
        out.append((kind, data[pos + 8:pos + 8 + n]))
        pos += 8 + n + (n & 1)
    return out


def _riff(kind: bytes, body: bytes) -> bytes:
    return kind + struct.pack("<I", len(body)) + body + (b"\x00" if len(body) & 1 else b"")


def _u24(v: int) -> bytes:
    return struct.pack("<I", v)[:3]


class WebpWriter:
    """An animated lossless WebP onto ``f`` (seekable), one RGBA ``add`` at a time."""

    def __init__(self, f: BinaryIO, delay_ms: int, loop: bool) -> None:
        self.f = f
        self.delay = max(1, int(delay_ms))
        self.loop = loop
        self.started = False
        self.size = 4  # "WEBP"

    def _write(self, data: bytes) -> None:
        self.f.write(data)
        self.size += len(data)

    def add(self, rgba: NDArray[np.uint8]) -> None:
        self.put(self.compress(rgba))

    @staticmethod
    def compress(rgba: NDArray[np.uint8]) -> tuple[int, int, bytes]:
        """One frame as a lossless WebP's image chunks (any thread)."""
        from PIL import Image

        buf = io.BytesIO()
        Image.fromarray(np.ascontiguousarray(rgba), "RGBA").save(buf, format="WEBP", lossless=True, exact=True)
        body = b"".join(_riff(k, v) for k, v in _riff_chunks(buf.getvalue(), 12) if k in (b"ALPH", b"VP8L", b"VP8 "))
        h, w = rgba.shape[:2]
        return w, h, body

    def put(self, frame: tuple[int, int, bytes]) -> None:
        """Append a frame :meth:`compress` made, in order."""
        w, h, body = frame
        if not self.started:
            self.f.write(b"RIFF\x00\x00\x00\x00WEBP")
            self._write(_riff(b"VP8X", bytes([0x12, 0, 0, 0]) + _u24(w - 1) + _u24(h - 1)))  # animation, alpha
            self._write(_riff(b"ANIM", b"\x00\x00\x00\x00" + struct.pack("<H", 0 if self.loop else 1)))
            self.started = True
        # at (0, 0), the delay, do not blend, dispose to background after
        head = _u24(0) + _u24(0) + _u24(w - 1) + _u24(h - 1) + _u24(self.delay) + bytes([0x03])
        self._write(_riff(b"ANMF", head + body))

    def close(self) -> None:
        end = self.f.tell()
        self.f.seek(4)
        self.f.write(struct.pack("<I", self.size))
        self.f.seek(end)


class FrameWriter(Protocol):
    """What :func:`write_frames` drives: ``compress`` a frame (in any thread), ``put`` the
    compressed frames in order, ``close`` at the end."""

    def compress(self, frame: NDArray[np.uint8]) -> Any: ...

    def put(self, compressed: Any) -> None: ...

    def close(self) -> None: ...


def in_order(futures: Iterable[Any], ahead: int, use: Callable[[Any], None]) -> None:
    """``use`` each future's result in the order the futures come, while at most ``ahead``
    of them run ahead of the one being used (memory stays flat). Futures are
    ``concurrent.futures`` or Dask ones (``result``, ``done``, ``cancel``)."""
    pending: deque[Any] = deque()
    try:
        for fut in futures:
            pending.append(fut)
            while len(pending) > ahead or (pending and pending[0].done()):
                use(pending.popleft().result())
        while pending:
            use(pending.popleft().result())
    finally:
        for fut in pending:
            fut.cancel()


def write_frames(writer: FrameWriter, frames: Iterable[NDArray[np.uint8]], workers: int = 2,
                 done: Any = None) -> None:
    """Feed ``frames`` to ``writer``: each is compressed in a pool of ``workers`` threads
    (Pillow's compressors release the GIL) while the next ones are rendered, and put in
    order; at most ``2 * workers`` frames are in flight, so memory stays flat. ``workers=0``:
    each compressed in this thread as it comes (one core, as a batch job on a cluster
    wants). ``done()`` is called after each frame is put."""
    def put(compressed: Any) -> None:
        writer.put(compressed)
        if done is not None:
            done()

    if workers <= 0:
        for f in frames:
            put(writer.compress(f))
        return
    with ThreadPoolExecutor(max(1, workers)) as pool:
        in_order((pool.submit(writer.compress, f) for f in frames), 2 * max(1, workers), put)
