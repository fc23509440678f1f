"""Blending glyph masters: point-compatible masters exactly as a variable font does
(fontTools' ``VariationModel``, any number of masters and axes), incompatible ones made
compatible first through the morph machinery, with what changed reported in the words of
``varLib.interpolatable`` (``path_count``, ``contour_order``, ``node_count``,
``node_incompatibility``, ``wrong_start_point``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np

from ..errors import IncompatibleError
from ..model import Contour, Drawing, Shape
from .pens import _contours, _is_line, _require_compatible, point_compatible

__all__ = ["CompatibleGlyphs", "blend_masters", "compatible_glyphs", "compatible_masters"]


def blend_masters(
    masters: Sequence[Drawing],
    locations: Sequence[Mapping[str, float]],
    location: Mapping[str, float],
    *,
    axes: Mapping[str, tuple[float, float, float]] | None = None,
) -> Drawing:
    """Interpolate point-compatible masters at ``location`` with fontTools'
    ``VariationModel`` (any number of masters, any number of axes), exactly as a variable
    font built from them would (before rounding).

    Locations are normalised (-1..1, default 0) unless ``axes`` gives each axis as
    ``(minimum, default, maximum)`` in design units.

    >>> from vecblend import Contour, Shape, Drawing
    >>> sq = lambda s: Drawing((Shape((Contour.polygon([(0, 0), (s, 0), (s, s), (0, s)]),)),))
    >>> d = blend_masters([sq(10), sq(20)], [{}, {"wght": 1}], {"wght": 0.5})
    >>> float(d.shapes[0].contours[0].segments.max())
    15.0
    """
    from fontTools.varLib.models import VariationModel, normalizeLocation

    _require_compatible(masters, "blend_masters")
    if len(locations) != len(masters):
        raise ValueError(f"{len(masters)} masters but {len(locations)} locations")
    if axes is not None:
        locs = [normalizeLocation(dict(loc), dict(axes)) for loc in locations]
        target = normalizeLocation(dict(location), dict(axes))
    else:
        locs, target = [dict(loc) for loc in locations], dict(location)
    try:
        model = VariationModel(locs)
    except (ValueError, AssertionError, KeyError) as e:
        raise IncompatibleError(f"the master locations do not make a variation model ({e})") from None
    arrays = [np.concatenate([c.segments.ravel() for c in _contours(d)]) if _contours(d) else np.zeros(0)
              for d in masters]
    blended = model.interpolateFromMasters(target, arrays)
    base = masters[0]
    out_shapes, k = [], 0
    for s in base.shapes:
        cs = []
        for c in s.contours:
            size = c.segments.size
            cs.append(Contour(np.asarray(blended[k:k + size]).reshape(c.segments.shape), c.closed))
            k += size
        out_shapes.append(Shape(tuple(cs), s.paint, s.transform, s.groups, s.id))
    return base.replace(shapes=tuple(out_shapes))


@dataclass(frozen=True)
class CompatibleGlyphs:
    """Two masters rebuilt point-compatible, and what had to change, as
    ``varLib.interpolatable`` names it (``path_count``, ``contour_order``, ``node_count``,
    ``node_incompatibility``, ``wrong_start_point``)."""

    a: Drawing
    b: Drawing
    problems: list[dict[str, Any]] = field(default_factory=list)
    # per contour of a and b, in order: the original contours it comes from (None: grown
    # from or shrunk to a point), as morph(contour_pairing=...) takes them
    contours: tuple[tuple[int | None, int | None], ...] = ()


def _problems(a: Drawing, b: Drawing, morph: Any) -> list[dict[str, Any]]:
    from ..correspondence.pairing import points_correspond

    ca, cb = _contours(a), _contours(b)
    out: list[dict[str, Any]] = []
    if len(ca) != len(cb):
        out.append({"type": "path_count", "value_1": len(ca), "value_2": len(cb)})
    # contour indices count through the drawing, shape after shape
    base_a = np.cumsum([0] + [len(s.contours) for s in a.shapes])
    base_b = np.cumsum([0] + [len(s.contours) for s in b.shapes])
    matched = sorted(
        (int(base_a[s.a]) + c.pair[0], int(base_b[s.b]) + c.pair[1])
        for s in morph.plan.shapes for c in s.contours if c.kind == "matched"
    )
    if [q for _, q in matched] != sorted(q for _, q in matched):
        out.append({"type": "contour_order", "value_1": [p for p, _ in matched], "value_2": [q for _, q in matched]})
    for p, q in matched:
        x, y = ca[p], cb[q]
        if len(x) != len(y):
            out.append({"type": "node_count", "contour": p, "value_1": len(x), "value_2": len(y)})
        elif [_is_line(s) for s in x.segments] != [_is_line(s) for s in y.segments]:
            out.append({"type": "node_incompatibility", "contour": p})
        elif not points_correspond(x, y):
            out.append({"type": "wrong_start_point", "contour": p})
    return out


def compatible_glyphs(a: Drawing, b: Drawing, *, unpair: bool | float | None = None, **params: Any) -> CompatibleGlyphs:
    """Rebuild two glyph masters so that they are point-compatible.

    Contours pair, turn and start as :func:`vecblend.morph` decides (already compatible
    contour pairs are kept point for point); a contour without a partner becomes a
    contour collapsed to a point in the other master (where it grows from or shrinks to).
    Where segments are cut, the cuts fall so that nodes smooth in both masters stay
    smooth in between (:func:`~vecblend.fonts.smooth.keep_smooth`; ``unpair``: also nodes
    both masters drew whose handle ratios — in over in plus out — differ by more than this,
    each then met by a cut beside it; ``True`` is 0.05).
    ``params`` go to :func:`vecblend.morph`."""
    from ..morph.sample import morph

    from .smooth import keep_smooth

    params.setdefault("path", "linear")  # a variable font blends in straight lines
    # masters are drawn in one frame: a pose found between them (a circle's nodes turned by
    # one node "matching" after a 30° turn) is not a correspondence a type designer wants
    params.setdefault("alignment", "none")
    m = morph(a, b, **params)
    sa, sb = m.compatible_shapes()
    tolerance = 0.05 if unpair is True else (float(unpair) if unpair else None)
    ca, cb = keep_smooth(a.replace(shapes=sa), b.replace(shapes=sb), a, b, unpair=tolerance)
    pairs = tuple(c.pair for s in m.plan.shapes for c in s.contours)
    return CompatibleGlyphs(ca, cb, _problems(a, b, m), pairs)


def _already_compatible(a: Drawing, b: Drawing) -> bool:
    """Same structure, and each contour's points already correspond to its partner's."""
    from ..correspondence.pairing import points_correspond

    return point_compatible([a, b]) and all(points_correspond(x, y) for x, y in zip(_contours(a), _contours(b)))


def compatible_masters(masters: Sequence[Drawing], **params: Any) -> list[Drawing]:
    """Rebuild any number of masters of one glyph so that all are point-compatible (for
    :func:`blend_masters`).

    Masters that are already compatible with each other (same structure, start points
    and contour order) form a class; each class is carried as one: the first class is
    made compatible with the next through its first master (:func:`compatible_glyphs`'s
    morph), and every other member of both classes is rebuilt by the same recipe
    (:func:`vecblend.morph.transfer.transfer`). DejaVu Sans and Sans Condensed, say, stay
    point for point what they were relative to each other while both meet Bold."""
    from ..morph.sample import morph

    if not masters:
        raise ValueError("compatible_masters needs at least one master")
    classes: list[list[int]] = []
    for i, d in enumerate(masters):
        for cl in classes:
            if _already_compatible(masters[cl[0]], d):
                cl.append(i)
                break
        else:
            classes.append([i])
    done: dict[int, Drawing] = {i: masters[i] for i in classes[0]}
    for cl in classes[1:]:
        ref = done[classes[0][0]]
        m = morph(ref, masters[cl[0]], **{"path": "linear", **params})
        rebuilt = {i: d.replace(shapes=m.transfer(d, 0)) for i, d in done.items()}
        rebuilt.update({i: masters[i].replace(shapes=m.transfer(masters[i], 1)) for i in cl})
        done = rebuilt
    return [done[i] for i in range(len(masters))]
