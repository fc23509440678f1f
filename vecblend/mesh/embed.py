"""Guaranteed vertex paths: convex-combination embeddings of a compatible mesh
(Floater & Gotsman 1999, "How to morph tilings injectively"; Surazhsky & Gotsman 2001).

Every vertex but the frame's four corners is written as a convex combination of its
neighbours, at each end with mean-value weights (Floater 2003: positive for every vertex
of a valid triangulation). At time t the weights are ``(1 - t)·λ_A + t·λ_B`` — still
positive and summing to one — and the vertices solve the sparse linear system "each vertex
is that combination of its neighbours", the corners fixed. By Tutte's theorem as extended
by Floater, the solution of such a system over a triangulation with a strictly convex
boundary is a valid triangulation: no triangle folds over at any t. The contours are mesh
edges, so no contour crosses itself or another contour of its shape, at any t.

Interpolated weights alone blend mushily (concave parts fill in, shapes shrink, motion
bunches at the ends). So the weights at t are taken from a *reference frame* at t for every
vertex whose star is valid there (all its triangles counterclockwise, so its mean-value
weights are positive), and for the others from the star *interpolated intrinsically*
(Surazhsky & Gotsman 2001): each corner's angle at the vertex and each edge's length
blended in t, the mean-value weights of that star taken (:meth:`Embedding.intrinsic`). A
corner's angle stays strictly between 0 and π and a vertex's angles still sum to 2π, so
these weights are positive too: any positive weights keep the guarantee. Between the two,
a vertex trusts the reference's weights less as the flattest of its triangles there
flattens (:meth:`Embedding.weights`), so that no weight set is switched for another at
once; where the reference is valid and none of its triangles near flat, the embedding
reproduces it exactly. (Falling back at once on the ends' weights blended, ``(1 - t)·λ_A
+ t·λ_B``, as before, the frames jumped: over 151 frames of 40 icon pairs a node's largest
step between frames was a median 53 times the straight blend's, and some nodes' paths 9.5
times the distance between their ends (95th percentile); with the intrinsic stars 26, and
trusted smoothly 19 and 6.2, ``blend_quality.py`` level: ``benchmarks/motion.py``.) The
reference (``reference="linear"``, the default) puts the contour vertices where straight
lines put them and re-embeds the rest of the mesh around them with the interpolated
weights, so the embedding is the straight-line blend wherever that blend is untangled and
departs from it only around the knots. With ``reference="rigid"`` the contour vertices come
from the as-rigid-as-possible frame (:class:`~vecblend.mesh.rigid.Rigid`) instead. Neither
is the better everywhere: where the straight blend knots, the rigid frame is often less
tangled and sometimes more, so a path takes the one its frame halfway strays from least
(:func:`closest_reference`).

Where the reference is tangled the fallback weights still shrink the shape and bunch its
motion at the ends. So the embedding is then moved towards the reference as far as
validity allows (:meth:`Embedding.toward`): sweeps over classes of vertices no two of which
share a triangle, each vertex stepping as far as its triangles keep half their area. Every
step keeps every triangle counterclockwise, so the guarantee stands; on the 160
single-contour icon pairs it took the underweight frames from 4.9% to 2.4%, the frames with
motion bunched in one step from 44 to 3, and the clean pairs from 84% to 96%.
"""

from __future__ import annotations

import copy
from typing import Any, Iterator

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import NDArray

from .. import config
from ..geometry.predicates import orient
from .compatible import CompatibleMesh, vertex_stars
from .rigid import Rigid

__all__ = ["Embedding", "closest_reference", "mean_value_weights", "corner_terms", "colour_classes"]

_Classes = tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]

