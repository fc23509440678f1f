"""Corresponding features marked on two drawings: points and oriented line segments.

The feature file (JSON) lists pairs, the first of each on drawing A (or the warp's
source), the second on B (the target), in drawing coordinates::

    {
      "points": [[[120, 80], [131, 76]], ...],
      "lines":  [[[[100, 60], [140, 60]], [[108, 55], [150, 58]]], ...],
      "warp": "field"
    }

``warp`` picks how features move the plane: ``"field"`` (Beier & Neely; needs at least
one line; points are added as short crosses of two lines), ``"mesh"`` (triangles over the
points and line ends; lines become mesh edges) — default: field when there are lines.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..config import MAX_JSON_BYTES
from ..errors import WarpError
from ..io import read_json
from .base import Warp
from .field import FieldWarp
from .mesh import MeshWarp

__all__ = ["Features", "read_features"]

KINDS = ("field", "mesh")


@dataclass(frozen=True)
class Features:
    """Point pairs ``(k, 2, 2)`` (``[:, 0]`` on A, ``[:, 1]`` on B) and segment pairs
    ``(k, 2, 2, 2)`` (``[:, 0]`` the segment on A, ``[:, 1]`` on B)."""

    points: NDArray[np.float64]
    lines: NDArray[np.float64]
    kind: str = "field"

    def __post_init__(self) -> None:
        p = np.asarray(self.points, dtype=np.float64).reshape(-1, 2, 2)
        q = np.asarray(self.lines, dtype=np.float64).reshape(-1, 2, 2, 2)
        if not (np.all(np.isfinite(p)) and np.all(np.isfinite(q))):
            raise WarpError("feature coordinates must be finite")
        if len(p) + len(q) == 0:
            raise WarpError("no features: give at least one point pair or line pair")
        if self.kind not in KINDS:
            raise WarpError(f"unknown feature warp {self.kind!r}: use one of {', '.join(KINDS)}")
        if self.kind == "field" and len(q) == 0:
            object.__setattr__(self, "kind", "mesh")
        for side, name in ((0, "A"), (1, "B")):
            d = q[:, side, 1] - q[:, side, 0]
            zero = np.flatnonzero(np.hypot(d[:, 0], d[:, 1]) == 0) if len(q) else np.zeros(0, dtype=np.intp)
            if len(zero):
                raise WarpError(f"line {int(zero[0])} has zero length on {name}")
        if self.kind == "mesh" and len(p) + 2 * len(q) < 3:
            raise WarpError("a mesh warp needs at least 3 feature points (line ends count)")
        object.__setattr__(self, "points", p)
        object.__setattr__(self, "lines", q)

    def side(self, s: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The points and segments on one side (0: A, 1: B)."""
        return self.points[:, s], self.lines[:, s]

    def at(self, t: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The features interpolated to time t: points on straight lines; each segment by
        its centre, length and direction (the shorter way round), as Beier & Neely
        recommend over moving the end points, which would shrink a turning line."""
        (pa, la), (pb, lb) = self.side(0), self.side(1)
        if t == 0.0:
            return pa, la
        if t == 1.0:
            return pb, lb
        ca, cb = la.mean(axis=1), lb.mean(axis=1)
        da, db = la[:, 1] - la[:, 0], lb[:, 1] - lb[:, 0]
        na, nb = np.hypot(da[:, 0], da[:, 1]), np.hypot(db[:, 0], db[:, 1])
        aa, ab = np.arctan2(da[:, 1], da[:, 0]), np.arctan2(db[:, 1], db[:, 0])
        turn = (ab - aa + np.pi) % (2 * np.pi) - np.pi
        ang, half = aa + t * turn, 0.5 * ((1 - t) * na + t * nb)
        c = (1 - t) * ca + t * cb
        h = np.stack([np.cos(ang), np.sin(ang)], axis=1) * half[:, None]
        return (1 - t) * pa + t * pb, np.stack([c - h, c + h], axis=1)

    def warp(self, side: int, t: float) -> Warp:
        """The warp taking side ``side``'s features to the features at time t."""
        p0, l0 = self.side(side)
        p1, l1 = self.at(t)
        return make_warp(p0, l0, p1, l1, self.kind)

    def pin_points(self) -> NDArray[np.float64]:
        """``(k, 2, 2)`` point pairs the correspondence should respect: the points and the
        end points of the lines."""
        ends = self.lines.transpose(0, 2, 1, 3).reshape(-1, 2, 2)  # (line, end) -> (A, B)
        return np.concatenate([self.points, ends]) if len(ends) else self.points

    def swapped(self) -> Features:
        return Features(self.points[:, ::-1], self.lines[:, ::-1], self.kind)


def _cross(p: NDArray[np.float64], size: float) -> NDArray[np.float64]:
    """Two short perpendicular segments through each point, for a field warp."""
    out = []
    for x, y in p:
        out.append([[x - size, y], [x + size, y]])
        out.append([[x, y - size], [x, y + size]])
    return np.array(out).reshape(-1, 2, 2)


def make_warp(p0, l0, p1, l1, kind: str) -> Warp:
    """The warp from features (points p0, segments l0) to (p1, l1)."""
    if kind == "mesh":
        return MeshWarp(p0, p1, src_lines=l0, dst_lines=l1)
    if len(p0):
        span = np.concatenate([p0.reshape(-1, 2), l0.reshape(-1, 2)])
        size = 0.01 * float(np.hypot(*(span.max(axis=0) - span.min(axis=0)))) or 1.0
        # the cross moves rigidly with its point: translate the same cross
        l0 = np.concatenate([l0, _cross(p0, size)])
        l1 = np.concatenate([l1, _cross(p1, size)])
    return FieldWarp(l0, l1)


def _pairs(v: Any, shape: tuple[int, ...], what: str, source: str) -> NDArray[np.float64]:
    try:
        a = np.asarray(v if v is not None else [], dtype=np.float64)
    except (TypeError, ValueError):
        raise WarpError(f'"{what}" must hold numbers', source) from None
    if a.size == 0:
        return np.zeros((0, *shape))
    if a.shape[1:] != shape:
        raise WarpError(f'"{what}" entries must have shape {list(shape)}, got {list(a.shape[1:])}', source)
    return a


def read_features(path: str | os.PathLike[str]) -> Features:
    """Read a feature file (see the module notes); errors name the file."""
    src = os.fspath(path)
    doc = read_json(src, MAX_JSON_BYTES, WarpError, "a feature file")
    if not isinstance(doc, dict):
        raise WarpError('a feature file is a JSON object with "points" and/or "lines"', src)
    unknown = set(doc) - {"points", "lines", "warp"}
    if unknown:
        raise WarpError(f"unknown keys {sorted(unknown)}", src)
    points = _pairs(doc.get("points"), (2, 2), "points", src)
    lines = _pairs(doc.get("lines"), (2, 2, 2), "lines", src)
    kind = doc.get("warp", "field")
    try:
        return Features(points, lines, kind if isinstance(kind, str) else repr(kind))
    except WarpError as e:
        raise e.with_source(src) from None
