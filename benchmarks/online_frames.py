"""Stimuli drawn live on a <canvas> in the browser: the frames the online motion trial
(``studies/online/web/plugin-affectlab-motion.js`` in a jsPsych 8 page, headless Debian
Chromium) draws over a 10 s stimulus at 800x600 against the refreshes in that time, the
dropped frames (requestAnimationFrame intervals over 1.5 refresh periods), and the size
of a stimulus's points file (what the page downloads) against its MP4.

    .venv/bin/python benchmarks/online_frames.py [--seconds 10] [--size 800 600] [--quick]

``--quick``: a 2 s stimulus. The stimulus is one gait cycle of a Bandai walk (the shared
data; the SYNTHETIC walker's when they are absent), point lights and sticks, looped by
the trial until its deadline. Headless Chromium paces requestAnimationFrame by its own
compositor clock (about 60 Hz), not a display's vertical blank; on a loaded machine its
dropped frames are the machine's, not a participant's browser's.

JSON line: benchmark, quick, ratio, baseline, source, seconds, size, refresh_hz,
frames_expected, frames_drawn, dropped_frames, dropped_pct, frame_interval_mean_ms,
frame_interval_sd_ms, repeated_frames, stimulus_frames, points_kb, mp4_kb, payload_ratio,
js_draw_ms (ratio: frames drawn over the refreshes expected in the stimulus's duration
at the measured refresh rate).
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

from _timing import BANDAI, ROOT, add_quick, print_json

sys.path.insert(0, str(ROOT))
from tests.browser_helpers import CHROMIUM, launch_chromium  # noqa: E402

WEB = ROOT / "studies" / "online" / "web"
PLAYER = ROOT / "stimuli" / "web" / "motion-player.js"
SCRIPTS = (WEB / "vendor" / "jspsych.min.js", PLAYER, WEB / "plugin-affectlab-motion.js")


def _args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=10.0, help="the stimulus's duration (the trial's deadline)")
    parser.add_argument("--size", type=int, nargs=2, default=(800, 600), help="the stimulus, pixels")
    add_quick(parser)
    args = parser.parse_args(argv)
    if args.quick:
        args.seconds = 2.0
    return args


def stimulus_files(folder: Path, width: int, height: int):
    """One gait cycle rendered as a build renders it: the MP4 and its points file."""
    from motion_core import extract_cycle, generate_walk, read_bvh, segment_cycles
    from stimuli.display import DisplayStyle, build_stimulus
    from stimuli.output import sha256, write_mp4
    from stimuli.points_file import points_path, write_points

    real = BANDAI / "dataset-1" / "dataset-1_walk_normal_001.bvh"
    walk, source = (read_bvh(real), real.name) if real.is_file() else (generate_walk("neutral", cycles=3),
                                                                       "SYNTHETIC walker")
    clip = extract_cycle(walk, segment_cycles(walk, accepted_only=True)[0])
    stim = build_stimulus(clip, style=DisplayStyle(width=width, height=height, mode="both"))
    mp4 = write_mp4(stim.frames, folder / "walk.mp4", stim.fps)
    points = write_points(stim, points_path(mp4), sha256_mp4=sha256(mp4), synthetic=not real.is_file())
    return source, mp4, points


RUN = """([text, seconds]) => new Promise((done) => {
  const stim = AffectlabPlayer.decode(text);
  // the refresh rate from 60 animation frames (their median interval: a frame dropped meanwhile does not lower it)
  const t = [];
  const tick = (s) => { t.push(s); if (t.length < 61) { requestAnimationFrame(tick); return; }
    const gaps = t.slice(1).map((v, i) => v - t[i]).sort((a, b) => a - b), hz = 1000 / gaps[30];
    // the drawing alone, in the page's script (Chromium rasterises later, off this thread)
    const c = document.createElement('canvas'); c.width = stim.width; c.height = stim.height;
    const ctx = c.getContext('2d'), t0 = performance.now();
    for (let k = 0; k < 200; k++) AffectlabPlayer.drawFrame(ctx, stim, k);
    ctx.getImageData(0, 0, 1, 1);
    const drawMs = (performance.now() - t0) / 200;
    const jsPsych = initJsPsych({on_finish: () => done({hz, drawMs, data: jsPsych.data.get().values()[0]})});
    jsPsych.run([{type: jsPsychAffectlabMotion, stimulus: stim, refresh_hz: hz, scale: 1,
                  question: {type: 'choice', text: 'Which?', choices: [{key: '1', label: 'a'}, {key: '2', label: 'b'}]},
                  design: {deadline_s: seconds}}]);
  };
  requestAnimationFrame(tick);
})"""


def run_page(text: str, seconds: float, width: int, height: int) -> dict:
    """The motion trial in headless Chromium until its deadline; the plugin's data."""
    from playwright.sync_api import sync_playwright

    scripts = "".join(f"<script>{p.read_text(encoding='utf-8')}</script>" for p in SCRIPTS)
    with sync_playwright() as p:
        browser = launch_chromium(p)
        try:
            page = browser.new_page(viewport={"width": width + 100, "height": height + 200})
            page.set_content(f"<html><body>{scripts}</body></html>")
            return page.evaluate(RUN, [text, seconds])
        finally:
            browser.close()


def main(argv=None):
    args = _args(argv)
    if not CHROMIUM.exists():
        sys.exit(f"Debian's chromium is not installed at {CHROMIUM} (scripts/setup.sh installs it)")
    width, height = args.size
    with tempfile.TemporaryDirectory() as tmp:
        source, mp4, points = stimulus_files(Path(tmp), width, height)
        text = points.read_text(encoding="utf-8")
        points_kb, mp4_kb = points.stat().st_size / 1024, mp4.stat().st_size / 1024
        doc = json.loads(text)
    result = run_page(text, args.seconds, width, height)
    data, hz = result["data"], result["hz"]
    expected = round(data["stimulus_shown_s"] * hz) or 1
    drawn = data["frames_drawn"]
    facts = {"source": source, "seconds": args.seconds, "size": [width, height], "refresh_hz": round(hz, 2),
             "frames_expected": expected, "frames_drawn": drawn, "dropped_frames": data["dropped_frames"],
             "dropped_pct": round(100 * max(0, expected - drawn) / expected, 2),
             "frame_interval_mean_ms": data["frame_interval_mean_ms"],
             "frame_interval_sd_ms": data["frame_interval_sd_ms"], "repeated_frames": data["repeated_frames"],
             "stimulus_frames": doc["n_frames"], "points_kb": round(points_kb, 1), "mp4_kb": round(mp4_kb, 1),
             "payload_ratio": round(points_kb / mp4_kb, 3), "js_draw_ms": round(result["drawMs"], 3)}
    print(f"{source}, {doc['n_frames']} frames at {doc['fps']:g} fps, {width}x{height}: points file "
          f"{points_kb:.1f} KB, MP4 {mp4_kb:.1f} KB ({100 * points_kb / mp4_kb:.0f}%)")
    print(f"{args.seconds:g} s at {hz:.1f} Hz: {drawn} frames drawn of {expected} expected "
          f"({facts['dropped_pct']:.1f}% missing), {data['dropped_frames']} intervals over 1.5 periods, "
          f"interval {data['frame_interval_mean_ms']:.2f} +- {data['frame_interval_sd_ms']:.2f} ms; "
          f"drawFrame {facts['js_draw_ms']:.3f} ms in script")
    print_json(__file__, quick=args.quick, ratio=round(drawn / expected, 4),
               baseline="the refreshes expected in the stimulus's duration at the measured refresh rate", **facts)


if __name__ == "__main__":
    main()
