"""numba kernels of the least-work correspondence (Sederberg & Greenwood 1992).

Private: arrays and scalars in and out, status codes instead of exceptions; the wrappers in
:mod:`.work` and :mod:`.cyclic` validate and raise. Every kernel on the morph path has an
explicit signature and ``cache=True``, so compilation happens once per machine (see README,
"numba cache"); the reference ``bend_tables_general`` compiles lazily, for the tests.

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


@njit(cache=True, nogil=True, inline="never")
def _power(x, e):
    """x ** e, kept out of line on purpose: inlined, LLVM computes the pow speculatively
    even where the exponent is 2 and x * x is taken (20 ns an entry in the bend tables)."""
    return x**e


@njit(cache=True, nogil=True, inline="always")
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
        num = _power(d, p[E_S])
    return p[K_S] * num / den


@njit(cache=True, nogil=True, inline="always")
def _arg_near(qx, qy, ref):
    """The polar angle of (qx, qy) on the branch nearest to ``ref``."""
    a = math.atan2(qy, qx)
    return a + round((ref - a) / _TWO_PI) * _TWO_PI


@njit(cache=True, nogil=True, inline="always")
def _roots01(qa, qb, qc):
    """The roots of qa·t² + qb·t + qc strictly inside (0, 1); 2.0 where there is none.
    Coefficients are normalised first."""
    r1 = 2.0
    r2 = 2.0
    sc = max(abs(qa), abs(qb), abs(qc))
    if sc == 0.0:
        return r1, r2
    qa /= sc
    qb /= sc
    qc /= sc
    eps = 1e-12
    if abs(qa) > eps:
        disc = qb * qb - 4.0 * qa * qc
        if disc < 0.0:
            return r1, r2
        sq = math.sqrt(disc)
        qq = -0.5 * (qb + (sq if qb >= 0 else -sq))
        a1 = qq / qa
        a2 = qc / qq if qq != 0.0 else a1
        if eps < a1 < 1.0 - eps:
            r1 = a1
        if a2 != a1 and eps < a2 < 1.0 - eps:
            r2 = a2
    elif abs(qb) > eps:
        a1 = -qc / qb
        if eps < a1 < 1.0 - eps:
            r1 = a1
    return r1, r2


@njit(cache=True, nogil=True)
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
        # key parameters: +t where Q crosses the x axis (Q_y = 0), -t where the angle is
        # extremal (Q×Q' = 0); at most four, sorted by |t| with a small network
        x1, x2 = _roots01(ay, by, cy)
        axb = ax * by - ay * bx
        cxa = cx * ay - cy * ax
        cxb = cx * by - cy * bx
        e1, e2 = _roots01(-axb, 2.0 * cxa, cxb)
        k0, k1, k2, k3 = x1, x2, -e1, -e2
        if abs(k1) < abs(k0):
            k0, k1 = k1, k0
        if abs(k3) < abs(k2):
            k2, k3 = k3, k2
        if abs(k2) < abs(k0):
            k0, k2 = k2, k0
        if abs(k3) < abs(k1):
            k1, k3 = k3, k1
        if abs(k2) < abs(k1):
            k1, k2 = k2, k1
        prev_t = 0.0
        for q in range(5):
            kq = k0 if q == 0 else k1 if q == 1 else k2 if q == 2 else k3 if q == 3 else 1.0
            t = abs(kq)
            if t > 1.0:
                continue  # an absent root (marked 2.0)
            # the midpoint first: between key points the angle changes by less than π
            tm = 0.5 * (prev_t + t)
            mx = cx + tm * (bx + tm * ax)
            my = cy + tm * (by + tm * ay)
            if abs(mx) + abs(my) > tiny:
                theta = _arg_near(mx, my, theta)
            prev_t = t
            if q == 4:
                break
            qx = cx + t * (bx + t * ax)
            qy = cy + t * (by + t * ay)
            if abs(qx) + abs(qy) <= tiny:
                fold = True  # an in-between edge of zero length
                continue
            theta = _arg_near(qx, qy, theta)
            if kq > 0.0:
                if qx > 0.0:
                    fold = True  # the angle passes through zero: the vertex folds
            else:
                ext_lo = min(ext_lo, theta)
                ext_hi = max(ext_hi, theta)
    theta1 = _arg_near(s1x, s1y, theta)
    lo = min(theta0, theta1)
    hi = max(theta0, theta1)
    over = max(0.0, ext_hi - hi) + max(0.0, lo - ext_lo)
    x = (hi - lo) + p[M_B] * over
    if p[E_B] == 2.0:
        w = p[K_B] * x * x
    else:
        w = p[K_B] * _power(x, p[E_B])
    if fold:
        w += p[P_B]
    return w


@njit(cache=True, nogil=True, inline="always")
def _wrap(a):
    """An angle difference in (-2π, 2π) brought to (-π, π]."""
    if a > math.pi:
        return a - _TWO_PI
    if a <= -math.pi:
        return a + _TWO_PI
    return a


@njit(cache=True, nogil=True, inline="always")
def _argmin3(v0, v1, v2):
    """The least of three values and which it was (the first on ties)."""
    if v1 < v0:
        return (v1, 1) if v1 <= v2 else (v2, 2)
    return (v0, 0) if v0 <= v2 else (v2, 2)


@njit(cache=True, nogil=True, inline="always")
def _passes_zero(lo, hi):
    """Whether a multiple of 2π lies strictly between lo and hi."""
    return (math.floor(lo / _TWO_PI) + 1.0) * _TWO_PI < hi


@njit(cache=True, nogil=True, inline="always")
def _bend_value(theta0, theta1, over, fold, kb, mb, eb, pb):
    # the constants come as scalars, not as the array p: the loops that call this then see
    # them as invariant and branch once on eb == 2, instead of computing a pow per entry
    x = abs(theta1 - theta0) + mb * over
    if eb == 2.0:
        w = kb * x * x
    else:
        w = kb * _power(x, eb)
    if fold or _passes_zero(min(theta0, theta1), max(theta0, theta1)):
        w += pb
    return w


@njit(cache=True, nogil=True, inline="always")
def _sweep(ux, uy, vx, vy):
    """Signed angle swept from u to v (the short way)."""
    return math.atan2(ux * vy - uy * vx, ux * vx + uy * vy)


@njit(cache=True, nogil=True)
def _bend_full(b0x, b0y, f0x, f0y, b1x, b1y, f1x, f1y, theta0, dphib, dphif, kb, mb, eb, pb):
    """The (diag, diag) bend from edge angles: θ(t) = arg B(t) − arg F(t), so
    θ1 = θ0 + Δφ_B − Δφ_F. Only when both sweep the same way can θ(t) overshoot."""
    theta1 = theta0 + dphib - dphif
    fold = False
    # an edge that reverses passes through zero length on the way
    if dphib == math.pi or dphif == math.pi:
        fold = True
    over = 0.0
    if dphib * dphif > 0.0:
        q0x = f0x * b0x + f0y * b0y
        q0y = f0x * b0y - f0y * b0x
        q1x = 0.5 * ((f1x * b0x + f1y * b0y) + (f0x * b1x + f0y * b1y))
        q1y = 0.5 * ((f1x * b0y - f1y * b0x) + (f0x * b1y - f0y * b1x))
        q2x = f1x * b1x + f1y * b1y
        q2y = f1x * b1y - f1y * b1x
        cx, cy = q0x, q0y
        bx, by = 2.0 * (q1x - q0x), 2.0 * (q1y - q0y)
        ax, ay = q0x - 2.0 * q1x + q2x, q0y - 2.0 * q1y + q2y
        # θ(t) is extremal where g(t) = Q×Q' = ga t² + gb t + gc vanishes; when g's three
        # Bernstein coefficients on [0, 1] share a sign it has no root there (the convex
        # hull property) and θ is monotone: no roots to solve for, the common case
        ga = -(ax * by - ay * bx)
        gb = 2.0 * (cx * ay - cy * ax)
        gc = cx * by - cy * bx
        h1 = gc + 0.5 * gb
        h2 = ga + gb + gc
        if (gc > 0.0 and h1 > 0.0 and h2 > 0.0) or (gc < 0.0 and h1 < 0.0 and h2 < 0.0):
            return _bend_value(theta0, theta1, 0.0, fold, kb, mb, eb, pb)
        e1, e2 = _roots01(ga, gb, gc)
        if e1 <= 1.0 or e2 <= 1.0:
            lo = min(theta0, theta1)
            hi = max(theta0, theta1)
            ext_lo = lo
            ext_hi = hi
            prev = theta0
            t_first = min(e1, e2)
            t_second = max(e1, e2)
            for t in (t_first, t_second):
                if t > 1.0:
                    continue
                # θ(t) − θ0 = sweep(B0 → B(t)) − sweep(F0 → F(t)): both sweeps turn the same
                # way by less than π, so the difference is the angle from Q(0) to Q(t)
                qtx = cx + t * (bx + t * ax)
                qty = cy + t * (by + t * ay)
                th = theta0 + _sweep(cx, cy, qtx, qty)
                if _passes_zero(min(prev, th), max(prev, th)):
                    fold = True
                prev = th
                ext_lo = min(ext_lo, th)
                ext_hi = max(ext_hi, th)
            if _passes_zero(min(prev, theta1), max(prev, theta1)):
                fold = True
            over = (ext_hi - hi) + (lo - ext_lo)
            x = (hi - lo) + mb * over
            w = kb * x * x if eb == 2.0 else kb * _power(x, eb)
            return w + (pb if fold else 0.0)
    return _bend_value(theta0, theta1, 0.0, fold, kb, mb, eb, pb)


@njit(cache=True, nogil=True)
def _edge_directions(x, y):
    """Per vertex of a closed polygon: the direction of its backward and of its forward
    edge, and whether the forward edge has zero length."""
    k = x.shape[0]
    back = np.empty(k)
    fwd = np.empty(k)
    zero = np.zeros(k, dtype=np.bool_)
    for i in range(k):
        nx = (i + 1) % k
        dx = x[nx] - x[i]
        dy = y[nx] - y[i]
        fwd[i] = math.atan2(dy, dx)
        zero[i] = dx == 0.0 and dy == 0.0
    for i in range(k):
        back[i] = _wrap(fwd[(i - 1) % k] + math.pi)
    return back, fwd, zero


@njit(
    "int64(float64[::1], float64[::1], float64[::1], float64[::1], boolean, float64[::1], float64[:, :, ::1])",
    cache=True,
    nogil=True,
)
def bend_tables(ax, ay, bx, by, closed, p, out):
    """Fill ``out[k, i, j]`` with the bending work of vertex pair (i, j) for the direction
    pair of table k (see ``COMBO``): 0 (diag, diag), 1 (diag, A alone), 2 (diag, B alone),
    3 (A alone, diag), 4 (B alone, diag). A direction that does not advance a shape gives
    it a zero edge. Entries whose edges an open contour lacks are never used; left zero.

    Fast form of :func:`bend_tables_general`: with θ(t) = arg B(t) − arg F(t) every angle
    comes from the m + n edge directions, computed once; a zero edge makes its blended
    edge keep the partner's direction, so tables 1–4 are monotone. Pairs next to an input
    edge of zero length go through the general :func:`bend_work`.
    """
    m = ax.shape[0]
    n = bx.shape[0]
    if out.shape[0] != 5 or out.shape[1] != m or out.shape[2] != n:
        return BAD_INPUT
    kb, mb, eb, pb_ = p[K_B], p[M_B], p[E_B], p[P_B]
    # direction of each vertex's backward and forward edge, and whether it has length
    pba, pfa, za = _edge_directions(ax, ay)
    pbb, pfb, zb = _edge_directions(bx, by)
    for i in range(m):
        pa = closed or i > 0
        na = closed or i < m - 1
        ip = (i - 1) % m
        inx = (i + 1) % m
        abx = ax[ip] - ax[i]
        aby = ay[ip] - ay[i]
        afx = ax[inx] - ax[i]
        afy = ay[inx] - ay[i]
        degenerate_a = (pa and za[ip]) or (na and za[i])
        int_a = _wrap(pba[i] - pfa[i])
        for j in range(n):
            pb = closed or j > 0
            nb = closed or j < n - 1
            jp = (j - 1) % n
            jn = (j + 1) % n
            if degenerate_a or (pb and zb[jp]) or (nb and zb[j]):
                bbx = bx[jp] - bx[j]
                bby = by[jp] - by[j]
                bfx = bx[jn] - bx[j]
                bfy = by[jn] - by[j]
                out[0, i, j] = bend_work(abx, aby, afx, afy, bbx, bby, bfx, bfy, p) if pa and na and pb and nb else 0.0
                out[1, i, j] = bend_work(abx, aby, afx, afy, bbx, bby, 0.0, 0.0, p) if pa and na and pb else 0.0
                out[2, i, j] = bend_work(abx, aby, 0.0, 0.0, bbx, bby, bfx, bfy, p) if pa and pb and nb else 0.0
                out[3, i, j] = bend_work(abx, aby, afx, afy, 0.0, 0.0, bfx, bfy, p) if pa and na and nb else 0.0
                out[4, i, j] = bend_work(0.0, 0.0, afx, afy, bbx, bby, bfx, bfy, p) if na and pb and nb else 0.0
                continue
            dphib = _wrap(pbb[j] - pba[i])
            dphif = _wrap(pfb[j] - pfa[i])
            if pa and na and pb and nb:
                out[0, i, j] = _bend_full(
                    abx, aby, afx, afy, bx[jp] - bx[j], by[jp] - by[j], bx[jn] - bx[j], by[jn] - by[j],
                    int_a, dphib, dphif, kb, mb, eb, pb_,
                )  # fmt: skip
            else:
                out[0, i, j] = 0.0
            # (diag, A alone): F(t) keeps A's forward direction, B(t) sweeps
            out[1, i, j] = _bend_value(int_a, int_a + dphib, 0.0, dphib == math.pi, kb, mb, eb, pb_) if pa and na and pb else 0.0
            # (diag, B alone): F(t) has B's forward direction throughout
            t0 = _wrap(pba[i] - pfb[j])
            out[2, i, j] = _bend_value(t0, t0 + dphib, 0.0, dphib == math.pi, kb, mb, eb, pb_) if pa and pb and nb else 0.0
            # (A alone, diag): B(t) keeps A's backward direction, F(t) sweeps
            out[3, i, j] = _bend_value(int_a, int_a - dphif, 0.0, dphif == math.pi, kb, mb, eb, pb_) if pa and na and nb else 0.0
            # (B alone, diag): B(t) has B's backward direction throughout
            t0 = _wrap(pbb[j] - pfa[i])
            out[4, i, j] = _bend_value(t0, t0 - dphif, 0.0, dphif == math.pi, kb, mb, eb, pb_) if na and pb and nb else 0.0
    return OK


@njit(cache=True, nogil=True)  # the tests' reference: compiled on first use, not at import
def bend_tables_general(ax, ay, bx, by, closed, p, out):
    """Reference for :func:`bend_tables`: every entry from the general :func:`bend_work`.

    Fill ``out[k, i, j]`` with the bending work of vertex pair (i, j) for the direction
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
    ks = p[K_S]
    cs = p[C_S]
    quadratic = p[E_S] == 2.0
    # stretching work of a collapse, per edge: the same for every start
    coll_a = np.empty(m)
    for i in range(m):
        coll_a[i] = stretch_work(la[i], 0.0, p)
    coll_b = np.empty(n)
    for j in range(n):
        coll_b[j] = stretch_work(0.0, lb[j], p)
    width = cost.shape[1]
    d2prev = np.empty(width)
    d2cur = np.empty(width)
    for r in range(rows):
        i = r if r < m else r - m
        pi = i - 1 if i > 0 else m - 1
        c_lo = max(lo[r], c0)
        c_hi = hi[r]
        if r > 0:
            p_lo = max(lo[r - 1], c0)
            p_hi = hi[r - 1]
        else:
            p_lo = 1
            p_hi = 0
        axi = ax[i]
        ayi = ay[i]
        for c in range(c_lo, c_hi + 1):
            j = c
            while j >= n:
                j -= n
            pj = j - 1 if j > 0 else n - 1
            dx = axi - bx[j]
            dy = ayi - by[j]
            d2 = dx * dx + dy * dy
            d2cur[c] = d2
            if r == 0 and c == c0:
                cost[r, c, 0] = inf
                cost[r, c, 1] = inf
                cost[r, c, 2] = inf
                continue
            start_diag = r - 1 == 0 and c - 1 == c0
            start_a = r - 1 == 0 and c == c0
            start_b = r == 0 and c - 1 == c0
            # -- diagonal from (r-1, c-1): edge pi of A matches edge pj of B
            best = inf
            arg = 0
            if r > 0 and p_lo <= c - 1 <= p_hi:
                l0 = la[pi]
                l1 = lb[pj]
                if quadratic:
                    dl = l1 - l0
                    den = (1.0 - cs) * min(l0, l1) + cs * max(l0, l1)
                    step = ks * dl * dl / den if den > 0.0 else 0.0
                else:
                    step = stretch_work(l0, l1, p)
                if kd != 0.0:
                    step += kd * 0.25 * (l0 + l1) * (d2 + d2prev[c - 1])
                if start_diag:
                    if not (closed and first >= 0 and first != 0):
                        best = 0.0
                        arg = 3
                else:
                    v0 = cost[r - 1, c - 1, 0] + bend[0, pi, pj]
                    v1 = cost[r - 1, c - 1, 1] + bend[3, pi, pj]
                    v2 = cost[r - 1, c - 1, 2] + bend[4, pi, pj]
                    best, arg = _argmin3(v0, v1, v2)
                best += step
            cost[r, c, 0] = best
            back[r, c, 0] = arg
            # -- A alone from (r-1, c): edge pi of A collapses onto vertex j of B
            best = inf
            arg = 0
            if r > 0 and p_lo <= c <= p_hi:
                l0 = la[pi]
                step = coll_a[pi]
                if kd != 0.0:
                    step += kd * 0.25 * l0 * (d2 + d2prev[c])
                if start_a:
                    if not (closed and first >= 0 and first != 1):
                        best = 0.0
                        arg = 3
                else:
                    v0 = cost[r - 1, c, 0] + bend[1, pi, j]
                    v1 = cost[r - 1, c, 1]
                    v2 = cost[r - 1, c, 2]
                    best, arg = _argmin3(v0, v1, v2)
                best += step
            cost[r, c, 1] = best
            back[r, c, 1] = arg
            # -- B alone from (r, c-1): edge pj of B collapses onto vertex i of A
            best = inf
            arg = 0
            if c - 1 >= c_lo:
                l1 = lb[pj]
                step = coll_b[pj]
                if kd != 0.0:
                    step += kd * 0.25 * l1 * (d2 + d2cur[c - 1])
                if start_b:
                    if not (closed and first >= 0 and first != 2):
                        best = 0.0
                        arg = 3
                else:
                    v0 = cost[r, c - 1, 0] + bend[2, i, pj]
                    v1 = cost[r, c - 1, 1]
                    v2 = cost[r, c - 1, 2]
                    best, arg = _argmin3(v0, v1, v2)
                best += step
            cost[r, c, 2] = best
            back[r, c, 2] = arg
        d2prev, d2cur = d2cur, d2prev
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


