"""numba kernels of the compatible meshes: ear clipping of a weakly simple polygon, edge
collapses, and the guarded steps of an embedded frame towards its reference.

Private: arrays in, a status code out; :mod:`.compatible` validates what it gets back
(every triangle counterclockwise under exact predicates, areas summing to the polygon's)
and raises. Compiled on first use and cached (``cache=True``): the morph path that never
builds a mesh never pays for it.
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["ear_clip", "collapse_round", "relax_toward"]


@numba.njit(cache=True, nogil=True)
def _orient(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> float:
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


@numba.njit(cache=True, nogil=True)
def ear_clip(x: np.ndarray, y: np.ndarray, out: np.ndarray) -> int:  # pragma: no cover - numba
    """Triangulate the counterclockwise polygon ``x, y`` (``n ≥ 3`` vertices; a vertex may
    repeat where the polygon is cut along a slit) into ``out`` (``(n - 2, 3)`` vertex
    indices, each triangle counterclockwise). An ear is a strictly convex corner whose
    triangle holds no other remaining vertex, on its boundary included, except copies of
    its own corners (the other side of a slit). Returns the triangle count, or ``-1`` when
    no ear is left (a polygon that is not simple)."""
    n = x.shape[0]
    prv = np.empty(n, np.int64)
    nxt = np.empty(n, np.int64)
    for i in range(n):
        prv[i] = i - 1 if i > 0 else n - 1
        nxt[i] = i + 1 if i < n - 1 else 0
    scale = 0.0
    for i in range(n):
        scale = max(scale, abs(x[i]), abs(y[i]))
    eps = 1e-14 * scale * scale
    remaining = n
    count = 0
    i = 0
    stall = 0
    while remaining > 3:
        a = prv[i]
        c = nxt[i]
        ax, ay, bx, by, cx, cy = x[a], y[a], x[i], y[i], x[c], y[c]
        ear = _orient(ax, ay, bx, by, cx, cy) > eps
        if ear:
            j = nxt[c]
            while j != a:
                px, py = x[j], y[j]
                corner = (px == ax and py == ay) or (px == bx and py == by) or (px == cx and py == cy)
                if not corner:
                    if (_orient(ax, ay, bx, by, px, py) >= -eps and _orient(bx, by, cx, cy, px, py) >= -eps
                            and _orient(cx, cy, ax, ay, px, py) >= -eps):
                        ear = False
                        break
                j = nxt[j]
        if ear:
            out[count, 0] = a
            out[count, 1] = i
            out[count, 2] = c
            count += 1
            nxt[a] = c
            prv[c] = a
            remaining -= 1
            i = a if remaining > 3 else c
            stall = 0
        else:
            i = c
            stall += 1
            if stall > remaining:
                return -1
    a = prv[i]
    c = nxt[i]
    if _orient(x[a], y[a], x[i], y[i], x[c], y[c]) <= eps:
        return -1
    out[count, 0] = a
    out[count, 1] = i
    out[count, 2] = c
    return count + 1


@numba.njit(cache=True, nogil=True)
def _ccw2(ax: np.ndarray, ay: np.ndarray, a: int, b: int, c: int, eps: float) -> bool:  # pragma: no cover
    return (ax[b] - ax[a]) * (ay[c] - ay[a]) - (ay[b] - ay[a]) * (ax[c] - ax[a]) > eps


@numba.njit(cache=True, nogil=True)
def collapse_round(tris: np.ndarray, alive: np.ndarray, ax: np.ndarray, ay: np.ndarray, bx: np.ndarray,
                   by: np.ndarray, first: int, eps: float, gone: np.ndarray) -> int:  # pragma: no cover - numba
    """One round of half-edge collapses of the vertices from ``first`` on (Steiner vertices)
    onto a neighbour, nearest first (summed over both sides), kept only when every changed
    triangle stays counterclockwise on both sides and the edge passes the link condition.
    A collapse touches its vertex's neighbours, which wait for the next round (their stars
    changed). ``tris``/``alive``/``gone`` are updated in place; returns the collapse count."""
    nt = tris.shape[0]
    nv = ax.shape[0]
    count = np.zeros(nv + 1, np.int64)
    for k in range(nt):
        if alive[k]:
            for c in range(3):
                count[tris[k, c] + 1] += 1
    for v in range(nv):
        count[v + 1] += count[v]
    fill = count[:-1].copy()
    star = np.empty(count[nv], np.int64)
    for k in range(nt):
        if alive[k]:
            for c in range(3):
                v = tris[k, c]
                star[fill[v]] = k
                fill[v] += 1
    touched = np.zeros(nv, np.bool_)
    done = 0
    for v in range(first, nv):
        if gone[v] or touched[v]:
            continue
        s0, s1 = count[v], count[v + 1]
        deg = s1 - s0
        nb = np.empty(3 * deg, np.int64)
        m = 0
        for q in range(s0, s1):
            k = star[q]
            for c in range(3):
                w = tris[k, c]
                if w != v:
                    seen = False
                    for z in range(m):
                        if nb[z] == w:
                            seen = True
                            break
                    if not seen:
                        nb[m] = w
                        m += 1
        dist = np.empty(m)
        for z in range(m):
            w = nb[z]
            dist[z] = np.hypot(ax[w] - ax[v], ay[w] - ay[v]) + np.hypot(bx[w] - bx[v], by[w] - by[v])
        order = np.argsort(dist)
        for oz in range(m):
            u = nb[order[oz]]
            if touched[u]:
                continue
            # the two triangles on edge uv, and their far corners
            on = 0
            opp0 = -1
            opp1 = -1
            for q in range(s0, s1):
                k = star[q]
                if tris[k, 0] == u or tris[k, 1] == u or tris[k, 2] == u:
                    on += 1
                    for c in range(3):
                        w = tris[k, c]
                        if w != u and w != v:
                            if opp0 < 0:
                                opp0 = w
                            else:
                                opp1 = w
            if on != 2 or opp0 < 0 or opp1 < 0:
                continue
            # link condition: the neighbours u and v share are exactly the two far corners
            shared = 0
            for q in range(count[u], count[u + 1]):
                k = star[q]
                for c in range(3):
                    w = tris[k, c]
                    if w == u or w == v:
                        continue
                    for z in range(m):
                        if nb[z] == w:
                            shared += 1
                            break
            # each shared neighbour is counted once per triangle of u it is in; the two far
            # corners lie in two triangles of u each, any other shared vertex makes it more
            if shared != 4:
                continue
            ok = True
            for q in range(s0, s1):
                k = star[q]
                if tris[k, 0] == u or tris[k, 1] == u or tris[k, 2] == u:
                    continue
                a0, a1, a2 = tris[k, 0], tris[k, 1], tris[k, 2]
                if a0 == v:
                    a0 = u
                elif a1 == v:
                    a1 = u
                else:
                    a2 = u
                if not (_ccw2(ax, ay, a0, a1, a2, eps) and _ccw2(bx, by, a0, a1, a2, eps)):
                    ok = False
                    break
            if not ok:
                continue
            for q in range(s0, s1):
                k = star[q]
                if tris[k, 0] == u or tris[k, 1] == u or tris[k, 2] == u:
                    alive[k] = False
                else:
                    for c in range(3):
                        if tris[k, c] == v:
                            tris[k, c] = u
            gone[v] = True
            touched[u] = True
            for z in range(m):
                touched[nb[z]] = True
            done += 1
            break
    return done


@numba.njit(cache=True, nogil=True)
def relax_toward(x: np.ndarray, goal: np.ndarray, tris: np.ndarray, class_ptr: np.ndarray, class_verts: np.ndarray,
                 star_ptr: np.ndarray, star_tri: np.ndarray, star_corner: np.ndarray, rounds: int, keep: float,
                 floor: float) -> int:  # pragma: no cover - numba
    """Move the vertices of ``x`` (``(V, 2)``, in place) towards ``goal``: ``rounds``
    sweeps over the colour classes (class ``c`` is ``class_verts[class_ptr[c]:class_ptr[c +
    1]]``; no two vertices of a class share a triangle), each vertex stepping along its way
    as far as every triangle around it (``star_tri[star_ptr[v]:star_ptr[v + 1]]``, the
    vertex at corner ``star_corner``) keeps ``keep`` of its area and at least ``floor``.
    Returns 0."""
    for _ in range(rounds):
        for c in range(class_ptr.shape[0] - 1):
            for q in range(class_ptr[c], class_ptr[c + 1]):
                v = class_verts[q]
                dx = goal[v, 0] - x[v, 0]
                dy = goal[v, 1] - x[v, 1]
                if dx == 0.0 and dy == 0.0:
                    continue
                step = 1.0
                for e in range(star_ptr[v], star_ptr[v + 1]):
                    t = star_tri[e]
                    k = star_corner[e]
                    a = tris[t, (k + 1) % 3]
                    b = tris[t, (k + 2) % 3]
                    o0 = (x[a, 0] - x[v, 0]) * (x[b, 1] - x[v, 1]) - (x[a, 1] - x[v, 1]) * (x[b, 0] - x[v, 0])
                    kk = dx * (x[b, 1] - x[a, 1]) - dy * (x[b, 0] - x[a, 0])
                    if kk > 0.0:
                        least = max(keep * o0, floor)
                        room = (o0 - least) / kk if o0 > least else 0.0
                        if room < step:
                            step = room
                if step > 0.0:
                    x[v, 0] += step * dx
                    x[v, 1] += step * dy
    return 0
