"""Study definitions (YAML), validated before any window opens.

A study::

    study: motionrating              # the BIDS task label (letters and digits)
    version: "1"
    seed: 11
    consent_form: example            # the shipped example, or a path to your form
    consent_values: {researcher_name: "Dr A. Researcher", ...}   # the form's placeholders
    classes: [neutral, happy, sad]
    participants: [P001, P002]       # optional: the ids this study may use
    display: {size: [1024, 768], background: [0, 0, 0], stimulus_size: [640, 480],
              monitor: {width_cm: 52.0, distance_cm: 60.0}}
    blocks:
      - name: validation
        type: choice                 # forced choice, keys 1..n
        question: "Which style does this walk show?"
        choices: [neutral, happy, sad]
        order: shuffle               # shuffle | fixed | shuffle_within_class
        stimuli:
          - {id: neutral, file: stimuli/neutral.mp4, class: neutral}
      - name: ratings
        type: rating                 # keys min..max within 0..9; wider (-7..7): slider or arrows
        question: "How {class} is this walk?"
        scale: {min: 1, max: 7, low: "not at all", high: "very"}
        order: shuffle_within_class  # classes in random order, stimuli shuffled within each
        stimuli: [...]

Stimulus files are videos (MP4, GIF) relative to the YAML; they loop until answered.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from motion_core._yaml import read_yaml
from motion_core.errors import AffectlabError, ParameterError

TOP_KEYS = ("study", "version", "seed", "consent_form", "consent_values", "classes", "participants", "display",
            "blocks")
BLOCK_KEYS = ("name", "type", "question", "choices", "scale", "order", "stimuli", "instructions")
ORDERS = ("shuffle", "fixed", "shuffle_within_class")
_LABEL = re.compile(r"^[A-Za-z0-9]+$")


class StudyConfigError(AffectlabError, ValueError):
    """A study definition is wrong; the message names the key."""


@dataclass(frozen=True)
class Stimulus:
    id: str
    file: Path
    cls: str
    condition: str = ""
    regions: str = ""


@dataclass(frozen=True)
class Block:
    name: str
    type: str
    question: str
    choices: tuple
    scale: tuple          # (min, max, low label, high label) for ratings
    order: str
    stimuli: tuple
    instructions: str

    @property
    def number_keys(self) -> bool:
        """True when every answer has its own number key (choices, or a scale within 0-9);
        a wider scale such as -7..+7 is answered with the mouse slider or the arrow keys."""
        return self.type == "choice" or (self.scale[0] >= 0 and self.scale[1] <= 9)

    def values(self) -> list[str]:
        """Every possible answer, as the key (or slider value) that gives it."""
        if self.type == "choice":
            return [str(k) for k in range(1, len(self.choices) + 1)]
        return [str(k) for k in range(self.scale[0], self.scale[1] + 1)]

    def keys(self) -> list[str]:
        """The keys that set an answer: number keys, or left/right arrows on wide scales."""
        return self.values() if self.number_keys else ["left", "right"]

    @property
    def midpoint(self) -> int:
        return (self.scale[0] + self.scale[1]) // 2 if self.scale else 0


@dataclass(frozen=True)
class Study:
    name: str
    version: str
    seed: int
    consent_form: str
    consent_values: dict
    classes: tuple
    participants: tuple
    display: dict
    blocks: tuple
    source: Path

    def trials(self, participant: str, session: int) -> list[dict]:
        """The session's trials in their randomised order, the same every time for the
        same participant and session (so a resumed session continues the same order)."""
        import hashlib

        import numpy as np

        key = int.from_bytes(hashlib.sha256(f"{participant}/{session}".encode()).digest()[:8], "little")
        rng = np.random.default_rng([self.seed, key])
        out = []
        for b, block in enumerate(self.blocks):
            stims = list(block.stimuli)
            if block.order == "shuffle":
                stims = [stims[i] for i in rng.permutation(len(stims))]
            elif block.order == "shuffle_within_class":
                classes = sorted({s.cls for s in stims}, key=self.classes.index)
                classes = [classes[i] for i in rng.permutation(len(classes))]
                ordered = []
                for c in classes:
                    group = [s for s in stims if s.cls == c]
                    ordered += [group[i] for i in rng.permutation(len(group))]
                stims = ordered
            for s in stims:
                out.append({"trial_index": len(out), "block": block.name, "block_index": b, "stimulus": s})
        return out


def _err(where, message):
    raise StudyConfigError(f"{where}: {message}")


def _mapping(where, data, allowed):
    if not isinstance(data, dict):
        _err(where, f"expected a mapping; got {type(data).__name__}")
    for key in data:
        if key not in allowed:
            _err(where, f"unknown key {key!r}; allowed: {', '.join(allowed)}")


def load_study(path) -> Study:
    """Read and validate a study YAML; every error names the key."""
    path = Path(path)
    data = read_yaml(path, "study definition")
    try:
        return validate_study(data, base=path.parent, source=path)
    except StudyConfigError as exc:
        raise StudyConfigError(f"{path.name}: {exc}") from None


def validate_study(data, *, base=".", source=Path("<study>")) -> Study:
    base = Path(base)
    _mapping("study", data, TOP_KEYS)
    for key in ("study", "classes", "blocks"):
        if key not in data:
            _err(key, "is required")
    name = data["study"]
    if not isinstance(name, str) or not _LABEL.match(name):
        _err("study", f"must be letters and digits only (it is the BIDS task label); got {name!r}")
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        _err("seed", f"must be a whole number >= 0; got {seed!r}")
    classes = data["classes"]
    if not isinstance(classes, list) or not classes or not all(isinstance(c, str) and c for c in classes):
        _err("classes", f"must be a list of class names; got {classes!r}")
    if len(set(classes)) != len(classes):
        _err("classes", f"duplicate class in {classes}")
    participants = data.get("participants") or []
    seen = set()
    for k, pid in enumerate(participants):
        if not isinstance(pid, str) or not _LABEL.match(pid):
            _err(f"participants[{k}]", f"must be letters and digits only; got {pid!r}")
        if pid in seen:
            _err(f"participants[{k}]", f"duplicate participant id {pid!r}")
        seen.add(pid)
    display = data.get("display") or {}
    _mapping("display", display, ("size", "background", "stimulus_size", "stimulus_height_deg", "monitor",
                                  "fullscreen"))
    monitor = display.get("monitor") or {}
    _mapping("display.monitor", monitor, ("width_cm", "distance_cm", "name"))
    for key in ("width_cm", "distance_cm"):
        if key in monitor and not (isinstance(monitor[key], (int, float)) and monitor[key] > 0):
            _err(f"display.monitor.{key}", f"must be a positive number of centimetres; got {monitor[key]!r}")
    blocks = []
    if not isinstance(data["blocks"], list) or not data["blocks"]:
        _err("blocks", "must list at least one block")
    stim_ids = set()
    for b, block in enumerate(data["blocks"]):
        where = f"blocks[{b}]"
        _mapping(where, block, BLOCK_KEYS)
        btype = block.get("type")
        if btype not in ("choice", "rating"):
            _err(f"{where}.type", f"must be one of 'choice', 'rating'; got {btype!r}")
        choices, scale = (), ()
        if btype == "choice":
            choices = tuple(block.get("choices") or ())
            if not 2 <= len(choices) <= 9:
                _err(f"{where}.choices", f"need 2 to 9 choices (keys 1-9); got {len(choices)}")
        else:
            sc = block.get("scale") or {}
            _mapping(f"{where}.scale", sc, ("min", "max", "low", "high"))
            lo, hi = sc.get("min", 1), sc.get("max", 7)
            if not all(isinstance(v, int) and not isinstance(v, bool) for v in (lo, hi)) or not (-10 <= lo < hi <= 10):
                _err(f"{where}.scale", f"min and max must be whole numbers with -10 <= min < max <= 10 "
                                       f"(0..9 are answered with number keys, wider scales such as -7..7 "
                                       f"with the slider or arrow keys); got min {lo!r}, max {hi!r}")
            scale = (lo, hi, str(sc.get("low", "")), str(sc.get("high", "")))
        order = block.get("order", "shuffle")
        if order not in ORDERS:
            _err(f"{where}.order", f"must be one of {', '.join(map(repr, ORDERS))}; got {order!r}")
        stimuli = []
        for s, item in enumerate(block.get("stimuli") or []):
            swhere = f"{where}.stimuli[{s}]"
            _mapping(swhere, item, ("id", "file", "class", "condition", "regions"))
            sid = item.get("id")
            if not isinstance(sid, str) or not sid:
                _err(f"{swhere}.id", f"is required; got {sid!r}")
            cls = item.get("class")
            if cls not in classes:
                _err(f"{swhere}.class", f"unknown class {cls!r}; classes are: {', '.join(classes)}")
            file = base / str(item.get("file", ""))
            if not item.get("file") or not file.is_file():
                _err(f"{swhere}.file", f"no such file {str(file)!r}")
            if (block.get("name"), sid) in stim_ids:
                _err(f"{swhere}.id", f"duplicate stimulus id {sid!r} in block {block.get('name')!r}")
            stim_ids.add((block.get("name"), sid))
            stimuli.append(Stimulus(sid, file, cls, str(item.get("condition", "")), str(item.get("regions", ""))))
        if not stimuli:
            _err(f"{where}.stimuli", "must list at least one stimulus")
        blocks.append(Block(name=str(block.get("name", f"block{b + 1}")), type=btype,
                            question=str(block.get("question", "")), choices=choices, scale=scale, order=order,
                            stimuli=tuple(stimuli), instructions=str(block.get("instructions", ""))))
    form = str(data.get("consent_form", "example"))
    if form != "example" and not (base / form).is_file():
        _err("consent_form", f"no such file {str(base / form)!r}")
    return Study(name=name, version=str(data.get("version", "1")), seed=seed,
                 consent_form=form if form == "example" else str(base / form),
                 consent_values=dict(data.get("consent_values") or {}), classes=tuple(classes),
                 participants=tuple(participants), display=display, blocks=tuple(blocks), source=Path(source))


def check_participant_allowed(study: Study, pid: str) -> None:
    if study.participants and pid not in study.participants:
        raise ParameterError(f"participant {pid} is not in the study's participants list "
                             f"({', '.join(study.participants)})")
