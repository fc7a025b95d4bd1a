"""``affectlab online pilot``: the whole online path piloted before launch. The real page
of a running pilot server (``affectlab online serve SITE --data DIR --allow-pilot``) is
driven in headless Chromium (Playwright with Debian's ``/usr/bin/chromium``, never a
downloaded browser) through the browser check, consent, the participant fields and every
trial and item, answered by keys and the mouse as the study type's simulated observer
(:meth:`studies.study_types.StudyType.observer`, the model ``simulate`` and the lab's
observer autopilot use).

Answers: the participant the server gives the id ``P00k`` answers exactly as ``affectlab
TYPE simulate STUDY_DIR N NEW_FOLDER --seed S`` writes ``P00k``
(:func:`studies.simulation.simulated_participant`; the lab autopilot's ``"responses":
{"default": "observer", "seed": S}`` gives the same). The id is known only once the
server has taken the consent, after the fields are sent, so the age and gender typed are
the observer's of the id expected next (``P001`` first, then the one after the last id
the server gave): in a new data folder, as a pilot's should be, they are the same; else
the progress line says whose they were.

What the server writes is simulated: it takes a consent only with the pilot token it
printed at start (``X-Affectlab-Pilot-Token``, added here to the page's consent request,
with an ``autopilot`` entry that says how the pilot answered), and writes that session's
header ``synthetic: true``; a data folder of real sessions is refused, as for
``simulate`` (:func:`consent.provenance.refuse_mixing`). The page itself is not changed:
it runs as a participant's does.

Keys and mouse: stimulus trials are answered by keys, as in the lab (number keys, or
arrows on a wide scale, then Return); consent by its buttons; with ``input="mouse"``
the other screens by clicks (items' options and scale points, the buttons), with
``"keys"`` by keys (Space, number keys, Return); sliders always by the arrow keys
(a drag cannot hit one exact value).
"""
from __future__ import annotations

import json
import secrets
import time
from dataclasses import dataclass, fields as dataclass_fields, is_dataclass
from pathlib import Path

from motion_core.errors import ParameterError

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run"]
VIEWPORT = {"width": 1280, "height": 800}
SCREEN_TIMEOUT_S = 60.0
"""A screen that stays this long without the pilot getting on is an error."""
MESSAGES = ("instructions", "break", "practice-end", "resume", "debriefing", "end", "item-description")
INPUTS = ("keys", "mouse", "both")


@dataclass
class PilotResult:
    """One pilot participant: its number in the run (1, 2, ...), the id the server gave,
    the trials the server confirmed, the seconds it took, and an error line (or None)."""

    number: int
    participant_id: str | None = None
    trials: int = 0
    seconds: float = 0.0
    error: str | None = None
    fields_of: str | None = None


def load_model(kind_type, path):
    """The observer model of a study type read from a YAML file: a pydantic model's keys
    (:func:`motion_core.infrastructure.schema.load_config`), or a dataclass's fields, each
    checked with its type (strict; an unknown key refused, naming file, line and key).

    Parameters
    ----------
    kind_type : studies.study_types.StudyType
        The study type (its ``observer()`` gives the default model and so its class).
    path : str or Path
        The observer model YAML.
    """
    import typing

    from pydantic import create_model

    from motion_core.infrastructure.schema import ConfigModel, load_config

    _, default = kind_type.observer()
    cls = type(default)
    if not Path(path).is_file():
        raise ParameterError(f"--model: {path}: no such file (give an observer model YAML)")
    if isinstance(default, ConfigModel):
        return load_config(cls, path, "observer model")
    if not is_dataclass(default):
        raise ParameterError(f"--model: the {kind_type.name} observer ({cls.__name__}) is not read from a file")
    hints = typing.get_type_hints(cls)
    # the dataclass as a strict pydantic model, so a bad file is one line with its line number
    schema = create_model(f"{cls.__name__}File", __base__=ConfigModel,
                          **{f.name: (hints[f.name], getattr(default, f.name)) for f in dataclass_fields(cls)})
    given = load_config(schema, path, "observer model")
    try:
        return cls(**{name: getattr(given, name) for name in given.model_fields_set})
    except (TypeError, ValueError) as exc:
        raise ParameterError(f"--model: {path}: {str(exc).splitlines()[0]}") from None


