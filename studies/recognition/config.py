"""The recognition data set's definition (YAML), validated by one schema (``affectlab
schema recognition``) with errors that name the file, line and key.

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
(:class:`studies.building.ClassSourceSpec`); paths are relative to the YAML file.
``spread`` is a distance between whole trajectories (degrees for translation, PC
coefficients for classification) or ``median`` (the median distance between a
network's training inputs).

The perception study of translated walks (Etemad 2014, 8.6, Table 8.2; ``affectlab
recognition build``, ``affectlab schema recognition-study``) adds to the same data keys
what every built study has (:class:`studies.building.BuilderStudy`) and its design::

    study: translationrecognition       # labels the session files
    seed: 3
    neutral: {walker: {style: neutral, actors: 3, trials: 2, cycles: 4}}
    styles: {happy: {walker: {...}}, sad: {walker: {...}}}
    translator: {max_neurons: 5}        # the thesis: 5 to 10 neurons generalise
    targets: 2                          # neutral walks held out of training and translated
    originals: 1                        # recorded cycles of each style shown beside them
    opposites: {happy: sad}             # the third choice; defaults in OPPOSITES
    question: "Which style does this walk show?"   # every pair's block asks it
    texts: {title: "Translated walks"}  # the session's texts (studies.texts), all optional
"""
from __future__ import annotations

from functools import cached_property
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, model_validator

from motion_core.errors import ConfigError
from motion_core.infrastructure.schema import ConfigModel, FileConfig, Label, Str

from ..building import BuilderStudy, ClassSource, ClassSourceSpec
from motion_core.infrastructure.docs import fill_doc

RecognitionConfigError = ConfigError  # the name earlier versions raised


class NetworkSettings(ConfigModel):
    """How the Gaussian RBF networks are trained (Etemad 2014, Eq. 8.11; MATLAB's ``newrb``)."""

    goal: Annotated[float, Field(strict=True, ge=0)] = 0.0
    """Stop adding neurons when the mean squared error falls to this."""
    spread: Annotated[float, Field(strict=True, gt=0)] | Literal["median"] = "median"
    """The distance at which a neuron's output falls to 0.5, or ``median`` (of the training inputs' distances)."""
    max_neurons: Annotated[int, Field(strict=True, ge=1, le=10000)] | None = 10
    """At most this many neurons (None: as many as training inputs)."""
    selection: Literal["newrb", "residual"] = "newrb"
    """Which input becomes the next neuron: newrb's orthogonal least squares, or the largest residual."""


class TranslationFigure(ConfigModel):
    theme: Label | None = None
    dof: Str | None = None


class Figures(ConfigModel):
    subspace: Annotated[list[Label], Field(min_length=2, max_length=2)] | None = None
    """The two classes whose PC subspaces Fig. 8.2 draws."""
    translation: TranslationFigure = TranslationFigure()
    """The theme and DOF Fig. 8.8 draws."""


class RecognitionData(FileConfig):
    """The classes and networks of a recognition system: what the data set and the
    Table 8.2 study share."""

    neutral: ClassSourceSpec
    styles: Annotated[dict[Label, ClassSourceSpec], Field(min_length=1)]
    pcs: Annotated[int, Field(strict=True, ge=2, le=100)] = 10
    classifier: NetworkSettings = NetworkSettings()
    translator: NetworkSettings = NetworkSettings()

    @model_validator(mode="after")
    def _no_neutral_style(self):
        if "neutral" in self.styles:
            raise ValueError("styles: 'neutral' is the neutral class; name the styles otherwise")
        return self

    @property
    def n_pcs(self) -> int:
        return self.pcs

    @cached_property
    def sources(self) -> tuple[ClassSource, ...]:
        """The neutral class first, then the styles."""
        return (self.neutral.resolve("neutral", self._base),
                *(spec.resolve(name, self._base) for name, spec in self.styles.items()))

    @property
    def style_sources(self) -> tuple[ClassSource, ...]:
        return self.sources[1:]

    def network(self, which: str) -> dict:
        """The training settings of the classifier or the translator networks, as keywords.

        Parameters
        ----------
        which : {"classifier", "translator"}
            The networks.
        """
        return getattr(self, which).model_dump()


class RecognitionConfig(RecognitionData):
    """A recognition data set (see the module docstring)."""

    name: Label = "recognition"
    cycles_per_class: Annotated[int, Field(strict=True, ge=2, le=10000)] = 18
    figures: Figures = Figures()

    @model_validator(mode="after")
    def _figure_classes(self):
        classes = ["neutral", *self.styles]
        pair = self.figures.subspace
        if pair is not None and any(p not in classes for p in pair):
            raise ValueError(f"figures.subspace: must name two classes of {', '.join(classes)}; got {pair}")
        theme = self.figures.translation.theme
        if theme is not None and theme not in self.styles:
            raise ValueError(f"figures.translation.theme: must be one of the styles ({', '.join(self.styles)}); "
                             f"got {theme!r}")
        return self

    def figure_settings(self) -> dict:
        """The figures' choices with their defaults filled in."""
        classes = ["neutral", *self.styles]
        pair = self.figures.subspace or (classes[1:3] if len(classes) > 2 else classes[:2])
        return {"subspace": tuple(pair), "translation_theme": self.figures.translation.theme or classes[1],
                "translation_dof": self.figures.translation.dof}


