"""The motion clip: a skeleton, its frame data and a frame rate.

A thin object over plain arrays (the thesis's motion matrix ``D``, Etemad 2014,
Appendix A, Eq. A.5): ``values`` is ``(n_frames, n_dofs)`` with named DOFs, and
:meth:`MotionClip.positions` gives the ``(n_frames, n_joints, 3)`` view.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ._checks import check_array, check_int, check_positive
from .errors import ParameterError
from .kinematics import forward_kinematics, global_transforms
from .skeleton import Skeleton


@dataclass(eq=False)
class MotionClip:
    """Motion of one skeleton over time.

    Parameters
    ----------
    skeleton : Skeleton
    values : ndarray, shape (n_frames, n_dofs)
        Channel values, degrees for rotations and skeleton units for positions.
    fps : float
        Frames per second.
    name : str
        A label, usually the file stem.
    metadata : dict
        Free-form facts: ``source`` (path), ``units``, ``up_axis`` ("y" or "z"),
        ``synthetic`` (True for the procedural walker), ``family``.
    """

    skeleton: Skeleton
    values: np.ndarray
    fps: float
    name: str = "clip"
    metadata: dict = field(default_factory=dict)

    def __post_init__(self):
        self.values = check_array("values", self.values, ndim=2)
        if self.values.shape[1] != self.skeleton.n_dofs:
            raise ParameterError(
                f"clip {self.name!r}: values have {self.values.shape[1]} columns, "
                f"the skeleton has {self.skeleton.n_dofs} DOFs")
        if self.values.shape[0] < 1:
            raise ParameterError(f"clip {self.name!r}: a clip needs at least one frame")
        self.fps = check_positive("fps", self.fps)

    # -- sizes -------------------------------------------------------------------------
    @property
    def n_frames(self) -> int:
        return self.values.shape[0]

    @property
    def n_dofs(self) -> int:
        return self.values.shape[1]

    @property
    def duration(self) -> float:
        """Seconds from the first to one frame past the last frame."""
        return self.n_frames / self.fps

    @property
    def dof_names(self) -> list[str]:
        return self.skeleton.dof_names

    @property
    def up_axis(self) -> str:
        return self.metadata.get("up_axis", "y")

    def column(self, dof_name: str) -> np.ndarray:
        """One DOF's trajectory, shape (n_frames,)."""
        return self.values[:, self.skeleton.dof_index(dof_name)]

    # -- kinematics --------------------------------------------------------------------
    def positions(self, *, end_sites: bool = False) -> np.ndarray:
        """Joint positions, shape (n_frames, n_joints, 3), skeleton units."""
        return forward_kinematics(self.skeleton, self.values, end_sites=end_sites)

    def global_transforms(self):
        """World rotations (n_frames, n_joints, 3, 3) and positions (n_frames, n_joints, 3)."""
        return global_transforms(self.skeleton, self.values)

    # -- copies ------------------------------------------------------------------------
    def with_values(self, values, **changes) -> "MotionClip":
        """A new clip with other frame data (same skeleton unless given)."""
        return replace(self, values=np.array(values, dtype=np.float64),
                       metadata=dict(changes.pop("metadata", self.metadata)), **changes)

    def copy(self) -> "MotionClip":
        return self.with_values(self.values.copy())

    def subclip(self, start: int, stop: int) -> "MotionClip":
        """Frames ``start`` to ``stop - 1``."""
        start = check_int("start", start, minimum=0, maximum=self.n_frames - 1)
        stop = check_int("stop", stop, minimum=start + 1, maximum=self.n_frames)
        meta = dict(self.metadata)
        meta["frame_range"] = (meta.get("frame_range", (0, 0))[0] + start,
                               meta.get("frame_range", (0, 0))[0] + stop)
        return self.with_values(self.values[start:stop], metadata=meta)

    def __repr__(self) -> str:
        return (f"MotionClip({self.name!r}, {self.n_frames} frames at {self.fps:g} fps, "
                f"{self.skeleton.n_joints} joints, {self.n_dofs} DOFs)")
