"""Points files (``affectlab-points/1``, :mod:`stimuli.points_file`): exact to the quantum
on real stimuli, drawn back by the lab renderer as the MP4's frames were, compact, written
atomically beside every built stimulus, and a damaged or hostile file refused in one line
naming the file and the key."""
from __future__ import annotations

import base64
import json
import os

import numpy as np
import pytest

from motion_core.errors import DataFileError
from tests.conftest import requires_bandai


def _cycle(clip):
    from motion_core import extract_cycle, segment_cycles

    return extract_cycle(clip, segment_cycles(clip, accepted_only=True)[0])


@pytest.fixture(scope="module")
def walker_stimulus():
    from motion_core import generate_walk
    from stimuli.display import DisplayStyle, Manipulations, build_stimulus

    clip = _cycle(generate_walk("sad", cycles=3))
    # every manipulation that changes the points: what the file holds is after all of them
    return build_stimulus(clip, style=DisplayStyle(width=320, height=240, mode="points"),
                          manipulations=Manipulations(invert=True, mirror=True, phase_scramble=True, noise_dots=9,
                                                      speed=1.5, loops=2, loop_blend=2), seed=11)


def _round_trip(stim, path, **kw):
    from stimuli.points_file import read_points, write_points

    write_points(stim, path, **kw)
    back = read_points(path)
    q = back.header.quantum
    vis = stim.visible
    assert back.points.shape == stim.points.shape and np.array_equal(back.visible, vis)
    assert np.max(np.abs(back.points[vis] - stim.points[vis])) <= q / 2
    assert np.all(np.round(back.points / q) == back.points / q)     # multiples of the quantum
    return back


def test_walker_stimulus_round_trip_exact_to_the_quantum(walker_stimulus, tmp_path):
    from dataclasses import replace

    back = _round_trip(walker_stimulus, tmp_path / "sad.points.json", synthetic=True)
    h = back.header
    assert (h.id, h.quantum, h.n_dots, h.synthetic, h.style.mode) == ("sad", 0.125, 17 + 9, True, "points")
    assert h.n_frames == walker_stimulus.points.shape[0] and h.fps == walker_stimulus.fps
    assert back.edges.shape == (0, 2) and h.sha256_mp4 is None
    assert oct(os.stat(tmp_path / "sad.points.json").st_mode & 0o777) == "0o644"
    # drawn back by the lab renderer: the stimulus's own frames but for rim pixels, a dot moved by at most
    # sqrt(2) q / 2 px changing a pixel's coverage by at most that (255 sqrt(2) / 16 = 23 levels at q = 1/8)
    ks = np.arange(0, h.n_frames, 9)                  # every 9th frame: enough, and quick
    frames = replace(back, points=back.points[ks], visible=back.visible[ks]).frames()
    assert frames.shape == walker_stimulus.frames[ks].shape
    diff = np.abs(frames.astype(int) - walker_stimulus.frames[ks])
    per_shape = 255 * np.sqrt(2) * h.quantum / 2 + 1
    assert diff.mean() < 0.1 and diff.max() <= 2 * per_shape      # two overlapping dots at worst


@requires_bandai
def test_bandai_stimulus_round_trip_and_mp4_beside(load_bandai, tmp_path):
    from stimuli.display import DisplayStyle, build_stimulus
    from stimuli.output import sha256, write_mp4
    from stimuli.points_file import points_path
    from tests.conftest import BANDAI

    clip = _cycle(load_bandai(BANDAI / "dataset-2" / "dataset-2_walk_feminine_001.bvh"))
    stim = build_stimulus(clip, style=DisplayStyle(width=320, height=240, mode="both", highlight="head"))
    mp4 = write_mp4(stim.frames, tmp_path / "feminine.mp4", stim.fps)
    back = _round_trip(stim, points_path(mp4), sha256_mp4=sha256(mp4))
    assert points_path(mp4).name == "feminine.points.json" and back.header.sha256_mp4 == sha256(mp4)
    assert back.header.style.highlight.dot == 0 and len(back.edges) > 10
    assert np.abs(back.frames().astype(int) - stim.frames).mean() < 0.1
    # compact: a small fraction of the MP4
    assert points_path(mp4).stat().st_size < 0.5 * mp4.stat().st_size


def test_far_points_take_a_coarser_quantum_still_exact(walker_stimulus, tmp_path):
    from dataclasses import replace

    far = replace(walker_stimulus, points=walker_stimulus.points + 5000.0)   # beyond 4095 px: 1/4 px
    back = _round_trip(far, tmp_path / "far.points.json")
    assert back.header.quantum == 0.25


@pytest.fixture(scope="module")
def good_file(walker_stimulus, tmp_path_factory):
    from stimuli.points_file import write_points

    return json.loads(write_points(walker_stimulus, tmp_path_factory.mktemp("good") / "s.points.json").read_text())


