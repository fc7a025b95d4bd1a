"""Skeletons: joint hierarchy, rest offsets and the channel layout of each joint.

A skeleton is plain data: tuples of names and parent indices, an ``(n_joints, 3)`` array
of rest offsets and, per joint, the channels the frame data holds for it. This follows
the BVH model that the thesis's motion matrix uses (Etemad 2014, Appendix A.2, Eq. A.5):
one column per degree of freedom (DOF).

Conventions (they decide what forward kinematics computes):

* Rotation channels are intrinsic Euler angles in degrees, applied in the order the
  joint's ``rotation_order`` gives (BVH: the order the channels are listed, so
  ``Zrotation Xrotation Yrotation`` means ``R = Rz @ Rx @ Ry``).
* Position channels *replace* the rest offset on their axis (this is what the Bandai
  files need, where every joint's position channels equal its offset, and what bvhio and
  most exporters do; for the usual root with a zero offset both readings agree).
* ``axes`` (optional) is a fixed pre-rotation per joint, as ASF's ``axis`` field: the
  joint's local rotation is ``C @ E @ C.T`` with ``E`` from the channels.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .errors import SkeletonError

POSITION_CHANNELS = ("Xposition", "Yposition", "Zposition")
ROTATION_CHANNELS = ("Xrotation", "Yrotation", "Zrotation")
ALL_CHANNELS = POSITION_CHANNELS + ROTATION_CHANNELS
_CANONICAL = {c.lower(): c for c in ALL_CHANNELS}


def canonical_channel(name: str) -> str | None:
    """Return the canonical spelling of a channel name, or None if it is not one.

    Parameters
    ----------
    name : str
        A channel name in any letter case (``"zROTATION"``).

    Returns
    -------
    str or None
        One of :data:`ALL_CHANNELS`, or None.

    Examples
    --------
    >>> canonical_channel("zROTATION")
    'Zrotation'
    >>> canonical_channel("Xrot") is None
    True
    """
    return _CANONICAL.get(name.lower())


@dataclass(frozen=True, eq=False)
class Skeleton:
    """A joint hierarchy with its channel layout.

    Parameters
    ----------
    names : tuple of str, length n_joints
        Unique joint names; parents come before their children.
    parents : tuple of int, length n_joints
        Index of each joint's parent, -1 for a root.
    offsets : ndarray, shape (n_joints, 3)
        Rest offset of each joint from its parent (skeleton units, e.g. cm).
    channels : tuple of tuple of str
        Per joint, its channels in file order (canonical names, see ``ALL_CHANNELS``).
    rotation_orders : tuple of str, optional
        Per joint, the intrinsic Euler order such as ``"ZXY"``; derived from the order of
        the rotation channels when omitted.
    end_sites : tuple of (ndarray or None), optional
        Per joint, the offset of its ``End Site`` (a leaf's tip) or None.
    axes : ndarray, shape (n_joints, 3, 3), optional
        Fixed pre-rotation of each joint (ASF ``axis``); None means identity.

    Raises
    ------
    SkeletonError
        If names, parents and channels differ in length, a name is repeated, a parent is
        not an earlier joint, a channel is unknown or listed twice for a joint, or a
        rotation order is not a permutation of ``XYZ``.

    Examples
    --------
    >>> sk = Skeleton(names=("hips", "knee"), parents=(-1, 0), offsets=[[0, 0, 0], [0, -40, 0]],
    ...               channels=(("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation",
    ...                          "Yrotation"), ("Xrotation",)))
    >>> sk.n_dofs, sk.rotation_orders
    (7, ('ZXY', 'XZY'))
    >>> sk.dof_names[-1]
    'knee.Xrotation'
    """

    names: tuple
    parents: tuple
    offsets: np.ndarray
    channels: tuple
    rotation_orders: tuple = None
    end_sites: tuple = None
    axes: np.ndarray | None = None
    _dof_start: tuple = field(init=False, repr=False)

    def __post_init__(self):
        names = tuple(str(n) for n in self.names)
        parents = tuple(int(p) for p in self.parents)
        n = len(names)
        offsets = np.asarray(self.offsets, dtype=np.float64).reshape(n, 3).copy()
        offsets.setflags(write=False)
        if len(parents) != n or len(self.channels) != n:
            raise SkeletonError(
                f"names, parents and channels must have one entry per joint; got "
                f"{n}, {len(parents)} and {len(self.channels)}")
        seen = {}
        for i, name in enumerate(names):
            if name in seen:
                raise SkeletonError(f"duplicate joint name {name!r} (joints {seen[name]} and {i})")
            seen[name] = i
        for i, p in enumerate(parents):
            if not -1 <= p < i:
                raise SkeletonError(
                    f"joint {names[i]!r}: parent index must be -1 or an earlier joint; got {p}")
        channels = []
        for i, chans in enumerate(self.channels):
            fixed = []
            for c in chans:
                canon = canonical_channel(c)
                if canon is None:
                    raise SkeletonError(
                        f"joint {names[i]!r}: unknown channel {c!r}; allowed: {', '.join(ALL_CHANNELS)}")
                if canon in fixed:
                    raise SkeletonError(f"joint {names[i]!r}: channel {canon} listed twice")
                fixed.append(canon)
            channels.append(tuple(fixed))
        orders = self.rotation_orders
        if orders is None:
            orders = tuple(_order_from_channels(c) for c in channels)
        orders = tuple(str(o).upper() for o in orders)
        for i, o in enumerate(orders):
            if len(o) != 3 or sorted(o) != ["X", "Y", "Z"]:
                raise SkeletonError(f"joint {names[i]!r}: rotation order must be a permutation of XYZ; got {o!r}")
        end_sites = self.end_sites
        if end_sites is None:
            end_sites = (None,) * n
        end_sites = tuple(None if e is None else np.asarray(e, dtype=np.float64).reshape(3)
                          for e in end_sites)
        axes = self.axes
        if axes is not None:
            axes = np.asarray(axes, dtype=np.float64).reshape(n, 3, 3).copy()
            axes.setflags(write=False)
        starts, total = [], 0
        for c in channels:
            starts.append(total)
            total += len(c)
        for attr, value in (("names", names), ("parents", parents), ("offsets", offsets),
                            ("channels", tuple(channels)), ("rotation_orders", orders),
                            ("end_sites", end_sites), ("axes", axes), ("_dof_start", tuple(starts))):
            object.__setattr__(self, attr, value)

    # -- sizes and names ----------------------------------------------------------------
    @property
    def n_joints(self) -> int:
        return len(self.names)

    @property
    def n_dofs(self) -> int:
        return sum(len(c) for c in self.channels)

    @property
    def dof_names(self) -> list[str]:
        """``"Joint.Channel"`` for every column of the frame data, in file order."""
        return [f"{name}.{c}" for name, chans in zip(self.names, self.channels) for c in chans]

    def index(self, name: str) -> int:
        """Index of the joint called ``name``; the error lists the joints.

        Parameters
        ----------
        name : str
            A joint name (exact spelling).

        Returns
        -------
        int

        Raises
        ------
        SkeletonError
            If there is no joint of that name.
        """
        try:
            return self.names.index(name)
        except ValueError:
            raise SkeletonError(
                f"no joint named {name!r}; joints are: {', '.join(self.names)}") from None

    def dof_index(self, dof_name: str) -> int:
        """Column of ``"Joint.Channel"`` in the frame data.

        Parameters
        ----------
        dof_name : str
            ``"Joint.Channel"``; the channel's letter case does not matter
            (``"LeftKnee.xrotation"``).

        Returns
        -------
        int
            The column in ``values`` of shape (n_frames, n_dofs).

        Raises
        ------
        SkeletonError
            If the joint does not exist or has no such channel.
        """
        joint, _, chan = dof_name.rpartition(".")
        j = self.index(joint)
        canon = canonical_channel(chan)
        if canon not in self.channels[j]:
            raise SkeletonError(
                f"joint {joint!r} has no channel {chan!r}; it has: {', '.join(self.channels[j]) or 'none'}")
        return self._dof_start[j] + self.channels[j].index(canon)

    def joint_columns(self, j: int) -> range:
        """Columns of the frame data that belong to joint ``j``.

        Parameters
        ----------
        j : int
            Joint index.

        Returns
        -------
        range
            Consecutive columns of ``values`` (empty for a joint without channels).
        """
        return range(self._dof_start[j], self._dof_start[j] + len(self.channels[j]))

    def children(self, j: int) -> list[int]:
        """The joints whose parent is ``j``.

        Parameters
        ----------
        j : int
            Joint index.

        Returns
        -------
        list of int
            Their indices, in joint order.
        """
        return [i for i, p in enumerate(self.parents) if p == j]

    def descendants(self, j: int) -> list[int]:
        """Joint ``j`` and every joint below it.

        Parameters
        ----------
        j : int
            Joint index.

        Returns
        -------
        list of int
            ``j`` first, then the joints below it in joint order.
        """
        out = [j]
        for i in range(j + 1, self.n_joints):
            if self.parents[i] in out:
                out.append(i)
        return out

    def ancestors(self, j: int) -> list[int]:
        """Parents of ``j`` from its parent up to the root.

        Parameters
        ----------
        j : int
            Joint index.

        Returns
        -------
        list of int
            Empty for a root.
        """
        out, p = [], self.parents[j]
        while p >= 0:
            out.append(p)
            p = self.parents[p]
        return out

    @property
    def rotation_mask(self) -> np.ndarray:
        """Boolean mask over DOFs, True for rotation channels (degrees)."""
        return np.array([c.endswith("rotation") for chans in self.channels for c in chans], dtype=bool)

    @property
    def position_mask(self) -> np.ndarray:
        """Boolean mask over DOFs, True for position channels (skeleton units)."""
        return ~self.rotation_mask

    def rotation_columns(self, j: int) -> list[int]:
        """For each axis of ``rotation_orders[j]``, its column, or -1 if the joint has none.

        Parameters
        ----------
        j : int
            Joint index.

        Returns
        -------
        list of int, length 3
            Columns of ``values`` in the order of the joint's rotation order.
        """
        start = self._dof_start[j]
        chans = self.channels[j]
        return [start + chans.index(f"{a}rotation") if f"{a}rotation" in chans else -1
                for a in self.rotation_orders[j]]

    def position_columns(self, j: int) -> list[int]:
        """For x, y, z, the joint's position column, or -1 if it has none on that axis.

        Parameters
        ----------
        j : int
            Joint index.

        Returns
        -------
        list of int, length 3
        """
        start = self._dof_start[j]
        chans = self.channels[j]
        return [start + chans.index(c) if c in chans else -1 for c in POSITION_CHANNELS]

    def subset_channels(self, channels_per_joint) -> "Skeleton":
        """A copy with other channel lists (same joints); used when re-expressing data.

        The copy keeps names, parents, offsets and end sites; rotation orders are derived again
        from the new channel lists and the fixed pre-rotations (``axes``) are not kept.

        Parameters
        ----------
        channels_per_joint : sequence of sequence of str
            Per joint, its new channels.

        Returns
        -------
        Skeleton

        Raises
        ------
        SkeletonError
            As the constructor, for channel lists that do not fit the joints.
        """
        return Skeleton(names=self.names, parents=self.parents, offsets=self.offsets,
                        channels=tuple(tuple(c) for c in channels_per_joint),
                        end_sites=self.end_sites, axes=None)


def _order_from_channels(chans) -> str:
    order = [c[0] for c in chans if c.endswith("rotation")]
    for axis in "ZXY":  # fill axes without a channel; they are zero and do not matter
        if axis not in order:
            order.append(axis)
    return "".join(order)
