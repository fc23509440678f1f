"""What the fonts_demo scripts share: one place that turns vecblend's errors into one line."""

from __future__ import annotations

import sys
from typing import Callable, Sequence


def run(main: Callable[[Sequence[str] | None], int], argv: Sequence[str] | None = None) -> int:
    """Run a script's ``main``; a vecblend error (or a bad argument) is one line on stderr
    and exit status 1, never a traceback."""
    from vecblend.errors import VecblendError

    try:
        return main(argv)
    except VecblendError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
