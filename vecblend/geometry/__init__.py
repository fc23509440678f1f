"""Geometry on arrays: Bézier evaluation, splitting and flattening, polygon measures."""
