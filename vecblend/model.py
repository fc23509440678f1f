"""The drawing model: what every stage of vecblend reads and writes.

A :class:`Drawing` is an ordered list of painted :class:`Shape` s, in painting order. A shape
is one or more :class:`Contour` s (its subpaths) plus its :class:`Paint`. A contour is a chain
of cubic Bézier segments stored as one ``(k, 4, 2)`` float64 array, with a ``closed`` flag.
Lines and quadratics are held as the exact cubics that trace them; elliptical arcs as cubics
within :data:`vecblend.config.ARC_MAX_SWEEP`.

Geometry is stored in the drawing's user space (the coordinates of the root viewBox): every
transform of the source document has been applied to the control points, which is exact for
cubics. Only strokes and gradients still need the shape's own coordinate system (a stroke
drawn under ``scale(1, 3)`` is thicker vertically), so a shape keeps that ``transform``.

Group opacity and nested-viewport clipping cannot be flattened into a shape's paint; each
shape lists the :class:`Group` s it sits in (outermost first), and renderers composite a
group as one layer, as SVG does.

Everything is immutable: arrays are made read-only, dataclasses are frozen, and
``dataclasses.replace`` makes cheap copies that share arrays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Iterator, Literal, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "IDENTITY",
    "Color",
    "GradientStop",
    "LinearGradient",
    "RadialGradient",
    "Paint",
    "Contour",
    "Group",
    "Shape",
    "Drawing",
]

#: An affine transform ``(a, b, c, d, e, f)`` as in SVG's ``matrix(a b c d e f)``:
#: x' = a·x + c·y + e, y' = b·x + d·y + f.
Affine = tuple[float, float, float, float, float, float]
IDENTITY: Affine = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)


def _frozen_array(a: ArrayLike, shape_tail: tuple[int, ...], name: str) -> NDArray[np.float64]:
    arr = np.array(a, dtype=np.float64)  # always a private copy
    if arr.size == 0:
        arr = arr.reshape((0, *shape_tail))
    if arr.ndim != 1 + len(shape_tail) or arr.shape[1:] != shape_tail:
        raise ValueError(f"{name} must have shape (n, {', '.join(map(str, shape_tail))}), got {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} holds NaN or infinite coordinates")
    arr.flags.writeable = False
    return arr


# --- paint ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Color:
    """A straight (not premultiplied) sRGB colour; components in [0, 1]."""

    r: float
    g: float
    b: float
    a: float = 1.0

    def __post_init__(self) -> None:
        for name in ("r", "g", "b", "a"):
            v = getattr(self, name)
            if not (0.0 <= v <= 1.0):
                raise ValueError(f"Color.{name} must be in [0, 1], got {v!r}")

    def with_alpha(self, a: float) -> Color:
        return Color(self.r, self.g, self.b, a)

    def to_hex(self) -> str:
        """``#rrggbb`` (alpha is not included)."""
        return "#" + "".join(f"{round(c * 255):02x}" for c in (self.r, self.g, self.b))

    def to_rgba8(self) -> tuple[int, int, int, int]:
        return tuple(round(c * 255) for c in (self.r, self.g, self.b, self.a))  # type: ignore[return-value]


BLACK = Color(0.0, 0.0, 0.0)


@dataclass(frozen=True)
class GradientStop:
    offset: float
    color: Color


Spread = Literal["pad", "reflect", "repeat"]
Units = Literal["objectBoundingBox", "userSpaceOnUse"]


@dataclass(frozen=True)
class LinearGradient:
    """A linear gradient, coordinates in ``units`` and then mapped by ``transform``.

    With ``units="userSpaceOnUse"`` the coordinates are in the shape's own coordinate system
    (``Shape.transform``); with ``"objectBoundingBox"`` in its bounding box there.
    """

    x1: float
    y1: float
    x2: float
    y2: float
    stops: tuple[GradientStop, ...]
    units: Units = "objectBoundingBox"
    transform: Affine = IDENTITY
    spread: Spread = "pad"


