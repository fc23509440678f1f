"""vecblend: blend (morph) 2D vector drawings.

The public surface. Stages live in their own modules (see README): SVG in and out
(:mod:`vecblend.svg`), the model (:mod:`vecblend.model`), rendering (:mod:`vecblend.render`).
"""

from __future__ import annotations

from .errors import (
    CorrespondenceError,
    IncompatibleError,
    OutputError,
    RenderError,
    SVGError,
    VecblendError,
)
from .model import (
    Color,
    Contour,
    Drawing,
    GradientStop,
    Group,
    LinearGradient,
    Paint,
    RadialGradient,
    Shape,
)
from .correspond.compatible import make_compatible
from .correspond.core import Correspondence, correspond
from .interpolate.schedule import Schedule
from .morph import Morph, morph
from .render.raster import render_array, render_png
from .svg.read import parse_svg, read_svg
from .svg.write import to_svg, write_svg

__version__ = "0.1.0"

__all__ = [
    "Color",
    "Contour",
    "Correspondence",
    "CorrespondenceError",
    "Drawing",
    "GradientStop",
    "Group",
    "IncompatibleError",
    "LinearGradient",
    "Morph",
    "OutputError",
    "Paint",
    "RadialGradient",
    "RenderError",
    "SVGError",
    "Schedule",
    "Shape",
    "VecblendError",
    "correspond",
    "make_compatible",
    "morph",
    "parse_svg",
    "read_svg",
    "render_array",
    "render_png",
    "to_svg",
    "write_svg",
]
