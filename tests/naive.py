"""Slow, obviously correct oracles for the fast kernels (stumpy's tests/naive.py idea).

Everything here is written from the definitions, independently of vecblend's kernels:
plain Python loops, numpy's polynomial roots, brute-force enumeration of every monotone
lattice path and every start pair.
"""

from __future__ import annotations

import math

import numpy as np

from vecblend.correspondence.work import WorkParams


def stretch(l0: float, l1: float, p: WorkParams) -> float:
    if l0 == 0 and l1 == 0:
        return 0.0
    return p.k_s * abs(l1 - l0) ** p.e_s / ((1 - p.c_s) * min(l0, l1) + p.c_s * max(l0, l1))


def _q(b0, f0, b1, f1, t):
    B = (1 - t) * np.asarray(b0, float) + t * np.asarray(b1, float)
    F = (1 - t) * np.asarray(f0, float) + t * np.asarray(f1, float)
    return np.array([F @ B, F[0] * B[1] - F[1] * B[0]])


def bend_exact(b0, f0, b1, f1, p: WorkParams) -> float:
    """Bending work from the definition: unwrap the angle of Q(t) through every root of
    Q_y (axis crossings) and of Q×Q' (extrema), with midpoints between them."""
    Q0 = _q(b0, f0, b1, f1, 0.0)
    Q2 = _q(b0, f0, b1, f1, 1.0)
    Qh = _q(b0, f0, b1, f1, 0.5)
    # Q(t) = c + b t + a t² from three values
    c = Q0
    a = 2 * (Q0 - 2 * Qh + Q2)
    b = Q2 - Q0 - a
    scale = max(np.abs(Q0).max(), np.abs(Q2).max(), np.abs(Qh).max(), np.abs(a).max(), np.abs(b).max())
    if scale == 0:
        return 0.0

    def roots(coeffs):
        co = np.asarray(coeffs, float)
        if np.abs(co).max() == 0:
            return []
        co = co / np.abs(co).max()
        while len(co) and abs(co[0]) <= 1e-12:
            co = co[1:]
        if len(co) <= 1:
            return []
        return sorted(float(r.real) for r in np.roots(co) if abs(r.imag) < 1e-9 and 1e-12 < r.real < 1 - 1e-12)

    tiny = 1e-12 * scale
    # where Q vanishes at an end (a zero edge) it has the factor t or 1 − t, which does not
    # change its angle inside (0, 1): factor it out, and the ends are the limits
    for _ in range(2):
        if np.abs(c).sum() <= tiny and np.abs(a).sum() + np.abs(b).sum() > tiny:  # Q = t (b + a t)
            a, b, c = np.zeros(2), a, b
    for _ in range(2):
        if np.abs(a + b + c).sum() <= tiny and np.abs(a).sum() + np.abs(b).sum() > tiny:  # Q = (1 − t) (c − a t)
            a, b = np.zeros(2), -a
    collinear = np.abs([a[1], b[1], c[1]]).max() <= 1e-12 * scale
    d0 = c
    d1 = a + b + c
    th0 = math.atan2(d0[1], d0[0])
    fold = False
    extrema = []
    th = th0
    crossings = [] if collinear else roots([a[1], b[1], c[1]])
    cross_qq = [] if collinear else roots([-(a[0] * b[1] - a[1] * b[0]), 2 * (c[0] * a[1] - c[1] * a[0]), c[0] * b[1] - c[1] * b[0]])
    keys = sorted([(t, "x") for t in crossings] + [(t, "e") for t in cross_qq])
    prev = 0.0

    def near(angle, ref):
        return angle + round((ref - angle) / (2 * math.pi)) * 2 * math.pi

    for t, kind in keys + [(1.0, "end")]:
        qm = c + b * ((prev + t) / 2) + a * ((prev + t) / 2) ** 2
        if np.abs(qm).sum() > 1e-12 * scale:
            th = near(math.atan2(qm[1], qm[0]), th)
        prev = t
        if kind == "end":
            break
        q = c + b * t + a * t * t
        if np.abs(q).sum() <= 1e-12 * scale:
            fold = True
            continue
        th = near(math.atan2(q[1], q[0]), th)
        if kind == "x" and q[0] > 0:
            fold = True
        if kind == "e":
            extrema.append(th)
    th1 = near(math.atan2(d1[1], d1[0]), th)
    lo, hi = min(th0, th1), max(th0, th1)
    over = max(0.0, max(extrema + [hi]) - hi) + max(0.0, lo - min(extrema + [lo]))
    w = p.k_b * ((hi - lo) + p.m_b * over) ** p.e_b
    return w + (p.p_b if fold else 0.0)


