"""Mirror symmetry kept: when both shapes are mirror-symmetric about corresponding axes, so
are their correspondence and every in-between.

Why the least-work path breaks symmetry by itself: its vertices are samples, and its
answer is one monotone lattice path among many of nearly equal work. The mirror image of
the best path is another path of the same work (the model has no handedness), and which
of the two (or of the near-ties around them) the search returns is decided by tie-breaking
and by where the samples happen to fall — a vertex's worth to one side. Each choice is
small; on the two halves of a symmetric drawing they differ, and the middle frame leans.
Pairing has the same flaw: the assignment between contours that mirror each other is a
tie broken one way.

So symmetry is imposed where it holds, at the two places it can break:

* **pairing** (:func:`symmetric_pairs`): contours are grouped into mirror orbits (a
  contour its own mirror image, or two contours mirroring each other), and orbits are
  paired with orbits — a contour on the axis only with one on the axis, a mirrored couple
  only with a couple, the two ways round compared;
  When one side's outlines are all on the axis and the other's all in couples (a bowl
  into two bars), no orbit pairing exists; the shape is then cut in two along the axis
  (:func:`axis_halves`, :func:`joined`): its contours on the axis become pieces on either
  side, each closed along the axis, mirrored couples that fill what the shape filled;
* **correspondence** (:func:`symmetric_locations`): a correspondence is a monotone curve
  of arc-length positions ``(u on A, v on B)``. The mirror maps positions by
  ``u ↦ k − u``, so the mirror image of the curve found for a pair (or for its mirrored
  partner pair) is another such curve; the two are averaged along ``s = u + v``. The
  average of two monotone curves is monotone, and it is its own mirror image, and when the
  search already returned a symmetric answer it is that answer unchanged. Where the
  curve stands still (one side's node held while the other moves), both ends of the
  stand-still are places: the mirror reverses the order, the first end becoming the last.
  The places found on the averaged curve can still be fewer on one side of the axis (a
  stand-still's end a rounding error from its image's, a node's image a rounding error
  from the node, the drawings symmetric only to a tolerance): a pair that is its own
  mirror image gets the images its places lack, and of a mirrored couple the second
  pair's places are the first's images, so that the pieces mirror one another one for one.

Detection (:func:`mirror_of`) tries the vertical and the horizontal line through the
centre of the shape's box, to ``config.SYMMETRY_TOLERANCE`` of its diagonal.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from numpy.typing import NDArray

from .. import config
from ..geometry.bezier import evaluate, subcurve
from ..geometry.polygon import even_points, nearest_on_edges
from ..model import Affine, Contour, apply_affine
from .pairing import BIG, assign

__all__ = ["Mirror", "mirror_of", "mirror_partners", "symmetric_pairs", "ArcTable", "symmetric_locations", "mirror_cuts",
           "axis_crossings", "axis_halves", "joined"]

Loc = tuple[int, float]


@dataclass(frozen=True)
class Mirror:
    """A reflection, as an affine map, about the line ``axis`` (``"vertical"`` or
    ``"horizontal"``) through ``at``."""

    axis: str
    at: float

    @property
    def matrix(self) -> Affine:
        if self.axis == "vertical":
            return (-1.0, 0.0, 0.0, 1.0, 2.0 * self.at, 0.0)
        return (1.0, 0.0, 0.0, -1.0, 0.0, 2.0 * self.at)


def _hausdorff(p: NDArray[np.float64], q: NDArray[np.float64]) -> float:
    from scipy.spatial import cKDTree

    return float(max(cKDTree(q).query(p)[0].max(), cKDTree(p).query(q)[0].max()))


def _dense(polys: Sequence[NDArray[np.float64]], step: float) -> NDArray[np.float64]:
    return even_points(polys, [True] * len(polys), step=step)


def mirror_of(polys: Sequence[NDArray[np.float64]], axis: str,
              moments: tuple[float, NDArray[np.float64], NDArray[np.float64]] | None = None) -> Mirror | None:
    """The reflection about the ``axis`` line through the centre of the polygons' box that
    maps them onto themselves (within tolerance), or None. ``moments``: the region's
    :func:`~vecblend.geometry.polygon.area_moments` (for the cheap test first: a mirror-symmetric region has its centroid on
    the axis and no covariance across it)."""
    if not polys:
        return None
    allp = np.vstack(polys)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    diag = float(np.hypot(*(hi - lo)))
    if diag <= 0:
        return None
    k = 0 if axis == "vertical" else 1
    m = Mirror(axis, float((lo[k] + hi[k]) / 2))
    tol = config.SYMMETRY_TOLERANCE * diag
    if moments is not None:
        area, c, cov = moments
        spread = float(cov[0, 0] * cov[1, 1])  # below zero for odd regions (holes past the outline): no quick test
        if area > 0 and spread > 0 and (abs(c[k] - m.at) > 2 * tol or abs(cov[0, 1]) > 0.02 * np.sqrt(spread)):
            return None  # most drawings are not symmetric, and are told so here
    mirrored = apply_affine(m.matrix, allp[:: max(1, len(allp) // 64)])
    pts = _dense(polys, diag / 300)
    from scipy.spatial import cKDTree

    tree = cKDTree(pts)
    if tree.query(mirrored, distance_upper_bound=4 * tol)[0].max() > 4 * tol:
        return None
    if _hausdorff(pts, apply_affine(m.matrix, pts)) > tol:
        return None
    return m


def mirror_partners(polys: Sequence[NDArray[np.float64]], m: Mirror) -> list[int] | None:
    """For each polygon, the polygon its mirror image is (itself, for one on the axis), or
    None when some polygon has no mirror partner."""
    allp = np.vstack(polys)
    diag = float(np.hypot(*np.ptp(allp, axis=0)))
    tol = config.SYMMETRY_TOLERANCE * diag
    dense = [_dense([p], diag / 300) for p in polys]
    cents = np.array([d.mean(axis=0) for d in dense])
    sizes = np.array([np.ptp(d, axis=0) for d in dense])
    out: list[int] = []
    for d in dense:
        md = apply_affine(m.matrix, d)
        # candidates nearest first by centre and by size (concentric rings share a centre:
        # by centre alone, a ring's own image may not be among the first few)
        near = np.hypot(*(cents - md.mean(axis=0)).T) + np.abs(sizes - np.ptp(md, axis=0)).sum(axis=1)
        order = np.argsort(near, kind="stable")
        for j in order[:3]:
            if _hausdorff(md, dense[j]) <= 2 * tol:
                out.append(int(j))
                break
        else:
            return None
    if any(out[out[k]] != k for k in range(len(out))):
        return None
    return out


def symmetric_pairs(cost: NDArray[np.float64], perm_a: list[int], perm_b: list[int],
                    unmatched: float) -> list[tuple[int, int]]:
    """A minimum-cost contour assignment that commutes with the mirror: orbits (a contour
    on the axis, or a mirrored couple) pair with orbits of the same kind. ``cost``: the
    contour pairing costs (BIG: never)."""
    orb_a = sorted({tuple(sorted({k, perm_a[k]})) for k in range(len(perm_a))})
    orb_b = sorted({tuple(sorted({k, perm_b[k]})) for k in range(len(perm_b))})
    oc = np.full((len(orb_a), len(orb_b)), BIG)
    how: dict[tuple[int, int], list[tuple[int, int]]] = {}
    for x, oa in enumerate(orb_a):
        for y, ob in enumerate(orb_b):
            if len(oa) != len(ob):
                continue
            if len(oa) == 1:
                ways = [[(oa[0], ob[0])]]
            else:
                ways = [[(oa[0], ob[0]), (oa[1], ob[1])], [(oa[0], ob[1]), (oa[1], ob[0])]]
            best = min(ways, key=lambda w: sum(cost[i, j] for i, j in w))
            c = sum(cost[i, j] for i, j in best) / len(best)
            if c < BIG:
                oc[x, y] = c
                how[(x, y)] = best
    return sorted(p for x, y in assign(oc, unmatched) for p in how[(x, y)])


class ArcTable:
    """A contour tabulated by arc length: positions ``u`` in [0, 1) along it (from the
    start of segment 0) to and from places ``(segment, t)``."""

    PER = 32

    def __init__(self, c: Contour) -> None:
        n = len(c)
        t = np.tile(np.arange(self.PER) / self.PER, n)
        seg = np.repeat(np.arange(n), self.PER)
        s = c.segments[seg]
        tt = t[:, None]
        uu = 1.0 - tt
        pts = uu**3 * s[:, 0] + 3 * uu * uu * tt * s[:, 1] + 3 * uu * tt * tt * s[:, 2] + tt**3 * s[:, 3]
        q = np.vstack([pts, pts[:1]])
        cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(q, axis=0).T))])
        self.length = float(cum[-1])
        self.u = cum / self.length if self.length > 0 else np.linspace(0.0, 1.0, len(cum))
        self.points = pts
        self.nseg = n
        # the nodes' positions, strictly increasing below 1 (a segment of no length still
        # has its two nodes in order: the last node of a closing segment of no length is
        # not the first node)
        nodes = self.u[: n * self.PER : self.PER].copy()
        step = 1e-10
        for k in range(1, n):
            nodes[k] = max(nodes[k], nodes[k - 1] + step)
        over = nodes >= 1.0 - step * (n - np.arange(n))
        nodes[over] = 1.0 - step * (n - np.arange(n))[over]
        self.nodes = nodes

    def position(self, loc: Loc) -> float:
        """The position of a place."""
        if loc[1] == 0.0:
            return float(self.nodes[loc[0]])
        x = (loc[0] + loc[1]) * self.PER
        return float(np.interp(x, np.arange(len(self.u)), self.u))

    def place(self, u: float) -> Loc:
        """The place at position ``u`` (taken modulo 1)."""
        u = u % 1.0
        x = float(np.interp(u, self.u, np.arange(len(self.u))))
        seg = min(int(x // self.PER), self.nseg - 1)
        # rounded, so that one place found twice by different arithmetic compares equal
        return (seg, round(min(max(x / self.PER - seg, 0.0), 1.0), 11))

    def positions(self, locs: Sequence[Loc]) -> NDArray[np.float64]:
        """:meth:`position` of each place."""
        seg = np.array([loc[0] for loc in locs], dtype=np.int64)
        t = np.array([loc[1] for loc in locs], dtype=np.float64)
        along = np.interp((seg + t) * self.PER, np.arange(len(self.u)), self.u)
        return np.where(t == 0.0, self.nodes[seg] if len(seg) else along, along)

    def places(self, u: NDArray[np.float64]) -> list[Loc]:
        """:meth:`place` of each position."""
        x = np.interp(np.mod(u, 1.0), self.u, np.arange(len(self.u)))
        seg = np.minimum((x // self.PER).astype(np.int64), self.nseg - 1)
        t = np.round(np.clip(x / self.PER - seg, 0.0, 1.0), 11)
        return [(int(a), float(b)) for a, b in zip(seg, t)]

    def locate(self, pts: NDArray[np.float64]) -> NDArray[np.float64]:
        """The positions of the places nearest ``pts``."""
        k, f = nearest_on_edges(pts, self.points, np.roll(self.points, -1, axis=0))
        return self.u[k] + f * (self.u[k + 1] - self.u[k])


def _offset(tx: ArcTable, ty: ArcTable, m: Mirror) -> float | None:
    """``k`` with ``position on y = k − position on x`` for mirror-image points (``y`` the
    mirror image of ``x``), or None when the positions do not line up so."""
    sample = np.arange(0, len(tx.points), max(1, len(tx.points) // 64))
    ux = tx.u[sample]
    uy = ty.locate(apply_affine(m.matrix, tx.points[sample]))
    ang = 2 * np.pi * (ux + uy)
    mean = np.angle(np.mean(np.exp(1j * ang)))
    spread = np.abs(np.angle(np.exp(1j * (ang - mean))))
    if spread.max() > 2 * np.pi * 0.02:
        return None
    return float(mean / (2 * np.pi)) % 1.0


def _curve(locs: list[tuple[Loc, Loc]], ta: ArcTable, tb: ArcTable) -> tuple[NDArray, NDArray]:
    """The lifted monotone curve (U, V) of a closed correspondence's matched places."""
    u = np.array([ta.position(la) for la, _ in locs])
    v = np.array([tb.position(lb) for _, lb in locs])
    return _lift(u), _lift(v)


