"""Stimuli: projection, pixels, manipulations, video files, sets and their manifests."""
import json

import numpy as np
import pytest

from motion_core import extract_cycle, generate_walk, segment_cycles, write_bvh
from motion_core.families import MARKERS
from motion_core.errors import ConfigError, ParameterError
from stimuli._config import SpecError
from stimuli.display import DisplayStyle, Manipulations, build_stimulus
from stimuli.output import read_video_info, write_gif, write_mp4
from stimuli.projection import Camera, body_frame
from stimuli.raster import rasterise
from stimuli.stimulus_set import load_spec, render_set, validate_spec

from .conftest import run_cli

WHITE, BLACK = (255, 255, 255), (0, 0, 0)


@pytest.fixture(scope="module")
def cycle():
    walk = generate_walk("neutral", cycles=3, fps=30)
    return extract_cycle(walk, segment_cycles(walk, accepted_only=True)[0])


def points_only(**kw):
    return DisplayStyle(width=400, height=300, mode="points", dot_radius=3, **kw)


def test_dot_lands_where_it_is_projected():
    style = DisplayStyle(width=200, height=100, mode="points", dot_radius=3, line_width=0, background=BLACK,
                         dot_colour=WHITE, line_colour=WHITE)
    img = rasterise(np.array([[[100.5, 50.5]]]), np.ones((1, 1), bool), [], style)[0]
    assert tuple(img[50, 100]) == WHITE            # full coverage at the centre
    assert tuple(img[50, 106]) == BLACK and tuple(img[45, 100]) == BLACK
    assert 0 < img[50, 103, 0] < 255               # an antialiased edge pixel
    ys, xs = np.nonzero(img[..., 0] > 127)
    assert xs.mean() == pytest.approx(100, abs=0.2) and ys.mean() == pytest.approx(50, abs=0.2)


