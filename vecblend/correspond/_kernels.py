"""numba kernels of the least-work correspondence (Sederberg & Greenwood 1992).

Private: arrays and scalars in and out, status codes instead of exceptions; the wrappers in
:mod:`.work` and :mod:`.cyclic` validate and raise. Every kernel has an explicit signature
and ``cache=True``, so compilation happens once per machine (see README, "numba cache").

Conventions
-----------
Vertices ``ax, ay`` (m) and ``bx, by`` (n). A lattice path visits nodes ``(r, c)``: vertex
``r mod m`` of A with vertex ``c mod n`` of B. Step directions: ``0`` diagonal (both advance:
an edge matches an edge), ``1`` A advances alone (an A edge collapses to a B vertex), ``2`` B
advances alone. The work of a path is the sum of

* stretching work per step (eq. 1 of the paper with the issue's constants),
* travel work per step: ``k_d · length · mean squared displacement of its two nodes``,
* bending work per interior node, which depends on the incoming and outgoing directions.

Bending at a node sees backward and forward edge vectors ``B, F`` in each shape; a step that
does not advance a shape gives that shape a zero edge. The angle along the blend is the
polar angle of ``Q(t) = (F(t)·B(t), F(t)×B(t))`` with ``F(t), B(t)`` the linearly blended
edges; where ``Q`` vanishes at an end (a zero edge) the angle is its limit from inside the
blend. With that policy only five of the nine direction pairs can cost anything: a node in
the middle of a collapse, or between a collapse of A and one of B, keeps a constant angle.
Those five are tabulated per vertex pair once per contour pair (``bend_tables``) and reused
for every start pair.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# parameter vector layout (see work.WorkParams.vector)
K_S, C_S, E_S, K_B, E_B, M_B, P_B, K_D = range(8)

# which table holds the bending work of (incoming, outgoing) directions; -1: always zero
COMBO = np.array([[0, 1, 2], [3, -1, -1], [4, -1, -1]], dtype=np.int64)

OK = 0
NO_PATH = 1
BAD_INPUT = 2

_TWO_PI = 2.0 * math.pi


@njit("float64(float64, float64, float64[::1])", cache=True, nogil=True)
def stretch_work(l0, l1, p):
    """W_s = k_s·|L1 − L0|^e_s / ((1 − c_s)·min + c_s·max); zero when both are zero."""
    lo = min(l0, l1)
    hi = max(l0, l1)
    den = (1.0 - p[C_S]) * lo + p[C_S] * hi
    if den <= 0.0:
        return 0.0
    d = abs(l1 - l0)
    if p[E_S] == 2.0:
        num = d * d
    else:
        num = d ** p[E_S]
    return p[K_S] * num / den


@njit("float64(float64, float64, float64)", cache=True, nogil=True)
def _arg_near(qx, qy, ref):
    """The polar angle of (qx, qy) on the branch nearest to ``ref``."""
    a = math.atan2(qy, qx)
    return a + round((ref - a) / _TWO_PI) * _TWO_PI


@njit("int64(float64, float64, float64, float64[::1], int64, float64)", cache=True, nogil=True)
def _roots01(qa, qb, qc, out, k, mark):
    """Append the roots of qa·t² + qb·t + qc strictly inside (0, 1) to ``out[k:]`` (times
    ``mark``, +1 or -1); return the new count. Coefficients are normalised first."""
    sc = max(abs(qa), abs(qb), abs(qc))
    if sc == 0.0:
        return k
    qa /= sc
    qb /= sc
    qc /= sc
    eps = 1e-12
    if abs(qa) > eps:
        disc = qb * qb - 4.0 * qa * qc
        if disc < 0.0:
            return k
        sq = math.sqrt(disc)
        qq = -0.5 * (qb + (sq if qb >= 0 else -sq))
        r1 = qq / qa
        r2 = qc / qq if qq != 0.0 else r1
        if eps < r1 < 1.0 - eps:
            out[k] = mark * r1
            k += 1
        if r2 != r1 and eps < r2 < 1.0 - eps:
            out[k] = mark * r2
            k += 1
    elif abs(qb) > eps:
        r = -qc / qb
        if eps < r < 1.0 - eps:
            out[k] = mark * r
            k += 1
    return k


@njit(
    "float64(float64, float64, float64, float64, float64, float64, float64, float64, float64[::1])",
    cache=True,
    nogil=True,
)
def bend_work(b0x, b0y, f0x, f0y, b1x, b1y, f1x, f1y, p):
    """Bending work of one vertex: backward/forward edges (b0, f0) in A, (b1, f1) in B.

    W_b = k_b·(Δθ + m_b·Δθ*)^e_b, plus p_b when the angle passes through zero (a fold).
    """
    q0x = f0x * b0x + f0y * b0y
    q0y = f0x * b0y - f0y * b0x
    q1x = 0.5 * ((f1x * b0x + f1y * b0y) + (f0x * b1x + f0y * b1y))
    q1y = 0.5 * ((f1x * b0y - f1y * b0x) + (f0x * b1y - f0y * b1x))
    q2x = f1x * b1x + f1y * b1y
    q2y = f1x * b1y - f1y * b1x
    scale = max(abs(q0x), abs(q0y), abs(q1x), abs(q1y), abs(q2x), abs(q2y))
    if scale == 0.0:
        return 0.0
    tiny = 1e-12 * scale
    # Q(t) = c + b t + a t²
    cx, cy = q0x, q0y
    bx, by = 2.0 * (q1x - q0x), 2.0 * (q1y - q0y)
    ax, ay = q0x - 2.0 * q1x + q2x, q0y - 2.0 * q1y + q2y
    # A zero edge makes Q vanish at an end; dividing by t (or 1 − t) leaves the angle on
    # (0, 1) unchanged and gives the limit at that end: Q = t·(b + a t), Q = (1 − t)·(c − a t).
    # (twice: both edges of one shape can be zero, Q = t²·Q2 or (1 − t)²·Q0)
    for _ in range(2):
        if abs(cx) + abs(cy) <= tiny and abs(ax) + abs(ay) + abs(bx) + abs(by) > tiny:
            cx, cy, bx, by, ax, ay = bx, by, ax, ay, 0.0, 0.0
    for _ in range(2):
        if abs(ax + bx + cx) + abs(ay + by + cy) <= tiny and abs(ax) + abs(ay) + abs(bx) + abs(by) > tiny:
            bx, by, ax, ay = -ax, -ay, 0.0, 0.0
    s0x, s0y = cx, cy
    s1x, s1y = ax + bx + cx, ay + by + cy
    theta0 = math.atan2(s0y, s0x)
    collinear = abs(ay) <= tiny and abs(by) <= tiny and abs(cy) <= tiny
    fold = False
    ext_lo = theta0
    ext_hi = theta0
    theta = theta0
    if not collinear:
        ts = np.empty(4)
        # +t: Q crosses the x axis (Q_y = 0); -t: the angle is extremal (Q×Q' = 0)
        nt = _roots01(ay, by, cy, ts, 0, 1.0)
        axb = ax * by - ay * bx
        cxa = cx * ay - cy * ax
        cxb = cx * by - cy * bx
        nt = _roots01(-axb, 2.0 * cxa, cxb, ts, nt, -1.0)
        order = np.argsort(np.abs(ts[:nt]))
        prev_t = 0.0
        for q in range(nt):
            t = abs(ts[order[q]])
            # the midpoint first: between key points the angle changes by less than π
            tm = 0.5 * (prev_t + t)
            mx = cx + tm * (bx + tm * ax)
            my = cy + tm * (by + tm * ay)
            if abs(mx) + abs(my) > tiny:
                theta = _arg_near(mx, my, theta)
            qx = cx + t * (bx + t * ax)
            qy = cy + t * (by + t * ay)
            prev_t = t
            if abs(qx) + abs(qy) <= tiny:
                fold = True  # an in-between edge of zero length
                continue
            theta = _arg_near(qx, qy, theta)
            if ts[order[q]] > 0.0:
                if qx > 0.0:
                    fold = True  # the angle passes through zero: the vertex folds
            else:
                ext_lo = min(ext_lo, theta)
                ext_hi = max(ext_hi, theta)
        tm = 0.5 * (prev_t + 1.0)
        mx = cx + tm * (bx + tm * ax)
        my = cy + tm * (by + tm * ay)
        if abs(mx) + abs(my) > tiny:
            theta = _arg_near(mx, my, theta)
    theta1 = _arg_near(s1x, s1y, theta)
    lo = min(theta0, theta1)
    hi = max(theta0, theta1)
    over = max(0.0, ext_hi - hi) + max(0.0, lo - ext_lo)
    x = (hi - lo) + p[M_B] * over
    if p[E_B] == 2.0:
        w = p[K_B] * x * x
    else:
        w = p[K_B] * x ** p[E_B]
    if fold:
        w += p[P_B]
    return w


@njit(
    "int64(float64[::1], float64[::1], float64[::1], float64[::1], boolean, float64[::1], float64[:, :, ::1])",
    cache=True,
    nogil=True,
)
def bend_tables(ax, ay, bx, by, closed, p, out):
    """Fill ``out[k, i, j]`` with the bending work of vertex pair (i, j) for the direction
    pair of table k (see ``COMBO``): 0 (diag, diag), 1 (diag, A alone), 2 (diag, B alone),
    3 (A alone, diag), 4 (B alone, diag). A direction that does not advance a shape gives
    it a zero edge. Entries whose edges an open contour lacks are never used; left zero."""
    m = ax.shape[0]
    n = bx.shape[0]
    if out.shape[0] != 5 or out.shape[1] != m or out.shape[2] != n:
        return BAD_INPUT
    for i in range(m):
        pa = closed or i > 0
        na = closed or i < m - 1
        ip = (i - 1) % m
        inx = (i + 1) % m
        abx = ax[ip] - ax[i]
        aby = ay[ip] - ay[i]
        afx = ax[inx] - ax[i]
        afy = ay[inx] - ay[i]
        for j in range(n):
            pb = closed or j > 0
            nb = closed or j < n - 1
            jp = (j - 1) % n
            jn = (j + 1) % n
            bbx = bx[jp] - bx[j]
            bby = by[jp] - by[j]
            bfx = bx[jn] - bx[j]
            bfy = by[jn] - by[j]
            out[0, i, j] = bend_work(abx, aby, afx, afy, bbx, bby, bfx, bfy, p) if pa and na and pb and nb else 0.0
            out[1, i, j] = bend_work(abx, aby, afx, afy, bbx, bby, 0.0, 0.0, p) if pa and na and pb else 0.0
            out[2, i, j] = bend_work(abx, aby, 0.0, 0.0, bbx, bby, bfx, bfy, p) if pa and pb and nb else 0.0
            out[3, i, j] = bend_work(abx, aby, afx, afy, 0.0, 0.0, bfx, bfy, p) if pa and na and nb else 0.0
            out[4, i, j] = bend_work(0.0, 0.0, afx, afy, bbx, bby, bfx, bfy, p) if na and pb and nb else 0.0
    return OK


@njit(
    "int64(float64[::1], float64[::1], float64[::1], float64[::1], float64[::1], float64[::1],"
    " float64[:, :, ::1], float64[::1], boolean, int64, int64, int64, int64[::1], int64[::1],"
    " int64, float64[:, :, ::1], uint8[:, :, ::1], int64[:, ::1], float64[::1])",
    cache=True,
    nogil=True,
)
def lattice_path(ax, ay, bx, by, la, lb, bend, p, closed, c0, rows, cols, lo, hi, first, cost, back, path, result):
    """Least-work lattice path from node (0, c0) to (rows - 1, c0 + cols - 1).

    Row r is A vertex ``r mod m``, column c is B vertex ``c mod n`` (columns may run past n
    for closed contours: the doubled grid of the cyclic search). Only columns
    ``lo[r] <= c <= hi[r]`` are used. For closed contours the first step is forced to
    direction ``first`` (0, 1, 2), or free with ``first = -1`` (the closing bend is then
    left out: an estimate for the start search); the bending work at the start node is
    added at the end, when the last step is known.

    ``cost`` and ``back`` are work buffers of at least ``(rows, max column + 1, 3)``.
    Writes the path's nodes into ``path`` (k, 2) and returns the status; ``result[0]`` is the
    work and ``result[1]`` the number of nodes.
    """
    m = ax.shape[0]
    n = bx.shape[0]
    inf = np.inf
    c_end = c0 + cols - 1
    if lo[0] > c0 or hi[0] < c0 or lo[rows - 1] > c_end or hi[rows - 1] < c_end:
        return NO_PATH
    kd = p[K_D]
    for r in range(rows):
        i = r % m
        for c in range(lo[r], hi[r] + 1):
            j = c % n
            for s in range(3):
                cost[r, c, s] = inf
            if r == 0 and c == c0:
                continue
            dx = ax[i] - bx[j]
            dy = ay[i] - by[j]
            d2 = dx * dx + dy * dy
            for s in range(3):
                if s == 0:
                    pr, pc = r - 1, c - 1
                elif s == 1:
                    pr, pc = r - 1, c
                else:
                    pr, pc = r, c - 1
                if pr < 0 or pc < c0 or pc < lo[pr] or pc > hi[pr]:
                    continue
                pi = pr % m
                pj = pc % n
                # the step's own work: stretching and travel
                if s == 0:
                    l0, l1 = la[pi], lb[pj]
                elif s == 1:
                    l0, l1 = la[pi], 0.0
                else:
                    l0, l1 = 0.0, lb[pj]
                step = stretch_work(l0, l1, p)
                if kd != 0.0:
                    ex = ax[pi] - bx[pj]
                    ey = ay[pi] - by[pj]
                    step += kd * 0.5 * (l0 + l1) * 0.5 * (d2 + ex * ex + ey * ey)
                best = inf
                arg = 0
                if pr == 0 and pc == c0:
                    # leaving the start node: no bending here (added at the end if closed)
                    if closed and first >= 0 and s != first:
                        continue
                    best = 0.0
                    arg = 3
                else:
                    for sp in range(3):
                        v = cost[pr, pc, sp]
                        if v == inf:
                            continue
                        k = COMBO[sp, s]
                        if k >= 0:
                            v += bend[k, pi, pj]
                        if v < best:
                            best = v
                            arg = sp
                if best == inf:
                    continue
                cost[r, c, s] = best + step
                back[r, c, s] = arg
    # the end node
    best = inf
    sbest = -1
    for s in range(3):
        v = cost[rows - 1, c_end, s]
        if v == inf:
            continue
        if closed and first >= 0:
            k = COMBO[s, first]
            if k >= 0:
                v += bend[k, 0 % m, c0 % n]
        if v < best:
            best = v
            sbest = s
    if sbest < 0:
        return NO_PATH
    # trace back
    k = 0
    r, c, s = rows - 1, c_end, sbest
    while True:
        path[k, 0] = r
        path[k, 1] = c
        k += 1
        if r == 0 and c == c0:
            break
        sp = back[r, c, s]
        if s == 0:
            r, c = r - 1, c - 1
        elif s == 1:
            r = r - 1
        else:
            c = c - 1
        s = sp
    # reverse in place
    for q in range(k // 2):
        t0, t1 = path[q, 0], path[q, 1]
        path[q, 0], path[q, 1] = path[k - 1 - q, 0], path[k - 1 - q, 1]
        path[k - 1 - q, 0], path[k - 1 - q, 1] = t0, t1
    result[0] = best
    result[1] = k
    return OK
