"""numba kernels of the least-work correspondence (Sederberg & Greenwood 1992).

Private: arrays and scalars in and out, status codes instead of exceptions; the wrappers in
:mod:`.work` and :mod:`.cyclic` validate and raise. numba does not check bounds: the wrappers
check every size the loops rely on. ``bend_tables`` checks its few sizes again itself;
``lattice_path`` leaves its many to its wrapper (``cyclic.Lattice``: in the kernel they cost
half a second of every first compile) and checks only what the data can get wrong (a band
that goes backwards, a broken back-pointer). Every kernel on the morph path has an
explicit signature and ``cache=True``, so compilation happens once per machine (see README,
"numba cache"); ``bend_general``, needed only next to zero-length edges, for work
exponents other than 2 and as the tests' reference, compiles on first use. Code kept out
of the kernels on purpose, because every line here costs compile time on a user's first
morph: per-vertex edge tables and the ends of open contours are numpy work in the
wrappers.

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

Speed notes: the lattice loop indexes its buffers instead of taking per-row views (a view
costs two atomic reference counts, most of a row's time in the narrow bands of the start
search), and carries along a row what the next node reads again (the previous row's values
left of it, the distance of the node to its left); minima are taken with selects
(``_pick3``), since the branches mispredict. The bend tables' one transcendental, the
angle at an extremum, uses its own arctangent (``_atan2``): the C library's took a quarter
of the tables' time.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# parameter vector layout (see work.WorkParams.vector)
K_S, C_S, E_S, K_B, E_B, M_B, P_B, K_D = range(8)

# which table holds the bending work of (incoming, outgoing) directions; -1: always zero
COMBO = np.array([[0, 1, 2], [3, -1, -1], [4, -1, -1]], dtype=np.int64)
# the edges each bending table sees: A's backward, A's forward, B's backward, B's forward
# (a direction that does not advance a shape gives it a zero edge instead)
EDGES = np.array([[1, 1, 1, 1], [1, 1, 1, 0], [1, 0, 1, 1], [1, 1, 0, 1], [0, 1, 1, 1]], dtype=np.bool_)

OK = 0
NO_PATH = 1
BAD_INPUT = 2

_TWO_PI = 2.0 * math.pi


@njit(cache=True, nogil=True, inline="never")
def _power(x, e):
    """x ** e, kept out of line on purpose: inlined, LLVM computes the pow speculatively
    even where the exponent is 2 and x * x is taken (20 ns an entry in the bend tables)."""
    return x**e


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
def _arg_near(qx, qy, ref):
    """The polar angle of (qx, qy) on the branch nearest to ``ref``."""
    a = math.atan2(qy, qx)
    return a + round((ref - a) / _TWO_PI) * _TWO_PI


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
def _wrap(a):
    """An angle difference in (-2π, 2π) brought to (-π, π] (arithmetic: no branch)."""
    return a - _TWO_PI * (a > math.pi) + _TWO_PI * (a <= -math.pi)


@njit(cache=True, nogil=True)
def _pick3(v0, v1, v2):
    """The least of three values and which it was (the first on ties), written as selects
    so that the compiled loop does not branch on the data (mispredicted half the time)."""
    later = v2 < v1
    m12 = v2 if later else v1
    g12 = 2 if later else 1
    take = m12 < v0
    return (m12 if take else v0), (g12 if take else 0)


@njit(cache=True, nogil=True)
def _crosses(a, b):
    """Whether a multiple of 2π lies strictly between two angles within 3π of zero."""
    lo = min(a, b)
    hi = max(a, b)
    return ((lo < 0.0) & (hi > 0.0)) | ((lo < _TWO_PI) & (hi > _TWO_PI)) | ((lo < -_TWO_PI) & (hi > -_TWO_PI))


@njit(cache=True, nogil=True)
def _square_bend(dtheta, fold, kb, pb):
    """k_b·Δθ², plus p_b when the vertex folds: the bend work for e_b = 2."""
    return kb * dtheta * dtheta + (pb if fold else 0.0)


@njit(cache=True, nogil=True, error_model="numpy")
def _square_stretch(l0, l1, ks, cs):
    """:func:`stretch_work` for e_s = 2, with no branch that could reach a power: inside
    a loop the compiler vectorises, a power on a branch not taken is computed anyway, for
    every entry."""
    lo = min(l0, l1)
    hi = max(l0, l1)
    den = (1.0 - cs) * lo + cs * hi
    d = l1 - l0
    return ks * (d * d) / den if den > 0.0 else 0.0  # as stretch_work rounds it


# atan(z) / z as a polynomial in w = z² on [0, tan²(π/8)]: interpolation at the Chebyshev
# nodes of degree 10, fitted in long double; within 1 ulp of the true arctangent there
_ATAN_COEFFS = (
    1.0,
    -0.33333333333328435,
    0.19999999998854917,
    -0.1428571418096795,
    0.11111106180300058,
    -0.09090773074263561,
    0.07689953519624158,
    -0.0664023432943869,
    0.05688352075947686,
    -0.043480620901657205,
    0.021135509201543855,
)
_TAN_PI_8 = math.sqrt(2.0) - 1.0


@njit(cache=True, nogil=True)
def _atan2(y, x):
    """``math.atan2`` for finite arguments, within 4 ulp (tests/test_correspond.py), and
    free of the C library's call (three times faster here): the arctangent of the smaller
    of |x|, |y| over the larger, reduced once by π/4, then put in its octant. Zeros and
    signed zeros come out as ``math.atan2`` gives them."""
    ax = abs(x)
    ay = abs(y)
    big = max(ax, ay)
    small = min(ax, ay)
    mid = small > _TAN_PI_8 * big
    den = small + big if mid else big
    z = (small - big if mid else small) / (den if den > 0.0 else 1.0)
    w = z * z
    c = _ATAN_COEFFS
    poly = c[8] + w * (c[9] + w * c[10])  # Horner, from the top
    poly = c[4] + w * (c[5] + w * (c[6] + w * (c[7] + w * poly)))
    poly = c[0] + w * (c[1] + w * (c[2] + w * (c[3] + w * poly)))
    a = z * poly + (0.25 * math.pi if mid else 0.0)
    a = 0.5 * math.pi - a if ay > ax else a
    a = math.pi - a if math.copysign(1.0, x) < 0.0 else a
    return math.copysign(a, y)


@njit(cache=True, nogil=True, error_model="numpy")
def _bernstein_roots(g0, g1, g2):
    """The roots strictly inside (0, 1) of g0·(1 − t)² + 2·g1·t(1 − t) + g2·t², 2.0 where
    there is none. In power form a·t² − 2h·t + g0 with a = g0 − 2g1 + g2, h = g0 − g1, whose
    discriminant is 4·(g1² − g0·g2); the stable pair of quotients also gives the root of
    the linear case (a ≈ 0) as g0 / 2h. Branch-free, for the vector loop of the bend
    tables (a division by zero gives an infinity or a NaN, which no test lets through)."""
    eps = 1e-12
    a = g0 - 2.0 * g1 + g2
    h = g0 - g1
    disc = g1 * g1 - g0 * g2
    q = h + math.copysign(math.sqrt(max(disc, 0.0)), h)
    real = (disc >= 0.0) & (q != 0.0)
    t2 = g0 / q
    t1 = q / a
    # (two-argument max: numba compiles one overload per max signature)
    quadratic = abs(a) > eps * max(abs(g0), max(abs(g1), abs(g2)))
    r2 = t2 if real & (t2 > eps) & (t2 < 1.0 - eps) else 2.0
    r1 = t1 if real & quadratic & (t1 != t2) & (t1 > eps) & (t1 < 1.0 - eps) else 2.0
    return r1, r2


@njit(cache=True, nogil=True)
def _turn_at(t, b0x, b0y, f0x, f0y, b1x, b1y, f1x, f1y, q0x, q0y):
    """θ(t) − θ(0): the angle from Q(0) = (q0x, q0y) to Q(t) of the blended edges."""
    bx_ = b0x + t * (b1x - b0x)
    by_ = b0y + t * (b1y - b0y)
    fx_ = f0x + t * (f1x - f0x)
    fy_ = f0y + t * (f1y - f0y)
    qx = fx_ * bx_ + fy_ * by_
    qy = fx_ * by_ - fy_ * bx_
    return _atan2(q0x * qy - q0y * qx, q0x * qx + q0y * qy)


@njit(
    "int64(float64[:, ::1], float64[:, ::1], float64[::1], int64, int64, float64[:, :, ::1], int64[::1],"
    " float64[:, ::1])",
    cache=True,
    nogil=True,
)
def bend_tables(ea, eb_, p, i0, i1, out, hard, row):
    """Fill rows ``i0 <= i < i1`` of the bending tables of a closed pair: ``out[i, j + 1, k]``
    is the bending work of vertex pair (i, j) for the direction pair of table k (see
    ``COMBO``): 0 (diag, diag), 1 (diag, A alone), 2 (diag, B alone), 3 (A alone, diag),
    4 (B alone, diag). A direction that does not advance a shape gives it a zero edge.
    Table 5 is not bending but the stretching work of matching A's forward edge at i with
    B's at j (a diagonal step), which the lattice search would otherwise recompute, a
    division a node, for every start. Column 0 repeats column n, so that ``out[i, j]`` is
    pair (i, j - 1 mod n) and the search reads both neighbours of a column without
    wrapping; the six numbers of a pair sit side by side, as the search reads them. Rows
    may be filled by several threads, each with its own scratch ``hard`` (n) and ``row``
    (10, n).

    ``ea``, ``eb_`` describe each polygon's vertices (see ``work.edge_table``): the
    directions of the backward and forward edges, those edges as vectors, their squared
    lengths and the forward edge's length. With θ(t) = arg B(t) − arg F(t) every angle
    comes from these edge directions; a zero edge makes its blended edge keep the
    partner's direction, so tables 1–4 are monotone, and so is table 0 unless both edges
    turn the same way and θ(t) has an extremum inside the blend: those entries are
    finished one by one. Pairs next to an input edge of zero length, and the ends of open
    contours, are the wrapper's to patch. The exponents are taken as 2 (e_b = e_s = 2, the
    defaults): the wrapper takes tables for other exponents from :func:`bend_general`.

    A row is filled in passes that the compiler turns into vector code (four pairs at a
    time): the six numbers of each pair, then the two edge sweeps, whether its table 0
    entry needs finishing and that entry's extremum polynomial, into ``row[4:10]`` (one
    pass writing all twelve does not vectorise: too many arrays to prove apart); then the
    entries to finish and what finishing reads are gathered to the front of the scratch
    rows, and finished.
    """
    m = ea.shape[1]
    n = eb_.shape[1]
    if (
        ea.shape[0] != 9 or eb_.shape[0] != 9 or out.shape[0] != m or out.shape[1] != n + 1 or out.shape[2] != 6
        or i0 < 0 or i1 > m or p.shape[0] != 8 or hard.shape[0] < n or row.shape[0] != 10 or row.shape[1] < n
    ):  # fmt: skip
        return BAD_INPUT
    kb, mb, pb_ = p[K_B], p[M_B], p[P_B]
    ks, cs = p[K_S], p[C_S]
    pbb, pfb = eb_[0], eb_[1]
    vb = eb_[2:6]
    nb1, nf1, lfb = eb_[6], eb_[7], eb_[8]
    for i in range(i0, i1):
        b0x, b0y, f0x, f0y = ea[2, i], ea[3, i], ea[4, i], ea[5, i]
        nb0 = ea[6, i]
        nf0 = ea[7, i]
        pba_i = ea[0, i]
        pfa_i = ea[1, i]
        lfa = ea[8, i]
        ia = _wrap(pba_i - pfa_i)
        for j in range(n):
            dphib = _wrap(pbb[j] - pba_i)
            dphif = _wrap(pfb[j] - pfa_i)
            rb = dphib == math.pi
            rf = dphif == math.pi
            # (diag, diag): both edges sweep
            t1 = ia + dphib - dphif
            out[i, j + 1, 0] = _square_bend(t1 - ia, _crosses(ia, t1) | rb | rf, kb, pb_)
            # (diag, A alone): F(t) keeps A's forward direction, B(t) sweeps
            out[i, j + 1, 1] = _square_bend(dphib, _crosses(ia, ia + dphib) | rb, kb, pb_)
            # (diag, B alone): F(t) has B's forward direction throughout
            t0 = _wrap(pba_i - pfb[j])
            out[i, j + 1, 2] = _square_bend(dphib, _crosses(t0, t0 + dphib) | rb, kb, pb_)
            # (A alone, diag): B(t) keeps A's backward direction, F(t) sweeps
            out[i, j + 1, 3] = _square_bend(dphif, _crosses(ia, ia - dphif) | rf, kb, pb_)
            # (B alone, diag): B(t) has B's backward direction throughout
            t0 = _wrap(pbb[j] - pfa_i)
            out[i, j + 1, 4] = _square_bend(dphif, _crosses(t0, t0 - dphif) | rf, kb, pb_)
            # not bending: the stretching work of matching A's forward edge with B's
            out[i, j + 1, 5] = _square_stretch(lfa, lfb[j], ks, cs)
        for j in range(n):
            # θ(t) is extremal where g(t) = (B0×B1)|F(t)|² − (F0×F1)|B(t)|² vanishes; when
            # g's Bernstein coefficients on [0, 1] share a sign it has no root there (the
            # convex hull property) and θ is monotone, the common case
            cb = b0x * vb[1, j] - b0y * vb[0, j]
            cf = f0x * vb[3, j] - f0y * vb[2, j]
            g0 = cb * nf0 - cf * nb0
            g1 = cb * (f0x * vb[2, j] + f0y * vb[3, j]) - cf * (b0x * vb[0, j] + b0y * vb[1, j])
            g2 = cb * nf1[j] - cf * nb1[j]
            monotone = ((g0 > 0.0) & (g1 > 0.0) & (g2 > 0.0)) | ((g0 < 0.0) & (g1 < 0.0) & (g2 < 0.0))
            dphib = _wrap(pbb[j] - pba_i)
            dphif = _wrap(pfb[j] - pfa_i)
            row[4, j] = dphib
            row[5, j] = dphif
            row[6, j] = (dphib * dphif > 0.0) & ~monotone
            row[7, j] = g0
            row[8, j] = g1
            row[9, j] = g2
        # the entries to finish, and what finishing reads, gathered to the front of the
        # scratch rows: written always, counted when needed
        nh = 0
        for j in range(n):
            hard[nh] = j
            row[0, nh] = vb[0, j]
            row[1, nh] = vb[1, j]
            row[2, nh] = vb[2, j]
            row[3, nh] = vb[3, j]
            row[4, nh] = row[4, j]
            row[5, nh] = row[5, j]
            row[7, nh] = row[7, j]
            row[8, nh] = row[8, j]
            row[9, nh] = row[9, j]
            nh += row[6, j] != 0.0
        # the (diag, diag) entries where both edges turn the same way and θ(t) may have an
        # extremum inside the blend: the roots of g in (0, 1). θ(t) − θ0 is the angle from
        # Q(0) to Q(t) (both edge sweeps turn the same way by less than π). Branch-free and
        # written out here, not called, so that it too becomes vector code: an absent root
        # is evaluated at t = 0 and then stands in as the angle before it, which changes
        # neither the range nor the folds.
        q0x = f0x * b0x + f0y * b0y
        q0y = f0x * b0y - f0y * b0x
        for h in range(nh):
            b1x, b1y, f1x, f1y = row[0, h], row[1, h], row[2, h], row[3, h]
            dphib = row[4, h]
            dphif = row[5, h]
            theta1 = ia + dphib - dphif
            r1, r2 = _bernstein_roots(row[7, h], row[8, h], row[9, h])
            ta = min(r1, r2)
            tb = max(r1, r2)
            tha = ia + _turn_at(ta if ta <= 1.0 else 0.0, b0x, b0y, f0x, f0y, b1x, b1y, f1x, f1y, q0x, q0y)
            thb = ia + _turn_at(tb if tb <= 1.0 else 0.0, b0x, b0y, f0x, f0y, b1x, b1y, f1x, f1y, q0x, q0y)
            tha = tha if ta <= 1.0 else ia
            thb = thb if tb <= 1.0 else tha
            fold = (dphib == math.pi) | (dphif == math.pi)  # an edge reverses
            fold = fold | _crosses(ia, tha) | _crosses(tha, thb) | _crosses(thb, theta1)
            lo = min(ia, theta1)
            hi = max(ia, theta1)
            over = (max(hi, max(tha, thb)) - hi) + (lo - min(lo, min(tha, thb)))
            row[6, h] = _square_bend((hi - lo) + mb * over, fold, kb, pb_)
        for h in range(nh):
            out[i, hard[h] + 1, 0] = row[6, h]
        for k in range(6):
            out[i, 0, k] = out[i, n, k]
    return OK


@njit(cache=True, nogil=True)
def _edges_at(x, y, i, closed):
    """Whether vertex i has a backward and a forward edge (an open polygon's ends lack
    one), and those edges as vectors."""
    k = x.shape[0]
    ip = i - 1 if i > 0 else k - 1
    inx = i + 1 if i + 1 < k else 0
    return closed or i > 0, closed or i < k - 1, x[ip] - x[i], y[ip] - y[i], x[inx] - x[i], y[inx] - y[i]


@njit(cache=True, nogil=True)  # rare inputs and the tests' reference: compiled on first use
def bend_general(ax, ay, bx, by, closed, p, rows, cols, out):
    """Every entry of the rows ``rows[i]`` and of the columns ``cols[j]`` of the tables of
    :func:`bend_tables`, from the general :func:`bend_work` and :func:`stretch_work`: the
    reference the fast tables are tested against, the pairs next to an input edge of zero
    length, which the fast tables leave to it, and the tables for exponents other than 2."""
    m = ax.shape[0]
    n = bx.shape[0]
    if out.shape[0] != m or out.shape[1] != n + 1 or out.shape[2] != 6 or rows.shape[0] != m or cols.shape[0] != n:
        return BAD_INPUT
    for i in range(m):
        pa, na, abx, aby, afx, afy = _edges_at(ax, ay, i, closed)
        for j in range(n):
            if not (rows[i] or cols[j]):
                continue
            pb, nb, bbx, bby, bfx, bfy = _edges_at(bx, by, j, closed)
            for k in range(5):
                u0, u1, u2, u3 = EDGES[k, 0], EDGES[k, 1], EDGES[k, 2], EDGES[k, 3]
                if (u0 and not pa) or (u1 and not na) or (u2 and not pb) or (u3 and not nb):
                    out[i, j + 1, k] = 0.0  # an edge beyond an open contour's end: never used
                    continue
                out[i, j + 1, k] = bend_work(
                    abx if u0 else 0.0, aby if u0 else 0.0, afx if u1 else 0.0, afy if u1 else 0.0,
                    bbx if u2 else 0.0, bby if u2 else 0.0, bfx if u3 else 0.0, bfy if u3 else 0.0, p,
                )  # fmt: skip
            out[i, j + 1, 5] = stretch_work(math.hypot(afx, afy), math.hypot(bfx, bfy), p)
        for k in range(6):
            out[i, 0, k] = out[i, n, k]
    return OK


@njit(
    "int64(float64[::1], float64[::1], float64[::1], float64[::1], float64[::1], float64[::1],"
    " float64[:, :, ::1], float64[::1], boolean, int64, int64, int64, int64, int64, int64, int64, float64,"
    " int64[::1], int64[::1],"
    " float64[:, ::1], float64[:, :, ::1], uint8[:, ::1], int64[:, ::1], float64[::1], int64[:, ::1],"
    " int64[:, ::1], int64[:, ::1], float64[::1])",
    cache=True,
    nogil=True,
)
def lattice_path(
    ax, ay, bx, by, la, lb, bend, p, closed, rows, cols, r0, r1, first, jl0, jh0, prune, lo, hi, colb, cost, back,
    path, est, blo, bhi, queue, result,
):  # fmt: skip
    """Least-work lattice paths: one search, or Maes' divide and conquer over start columns.

    One kernel for both on purpose: the search loop is most of the compiled code, and a
    second kernel calling it would have numba optimise it all over again (a second or more
    of every user's first morph).

    **One search** (``jh0 < 0``): the least-work path from node (0, c0) with ``c0 = jl0`` to
    (rows - 1, c0 + cols - 1). Row r is A vertex ``r mod m``, column c is B vertex
    ``c mod n`` (columns may run up to 2n for closed contours: the doubled grid of the
    cyclic search). Only columns ``lo[r] <= c <= hi[r]`` are used; ``lo`` and ``hi`` must
    not decrease with r (every band built from monotone paths or pins is so). For closed
    contours the first step is forced to direction ``first`` (0, 1, 2), or free with
    ``first = -1`` (the closing bend is then left out: an estimate for the start search);
    the bending work at the start node is added at the end, when the last step is known.
    Writes the path's nodes into ``path`` (k, 2), from the end node back to the start;
    ``result[0]`` is the work and ``result[1]`` the number of nodes. When ``est`` is not
    empty the search is also recorded: ``est[c0]`` its work, ``blo[c0, r]`` and
    ``bhi[c0, r]`` the path's first and last column in each row. A search may be run in
    pieces of rows, ``r0 <= r < r1`` each (0 and ``rows`` for all at once), with the same
    buffers: a piece that stops short of the last row leaves in ``cost`` and in
    ``result[2:4]`` what the next one starts from, so that the rows of the tables can be
    filled while the search runs behind them.

    **Start estimates** (``jh0 >= 0``, closed contours, ``first = -1``): every start
    column ``jl0 < c < jh0``, recorded as above. The path from start c lies between those
    of its neighbours (optimal paths do not cross), so start ``mid`` of an interval is
    searched only inside the band their paths bound; needs ``blo``/``bhi`` of jl0 and jh0.
    Intervals are taken level by level (``queue``, at least (2n + 4, 2), holds those still
    to do), and one whose two ends both estimate more than ``prune`` times the best
    estimate so far is left out: its starts keep the estimate they had (callers set
    ``inf``). ``prune = inf`` searches every start (Maes' algorithm itself). ``lo``, ``hi``
    are scratch. Intervals that do not overlap may be filled by different threads, each
    with its own buffers.

    ``bend`` is in the column-shifted layout of :func:`bend_tables`; ``colb`` (n, 4) is
    scratch. ``cost`` is a work buffer ``(2, W, 4)`` with W at least the last column + 2:
    for the previous and the current row, the work of the best path into each node per
    arriving state (0 diagonal, 1 A alone, 2 B alone) and the squared vertex distance,
    column c in slot c + 1. ``back`` (at least ``(rows, last column + 1)``) packs each
    node's three back-pointers into one byte, two bits per state.
    """
    m = ax.shape[0]
    n = bx.shape[0]
    inf = np.inf
    maes = jh0 >= 0
    record = est.shape[0] > 0
    kd = 0.25 * p[K_D]
    # per B vertex j, side by side (few base pointers keep the loop out of the stack):
    # its position, and the length and collapse work of the edge arriving at it
    for j in range(n):
        colb[j, 0] = bx[j]
        colb[j, 1] = by[j]
        colb[j, 2] = lb[j - 1 if j > 0 else n - 1]
        colb[j, 3] = stretch_work(0.0, colb[j, 2], p)
    # free first steps cost nothing; a closed search may force one direction
    forced = closed and first >= 0
    s_diag = inf if forced and first != 0 else 0.0
    s_a = inf if forced and first != 1 else 0.0
    s_b = inf if forced and first != 2 else 0.0
    head = 0
    tail = 0
    jl = jh = 0
    lowest = inf  # the best estimate so far
    if maes:
        queue[0, 0] = jl0
        queue[0, 1] = jh0
        tail = 1
        lowest = min(est[jl0], est[jh0])
    while True:
        if maes:
            if head == tail:
                break
            jl = queue[head, 0]
            jh = queue[head, 1]
            head += 1
            if jh - jl <= 1 or min(est[jl], est[jh]) > prune * lowest:
                continue
            c0 = (jl + jh) // 2
            for r in range(rows):
                lo[r] = blo[jl, r]
                hi[r] = bhi[jh, r]
        else:
            c0 = jl0
        c_end = c0 + cols - 1
        if lo[0] > c0 or hi[0] < c0 or lo[rows - 1] > c_end or hi[rows - 1] < c_end:
            return NO_PATH
        for r in range(1, rows):
            if lo[r] < lo[r - 1] or hi[r] < hi[r - 1]:
                return BAD_INPUT
        p_lo = 0 if r0 == 0 else int(result[2])  # the previous row's band
        p_hi = -1 if r0 == 0 else int(result[3])
        for r in range(r0, r1):
            i = r if r < m else r - m
            pi = i - 1 if i > 0 else m - 1
            c_lo = max(lo[r], c0)
            c_hi = min(hi[r], c_end)  # a column past the end node never reaches it
            # row buffers by index, not as views: a view costs two atomic reference counts,
            # which in the narrow bands of the start search is most of a row's time
            cb = r & 1
            pb = 1 - cb
            # the previous row holds no path outside [p_lo, p_hi]: read as infinite work
            # (and a finite distance, which the step work multiplies)
            if r > 0:
                for q in range(c_lo, min(p_lo + 1, c_hi + 2)):
                    cost[pb, q, 0] = inf
                    cost[pb, q, 1] = inf
                    cost[pb, q, 2] = inf
                    cost[pb, q, 3] = 0.0
                for q in range(max(p_hi + 2, c_lo), c_hi + 2):
                    cost[pb, q, 0] = inf
                    cost[pb, q, 1] = inf
                    cost[pb, q, 2] = inf
                    cost[pb, q, 3] = 0.0
            la_p = la[pi]
            coll_ap = stretch_work(la_p, 0.0, p)
            axi = ax[i]
            ayi = ay[i]
            # the node left of the band: no path
            h0 = inf
            h1 = inf
            h2 = inf
            j = c_lo - n if c_lo >= n else c_lo  # c_lo mod n (columns run to 2n) without a division
            j = j - n if j >= n else j
            # carried along the row: the previous row's values left of this node (its
            # diagonal predecessor) and the squared distance of the node to the left
            g0w = cost[pb, c_lo, 0]
            g1w = cost[pb, c_lo, 1]
            g2w = cost[pb, c_lo, 2]
            gdw = cost[pb, c_lo, 3]
            ld2 = 0.0
            for c in range(c_lo, c_hi + 1):
                q = c + 1
                dx = axi - colb[j, 0]
                dy = ayi - colb[j, 1]
                d2 = dx * dx + dy * dy
                cost[cb, q, 3] = d2
                l1 = colb[j, 2]
                if r == 0:
                    # only B-alone steps, from the start node
                    w0 = inf
                    w1 = inf
                    if c == c0:
                        w2 = inf
                    else:
                        w2 = (s_b if c == c0 + 1 else h2) + colb[j, 3] + kd * l1 * (d2 + ld2)
                        back[r, c] = (3 if c == c0 + 1 else 2) << 4
                else:
                    u0 = cost[pb, q, 0]
                    u1 = cost[pb, q, 1]
                    u2 = cost[pb, q, 2]
                    ud = cost[pb, q, 3]
                    # diagonal from (r-1, c-1): edge pi of A matches edge j-1 of B
                    step = bend[pi, j, 5] + kd * (la_p + l1) * (d2 + gdw)
                    if r == 1 and c == c0 + 1:
                        w0 = s_diag + step
                        g0 = 3
                    else:
                        v, g0 = _pick3(g0w + bend[pi, j, 0], g1w + bend[pi, j, 3], g2w + bend[pi, j, 4])
                        w0 = v + step
                    # A alone from (r-1, c): edge pi of A collapses onto vertex j of B
                    step = coll_ap + kd * la_p * (d2 + ud)
                    if r == 1 and c == c0:
                        w1 = s_a + step
                        g1 = 3
                    else:
                        v, g1 = _pick3(u0 + bend[pi, j + 1, 1], u1, u2)
                        w1 = v + step
                    # B alone from (r, c-1): edge j-1 of B collapses onto vertex i of A
                    if c > c_lo:
                        v, g2 = _pick3(h0 + bend[i, j, 2], h1, h2)
                        w2 = v + colb[j, 3] + kd * l1 * (d2 + ld2)
                    else:
                        w2 = inf
                        g2 = 0
                    back[r, c] = g0 | (g1 << 2) | (g2 << 4)
                    g0w, g1w, g2w, gdw = u0, u1, u2, ud
                cost[cb, q, 0] = w0
                cost[cb, q, 1] = w1
                cost[cb, q, 2] = w2
                h0, h1, h2 = w0, w1, w2
                ld2 = d2
                j += 1
                if j == n:
                    j = 0
            p_lo = c_lo
            p_hi = c_hi
        if r1 < rows:  # a piece of a search: the next piece starts from here
            result[2] = p_lo
            result[3] = p_hi
            return OK
        # the end node
        best = inf
        sbest = -1
        last = (rows - 1) & 1
        for s in range(3):
            v = cost[last, c_end + 1, s]
            if v == inf:
                continue
            if forced:
                k = COMBO[s, first]
                if k >= 0:
                    v += bend[0, c0 % n + 1, k]
            if v < best:
                best = v
                sbest = s
        if sbest < 0:
            return NO_PATH
        # trace back (within a row the columns come largest first)
        k = 0
        r, c, s = rows - 1, c_end, sbest
        prev_r = -1
        while True:
            if k >= path.shape[0] or r < 0 or c < c0:  # pragma: no cover - a broken back-pointer
                return BAD_INPUT
            path[k, 0] = r
            path[k, 1] = c
            k += 1
            if record:
                if r != prev_r:
                    bhi[c0, r] = c
                    prev_r = r
                blo[c0, r] = c
            if r == 0 and c == c0:
                break
            sp = (back[r, c] >> (2 * s)) & 3
            if s == 0:
                r, c = r - 1, c - 1
            elif s == 1:
                r = r - 1
            else:
                c = c - 1
            s = sp
        result[0] = best
        result[1] = k
        if record:
            est[c0] = best
        if not maes:
            break
        lowest = min(lowest, best)
        if tail + 2 > queue.shape[0]:
            return BAD_INPUT
        queue[tail, 0] = jl
        queue[tail, 1] = c0
        queue[tail + 1, 0] = c0
        queue[tail + 1, 1] = jh
        tail += 2
    return OK