def _corners(pos: NDArray[np.float64], tris: NDArray[np.int64]) -> Iterator[tuple[NDArray[Any], ...]]:
    """Per corner ``k`` of every triangle ``i, j, o`` (counterclockwise), in turn: ``i``,
    ``j``, ``o``, the lengths of ``ij`` and ``io``, and the cross and dot products of
    those edges at ``i``."""
    for k in range(3):
        i, j, o = tris[:, k], tris[:, (k + 1) % 3], tris[:, (k + 2) % 3]
        u, v = pos[j] - pos[i], pos[o] - pos[i]
        lu, lv = np.hypot(u[:, 0], u[:, 1]), np.hypot(v[:, 0], v[:, 1])
        cross = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
        dot = u[:, 0] * v[:, 0] + u[:, 1] * v[:, 1]
        yield i, j, o, lu, lv, cross, dot


def mean_value_weights(pos: NDArray[np.float64], tris: NDArray[np.int64]) -> tuple[
        NDArray[np.int64], NDArray[np.int64], NDArray[np.float64]]:
    """Mean-value weights ``w_ij = (tan(α/2) + tan(β/2)) / |x_j - x_i|`` over the directed
    edges of a triangulation (α, β the angles at i of the two triangles beside edge ij), as
    ``(i, j, w)`` with one entry per triangle corner and neighbour (sum duplicates)."""
    rows, cols, vals = [], [], []
    for i, j, o, lu, lv, cross, dot in _corners(pos, tris):
        # tan(θ/2) = sin θ / (1 + cos θ) = (1 - cos θ) / sin θ for the signed angle θ at i
        # (positive when valid): the first form for acute angles, the second for obtuse
        # ones, where the first is 0/0 as θ nears 180° (a sliver triangle)
        with np.errstate(divide="ignore", invalid="ignore"):
            half = np.where(dot >= 0, cross / (lu * lv + dot), (lu * lv - dot) / cross)
        rows += [i, i]
        cols += [j, o]
        vals += [half / lu, half / lv]
    return np.concatenate(rows), np.concatenate(cols), np.concatenate(vals)


