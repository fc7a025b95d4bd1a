"""BVH reading and writing: real files, exporter variants and round trips."""
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motion_core import parse_bvh, read_bvh, write_bvh
from motion_core.skeleton import ROTATION_CHANNELS, Skeleton
from motion_core.clip import MotionClip

from . import reference_bvh
from .conftest import bandai_files, requires_bandai

# A small file in the style of a common exporter: dummy root above the hips, XYZ and
# ZYX orders, position channels on a non-root joint, End Sites.
VARIANT = """HIERARCHY
ROOT Armature
{
\tOFFSET 0 0 0
\tCHANNELS 3 Xrotation Yrotation Zrotation
\tJOINT Hips
\t{
\t\tOFFSET 0.0 9.5E+01 -3.0e0
\t\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
\t\tJOINT LeftUpLeg
\t\t{
\t\t\tOFFSET 9 -5 0
\t\t\tCHANNELS 3 xrotation YROTATION Zrotation
\t\t\tEnd Site
\t\t\t{
\t\t\t\tOFFSET 0 -45 0
\t\t\t}
\t\t}
\t\tJOINT Spine
\t\t{
\t\t\tOFFSET 0 10 0
\t\t\tCHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation
\t\t\tEnd Site
\t\t\t{
\t\t\t\tOFFSET 0 40 0
\t\t\t}
\t\t}
\t}
}
MOTION
Frames: 3
Frame Time: 0.0083333
0 0 0  1 95 -3  10 20 30  5 -5 5  0 10 0 1e-3 -2.5E+1 17
1 2 3  2 96 -2  11 21 31  6 -4 6  0 10.5 0 2 3 4

180 0 -179.5  3 97 -1  12 22 32  7 -3 7  0.5 10 0 3 4 5
"""


def test_variant_reads_with_orders_positions_and_end_sites():
    clip = parse_bvh(VARIANT)
    sk = clip.skeleton
    assert sk.names == ("Armature", "Hips", "LeftUpLeg", "Spine")
    assert sk.rotation_orders == ("XYZ", "ZYX", "XYZ", "YXZ")
    assert sk.channels[2] == ("Xrotation", "Yrotation", "Zrotation")  # case normalised
    assert clip.n_frames == 3 and clip.fps == pytest.approx(120.0, rel=1e-4)
    np.testing.assert_allclose(sk.offsets[1], [0, 95, -3])
    np.testing.assert_allclose(sk.end_sites[2], [0, -45, 0])
    assert clip.column("Spine.Yrotation")[0] == pytest.approx(1e-3)  # column 15
    assert clip.column("Spine.Xrotation")[0] == pytest.approx(-25.0)


@pytest.mark.parametrize("newline", ["\n", "\r\n", "\r"])
@pytest.mark.parametrize("bom", [False, True])
def test_line_ends_bom_and_blank_lines_do_not_change_the_result(newline, bom):
    text = VARIANT.replace("\n", newline)
    text = ("\ufeff" if bom else "") + text.replace("MOTION", newline + "MOTION" + newline)
    base = parse_bvh(VARIANT)
    clip = parse_bvh(text)
    np.testing.assert_array_equal(clip.values, base.values)
    np.testing.assert_allclose(clip.positions(), base.positions())


def test_spaces_instead_of_tabs_and_brace_on_the_name_line():
    text = VARIANT.replace("\t", "    ").replace("ROOT Armature\n{", "ROOT Armature {")
    np.testing.assert_allclose(parse_bvh(text).positions(), parse_bvh(VARIANT).positions())


def test_variant_fk_matches_reference():
    clip = parse_bvh(VARIANT)
    joints, _, frames = reference_bvh.parse(VARIANT)
    np.testing.assert_allclose(clip.positions(), reference_bvh.positions(joints, frames), atol=1e-9)


def test_multiple_roots():
    text = VARIANT.replace("MOTION", "ROOT Prop\n{\n OFFSET 1 2 3\n CHANNELS 1 Yrotation\n End Site\n {\n OFFSET 1 0 0\n }\n}\nMOTION")
    text = "\n".join(line + (" 90" if re.match(r"^[-\d]", line) else "") for line in text.split("\n"))
    clip = parse_bvh(text)
    assert clip.skeleton.parents[-1] == -1
    np.testing.assert_allclose(clip.positions()[0, -1], [1, 2, 3])


@requires_bandai
@pytest.mark.parametrize("path", bandai_files(), ids=lambda p: p.stem)
def test_every_shared_bvh_loads_with_the_header_frame_count(path):
    clip = read_bvh(path)
    header = int(re.search(r"Frames:\s*(\d+)", path.read_text()).group(1))
    assert clip.n_frames == header
    assert clip.fps == pytest.approx(30.0, rel=1e-4)
    assert clip.skeleton.n_joints == 22 and clip.n_dofs == 132
    assert all(len(c) == 6 for c in clip.skeleton.channels)  # Bandai: six channels per joint


