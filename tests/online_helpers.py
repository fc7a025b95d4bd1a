"""A small built study for the online tests: three synthetic walks rendered to MP4 with the
points file written beside each from the same stimulus (as the builders do), a choice block
with one practice trial, a rating block and a questionnaire block of every item type the
page answers; breaks every two trials."""
from __future__ import annotations

import json
import tempfile
from pathlib import Path

import yaml

from tests.study_fixture import CONSENT_VALUES

STYLES = ("neutral", "happy", "sad")
ITEMS = [
    {"id": "looked_at", "type": "choice", "question": "What did you look at <i>most</i>?",
     "choices": ["head", "arms & hands", "legs"]},
    {"id": "easy", "type": "agreement", "question": "Rating the walks was easy.", "media": "media/scale.png",
     "description": "A statement about the task.", "example": {"text": "For example: 7 if it was very easy."}},
    {"id": "fun", "type": "yes_no", "question": "Was it fun?",
     "follow_up": {"question": "How much fun?", "scale": {"min": 1, "max": 5, "low": "a little", "high": "a lot"}}},
    {"id": "mood", "type": "rating", "question": "Happy or sad?",
     "scale": {"min": -20, "max": 20, "low": "happy", "middle": "neutral", "high": "sad"}},
    {"id": "years", "type": "number", "question": "Years of experience in animation:", "min": 0, "max": 60},
    {"id": "comments", "type": "free_text", "question": "Any comments? (optional)", "max_length": 300},
]
_RENDERED: dict = {}


def _render(style: str, folder: Path) -> None:
    """``folder/<style>.mp4`` and ``<style>.points.json`` from one stimulus (rendered once
    per process, then copied)."""
    from motion_core import extract_cycle, generate_walk, segment_cycles
    from stimuli.display import DisplayStyle, build_stimulus
    from stimuli.output import sha256, write_mp4
    from stimuli.points_file import write_points

    if style not in _RENDERED:
        walk = generate_walk(style, cycles=2, fps=30)
        cycle = extract_cycle(walk, segment_cycles(walk, accepted_only=True)[0])
        stim = build_stimulus(cycle, style=DisplayStyle(width=160, height=120, dot_radius=3, line_width=2))
        with tempfile.TemporaryDirectory() as tmp:
            mp4 = write_mp4(stim.frames, Path(tmp) / f"{style}.mp4", 30)
            points = write_points(stim, Path(tmp) / f"{style}.points.json", sha256_mp4=sha256(mp4), synthetic=True)
            _RENDERED[style] = (mp4.read_bytes(), points.read_bytes())
    video, points = _RENDERED[style]
    (folder / f"{style}.mp4").write_bytes(video)
    (folder / f"{style}.points.json").write_bytes(points)


def study_spec() -> dict:
    stimuli = [{"id": s, "file": f"stimuli/{s}.mp4", "class": s} for s in STYLES]
    return {"study": "onlinetest", "version": "1", "seed": 5, "consent_form": "example",
            "consent_values": {**CONSENT_VALUES, "study": "Walks <script>x</script> & styles"},
            "classes": list(STYLES), "break_every": 2,
            "display": {"size": [640, 480], "stimulus_size": [160, 120]},
            "blocks": [
                {"name": "validation", "type": "choice", "question": "Which style?", "choices": list(STYLES),
                 "practice": 1, "stimuli": stimuli},
                {"name": "ratings", "type": "rating", "question": "How {class} is it?",
                 "scale": {"min": 1, "max": 7, "low": "not", "high": "very"},
                 "stimuli": [{**s, "id": f"{s['id']}_r"} for s in stimuli[1:]]},
                {"name": "about", "type": "questionnaire", "instructions": "A few questions to finish.",
                 "items": ITEMS}]}


def make_online_study(folder: Path, spec: dict | None = None) -> Path:
    """A built study in ``folder`` (study.yaml, manifest.json, stimuli with points files)."""
    stimuli = folder / "stimuli"
    stimuli.mkdir(parents=True, exist_ok=True)
    for style in STYLES:
        _render(style, stimuli)
    from PIL import Image

    (folder / "media").mkdir(exist_ok=True)
    Image.new("RGB", (120, 40), (40, 90, 160)).save(folder / "media" / "scale.png")
    spec = spec or study_spec()
    (folder / "study.yaml").write_text(yaml.safe_dump(spec, allow_unicode=True), encoding="utf-8")
    manifest = {"builder": "test", "study": spec["study"],
                "stimuli": [{"id": s, "file": f"stimuli/{s}.mp4", "points": f"stimuli/{s}.points.json"}
                            for s in STYLES]}
    (folder / "manifest.json").write_text(json.dumps(manifest), encoding="utf-8")
    return folder


