"""Coverage-guided fuzzing of the whole public API with atheris (libFuzzer for Python).

An input is one SVG document, or two separated by a NUL byte (A and B of the morph; a lone
document morphs into ``svg_samples/heart.svg``). Each goes parse -> render -> morph ->
sample -> write -> parse (:func:`tests.test_fuzz.through_the_api`): anything but a
:class:`vecblend.VecblendError`, a Python or numpy warning, more than 10 s or more than
2 GiB is a failure, and libFuzzer saves the input that caused it.

Seeded from ``svg_samples/``, ``tests/data/`` (icons, the fuzz regressions) and, when it is
there, the shared resvg and simple-icons corpora::

    python -m tests.fuzz.harness -max_total_time=1800        # a campaign
    python -m tests.fuzz.harness -seed=1 -max_total_time=60  # what .ci/run runs

Every input that ever failed belongs in ``tests/data/fuzz/`` (``tests/test_fuzz.py`` runs
them all as regression tests).
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

import atheris

ROOT = Path(__file__).resolve().parents[2]
SEED_DIRS = [ROOT / "svg_samples", ROOT / "tests" / "data" / "icons", ROOT / "tests" / "data" / "fuzz"]
SHARED = Path(os.environ.get("VECBLEND_SHARED", ROOT.parent / "shared"))

with atheris.instrument_imports(include=["vecblend"]):  # coverage of our code, not numpy's
    import vecblend  # noqa: F401 - instrumented for coverage
from tests.test_fuzz import through_the_api  # noqa: E402

PARTNER = (ROOT / "svg_samples" / "heart.svg").read_text()


def one_input(data: bytes) -> None:
    a, nul, b = data.partition(b"\0")
    through_the_api(a.decode("utf-8", "replace"), b.decode("utf-8", "replace") if nul else PARTNER)


def seeds(limit: int = 400) -> Path:
    """A folder of seed inputs: our samples and regressions, then up to ``limit`` files of
    the shared corpora."""
    out = Path(tempfile.mkdtemp(prefix="vecblend-fuzz-"))
    files = [p for d in SEED_DIRS if d.is_dir() for p in sorted(d.glob("*.svg"))]
    for d in (SHARED / "corpus" / "resvg", SHARED / "corpus" / "simple-icons" / "icons"):
        if d.is_dir():
            files += sorted(d.rglob("*.svg"))[: limit // 2]
    for k, p in enumerate(files):
        (out / f"seed{k:04d}").write_bytes(p.read_bytes())
    return out


def main() -> None:
    args = list(sys.argv)
    if not any(not a.startswith("-") for a in args[1:]):  # no corpus folder given: ours
        args.append(str(seeds()))
    defaults = {"-timeout=": "10", "-rss_limit_mb=": "2048", "-max_len=": "65536"}
    args += [k + v for k, v in defaults.items() if not any(a.startswith(k) for a in args)]
    atheris.Setup(args, one_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
