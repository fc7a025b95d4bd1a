"""The stimuli drawn live on a <canvas> (``stimuli/web/motion-player.js``) against the lab
renderer, and the jsPsych motion-trial plugin run by keys and the mouse, in Debian's
Chromium (Playwright, headless; nothing from the network: every script is put into the page).

Pixel tolerance of a canvas frame against :func:`stimuli.raster.rasterise`'s frame of the
same points: the mean absolute difference over the frame under 1 level (of 255), over
the figure's pixels (those either image draws) under 8 levels, and 99% of the pixels
within 16 levels. The two differ only on the antialiased rims of dots and lines (the
canvas covers the pixel's area, the lab renderer ramps over the distance to the pixel's
centre); measured: 0.06-0.19 levels over the frame, 2.5-5.8 over the figure, 99.5-99.98%
within 16, at most about 75 levels on a rim pixel. The frame a quarter loop on is far
outside the tolerance (the test could fail).
"""
from __future__ import annotations

import base64
import io
import json
from pathlib import Path

import numpy as np
import pytest

from tests.browser_helpers import CHROMIUM, launch_chromium
from tests.conftest import BANDAI, bandai_files

ROOT = Path(__file__).resolve().parents[1]
PLAYER = ROOT / "stimuli" / "web" / "motion-player.js"
PLUGIN = ROOT / "studies" / "online" / "web" / "plugin-affectlab-motion.js"
VENDOR = ROOT / "studies" / "online" / "web" / "vendor"

pytestmark = [pytest.mark.skipif(not CHROMIUM.exists(), reason=f"Debian's chromium is not installed at {CHROMIUM} "
                                                                f"(scripts/setup.sh installs it)"),
              pytest.mark.slow]

MEAN_LEVELS, FIGURE_LEVELS, WITHIN, SHARE = 1.0, 8.0, 16, 0.99


def _cycle(style_name="happy"):
    from motion_core import extract_cycle, generate_walk, segment_cycles

    walk = generate_walk(style_name, cycles=3)
    return extract_cycle(walk, segment_cycles(walk, accepted_only=True)[0])


@pytest.fixture(scope="module")
def stimuli(tmp_path_factory):
    """Points files of real stimuli (the SYNTHETIC walker's cycle; a Bandai walk when the
    shared data are there), each mode and a manipulated one, with the lab's frames."""
    from motion_core import extract_cycle, read_bvh, segment_cycles
    from stimuli.display import DisplayStyle, Manipulations, build_stimulus
    from stimuli.points_file import write_points

    folder = tmp_path_factory.mktemp("points")
    cycle = _cycle()
    cases = {"points": (cycle, DisplayStyle(width=320, height=240, mode="points"), Manipulations()),
             "stick": (cycle, DisplayStyle(width=320, height=240, mode="stick", line_width=3.0), Manipulations()),
             "both": (cycle, DisplayStyle(width=320, height=240, mode="both", highlight="head"), Manipulations()),
             "manipulated": (cycle, DisplayStyle(width=320, height=240, mode="points", dot_colour="#ffd040",
                                                 background=(20, 30, 60)),
                             Manipulations(invert=True, spatial_scramble=True, noise_dots=12, speed=1.25))}
    if bandai_files():
        walk = read_bvh(BANDAI / "dataset-1" / "dataset-1_walk_normal_001.bvh")
        cases["bandai"] = (extract_cycle(walk, segment_cycles(walk, accepted_only=True)[0]),
                           DisplayStyle(width=320, height=240, mode="both", dot_radius=4.0, line_width=2.0),
                           Manipulations())
    out = {}
    for name, (clip, style, manipulations) in cases.items():
        stim = build_stimulus(clip, style=style, manipulations=manipulations, seed=5)
        path = write_points(stim, folder / f"{name}.points.json", synthetic=name != "bandai")
        out[name] = (path.read_text(encoding="utf-8"), stim)
    return out


@pytest.fixture(scope="module")
def page():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = launch_chromium(p)
        pg = browser.new_page(viewport={"width": 900, "height": 700})
        yield pg
        browser.close()


def _scripts(*paths) -> str:
    return "".join(f"<script>{Path(p).read_text(encoding='utf-8')}</script>" for p in paths)


DRAW = """([text, frames, scale]) => {
  const stim = AffectlabPlayer.decode(text), c = document.getElementById('c');
  c.width = Math.round(stim.width * scale); c.height = Math.round(stim.height * scale);
  const ctx = c.getContext('2d');
  return frames.map((k) => { AffectlabPlayer.drawFrame(ctx, stim, k, {scale}); return c.toDataURL('image/png'); });
}"""