def test_stimulus_pixels_match_its_points(cycle):
    stim = build_stimulus(cycle, style=points_only())
    for f in (0, len(stim.frames) // 2):
        for i in (MARKERS.index("head"), MARKERS.index("left_ankle")):
            x, y = stim.points[f, i]
            assert stim.frames[f, int(y), int(x), 0] > 200


def test_frontal_view_puts_the_left_side_on_the_right(cycle):
    stim = build_stimulus(cycle, camera=Camera(azimuth=0, elevation=0), style=points_only())
    lw, rw = stim.points[:, MARKERS.index("left_wrist"), 0], stim.points[:, MARKERS.index("right_wrist"), 0]
    assert np.all(lw > rw)
    hips = np.array([[[10.0, 90, 0], [-10.0, 90, 0]]])  # left hip at +x, right at -x: faces +z
    left, up, facing = body_frame(hips, 0, 1)
    np.testing.assert_allclose(facing, [0, 0, 1])
    np.testing.assert_allclose(left, [1, 0, 0])


def test_inversion_and_mirror_move_dots_where_they_should(cycle):
    style = points_only()
    base = build_stimulus(cycle, style=style)
    inv = build_stimulus(cycle, style=style, manipulations=Manipulations(invert=True), scale=base.record["scale_px_per_unit"])
    mir = build_stimulus(cycle, style=style, manipulations=Manipulations(mirror=True), scale=base.record["scale_px_per_unit"])
    np.testing.assert_allclose(inv.points[..., 1], style.height - base.points[..., 1], atol=1e-9)
    np.testing.assert_allclose(inv.points[..., 0], base.points[..., 0], atol=1e-9)
    np.testing.assert_allclose(mir.points[..., 0], style.width - base.points[..., 0], atol=1e-9)
    head = MARKERS.index("head")
    x, y = inv.points[0, head]
    assert inv.frames[0, int(y), int(x), 0] > 200 and y > style.height / 2  # the head is now low


def test_rotation_about_the_vertical_axis_is_the_camera_azimuth(cycle):
    front = build_stimulus(cycle, camera=Camera(azimuth=0, elevation=0), style=points_only(), render=False)
    side = build_stimulus(cycle, camera=Camera(azimuth=90, elevation=0), style=points_only(), render=False)
    hips = [MARKERS.index("left_hip"), MARKERS.index("right_hip")]
    assert np.ptp(front.points[0, hips, 0]) > 5 * np.ptp(side.points[0, hips, 0])  # hips overlap from the side


def test_spatial_scrambling_keeps_each_trajectory(cycle):
    base = build_stimulus(cycle, style=points_only(), render=False)
    scr = build_stimulus(cycle, style=points_only(), manipulations=Manipulations(spatial_scramble=True), seed=3,
                         scale=base.record["scale_px_per_unit"], render=False)
    shape = lambda p: p - p.mean(axis=0)
    np.testing.assert_allclose(shape(scr.points), shape(base.points), atol=1e-9)
    assert np.abs(scr.points.mean(axis=0) - base.points.mean(axis=0)).max() > 5
    again = build_stimulus(cycle, style=points_only(), manipulations=Manipulations(spatial_scramble=True), seed=3,
                           scale=base.record["scale_px_per_unit"], render=False)
    np.testing.assert_array_equal(again.points, scr.points)  # reproducible from the seed


def test_phase_scrambling_shifts_each_dot_in_time(cycle):
    base = build_stimulus(cycle, style=points_only(), render=False)
    ph = build_stimulus(cycle, style=points_only(), manipulations=Manipulations(phase_scramble=True), seed=5,
                        scale=base.record["scale_px_per_unit"], render=False)
    for i, s in enumerate(ph.record["phase_shifts_frames"]):
        np.testing.assert_allclose(ph.points[:, i], np.roll(base.points[:, i], -s, axis=0), atol=1e-9)


def test_noise_dots_number_what_was_asked(cycle):
    stim = build_stimulus(cycle, style=points_only(), manipulations=Manipulations(noise_dots=25))
    assert stim.points.shape[1] == 17 + 25 and stim.record["dots"] == 42
    lit = (stim.frames[0, ..., 0] > 0)
    from scipy import ndimage
    _, blobs = ndimage.label(lit)
    assert 25 <= blobs <= 42  # dots may overlap, never more than drawn


def test_limited_lifetime_replaces_dots_at_the_set_rate(cycle):
    n_dots, life = 8, 4
    stim = build_stimulus(cycle, style=points_only(),
                          manipulations=Manipulations(lifetime_dots=n_dots, lifetime_frames=life), seed=2)
    n = stim.points.shape[0]
    expected = n_dots * (n - 1) / life
    assert abs(stim.record["lifetime_replacements"] - expected) <= n_dots
    assert stim.points.shape[1] == n_dots


def test_speed_and_loop(cycle):
    fast = build_stimulus(cycle, style=points_only(), manipulations=Manipulations(speed=2.0), render=False)
    assert fast.points.shape[0] == round((cycle.n_frames - 1) / 2) + 1
    looped = build_stimulus(cycle, style=points_only(), manipulations=Manipulations(loops=3, loop_blend=2), render=False)
    assert looped.points.shape[0] == 3 * cycle.n_frames
    assert looped.record["closure_error_px"] < 5  # a well segmented cycle closes


def test_stick_figure_cannot_be_scrambled(cycle):
    with pytest.raises(SpecError, match=r"mode 'both' draws the stick figure.*use mode 'points'"):
        build_stimulus(cycle, manipulations=Manipulations(spatial_scramble=True))


def test_mp4_decodes_with_the_expected_frames_size_and_rate(cycle, tmp_path):
    stim = build_stimulus(cycle, style=DisplayStyle(width=320, height=240))
    info = read_video_info(write_mp4(stim.frames, tmp_path / "s.mp4", 30.0))
    assert info == {"frames": len(stim.frames), "size": (320, 240), "fps": 30.0}
    info = read_video_info(write_mp4(stim.frames[:20], tmp_path / "n.mp4", 29.97))
    assert info["frames"] == 20 and info["fps"] == pytest.approx(29.97, abs=0.01)
    gif = write_gif(stim.frames[:5], tmp_path / "s.gif", 30)
    from PIL import Image
    assert Image.open(gif).n_frames == 5
    with pytest.raises(ParameterError, match=r"needs an even width and height; got 321x240"):
        write_mp4(np.zeros((2, 240, 321, 3), np.uint8), tmp_path / "odd.mp4", 30)


SPEC = {
    "name": "t", "seed": 1, "outputs": ["png", "mp4", "contact_sheet"],
    "defaults": {"style": {"width": 160, "height": 120, "dot_radius": 2, "line_width": 1},
                 "manipulations": {"loops": 1}},
    "stimuli": [{"id": "a", "walker": {"style": "neutral", "cycles": 2, "fps": 30}},
                {"id": "b", "walker": {"style": "sad", "cycles": 2, "fps": 30}, "manipulations": {"invert": True}}],
}


def test_set_renders_deterministically_with_manifests(tmp_path):
    spec = validate_spec(SPEC)
    m1 = render_set(spec, tmp_path / "one", progress=False)
    m2 = render_set(spec, tmp_path / "two", progress=False)
    files1 = {f["name"]: f["sha256"] for r in m1["stimuli"] for f in r["files"]}
    files2 = {f["name"]: f["sha256"] for r in m2["stimuli"] for f in r["files"]}
    pngs = [k for k in files1 if k.endswith(".png")]
    assert pngs and all(files1[k] == files2[k] for k in pngs)  # byte-identical PNG frames
    saved = json.loads((tmp_path / "one" / "manifest.json").read_text())
    rec = saved["stimuli"][1]
    assert rec["id"] == "b" and rec["manipulations"]["invert"] is True and rec["seed"] == 2
    assert rec["frames"] > 0 and rec["fps"] == 30.0 and rec["synthetic"] is True
    assert saved["stimuli"][0]["scale_px_per_unit"] == rec["scale_px_per_unit"]  # shared scale
    csv_text = (tmp_path / "one" / "manifest.csv").read_text()
    assert csv_text.splitlines()[0].startswith("id,source,synthetic,seed,frames,fps")
    with pytest.raises(SpecError, match=r"already holds a stimulus set"):
        render_set(spec, tmp_path / "one", progress=False)


@pytest.mark.parametrize("change, message", [
    (lambda s: s["stimuli"][0].update(manipulations={"inverted": True}),
     r"stimuli\[0\].manipulations: unknown key 'inverted'; allowed: invert, lifetime_dots"),
    (lambda s: s["defaults"]["style"].update(dot_radius=-2),
     r"stimuli\[0\].style: dot_radius must be a finite number >= 0; got -2"),
    (lambda s: s["defaults"]["style"].update(width="abc"), r"stimuli\[0\].style.width: Input should be a valid integer"),
    (lambda s: s["stimuli"][1].update(walker=None, clip="missing.bvh") or s["stimuli"][1].pop("walker"),
     r"stimuli\[1\].clip: no such file"),
    (lambda s: s.update(outputs=["mp4", "avi"]), r"outputs\[1\]: must be one of 'mp4', 'gif', .*; got 'avi'"),
    (lambda s: s["stimuli"][0].update(camera={"elevation": 95}),
     r"stimuli\[0\].camera: elevation must be between -90 and 90 degrees; got 95"),
    (lambda s: s["stimuli"][1].update(id="a"), r"stimuli\[1\].id: duplicate id 'a'"),
    (lambda s: s["stimuli"][0].update(style={"mode": "dots"}),
     r"stimuli\[0\].style: mode must be one of 'points', 'stick', 'both'; got 'dots'"),
])
def test_bad_specs_name_the_key(change, message):
    import copy
    spec = copy.deepcopy(SPEC)
    change(spec)
    with pytest.raises(ConfigError, match=message):
        validate_spec(spec)


def test_spec_file_and_cli(tmp_path):
    walk = generate_walk("happy", cycles=2, fps=30)
    write_bvh(walk, tmp_path / "happy.bvh")
    (tmp_path / "set.yaml").write_text(
        "name: cli\noutputs: [mp4]\ndefaults: {style: {width: 160, height: 120}}\n"
        "stimuli:\n  - id: happy\n    clip: happy.bvh\n")
    assert load_spec(tmp_path / "set.yaml")["stimuli"][0]["clip"].endswith("happy.bvh")
    proc = run_cli("stimuli", "render", tmp_path / "set.yaml", "-o", tmp_path / "out", "--quiet")
    assert proc.returncode == 0, proc.stderr
    assert read_video_info(tmp_path / "out" / "happy.mp4")["size"] == (160, 120)
    (tmp_path / "bad.yaml").write_text("stimuli: [unclosed\n")
    with pytest.raises(ConfigError, match=r"^bad.yaml line \d+: not valid YAML"):
        load_spec(tmp_path / "bad.yaml")
