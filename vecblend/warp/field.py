"""Field morphing from pairs of oriented line segments (Beier & Neely, *Feature-based image
metamorphosis*, SIGGRAPH 1992), used here to move geometry forwards.

For one feature, a point X has coordinates relative to the source segment PQ:
``u = (X - P)·(Q - P) / |Q - P|²`` along it and ``v = (X - P)·perp(Q - P) / |Q - P|`` across
it (the paper's eqs. 1–2), and maps to ``X' = P' + u (Q' - P') + v perp(Q' - P') / |Q' - P'|``
on the target segment (eq. 3). With several features each displacement ``X' - X`` is
weighted by ``(length^p / (a + dist))^b`` (eq. 4: ``dist`` the distance from X to the
source segment, ``length`` its length) and the weighted mean is applied. The paper maps
destination pixels back to the source; a drawing is moved forwards, so the roles of the
two sets are the other way round, which is the same formula.

``a`` → 0 makes each segment map exactly onto its partner (points on a feature have weight
infinity for it); ``b`` sets how fast the influence falls off, ``p`` how much longer lines
count. The map has no closed-form inverse: :attr:`inverse` is Newton's method (see
:class:`~vecblend.warp.base.NewtonInverse`); swapping the two sets gives the paper's own
approximate inverse, :meth:`FieldWarp.swapped`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..config import FIELD_A, FIELD_B, FIELD_P
from ..errors import WarpError
from .base import Warp

__all__ = ["FieldWarp"]


def _segments(lines: ArrayLike, what: str) -> NDArray[np.float64]:
    s = np.asarray(lines, dtype=np.float64)
    if s.ndim != 3 or s.shape[1:] != (2, 2):
        raise WarpError(f"{what} must be a list of segments ((x0, y0), (x1, y1)), got shape {np.shape(lines)}")
    if not np.all(np.isfinite(s)):
        raise WarpError(f"{what} must be finite")
    if np.any(np.hypot(*(s[:, 1] - s[:, 0]).T) == 0):
        raise WarpError(f"{what}: a feature segment has zero length")
    return s


def _perp(d: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.stack([-d[..., 1], d[..., 0]], axis=-1)


class FieldWarp(Warp):
    """The Beier–Neely field warp taking segments ``src[i]`` onto ``dst[i]``."""

    def __init__(self, src: ArrayLike, dst: ArrayLike, *, a: float = FIELD_A, b: float = FIELD_B, p: float = FIELD_P) -> None:
        self.src = _segments(src, "source segments")
        self.dst = _segments(dst, "target segments")
        if len(self.src) != len(self.dst) or len(self.src) == 0:
            raise WarpError(f"a field warp needs matching segment lists, got {len(self.src)} and {len(self.dst)}")
        if a < 0 or b < 0:
            raise ValueError(f"the field warp constants a and b must be >= 0, got a={a}, b={b}")
        self.a, self.b, self.p = float(a), float(b), float(p)

    def swapped(self) -> FieldWarp:
        """The field warp the other way (the paper's approximate inverse)."""
        return FieldWarp(self.dst, self.src, a=self.a, b=self.b, p=self.p)

    def map(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        P, Q = self.src[:, 0], self.src[:, 1]
        P2, Q2 = self.dst[:, 0], self.dst[:, 1]
        d, d2 = Q - P, Q2 - P2
        L, L2 = np.hypot(d[:, 0], d[:, 1]), np.hypot(d2[:, 0], d2[:, 1])
        rel = x[:, None, :] - P[None]  # (n, k, 2)
        u = (rel * d[None]).sum(-1) / (L * L)[None]
        v = (rel * _perp(d)[None]).sum(-1) / L[None]
        xt = P2[None] + u[..., None] * d2[None] + v[..., None] * (_perp(d2) / L2[:, None])[None]
        disp = xt - x[:, None, :]
        # distance to the segment: |v| within it, to the nearer end beyond
        dist = np.where(u < 0, np.hypot(*(x[:, None, :] - P[None]).transpose(2, 0, 1)),
                        np.where(u > 1, np.hypot(*(x[:, None, :] - Q[None]).transpose(2, 0, 1)), np.abs(v)))
        with np.errstate(divide="ignore", invalid="ignore"):
            w = (L[None] ** self.p / (self.a + dist)) ** self.b
        on = ~np.isfinite(w)  # a = 0 and the point lies on a feature: that feature decides
        if np.any(on):
            w = np.where(on, 1.0, np.where(on.any(axis=1, keepdims=True), 0.0, w))
        total = w.sum(axis=1)
        if np.any(total <= 0):
            raise WarpError("a point has no weight from any feature (a = 0 and b too large?)")
        return x + (w[..., None] * disp).sum(axis=1) / total[:, None]
