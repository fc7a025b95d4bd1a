"""Skeleton families, semantic joints, regions and the 17 point-light markers."""
import numpy as np
import pytest

from motion_core import MARKERS, STICK_EDGES, SkeletonError, generate_walk, joint_map
from motion_core.errors import ConfigError
from motion_core.families import load_joint_map, marker_positions
from motion_core.skeleton import Skeleton


def chain(names):
    """A skeleton with the given names, each joint the child of the one before."""
    n = len(names)
    return Skeleton(names=tuple(names), parents=tuple(range(-1, n - 1)), offsets=np.zeros((n, 3)),
                    channels=((),) * n)


def tree(spec):
    """A skeleton from (name, parent name) pairs."""
    names = [n for n, _ in spec]
    parents = [-1 if p is None else names.index(p) for _, p in spec]
    return Skeleton(names=tuple(names), parents=tuple(parents), offsets=np.zeros((len(names), 3)),
                    channels=tuple(("Zrotation", "Xrotation", "Yrotation") for _ in names))


def test_bandai_family_and_regions(bandai_normal):
    jmap = joint_map(bandai_normal.skeleton)
    assert jmap.family == "bandai"
    assert jmap.name("left_shoulder") == "UpperArm_L" and jmap.name("left_clavicle") == "Shoulder_L"
    regions = jmap.regions()
    assert regions["H"] == ["Neck", "Head"]
    assert regions["T"] == ["Hips", "Spine", "Chest"]
    assert "Hand_R" in regions["A"] and "Toes_L" in regions["L"]
    assert "joint_Root" not in sum(regions.values(), [])  # the dummy root above the hips
    assert jmap.region_dofs("L").sum() == 8 * 6


COMMON = [("Hips", None), ("Spine", "Hips"), ("Spine1", "Spine"), ("Spine2", "Spine1"), ("Neck", "Spine2"),
          ("Head", "Neck"), ("LeftShoulder", "Spine2"), ("LeftArm", "LeftShoulder"), ("LeftForeArm", "LeftArm"),
          ("LeftHand", "LeftForeArm"), ("LeftHandIndex1", "LeftHand"), ("RightShoulder", "Spine2"),
          ("RightArm", "RightShoulder"), ("RightForeArm", "RightArm"), ("RightHand", "RightForeArm"),
          ("LeftUpLeg", "Hips"), ("LeftLeg", "LeftUpLeg"), ("LeftFoot", "LeftLeg"), ("LeftToeBase", "LeftFoot"),
          ("RightUpLeg", "Hips"), ("RightLeg", "RightUpLeg"), ("RightFoot", "RightLeg"),
          ("RightToeBase", "RightFoot")]


def test_common_bvh_names_with_a_namespace():
    sk = tree([("mixamorig:" + n, None if p is None else "mixamorig:" + p) for n, p in COMMON])
    jmap = joint_map(sk)
    assert jmap.family in ("common_bvh", "cmu_bvh")
    assert jmap.name("left_elbow") == "mixamorig:LeftForeArm"
    assert jmap.name("chest") in ("mixamorig:Spine2", "mixamorig:Spine1")
    assert jmap.name("left_fingers") == "mixamorig:LeftHandIndex1"
    # Spine2 carries neck and arms: mixed below, so it stays torso
    assert "mixamorig:Spine2" in jmap.regions()["T"]


ANATOMICAL = [("Hips", None), ("Chest", "Hips"), ("Neck", "Chest"), ("Head", "Neck"),
              ("LeftCollar", "Chest"), ("LeftShoulder", "LeftCollar"), ("LeftElbow", "LeftShoulder"),
              ("LeftWrist", "LeftElbow"), ("RightCollar", "Chest"), ("RightShoulder", "RightCollar"),
              ("RightElbow", "RightShoulder"), ("RightWrist", "RightElbow"), ("LeftHip", "Hips"),
              ("LeftKnee", "LeftHip"), ("LeftAnkle", "LeftKnee"), ("RightHip", "Hips"),
              ("RightKnee", "RightHip"), ("RightAnkle", "RightKnee")]


