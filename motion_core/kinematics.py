"""Forward kinematics: joint angles to joint positions, vectorised over frames.

The loop runs over joints (tens), never over frames (thousands): every joint's local
rotations for all frames come from one ``scipy.spatial.transform.Rotation.from_euler``
call, and the chain is composed with batched matrix products.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ._checks import check_array
from .errors import ParameterError
from .skeleton import Skeleton


def local_transforms(skeleton: Skeleton, values: np.ndarray):
    """Per-frame local rotation and translation of every joint.

    Parameters
    ----------
    skeleton : Skeleton
        The joints' hierarchy, offsets and channel order that ``values`` is laid out by.
    values : ndarray, shape (n_frames, n_dofs)
        Channel values: degrees for rotations, skeleton units for positions.

    Returns
    -------
    rotations : ndarray, shape (n_frames, n_joints, 3, 3)
    translations : ndarray, shape (n_frames, n_joints, 3)
        The rest offset, replaced on each axis that has a position channel.

    Raises
    ------
    ParameterError
        If ``values`` is not a finite 2-D array with one column per DOF.
    """
    values = _check_values(skeleton, values)
    n = values.shape[0]
    J = skeleton.n_joints
    rotations = np.empty((n, J, 3, 3))
    translations = np.broadcast_to(skeleton.offsets, (n, J, 3)).copy()
    for j in range(J):
        cols = skeleton.rotation_columns(j)
        if all(c < 0 for c in cols):
            rotations[:, j] = np.eye(3)
        else:
            angles = np.zeros((n, 3))
            for k, c in enumerate(cols):
                if c >= 0:
                    angles[:, k] = values[:, c]
            rotations[:, j] = Rotation.from_euler(skeleton.rotation_orders[j], angles,
                                                  degrees=True).as_matrix()
        if skeleton.axes is not None:
            c = skeleton.axes[j]
            rotations[:, j] = c @ rotations[:, j] @ c.T
        for axis, col in enumerate(skeleton.position_columns(j)):
            if col >= 0:
                translations[:, j, axis] = values[:, col]
    return rotations, translations


def global_transforms(skeleton: Skeleton, values: np.ndarray):
    """World rotation and position of every joint.

    Parameters
    ----------
    skeleton : Skeleton
        The joints' hierarchy, offsets and channel order that ``values`` is laid out by.
    values : ndarray, shape (n_frames, n_dofs)
        Channel values: degrees for rotations, skeleton units for positions.

    Returns
    -------
    rotations : ndarray, shape (n_frames, n_joints, 3, 3)
    positions : ndarray, shape (n_frames, n_joints, 3), skeleton units

    Raises
    ------
    ParameterError
        If ``values`` is not a finite 2-D array with one column per DOF.
    """
    local_r, local_t = local_transforms(skeleton, values)
    world_r = np.empty_like(local_r)
    world_p = np.empty_like(local_t)
    for j, p in enumerate(skeleton.parents):
        if p < 0:
            world_r[:, j] = local_r[:, j]
            world_p[:, j] = local_t[:, j]
        else:
            world_r[:, j] = world_r[:, p] @ local_r[:, j]
            world_p[:, j] = world_p[:, p] + np.einsum("nik,nk->ni", world_r[:, p], local_t[:, j])
    return world_r, world_p


def forward_kinematics(skeleton: Skeleton, values: np.ndarray, *, end_sites: bool = False) -> np.ndarray:
    """Joint positions for every frame.

    Parameters
    ----------
    skeleton : Skeleton
        The joints' hierarchy, offsets and channel order that ``values`` is laid out by.
    values : ndarray, shape (n_frames, n_dofs)
        Channel values: degrees for rotations, skeleton units for positions.
    end_sites : bool
        Also return the tips of ``End Site`` blocks, after the joints, in joint order.

    Returns
    -------
    positions : ndarray, shape (n_frames, n_joints [+ n_end_sites], 3), skeleton units

    Raises
    ------
    ParameterError
        If ``values`` is not a finite 2-D array with one column per DOF.

    Examples
    --------
    A two-joint chain whose root turns 90 degrees about z moves the child from +x to +y:

    >>> sk = Skeleton(names=("a", "b"), parents=(-1, 0), offsets=[[0, 0, 0], [1, 0, 0]],
    ...               channels=(("Zrotation",), ()))
    >>> forward_kinematics(sk, [[90.0]])[0, 1].round(6)
    array([0., 1., 0.])
    """
    world_r, world_p = global_transforms(skeleton, values)
    if not end_sites:
        return world_p
    tips = [world_p[:, j] + world_r[:, j] @ e
            for j, e in enumerate(skeleton.end_sites) if e is not None]
    if not tips:
        return world_p
    return np.concatenate([world_p, np.stack(tips, axis=1)], axis=1)


def end_site_names(skeleton: Skeleton) -> list[str]:
    """Names for the end-site rows that ``forward_kinematics(..., end_sites=True)`` adds.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton whose end sites (the tips of its leaf joints) are named.

    Returns
    -------
    list of str
        ``"<joint>_End"`` for each joint with an end site, in joint order.
    """
    return [f"{skeleton.names[j]}_End" for j, e in enumerate(skeleton.end_sites) if e is not None]


def euler_from_matrices(matrices: np.ndarray, order: str = "ZXY") -> np.ndarray:
    """Intrinsic Euler angles (degrees) of rotation matrices, unwrapped along axis 0.

    Parameters
    ----------
    matrices : ndarray, shape (n_frames, 3, 3)
        One rotation matrix per frame (orthonormal, determinant 1).
    order : str
        Intrinsic order, upper case, as in BVH channel lists.

    Returns
    -------
    angles : ndarray, shape (n_frames, 3), degrees, in the order of ``order``.
    """
    angles = Rotation.from_matrix(matrices).as_euler(order, degrees=True)
    return np.unwrap(angles, period=360.0, axis=0)


def _check_values(skeleton: Skeleton, values) -> np.ndarray:
    arr = check_array("values", values, ndim=2)
    if arr.shape[1] != skeleton.n_dofs:
        raise ParameterError(
            f"values must have one column per DOF ({skeleton.n_dofs}); got {arr.shape[1]}")
    return arr
