"""Meshes for in-betweens that never knot: compatible contours flattened with provenance
(:mod:`.flatten`), compatible triangulations of both endpoints out to a convex frame
(:mod:`.compatible`), and the vertex paths on them (:mod:`.embed`: convex-combination
embeddings, guaranteed; :mod:`.rigid`: as-rigid-as-possible)."""

from .compatible import CompatibleMesh, MeshError, compatible_mesh

__all__ = ["CompatibleMesh", "MeshError", "compatible_mesh"]
