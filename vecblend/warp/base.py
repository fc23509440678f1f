"""What every warp is: a callable on ``(n, 2)`` point arrays, with a Jacobian and, where
one exists, an inverse.

A warp is a change of coordinates (the course notes' "warping": a map of the plane given
by a few features). Subclasses implement :meth:`Warp.__call__`; the Jacobian defaults to
central differences and the inverse to Newton's method on the Jacobian, so that a warp
with no closed-form inverse still has one wherever it is locally invertible.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import WarpError

__all__ = ["Warp", "NewtonInverse", "as_points"]


def as_points(pts: ArrayLike, what: str = "points") -> NDArray[np.float64]:
    """``pts`` as a float64 ``(n, 2)`` array (one point may be given as ``(x, y)``)."""
    p = np.asarray(pts, dtype=np.float64)
    if p.ndim == 1 and p.shape == (2,):
        p = p[None]
    if p.ndim != 2 or p.shape[1] != 2:
        raise ValueError(f"{what} must be an (n, 2) array, got shape {np.shape(pts)}")
    if not np.all(np.isfinite(p)):
        raise ValueError(f"{what} must be finite")
    return p


class Warp:
    """A map of the plane. ``w(points)`` maps an ``(n, 2)`` array (or one ``(x, y)``)."""

    #: affine warps are applied to control points exactly, with no refinement
    affine: bool = False

    def map(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        raise NotImplementedError

    def __call__(self, pts: ArrayLike) -> NDArray[np.float64]:
        p = np.asarray(pts, dtype=np.float64)
        if p.shape == (2,):
            return self.map(p[None])[0]
        return self.map(as_points(p))

    def jacobian(self, pts: ArrayLike) -> NDArray[np.float64]:
        """``(n, 2, 2)``: ``J[k, i, j]`` = d out_i / d in_j at each point (central
        differences, step relative to the points' magnitude, unless a warp knows better)."""
        p = as_points(pts)
        h = 1e-6 * max(1.0, float(np.abs(p).max()) if len(p) else 1.0)
        J = np.empty((len(p), 2, 2))
        for j in range(2):
            e = np.zeros(2)
            e[j] = h
            J[:, :, j] = (self.map(p + e) - self.map(p - e)) / (2 * h)
        return J

    @property
    def inverse(self) -> Warp:
        """The inverse map: closed form where the warp has one, Newton's method otherwise."""
        return NewtonInverse(self)


class NewtonInverse(Warp):
    """The inverse of a warp by Newton's method from the point itself: converges where the
    warp is smooth and locally invertible; raises :class:`WarpError` where it does not."""

    def __init__(self, warp: Warp, tolerance: float = 1e-10, iterations: int = 50) -> None:
        self.warp = warp
        self.tolerance = tolerance
        self.iterations = iterations

    def map(self, y: NDArray[np.float64]) -> NDArray[np.float64]:
        x = y.copy()
        scale = max(1.0, float(np.abs(y).max()) if len(y) else 1.0)
        for _ in range(self.iterations):
            r = self.warp.map(x) - y
            if len(r) == 0 or float(np.abs(r).max()) <= self.tolerance * scale:
                return x
            J = self.warp.jacobian(x)
            det = J[:, 0, 0] * J[:, 1, 1] - J[:, 0, 1] * J[:, 1, 0]
            if np.any(np.abs(det) < 1e-300):
                break
            dx = (J[:, 1, 1] * r[:, 0] - J[:, 0, 1] * r[:, 1]) / det
            dy = (-J[:, 1, 0] * r[:, 0] + J[:, 0, 0] * r[:, 1]) / det
            x = x - np.stack([dx, dy], axis=1)
        raise WarpError("the warp cannot be inverted here (it folds, or Newton's method did not converge)")

    @property
    def inverse(self) -> Warp:
        return self.warp
