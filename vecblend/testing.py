"""Assertions for tests of code that makes drawings (like ``shapely.testing``)."""

from __future__ import annotations

import dataclasses

import numpy as np

from .model import Color, Drawing, Group, Paint, Shape

__all__ = ["assert_drawings_equal", "assert_images_similar", "outline_distance"]


def _group_chain(d: Drawing, s: Shape) -> list[Group]:
    return [d.groups[g] for g in s.groups]


_FILL_ONLY = {"fill_opacity", "fill_rule"}
_STROKE_ONLY = {f.name for f in dataclasses.fields(Paint) if f.name.startswith("stroke_")}


def _paint_close(p: Paint, q: Paint, atol: float) -> list[str]:
    """Differences between paints, ignoring properties of a fill or stroke that is none."""
    problems = []
    for f in dataclasses.fields(Paint):
        if (f.name in _FILL_ONLY and p.fill is None and q.fill is None) or (
            f.name in _STROKE_ONLY and p.stroke is None and q.stroke is None
        ):
            continue
        a, b = getattr(p, f.name), getattr(q, f.name)
        if not _close(a, b, atol):
            problems.append(f"{f.name} {a} != {b}" if isinstance(a, Color) else f"{f.name} {a!r} != {b!r}")
    return problems


def _close(a: object, b: object, atol: float) -> bool:
    """Equal, but floats within ``atol`` and colours within a step of 8 bits, through
    dataclasses (gradients, their stops) and tuples: the last bits of a colour conversion
    differ from one build of the maths library to another."""
    if isinstance(a, Color) and isinstance(b, Color):
        return max(abs(x - y) for x, y in zip(dataclasses.astuple(a), dataclasses.astuple(b))) <= 1 / 255 + 1e-9
    if isinstance(a, float) and isinstance(b, float):
        return abs(a - b) <= atol
    if isinstance(a, tuple) and isinstance(b, tuple):
        return len(a) == len(b) and all(_close(x, y, atol) for x, y in zip(a, b))
    if dataclasses.is_dataclass(a) and type(a) is type(b):
        return all(_close(getattr(a, f.name), getattr(b, f.name), atol) for f in dataclasses.fields(a))
    return a == b


def assert_drawings_equal(a: Drawing, b: Drawing, atol: float = 1e-9, check_size: bool = True) -> None:
    """Raise ``AssertionError`` listing every difference between two drawings: shape and
    contour structure, coordinates (within ``atol``), paint, group layers and size."""
    problems: list[str] = []
    if check_size:
        for name in ("width", "height", "view_box", "preserve_aspect_ratio"):
            if getattr(a, name) != getattr(b, name):
                problems.append(f"{name}: {getattr(a, name)!r} != {getattr(b, name)!r}")
    if len(a.shapes) != len(b.shapes):
        problems.append(f"{len(a.shapes)} shapes != {len(b.shapes)} shapes")
    for i, (s, t) in enumerate(zip(a.shapes, b.shapes)):
        if len(s.contours) != len(t.contours):
            problems.append(f"shape {i}: {len(s.contours)} contours != {len(t.contours)}")
            continue
        for j, (c, e) in enumerate(zip(s.contours, t.contours)):
            if c.closed != e.closed:
                problems.append(f"shape {i} contour {j}: closed {c.closed} != {e.closed}")
            if c.segments.shape != e.segments.shape:
                problems.append(f"shape {i} contour {j}: {len(c)} segments != {len(e)}")
            else:
                err = float(np.max(np.abs(c.segments - e.segments)))
                if err > atol:
                    problems.append(f"shape {i} contour {j}: coordinates differ by {err:g} > {atol:g}")
        problems += [f"shape {i} paint: {p}" for p in _paint_close(s.paint, t.paint, max(atol, 1e-12))]
        ga, gb = _group_chain(a, s), _group_chain(b, t)
        if [g.opacity for g in ga] != [g.opacity for g in gb] or [g.clip is None for g in ga] != [
            g.clip is None for g in gb
        ]:
            problems.append(f"shape {i}: group layers differ")
    if problems:
        raise AssertionError("drawings differ:\n  " + "\n  ".join(problems))


def assert_images_similar(a: np.ndarray, b: np.ndarray, threshold: int = 64, max_fraction: float = 0.01) -> None:
    """Raise unless fewer than ``max_fraction`` of pixels differ by more than ``threshold``
    (0–255, any channel, both composited over white) — the resvg suite's rule."""
    if a.shape != b.shape:
        raise AssertionError(f"image shapes differ: {a.shape} != {b.shape}")

    def flat(x: np.ndarray) -> np.ndarray:
        x = x.astype(float)
        al = x[..., 3:4] / 255
        return x[..., :3] * al + 255 * (1 - al)

    frac = float((np.abs(flat(a) - flat(b)).max(-1) > threshold).mean())
    if frac >= max_fraction:
        raise AssertionError(f"{frac:.2%} of pixels differ by more than {threshold}/255")


def outline_distance(a: Drawing, b: Drawing, per_segment: int = 64) -> float:
    """Symmetric Hausdorff distance between two drawings' outlines: every point of one,
    sampled ``per_segment`` times along each curve, to the other's polylines, both ways.
    Contours collapsed to a point (where an unmatched one grows from) draw nothing and
    are left out; an empty drawing is at distance 0 from another empty one, infinity from
    any other.

    >>> from vecblend import Contour, Shape
    >>> sq = lambda s: Drawing((Shape((Contour.polygon([(0, 0), (s, 0), (s, s), (0, s)]),)),))
    >>> round(outline_distance(sq(10), sq(12)), 6)  # corner to corner
    2.828427
    """
    import shapely

    from .geometry.polygon import flatten

    def rings(d: Drawing) -> list[np.ndarray]:
        return [flatten(c, per_segment) for s in d.shapes for c in s.contours if np.ptp(c.segments, axis=(0, 1)).max() > 0]

    ra, rb = rings(a), rings(b)
    if not ra or not rb:
        return 0.0 if not ra and not rb else float("inf")

    def directed(src: list[np.ndarray], dst: list[np.ndarray]) -> float:
        lines = shapely.MultiLineString([np.vstack([r, r[:1]]) for r in dst])
        return float(shapely.distance(shapely.points(np.vstack(src)), lines).max())

    return max(directed(ra, rb), directed(rb, ra))
