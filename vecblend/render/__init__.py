"""Rendering with skia (:mod:`.raster`)."""
