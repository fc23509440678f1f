"""Compatible meshes that are mirror-symmetric: for contours whose two endpoint polygons
are each mirror-symmetric, vertex for vertex (``sigma``: each vertex's mirror image), about
corresponding axes.

A mesh built as :mod:`.compatible` builds it is not symmetric (its cuts and ears fall
where the search finds them), so neither is any path on it. Here only half of it is built
and the other half is its mirror image:

1. Both sides are moved so that their axis is the line x = 0 (a horizontal axis turned a
   quarter first), and made exactly symmetric: each vertex the mean of itself and its
   partner's mirror image, the vertices that are their own mirror image on the axis (the
   drawings are symmetric to a tolerance; the mesh to the last bit, so that a mirrored
   triangle is exactly as valid as its original).
2. The frame is symmetric about the axis, with two more vertices where the axis meets its
   top and bottom. Each face (:mod:`.compatible`, step 2) is either its own mirror image
   (inside a contour that is, or between the frame and the shape), or lies on one side of
   the axis, or is the mirror image of one that does. A face on the left is meshed as it
   is; a symmetric face is cut along the axis, and its left half — up the axis from the
   bottom, round the left half of each contour on the axis that it meets, then back along
   the left half of its outline — is meshed with the contours wholly on its left as holes.
   The half is simplified (:func:`.simplify.simplify`: its axis edges, on its boundary,
   stay), and faces on the right are its mirror image, triangles and Steiner vertices
   alike.
3. Every triangle is checked counterclockwise on both sides with exact predicates, and the
   triangles must tile the frame (:func:`.compatible.check_tiles`).

The contours on the axis must meet it in exactly two vertices, in the same order along it
on both sides; otherwise :class:`~.compatible.MeshError` says so and the caller falls back to
a mesh that is not symmetric. The positions are the centred ones of step 1 (turned back):
:class:`Centred` moves a path on the mesh to where the axis is at t.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import shapely
from numpy.typing import NDArray

from ..geometry.polygon import distance_to_edges, signed_area
from .compatible import (FRAME_MARGIN, CompatibleMesh, CutCount, MeshError, check_tiles, endpoint_rings, face_walk,
                         is_point, mesh_face)

__all__ = ["mirrored_mesh", "Centred"]


class Centred:
    """A path (``mover``: rigid or embedded) on a mesh whose sides were moved by ``shift_a``
    and ``shift_b`` to centre their axis (:func:`mirrored_mesh`): its frames moved back, by
    the shifts blended at t."""

    def __init__(self, mover: Any, shift_a: NDArray[np.float64], shift_b: NDArray[np.float64]):
        self.mover = mover
        self.mesh = mover.mesh
        self._shifts = (np.asarray(shift_a, dtype=np.float64), np.asarray(shift_b, dtype=np.float64))

    def at(self, t: float) -> NDArray[np.float64]:
        return self.mover.at(t) + ((1.0 - t) * self._shifts[0] + t * self._shifts[1])


def _turn(p: NDArray[np.float64], horizontal: bool, back: bool = False) -> NDArray[np.float64]:
    """A quarter turn (exact in floating point) taking a horizontal axis to a vertical one
    (``back``: the other way)."""
    if not horizontal:
        return p
    return np.column_stack([p[:, 1], -p[:, 0]]) if back else np.column_stack([-p[:, 1], p[:, 0]])


def _symmetric(p: NDArray[np.float64], sigma: NDArray[np.int64], drawn: NDArray[np.bool_]) -> tuple[
        NDArray[np.float64], float]:
    """``p`` moved so that its axis is x = 0 and made exactly symmetric about it; and where
    the axis was (found from the ``drawn`` vertices: not the small copies standing in for
    a point, which sit where there was room)."""
    use = drawn if drawn.any() else np.ones(len(p), dtype=bool)
    centre = float(np.mean(0.5 * (p[use, 0] + p[sigma[use], 0])))
    q = p - [centre, 0.0]
    mirrored = q[sigma] * [-1.0, 1.0]
    q = 0.5 * (q + mirrored)
    _exact(q, sigma, np.arange(len(q)))
    return q, centre


def _exact(q: NDArray[np.float64], sigma: NDArray[np.int64], vs: NDArray[np.int64]) -> None:
    """Vertices ``vs`` of ``q`` (closed under ``sigma``, in place) made exact mirror images
    about x = 0: each pair written from its first vertex, a vertex its own image on the axis."""
    lead = vs[vs <= sigma[vs]]
    q[sigma[lead]] = q[lead] * [-1.0, 1.0]
    q[vs[sigma[vs] == vs], 0] = 0.0


def _keep_sides(pa: NDArray[np.float64], pb: NDArray[np.float64], ring: NDArray[np.int64], sigma: NDArray[np.int64],
                scale: float, k: int) -> None:
    """A contour on the axis (vertices ``ring``) runs from one of its two axis vertices to
    the other on the left, and back on the right. Symmetrising can put a vertex of its
    left run a hair right of the axis (a chamfered corner there, a node a rounding error
    across): such vertices (within ``config.MESH_UNTIE`` of the shape's size ``scale``) are
    put a hair left, their mirror images a hair right, on both sides (in place)."""
    from .. import config

    on = np.nonzero(sigma[ring] == ring)[0]
    first, second = ring[on[0] + 1:on[1]], np.concatenate([ring[on[1] + 1:], ring[:on[0]]])
    if not len(first) or not len(second):  # (no run on one side: no mesh, said later)
        return
    for side in (pa, pb):
        left = first if side[first, 0].mean() < side[second, 0].mean() else second
        wrong = left[side[left, 0] >= 0]
        if not len(wrong):
            continue
        if np.any(side[wrong, 0] > config.MESH_UNTIE * scale):
            raise MeshError(f"contour {k} crosses its mirror axis more than twice", (k,))
        side[wrong, 0] = -1e-7 * scale
        side[sigma[wrong], 0] = 1e-7 * scale


def _axis_order(face: list[int], span: tuple[int, int], sides: tuple[NDArray[np.float64], NDArray[np.float64]],
                grown: tuple[list[bool], list[bool]], ends: Any, offsets: NDArray[np.int64],
                sigma: NDArray[np.int64], parents: list[int]) -> None:
    """Contours on the axis within one face (``face``; the face meets the axis from vertex
    ``span[0]`` to ``span[1]``) must meet it in the same order on both sides, each
    between its neighbours. A contour that grows or shrinks (a point on one side,
    ``grown``, there a small copy) may sit out of that order where the plan put its point,
    or across a neighbour's crossing or the face's own. The order kept: the contours drawn
    on both sides as they are (when they agree: else no mirrored mesh), each of the others
    between them where the side it is drawn on has it (and, between the same two, by
    where it is drawn, the two drawings' heights taken as one). A side whose copies break
    that order has them put back (in place), small copies again — with the contours inside
    them, copies too — on the axis amid the free stretch between their neighbours."""
    keys = [lambda k, p=p: float(p[ends(k)[0], 1]) for p in sides]
    firm = sorted((k for k in face if not grown[0][k] and not grown[1][k]), key=keys[0])
    if firm != sorted(firm, key=keys[1]):
        return

    def gap(k: int, side: int) -> int:
        """Which stretch between the firm contours contour k starts in on ``side``."""
        return sum(keys[side](f) < keys[side](k) for f in firm)

    def drawn(k: int) -> int:
        """The side where contour k is drawn (not a copy)."""
        return 1 if grown[0][k] else 0

    order: list[int] = []
    for g in range(len(firm) + 1):  # (a gap's copies by where they are drawn, either side's)
        order += sorted((k for k in face if grown[0][k] != grown[1][k] and gap(k, drawn(k)) == g),
                        key=lambda k: keys[drawn(k)](k))
        if g < len(firm):
            order.append(firm[g])
    for side in (0, 1):
        here, there = sides[side], sides[1 - side]
        along = [span[0]] + [v for k in order for v in ends(k)] + [span[1]]
        if not any(grown[side][k] for k in face) or np.all(np.diff(here[along, 1]) > 0):
            continue
        i = 0
        while i < len(order):
            if not grown[side][order[i]]:
                i += 1
                continue
            j = i
            while j < len(order) and grown[side][order[j]]:
                j += 1
            lo = here[span[0], 1] if i == 0 else here[ends(order[i - 1])[1], 1]
            hi = here[span[1], 1] if j == len(order) else here[ends(order[j])[0], 1]
            if hi <= lo:
                return
            nests = [_nest(k, parents) for k in order[i:j]]
            if any(not grown[side][c] for nest in nests for c in nest):
                return
            moved = {c for nest in nests for c in nest}
            rings = [np.arange(offsets[k], offsets[k + 1]) for k in range(len(offsets) - 1) if k not in moved]
            p0 = here[np.concatenate(rings)]
            p1 = here[np.concatenate([np.roll(r, -1) for r in rings])]
            step = (hi - lo) / (j - i + 1)
            for n, nest in enumerate(nests):
                vs = np.arange(offsets[nest[0]], offsets[nest[0] + 1])
                every = np.concatenate([np.arange(offsets[c], offsets[c + 1]) for c in nest])
                at = np.array([0.0, lo + (n + 1) * step])
                centre = there[vs].mean(axis=0)
                room = min(float(distance_to_edges(at[None], p0, p1)[0]), 0.5 * step)
                radius = float(np.hypot(*(there[vs] - centre).T).max())
                if radius <= 0:
                    return
                here[every] = at + (there[every] - centre) * (0.2 * room / radius)
                _exact(here, sigma, every)
            i = j


def _ancestors(k: int, parents: list[int]) -> list[int]:
    """The contours that contour k lies inside, innermost first."""
    out = []
    while parents[k] >= 0:
        k = parents[k]
        out.append(k)
    return out


def _nest(k: int, parents: list[int]) -> list[int]:
    """Contour k and the contours inside it, k first."""
    out = [k]
    for c in out:
        out += [d for d, p in enumerate(parents) if p == c]
    return out


def mirrored_mesh(rings_a: list[NDArray[np.float64]], rings_b: list[NDArray[np.float64]], sigma: NDArray[np.int64],
                  axis: str, margin: float = FRAME_MARGIN, bend: bool = True) -> tuple[
                      CompatibleMesh, NDArray[np.float64], NDArray[np.float64]]:
    """A mirror-symmetric :class:`~.compatible.CompatibleMesh` for closed polygons
    ``rings_a[i]`` ↔ ``rings_b[i]`` that are mirror images of each other about an
    ``axis`` (``"vertical"`` or ``"horizontal"``) line on each side, vertex ``v`` (counted
    through the rings stacked) of vertex ``sigma[v]``; and the shifts (on A, on B) that
    take its positions back to where the sides' axes are. Raises
    :class:`~.compatible.MeshError` when there is none (see the module docstring)."""
    n_in = sum(len(r) for r in rings_a)
    sigma = np.asarray(sigma, dtype=np.int64)
    if len(sigma) != n_in or np.any(sigma[sigma] != np.arange(n_in)):
        raise MeshError("the vertices' mirror images do not pair")
    ra, rb, parents = endpoint_rings(list(rings_a), list(rings_b))
    offsets = np.cumsum([0] + [len(r) for r in ra]).astype(np.int64)
    nv = int(offsets[-1])
    horizontal = axis == "horizontal"
    drawn = [np.repeat([not is_point(r) for r in side], [len(r) for r in side]) for side in (rings_a, rings_b)]
    (pa, ca), (pb, cb) = (_symmetric(_turn(np.vstack(r), horizontal), sigma, d) for r, d in zip((ra, rb), drawn))
    contour_of = np.repeat(np.arange(len(ra)), np.diff(offsets))
    fixed = sigma == np.arange(nv)
    kinds = []
    for k in range(len(ra)):
        vs = np.arange(offsets[k], offsets[k + 1])
        if np.all(contour_of[sigma[vs]] == k):
            if np.count_nonzero(fixed[vs]) != 2:
                raise MeshError(f"contour {k} meets its mirror axis in {np.count_nonzero(fixed[vs])} vertices, not 2",
                                (k,))
            kinds.append("axis")
        elif np.all(pa[vs, 0] < 0) and np.all(pb[vs, 0] < 0):
            kinds.append("left")
        elif np.all(pa[vs, 0] > 0) and np.all(pb[vs, 0] > 0):
            kinds.append("right")
        else:
            raise MeshError(f"contour {k} crosses its mirror axis but is not its own mirror image", (k,))
    scale = float(np.ptp(np.vstack([pa, pb]), axis=0).max())
    for k in (k for k in range(len(ra)) if kinds[k] == "axis"):
        _keep_sides(pa, pb, np.arange(offsets[k], offsets[k + 1]), sigma, scale, k)
    both = np.vstack([pa, pb])
    lo, hi = both.min(axis=0), both.max(axis=0)
    pad = margin * float(max(hi - lo)) + 1e-9 * float(max(np.abs(hi).max(), np.abs(lo).max(), 1.0))
    x = float(max(-lo[0], hi[0])) + pad
    y0, y1 = float(lo[1]) - pad, float(hi[1]) + pad
    frame_pts = np.array([[-x, y0], [0.0, y0], [x, y0], [x, y1], [0.0, y1], [-x, y1]])
    frame = np.arange(nv, nv + 6)
    pa, pb = np.vstack([pa, frame_pts]), np.vstack([pb, frame_pts])
    turn = [signed_area(pa[offsets[k]:offsets[k + 1]]) for k in range(len(ra))]

    def ids(k: int, positive: bool) -> list[int]:
        v = list(range(int(offsets[k]), int(offsets[k + 1])))
        return v if (turn[k] > 0) == positive else v[::-1]

    def arc(k: int, order: list[int], start: int, stop: int) -> list[int]:
        """The vertices of ring ``k`` (in ``order``) from ``start`` to ``stop``, which must
        run left of the axis on both sides."""
        i = order.index(start)
        run = order[i:] + order[:i]
        run = run[:run.index(stop) + 1]
        inner = np.array(run[1:-1], dtype=np.int64)
        if len(inner) == 0 or np.any(pa[inner, 0] >= 0) or np.any(pb[inner, 0] >= 0):
            raise MeshError(f"contour {k} does not run round the left of its mirror axis", (k,))
        return run

    def ends(k: int) -> tuple[int, int]:
        """The bottom and top vertices where contour k meets the axis (the same on both sides)."""
        f = [int(v) for v in np.arange(offsets[k], offsets[k + 1]) if fixed[v]]
        low = sorted(f, key=lambda v: pa[v, 1])
        if sorted(f, key=lambda v: pb[v, 1]) != low:
            raise MeshError(f"contour {k} meets its axis the other way up on side B", (k,))
        return low[0], low[1]

    grown = ([is_point(r) for r in rings_a], [is_point(r) for r in rings_b])
    depth = [len(_ancestors(k, parents)) for k in range(len(ra))]
    for outer in [-1] + sorted((k for k in range(len(ra)) if kinds[k] == "axis"), key=lambda k: depth[k]):
        face = [k for k, p in enumerate(parents) if p == outer and kinds[k] == "axis"]
        if face:  # (outermost first: a copy moved takes the copies inside it along)
            span = (int(frame[1]), int(frame[4])) if outer < 0 else ends(outer)
            _axis_order(face, span, (pa, pb), grown, ends, offsets, sigma, parents)
    faces: list[tuple[int, list[int], list[list[int]]]] = []  # (outer contour or -1, outer walk, holes)
    for outer in [-1] + list(range(len(ra))):
        children = [k for k, p in enumerate(parents) if p == outer]
        if outer >= 0 and kinds[outer] == "right":
            continue
        if outer >= 0 and kinds[outer] == "left":
            faces.append((outer, ids(outer, True), [ids(k, False) for k in children]))
            continue
        on_axis = sorted((k for k in children if kinds[k] == "axis"), key=lambda k: pa[ends(k)[0], 1])
        if outer < 0:
            bottom, top, back = int(frame[1]), int(frame[4]), [int(frame[4]), int(frame[5]), int(frame[0]),
                                                                  int(frame[1])]
        else:
            bottom, top = ends(outer)
            back = arc(outer, ids(outer, True), top, bottom)
        walk = [bottom]
        for k in on_axis:
            low, high = ends(k)
            walk += arc(k, ids(k, False), low, high)
        walk += back[:-1]
        along = [bottom] + [v for k in on_axis for v in ends(k)] + [top]
        for side in (pa, pb):  # the axis's pieces in the same order, bottom to top, on both sides
            if np.any(np.diff(side[along, 1]) <= 0):
                raise MeshError("the contours meet their mirror axis in another order on side B")
        faces.append((outer, walk, [ids(k, False) for k in children if kinds[k] == "left"]))
    walks = []
    cuts = CutCount()  # (one bound for all the faces)
    for outer, walk, holes in faces:  # (a cut that bends adds vertices: on the left, mirrored below)
        try:
            w, (pa, pb) = face_walk(walk, holes, (pa, pb), bend, cuts)
        except shapely.errors.GEOSException as e:  # (GEOS's constrained triangulation of a half face, for a bent cut)
            raise MeshError(f"no cut frees a hole of a half face: {e}") from None
        walks.append((outer, w))
    tris, inside = [], []
    extra_a, extra_b = [pa], [pb]
    count = len(pa)
    for outer, w in walks:
        tri, sa, sb = mesh_face(w, pa, pb, count)
        tris.append(tri)
        inside.append(np.full(len(tri), outer >= 0))
        extra_a.append(sa)
        extra_b.append(sb)
        count += len(sa)
    # the half simplified (Steiner vertices collapsed, edges flipped, smoothed) before it
    # is mirrored: on the axis its edges have a triangle on one side only, and stay
    from .simplify import simplify

    small = simplify(CompatibleMesh(np.vstack(extra_a), np.vstack(extra_b), np.vstack(tris), nv, frame,
                                    np.concatenate(inside), offsets))
    a_half, b_half, half, inside = small.a, small.b, small.triangles, [small.inside]
    steiner = len(a_half) - nv - 6  # (and the bent cuts' vertices)
    mirror_of = np.concatenate([sigma, frame[[2, 1, 0, 5, 4, 3]], nv + 6 + steiner + np.arange(steiner)])
    a = np.vstack([a_half, a_half[nv + 6:] * [-1.0, 1.0]])
    b = np.vstack([b_half, b_half[nv + 6:] * [-1.0, 1.0]])
    mirrored = mirror_of[half][:, [0, 2, 1]]  # a mirror image turns the other way
    # (a left or symmetric face's triangles, then their mirror images: on the axis, a
    # symmetric face's two halves meet edge to edge)
    triangles = np.vstack([half, mirrored])
    flags = np.concatenate(inside + inside)
    a, b = _turn(a, horizontal, back=True), _turn(b, horizontal, back=True)
    check_tiles(a, b, triangles, float(2 * x * (y1 - y0)))
    shift = [_turn(np.array([[c, 0.0]]), horizontal, back=True)[0] for c in (ca, cb)]
    image = np.concatenate([mirror_of, nv + 6 + np.arange(steiner)])
    return CompatibleMesh(a, b, triangles, nv, frame, flags, offsets, image), shift[0], shift[1]