def _hostile(good):
    short = base64.b64encode(base64.b64decode(good["points"])[:-4]).decode()
    bits = base64.b64decode(good["visible"])[:-3]
    return {
        "format": {**good, "format": "affectlab-points/2"},
        "unknown key": {**good, "script": "<script>alert(1)</script>"},
        "id": {**good, "id": "../../etc/passwd"},
        "n_frames": {**good, "n_frames": 10 ** 6, "n_dots": 100},
        "points": {**good, "points": short},
        "visible": {**good, "visible": base64.b64encode(bits).decode()},
        "edges[0]": {**good, "style": {**good["style"], "mode": "both"}, "edges": [[0, 10 ** 4]]},
        "style.line_colour[1]": {**good, "style": {**good["style"], "line_colour": [0, -1, 0]}},
        "quantum": {**good, "quantum": 0.3},
        "fps": {**good, "fps": "30"},
    }


@pytest.mark.parametrize("key", list(_hostile({"points": "AAAA", "visible": "AA==", "style": {}})))
def test_damaged_or_hostile_file_refused_in_one_line(good_file, tmp_path, key):
    from stimuli.points_file import read_points

    path = tmp_path / "bad.points.json"
    path.write_text(json.dumps(_hostile(good_file)[key]))
    with pytest.raises(DataFileError) as err:
        read_points(path)
    message = str(err.value)
    assert "\n" not in message and message.startswith("bad.points.json: ")
    named = key if key != "unknown key" else "unknown key 'script'"
    assert named in message, message


@pytest.mark.parametrize("text, says", [("{", "not JSON"), ('{"a": 1, "a": 2}', "appears twice"),
                                        ('{"fps": NaN}', "NaN"), ("[1]", "must be a JSON object"),
                                        (b"\xff\xfe", "not UTF-8")])
def test_not_a_points_file_refused_in_one_line(tmp_path, text, says):
    from stimuli.points_file import read_points

    path = tmp_path / "x.points.json"
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    with pytest.raises(DataFileError, match=says) as err:
        read_points(path)
    assert "\n" not in str(err.value) and "x.points.json" in str(err.value)


def test_a_huge_file_is_refused_unread(tmp_path):
    from stimuli.points_file import MAX_BYTES, read_points

    path = tmp_path / "huge.points.json"
    with open(path, "wb") as fh:
        fh.truncate(MAX_BYTES + 1)
    with pytest.raises(DataFileError, match="over the"):
        read_points(path)


def test_every_rendered_mp4_has_its_points_file_in_the_manifest(tmp_path):
    """A study build's renderer (:class:`studies.building.StimulusRenderer`, used by every
    builder) and a stimulus set (:func:`stimuli.stimulus_set.render_set`)."""
    from motion_core import generate_walk
    from stimuli.output import sha256
    from stimuli.points_file import read_points
    from stimuli.stimulus_set import render_set, validate_spec
    from studies.building import BuildDisplay, StimulusRenderer

    clip = _cycle(generate_walk("neutral", cycles=3))
    renderer = StimulusRenderer(tmp_path / "build", BuildDisplay(width=160, height=120), clip, synthetic=True)
    renderer(clip, "neutral_01", "neutral", "full")
    entry = renderer.stimuli[0]
    points = tmp_path / "build" / entry["points"]["file"]
    assert entry["points"]["file"] == "stimuli/neutral_01.points.json" and entry["points"]["sha256"] == sha256(points)
    header = read_points(points).header
    assert header.sha256_mp4 == entry["sha256"] and header.synthetic is True and header.width == 160

    spec = validate_spec({"outputs": ["mp4"], "defaults": {"style": {"width": 160, "height": 120}},
                          "stimuli": [{"id": "w", "walker": {"style": "happy", "cycles": 2}}]})
    manifest = render_set(spec, tmp_path / "set", progress=False)
    files = {f["name"]: f["sha256"] for f in manifest["stimuli"][0]["files"]}
    assert set(files) == {"w.mp4", "w.points.json"}
    assert read_points(tmp_path / "set" / "w.points.json").header.sha256_mp4 == files["w.mp4"]
    assert sha256(tmp_path / "set" / "w.points.json") == files["w.points.json"]


def test_padding_bits_of_the_mask_must_be_zero(tmp_path):
    from motion_core import generate_walk
    from stimuli.display import DisplayStyle, Manipulations, build_stimulus
    from stimuli.points_file import read_points, write_points

    stim = build_stimulus(_cycle(generate_walk("tired", cycles=3)), style=DisplayStyle(width=64, height=48,
                          mode="points"), manipulations=Manipulations(noise_dots=2), render=False)
    path = write_points(stim, tmp_path / "t.points.json")
    doc = json.loads(path.read_text())
    assert doc["n_frames"] * doc["n_dots"] % 8, "the test needs a mask with padding bits"
    bits = bytearray(base64.b64decode(doc["visible"]))
    bits[-1] |= 1
    path.write_text(json.dumps({**doc, "visible": base64.b64encode(bytes(bits)).decode()}))
    with pytest.raises(DataFileError, match=r"^t.points.json: visible: .*unused bits"):
        read_points(path)