@dataclass(frozen=True)
class RadialGradient:
    """A radial gradient (the focal circle ``fx, fy, fr`` to the circle ``cx, cy, r``)."""

    cx: float
    cy: float
    r: float
    fx: float
    fy: float
    stops: tuple[GradientStop, ...]
    fr: float = 0.0
    units: Units = "objectBoundingBox"
    transform: Affine = IDENTITY
    spread: Spread = "pad"


Gradient = Union[LinearGradient, RadialGradient]
PaintSource = Union[None, Color, LinearGradient, RadialGradient]

LineJoin = Literal["miter", "round", "bevel", "miter-clip", "arcs"]
LineCap = Literal["butt", "round", "square"]
FillRule = Literal["nonzero", "evenodd"]


@dataclass(frozen=True)
class Paint:
    """How a shape is painted: fill, stroke and the element's own opacity.

    ``fill`` and ``stroke`` are ``None`` (not painted), a :class:`Color` or a gradient.
    ``opacity`` is the element's ``opacity``: fill and stroke are composited together first.
    """

    fill: PaintSource = BLACK
    fill_opacity: float = 1.0
    fill_rule: FillRule = "nonzero"
    stroke: PaintSource = None
    stroke_opacity: float = 1.0
    stroke_width: float = 1.0
    stroke_linejoin: LineJoin = "miter"
    stroke_linecap: LineCap = "butt"
    stroke_miterlimit: float = 4.0
    stroke_dasharray: tuple[float, ...] = ()
    stroke_dashoffset: float = 0.0
    opacity: float = 1.0

    @property
    def visible(self) -> bool:
        """Whether painting this could put anything on the canvas."""
        if self.opacity <= 0:
            return False
        fill = self.fill is not None and self.fill_opacity > 0
        stroke = self.stroke is not None and self.stroke_opacity > 0 and self.stroke_width > 0
        return fill or stroke


