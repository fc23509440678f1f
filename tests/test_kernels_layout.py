"""numba caches per source file: a kernel that calls a jitted function in another file can
run a stale cached copy after that file changes. All jitted code lives in one file."""

from __future__ import annotations

import re
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "vecblend"
KERNELS = PACKAGE / "correspond" / "_kernels.py"


def test_all_jitted_code_is_in_one_file() -> None:
    offenders = [
        str(p.relative_to(PACKAGE))
        for p in PACKAGE.rglob("*.py")
        if p != KERNELS and re.search(r"@(numba\.)?(njit|jit|vectorize|guvectorize|cfunc)\b", p.read_text())
    ]
    assert offenders == [], f"jitted functions outside {KERNELS.name}: {offenders}"


def test_kernels_have_signatures_and_cache() -> None:
    text = KERNELS.read_text()
    decorators = re.findall(r"@njit\((.*?)\)\ndef", text, flags=re.S)
    assert decorators, "no kernels found"
    for d in decorators:
        assert "cache=True" in d, d
        assert d.lstrip().startswith(('"', "'")), f"kernel without an explicit signature: {d[:60]}"
