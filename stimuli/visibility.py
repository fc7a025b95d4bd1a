"""How far a synthesised clip moves the figure away from its neutral: the check a lab
makes before piloting a synthesis study (Etemad 2014, 7.6.4: features at small weights
may change a walk by less than a viewer can see).

The measure is taken on the 17 point-light markers (thesis 5.2.5), the points a viewer
sees: per marker and frame the distance between the styled and the neutral position, its
mean over markers and frames and its largest value, in centimetres, in % of the body's
height, and in pixels on screen at a study's display size (same camera and scale as the
stimuli, both clips projected in the neutral's frame so that only the change shows).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from motion_core.cycles import body_height
from motion_core.errors import ParameterError
from motion_core.families import MARKERS, joint_map, marker_positions

from .projection import Camera, body_frame, project

_UNIT_CM = {"mm": 0.1, "cm": 1.0, "m": 100.0, "in": 2.54}
# body heights (vertical extent of the joints) a person has in each unit
_HEIGHT_RANGE = {"cm": (80.0, 250.0), "m": (0.8, 2.5), "mm": (800.0, 2500.0)}


def cm_per_unit(clip) -> float | None:
    """Centimetres per skeleton unit: from ``metadata["units"]`` when the file says
    (C3D does), otherwise the unit in which the body's height is a person's height (BVH
    files do not say; Bandai and the walker are in cm); None when neither tells.

    Parameters
    ----------
    clip : MotionClip
        The clip whose size is wanted in the world: its ``metadata`` and its body's height.

    Returns
    -------
    float or None
        0.1 (mm), 1 (cm), 100 (m) or 2.54 (in); from the body's height only cm (80-250),
        m (0.8-2.5) or mm (800-2500) are recognised.

    Examples
    --------
    >>> from motion_core import generate_walk
    >>> cm_per_unit(generate_walk("neutral", cycles=1))
    1.0
    """
    units = str(clip.metadata.get("units", "")).lower()
    if units in _UNIT_CM:
        return _UNIT_CM[units]
    height = body_height(clip.positions(), clip.up_axis)
    for unit, (lo, hi) in _HEIGHT_RANGE.items():
        if lo <= height <= hi:
            return _UNIT_CM[unit]
    return None


@dataclass(frozen=True)
class Visibility:
    """Displacement of the markers of a styled clip from its neutral.

    ``*_cm`` are None when the clip's length unit is unknown, ``*_px`` when no scale was
    given.

    Attributes
    ----------
    mean_cm, max_cm : float or None
        Mean over markers and frames, and largest, distance between styled and neutral
        marker positions, cm.
    mean_pct_height, max_pct_height : float
        The same in percent of the body's height.
    mean_px, max_px : float or None
        The same on screen, pixels.
    height_cm : float or None
        The body's height (:func:`motion_core.cycles.body_height`), cm.
    """

    mean_cm: float | None
    max_cm: float | None
    mean_pct_height: float
    max_pct_height: float
    mean_px: float | None
    max_px: float | None
    height_cm: float | None

    def to_dict(self) -> dict:
        return asdict(self)

    def summary(self) -> str:
        """One line for reports, e.g. ``mean 0.4 cm (0.2% of height, 0.6 px); largest 3.1 cm ...``."""
        def part(cm, pct, px):
            text = f"{cm:.2f} cm " if cm is not None else ""
            return text + f"({pct:.2f}% of height" + (f", {px:.1f} px)" if px is not None else ")")
        return (f"mean {part(self.mean_cm, self.mean_pct_height, self.mean_px)}; "
                f"largest {part(self.max_cm, self.max_pct_height, self.max_px)}")


def displacement_visibility(neutral, styled, *, camera: Camera | None = None,
                            scale: float | None = None) -> Visibility:
    """How far ``styled`` moves the markers from ``neutral`` (same skeleton and frames).

    Parameters
    ----------
    neutral, styled : MotionClip
        The neutral cycle and a clip synthesised from it (equal frame counts).
    camera : Camera, optional
        The study's camera; the default camera when None.
    scale : float, optional
        Pixels per skeleton unit at the study's display size (a stimulus renderer's
        ``scale``); no pixel figures without it.

    Returns
    -------
    Visibility

    Raises
    ------
    ParameterError
        If the clips differ in DOFs or frame count, or (with ``scale``) the hips cannot
        tell the facing.
    SkeletonError
        If the skeleton's family cannot be found.

    Examples
    --------
    >>> from motion_core import generate_walk
    >>> walk = generate_walk("neutral", cycles=1)
    >>> displacement_visibility(walk, walk.copy()).max_pct_height
    0.0
    """
    if styled.n_frames != neutral.n_frames or styled.dof_names != neutral.dof_names:
        raise ParameterError(f"visibility: {styled.name!r} must have the skeleton and frame count of "
                             f"{neutral.name!r} ({neutral.n_frames} frames); got {styled.n_frames} frames")
    jm = joint_map(neutral.skeleton, family=neutral.metadata.get("family"))
    base, moved = marker_positions(neutral.positions(), jm), marker_positions(styled.positions(), jm)
    dist = np.linalg.norm(moved - base, axis=-1)                  # (n_frames, 17) skeleton units
    height = body_height(neutral.positions(), neutral.up_axis)
    unit_cm = cm_per_unit(neutral)
    mean_px = max_px = None
    if scale is not None:
        camera = camera or Camera()
        frame = body_frame(base, MARKERS.index("left_hip"), MARKERS.index("right_hip"), neutral.up_axis)
        flat = base.reshape(-1, 3)
        centre = 0.5 * (flat.min(axis=0) + flat.max(axis=0))
        screen = np.linalg.norm(project(moved, camera, frame, centre) - project(base, camera, frame, centre), axis=-1)
        mean_px, max_px = float(scale * screen.mean()), float(scale * screen.max())

    def cm(v):
        return None if unit_cm is None else float(v * unit_cm)

    return Visibility(mean_cm=cm(dist.mean()), max_cm=cm(dist.max()),
                      mean_pct_height=float(100 * dist.mean() / height), max_pct_height=float(100 * dist.max() / height),
                      mean_px=mean_px, max_px=max_px, height_cm=cm(height))
