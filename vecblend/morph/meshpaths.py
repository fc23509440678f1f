"""Vertex paths on compatible meshes, per group of a shape's contours: ``rigid``,
``embedded`` (guaranteed) and the default ``auto`` that picks, with the reason for each
choice.

A shape's contours are split into groups that must share a mesh (:func:`contour_groups`:
their crossing changes the fill and they can meet); each group's compatible contours are
flattened with provenance (:mod:`vecblend.mesh.flatten`, within ``config.MESH_TOLERANCE``
of the shape's diagonal), both endpoint polygons are triangulated compatibly out to a
frame (:mod:`vecblend.mesh.compatible`), and a frame's contour vertices come from the
mesh at t (:mod:`vecblend.mesh.rigid`, :mod:`vecblend.mesh.embed`). A group no mesh holds
sheds the contours to blame (the error names them) and the rest is tried again.

The written curves keep their Béziers. A meshed shape's segments are split at the
flattening's vertices (the same curves, more nodes: :func:`~vecblend.morph.plan.subdivided`),
so that every mesh vertex on a contour is a node. In a frame each piece is the straight
blend of its two ends' pieces, moved so that its ends sit on the mesh's vertices at t: the
similarity (turn and scale) taking its blended chord to the mesh's edge carries its
handles. Each piece is then kept within its own part of the mesh at t (its control points
in the small triangle between its edge and the centroid of the mesh triangle on either
side, :meth:`MeshPath.place`): those parts of different edges share no inside and a curve
lies in the hull of its control points, so the guarantee of the embedding — no contour
crosses itself or another contour of its group, at any t — carries from the polygon to the
curves written, and to any flattening of them.

``auto``, per group, cheapest first: the straight-line path when
:func:`vecblend.knots.linear_contacts` proves it meets no knot; else the rigid path when
its frames at ``config.RIGID_CHECKS`` times check clean (:func:`vecblend.knots.ring_knots`);
else the embedded path. Groups a mesh cannot take (open contours, endpoints that knot,
contours touching each other) keep the straight-line path: the report says why. A shape
whose correspondence was made mirror-symmetric keeps the straight-line path when its
straight frames check clean (they are symmetric); else (and under ``rigid`` and
``embedded``) it is meshed, its segments flattened alike on mirror images, on a mesh that
is its own mirror image where one exists (:mod:`vecblend.mesh.mirrored`); elsewhere its
frames' moves off the straight lines are made symmetric (:mod:`vecblend.morph.mirror`; not
under ``embedded``, which keeps its guarantee), and :func:`vecblend.morph` takes the
search's own correspondence where the symmetric moves would knot, or under ``embedded``,
when its frames lean less. A matched contour nested differently on the two
sides is made a contour that shrinks and one that grows (:func:`choose_paths` names them,
:func:`~vecblend.morph.plan.unpaired` splits them, and the paths are chosen again).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..geometry.polygon import shifted_copy, signed_area
from ..knots import linear_contacts, relevant_pairs, ring_knots
from ..mesh.compatible import FRAME_MARGIN, MeetError, MeshError, NestingError, compatible_mesh, is_point
from ..mesh.flatten import CHAMFER, Flattening, chamfer, flatten_pair, separate, untie
from ..mesh.simplify import simplify
from .mirror import mirror_rows, split_mirror
from .plan import MorphPlan

#: the sizes of shape (its diagonal) a mesh is built for: beyond them squared lengths and
#: areas underflow or overflow (a circle of radius 1e-300 made GEOS divide by zero)
MESH_SIZES = (1e-150, 1e150)

if TYPE_CHECKING:  # the paths themselves need scipy's sparse solvers: loaded with the first mesh
    from ..mesh.embed import Embedding
    from ..mesh.mirrored import Centred
    from ..mesh.rigid import Rigid

__all__ = ["ShapePath", "MeshPath", "Meshed", "Mirrored", "choose_paths", "contour_groups", "MESH_PATHS",
           "MIRRORED_PATHS"]

#: the path models that need a mesh
MESH_PATHS = ("rigid", "embedded", "auto")
#: the mesh paths whose frames keep the mirror where the correspondence does: on a mesh
#: that is its own mirror image, else (not ``embedded``, which keeps its guarantee: an
#: average of two embeddings need not embed) by moves averaged with their mirror image
MIRRORED_PATHS = ("rigid", "embedded", "auto")


@dataclass(frozen=True)
class ShapePath:
    """The vertex path a group of one shape's contours got (``path``) and why (``reason``).
    ``contours``: the group (contour indices in the plan's shape; all of them unless the
    shape was split into groups that cannot meet or whose meeting changes nothing)."""

    shape: int
    path: str
    reason: str
    contours: tuple[int, ...] = ()


class MeshPath:
    """One group's frames on a mesh. ``rows``: the group's segment rows in the subdivided
    plan, one per flattened vertex (the piece that starts there), in the mesh's order;
    ``offsets``: where each contour's vertices start among them; ``mover``: the mesh's path."""

    def __init__(self, rows: NDArray[np.int64], offsets: NDArray[np.int64], mover: Rigid | Embedding | Centred):
        self.rows = rows
        self.offsets = offsets
        self.mover = mover
        nv = len(rows)
        nxt = np.arange(nv) + 1
        nxt[offsets[1:] - 1] = offsets[:-1]
        self._next = nxt
        # each contour edge k -> nxt[k] is a mesh edge: the third vertex of the triangle on
        # its left and of the one on its right
        tris = mover.mesh.triangles
        size = len(mover.mesh.a)
        keys = np.concatenate([tris[:, k] * size + tris[:, (k + 1) % 3] for k in range(3)])
        third = np.concatenate([tris[:, (k + 2) % 3] for k in range(3)])
        order = np.argsort(keys)
        keys, third = keys[order], third[order]
        edge = np.arange(nv)
        self._left = third[np.searchsorted(keys, edge * size + nxt)]
        self._right = third[np.searchsorted(keys, nxt * size + edge)]

    def place(self, t: float, out: NDArray[np.float64]) -> None:
        """Move the group's rows of ``out`` (the frame at t, holding their straight-line
        blend) onto the mesh: each piece's ends to the mesh's vertices, and the piece carried
        by the similarity that takes its blended chord to the new one (a piece whose blended
        chord is a point becomes a straight segment).

        Each piece is then kept in its own part of the mesh at t, so that the curves are as
        free of crossings as the mesh's polygon: its handles put in order along its chord
        (``0 <= f1 <= f2 <= 1``, their distances off it kept), so that it runs monotonically
        along the chord and cannot loop; and its handles' distances off the chord scaled
        down, where needed, until its control points lie within ``config.MESH_CURVE_ROOM``
        of the triangle between its edge and the centroid of the mesh triangle beside it,
        on each side. Those small triangles of different edges share no inside, and the
        curve lies in the hull of its control points: no two pieces meet but at their
        common ends."""
        from ._kernels import place_pieces

        place_pieces(out, self.rows, self.mover.at(t), self._next, self._left, self._right,
                     float(config.MESH_CURVE_ROOM))


@dataclass(frozen=True, eq=False)
class Mirrored:
    """A shape whose correspondence commutes with a mirror about ``axis``, on a mesh:
    ``sigma``, per row of the shape (counted from its first, after its segments were cut at
    the flattening's vertices), the row that is its mirror image
    (:func:`~vecblend.morph.mirror.split_mirror`); None when the rows do not pair so (a
    contour whose correspondence was not made symmetric). ``rows``: the rows whose moves
    are to be made symmetric (those on meshes that are not their own mirror image, with
    their mirror images)."""

    shape: int
    sigma: NDArray[np.int64] | None
    axis: str
    rows: NDArray[np.bool_] | None = None


@dataclass(frozen=True, eq=False)
class Meshed:
    """A group that got a mesh: its shape, its vertices in that shape's flattening (in the
    mesh's order; ``offsets`` per contour), the shape's flattening and the path on the mesh
    (before the plan is subdivided at the flattening's vertices)."""

    shape: int
    vertices: NDArray[np.int64]
    offsets: NDArray[np.int64]
    flat: Flattening
    mover: Rigid | Embedding | Centred


def _rings(flat: Flattening, side: int) -> list[NDArray[np.float64]]:
    pts = flat.side(side)
    off = flat.offsets
    return [pts[off[c]:off[c + 1]] for c in range(len(off) - 1)]


def contour_groups(ra: list[NDArray[np.float64]], rb: list[NDArray[np.float64]], rule: str,
                   margin: float = FRAME_MARGIN) -> list[list[int]]:
    """The contours split into groups that can be meshed apart: two contours share a group
    when their crossing would change the fill (:func:`vecblend.knots.relevant_pairs`) and
    their groups' frames (the box around both sides, grown by ``margin``, which no vertex
    of a meshed path leaves) overlap. Contours whose crossing changes nothing (outlines
    winding the same way under nonzero) or that cannot meet need no common mesh."""
    n = len(ra)
    wind = [signed_area(b) if is_point(a) else signed_area(a) for a, b in zip(ra, rb)]
    rel = relevant_pairs(wind, rule)
    lo = np.array([np.minimum(a.min(axis=0), b.min(axis=0)) for a, b in zip(ra, rb)])
    hi = np.array([np.maximum(a.max(axis=0), b.max(axis=0)) for a, b in zip(ra, rb)])
    label = list(range(n))
    while True:
        groups: dict[int, list[int]] = {}
        for i, g in enumerate(label):
            groups.setdefault(g, []).append(i)
        keys = sorted(groups)
        frames = {}
        for g in keys:
            glo, ghi = lo[groups[g]].min(axis=0), hi[groups[g]].max(axis=0)
            pad = margin * float((ghi - glo).max())
            frames[g] = (glo - pad, ghi + pad)
        merged = False
        for x in range(len(keys)):
            for y in range(x + 1, len(keys)):
                g, h = keys[x], keys[y]
                (al, ah), (bl, bh) = frames[g], frames[h]
                if np.any(ah < bl) or np.any(bh < al):
                    continue
                if rel[np.ix_(groups[g], groups[h])].any():
                    for i in groups[h]:
                        label[i] = g
                    merged = True
                    break
            if merged:
                break
        if not merged:
            return [groups[g] for g in keys]


def choose_paths(plan: MorphPlan, sa: NDArray[np.float64], sb: NDArray[np.float64],
                 path: str, memo: dict[tuple[object, ...], object] | None = None
                 ) -> tuple[list[ShapePath], list[Meshed], list[int], list[Mirrored]]:
    """Per shape of ``plan`` (sides ``sa``, ``sb`` as the frames blend them), per group of
    its contours (:func:`contour_groups`), the path it gets under ``path`` (``"rigid"``,
    ``"embedded"`` or ``"auto"``); for the groups on a mesh, their :class:`Meshed` record;
    the matched contours (indices in ``plan.contours``) that no mesh took because they
    nest differently on the two sides (:func:`~vecblend.morph.plan.unpaired` makes each a
    contour that shrinks and one that grows, which a mesh can hold); and the mirrored
    shapes on a mesh under ``MIRRORED_PATHS``, with their rows' mirror images once cut at
    the flattening's vertices (:class:`Mirrored`). ``memo``: a dict kept
    between calls on plans that differ in a few contours (the plan made again with those
    unpaired): a group of the very same polygons gets the path it got before, unmeshed
    again."""
    choices: list[ShapePath] = []
    meshes: list[Meshed] = []
    unpair: list[int] = []
    mirrors: list[Mirrored] = []
    coff = plan.contour_offsets
    for k, s in enumerate(plan.shapes):
        cs = range(s.start, s.stop)
        every = tuple(range(len(cs)))
        if not len(cs):
            choices.append(ShapePath(k, "linear", "no contours"))
            continue
        if not all(bool(plan.closed[c]) for c in cs):
            choices.append(ShapePath(k, "linear", "open contours (strokes) have no mesh", every))
            continue
        r0, r1 = int(coff[s.start]), int(coff[s.stop])
        box = np.vstack([sa[r0:r1].reshape(-1, 2), sb[r0:r1].reshape(-1, 2)])
        diag = float(np.hypot(*np.ptp(box, axis=0)))
        if diag <= 0:
            choices.append(ShapePath(k, "linear", "a point", every))
            continue
        if not MESH_SIZES[0] < diag < MESH_SIZES[1]:  # squared lengths and areas would underflow or overflow
            choices.append(ShapePath(k, "linear", f"no mesh for a shape {diag:g} across (outside {MESH_SIZES[0]:g} to "
                                                  f"{MESH_SIZES[1]:g})", every))
            continue
        offsets = np.asarray(coff[s.start:s.stop + 1])
        sigma = None
        if s.mirror is not None and path in MIRRORED_PATHS:
            if path == "auto" and not s.mirror_knots:
                # the straight path of a symmetric correspondence is symmetric at every t
                choices.append(ShapePath(k, "linear", "straight lines keep the mirror and check clean", every))
                continue
            sigma = mirror_rows(sa[r0:r1], sb[r0:r1], offsets - offsets[0], s.mirror,
                                config.MIRROR_ROW_TOLERANCE * diag)
        flat = flatten_pair(sa, sb, offsets, config.MESH_TOLERANCE * diag, config.MESH_MAX_VERTICES, sigma)
        rule = "evenodd" if "evenodd" in (s.paint_a.fill_rule, s.paint_b.fill_rule) else "nonzero"
        size = CHAMFER * diag  # coincident vertices (collapsed segments) spread apart, on both sides
        limit = config.MESH_UNTIE * diag  # tiny loops (where a contour closes, at cusps): collapsed
        # (straight lines keep those loops, as the drawings have them; the continuous test
        # proves the rest of the contours never meet)
        ra, rb = (separate([chamfer(untie(chamfer(r, size), limit), size) for r in _rings(flat, side)], size)
                  for side in (0, 1))
        queue = contour_groups(ra, rb, rule)
        asymmetric: set[int] = set()  # the contours on meshes that are not their own mirror image
        apart: dict[tuple[int, ...], str] = {}  # groups split from contours to blame: which, and why
        sub = split_mirror(sigma, flat.counts) if sigma is not None else None  # the pieces' mirror images
        vmirror = _vertex_mirror(sub, flat.offsets) if sub is not None else None
        while queue:
            group = queue.pop(0)
            mirror = _group_mirror(vmirror, flat.offsets, group, str(s.mirror)) if vmirror is not None else None
            key = (path, rule, *(ra[c].tobytes() for c in group), None, *(rb[c].tobytes() for c in group),
                   None if mirror is None else mirror[0].tobytes())
            got = memo.get(key) if memo is not None else None
            if not isinstance(got, _Choice):
                got = _choose(path, [ra[c] for c in group], [rb[c] for c in group], rule, mirror)
                if memo is not None:
                    memo[key] = got
            if got.nesting:
                unpair.extend(s.start + group[i] for i in got.blamed if s.contours[group[i]].kind == "matched")
            if got.blamed and len(got.blamed) < len(group):  # the others may mesh without the contours to blame
                blamed = [group[i] for i in got.blamed]
                if got.meet:  # (either of two contours that meet may stay: the larger, which the others lie about)
                    kept, out = sorted(blamed, key=lambda c: abs(signed_area(ra[c])) + abs(signed_area(rb[c])))[::-1]
                    blamed = [out]
                    apart[tuple(c for c in group if c != out)] = \
                        f"; meshed apart from contour {out}, which meets contour {kept} on side {got.meet}"
                else:
                    apart[tuple(c for c in group if c not in blamed)] = \
                        f"; meshed apart from contour{'s' * (len(blamed) > 1)} {', '.join(map(str, blamed))}"
                queue.append([c for c in group if c not in blamed])
                queue.extend([c] for c in blamed)
                continue
            choices.append(ShapePath(k, got.path, got.reason + apart.get(tuple(group), ""), tuple(group)))
            if got.mover is not None and not got.symmetric:
                asymmetric.update(group)
            if got.mover is not None:
                verts = np.concatenate([np.arange(flat.offsets[c], flat.offsets[c + 1]) for c in group])
                goff = np.concatenate([[0], np.cumsum([flat.offsets[c + 1] - flat.offsets[c] for c in group])])
                meshes.append(Meshed(k, verts.astype(np.int64), goff.astype(np.int64), flat, got.mover))
        if s.mirror is not None and path in MIRRORED_PATHS and asymmetric:
            if sub is None or path == "embedded":  # (no averaging there: the caller may plan it again)
                mirrors.append(Mirrored(k, None, str(s.mirror)))
            else:  # (meshes that are their own mirror image move symmetrically already)
                contour = np.searchsorted(flat.offsets, np.arange(len(sub)), side="right") - 1
                rows = np.isin(contour, sorted(asymmetric))
                rows &= rows[sub]
                if rows.any():
                    mirrors.append(Mirrored(k, sub, str(s.mirror), rows))
    return choices, meshes, sorted(set(unpair)), mirrors


@dataclass(frozen=True)
class _Choice:
    """One group's path, the reason, its mesh path (None: straight lines) and, when no mesh
    holds it, the contours to blame (indices in the group; empty when it is not theirs)
    and whether they nest differently on the two sides, or are two that meet (``meet``:
    the side where they do); ``symmetric``: the mesh is its own mirror image."""

    path: str
    reason: str
    mover: Rigid | Embedding | Centred | None = None
    blamed: tuple[int, ...] = ()
    nesting: bool = False
    symmetric: bool = False
    meet: str = ""


def _vertex_mirror(rows: NDArray[np.int64], offsets: NDArray[np.int64]) -> NDArray[np.int64]:
    """Per flattened vertex (the start of its piece, ``rows``: the pieces' mirror images,
    :func:`~vecblend.morph.mirror.split_mirror`), the vertex that is its mirror image: the
    end of its piece's mirror image, which is the start of the piece after that one."""
    contour = np.searchsorted(offsets, rows, side="right") - 1
    after = rows + 1
    wrap = after >= offsets[contour + 1]
    return np.where(wrap, offsets[contour], after).astype(np.int64)


def _group_mirror(vmirror: NDArray[np.int64], offsets: NDArray[np.int64], group: list[int],
                  axis: str) -> tuple[NDArray[np.int64], str] | None:
    """The vertices' mirror images within a group of contours (numbered as the group's
    polygons stacked), or None when some vertex's image lies outside the group."""
    verts = np.concatenate([np.arange(offsets[c], offsets[c + 1]) for c in group])
    local = np.full(int(offsets[-1]), -1, dtype=np.int64)
    local[verts] = np.arange(len(verts))
    got = local[vmirror[verts]]
    return None if np.any(got < 0) else (got, axis)


def _choose(path: str, ra: list[NDArray[np.float64]], rb: list[NDArray[np.float64]], rule: str,
            mirror: tuple[NDArray[np.int64], str] | None = None) -> _Choice:
    """The path of one group of contours (polygons ``ra``, ``rb``) under ``path``; with
    ``mirror`` (each vertex's mirror image, the axis), on a mirror-symmetric mesh when one
    holds (:func:`vecblend.mesh.mirrored.mirrored_mesh`)."""
    if path == "auto":
        moved = shifted_copy(ra, rb) is not None  # every frame is A moved: knots only where A has them
        if ring_knots([r for r in ra if not is_point(r)], rule) or (
                not moved and ring_knots([r for r in rb if not is_point(r)], rule)):
            return _Choice("linear", "the drawings themselves knot")
        if moved or not linear_contacts(ra, rb, rule, first=True):
            return _Choice("linear", "proved knot-free")
    from ..mesh.embed import closest_reference
    from ..mesh.rigid import Rigid

    mesh = None
    shifts = None  # a mirrored mesh's positions are centred on the axis: its paths moved back
    if mirror is not None:
        from ..mesh.mirrored import Centred, mirrored_mesh

        try:  # (simplified by halves inside: collapsing and flipping the whole would not keep the mirror)
            mesh, *shifts = mirrored_mesh(ra, rb, mirror[0], mirror[1])
        except MeshError:
            mesh = None

    def wrap(mover: Any) -> Any:
        return mover if shifts is None else Centred(mover, *shifts)

    if mesh is None:
        try:
            mesh = simplify(compatible_mesh(ra, rb))
        except MeshError as e:
            return _Choice("linear", f"no mesh: {e}", None, e.contours, isinstance(e, NestingError),
                           meet=e.side if isinstance(e, MeetError) else "")
    symmetric = mesh.mirror is not None
    note = "; on a mirror-symmetric mesh" if symmetric else ""

    def embedded(why: str, rigid: Rigid | None = None) -> _Choice:
        emb = closest_reference(mesh, rigid)
        if emb.reference == "rigid":
            why += "; following the rigid frames, which it strays from less than from straight lines"
        return _Choice("embedded", why + note, wrap(emb), symmetric=symmetric)

    if path == "embedded":
        return embedded("asked for")
    raw = Rigid(mesh)
    rigid = wrap(raw)
    if path == "rigid":
        return _Choice("rigid", "asked for" + note, rigid, symmetric=symmetric)
    if path == "auto":
        ts = np.linspace(0.0, 1.0, config.RIGID_CHECKS + 2)[1:-1]
        off = mesh.offsets
        if not any(ring_knots([x[off[c]:off[c + 1]] for c in range(len(off) - 1)], rule)
                   for x in (rigid.at(float(t)) for t in ts)):
            return _Choice("rigid", f"the straight path knots; rigid frames check clean at {config.RIGID_CHECKS} times"
                           + note, rigid, symmetric=symmetric)
    return embedded("the straight and rigid paths knot; embedded never does", raw)