class OnlineServer:
    """``affectlab online serve SITE --data DATA --port 0`` as a subprocess; ``base`` is
    the address it printed."""

    def __init__(self, site, data, key_file, *extra):
        import os
        import subprocess
        import sys
        from urllib.parse import urlsplit

        cmd = [sys.executable, "-m", "studies", "online", "serve", str(site), "--data", str(data),
               "--key-file", str(key_file), "--port", "0", *map(str, extra)]
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     env={**os.environ, "PYTHONUNBUFFERED": "1"})
        url = None
        for line in self.proc.stdout:
            if line.startswith("open "):
                url = line.split()[1]
                break
        if url is None:
            self.stop()
            raise RuntimeError(f"online serve did not start: {self.proc.stderr.read()[-2000:]}")
        parts = urlsplit(url)
        self.base = f"{parts.scheme}://{parts.netloc}"
        self.data = Path(data)

    def stop(self) -> None:
        from tests.browser_helpers import stop_server

        stop_server(self.proc)

    def rows(self) -> list:
        """Every row of every session file in the data folder."""
        from studies.datafiles import read_rows

        return [r for tsv in sorted(self.data.glob("sub-*/ses-*/beh/*_beh.tsv")) for r in read_rows(tsv)]


PROLIFIC = {"PROLIFIC_PID": "5f0c3e2a9b8d7c6e5f4a3b21", "STUDY_ID": "6a1b2c3d4e5f60718293a4b5",
            "SESSION_ID": "7a1b2c3d4e5f60718293a4b5"}


def state(page) -> dict:
    return page.evaluate("() => window.affectlab ? window.affectlab.state() : {}")


def _answer_trial(page) -> None:
    """Press a number key until the plugin takes it (it ignores keys before the stimulus's
    onset), then Return."""
    import time

    index = state(page)["trial_index"]
    deadline = time.monotonic() + 10
    while not (page.text_content(".affectlab-answer") or "").strip():
        if state(page).get("trial_index") != index or time.monotonic() > deadline:
            return
        page.keyboard.press("2")
        time.sleep(0.05)
    page.keyboard.press("Enter")


def _answer_item(page, *, mouse: bool) -> None:
    """Answer the questionnaire item on the screen: keys (number keys, arrows, typing,
    Return) or the mouse (a click on an option, a drag of the slider, the Confirm button)."""
    if page.locator(".jspsych-survey-multi-choice").count():
        if mouse:
            page.locator(".jspsych-survey-multi-choice-option label").first.click()
        else:
            page.keyboard.press("1")
    elif page.locator(".jspsych-survey-likert").count():
        if mouse:
            page.locator(".jspsych-survey-likert-opts li label").nth(3).click()
        else:
            page.keyboard.press("4")
    elif page.locator("input[type=range]").count():
        slider = page.locator("input[type=range]")
        box = slider.bounding_box()
        if mouse:
            y = box["y"] + box["height"] / 2
            page.mouse.move(box["x"] + box["width"] / 2, y)
            page.mouse.down()
            page.mouse.move(box["x"] + box["width"] * 0.8, y, steps=8)
            page.mouse.up()
        else:
            slider.focus()
            for _ in range(3):
                page.keyboard.press("ArrowRight")
    elif page.locator("input[name=answer][type=number]").count():
        page.fill("input[name=answer]", "3")
    else:
        page.locator("input[type=text], textarea").first.fill("fine <b>thanks</b>")
    if mouse:
        page.locator("input[type=submit], button.jspsych-btn").last.click()
    else:
        page.locator("input[type=submit]").last.focus() if page.locator("textarea").count() else None
        page.keyboard.press("Enter")


def advance(page, until, *, mouse: bool = False, timeout: float = 30.0, seen: list | None = None) -> dict:
    """Drive the page screen by screen, as a participant would, until ``until(state)`` is
    true (each screen's name is appended to ``seen``); returns the state."""
    import time

    deadline = time.monotonic() + timeout
    acted, acted_at = None, 0.0
    while True:
        s = state(page)
        if s and until(s):
            return s
        if time.monotonic() > deadline:
            raise TimeoutError(f"the page stayed at {s}")
        screen = s.get("screen")
        # act once on each screen shown (s["shown"] counts them), again only if it stays 3 s
        if (s.get("shown"), s.get("posted")) == acted and screen != "trial" and time.monotonic() - acted_at < 3:
            time.sleep(0.05)
            continue
        acted, acted_at = (s.get("shown"), s.get("posted")), time.monotonic()
        if seen is not None and (not seen or seen[-1] != screen):
            seen.append(screen)
        if screen == "fullscreen":
            page.keyboard.press("Enter")
        elif screen == "consent":
            page.click("button:has-text('Next')")
        elif screen == "consent-last":
            page.click("button:has-text('I agree')")
        elif screen == "fields":
            page.keyboard.press("2")                       # the second gender
            page.fill("input[name=age]", "34")
            page.click("#jspsych-survey-html-form-next")
        elif screen in ("instructions", "break", "practice-end", "resume", "debriefing", "end", "item-description"):
            if mouse:
                page.click("button.jspsych-btn")
            else:
                page.keyboard.press("Space")
        elif screen == "trial":
            _answer_trial(page)
        elif screen == "item":
            _answer_item(page, mouse=mouse)
        elif screen in ("stopped", "refused", "declined"):
            raise AssertionError(f"the page stopped: {s}")
        time.sleep(0.03)