def _draw(page, text, frames, scale=1.0) -> list:
    page.set_content(f"<html><body><canvas id='c'></canvas>{_scripts(PLAYER)}</body></html>")
    from PIL import Image

    shots = page.evaluate(DRAW, [text, list(frames), scale])   # PNG: lossless, the canvas's own pixels
    return [np.asarray(Image.open(io.BytesIO(base64.b64decode(s.split(",", 1)[1]))).convert("RGBA")) for s in shots]


def _shape(shot, height, width):
    assert shot.shape == (height, width, 4)
    return shot[..., :3].astype(int)


def _differences(canvas, lab):
    diff = np.abs(canvas - lab).max(axis=2)
    background = lab[0, 0]
    figure = np.any(lab != background, axis=2) | np.any(canvas != background, axis=2)
    return float(np.abs(canvas - lab).mean()), float(np.abs(canvas - lab)[figure].mean()), float(
        np.mean(diff <= WITHIN))


@pytest.mark.parametrize("name", ["points", "stick", "both", "manipulated", "bandai"])
def test_canvas_frame_equals_lab_renderer(page, stimuli, name):
    if name not in stimuli:
        pytest.skip(f"shared Bandai data not found at {BANDAI}")
    text, stim = stimuli[name]
    n, h, w = stim.frames.shape[:3]
    ks = [0, n // 2, n - 1]
    shots = _draw(page, text, ks)
    for k, shot in zip(ks, shots):
        mean, figure, share = _differences(_shape(shot, h, w), stim.frames[k].astype(int))
        assert mean < MEAN_LEVELS and figure < FIGURE_LEVELS and share >= SHARE, (name, k, mean, figure, share)
    # the frame a quarter loop on is not the same picture: the tolerance tells frames apart
    _, figure, _ = _differences(_shape(shots[0], h, w), stim.frames[(n // 4) % n].astype(int))
    assert figure > 3 * FIGURE_LEVELS, (name, figure)


def test_canvas_scaled_equals_lab_renderer_at_that_size(page, stimuli):
    """The plugin draws at scale x devicePixelRatio canvas pixels per stimulus pixel: the
    same as the lab renderer drawing the points, radii and widths that much larger."""
    from dataclasses import replace

    from motion_core.families import MARKERS
    from stimuli.display import EDGE_INDEX, DisplayStyle
    from stimuli.raster import rasterise

    text, stim = stimuli["both"]
    style = DisplayStyle(**stim.record["style"])
    big = replace(style, width=2 * style.width, height=2 * style.height, dot_radius=2 * style.dot_radius,
                  line_width=2 * style.line_width)
    lab = rasterise(2 * stim.points[[3]], stim.visible[[3]], EDGE_INDEX, big, highlight=MARKERS.index("head"),
                    highlight_radius=2 * 1.6 * style.dot_radius)[0]
    (shot,) = _draw(page, text, [3], scale=2.0)
    mean, figure, share = _differences(_shape(shot, big.height, big.width), lab.astype(int))
    assert mean < MEAN_LEVELS and figure < FIGURE_LEVELS and share >= SHARE, (mean, figure, share)


def test_player_refuses_a_damaged_file_in_one_line(page, stimuli):
    text, _ = stimuli["points"]
    good = json.loads(text)
    page.set_content(f"<html><body>{_scripts(PLAYER)}</body></html>")
    bad = {"format": {**good, "format": "affectlab-points/9"},
           "points": {**good, "points": good["points"][:-8]},
           "edges[0]": {**good, "edges": [[0, 400]]},
           "style.dot_colour": {**good, "style": {**good["style"], "dot_colour": [0, 0, 999]}},
           "n_frames": {**good, "n_frames": 10 ** 7}}
    for key, doc in bad.items():
        message = page.evaluate("(d) => { try { AffectlabPlayer.decode(d); return 'accepted'; } "
                                "catch (e) { return e.message; } }", doc)
        assert message.startswith(f"points file: {key}:") and "\n" not in message, (key, message)


# -- the plugin in a minimal jsPsych 8 page --------------------------------------------------

RUN = """([text, question, design, hz]) => {
  window.__data = null;
  const jsPsych = initJsPsych({on_finish: () => { window.__data = jsPsych.data.get().values()[0]; }});
  jsPsych.run([{type: jsPsychAffectlabMotion, stimulus: AffectlabPlayer.decode(text), question, design,
                refresh_hz: hz, scale: 1, progress: 'Trial 1 of 1'}]);
}"""


def _plugin_page(page, stimuli, question, design):
    text, _ = stimuli["both"]
    page.set_content(f"<html><head><style>{(VENDOR / 'jspsych.css').read_text(encoding='utf-8')}</style></head>"
                     f"<body>{_scripts(VENDOR / 'jspsych.min.js', PLAYER, PLUGIN)}</body></html>")
    hz = page.evaluate("() => new Promise((done) => { const t = []; const f = (s) => { t.push(s); "
                       "if (t.length < 31) requestAnimationFrame(f); else done(1000 * 30 / (t[30] - t[0])); }; "
                       "requestAnimationFrame(f); })")
    page.evaluate(RUN, [text, question, design, hz])
    return hz


def _visible(page, selector, timeout=10_000):
    page.wait_for_selector(f"{selector}[style*='visibility: visible']", state="attached", timeout=timeout)


def _data(page, timeout=10_000):
    page.wait_for_function("() => window.__data !== null", timeout=timeout)
    return page.evaluate("() => window.__data")


CHOICE = {"type": "choice", "text": "Which emotion?", "choices": [{"key": "1", "label": "happy"},
                                                                   {"key": "2", "label": "sad"}]}


def test_plugin_choice_trial_by_keys(page, stimuli):
    design = {"iti_s": 0.2, "fixation_s": 0.3, "fixation": {"shape": "cross", "size": 24, "colour": [255, 255, 255]},
              "min_view_s": 1.5, "min_view_loops": 0, "deadline_s": None, "max_presentation_s": None}
    hz = _plugin_page(page, stimuli, CHOICE, design)
    _visible(page, ".affectlab-question")           # the onset: question and stimulus up
    page.keyboard.press("1")                        # before the minimum viewing time (1.5 s): counted, ignored
    # the stimulus is on the canvas: its lines' and dots' colours (the 'both' style), on its background
    colours = page.evaluate("() => { const c = document.querySelector('canvas.affectlab-stimulus'); "
                            "const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; const n = {}; "
                            "for (let i = 0; i < d.length; i += 4) { const k = d[i] + ',' + d[i + 1] + ',' + d[i + 2]; "
                            "n[k] = (n[k] || 0) + 1; } return n; }")
    assert colours.get("170,170,170", 0) > 50 and colours.get("255,255,255", 0) > 50 and colours.get("0,0,0") > 1000
    _visible(page, ".affectlab-keys")
    page.keyboard.press("2")
    assert page.inner_text(".affectlab-answer").startswith("Your answer: sad")
    page.wait_for_timeout(150)
    page.keyboard.press("Enter")
    data = _data(page)
    assert data["response"] == "sad" and data["response_key"] == "2" and data["response_source"] == "keyboard"
    assert data["timed_out"] is False and data["early_keys"] == 1 and data["changes"] == 0
    assert data["onset_s"] > 0 and data["rt_s"] > data["first_rt_s"] > 1.5
    assert data["frames_drawn"] > 1.5 * hz / 2          # over 1.5 s, a frame on at least every other refresh
    # as planned, within a refresh early and a stalled frame or two late (a loaded machine)
    assert -0.02 < data["iti_shown_s"] - 0.2 < 0.15 and -0.02 < data["fixation_shown_s"] - 0.3 < 0.15
    assert 0 <= data["answers_from_s"] - 1.5 < 0.15
    assert data["dropped_frames"] >= 0 and data["frame_interval_mean_ms"] > 0


def test_plugin_rating_by_mouse_and_a_deadline(page, stimuli):
    rating = {"type": "rating", "text": "How happy?", "low": 1, "high": 7, "low_label": "not at all",
              "high_label": "very"}
    _plugin_page(page, stimuli, rating, {"max_presentation_s": 0.4})
    _visible(page, ".affectlab-slider")
    box = page.locator(".affectlab-slider").bounding_box()
    page.mouse.click(box["x"] + box["width"] - 4, box["y"] + box["height"] / 2)   # the scale's top end
    page.wait_for_timeout(700)                       # past the maximum presentation: the stimulus gone
    page.keyboard.press("Enter")
    data = _data(page)
    assert data["response"] == 7 and data["response_source"] == "mouse" and data["rt_s"] > 0
    assert 0.35 < data["stimulus_shown_s"] < 0.55 and data["frames_drawn"] > 0

    wide = {"type": "rating", "text": "How sad?", "low": -3, "high": 3, "low_label": "", "high_label": ""}
    _plugin_page(page, stimuli, wide, {"deadline_s": 0.8})
    _visible(page, ".affectlab-keys")
    page.keyboard.press("ArrowRight")                # the first press: the midpoint
    page.keyboard.press("ArrowRight")
    assert page.inner_text(".affectlab-answer").startswith("Your answer: 1")
    data = _data(page)                               # not confirmed by the deadline
    assert data["timed_out"] is True and data["response"] is None and data["rt_s"] is None
    assert data["first_rt_s"] > 0 and data["changes"] == 1 and data["frames_drawn"] > 0
