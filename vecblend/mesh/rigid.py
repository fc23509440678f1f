"""As-rigid-as-possible vertex paths on a compatible mesh (Alexa, Cohen-Or & Levin 2000).

Per triangle, the linear part of the affine map from its A position to its B position is
split by polar decomposition into a turn θ and a stretch S (symmetric, positive); at time
t the triangle should be turned by tθ and stretched by (1-t)·I + t·S. The vertices at t
are the least-squares fit of all triangles to those targets (each weighted by its mean
area, so the slivers of the frame's overlay do not rule), plus a faint pull of every vertex
towards its straight-line position, which fixes the translation. The system's matrix does
not depend on t: it is factorised once, and a frame is one back-substitution per
coordinate.

Turns are unwrapped across the mesh: neighbouring triangles' angles are taken within half a
turn of each other (walking outwards from the largest triangle), so a shape turning by
more than 180° does not tear where the angles would wrap.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import NDArray

from .compatible import CompatibleMesh

__all__ = ["Rigid", "quality"]

#: weight of the pull towards straight-line positions, relative to the fit of the triangles
PULL = 1e-4
#: weight of the triangles outside every contour, relative to those inside
OUTSIDE = 1e-3


def _turns(mesh: CompatibleMesh) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Per triangle: the inverse of its A edge matrix, its turn (unwrapped) and stretch."""
    t = mesh.triangles
    ea = np.stack([mesh.a[t[:, 1]] - mesh.a[t[:, 0]], mesh.a[t[:, 2]] - mesh.a[t[:, 0]]], axis=2)  # (T, 2, 2) columns
    eb = np.stack([mesh.b[t[:, 1]] - mesh.b[t[:, 0]], mesh.b[t[:, 2]] - mesh.b[t[:, 0]]], axis=2)
    det = ea[:, 0, 0] * ea[:, 1, 1] - ea[:, 0, 1] * ea[:, 1, 0]
    # (a sliver can be surely counterclockwise yet cancel to no area in floats: it weighs
    # nothing then, as its area would make it weigh next to nothing)
    flat = det == 0
    adj = np.stack([np.stack([ea[:, 1, 1], -ea[:, 0, 1]], axis=1), np.stack([-ea[:, 1, 0], ea[:, 0, 0]], axis=1)],
                   axis=1)
    inv = np.where(flat[:, None, None], 0.0, adj / np.where(flat, 1.0, det)[:, None, None])
    m = eb @ inv
    theta = np.arctan2(m[:, 1, 0] - m[:, 0, 1], m[:, 0, 0] + m[:, 1, 1])
    c, s = np.cos(theta), np.sin(theta)
    rt = np.stack([np.stack([c, s], axis=1), np.stack([-s, c], axis=1)], axis=1)  # R(θ)ᵀ
    stretch = rt @ m
    stretch = 0.5 * (stretch + np.transpose(stretch, (0, 2, 1)))
    theta = _unwrap(t, theta, np.abs(np.linalg.det(ea)) * np.where(mesh.inside, 1.0, OUTSIDE))
    return np.asarray(inv, dtype=np.float64), theta, np.asarray(stretch, dtype=np.float64)


def _unwrap(tris: NDArray[np.int64], theta: NDArray[np.float64], area: NDArray[np.float64]) -> NDArray[np.float64]:
    """Turns unwrapped along a tree of neighbouring triangles that prefers large pairs (a
    maximum spanning tree by the smaller area of each pair), so that slivers, whose turns
    mean little, are leaves rather than links."""
    from scipy.sparse.csgraph import breadth_first_order, minimum_spanning_tree

    from ._kernels import unwrap_along

    n = len(tris)
    e = np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]]), axis=1)
    owner = np.tile(np.arange(n), 3)
    key = e[:, 0] * (int(tris.max()) + 1) + e[:, 1]
    order = np.argsort(key, kind="stable")
    ks, os_ = key[order], owner[order]
    same = ks[1:] == ks[:-1]
    i, j = os_[:-1][same], os_[1:][same]
    weight = 1.0 / (np.minimum(area[i], area[j]) + 1e-300)
    adj = minimum_spanning_tree(sp.coo_matrix((weight, (i, j)), shape=(n, n)).tocsr())
    adj = adj + adj.T
    out = theta.copy()
    seen = np.zeros(n, dtype=bool)
    for root in np.argsort(-area):
        if seen[root]:
            continue
        bfs, pred = breadth_first_order(adj, int(root), directed=False, return_predecessors=True)
        seen[bfs] = True
        unwrap_along(bfs.astype(np.int64), pred.astype(np.int64), out)
    return out