def bend_sampled(b0, f0, b1, f1, p: WorkParams, samples: int = 20001) -> tuple[float, float, bool]:
    """(Δθ, overshoot, fold) by dense sampling of θ(t): approximate, but plainly right."""
    ts = np.linspace(0, 1, samples)
    qs = np.array([_q(b0, f0, b1, f1, t) for t in ts])
    # a vanishing end takes the direction of its neighbouring sample (the limit)
    scale = np.abs(qs).max()
    if np.abs(qs[0]).sum() <= 1e-12 * scale:
        qs[0] = qs[1]
    if np.abs(qs[-1]).sum() <= 1e-12 * scale:
        qs[-1] = qs[-2]
    th = np.unwrap(np.arctan2(qs[:, 1], qs[:, 0]))
    lo, hi = min(th[0], th[-1]), max(th[0], th[-1])
    over = max(0.0, th.max() - hi) + max(0.0, lo - th.min())
    # folding: the angle passes through a multiple of 2π (zero) strictly inside
    k = np.floor(th[1:-1] / (2 * np.pi) + 1e-12)
    fold = bool(np.any(np.diff(k) != 0))
    return hi - lo, over, fold


def normalise(a, b, closed, p: WorkParams):
    def per(x):
        q = np.roll(x, -1, axis=0) if closed else x[1:]
        base = x if closed else x[:-1]
        return float(np.hypot(*(q - base).T).sum())

    P = 0.5 * (per(a) + per(b))
    centre = np.vstack([a, b]).mean(axis=0)
    s = p.perimeter / P
    return (a - centre) * s, (b - centre) * s


def path_cost(a, b, nodes, closed, p: WorkParams) -> float:
    """Work of one lattice path (nodes in unrolled indices; closed paths end at their start
    node shifted by (m, n))."""
    m, n = len(a), len(b)
    A, B = normalise(np.asarray(a, float), np.asarray(b, float), closed, p)
    kd = p.k_d / p.perimeter**2
    total = 0.0
    pts = [(A[i % m], B[j % n]) for i, j in nodes]
    for k in range(len(nodes) - 1):
        (a0, b0), (a1, b1) = pts[k], pts[k + 1]
        l0 = float(np.hypot(*(a1 - a0))) if nodes[k + 1][0] != nodes[k][0] else 0.0
        l1 = float(np.hypot(*(b1 - b0))) if nodes[k + 1][1] != nodes[k][1] else 0.0
        total += stretch(l0, l1, p)
        total += kd * 0.5 * (l0 + l1) * 0.5 * (np.sum((a0 - b0) ** 2) + np.sum((a1 - b1) ** 2))
    inner = range(1, len(nodes) - 1)
    for k in inner:
        total += _node_bend(pts, nodes, k - 1, k, k + 1, p)
    if closed:
        # the start node, between the last step and the first
        total += _node_bend(pts, nodes, len(nodes) - 2, 0, 1, p)
    return total


def _node_bend(pts, nodes, kp, k, kn, p):
    (ap, bp), (a0, b0), (an, bn) = pts[kp], pts[k], pts[kn]
    moved_in_a = nodes[k][0] != nodes[kp][0] if kp != len(nodes) - 2 or k != 0 else nodes[-1][0] != nodes[kp][0]
    moved_in_b = nodes[k][1] != nodes[kp][1] if kp != len(nodes) - 2 or k != 0 else nodes[-1][1] != nodes[kp][1]
    zero = np.zeros(2)
    ba = (ap - a0) if moved_in_a else zero
    bb = (bp - b0) if moved_in_b else zero
    fa = (an - a0) if nodes[kn][0] != nodes[k][0] else zero
    fb = (bn - b0) if nodes[kn][1] != nodes[k][1] else zero
    return bend_exact(ba, fa, bb, fb, p)


