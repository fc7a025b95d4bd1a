"""Skeleton families: from joint names to semantic joints, body regions and markers.

Each family maps semantic joints (pelvis, spine, chest, neck, head, clavicles,
shoulders, elbows, wrists, fingers, hips, knees, ankles, toes) to candidate joint names,
best first. :func:`detect_family` scores every family against a skeleton's names and
takes the best; a YAML file can override or complete the map (:func:`load_joint_map`).

From semantic joints come the four regions of the additivity study, head/neck (H),
torso (T), arms/hands (A), legs/feet (L) (Etemad 2014, section 5.2.1, Fig. 5.1), and the
17-point point-light marker set (section 5.2.5: three points per arm and per leg, three
on the torso, one each for neck and head).
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass
from typing import Literal

import numpy as np

from .errors import SkeletonError
from .infrastructure.schema import ConfigModel, Str
from .skeleton import Skeleton

SIDES = ("left", "right")
_LIMB_PARTS = ("clavicle", "shoulder", "elbow", "wrist", "fingers", "hip", "knee", "ankle", "toe")
SEMANTIC_JOINTS = ("pelvis", "spine", "chest", "neck", "head") + tuple(
    f"{side}_{part}" for part in _LIMB_PARTS for side in SIDES)

REGIONS = {"H": "head/neck", "T": "torso", "A": "arms/hands", "L": "legs/feet"}
_SEMANTIC_REGION = {"pelvis": "T", "spine": "T", "chest": "T", "neck": "H", "head": "H"}
for _side in SIDES:
    for _part in ("clavicle", "shoulder", "elbow", "wrist", "fingers"):
        _SEMANTIC_REGION[f"{_side}_{_part}"] = "A"
    for _part in ("hip", "knee", "ankle", "toe"):
        _SEMANTIC_REGION[f"{_side}_{_part}"] = "L"

#: The 17 point-light markers in display order (Etemad 2014, 5.2.5).
MARKERS = ("head", "neck", "chest", "spine", "pelvis",
           "left_shoulder", "left_elbow", "left_wrist", "right_shoulder", "right_elbow", "right_wrist",
           "left_hip", "left_knee", "left_ankle", "right_hip", "right_knee", "right_ankle")
#: Stick-figure segments between markers.
STICK_EDGES = (("head", "neck"), ("neck", "chest"), ("chest", "spine"), ("spine", "pelvis"),
               ("neck", "left_shoulder"), ("left_shoulder", "left_elbow"), ("left_elbow", "left_wrist"),
               ("neck", "right_shoulder"), ("right_shoulder", "right_elbow"), ("right_elbow", "right_wrist"),
               ("pelvis", "left_hip"), ("left_hip", "left_knee"), ("left_knee", "left_ankle"),
               ("pelvis", "right_hip"), ("right_hip", "right_knee"), ("right_knee", "right_ankle"))


def _sided(left: dict, right_from=lambda n: n) -> dict:
    out = {}
    for part, names in left.items():
        out[f"left_{part}"] = names
        out[f"right_{part}"] = tuple(right_from(n) for n in names)
    return out


def _lr(name):  # Left* -> Right*, l* -> r*, *_L -> *_R
    if name.startswith("Left"):
        return "Right" + name[4:]
    if name.endswith("_L"):
        return name[:-2] + "_R"
    if name.startswith("L"):
        return "R" + name[1:]
    if name.startswith("l"):
        return "r" + name[1:]
    return name


_ACCLAIM = {"pelvis": ("root",), "spine": ("lowerback",), "chest": ("thorax", "upperback"),
            "neck": ("lowerneck", "upperneck"), "head": ("head",),
            **_sided({"clavicle": ("lclavicle",), "shoulder": ("lhumerus",), "elbow": ("lradius",),
                      "wrist": ("lwrist",), "fingers": ("lhand", "lfingers"), "hip": ("lfemur",),
                      "knee": ("ltibia",), "ankle": ("lfoot",), "toe": ("ltoes",)}, _lr)}

#: semantic joint -> candidate joint names (best first), per family
FAMILIES = {
    "bandai": {"pelvis": ("Hips",), "spine": ("Spine",), "chest": ("Chest",), "neck": ("Neck",),
               "head": ("Head",),
               **_sided({"clavicle": ("Shoulder_L",), "shoulder": ("UpperArm_L",), "elbow": ("LowerArm_L",),
                         "wrist": ("Hand_L",), "hip": ("UpperLeg_L",), "knee": ("LowerLeg_L",),
                         "ankle": ("Foot_L",), "toe": ("Toes_L",)}, _lr)},
    "cmu_asf": _ACCLAIM,
    "hdm05": _ACCLAIM,  # HDM05 uses the same Acclaim bone names as CMU
    "cmu_bvh": {"pelvis": ("Hips",), "spine": ("LowerBack", "Spine"), "chest": ("Spine1",),
                "neck": ("Neck", "Neck1"), "head": ("Head",),
                **_sided({"clavicle": ("LeftShoulder",), "shoulder": ("LeftArm",), "elbow": ("LeftForeArm",),
                          "wrist": ("LeftHand",), "fingers": ("LeftFingerBase", "LeftHandIndex1"),
                          "hip": ("LeftUpLeg",), "knee": ("LeftLeg",), "ankle": ("LeftFoot",),
                          "toe": ("LeftToeBase",)}, _lr)},
    "common_bvh": {"pelvis": ("Hips", "Pelvis", "Root"), "spine": ("Spine", "Spine1"),
                   "chest": ("Chest", "Spine2", "Spine1", "Chest2", "UpperChest"),
                   "neck": ("Neck", "Neck1"), "head": ("Head",),
                   **_sided({"clavicle": ("LeftShoulder", "LeftCollar", "LeftClavicle"),
                             "shoulder": ("LeftArm", "LeftUpArm", "LeftUpperArm"),
                             "elbow": ("LeftForeArm", "LeftLowArm", "LeftLowerArm"),
                             "wrist": ("LeftHand", "LeftWrist"),
                             "fingers": ("LeftHandIndex1", "LeftFingerBase", "LeftHandMiddle1"),
                             "hip": ("LeftUpLeg", "LeftThigh", "LeftUpperLeg"),
                             "knee": ("LeftLeg", "LeftLowLeg", "LeftShin", "LeftLowerLeg", "LeftKnee"),
                             "ankle": ("LeftFoot", "LeftAnkle"),
                             "toe": ("LeftToeBase", "LeftToe", "LeftToes")}, _lr)},
    "anatomical_bvh": {"pelvis": ("Hips", "Pelvis", "Root"), "spine": ("Spine", "Abdomen"),
                       "chest": ("Chest", "Chest2", "Thorax", "Spine1"), "neck": ("Neck",), "head": ("Head",),
                       **_sided({"clavicle": ("LeftCollar", "LeftClavicle"), "shoulder": ("LeftShoulder",),
                                 "elbow": ("LeftElbow",), "wrist": ("LeftWrist",),
                                 "fingers": ("LeftHand", "LeftFingers"), "hip": ("LeftHip",),
                                 "knee": ("LeftKnee",), "ankle": ("LeftAnkle",), "toe": ("LeftToe", "LeftToes")},
                                _lr)},
}
#: families whose maps are the same, and how to report them when detected by name alone
_ALIASES = {"hdm05": "cmu_asf"}
_REQUIRED = ("pelvis", "head", "left_hip", "right_hip", "left_knee", "right_knee", "left_shoulder",
             "right_shoulder")


def _normalise(name: str) -> str:
    """Strip namespaces such as ``mixamorig:`` and ``Bip01 `` and compare case-blind."""
    name = name.rsplit(":", 1)[-1].rsplit("|", 1)[-1]
    name = re.sub(r"^(bip0?1|mixamorig|character\d*|skel)[ _]?", "", name, flags=re.IGNORECASE)
    return name.lower()


@dataclass(frozen=True)
class JointMap:
    """Semantic joints of one skeleton.

    Attributes
    ----------
    family : str
        Detected or given family name (``"custom"`` for a YAML map without one).
    joints : dict
        Semantic joint -> index into the skeleton's joints (only those found).
    skeleton : Skeleton
    """

    family: str
    joints: dict
    skeleton: Skeleton

    def __getitem__(self, semantic: str) -> int:
        if semantic not in SEMANTIC_JOINTS:
            raise SkeletonError(f"unknown semantic joint {semantic!r}; allowed: {', '.join(SEMANTIC_JOINTS)}")
        try:
            return self.joints[semantic]
        except KeyError:
            raise SkeletonError(f"skeleton family {self.family!r} has no joint for {semantic!r}; "
                                f"give it in a joint-map YAML file") from None

    def __contains__(self, semantic: str) -> bool:
        return semantic in self.joints

    def name(self, semantic: str) -> str:
        """The skeleton's name of a semantic joint.

        Parameters
        ----------
        semantic : str
            One of ``SEMANTIC_JOINTS`` (``"left_knee"``).

        Returns
        -------
        str

        Raises
        ------
        SkeletonError
            If ``semantic`` is not a semantic joint or this map has no joint for it.
        """
        return self.skeleton.names[self[semantic]]

    def joint_regions(self) -> dict:
        """Joint index -> region letter (H, T, A, L) or None for joints above the pelvis.

        Semantic joints take their own region. Any other joint takes the region shared by
        every semantic joint below it (an ``LHipJoint`` above the femur is a leg joint);
        if those differ or there are none, it takes its nearest semantic ancestor's.
        """
        sk = self.skeleton
        region = {j: _SEMANTIC_REGION[s] for s, j in self.joints.items()}
        pelvis = self.joints.get("pelvis")
        above = set(sk.ancestors(pelvis)) if pelvis is not None else set()
        out = {}
        for j in range(sk.n_joints):
            if j in region:
                out[j] = region[j]
            elif j in above:
                out[j] = None
            else:
                below = {region[d] for d in sk.descendants(j) if d in region}
                if len(below) == 1:
                    out[j] = below.pop()
                else:
                    anc = next((a for a in sk.ancestors(j) if a in region), None)
                    out[j] = region.get(anc)
        return out

    def regions(self) -> dict:
        """Region letter -> list of joint names, for H, T, A and L."""
        out = {r: [] for r in REGIONS}
        for j, r in self.joint_regions().items():
            if r is not None:
                out[r].append(self.skeleton.names[j])
        return out

    def region_dofs(self, region: str) -> np.ndarray:
        """Boolean mask over the skeleton's DOFs for one region's joints.

        Parameters
        ----------
        region : {"H", "T", "A", "L"}
            Head/neck, torso, arms/hands or legs/feet (Etemad 2014, section 5.2.1); joints
            are assigned as :meth:`joint_regions` says.

        Returns
        -------
        ndarray of bool, shape (n_dofs,)

        Raises
        ------
        SkeletonError
            If ``region`` is not one of the four letters.
        """
        if region not in REGIONS:
            raise SkeletonError(f"unknown region {region!r}; allowed: {', '.join(REGIONS)}")
        regions = self.joint_regions()
        mask = np.zeros(self.skeleton.n_dofs, dtype=bool)
        for j, r in regions.items():
            if r == region:
                mask[list(self.skeleton.joint_columns(j))] = True
        return mask


def _resolve(skeleton: Skeleton, table: dict) -> dict:
    lookup = {}
    for i, n in enumerate(skeleton.names):
        lookup.setdefault(_normalise(n), i)
    found = {}
    for semantic, candidates in table.items():
        for cand in candidates:
            j = lookup.get(_normalise(cand))
            if j is not None and j not in found.values():
                found[semantic] = j
                break
    return found


def detect_family(skeleton: Skeleton) -> JointMap:
    """Find the family whose names fit the skeleton best.

    Joint names are compared without letter case and without namespaces such as
    ``mixamorig:`` or ``Bip01``. The family that finds most of the required joints wins,
    then the one that finds most joints in all.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton whose joint names are compared with each family's (:data:`FAMILIES`:
        Bandai, CMU's ASF, ...).

    Returns
    -------
    JointMap

    Raises
    ------
    SkeletonError
        If no family finds the joints every later step needs (pelvis, head, hips, knees,
        shoulders); the message lists them and says how to give a YAML map.

    Examples
    --------
    >>> from motion_core.walker import walker_skeleton
    >>> jmap = detect_family(walker_skeleton())
    >>> jmap.family, jmap.name("left_knee")
    ('common_bvh', 'LeftLeg')
    """
    best = None
    for family, table in FAMILIES.items():
        if family in _ALIASES:
            continue
        found = _resolve(skeleton, table)
        # prefer the family with more required joints, then more joints in all
        score = (sum(r in found for r in _REQUIRED), len(found))
        if best is None or score > best[0]:
            best = (score, family, found)
    (n_required, _), family, found = best
    if n_required < len(_REQUIRED):
        missing = [r for r in _REQUIRED if r not in found]
        raise SkeletonError(
            f"cannot tell the skeleton family from its joint names (closest: {family!r}, missing "
            f"{', '.join(missing)}); joints are: {', '.join(skeleton.names)}. Give a joint map "
            f"in YAML (see motion_core.families.load_joint_map)")
    return JointMap(family=family, joints=found, skeleton=skeleton)


def joint_map(skeleton: Skeleton, *, family: str | None = None,
              overrides: dict | str | os.PathLike | None = None) -> JointMap:
    """Semantic joints of ``skeleton``: detected, or of a named family, plus overrides.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton to map; its joint names are what the semantic joints resolve to.
    family : str, optional
        One of ``FAMILIES``, or ``"custom"`` (only the overrides); detected from the names
        when omitted.
    overrides : dict or path, optional
        Semantic joint -> joint name (None removes the joint), or a YAML file (see
        :func:`load_joint_map`) whose ``family`` is used when ``family`` is not given. When
        detection fails, overrides alone make a ``"custom"`` map.

    Returns
    -------
    JointMap

    Raises
    ------
    SkeletonError
        If the family is unknown, detection fails without overrides, an override names an
        unknown semantic joint or a joint the skeleton lacks.
    ConfigError
        If an overrides file is not a valid joint map.
    """
    if isinstance(overrides, (str, os.PathLike)):
        spec = load_joint_map(overrides)
        family = family or spec.get("family")
        overrides = spec["joints"]
    overrides = dict(overrides or {})
    if family is not None and family != "custom":
        if family not in FAMILIES:
            raise SkeletonError(f"unknown family {family!r}; allowed: {', '.join(FAMILIES)}, custom")
        base = JointMap(family, _resolve(skeleton, FAMILIES[family]), skeleton)
    elif overrides and family == "custom":
        base = JointMap("custom", {}, skeleton)
    else:
        try:
            base = detect_family(skeleton)
        except SkeletonError:
            if not overrides:
                raise
            base = JointMap("custom", {}, skeleton)
    joints = dict(base.joints)
    for semantic, name in overrides.items():
        if semantic not in SEMANTIC_JOINTS:
            raise SkeletonError(f"joint map: unknown semantic joint {semantic!r}; allowed: "
                                f"{', '.join(SEMANTIC_JOINTS)}")
        if name is None:
            joints.pop(semantic, None)
            continue
        joints[semantic] = skeleton.index(str(name))
    return JointMap(base.family if not overrides or base.joints else "custom", joints, skeleton)


class JointMapFile(ConfigModel):
    """A joint map in YAML: the family it starts from and joint names per semantic joint
    (``null`` for a joint the skeleton lacks)."""

    family: Literal[(*FAMILIES, "custom")] | None = None
    joints: dict[Literal[SEMANTIC_JOINTS], Str | None]


def load_joint_map(path: str | os.PathLike) -> dict:
    """Read a joint-map YAML file.

    The file holds an optional ``family`` and a ``joints`` mapping from semantic joint to
    joint name (``null`` removes a joint the family would have found)::

        family: common_bvh
        joints:
          chest: Spine3
          left_toe: null

    Parameters
    ----------
    path : str or path-like
        A YAML mapping of semantic joints (hips, knees, ...) to the skeleton's joint names;
        see ``affectlab schema joint-map``.

    Returns
    -------
    dict
        ``{"family": str or None, "joints": dict}``.

    Raises
    ------
    ConfigError
        If the file cannot be read or breaks the format (unknown family or semantic joint,
        unknown key); the message names the file, line and key.
    """
    from .infrastructure.schema import load_config

    spec = load_config(JointMapFile, path, "joint map")
    return {"family": spec.family, "joints": dict(spec.joints)}


def marker_positions(positions: np.ndarray, jmap: JointMap, *, end_site_positions: dict | None = None):
    """The 17 point-light markers from joint positions.

    Parameters
    ----------
    positions : ndarray, shape (n_frames, n_joints, 3)
        Joint positions, skeleton units.
    jmap : JointMap
        Which joint of the skeleton each semantic joint is (:func:`joint_map`), so that each
        marker is placed on its joint.
    end_site_positions : dict, optional
        Joint index -> (n_frames, 3) tip positions; a head tip, when given and away from
        the head joint, is used for the head marker (the top of the head reads better).

    Returns
    -------
    markers : ndarray, shape (n_frames, 17, 3), in the order of ``MARKERS``
        A missing ``spine`` is the midpoint of pelvis and chest, a missing ``chest`` the
        midpoint of spine (or pelvis) and neck.

    Raises
    ------
    SkeletonError
        If the map lacks a joint a marker needs.
    """
    def joint(s):
        return positions[:, jmap[s]]

    out = {}
    for s in MARKERS:
        if s in jmap:
            out[s] = joint(s)
    if "chest" not in out:
        lower = out.get("spine", joint("pelvis"))
        out["chest"] = 0.5 * (lower + joint("neck"))
    if "spine" not in out:
        out["spine"] = 0.5 * (joint("pelvis") + out["chest"])
    if end_site_positions and jmap["head"] in end_site_positions:
        tip = end_site_positions[jmap["head"]]
        if np.linalg.norm(tip - out["head"], axis=-1).max() > 1e-9:
            out["head"] = tip
    missing = [s for s in MARKERS if s not in out]
    if missing:
        raise SkeletonError(f"family {jmap.family!r}: no joint for markers {', '.join(missing)}")
    return np.stack([out[s] for s in MARKERS], axis=1)
