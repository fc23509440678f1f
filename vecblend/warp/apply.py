"""Applying a warp to a drawing, keeping curves.

An affine warp moves control points, exactly. Any other warp bends straight segments and
changes curves in ways no cubic follows exactly, so each cubic is replaced by the cubic
that has the warped end points and the warped end tangents (the Jacobian applied to the
handles: a Hermite fit, first-order exact), compared with the true image of the curve at
interior parameters, and halved by de Casteljau and fitted again where it strays more than
the tolerance (``config.WARP_TOLERANCE`` of the drawing's diagonal by default), down to
``config.WARP_MAX_DEPTH`` halvings. All segments of the drawing are refined together, as
arrays.

Stroke widths stay as they are unless ``scale_strokes`` is set (Illustrator's "scale strokes
and effects"): then each shape's own space — where its stroke and any user-space gradient
live — follows the warp's local affine approximation at the shape's centre, so strokes
thicken where the warp stretches. Bounding-box gradients follow the warped outline either
way.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from ..config import WARP_MAX_DEPTH, WARP_TOLERANCE
from ..model import Affine, Contour, Drawing, Shape, compose
from .base import Warp

__all__ = ["hermite_cubics", "warp_compatible", "warp_contours", "warp_drawing", "warp_segments"]

_PROBE = np.array([1 / 6, 2 / 6, 3 / 6, 4 / 6, 5 / 6])


def _bezier(seg: NDArray[np.float64], t: NDArray[np.float64]) -> NDArray[np.float64]:
    """(k, 4, 2) cubics at parameters t (m,): (k, m, 2)."""
    u = 1 - t
    b = np.stack([u ** 3, 3 * u * u * t, 3 * u * t * t, t ** 3], axis=1)  # (m, 4)
    return np.einsum("mj,kjd->kmd", b, seg)


def hermite_cubics(seg: NDArray[np.float64], warp: Warp) -> NDArray[np.float64]:
    """The Hermite cubic of each warped segment: warped ends, Jacobian-mapped handles."""
    ends = warp.map(np.concatenate([seg[:, 0], seg[:, 3]]))
    J = warp.jacobian(np.concatenate([seg[:, 0], seg[:, 3]]))
    k = len(seg)
    w0, w3 = ends[:k], ends[k:]
    h0 = np.einsum("kij,kj->ki", J[:k], seg[:, 1] - seg[:, 0])
    h3 = np.einsum("kij,kj->ki", J[k:], seg[:, 3] - seg[:, 2])
    return np.stack([w0, w0 + h0, w3 - h3, w3], axis=1)


def warp_compatible(seg: NDArray[np.float64], warp: Warp) -> NDArray[np.float64]:
    """A chain of segments warped without refinement, so that its structure stays (what a
    morph's compatible outlines need): :func:`hermite_cubics`, with each segment starting
    exactly where the one before it ends."""
    out = hermite_cubics(seg, warp)
    out[1:, 0] = out[:-1, 3]
    return out


def _halves(seg: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    p0, p1, p2, p3 = seg[:, 0], seg[:, 1], seg[:, 2], seg[:, 3]
    a, b, c = (p0 + p1) / 2, (p1 + p2) / 2, (p2 + p3) / 2
    d, e = (a + b) / 2, (b + c) / 2
    f = (d + e) / 2
    return np.stack([p0, a, d, f], axis=1), np.stack([f, e, c, p3], axis=1)


def warp_segments(seg: NDArray[np.float64], warp: Warp, tolerance: float,
                  max_depth: int = WARP_MAX_DEPTH) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Warp ``(k, 4, 2)`` cubics: the refined warped cubics in order, and for each the index
    of the input segment it comes from."""
    seg = np.asarray(seg, dtype=np.float64)
    if warp.affine or len(seg) == 0:
        return warp.map(seg.reshape(-1, 2)).reshape(seg.shape), np.arange(len(seg))
    pending = seg
    origin = np.arange(len(seg))
    place = np.zeros(len(seg))  # position within the original segment, to order pieces
    size = np.ones(len(seg))
    done_seg, done_org, done_pos = [], [], []
    for depth in range(max_depth + 1):
        fit = hermite_cubics(pending, warp)
        true = warp.map(_bezier(pending, _PROBE).reshape(-1, 2)).reshape(len(pending), len(_PROBE), 2)
        err = np.hypot(*(true - _bezier(fit, _PROBE)).transpose(2, 0, 1)).max(axis=1)
        ok = err <= tolerance if depth < max_depth else np.ones(len(pending), dtype=bool)
        done_seg.append(fit[ok])
        done_org.append(origin[ok])
        done_pos.append(place[ok])
        bad = ~ok
        if not bad.any():
            break
        left, right = _halves(pending[bad])
        half = size[bad] / 2
        pending = np.concatenate([left, right])
        origin = np.concatenate([origin[bad], origin[bad]])
        place = np.concatenate([place[bad], place[bad] + half])
        size = np.concatenate([half, half])
    out = np.concatenate(done_seg)
    org = np.concatenate(done_org)
    pos = np.concatenate(done_pos)
    order = np.lexsort((pos, org))
    out, org = out[order], org[order]
    # neighbours share end points exactly (each end was warped on its own)
    out[1:, 0] = np.where((org[1:] == org[:-1])[:, None], out[:-1, 3], out[1:, 0])
    return out, org


def warp_contours(contours, warp: Warp, tolerance: float) -> list[Contour]:
    """Warp contours together (one refinement over all their segments)."""
    contours = list(contours)
    if not contours:
        return []
    seg = np.concatenate([c.segments for c in contours])
    which = np.concatenate([np.full(len(c), k) for k, c in enumerate(contours)])
    out, org = warp_segments(seg, warp, tolerance)
    owner = which[org]
    result = []
    for k, c in enumerate(contours):
        s = out[owner == k].copy()
        s[1:, 0] = s[:-1, 3]  # consecutive original segments meet where they did
        if c.closed:
            s[-1, 3] = s[0, 0]
        result.append(Contour(s, c.closed))
    return result


def _local_affine(warp: Warp, c: NDArray[np.float64]) -> Affine:
    if warp.affine:
        m = warp.matrix  # type: ignore[attr-defined]
        return tuple(float(v) for v in (m[0, 0], m[1, 0], m[0, 1], m[1, 1], m[0, 2], m[1, 2]))  # type: ignore[return-value]
    J = warp.jacobian(c[None])[0]
    w = warp.map(c[None])[0]
    t = w - J @ c
    return tuple(float(v) for v in (J[0, 0], J[1, 0], J[0, 1], J[1, 1], t[0], t[1]))  # type: ignore[return-value]


def warp_drawing(d: Drawing, warp: Warp, *, tolerance: float | None = None, scale_strokes: bool = False) -> Drawing:
    """The drawing with its geometry moved by ``warp`` (see the module notes).

    ``tolerance`` is in drawing units (default: ``config.WARP_TOLERANCE`` of the bounds'
    diagonal). The viewBox is widened to hold the warped drawing where it grew out of it.

    >>> from vecblend import Contour, Shape, Drawing
    >>> from vecblend.warp import Twist
    >>> sq = Drawing((Shape((Contour.polygon([(10, 10), (90, 10), (90, 90), (10, 90)]),)),))
    >>> w = warp_drawing(sq, Twist(0.5, (50, 50), (80, 80)))
    >>> len(w.shapes[0].contours[0]) > 4   # straight edges bent, and refined
    True
    """
    b = d.bounds()
    if b is None:
        return d
    diag = float(np.hypot(b[2] - b[0], b[3] - b[1])) or 1.0
    tol = float(tolerance) if tolerance is not None else WARP_TOLERANCE * diag
    if not tol > 0:
        raise ValueError(f"the warp tolerance must be positive, got {tolerance!r}")
    shapes = []
    for s in d.shapes:
        sb = s.bounds()
        centre = np.array([(sb[0] + sb[2]) / 2, (sb[1] + sb[3]) / 2]) if sb else np.zeros(2)
        transform = compose(_local_affine(warp, centre), s.transform) if scale_strokes else s.transform
        shapes.append(Shape(tuple(warp_contours(s.contours, warp, tol)), s.paint, transform, s.groups, s.id))
    groups = tuple(replace(g, clip=tuple(warp_contours(g.clip, warp, tol))) if g.clip else g for g in d.groups)
    out = d.replace(shapes=tuple(shapes), groups=groups)
    nb = out.bounds()
    vb = d.view_box
    assert vb is not None
    if nb is not None and (nb[0] < vb[0] or nb[1] < vb[1] or nb[2] > vb[0] + vb[2] or nb[3] > vb[1] + vb[3]):
        x0, y0 = min(vb[0], nb[0]), min(vb[1], nb[1])
        x1, y1 = max(vb[0] + vb[2], nb[2]), max(vb[1] + vb[3], nb[3])
        sx, sy = (x1 - x0) / vb[2], (y1 - y0) / vb[3]
        out = out.replace(view_box=(x0, y0, x1 - x0, y1 - y0), width=d.width * sx, height=d.height * sy)
    return out