def monotone_paths(rows: int, cols: int):
    """Every path of unit steps from (0, 0) to (rows − 1, cols − 1)."""
    def rec(i, j, acc):
        if (i, j) == (rows - 1, cols - 1):
            yield list(acc)
            return
        for di, dj in ((1, 1), (1, 0), (0, 1)):
            ni, nj = i + di, j + dj
            if ni < rows and nj < cols:
                acc.append((ni, nj))
                yield from rec(ni, nj, acc)
                acc.pop()

    yield from rec(0, 0, [(0, 0)])


def best_work(a, b, closed: bool, p: WorkParams, pins=None):
    """Least work over every monotone path (and every start pair when closed).
    Returns (cost, nodes) with nodes as vertex-index pairs (closed: without the repeat)."""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    m, n = len(a), len(b)
    best = (math.inf, None)
    if not closed:
        for path in monotone_paths(m, n):
            if pins is not None and not _respects(path, pins, m, n, closed=False):
                continue
            c = path_cost(a, b, path, False, p)
            if c < best[0] - 1e-12:
                best = (c, path)
        return best
    for i0 in range(m):
        for j0 in range(n):
            for path in monotone_paths(m + 1, n + 1):
                nodes = [(i + i0, j + j0) for i, j in path]
                if pins is not None and not _respects(nodes[:-1], pins, m, n, closed=True):
                    continue
                c = path_cost(a, b, nodes, True, p)
                if c < best[0] - 1e-12:
                    best = (c, [(i % m, j % n) for i, j in nodes[:-1]])
    return best


def _respects(nodes, pins, m, n, closed) -> bool:
    """Exclusive pins: vertex i of A meets vertex j of B and no other vertex (both ways)."""
    seen = [(i % m, j % n) for i, j in nodes]
    for pi, pj in pins:
        partners_a = {j for i, j in seen if i == pi}
        partners_b = {i for i, j in seen if j == pj}
        if partners_a != {pj} or partners_b != {pi}:
            return False
    return True


# --- circle projection -----------------------------------------------------------------


def merge_naive(a, b, closed: bool, samples: int):
    """Arc-length positions, the best offset by trying every one, and the merged path."""
    def positions(x):
        q = np.roll(x, -1, axis=0) if closed else x[1:]
        d = np.hypot(*(q - (x if closed else x[:-1])).T)
        s = np.concatenate([[0.0], np.cumsum(d)])
        return s[: len(x)] / s[-1]

    def at(x, pos, t):
        # the point at circle parameter t (linear between vertices)
        xs = list(pos) + [1.0]
        pts = list(x) + [x[0] if closed else x[-1]]
        for k in range(len(xs) - 1):
            if xs[k] <= t <= xs[k + 1]:
                f = 0.0 if xs[k + 1] == xs[k] else (t - xs[k]) / (xs[k + 1] - xs[k])
                return (1 - f) * np.asarray(pts[k]) + f * np.asarray(pts[k + 1])
        return np.asarray(pts[-1])

    a = np.asarray(a, float)
    b = np.asarray(b, float)
    u, v = positions(a), positions(b)
    if not closed:
        ts = np.linspace(0, 1, samples)
        cost = float(np.mean([np.sum((at(a, u, t) - at(b, v, t)) ** 2) for t in ts]))
        q = 0
    else:
        ts = np.arange(samples) / samples
        sa = [at(a, u, t) for t in ts]
        sb = [at(b, v, t) for t in ts]
        costs = [np.mean([np.sum((sa[k] - sb[(k + q) % samples]) ** 2) for k in range(samples)]) for q in range(samples)]
        q = int(np.argmin(costs))
        cost = float(costs[q])
    vv = np.mod(v - q / samples, 1.0) if closed else v
    return u, vv, cost


