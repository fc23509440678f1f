"""Vertex paths on compatible meshes, per shape: ``rigid``, ``embedded`` (guaranteed) and
the default ``auto`` that picks, with the reason for each choice.

A shape's compatible contours are flattened with provenance (:mod:`vecblend.mesh.flatten`,
within ``config.MESH_TOLERANCE`` of the shape's diagonal), both endpoint polygons are
triangulated compatibly out to a frame (:mod:`vecblend.mesh.compatible`), and a frame's
contour vertices come from the mesh at t (:mod:`vecblend.mesh.rigid`,
:mod:`vecblend.mesh.embed`).

The written curves keep their Béziers: a frame is the straight-line blend of the control
points plus a *correction*, the mesh's displacement of the flattened vertices from their
straight-line places, fitted per segment as a cubic (exact at the segment's ends, least
squares at its inner samples; a line's correction is the straight blend of its ends'). At
every flattened vertex the written curve passes through the mesh's position (exactly at
nodes, within the fit at inner samples), so the guarantee of the embedding — no contour
crosses itself or another, at any t — holds for the polygon triangulated, and the curves
written stray from that polygon by no more than the flattening tolerance and the fit's
residual (measured on a four times finer flattening in the tests).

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

__all__ = ["ShapePath", "MeshPath", "choose_paths", "MESH_PATHS"]

#: the path models that need a mesh
MESH_PATHS = ("rigid", "embedded", "auto")


@dataclass(frozen=True)
class ShapePath:
    """The vertex path one shape got (``path``) and why (``reason``)."""

    shape: int
    path: str
    reason: str


class MeshPath:
    """One shape's frames on a mesh: the correction to add to its straight-line blend."""

    def __init__(self, shape: int, rows: tuple[int, int], flat: Flattening, mover: Rigid | Embedding):
        self.shape = shape
        self.rows = rows
        self.flat = flat
        self.mover = mover
        nv = len(flat.a)
        counts = flat.counts
        seg_start = np.cumsum(counts) - counts  # first vertex of each segment row
        contour_of_vertex = np.repeat(np.arange(len(flat.offsets) - 1), np.diff(flat.offsets))
        nxt = np.arange(nv) + 1
        last = flat.offsets[1:] - 1
        nxt[last] = flat.offsets[:-1]
        del contour_of_vertex
        self._groups = []
        for m in np.unique(counts).tolist():
            which = np.nonzero(counts == m)[0]
            starts = seg_start[which]
            idx = starts[:, None] + np.arange(m)[None, :]
            end = nxt[starts + m - 1]
            idx = np.hstack([idx, end[:, None]])
            pinv = None
            basis = None
            if m >= 2:
                u = np.arange(1, m) / m
                v = 1 - u
                basis = np.stack([v ** 3, 3 * v * v * u, 3 * v * u * u, u ** 3], axis=1)  # (m-1, 4)
                pinv = np.linalg.pinv(basis[:, 1:3])  # (2, m-1)
            self._groups.append((rows[0] + which, idx, basis, pinv))

    def correction(self, t: float) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
        """Segment rows and their control-point corrections at t (``(k, 4, 2)``)."""
        f = self.flat
        pos = self.mover.at(t)[:len(f.a)]
        d = pos - ((1.0 - t) * f.a + t * f.b)
        rows, out = [], []
        for seg_rows, idx, basis, pinv in self._groups:
            dd = d[idx]  # (k, m + 1, 2)
            c0, c3 = dd[:, 0], dd[:, -1]
            if pinv is None:
                c1, c2 = (2 * c0 + c3) / 3, (c0 + 2 * c3) / 3
            else:
                resid = dd[:, 1:-1] - basis[None, :, 0, None] * c0[:, None] - basis[None, :, 3, None] * c3[:, None]
                inner = np.einsum("cm,kmd->kcd", pinv, resid)
                c1, c2 = inner[:, 0], inner[:, 1]
            rows.append(seg_rows)
            out.append(np.stack([c0, c1, c2, c3], axis=1))
        return np.concatenate(rows), np.concatenate(out)

    def rings_at(self, t: float) -> list[NDArray[np.float64]]:
        pos = self.mover.at(t)
        off = self.flat.offsets
        return [pos[off[c]:off[c + 1]] for c in range(len(off) - 1)]


def _rings(flat: Flattening, side: int) -> list[NDArray[np.float64]]:
    pts = flat.side(side)
    off = flat.offsets
    return [pts[off[c]:off[c + 1]] for c in range(len(off) - 1)]


def choose_paths(plan: MorphPlan, sa: NDArray[np.float64], sb: NDArray[np.float64],
                 path: str) -> tuple[list[ShapePath], list[MeshPath]]:
    """Per shape of ``plan`` (sides ``sa``, ``sb`` as the frames blend them) the path it gets
    under ``path`` (``"rigid"``, ``"embedded"`` or ``"auto"``) and, for those on a mesh,
    their :class:`MeshPath`."""
    choices: list[ShapePath] = []
    meshes: list[MeshPath] = []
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
        ra, rb = _rings(flat, 0), _rings(flat, 1)
        if path == "auto":
            if ring_knots([r for r in ra if np.any(r != r[0])], rule) or \
                    ring_knots([r for r in rb if np.any(r != r[0])], rule):
                choices.append(ShapePath(k, "linear", "the drawings themselves knot"))
                continue
            if not linear_contacts(ra, rb, rule):
                choices.append(ShapePath(k, "linear", "proved knot-free"))
                continue
        size = CHAMFER * diag
        try:
            mesh = simplify(compatible_mesh([chamfer(r, size) for r in ra], [chamfer(r, size) for r in rb]))
        except MeshError as e:
            choices.append(ShapePath(k, "linear", f"no mesh: {e}"))
            continue
        rigid = Rigid(mesh)
        if path in ("rigid", "auto"):
            mp = MeshPath(k, (r0, r1), flat, rigid)
            if path == "rigid":
                choices.append(ShapePath(k, "rigid", "asked for"))
                meshes.append(mp)
                continue
            ts = np.linspace(0.0, 1.0, config.RIGID_CHECKS + 2)[1:-1]
            if not any(ring_knots(mp.rings_at(float(t)), rule) for t in ts):
                choices.append(ShapePath(k, "rigid", f"the straight path knots; rigid frames check clean at "
                                                     f"{config.RIGID_CHECKS} times"))
                meshes.append(mp)
                continue
        meshes.append(MeshPath(k, (r0, r1), flat, Embedding(mesh, rigid)))
        choices.append(ShapePath(k, "embedded", "asked for" if path == "embedded" else
                                 "the straight and rigid paths knot; embedded never does"))
    return choices, meshes
