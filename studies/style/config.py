"""The two style studies' definitions (YAML), validated with errors that name the key.

Synthesis and inversion (Etemad 2014, 7.6.4-7.6.5)::

    study: stylesynthesis
    design: synthesis
    seed: 5
    neutral: {walker: {style: neutral, actors: 3, trials: 2, cycles: 4}}   # or clips / folder
    themes: [happy, sad, energetic, tired, feminine, masculine]
    feature_sets: {happy: experts/happy.json}     # optional: replaces a default set
    k: [1, 4, 7, 10]                              # numbers of top features
    w: [0.4, 0.7, 1.0, 1.3]                       # weights
    inversion_w: -0.7                             # all k_max features at this weight (or null)
    scale: {min: 1, max: 7, low: "not at all", high: "very"}
    inversion_scale: {min: -7, max: 7, low: "the opposite", high: "the theme"}

Translation and recognition (6.4.2, Tables 6.4-6.5)::

    study: styletranslation
    design: translation
    neutral: {folder: walks, pattern: "*normal*.bvh"}
    styles: {sad: {folder: walks, pattern: "*sad*.bvh"}, happy: {...}}
    per_style: 2          # stylistic cycles extracted per style
    targets: 2            # neutral cycles (not used for extraction) each is translated onto
    neutral_pool: 3       # neutral cycles Eq. 6.14 chooses from
    align: utw            # or cotw

Both take ``display``, ``consent_form``, ``consent_values`` and ``cycles_per_class`` as the
additivity study does.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from motion_core._yaml import read_yaml
from motion_core.errors import AffectlabError
from motion_core.style.themes import THEMES

from ..building import ClassSource, parse_class_source

COMMON_KEYS = ("study", "design", "seed", "neutral", "display", "consent_form", "consent_values", "cycles_per_class")
SYNTHESIS_KEYS = COMMON_KEYS + ("themes", "feature_sets", "k", "w", "inversion_w", "scale", "inversion_scale")
TRANSLATION_KEYS = COMMON_KEYS + ("styles", "per_style", "targets", "neutral_pool", "align", "choices")


class StyleConfigError(AffectlabError, ValueError):
    """A style study definition is wrong; the message names the key."""


def _fail(where, message):
    raise StyleConfigError(f"{where}: {message}")


@dataclass(frozen=True)
class StyleStudy:
    name: str
    design: str               # "synthesis" | "translation"
    seed: int
    neutral: ClassSource
    cycles_per_class: int
    display: dict
    consent_form: str
    consent_values: dict
    source: Path
    # synthesis
    themes: tuple = ()
    feature_sets: dict = None
    k: tuple = ()
    w: tuple = ()
    inversion_w: float | None = None
    scale: dict = None
    inversion_scale: dict = None
    # translation
    styles: tuple = ()        # ClassSource
    per_style: int = 2
    targets: int = 2
    neutral_pool: int = 3
    align: str = "utw"
    choices: tuple = ()


def load_style_study(path) -> StyleStudy:
    path = Path(path)
    try:
        return validate_style_study(read_yaml(path, "style study"), base=path.parent, source=path)
    except StyleConfigError as exc:
        raise StyleConfigError(f"{path.name}: {exc}") from None


def _whole(where, value, minimum):
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        _fail(where, f"must be a whole number >= {minimum}; got {value!r}")
    return value


def _scale(where, data, default):
    sc = dict(data or default)
    for key in sc:
        if key not in ("min", "max", "low", "high"):
            _fail(where, f"unknown key {key!r}; allowed: min, max, low, high")
    lo, hi = sc.get("min", default["min"]), sc.get("max", default["max"])
    if not all(isinstance(v, int) and not isinstance(v, bool) for v in (lo, hi)) or not -10 <= lo < hi <= 10:
        _fail(where, f"min and max must be whole numbers with -10 <= min < max <= 10; got min {lo!r}, max {hi!r}")
    return {"min": lo, "max": hi, "low": str(sc.get("low", default["low"])), "high": str(sc.get("high", default["high"]))}


def validate_style_study(data, *, base=".", source=Path("<style study>")) -> StyleStudy:
    base = Path(base)
    if not isinstance(data, dict):
        _fail("study", "expected a mapping")
    design = data.get("design")
    if design not in ("synthesis", "translation"):
        _fail("design", f"must be 'synthesis' or 'translation'; got {design!r}")
    allowed = SYNTHESIS_KEYS if design == "synthesis" else TRANSLATION_KEYS
    for key in data:
        if key not in allowed:
            _fail("study", f"unknown key {key!r} for design {design!r}; allowed: {', '.join(allowed)}")
    name = data.get("study", f"style{design}")
    if not isinstance(name, str) or not name.isalnum():
        _fail("study", f"must be letters and digits only (the BIDS task label); got {name!r}")
    if "neutral" not in data:
        _fail("neutral", "is required: the neutral walks (clips, folder or walker)")
    neutral = parse_class_source("neutral", "neutral", data["neutral"], base, _fail)
    common = dict(name=name, design=design, seed=_whole("seed", data.get("seed", 0), 0), neutral=neutral,
                  cycles_per_class=_whole("cycles_per_class", data.get("cycles_per_class", 16), 2),
                  display=dict(data.get("display") or {}), consent_form=str(data.get("consent_form", "example")),
                  consent_values=dict(data.get("consent_values") or {}), source=Path(source))
    if design == "synthesis":
        themes = tuple(data.get("themes") or THEMES)
        sets = dict(data.get("feature_sets") or {})
        for k, t in enumerate(themes):
            if t not in THEMES and t not in sets:
                _fail(f"themes[{k}]", f"{t!r} has no default set (defaults: {', '.join(THEMES)}); "
                                      f"give its file under feature_sets")
        for t, f in sets.items():
            if t not in themes:
                _fail(f"feature_sets.{t}", f"is not one of the study's themes ({', '.join(themes)})")
            if not (base / str(f)).is_file():
                _fail(f"feature_sets.{t}", f"no such file {str(base / str(f))!r}")
            sets[t] = base / str(f)
        ks = tuple(data.get("k", (1, 4, 7, 10)))
        for j, k in enumerate(ks):
            _whole(f"k[{j}]", k, 1)
        ws = tuple(data.get("w", (0.4, 0.7, 1.0, 1.3)))
        for j, w in enumerate(ws):
            if isinstance(w, bool) or not isinstance(w, (int, float)) or not w > 0:
                _fail(f"w[{j}]", f"must be a positive number (negative weights go in inversion_w); got {w!r}")
        inv = data.get("inversion_w", -0.7)
        if inv is not None and (isinstance(inv, bool) or not isinstance(inv, (int, float)) or not inv < 0):
            _fail("inversion_w", f"must be a negative number, or null for no inversion block; got {inv!r}")
        return StyleStudy(**common, themes=themes, feature_sets=sets, k=ks, w=tuple(float(w) for w in ws),
                          inversion_w=None if inv is None else float(inv),
                          scale=_scale("scale", data.get("scale"), {"min": 1, "max": 7, "low": "not at all",
                                                                    "high": "very"}),
                          inversion_scale=_scale("inversion_scale", data.get("inversion_scale"),
                                                 {"min": -7, "max": 7, "low": "the opposite",
                                                  "high": "the theme"}))
    styles_spec = data.get("styles")
    if not isinstance(styles_spec, dict) or not styles_spec:
        _fail("styles", "needs at least one stylistic class, e.g. {sad: {folder: walks, pattern: '*sad*'}}")
    styles = tuple(parse_class_source(f"styles.{n}", n, s, base, _fail) for n, s in styles_spec.items())
    if any(s.name == "neutral" for s in styles):
        _fail("styles", "'neutral' is the neutral class; name the styles otherwise")
    choices = tuple(data.get("choices") or [s.name for s in styles] + ["neutral"])
    for s in [*styles, neutral]:
        if s.name not in choices:
            _fail("choices", f"must include every style and 'neutral'; {s.name!r} is missing")
    if not 2 <= len(choices) <= 9:
        _fail("choices", f"need 2 to 9 choices (keys 1-9); got {len(choices)}")
    align = data.get("align", "utw")
    if align not in ("utw", "cotw"):
        _fail("align", f"must be 'utw' or 'cotw'; got {align!r}")
    return StyleStudy(**common, styles=styles, per_style=_whole("per_style", data.get("per_style", 2), 1),
                      targets=_whole("targets", data.get("targets", 2), 1),
                      neutral_pool=_whole("neutral_pool", data.get("neutral_pool", 3), 1), align=align,
                      choices=choices)