def observer_of(study_path, model=None) -> tuple:
    """``(kind, answers, model)``: the study type that built ``study_path``, its observer's
    answers function and model (read from ``model`` when given).

    Parameters
    ----------
    study_path : str or Path
        The built ``study.yaml`` (its first line names the study type).
    model : str or Path, optional
        An observer model YAML (:func:`load_model`).
    """
    from ..simulation import built_type
    from ..study_types import registry

    kind = built_type(study_path)
    if kind is None:
        raise ParameterError(f"{study_path}: not written by a study type's build (its first line names the type); "
                             f"the pilot answers as that type's simulated observer")
    try:
        kind_type = registry.get(kind)
        answers, default = kind_type.observer()
    except (KeyError, NotImplementedError) as exc:
        raise ParameterError(f"online pilot: {exc.args[0]}") from None
    return kind, answers, (load_model(kind_type, model) if model is not None else default)


def _check_server(server: str, study) -> str:
    """The server's address without a trailing slash, once ``GET /api/study`` answered
    for this study (else one line)."""
    import urllib.error
    import urllib.request
    from urllib.parse import urlsplit

    parts = urlsplit(server)
    if parts.scheme not in ("http", "https") or not parts.netloc:
        raise ParameterError(f"--server: must be the http(s) address 'online serve' printed; got {server[:80]!r}")
    base = f"{parts.scheme}://{parts.netloc}"
    try:
        with urllib.request.urlopen(f"{base}/api/study", timeout=10) as answer:
            info = json.loads(answer.read(1 << 20))
    except (urllib.error.URLError, OSError, ValueError) as exc:
        raise ParameterError(f"--server: {base} did not answer GET /api/study ({str(exc)[:80]}); start "
                             f"'affectlab online serve SITE --data DIR --allow-pilot' first") from None
    from ..texts import study_title

    title = study_title(study)
    if title and info.get("title") != title:
        raise ParameterError(f"--server: {base} serves {str(info.get('title'))[:60]!r}, not this site's study "
                             f"{title[:60]!r}")
    return base


def pilot(site, server: str, participants: int, *, token: str, model=None, seed: int = 0, input: str = "both",
          progress=print, viewport: dict | None = None) -> list:
    """Pilot ``participants`` sessions of the site's study through the real page served at
    ``server``, one after another; returns a :class:`PilotResult` each (a participant that
    failed has its ``error``; the others still run).

    Parameters
    ----------
    site : str or Path
        The site folder (``affectlab online build``): the study it runs, whose type's
        observer answers.
    server : str
        The address of ``affectlab online serve SITE --data DIR --allow-pilot``.
    participants : int
        How many pilot participants, at least 1.
    token : str
        The pilot token that server printed.
    model : str or Path, optional
        An observer model YAML; the study type's default model when omitted.
    seed : int, default 0
        The observers' seed (as ``simulate --seed``).
    input : {"keys", "mouse", "both"}, default "both"
        How the screens that take the mouse are answered; ``both``: keys for odd
        participants, the mouse for even ones.
    progress : callable, default print
        Called with one line per participant.
    viewport : dict, optional
        The browser window, ``{"width", "height"}`` (default 1280 x 800).
    """
    from motion_core._checks import check_int

    from ..config import load_study
    from ..simulation import _model_facts
    from .sitefiles import find_study

    participants = check_int("--participants", participants, minimum=1, maximum=10000)
    seed = check_int("--seed", seed)
    if input not in INPUTS:
        raise ParameterError(f"--input: must be one of {', '.join(INPUTS)}; got {input!r}")
    if not CHROMIUM.exists():
        raise ParameterError(f"online pilot needs Debian's chromium at {CHROMIUM} (scripts/setup.sh installs it)")
    study_path = find_study(Path(site))
    study = load_study(study_path)
    kind, answers, observer = observer_of(study_path, model)
    base = _check_server(server, study)
    facts = {"responses": "observer", "driver": "affectlab online pilot", "study_type": kind, "seed": seed,
             "observer_model": _model_facts(observer), "planned_trials": 0}
    driver = _Driver(study_path, answers, observer, seed, base, token)
    results, expected = [], 1
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_FLAGS)
        try:
            for k in range(1, participants + 1):
                how = input if input != "both" else ("keys" if k % 2 else "mouse")
                result = driver.run(browser, k, f"P{expected:03d}", {**facts, "input": how}, how,
                                    viewport or VIEWPORT)
                if result.participant_id:
                    expected = int(result.participant_id[1:]) + 1
                results.append(result)
                progress(_line(result, participants, kind, seed, how))
        finally:
            browser.close()
    return results


def _line(r: PilotResult, n: int, kind: str, seed: int, how: str) -> str:
    if r.error:
        return f"pilot {r.number}/{n}: {r.participant_id or 'no participant'}: FAILED after {r.seconds:.0f} s"
    note = f"; age and gender typed were {r.fields_of}'s observer's" if r.fields_of != r.participant_id else ""
    return (f"pilot {r.number}/{n}: {r.participant_id} completed, {r.trials} trials stored (SIMULATED), answered "
            f"as the {kind} observer (seed {seed}) by {how} in {r.seconds:.0f} s{note}")


