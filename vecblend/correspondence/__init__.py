"""Correspondence between contours: least work (:mod:`.work`, :mod:`.cyclic`), circle
projection (:mod:`.merge`), and compatible outlines (:mod:`.compatible`)."""

from .core import Correspondence, correspond

__all__ = ["Correspondence", "correspond"]
