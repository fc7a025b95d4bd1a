"""What every warp answers, whichever method made it (CoTW, UTW, DTW, derivative DTW,
CTW): the warped input on the reference's time axis and, per output frame, the input
time it shows; from that, how many output frames repeat the frame before."""
from __future__ import annotations

import numpy as np


class Warp:
    """Mixin of the warp results: needs ``method``, ``warped`` (m, n_dofs) and
    ``frame_map`` (m,) attributes."""

    @property
    def repeated_frames(self) -> int:
        """Output frames that show the same input time as the frame before ("still" frames)."""
        return int(np.sum(np.abs(np.diff(self.frame_map)) < 1e-9))
