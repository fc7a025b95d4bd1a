"""Questionnaire items: the ``questionnaire`` block of a session study.

A block holds typed items, shown one per screen by the session runner and saved one row
per answer in the session file (Etemad 2014, appendix B, question types I-VI)::

    - name: background
      type: questionnaire
      order: fixed                       # or shuffle (a yes/no keeps its follow-up after it)
      instructions: "A few questions about you."
      items:
        - {id: style, type: choice, question: "What is the style of the walk?",     # I
           choices: [neutral, happy, sad], media: clips/walk.mp4}
        - {id: happy, type: rating, question: "How happy is it?",                   # II
           scale: {min: 1, max: 7, low: neutral, high: very happy}}
        - {id: happysad, type: rating, question: "Happy or sad?",                   # III
           scale: {min: 1, max: 13, low: happy, middle: neutral, high: sad}}
        - {id: animation, type: choice, question: "Do you have experience in animation?",  # IV
           choices: ["yes", "no"], sets_group: {"yes": experienced, "no": naive}}
        - {id: level, type: choice, question: "Your level of expertise?",
           choices: [professional, experienced, working knowledge, beginner],
           ask_if: {item: animation, answer: ["yes"]}}
        - {id: age, type: number, question: "Your age in years:", min: 16, max: 99}
        - {id: programme, type: text, question: "Your programme of study:", max_length: 60}
        - {id: display, type: agreement, question: "Proper display of bodily actions ..."}  # V
        - {id: useful, type: yes_no, question: "Can the findings help an animator?",     # VI
           follow_up: {question: "How helpful (5 is the highest)?", scale: {min: 1, max: 5}}}
        - {id: comments, type: free_text, question: "Any comments?", max_length: 500}

Every item may carry ``description`` and ``example`` (a text and/or an image or video),
shown on a screen of their own before the question, ``media`` (an MP4, GIF or image file
shown above the question, e.g. a lab's own facial animations), ``group`` (recorded as
``item_group``: e.g. the component of a paradigm element) and ``ask_if`` (asked only
after given answers to an earlier item). A choice item's ``sets_group`` maps answers to
the participant's group, recorded in the ``group`` column of that row and every later
one. Typed answers (``text``, ``free_text``) go to the ``text_answer`` column, never to
``response``, and reports leave them out unless asked.
"""
from __future__ import annotations

from pathlib import Path
from typing import Annotated, ClassVar, Literal, Union

from pydantic import AfterValidator, Field, model_validator

from motion_core.errors import ParameterError
from motion_core.infrastructure.schema import Bool, ConfigModel, Float, Int, Label, RelativeFile, Str
from motion_core.infrastructure.docs import fill_doc

__all__ = ["AgreementItem", "ChoiceItem", "FreeTextItem", "Item", "ItemScale", "ItemState", "NumberItem",
           "QuestionnaireBlock", "RatingItem", "TextItem", "YesNoItem", "item_descriptions", "item_row", "media_kind",
           "typical_answer"]

def _worded(pattern: str, allowed: str) -> tuple:
    """Up to 64 characters matching ``pattern`` (also in the JSON schema), with an error
    that says in words what is allowed rather than the pattern."""
    import re

    compiled = re.compile(pattern)

    def check(text: str) -> str:
        if not compiled.fullmatch(text):
            raise ValueError(f"must be {allowed}")
        return text
    return Field(strict=True, min_length=1, max_length=64, json_schema_extra={"pattern": f"^{pattern}$"}), \
        AfterValidator(check)


_ID = _worded(r"[A-Za-z0-9_.+-]+", "1 to 64 letters, digits, '_', '.', '+' or '-' (no spaces)")
_GROUP = _worded(r"[A-Za-z0-9][A-Za-z0-9 _.+-]*", "1 to 64 letters, digits, spaces, '_', '.', '+' or '-', starting "
                                                  "with a letter or a digit")
ItemId = Annotated[str, _ID[0], _ID[1]]
GroupName = Annotated[str, _GROUP[0], _GROUP[1]]

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp")
VIDEO_SUFFIXES = (".mp4", ".gif", ".mov", ".m4v", ".webm")


def media_kind(path) -> str:
    """``"image"`` or ``"video"`` (GIFs play as videos) from a file's suffix.

    Parameters
    ----------
    path : str or Path
        A media file of an item or example; its suffix decides.
    """
    suffix = Path(path).suffix.lower()
    if suffix in IMAGE_SUFFIXES:
        return "image"
    if suffix in VIDEO_SUFFIXES:
        return "video"
    raise ParameterError(f"{path}: not a media file; use a video ({', '.join(VIDEO_SUFFIXES)}) or an image "
                         f"({', '.join(IMAGE_SUFFIXES)})")


