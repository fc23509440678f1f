"""Triangle-mesh warps: the feature points (and segments) of the source triangulated, the
same triangles carried to the target points, each point mapped by its barycentric
coordinates in the triangle it lies in.

The triangulation is Delaunay (scipy's Qhull) made *conforming* to the feature segments:
a segment that is not an edge of the triangulation is split at its midpoint — on both
sides, the target midpoint on the target segment — and the points triangulated again,
until every piece is an edge (Shewchuk's conforming Delaunay by midpoint insertion,
without the angle refinement). The four corners of a box around the features, expanded
by half its size, are added and carried by the least-squares affine map of the features,
so that the whole drawing lies inside the mesh and the far field moves affinely.

A target triangle wound the other way from its source triangle means the mesh folds over:
points there would be mapped twice. That is reported (:class:`~vecblend.errors.
FoldoverError`, naming the triangles), never applied silently.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import FoldoverError, WarpError
from .base import Warp, as_points
from .linear import affine_from_points

__all__ = ["MeshWarp"]

_MAX_SPLITS = 64  # times one feature segment may be halved to appear in the triangulation


def _has_edge(simplices: NDArray[np.int64], i: int, j: int) -> bool:
    has_i = (simplices == i).any(axis=1)
    has_j = (simplices == j).any(axis=1)
    return bool((has_i & has_j).any())


def _signed_areas(p: NDArray[np.float64], tri: NDArray[np.int64]) -> NDArray[np.float64]:
    a, b, c = p[tri[:, 0]], p[tri[:, 1]], p[tri[:, 2]]
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


class MeshWarp(Warp):
    """Piecewise-affine warp taking ``src_points[i]`` to ``dst_points[i]`` (and each source
    feature segment onto its target segment, given as index pairs into the points or as
    extra point pairs in ``src_lines``/``dst_lines``)."""

    def __init__(self, src_points: ArrayLike, dst_points: ArrayLike, *, src_lines: ArrayLike = (),
                 dst_lines: ArrayLike = (), allow_foldover: bool = False) -> None:
        from scipy.spatial import Delaunay, QhullError

        s = as_points(src_points, "source points") if len(np.atleast_1d(src_points)) else np.zeros((0, 2))
        d = as_points(dst_points, "target points") if len(np.atleast_1d(dst_points)) else np.zeros((0, 2))
        if len(s) != len(d):
            raise WarpError(f"a mesh warp needs as many target points as source points ({len(s)} and {len(d)})")
        sl = np.asarray(src_lines, dtype=np.float64).reshape(-1, 2, 2)
        dl = np.asarray(dst_lines, dtype=np.float64).reshape(-1, 2, 2)
        if len(sl) != len(dl):
            raise WarpError(f"a mesh warp needs as many target lines as source lines ({len(sl)} and {len(dl)})")
        src = [*s, *sl.reshape(-1, 2)]
        dst = [*d, *dl.reshape(-1, 2)]
        segments = [(len(s) + 2 * k, len(s) + 2 * k + 1) for k in range(len(sl))]
        if len(src) < 3:
            raise WarpError("a mesh warp needs at least 3 feature points")
        P, Q = np.array(src), np.array(dst)
        try:
            self._far = affine_from_points(P, Q)
        except WarpError:
            raise WarpError("the feature points are collinear: they do not span a mesh") from None
        lo, hi = P.min(axis=0), P.max(axis=0)
        pad = 0.5 * np.maximum(hi - lo, 1e-9 * max(1.0, float(np.abs(P).max())))
        corners = np.array([[lo[0] - pad[0], lo[1] - pad[1]], [hi[0] + pad[0], lo[1] - pad[1]],
                            [hi[0] + pad[0], hi[1] + pad[1]], [lo[0] - pad[0], hi[1] + pad[1]]])
        src = [*src, *corners]
        dst = [*dst, *self._far(corners)]
        todo = list(segments)
        splits = 0
        while True:
            pts = np.array(src)
            if len(np.unique(pts, axis=0)) != len(pts):
                raise WarpError("two feature points coincide in the source")
            try:
                tri = Delaunay(pts)
            except QhullError as e:
                raise WarpError(f"the feature points cannot be triangulated ({str(e).splitlines()[0]})") from None
            missing = [(i, j) for i, j in todo if not _has_edge(tri.simplices, i, j)]
            if not missing:
                break
            splits += 1
            if splits > _MAX_SPLITS:
                raise WarpError("the feature segments cross each other: they cannot all be mesh edges")
            done = [seg for seg in todo if seg not in missing]
            for i, j in missing:  # halve the segment on both sides
                k = len(src)
                src.append((np.asarray(src[i]) + np.asarray(src[j])) / 2)
                dst.append((np.asarray(dst[i]) + np.asarray(dst[j])) / 2)
                done += [(i, k), (k, j)]
            todo = done
        self.src = np.array(src)
        self.dst = np.array(dst)
        self.triangles = tri.simplices.copy()
        self._tri = tri
        a0 = _signed_areas(self.src, self.triangles)
        a1 = _signed_areas(self.dst, self.triangles)
        folded = np.flatnonzero(np.sign(a0) != np.sign(a1))
        self.foldovers = [(int(self.triangles[k, 0]), int(self.triangles[k, 1]), int(self.triangles[k, 2])) for k in folded]
        if self.foldovers and not allow_foldover:
            raise FoldoverError(f"the target mesh folds over: {len(self.foldovers)} triangle(s) turn over "
                                f"(first: points {self.foldovers[0]})", self.foldovers)
        # per triangle, the affine map source -> target
        self._maps = np.empty((len(self.triangles), 2, 3))
        for k, t in enumerate(self.triangles):
            A = np.hstack([self.src[t], np.ones((3, 1))])
            self._maps[k] = np.linalg.solve(A, self.dst[t]).T

    def map(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        k = self._tri.find_simplex(p)
        out = np.empty_like(p)
        inside = k >= 0
        if np.any(inside):
            m = self._maps[k[inside]]
            q = p[inside]
            out[inside] = np.einsum("nij,nj->ni", m[:, :, :2], q) + m[:, :, 2]
        if np.any(~inside):
            out[~inside] = self._far(p[~inside])
        return out

    def jacobian(self, pts: ArrayLike) -> NDArray[np.float64]:
        p = as_points(pts)
        k = self._tri.find_simplex(p)
        J = np.empty((len(p), 2, 2))
        inside = k >= 0
        J[inside] = self._maps[k[inside], :, :2]
        J[~inside] = self._far.matrix[:, :2]
        return J

    @property
    def inverse(self) -> Warp:
        if self.foldovers:
            raise WarpError("a mesh that folds over has no inverse")
        return _MeshInverse(self)


class _MeshInverse(Warp):
    """The same triangles, target to source (exact: each piece is affine and invertible)."""

    def __init__(self, m: MeshWarp) -> None:
        self.m = m
        self._maps = np.empty_like(m._maps)
        for k, t in enumerate(m.triangles):
            A = np.hstack([m.dst[t], np.ones((3, 1))])
            self._maps[k] = np.linalg.solve(A, m.src[t]).T
        self._far = m._far.inverse

    def map(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        out = self._far(q) if len(q) else q.copy()
        for k, t in enumerate(self.m.triangles):
            a, b, c = self.m.dst[t]
            v0, v1, v2 = c - a, b - a, q - a
            den = v0[0] * v1[1] - v1[0] * v0[1]
            u = (v2[:, 0] * v1[1] - v1[0] * v2[:, 1]) / den
            v = (v0[0] * v2[:, 1] - v2[:, 0] * v0[1]) / den
            inside = (u >= -1e-12) & (v >= -1e-12) & (u + v <= 1 + 1e-12)
            if np.any(inside):
                out[inside] = q[inside] @ self._maps[k, :, :2].T + self._maps[k, :, 2]
        return out

    @property
    def inverse(self) -> Warp:
        return self.m
