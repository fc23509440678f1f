"""Alignment before matching: how drawing B sits relative to drawing A.

The course notes split a morph into an alignment and a blend. When B is A turned,
stretched or moved, the least-work model's travel term — how far each vertex must go to
its partner — is measured in the wrong frame: the cheapest "travel" pairs the points that
happen to lie near each other on the canvas, not the points that belong together. So the
plan first estimates an affine map carrying A onto B, and matches A *so carried* against
B; the pieces it cuts are still cut from A itself, so the blend's ends are exactly A and B.

The estimate (:func:`estimate_alignment`):

1. Area moments of both shapes (outlines count positive, holes negative), which an affine
   map carries exactly: centroid to centroid, covariance ``Σ_B = M Σ_A Mᵀ``. After
   whitening (``Σ^{-1/2}``) the two differ by a rotation only, unknown; it is searched in
   10° steps by the chamfer distance between points spaced evenly along the outlines.
2. The best few rotations are refined by an affine ICP (iterated closest points, each
   round a least-squares affine fit over the nearest-point pairs of both directions).
3. A map is kept only when it carries A onto B closely (``config.ALIGN_RESIDUAL`` of B's
   diagonal): two different drawings are left unaligned, as before. Where several maps
   fit (a bar turned 90° is also the bar squashed; a square fits at four turns), the one a
   designer would animate wins: least stretch, then least turn (:func:`pose_cost`). A
   turn beyond ``config.ALIGN_MAX_TURN`` is not an alignment a designer means (a square
   with its hole moved across reads as the hole moving, not the square turned over).

The result is an :class:`Alignment`: the map, its polar decomposition (turn and
stretches), and how well it fits.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal, Sequence

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..geometry.polygon import area_moments, even_points, shifted_copy
from ..model import Affine

__all__ = ["Alignment", "ALIGNMENTS", "estimate_alignment", "pose_cost", "polar", "NO_ALIGNMENT"]

ALIGNMENTS = ("auto", "match", "none")
AlignKind = Literal["affine", "none"]


@dataclass(frozen=True)
class Alignment:
    """An affine map carrying A onto B, or none.

    ``matrix``: ``(a, b, c, d, e, f)`` as :data:`vecblend.model.Affine` (``x' = a x + c y +
    e``, ``y' = b x + d y + f``). ``angle``: the turn of its polar decomposition ``M = R S``
    (radians); ``stretch``: the eigenvalues of ``S``. ``residual``: the RMS distance left
    between A so carried and B, over B's diagonal."""

    kind: AlignKind
    matrix: Affine
    angle: float
    stretch: tuple[float, float]
    residual: float

    @property
    def aligned(self) -> bool:
        return self.kind != "none"


NO_ALIGNMENT = Alignment("none", (1.0, 0.0, 0.0, 1.0, 0.0, 0.0), 0.0, (1.0, 1.0), float("nan"))


def polar(m: NDArray[np.float64]) -> tuple[float, NDArray[np.float64]]:
    """``M = R(θ) S`` with ``S`` symmetric positive definite: (θ, S). ``M`` must keep
    orientation (positive determinant)."""
    u, sv, vt = np.linalg.svd(m)
    r = u @ vt
    s = vt.T @ np.diag(sv) @ vt
    return float(np.arctan2(r[1, 0], r[0, 0])), s


def pose_cost(m: NDArray[np.float64]) -> float:
    """How far a linear map is from a plain move, as a designer weighs it: the log of its
    anisotropy (a squash) counts twice its turn in radians, so a bar turned a quarter is
    read as turned, not squashed, while a small squash beats a large turn."""
    theta, s = polar(m)
    ev = np.linalg.eigvalsh(s)
    return float(2.0 * abs(np.log(ev[1] / ev[0])) + abs(theta))


def _sqrtm(s: NDArray[np.float64]) -> NDArray[np.float64]:
    w, v = np.linalg.eigh(s)
    return (v * np.sqrt(np.maximum(w, 0.0))) @ v.T


def _rot(theta: NDArray[np.float64] | float) -> NDArray[np.float64]:
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s], [s, c]])


