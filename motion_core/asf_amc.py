"""Acclaim ASF skeletons and AMC motions (the CMU and HDM05 format).

The ASF gives each bone a direction and length in the global rest frame, an ``axis``
(a fixed local frame, Euler angles in the order the line names) and the DOFs it has; the
AMC gives, per frame, the values of those DOFs. A bone's world rotation is
``R_parent @ C @ M @ C.T`` with ``C`` from ``axis`` and ``M`` from the DOFs, both
extrinsic rotations in the listed order (the convention of the CMU documentation and of
the widely used AMC parsers). Joints are placed at the bones' start points, so each
child joint's rest offset is its parent bone's ``direction * length``.

The result is an ordinary :class:`MotionClip` whose skeleton carries ``axes``; its DOF
columns are exactly the AMC values (``lfemur.Xrotation`` is AMC's ``lfemur rx``).
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from .clip import MotionClip
from .errors import MotionFormatError
from .kinematics import euler_from_matrices, local_transforms
from .skeleton import Skeleton

__all__ = ["read_asf", "read_amc", "bake_axes"]

_DOF_CHANNEL = {"tx": "Xposition", "ty": "Yposition", "tz": "Zposition",
                "rx": "Xrotation", "ry": "Yrotation", "rz": "Zrotation"}


def _read_lines(path):
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig", errors="replace")
    except OSError as exc:
        raise MotionFormatError(f"cannot read file: {exc.strerror}", path) from None
    return path, text.replace("\r\n", "\n").replace("\r", "\n").split("\n")


def _floats(tokens, count, field, path, line):
    if len(tokens) != count:
        raise MotionFormatError(f"{field} needs {count} numbers, got {len(tokens)}", path, line)
    try:
        values = [float(t) for t in tokens]
    except ValueError:
        raise MotionFormatError(f"{field} values must be numbers, got {' '.join(tokens)!r}", path, line) from None
    if not all(np.isfinite(values)):
        raise MotionFormatError(f"{field} values must be finite, got {' '.join(tokens)!r}", path, line)
    return values


def _axis_matrix(angles_deg, order):
    return Rotation.from_euler(order.lower(), angles_deg, degrees=True).as_matrix()


def read_asf(path: str | os.PathLike) -> dict:
    """Parse an ASF file into a description used by :func:`read_amc`.

    Returns a dict with ``skeleton`` (:class:`Skeleton`), ``dof_order`` (per joint, the
    AMC DOF tokens in file order), ``length_unit``, ``angle_in_degrees`` and ``source``.

    Parameters
    ----------
    path : str or path-like
        The ASF file. Only the ``:units``, ``:root``, ``:bonedata`` and ``:hierarchy``
        sections are read; ``#`` starts a comment.

    Returns
    -------
    dict
        ``skeleton`` : Skeleton with ``axes`` (joints in breadth-first order from
        ``root``, offsets in ASF length units); ``dof_order`` : list of list of str;
        ``length_unit`` : float (the ``:units length`` value); ``angle_in_degrees`` : bool
        (from ``:units angle``); ``source`` : str, the path.

    Raises
    ------
    MotionFormatError
        If the file cannot be read, has neither ``:bonedata`` nor ``:hierarchy``, or a
        bone or the hierarchy is malformed (unknown DOF, missing direction or length,
        duplicate name, unknown bone, a bone with two parents or none).
    """
    path, lines = _read_lines(path)
    reader = _AsfReader(path)
    for number, raw in enumerate(lines, start=1):
        text = raw.split("#", 1)[0].strip()
        if text:
            reader.line(text.split(), number)
    if not reader.bones and not reader.hierarchy:
        raise MotionFormatError("no :bonedata or :hierarchy section; not an ASF file", path)
    return _asf_skeleton(path, reader.units, reader.root, reader.bones, reader.hierarchy)


class _AsfReader:
    """The sections of an ASF file, read line by line (``:units``, ``:root``,
    ``:bonedata``, ``:hierarchy``; other sections are skipped)."""

    def __init__(self, path):
        self.path, self.section, self.bone = path, None, None
        self.units = {"length": 1.0, "angle": "deg", "mass": 1.0}
        self.root = {"order": ["tx", "ty", "tz", "rx", "ry", "rz"], "axis": "XYZ",
                     "position": [0.0, 0.0, 0.0], "orientation": [0.0, 0.0, 0.0]}
        self.bones, self.hierarchy = {}, []

    def line(self, tokens, number):
        head = tokens[0].lower()
        if head.startswith(":"):
            self.section = head
            return
        handler = {":units": self.units_line, ":root": self.root_line, ":bonedata": self.bone_line,
                   ":hierarchy": self.hierarchy_line}.get(self.section)
        if handler:
            handler(head, tokens, number)

    def _dofs(self, tokens, what, number):
        """DOF tokens; ``what`` starts the message about an unknown one."""
        dofs = [t.lower() for t in tokens]
        bad = [t for t in dofs if t not in _DOF_CHANNEL]
        if bad:
            raise MotionFormatError(f"{what} unknown DOF {bad[0]!r}; allowed: {', '.join(_DOF_CHANNEL)}",
                                    self.path, number)
        return dofs

    def units_line(self, head, tokens, number):
        if head == "length":
            self.units["length"] = _floats(tokens[1:], 1, "units length", self.path, number)[0]
        elif head == "angle":
            self.units["angle"] = tokens[1].lower() if len(tokens) > 1 else "deg"

    def root_line(self, head, tokens, number):
        if head == "order":
            self.root["order"] = self._dofs(tokens[1:], "root order has", number)
        elif head == "axis":
            self.root["axis"] = tokens[1].upper() if len(tokens) > 1 else "XYZ"
        elif head in ("position", "orientation"):
            self.root[head] = _floats(tokens[1:], 3, f"root {head}", self.path, number)

    def bone_line(self, head, tokens, number):
        if head == "begin":
            self.bone = {"line": number, "dof": [], "axis": [0.0, 0.0, 0.0], "axis_order": "XYZ",
                         "direction": None, "length": None}
        elif head == "end":
            self.end_bone(number)
        elif self.bone is None:
            raise MotionFormatError(f"{tokens[0]!r} outside a bone's begin/end", self.path, number)
        elif head == "name":
            if len(tokens) < 2:
                raise MotionFormatError("bone name is missing", self.path, number)
            if tokens[1] in self.bones or tokens[1] == "root":
                raise MotionFormatError(f"duplicate joint name {tokens[1]!r}", self.path, number)
            self.bone["name"] = tokens[1]
        elif head == "direction":
            self.bone["direction"] = _floats(tokens[1:], 3, "direction", self.path, number)
        elif head == "length":
            self.bone["length"] = _floats(tokens[1:], 1, "length", self.path, number)[0]
        elif head == "axis":
            self.bone["axis"] = _floats(tokens[1:4], 3, "axis", self.path, number)
            self.bone["axis_order"] = tokens[4].upper() if len(tokens) > 4 else "XYZ"
        elif head == "dof":
            self.bone["dof"] = self._dofs(tokens[1:], f"bone {self.bone.get('name')!r}:", number)

    def end_bone(self, number):
        bone = self.bone
        if bone is None or "name" not in bone:
            raise MotionFormatError("bone 'end' without 'begin' and 'name'", self.path, number)
        for key in ("direction", "length"):
            if bone[key] is None:
                raise MotionFormatError(f"bone {bone['name']!r} has no {key}", self.path, bone["line"])
        self.bones[bone["name"]] = bone
        self.bone = None

    def hierarchy_line(self, head, tokens, number):
        if head not in ("begin", "end"):
            self.hierarchy.append((tokens[0], tokens[1:], number))


def _asf_skeleton(path, units, root, bones, hierarchy):
    parent_of = {}
    for parent, children, number in hierarchy:
        if parent != "root" and parent not in bones:
            raise MotionFormatError(f"hierarchy names unknown bone {parent!r}", path, number)
        for child in children:
            if child not in bones:
                raise MotionFormatError(f"hierarchy names unknown bone {child!r}", path, number)
            if child in parent_of:
                raise MotionFormatError(f"bone {child!r} has two parents", path, number)
            parent_of[child] = parent
    order = ["root"]
    pending = [c for p, cs, _ in hierarchy if p == "root" for c in cs]
    while pending:  # breadth-first keeps parents before children
        name = pending.pop(0)
        order.append(name)
        pending += [c for p, cs, _ in hierarchy if p == name for c in cs]
    orphans = sorted(set(bones) - set(order))
    if orphans:
        raise MotionFormatError(f"bones not in the hierarchy: {', '.join(orphans)}", path)
    scale_angle = units["angle"].startswith("deg")
    index = {n: i for i, n in enumerate(order)}
    parents, offsets, channels, orders, axes, dof_order, ends = [], [], [], [], [], [], []
    for name in order:
        if name == "root":
            parents.append(-1)
            offsets.append(root["position"])
            dofs = root["order"]
            axes.append(_axis_matrix(root["orientation"], root["axis"]))
        else:
            parent = parent_of[name]
            parents.append(index[parent])
            if parent == "root":
                offsets.append([0.0, 0.0, 0.0])
            else:
                pb = bones[parent]
                offsets.append(np.asarray(pb["direction"]) * pb["length"])
            dofs = bones[name]["dof"]
            axes.append(_axis_matrix(bones[name]["axis"], bones[name]["axis_order"]))
        channels.append(tuple(_DOF_CHANNEL[d] for d in dofs))
        rot = [d[1].upper() for d in dofs if d.startswith("r")]
        rot += [a for a in "XYZ" if a not in rot]
        # extrinsic rotations in listed order == intrinsic in reversed order
        orders.append("".join(reversed(rot)))
        dof_order.append(list(dofs))
        has_child = any(parent_of.get(b) == name for b in bones)
        if name != "root" and not has_child:
            ends.append(np.asarray(bones[name]["direction"]) * bones[name]["length"])
        else:
            ends.append(None)
    skeleton = Skeleton(names=tuple(order), parents=tuple(parents), offsets=np.array(offsets),
                        channels=tuple(channels), rotation_orders=tuple(orders),
                        end_sites=tuple(ends), axes=np.array(axes))
    return {"skeleton": skeleton, "dof_order": dof_order, "length_unit": units["length"],
            "angle_in_degrees": scale_angle, "source": str(path)}


def read_amc(amc_path: str | os.PathLike, asf: str | os.PathLike | dict, *, fps: float = 120.0,
             name: str | None = None) -> MotionClip:
    """Read an AMC motion with its ASF skeleton.

    Parameters
    ----------
    amc_path : path-like
        The AMC file: one block of channel values per frame, for the skeleton of ``asf``.
    asf : path-like or dict
        The ASF file, or what :func:`read_asf` returned for it (to read many AMCs fast).
    fps : float
        AMC files carry no frame rate; CMU captures are 120 fps, HDM05 120 fps.
    name : str, optional
        Clip name; the AMC file's stem by default.

    Returns
    -------
    MotionClip
        Columns are the AMC values (rotations in degrees, also when the file says
        ``:RADIANS``; positions in ASF length units); a bone missing from a frame is 0.
        ``metadata`` holds ``source``, ``asf``, ``up_axis`` ("y") and ``length_unit``.

    Raises
    ------
    MotionFormatError
        If either file cannot be read or is malformed: values before the first frame
        number, an unknown bone, a wrong number of values, values that are not finite
        numbers, or no frame at all.
    ParameterError
        If ``fps`` is not a finite number > 0.
    """
    if not isinstance(asf, dict):
        asf = read_asf(asf)
    skeleton = asf["skeleton"]
    amc_path, lines = _read_lines(amc_path)
    col_of = {}
    for j in range(skeleton.n_joints):
        col_of[skeleton.names[j]] = list(skeleton.joint_columns(j))
    frames, current, current_line = [], None, None
    in_degrees = asf["angle_in_degrees"]
    for number, raw in enumerate(lines, start=1):
        text = raw.split("#", 1)[0].strip()
        if not text:
            continue
        if text.startswith(":"):
            if text.upper().startswith(":RADIANS"):
                in_degrees = False
            elif text.upper().startswith(":DEGREES"):
                in_degrees = True
            continue
        tokens = text.split()
        if len(tokens) == 1 and tokens[0].isdigit():
            if current is not None:
                frames.append(current)
            current = np.zeros(skeleton.n_dofs)
            current_line = number
            continue
        if current is None:
            raise MotionFormatError(f"bone values before the first frame number: {tokens[0]!r}", amc_path, number)
        bone = tokens[0]
        if bone not in col_of:
            raise MotionFormatError(f"unknown bone {bone!r} (not in the ASF)", amc_path, number)
        cols = col_of[bone]
        if len(tokens) - 1 != len(cols):
            raise MotionFormatError(f"bone {bone!r} expects {len(cols)} values, got {len(tokens) - 1}",
                                    amc_path, number)
        try:
            vals = np.array([float(t) for t in tokens[1:]])
        except ValueError:
            raise MotionFormatError(f"bone {bone!r}: values must be numbers", amc_path, number) from None
        if not np.all(np.isfinite(vals)):
            raise MotionFormatError(f"bone {bone!r}: values must be finite", amc_path, number)
        current[cols] = vals
    if current is not None:
        frames.append(current)
    if not frames:
        raise MotionFormatError("no frames: a clip needs at least one frame", amc_path, current_line)
    values = np.array(frames)
    if not in_degrees:
        values[:, skeleton.rotation_mask] = np.degrees(values[:, skeleton.rotation_mask])
    return MotionClip(skeleton=skeleton, values=values, fps=fps, name=name or amc_path.stem,
                      metadata={"source": str(amc_path), "asf": asf["source"], "up_axis": "y",
                                "format": "amc", "length_unit": asf["length_unit"]})


def bake_axes(clip: MotionClip) -> MotionClip:
    """Re-express a clip whose skeleton has ``axes`` with plain ZXY Euler channels.

    Joint positions are unchanged (tested); rotation channels become
    ``Zrotation Xrotation Yrotation`` on every joint that had any, unwrapped over time.

    Parameters
    ----------
    clip : MotionClip
        A clip read from ASF/AMC, whose joints carry their own ``axis`` rotations.

    Returns
    -------
    MotionClip
        ``clip`` itself when its skeleton has no ``axes``; else a clip whose skeleton has
        none, position channels kept as they were.
    """
    sk = clip.skeleton
    if sk.axes is None:
        return clip
    local_r, _ = local_transforms(sk, clip.values)
    new_channels, columns = [], []
    for j in range(sk.n_joints):
        pos = [c for c in sk.channels[j] if c.endswith("position")]
        has_rot = any(c.endswith("rotation") for c in sk.channels[j])
        rot = ["Zrotation", "Xrotation", "Yrotation"] if has_rot else []
        new_channels.append(tuple(pos + rot))
        block = [clip.values[:, sk.dof_index(f"{sk.names[j]}.{c}")] for c in pos]
        if has_rot:
            angles = euler_from_matrices(local_r[:, j], "ZXY")
            block += [angles[:, 0], angles[:, 1], angles[:, 2]]
        columns += block
    skeleton = Skeleton(names=sk.names, parents=sk.parents, offsets=sk.offsets,
                        channels=tuple(new_channels), end_sites=sk.end_sites)
    values = np.column_stack(columns) if columns else np.zeros((clip.n_frames, 0))
    return clip.with_values(values, skeleton=skeleton)