def corner_terms(pos: NDArray[np.float64], tris: NDArray[np.int64]) -> tuple[
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Per triangle corner ``i`` (of ``i, j, o`` counterclockwise), in the order of
    :func:`mean_value_weights`'s entries (corner ``k`` of every triangle, then ``k + 1``):
    the angle at ``i`` (in ``(0, π)`` for a counterclockwise triangle) and the lengths of
    ``ij`` and ``io``, each ``(3T,)``."""
    terms = [(np.arctan2(cross, dot), lu, lv) for _, _, _, lu, lv, cross, dot in _corners(pos, tris)]
    angle, lu, lv = zip(*terms)
    return np.concatenate(angle), np.concatenate(lu), np.concatenate(lv)


class Embedding:
    """Vertex positions of a :class:`CompatibleMesh` at any t, valid at every t."""

    def __init__(self, mesh: CompatibleMesh, rigid: Rigid | None = None, reference: str = "linear"):
        _check_reference(reference)
        self.mesh = mesh
        self.reference = reference
        self._rigid = rigid
        nv = len(mesh.a)
        fixed = np.zeros(nv, dtype=bool)
        fixed[mesh.frame] = True
        self._fixed = fixed
        self._free = np.nonzero(~fixed)[0]
        index = np.full(nv, -1, dtype=np.int64)
        index[self._free] = np.arange(len(self._free))
        self._index = index
        i, j, _ = mean_value_weights(mesh.a, mesh.triangles)
        keep = ~fixed[i]
        self._i, self._j = i[keep], j[keep]
        self._keep = np.nonzero(keep)[0].astype(np.int64)
        self._lam_a = self._normalised(mesh.a)
        self._lam_b = self._normalised(mesh.b)
        self._corners = (corner_terms(mesh.a, mesh.triangles), corner_terms(mesh.b, mesh.triangles))
        # the vertices that are not the contours' (Steiner vertices), re-embedded in a reference
        self._systems: dict[bytes, _System] = {}
        self._steiner = np.zeros(nv, dtype=bool)
        self._steiner[mesh.contour_vertices:] = True
        self._steiner[mesh.frame] = False
        self._classes: _Classes | None = None

    def _raw(self, pos: NDArray[np.float64]) -> NDArray[np.float64]:
        i, j, w = mean_value_weights(pos, self.mesh.triangles)
        return w[~self._fixed[i]]

    def _normalised(self, pos: NDArray[np.float64]) -> NDArray[np.float64]:
        w = self._raw(pos)
        total = np.bincount(self._i, weights=w, minlength=len(self.mesh.a))
        return w / total[self._i]

    def interpolated(self, t: float) -> NDArray[np.float64]:
        """The ends' weights interpolated, ``(1 - t)·λ_A + t·λ_B``: positive, summing to one.
        (Interpolated geometrically, ``λ_A^(1-t)·λ_B^t`` normalised, clusters of vertices
        held by weak weights on one side move more evenly along t, but on icon pairs more
        frames came out underweight and knotted where the curves bulge: measured, not kept.)"""
        return (1.0 - t) * self._lam_a + t * self._lam_b

    def intrinsic(self, t: float) -> NDArray[np.float64]:
        """Normalised weights per directed edge from the stars interpolated intrinsically:
        the mean-value weights of a vertex whose corner angles and edge lengths are the
        ends' blended in t, ``w_ij = (tan(α/2) + tan(β/2)) / |ij|``. Each angle stays in
        ``(0, π)``, so every weight is positive; exactly the ends' weights at 0 and 1. (The
        kernel, :func:`vecblend.mesh._kernels.intrinsic_weights`.)"""
        from ._kernels import intrinsic_weights

        (ang_a, lu_a, lv_a), (ang_b, lu_b, lv_b) = self._corners
        out = np.empty(len(self._i))
        intrinsic_weights(ang_a, ang_b, lu_a, lu_b, lv_a, lv_b, self._keep, self._i, len(self.mesh.a), float(t), out)
        return out

    def weights(self, t: float, frame: NDArray[np.float64]) -> NDArray[np.float64]:
        """Normalised weights per directed edge at t: ``frame``'s mean-value weights where
        every triangle around the vertex is counterclockwise in it and none is flat, the
        star interpolated intrinsically (:meth:`intrinsic`) where one is folded, and
        between the two, smoothly, where the flattest triangle around the vertex has its
        doubled area under ``config.EMBED_TRUST`` times its longest edge squared: a sliver's
        mean-value weights change fastest as it flattens (its angle near 180° makes
        ``tan(α/2)`` steep), and switching between weight sets at once made the frames
        jump. (The kernel,
        :func:`vecblend.mesh._kernels.blend_weights`; :func:`mean_value_weights` is the
        same in numpy.)"""
        from ._kernels import blend_weights

        out = np.empty(len(self._i))
        blend_weights(np.ascontiguousarray(frame, dtype=np.float64), self.mesh.triangles, self._keep, self._i,
                      self.intrinsic(t), float(config.EMBED_TRUST), out)
        return out

    def at(self, t: float) -> NDArray[np.float64]:
        """Vertex positions at t, ``(V, 2)``; exactly A at 0 and B at 1. (The family keeps
        its own timing. Re-timed towards contours that move evenly — sampling where the
        contours have moved by each parameter and inverting — it bunched its motion less at
        the ends: halfway, 43 jumps instead of 68 on 320 icon pairs, the other figures level;
        but DejaVu Sans -> C059 Roman fell from 62 to 58 clean glyphs of 68, more stalls.
        Measured, not kept.)"""
        if t <= 0.0:
            return self.mesh.a.copy()
        if t >= 1.0:
            return self.mesh.b.copy()
        return self._frame(t)[0]

    def _frame(self, t: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The frame at t inside (0, 1) and its reference."""
        ref = self.reference_frame(t)
        return self.toward(self.solve(self.weights(t, ref)), ref), ref

    def reference_frame(self, t: float) -> NDArray[np.float64]:
        """The reference at t, ``(V, 2)``: the contour vertices where straight lines
        (``reference="linear"``) or the as-rigid-as-possible frame (``"rigid"``) put them,
        the frame's corners fixed, the rest of the mesh re-embedded around them with the
        interpolated weights (valid wherever the contours are; folded where they knot)."""
        if self.reference == "linear":
            ref = (1.0 - t) * self.mesh.a + t * self.mesh.b
        else:
            if self._rigid is None:
                self._rigid = Rigid(self.mesh)
            ref = self._rigid.at(t)
        ref[self.mesh.frame] = self.mesh.a[self.mesh.frame]
        return self.solve(self.interpolated(t), ref, self._steiner)

    def on(self, reference: str) -> Embedding:
        """The same embedding on another reference (``"linear"`` or ``"rigid"``), sharing
        this one's weights and factorised systems."""
        _check_reference(reference)
        other = copy.copy(self)
        other.reference = reference
        return other

    def departure(self, t: float) -> float:
        """How far the frame at t strays from its reference: the contour vertices' mean
        distance from it, a part of the frame's size (0 where the reference is untangled:
        the embedding reproduces it)."""
        x, ref = self._frame(t)
        cv = self.mesh.contour_vertices
        size = float(np.ptp(self.mesh.a[self.mesh.frame], axis=0).max())
        return float(np.mean(np.hypot(*(x[:cv] - ref[:cv]).T))) / size

    def toward(self, pos: NDArray[np.float64], goal: NDArray[np.float64],
               rounds: int | None = None) -> NDArray[np.float64]:
        """``pos`` (a valid embedding) moved towards ``goal`` as far as every triangle stays
        counterclockwise: ``rounds`` sweeps over colour classes of the mesh's vertices (no
        two neighbours share one, so a triangle has at most one moving corner and its area
        is linear in the step); each vertex of a class steps along its way to the goal as
        far as its triangles keep ``config.EMBED_KEEP`` of their area at least. Every step is
        continuous in ``pos`` and ``goal``, so the frames stay continuous in t, and the
        embedding reaches the straight-line reference wherever that is untangled, instead
        of the convex combination's shrunken in-betweens there. (The kernel,
        :func:`vecblend.mesh._kernels.relax_toward`; a frame whose rounding folds a
        triangle all the same is the embedding as solved.)"""
        from ._kernels import relax_toward

        rounds = config.EMBED_ROUNDS if rounds is None else rounds
        if rounds <= 0:
            return pos
        if self._classes is None:
            self._classes = colour_classes(self.mesh.triangles, len(self.mesh.a), self._fixed, self.mesh.mirror)
        tri = self.mesh.triangles
        x = np.ascontiguousarray(pos, dtype=np.float64).copy()
        # no triangle gets flatter than this, whatever it was (floats cannot tell slivers' turning)
        floor = 1e-9 * float(np.ptp(self.mesh.a[self.mesh.frame], axis=0).prod())
        class_ptr, class_verts, star_ptr, star_a, star_b = self._classes
        done = relax_toward(x, np.ascontiguousarray(goal, dtype=np.float64), class_ptr, class_verts, star_ptr,
                            star_a, star_b, int(rounds), float(config.EMBED_KEEP), floor, tri)
        if done < 0 and np.any(orient(x[tri[:, 0]], x[tri[:, 1]], x[tri[:, 2]]) <= 0):
            return pos
        return x

    def solve(self, lam: NDArray[np.float64], known: NDArray[np.float64] | None = None,
              free: NDArray[np.bool_] | None = None) -> NDArray[np.float64]:
        """The embedding for weights ``lam`` (per directed edge, as :meth:`weights`): every
        vertex but the frame's corners solved for. With ``known`` (positions) and ``free``
        (a mask), only the ``free`` vertices are solved for, the others kept at ``known``."""
        if free is None:
            free, known = ~self._fixed, self.mesh.a
        assert known is not None
        key = free.tobytes()
        system = self._systems.get(key)
        if system is None:  # the index work depends on the mask only: once per mask
            system = self._systems[key] = _System(free, self._i, self._j)
        return system.solve(lam, known)


