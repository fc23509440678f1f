"""``OUTDIR/manifest.jsonl``: one JSON record per finished job, appended as jobs finish:
``{"line": n, "out": "...", "status": "ok" | "error", "error": "FILE: what", "seconds": s,
"job": "the job's line as given"}``. Resuming reads it back."""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass
from typing import IO, Literal

__all__ = ["Record", "MANIFEST", "read_manifest", "append"]

MANIFEST = "manifest.jsonl"


@dataclass(frozen=True)
class Record:
    """How one job ended: ``status`` ``"ok"`` or ``"error"`` (``error`` says what, naming
    the file), the time it took on its worker, and the job's line as given (``job``)."""

    line: int
    out: str
    status: Literal["ok", "error"]
    error: str | None = None
    seconds: float = 0.0
    job: str = ""

    def to_json(self) -> str:
        return json.dumps(asdict(self), ensure_ascii=False)


def read_manifest(outdir: str | os.PathLike[str]) -> list[Record]:
    """The records of an earlier run (none when there is no manifest); lines that are not
    records (a run stopped while writing one) are passed over."""
    path = os.path.join(os.fspath(outdir), MANIFEST)
    if not os.path.exists(path):
        return []
    out = []
    with open(path, encoding="utf-8") as f:
        for text in f:
            try:
                obj = json.loads(text)
                out.append(Record(int(obj["line"]), str(obj["out"]), obj["status"], obj.get("error"),
                                  float(obj.get("seconds", 0.0)), str(obj.get("job", ""))))
            except (ValueError, KeyError, TypeError):
                continue
    return out


def append(f: IO[str], record: Record) -> None:
    """Write one record and flush it, so that a stopped run keeps what it finished."""
    f.write(record.to_json() + "\n")
    f.flush()
