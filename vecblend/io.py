"""Files in and out: input read whole within a size limit, errors naming the file; output
written atomically (a temporary file beside the target, then a rename), so a failed run
never leaves a half-written file or clobbers an old one."""

from __future__ import annotations

import contextlib
import os
import tempfile
from typing import BinaryIO, Iterator

from .errors import OutputError, VecblendError

__all__ = ["atomic_output", "atomic_write", "read_input", "read_json"]


def read_input(path: str | os.PathLike[str], limit: int, error: type[VecblendError], what: str) -> bytes:
    """The bytes of an input file of at most ``limit`` bytes; anything wrong (missing, a
    folder, unreadable, too large) raises ``error`` naming the file. ``what`` names the
    kind of file expected ("an SVG file")."""
    name = os.fspath(path)
    try:
        size = os.path.getsize(name)
        if size > limit:
            raise error(f"file is {size} bytes, more than the limit of {limit}", name)
        with open(name, "rb") as f:
            data = f.read(limit + 1)
    except FileNotFoundError:
        raise error("no such file", name) from None
    except IsADirectoryError:
        raise error(f"is a directory, not {what}", name) from None
    except OSError as e:
        raise error(f"cannot read: {e.strerror or e}", name) from None
    if len(data) > limit:  # it grew while we read it
        raise error(f"file is more than the limit of {limit} bytes", name)
    return data


def read_json(path: str | os.PathLike[str], limit: int, error: type[VecblendError], what: str) -> object:
    """The decoded JSON document of an input file (see :func:`read_input`)."""
    import json

    data = read_input(path, limit, error, what)
    try:
        return json.loads(data)
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise error(f"not JSON ({e})", os.fspath(path)) from None


def atomic_write(path: str | os.PathLike[str], data: bytes) -> None:
    """Write ``data`` to ``path`` atomically; :class:`OutputError` names the path on failure."""
    with atomic_output(path) as f:
        f.write(data)


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike[str]) -> Iterator[BinaryIO]:
    """A binary file to write ``path`` through, a piece at a time: it is a temporary file
    beside the target, renamed onto it when the block ends without an error and removed
    when it raises, so the target is never half-written. :class:`OutputError` names the
    path on failure."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise OutputError("is a directory", path)
    if not os.path.isdir(folder):
        raise OutputError(f"folder {folder} does not exist", path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=".vecblend-", suffix=".tmp", dir=folder)
    except OSError as e:
        raise OutputError(f"cannot write: {e.strerror or e}", path) from None
    try:
        with os.fdopen(fd, "wb") as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        mode = 0o666 & ~_umask()
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except OSError as e:
        _remove(tmp)
        raise OutputError(f"cannot write: {e.strerror or e}", path) from None
    except BaseException:
        _remove(tmp)
        raise


def _remove(tmp: str) -> None:
    try:
        os.unlink(tmp)
    except OSError:
        pass


def _umask() -> int:
    m = os.umask(0)
    os.umask(m)
    return m
