"""What the fonts_demo scripts share: their errors become one line, as in the vecblend command."""

from __future__ import annotations

import sys
from typing import Callable, Sequence


def run(main: Callable[[Sequence[str] | None], int], argv: Sequence[str] | None = None) -> int:
    """Run a script's ``main``; a vecblend error (or a bad argument) is one line on stderr
    and exit status 1, never a traceback (:func:`vecblend.cli.report_errors`)."""
    from vecblend.cli import report_errors

    try:
        return report_errors(lambda: main(argv), prog=None)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