def closest_reference(mesh: CompatibleMesh, rigid: Rigid | None = None, t: float | None = None) -> Embedding:
    """The embedding of ``mesh`` on the reference, straight lines or the rigid frame, that
    its frame at ``t`` (``config.EMBED_CHOICE_T``) strays from least
    (:meth:`Embedding.departure`): straight lines when their frame is untangled there. Where
    the straight blend knots, the embedding departs from it around the knot, and on some
    pairs squeezes the shape to follow it (a G into a stack of chevrons); the rigid frame
    is then often less tangled, and sometimes more (it can turn half the shape over): the
    one followed more closely is kept. (Either reference alone, on ``blend_quality.py
    --path embedded``: linear 3.5% of frames underweight, rigid 3.9%; the closer one
    2.7%.)"""
    t = config.EMBED_CHOICE_T if t is None else t
    linear = Embedding(mesh, rigid, "linear")
    gone = linear.departure(t)
    if gone <= 1e-9:
        return linear
    rigid_ref = linear.on("rigid")
    return rigid_ref if rigid_ref.departure(t) < gone else linear


def _check_reference(reference: str) -> None:
    if reference not in ("linear", "rigid"):
        raise ValueError(f"reference must be 'linear' or 'rigid', got {reference!r}")


class _System:
    """"Each free vertex is its weights' combination of its neighbours" for one mask of
    free vertices: the index work and the LU factors' patterns, so that a frame only fills
    in numbers. The unknowns are eliminated in a minimum-degree order of the mesh's graph
    (SuperLU's, on the pattern, once), and the factors are computed on their fixed patterns
    without pivoting (:func:`vecblend.mesh._kernels.lu_solve`): the matrix, ``I`` less the
    weights among free vertices, is diagonally dominant by rows (each vertex's weights are
    positive and sum to one), so no pivot is needed. On a planar mesh the factors hold a
    few times the matrix's entries: a frame of a thousand-vertex mesh solves in a fraction
    of a millisecond."""

    def __init__(self, free: NDArray[np.bool_], i: NDArray[np.int64], j: NDArray[np.int64]):
        from ._kernels import elimination_rows

        self.verts = np.nonzero(free)[0]
        nf = self.nf = len(self.verts)
        index = np.full(len(free), -1, dtype=np.int64)
        index[self.verts] = np.arange(nf)
        self.rows = np.nonzero(free[i])[0]
        ri, jj = index[i[self.rows]], j[self.rows]
        inner = free[jj]
        self.inner = np.nonzero(inner)[0]
        self.outer = np.nonzero(~inner)[0]
        self.r_out, self.j_out = ri[self.outer], jj[self.outer]
        r_in, c_in = ri[self.inner], index[jj[self.inner]]
        if not nf:
            return
        # the elimination order: minimum degree on the (symmetric) pattern
        pattern = sp.csc_matrix((np.ones(len(r_in) + nf), (np.concatenate([r_in, np.arange(nf)]),
                                                          np.concatenate([c_in, np.arange(nf)]))), shape=(nf, nf))
        pattern = (pattern + pattern.T).tocsc()
        if nf > 2:
            lu = spla.splu(pattern, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                           options={"SymmetricMode": True})
            self.order = np.argsort(lu.perm_c).astype(np.int64)
        else:
            self.order = np.arange(nf, dtype=np.int64)
        rank = np.empty(nf, dtype=np.int64)
        rank[self.order] = np.arange(nf)
        sym = pattern.tocoo()
        keys = np.unique(rank[sym.row] * nf + rank[sym.col])
        self.a_ptr = np.searchsorted(keys, np.arange(nf + 1) * nf).astype(np.int64)
        self.a_col = (keys % nf).astype(np.int64)
        self.slot = np.searchsorted(keys, rank[r_in] * nf + rank[c_in])
        self.diag = np.searchsorted(keys, np.arange(nf) * (nf + 1))
        self.l_ptr, self.l_col = elimination_rows(self.a_ptr, self.a_col)
        # U's pattern is L's transposed, with the diagonal first in each row
        l_row = np.repeat(np.arange(nf), np.diff(self.l_ptr))
        u_keys = np.sort(np.concatenate([self.l_col * nf + l_row, np.arange(nf) * (nf + 1)]))
        self.u_ptr = np.searchsorted(u_keys, np.arange(nf + 1) * nf).astype(np.int64)
        self.u_col = (u_keys % nf).astype(np.int64)
        # what a frame fills in: entries of lam by the matrix entry or right-side row they go to
        self.e_in = self.rows[self.inner].astype(np.int64)
        self.e_out = self.rows[self.outer].astype(np.int64)
        self.rank_out = rank[self.r_out].astype(np.int64)
        self.j_out = self.j_out.astype(np.int64)
        self.slot = self.slot.astype(np.int64)
        self.diag = self.diag.astype(np.int64)
        self.by_rank = self.verts[self.order].astype(np.int64)

    def solve(self, lam: NDArray[np.float64], known: NDArray[np.float64]) -> NDArray[np.float64]:
        from ._kernels import system_solve

        out = np.array(known, dtype=np.float64, order="C")
        if not self.nf:
            return out
        if system_solve(lam, out, self.e_in, self.slot, self.e_out, self.rank_out, self.j_out, self.diag, self.a_ptr,
                        self.a_col, self.l_ptr, self.l_col, self.u_ptr, self.u_col, self.by_rank, out) != 0:
            # a pivot that is not positive: weights that rounding made not quite dominant;
            # SuperLU with partial pivoting solves the same system
            nf = self.nf
            rows = np.repeat(np.arange(nf), np.diff(self.a_ptr))
            vals = np.bincount(self.slot, weights=-lam[self.e_in], minlength=len(self.a_col)).astype(np.float64)
            vals[self.diag] += 1.0
            rhs = np.zeros((nf, 2))
            for d in (0, 1):
                rhs[:, d] = np.bincount(self.rank_out, weights=lam[self.e_out] * known[self.j_out, d], minlength=nf)
            a = sp.csc_matrix((vals, (rows, self.a_col)), shape=(nf, nf))
            out[self.by_rank] = spla.splu(a).solve(rhs)
        return out


