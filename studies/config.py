"""Study definitions (YAML) for the session runner, validated before any window opens.

A study::

    study: motionrating              # the BIDS task label (1-32 letters and digits)
    version: "1"
    seed: 11
    consent_form: example            # the shipped example, or a path to your form
    consent_values: {researcher_name: "Dr A. Researcher", ...}   # the form's placeholders
    classes: [neutral, happy, sad]
    participants: [P001, P002]       # optional: the ids this study may use
    texts: {title: "How people walk", fields: {year: "Your year of study (optional):"}}  # studies.texts
    display: {size: [1024, 768], background: [0, 0, 0], stimulus_size: [640, 480],
              monitor: {width_cm: 52.0, distance_cm: 60.0, refresh_hz: 60}}
    design: {fixation: {duration_s: 0.5}, iti_s: [0.5, 1.0], deadline_s: 8.0}   # optional; see below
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
      - name: background
        type: questionnaire          # typed items, one per screen (studies.session.items)
        items:
          - {id: animation, type: choice, question: "Experience in animation?", choices: ["yes", "no"],
             sets_group: {"yes": experienced, "no": naive}}
    counterbalance:                  # optional: across participants, from the id's number (P001 is 1)
      scheme: williams               # williams | latin | permutation
      blocks: [validation, ratings]  # their order; lists: [ratings] shows each stimulus ``item`` in one condition

Stimulus files are videos (MP4, GIF) relative to the YAML; they loop until answered (or
until the design's deadline). ``design`` (study level, and per stimulus block, changing
the study's key by key) adds a fixation, a blank inter-trial interval, a minimum viewing
time, a response deadline with repeats and a maximum presentation
(:mod:`studies.session.design`); without it a trial is as it always was.
Every key is described by the JSON Schema ``affectlab schema study`` prints.
"""
from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Annotated, Literal, Union

from pydantic import Field, field_validator, model_validator

from motion_core.errors import ConfigError, ParameterError, no_such
from motion_core.infrastructure.schema import (Bool, ConfigModel, FileConfig, Float, Int, Label, PositiveFloat,
                                               RelativeFile, Str, unique_ids)
from motion_core.infrastructure.docs import fill_doc
from motion_core.infrastructure.storage import read_text

from .counterbalance import Counterbalance, assign, check_counterbalance
from .session.design import TrialDesign, merged
from .session.items import QuestionnaireBlock, check_ask_if, media_kind
from .session.trials import ItemTrial, StimulusTrial, Trial
from .texts import DEBRIEFING, Texts

__all__ = ["Block", "ChoiceBlock", "Display", "Monitor", "RatingBlock", "Scale", "Stimulus", "Study",
           "StudyConfigError", "check_participant_allowed", "load_study", "validate_study"]

ORDERS = ("shuffle", "fixed", "shuffle_within_class")
StudyConfigError = ConfigError  # the name earlier versions raised


class Monitor(ConfigModel):
    """The monitor profile: its physical width and the viewing distance give degrees of
    visual angle; ``refresh_hz`` is the nominal refresh the measured frame rate is
    compared with."""

    name: Str | None = None
    width_cm: PositiveFloat | None = None
    distance_cm: PositiveFloat | None = None
    refresh_hz: PositiveFloat = 60.0


Pixels = Annotated[int, Field(strict=True, ge=16, le=16384)]
Channel = Annotated[int, Field(strict=True, ge=0, le=255)]


class Display(ConfigModel):
    """The session window and the stimulus size on it."""

    size: tuple[Pixels, Pixels] = (1024, 768)
    background: tuple[Channel, Channel, Channel] = (0, 0, 0)
    stimulus_size: tuple[Pixels, Pixels] = (640, 480)
    stimulus_height_deg: PositiveFloat | None = None
    monitor: Monitor = Monitor()
    fullscreen: Bool = False
    screen: Annotated[int, Field(strict=True, ge=0, le=16)] = 0


