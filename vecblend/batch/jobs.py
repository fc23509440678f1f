"""The JOBS file: one JSON object a line, ``{"a": "x.svg", "b": "y.svg", "out": "x-y.gif"}``
plus any option of ``vecblend morph`` by its long name (``"frames": 24, "size": 256,
"method": "merge", "paint-ease": "template"``; ``-`` or ``_`` alike). Paths to inputs are
relative to the JOBS file's folder, outputs to the output folder. A line that is not such an
object is a :class:`JobError` naming its line; the other lines are jobs still."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Any

from ..config import MAX_JSON_BYTES
from ..errors import VecblendError
from ..io import read_input

__all__ = ["Job", "JobError", "read_jobs", "OPTIONS"]

#: the options of ``vecblend morph`` a job may set, with the type each takes
OPTIONS: dict[str, type | tuple[type, ...]] = {
    "frames": int, "size": (int, str), "fps": (int, float), "method": str, "path": str, "ease": str,
    "paint_ease": str, "warp_ease": str, "features": str, "pins": str, "loop": bool, "pingpong": bool, "background": str,
    "format": str,
}


@dataclass(frozen=True)
class Job:
    """One morph to make: ``line`` of the JOBS file, inputs ``a`` and ``b`` (absolute),
    ``out`` (relative to the output folder) and the options, by ``vecblend morph``'s names
    with ``_`` for ``-``. ``text`` is the line as given (resuming compares it)."""

    line: int
    a: str
    b: str
    out: str
    options: dict[str, Any] = field(default_factory=dict)
    text: str = ""


@dataclass(frozen=True)
class JobError:
    """A line of the JOBS file that is not a job, and why."""

    line: int
    message: str
    text: str = ""
    source: str = ""

    def __str__(self) -> str:
        return f"{self.source + ': ' if self.source else ''}line {self.line}: {self.message}"


def _job(n: int, text: str, base: str) -> Job | JobError:
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as e:
        return JobError(n, f"not JSON ({e.msg} at column {e.colno})", text)
    if not isinstance(obj, dict):
        return JobError(n, "a job is a JSON object", text)
    missing = [k for k in ("a", "b", "out") if not isinstance(obj.get(k), str) or not obj.get(k)]
    if missing:
        return JobError(n, f"a job needs {', '.join(repr(k) for k in missing)} (strings)", text)
    out = obj["out"]
    if os.path.isabs(out) or ".." in out.replace("\\", "/").split("/"):
        return JobError(n, f"'out' must be a path inside the output folder, got {out!r}", text)
    options: dict[str, Any] = {}
    for key, value in obj.items():
        if key in ("a", "b", "out"):
            continue
        name = key.replace("-", "_")
        kind = OPTIONS.get(name)
        if kind is None:
            return JobError(n, f"unknown option {key!r} (options: {', '.join(sorted(OPTIONS))})", text)
        if not isinstance(value, kind) or (isinstance(value, bool) and kind is not bool):
            return JobError(n, f"option {key!r} has the wrong type ({type(value).__name__})", text)
        options[name] = os.path.join(base, str(value)) if name in ("features", "pins") else value
    return Job(n, os.path.join(base, obj["a"]), os.path.join(base, obj["b"]), out, options, text)


def read_jobs(path: str | os.PathLike[str]) -> list[Job | JobError]:
    """The jobs of a JOBS file, one per non-blank line, in order (see the module docstring).
    A file that cannot be read at all is a :class:`~vecblend.errors.VecblendError`."""
    name = os.fspath(path)
    data = read_input(name, MAX_JSON_BYTES, VecblendError, "a JOBS file")
    try:
        lines = data.decode("utf-8").splitlines()
    except UnicodeDecodeError:
        raise VecblendError("not UTF-8 text", name) from None
    base = os.path.dirname(os.path.abspath(name))
    out: list[Job | JobError] = []
    for n, text in enumerate(lines, 1):
        if text.strip():
            j = _job(n, text, base)
            out.append(JobError(j.line, j.message, j.text, name) if isinstance(j, JobError) else j)
    return out
