"""numba caches per source file: a kernel that calls a jitted function in another file can
run a stale cached copy after that file changes. Jitted code lives in a few kernel files,
each self-contained: one for the correspondence, one for the exact predicates, one for the
meshes and one for the meshed paths' frames (the last three compiled on first use, so a
morph that builds no mesh never waits for them)."""

from __future__ import annotations

import re
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "vecblend"
KERNELS = PACKAGE / "correspondence" / "_kernels.py"
MESH_KERNELS = PACKAGE / "mesh" / "_kernels.py"
PATH_KERNELS = PACKAGE / "morph" / "_kernels.py"
PREDICATE_KERNELS = PACKAGE / "geometry" / "_kernels.py"
LAZY_FILES = (MESH_KERNELS, PATH_KERNELS, PREDICATE_KERNELS)


def test_all_jitted_code_is_in_the_kernel_files() -> None:
    offenders = [
        str(p.relative_to(PACKAGE))
        for p in PACKAGE.rglob("*.py")
        if p not in (KERNELS, *LAZY_FILES)
        and re.search(r"@(numba\.)?(njit|jit|vectorize|guvectorize|cfunc)\b", p.read_text())
    ]
    assert offenders == [], f"jitted functions outside the kernel files: {offenders}"


def test_kernel_files_are_self_contained() -> None:
    """A kernel file imports nothing of vecblend's (so no kernel calls another file's)."""
    for p in (KERNELS, *LAZY_FILES):
        assert not re.search(r"^\s*(from \.|from vecblend|import vecblend)", p.read_text(), flags=re.M), p


def test_mesh_kernels_are_cached() -> None:
    for p in LAZY_FILES:
        decorated = re.findall(r"@numba\.njit\((.*?)\)\ndef (\w+)", p.read_text(), flags=re.S)
        assert decorated, p
        for args, name in decorated:
            assert "cache=True" in args, name


# kernels Python calls only for rare inputs (zero-length edges): compiled on first use, so
# that a first morph of ordinary drawings does not wait for them
LAZY = {"bend_general"}


def test_kernels_have_signatures_and_cache() -> None:
    """Every jitted function is cached; the kernels Python calls (the ones the wrappers in
    other files use) carry explicit signatures, so they compile or load at import; helpers
    are typed from their callers and compiled into them. The few rare-path kernels in
    LAZY are the exception, and must say so."""
    text = KERNELS.read_text()
    decorated = re.findall(r"@njit\((.*?)\)(\s*#[^\n]*)?\ndef (\w+)", text, flags=re.S)
    assert decorated, "no kernels found"
    callers = "\n".join(p.read_text() for p in PACKAGE.rglob("*.py") if p != KERNELS)
    called = set(re.findall(r"\bK\.(\w+)\(", callers))
    assert called, "no kernel is called from the wrappers"
    for args, comment, name in decorated:
        assert "cache=True" in args, name
        if name in LAZY:
            assert name in called and "first use" in comment, f"lazy kernel {name} must say so where it is defined"
        elif name in called:
            assert args.lstrip().startswith(('"', "'")), f"kernel {name} is called from Python without a signature"
