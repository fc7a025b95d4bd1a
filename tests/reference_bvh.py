"""An independent BVH reader and forward kinematics, for checking motion_core.

Written separately from ``motion_core`` on purpose: a line-based parser for well-formed
files, elementary rotation matrices written out by hand, and a plain loop over frames and
joints. Slow and simple, so that agreement with the fast code means something.
"""
from __future__ import annotations

import math

import numpy as np


def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


_ELEMENTARY = {"x": _rx, "y": _ry, "z": _rz}


def parse(text):
    """Return (joints, frame_time, frames): joints are dicts name/parent/offset/channels."""
    tokens = text.replace("{", " { ").replace("}", " } ").split()
    i = 1  # after HIERARCHY
    joints, stack = [], []
    while tokens[i].upper() != "MOTION":
        t = tokens[i]
        if t in ("ROOT", "JOINT"):
            joints.append({"name": tokens[i + 1], "parent": stack[-1] if stack else -1,
                           "offset": None, "channels": []})
            i += 2
        elif t == "End":
            joints.append({"name": None, "parent": stack[-1], "offset": None, "channels": [], "end": True})
            i += 2
        elif t == "{":
            stack.append(len(joints) - 1)
            i += 1
        elif t == "}":
            stack.pop()
            i += 1
        elif t == "OFFSET":
            joints[stack[-1]]["offset"] = [float(x) for x in tokens[i + 1:i + 4]]
            i += 4
        elif t == "CHANNELS":
            n = int(tokens[i + 1])
            joints[stack[-1]]["channels"] = [c.lower() for c in tokens[i + 2:i + 2 + n]]
            i += 2 + n
        else:
            raise ValueError(f"reference parser: unexpected {t!r}")
    n_frames = int(tokens[i + 2])
    frame_time = float(tokens[i + 5])
    n_ch = sum(len(j["channels"]) for j in joints)
    data = np.array([float(x) for x in tokens[i + 6:]]).reshape(n_frames, n_ch)
    return joints, frame_time, data


def positions(joints, frames):
    """World positions of the joints (End Sites left out), shape (n_frames, n_joints, 3)."""
    out = []
    for row in frames:
        world_r, world_p, col = {}, {}, 0
        for k, j in enumerate(joints):
            offset = np.array(j["offset"], float)
            local = np.eye(3)
            for ch in j["channels"]:
                v = row[col]
                col += 1
                axis, kind = ch[0], ch[1:]
                if kind == "position":
                    offset["xyz".index(axis)] = v  # position channels replace the offset
                else:
                    local = local @ _ELEMENTARY[axis](math.radians(v))
            p = j["parent"]
            if p < 0:
                world_r[k], world_p[k] = local, offset
            else:
                world_r[k] = world_r[p] @ local
                world_p[k] = world_p[p] + world_r[p] @ offset
        out.append([world_p[k] for k, j in enumerate(joints) if not j.get("end")])
    return np.array(out)