class Stimulus(ConfigModel):
    """One stimulus video: its id (unique in the block), file and class; its condition, and the item (walk) it
    shows when a ``counterbalance.lists`` block shows each item in one condition."""

    id: Annotated[str, Field(strict=True, min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.+-]+$")]
    file: RelativeFile
    cls: Label = Field(alias="class")
    condition: Str = ""
    regions: Str = ""
    item: Str = ""
    """The walk this stimulus shows, shared by its stimuli in other conditions (a ``counterbalance.lists`` block
    shows each participant each item in one condition)."""

    model_config = {**ConfigModel.model_config, "populate_by_name": True}


class Scale(ConfigModel):
    """A rating scale: whole numbers from ``min`` to ``max`` with labelled ends."""

    min: Annotated[int, Field(strict=True, ge=-10, le=10)] = 1
    max: Annotated[int, Field(strict=True, ge=-10, le=10)] = 7
    low: Str = ""
    high: Str = ""

    @model_validator(mode="after")
    def _ordered(self):
        if self.min >= self.max:
            raise ValueError(f"min must be below max (0..9 are answered with number keys, wider scales such as "
                             f"-7..7 with the slider or arrow keys); got min {self.min}, max {self.max}")
        return self

    @property
    def midpoint(self) -> int:
        return (self.min + self.max) // 2


class _BlockBase(ConfigModel):
    name: Label
    """The block's name (letters and digits): recorded with every trial."""
    question: Str = ""
    """The question under each stimulus; ``{class}`` is replaced by the stimulus's class."""
    order: Literal["shuffle", "fixed", "shuffle_within_class"] = "shuffle"
    """Trial order: shuffled, as listed, or classes in random order with stimuli shuffled within each."""
    stimuli: Annotated[list[Stimulus], Field(min_length=1)]
    instructions: Str = ""
    """Text shown before the block (default: what to do and which keys to use)."""
    instructions_file: RelativeFile | None = None
    """A Markdown file with the block's instructions (instead of ``instructions``)."""
    practice: Annotated[int, Field(strict=True, ge=0, le=20)] = 0
    """Practice trials before the block (stimuli drawn from the block's), flagged ``practice`` in the data
    and never analysed."""
    design: TrialDesign | None = None
    """This block's trial design (fixation, interval, minimum viewing time, deadline, ...): the study's
    ``design`` with the keys given here changed (:mod:`studies.session.design`)."""

    def instruction_text(self, design: TrialDesign | None = None) -> str:
        """The instructions shown before the block: the file's, the text, or the default.

        Parameters
        ----------
        design : TrialDesign, optional
            The block's trial design (:meth:`Study.design_of`): the default instructions
            then say what it changes for the participant (a fixation, a time limit, a
            stimulus that disappears, answers taken after a moment).
        """
        if self.instructions_file:
            from .session.screens import markdown_as_text

            return markdown_as_text(read_text(self.instructions_file))
        return self.instructions or default_instructions(self, design)

    @field_validator("stimuli")
    @classmethod
    def _unique_ids(cls, stimuli):
        return unique_ids(stimuli, "stimulus id")


class ChoiceBlock(_BlockBase):
    """Forced choice (Appendix B, type I): keys 1..n name the choices."""

    type: Literal["choice"]
    choices: Annotated[list[Str], Field(min_length=2, max_length=9)]

    @field_validator("choices")
    @classmethod
    def _distinct(cls, choices):
        if len(set(choices)) != len(choices):
            raise ValueError("choices must be distinct")
        return choices

    @property
    def number_keys(self) -> bool:
        """Always True: every choice has its number key."""
        return True

    def values(self) -> list[str]:
        """Every possible answer, as the key that gives it."""
        return [str(k) for k in range(1, len(self.choices) + 1)]

    def keys(self) -> list[str]:
        return self.values()


class RatingBlock(_BlockBase):
    """A rating (Appendix B, types II and III): number keys on scales within 0..9, the
    mouse slider or the arrow keys on wider ones such as -7..+7."""

    type: Literal["rating"]
    scale: Scale = Scale(low="not at all", high="very")

    @property
    def number_keys(self) -> bool:
        """True when every answer has its own number key (a scale within 0-9)."""
        return self.scale.min >= 0 and self.scale.max <= 9

    def values(self) -> list[str]:
        """Every possible answer, as the key (or slider value) that gives it."""
        return [str(k) for k in range(self.scale.min, self.scale.max + 1)]

    def keys(self) -> list[str]:
        """The keys that set an answer: number keys, or left/right arrows on wide scales."""
        return self.values() if self.number_keys else ["left", "right"]

    @property
    def midpoint(self) -> int:
        return self.scale.midpoint


Block = Annotated[Union[ChoiceBlock, RatingBlock, QuestionnaireBlock], Field(discriminator="type")]


def default_instructions(block, design: TrialDesign | None = None) -> str:
    """What to do in a block and which keys to use, for a block without instructions; with
    the block's trial design, what it changes for the participant (without one, a design
    with a deadline would be announced as "each repeats until you answer").

    Parameters
    ----------
    block : Block
        A stimulus block of the study (its ``type``, ``question``, ``choices``, ``scale``).
    design : TrialDesign, optional
        The block's trial design (:meth:`Study.design_of`); none: a trial as it always was.
    """
    question = block.question.replace("{class}", "...") if block.question else "a question"
    if block.type == "choice":
        how = (f"choose your answer with the number keys 1 to {len(block.choices)} "
               f"({', '.join(f'{k} {c}' for k, c in enumerate(block.choices, start=1))})")
    elif block.number_keys:
        how = (f"rate it from {block.scale.min} ({block.scale.low or 'lowest'}) to {block.scale.max} "
               f"({block.scale.high or 'highest'}) with the number keys or by clicking the scale")
    else:
        how = (f"rate it from {block.scale.min} ({block.scale.low or 'lowest'}) to {block.scale.max} "
               f"({block.scale.high or 'highest'}) with the Left and Right arrow keys or by clicking the scale; "
               f"the first arrow press starts in the middle, at {block.midpoint}")
    practice = (f" The first {block.practice} trial{'s are' if block.practice > 1 else ' is'} practice."
                if block.practice else "")
    design = design or TrialDesign()
    shown = (f"each is shown for {design.max_presentation_s:g} seconds at most" if design.max_presentation_s else
             "each repeats until you answer" if design.deadline_s is None else "each repeats while you answer")
    before = (" Before each one a small mark shows where it will appear: look at it." if design.fixation.duration_s
              else "")
    wait = (" The answer line appears after a moment: watch the animation until then." if design.min_view_s
            or design.min_view_loops else "")
    limit = ""
    if design.deadline_s is not None:
        limit = (f" Confirm your answer within {design.deadline_s:g} seconds of the animation's start; after that "
                 f"the next one comes" + (" and the one missed is shown again at the end of this part."
                                          if design.repeat_timed_out else "."))
    return (f"You will see short animations of a moving figure, one at a time; {shown}.{before} "
            f"Under each one you are asked: {question} For each animation, {how}. Then press Return to confirm."
            f"{wait}{limit} You can change your answer until you confirm it. There are no right or wrong answers: "
            f"give your first impression.{practice}")


def consent_form_file(value: str, info) -> str:
    """A study's ``consent_form``: ``example`` (the shipped form) or a Markdown file,
    relative paths read from the YAML's folder (the validation context's ``base``).

    Parameters
    ----------
    value : str
        The ``consent_form`` key's value.
    info : pydantic.ValidationInfo
        The validation's context; its ``base`` is the YAML's folder.

    Raises
    ------
    ValueError
        If the file does not exist (pydantic names the key).
    """
    if value == "example":
        return value
    base = Path((info.context or {}).get("base", "."))
    path = base / value
    if not path.is_file():
        raise ValueError(no_such("file", value, base))
    return str(path)


class Study(FileConfig):
    """A validated study definition (see the module docstring)."""

    study: Label
    version: Str = "1"
    seed: Annotated[int, Field(strict=True, ge=0)] = 0
    consent_form: Str = "example"
    consent_values: dict[Str, Str | Int | Float] = {}
    classes: list[Label] = []
    """The stimuli's classes (needed when a block shows stimuli)."""
    participants: list[Label] = []
    display: Display = Display()
    blocks: Annotated[list[Block], Field(min_length=1)]
    break_every: Annotated[int, Field(strict=True, ge=0, le=1000)] = 0
    """A break screen after every this many trials (0: no breaks)."""
    progress: Bool = True
    """Show "Trial 20 of 52" above each stimulus."""
    debriefing: Str = ""
    """Text shown after the last trial (what the study was about, whom to contact)."""
    debriefing_file: RelativeFile | None = None
    """A Markdown file with the debriefing (instead of ``debriefing``)."""
    texts: Texts = Field(Texts(), json_schema_extra={"default": {}})   # {}: every default (listed under Texts)
    """The session's other texts: title, headings, breaks, field labels (:class:`studies.texts.Texts`)."""
    counterbalance: Counterbalance | None = None
    """Block order and stimulus lists across participants, from the id's number (:mod:`studies.counterbalance`)."""
    design: TrialDesign = TrialDesign()
    """The trial design of every stimulus block (fixation, interval, minimum viewing time, deadline,
    maximum presentation, repeats; :mod:`studies.session.design`); a block's ``design`` changes it."""

    @field_validator("classes", "participants")
    @classmethod
    def _no_duplicates(cls, values, info):
        seen = set()
        what = {"classes": "class", "participants": "participant id"}[info.field_name]
        for k, v in enumerate(values):
            if v in seen:
                raise ValueError(f"[{k}]: duplicate {what} {v!r}")
            seen.add(v)
        return values

    @field_validator("consent_form")
    @classmethod
    def _form(cls, value, info):
        return consent_form_file(value, info)

    @model_validator(mode="after")
    def _consistent(self):
        try:
            merged(self.design, None)
        except ValueError as exc:
            raise ValueError(f"design.{exc}") from None
        names, items = set(), set()
        for k, block in enumerate(self.blocks):
            if block.name in names:
                raise ValueError(f"blocks[{k}].name: two blocks are named {block.name!r}; block names must differ")
            names.add(block.name)
            if block.type == "questionnaire":
                for item in block.expanded():
                    if item.id in items:
                        raise ValueError(f"blocks[{k}]: item id {item.id!r} is used twice; item ids must differ")
                    items.add(item.id)
                continue
            try:
                merged(self.design, block.design)
            except ValueError as exc:   # each is valid alone; together they are not
                raise ValueError(f"blocks[{k}].design.{exc} (the study's design and the block's together)") from None
            if not self.classes:
                raise ValueError(f"classes: is required when a block shows stimuli (blocks[{k}])")
            for s, stim in enumerate(block.stimuli):
                if stim.cls not in self.classes:
                    raise ValueError(f"blocks[{k}].stimuli[{s}].class: unknown class {stim.cls!r}; classes are: "
                                     f"{', '.join(self.classes)}")
        check_ask_if(self.blocks)
        return self

    @model_validator(mode="after")
    def _counterbalanced(self):
        check_counterbalance(self)
        return self

    # -- what the runner needs -----------------------------------------------------------
    @property
    def name(self) -> str:
        return self.study

    def block(self, name: str):
        """The block named ``name``.

        Parameters
        ----------
        name : str
            A block's ``name``.
        """
        return next(b for b in self.blocks if b.name == name)

    def design_of(self, block) -> TrialDesign:
        """The trial design of a stimulus ``block``: the study's ``design`` with the keys the
        block's ``design`` gives changed.

        Parameters
        ----------
        block : ChoiceBlock or RatingBlock
            A stimulus block of the study.
        """
        return merged(self.design, block.design)

    def trials(self, participant: str, session: int) -> list[Trial]:
        """The session's trials in their randomised order, the same every time for the
        same participant and session (so a resumed session continues the same order). A
        counterbalanced study's blocks come in the participant's order and its ``lists``
        blocks show the participant's list (:func:`studies.counterbalance.assign`).

        Parameters
        ----------
        participant : str
            The participant id (the order depends on it).
        session : int
            The session number, from 1.

        Returns
        -------
        list of StimulusTrial or ItemTrial
            One per trial (:mod:`studies.session.trials`), with its index, block, block
            index, stimulus or item, and whether it is practice.
        """
        import numpy as np

        key = int.from_bytes(hashlib.sha256(f"{participant}/{session}".encode()).digest()[:8], "little")
        rng = np.random.default_rng([self.seed, key])
        out, balance = [], assign(self, participant)   # None: every block as written, every stimulus
        for b, block in enumerate(balance.blocks(self) if balance else self.blocks):
            if block.type == "questionnaire":
                out += [ItemTrial(len(out) + k, block.name, b, item) for k, item in enumerate(block.ordered(rng))]
                continue
            stims = balance.stimuli(block) if balance else list(block.stimuli)
            if block.practice:
                picks = rng.choice(len(stims), block.practice, replace=block.practice > len(stims))
                for i in picks:
                    out.append(StimulusTrial(len(out), block.name, b, stims[int(i)], practice=True))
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
                out.append(StimulusTrial(len(out), block.name, b, s))
        return out

    def video_files(self) -> list[str]:
        """Every video a session may show: the stimuli and the questionnaire items' videos."""
        files = set()
        for block in self.blocks:
            if block.type != "questionnaire":
                files |= {str(s.file) for s in block.stimuli}
                continue
            for item in block.expanded():
                files |= {str(f) for f in (item.media, item.example and item.example.media)
                          if f and media_kind(f) == "video"}
        return sorted(files)

    def debriefing_text(self) -> str:
        if self.debriefing_file:
            from .session.screens import markdown_as_text

            return markdown_as_text(read_text(self.debriefing_file))
        return self.debriefing or DEBRIEFING


@fill_doc
def load_study(path) -> Study:
    """Read and validate a study YAML; every error names the file, line and key.

    Parameters
    ----------
    %(path_yaml)s
    """
    return Study.load(path, "study definition")


@fill_doc
def validate_study(data, *, base=".", source=Path("<study>")) -> Study:
    """Validate a parsed study mapping (relative paths from ``base``).

    Parameters
    ----------
    %(data_base_source)s
    """
    return Study.from_mapping(data, base=base, source=source)


@fill_doc
def check_participant_allowed(study: Study, pid: str) -> None:
    """Refuse a participant id that the study's ``participants`` list leaves out (any id when it has none).

    Parameters
    ----------
    study : Study
        The study definition.
    %(pid)s

    Raises
    ------
    ParameterError
        Naming the id and the study's list.
    """
    if study.participants and pid not in study.participants:
        raise ParameterError(f"participant {pid} is not in the study's participants list "
                             f"({', '.join(study.participants)})")
