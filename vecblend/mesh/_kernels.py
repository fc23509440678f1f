"""numba kernels of the compatible meshes: ear clipping of a weakly simple polygon, edge
collapses, and the guarded steps of an embedded frame towards its reference.

Private: arrays in, a status code out; :mod:`.compatible` validates what it gets back
(every triangle counterclockwise under exact predicates, areas summing to the polygon's)
and raises. Compiled on first use and cached (``cache=True``): the morph path that never
builds a mesh never pays for it.
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = ["ear_clip", "collapse_round", "relax_toward", "elimination_rows", "lu_solve", "blend_weights", "flip_round",
           "fan_faces", "system_solve", "chords_clear", "intrinsic_weights", "unwrap_along",
           "smooth_rounds"]


@numba.njit(cache=True, nogil=True)
def _orient(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> float:
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


@numba.njit(cache=True, nogil=True)
def _orient_sure(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> int:  # pragma: no cover
    """The sign of the orientation of ``a, b, c`` where floating point is sure of it (1
    counterclockwise, -1 clockwise), else 0: Shewchuk's first filter, whose bound scales
    with the triangle's own products, not the coordinates' size."""
    left = (ax - cx) * (by - cy)
    right = (ay - cy) * (bx - cx)
    det = left - right
    bound = (3.0 + 16.0 * 2.0 ** -53) * 2.0 ** -53 * (abs(left) + abs(right))
    if det > bound:
        return 1
    if -det > bound:
        return -1
    return 0


@numba.njit(cache=True, nogil=True)
def _is_ear(x: np.ndarray, y: np.ndarray, nxt: np.ndarray, a: int, i: int, c: int, eps: float) -> bool:  # pragma: no cover
    """Whether corner ``i`` (between ``a`` and ``c``) is an ear. With ``eps > 0``: convex by
    more than ``eps`` and no other vertex within ``eps`` of its triangle; with ``eps = 0``:
    surely convex by the floating-point filter and no other vertex that may lie in it or on
    its boundary (:func:`_orient_sure`). Copies of its own corners (a slit's other side) do
    not count."""
    ax, ay, bx, by, cx, cy = x[a], y[a], x[i], y[i], x[c], y[c]
    if eps > 0.0:
        if not _orient(ax, ay, bx, by, cx, cy) > eps:
            return False
    elif _orient_sure(ax, ay, bx, by, cx, cy) <= 0:
        return False
    j = nxt[c]
    while j != a:
        px, py = x[j], y[j]
        if not ((px == ax and py == ay) or (px == bx and py == by) or (px == cx and py == cy)):
            if eps > 0.0:
                if (_orient(ax, ay, bx, by, px, py) >= -eps and _orient(bx, by, cx, cy, px, py) >= -eps
                        and _orient(cx, cy, ax, ay, px, py) >= -eps):
                    return False
            elif (_orient_sure(ax, ay, bx, by, px, py) >= 0 and _orient_sure(bx, by, cx, cy, px, py) >= 0
                    and _orient_sure(cx, cy, ax, ay, px, py) >= 0):
                return False
        j = nxt[j]
    return True


@numba.njit(cache=True, nogil=True)
def ear_clip(x: np.ndarray, y: np.ndarray, out: np.ndarray) -> int:  # pragma: no cover - numba
    """Triangulate the counterclockwise polygon ``x, y`` (``n ≥ 3`` vertices; a vertex may
    repeat where the polygon is cut along a slit) into ``out`` (``(n - 2, 3)`` vertex
    indices, each triangle counterclockwise). An ear is a strictly convex corner whose
    triangle holds no other remaining vertex, on its boundary included, except copies of
    its own corners (the other side of a slit) (:func:`_is_ear`). Ears are first judged
    with a margin of ``1e-14`` times the coordinates' size squared, which keeps slivers
    out; when a whole turn round the polygon finds none by it, one ear is taken by the
    floating-point filter, whose bound is relative to each triangle (three corners on one
    line within the margin, a face far smaller than its coordinates, two vertices a
    rounding apart), and the margin holds again after it. Returns the triangle count, or
    ``-1`` when no ear is left (a polygon that is not simple)."""
    n = x.shape[0]
    prv = np.empty(n, np.int64)
    nxt = np.empty(n, np.int64)
    for i in range(n):
        prv[i] = i - 1 if i > 0 else n - 1
        nxt[i] = i + 1 if i < n - 1 else 0
    scale = 0.0
    for i in range(n):
        scale = max(scale, abs(x[i]), abs(y[i]))
    margin = 1e-14 * scale * scale
    eps = margin
    remaining = n
    count = 0
    i = 0
    stall = 0
    while remaining > 3:
        a = prv[i]
        c = nxt[i]
        if _is_ear(x, y, nxt, a, i, c, eps):
            out[count, 0] = a
            out[count, 1] = i
            out[count, 2] = c
            count += 1
            nxt[a] = c
            prv[c] = a
            remaining -= 1
            i = a if remaining > 3 else c
            stall = 0
            eps = margin
        else:
            i = c
            stall += 1
            if stall > remaining:
                if eps == 0.0:
                    return -1
                eps = 0.0
                stall = 0
    a = prv[i]
    c = nxt[i]
    if _orient_sure(x[a], y[a], x[i], y[i], x[c], y[c]) <= 0:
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
def relax_toward(x: np.ndarray, goal: np.ndarray, class_ptr: np.ndarray, class_verts: np.ndarray,
                 star_ptr: np.ndarray, star_a: np.ndarray, star_b: np.ndarray, rounds: int, keep: float,
                 floor: float, tris: np.ndarray) -> int:  # pragma: no cover - numba
    """Move the vertices of ``x`` (``(V, 2)``, in place) towards ``goal``: ``rounds``
    sweeps over the colour classes (class ``c`` is ``class_verts[class_ptr[c]:class_ptr[c +
    1]]``; no two vertices of a class share a triangle), each vertex stepping along its way
    as far as every triangle around it (the ones ``v, star_a[e], star_b[e]`` for ``e`` in
    ``star_ptr[v]:star_ptr[v + 1]``, counterclockwise) keeps ``keep`` of its area and at
    least ``floor``. A sweep in which nothing moves ends the work (the next would be the
    same). Returns the number of sweeps made, or -1 when a triangle of ``tris`` is not
    surely counterclockwise by the floating-point filter (the caller decides exactly)."""
    done = 0
    for _ in range(rounds):
        moved = False
        for c in range(class_ptr.shape[0] - 1):
            for q in range(class_ptr[c], class_ptr[c + 1]):
                v = class_verts[q]
                xv = x[v, 0]
                yv = x[v, 1]
                dx = goal[v, 0] - xv
                dy = goal[v, 1] - yv
                if dx == 0.0 and dy == 0.0:
                    continue
                step = 1.0
                for e in range(star_ptr[v], star_ptr[v + 1]):
                    a = star_a[e]
                    b = star_b[e]
                    xa = x[a, 0]
                    ya = x[a, 1]
                    xb = x[b, 0]
                    yb = x[b, 1]
                    kk = dx * (yb - ya) - dy * (xb - xa)
                    if kk > 0.0:
                        o0 = (xa - xv) * (yb - yv) - (ya - yv) * (xb - xv)
                        least = max(keep * o0, floor)
                        room = (o0 - least) / kk if o0 > least else 0.0
                        if room < step:
                            step = room
                            if step <= 0.0:
                                break
                if step > 0.0:
                    nx = xv + step * dx
                    ny = yv + step * dy
                    if nx != xv or ny != yv:
                        moved = True
                    x[v, 0] = nx
                    x[v, 1] = ny
        done += 1
        if not moved:
            break
    bound = (3.0 + 16.0 * 2.0 ** -53) * 2.0 ** -53  # Shewchuk's ccwerrboundA
    for t in range(tris.shape[0]):
        a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
        left = (x[a, 0] - x[c, 0]) * (x[b, 1] - x[c, 1])
        right = (x[a, 1] - x[c, 1]) * (x[b, 0] - x[c, 0])
        if not left - right > bound * (abs(left) + abs(right)):
            return -1
    return done


@numba.njit(cache=True, nogil=True)
def elimination_rows(ptr: np.ndarray, col: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - numba
    """The rows of ``L`` (strictly below the diagonal, each in ascending order) of the LU
    factors of a structurally symmetric ``n x n`` matrix eliminated in its own order, from
    its off-diagonal pattern (row ``i``: ``col[ptr[i]:ptr[i + 1]]``, both triangles): row
    ``i`` of ``L`` is every vertex met walking the elimination tree up from each neighbour
    ``k < i`` of ``i`` (Liu 1986; ``U``'s pattern is its transpose). Returns ``(l_ptr,
    l_col)``."""
    n = ptr.shape[0] - 1
    parent = np.full(n, -1, np.int64)
    ancestor = np.full(n, -1, np.int64)
    for i in range(n):
        for q in range(ptr[i], ptr[i + 1]):
            r = col[q]
            if r >= i:
                continue
            while ancestor[r] != -1 and ancestor[r] != i:
                nxt = ancestor[r]
                ancestor[r] = i
                r = nxt
            if ancestor[r] == -1:
                ancestor[r] = i
                parent[r] = i
    mark = np.full(n, -1, np.int64)
    count = np.zeros(n + 1, np.int64)
    for sweep in range(2):
        if sweep == 1:
            for i in range(n):
                count[i + 1] += count[i]
            out = np.empty(count[n], np.int64)
            mark[:] = -1
        else:
            out = np.empty(0, np.int64)
        for i in range(n):
            mark[i] = i
            k0 = count[i]
            m = 0
            for q in range(ptr[i], ptr[i + 1]):
                j = col[q]
                while j < i and mark[j] != i:
                    mark[j] = i
                    if sweep == 1:
                        out[k0 + m] = j
                    m += 1
                    j = parent[j]
            if sweep == 0:
                count[i + 1] = m
            else:  # rows are short: an insertion sort
                for p in range(k0 + 1, k0 + m):
                    v = out[p]
                    q = p - 1
                    while q >= k0 and out[q] > v:
                        out[q + 1] = out[q]
                        q -= 1
                    out[q + 1] = v
    return count, out


@numba.njit(cache=True, nogil=True)
def lu_solve(a_ptr: np.ndarray, a_col: np.ndarray, a_val: np.ndarray, l_ptr: np.ndarray, l_col: np.ndarray,
             u_ptr: np.ndarray, u_col: np.ndarray, rhs: np.ndarray, x: np.ndarray) -> int:  # pragma: no cover - numba
    """Solve ``A x = rhs`` (``rhs``, ``x``: ``(n, m)``) by LU without pivoting on fixed
    patterns: ``A`` in rows (``a_col[a_ptr[i]:a_ptr[i + 1]]``, values ``a_val``), the rows
    of ``L`` from :func:`elimination_rows` and of ``U`` (``u_col``, the diagonal first,
    then ascending). Without pivoting is safe for the matrices given here: diagonally
    dominant by rows, which elimination keeps. Returns 0, or -1 at a pivot that is not
    positive (a matrix that is not diagonally dominant)."""
    n = a_ptr.shape[0] - 1
    l_val = np.empty(l_col.shape[0])
    u_val = np.empty(u_col.shape[0])
    w = np.zeros(n)
    for i in range(n):
        for q in range(a_ptr[i], a_ptr[i + 1]):
            w[a_col[q]] += a_val[q]
        for q in range(l_ptr[i], l_ptr[i + 1]):
            k = l_col[q]
            lik = w[k] / u_val[u_ptr[k]]
            w[k] = 0.0
            l_val[q] = lik
            for p in range(u_ptr[k] + 1, u_ptr[k + 1]):
                w[u_col[p]] -= lik * u_val[p]
        for p in range(u_ptr[i], u_ptr[i + 1]):
            u_val[p] = w[u_col[p]]
            w[u_col[p]] = 0.0
        if not u_val[u_ptr[i]] > 0.0:
            return -1
    m = rhs.shape[1]
    for i in range(n):
        for d in range(m):
            s = rhs[i, d]
            for q in range(l_ptr[i], l_ptr[i + 1]):
                s -= l_val[q] * x[l_col[q], d]
            x[i, d] = s
    for i in range(n - 1, -1, -1):
        for d in range(m):
            s = x[i, d]
            for p in range(u_ptr[i] + 1, u_ptr[i + 1]):
                s -= u_val[p] * x[u_col[p], d]
            x[i, d] = s / u_val[u_ptr[i]]
    return 0


@numba.njit(cache=True, nogil=True, error_model="numpy")
def blend_weights(frame: np.ndarray, tris: np.ndarray, keep: np.ndarray, ent_i: np.ndarray, lam: np.ndarray,
                  soft: float, out: np.ndarray) -> int:  # pragma: no cover - numba
    """An embedded frame's weights (as :meth:`vecblend.mesh.embed.Embedding.weights`): per
    kept directed edge ``e`` (``keep[e]``, an index into the ``6T`` mean-value entries laid
    out as :func:`vecblend.mesh.embed.mean_value_weights` lays them out; ``ent_i[e]``, the
    vertex it belongs to) ``s·w + (1 - s)·lam[e]``, into ``out``: ``w`` the normalised
    mean-value weight of ``frame``, ``s`` the vertex's trust in it — 0 where a triangle
    around the vertex is not counterclockwise in ``frame`` or a weight is not positive,
    else ``smoothstep(q / soft)`` of the flattest triangle around it, ``q`` its area
    doubled over its longest edge squared (1 from ``q = soft`` on). Returns 0."""
    nt = tris.shape[0]
    nv = frame.shape[0]
    raw = np.empty(6 * nt)
    flat = np.full(nv, np.inf)
    for t in range(nt):
        i0, i1, i2 = tris[t, 0], tris[t, 1], tris[t, 2]
        area = ((frame[i1, 0] - frame[i0, 0]) * (frame[i2, 1] - frame[i0, 1])
                - (frame[i1, 1] - frame[i0, 1]) * (frame[i2, 0] - frame[i0, 0]))
        longest = 0.0
        for k in range(3):
            i, j, o = tris[t, k], tris[t, (k + 1) % 3], tris[t, (k + 2) % 3]
            ux, uy = frame[j, 0] - frame[i, 0], frame[j, 1] - frame[i, 1]
            vx, vy = frame[o, 0] - frame[i, 0], frame[o, 1] - frame[i, 1]
            longest = max(longest, ux * ux + uy * uy)
            lu, lv = np.hypot(ux, uy), np.hypot(vx, vy)
            cross = ux * vy - uy * vx
            dot = ux * vx + uy * vy
            half = cross / (lu * lv + dot) if dot >= 0 else (lu * lv - dot) / cross
            raw[2 * k * nt + t] = half / lu
            raw[(2 * k + 1) * nt + t] = half / lv
        q = area / longest if area > 0.0 and longest > 0.0 else -1.0
        for k in range(3):
            if q < flat[tris[t, k]]:
                flat[tris[t, k]] = q
    total = np.zeros(nv)
    for e in range(keep.shape[0]):
        total[ent_i[e]] += raw[keep[e]]
    trust = np.empty(nv)
    for v in range(nv):
        x = min(max(flat[v] / soft, 0.0), 1.0) if soft > 0.0 else (1.0 if flat[v] > 0.0 else 0.0)
        trust[v] = x * x * (3.0 - 2.0 * x)
    for e in range(keep.shape[0]):
        w = raw[keep[e]] / total[ent_i[e]]
        out[e] = w
        if not (np.isfinite(w) and w > 0.0):
            trust[ent_i[e]] = 0.0
    for e in range(keep.shape[0]):
        s_v = trust[ent_i[e]]
        out[e] = lam[e] if s_v <= 0.0 else s_v * out[e] + (1.0 - s_v) * lam[e]
    return 0


@numba.njit(cache=True, nogil=True)
def intrinsic_weights(ang_a: np.ndarray, ang_b: np.ndarray, lu_a: np.ndarray, lu_b: np.ndarray, lv_a: np.ndarray,
                      lv_b: np.ndarray, keep: np.ndarray, ent_i: np.ndarray, nv: int, t: float,
                      out: np.ndarray) -> int:
    """The stars interpolated intrinsically (as :meth:`vecblend.mesh.embed.Embedding.intrinsic`):
    per triangle corner (``3T`` entries, as :func:`vecblend.mesh.embed.corner_terms` lays
    them out) the angle and the two edge lengths blended in t, the mean-value entries
    ``tan(α/2) / |ij|`` and ``tan(α/2) / |io|`` (``6T``, in
    :func:`vecblend.mesh.embed.mean_value_weights`' layout); the kept ones (``keep``)
    normalised per vertex (``ent_i``, of ``nv``) into ``out``. Returns 0."""
    n3 = ang_a.shape[0]
    nt = n3 // 3
    raw = np.empty(2 * n3)
    for c in range(n3):
        k, tri = c // nt, c % nt
        half = math.tan(0.5 * ((1.0 - t) * ang_a[c] + t * ang_b[c]))
        raw[2 * k * nt + tri] = half / ((1.0 - t) * lu_a[c] + t * lu_b[c])
        raw[(2 * k + 1) * nt + tri] = half / ((1.0 - t) * lv_a[c] + t * lv_b[c])
    total = np.zeros(nv)
    for e in range(keep.shape[0]):
        total[ent_i[e]] += raw[keep[e]]
    for e in range(keep.shape[0]):
        out[e] = raw[keep[e]] / total[ent_i[e]]
    return 0


@numba.njit(cache=True, nogil=True)
def _quality(x: np.ndarray, y: np.ndarray, t0: int, t1: int, t2: int) -> float:
    area = 0.5 * ((x[t1] - x[t0]) * (y[t2] - y[t0]) - (y[t1] - y[t0]) * (x[t2] - x[t0]))
    sq = (x[t1] - x[t0]) ** 2 + (y[t1] - y[t0]) ** 2 + (x[t2] - x[t1]) ** 2 + (y[t2] - y[t1]) ** 2 \
        + (x[t0] - x[t2]) ** 2 + (y[t0] - y[t2]) ** 2
    return 4.0 * np.sqrt(3.0) * area / max(sq, 1e-300)


@numba.njit(cache=True, nogil=True)
def _ccw_xy(x: np.ndarray, y: np.ndarray, a: int, b: int, c: int, eps: float) -> bool:
    return (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]) > eps


@numba.njit(cache=True, nogil=True)
def flip_round(tris: np.ndarray, ax: np.ndarray, ay: np.ndarray, bx: np.ndarray, by: np.ndarray,
               fixed: np.ndarray, eps: float, keys: np.ndarray, order: np.ndarray, starts: np.ndarray,
               visit: np.ndarray) -> int:  # pragma: no cover - numba
    """One round of edge flips on a compatible triangulation (``tris``, in place). The
    edges, as the caller sorted them: ``keys`` (``min·V + max`` per triangle corner ``3k +
    i``, the edge from corner ``i``), ``order`` (the corners by key, stably), ``starts``
    (where each key's run begins in ``order``, one past the end last) and ``visit`` (the
    runs in the order their edges first appear). Each interior edge not in ``fixed``
    (sorted keys) whose two triangles no flip of this round has touched is flipped when both
    new triangles are counterclockwise (beyond ``eps``) on both sides and the pair's worst
    quality ``4√3·area / Σ edge²`` over both sides rises by more than 5%. Returns the
    number of flips."""
    nt = tris.shape[0]
    nv = max(ax.shape[0], 1)
    touched = np.zeros(nt, np.bool_)
    done = 0
    for g in visit:
        s, e = starts[g], starts[g + 1]
        if e - s != 2:
            continue
        key = keys[order[s]]
        lo, hi = 0, fixed.shape[0]  # is the edge fixed? (a binary search of the sorted keys)
        while lo < hi:
            mid = (lo + hi) // 2
            if fixed[mid] < key:
                lo = mid + 1
            else:
                hi = mid
        if lo < fixed.shape[0] and fixed[lo] == key:
            continue
        k1, k2 = order[s] // 3, order[s + 1] // 3
        if touched[k1] or touched[k2]:
            continue
        u, v = key // nv, key % nv
        p = -1
        ip = -1
        for i in range(3):
            w = tris[k1, i]
            if w != u and w != v:
                p = w
                ip = i
                break
        q = -1
        for i in range(3):
            w = tris[k2, i]
            if w != u and w != v:
                q = w
                break
        x, y = tris[k1, (ip + 1) % 3], tris[k1, (ip + 2) % 3]
        if not (_ccw_xy(ax, ay, p, x, q, eps) and _ccw_xy(ax, ay, p, q, y, eps)
                and _ccw_xy(bx, by, p, x, q, eps) and _ccw_xy(bx, by, p, q, y, eps)):
            continue
        old = min(_quality(ax, ay, tris[k1, 0], tris[k1, 1], tris[k1, 2]),
                  _quality(ax, ay, tris[k2, 0], tris[k2, 1], tris[k2, 2]),
                  _quality(bx, by, tris[k1, 0], tris[k1, 1], tris[k1, 2]),
                  _quality(bx, by, tris[k2, 0], tris[k2, 1], tris[k2, 2]))
        new = min(_quality(ax, ay, p, x, q), _quality(ax, ay, p, q, y),
                  _quality(bx, by, p, x, q), _quality(bx, by, p, q, y))
        if new > old * 1.05:
            tris[k1, 0], tris[k1, 1], tris[k1, 2] = p, x, q
            tris[k2, 0], tris[k2, 1], tris[k2, 2] = p, q, y
            touched[k1] = True
            touched[k2] = True
            done += 1
    return done


@numba.njit(cache=True, nogil=True)
def fan_faces(nxt: np.ndarray, src: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:  # pragma: no cover - numba
    """The bounded faces of a planar graph given by half-edges (``src[h]`` its origin,
    ``nxt[h]`` the next half-edge around its face), each walked from its lowest half-edge
    and fanned into triangles from its first vertex, in order of that half-edge; a face
    whose shoelace area (``px``, ``py``) is not positive is the outer face, left out.
    Returns ``(T, 3)`` vertex indices."""
    m = nxt.shape[0]
    face = np.empty(m, np.int64)
    count = 0
    out = np.empty((0, 3), np.int64)
    for sweep in range(2):  # count, then fill
        if sweep == 1:
            out = np.empty((count, 3), np.int64)
        seen = np.zeros(m, np.bool_)
        nt = 0
        for h0 in range(m):
            if seen[h0]:
                continue
            n = 0
            h = h0
            while not seen[h]:
                seen[h] = True
                face[n] = src[h]
                n += 1
                h = nxt[h]
            area = 0.0
            for k in range(n):
                i = face[k]
                j = face[(k + 1) % n]
                area += px[i] * py[j] - py[i] * px[j]
            if area > 0:
                for t in range(1, n - 1):
                    if sweep == 1:
                        out[nt, 0] = face[0]
                        out[nt, 1] = face[t]
                        out[nt, 2] = face[t + 1]
                    nt += 1
        count = nt
    return out


@numba.njit(cache=True, nogil=True)
def system_solve(lam: np.ndarray, known: np.ndarray, e_in: np.ndarray, slot: np.ndarray, e_out: np.ndarray,
                 rank_out: np.ndarray, j_out: np.ndarray, diag: np.ndarray, a_ptr: np.ndarray, a_col: np.ndarray,
                 l_ptr: np.ndarray, l_col: np.ndarray, u_ptr: np.ndarray, u_col: np.ndarray, verts: np.ndarray,
                 out: np.ndarray) -> int:  # pragma: no cover - numba
    """"Each free vertex is its weights' combination of its neighbours", filled in and
    solved (:func:`lu_solve`) in one call: the weight ``lam[e_in[k]]`` of a free neighbour
    goes to matrix entry ``slot[k]`` (less), the diagonal entries ``diag`` are one, and
    a fixed neighbour's weight times its position ``known[j_out[k]]`` goes to the right
    side's row ``rank_out[k]``; unknown ``k`` (in elimination order) is vertex
    ``verts[k]`` of ``out`` (the others keep their value). Returns :func:`lu_solve`'s."""
    nf = a_ptr.shape[0] - 1
    vals = np.zeros(a_col.shape[0])
    for k in range(e_in.shape[0]):
        vals[slot[k]] -= lam[e_in[k]]
    for k in range(nf):
        vals[diag[k]] += 1.0
    rhs = np.zeros((nf, 2))
    for k in range(e_out.shape[0]):
        w = lam[e_out[k]]
        rhs[rank_out[k], 0] += w * known[j_out[k], 0]
        rhs[rank_out[k], 1] += w * known[j_out[k], 1]
    x = np.empty((nf, 2))
    status = lu_solve(a_ptr, a_col, vals, l_ptr, l_col, u_ptr, u_col, rhs, x)
    if status != 0:
        return status
    for k in range(nf):
        out[verts[k], 0] = x[k, 0]
        out[verts[k], 1] = x[k, 1]
    return 0


@numba.njit(cache=True, nogil=True)
def chords_clear(x: np.ndarray, y: np.ndarray, ci: np.ndarray, cj: np.ndarray, tol: float,
                 out: np.ndarray) -> int:  # pragma: no cover - numba
    """For each chord from vertex ``ci[k]`` to ``cj[k]`` of the polygon ``x, y``:
    ``out[k]`` is False when a vertex lies within ``tol`` of the chord (on the segment,
    its nearest point) without being at one of its ends (equal coordinates), else True.
    Returns 0."""
    n = x.shape[0]
    for k in range(ci.shape[0]):
        px, py = x[ci[k]], y[ci[k]]
        qx, qy = x[cj[k]], y[cj[k]]
        dx, dy = qx - px, qy - py
        ll = max(dx * dx + dy * dy, 1e-300)
        clear = True
        for v in range(n):
            vx, vy = x[v], y[v]
            if (vx == px and vy == py) or (vx == qx and vy == qy):
                continue
            f = ((vx - px) * dx + (vy - py) * dy) / ll
            f = min(max(f, 0.0), 1.0)
            if math.hypot(px + f * dx - vx, py + f * dy - vy) <= tol:
                clear = False
                break
        out[k] = clear
    return 0


@numba.njit(cache=True, nogil=True)
def unwrap_along(order: np.ndarray, pred: np.ndarray, out: np.ndarray) -> int:  # pragma: no cover
    """Angles ``out`` unwrapped along a tree walked in ``order`` (each node after its parent
    ``pred[c]``; the first is the root): each moved by whole turns to within half a turn of
    its parent's unwrapped angle (ties to even, as numpy rounds). Returns 0."""
    turn = 2.0 * np.pi
    for k in range(1, order.shape[0]):
        c = order[k]
        out[c] += turn * np.rint((out[pred[c]] - out[c]) / turn)
    return 0


@numba.njit(cache=True, nogil=True)
def smooth_rounds(x: np.ndarray, y: np.ndarray, tris: np.ndarray, star_ptr: np.ndarray, star: np.ndarray,
                  nb_ptr: np.ndarray, nb: np.ndarray, first: int, eps: float, rounds: int) -> int:  # pragma: no cover
    """Laplacian smoothing in place, Gauss-Seidel order: ``rounds`` times, each vertex from
    ``first`` on moved to the mean of its neighbours ``nb[nb_ptr[v]:nb_ptr[v + 1]]`` (summed
    in that order) unless one of its triangles ``star[star_ptr[v]:star_ptr[v + 1]]`` would
    then turn by ``eps`` or less (twice its area, counterclockwise positive). Returns how
    many moves were refused."""
    refused = 0
    for _ in range(rounds):
        for v in range(first, x.shape[0]):
            n = nb_ptr[v + 1] - nb_ptr[v]
            if n == 0:
                continue
            sx, sy = 0.0, 0.0
            for k in range(nb_ptr[v], nb_ptr[v + 1]):
                sx += x[nb[k]]
                sy += y[nb[k]]
            ox, oy = x[v], y[v]
            x[v], y[v] = sx / n, sy / n
            for k in range(star_ptr[v], star_ptr[v + 1]):
                a, b, c = tris[star[k], 0], tris[star[k], 1], tris[star[k], 2]
                if not (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]) > eps:
                    x[v], y[v] = ox, oy
                    refused += 1
                    break
    return refused
