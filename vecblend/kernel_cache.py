"""Whether numba has the correspondence kernels cached, without importing them.

Importing ``vecblend.correspondence`` compiles its kernels when numba's cache does not hold
them (a few seconds, once per install); the command line asks here first, so that it can
say why the first morph waits. The answer looks for the cache index files where numba puts
them (beside the source, under ``NUMBA_CACHE_DIR``, or in the user's cache folder); it can
be wrong after an edit of the kernels (an index for an older source), which costs only the
notice.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["kernels_cached"]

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