class _Driver:
    """Drives one page from the browser check to the end screen."""

    def __init__(self, study_path, answers, model, seed, base, token):
        self.study_path, self.answers, self.model, self.seed = study_path, answers, model, seed
        self.base, self.token = base, token

    def person(self, pid: str):
        from ..simulation import simulated_participant

        return simulated_participant(self.study_path, pid, answers=self.answers, model=self.model, seed=self.seed)

    def run(self, browser, number: int, expected: str, facts: dict, how: str, viewport: dict) -> PilotResult:
        result, started = PilotResult(number, fields_of=expected), time.monotonic()
        context = browser.new_context(viewport=viewport)
        consent = {}

        def on_consent(route):
            """The page's consent, with the pilot token and how the pilot answers."""
            request = route.request
            body = {**json.loads(request.post_data or "{}"), "autopilot": facts}
            answer = route.fetch(headers={**request.headers, "x-affectlab-pilot-token": self.token},
                                 post_data=json.dumps(body))
            if answer.ok:
                consent.update(answer.json())
            route.fulfill(response=answer)

        try:
            context.route("**/api/consent", on_consent)
            page = context.new_page()
            page.goto(f"{self.base}/?id=pilot-{secrets.token_hex(8)}")
            _Session(page, self, self.person(expected), consent, how, result).drive()
        except Exception as exc:  # noqa: BLE001 - any failure of one participant is its one error line
            result.error = " ".join(str(exc).split())[:300] or type(exc).__name__
        finally:
            context.close()
            result.seconds = time.monotonic() - started
        return result


