"""Which way a walk faces, and turning a clip about the vertical axis.

Takes of one capture session often walk back and forth (Bandai dataset-2 alternates
between about 0 and 180 degrees). Root angles of such takes cannot be averaged or
subtracted: the same lean is a positive angle in one direction and a negative one in
the other. :func:`face` turns a clip to a given heading first (the rotation and
horizontal position of the joint that carries the heading, turned about the vertical
through its mean position), so clips compare like with like.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from .errors import ParameterError
from .families import joint_map


def heading(clip) -> float:
    """Mean facing direction in degrees about the up axis (0 = the first horizontal axis
    after up in right-handed order, e.g. +Z for a Y-up clip), from the hips' left-right
    line over all frames.

    Parameters
    ----------
    clip : MotionClip
        A clip of a skeleton whose family is known (it needs the two hip joints).

    Returns
    -------
    float
        Degrees in ``[-180, 180]``, from the median left-right hip vector.

    Raises
    ------
    SkeletonError
        If the skeleton's family, or its hips, cannot be found.
    ParameterError
        If the hips coincide or lie on a vertical line, so the facing is undefined.

    Examples
    --------
    >>> from motion_core import generate_walk
    >>> walk = generate_walk("neutral", cycles=2)
    >>> round(abs(heading(face(walk, 90.0)) - 90.0), 6)
    0.0
    """
    jm = joint_map(clip.skeleton, family=clip.metadata.get("family"))
    pos = clip.positions()
    up, (a, b) = _axes(clip.up_axis)
    across = np.median(pos[:, jm["left_hip"]] - pos[:, jm["right_hip"]], axis=0)
    forward = np.cross(across, up)   # left x up = forward
    if np.hypot(forward[a], forward[b]) < 1e-12:
        raise ParameterError(f"clip {clip.name!r}: cannot tell which way it faces (the hips coincide or are vertical)")
    return float(np.degrees(np.arctan2(forward[b], forward[a])))


def _axes(up_axis):
    """Up vector and the two horizontal axes (a, b) with a x b = up."""
    u = "xyz".index(up_axis)
    a, b = (u + 1) % 3, (u + 2) % 3
    up = np.zeros(3)
    up[u] = 1.0
    return up, (a, b)


def _turning_joint(clip) -> int:
    """The joint that carries the walk's orientation: the pelvis when it has its own
    rotation channels (Bandai and CMU BVH keep the heading there, under a still dummy
    root), else the root. Turning the joint that holds the heading keeps every take's
    channels meaning the same, so they can be averaged."""
    from .errors import SkeletonError

    sk = clip.skeleton
    try:
        j = joint_map(sk, family=clip.metadata.get("family"))["pelvis"]
        if all(c >= 0 for c in sk.rotation_columns(j)):
            return j
    except SkeletonError:
        pass  # no semantic map: fall back to the root
    roots = [j for j in range(sk.n_joints) if sk.parents[j] < 0]
    if len(roots) != 1:
        raise ParameterError(f"clip {clip.name!r}: turning a skeleton with {len(roots)} roots is not supported")
    return roots[0]


def turn(clip, degrees: float):
    """The clip turned by ``degrees`` about the vertical axis through the turning joint's
    mean horizontal position (:func:`_turning_joint`; it needs all three rotation
    channels).

    Parameters
    ----------
    clip : MotionClip
        The clip to turn; its turning joint needs position and all three rotation channels.
    degrees : float
        Angle of the turn about the up axis (right-handed), degrees.

    Returns
    -------
    MotionClip
        Rotation channels unwrapped; ``metadata["turned_deg"]`` adds ``degrees`` to any
        earlier turn.

    Raises
    ------
    ParameterError
        If the turning joint lacks one of its three rotation channels, the skeleton has
        more than one root (and no usable pelvis), or the joint would have to move along an
        axis for which it has no position channel.
    """
    sk = clip.skeleton
    j = _turning_joint(clip)
    rcols = sk.rotation_columns(j)
    if any(c < 0 for c in rcols):
        raise ParameterError(f"clip {clip.name!r}: turning needs all three rotation channels on "
                             f"{sk.names[j]!r}")
    up, _ = _axes(clip.up_axis)
    yaw = Rotation.from_rotvec(np.radians(degrees) * up)
    order = sk.rotation_orders[j]
    world_r, world_p = clip.global_transforms()
    parent = sk.parents[j]
    wp = Rotation.from_matrix(world_r[:, parent]) if parent >= 0 else Rotation.identity(clip.n_frames)
    pp = world_p[:, parent] if parent >= 0 else np.zeros((clip.n_frames, 3))
    values = clip.values.copy()
    local = Rotation.from_euler(order, values[:, rcols], degrees=True)
    if sk.axes is not None:  # ASF: the channels rotate in the bone's axis frame C
        c = Rotation.from_matrix(sk.axes[j])
        local = c * local * c.inv()
    new = wp.inv() * yaw * wp * local        # world_j' = yaw * world_j
    if sk.axes is not None:
        new = c.inv() * new * c
    values[:, rcols] = new.as_euler(order, degrees=True)
    # the joint's position: turned about the vertical through its mean horizontal place
    here = world_p[:, j]
    centre = here.mean(axis=0)
    centre[np.argmax(up)] = 0.0
    moved_world = yaw.apply(here - centre) + centre
    local_t = wp.inv().apply(moved_world - pp)
    pcols = sk.position_columns(j)
    for k, col in enumerate(pcols):
        if col >= 0:
            values[:, col] = local_t[:, k]
        elif not np.allclose(local_t[:, k], sk.offsets[j][k], atol=1e-6 * (1 + np.abs(local_t).max())):
            raise ParameterError(f"clip {clip.name!r}: {sk.names[j]!r} would have to move on "
                                 f"{'XYZ'[k]} but has no {'XYZ'[k]}position channel")
    from .preparation import unwrap_angles

    meta = dict(clip.metadata, turned_deg=float(degrees) + float(clip.metadata.get("turned_deg", 0.0)))
    return unwrap_angles(clip.with_values(values, metadata=meta))


def face(clip, target_degrees: float, *, tolerance: float = 1.0):
    """The clip turned to face ``target_degrees`` (unchanged if already within
    ``tolerance`` degrees).

    Parameters
    ----------
    clip : MotionClip
        The clip to turn; its heading is measured by :func:`heading`.
    target_degrees : float
        The heading wanted, degrees, as :func:`heading` measures it.
    tolerance : float
        Degrees within which the clip is returned as it is (the same object).

    Returns
    -------
    MotionClip

    Raises
    ------
    SkeletonError, ParameterError
        As :func:`heading` and :func:`turn`.
    """
    delta = (target_degrees - heading(clip) + 180.0) % 360.0 - 180.0
    return clip if abs(delta) < tolerance else turn(clip, delta)
