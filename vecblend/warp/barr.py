"""Barr's global deformations in the plane (A. H. Barr, *Global and local deformations of
solid primitives*, SIGGRAPH 1984), each a one-parameter family with a closed-form inverse.

- **taper**: the width across an axis scales linearly along it,
  ``x' = cx + (x - cx) * (1 + k * (y - cy) / h)``;
- **twist**: in the plane, a rotation about a centre by an angle growing with the distance
  from it (Barr's twist turns each slice by an angle growing along the axis; in 2D the
  slices are circles), ``theta = a * r / R``;
- **bend**: the strip along the x axis is wrapped around a circle of curvature ``k``
  (Barr's bend, its bending region the whole strip): the line ``y = cy`` becomes an arc of
  radius ``1 / k`` with its length kept, and lines across it stay normal to the arc.

Lengths are relative to a reference box (``center``, ``size``), normally the drawing's
bounds, so that the parameter means the same for any drawing.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ..errors import WarpError
from .base import Warp

__all__ = ["Bend", "Taper", "Twist"]


class _Boxed(Warp):
    def __init__(self, amount: float, center: tuple[float, float] = (0.0, 0.0), size: tuple[float, float] = (1.0, 1.0)):
        if not math.isfinite(amount):
            raise ValueError(f"the deformation amount must be finite, got {amount!r}")
        if not (size[0] > 0 and size[1] > 0):
            raise ValueError(f"the reference size must be positive, got {size!r}")
        self.amount = float(amount)
        self.center = np.asarray(center, dtype=np.float64)
        self.size = np.asarray(size, dtype=np.float64)

    def unmap(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        """The closed-form inverse map."""
        raise NotImplementedError

    @property
    def inverse(self) -> Warp:
        return _Inverse(self)


class _Inverse(Warp):
    """A deformation run backwards by its closed-form :meth:`_Boxed.unmap`."""

    def __init__(self, w: _Boxed) -> None:
        self.w = w

    def map(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        return self.w.unmap(q)

    @property
    def inverse(self) -> Warp:
        return self.w


class Taper(_Boxed):
    """Width scales by ``1 + k * (y - cy) / h``: ``k = 1`` doubles it at the bottom edge of
    the box (y down) and leaves the middle line alone. The scale must stay positive."""

    def _scale(self, y: NDArray[np.float64]) -> NDArray[np.float64]:
        s = 1.0 + self.amount * (y - self.center[1]) / self.size[1]
        if np.any(s <= 0):
            raise WarpError("the taper shrinks part of the drawing to nothing (scale <= 0 there)")
        return s

    def map(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        s = self._scale(p[:, 1])
        return np.stack([self.center[0] + (p[:, 0] - self.center[0]) * s, p[:, 1]], axis=1)

    def unmap(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        s = self._scale(q[:, 1])  # y is unchanged by a taper
        return np.stack([self.center[0] + (q[:, 0] - self.center[0]) / s, q[:, 1]], axis=1)


class Twist(_Boxed):
    """Rotation about ``center`` by ``a * r / R`` radians, ``R`` half the box's diagonal:
    the centre stays, the box's corners turn by ``a``."""

    def _theta(self, r: NDArray[np.float64]) -> NDArray[np.float64]:
        return self.amount * r / (0.5 * float(np.hypot(*self.size)))

    def _turn(self, p: NDArray[np.float64], sign: float) -> NDArray[np.float64]:
        d = p - self.center
        th = sign * self._theta(np.hypot(d[:, 0], d[:, 1]))  # r is kept by the rotation
        c, s = np.cos(th), np.sin(th)
        return self.center + np.stack([c * d[:, 0] - s * d[:, 1], s * d[:, 0] + c * d[:, 1]], axis=1)

    def map(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        return self._turn(p, 1.0)

    def unmap(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        return self._turn(q, -1.0)


class Bend(_Boxed):
    """The strip along x bent around a circle: ``k`` is the number of radians the box's
    width turns through (``k = pi`` bends it into a half circle; y down, so a positive
    ``k`` bends the ends downwards). Points must stay on the near side of the centre of
    curvature."""

    def _curvature(self) -> float:
        return self.amount / float(self.size[0])

    def map(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        k = self._curvature()
        if abs(k) < 1e-15:
            return p.copy()
        cx, cy = self.center
        th = k * (p[:, 0] - cx)
        r = 1.0 / k - (p[:, 1] - cy)
        if np.any(r * k <= 0):
            raise WarpError("the bend is so tight that part of the drawing passes the centre of curvature")
        return np.stack([cx + r * np.sin(th), cy + 1.0 / k - r * np.cos(th)], axis=1)

    def unmap(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        k = self._curvature()
        if abs(k) < 1e-15:
            return q.copy()
        cx, cy = self.center
        oy = cy + 1.0 / k  # the centre of curvature is (cx, oy)
        dx, dy = q[:, 0] - cx, oy - q[:, 1]
        sgn = 1.0 if k > 0 else -1.0
        r = sgn * np.hypot(dx, dy)
        th = np.arctan2(sgn * dx, sgn * dy)
        return np.stack([cx + th / k, cy + 1.0 / k - r], axis=1)