def _lift(x: NDArray[np.float64]) -> NDArray[np.float64]:
    step = np.diff(x)
    step = np.where(step < -0.5, step + 1.0, step)
    return np.concatenate([[x[0]], x[0] + np.cumsum(np.maximum(step, 0.0))])


def _on_s(u: NDArray, v: NDArray, s: NDArray) -> NDArray[np.float64]:
    """U at diagonal positions ``s`` of the periodic monotone curve (u, v)."""
    reps = np.arange(-2, 3)
    uu = (u[None] + reps[:, None]).ravel()
    ss = (u + v)[None] + 2.0 * reps[:, None]
    return np.interp(s, ss.ravel(), uu)


def symmetric_locations(locs1: list[tuple[Loc, Loc]], locs2: list[tuple[Loc, Loc]], x1: Contour, y1: Contour,
                        x2: Contour, y2: Contour, ma: Mirror, mb: Mirror, repair: bool = True) -> tuple[
                            list[tuple[Loc, Loc]], list[tuple[Loc, Loc]]] | None:
    """Matched places for the closed pairs (x1, y1) and (x2, y2) — x2 the mirror image of x1
    under ``ma``, y2 of y1 under ``mb`` (x2 may be x1 itself) — that are mirror images of
    each other: the average of the first pair's correspondence ``locs1`` and the mirror
    image of the second's ``locs2``. None when the contours' positions do not mirror.
    ``repair``: places whose mirror images the places found on the curve lack (a hair from
    a stand-still's end, a node's image on one side only) get them: for a pair its own
    mirror image, the images added; for a couple, the second pair's places made the first's
    images (False: the places as found, which may be fewer on one side of the axis)."""
    t = [ArcTable(c) for c in (x1, y1, x2, y2)]
    kx, ky = _offset(t[0], t[2], ma), _offset(t[1], t[3], mb)
    if kx is None or ky is None:
        return None
    u1, v1 = _curve(locs1, t[0], t[1])
    u2, v2 = _curve(locs2, t[2], t[3])
    # the second curve on the first pair: positions mirrored, order reversed
    u2m, v2m = (kx - u2)[::-1], (ky - v2)[::-1]
    u2m, v2m = _lift(u2m % 1.0), _lift(v2m % 1.0)
    # the same winding of B against A as the first curve (an integer shift of v)
    probe = np.linspace(u1[0], u1[0] + 1, 64, endpoint=False)
    va = np.interp(probe, _tile(u1), _tile(v1))
    vb = np.interp(probe, _tile(u2m), _tile(v2m))
    v2m = v2m + np.round(np.mean(va - vb))
    s0 = u1[0] + v1[0]
    grid = np.unique(np.concatenate([u1 + v1, _wrap(u2m + v2m, s0)]))
    grid = grid[(grid >= s0) & (grid < s0 + 2.0)]
    ua = 0.5 * (_on_s(u1, v1, grid) + _on_s(u2m, v2m, grid))
    va_ = grid - ua
    # cuts at every node of all four contours, each also at its mirror image, so that the
    # pieces of the two pairs are mirror images too
    nx1, ny1, nx2, ny2 = (_node_positions(tb_) for tb_ in t)
    # (a node's mirror image a rounding error from a node is that node; and the curve,
    # where it stands still a rounding error from a node, stands still at the node: else
    # the node's place on the curve could take one end of the stand-still and its mirror
    # image's both)
    ex1, ey1 = _snapped((kx - nx2) % 1.0, nx1), _snapped((ky - ny2) % 1.0, ny1)
    ua, va_ = _snapped(ua, np.concatenate([nx1, ex1])), _snapped(va_, np.concatenate([ny1, ey1]))
    first = _places(ua, va_, t[0], t[1], nx1, ex1, ny1, ey1)
    if x1 is x2 and y1 is y2:
        # a pair that is its own mirror image (for a mirrored couple the second curve is the
        # first's image exactly): its averaged curve is so up to rounding, and where it
        # stands still, the ends of the stand-still and of its image may then differ a
        # little; of the places with and without both ends, those with fewer places whose
        # images are none (as many: those whose images miss by less; both ends when they tie)
        one = _places(ua, va_, t[0], t[1], nx1, ex1, ny1, ey1, False)
        if _unmirrored(one, t[0], t[1], kx, ky) < _unmirrored(first, t[0], t[1], kx, ky):
            first = one
        if repair:
            # and the mirror images of those places that have none among them (a place at
            # one end of a stand-still whose image has the other end, a place a node's
            # image makes on one side only): as many places either side of the axis
            first = _merged(first, _mirror_places(first, t[0], t[1], t[0], t[1], kx, ky), t[0], t[1])
        return first, first
    ex2, ey2 = _snapped((kx - nx1) % 1.0, nx2), _snapped((ky - ny1) % 1.0, ny2)
    mu, mv = _lift((kx - ua[::-1]) % 1.0), _lift((ky - va_[::-1]) % 1.0)
    mu, mv = _snapped(mu, np.concatenate([nx2, ex2])), _snapped(mv, np.concatenate([ny2, ey2]))
    second = _places(mu, mv, t[2], t[3], nx2, ex2, ny2, ey2)
    if repair:
        # the second pair's places not the first's mirror images one for one: the images
        images = _mirror_places(first, t[0], t[1], t[2], t[3], kx, ky)
        if len(images) != len(second) or _lonely(images, second, t[2], t[3]) or _lonely(second, images, t[2], t[3]):
            second = images
    return first, second


