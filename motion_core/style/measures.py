"""Classifier-free gait measures, to check that a style moves a walk the right way.

Each is computed from forward kinematics in the walker's own frame (up axis from the
clip, forward from the hips' left-right line), so it does not depend on where the take
walks. The measures follow the cues the literature ties to affect in gait (Etemad 2014,
2.3 and Table 7.4): head pitch and trunk lean (sad and tired walkers look down and
slump), arm swing and stride (happy and energetic walkers swing more and step longer),
cycle duration (the uniform time part), and vertical bounce of the pelvis.
"""
from __future__ import annotations

import numpy as np

from ..families import joint_map

MEASURES = {
    "cycle_s": "duration of the clip (s)",
    "head_pitch_deg": "head-neck segment pitched forward from vertical (deg, + looks down)",
    "trunk_lean_deg": "pelvis-neck segment leaning forward from vertical (deg)",
    "arm_swing_pct": "fore-aft range of the wrists relative to the pelvis (% of height)",
    "stride_pct": "fore-aft range of the ankles relative to the pelvis (% of height)",
    "bounce_pct": "vertical range of the pelvis (% of height)",
}


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(n > 0, n, 1.0)


def gait_measures(clip) -> dict:
    """The :data:`MEASURES` of one clip (best one gait cycle or a few).

    Parameters
    ----------
    clip : MotionClip
        A walk of a skeleton whose family is known (pelvis, neck, head, hips, wrists and
        ankles are used).

    Returns
    -------
    dict of str to float
        One value per key of :data:`MEASURES`: seconds, degrees, or percent of the body
        height (the median vertical extent of the joints).

    Raises
    ------
    SkeletonError
        If the family cannot be detected or lacks a joint a measure needs.

    Examples
    --------
    >>> from motion_core import generate_walk
    >>> happy, sad = gait_measures(generate_walk("happy")), gait_measures(generate_walk("sad"))
    >>> happy["arm_swing_pct"] > sad["arm_swing_pct"], sad["head_pitch_deg"] > happy["head_pitch_deg"]
    (True, True)
    """
    jm = joint_map(clip.skeleton, family=clip.metadata.get("family"))
    pos = clip.positions()
    up = np.zeros(3)
    up["xyz".index(clip.up_axis)] = 1.0

    def joint(s):
        return pos[:, jm[s]]

    pelvis, neck, head = joint("pelvis"), joint("neck"), joint("head")
    lateral = joint("left_hip") - joint("right_hip")
    lateral = lateral - (lateral @ up)[:, None] * up
    forward = _unit(np.cross(lateral, up))   # left x up points forward for a right-handed frame
    # all frames share one forward direction: the walk's mean heading
    fwd = _unit(forward.mean(axis=0))
    height = float(np.median(np.ptp(pos @ up, axis=1))) or 1.0

    def pitch(a, b):  # angle of b - a from vertical, towards forward (deg)
        v = b - a
        return float(np.degrees(np.arctan2(np.mean(v @ fwd), np.mean(v @ up))))

    def fore_aft_range(s):
        return float(np.ptp((joint(s) - pelvis) @ fwd))

    wrists = float(np.mean([fore_aft_range("left_wrist"), fore_aft_range("right_wrist")]))
    ankles = float(np.mean([fore_aft_range("left_ankle"), fore_aft_range("right_ankle")]))
    return {"cycle_s": clip.n_frames / clip.fps,
            "head_pitch_deg": pitch(neck, head),
            "trunk_lean_deg": pitch(pelvis, neck),
            "arm_swing_pct": 100 * wrists / height,
            "stride_pct": 100 * ankles / height,
            "bounce_pct": 100 * float(np.ptp(pelvis @ up)) / height}