_TURNS = np.stack([_rot(t) for t in np.radians(np.arange(0.0, 360.0, config.ALIGN_STEP_DEGREES))])


def _fit(src: NDArray[np.float64], dst: NDArray[np.float64]) -> NDArray[np.float64]:
    """Least-squares affine (2, 3) taking src onto dst."""
    x = np.column_stack([src, np.ones(len(src))])
    sol = np.asarray(np.linalg.lstsq(x, dst, rcond=None)[0], dtype=np.float64)
    return sol.T


def _icp(m: NDArray[np.float64], pa: NDArray[np.float64], pb: NDArray[np.float64], da: NDArray[np.float64],
         db: NDArray[np.float64], tree_a, tree_b, rounds: int, give_up: float) -> tuple[NDArray[np.float64], float]:
    """Refine the affine ``m`` (2, 3) carrying A onto B; also the RMS of the closest-point
    distances left, both ways. ``pa``, ``pb``: points along each outline; ``da``, ``db``:
    four times as many, the outlines the points are measured to (``tree_a``, ``tree_b``:
    their k-d trees; B's points are taken back to A's frame to find their nearest). Stops
    early once the fit stops improving, or is still above ``give_up`` after two rounds."""
    rms = float("inf")
    for k in range(rounds + 1):
        lin, off = m[:, :2], m[:, 2]
        d_ab, j = tree_b.query(pa @ lin.T + off)
        _, i = tree_a.query((pb - off) @ np.linalg.inv(lin).T)
        d_ba = np.hypot(*(da[i] @ lin.T + off - pb).T)
        last, rms = rms, float(np.sqrt((np.sum(d_ab**2) + np.sum(d_ba**2)) / (len(pa) + len(pb))))
        if k == rounds or rms > 0.999 * last or (k >= 2 and rms > give_up):
            break
        new = _fit(np.vstack([pa, da[i]]), np.vstack([db[j], pb]))
        if np.linalg.det(new[:, :2]) <= 0:
            break
        m = new
    return m, min(rms, last)