# --- geometry ------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Contour:
    """A chain of cubic Bézier segments.

    ``segments`` is a read-only ``(k, 4, 2)`` array: segment ``i`` has control points
    ``segments[i, 0..3]`` and ends where segment ``i + 1`` starts. A closed contour's last
    segment ends at its first point. ``k`` is at least 1; a degenerate contour (a dot, as
    ``M x y Z`` makes) is one segment whose four points coincide.

    >>> c = Contour.polygon([(0, 0), (1, 0), (0, 1)])
    >>> len(c), c.closed
    (3, True)
    """

    segments: NDArray[np.float64]
    closed: bool = True

    def __post_init__(self) -> None:
        seg = _frozen_array(self.segments, (4, 2), "Contour.segments")
        if len(seg) == 0:
            raise ValueError("a Contour needs at least one segment")
        object.__setattr__(self, "segments", seg)
        object.__setattr__(self, "closed", bool(self.closed))

    @classmethod
    def polygon(cls, points: ArrayLike, closed: bool = True) -> Contour:
        """The contour through ``points`` with straight edges (exact cubics)."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        if len(p) == 0:
            raise ValueError("a polygon needs at least one point")
        if len(p) == 1:
            return cls(np.repeat(p[None], 4, axis=0).reshape(1, 4, 2), closed)
        q = np.roll(p, -1, axis=0) if closed else p[1:]
        p0 = p if closed else p[:-1]
        return cls(lines_to_cubics(p0, q), closed)

    @classmethod
    def trusted(cls, segments: NDArray[np.float64], closed: bool = True) -> Contour:
        """A contour around ``segments`` as they are, without the constructor's copy and
        checks: for code that makes thousands a second from arrays it has checked itself
        (a morph's frames are views into one checked array). ``segments`` must be a
        read-only, finite ``(k, 4, 2)`` float64 array with ``k >= 1``."""
        c = object.__new__(cls)
        object.__setattr__(c, "segments", segments)
        object.__setattr__(c, "closed", closed)
        return c

    def __len__(self) -> int:
        return len(self.segments)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Contour):
            return NotImplemented
        return self.closed == other.closed and np.array_equal(self.segments, other.segments)

    __hash__ = None  # type: ignore[assignment]

    @property
    def nodes(self) -> NDArray[np.float64]:
        """The on-curve points: segment starts, plus the end point of an open contour."""
        starts = self.segments[:, 0]
        if self.closed:
            return starts
        return np.vstack([starts, self.segments[-1:, 3]])

    @property
    def is_line(self) -> NDArray[np.bool_]:
        """Per segment, whether its handles lie on the chord at thirds (an exact line)."""
        s = self.segments
        third = lines_to_cubics(s[:, 0], s[:, 3])
        return np.all(np.abs(s - third) <= 1e-9 * (1 + np.abs(s)), axis=(1, 2))

    def bounds(self) -> tuple[float, float, float, float]:
        """Bounds of the control polygon ``(xmin, ymin, xmax, ymax)`` (contains the curve)."""
        pts = self.segments.reshape(-1, 2)
        lo, hi = pts.min(0), pts.max(0)
        return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

    def transformed(self, m: Affine) -> Contour:
        return Contour(apply_affine(m, self.segments), self.closed)

    def reversed(self) -> Contour:
        """The same curve traversed the other way (a closed contour keeps its start point)."""
        seg = self.segments[::-1, ::-1]
        if self.closed:
            seg = np.roll(seg, 1, axis=0)
        return Contour(seg, self.closed)


def lines_to_cubics(p0: NDArray[np.float64], p1: NDArray[np.float64]) -> NDArray[np.float64]:
    """Exact cubics for straight segments ``p0 → p1`` (handles at thirds)."""
    p0 = np.asarray(p0, dtype=np.float64)
    p1 = np.asarray(p1, dtype=np.float64)
    return np.stack([p0, (2 * p0 + p1) / 3, (p0 + 2 * p1) / 3, p1], axis=-2)


def apply_affine(m: Affine, pts: NDArray[np.float64]) -> NDArray[np.float64]:
    a, b, c, d, e, f = m
    x, y = pts[..., 0], pts[..., 1]
    return np.stack([a * x + c * y + e, b * x + d * y + f], axis=-1)


def compose(m1: Affine, m2: Affine) -> Affine:
    """The transform that applies ``m2`` first, then ``m1`` (``m1 @ m2``)."""
    a1, b1, c1, d1, e1, f1 = m1
    a2, b2, c2, d2, e2, f2 = m2
    return (
        a1 * a2 + c1 * b2,
        b1 * a2 + d1 * b2,
        a1 * c2 + c1 * d2,
        b1 * c2 + d1 * d2,
        a1 * e2 + c1 * f2 + e1,
        b1 * e2 + d1 * f2 + f1,
    )


def invert(m: Affine) -> Affine | None:
    """The inverse transform, or ``None`` when ``m`` is singular."""
    a, b, c, d, e, f = m
    det = a * d - b * c
    if not math.isfinite(det) or abs(det) < 1e-300:
        return None
    ia, ib, ic, id_ = d / det, -b / det, -c / det, a / det
    return (ia, ib, ic, id_, -(ia * e + ic * f), -(ib * e + id_ * f))


# --- drawing -------------------------------------------------------------------------


@dataclass(frozen=True)
class Group:
    """A compositing layer: ``opacity`` applied to the group as a whole, and an optional
    ``clip``: contours in drawing coordinates whose (nonzero) fill is the visible region
    (a nested viewport, a ``clip-path``). ``parent`` is the enclosing group's index."""

    opacity: float = 1.0
    clip: tuple[Contour, ...] | None = None
    parent: int | None = None

    def __post_init__(self) -> None:
        if self.clip is not None:
            object.__setattr__(self, "clip", tuple(self.clip))
        if not 0.0 <= self.opacity <= 1.0:
            raise ValueError(f"Group.opacity must be in [0, 1], got {self.opacity!r}")


@dataclass(frozen=True)
class Shape:
    """One painted element: its contours, its paint, and where its stroke lives.

    ``transform`` maps the element's own user space to drawing space; contours are already
    in drawing space. ``groups`` lists indices into :attr:`Drawing.groups`, outermost first.
    """

    contours: tuple[Contour, ...]
    paint: Paint = field(default_factory=Paint)
    transform: Affine = IDENTITY
    groups: tuple[int, ...] = ()
    id: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "contours", tuple(self.contours))
        for c in self.contours:
            if not isinstance(c, Contour):
                raise TypeError(f"Shape.contours must hold Contour objects, got {type(c).__name__}")

    @property
    def segment_count(self) -> int:
        return sum(len(c) for c in self.contours)

    def bounds(self) -> tuple[float, float, float, float] | None:
        if not self.contours:
            return None
        b = np.array([c.bounds() for c in self.contours])
        return (float(b[:, 0].min()), float(b[:, 1].min()), float(b[:, 2].max()), float(b[:, 3].max()))


