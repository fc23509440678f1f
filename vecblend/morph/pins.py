"""Pins: places of A the caller says go to places of B.

One format for the library (``morph(pins=...)``) and the command line (``--pins P.json``)::

    {"pins": [
        {"a": [120, 54], "b": [120, 18]},
        {"a": [20, 85], "b": [18, 92], "shape": 0, "contour": 0},
        {"a": 3, "b": 8, "shape": 0, "contour": 0}
    ]}

``a`` and ``b`` are points in A's and B's drawing coordinates, or node indices (counting the
path's nodes as drawn, from 0 at its first ``M``). A pin applies to one contour of A: the
one named by ``shape`` (A's shape index) and ``contour`` (its contour index), or, when not
named, the contour of A its ``a`` point lies on (within 3% of that contour's diagonal; the
nearest when several). Its ``b`` is on that contour's partner in B. Index pins need
``contour`` (and ``shape`` when A has more than one). A pin that matches no contour is an
error naming it. A bare list of pins, and pins written as pairs ``[[xa, ya], [xb, yb]]``,
are accepted too.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Union

from .. import config
from ..errors import CorrespondenceError
from ..io import read_json

__all__ = ["Pin", "as_pins", "read_pins"]

Place = Union[tuple[float, float], int]


@dataclass(frozen=True)
class Pin:
    """One pin (see the module docstring). ``index``: its place in the caller's list (for
    messages). ``required``: a pin that matches no contour is an error (feature points,
    which need not lie on any contour, are not required)."""

    a: Place
    b: Place
    shape: int | None = None
    contour: int | None = None
    index: int = 0
    required: bool = True

    def describe(self) -> str:
        where = "" if self.contour is None else f" (shape {self.shape or 0}, contour {self.contour})"
        return f"pin {self.index} ({_fmt(self.a)} -> {_fmt(self.b)}){where}"


def _fmt(p: Place) -> str:
    return f"node {p}" if isinstance(p, int) else f"({p[0]:g}, {p[1]:g})"


def _place(v: Any, what: str) -> Place:
    if isinstance(v, bool):
        raise CorrespondenceError(f"{what} must be a point [x, y] or a node index, got {v!r}")
    if isinstance(v, int):
        if v < 0:
            raise CorrespondenceError(f"{what}: a node index cannot be negative, got {v}")
        return v
    try:
        x, y = (float(c) for c in v)
    except (TypeError, ValueError):
        raise CorrespondenceError(f"{what} must be a point [x, y] or a node index, got {v!r}") from None
    if not (abs(x) < float("inf") and abs(y) < float("inf")):
        raise CorrespondenceError(f"{what} must be finite, got {v!r}")
    return (x, y)


def _optional_index(v: Any, what: str) -> int | None:
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, int) or v < 0:
        raise CorrespondenceError(f"{what} must be a non-negative integer, got {v!r}")
    return v


def as_pins(pins: object) -> list[Pin]:
    """The caller's pins as :class:`Pin` records, checked: a list of Pins, of dicts
    (``a``, ``b``, optional ``shape``, ``contour``), of point pairs, or a dict with a
    ``pins`` list; None for none."""
    if pins is None:
        return []
    if isinstance(pins, dict):
        if set(pins) - {"pins"}:
            raise CorrespondenceError(f"a pins object has one key, 'pins'; got {sorted(pins)}")
        pins = pins.get("pins", [])
    try:
        items = list(pins)  # type: ignore[call-overload]
    except TypeError:
        raise CorrespondenceError(f"pins must be a list, got {type(pins).__name__}") from None
    out: list[Pin] = []
    for k, item in enumerate(items):
        what = f"pin {k}"
        if isinstance(item, Pin):
            out.append(Pin(item.a, item.b, item.shape, item.contour, k, item.required))
            continue
        if isinstance(item, dict):
            bad = set(item) - {"a", "b", "shape", "contour"}
            if bad or "a" not in item or "b" not in item:
                raise CorrespondenceError(f"{what}: keys are 'a', 'b' and optionally 'shape', 'contour'; "
                                          f"got {sorted(item)}")
            a, b = _place(item["a"], f"{what} 'a'"), _place(item["b"], f"{what} 'b'")
            shape = _optional_index(item.get("shape"), f"{what} 'shape'")
            contour = _optional_index(item.get("contour"), f"{what} 'contour'")
        else:
            try:
                pa, pb = item
            except (TypeError, ValueError):
                raise CorrespondenceError(f"{what} must be {{'a': ..., 'b': ...}} or a pair of points, "
                                          f"got {item!r}") from None
            a, b = _place(pa, f"{what} 'a'"), _place(pb, f"{what} 'b'")
            shape = contour = None
        if (isinstance(a, int) or isinstance(b, int)) and contour is None:
            raise CorrespondenceError(f"{what}: a node index needs the 'contour' it counts on")
        out.append(Pin(a, b, shape, contour, k))
    return out


def read_pins(path: str | os.PathLike[str]) -> list[Pin]:
    """Pins from a JSON file (the module docstring's format)."""
    src = os.fspath(path)
    data = read_json(src, config.MAX_JSON_BYTES, CorrespondenceError, "a pins file")
    try:
        return as_pins(data)
    except CorrespondenceError as e:
        raise e.with_source(src) from None
