"""The recognition data set's definition (YAML), validated with errors that name the key.
All of this study type's YAML parsing is here.

::

    name: bandai                        # letters and digits; labels reports and models
    neutral: {folder: walks, pattern: "*normal*.bvh"}     # or clips: [...], or walker: {...}
    styles:                             # any number of stylistic classes
      active: {folder: walks, pattern: "*active*.bvh"}
      elderly: {clips: [walks/elderly_001.bvh, walks/elderly_002.bvh]}
    cycles_per_class: 18                # middle cycles, taken in turn from each take
    pcs: 10                             # PC 1 predicts PCs 2..10 (Etemad 2014, 8.3)
    classifier: {goal: 0.0, spread: median, max_neurons: 10, selection: newrb}
    translator: {goal: 0.0, spread: median, max_neurons: 10, selection: newrb}
    figures: {subspace: [active, elderly], translation: {theme: active, dof: LeftUpLeg.Xrotation}}

Class sources mean what they mean in every study definition
(:func:`studies.building.parse_class_source`); paths are relative to the YAML file.
``spread`` is a distance between whole trajectories (degrees for translation, PC
coefficients for classification) or ``median`` (the median distance between a
network's training inputs).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from motion_core._yaml import read_yaml
from motion_core.errors import AffectlabError

from ..building import ClassSource, parse_class_source

TOP_KEYS = ("name", "neutral", "styles", "cycles_per_class", "pcs", "classifier", "translator", "figures")
NETWORK_KEYS = ("goal", "spread", "max_neurons", "selection")
NETWORK_DEFAULTS = {"goal": 0.0, "spread": "median", "max_neurons": 10, "selection": "newrb"}


class RecognitionConfigError(AffectlabError, ValueError):
    """The recognition data set definition is wrong; the message names the key."""


def _fail(where, message):
    raise RecognitionConfigError(f"{where}: {message}")


@dataclass(frozen=True)
class RecognitionConfig:
    """A validated recognition data set definition (see the module docstring)."""

    name: str
    neutral: ClassSource
    styles: tuple
    cycles_per_class: int
    n_pcs: int
    classifier: dict
    translator: dict
    figures: dict = field(default_factory=dict)
    source: Path = Path("<recognition config>")

    @property
    def sources(self) -> tuple:
        """The neutral class first, then the styles."""
        return (self.neutral,) + self.styles


def load_recognition_config(path) -> RecognitionConfig:
    """Read and validate a recognition YAML; errors start with the file's name."""
    path = Path(path)
    try:
        return validate_recognition_config(read_yaml(path, "recognition data set"), base=path.parent, source=path)
    except RecognitionConfigError as exc:
        raise RecognitionConfigError(f"{path.name}: {exc}") from None


def _whole(where, value, minimum):
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        _fail(where, f"must be a whole number >= {minimum}; got {value!r}")
    return value


def _network(where, spec) -> dict:
    spec = {} if spec is None else spec
    if not isinstance(spec, dict):
        _fail(where, f"expected a mapping with keys {', '.join(NETWORK_KEYS)}; got {spec!r}")
    for key in spec:
        if key not in NETWORK_KEYS:
            _fail(where, f"unknown key {key!r}; allowed: {', '.join(NETWORK_KEYS)}")
    out = {**NETWORK_DEFAULTS, **spec}
    goal = out["goal"]
    if isinstance(goal, bool) or not isinstance(goal, (int, float)) or goal < 0:
        _fail(f"{where}.goal", f"must be a number >= 0 (a mean squared error); got {goal!r}")
    spread = out["spread"]
    if spread != "median" and (isinstance(spread, bool) or not isinstance(spread, (int, float)) or spread <= 0):
        _fail(f"{where}.spread", f"must be a number > 0 or 'median'; got {spread!r}")
    if out["max_neurons"] is not None:
        _whole(f"{where}.max_neurons", out["max_neurons"], 1)
    if out["selection"] not in ("newrb", "residual"):
        _fail(f"{where}.selection", f"must be 'newrb' or 'residual'; got {out['selection']!r}")
    return {"goal": float(goal), "spread": spread if spread == "median" else float(spread),
            "max_neurons": out["max_neurons"], "selection": out["selection"]}


def _figures(spec, classes) -> dict:
    spec = dict(spec or {})
    for key in spec:
        if key not in ("subspace", "translation"):
            _fail("figures", f"unknown key {key!r}; allowed: subspace, translation")
    pair = spec.get("subspace", list(classes[1:3]) if len(classes) > 2 else list(classes[:2]))
    if not isinstance(pair, list) or len(pair) != 2 or any(p not in classes for p in pair):
        _fail("figures.subspace", f"must name two classes of {', '.join(classes)}; got {pair!r}")
    trans = dict(spec.get("translation") or {})
    for key in trans:
        if key not in ("theme", "dof"):
            _fail("figures.translation", f"unknown key {key!r}; allowed: theme, dof")
    theme = trans.get("theme", classes[1])
    if theme not in classes[1:]:
        _fail("figures.translation.theme", f"must be one of the styles ({', '.join(classes[1:])}); got {theme!r}")
    return {"subspace": tuple(pair), "translation_theme": theme, "translation_dof": trans.get("dof")}


def validate_recognition_config(data, *, base=".", source=Path("<recognition config>")) -> RecognitionConfig:
    """Check a parsed YAML mapping; ``base`` is the folder paths are relative to."""
    base = Path(base)
    if not isinstance(data, dict):
        _fail("config", "expected a mapping with keys " + ", ".join(TOP_KEYS))
    for key in data:
        if key not in TOP_KEYS:
            _fail("config", f"unknown key {key!r}; allowed: {', '.join(TOP_KEYS)}")
    name = data.get("name", "recognition")
    if not isinstance(name, str) or not name.isalnum():
        _fail("name", f"must be letters and digits only; got {name!r}")
    if "neutral" not in data:
        _fail("neutral", "is required: the neutral walks (clips, folder or walker)")
    neutral = parse_class_source("neutral", "neutral", data["neutral"], base, _fail)
    styles_spec = data.get("styles")
    if not isinstance(styles_spec, dict) or not styles_spec:
        _fail("styles", "needs at least one stylistic class, e.g. {sad: {folder: walks, pattern: '*sad*'}}")
    styles = tuple(parse_class_source(f"styles.{n}", n, s, base, _fail) for n, s in styles_spec.items())
    if any(s.name == "neutral" for s in styles):
        _fail("styles", "'neutral' is the neutral class; name the styles otherwise")
    classes = ("neutral",) + tuple(s.name for s in styles)
    return RecognitionConfig(name=name, neutral=neutral, styles=styles,
                             cycles_per_class=_whole("cycles_per_class", data.get("cycles_per_class", 18), 2),
                             n_pcs=_whole("pcs", data.get("pcs", 10), 2),
                             classifier=_network("classifier", data.get("classifier")),
                             translator=_network("translator", data.get("translator")),
                             figures=_figures(data.get("figures"), classes), source=Path(source))
