"""Vertex paths on compatible meshes, per shape: ``rigid``, ``embedded`` (guaranteed) and
the default ``auto`` that picks, with the reason for each choice.

A shape's compatible contours are flattened with provenance (:mod:`vecblend.mesh.flatten`,
within ``config.MESH_TOLERANCE`` of the shape's diagonal), both endpoint polygons are
triangulated compatibly out to a frame (:mod:`vecblend.mesh.compatible`), and a frame's
contour vertices come from the mesh at t (:mod:`vecblend.mesh.rigid`,
:mod:`vecblend.mesh.embed`).

The written curves keep their Béziers. A meshed shape's segments are split at the
flattening's vertices (the same curves, more nodes: :func:`~vecblend.morph.plan.subdivided`),
so that every mesh vertex on a contour is a node. In a frame each piece is the straight
blend of its two ends' pieces, moved so that its ends sit on the mesh's vertices at t: the
similarity (turn and scale) taking its blended chord to the mesh's edge carries its
handles. So the written curve passes through every vertex of the valid polygon, and
between two of them it bulges from that polygon's edge by the same fraction of the edge
as the blended piece bulges from its chord — a fraction the flattening keeps small (within
``config.MESH_TOLERANCE`` of the shape's diagonal on either side). That is how the
guarantee of the embedding — no contour crosses itself or another, at any t — carries to
the curves: exactly for the polygon, and for the curves wherever no other edge comes
closer to an edge than its bulge (the tests check frames on a finer flattening).

``auto``, per shape, cheapest first: the straight-line path when
:func:`vecblend.knots.linear_contacts` proves it meets no knot; else the rigid path when
its frames at ``config.RIGID_CHECKS`` times check clean (:func:`vecblend.knots.ring_knots`);
else the embedded path. Shapes a mesh cannot take (open contours, endpoints that knot,
contours nested differently on the two sides) keep the straight-line path, and the report
says why.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..knots import linear_contacts, ring_knots
from ..mesh.compatible import MeshError, compatible_mesh
from ..mesh.embed import Embedding
from ..mesh.flatten import CHAMFER, Flattening, chamfer, flatten_pair
from ..mesh.rigid import Rigid
from ..mesh.simplify import simplify
from .plan import MorphPlan

__all__ = ["ShapePath", "MeshPath", "Meshed", "choose_paths", "MESH_PATHS"]

#: the path models that need a mesh
MESH_PATHS = ("rigid", "embedded", "auto")


@dataclass(frozen=True)
class ShapePath:
    """The vertex path one shape got (``path``) and why (``reason``)."""

    shape: int
    path: str
    reason: str


class MeshPath:
    """One shape's frames on a mesh: the correction to add to its straight-line blend.
    ``rows``: the shape's segment rows in the subdivided plan, one per flattened vertex
    (the segment that starts there); ``flat``: its flattening; ``mover``: the mesh's path."""

    def __init__(self, shape: int, rows: tuple[int, int], flat: Flattening, mover: Rigid | Embedding):
        self.shape = shape
        self.rows = rows
        self.flat = flat
        self.mover = mover
        nv = len(flat.a)
        if rows[1] - rows[0] != nv:
            raise ValueError(f"{rows[1] - rows[0]} segment rows for {nv} flattened vertices")
        nxt = np.arange(nv) + 1
        nxt[flat.offsets[1:] - 1] = flat.offsets[:-1]
        self._next = nxt

    def place(self, t: float, base: NDArray[np.float64]) -> None:
        """Move the shape's rows at t, ``base`` (``(k, 4, 2)``, their straight-line blend),
        onto the mesh: each piece's ends to the mesh's vertices, and the piece carried by
        the similarity that takes its blended chord to the new one (a piece whose blended
        chord is a point becomes a straight segment)."""
        pos = self.mover.at(t)[:len(self.flat.a)]
        p0, p3 = pos, pos[self._next]
        b0 = base[:, 0].copy()
        cb = base[:, 3] - b0
        cn = p3 - p0
        zb = cb[:, 0] + 1j * cb[:, 1]
        zn = cn[:, 0] + 1j * cn[:, 1]
        scale = float(np.abs(zn).max()) if len(zn) else 0.0
        tiny = np.abs(zb) <= 1e-9 * max(scale, 1e-300)
        z = np.where(tiny, 0.0, zn / np.where(tiny, 1.0, zb))
        for h, straight in ((1, 1.0 / 3.0), (2, 2.0 / 3.0)):
            rel = base[:, h] - b0
            w = z * (rel[:, 0] + 1j * rel[:, 1])
            moved = np.column_stack([w.real, w.imag])
            base[:, h] = p0 + np.where(tiny[:, None], straight * cn, moved)
        base[:, 0] = p0
        base[:, 3] = p3

    def rings_at(self, t: float) -> list[NDArray[np.float64]]:
        pos = self.mover.at(t)
        off = self.flat.offsets
        return [pos[off[c]:off[c + 1]] for c in range(len(off) - 1)]