def points_correspond_naive(c, d) -> bool:
    """Whether contour d's nodes, as drawn, start where c's do: every cyclic shift tried
    with np.roll (what vecblend.correspondence.pairing.points_correspond computes at once)."""
    from vecblend.geometry.polygon import signed_area

    if len(c) != len(d) or c.closed != d.closed:
        return False
    if not c.closed:
        return True
    pa = c.segments[:, 0] - c.segments[:, 0].mean(axis=0)
    pb = d.segments[:, 0] - d.segments[:, 0].mean(axis=0)
    if len(pa) >= 3 and signed_area(pa) * signed_area(pb) < 0:
        return False
    cost = np.array([np.sum((pa - np.roll(pb, -k, axis=0)) ** 2) for k in range(len(pb))])
    return bool(cost[0] <= 1.1 * cost.min() + 1e-12 * max(1.0, float(np.abs(pa).max()) ** 2))


def winding_naive(point, poly) -> int:
    """Winding number by summing the turning angle of the polygon seen from the point."""
    d = poly - np.asarray(point)
    ang = np.arctan2(d[:, 1], d[:, 0])
    turn = np.diff(np.append(ang, ang[0]))
    turn = (turn + np.pi) % (2 * np.pi) - np.pi
    return int(round(turn.sum() / (2 * np.pi)))


