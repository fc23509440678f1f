"""Pairing shapes of two drawings, and contours within paired shapes.

Both are minimum-cost assignments (scipy's ``linear_sum_assignment``, the Hungarian
method) over features measured in each drawing's own viewBox normalised to the unit
square, so that two icons of different sizes still pair by where things are:

* shapes: centroid distance, size (log of the area ratio), fill colour (OKLab distance);
* contours: role first — an outline pairs with an outline, a hole with a hole, an open
  path with an open path, never across — then centroid distance and size.

Anything whose best partner costs more than leaving it alone (``config.PAIR_UNMATCHED``)
stays unmatched: an unmatched contour grows from, or shrinks to, a point (see
:mod:`vecblend.morph`), an unmatched shape fades.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..color import color_to_oklab
from ..geometry.polygon import centroid, contour_roles, flatten_all, signed_area
from ..model import Color, Contour, Drawing, Shape

__all__ = ["ShapeInfo", "shape_info", "pair_shapes", "pair_contours", "contour_costs", "assign", "points_correspond"]

BIG = 1e9


@dataclass(frozen=True)
class ShapeInfo:
    roles: list[str]
    centroids: NDArray[np.float64]  # per contour, normalised
    areas: NDArray[np.float64]  # per contour, |area| normalised
    extents: NDArray[np.float64]  # per contour, (width, height) normalised
    centroid: NDArray[np.float64]
    area: float
    colour: NDArray[np.float64] | None


def _normaliser(d: Drawing):
    x, y, w, h = d.view_box  # type: ignore[misc]
    s = 1.0 / max(w, h)
    return lambda p: (np.asarray(p) - [x, y]) * s, s


def _paint_colour(shape: Shape) -> NDArray[np.float64] | None:
    src = shape.paint.fill if shape.paint.fill is not None else shape.paint.stroke
    if isinstance(src, Color):
        c = src
    elif src is not None and hasattr(src, "stops"):
        c = src.stops[len(src.stops) // 2].color
    else:
        return None
    return np.array(color_to_oklab(c.with_alpha(1.0)))  # cached per colour


def shape_info(d: Drawing, shape: Shape, polys: list[NDArray[np.float64]] | None = None) -> ShapeInfo:
    """The pairing features of one shape of ``d``; ``polys``: its contours already flattened
    (:func:`~vecblend.geometry.polygon.flatten_all`)."""
    norm, s = _normaliser(d)
    if polys is None:
        polys = flatten_all(shape.contours)
    roles = contour_roles(shape.contours, shape.paint.fill_rule, polys) if shape.paint.fill is not None else [
        "open" if not c.closed else "outer" for c in shape.contours
    ]
    pts = [norm(p) for p in polys]
    cents = np.array([centroid(p) for p in pts])
    areas = np.array([abs(signed_area(p)) if c.closed else float(np.ptp(p, axis=0).max()) ** 2 * 1e-3
                      for p, c in zip(pts, shape.contours)])
    extents = np.array([np.ptp(p, axis=0) for p in pts])
    sign = np.array([-1.0 if r == "hole" else 1.0 for r in roles])
    total = float(np.sum(sign * areas))
    weights = np.where(sign > 0, areas, 0.0)
    cen = (cents * weights[:, None]).sum(0) / weights.sum() if weights.sum() > 0 else cents.mean(0)
    # a shape of lines only (no area at all) still has a size to compare: a tiny floor
    return ShapeInfo(roles, cents, areas, extents, cen, max(total, float(areas.max()) * 1e-3, 1e-12), _paint_colour(shape))


def assign(cost: NDArray[np.float64], unmatched: float) -> list[tuple[int, int]]:
    """Pairs (i, j) of a minimum-cost assignment where leaving a row or column alone costs
    ``unmatched``; entries at or above BIG are never paired."""
    m, n = cost.shape
    if m == 0 or n == 0:
        return []
    if m == 1 and n == 1:  # the common case needs no solver (nor scipy's import time)
        return [(0, 0)] if cost[0, 0] < min(BIG, 2 * unmatched) else []
    from scipy.optimize import linear_sum_assignment  # here: its import costs 0.25 s

    big = np.full((m + n, n + m), 0.0)
    big[:m, :n] = np.minimum(cost, BIG)
    big[:m, n:] = np.where(np.eye(m, dtype=bool), unmatched, BIG)
    big[m:, :n] = np.where(np.eye(n, dtype=bool), unmatched, BIG)
    rows, cols = linear_sum_assignment(big)
    return [(int(i), int(j)) for i, j in zip(rows, cols) if i < m and j < n and cost[i, j] < BIG]


def pair_shapes(
    shapes_a: list[Shape], shapes_b: list[Shape], infos_a: list[ShapeInfo], infos_b: list[ShapeInfo]
) -> list[tuple[int, int]]:
    """Pairs of shape indices (A, B)."""
    m, n = len(infos_a), len(infos_b)
    if not m or not n:
        return []
    # every pair at once: centroids apart, sizes apart (log of the area ratio), colours apart
    ca = np.array([ia.centroid for ia in infos_a], dtype=np.float64).reshape(m, 2)
    cb = np.array([ib.centroid for ib in infos_b], dtype=np.float64).reshape(n, 2)
    aa = np.array([ia.area for ia in infos_a], dtype=np.float64)
    ab = np.array([ib.area for ib in infos_b], dtype=np.float64)
    cost = np.hypot(ca[:, None, 0] - cb[None, :, 0], ca[:, None, 1] - cb[None, :, 1])
    with np.errstate(divide="ignore", invalid="ignore"):
        cost = cost + config.PAIR_SIZE_WEIGHT * np.abs(np.log(aa[:, None] / ab[None, :]))
    has_a = [i for i, ia in enumerate(infos_a) if ia.colour is not None]
    has_b = [j for j, ib in enumerate(infos_b) if ib.colour is not None]
    if has_a and has_b:
        qa = np.array([infos_a[i].colour for i in has_a], dtype=np.float64)
        qb = np.array([infos_b[j].colour for j in has_b], dtype=np.float64)
        d = qa[:, None, :] - qb[None, :, :]
        cost[np.ix_(has_a, has_b)] += config.PAIR_COLOUR_WEIGHT * np.sqrt((d * d).sum(axis=2))
    # a filled shape pairs with an unfilled one only when both are stroked
    fill_a = np.array([s.paint.fill is not None for s in shapes_a])
    fill_b = np.array([s.paint.fill is not None for s in shapes_b])
    stroke_a = np.array([s.paint.stroke is not None for s in shapes_a])
    stroke_b = np.array([s.paint.stroke is not None for s in shapes_b])
    refuse = (fill_a[:, None] != fill_b[None, :]) & ~(stroke_a[:, None] & stroke_b[None, :])
    cost[refuse] = BIG
    if m == 1 and n == 1 and cost[0, 0] < BIG:
        return [(0, 0)]
    return assign(cost, config.PAIR_UNMATCHED)


def contour_costs(ia: ShapeInfo, ib: ShapeInfo) -> NDArray[np.float64]:
    """The cost of pairing each contour of one shape with each of the other (BIG across
    roles)."""
    m, n = len(ia.roles), len(ib.roles)
    cost = np.full((m, n), BIG)
    for i in range(m):
        for j in range(n):
            if ia.roles[i] != ib.roles[j]:
                continue
            c = float(np.hypot(*(ia.centroids[i] - ib.centroids[j])))
            c += config.PAIR_SIZE_WEIGHT * abs(np.log(max(ia.areas[i], 1e-12) / max(ib.areas[j], 1e-12)))
            # the shape of the box too: a horizontal bar is not a vertical one (the two
            # strokes of a "+" share a centroid and an area)
            wa, ha = np.maximum(ia.extents[i], 1e-9)
            wb, hb = np.maximum(ib.extents[j], 1e-9)
            c += config.PAIR_SIZE_WEIGHT * abs(np.log((wa / ha) / (wb / hb)))
            cost[i, j] = c
    return cost


def pair_contours(ia: ShapeInfo, ib: ShapeInfo) -> list[tuple[int, int]]:
    """Pairs of contour indices within two paired shapes; roles never mix."""
    cost = contour_costs(ia, ib)
    # one outline each (or one open path each): always pair them, however far apart
    pairs = assign(cost, config.PAIR_UNMATCHED)
    for role in ("outer", "open"):
        of_a = [i for i, r in enumerate(ia.roles) if r == role]
        of_b = [j for j, r in enumerate(ib.roles) if r == role]
        if any(ia.roles[i] == role for i, _ in pairs) or not of_a or not of_b:
            continue
        i = max(of_a, key=lambda k: ia.areas[k])
        j = max(of_b, key=lambda k: ib.areas[k])
        rest = [(p, q) for p, q in pairs if p != i and q != j]
        pairs = [(i, j)] + rest
    return pairs


def points_correspond(c: Contour, d: Contour) -> bool:
    """Whether two contours already correspond point for point, as font masters do: the same
    segment count, wound the same way, and the start point where its partner's is (no other
    cyclic shift of the nodes matches clearly better). Their blend is then a plain
    interpolation of the points, exactly what font tools compute."""
    if len(c) != len(d) or c.closed != d.closed:
        return False
    if not c.closed:
        return True
    pa = c.segments[:, 0] - c.segments[:, 0].mean(axis=0)
    pb = d.segments[:, 0] - d.segments[:, 0].mean(axis=0)
    if len(pa) >= 3 and signed_area(pa) * signed_area(pb) < 0:
        return False
    # cost[k] = Σ|pa_i - pb_(i+k)|² = Σ|pa|² + Σ|pb|² - 2 Σ pa_i·pb_(i+k): the cyclic
    # cross-correlation, for every shift k at once (by FFT for long contours)
    n = len(pa)
    if n <= 256:
        idx = (np.arange(n)[None, :] + np.arange(n)[:, None]) % n
        cross = np.einsum("kij,ij->k", pb[idx], pa)
    else:
        fa, fb = np.fft.rfft(pa, axis=0), np.fft.rfft(pb, axis=0)
        cross = np.fft.irfft(np.conj(fa) * fb, n=n, axis=0).sum(axis=1)
    cost = np.sum(pa * pa) + np.sum(pb * pb) - 2 * cross
    return bool(cost[0] <= 1.1 * cost.min() + 1e-12 * max(1.0, float(np.abs(pa).max()) ** 2))
