"""ASF/AMC reading, checked against an independent AMC-parser-style computation."""
import math

import numpy as np
import pytest

from motion_core import MotionFormatError, joint_map, read_amc, read_asf, read_bvh, write_bvh
from motion_core.asf_amc import bake_axes

from .conftest import TEST_DATA

ASF = TEST_DATA / "tiny_cmu.asf"


def _r(axis, deg):
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return {"x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
            "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]


def _euler_static_xyz(x, y, z):  # transforms3d euler2mat(..., 'sxyz'): x first, then y, then z
    return _r("z", z) @ _r("y", y) @ _r("x", x)


def reference_bone_ends(asf_text, frame):
    """Bone end points the way the common AMC parsers compute them (one frame)."""
    bones, hierarchy, section, cur = {}, [], None, None
    for line in asf_text.splitlines():
        t = line.split("#")[0].split()
        if not t:
            continue
        if t[0].startswith(":"):
            section = t[0]
            continue
        if section == ":bonedata":
            if t[0] == "begin":
                cur = {"dof": []}
            elif t[0] == "end":
                bones[cur["name"]] = cur
            elif t[0] == "name":
                cur["name"] = t[1]
            elif t[0] == "direction":
                cur["direction"] = np.array([float(v) for v in t[1:4]])
            elif t[0] == "length":
                cur["length"] = float(t[1])
            elif t[0] == "axis":
                cur["axis"] = [float(v) for v in t[1:4]]
            elif t[0] == "dof":
                cur["dof"] = t[1:]
        elif section == ":hierarchy" and t[0] not in ("begin", "end"):
            hierarchy.append((t[0], t[1:]))
    root = frame["root"]
    c_root = _euler_static_xyz(0, 0, 0)
    mats = {"root": c_root @ _euler_static_xyz(*root[3:6]) @ c_root.T}
    ends = {"root": np.array(root[:3])}
    for parent, children in hierarchy:
        for child in children:
            b = bones[child]
            c = _euler_static_xyz(*b["axis"])
            angles = {"rx": 0.0, "ry": 0.0, "rz": 0.0}
            for dof, v in zip(b["dof"], frame.get(child, [])):
                angles[dof] = v
            m = _euler_static_xyz(angles["rx"], angles["ry"], angles["rz"])
            mats[child] = mats[parent] @ c @ m @ c.T
            ends[child] = ends[parent] + b["length"] * (mats[child] @ b["direction"])
    return ends


def make_amc(tmp_path, n_frames=4, seed=0):
    asf = read_asf(ASF)
    sk = asf["skeleton"]
    rng = np.random.default_rng(seed)
    lines = ["# generated for tests", ":FULLY-SPECIFIED", ":DEGREES"]
    frames = []
    for f in range(n_frames):
        lines.append(str(f + 1))
        frame = {}
        for j, dofs in enumerate(asf["dof_order"]):
            if not dofs:
                continue
            vals = [float(v) for v in rng.uniform(-40, 40, len(dofs))]
            if sk.names[j] == "root":
                vals[:3] = [float(v) for v in rng.uniform(-10, 10, 3)]
            frame[sk.names[j]] = vals
            lines.append(sk.names[j] + " " + " ".join(f"{v:.6f}" for v in vals))
        frames.append({k: [float(f"{v:.6f}") for v in vals] for k, vals in frame.items()})
    path = tmp_path / "07_01.amc"
    path.write_text("\n".join(lines) + "\n")
    return path, frames


def test_asf_skeleton_layout():
    sk = read_asf(ASF)["skeleton"]
    assert sk.names[0] == "root" and sk.n_joints == 17
    assert sk.channels[sk.index("ltibia")] == ("Xrotation",)
    assert sk.channels[sk.index("lfoot")] == ("Xrotation", "Zrotation")
    assert sk.channels[0] == ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation")
    assert sk.rotation_orders[sk.index("lfemur")] == "ZYX"  # extrinsic x, y, z
    np.testing.assert_allclose(sk.offsets[sk.index("ltibia")], np.array([0.34, -0.94, 0]) * 7.2)


def test_amc_positions_match_reference(tmp_path):
    amc, frames = make_amc(tmp_path)
    clip = read_amc(amc, ASF, fps=120)
    assert clip.n_frames == len(frames) and clip.fps == 120
    positions = clip.positions(end_sites=True)
    sk = clip.skeleton
    text = ASF.read_text()
    end_rows = {sk.names[j]: sk.n_joints + k
                for k, j in enumerate(j for j, e in enumerate(sk.end_sites) if e is not None)}
    for f, frame in enumerate(frames):
        ends = reference_bone_ends(text, frame)
        for j, name in enumerate(sk.names):
            parent = "root" if sk.parents[j] <= 0 and name != "root" else None
            if name == "root":
                np.testing.assert_allclose(positions[f, j], ends["root"], atol=1e-9)
                continue
            parent = sk.names[sk.parents[j]]
            np.testing.assert_allclose(positions[f, j], ends[parent], atol=1e-9)  # joint = bone start
        for name, row in end_rows.items():
            np.testing.assert_allclose(positions[f, row], ends[name], atol=1e-9)  # tip = bone end


def test_amc_columns_are_the_file_values(tmp_path):
    amc, frames = make_amc(tmp_path)
    clip = read_amc(amc, ASF)
    np.testing.assert_allclose(clip.column("lfemur.Yrotation"), [f["lfemur"][1] for f in frames])
    np.testing.assert_allclose(clip.column("lfoot.Zrotation"), [f["lfoot"][1] for f in frames])


def test_bake_axes_and_bvh_conversion_keep_positions(tmp_path):
    amc, _ = make_amc(tmp_path, n_frames=6)
    clip = read_amc(amc, ASF)
    baked = bake_axes(clip)
    assert baked.skeleton.axes is None
    np.testing.assert_allclose(baked.positions(end_sites=True), clip.positions(end_sites=True), atol=1e-8)
    again = read_bvh(write_bvh(clip, tmp_path / "converted.bvh"))
    order = [again.skeleton.index(n) for n in clip.skeleton.names]
    np.testing.assert_allclose(again.positions()[:, order], clip.positions(), atol=1e-6)


def test_acclaim_family_is_detected(tmp_path):
    amc, _ = make_amc(tmp_path)
    jmap = joint_map(read_amc(amc, ASF).skeleton)
    assert jmap.family == "cmu_asf"
    assert jmap.name("left_knee") == "ltibia" and jmap.name("right_shoulder") == "rhumerus"
    assert "rhipjoint" in jmap.regions()["L"]  # joints above a limb belong to it


def test_amc_errors_name_the_line(tmp_path):
    amc, _ = make_amc(tmp_path, n_frames=2)
    lines = amc.read_text().splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("ltibia"))
    lines[k] = "ltibia 1 2"
    amc.write_text("\n".join(lines))
    with pytest.raises(MotionFormatError, match=rf"^07_01.amc line {k + 1}: bone 'ltibia' expects 1 values, got 2$"):
        read_amc(amc, ASF)
    lines[k] = "lknee 1"
    amc.write_text("\n".join(lines))
    with pytest.raises(MotionFormatError, match=r"unknown bone 'lknee' \(not in the ASF\)"):
        read_amc(amc, ASF)


def test_asf_errors(tmp_path):
    bad = tmp_path / "bad.asf"
    bad.write_text(ASF.read_text().replace("lfemur ltibia", "lfemur lknee"))
    with pytest.raises(MotionFormatError, match=r"^bad.asf line \d+: hierarchy names unknown bone 'lknee'$"):
        read_asf(bad)
    bad.write_text(ASF.read_text().replace("dof rx ry rz\n    limits (-160.0", "dof rx rq rz\n    limits (-160.0"))
    with pytest.raises(MotionFormatError, match=r"bone 'lfemur': unknown DOF 'rq'"):
        read_asf(bad)
