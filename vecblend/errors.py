"""The exceptions vecblend raises.

Every failure that comes from the input (a file, a document, a pair of drawings) is a
:class:`VecblendError`; the CLI turns one into a single line and exit status 1. Bad
arguments to a function (a negative width, an unknown option) raise ``ValueError`` or
``TypeError`` naming the value, as Python code expects.
"""

from __future__ import annotations

__all__ = [
    "VecblendWarning",
    "VecblendError",
    "SVGError",
    "RenderError",
    "OutputError",
    "CorrespondenceError",
    "IncompatibleError",
    "FontError",
    "WarpError",
    "FoldoverError",
]


class VecblendWarning(UserWarning):
    """A problem vecblend recovered from (an SVG element it skipped, say); the CLI prints
    each as one line, ``vecblend: warning: FILE: what``."""


class VecblendError(Exception):
    """Base class of every error about vecblend's input or output.

    ``source`` names the file (or ``"<string>"``) the problem was found in, when known.
    """

    def __init__(self, message: str, source: str | None = None):
        self.message = message
        self.source = source
        super().__init__(f"{source}: {message}" if source else message)

    def with_source(self, source: str) -> VecblendError:
        """This error, naming ``source`` if it names no file yet (same type, same details)."""
        if self.source:
            return self
        named = type(self).__new__(type(self))  # no __init__: subclasses take other arguments
        named.__dict__.update(self.__dict__)
        named.source = source
        named.args = (f"{source}: {self.message}",)
        return named


class SVGError(VecblendError):
    """The SVG document cannot be read: malformed, hostile, too large or unsupported."""


class RenderError(VecblendError):
    """A drawing cannot be rendered (e.g. a zero-sized or gigantic canvas)."""


class OutputError(VecblendError):
    """An output file cannot be written."""


class CorrespondenceError(VecblendError):
    """No correspondence satisfies the request (bad pins, empty contours, ...)."""


class IncompatibleError(VecblendError):
    """Two outlines cannot be made compatible as asked."""


class FontError(VecblendError):
    """A font cannot be read, or has no such glyph."""


class WarpError(VecblendError):
    """A warp cannot be built or applied as asked (bad features, not invertible here)."""


class FoldoverError(WarpError):
    """A triangle-mesh warp would turn triangles over (the target mesh folds).

    ``triangles`` lists the source triangles (as index triples into the feature points)
    that fold."""

    def __init__(self, message: str, triangles: list[tuple[int, int, int]], source: str | None = None):
        super().__init__(message, source)
        self.triangles = triangles