#: Opposite themes offered as the third choice of Table 8.2 (Etemad 2014, 8.6: happy and
#: sad, young and old, energetic and tired), with the walker's and the Bandai styles'
#: counterparts (feminine and masculine; active and exhausted; youthful and elderly).
OPPOSITE_PAIRS = (("happy", "sad"), ("young", "old"), ("energetic", "tired"), ("feminine", "masculine"),
                  ("active", "exhausted"), ("youthful", "elderly"))
OPPOSITES = {**{a: b for a, b in OPPOSITE_PAIRS}, **{b: a for a, b in OPPOSITE_PAIRS}}


class RecognitionStudy(RecognitionData, BuilderStudy):
    """The perception study of translated walks (Etemad 2014, 8.6, Table 8.2): translation
    ensembles trained on the data, held-out neutral walks translated towards each style
    and shown with the neutral walks and recorded cycles of each style; participants
    choose among the style, its opposite and neutral."""

    translator: NetworkSettings = NetworkSettings(max_neurons=5)
    """The translation networks; at most 5 neurons by default (the thesis: 5 to 10 generalise to unseen walks;
    with 10 the walker's held-out walks already show extrapolated joints)."""
    targets: Annotated[int, Field(strict=True, ge=1, le=100)] = 2
    """Neutral walks (the last ones of the neutral class) held out of training; the middle cycle of each is
    translated towards every style and shown as it is."""
    originals: Annotated[int, Field(strict=True, ge=0, le=100)] = 1
    """Recorded cycles of each style shown beside its translations (0: none)."""
    opposites: dict[Label, Label] = {}
    """Style -> the opposite theme offered as a choice; styles not listed take OPPOSITES (happy-sad,
    young-old, energetic-tired, feminine-masculine, active-exhausted, youthful-elderly)."""
    question: Str = "Which style does this walk show?"

    @model_validator(mode="after")
    def _opposites(self):
        for theme in self.opposites:
            if theme not in self.styles:
                raise ValueError(f"opposites.{theme}: is not one of the styles ({', '.join(self.styles)})")
        for theme in self.styles:
            opposite = self.opposites.get(theme, OPPOSITES.get(theme))
            if opposite is None:
                raise ValueError(f"opposites: give the opposite of {theme!r} (no default; defaults: "
                                 f"{', '.join(f'{a}-{b}' for a, b in OPPOSITE_PAIRS)})")
            if opposite in (theme, "neutral"):
                raise ValueError(f"opposites.{theme}: must be another theme than {theme!r} and 'neutral'; got "
                                 f"{opposite!r}")
        for theme, opposite in self.opposite_of.items():
            if opposite in self.styles and self.opposite_of[opposite] != theme:
                raise ValueError(f"opposites: {theme!r} has the opposite {opposite!r}, whose opposite is "
                                 f"{self.opposite_of[opposite]!r}; opposite styles must name each other")
        return self

    @property
    def opposite_of(self) -> dict:
        """Every style's opposite."""
        return {t: self.opposites.get(t, OPPOSITES.get(t)) for t in self.styles}

    @property
    def pairs(self) -> list:
        """The styles grouped with their opposites, in the order of ``styles``: one
        forced-choice block each, as the column groups of Table 8.2. Each entry is
        ``(themes shown, choices)``, the choices being the pair and ``neutral``."""
        out, seen = [], set()
        for theme in self.styles:
            if theme in seen:
                continue
            opposite = self.opposite_of[theme]
            shown = [t for t in (theme, opposite) if t in self.styles]
            seen.update(shown)
            out.append((shown, [theme, opposite, "neutral"]))
        return out


@fill_doc
def load_recognition_config(path) -> RecognitionConfig:
    """Read and validate a recognition YAML; errors name the file, line and key.

    Parameters
    ----------
    %(path_yaml)s
    """
    return RecognitionConfig.load(path, "recognition data set")


@fill_doc
def validate_recognition_config(data, *, base=".", source=Path("<recognition config>")) -> RecognitionConfig:
    """Check a parsed YAML mapping; ``base`` is the folder paths are relative to.

    Parameters
    ----------
    %(data_base_source)s
    """
    return RecognitionConfig.from_mapping(data, base=base, source=source)


@fill_doc
def load_recognition_study(path) -> RecognitionStudy:
    """Read and validate the YAML of a Table 8.2 study; errors name the file, line and key.

    Parameters
    ----------
    %(path_yaml)s
    """
    return RecognitionStudy.load(path, "recognition study")
