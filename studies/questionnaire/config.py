"""The questionnaire study YAML (``affectlab questionnaire build``), one schema
(``affectlab schema questionnaire``) with errors that name the file, line and key.

Blocks are session ``questionnaire`` blocks (:mod:`studies.session.items`; their
media files are copied into the build) or ``motion_cases`` blocks, whose cases are
point-light stimuli rendered from motion and then rated like any item (the
contextual-dependency case study, Etemad 2014, 9.4.2)::

    study: casestudy
    seed: 4
    display: {width: 480, height: 360, window_width: 1024, window_height: 768}
    blocks:
      - name: body
        type: motion_cases
        instructions: "The travel agent prints the ticket and walks to the printer ..."  # the context
        question: "How valid is this animation for the scene described?"
        scale: {min: 1, max: 10, low: "not valid at all", high: "completely valid"}
        cycles: 6                        # gait cycles shown per case (from the middle of the take)
        cases:
          - {id: case1, walk: {clips: [walks/feminine_001.bvh]}}
          - id: case2                    # the same walk with the arms of a punching clip
            walk: {clips: [walks/feminine_001.bvh]}
            substitute: {regions: A, source: {clips: [actions/punch_001.bvh]}}
          - {id: case3, walk: {clips: [walks/exhausted_001.bvh]}}
      - name: face                       # the face domain: the lab's own videos
        type: questionnaire
        items:
          - {id: face1, type: rating, question: "How valid ...?", media: face/case1.mp4, scale: {...}}
    texts: {title: "Animations in context"}   # the session's texts (studies.texts), all optional
"""
from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import Field, field_validator, model_validator

from motion_core.families import REGIONS
from motion_core.infrastructure.schema import ConfigModel, Label, RelativeFile, Str

from ..building import BuilderStudy, ClassSourceSpec
from ..session.items import ItemId, ItemScale, QuestionnaireBlock, check_ask_if
from motion_core.infrastructure.docs import fill_doc

__all__ = ["MotionCase", "MotionCasesBlock", "QuestionnaireStudy", "Substitution", "load_questionnaire",
           "validate_questionnaire"]


class Substitution(ConfigModel):
    """Body regions whose motion comes from another clip (the additivity study's limb
    substitution, Etemad 2014, 5.2.3): that clip's still ends are cut, its angles
    unwrapped and it is time-aligned to the walk by uniform time warping (UTW, 4.2.1)."""

    regions: Annotated[str, Field(strict=True, min_length=1, max_length=4)]
    """Region letters: H head/neck, T torso, A arms/hands, L legs/feet (e.g. ``A``)."""
    source: ClassSourceSpec
    """The clip the regions come from (its first file is used), e.g. a punching action."""

    @field_validator("regions")
    @classmethod
    def _regions(cls, value):
        if any(r not in REGIONS for r in value) or len(set(value)) != len(value):
            raise ValueError(f"must be distinct region letters from {''.join(REGIONS)}")
        return value


class MotionCase(ConfigModel):
    """One case: a walk (its first file), optionally with regions from another clip."""

    id: ItemId
    """The case's id: its item id and stimulus file name."""
    walk: ClassSourceSpec
    substitute: Substitution | None = None
    question: Str = ""
    """This case's question (default: the block's)."""


class MotionCasesBlock(ConfigModel):
    """Cases rendered from motion and rated one by one after a context (9.4.2); becomes a
    session ``questionnaire`` block with one rating item per case."""

    name: Label
    type: Literal["motion_cases"]
    cases: Annotated[list[MotionCase], Field(min_length=1, max_length=50)]
    question: Str = "How valid is this animation for the scene described?"
    scale: ItemScale = ItemScale(min=1, max=10, low="not valid at all", high="completely valid")
    order: Literal["fixed", "shuffle"] = "shuffle"
    cycles: Annotated[int, Field(strict=True, ge=1, le=30)] = 6
    """Gait cycles shown per case, taken from the middle of the take."""
    instructions: Str = ""
    """The context described before the cases."""
    instructions_file: RelativeFile | None = None

    @field_validator("cases")
    @classmethod
    def _unique(cls, cases):
        ids = [c.id for c in cases]
        for k, c in enumerate(ids):
            if c in ids[:k]:
                raise ValueError(f"[{k}].id: two cases are called {c!r}")
        return cases


StudyBlock = Annotated[Union[QuestionnaireBlock, MotionCasesBlock], Field(discriminator="type")]


class QuestionnaireStudy(BuilderStudy):
    """A questionnaire study: questionnaire and motion-case blocks (see the module docstring)."""

    study: Label = "questionnaire"
    blocks: Annotated[list[StudyBlock], Field(min_length=1)]
    debriefing: Str = ""
    """Text shown after the last answer (default: the runner's)."""

    @model_validator(mode="after")
    def _consistent(self):
        names, ids = set(), set()
        for k, block in enumerate(self.blocks + list(self.post_session)):
            if block.name in names:
                raise ValueError(f"blocks[{k}].name: two blocks are named {block.name!r}")
            names.add(block.name)
            for item_id in (block.expanded() if block.type == "questionnaire" else block.cases):
                if item_id.id in ids:
                    raise ValueError(f"blocks[{k}]: item id {item_id.id!r} is used twice; item ids must differ")
                ids.add(item_id.id)
        check_ask_if(self.blocks)
        return self

    @property
    def synthetic(self) -> bool:
        return any(c.walk.walker is not None for b in self.blocks if b.type == "motion_cases" for c in b.cases)


@fill_doc
def load_questionnaire(path) -> QuestionnaireStudy:
    """Read and validate a questionnaire study YAML.

    Parameters
    ----------
    %(path_yaml)s
    """
    return QuestionnaireStudy.load(path, "questionnaire study")


@fill_doc
def validate_questionnaire(data, *, base=".", source="<questionnaire>") -> QuestionnaireStudy:
    """Validate a parsed questionnaire mapping (relative paths from ``base``).

    Parameters
    ----------
    %(data_base_source)s
    """
    return QuestionnaireStudy.from_mapping(data, base=base, source=source)
