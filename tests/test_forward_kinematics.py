"""Forward kinematics against an independent implementation and against bvhio."""
import numpy as np
import pytest

from motion_core import read_bvh
from motion_core.kinematics import forward_kinematics
from motion_core.skeleton import Skeleton

from . import reference_bvh
from .conftest import bandai_files, requires_bandai


@requires_bandai
@pytest.mark.parametrize("path", bandai_files()[::5], ids=lambda p: p.stem)
def test_fk_matches_independent_implementation_on_bandai(path):
    clip = read_bvh(path)
    joints, frame_time, frames = reference_bvh.parse(path.read_text())
    picked = np.linspace(0, clip.n_frames - 1, 7).astype(int)
    expected = reference_bvh.positions(joints, frames[picked])
    got = clip.positions()[picked]
    assert got.shape == expected.shape
    assert np.abs(got - expected).max() < 1e-4  # the bound, skeleton units (cm)
    assert np.isclose(1.0 / clip.fps, frame_time)


@requires_bandai
def test_fk_matches_bvhio_within_its_float32_precision():
    bvhio = pytest.importorskip("bvhio")
    path = bandai_files()[0]
    clip = read_bvh(path)
    ours = clip.positions()
    root = bvhio.readAsHierarchy(str(path))
    worst = 0.0
    for frame in (0, clip.n_frames // 2, clip.n_frames - 1):
        root.loadPose(frame)
        for joint, _, _ in root.layout():
            k = clip.skeleton.index(joint.Name)
            theirs = np.array(joint.PositionWorld, dtype=float)
            worst = max(worst, np.abs(theirs - ours[frame, k]).max())
    # bvhio computes in float32 (PyGLM); with positions up to ~5 m from the origin its own
    # rounding is a few 1e-4 cm, so this is the bound a float32 chain allows, not ours.
    scale = np.abs(ours).max()
    assert worst < 50 * np.finfo(np.float32).eps * scale


def test_rotation_order_matters_and_follows_channel_order():
    # Z then X: x-axis child turned 90 about Z points to +y; then 90 about the new X does
    # nothing to it. X then Z: turning about X first leaves it on x, then Z takes it to +y.
    # Use a child on the y axis to tell the orders apart.
    sk_zx = Skeleton(names=("r", "c"), parents=(-1, 0), offsets=[[0, 0, 0], [0, 1, 0]],
                     channels=(("Zrotation", "Xrotation"), ()))
    sk_xz = Skeleton(names=("r", "c"), parents=(-1, 0), offsets=[[0, 0, 0], [0, 1, 0]],
                     channels=(("Xrotation", "Zrotation"), ()))
    # values are in channel order: (z, x) for the first, (x, z) for the second
    p_zx = forward_kinematics(sk_zx, [[90.0, 90.0]])[0, 1]
    p_xz = forward_kinematics(sk_xz, [[90.0, 90.0]])[0, 1]
    # R = Rz Rx: Rx takes y to z, Rz leaves z: (0, 0, 1)
    np.testing.assert_allclose(p_zx, [0, 0, 1], atol=1e-12)
    # R = Rx Rz: Rz takes y to -x, Rx leaves x: (-1, 0, 0)
    np.testing.assert_allclose(p_xz, [-1, 0, 0], atol=1e-12)


def test_fk_of_many_frames_agrees_with_single_frame_calls():
    # 20,000 frames of a 3-joint chain in one call agree frame by frame with single-frame calls
    rng = np.random.default_rng(0)
    sk = Skeleton(names=("a", "b", "c"), parents=(-1, 0, 1), offsets=rng.normal(size=(3, 3)),
                  channels=(("Xposition", "Yposition", "Zposition", "Yrotation", "Xrotation", "Zrotation"),
                            ("Zrotation", "Yrotation", "Xrotation"), ("Xrotation",)))
    values = rng.uniform(-180, 180, size=(20000, sk.n_dofs))
    batch = forward_kinematics(sk, values)
    for f in (0, 1234, 19999):
        np.testing.assert_allclose(batch[f], forward_kinematics(sk, values[f:f + 1])[0], atol=1e-12)


def test_end_sites_are_appended_after_joints(bandai_normal):
    p = bandai_normal.positions(end_sites=True)
    n_end = sum(e is not None for e in bandai_normal.skeleton.end_sites)
    assert p.shape == (bandai_normal.n_frames, bandai_normal.skeleton.n_joints + n_end, 3)