@dataclass(frozen=True)
class Drawing:
    """A whole picture: a viewport size, a viewBox and shapes in painting order.

    ``width``/``height`` are the intrinsic size in CSS pixels; ``view_box`` is
    ``(x, y, w, h)`` in drawing coordinates, mapped onto the viewport as SVG maps a root
    viewBox under ``preserve_aspect_ratio``.

    >>> d = Drawing(shapes=(Shape((Contour.polygon([(0, 0), (10, 0), (0, 10)]),)),))
    >>> d.view_box, len(d.shapes)
    ((0.0, 0.0, 100.0, 100.0), 1)
    """

    shapes: tuple[Shape, ...] = ()
    width: float = 100.0
    height: float = 100.0
    view_box: tuple[float, float, float, float] | None = None
    preserve_aspect_ratio: str = "xMidYMid meet"
    groups: tuple[Group, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "shapes", tuple(self.shapes))
        object.__setattr__(self, "groups", tuple(self.groups))
        if not (self.width > 0 and self.height > 0 and math.isfinite(self.width) and math.isfinite(self.height)):
            raise ValueError(f"Drawing size must be positive and finite, got {self.width}x{self.height}")
        if self.view_box is None:
            object.__setattr__(self, "view_box", (0.0, 0.0, float(self.width), float(self.height)))
        else:
            vb = tuple(float(v) for v in self.view_box)
            if len(vb) != 4 or not (vb[2] > 0 and vb[3] > 0):
                raise ValueError(f"view_box must be (x, y, w, h) with w, h > 0, got {self.view_box}")
            object.__setattr__(self, "view_box", vb)
        for s in self.shapes:
            for g in s.groups:
                if not 0 <= g < len(self.groups):
                    raise ValueError(f"shape refers to group {g}, drawing has {len(self.groups)}")

    def __iter__(self) -> Iterator[Shape]:
        return iter(self.shapes)

    @property
    def segment_count(self) -> int:
        return sum(s.segment_count for s in self.shapes)

    def bounds(self) -> tuple[float, float, float, float] | None:
        """Bounds of all control points, or ``None`` for an empty drawing."""
        bs = [b for b in (s.bounds() for s in self.shapes) if b is not None]
        if not bs:
            return None
        b = np.array(bs)
        return (float(b[:, 0].min()), float(b[:, 1].min()), float(b[:, 2].max()), float(b[:, 3].max()))

    def layers(self) -> Iterator[tuple[int, tuple[int, ...], Shape | None]]:
        """Walk the shapes in painting order as layer changes: for each shape,
        ``(groups to close, groups to open, shape)``; a last ``(n, (), None)`` closes the rest.
        Renderers and writers open and close compositing groups from this."""
        open_groups: list[int] = []
        for shape in self.shapes:
            chain = shape.groups
            k = 0
            while k < len(open_groups) and k < len(chain) and open_groups[k] == chain[k]:
                k += 1
            close = len(open_groups) - k
            del open_groups[k:]
            opened = tuple(chain[k:])
            open_groups.extend(opened)
            yield close, opened, shape
        yield len(open_groups), (), None

    def replace(self, **changes: object) -> Drawing:
        return replace(self, **changes)  # type: ignore[arg-type]