def _media_suffix(path: str) -> str:
    try:
        media_kind(path)
    except ParameterError as exc:
        raise ValueError(str(exc).split(": ", 1)[1]) from None
    return path


MediaFile = Annotated[RelativeFile, AfterValidator(_media_suffix)]
"""An MP4, GIF or image file, relative to the YAML's folder."""


def _choice_label(label: str) -> str:
    if label == "n/a":
        raise ValueError("'n/a' cannot be a choice: it is the missing-value marker of the BIDS session files, so "
                         "an answer 'n/a' would read as no answer; name it otherwise (e.g. 'not applicable')")
    if not label.strip():
        raise ValueError("a choice needs a label (letters, digits or other characters, not only spaces)")
    if any(c in label for c in "\t\n\r"):
        raise ValueError("a choice cannot hold a tab or a line break (the session files are tab-separated)")
    return label


ChoiceLabel = Annotated[Str, AfterValidator(_choice_label)]
"""A choice as shown and recorded: any text but ``n/a`` (BIDS's missing value), an empty
label, a tab or a line break."""


class ItemScale(ConfigModel):
    """A rating scale of whole numbers with labelled ends and, for a bipolar scale
    (appendix B, type III), a labelled middle. Number keys answer scales within 0..9,
    and 1..10 (the 0 key is 10); wider scales use the arrow keys or the mouse."""

    min: Annotated[int, Field(strict=True, ge=-100, le=100)] = 1
    max: Annotated[int, Field(strict=True, ge=-100, le=100)] = 7
    low: Str = ""
    middle: Str = ""
    high: Str = ""

    @model_validator(mode="after")
    def _ordered(self):
        if self.min >= self.max:
            raise ValueError(f"min must be below max; got min {self.min}, max {self.max}")
        if self.max - self.min > 100:
            raise ValueError(f"a scale has at most 101 points; got {self.min}..{self.max}")
        return self

    def values(self) -> list[int]:
        return list(range(self.min, self.max + 1))

    def key_of(self) -> dict:
        """Value -> number key; empty when the scale is answered with arrows or mouse."""
        if self.min >= 0 and self.max <= 9:
            return {v: str(v) for v in self.values()}
        if self.min >= 1 and self.max == 10:
            return {v: str(v % 10) for v in self.values()}
        return {}

    @property
    def midpoint(self) -> int:
        return (self.min + self.max) // 2

    def anchors(self) -> str:
        """The labelled points in words, e.g. ``1 = happy   7 = neutral   13 = sad``."""
        parts = [(self.min, self.low), (self.midpoint, self.middle), (self.max, self.high)]
        return "     ".join(f"{v} = {text}" for v, text in parts if text) or f"{self.min} to {self.max}"


class Example(ConfigModel):
    """An example shown with the description before the question: a text, an image or a
    video (or a text and a file)."""

    text: Str = ""
    media: MediaFile | None = None

    @model_validator(mode="after")
    def _something(self):
        if not self.text and not self.media:
            raise ValueError("an example needs a text, a media file or both")
        return self


class AskIf(ConfigModel):
    """Ask this item only when an earlier item was answered with one of ``answer``."""

    item: ItemId
    answer: Annotated[list[Str | Int], Field(min_length=1)]


class _Item(ConfigModel):
    id: ItemId
    """Unique in the study; recorded as ``item_id``."""
    question: Str
    """The question (for an agreement item: the statement)."""
    group: GroupName | None = None
    """Recorded as ``item_group`` (e.g. the component of an element); analyses average items by it."""
    description: Str = ""
    """Shown on a screen before the question (with the example)."""
    example: Example | None = None
    media: MediaFile | None = None
    """An MP4, GIF or image shown above the question; videos loop until the answer."""
    media_id: ItemId | None = None
    """Recorded as ``stimulus_id`` (default: the media file's name without its suffix)."""
    ask_if: AskIf | None = None

    typed: ClassVar[bool] = False          # answered by typing (text_answer) rather than choosing

    @property
    def stimulus_id(self) -> str:
        if self.media_id:
            return self.media_id
        return Path(self.media).stem if self.media else "n/a"

    @property
    def question_type(self) -> str:
        """The ``question_type`` recorded (``item_`` and the type: never a stimulus block's)."""
        return f"item_{self.type}"

    def response(self, value):
        """The recorded response for an answer ``value``; ParameterError if impossible.

        Parameters
        ----------
        value : object
            The answer as given (a choice's label, a key, typed text).
        """
        raise NotImplementedError


