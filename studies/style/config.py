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

Both take ``display``, ``consent_form``, ``consent_values``, ``cycles_per_class`` and
``texts`` (the session's texts, :mod:`studies.texts`) as the additivity study does;
``texts.questions`` sets the questions of the blocks written (synthesis: ``validation``
"Which style does this walk show?", ``ratings`` "How {class} is this walk?", ``inversion``;
translation: ``recognition``).
"""
from __future__ import annotations

from functools import cached_property
from pathlib import Path
from typing import Annotated, ClassVar, Literal, Union

from pydantic import Field, field_validator, model_validator

from motion_core.errors import ConfigError, no_such
from motion_core.infrastructure.schema import Label, validate_config
from motion_core.style.themes import THEMES

from ..building import BuilderStudy, ClassSource, ClassSourceSpec
from ..config import Scale
from motion_core.infrastructure.docs import fill_doc

StyleConfigError = ConfigError  # the name earlier versions raised
Count = Annotated[int, Field(strict=True, ge=1, le=1000)]


class SynthesisStudy(BuilderStudy):
    """Synthesis and inversion (Etemad 2014, 7.6.4-7.6.5): the neutral average plus each
    theme's ``k`` top features scaled by ``w``."""

    design: Literal["synthesis"]
    neutral: ClassSourceSpec
    themes: Annotated[list[Label], Field(min_length=1)] = list(THEMES)
    feature_sets: dict[Label, Annotated[str, Field(strict=True)]] = {}
    k: Annotated[list[Count], Field(min_length=1)] = [1, 4, 7, 10]
    w: Annotated[list[Annotated[float, Field(strict=True, gt=0, le=10)]], Field(min_length=1)] = [0.4, 0.7, 1.0, 1.3]
    inversion_w: Annotated[float, Field(strict=True, lt=0, ge=-10)] | None = -0.7
    scale: Scale = Scale(min=1, max=7, low="not at all", high="very")
    inversion_scale: Scale = Scale(min=-7, max=7, low="the opposite", high="the theme")

    question_blocks: ClassVar[tuple[str, ...]] = ("validation", "ratings", "inversion")

    @field_validator("feature_sets")
    @classmethod
    def _files(cls, sets, info):
        base = Path((info.context or {}).get("base", "."))
        for theme, f in sets.items():
            if not (base / f).is_file():
                raise ValueError(f"feature_sets.{theme}: {no_such('file', f, base)}")
        return {t: str(base / f) for t, f in sets.items()}

    @model_validator(mode="after")
    def _themes(self):
        for k, t in enumerate(self.themes):
            if t not in THEMES and t not in self.feature_sets:
                raise ValueError(f"themes[{k}]: {t!r} has no default set (defaults: {', '.join(THEMES)}); give its "
                                 f"file under feature_sets")
        for t in self.feature_sets:
            if t not in self.themes:
                raise ValueError(f"feature_sets.{t}: is not one of the study's themes ({', '.join(self.themes)})")
        return self

    @cached_property
    def neutral_source(self) -> ClassSource:
        return self.neutral.resolve("neutral", self._base)


class TranslationStudy(BuilderStudy):
    """Translation and recognition (6.4.2, Tables 6.4-6.5): features extracted from
    stylistic cycles against a pool of neutral cycles, translated onto other neutral
    cycles."""

    design: Literal["translation"]
    neutral: ClassSourceSpec
    styles: Annotated[dict[Label, ClassSourceSpec], Field(min_length=1)]
    per_style: Count = 2
    targets: Count = 2
    neutral_pool: Count = 3
    align: Literal["utw", "cotw"] = "utw"
    choices: Annotated[list[Label], Field(min_length=2, max_length=9)] | None = None

    question_blocks: ClassVar[tuple[str, ...]] = ("recognition",)

    @model_validator(mode="after")
    def _names(self):
        if "neutral" in self.styles:
            raise ValueError("styles: 'neutral' is the neutral class; name the styles otherwise")
        for name in [*self.styles, "neutral"]:
            if name not in self.choice_list:
                raise ValueError(f"choices: must include every style and 'neutral'; {name!r} is missing")
        if not 2 <= len(self.choice_list) <= 9:
            raise ValueError(f"choices: need 2 to 9 choices (keys 1-9); got {len(self.choice_list)}")
        return self

    @property
    def choice_list(self) -> list[str]:
        return list(self.choices or [*self.styles, "neutral"])

    @cached_property
    def neutral_source(self) -> ClassSource:
        return self.neutral.resolve("neutral", self._base)

    @cached_property
    def style_sources(self) -> tuple[ClassSource, ...]:
        return tuple(spec.resolve(name, self._base) for name, spec in self.styles.items())


StyleStudy = Annotated[Union[SynthesisStudy, TranslationStudy], Field(discriminator="design")]


@fill_doc
def load_style_study(path):
    """Read and validate a style study YAML (either design).

    Parameters
    ----------
    %(path_yaml)s
    """
    from motion_core.infrastructure.yaml_loading import read_yaml_with_lines

    data, lines = read_yaml_with_lines(path, "style study")
    return _validate(data, base=Path(path).parent, source=Path(path), lines=lines)


@fill_doc
def validate_style_study(data, *, base=".", source="<style study>"):
    """Validate a parsed style mapping (relative paths from ``base``).

    Parameters
    ----------
    %(data_base_source)s
    """
    return _validate(data, base=Path(base), source=Path(source), lines={})


def _validate(data, *, base, source, lines):
    design = data.get("design") if isinstance(data, dict) else None
    models = {"synthesis": SynthesisStudy, "translation": TranslationStudy}
    if design not in models:
        raise ConfigError(f"design: must be 'synthesis' or 'translation'; got {design!r}", source)
    study = validate_config(models[design], data, source=source, base=base, lines=lines)
    study._source, study._base = Path(source), Path(base)
    return study