def quality(pos: NDArray[np.float64], tris: NDArray[np.int64]) -> NDArray[np.float64]:
    """Per triangle ``4√3·area / Σ edge²``: 1 for an equilateral triangle, near 0 for a sliver."""
    p0, p1, p2 = pos[tris[:, 0]], pos[tris[:, 1]], pos[tris[:, 2]]
    area = 0.5 * np.abs((p1[:, 0] - p0[:, 0]) * (p2[:, 1] - p0[:, 1]) - (p1[:, 1] - p0[:, 1]) * (p2[:, 0] - p0[:, 0]))
    sq = ((p1 - p0) ** 2).sum(axis=1) + ((p2 - p1) ** 2).sum(axis=1) + ((p0 - p2) ** 2).sum(axis=1)
    return 4.0 * np.sqrt(3.0) * area / np.maximum(sq, 1e-300)


class Rigid:
    """As-rigid-as-possible positions of a :class:`CompatibleMesh`'s vertices at any t."""

    def __init__(self, mesh: CompatibleMesh):
        self.mesh = mesh
        _, self.theta, self.stretch = _turns(mesh)
        t = mesh.triangles
        nt, nv = len(t), len(mesh.a)
        # one row per triangle edge: v_j - v_i should be the triangle's target map of a_j - a_i
        self._i = np.concatenate([t[:, 0], t[:, 1], t[:, 2]])
        self._j = np.concatenate([t[:, 1], t[:, 2], t[:, 0]])
        self._tri = np.tile(np.arange(nt), 3)
        self._edge_a = mesh.a[self._j] - mesh.a[self._i]
        w = np.sqrt(np.where(mesh.inside, 1.0, OUTSIDE) * np.minimum(quality(mesh.a, t), quality(mesh.b, t)))[self._tri]
        rows = np.arange(3 * nt)
        g = sp.csr_matrix((np.concatenate([-w, w]), (np.concatenate([rows, rows]), np.concatenate([self._i, self._j]))),
                          shape=(3 * nt, nv))
        self._g = g
        self._w = w
        self._pull = PULL
        normal = (g.T @ g + self._pull * sp.identity(nv)).tocsc()
        self._solve = spla.factorized(normal)

    def targets(self, t: float) -> NDArray[np.float64]:
        """Per triangle its target linear map at t, ``(T, 2, 2)``."""
        c, s = np.cos(t * self.theta), np.sin(t * self.theta)
        r = np.stack([np.stack([c, -s], axis=1), np.stack([s, c], axis=1)], axis=1)
        return r @ ((1.0 - t) * np.eye(2) + t * self.stretch)

    def at(self, t: float) -> NDArray[np.float64]:
        """Vertex positions at t, ``(V, 2)``; exactly A at 0 and B at 1."""
        if t <= 0.0:
            return self.mesh.a.copy()
        if t >= 1.0:
            return self.mesh.b.copy()
        maps = self.targets(t)[self._tri]
        edges = np.einsum("nij,nj->ni", maps, self._edge_a) * self._w[:, None]
        lin = (1.0 - t) * self.mesh.a + t * self.mesh.b
        out = np.empty_like(lin)
        for d in (0, 1):
            out[:, d] = self._solve(self._g.T @ edges[:, d] + self._pull * lin[:, d])
        return out