@njit(
    "int64(float64[::1], float64[::1], float64[::1], float64[::1], float64[::1], float64[::1],"
    " float64[:, :, ::1], float64[::1], float64[:, :, ::1], uint8[:, :, ::1], int64[:, ::1],"
    " float64[::1], int64[:, ::1], int64[:, ::1])",
    cache=True,
    nogil=True,
)
def start_estimates(ax, ay, bx, by, la, lb, bend, p, cost, back, path, est, blo, bhi):
    """Maes' divide and conquer over the start columns of a closed search.

    The path from start column 0 is found over the whole doubled grid; the path from
    start c lies between those of its neighbours (optimal paths do not cross), so start
    ``mid`` of an interval is searched only inside the band their paths bound. Fills
    ``est[c]`` with each start's work (closing bend left out) and ``blo[c]``, ``bhi[c]``
    with its path's column range per row, for c in 0..n (n repeats 0 shifted by n).
    """
    m = ax.shape[0]
    n = bx.shape[0]
    rows = m + 1
    result = np.empty(2)
    lo = np.empty(rows, dtype=np.int64)
    hi = np.empty(rows, dtype=np.int64)
    for r in range(rows):
        lo[r] = 0
        hi[r] = n
    status = lattice_path(ax, ay, bx, by, la, lb, bend, p, True, 0, rows, n + 1, lo, hi, -1, cost, back, path, result)
    if status != OK:
        return status
    est[0] = result[0]
    k = int(result[1])
    for r in range(rows):
        blo[0, r] = 2 * n + 1
        bhi[0, r] = -1
    for q in range(k):
        r = path[q, 0]
        c = path[q, 1]
        blo[0, r] = min(blo[0, r], c)
        bhi[0, r] = max(bhi[0, r], c)
    for r in range(rows):
        blo[n, r] = blo[0, r] + n
        bhi[n, r] = bhi[0, r] + n
    stack = np.empty((2 * n + 4, 2), dtype=np.int64)
    top = 0
    stack[0, 0] = 0
    stack[0, 1] = n
    top = 1
    while top > 0:
        top -= 1
        jl = stack[top, 0]
        jh = stack[top, 1]
        if jh - jl <= 1:
            continue
        mid = (jl + jh) // 2
        for r in range(rows):
            lo[r] = blo[jl, r]
            hi[r] = bhi[jh, r]
        status = lattice_path(ax, ay, bx, by, la, lb, bend, p, True, mid, rows, n + 1, lo, hi, -1, cost, back, path, result)
        if status != OK:
            return status
        est[mid] = result[0]
        k = int(result[1])
        for r in range(rows):
            blo[mid, r] = 2 * n + 1
            bhi[mid, r] = -1
        for q in range(k):
            r = path[q, 0]
            c = path[q, 1]
            blo[mid, r] = min(blo[mid, r], c)
            bhi[mid, r] = max(bhi[mid, r], c)
        stack[top, 0] = jl
        stack[top, 1] = mid
        stack[top + 1, 0] = mid
        stack[top + 1, 1] = jh
        top += 2
    return OK
