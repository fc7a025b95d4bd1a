"""An autopilot that answers a real PsychoPy session by injecting key presses into the
window (pyglet's own event dispatch, the path real keys take), for tests and planning.

A plan (JSON or dict)::

    {"consent": "agree",                       # or "refuse"
     "fields": {"gender": "female", "age": "34", "name": "Ada", "email": "a@b.c"},
     "responses": {"default": "random", "seed": 3},   # or {"0": 5, "1": 2, ...} by trial
     "change_first": true,                      # press another answer first, then correct it
     "delay_s": 0.05}                           # pause before each key
"""
from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

_SHIFTED = {"@": "2", "_": "minus", "+": "equal"}
_NAMES = {".": "period", "-": "minus", " ": "space", ",": "comma"}


class Autopilot:
    def __init__(self, plan):
        if not isinstance(plan, dict):
            plan = json.loads(Path(plan).read_text(encoding="utf-8"))
        self.plan = plan
        self.delay = float(plan.get("delay_s", 0.05))
        self.rng = np.random.default_rng(int(plan.get("responses", {}).get("seed", 0)))
        self.queue = []  # (due time, key name, shift)

    # -- what to press on each screen ---------------------------------------------------
    def begin(self, screen: str, **info) -> None:
        keys = []
        if screen == "consent":
            keys = ["a" if self.plan.get("consent", "agree") == "agree" else "d"]
        elif screen.startswith("field:"):
            name = screen[6:]
            value = str(self.plan.get("fields", {}).get(name, ""))
            if name == "gender":
                keys = [str(info["choices"].index(value) + 1)] if value else []
            else:
                keys = list(value)
            keys.append("return")
        elif screen in ("instructions", "end"):
            keys = ["space"]
        elif screen == "trial":
            keys = self._trial_keys(info)
        t = time.monotonic()
        for k, key in enumerate(keys, start=1):
            self.queue.append((t + k * self.delay, key))

    def _trial_keys(self, info):
        allowed = info["keys"]
        responses = self.plan.get("responses", {})
        value = responses.get(str(info["trial_index"]), responses.get("default", "random"))
        key = str(self.rng.choice(allowed)) if value == "random" else str(value)
        keys = [key]
        if self.plan.get("change_first") and len(allowed) > 1:
            other = next(k for k in allowed if k != key)
            keys = [other, key]
        return keys + ["return"]

    # -- pressing -------------------------------------------------------------------
    def tick(self, win) -> None:
        """Dispatch the keys that are due to the window, as the keyboard would."""
        from pyglet.window import key as K

        now = time.monotonic()
        while self.queue and self.queue[0][0] <= now:
            _, name = self.queue.pop(0)
            shift = name in _SHIFTED
            base = _SHIFTED.get(name, _NAMES.get(name, name))
            symbol = getattr(K, {"return": "RETURN", "space": "SPACE", "period": "PERIOD", "minus": "MINUS",
                                 "comma": "COMMA", "equal": "EQUAL"}.get(base, base.upper() if base.isalpha()
                                                                          else f"_{base}"))
            mods = K.MOD_SHIFT if (shift or (len(name) == 1 and name.isupper())) else 0
            win.winHandle.dispatch_event("on_key_press", symbol, mods)
            win.winHandle.dispatch_event("on_key_release", symbol, mods)
