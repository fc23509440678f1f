"""The result of a correspondence: which vertex of one contour goes with which of the other.

Both methods (:mod:`.core` dispatches to least work and to circle-projection merging,
:mod:`.merge`) return this record, and :mod:`.compatible` turns it into compatible outlines.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..geometry.bezier import Samples

__all__ = ["Correspondence"]


@dataclass(frozen=True)
class Correspondence:
    """The result of :func:`vecblend.correspond`.

    ``pairs`` is a ``(k, 2)`` int array of vertex-index pairs in path order: a monotone path
    of unit steps covering every vertex of both (indices wrap for closed contours; B's run
    backwards when ``reversed``). ``cost`` is the total work (``"work"``) or the matching
    distance (``"merge"``). ``samples_a``/``samples_b`` are the sampled contours when
    Contours were given (their points are the vertices the pairs index).
    """

    pairs: NDArray[np.int64]
    cost: float
    method: str
    closed: bool
    reversed: bool = False
    samples_a: Samples | None = field(default=None, repr=False)
    samples_b: Samples | None = field(default=None, repr=False)
    #: for "merge": the aligned arc-length positions of A's and B's vertices, in [0, 1)
    positions: tuple[NDArray[np.float64], NDArray[np.float64]] | None = field(default=None, repr=False)

    def transposed(self) -> Correspondence:
        """The same correspondence seen from B to A."""
        return Correspondence(
            self.pairs[:, ::-1].copy(), self.cost, self.method, self.closed, self.reversed,
            self.samples_b, self.samples_a,
            None if self.positions is None else (self.positions[1], self.positions[0]),
        )  # fmt: skip