class ChoiceItem(_Item):
    """Forced choice (appendix B type I; type IV background choices): number keys 1..n or a click."""

    type: Literal["choice"]
    choices: Annotated[list[ChoiceLabel], Field(min_length=2, max_length=9)]
    sets_group: dict[Str, Label] | None = None
    """Answer -> the participant's group (e.g. ``{"yes": experienced, "no": naive}``)."""

    @model_validator(mode="after")
    def _consistent(self):
        if len(set(self.choices)) != len(self.choices):
            raise ValueError("choices must be distinct")
        for answer in self.sets_group or {}:
            if answer not in self.choices:
                raise ValueError(f"sets_group: {answer!r} is not one of the choices ({', '.join(self.choices)})")
        return self

    def response(self, value):
        """The chosen label; ParameterError naming the choices for any other.

        Parameters
        ----------
        value : object
            The answer as given, compared as text with :attr:`choices`.
        """
        if str(value) not in self.choices:
            raise ParameterError(f"item {self.id}: answer must be one of {', '.join(self.choices)}; got {value!r}")
        return str(value)


class FollowUp(ConfigModel):
    """The rating a yes/no item asks after "yes" (recorded as item ``<id>.follow_up``)."""

    question: Str
    scale: ItemScale = ItemScale(min=1, max=5, low="not helpful", high="very helpful")


class YesNoItem(ChoiceItem):
    """Yes or no (appendix B type VI), optionally followed by a rating asked after "yes"."""

    type: Literal["yes_no"]
    choices: Annotated[list[ChoiceLabel], Field(min_length=2, max_length=2)] = ["yes", "no"]
    follow_up: FollowUp | None = None


class RatingItem(_Item):
    """A rating (appendix B type II unipolar, type III bipolar with a labelled middle)."""

    type: Literal["rating"]
    scale: ItemScale = ItemScale(min=1, max=7, low="not at all", high="very")

    def response(self, value):
        """The rating as an int; ParameterError unless ``value`` is a whole number on the
        item's scale.

        Parameters
        ----------
        value : object
            The answer as given (a key's digit, a slider's value).
        """
        try:
            number = int(value)
        except (TypeError, ValueError):
            number = None
        if number is None or str(number) != str(value).strip() or not self.scale.min <= number <= self.scale.max:
            raise ParameterError(f"item {self.id}: answer must be a whole number from {self.scale.min} to "
                                 f"{self.scale.max}; got {value!r}")
        return number


class AgreementItem(RatingItem):
    """Agreement with a statement on 1-7 (appendix B type V)."""

    type: Literal["agreement"]
    scale: ItemScale = ItemScale(min=1, max=7, low="strongly disagree", high="strongly agree")


class NumberItem(_Item):
    """A typed number (appendix B type IV, e.g. age or years of experience)."""

    type: Literal["number"]
    min: Float = 0
    max: Float = 1000
    integer: Bool = True

    def response(self, value):
        """The typed number (an int when :attr:`integer`); ParameterError, in the words the
        participant sees, unless it lies within ``min`` and ``max``.

        Parameters
        ----------
        value : object
            The typed text; a decimal comma is read as a point.
        """
        text = str(value).strip().replace(",", ".")
        try:
            number = float(text)
        except ValueError:
            number = None
        if number is None or (self.integer and not text.lstrip("+-").isdigit()):
            raise ParameterError(f"please type a {'whole ' if self.integer else ''}number")
        if not self.min <= number <= self.max:
            raise ParameterError(f"please type a number from {self.min:g} to {self.max:g}")
        return int(number) if self.integer else number


class TextItem(_Item):
    """Short typed text, any letters (appendix B type IV, e.g. programme of study)."""

    type: Literal["text"]
    max_length: Annotated[int, Field(strict=True, ge=1, le=200)] = 60
    required: Bool = True
    typed: ClassVar[bool] = True

    def response(self, value):
        """The typed text with its whitespace collapsed; ParameterError when empty and
        required, or longer than :attr:`max_length`.

        Parameters
        ----------
        value : object
            The typed text.
        """
        text = " ".join(str(value).split())
        if self.required and not text:
            raise ParameterError("please type an answer")
        if len(text) > self.max_length:
            raise ParameterError(f"at most {self.max_length} characters")
        return text


class FreeTextItem(TextItem):
    """Free comments, any letters, up to ``max_length`` characters (may stay empty)."""

    type: Literal["free_text"]
    max_length: Annotated[int, Field(strict=True, ge=1, le=2000)] = 500
    required: Bool = False


