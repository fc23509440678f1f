"""vecblend: blend (morph) 2D vector drawings.

The public surface. Stages live in their own modules (see README): SVG in and out
(:mod:`vecblend.svg`), the model (:mod:`vecblend.model`), rendering (:mod:`vecblend.render`).
"""

from __future__ import annotations


from .errors import (
    CorrespondenceError,
    FoldoverError,
    FontError,
    IncompatibleError,
    OutputError,
    RenderError,
    SVGError,
    VecblendError,
    VecblendWarning,
    WarpError,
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
from .render.raster import render_array, render_png
from .svg.read import parse_svg, read_svg
from .svg.write import to_svg, write_svg

__version__ = "0.1.0"

# The morph package (vecblend/morph/) is loaded here, before anything else can import it:
# importing a submodule binds it on its parent package, and a package named like the
# function ``vecblend.morph`` would otherwise replace the function as soon as anything
# imported one of its stages. Loaded now, its name is dropped again and ``morph`` below
# resolves to the function; the package itself is light (its stages load on first use).
from . import morph as _morph_package  # noqa: E402,F401

globals().pop("morph")

# Correspondence and morphing need numba; they load on first use, so that reading and
# rendering (``vecblend render``) never pay for it.
_LAZY = {
    "correspond": ("vecblend.correspondence.core", "correspond"),
    "Correspondence": ("vecblend.correspondence.result", "Correspondence"),
    "make_compatible": ("vecblend.correspondence.compatible", "make_compatible"),
    "morph": ("vecblend.morph.sample", "morph"),
    "Morph": ("vecblend.morph.sample", "Morph"),
    "MorphPlan": ("vecblend.morph.plan", "MorphPlan"),
    "Schedule": ("vecblend.interpolate.schedule", "Schedule"),
}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        module, attr = _LAZY[name]
        value = getattr(importlib.import_module(module), attr)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'vecblend' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


__all__ = [
    "Color",
    "Contour",
    "Correspondence",
    "CorrespondenceError",
    "Drawing",
    "FoldoverError",
    "FontError",
    "GradientStop",
    "Group",
    "IncompatibleError",
    "LinearGradient",
    "Morph",
    "MorphPlan",
    "OutputError",
    "Paint",
    "RadialGradient",
    "RenderError",
    "SVGError",
    "Schedule",
    "Shape",
    "VecblendError",
    "VecblendWarning",
    "WarpError",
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