def _lonely(places: list[tuple[Loc, Loc]], among: list[tuple[Loc, Loc]], ta: ArcTable, tb: ArcTable) -> bool:
    """Whether a place of ``places`` is not within ``config.MIRROR_PLACE`` of one of
    ``among`` on both sides."""
    if not places or not among:
        return bool(places)
    return bool(np.any(_gaps(places, among, ta, tb).min(axis=1) >= config.MIRROR_PLACE))


def _gaps(places: list[tuple[Loc, Loc]], among: list[tuple[Loc, Loc]], ta: ArcTable, tb: ArcTable
          ) -> NDArray[np.float64]:
    """How far (in turns, the farther side) each of ``places`` is from each of ``among``."""
    p = np.column_stack([ta.positions([a for a, _ in places]), tb.positions([b for _, b in places])])
    q = np.column_stack([ta.positions([a for a, _ in among]), tb.positions([b for _, b in among])])
    return np.abs((p[:, None, :] - q[None, :, :] + 0.5) % 1.0 - 0.5).max(axis=2)


def _mirror_places(places: list[tuple[Loc, Loc]], ta: ArcTable, tb: ArcTable, ta2: ArcTable, tb2: ArcTable,
                   kx: float, ky: float) -> list[tuple[Loc, Loc]]:
    """The mirror images of matched places along (x, y) (tables ``ta``, ``tb``) as places
    along their mirror images (``ta2``, ``tb2``; positions ``k − u``), in order along them;
    an image within ``config.MIRROR_SNAP`` of a node is that node."""
    def images(locs: list[Loc], here: ArcTable, there: ArcTable, k: float) -> list[Loc]:
        w = np.mod(k - here.positions(locs[::-1]), 1.0)
        d = np.abs((w[:, None] - there.nodes[None, :] + 0.5) % 1.0 - 0.5)
        j = np.argmin(d, axis=1)
        near = d[np.arange(len(w)), j] < config.MIRROR_SNAP
        return [(int(n), 0.0) if close else loc for n, close, loc in zip(j, near, there.places(w))]

    a_side = images([a for a, _ in places], ta, ta2, kx)
    b_side = images([b for _, b in places], tb, tb2, ky)
    return list(zip(_monotone(a_side, ta2.nseg), _monotone(b_side, tb2.nseg)))


