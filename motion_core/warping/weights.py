"""DOF weight presets for CoTW (Etemad 2014, Table 4.2), through semantic joints.

Each joint falls in one of the table's rows: global displacement and orientation (the
pelvis and any joint above it), hips (joints between the pelvis and a thigh, like CMU's
``LHipJoint``), thighs, legs (knees), feet, toes, spine, neck, head, shoulders
(clavicles), arms (upper arm and forearm), hands, fingers. Joints without a semantic role
take the row of the nearest semantic ancestor.
"""
from __future__ import annotations

import numpy as np

from .._checks import check_option
from ..families import JointMap, joint_map
from ..skeleton import Skeleton

#: row -> (full, legs/feet, arms/hands), Table 4.2
TABLE_4_2 = {
    "global displacement": (1.0, 1.0, 0.0),
    "global orientation": (1.0, 1.0, 1.0),
    "hips": (1.0, 1.0, 0.0),
    "shoulders": (1.0, 0.0, 1.0),
    "thighs": (1.0, 1.0, 0.0),
    "spine": (1.0, 0.0, 0.5),
    "arms": (1.0, 0.0, 1.0),
    "legs": (1.0, 1.0, 0.0),
    "hands": (1.0, 0.0, 1.0),
    "feet": (1.0, 1.0, 0.0),
    "neck": (1.0, 0.0, 0.0),
    "head": (1.0, 0.0, 0.0),
    "fingers": (0.0, 0.0, 0.0),
    "toes": (0.0, 0.0, 0.0),
}
PRESETS = ("full", "legs", "arms")

_SEMANTIC_ROW = {"spine": "spine", "chest": "spine", "neck": "neck", "head": "head"}
for _side in ("left", "right"):
    _SEMANTIC_ROW.update({f"{_side}_clavicle": "shoulders", f"{_side}_shoulder": "arms",
                          f"{_side}_elbow": "arms", f"{_side}_wrist": "hands", f"{_side}_fingers": "fingers",
                          f"{_side}_hip": "thighs", f"{_side}_knee": "legs", f"{_side}_ankle": "feet",
                          f"{_side}_toe": "toes"})


def joint_rows(skeleton: Skeleton, jmap: JointMap | None = None) -> list[str]:
    """The Table 4.2 row of every joint; the pelvis and joints above it are "global".

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton whose joints are assigned a row of Table 4.2 by their semantic names.
    jmap : JointMap, optional
        Its semantic joints; detected from the names when omitted.

    Returns
    -------
    list of str, length n_joints
        A key of :data:`TABLE_4_2` (without "displacement"/"orientation"), or
        ``"global"``.

    Raises
    ------
    SkeletonError
        If the family cannot be detected or has no pelvis.
    """
    jmap = jmap or joint_map(skeleton)
    by_index = {j: _SEMANTIC_ROW.get(s) for s, j in jmap.joints.items()}
    pelvis = jmap["pelvis"]
    above = set(skeleton.ancestors(pelvis)) | {pelvis}
    hips = {jmap[s] for s in ("left_hip", "right_hip") if s in jmap}
    rows = []
    for j in range(skeleton.n_joints):
        if j in above:
            rows.append("global")
        elif by_index.get(j):
            rows.append(by_index[j])
        elif any(h in skeleton.descendants(j) for h in hips):
            rows.append("hips")
        else:
            anc = next((a for a in skeleton.ancestors(j) if by_index.get(a) or a in above), None)
            rows.append("spine" if anc is None or anc in above else by_index[anc])
    return rows


def weight_preset(skeleton: Skeleton, preset: str = "full", *, jmap: JointMap | None = None) -> np.ndarray:
    """DOF weights ``u`` for ``preset`` ("full", "legs" or "arms"), shape (n_dofs,).

    Position channels of the global joints are "global displacement", their rotations
    "global orientation"; every other channel takes its joint's row.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton whose DOFs get a weight each, by their joint's row of Table 4.2.
    preset : {"full", "legs", "arms"}
        A column of Etemad 2014, Table 4.2.
    jmap : JointMap, optional
        Its semantic joints; detected from the names when omitted.

    Returns
    -------
    ndarray, shape (n_dofs,)

    Raises
    ------
    ParameterError
        If ``preset`` is not one of the three.
    SkeletonError
        If the skeleton's family cannot be detected.

    Examples
    --------
    >>> from motion_core.walker import walker_skeleton
    >>> sk = walker_skeleton()
    >>> u = weight_preset(sk, "legs")
    >>> float(u[sk.dof_index("LeftLeg.Xrotation")]), float(u[sk.dof_index("Head.Xrotation")])
    (1.0, 0.0)
    """
    column = PRESETS.index(check_option("preset", preset, PRESETS))
    rows = joint_rows(skeleton, jmap)
    weights = []
    for j, chans in enumerate(skeleton.channels):
        for c in chans:
            row = rows[j]
            if row == "global":
                row = "global displacement" if c.endswith("position") else "global orientation"
            weights.append(TABLE_4_2[row][column])
    return np.array(weights)
