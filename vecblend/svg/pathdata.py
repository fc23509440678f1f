"""SVG path data (``d``) to cubic Bézier contours.

Follows SVG 2 §9.3 (path data grammar) and SVG 1.1 appendix F.6 (elliptical arc
implementation notes). Every command, absolute and relative, implicit repeats, the compact
number syntax (``1.5.5`` is two numbers, ``1e2-3`` too) and arc flags written together
(``a1 1 0 011 1``). As browsers do, a path with an error is rendered up to the error: the
segments before it are kept and ``error`` says what went wrong.

Lines and quadratics become the exact cubics that trace them; arcs become cubics of at most
a quarter turn each (F.6.5 centre parametrisation, then the ``4/3·tan(θ/4)`` handle length).
This happens in the element's own coordinates, before any transform, so that non-uniform
scales and skews applied later stay exact.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..config import ARC_MAX_SWEEP

__all__ = ["parse_path_data", "PathData", "arc_to_cubics"]

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_WSP = " \t\r\n\f"
_COMMANDS = "MmZzLlHhVvCcSsQqTtAa"
_NARGS = {"M": 2, "L": 2, "H": 1, "V": 1, "C": 6, "S": 4, "Q": 4, "T": 2, "A": 7, "Z": 0}


@dataclass(frozen=True)
class PathData:
    """Parsed path data: a list of ``(segments (k, 4, 2), closed)`` subpaths.

    ``error`` is ``None`` for valid data, else a description of the first error (the
    subpaths hold everything before it).
    """

    subpaths: list[tuple[NDArray[np.float64], bool]]
    error: str | None = None


class _Builder:
    def __init__(self) -> None:
        self.subpaths: list[tuple[NDArray[np.float64], bool]] = []
        self.cur: list[list[float]] = []  # flat rows of 8 floats
        self.start = (0.0, 0.0)
        self.has_move = False

    def flush(self, closed: bool) -> None:
        if self.cur:
            arr = np.array(self.cur, dtype=np.float64).reshape(-1, 4, 2)
            self.subpaths.append((arr, closed))
        self.cur = []

    def cubic(self, x0: float, y0: float, x1: float, y1: float, x2: float, y2: float, x3: float, y3: float) -> None:
        self.cur.append([x0, y0, x1, y1, x2, y2, x3, y3])

    def line(self, x0: float, y0: float, x1: float, y1: float) -> None:
        tx, ty = (x1 - x0) / 3, (y1 - y0) / 3
        self.cur.append([x0, y0, x0 + tx, y0 + ty, x1 - tx, y1 - ty, x1, y1])


def _scan_number(d: str, i: int) -> tuple[float, int] | None:
    m = _NUMBER.match(d, i)
    if m is None:
        return None
    return float(m.group()), m.end()


def _skip(d: str, i: int, comma: bool = True) -> int:
    n = len(d)
    while i < n and d[i] in _WSP:
        i += 1
    if comma and i < n and d[i] == ",":
        i += 1
        while i < n and d[i] in _WSP:
            i += 1
    return i


def parse_path_data(d: str) -> PathData:
    """Parse SVG path data into cubic subpaths.

    >>> pd = parse_path_data("M0 0h10v10z")
    >>> len(pd.subpaths), pd.subpaths[0][0].shape, pd.subpaths[0][1]
    (1, (3, 4, 2), True)
    >>> parse_path_data("M1.5.5l2 2").subpaths[0][0][0, 3].tolist()
    [3.5, 2.5]
    """
    b = _Builder()
    n = len(d)
    i = _skip(d, 0, comma=False)
    cx = cy = 0.0  # current point
    sx = sy = 0.0  # subpath start
    # previous segment's second control point, for S/T reflection
    last_c2: tuple[float, float] | None = None
    last_q: tuple[float, float] | None = None
    cmd = ""
    first = True
    error: str | None = None
    while i < n:
        ch = d[i]
        if ch in _COMMANDS:
            cmd = ch
            i = _skip(d, i + 1, comma=False)
            if first and cmd not in "Mm":
                error = f"path data must start with a moveto, found {cmd!r}"
                break
            first = False
            if cmd in "Zz":
                if b.cur or b.has_move:
                    if (cx, cy) != (sx, sy):
                        b.line(cx, cy, sx, sy)
                    if not b.cur:  # "M x y Z": a zero-length closed subpath (a dot)
                        b.cubic(sx, sy, sx, sy, sx, sy, sx, sy)
                    b.flush(True)
                    b.has_move = False
                cx, cy = sx, sy
                last_c2 = last_q = None
                # a command after Z without M starts a new subpath at the same point
                b.start = (sx, sy)
                continue
        elif cmd == "" or cmd in "Zz":
            error = f"expected a command at position {i}, found {ch!r}"
            break
        # read the arguments of one (possibly implicit) command
        up = cmd.upper()
        rel = cmd.islower()
        args: list[float] = []
        for k in range(_NARGS[up]):
            if up == "A" and k in (3, 4):
                if i < n and d[i] in "01":
                    args.append(float(d[i] == "1"))
                    i = _skip(d, i + 1)
                    continue
                error = f"arc flag must be 0 or 1 at position {i}"
                break
            got = _scan_number(d, i)
            if got is None:
                error = f"expected a number for {cmd!r} at position {i}"
                break
            v, i = got
            if not math.isfinite(v):
                error = f"number out of range at position {i}"
                break
            args.append(v)
            i = _skip(d, i)
        if error is not None:
            break
        ox, oy = (cx, cy) if rel else (0.0, 0.0)
        if up == "M":
            b.flush(False)
            cx, cy = args[0] + ox, args[1] + oy
            sx, sy = cx, cy
            b.has_move = True
            cmd = "l" if rel else "L"  # implicit repeats of a moveto are linetos
            last_c2 = last_q = None
            continue
        if not b.has_move and not b.cur:
            # drawing after Z: a new subpath starts at the old start point
            b.has_move = True
        c2: tuple[float, float] | None = None
        q: tuple[float, float] | None = None
        if up == "L":
            x, y = args[0] + ox, args[1] + oy
            b.line(cx, cy, x, y)
        elif up == "H":
            x, y = args[0] + ox, cy
            b.line(cx, cy, x, y)
        elif up == "V":
            x, y = cx, args[0] + oy
            b.line(cx, cy, x, y)
        elif up == "C":
            x1, y1, x2, y2, x, y = args[0] + ox, args[1] + oy, args[2] + ox, args[3] + oy, args[4] + ox, args[5] + oy
            b.cubic(cx, cy, x1, y1, x2, y2, x, y)
            c2 = (x2, y2)
        elif up == "S":
            x1, y1 = (2 * cx - last_c2[0], 2 * cy - last_c2[1]) if last_c2 else (cx, cy)
            x2, y2, x, y = args[0] + ox, args[1] + oy, args[2] + ox, args[3] + oy
            b.cubic(cx, cy, x1, y1, x2, y2, x, y)
            c2 = (x2, y2)
        elif up in "QT":
            if up == "Q":
                qx, qy, x, y = args[0] + ox, args[1] + oy, args[2] + ox, args[3] + oy
            else:
                qx, qy = (2 * cx - last_q[0], 2 * cy - last_q[1]) if last_q else (cx, cy)
                x, y = args[0] + ox, args[1] + oy
            b.cubic(cx, cy, cx + 2 / 3 * (qx - cx), cy + 2 / 3 * (qy - cy), x + 2 / 3 * (qx - x), y + 2 / 3 * (qy - y), x, y)
            q = (qx, qy)
        else:  # A
            x, y = args[5] + ox, args[6] + oy
            for seg in arc_to_cubics(cx, cy, args[0], args[1], args[2], bool(args[3]), bool(args[4]), x, y):
                b.cur.append(seg)
        last_c2, last_q = c2, q
        cx, cy = x, y
    b.flush(False)
    return PathData(b.subpaths, error)


def arc_to_cubics(
    x1: float, y1: float, rx: float, ry: float, phi_deg: float, large: bool, sweep: bool, x2: float, y2: float
) -> list[list[float]]:
    """Cubic segments (rows of 8 floats) approximating an SVG elliptical arc.

    Out-of-range radii are scaled up as F.6.6 prescribes; a zero radius makes a line;
    identical end points make nothing. Radii so extreme against the chord that the
    construction overflows (or gives no number) make the chord too.
    """
    try:
        out = _arc_to_cubics(x1, y1, rx, ry, phi_deg, large, sweep, x2, y2)
        if all(math.isfinite(v) for row in out for v in row):
            return out
    except (OverflowError, ValueError, ZeroDivisionError):
        pass
    dx, dy = x2 - x1, y2 - y1
    return [[x1, y1, x1 + dx / 3, y1 + dy / 3, x1 + 2 * dx / 3, y1 + 2 * dy / 3, x2, y2]]


def _arc_to_cubics(
    x1: float, y1: float, rx: float, ry: float, phi_deg: float, large: bool, sweep: bool, x2: float, y2: float
) -> list[list[float]]:
    """The construction of :func:`arc_to_cubics` (SVG 1.1 appendix F.6)."""
    if x1 == x2 and y1 == y2:
        return []
    rx, ry = abs(rx), abs(ry)
    if rx == 0 or ry == 0:
        dx, dy = x2 - x1, y2 - y1
        return [[x1, y1, x1 + dx / 3, y1 + dy / 3, x1 + 2 * dx / 3, y1 + 2 * dy / 3, x2, y2]]
    phi = math.radians(phi_deg % 360.0)
    cphi, sphi = math.cos(phi), math.sin(phi)
    # F.6.5.1: the midpoint in the ellipse's frame
    hx, hy = (x1 - x2) / 2, (y1 - y2) / 2
    x1p = cphi * hx + sphi * hy
    y1p = -sphi * hx + cphi * hy
    # F.6.6.2: scale radii up when no ellipse fits
    lam = (x1p / rx) ** 2 + (y1p / ry) ** 2
    if lam > 1:
        s = math.sqrt(lam)
        rx, ry = rx * s, ry * s
    # F.6.5.2: centre in the ellipse's frame
    num = rx * rx * ry * ry - rx * rx * y1p * y1p - ry * ry * x1p * x1p
    den = rx * rx * y1p * y1p + ry * ry * x1p * x1p
    coef = math.sqrt(max(0.0, num / den)) if den > 0 else 0.0
    if large == sweep:
        coef = -coef
    cxp = coef * rx * y1p / ry
    cyp = -coef * ry * x1p / rx
    # F.6.5.3
    cx = cphi * cxp - sphi * cyp + (x1 + x2) / 2
    cy = sphi * cxp + cphi * cyp + (y1 + y2) / 2
    # F.6.5.5–6: start angle and sweep on the unit circle
    ux, uy = (x1p - cxp) / rx, (y1p - cyp) / ry
    vx, vy = (-x1p - cxp) / rx, (-y1p - cyp) / ry
    theta1 = math.atan2(uy, ux)
    dtheta = math.atan2(ux * vy - uy * vx, ux * vx + uy * vy)
    if not sweep and dtheta > 0:
        dtheta -= 2 * math.pi
    elif sweep and dtheta < 0:
        dtheta += 2 * math.pi
    npieces = max(1, math.ceil(abs(dtheta) / ARC_MAX_SWEEP - 1e-9))
    step = dtheta / npieces
    k = 4.0 / 3.0 * math.tan(step / 4)
    out: list[list[float]] = []

    def pt(ex: float, ey: float) -> tuple[float, float]:
        return (cx + rx * cphi * ex - ry * sphi * ey, cy + rx * sphi * ex + ry * cphi * ey)

    t = theta1
    px, py = x1, y1
    for j in range(npieces):
        t2 = t + step
        c1, s1, c2_, s2 = math.cos(t), math.sin(t), math.cos(t2), math.sin(t2)
        a = pt(c1 - k * s1, s1 + k * c1)
        bb = pt(c2_ + k * s2, s2 - k * c2_)
        e = (x2, y2) if j == npieces - 1 else pt(c2_, s2)
        out.append([px, py, a[0], a[1], bb[0], bb[1], e[0], e[1]])
        px, py = e
        t = t2
    return out
