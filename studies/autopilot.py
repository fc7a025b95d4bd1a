"""An autopilot that answers a real PsychoPy session by injecting key presses into the
window (pyglet's own event dispatch, the path real keys take), for tests and planning.

A plan (JSON or dict)::

    {"consent": "agree",                       # or "refuse"; pages are turned with Space
     "fields": {"gender": "female", "age": "34", "name": "Ada", "email": "a@b.c"},  # typed, then Return
     "responses": {"default": "random", "seed": 3},   # or {"0": 5, "1": 2, ...} by trial
                                                # (questionnaire items: the answer itself, e.g.
                                                #  "yes", 7, "30" or typed text in any letters;
                                                #  a stimulus trial's "none": not answered, it
                                                #  times out at its deadline)
                                                # or "observer": see below
     "change_first": true,                      # press another answer first, then correct it
     "press_early": true,                       # on a trial with a minimum viewing time, press an
                                                #  answer at once (it must be ignored), then answer
                                                #  once answers are taken
     "input": "keys",                           # or "mouse": ratings by clicking the slider,
                                                #  item choices by clicking the option
     "delay_s": 0.05}                           # pause before each key

``"responses": {"default": "observer", "seed": 3}`` answers as the study type's simulated
observer (:meth:`studies.study_types.StudyType.observer`, the model ``simulate`` uses):
participant ``P00k`` gives exactly the answers, age and gender that ``affectlab TYPE
simulate STUDY N DATA --seed 3`` writes for ``P00k`` into a new folder
(:func:`studies.simulation.simulated_participant`), so a lab pilots the whole path
(session, validation, analysis) through real windows. Trials named in ``responses``
keep their planned answers; ``fields`` the plan gives win over the observer's age and
gender. The session stays a real one (a pilot is not simulated: :mod:`consent.provenance`),
and its header records the autopilot (``"autopilot"``: how it answered), which every
analysis reports (:func:`analysis.reporting.report_analysis`).

Every key press is recorded with the time it was injected, on PsychoPy's clock
(:attr:`Autopilot.injected`). Keys are dispatched to the window (their recorded time is
the dispatch's); given an injector (:attr:`Autopilot.xtest`, as the flip-timing test
does), a trial's keys go through the X server (XTEST) instead, so that they reach the
``ptb`` keyboard device, which reads the X server, as a real keyboard's do.
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field

from motion_core.infrastructure.schema import Bool, ConfigModel, Int, Str, load_config, validate_config

_SHIFTED = {"@": "2", "_": "minus", "+": "equal"}
_NAMES = {".": "period", "-": "minus", " ": "space", ",": "comma"}


class AutopilotPlan(ConfigModel):
    """What the autopilot answers (see the module docstring); ``responses`` ``{"default":
    "observer", "seed": 3}`` answers as the study type's simulated observer, as ``simulate
    --seed 3`` would for that participant."""

    consent: Literal["agree", "refuse"] = "agree"
    fields: dict[Str, Str | Int] = {}
    responses: dict[Str, Str | Int] = {}
    change_first: Bool = False
    press_early: Bool = False
    input: Literal["keys", "mouse"] = "keys"
    delay_s: Annotated[float, Field(strict=True, ge=0, le=5)] = 0.05


def load_plan(plan) -> dict:
    """A validated plan (a file, or a mapping) as a plain dict.

    Parameters
    ----------
    plan : str, Path or dict
        A plan file (JSON or YAML) or an already parsed mapping (the module's keys).

    Raises
    ------
    ConfigError
        Naming the file (or ``<autopilot plan>``), the line and the key of a bad plan.
    """
    if isinstance(plan, dict):
        return validate_config(AutopilotPlan, plan, source="<autopilot plan>").model_dump()
    return load_config(AutopilotPlan, Path(plan), "autopilot plan").model_dump()


class Autopilot:
    def __init__(self, plan):
        self.plan = load_plan(plan)
        self.delay = float(self.plan["delay_s"])
        self.rng = np.random.default_rng(int(self.plan["responses"].get("seed", 0)))
        self.queue = []  # (due time, key name, shift)
        self.seen = []   # (screen name, info) in the order the screens came up
        self._held = 0   # frames left while a mouse click is held
        self.observer = None   # trial index -> the observer's answer, once :meth:`start` knows the participant
        self.observer_facts = {}
        self.screen = None   # the screen answered now
        self.injected = []   # (screen, key name, time injected on PsychoPy's clock, "xtest" | "pyglet")
        self.xtest = None    # a studies.session.keys.XTestKeys for trials' keys, when the session gives one

    @property
    def answers_as_observer(self) -> bool:
        """The plan answers some trial as the simulated observer."""
        return "observer" in self.plan["responses"].values()

    def start(self, study_path, pid: str, session: int = 1) -> None:
        """Told by the runner which session it answers, once the participant's id is known:
        an observer plan draws that participant's answers (nothing else needs it).

        Parameters
        ----------
        study_path : str or Path
            The built ``study.yaml`` (its first line names the study type).
        pid : str
            The participant's id (``P###``, as ``simulate`` numbers them).
        session : int, default 1
            The session number.

        Raises
        ------
        ParameterError
            An observer plan for a study no built-in or registered type wrote, a type without
            an observer, or an id ``simulate`` never gives.
        """
        if not self.answers_as_observer:
            return
        from motion_core.errors import ParameterError

        from .simulation import _model_facts, built_type, simulated_participant
        from .study_types import registry

        kind = built_type(study_path)
        try:
            answers, model = registry.get(kind).observer() if kind else (None, None)
        except (KeyError, NotImplementedError) as exc:
            raise ParameterError(f"autopilot plan: responses 'observer': {exc.args[0]}") from None
        if answers is None:
            raise ParameterError(f"autopilot plan: responses 'observer' needs a built study (its study.yaml names "
                                 f"the study type in its first line); {study_path} does not")
        seed = int(self.plan["responses"].get("seed", 0))
        person = simulated_participant(study_path, pid, answers=answers, model=model, seed=seed, session=session)
        self.observer = person.answers
        self.plan["fields"] = {"gender": person.gender, "age": str(person.age), **self.plan["fields"]}
        self.observer_facts = {"study_type": kind, "seed": seed, "observer_model": _model_facts(model)}

    def provenance(self) -> dict:
        """What the session header records about the autopilot (``"autopilot"``): how it
        answered by default (``observer``, ``random`` or ``plan``), how many trials the
        plan names, and, for the observer, its study type, seed and model."""
        responses = self.plan["responses"]
        default = responses.get("default", "random")
        planned = sum(k not in ("default", "seed") for k in responses)
        how = default if default in ("observer", "random") else "plan"
        return {"responses": how, "planned_trials": planned, "input": self.plan["input"], **self.observer_facts}

    # -- what to press on each screen ---------------------------------------------------
    def begin(self, screen: str, **info) -> None:
        """Queue the presses that answer ``screen`` (its name and what it shows).

        Parameters
        ----------
        screen : str
            The screen that came up: ``"consent"``, ``"field:<name>"``, ``"item"``,
            ``"trial"``, or an instructions, break or end screen (answered with Space).
        **info
            What the screen shows (its choices, scale, slider, item); the slider is not kept
            in :attr:`seen`.
        """
        self.seen.append((screen, {k: v for k, v in info.items() if k != "slider"}))
        self.screen = screen
        if screen == "consent":
            keys = self._consent_keys(info)
        elif screen.startswith("field:"):
            keys = self._field_keys(screen[6:], info)
        elif screen == "item":
            keys = self._item_keys(info)
        elif screen == "trial":
            keys = self._trial_keys(info)
            slider = info.get("slider")
            if self.plan.get("input") == "mouse" and slider is not None:
                # click the slider's tick for each answer instead of pressing its key
                keys = [("click", slider, int(k)) if k not in ("return", "left", "right") else k for k in keys]
        else:  # instructions, break, practice_end, debriefing, end
            keys = ["space"]
        t = time.monotonic()
        # the slider reads the mouse once per frame: clicks need a few frames each
        step = max(self.delay, 0.15) if any(isinstance(k, tuple) and k[0] in ("click", "click_at") for k in keys) \
            else self.delay
        start = t
        if screen == "trial" and info.get("answers_from_s"):
            # answers are taken only after the minimum viewing time: answer after it (a margin for the
            # onset flip), and with press_early press one key before it, which must be ignored
            start = t + float(info["answers_from_s"]) + 0.1
            if self.plan.get("press_early") and keys:
                self.queue.append((t + step, str(info["keys"][0])))
        for k, key in enumerate(keys, start=1):
            self.queue.append((start + k * step, key))

    def _consent_keys(self, info):
        if self.plan.get("consent", "agree") != "agree":
            return ["d"]
        return ["a"] if info.get("page", 1) == info.get("pages", 1) else ["space"]

    def _field_keys(self, name, info):
        """A choice field: its number, then Return; a typed field: its text, then Return."""
        value = str(self.plan.get("fields", {}).get(name, ""))
        if "choices" in info:
            return ([str(info["choices"].index(value) + 1)] if value else []) + ["return"]
        return [("text", ch) for ch in value] + ["return"]

    def _trial_keys(self, info):
        allowed = info.get("values") or info["keys"]
        responses = self.plan.get("responses", {})
        value = responses.get(str(info["trial_index"]), responses.get("default", "random"))
        # a repeat of a timed-out trial is answered as the trial it repeats (as simulate does): the
        # repeats' own indices differ between a real session and simulate's
        value = self._observed(info["trial_index"] if info.get("repeat_of") is None else info["repeat_of"], value)
        if value == "none":   # not answered: the trial times out at its deadline
            return []
        key = str(self.rng.choice(allowed)) if value == "random" else str(value)
        if info.get("arrows"):  # a wide scale: first arrow sets the midpoint, then one step each
            target, mid = int(key), int(info["midpoint"])
            step = "right" if target >= mid else "left"
            keys = [step] + [step] * abs(target - mid)
            if self.plan.get("input") == "mouse":
                keys = [key]  # turned into a slider click by begin()
            return keys + ["return"]
        keys = [key]
        if self.plan.get("change_first") and len(allowed) > 1:
            other = next(k for k in allowed if k != key)
            keys = [other, key]
        return keys + ["return"]

    def _observed(self, trial_index, value):
        """``value``, or the observer's answer to the trial when ``value`` is ``"observer"``."""
        if value != "observer":
            return value
        if self.observer is None:
            from motion_core.errors import ParameterError

            raise ParameterError("autopilot plan: responses 'observer' answers a session run (affectlab TYPE run, "
                                 "studies.session.runner.run_session), which names the participant; not a preview")
        return self.observer[int(trial_index)]

    def _item_keys(self, info):
        """A questionnaire item: its answer value (a choice label, a rating, a number or
        text; by trial index) as the number key, arrows, a click or typed text, then Return.
        With ``change_first`` another answer is given first, then corrected."""
        kind, mouse = info["item_type"], self.plan.get("input") == "mouse"
        responses = self.plan.get("responses", {})
        value = self._observed(info["trial_index"],
                               responses.get(str(info["trial_index"]), responses.get("default", "random")))
        if kind in ("choice", "yes_no", "rating", "agreement"):
            options = info["choices"] if kind in ("choice", "yes_no") else info["values"]
            value = str(self.rng.choice(options)) if value == "random" else str(value)
            jumps = mouse or kind in ("choice", "yes_no") or bool(info["key_of"])   # arrows walk, never jump
            answers = ([o for o in options if o != value][:1] if self.plan.get("change_first") and jumps
                       else []) + [value]
            return [self._choose(info, kind, a, mouse) for a in answers[:-1]] + self._choose_all(info, kind,
                                                                                               value, mouse)
        text = ("ok" if kind != "number" else "30") if value == "random" else str(value)
        return [("text", ch) for ch in text] + ["return"]

    def _choose(self, info, kind, value, mouse):
        """One press or click that gives ``value`` on a choice, or a rating with number keys."""
        if kind in ("choice", "yes_no"):
            return ("click_at", *info["targets"][value]) if mouse else info["keys"][info["choices"].index(value)]
        return ("click", info["slider"], int(value)) if mouse or not info["key_of"] else info["key_of"][value]

    def _choose_all(self, info, kind, value, mouse):
        """The presses that give ``value`` and confirm it (arrows from the midpoint on wide scales)."""
        if kind in ("rating", "agreement") and not info["key_of"] and not mouse:
            target, mid = int(value), int(info["midpoint"])
            step = "right" if target >= mid else "left"
            return [step] * (1 + abs(target - mid)) + ["return"]
        return [self._choose(info, kind, value, mouse), "return"]

    # -- pressing -------------------------------------------------------------------
    HOLD_FRAMES = 3   # a click is held this many frames, and nothing else is pressed meanwhile

    def _click(self, win, slider, rating):
        """Press the left button on the slider's tick for ``rating``. The slider reads the
        mouse once per drawn frame, so the button is held for :attr:`HOLD_FRAMES` frames
        (not a time: a loaded machine draws frames slowly) and released before anything
        else is pressed."""
        x, y = np.ravel(slider._ratingToPos(rating))[:2]
        self._press_at(win, x, y)

    def _press_at(self, win, x, y):
        """Press the left button at ``(x, y)`` (window pixels, origin at the centre), held
        for :attr:`HOLD_FRAMES` frames (an option of a questionnaire item, a slider's tick)."""
        from pyglet.window import mouse

        handle = win.winHandle
        handle._mouse_x, handle._mouse_y = int(x + win.size[0] / 2), int(y + win.size[1] / 2)
        try:   # the X pointer goes there too, so a motion event from the display cannot move the click
            handle.set_mouse_position(handle._mouse_x, handle._mouse_y)
        except Exception:  # noqa: BLE001 - a backend without pointer warping: the injected position stands
            pass
        handle.dispatch_event("on_mouse_press", handle._mouse_x, handle._mouse_y, mouse.LEFT, 0)
        self._held = self.HOLD_FRAMES

    def _hold(self, win) -> bool:
        """While a click is held: count the frame, release at the end; True while held."""
        if not self._held:
            return False
        self._held -= 1
        if self._held == 0:
            from pyglet.window import mouse

            h = win.winHandle
            h.dispatch_event("on_mouse_release", h._mouse_x, h._mouse_y, mouse.LEFT, 0)
        return True

    def tick(self, win) -> None:
        """Dispatch the keys that are due to the window, as the keyboard would (one call
        per drawn frame).

        Parameters
        ----------
        win : psychopy.visual.Window
            The session's window; the keys go to its pyglet window.
        """
        from pyglet.window import key as K

        if self._hold(win):
            return
        now = time.monotonic()
        while self.queue and self.queue[0][0] <= now:
            _, name = self.queue.pop(0)
            if isinstance(name, tuple) and name[0] == "text":
                win.winHandle.dispatch_event("on_text", name[1])   # typed text, any letters
                continue
            if isinstance(name, tuple):
                if name[0] == "click_at":
                    self._press_at(win, *name[1:])
                else:
                    self._click(win, *name[1:])
                return   # the click is held for a few frames before the next press
            shift = name in _SHIFTED
            base = _SHIFTED.get(name, _NAMES.get(name, name))
            symbol = getattr(K, {"return": "RETURN", "space": "SPACE", "period": "PERIOD", "minus": "MINUS",
                                 "comma": "COMMA", "equal": "EQUAL", "left": "LEFT",
                                 "right": "RIGHT"}.get(base, base.upper() if base.isalpha()
                                                                          else f"_{base}"))
            mods = K.MOD_SHIFT if (shift or (len(name) == 1 and name.isupper())) else 0
            self._press(win, name, symbol, mods)

    def _press(self, win, name, symbol, mods) -> None:
        """One key press and release, its time recorded: a trial's through XTEST when
        there is an injector that has the key, else dispatched to the window."""
        from psychopy import logging

        xtest = self.xtest if self.screen == "trial" and not mods and self.xtest is not None else None
        if xtest is not None and xtest.can_press(name):
            self.injected.append((self.screen, name, logging.defaultClock.getTime(), "xtest"))
            xtest.press(name)
            return
        self.injected.append((self.screen, name, logging.defaultClock.getTime(), "pyglet"))
        win.winHandle.dispatch_event("on_key_press", symbol, mods)
        win.winHandle.dispatch_event("on_key_release", symbol, mods)
