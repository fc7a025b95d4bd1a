"""The additivity study's definition (YAML), validated by one schema (``affectlab schema
additivity``) with errors that name the file, line and key.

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
    display: {width: 640, height: 480, mode: both}
    consent_form: example
    consent_values: {...}
    texts:                            # the session's texts (studies.texts), all optional
      title: "How people walk"        # default: consent_values.study
      questions: {validation: "Which of these best describes this walk?",   # the default unless
                  ratings: "How {class} is this walk?"}                    # every class is an emotion

Adding a class is one more entry under ``classes``.
"""
from __future__ import annotations

import itertools
from functools import cached_property
from typing import Annotated, ClassVar, Literal

from pydantic import Field, model_validator

from motion_core.errors import ConfigError
from motion_core.families import REGIONS
from motion_core.infrastructure.schema import Label, Str

from ..building import BuilderStudy, ClassSource, ClassSourceSpec
from ..config import Scale
from motion_core.infrastructure.docs import fill_doc

AdditivityConfigError = ConfigError  # the name earlier versions raised


def table_5_1(regions=("H", "T", "A", "L")) -> list[str]:
    """Etemad (2014) Table 5.1: the 4 single regions, 6 pairs and 4 triples.

    Parameters
    ----------
    regions : sequence of str, default ("H", "T", "A", "L")
        The body regions' letters (head, torso, arms, legs).

    Returns
    -------
    list of str
        The singles, pairs and triples, in that order (letters in ``regions``' order).
    """
    out = []
    for k in (1, 2, 3):
        out += ["".join(c) for c in itertools.combinations(regions, k)]
    return out


class AdditivityStudy(BuilderStudy):
    """The additivity study (Etemad 2014, chapter 5): classes of walks, the neutral class
    the others are substituted into, the region combinations and the rating scale."""

    study: Label = "additivity"
    classes: Annotated[dict[Label, ClassSourceSpec], Field(min_length=2)]
    neutral: Label = "neutral"
    regions: Annotated[list[Literal[tuple(REGIONS)]], Field(min_length=2)] = list(REGIONS)
    combinations: Literal["table_5_1"] | list[Annotated[str, Field(strict=True, min_length=1)]] = "table_5_1"
    scale: Scale = Scale(min=1, max=7, low="not at all", high="very")
    validation_choices: list[Str] | None = None

    question_blocks: ClassVar[tuple[str, ...]] = ("validation", "ratings")

    @model_validator(mode="after")
    def _consistent(self):
        if self.neutral not in self.classes:
            raise ValueError(f"neutral: names no class: {self.neutral!r}; classes are: {', '.join(self.classes)}")
        if len(set(self.regions)) != len(self.regions):
            raise ValueError(f"regions: each region once; got {self.regions}")
        for k, c in enumerate(self.combination_list):
            if any(ch not in self.regions for ch in c) or len(set(c)) != len(c):
                raise ValueError(f"combinations[{k}]: must be a string of distinct regions from "
                                 f"{''.join(self.regions)}; got {c!r}")
            if set(c) == set(self.regions):
                raise ValueError(f"combinations[{k}]: all regions is the full affective walk, which is always shown")
        if not (0 <= self.scale.min and self.scale.max <= 9):
            raise ValueError(f"scale: min and max must lie within 0..9 (number keys); got {self.scale.min}.."
                             f"{self.scale.max}")
        for c in self.classes:
            if c not in self.choices:
                raise ValueError(f"validation_choices: must include every class; {c!r} is missing")
        return self

    @property
    def combination_list(self) -> list[str]:
        """The region combinations shown (Table 5.1 unless listed)."""
        return table_5_1(self.regions) if self.combinations == "table_5_1" else list(self.combinations)

    @property
    def choices(self) -> list[str]:
        """The validation block's choices (default: the class names)."""
        return list(self.validation_choices or self.classes)

    @cached_property
    def sources(self) -> tuple[ClassSource, ...]:
        """Each class's motion, the neutral class first, the rest as written."""
        names = sorted(self.classes, key=lambda c: c != self.neutral)
        return tuple(self.classes[c].resolve(c, self._base) for c in names)

    @property
    def affective(self) -> list[str]:
        return [c for c in self.classes if c != self.neutral]


@fill_doc
def load_additivity(path) -> AdditivityStudy:
    """Read and validate an additivity YAML.

    Parameters
    ----------
    %(path_yaml)s
    """
    return AdditivityStudy.load(path, "additivity study")


@fill_doc
def validate_additivity(data, *, base=".", source="<additivity>") -> AdditivityStudy:
    """Validate a parsed additivity mapping (relative paths from ``base``).

    Parameters
    ----------
    %(data_base_source)s
    """
    return AdditivityStudy.from_mapping(data, base=base, source=source)