def test_anatomical_names_mean_shoulder_joint_not_clavicle():
    jmap = joint_map(tree(ANATOMICAL))
    assert jmap.family == "anatomical_bvh"
    assert jmap.name("left_shoulder") == "LeftShoulder" and jmap.name("left_clavicle") == "LeftCollar"
    assert jmap.name("left_knee") == "LeftKnee"


def test_walker_is_detected_and_has_17_markers():
    walk = generate_walk("neutral", cycles=1)
    jmap = joint_map(walk.skeleton)
    markers = marker_positions(walk.positions(), jmap)
    assert markers.shape == (walk.n_frames, 17, 3) and len(MARKERS) == 17
    assert len(STICK_EDGES) == 16 and all(a in MARKERS and b in MARKERS for a, b in STICK_EDGES)
    head, ankle = MARKERS.index("head"), MARKERS.index("left_ankle")
    assert (markers[:, head, 1] > markers[:, ankle, 1]).all()


def test_marker_fallbacks_for_missing_spine_and_chest():
    sk = tree([(n, p) for n, p in ANATOMICAL])
    jmap = joint_map(sk, overrides={"spine": None})
    positions = np.random.default_rng(0).normal(size=(2, sk.n_joints, 3))
    m = marker_positions(positions, jmap)
    expected = 0.5 * (positions[:, jmap["pelvis"]] + positions[:, jmap["chest"]])
    np.testing.assert_allclose(m[:, MARKERS.index("spine")], expected)


def test_unknown_names_give_a_clear_error():
    with pytest.raises(SkeletonError, match=r"cannot tell the skeleton family .* Give a joint map in YAML"):
        joint_map(chain(["a", "b", "c"]))


def test_yaml_map_overrides_and_validates(tmp_path):
    names = ["pelvis_j", "spine_j", "chest_j", "neck_j", "head_j", "ls", "le", "lw", "rs", "re", "rw",
             "lh", "lk", "la", "rh", "rk", "ra"]
    sk = chain(names)
    good = tmp_path / "map.yaml"
    good.write_text("family: custom\njoints:\n" + "".join(
        f"  {s}: {n}\n" for s, n in zip(["pelvis", "spine", "chest", "neck", "head", "left_shoulder",
                                         "left_elbow", "left_wrist", "right_shoulder", "right_elbow",
                                         "right_wrist", "left_hip", "left_knee", "left_ankle", "right_hip",
                                         "right_knee", "right_ankle"], names)))
    jmap = joint_map(sk, overrides=good)
    assert jmap.family == "custom" and jmap.name("left_knee") == "lk"
    bad = tmp_path / "bad.yaml"
    bad.write_text("joints:\n  left_kneee: lk\n")
    with pytest.raises(ConfigError, match=r"^bad.yaml line 2: joints.left_kneee: must be one of 'pelvis', 'spine'"):
        load_joint_map(bad)
    bad.write_text("joint:\n  left_knee: lk\n")
    with pytest.raises(ConfigError, match=r"\(top level\): unknown key 'joint'; allowed: family, joints"):
        load_joint_map(bad)
    with pytest.raises(SkeletonError, match=r"no joint named 'nope'; joints are: pelvis_j"):
        joint_map(sk, family="custom", overrides={"head": "nope"})
    bad.write_text("joints: [unclosed\n")
    with pytest.raises(ConfigError, match=r"^bad.yaml line \d+: not valid YAML"):
        load_joint_map(bad)


def test_missing_semantic_joint_message(bandai_normal):
    jmap = joint_map(bandai_normal.skeleton)
    with pytest.raises(SkeletonError, match=r"family 'bandai' has no joint for 'left_fingers'"):
        jmap["left_fingers"]
    with pytest.raises(SkeletonError, match=r"unknown semantic joint 'elbow'; allowed:"):
        jmap["elbow"]
