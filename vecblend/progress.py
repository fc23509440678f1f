"""One progress bar over a long job's stages (planning, rendering, encoding), on stderr."""

from __future__ import annotations

import sys
from typing import Any

__all__ = ["Progress"]


class Progress:
    """A bar of ``total`` steps whose label names the current stage; does nothing when
    ``enabled`` is false (not a terminal). The total may grow once the job knows its size
    (how many frames, after the plan)."""

    def __init__(self, total: int = 1, enabled: bool = True) -> None:
        self._bar: Any = None
        if enabled:
            from tqdm import tqdm

            self._bar = tqdm(total=total, unit="step", file=sys.stderr, leave=False, dynamic_ncols=True)

    def stage(self, label: str, steps: int = 0) -> None:
        """Start a stage of ``steps`` more steps."""
        if self._bar is not None:
            self._bar.set_description(label, refresh=False)
            if steps:
                self._bar.total += steps
            self._bar.refresh()

    def advance(self, n: int = 1) -> None:
        if self._bar is not None:
            self._bar.update(n)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.refresh()  # the last steps, which tqdm may have held back
            self._bar.close()
            self._bar = None

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
