"""Smaller compatible meshes: Steiner vertices collapsed where both sides stay valid.

The overlay of two triangulations (:mod:`.compatible`) holds a Steiner vertex per crossing
of their diagonals: hundreds for a polygon of fifty vertices, most of them on slivers. A
half-edge collapse moves a Steiner vertex onto one of its neighbours and drops the two
triangles on that edge; it is kept only when every triangle it changes stays
counterclockwise on both sides and the edge passes the link condition (the two vertices
share exactly the two neighbours across the edge), so the result is again a valid
compatible triangulation with every contour edge kept (contour edges have no Steiner end).
Neighbours are tried nearest first (on both sides), and the vertices in rounds until no
collapse is left (a numba kernel, :func:`vecblend.mesh._kernels.collapse_round`; a
collapse's neighbours wait for the next round). Then edges are flipped for shape on both sides (:func:`flip`) and the
Steiner vertices smoothed on each (:func:`smooth`).
"""

from __future__ import annotations

import numpy as np

from .compatible import CompatibleMesh, vertex_stars

__all__ = ["simplify", "flip", "smooth"]


def simplify(mesh: CompatibleMesh, rounds: int = 32) -> CompatibleMesh:
    """``mesh`` with Steiner vertices collapsed (see the module docstring); vertices renumbered
    (the contour vertices and the frame keep their numbers)."""
    from ._kernels import collapse_round

    tris = np.ascontiguousarray(mesh.triangles, dtype=np.int64).copy()
    alive = np.ones(len(tris), dtype=np.bool_)
    a, b = mesh.a, mesh.b
    scale = float(max(np.ptp(a, axis=0).max(), np.ptp(b, axis=0).max(), 1e-300))
    eps = 1e-12 * scale * scale
    gone = np.zeros(len(a), dtype=np.bool_)
    first = mesh.contour_vertices + len(mesh.frame)
    if tris.size and int(tris.max()) >= len(a) or tris.min(initial=0) < 0:  # the kernel checks no bounds
        raise ValueError("triangles name vertices the mesh does not have")
    ax, ay = np.ascontiguousarray(a[:, 0]), np.ascontiguousarray(a[:, 1])
    bx, by = np.ascontiguousarray(b[:, 0]), np.ascontiguousarray(b[:, 1])
    for _ in range(rounds):
        if collapse_round(tris, alive, ax, ay, bx, by, first, eps, gone) == 0:
            break
    used = ~gone
    renum = np.cumsum(used) - 1
    t_out = renum[tris[alive]]
    inside = mesh.inside[alive]
    out = CompatibleMesh(a[used], b[used], t_out, mesh.contour_vertices, renum[mesh.frame], inside, mesh.offsets)
    return smooth(flip(out))


def smooth(mesh: CompatibleMesh, rounds: int = 4) -> CompatibleMesh:
    """``mesh`` with each Steiner vertex moved, on each side separately, to the mean of its
    neighbours there wherever that keeps all its triangles counterclockwise (Laplacian
    smoothing, Gauss–Seidel order; a numba kernel, :func:`vecblend.mesh._kernels.smooth_rounds`):
    better shaped triangles, so that the embedding's weights change smoothly with t.
    Contour and frame vertices stay."""
    from ._kernels import smooth_rounds

    first = mesh.contour_vertices + len(mesh.frame)
    tris = np.ascontiguousarray(mesh.triangles, dtype=np.int64)
    nv = len(mesh.a)
    if first >= nv:
        return mesh
    if tris.size and (int(tris.max()) >= nv or int(tris.min()) < 0):  # the kernel checks no bounds
        raise ValueError("triangles name vertices the mesh does not have")
    # per vertex its triangles, and its neighbours in increasing order, as CSR arrays
    star_ptr, star, _ = vertex_stars(tris, nv)
    pairs = np.unique(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]],
                                      tris[:, [1, 0]], tris[:, [2, 1]], tris[:, [0, 2]]]) @ np.array([nv, 1]))
    nb = (pairs % nv).astype(np.int64)
    nb_ptr = np.searchsorted(pairs // nv, np.arange(nv + 1)).astype(np.int64)
    sides = []
    for arr in (mesh.a, mesh.b):
        scale = float(max(np.ptp(arr, axis=0).max(), 1e-300))
        x, y = np.ascontiguousarray(arr[:, 0]).copy(), np.ascontiguousarray(arr[:, 1]).copy()
        smooth_rounds(x, y, tris, star_ptr, star, nb_ptr, nb, first, 1e-12 * scale * scale, rounds)
        sides.append(np.column_stack([x, y]))
    return CompatibleMesh(sides[0], sides[1], mesh.triangles, mesh.contour_vertices, mesh.frame, mesh.inside,
                          mesh.offsets)


def flip(mesh: CompatibleMesh, rounds: int = 8) -> CompatibleMesh:
    """``mesh`` with edges flipped where the flip is valid on both sides and raises the worse
    side's worse triangle quality (``4√3·area / Σ edge²``) of the pair: fewer slivers for
    the rigid fit. Contour and frame edges stay. Rounds of flips (a numba kernel,
    :func:`vecblend.mesh._kernels.flip_round`: the edges in the order they first appear, a
    pair of triangles flipped at most once a round) until none is left or ``rounds``."""
    from ._kernels import flip_round

    tris = np.ascontiguousarray(mesh.triangles, dtype=np.int64).copy()
    a, b = mesh.a, mesh.b
    nv = max(len(a), 1)
    fixed = np.array(sorted(u * nv + v for u, v in mesh.constrained()), dtype=np.int64)
    scale = float(max(np.ptp(a, axis=0).max(), np.ptp(b, axis=0).max(), 1e-300))
    eps = 1e-12 * scale * scale
    ax, ay, bx, by = (np.ascontiguousarray(c) for c in (a[:, 0], a[:, 1], b[:, 0], b[:, 1]))
    for _ in range(rounds):
        lo, hi = np.minimum(tris, np.roll(tris, -1, axis=1)), np.maximum(tris, np.roll(tris, -1, axis=1))
        keys = (lo * nv + hi).ravel()  # corner 3k + i: the edge from corner i of triangle k
        order = np.argsort(keys, kind="stable")
        head = np.concatenate([[True], keys[order][1:] != keys[order][:-1]])
        starts = np.append(np.nonzero(head)[0], len(keys)).astype(np.int64)
        visit = np.argsort(order[starts[:-1]], kind="stable").astype(np.int64)
        if flip_round(tris, ax, ay, bx, by, fixed, eps, keys, order.astype(np.int64), starts, visit) == 0:
            break
    return CompatibleMesh(a, b, tris, mesh.contour_vertices, mesh.frame, mesh.inside, mesh.offsets)