class _Session:
    """One participant's screens, answered as ``person`` (the observer of the expected id)
    until consent, then as the observer of the id the server gave."""

    def __init__(self, page, driver, person, consent, how, result):
        self.page, self.driver, self.person, self.consent = page, driver, person, consent
        self.mouse, self.result, self.trials = how == "mouse", result, {}

    def state(self) -> dict:
        return self.page.evaluate("() => window.affectlab ? window.affectlab.state() : {}")

    def drive(self) -> None:
        """Each screen answered once (a screen the page leaves by itself, such as loading
        or saving, waited for); one that stays :data:`SCREEN_TIMEOUT_S` is an error."""
        acted, seen, since = None, None, time.monotonic()
        while True:
            s = self.state()
            screen = s.get("screen")
            if screen in ("closed", "redirect"):
                break
            if screen in ("stopped", "refused", "declined"):
                raise RuntimeError(f"the page stopped at {screen!r}: {s.get('error') or 'no message'}")
            # the page shows "wait" between any two screens, so "shown" counts each one (consent pages too)
            now, key = time.monotonic(), (screen, s.get("shown"), s.get("trial_index"))
            if key != seen:
                seen, since = key, now
            elif now - since > SCREEN_TIMEOUT_S:
                raise TimeoutError(f"the page stayed at the screen {screen!r} (trial {s.get('trial_index')}) "
                                   f"for {SCREEN_TIMEOUT_S:.0f} s")
            if key != acted and self.act(screen, s):
                acted = key
            time.sleep(0.03)
        s = self.state()
        if not s.get("finished") or s.get("pending"):
            raise RuntimeError(f"the page ended with {s.get('pending')} trial(s) unsent")
        self.result.trials = int(s.get("posted") or 0)

    def act(self, screen, s) -> bool:
        """Answer the screen on; False when it waits by itself (loading, the check)."""
        page = self.page
        if screen == "fullscreen":
            page.click("#jspsych-fullscreen-btn") if self.mouse else page.keyboard.press("Enter")
        elif screen in ("consent", "consent-last"):
            page.click("button.jspsych-btn.affectlab-primary")     # consent is taken by its buttons only
        elif screen == "fields":
            self.fields()
        elif screen in MESSAGES:
            page.click("button.jspsych-btn") if self.mouse else page.keyboard.press("Space")
        elif screen in ("trial", "item"):
            self.answer(screen, s["trial_index"])
        else:
            return False
        return True

    def fields(self) -> None:
        page, person = self.page, self.person
        radios = page.locator(".affectlab-field input[type=radio]")
        values = [radios.nth(k).get_attribute("value") for k in range(radios.count())]
        if person.gender not in values:
            raise RuntimeError(f"the fields offer no gender {person.gender!r} (they offer {', '.join(values)})")
        k = values.index(person.gender)
        if self.mouse:
            radios.nth(k).click()
        else:
            page.keyboard.press(str(k + 1))
        page.click("input[name=age]")
        page.keyboard.type(str(person.age))
        for extra in page.locator(".affectlab-field input[type=text][required]").all():
            extra.fill("(pilot)")
        page.click("#jspsych-survey-html-form-next") if self.mouse else page.keyboard.press("Enter")

    def planned(self, index: int) -> dict:
        """The plan's entry of trial ``index`` (the consent's answer), and the observer
        of the id the server gave, drawn once."""
        if not self.trials:
            if not self.consent:
                raise RuntimeError("the server's consent answer was not seen")
            pid = self.consent["participant_id"]
            self.result.participant_id = pid
            if pid != self.person.pid:
                self.person = self.driver.person(pid)
            self.trials = {t["trial_index"]: t for t in self.consent["plan"]["trials"]}
        return self.trials[index]

    def value(self, entry: dict):
        source = entry["trial_index"] if entry.get("repeat_of") is None else entry["repeat_of"]
        given = self.person.answers
        if source not in given:
            raise RuntimeError(f"the observer has no answer for trial {source} (its plan differs from the page's)")
        return given[source]

    def answer(self, screen: str, index: int) -> None:
        entry = self.planned(index)
        if screen == "trial":
            self.stimulus_trial(entry["question"], str(self.value(entry)))
        else:
            self.item(entry["item"], self.value(entry))

    def stimulus_trial(self, question: dict, key: str) -> None:
        """The answer key until the plugin takes it (it ignores keys before the onset and
        the minimum viewing), then Return; a wide scale by arrows from its midpoint."""
        page, index = self.page, self.state()["trial_index"]
        wide = question["type"] == "rating" and not (question["low"] >= 0 and question["high"] <= 9)
        first = "ArrowRight" if wide else key
        deadline = time.monotonic() + SCREEN_TIMEOUT_S
        while not (page.text_content(".affectlab-answer") or "").strip():
            if self.state().get("trial_index") != index:
                return                       # the trial ended by itself (its deadline)
            if time.monotonic() > deadline:
                raise RuntimeError(f"trial {index} took no answer key")
            page.keyboard.press(first)
            time.sleep(0.05)
        if wide:
            mid = (question["low"] + question["high"]) // 2
            for _ in range(abs(int(key) - mid)):
                page.keyboard.press("ArrowRight" if int(key) > mid else "ArrowLeft")
        page.keyboard.press("Enter")

    def item(self, item: dict, value) -> None:
        """A questionnaire item's answer: an option (number key or click), a scale point
        (its key, arrows or a click), a slider (arrows), a number or text (typed)."""
        page, mouse, kind = self.page, self.mouse, item["type"]
        scale = item.get("scale")
        if kind in ("choice", "yes_no"):
            k = [str(c) for c in item["choices"]].index(str(value))
            if mouse or k >= 9:
                page.locator(".jspsych-survey-multi-choice-option label").nth(k).click()
            else:
                page.keyboard.press(str(k + 1))
            self.confirm("#jspsych-survey-multi-choice-next")
        elif scale and scale["max"] - scale["min"] <= 10:
            values = list(range(scale["min"], scale["max"] + 1))
            k, v = values.index(int(value)), int(value)
            key = (str(v) if scale["min"] >= 0 and scale["max"] <= 9 else
                   str(v % 10) if scale["min"] >= 1 and scale["max"] == 10 else None)
            if mouse:
                page.locator(".jspsych-survey-likert-opts li label").nth(k).click()
            elif key is not None:
                page.keyboard.press(key)
            else:          # arrows: the first checks the midpoint, then one step each
                mid = values.index((scale["min"] + scale["max"]) // 2)
                for step in ["ArrowRight"] + ["ArrowRight" if k > mid else "ArrowLeft"] * abs(k - mid):
                    page.keyboard.press(step)
            self.confirm("#jspsych-survey-likert-next")
        elif scale:        # a slider, focused, from its midpoint; it must be moved once at least
            mid, v = (scale["min"] + scale["max"]) // 2, int(value)
            page.locator("input[type=range]").focus()
            steps = ["ArrowRight" if v > mid else "ArrowLeft"] * abs(v - mid) or ["ArrowRight", "ArrowLeft"]
            for step in steps:
                page.keyboard.press(step)
            self.confirm("#jspsych-html-slider-response-next")
        elif kind == "number":
            page.click("input[name=answer]")
            page.keyboard.type(str(value))
            self.confirm("#jspsych-survey-html-form-next")
        else:
            field = page.locator("input[type=text], textarea").first
            field.click()
            page.keyboard.type(str(value))
            if page.locator("textarea").count() and not mouse:
                page.locator("#jspsych-survey-text-next").focus()   # Return in a text box is a new line
            self.confirm("#jspsych-survey-text-next")

    def confirm(self, button: str) -> None:
        self.page.click(button) if self.mouse else self.page.keyboard.press("Enter")
