"""Morphing whole drawings: a plan, computed once, then sampled at any t.

- :mod:`.plan` pairs shapes and contours, matches them and makes them compatible, and
  returns a :class:`~.plan.MorphPlan` (stacked arrays and small records);
- :mod:`.sample` holds :class:`~.sample.Morph`, which samples a plan (``at``, ``frames``),
  and :func:`~.sample.morph`, which makes one;
- :mod:`.transfer` rebuilds other masters by a plan's recipes.

Nothing is imported until it is used: the stages need numba (through the correspondence
kernels) and ``import vecblend`` loads this package, so that ``vecblend.morph`` stays the
function (see vecblend/__init__.py).
"""

from __future__ import annotations

from typing import Any

_LAZY = {
    "morph": "sample", "Morph": "sample", "Frame": "sample", "PATH_MODELS": "sample",
    "MorphPlan": "plan", "ShapePlan": "plan", "ContourPlan": "plan", "FromContour": "plan", "AtPoint": "plan",
    "plan_morph": "plan", "transfer": "transfer",
}

__all__ = sorted(_LAZY)


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(f"{__name__}.{_LAZY[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))
