"""Whether numba has the correspondence kernels cached, without importing them; and the
optimisation level they compile at.

Importing ``vecblend.correspondence`` compiles its kernels when numba's cache does not hold
them (a few seconds, once per install); the command line asks here first, so that it can
say why the first morph waits. The answer looks for the cache index files where numba puts
them (beside the source, under ``NUMBA_CACHE_DIR``, or in the user's cache folder); it can
be wrong after an edit of the kernels (an index for an older source), which costs only the
notice.
"""

from __future__ import annotations

import contextlib
import os
from pathlib import Path
from typing import Iterator

__all__ = ["kernels_cached", "compile_level", "CORRESPONDENCE_OPT"]

#: LLVM's optimisation level for the correspondence kernels. At 2 instead of numba's 3 they
#: compile about a second sooner on a first morph (5.3-5.9 s -> 4.4 s, whole process) and
#: run as fast (the least-work setup of 120 icon pairs: 0.92-0.93 s against 0.96-0.98 s);
#: the mesh kernels keep 3 (their frames were ~15% slower at 2).
CORRESPONDENCE_OPT = 2

KERNELS = Path(__file__).resolve().parent / "correspondence" / "_kernels.py"
# one of the kernels compiled at import: its index file stands for all of them
INDEX_GLOB = f"{KERNELS.stem}.lattice_path-*.nbi"


def _places() -> list[Path]:
    places = []
    if os.environ.get("NUMBA_CACHE_DIR"):
        places.append(Path(os.environ["NUMBA_CACHE_DIR"]))
    else:
        places.append(KERNELS.parent / "__pycache__")
        places.append(Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "numba")
    return places


def kernels_cached() -> bool:
    """True when an index of the compiled correspondence kernels exists where numba looks."""
    for place in _places():
        if not place.is_dir():
            continue
        if next(place.rglob(INDEX_GLOB), None) is not None:
            return True
    return False


@contextlib.contextmanager
def compile_level(level: int) -> Iterator[None]:
    """numba's optimisation level while the block runs (kernels with signatures compile
    when they are defined), then numba's own again. A ``NUMBA_OPT`` the user set wins."""
    if "NUMBA_OPT" in os.environ:
        yield
        return
    from numba.core import config

    before = vars(config)["OPT"]  # set from the environment when numba loads: no static attribute
    vars(config)["OPT"] = type(before)(level)
    try:
        yield
    finally:
        vars(config)["OPT"] = before