Item = Annotated[Union[ChoiceItem, YesNoItem, RatingItem, AgreementItem, NumberItem, TextItem, FreeTextItem],
                 Field(discriminator="type")]


def follow_up_item(item: YesNoItem) -> RatingItem:
    """The rating a yes/no item asks after its first choice ("yes").

    Parameters
    ----------
    item : YesNoItem
        A yes/no item with a ``follow_up``.
    """
    return RatingItem(id=f"{item.id}.follow_up", type="rating", question=item.follow_up.question,
                      scale=item.follow_up.scale, group=item.group,
                      ask_if=AskIf(item=item.id, answer=[item.choices[0]]))


class QuestionnaireBlock(ConfigModel):
    """A block of questionnaire items, one per screen (see the module docstring)."""

    name: Label
    """The block's name (letters and digits): recorded with every answer."""
    type: Literal["questionnaire"]
    items: Annotated[list[Item], Field(min_length=1, max_length=500)]
    order: Literal["fixed", "shuffle"] = "fixed"
    """Item order: as listed, or shuffled per participant (a yes/no keeps its follow-up after it)."""
    instructions: Str = ""
    """Text shown before the block (default: how to answer)."""
    instructions_file: RelativeFile | None = None
    """A Markdown file with the block's instructions (instead of ``instructions``)."""

    @model_validator(mode="after")
    def _consistent(self):
        seen = {}
        for k, item in enumerate(self.expanded()):
            if item.id in seen:
                raise ValueError(f"items[{k}].id: two items are called {item.id!r}")
            seen[item.id] = item
            if item.ask_if and item.ask_if.item in seen and self.order == "shuffle" \
                    and not item.id.endswith(".follow_up"):
                raise ValueError(f"items[{k}].ask_if: in a shuffled block an item can only depend on an earlier "
                                 f"block's item (or be a yes/no follow-up)")
        return self

    @property
    def stimuli(self) -> tuple:
        """No stimulus trials (an item's media belong to the item), so code that walks every
        block's stimuli passes over a questionnaire."""
        return ()

    def expanded(self) -> list:
        """The items as asked: each yes/no follow-up right after its yes/no."""
        out = []
        for item in self.items:
            out.append(item)
            if isinstance(item, YesNoItem) and item.follow_up:
                out.append(follow_up_item(item))
        return out

    @fill_doc
    def ordered(self, rng) -> list:
        """The items in this participant's order (``rng`` shuffles when ``order: shuffle``).

        Parameters
        ----------
        %(rng)s
        """
        units = []
        for item in self.expanded():
            if item.id.endswith(".follow_up") and units:
                units[-1].append(item)
            else:
                units.append([item])
        if self.order == "shuffle":
            units = [units[i] for i in rng.permutation(len(units))]
        return [item for unit in units for item in unit]

    def instruction_text(self) -> str:
        if self.instructions_file:
            from ..session.screens import markdown_as_text

            return markdown_as_text(Path(self.instructions_file).read_text(encoding="utf-8"))
        return self.instructions or (
            "Please answer the following questions, one at a time. Choose an answer with its number key or the "
            "mouse, or type it where you are asked to, and press Return to confirm it. You can change an answer "
            "until you confirm it. There are no right or wrong answers.")


def check_ask_if(blocks) -> None:
    """Every ``ask_if`` names an earlier item and answers it can have (ValueError naming
    the key, e.g. ``blocks[1].items[2].ask_if``).

    Parameters
    ----------
    blocks : sequence of block models
        The study's blocks; only :class:`QuestionnaireBlock` ones have items.
    """
    earlier = {}
    for b, block in enumerate(blocks):
        if getattr(block, "type", None) != "questionnaire":
            continue
        for k, item in enumerate(block.items):
            cond, where = item.ask_if, f"blocks[{b}].items[{k}].ask_if"
            if cond is not None:
                parent = earlier.get(cond.item)
                if parent is None:
                    raise ValueError(f"{where}: names no earlier item: {cond.item!r}")
                for answer in cond.answer:
                    try:
                        parent.response(answer)
                    except ParameterError as exc:
                        raise ValueError(f"{where}: {cond.item} cannot be answered {answer!r} ({exc})") from None
            earlier.update({i.id: i for i in block.expanded() if i.id in (item.id, f"{item.id}.follow_up")})