def _merged(first: list[tuple[Loc, Loc]], more: list[tuple[Loc, Loc]], ta: ArcTable, tb: ArcTable
            ) -> list[tuple[Loc, Loc]]:
    """Matched places ``first`` and those of ``more`` (both in order along one closed
    monotone curve) not within ``config.MIRROR_PLACE`` of one of them on both sides, in
    order along the curve: each put after the place of ``first`` that the last place of
    ``more`` before it matches (positions alone cannot order them: where the curve stands
    still across its start, one place is there twice, a turn apart)."""
    if not first or not more:
        return first
    gap = _gaps(more, first, ta, tb)
    match = np.where(gap.min(axis=1) < config.MIRROR_PLACE, np.argmin(gap, axis=1), -1)
    anchors = np.nonzero(match >= 0)[0]
    if len(anchors) == len(more) or not len(anchors):
        return first
    after: dict[int, list[tuple[Loc, Loc]]] = {}
    for j in np.nonzero(match < 0)[0]:
        before = anchors[anchors < j]
        k = int(match[before[-1] if len(before) else anchors[-1]])  # (cyclically: the last anchor)
        after.setdefault(k, []).append(more[j])
    out = []
    for k, p in enumerate(first):
        out.append(p)
        out.extend(after.get(k, []))
    return list(zip(_monotone([a for a, _ in out], ta.nseg), _monotone([b for _, b in out], tb.nseg)))


