"""Mesh paths kept mirror-symmetric: a shape whose correspondence commutes with a mirror
(:mod:`vecblend.correspondence.symmetry`) has straight-line in-betweens as symmetric as its
two drawings. A mesh path moves its vertices off those straight lines, and a mesh is not
built mirror-symmetric (its cuts and Steiner vertices fall where the search finds them),
so its frames lean. Here the frames are made to commute with the mirror again.

The compatible contours of such a shape are mirror images segment for segment: every
node was cut at its mirror image too (:func:`~vecblend.correspondence.symmetry.symmetric_locations`),
so segment ``k`` of a contour, reflected and traversed backwards, is segment ``σ(k)`` of
its partner contour (itself, for a contour on the axis), on both sides
(:func:`mirror_rows`). A mesh flattens mirror images with the same number of pieces
(:func:`~vecblend.mesh.flatten.flatten_pair`'s ``partner``), so the subdivided rows pair
likewise (:func:`split_mirror`). In a frame, each row's move off its straight-line blend
is averaged with its partner's move reflected (:func:`symmetrize`): the move is zero at
t = 0 and t = 1, so the ends stay the drawings exactly, and between them the frame is the
straight blend (symmetric as far as the drawings are) moved symmetrically. An average of
two moves that never knot may knot; :class:`vecblend.morph.sample.Morph` keeps it only
where the frames check clean.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["mirror_rows", "split_mirror", "symmetrize", "reflection", "asymmetry"]


def reflection(axis: str) -> NDArray[np.float64]:
    """The linear part of the reflection about a ``"vertical"`` or ``"horizontal"`` line."""
    return np.array([-1.0, 1.0]) if axis == "vertical" else np.array([1.0, -1.0])


def _reflected(seg: NDArray[np.float64], axis: str) -> NDArray[np.float64]:
    """Segments reflected about the line through the centre of their box, backwards."""
    pts = seg.reshape(-1, 2)
    k = 0 if axis == "vertical" else 1
    centre = 0.5 * (pts[:, k].min() + pts[:, k].max())
    out = seg[:, ::-1].copy()
    out[..., k] = 2.0 * centre - out[..., k]
    return out


def mirror_rows(sa: NDArray[np.float64], sb: NDArray[np.float64], offsets: NDArray[np.int64], axis: str,
                tol: float) -> NDArray[np.int64] | None:
    """For compatible contours (segment rows ``offsets[c]:offsets[c + 1]`` of the ``(S, 4,
    2)`` sides ``sa``, ``sb``, offsets from 0), the row ``σ[k]`` that is row ``k``
    reflected about the ``axis`` line through the centre of each side's box and traversed
    backwards, its nodes within ``tol`` on both sides; None when the rows do not pair so.
    Each contour pairs with one partner contour of its segment count (itself on the axis),
    along it in reverse: ``σ`` runs backwards through the partner's rows."""
    n = int(offsets[-1])
    if n == 0:
        return None
    ends = [np.stack([s[:, 0], s[:, 3]], axis=1) for s in (sa[:n], sb[:n])]
    mends = [_reflected(s[:n], axis)[:, [0, 3]] for s in (sa, sb)]
    sigma = np.full(n, -1, dtype=np.int64)
    taken: set[int] = set()
    ncont = len(offsets) - 1
    for p in range(ncont):
        if p in taken:
            continue
        p0, p1 = int(offsets[p]), int(offsets[p + 1])
        m = p1 - p0
        best: tuple[float, int, NDArray[np.int64]] | None = None
        for q in range(p, ncont):
            q0, q1 = int(offsets[q]), int(offsets[q + 1])
            if q in taken or q1 - q0 != m:
                continue
            # far[k, j]: how far row p0 + k reflected lies from row q0 + j (its nodes, both sides)
            far = np.zeros((m, m))
            for e, me in zip(ends, mends):
                d = np.hypot(*(me[p0:p1, None] - e[None, q0:q1]).transpose(3, 0, 1, 2))
                far = np.maximum(far, d.max(axis=2))
            k = np.arange(m)
            for c in range(m):
                j = (c - k) % m
                cost = float(far[k, j].max())
                if best is None or cost < best[0]:
                    best = (cost, q, q0 + j)
        if best is None or best[0] > tol:
            return None
        _, q, rows = best
        sigma[p0:p1] = rows
        sigma[rows] = np.arange(p0, p1)
        taken.update((p, q))
    return sigma


def split_mirror(sigma: NDArray[np.int64], counts: NDArray[np.int64]) -> NDArray[np.int64]:
    """``sigma`` (:func:`mirror_rows`) after each row ``k`` was cut into ``counts[k]``
    equal pieces (mirror images cut alike): piece ``i`` of row ``k`` pairs with piece
    ``counts[k] - 1 - i`` of row ``sigma[k]``."""
    if np.any(counts != counts[sigma]):
        raise ValueError("mirror-image rows were cut into different numbers of pieces")
    first = np.concatenate([[0], np.cumsum(counts)[:-1]])
    row = np.repeat(np.arange(len(counts)), counts)
    i = np.arange(int(counts.sum())) - first[row]
    return (first[sigma[row]] + counts[row] - 1 - i).astype(np.int64)


def symmetrize(out: NDArray[np.float64], straight: NDArray[np.float64], sigma: NDArray[np.int64],
               axis: str, rows: NDArray[np.bool_] | None = None) -> None:
    """Rows ``out`` (a frame's segments, ``(n, 4, 2)``, in place) moved off ``straight``
    (their straight-line blend) so that the move commutes with the mirror: each row's move
    averaged with its partner's (``sigma``), reflected and traversed backwards. ``rows``:
    only those (closed under ``sigma``)."""
    move = out - straight
    mirrored = move[sigma][:, ::-1] * reflection(axis)
    if rows is None:
        out[...] = straight + 0.5 * (move + mirrored)
    else:
        out[rows] = straight[rows] + 0.5 * (move[rows] + mirrored[rows])


def asymmetry(seg: NDArray[np.float64], axis: str, per: int = 8) -> float:
    """How far the curves ``seg`` (``(n, 4, 2)`` cubic segments) are from their mirror image
    about the ``axis`` line through the centre of their box: the Hausdorff distance between
    points along them (``per`` per segment) and those points reflected, over the box's
    diagonal (0 for a point)."""
    from scipy.spatial import cKDTree

    from ..mesh.flatten import bezier_points

    pts = bezier_points(seg, np.repeat(np.arange(len(seg)), per), np.tile(np.arange(per) / per, len(seg)))
    diag = float(np.hypot(*np.ptp(pts, axis=0))) if len(pts) else 0.0
    if diag <= 0:
        return 0.0
    k = 0 if axis == "vertical" else 1
    mirrored = pts.copy()
    mirrored[:, k] = pts[:, k].min() + pts[:, k].max() - pts[:, k]
    return float(cKDTree(mirrored).query(pts)[0].max()) / diag