class ItemState:
    """What a session has answered so far: each item's response (for ``ask_if``) and the
    participant's group (set by a ``sets_group`` choice)."""

    def __init__(self):
        self.answers: dict = {}
        self.group: str | None = None

    @classmethod
    def from_rows(cls, rows) -> "ItemState":
        """The state after the rows already in a session file (a resumed session).

        Parameters
        ----------
        rows : iterable of dict
            The session file's rows, each with ``item_id``, ``response`` and ``group``
            (``n/a`` where none).
        """
        state = cls()
        for row in rows:
            if row.get("item_id", "n/a") != "n/a":
                state.answers[row["item_id"]] = row["response"]
            if row.get("group", "n/a") != "n/a":
                state.group = row["group"]
        return state

    def asked(self, item) -> bool:
        """False when the item's ``ask_if`` is not met (it is skipped, no row).

        Parameters
        ----------
        item : _Item
            An item; it is asked when it has no ``ask_if`` or the earlier answer is one it
            names.
        """
        cond = item.ask_if
        return cond is None or self.answers.get(cond.item) in {str(a) for a in cond.answer}

    def record(self, item, response) -> None:
        """Keep the answer ``response`` to ``item`` (an ``ask_if`` of a later item reads it)
        and the group a ``sets_group`` choice sets.

        Parameters
        ----------
        item : _Item
            The item answered.
        response : object
            Its recorded response (:meth:`_Item.response`).
        """
        self.answers[item.id] = str(response)
        if isinstance(item, ChoiceItem) and item.sets_group and str(response) in item.sets_group:
            self.group = item.sets_group[str(response)]


def item_descriptions(blocks) -> dict:
    """Item id -> its block, type, question, group, (ratings) scale and (choices) choices
    in the defined order, for the session file's header, so an analysis can label items
    in words and code choices as the study defines them.

    Parameters
    ----------
    blocks : sequence of block models
        The study's blocks; only :class:`QuestionnaireBlock` ones have items.
    """
    out = {}
    for block in blocks:
        if block.type != "questionnaire":
            continue
        for item in block.expanded():
            out[item.id] = {"block": block.name, "type": item.type, "question": item.question,
                            "group": item.group, **({"scale": item.scale.model_dump()} if hasattr(item, "scale")
                                                    else {}),
                            **({"choices": list(item.choices)} if isinstance(item, ChoiceItem) else {}),
                            **({"sets_group": dict(item.sets_group)} if getattr(item, "sets_group", None) else {})}
    return out


def choice_blocks(blocks) -> dict:
    """Choice block name -> its choices in the defined order, for the session file's
    header, so an export codes the answers (e.g. an additivity study's validation) as the
    study defines them, whoever took part.

    Parameters
    ----------
    blocks : sequence of block models
        The study's blocks; only choice blocks are listed.
    """
    return {block.name: list(block.choices) for block in blocks if block.type == "choice"}


@fill_doc
def typical_answer(item, rng):
    """A plausible answer to ``item`` drawn with ``rng``, for simulated respondents whose
    model says nothing about it: a random choice or scale point, a number within the
    limits, a short text, an empty comment.

    Parameters
    ----------
    item : _Item
        The item.
    %(rng)s
    """
    if isinstance(item, ChoiceItem):
        return str(rng.choice(item.choices))
    if isinstance(item, RatingItem):
        return int(rng.integers(item.scale.min, item.scale.max + 1))
    if isinstance(item, NumberItem):
        low, high = item.min, min(item.max, item.min + 50)
        return int(rng.integers(int(low), int(high) + 1)) if item.integer else round(float(rng.uniform(low, high)), 1)
    if isinstance(item, FreeTextItem):
        return ""
    return "simulated"


def item_row(trial, value, state: ItemState) -> dict:
    """The session-file fields of the answer to an item trial
    (:class:`~studies.session.trials.ItemTrial`; the runner and the simulation add the
    timing), after recording it in ``state``. ``value`` is the answer as given: a
    choice's label, a rating, a number or the typed text.

    Parameters
    ----------
    trial : ItemTrial
        The item trial answered.
    value : object
        The answer as given.
    state : ItemState
        The session's answers so far; the answer is recorded in it.
    """
    item = trial.item
    response = item.response(value)
    state.record(item, response)
    return {"block": trial.block, "trial_index": trial.trial_index, "practice": False,
            "stimulus_id": item.stimulus_id, "class": "n/a", "condition": "n/a", "regions": "n/a",
            "question_type": item.question_type, "response": "n/a" if item.typed else response,
            "item_id": item.id, "item_group": item.group or "n/a", "group": state.group or "n/a",
            "text_answer": response if item.typed else "n/a"}

