"""Timing: easing functions, and separate schedules for shape and paint.

The course notes (Gomes et al., ch. "Morphing") separate the geometric blend from the
attribute blend, each on its own curve: their practical template keeps colour nearly
still at both ends and changes it fast in the middle, while the shape moves steadily.

Easings: ``linear``, ``ease``, ``ease-in``, ``ease-out``, ``ease-in-out`` (the CSS
definitions), ``cubic-bezier(x1, y1, x2, y2)`` (CSS Easing 1 §2.2: x1, x2 in [0, 1]),
``steps(n)`` / ``steps(n, start|end|jump-none|jump-both)``, and ``smoothstep``.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Callable, Union

__all__ = ["Easing", "easing", "Schedule", "TEMPLATE", "EASING_NAMES"]

Easing = Callable[[float], float]
EASING_NAMES = ("linear", "ease", "ease-in", "ease-out", "ease-in-out", "smoothstep", "cubic-bezier(...)", "steps(...)")

_CSS = {
    "ease": (0.25, 0.1, 0.25, 1.0),
    "ease-in": (0.42, 0.0, 1.0, 1.0),
    "ease-out": (0.0, 0.0, 0.58, 1.0),
    "ease-in-out": (0.42, 0.0, 0.58, 1.0),
}


def cubic_bezier(x1: float, y1: float, x2: float, y2: float) -> Easing:
    """The CSS cubic-bezier timing function: y at the parameter where x(s) = t."""
    if not (0.0 <= x1 <= 1.0 and 0.0 <= x2 <= 1.0):
        raise ValueError(f"cubic-bezier x values must be in [0, 1], got {x1}, {x2}")

    def bez(p1: float, p2: float, s: float) -> float:
        u = 1.0 - s
        return 3 * u * u * s * p1 + 3 * u * s * s * p2 + s**3

    def f(t: float) -> float:
        if t <= 0.0 or t >= 1.0:
            return 0.0 if t <= 0.0 else 1.0
        lo, hi = 0.0, 1.0  # x(s) is monotone for x1, x2 in [0, 1]: bisection is safe
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if bez(x1, x2, mid) < t:
                lo = mid
            else:
                hi = mid
        return bez(y1, y2, 0.5 * (lo + hi))

    return f


def steps(n: int, position: str = "end") -> Easing:
    if n < 1 or (position == "jump-none" and n < 2):
        raise ValueError(f"steps() needs a positive count (2 or more for jump-none), got {n}")
    jumps = {"end": n, "jump-end": n, "start": n, "jump-start": n, "jump-none": n - 1, "jump-both": n + 1}
    if position not in jumps:
        raise ValueError(f"{position!r} is not a steps() position, must be one of {', '.join(jumps)}")

    def f(t: float) -> float:
        if t <= 0.0 or t >= 1.0:
            return 0.0 if t <= 0.0 else 1.0
        k = math.floor(t * n)
        if position in ("start", "jump-start", "jump-both"):
            k += 1
        return min(max(k / jumps[position], 0.0), 1.0)

    return f


def easing(spec: Union[str, Easing, None]) -> Easing:
    """An easing function from a CSS-like name, or a callable as it is.

    >>> round(easing("ease-in-out")(0.25), 4), easing("steps(4)")(0.3)
    (0.1292, 0.25)
    """
    if spec is None:
        return lambda t: t
    if callable(spec):
        return spec
    s = spec.strip().lower()
    if s == "linear":
        return lambda t: t
    if s == "smoothstep":
        return lambda t: t * t * (3 - 2 * t)
    if s in _CSS:
        return cubic_bezier(*_CSS[s])
    m = re.fullmatch(r"cubic-bezier\(\s*([^,]+),([^,]+),([^,]+),([^,)]+)\)", s)
    if m:
        try:
            vals = [float(v) for v in m.groups()]
        except ValueError:
            raise ValueError(f"cubic-bezier() takes four numbers, got {spec!r}") from None
        return cubic_bezier(*vals)
    m = re.fullmatch(r"steps\(\s*(\d+)\s*(?:,\s*([a-z-]+)\s*)?\)", s)
    if m:
        return steps(int(m.group(1)), m.group(2) or "end")
    raise ValueError(f"{spec!r} is not a valid easing, must be one of {', '.join(EASING_NAMES)}")


@dataclass(frozen=True)
class Schedule:
    """When shape and paint change: each maps the morph's t to its own progress.

    ``Schedule(shape="ease-in-out")`` eases the shape; ``TEMPLATE`` is the course notes'
    practical template (steady shape, paint slow at both ends and fast in the middle).
    """

    shape: Union[str, Easing, None] = "linear"
    paint: Union[str, Easing, None] = "linear"
    #: how fast the features move in a feature-driven morph (``None``: as the shape)
    warp: Union[str, Easing, None] = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "_shape", easing(self.shape))
        object.__setattr__(self, "_paint", easing(self.paint))
        object.__setattr__(self, "_warp", easing(self.warp) if self.warp is not None else self._shape)  # type: ignore[attr-defined]

    def shape_t(self, t: float) -> float:
        """Shape progress; may leave [0, 1] for easings that overshoot (a "back" ease)."""
        return float(self._shape(t)) if 0.0 < t < 1.0 else t  # type: ignore[attr-defined]

    def warp_t(self, t: float) -> float:
        """Feature progress (the warp's own timing); clamped to [0, 1]."""
        return _clamp(self._warp(t)) if 0.0 < t < 1.0 else t  # type: ignore[attr-defined]

    def paint_t(self, t: float) -> float:
        return _clamp(self._paint(t)) if 0.0 < t < 1.0 else t  # type: ignore[attr-defined]


def _clamp(v: float) -> float:
    return 0.0 if v < 0.0 else 1.0 if v > 1.0 else float(v)


TEMPLATE = Schedule(shape="linear", paint="cubic-bezier(0.7, 0, 0.3, 1)")
