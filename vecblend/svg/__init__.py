"""SVG in (:mod:`.read`) and out (:mod:`.write`)."""
