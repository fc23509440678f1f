"""Warps: changes of coordinates of the plane given by a few features, and applying them
to drawings with curves kept (see :mod:`.apply`).

- :mod:`.linear` — affine (3 point pairs) and projective (4) warps, least squares from more;
- :mod:`.field` — Beier & Neely's field warp from pairs of oriented line segments;
- :mod:`.mesh` — piecewise-affine warps on a conforming Delaunay mesh, foldovers reported;
- :mod:`.ffd` — Sederberg & Parry's free-form deformation on a Bernstein lattice;
- :mod:`.barr` — Barr's taper, twist and bend in the plane.
"""

from __future__ import annotations

from .apply import warp_drawing
from .barr import Bend, Taper, Twist
from .base import NewtonInverse, Warp
from .features import Features, read_features
from .ffd import FreeFormDeformation
from .field import FieldWarp
from .linear import AffineWarp, ProjectiveWarp, affine_from_points, projective_from_points
from .mesh import MeshWarp

__all__ = [
    "AffineWarp",
    "Bend",
    "Features",
    "FieldWarp",
    "FreeFormDeformation",
    "MeshWarp",
    "NewtonInverse",
    "ProjectiveWarp",
    "Taper",
    "Twist",
    "Warp",
    "affine_from_points",
    "projective_from_points",
    "read_features",
    "warp_drawing",
]
