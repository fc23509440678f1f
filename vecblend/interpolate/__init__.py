"""In-betweens: vertex paths (:mod:`.paths`), paint (:mod:`.paint`) and timing
(:mod:`.schedule`)."""