def relax_toward_naive(x, goal, tris, classes, rounds: int, keep: float, floor: float):
    """The guarded steps of an embedded frame, from the definition: for each class (a list
    of vertices), for each of its vertices, the largest step in [0, 1] along its way to the
    goal at which every triangle around it keeps ``keep`` of its area and at least
    ``floor``, found by bisection on the triangles' areas themselves."""
    x = [tuple(map(float, p)) for p in x]

    def area(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    star = {}
    for t in tris:
        for k in range(3):
            star.setdefault(int(t[k]), []).append(tuple(int(v) for v in t))
    for _ in range(rounds):
        for verts in classes:
            for v in verts:
                d = (goal[v][0] - x[v][0], goal[v][1] - x[v][1])

                def ok(s, v=v, d=d):
                    moved = list(x)
                    moved[v] = (x[v][0] + s * d[0], x[v][1] + s * d[1])
                    for t in star.get(v, []):
                        before, after = area(*(x[i] for i in t)), area(*(moved[i] for i in t))
                        if after < before and after < max(keep * before, floor) - 1e-12:
                            return False
                    return True

                lo, hi = 0.0, 1.0
                if ok(1.0):
                    lo = 1.0
                else:
                    for _ in range(60):
                        mid = 0.5 * (lo + hi)
                        lo, hi = (mid, hi) if ok(mid) else (lo, mid)
                x[v] = (x[v][0] + lo * d[0], x[v][1] + lo * d[1])
    return np.array(x)


def solve_dense_naive(a_dense, rhs):
    """The linear solve the sparse LU kernel must match: Gaussian elimination with partial
    pivoting on the whole matrix (numpy's LAPACK)."""
    return np.linalg.solve(np.asarray(a_dense, dtype=float), np.asarray(rhs, dtype=float))


def fill_rows_naive(n, edges):
    """The rows of L's pattern (strictly lower) for a symmetric pattern eliminated in the
    natural order, from the definition: eliminating vertex k joins all its remaining
    neighbours to each other (the elimination graph); row i of L holds every k < i that
    was a neighbour of i when k was eliminated."""
    nb = [set() for _ in range(n)]
    for u, v in edges:
        if u != v:
            nb[u].add(v)
            nb[v].add(u)
    rows = [[] for _ in range(n)]
    for k in range(n):
        later = sorted(v for v in nb[k] if v > k)
        for v in later:
            rows[v].append(k)
            nb[v] |= set(later) - {v}
    return [sorted(r) for r in rows]


def embedding_weights_naive(frame, tris, fixed, lam, soft):
    """An embedded frame's weights per directed edge of a free vertex, in the order
    :func:`vecblend.mesh.embed.mean_value_weights` lists them: per vertex, ``lam`` where a
    triangle around it is not counterclockwise in the frame or a normalised mean-value
    weight of the frame is not positive; else ``s·mv + (1 - s)·lam`` with ``s`` the
    smoothstep of ``q / soft`` (clipped to [0, 1]) for the flattest of its triangles, ``q``
    twice its area over its longest edge squared."""
    from vecblend.mesh.embed import mean_value_weights

    i, j, w = mean_value_weights(np.asarray(frame, dtype=float), tris)
    keep = ~fixed[i]
    i, w = i[keep], w[keep]
    out = np.array(lam, dtype=float)
    for v in np.unique(i):
        mine = np.nonzero(i == v)[0]
        flattest = np.inf
        for t in tris:
            if v in t:
                p, q, r = (np.asarray(frame[k], dtype=float) for k in t)
                twice = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
                longest = max(np.sum((q - p) ** 2), np.sum((r - q) ** 2), np.sum((p - r) ** 2))
                flattest = min(flattest, twice / longest if twice > 0 else -1.0)
        total = w[mine].sum()
        with np.errstate(divide="ignore", invalid="ignore"):
            mv = w[mine] / total
        if flattest > 0 and np.all(np.isfinite(mv)) and np.all(mv > 0):
            x = min(max(flattest / soft, 0.0), 1.0)
            s = x * x * (3 - 2 * x)
            out[mine] = s * mv + (1 - s) * out[mine]
    return out


def place_naive(base, every, nxt, left, right, room):
    """A meshed frame's pieces placed onto the mesh (``base``: ``(n, 4, 2)`` blended
    pieces, piece k from ``every[k]`` to ``every[nxt[k]]``), one piece at a time with
    complex numbers: carried by the similarity chord -> edge, handles ordered along the
    chord, their offsets scaled down until each control point lies within ``room`` of the
    triangle edge - centroid of the mesh triangle on its side."""
    out = np.array(base, dtype=float)
    n = len(out)
    scale = max((abs(complex(*every[nxt[k]]) - complex(*every[k])) for k in range(n)), default=0.0)
    for k in range(n):
        p0, p3 = complex(*every[k]), complex(*every[nxt[k]])
        b = [complex(*q) for q in out[k]]
        cb, cn = b[3] - b[0], p3 - p0
        if abs(cb) <= 1e-9 * max(scale, 1e-300):
            hs = [p0 + cn / 3, p0 + 2 * cn / 3]
        else:
            loc = [(h - b[0]) / cb for h in b[1:3]]  # chord units: real along, imag off (left)
            f1 = min(max(loc[0].real, 0.0), 1.0)
            f2 = min(max(loc[1].real, f1), 1.0)
            shrink = 1.0
            for f, o in ((f1, loc[0].imag), (f2, loc[1].imag)):
                third = complex(*every[left[k] if o >= 0 else right[k]])
                c = ((p0 + p3 + third) / 3 - p0) / cn
                fc, oc = c.real, abs(c.imag)
                rise = f / fc if fc > 0 else math.inf
                fall = (1 - f) / (1 - fc) if fc < 1 else math.inf
                height = room * oc * min(rise, fall)
                if abs(o) > height:
                    shrink = min(shrink, height / abs(o))
            if not math.isfinite(shrink):
                shrink = 0.0
            hs = [p0 + cn * complex(f1, shrink * loc[0].imag), p0 + cn * complex(f2, shrink * loc[1].imag)]
        for h, z in zip((1, 2), hs):
            out[k, h] = (z.real, z.imag)
        out[k, 0], out[k, 3] = (p0.real, p0.imag), (p3.real, p3.imag)
    return out


def flip_naive(mesh, rounds: int = 8):
    """Edge flips of a compatible mesh in plain Python, edge by edge from a dict of edges in
    the order they first appear: a flip where both new triangles are counterclockwise on
    both sides and the pair's worst quality (4·sqrt(3)·area / sum of squared edges) rises
    by more than 5%; a triangle flipped at most once a round."""
    def quality(pos, t):
        (x0, y0), (x1, y1), (x2, y2) = pos[t[0]], pos[t[1]], pos[t[2]]
        area = 0.5 * ((x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0))
        sq = (x1 - x0) ** 2 + (y1 - y0) ** 2 + (x2 - x1) ** 2 + (y2 - y1) ** 2 + (x0 - x2) ** 2 + (y0 - y2) ** 2
        return 4.0 * math.sqrt(3.0) * area / max(sq, 1e-300)

    def ccw(pos, a, b, c, eps):
        pa, pb, pc = pos[a], pos[b], pos[c]
        return (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]) > eps

    tris = [list(t) for t in mesh.triangles.tolist()]
    la, lb = mesh.a.tolist(), mesh.b.tolist()
    fixed = mesh.constrained()
    scale = float(max(np.ptp(mesh.a, axis=0).max(), np.ptp(mesh.b, axis=0).max(), 1e-300))
    eps = 1e-12 * scale * scale
    for _ in range(rounds):
        edge = {}
        for k, t in enumerate(tris):
            for i in range(3):
                u, v = t[i], t[(i + 1) % 3]
                edge.setdefault((min(u, v), max(u, v)), []).append(k)
        changed = False
        touched = set()
        for (u, v), ks in edge.items():
            if len(ks) != 2 or (u, v) in fixed or ks[0] in touched or ks[1] in touched:
                continue
            t1, t2 = tris[ks[0]], tris[ks[1]]
            p = next(w for w in t1 if w not in (u, v))
            q = next(w for w in t2 if w not in (u, v))
            i = t1.index(p)
            x, y = t1[(i + 1) % 3], t1[(i + 2) % 3]
            n1, n2 = [p, x, q], [p, q, y]
            if not all(ccw(s_, n[0], n[1], n[2], eps) for s_ in (la, lb) for n in (n1, n2)):
                continue
            old = min(quality(s_, t) for s_ in (la, lb) for t in (t1, t2))
            new = min(quality(s_, t) for s_ in (la, lb) for t in (n1, n2))
            if new > old * 1.05:
                tris[ks[0]], tris[ks[1]] = n1, n2
                touched.update(ks)
                changed = True
        if not changed:
            break
    return np.array(tris, dtype=np.int64)


