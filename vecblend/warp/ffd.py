"""Free-form deformation (Sederberg & Parry, SIGGRAPH 1986) in the plane.

A lattice of ``(l + 1) × (m + 1)`` control points spans a box; a point with local box
coordinates ``(s, t)`` in [0, 1]² maps to ``Σ_i Σ_j B_i^l(s) B_j^m(t) P_ij`` (eq. 2 of the
paper, one dimension fewer), with ``B`` the Bernstein polynomials. The undisplaced lattice
(``P_ij`` evenly spaced) is the identity; moving control points bends the plane smoothly.
Points outside the box follow the same polynomials (extrapolation), as the paper allows.
"""

from __future__ import annotations

from math import comb

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import WarpError
from .base import Warp, as_points

__all__ = ["FreeFormDeformation"]


def _bernstein(n: int, u: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(len(u), n + 1)``: B_i^n(u)."""
    i = np.arange(n + 1)
    c = np.array([comb(n, k) for k in i], dtype=np.float64)
    return c * u[:, None] ** i * (1 - u[:, None]) ** (n - i)


def _bernstein_d(n: int, u: NDArray[np.float64]) -> NDArray[np.float64]:
    """Derivatives of the Bernstein basis: n (B_{i-1}^{n-1} - B_i^{n-1})."""
    if n == 0:
        return np.zeros((len(u), 1))
    b = _bernstein(n - 1, u)
    out = np.zeros((len(u), n + 1))
    out[:, 1:] += b
    out[:, :-1] -= b
    return n * out


class FreeFormDeformation(Warp):
    """FFD over the box ``(x, y, w, h)`` with ``points`` the ``(rows, cols, 2)`` lattice
    (rows along y, columns along x). :meth:`lattice` gives the identity lattice to edit."""

    def __init__(self, box: tuple[float, float, float, float], points: ArrayLike) -> None:
        x, y, w, h = (float(v) for v in box)
        if not (w > 0 and h > 0):
            raise WarpError(f"the lattice box must have positive size, got {box!r}")
        P = np.asarray(points, dtype=np.float64)
        if P.ndim != 3 or P.shape[2] != 2 or P.shape[0] < 2 or P.shape[1] < 2:
            raise WarpError(f"the lattice must be (rows, cols, 2) with at least 2 x 2 points, got shape {P.shape}")
        if not np.all(np.isfinite(P)):
            raise WarpError("the lattice points must be finite")
        self.box = (x, y, w, h)
        self.points = P

    @staticmethod
    def lattice(box: tuple[float, float, float, float], rows: int, cols: int) -> NDArray[np.float64]:
        """The evenly spaced ``(rows, cols, 2)`` lattice over ``box``: the identity FFD."""
        x, y, w, h = box
        gx, gy = np.meshgrid(np.linspace(x, x + w, cols), np.linspace(y, y + h, rows))
        return np.stack([gx, gy], axis=-1)

    def _local(self, p: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        x, y, w, h = self.box
        return (p[:, 0] - x) / w, (p[:, 1] - y) / h

    def map(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        s, t = self._local(p)
        rows, cols = self.points.shape[:2]
        bs, bt = _bernstein(cols - 1, s), _bernstein(rows - 1, t)
        return np.einsum("ni,nj,jid->nd", bs, bt, self.points)

    def jacobian(self, pts: ArrayLike) -> NDArray[np.float64]:
        p = as_points(pts)
        s, t = self._local(p)
        rows, cols = self.points.shape[:2]
        bs, bt = _bernstein(cols - 1, s), _bernstein(rows - 1, t)
        ds, dt = _bernstein_d(cols - 1, s), _bernstein_d(rows - 1, t)
        _, _, w, h = self.box
        jx = np.einsum("ni,nj,jid->nd", ds, bt, self.points) / w
        jy = np.einsum("ni,nj,jid->nd", bs, dt, self.points) / h
        return np.stack([jx, jy], axis=2)
