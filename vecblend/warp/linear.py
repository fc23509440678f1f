"""Affine and projective warps: closed form from 3 (affine) or 4 (projective) point pairs,
least squares from more.

The affine fit solves the 6 unknowns of ``x' = a x + c y + e, y' = b x + d y + f``
directly; the projective fit is the direct linear transform (DLT) of Hartley & Zisserman
(*Multiple View Geometry*, algorithm 4.2) with their point normalisation, solved by SVD, so
that 4 pairs give the exact homography and more give the algebraic least-squares one.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import WarpError
from .base import Warp, as_points

__all__ = ["AffineWarp", "ProjectiveWarp", "affine_from_points", "projective_from_points"]


class AffineWarp(Warp):
    """``x' = M @ (x, y, 1)`` with ``M`` a 2×3 matrix (SVG's ``matrix(a b c d e f)`` is
    ``[[a, c, e], [b, d, f]]``)."""

    affine = True

    def __init__(self, matrix: ArrayLike) -> None:
        m = np.asarray(matrix, dtype=np.float64)
        if m.shape == (6,):
            a, b, c, d, e, f = m
            m = np.array([[a, c, e], [b, d, f]])
        if m.shape == (3, 3):
            m = m[:2]
        if m.shape != (2, 3) or not np.all(np.isfinite(m)):
            raise ValueError(f"an affine matrix is 2x3 (or the 6 numbers of SVG's matrix()), got shape {m.shape}")
        self.matrix = m

    @property
    def svg(self) -> tuple[float, float, float, float, float, float]:
        """The 6 numbers ``(a, b, c, d, e, f)`` of SVG's ``matrix()``."""
        m = self.matrix
        return (m[0, 0], m[1, 0], m[0, 1], m[1, 1], m[0, 2], m[1, 2])

    def map(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        return p @ self.matrix[:, :2].T + self.matrix[:, 2]

    def jacobian(self, pts: ArrayLike) -> NDArray[np.float64]:
        return np.broadcast_to(self.matrix[:, :2], (len(as_points(pts)), 2, 2)).copy()

    @property
    def inverse(self) -> AffineWarp:
        a = self.matrix[:, :2]
        det = float(np.linalg.det(a))
        if abs(det) < 1e-300:
            raise WarpError("the affine map is singular (it flattens the plane): no inverse")
        ai = np.linalg.inv(a)
        return AffineWarp(np.hstack([ai, -(ai @ self.matrix[:, 2])[:, None]]))


class ProjectiveWarp(Warp):
    """``(x', y') = (H @ (x, y, 1))`` dehomogenised, ``H`` 3×3."""

    def __init__(self, h: ArrayLike) -> None:
        m = np.asarray(h, dtype=np.float64)
        if m.shape != (3, 3) or not np.all(np.isfinite(m)):
            raise ValueError(f"a homography is a finite 3x3 matrix, got shape {m.shape}")
        self.matrix = m / (m[2, 2] if abs(m[2, 2]) > 1e-12 else np.abs(m).max())

    def map(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        q = p @ self.matrix[:, :2].T + self.matrix[:, 2]
        w = q[:, 2:3]
        if np.any(np.abs(w) < 1e-300):
            raise WarpError("a point maps to infinity (it lies on the homography's vanishing line)")
        return q[:, :2] / w

    def jacobian(self, pts: ArrayLike) -> NDArray[np.float64]:
        p = as_points(pts)
        H = self.matrix
        q = p @ H[:, :2].T + H[:, 2]
        w = q[:, 2]
        J = (H[None, :2, :2] * w[:, None, None] - q[:, :2, None] * H[None, 2:3, :2]) / (w * w)[:, None, None]
        return J

    @property
    def inverse(self) -> ProjectiveWarp:
        if abs(float(np.linalg.det(self.matrix))) < 1e-300:
            raise WarpError("the homography is singular: no inverse")
        return ProjectiveWarp(np.linalg.inv(self.matrix))


def _pairs(src: ArrayLike, dst: ArrayLike, least: int, what: str) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    s, d = as_points(src, "source points"), as_points(dst, "target points")
    if len(s) != len(d):
        raise WarpError(f"{what}: {len(s)} source points but {len(d)} target points")
    if len(s) < least:
        raise WarpError(f"{what} needs at least {least} point pairs, got {len(s)}")
    return s, d


def affine_from_points(src: ArrayLike, dst: ArrayLike) -> AffineWarp:
    """The affine map taking ``src`` to ``dst``: exact for 3 pairs, least squares for more.

    >>> w = affine_from_points([(0, 0), (1, 0), (0, 1)], [(1, 1), (3, 1), (1, 2)])
    >>> w([0.5, 0.5]).round(12).tolist()
    [2.0, 1.5]
    """
    s, d = _pairs(src, dst, 3, "an affine warp")
    A = np.hstack([s, np.ones((len(s), 1))])
    if np.linalg.matrix_rank(A) < 3:
        raise WarpError("the source points are collinear: they do not fix an affine map")
    sol, *_ = np.linalg.lstsq(A, d, rcond=None)
    return AffineWarp(sol.T)


def _normaliser(p: NDArray[np.float64]) -> NDArray[np.float64]:
    c = p.mean(axis=0)
    r = float(np.sqrt(((p - c) ** 2).sum(axis=1)).mean())
    s = np.sqrt(2) / r if r > 0 else 1.0
    return np.array([[s, 0, -s * c[0]], [0, s, -s * c[1]], [0, 0, 1]])


def projective_from_points(src: ArrayLike, dst: ArrayLike) -> ProjectiveWarp:
    """The homography taking ``src`` to ``dst``: exact for 4 pairs (no three collinear),
    the normalised DLT least-squares fit for more.

    >>> w = projective_from_points([(0, 0), (1, 0), (1, 1), (0, 1)], [(0, 0), (2, 0), (2, 2), (0, 2)])
    >>> w([0.5, 0.25]).round(12).tolist()
    [1.0, 0.5]
    """
    s, d = _pairs(src, dst, 4, "a projective warp")
    Ts, Td = _normaliser(s), _normaliser(d)
    sh = np.hstack([s, np.ones((len(s), 1))]) @ Ts.T
    dh = np.hstack([d, np.ones((len(d), 1))]) @ Td.T
    rows = []
    for (x, y, w), (u, v, z) in zip(sh, dh, strict=True):
        rows.append([0, 0, 0, -z * x, -z * y, -z * w, v * x, v * y, v * w])
        rows.append([z * x, z * y, z * w, 0, 0, 0, -u * x, -u * y, -u * w])
    _, sv, vt = np.linalg.svd(np.array(rows))
    if len(sv) >= 8 and sv[7] < 1e-12 * sv[0]:
        raise WarpError("the point pairs do not fix a homography (three or more source points are collinear)")
    H = vt[-1].reshape(3, 3)
    H = np.linalg.inv(Td) @ H @ Ts
    return ProjectiveWarp(H)
