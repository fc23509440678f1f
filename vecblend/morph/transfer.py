"""Carrying a morph plan's recipes over to other masters.

A plan records how each side of each compatible contour was made from its drawing
(:class:`~vecblend.morph.plan.FromContour`: which contour, reversed or not, cut where;
:class:`~vecblend.morph.plan.AtPoint`: a point). Another drawing with the same structure
as one side — another master of the same glyph — rebuilt by the same recipes comes out
compatible with everything that side was made compatible with; that is how
:func:`vecblend.fonts.masters.compatible_masters` makes any number of masters compatible.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..correspondence.compatible import cut
from ..errors import IncompatibleError
from ..geometry.polygon import fit_affine
from ..model import Contour, Drawing, Shape, apply_affine
from .plan import AtPoint, MorphPlan, closed_for_fill

__all__ = ["transfer"]


def transfer(plan: MorphPlan, ref: Drawing, x: Drawing, side: int = 0) -> tuple[Shape, ...]:
    """Rebuild ``x`` — a drawing with the same structure as ``ref``, the plan's A
    (``side=0``) or B (``side=1``): the same shapes with the same contour and segment
    counts — exactly as that side was rebuilt: the same contours reversed, the same
    pieces cut, the same outlines cut in two at the same places (:class:`~vecblend.morph.plan.AxisCut`),
    the same collapsed contours (placed by the affine map that best takes ``ref``'s nodes
    to ``x``'s). Masters transferred this way stay compatible."""
    ref = ref.replace(shapes=tuple(closed_for_fill(s) for s in ref.shapes))
    x = x.replace(shapes=tuple(closed_for_fill(s) for s in x.shapes))
    if [[len(c) for c in s.contours] for s in ref.shapes] != [[len(c) for c in s.contours] for s in x.shapes]:
        raise IncompatibleError("transfer needs a drawing with the same structure as the morph's "
                                + ("first" if side == 0 else "second") + " drawing")
    nodes_r = [c.segments[:, 0] for s in ref.shapes for c in s.contours]
    nodes_x = [c.segments[:, 0] for s in x.shapes for c in s.contours]
    m = fit_affine(np.vstack(nodes_r), np.vstack(nodes_x)) if nodes_r else None
    out = []
    for sp in plan.shapes:
        k = sp.a if side == 0 else sp.b
        paint = sp.paint_a if side == 0 else sp.paint_b
        shape = x.shapes[k] if k is not None else None
        halved = sp.halved_a if side == 0 else sp.halved_b
        if shape is not None and halved is not None:  # cut in two at the same places as that side was
            shape = replace(shape, contours=halved.apply(shape.contours))
        cs = []
        for c in sp.contours:
            recipe = c.recipe_a if side == 0 else c.recipe_b
            if isinstance(recipe, AtPoint):
                p = np.asarray(recipe.point, dtype=np.float64)
                pt = apply_affine(m, p) if m is not None else p
                cs.append(Contour(np.broadcast_to(pt, (c.segments, 4, 2)).copy(), c.closed))
                continue
            assert shape is not None
            src = shape.contours[recipe.index]
            if recipe.reversed:
                src = src.reversed()
            cs.append(cut(src, list(recipe.pieces)) if recipe.pieces is not None else src)
        transform = shape.transform if shape is not None else (sp.transform_a if side == 0 else sp.transform_b)
        out.append(Shape(tuple(cs), shape.paint if shape is not None else paint, transform, (), sp.id))
    return tuple(out)