def _unmirrored(places: list[tuple[Loc, Loc]], ta: ArcTable, tb: ArcTable, kx: float, ky: float) -> tuple[int, float]:
    """How many of a self-mirrored pair's places have no place at their mirror image, and
    how far (in turns, summed) their images are from the nearest place."""
    pa, pb = ta.positions([a for a, _ in places]), tb.positions([b for _, b in places])

    def gap(x: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.abs((x + 0.5) % 1.0 - 0.5)

    far = gap(pa[None, :] - (kx - pa)[:, None]) + gap(pb[None, :] - (ky - pb)[:, None])
    miss = far.min(axis=1)
    return int(np.count_nonzero(miss > 1e-9)), float(miss.sum())


def _snapped(x: NDArray[np.float64], places: NDArray[np.float64], tol: float = 1e-9) -> NDArray[np.float64]:
    """Lifted positions ``x`` (turns), each within ``tol`` of one of ``places`` (taken
    modulo 1) moved onto it exactly (that place plus a whole number of turns). Places
    that are the same to 1e-12 count once; places nearer each other than ``2 tol`` (the
    two nodes of a segment of no length) are left alone: which is meant is not known."""
    x = np.asarray(x, dtype=np.float64)
    p = np.sort(np.mod(np.asarray(places, dtype=np.float64), 1.0))
    if not len(p) or not len(x):
        return x
    p = p[np.concatenate([[True], np.diff(p) > 1e-12])]
    if len(p) > 1:
        gaps = np.diff(np.concatenate([p, [p[0] + 1.0]]))  # (to the next place, round the turn)
        alone = (gaps > 2 * tol) & (np.roll(gaps, 1) > 2 * tol)
        p = p[alone]
        if not len(p):
            return x
    turns = np.round(x[:, None] - p[None, :])
    d = np.abs(x[:, None] - p[None, :] - turns)
    j = np.argmin(d, axis=1)
    rows = np.arange(len(x))
    return np.where(d[rows, j] < tol, p[j] + turns[rows, j], x)


def _node_positions(t: ArcTable) -> NDArray[np.float64]:
    return t.nodes


def _tile(x: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.concatenate([x - 1, x, x + 1])


def _wrap(s: NDArray[np.float64], s0: float) -> NDArray[np.float64]:
    return s0 + np.mod(s - s0, 2.0)


def _partner(x: NDArray[np.float64], xs: NDArray[np.float64], ys: NDArray[np.float64], last: bool = False) -> tuple[
        NDArray[np.float64], NDArray[np.float64]]:
    """Where the periodic monotone curve (xs, ys) is when its first coordinate passes each
    of ``x`` (where the curve stands still in x: the first such place, or with ``last``
    the last)."""
    xx, yy = _tile(xs), _tile(ys)
    x = np.asarray(xs[0] + np.mod(x - xs[0], 1.0), dtype=np.float64)
    i = np.clip(np.searchsorted(xx, x, side="right" if last else "left"), 1, len(xx) - 1)
    dx = xx[i] - xx[i - 1]
    f = np.where(dx > 0, (x - xx[i - 1]) / np.where(dx > 0, dx, 1.0), 1.0 if last else 0.0)
    return x, yy[i - 1] + f * (yy[i] - yy[i - 1])


def _places(u: NDArray[np.float64], v: NDArray[np.float64], ta: ArcTable, tb: ArcTable, nodes_a: NDArray,
            extra_a: NDArray, nodes_b: NDArray, extra_b: NDArray, both_ends: bool = True) -> list[tuple[Loc, Loc]]:
    """Matched places along the monotone curve (u, v) at the given positions of A (its
    nodes, and ``extra_a``) and of B (likewise), each with its partner on the curve (where
    the curve stands still there, its first place and, with ``both_ends``, its last)."""
    events: list[tuple[float, Loc, Loc]] = []
    for pos, nodes, own, other, swap in ((np.concatenate([nodes_a, extra_a]), len(nodes_a), ta, tb, False),
                                         (np.concatenate([nodes_b, extra_b]), len(nodes_b), tb, ta, True)):
        xs, ys = (v, u) if swap else (u, v)
        x, y = _partner(pos, xs, ys)
        # where the curve stands still at a place (one side's node held while the other
        # moves), both ends: the mirror reverses the order, the first end becoming the last
        _, y_last = _partner(pos, xs, ys, last=True)
        for k in range(len(pos)):
            mine = (k, 0.0) if k < nodes else own.place(float(x[k]))
            for yk in (y[k], y_last[k]) if both_ends and y_last[k] - y[k] > 1e-12 else (y[k],):
                theirs = other.place(float(yk))
                la, lb = (theirs, mine) if swap else (mine, theirs)
                events.append((float(x[k] + yk), la, lb))
    ta_nodes = {(k, 0.0) for k in range(ta.nseg)}
    tb_nodes = {(k, 0.0) for k in range(tb.nseg)}
    s0 = u[0] + v[0]
    # at equal s, a node's own (exact) place first
    # (a hair before the start counts as at it: the start is a place of the curve, found
    # again by other arithmetic)
    events.sort(key=lambda e: (s0 + (e[0] - s0 + 1e-12) % 2.0, e[1] not in ta_nodes and e[2] not in tb_nodes))
    # rounding may put a place a hair behind the one before it: hold it there instead
    a_side = _monotone([la for _, la, _ in events], ta.nseg)
    b_side = _monotone([lb for _, _, lb in events], tb.nseg)
    out: list[tuple[Loc, Loc]] = []
    last = (-1.0, -1.0)
    for la, lb in zip(a_side, b_side):
        here = (ta.position(la), tb.position(lb))
        if out and abs(here[0] - last[0]) < 1e-12 and abs(here[1] - last[1]) < 1e-12 and all(
                x == y or x[1] != 0.0 or y[1] != 0.0 for x, y in zip((la, lb), out[-1])):
            # the same two places written twice (a node's own, and found on the curve):
            # one match, with the node's exact place (two nodes at one place, the ends of a
            # segment of no length, stay two)
            pa, pb = out[-1]
            out[-1] = (la if la[1] == 0.0 else pa, lb if lb[1] == 0.0 else pb)
            continue
        out.append((la, lb))
        last = here
    while len(out) > 1 and abs(ta.position(out[-1][0]) - ta.position(out[0][0])) < 1e-9 and abs(
            tb.position(out[-1][1]) - tb.position(out[0][1])) < 1e-9:
        out.pop()
    return out


def _monotone(places: list[Loc], nseg: int) -> list[Loc]:
    """Places along a closed contour, each moved up to the one before it where it falls a
    rounding error behind (in the lifted order ``segment + t``, one turn at most)."""
    out: list[Loc] = []
    last = None
    turn = 0
    for seg, t in places:
        if t >= 1.0 - 1e-9:
            seg, t = (seg + 1) % nseg, 0.0
        elif t <= 1e-9:
            t = 0.0
        x = seg + t + turn * nseg
        if last is not None and x < last - 0.5 * nseg:  # passed the start: next turn
            turn += 1
            x += nseg
        if last is not None and x < last:
            out.append(out[-1])
            continue
        last = x
        out.append((seg, t))
    return out


def mirror_cuts(c: Contour, partner: Contour, m: Mirror, tol: float) -> list[tuple[int, float, float]]:
    """Pieces (``(segment, t0, t1)``, for :func:`~vecblend.correspondence.compatible.cut`)
    of the closed contour ``c`` cut at its nodes and at the mirror images under ``m`` of
    ``partner``'s nodes (``partner``: its mirror image, or ``c`` itself on the axis) that
    are no node's mirror image already. Cut so, the two (each cut at the other's) are
    mirror images node for node, as far as the drawings are: a contour that grows or
    shrinks with no partner to match keeps the mirror in a mesh's frames too
    (:mod:`vecblend.morph.mirror`).

    A node and a mirrored node within ``tol`` of each other are one (nearest first, each
    once): the distance is the same seen from either contour, so the two are cut alike, to
    the same segment count. A mirrored node that is none but falls on a node cuts a piece
    of no length there (the counts stay equal)."""
    table = ArcTable(c)
    nodes = c.segments[:, 0]
    reflected = apply_affine(m.matrix, partner.segments[:, 0])
    far = np.hypot(*(nodes[:, None] - reflected[None]).transpose(2, 0, 1))
    same = partner is c
    taken_row = np.zeros(len(nodes), dtype=bool)
    taken_col = np.zeros(len(reflected), dtype=bool)
    for flat in np.argsort(far, axis=None, kind="stable"):
        i, j = divmod(int(flat), len(reflected))
        if far[i, j] > tol:
            break
        if taken_row[i] or taken_col[j] or (same and (taken_row[j] or taken_col[i])):
            continue
        taken_row[i] = taken_col[j] = True
        if same:  # the mirror is an involution: j's image is i
            taken_row[j] = taken_col[i] = True
    cuts: dict[int, list[float]] = {k: [0.0] for k in range(len(c))}
    for u in table.locate(reflected[~taken_col]):
        seg, t = table.place(float(u))
        if t >= 1.0:  # a segment's end is the next one's start
            seg, t = (seg + 1) % len(c), 0.0
        cuts[seg].append(t)
    pieces: list[tuple[int, float, float]] = []
    for k in range(len(c)):
        ts = sorted(cuts[k]) + [1.0]
        pieces.extend((k, float(t0), float(t1)) for t0, t1 in zip(ts[:-1], ts[1:]))
    return pieces


def axis_crossings(c: Contour, m: Mirror) -> list[Loc]:
    """The places ``(segment, t)`` where closed contour ``c`` crosses the mirror's axis from
    one side to the other, in order along it (touching the axis without crossing is no
    crossing; a node on the axis is one place)."""
    k = 0 if m.axis == "vertical" else 1
    seg = c.segments
    n = len(seg)
    found: list[float] = []
    for s in range(n):
        p = seg[s, :, k] - m.at
        power = [p[3] - 3 * p[2] + 3 * p[1] - p[0], 3 * (p[2] - 2 * p[1] + p[0]), 3 * (p[1] - p[0]), p[0]]
        lead = next((i for i, x in enumerate(power) if x != 0.0), None)
        if lead is None or lead == 3:
            continue  # on the axis all along (no crossing inside it) or never on it
        for r in np.roots(power[lead:]):
            if abs(r.imag) < 1e-7 and -1e-9 <= r.real < 1.0 - 1e-9:
                found.append(s + min(max(float(r.real), 0.0), 1.0))

    def side(u: float) -> float:
        u %= n
        s = min(int(u), n - 1)
        return float(evaluate(seg[s], u - s)[k] - m.at)

    out: list[Loc] = []
    for u in sorted(set(round(u, 9) for u in found)):
        step = 1e-6
        if side(u - step) * side(u + step) < 0 and not (out and abs(out[-1][0] + out[-1][1] - u) < 2 * step):
            s = int(u) % n
            out.append((s, max(u - int(u), 0.0)))
    return out


Arc = tuple[int, Loc, Loc]  # (contour, from, to): the stretch of a closed contour between two places


def _arc(c: Contour, a: Loc, b: Loc, m: Mirror | None) -> NDArray[np.float64]:
    """The segments of closed contour ``c`` from place ``a`` forward to place ``b``
    (segments of no length left out; with ``m``, the ends put on its axis exactly)."""
    n = len(c)
    seg = c.segments
    steps = (b[0] - a[0]) % n + (1 if (b[0] == a[0] and b[1] <= a[1]) else 0) * n
    pieces: list[NDArray[np.float64]] = []
    for i in range(steps + 1):
        s = (a[0] + i) % n
        t0 = a[1] if i == 0 else 0.0
        t1 = b[1] if i == steps else 1.0
        if t1 > t0 and (np.any(seg[s] != seg[s, 0]) or not pieces and i == steps):
            pieces.append(subcurve(seg[s], t0, t1))
    out = np.array(pieces, dtype=np.float64)
    for i in range(len(out) - 1):  # consecutive pieces meet exactly
        out[i + 1, 0] = out[i, 3]
    if m is not None:
        k = 0 if m.axis == "vertical" else 1
        out[0, 0, k] = out[-1, 3, k] = m.at
    return out


def joined(contours: Sequence[Contour], arcs: Sequence[Arc], m: Mirror | None = None) -> Contour:
    """One closed contour: the ``arcs`` (stretches of ``contours``) in order, each joined
    to the next (the last to the first) by a straight segment. With ``m``, the arcs' ends
    are put on its axis exactly (they lie on it up to the crossings' rounding), and so
    are the joins."""
    pieces = [_arc(contours[c], a, b, m) for c, a, b in arcs]
    parts = []
    for n, piece in enumerate(pieces):
        e, nxt = piece[-1, 3], pieces[(n + 1) % len(pieces)][0, 0]
        parts += [piece, np.array([[e, e + (nxt - e) / 3.0, e + 2.0 * (nxt - e) / 3.0, nxt]])]
    return Contour(np.vstack(parts), True)


def axis_halves(contours: Sequence[Contour], cut: Sequence[int], m: Mirror) -> list[tuple[Arc, ...]] | None:
    """The region that closed ``contours`` fill, cut along the mirror's axis where the
    contours ``cut`` (each its own mirror image, so crossing the axis) cross it: the
    boundaries of the pieces on either side, as arcs of those contours joined along the
    axis (:func:`joined`), those before the axis's line first. An outline with a hole
    across the axis makes a C on each side. Between the crossings, in order along the
    axis, the axis runs alternately through filled and empty stretches (the contours
    nest, and outlines and holes turn opposite ways); each filled stretch joins the arc
    that ends at one of its ends to the arc that starts at the other. None when a
    contour crosses the axis other than twice, or the arcs do not join so."""
    k = 0 if m.axis == "vertical" else 1
    arcs = []  # (contour, from, to, low side?, where it starts and ends along the axis)
    for c in cut:
        places = axis_crossings(contours[c], m)
        if len(places) != 2:
            return None
        for a, b in ((places[0], places[1]), (places[1], places[0])):
            piece = _arc(contours[c], a, b, m)  # (between two crossings: on one side, touching at most)
            middles = np.array([evaluate(x, 0.5) for x in piece])
            arcs.append((c, a, b, bool(np.mean(middles[:, k]) < m.at),
                         (float(piece[0, 0, 1 - k]), float(piece[-1, 3, 1 - k]))))
    out: list[tuple[Arc, ...]] = []
    for low in (True, False):
        mine = [x for x in arcs if x[3] == low]
        if len(mine) != len(cut):
            return None
        ends = [x[4] for x in mine]
        if len({v for e in ends for v in e}) != 2 * len(mine):
            return None  # two crossings at one place: which stretches are filled is not told
        points = sorted((v, n, which) for n, e in enumerate(ends) for which, v in enumerate(e))
        partner: dict[tuple[int, int], tuple[int, int]] = {}
        for x, y in zip(points[0::2], points[1::2]):  # the filled stretches
            partner[(x[1], x[2])] = (y[1], y[2])
            partner[(y[1], y[2])] = (x[1], x[2])
        used = [False] * len(mine)
        for first in range(len(mine)):
            if used[first]:
                continue
            loop = []
            n = first
            while not used[n]:
                used[n] = True
                loop.append(mine[n][:3])
                n, which = partner[(n, 1)]  # from the arc's end along the axis ...
                if which != 0:  # ... to the start of another
                    return None
            if n != first:
                return None
            out.append(tuple(loop))
    return out