def estimate_alignment(polys_a: Sequence[NDArray[np.float64]], polys_b: Sequence[NDArray[np.float64]],
                       signs_a: Sequence[float], signs_b: Sequence[float], closed_a: Sequence[bool],
                       closed_b: Sequence[bool], moments: tuple[Any, Any] | None = None) -> Alignment:
    """The affine map carrying shape A onto shape B, or :data:`NO_ALIGNMENT` when none fits
    (see the module docstring). ``polys_*``: the shapes' contours flattened; ``signs_*``:
    +1 for an outline, -1 for a hole; ``closed_*``: whether each is closed; ``moments``:
    both shapes' :func:`~vecblend.geometry.polygon.area_moments` with those signs, when the
    caller has them already."""
    if not polys_a or not polys_b:
        return NO_ALIGNMENT
    shift = shifted_copy(polys_a, polys_b) if list(closed_a) == list(closed_b) else None
    if shift is not None:  # B is A moved: the plainest of all maps fits it exactly
        return Alignment("affine", (1.0, 0.0, 0.0, 1.0, float(shift[0]), float(shift[1])), 0.0, (1.0, 1.0), 0.0)
    from scipy.spatial import cKDTree

    (area_a, ca, sa), (area_b, cb, sb) = moments or (area_moments(polys_a, signs_a), area_moments(polys_b, signs_b))
    if area_a > 0 and area_b > 0:
        # the first affine moment invariant, det Σ / area² (Flusser & Suk), is the same for
        # A and any affine image of it: a cheap "no" for most pairs of different drawings
        ia, ib = np.linalg.det(sa) / area_a**2, np.linalg.det(sb) / area_b**2
        if ia <= 0 or ib <= 0 or abs(np.log(ia / ib)) > config.ALIGN_INVARIANT:
            return NO_ALIGNMENT
    da = even_points(polys_a, closed_a, count=4 * config.ALIGN_POINTS)
    db = even_points(polys_b, closed_b, count=4 * config.ALIGN_POINTS)
    pa, pb = da[::4], db[::4]
    diag = float(np.hypot(*np.ptp(pb, axis=0)))
    if diag <= 0 or float(np.hypot(*np.ptp(pa, axis=0))) <= 0:
        return NO_ALIGNMENT
    if not (area_a > 0 and area_b > 0):  # strokes: the moments of the outline points
        ca, cb = pa.mean(axis=0), pb.mean(axis=0)
        sa, sb = np.cov(pa.T), np.cov(pb.T)
    scale = diag**2
    if min(np.linalg.eigvalsh(sa)[0] / max(np.linalg.eigvalsh(sa)[1], 1e-300),
           np.linalg.eigvalsh(sb)[0] / max(np.linalg.eigvalsh(sb)[1], 1e-300)) < 1e-6 or np.trace(sb) < 1e-12 * scale:
        return NO_ALIGNMENT  # a line: no second axis to align
    ra, rb = _sqrtm(sa), _sqrtm(sb)
    ra_inv = np.linalg.inv(ra)
    lin = np.einsum("ij,tjk,kl->til", rb, _TURNS, ra_inv)  # (T, 2, 2)
    tree_b = cKDTree(db)
    sub = pa[:: max(1, len(pa) // 48)]
    moved = np.einsum("tij,nj->tni", lin, sub - ca) + cb
    limit = config.ALIGN_RESIDUAL * diag
    # distances beyond the bound are only counted as the bound: a turn that far off is out
    d, _ = tree_b.query(moved.reshape(-1, 2), distance_upper_bound=6.0 * limit)
    score = np.sqrt(np.mean(np.minimum(d, 6.0 * limit).reshape(len(_TURNS), -1) ** 2, axis=1))
    if score.min() > 3.0 * limit:
        return NO_ALIGNMENT  # no turn comes near: the drawings differ
    # the local minima of the turn's score, best first
    order = [k for k in np.argsort(score) if score[k] <= score[k - 1] and score[k] <= score[(k + 1) % len(score)]]
    found = []
    tree_a = cKDTree(da)
    for n, k in enumerate(order[: config.ALIGN_CANDIDATES]):
        if n and score[k] > 3.0 * score[order[0]]:
            break  # the other turns fit clearly worse than the best, which did (or did not)
        m0 = np.column_stack([lin[k], cb - lin[k] @ ca])
        m, rms = _icp(m0, pa, pb, da, db, tree_a, tree_b, config.ALIGN_ROUNDS, 3.0 * limit)
        if rms <= limit:
            found.append((m, rms))
        elif not n:
            return NO_ALIGNMENT  # the best turn does not fit: the drawings differ
    if not found:
        return NO_ALIGNMENT
    best_rms = min(r for _, r in found)
    # among the maps that fit about as well as the best, the plainest move
    fits = [(pose_cost(m[:, :2]), r, m) for m, r in found if r <= 2.0 * best_rms + 1e-3 * config.ALIGN_RESIDUAL * diag
            and abs(polar(m[:, :2])[0]) <= np.radians(config.ALIGN_MAX_TURN)]
    if not fits:
        return NO_ALIGNMENT
    _, rms, m = min(fits, key=lambda f: (f[0], f[1]))
    theta, s = polar(m[:, :2])
    ev = np.linalg.eigvalsh(s)
    matrix = (float(m[0, 0]), float(m[1, 0]), float(m[0, 1]), float(m[1, 1]), float(m[0, 2]), float(m[1, 2]))
    return Alignment("affine", matrix, theta, (float(ev[0]), float(ev[1])), rms / diag)