def colour_classes(tris: NDArray[np.int64], nv: int, fixed: NDArray[np.bool_],
                   mirror: NDArray[np.int64] | None = None) -> _Classes:
    """The free vertices in classes no two neighbours share (greedy colouring, most
    neighbours first), and each vertex's triangles by their two other corners in
    counterclockwise order: ``(class_ptr, class_verts, star_ptr, star_a, star_b)`` as
    :func:`vecblend.mesh._kernels.relax_toward` takes them. ``mirror``: each vertex's
    mirror image in a mirror-symmetric mesh; a vertex and its image (never neighbours
    there) share a class, so that a sweep moves mirror images alike."""
    neighbours: list[set[int]] = [set() for _ in range(nv)]
    for k in range(3):
        for u, w in zip(tris[:, k].tolist(), tris[:, (k + 1) % 3].tolist()):
            neighbours[u].add(w)
            neighbours[w].add(u)
    colour = np.full(nv, -1, dtype=np.int64)
    for v in np.argsort([-len(n) for n in neighbours], kind="stable").tolist():
        if fixed[v] or colour[v] >= 0:
            continue
        image = int(mirror[v]) if mirror is not None else v
        if image in neighbours[v]:
            image = v
        taken = {int(colour[u]) for u in neighbours[v] | neighbours[image]}
        c = 0
        while c in taken:
            c += 1
        colour[v] = colour[image] = c
    free = np.nonzero(colour >= 0)[0]
    order = free[np.argsort(colour[free], kind="stable")]
    class_ptr = np.searchsorted(colour[order], np.arange(int(colour.max()) + 2 if len(free) else 1)).astype(np.int64)
    star_ptr, star_tri, star_corner = vertex_stars(tris, nv)
    star_a = tris[star_tri, (star_corner + 1) % 3].astype(np.int64)
    star_b = tris[star_tri, (star_corner + 2) % 3].astype(np.int64)
    return class_ptr, order.astype(np.int64), star_ptr, star_a, star_b
