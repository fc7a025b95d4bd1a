"""Default RBF feature sets for six themes, from Etemad (2014), Table 7.4.

**A starting point for experts, not the thesis's values.** The thesis publishes which
joint, axis and direction its animators edited most (Table 7.4) and the feature shapes
(Fig. 7.9), but not the RBF parameters. Each entry below keeps the table's wording and
adds our reading of it in anatomical terms, because the thesis's X/Y/Z axes belong to its
own skeleton:

* thesis ``Y`` tilts of the head, neck, torso and shoulders are forward/back bends
  ("tilted along -Y": looks down, slumps, shoulders drop); ``Z`` tilts of midline joints
  are sideways; ``X`` tilts of paired leg joints are in the frontal plane (inward or
  outward, mirrored left and right, as the table's "R along +X, L along -X");
* "increased/decreased swing" scales the joint's own oscillation in the plane named;
* the channel for a plane is found from the skeleton's geometry (the one whose rotation
  axis lies closest to the plane's normal at the neutral's mean pose), since exporters
  give joints different local axes.

Amplitude rule (documented so experts can change it):

* **tilt** (shape type 1): one broad RBF, ``mu = 0.5``, ``sigma = 0.5`` cycle, amplitude
  ``TILT_DEG`` (8 degrees for head, neck, torso, pelvis and clavicles, 5 for limb joints);
  its sign comes from the skeleton: the channel is turned until the joint's child moves
  the named way (forward, down, inward...) in the walker's frame;
* **swing** (shape type 4): two RBFs of ``sigma = 0.1`` cycle at the times of the neutral
  DOF's maximum and minimum, of amplitude ``SWING_FRACTION`` (40%) of half its range
  (at least 3 degrees), with the signs that widen (increased) or narrow (decreased) the
  swing.

With ``w = 1`` a set thus tilts by 5-8 degrees and changes swings by 40%; the study's
weights ``w`` scale that.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._checks import check_option
from ..errors import ParameterError
from ..families import joint_map
from .rbf import RBF, Feature, FeatureSet

THEMES = ("happy", "sad", "energetic", "tired", "feminine", "masculine")
TILT_DEG = {"midline": 8.0, "limb": 5.0}
SWING_FRACTION = 0.4
TILT_SIGMA, SWING_SIGMA = 0.5, 0.1

# (thesis text, joint, kind, plane, direction)
#   joint: a semantic joint, or a limb part applied to both sides ("shoulder", "knee"...)
#   kind: tilt | more | less;  plane: flex (sagittal) | abd (frontal) | twist (transverse)
#   direction (tilts): forward, backward, up, down, left, right, inward, outward
TABLE_7_4 = {
    "happy": [
        ("Shoulders: increased swing along Z", "shoulder", "more", "flex", None),
        ("Wrists: increased swing along Z", "wrist", "more", "flex", None),
        ("Knees: increased swing along Y", "knee", "more", "flex", None),
        ("Head: increased swing along X", "head", "more", "abd", None),
        ("Wrists: increased swing along X", "wrist", "more", "abd", None),
        ("Hip: increased swing along X", "pelvis", "more", "abd", None),
        ("Knees: increased swing along X", "knee", "more", "abd", None),
        ("Neck: tilted along +Y", "neck", "tilt", "flex", "backward"),
        ("Head: tilted along +Y", "head", "tilt", "flex", "backward"),
        ("Head: tilted along -Z", "head", "tilt", "abd", "right"),
    ],
    "sad": [
        ("Shoulders: tilted along -Y", "clavicle", "tilt", "abd", "down"),
        ("Head: tilted along -Y", "head", "tilt", "flex", "forward"),
        ("Neck: tilted along -Y", "neck", "tilt", "flex", "forward"),
        ("Shoulders: decreased swing along Z", "shoulder", "less", "flex", None),
        ("Wrists: decreased swing along Y", "wrist", "less", "flex", None),
        ("Torso U: tilted along -Y", "chest", "tilt", "flex", "forward"),
        ("Head: tilted along +Z", "head", "tilt", "abd", "left"),
        ("Neck: tilted along +Z", "neck", "tilt", "abd", "left"),
        ("Elbows: tilted along -Y", "elbow", "tilt", "flex", "down"),
        ("Hip: tilted along -Y", "pelvis", "tilt", "flex", "forward"),
    ],
    "energetic": [
        ("Knees: increased swing along Y", "knee", "more", "flex", None),
        ("Head: tilted along +Y", "head", "tilt", "flex", "backward"),
        ("Elbows: increased swing along X", "elbow", "more", "flex", None),
        ("Elbows: increased swing along Z", "elbow", "more", "abd", None),
        ("Shoulders: increased swing along Y", "shoulder", "more", "abd", None),
        ("Shoulders: increased swing along Z", "shoulder", "more", "flex", None),
        ("Wrists: increased swing along Z", "wrist", "more", "flex", None),
        ("Wrists: increased swing along X", "wrist", "more", "abd", None),
        ("Thighs: increased swing along Z", "hip", "more", "flex", None),
        ("Thighs: increased swing along Y", "hip", "more", "abd", None),
    ],
    "tired": [
        ("Shoulders: tilted along -Y", "clavicle", "tilt", "abd", "down"),
        ("Head: tilted along -Y", "head", "tilt", "flex", "forward"),
        ("Ankles: decreased swing along Z", "ankle", "less", "flex", None),
        ("Head: tilted along +Z", "head", "tilt", "abd", "left"),
        ("Wrists: tilted along -Y", "wrist", "tilt", "flex", "down"),
        ("Ankles: decreased swing along Y", "ankle", "less", "abd", None),
        ("Neck: tilted along -Y", "neck", "tilt", "flex", "forward"),
        ("Neck: tilted along +Z", "neck", "tilt", "abd", "left"),
        ("Torso L: tilted along +Z", "spine", "tilt", "abd", "left"),
        ("Torso U: tilted along +Z", "chest", "tilt", "abd", "left"),
    ],
    "feminine": [
        ("Hip: increased swing along X", "pelvis", "more", "abd", None),
        ("Ankles: tilted, R along +X, L along -X", "ankle", "tilt", "abd", "inward"),
        ("Knees: tilted, R along +X, L along -X", "knee", "tilt", "abd", "inward"),
        ("Torso L: increased swing along X", "spine", "more", "abd", None),
        ("Thighs: tilted, R along +X, L along -X", "hip", "tilt", "abd", "inward"),
        ("Torso U: increased swing along X", "chest", "more", "abd", None),
        ("Thighs: increased swing along Y", "hip", "more", "flex", None),
        ("Shoulders: tilted along -Y", "clavicle", "tilt", "abd", "down"),
        ("Elbows: increased swing along X", "elbow", "more", "flex", None),
        ("Wrists: increased swing along X", "wrist", "more", "abd", None),
    ],
    "masculine": [
        ("Shoulders: increased swing along Z", "shoulder", "more", "flex", None),
        ("Knees: tilted, R along -X, L along +X", "knee", "tilt", "abd", "outward"),
        ("Ankles: tilted, R along -X, L along +X", "ankle", "tilt", "abd", "outward"),
        ("Elbows: tilted, R along -X, L along +X", "elbow", "tilt", "abd", "outward"),
        ("Ankles: increased swing along Y", "ankle", "more", "flex", None),
        ("Knees: increased swing along Y", "knee", "more", "flex", None),
        ("Head: increased swing along Z", "head", "more", "twist", None),
        ("Neck: increased swing along Z", "neck", "more", "twist", None),
        ("Shoulders: increased swing along Z (second edit)", "shoulder", "more", "twist", None),
        ("Elbows: increased swing along Z", "elbow", "more", "twist", None),
    ],
}
_MIDLINE = ("pelvis", "spine", "chest", "neck", "head")


PLANES = {"flex": "flexion", "abd": "abduction", "twist": "twist"}
"""Anatomical names of the three rotation planes: flexion turns a joint in the sagittal
plane (about the body's left-right axis), abduction in the frontal plane (about the
forward axis), twist in the transverse plane (about the vertical)."""


@dataclass(frozen=True)
class BodyAxes:
    """Unit vectors of the walker's frame (world coordinates): ``lateral`` points to the
    walker's left, ``forward`` the way it faces.

    Parameters
    ----------
    up, forward, lateral : ndarray, shape (3,)
    """

    up: np.ndarray
    forward: np.ndarray
    lateral: np.ndarray

    def normal(self, plane: str) -> np.ndarray:
        """The rotation axis that turns a joint in ``plane`` (flex, abd or twist).

        Parameters
        ----------
        plane : {"flex", "abd", "twist"}
            flex: flexion and extension (sagittal plane); abd: abduction and adduction
            (frontal plane); twist: rotation about the limb (transverse plane).

        Returns
        -------
        ndarray, shape (3,)
            ``lateral``, ``forward`` or ``up``.

        Raises
        ------
        ParameterError
            If ``plane`` is not one of the three.
        """
        return {"flex": self.lateral, "abd": self.forward, "twist": self.up}[check_option("plane", plane, PLANES)]


def body_axes(clip, jm=None) -> BodyAxes:
    """The walker's frame of ``clip``: up from the clip, left from the hips' mean line.

    Parameters
    ----------
    clip : MotionClip
        A walk on a skeleton with semantic hips.
    jm : JointMap, optional
        The skeleton's semantic joints; detected when omitted.

    Returns
    -------
    BodyAxes
        ``forward = lateral x up``.

    Raises
    ------
    SkeletonError
        If the family cannot be detected or lacks the hips.
    """
    jm = jm or joint_map(clip.skeleton, family=clip.metadata.get("family"))
    up = np.zeros(3)
    up["xyz".index(clip.up_axis)] = 1.0
    pos = clip.positions()
    lateral = (pos[:, jm["left_hip"]] - pos[:, jm["right_hip"]]).mean(axis=0)
    lateral -= (lateral @ up) * up
    lateral /= np.linalg.norm(lateral) or 1.0
    return BodyAxes(up, np.cross(lateral, up), lateral)


def anatomical_channel(clip, j: int, plane: str, axes: BodyAxes | None = None) -> str | None:
    """The rotation channel (DOF name) of joint ``j`` that turns it in ``plane`` at the
    clip's mean pose: the one whose world rotation axis lies closest to the plane's
    normal; None for a joint without rotation channels. Skeletons differ in their local
    axes (Bandai's hips lie rolled by 90 degrees), so the channel letters cannot be
    assumed; the geometry decides. Near gimbal lock two planes may name one channel.

    Parameters
    ----------
    clip : MotionClip
        A clip on the skeleton, whose mean pose sets the joints' world axes.
    j : int
        Joint index.
    plane : {"flex", "abd", "twist"}
        flex: flexion and extension; abd: abduction and adduction; twist: rotation about the
        limb.
    axes : BodyAxes, optional
        The walker's frame; :func:`body_axes` of the clip when omitted.

    Returns
    -------
    str or None
        ``"Joint.Channel"``.

    Raises
    ------
    ParameterError
        If ``plane`` is not allowed.
    """
    from scipy.spatial.transform import Rotation

    from ..kinematics import global_transforms

    sk = clip.skeleton
    normal = (axes or body_axes(clip)).normal(plane)
    base = clip.values.mean(axis=0, keepdims=True)
    r0 = global_transforms(sk, base)[0][0, j]
    best, score = None, -1.0
    for col in sk.rotation_columns(j):
        if col < 0:
            continue
        probe = base.copy()
        probe[0, col] += 1.0
        r1 = global_transforms(sk, probe)[0][0, j]
        axis = Rotation.from_matrix(r1 @ r0.T).as_rotvec()
        axis /= np.linalg.norm(axis) or 1.0
        if abs(axis @ normal) > score:
            best, score = sk.dof_names[col], abs(axis @ normal)
    return best


def anatomical_channels(clip, *, family: str | None = None) -> dict:
    """Joint name -> {plane: DOF name} for every joint with rotation channels (the
    mapping the default sets and the expert editor share).

    Parameters
    ----------
    clip : MotionClip
        A clip whose mean pose is used (best a neutral walk or cycle).
    family : str, optional
        The skeleton family; the clip's ``metadata["family"]`` or detection when omitted.

    Returns
    -------
    dict of str to dict
        Joint name -> ``{"flex": dof, "abd": dof, "twist": dof}``.

    Raises
    ------
    SkeletonError
        If the family cannot be found or lacks the hips.

    Examples
    --------
    >>> from motion_core import generate_walk
    >>> anatomical_channels(generate_walk("neutral", cycles=1))["LeftArm"]
    {'flex': 'LeftArm.Xrotation', 'abd': 'LeftArm.Zrotation', 'twist': 'LeftArm.Yrotation'}
    """
    sk = clip.skeleton
    axes = body_axes(clip, joint_map(sk, family=family or clip.metadata.get("family")))
    return {sk.names[j]: {plane: anatomical_channel(clip, j, plane, axes) for plane in PLANES}
            for j in range(sk.n_joints) if any(c >= 0 for c in sk.rotation_columns(j))}


def _tip(skeleton, j):
    kids = skeleton.children(j)
    return kids[0] if kids else None


def _directions(axes: BodyAxes, semantic: str) -> dict:
    side = -1.0 if semantic.startswith("right_") else 1.0
    return {"forward": axes.forward, "backward": -axes.forward, "up": axes.up, "down": -axes.up,
            "left": axes.lateral, "right": -axes.lateral, "outward": side * axes.lateral,
            "inward": -side * axes.lateral}


def _child_move(clip, j: int, dof: str, degrees: float):
    """World displacement of joint ``j``'s first child (or, for a leaf, its end site)
    when ``dof`` turns by ``degrees`` at the clip's mean pose; None if it has neither."""
    from ..kinematics import forward_kinematics

    sk = clip.skeleton
    tip = _tip(sk, j)
    if tip is None:
        if sk.end_sites[j] is None:
            return None
        tip = sk.n_joints + sum(e is not None for e in sk.end_sites[:j])
    base = clip.values.mean(axis=0, keepdims=True)
    probe = base.copy()
    probe[0, sk.dof_index(dof)] += degrees
    return (forward_kinematics(sk, probe, end_sites=True) - forward_kinematics(sk, base, end_sites=True))[0, tip]


def _tilt_sign(clip, jm, semantic, dof, direction, axes: BodyAxes):
    """+1 or -1: the channel sign that moves the joint's child the named way."""
    move = _child_move(clip, jm[semantic], dof, 5.0)
    if move is None:
        return 1.0
    along = float(move @ _directions(axes, semantic)[direction])
    if abs(along) < 1e-9:
        return 1.0
    return 1.0 if along > 0 else -1.0


def tilt_direction(clip, j: int, dof: str, degrees: float, *, semantic: str = "", axes: BodyAxes | None = None) -> str:
    """The way (forward, backward, up, down, and left/right or, for a sided joint,
    inward/outward) that turning ``dof`` by ``degrees`` moves joint ``j``'s child most:
    the words of Table 7.4's "tilted" entries; "" for a leaf joint.

    Parameters
    ----------
    clip : MotionClip
        Its mean pose is turned.
    j : int
        Joint index.
    dof : str
        One of the joint's rotation DOFs, ``"Joint.Channel"``.
    degrees : float
        The turn, degrees (its sign decides the answer).
    semantic : str
        The joint's semantic name; ``"left_..."`` and ``"right_..."`` ask for inward and
        outward instead of left and right.
    axes : BodyAxes, optional
        The walker's frame; :func:`body_axes` of the clip when omitted.

    Returns
    -------
    str
        A leaf without an end site, or a turn that moves nothing, gives "".
    """
    move = _child_move(clip, j, dof, degrees)
    if move is None or not np.any(move):
        return ""
    ways = _directions(axes or body_axes(clip), semantic)
    if semantic.startswith(("left_", "right_")):
        ways = {k: v for k, v in ways.items() if k not in ("left", "right")}
    else:
        ways = {k: v for k, v in ways.items() if k not in ("inward", "outward")}
    return max(ways, key=lambda k: float(move @ ways[k]))


def default_feature_set(theme: str, neutral, *, family: str | None = None) -> FeatureSet:
    """The default :class:`FeatureSet` of ``theme`` for the skeleton and timing of
    ``neutral`` (best a neutral average cycle), ranked as Table 7.4.

    Parameters
    ----------
    theme : {"happy", "sad", "energetic", "tired", "feminine", "masculine"}
        The style whose default features (Table 7.4) are wanted.
    neutral : MotionClip
        Sets the channels (:func:`anatomical_channel`), the tilt signs and the times and
        amplitudes of the swings.
    family : str, optional
        The skeleton family; the clip's ``metadata["family"]`` or detection when omitted.

    Returns
    -------
    FeatureSet
        One feature per table entry and side found, labelled with the table's words;
        ``metadata["skipped"]`` lists entries the skeleton has no joint or channel for.

    Raises
    ------
    ParameterError
        If ``theme`` is unknown or no entry's joint is in the skeleton.
    SkeletonError
        If the family cannot be found or lacks the hips.

    See Also
    --------
    motion_core.style.rbf.synthesise : Adds the set to a clip.
    motion_core.style.rbf.aggregate : A set from expert sets instead.

    References
    ----------
    .. [1] Etemad 2014, sections 7.6.2-7.6.3, Tables 7.3-7.4: S. A. Etemad,
       *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> from motion_core import generate_walk
    >>> fs = default_feature_set("sad", generate_walk("neutral", cycles=1))
    >>> fs.entries()[:2], fs.metadata["starting_point"]
    (['Shoulders: tilted along -Y', 'Head: tilted along -Y'], True)
    """
    check_option("theme", theme, THEMES)
    sk = neutral.skeleton
    jm = joint_map(sk, family=family or neutral.metadata.get("family"))
    axes = body_axes(neutral, jm)
    t = np.arange(neutral.n_frames) / neutral.n_frames
    features, skipped = [], []
    for text, joint, kind, plane, direction in TABLE_7_4[theme]:
        semantics = [joint] if joint in _MIDLINE else [f"left_{joint}", f"right_{joint}"]
        for semantic in semantics:
            if semantic not in jm:
                skipped.append(f"{text} ({semantic}: no such joint)")
                continue
            dof = anatomical_channel(neutral, jm[semantic], plane, axes)
            if dof is None:
                skipped.append(f"{text} ({jm.name(semantic)}: no rotation channel)")
                continue
            if kind == "tilt":
                amp = TILT_DEG["midline" if joint in _MIDLINE or joint == "clavicle" else "limb"]
                sign = _tilt_sign(neutral, jm, semantic, dof, direction, axes)
                rbfs = (RBF(sign * amp, 0.5, TILT_SIGMA ** 2),)
            else:
                y = neutral.values[:, neutral.dof_names.index(dof)]
                half = max(3.0, 0.5 * float(np.ptp(y)))
                a = SWING_FRACTION * half * (1.0 if kind == "more" else -1.0)
                rbfs = tuple(sorted((RBF(a, float(t[int(np.argmax(y))]), SWING_SIGMA ** 2),
                                     RBF(-a, float(t[int(np.argmin(y))]), SWING_SIGMA ** 2)), key=lambda r: r.mu))
            features.append(Feature(dof, rbfs, text))
    if not features:
        raise ParameterError(f"theme {theme!r}: none of Table 7.4's joints was found in the skeleton "
                             f"({', '.join(skipped[:3])}, ...)")
    return FeatureSet(theme, tuple(features), {
        "source": "Etemad (2014) Table 7.4 joints and directions; amplitudes by affectlab's documented rule",
        "starting_point": True, "skipped": skipped, "neutral": neutral.name})
