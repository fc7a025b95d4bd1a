"""The additivity study's definition (YAML), validated with errors that name the key.

::

    study: additivity                 # BIDS task label
    seed: 3
    cycles_per_class: 16              # at most this many cycles feed each average
    classes:
      neutral: {walker: {style: neutral, actors: 3, trials: 2}}
      happy:   {clips: [walks/happy_001.bvh, walks/happy_002.bvh]}
      sad:     {folder: walks/sad, pattern: "*.bvh"}
    neutral: neutral                  # the class the others are substituted into
    regions: [H, T, A, L]
    combinations: table_5_1           # or a list such as [H, T, HT, AL, HTA]
    scale: {min: 1, max: 7, low: "not at all", high: "very"}
    validation_choices: [neutral, happy, sad]   # default: the class names
    display: {width: 640, height: 480, mode: both, fps: 30}
    consent_form: example
    consent_values: {...}

Adding a class is one more entry under ``classes``.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path

from motion_core._yaml import read_yaml
from motion_core.errors import AffectlabError
from motion_core.families import REGIONS

from ..building import ClassSource, parse_class_source

TOP_KEYS = ("study", "seed", "cycles_per_class", "classes", "neutral", "regions", "combinations", "scale",
            "validation_choices", "display", "consent_form", "consent_values")


class AdditivityConfigError(AffectlabError, ValueError):
    """The additivity study definition is wrong; the message names the key."""


def table_5_1(regions=("H", "T", "A", "L")) -> list[str]:
    """Etemad (2014) Table 5.1: the 4 single regions, 6 pairs and 4 triples."""
    out = []
    for k in (1, 2, 3):
        out += ["".join(c) for c in itertools.combinations(regions, k)]
    return out


@dataclass(frozen=True)
class AdditivityStudy:
    name: str
    seed: int
    cycles_per_class: int
    classes: tuple          # ClassSource, neutral first
    neutral: str
    regions: tuple
    combinations: tuple     # region strings such as "HT"
    scale: dict
    validation_choices: tuple
    display: dict
    consent_form: str
    consent_values: dict
    source: Path

    @property
    def affective(self) -> list[str]:
        return [c.name for c in self.classes if c.name != self.neutral]


def _fail(where, message):
    raise AdditivityConfigError(f"{where}: {message}")


def load_additivity(path) -> AdditivityStudy:
    path = Path(path)
    try:
        return validate_additivity(read_yaml(path, "additivity study"), base=path.parent, source=path)
    except AdditivityConfigError as exc:
        raise AdditivityConfigError(f"{path.name}: {exc}") from None


def validate_additivity(data, *, base=".", source=Path("<additivity>")) -> AdditivityStudy:
    base = Path(base)
    if not isinstance(data, dict):
        _fail("study", "expected a mapping")
    for key in data:
        if key not in TOP_KEYS:
            _fail("study", f"unknown key {key!r}; allowed: {', '.join(TOP_KEYS)}")
    name = data.get("study", "additivity")
    if not isinstance(name, str) or not name.isalnum():
        _fail("study", f"must be letters and digits only (the BIDS task label); got {name!r}")
    classes_spec = data.get("classes")
    if not isinstance(classes_spec, dict) or len(classes_spec) < 2:
        _fail("classes", "needs the neutral class and at least one affective class")
    neutral = data.get("neutral", "neutral")
    if neutral not in classes_spec:
        _fail("neutral", f"names no class: {neutral!r}; classes are: {', '.join(classes_spec)}")
    classes = [parse_class_source(f"classes.{cname}", cname, spec, base, _fail)
               for cname, spec in classes_spec.items()]
    classes.sort(key=lambda c: c.name != neutral)  # neutral first, the rest as written
    regions = tuple(data.get("regions", ("H", "T", "A", "L")))
    for r in regions:
        if r not in REGIONS:
            _fail("regions", f"unknown region {r!r}; allowed: {', '.join(REGIONS)}")
    combos = data.get("combinations", "table_5_1")
    combos = table_5_1(regions) if combos == "table_5_1" else list(combos or [])
    for k, c in enumerate(combos):
        if not isinstance(c, str) or not c or any(ch not in regions for ch in c) or len(set(c)) != len(c):
            _fail(f"combinations[{k}]", f"must be a string of distinct regions from {''.join(regions)}; got {c!r}")
        if set(c) == set(regions):
            _fail(f"combinations[{k}]", "all regions is the full affective walk, which is always shown")
    scale = dict(data.get("scale") or {"min": 1, "max": 7, "low": "not at all", "high": "very"})
    lo, hi = scale.get("min", 1), scale.get("max", 7)
    if not all(isinstance(v, int) and not isinstance(v, bool) for v in (lo, hi)) or not 0 <= lo < hi <= 9:
        _fail("scale", f"min and max must be whole numbers with 0 <= min < max <= 9; got min {lo!r}, max {hi!r}")
    choices = tuple(data.get("validation_choices") or [c.name for c in classes])
    for c in classes:
        if c.name not in choices:
            _fail("validation_choices", f"must include every class; {c.name!r} is missing")
    cycles = data.get("cycles_per_class", 16)
    if isinstance(cycles, bool) or not isinstance(cycles, int) or cycles < 2:
        _fail("cycles_per_class", f"must be a whole number >= 2; got {cycles!r}")
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        _fail("seed", f"must be a whole number >= 0; got {seed!r}")
    return AdditivityStudy(name=name, seed=seed, cycles_per_class=cycles, classes=tuple(classes), neutral=neutral,
                           regions=regions, combinations=tuple(combos),
                           scale={"min": lo, "max": hi, "low": str(scale.get("low", "")),
                                  "high": str(scale.get("high", ""))},
                           validation_choices=choices, display=dict(data.get("display") or {}),
                           consent_form=str(data.get("consent_form", "example")),
                           consent_values=dict(data.get("consent_values") or {}), source=Path(source))