def fan_faces_naive(nxt, src, px, py):
    """The bounded faces of a half-edge graph walked in plain Python (each from its lowest
    half-edge, in order) and fanned from their first vertex; faces of no positive area
    (the outer one) left out."""
    m = len(nxt)
    seen = [False] * m
    tris = []
    for h0 in range(m):
        if seen[h0]:
            continue
        face, h = [], h0
        while not seen[h]:
            seen[h] = True
            face.append(int(src[h]))
            h = int(nxt[h])
        area = sum(px[i] * py[j] - py[i] * px[j] for i, j in zip(face, face[1:] + face[:1]))
        if area > 0:
            tris.extend((face[0], face[t], face[t + 1]) for t in range(1, len(face) - 1))
    return np.array(tris, dtype=np.int64).reshape(-1, 3)


def chords_clear_naive(poly, ci, cj, tol):
    """Whether each chord (ci[k], cj[k]) of ``poly`` has no vertex within ``tol`` of it
    (nearest point on the segment) but copies of its ends, one vertex at a time."""
    out = []
    for a, b in zip(ci, cj):
        p, q = poly[a], poly[b]
        d = q - p
        ll = max(float(d @ d), 1e-300)
        clear = True
        for v in poly:
            if (v == p).all() or (v == q).all():
                continue
            f = min(max(float((v - p) @ d) / ll, 0.0), 1.0)
            if float(np.hypot(*(p + f * d - v))) <= tol:
                clear = False
        out.append(clear)
    return np.array(out, dtype=bool)


def overlay_edges_naive(n, tri_a, tri_b):
    """The overlay's edges as the first implementation built them, from sets of chords:
    the polygon's sides, the chords both triangulations have, and each chord of one side
    only cut at its crossings with the other's (in order along it). A set of edges."""
    def chords(tris):
        out = set()
        for t in np.asarray(tris).tolist():
            for i, j in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
                i, j = min(i, j), max(i, j)
                if j - i != 1 and not (i == 0 and j == n - 1):
                    out.add((i, j))
        return out

    ca, cb = chords(tri_a), chords(tri_b)
    a_only, b_only = sorted(ca - cb), sorted(cb - ca)
    crossings = [(x, y) for x, (i, j) in enumerate(a_only) for y, (k, m) in enumerate(b_only)
                 if i < k < j < m or k < i < m < j]
    edges = {(v, (v + 1) % n) for v in range(n)} | (ca & cb)
    return edges, a_only, b_only, crossings


