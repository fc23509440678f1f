"""numba kernel of the meshed paths: a frame's pieces placed onto the mesh at t.

Private: arrays in, a status code out, for :class:`vecblend.morph.meshpaths.MeshPath`,
whose numpy docstring says what it does. Compiled on first use and cached
(``cache=True``): a morph that never builds a mesh never pays for it.
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = ["place_pieces"]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def place_pieces(out: np.ndarray, rows: np.ndarray, every: np.ndarray, nxt: np.ndarray, left: np.ndarray,
                 right: np.ndarray, room: float) -> int:  # pragma: no cover - numba
    """Move the pieces ``out[rows[k]]`` (cubic segments, ``(4, 2)`` each, holding their
    straight-line blend) onto the mesh vertices ``every`` at t: piece ``k`` runs from
    ``every[k]`` to ``every[nxt[k]]``, carried by the similarity from its blended chord to
    that edge, its handles put in order along the chord and their distances off it scaled
    until its control points lie within ``room`` of the triangle between the edge and the
    centroid of the mesh triangle beside it (third corners ``left[k]``, ``right[k]``).
    Returns 0."""
    n = rows.shape[0]
    scale = 0.0
    for k in range(n):
        scale = max(scale, math.hypot(every[nxt[k], 0] - every[k, 0], every[nxt[k], 1] - every[k, 1]))
    least = 1e-9 * max(scale, 1e-300)
    for k in range(n):
        r = rows[k]
        p0x, p0y = every[k, 0], every[k, 1]
        p3x, p3y = every[nxt[k], 0], every[nxt[k], 1]
        b0x, b0y = out[r, 0, 0], out[r, 0, 1]
        cbx, cby = out[r, 3, 0] - b0x, out[r, 3, 1] - b0y
        cnx, cny = p3x - p0x, p3y - p0y
        if math.hypot(cbx, cby) <= least:  # a blended chord that is a point: a straight piece
            for h in (1, 2):
                out[r, h, 0] = p0x + (h / 3.0) * cnx
                out[r, h, 1] = p0y + (h / 3.0) * cny
        else:
            ll = cbx * cbx + cby * cby
            # the similarity taking the blended chord to the mesh edge, as z = zn / zb
            zr = (cnx * cbx + cny * cby) / ll
            zi = (cny * cbx - cnx * cby) / ll
            r1x, r1y = out[r, 1, 0] - b0x, out[r, 1, 1] - b0y
            r2x, r2y = out[r, 2, 0] - b0x, out[r, 2, 1] - b0y
            f1 = min(max((r1x * cbx + r1y * cby) / ll, 0.0), 1.0)
            f2 = min(max((r2x * cbx + r2y * cby) / ll, f1), 1.0)
            o1 = (cbx * r1y - cby * r1x) / ll
            o2 = (cbx * r2y - cby * r2x) / ll
            nn = cnx * cnx + cny * cny
            if nn == 0.0:
                nn = 1.0
            shrink = 1.0
            for h in range(2):
                f = f1 if h == 0 else f2
                o = o1 if h == 0 else o2
                third = left[k] if o >= 0 else right[k]
                cx = (p0x + p3x + every[third, 0]) / 3.0 - p0x
                cy = (p0y + p3y + every[third, 1]) / 3.0 - p0y
                fc = (cx * cnx + cy * cny) / nn
                oc = abs(cnx * cy - cny * cx) / nn
                rise = f / fc if fc > 0 else np.inf
                fall = (1.0 - f) / (1.0 - fc) if fc < 1 else np.inf
                height = room * oc * min(rise, fall)
                need = height / abs(o) if abs(o) > height else 1.0
                shrink = min(shrink, need)
            if not np.isfinite(shrink):
                shrink = 0.0
            for h in range(2):
                f = f1 if h == 0 else f2
                o = (o1 if h == 0 else o2) * shrink
                rx = f * cbx - o * cby
                ry = f * cby + o * cbx
                out[r, h + 1, 0] = p0x + zr * rx - zi * ry
                out[r, h + 1, 1] = p0y + zr * ry + zi * rx
        out[r, 0, 0], out[r, 0, 1] = p0x, p0y
        out[r, 3, 0], out[r, 3, 1] = p3x, p3y
    return 0