@dataclass(frozen=True, eq=False)
class Meshed:
    """A shape that got a mesh: its flattening and the path on the mesh (before the plan
    is subdivided at the flattening's vertices)."""

    shape: int
    flat: Flattening
    mover: Rigid | Embedding


def _rings(flat: Flattening, side: int) -> list[NDArray[np.float64]]:
    pts = flat.side(side)
    off = flat.offsets
    return [pts[off[c]:off[c + 1]] for c in range(len(off) - 1)]


def choose_paths(plan: MorphPlan, sa: NDArray[np.float64], sb: NDArray[np.float64],
                 path: str) -> tuple[list[ShapePath], list[Meshed]]:
    """Per shape of ``plan`` (sides ``sa``, ``sb`` as the frames blend them) the path it gets
    under ``path`` (``"rigid"``, ``"embedded"`` or ``"auto"``) and, for those on a mesh,
    their :class:`Meshed` record."""
    choices: list[ShapePath] = []
    meshes: list[Meshed] = []
    coff = plan.contour_offsets
    for k, s in enumerate(plan.shapes):
        cs = range(s.start, s.stop)
        if not len(cs):
            choices.append(ShapePath(k, "linear", "no contours"))
            continue
        if not all(bool(plan.closed[c]) for c in cs):
            choices.append(ShapePath(k, "linear", "open contours (strokes) have no mesh"))
            continue
        r0, r1 = int(coff[s.start]), int(coff[s.stop])
        box = np.vstack([sa[r0:r1].reshape(-1, 2), sb[r0:r1].reshape(-1, 2)])
        diag = float(np.hypot(*np.ptp(box, axis=0)))
        if diag <= 0:
            choices.append(ShapePath(k, "linear", "a point"))
            continue
        offsets = np.asarray(coff[s.start:s.stop + 1])
        flat = flatten_pair(sa, sb, offsets, config.MESH_TOLERANCE * diag, config.MESH_MAX_VERTICES)
        rule = "evenodd" if "evenodd" in (s.paint_a.fill_rule, s.paint_b.fill_rule) else "nonzero"
        size = CHAMFER * diag  # coincident vertices (collapsed segments) spread apart, on both sides
        ra, rb = [chamfer(r, size) for r in _rings(flat, 0)], [chamfer(r, size) for r in _rings(flat, 1)]
        if path == "auto":
            if ring_knots([r for r in ra if np.any(r != r[0])], rule) or \
                    ring_knots([r for r in rb if np.any(r != r[0])], rule):
                choices.append(ShapePath(k, "linear", "the drawings themselves knot"))
                continue
            if not linear_contacts(ra, rb, rule):
                choices.append(ShapePath(k, "linear", "proved knot-free"))
                continue
        try:
            mesh = simplify(compatible_mesh(ra, rb))
        except MeshError as e:
            choices.append(ShapePath(k, "linear", f"no mesh: {e}"))
            continue
        rigid = Rigid(mesh)
        if path in ("rigid", "auto"):
            if path == "rigid":
                choices.append(ShapePath(k, "rigid", "asked for"))
                meshes.append(Meshed(k, flat, rigid))
                continue
            ts = np.linspace(0.0, 1.0, config.RIGID_CHECKS + 2)[1:-1]
            off = flat.offsets
            if not any(ring_knots([x[off[c]:off[c + 1]] for c in range(len(off) - 1)], rule)
                       for x in (rigid.at(float(t)) for t in ts)):
                choices.append(ShapePath(k, "rigid", f"the straight path knots; rigid frames check clean at "
                                                     f"{config.RIGID_CHECKS} times"))
                meshes.append(Meshed(k, flat, rigid))
                continue
        meshes.append(Meshed(k, flat, Embedding(mesh, rigid)))
        choices.append(ShapePath(k, "embedded", "asked for" if path == "embedded" else
                                 "the straight and rigid paths knot; embedded never does"))
    return choices, meshes