def intrinsic_star_naive(a, b, tris, v, t):
    """The star of vertex ``v`` interpolated intrinsically, built explicitly: walking
    around ``v`` through its triangles, each neighbour placed at the angle reached by
    adding the corner angles at ``v`` blended in t and at the distance from ``v`` blended
    in t, ``v`` at the origin. Returns ``{neighbour: (x, y)}``."""
    import math

    def angle(pos, tri):
        p, q, r = (pos[k] for k in tri)
        return math.atan2((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]),
                          (q[0] - p[0]) * (r[0] - p[0]) + (q[1] - p[1]) * (r[1] - p[1]))

    link = {}
    for tri in tris:
        tri = [int(k) for k in tri]
        if v in tri:
            k = tri.index(v)
            rot = tri[k:] + tri[:k]
            link[rot[1]] = (rot[2], (1 - t) * angle(a, rot) + t * angle(b, rot))

    def radius(n):
        return (1 - t) * math.dist(a[v], a[n]) + t * math.dist(b[v], b[n])

    start = next(iter(link))
    out, phi, n = {}, 0.0, start
    while True:
        out[n] = (radius(n) * math.cos(phi), radius(n) * math.sin(phi))
        n, turn = link[n]
        phi += turn
        if n == start:
            return out


def winding_numbers(points, polys) -> np.ndarray:
    """Per point and closed polygon, the crossing rule edge by edge: an edge going up past
    the point's height with the point on its left counts +1, going down with it on its
    right -1. (An empty polygon: 0.)"""
    out = np.zeros((len(points), len(polys)), dtype=np.int64)
    for i, (x, y) in enumerate(np.asarray(points, float).tolist()):
        for k, poly in enumerate(polys):
            ring = np.asarray(poly, float).reshape(-1, 2).tolist()
            for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1]):
                side = (x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)
                if y0 <= y < y1 and side > 0:
                    out[i, k] += 1
                elif y1 <= y < y0 and side < 0:
                    out[i, k] -= 1
    return out


def inside_even_odd(points, p0, p1) -> np.ndarray:
    """Per point, whether an odd number of the edges p0[e] -> p1[e] straddle its height and
    cross that height to its right."""
    out = []
    for x, y in np.asarray(points, float).tolist():
        n = 0
        for (x0, y0), (x1, y1) in zip(np.asarray(p0, float).tolist(), np.asarray(p1, float).tolist()):
            if (y0 > y) != (y1 > y) and x0 + (y - y0) * (x1 - x0) / (y1 - y0) > x:
                n += 1
        out.append(n % 2 == 1)
    return np.array(out, dtype=bool)


def smooth(a, b, tris, first: int, rounds: int = 4):
    """Laplacian smoothing written out: on each side, ``rounds`` times, each vertex from
    ``first`` on moved to the mean of its neighbours (in increasing order) unless a
    triangle of its then turns by 1e-12 · size² or less."""
    tl = np.asarray(tris).tolist()
    out = []
    for arr in (a, b):
        scale = max(float(np.ptp(arr, axis=0).max()), 1e-300)
        eps = 1e-12 * scale * scale
        pos = np.asarray(arr, float).tolist()
        for _ in range(rounds):
            for v in range(first, len(pos)):
                ks = [t for t in tl if v in t]
                nb = sorted({w for t in ks for w in t if w != v})
                if not nb:
                    continue
                old = pos[v]
                pos[v] = [sum(pos[w][0] for w in nb) / len(nb), sum(pos[w][1] for w in nb) / len(nb)]
                for i, j, k in ks:
                    if not (pos[j][0] - pos[i][0]) * (pos[k][1] - pos[i][1]) - (pos[j][1] - pos[i][1]) * (pos[k][0] - pos[i][0]) > eps:
                        pos[v] = old
                        break
        out.append(np.array(pos))
    return out