@requires_bandai
@pytest.mark.parametrize("path", bandai_files()[::7], ids=lambda p: p.stem)
def test_bandai_round_trip(path, tmp_path):
    clip = read_bvh(path)
    again = read_bvh(write_bvh(clip, tmp_path / "out.bvh"))
    assert again.skeleton.names == clip.skeleton.names
    assert again.skeleton.channels == clip.skeleton.channels
    np.testing.assert_allclose(again.values, clip.values, atol=1e-6, rtol=0)
    np.testing.assert_allclose(again.skeleton.offsets, clip.skeleton.offsets, atol=1e-6, rtol=0)
    assert again.fps == pytest.approx(clip.fps, rel=1e-12)


@st.composite
def random_clips(draw):
    n = draw(st.integers(1, 6))
    parents = [-1] + [draw(st.integers(0, i - 1)) for i in range(1, n)]
    channels = []
    for _ in range(n):
        rot = draw(st.permutations(ROTATION_CHANNELS))[: draw(st.integers(0, 3))]
        pos = draw(st.permutations(("Xposition", "Yposition", "Zposition")))[: draw(st.sampled_from([0, 3]))]
        chans = list(pos) + list(rot)
        if draw(st.booleans()):
            chans = list(rot) + list(pos)  # some exporters put rotations first
        channels.append(tuple(chans))
    if sum(map(len, channels)) == 0:
        channels[0] = ("Zrotation",)
    finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)
    offsets = np.array(draw(st.lists(st.tuples(finite, finite, finite), min_size=n, max_size=n)))
    sk = Skeleton(names=tuple(f"j{i}" for i in range(n)), parents=tuple(parents), offsets=offsets,
                  channels=tuple(channels))
    frames = draw(st.integers(1, 4))
    values = np.array(draw(st.lists(st.lists(st.floats(-720, 720, allow_nan=False), min_size=sk.n_dofs,
                                             max_size=sk.n_dofs), min_size=frames, max_size=frames)))
    fps = draw(st.sampled_from([24.0, 30.0, 60.0, 100.0, 120.0, 29.97]))
    return MotionClip(skeleton=sk, values=values, fps=fps)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(clip=random_clips())
def test_round_trip_and_fk_on_random_skeletons(clip, tmp_path):
    path = write_bvh(clip, tmp_path / "random.bvh")
    again = read_bvh(path)
    # BVH stores joints depth-first; compare by name, whatever order the skeleton had
    for dof in clip.dof_names:
        np.testing.assert_allclose(again.column(dof), clip.column(dof), atol=1e-6, rtol=0)
    for j, name in enumerate(clip.skeleton.names):
        k = again.skeleton.index(name)
        np.testing.assert_allclose(again.skeleton.offsets[k], clip.skeleton.offsets[j], atol=1e-6, rtol=0)
        assert again.skeleton.rotation_orders[k] == clip.skeleton.rotation_orders[j]
        p = clip.skeleton.parents[j]
        assert again.skeleton.parents[k] == (-1 if p < 0 else again.skeleton.index(clip.skeleton.names[p]))
    joints, _, frames = reference_bvh.parse(path.read_text())
    scale = max(1.0, np.abs(clip.skeleton.offsets).max(), np.abs(clip.values).max())
    order = [again.skeleton.index(n) for n in clip.skeleton.names]
    np.testing.assert_allclose(clip.positions(), reference_bvh.positions(joints, frames)[:, order],
                               atol=1e-9 * scale * clip.skeleton.n_joints)


def test_writer_does_not_write_negative_zero(tmp_path):
    sk = Skeleton(names=("r",), parents=(-1,), offsets=[[-0.0, 0, 0]], channels=(("Xrotation",),))
    text = write_bvh(MotionClip(sk, [[-0.0]], fps=30), tmp_path / "z.bvh").read_text()
    assert "-0" not in text


def test_explicit_rotation_order_is_written_as_channel_order(tmp_path):
    # channels listed X, Y, Z but the Euler order is ZYX: the file must list Z Y X
    sk = Skeleton(names=("r", "c"), parents=(-1, 0), offsets=[[0, 0, 0], [0, 1, 0]],
                  channels=(("Xrotation", "Yrotation", "Zrotation"), ()), rotation_orders=("ZYX", "ZXY"))
    clip = MotionClip(sk, [[30.0, 40.0, 50.0]], fps=30)
    again = read_bvh(write_bvh(clip, tmp_path / "o.bvh"))
    assert again.skeleton.channels[0] == ("Zrotation", "Yrotation", "Xrotation")
    np.testing.assert_allclose(again.positions(), clip.positions(), atol=1e-9)
