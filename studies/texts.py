"""What a participant reads besides the questions and the consent form: a study's
``texts:`` section, with defaults that fit any study, and the counts its consent form is
filled with.

A study YAML (and a builder's YAML, whose ``texts:`` is written into the built
``study.yaml``)::

    texts:
      title: "How people walk"           # default: consent_values.study
      part_title: "Part {part} of {parts}"
      break_title: "A short break"
      break_text: "Rest your eyes for a moment. Press Space when you are ready to go on."
      fields: {year: "Your year of study (optional):"}   # one label per participant field
      task_summary: "You will watch {n_animations} walks."   # the consent form's {{task_summary}}

Every key has a default; none says "emotion" (a builder asks "Which emotion does this walk
show?" only when every class is a known emotion, :func:`choice_question`).
"""
from __future__ import annotations

import string

from pydantic import field_validator

from motion_core.infrastructure.schema import Bool, ConfigModel, Label, Str

__all__ = ["BuildTexts", "CHOICE_QUESTION", "DEBRIEFING", "EMOTIONS", "FieldLabels", "Texts", "choice_question", "consent_counts",
           "part_heading", "plural", "study_title", "task_summary"]

CHOICE_QUESTION = "Which of these best describes this walk?"
EMOTIONS = frozenset({"neutral", "happy", "sad", "angry", "afraid", "fearful", "surprised", "disgusted", "content",
                      "proud", "ashamed", "joyful", "anxious", "calm"})
"""Classes taken for emotions (with ``neutral``, their absence): only a study whose every
class is one of them is asked which *emotion* a walk shows."""
DEBRIEFING = ("Thank you for taking part. The study looks at how people perceive the way others move. If you have "
              "questions, please ask the researcher now or write to the contact on your consent form.")
SUMMARY_FIELDS = ("n_animations", "n_questions", "n_typed", "duration_minutes")


def choice_question(classes) -> str:
    """The default question of a builder's choice block: "Which emotion does this walk
    show?" when every class is in :data:`EMOTIONS`, else :data:`CHOICE_QUESTION`.

    Parameters
    ----------
    classes : sequence of str
        The choices (class names) the block offers.
    """
    if classes and all(str(c).lower() in EMOTIONS for c in classes):
        return "Which emotion does this walk show?"
    return CHOICE_QUESTION


def _fields_only(text: str, allowed) -> str:
    """``text`` when its ``{fields}`` are all in ``allowed``; else a ValueError naming them
    (pydantic adds the key)."""
    try:
        used = {f for _, f, _, _ in string.Formatter().parse(text) if f is not None}
    except ValueError as exc:
        raise ValueError(f"{exc} (write {{{{ and }}}} for a literal brace)") from None
    unknown = sorted(used - set(allowed))
    if unknown:
        raise ValueError(f"unknown field {{{unknown[0]}}}; allowed: "
                         f"{', '.join('{' + a + '}' for a in allowed)}")
    return text


class FieldLabels(ConfigModel):
    """The participant fields' labels, one per field (gender and age are required; the
    others, kept encrypted in the identity store, may be left empty)."""

    gender: Str = "Your gender:"
    age: Str = "Your age in years (required):"
    name: Str = "Your name (optional):"
    phone: Str = "Your phone number (optional):"
    email: Str = "Your e-mail address (optional):"
    programme: Str = "Your programme of study (optional):"
    year: Str = "Your year of study (optional):"
    nationality: Str = "Your nationality (optional):"


class Texts(ConfigModel):
    """The texts of the session's screens other than questions and the consent form.
    ``title`` (default: ``consent_values.study``) heads the first instructions screen
    (``show_title: false`` leaves it out) and fills the consent form's ``{{study}}`` when
    ``consent_values`` has none; ``part_title`` heads each block's instructions
    (``{part}``, ``{parts}``); ``break_*``, ``practice_end_*``, ``debriefing_title`` and
    ``end_*`` are those screens' heading and text (the debriefing's text is the study's
    ``debriefing``); ``fields`` labels the participant fields and ``field_hint`` ends the
    optional fields' footer; ``task_summary`` replaces the consent form's
    ``{{task_summary}}`` sentence (``{n_animations}``, ``{n_questions}``, ``{n_typed}``,
    ``{duration_minutes}``)."""

    title: Str = ""
    show_title: Bool = True
    part_title: Str = "Part {part} of {parts}"
    break_title: Str = "A short break"
    break_text: Str = "Rest your eyes for a moment. Press Space when you are ready to go on."
    practice_end_title: Str = "Practice done"
    practice_end_text: Str = "The practice is over; the study proper starts now. Press Space to begin."
    debriefing_title: Str = "Thank you"
    end_title: Str = "The session is complete"
    end_text: Str = "Please tell the researcher that you have finished."
    fields: FieldLabels = FieldLabels()
    field_hint: Str = "Return: confirm (leave it empty to skip)"
    task_summary: Str = ""

    @field_validator("part_title")
    @classmethod
    def _part_fields(cls, text):
        return _fields_only(text, ("part", "parts"))

    @field_validator("task_summary")
    @classmethod
    def _summary_fields(cls, text):
        return _fields_only(text, SUMMARY_FIELDS)


class BuildTexts(Texts):
    """A builder's ``texts:``: the session's (:class:`Texts`, written into the built
    ``study.yaml``) and ``questions``, the question of a block the builder writes, by the
    block's name (additivity: ``validation``, ``ratings``; style synthesis:
    ``validation``, ``ratings``, ``inversion``; style translation: ``recognition``;
    ``{class}`` is replaced by the stimulus's class). The recognition study asks its
    ``question``, a questionnaire study each case's or item's own."""

    questions: dict[Label, Str] = {}

    def session_texts(self) -> dict:
        """The keys to write into the built ``study.yaml``'s ``texts:`` (those not at their defaults)."""
        return self.model_dump(exclude_defaults=True, exclude={"questions"})

    def question(self, block: str, default: str) -> str:
        """The question of the built block ``block``: the configured one or ``default``.

        Parameters
        ----------
        block : str
            The block's name.
        default : str
            The builder's question.
        """
        return self.questions.get(block, default)


def study_title(study) -> str:
    """The title shown: ``texts.title``, else ``consent_values.study``, else none.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    """
    return study.texts.title or str(study.consent_values.get("study", ""))


def part_heading(study, block_index: int, *, first: bool = False) -> str:
    """A block's instructions heading (``texts.part_title``), under the study's title on
    the session's first screen (``first``) unless ``texts.show_title`` is false.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    block_index : int
        The block's place in the study, from 0.
    first : bool, default False
        The first instructions screen of the session.
    """
    part = study.texts.part_title.format(part=block_index + 1, parts=len(study.blocks))
    title = study_title(study) if first and study.texts.show_title else ""
    return "\n".join(t for t in (title, part) if t)


def plural(n: int, singular: str, plural_form: str | None = None) -> str:
    """``"1 short animation"``, ``"52 short animations"``.

    Parameters
    ----------
    n : int
        How many.
    singular : str
        The word (or words) for one.
    plural_form : str, optional
        The word for several; ``singular + "s"`` by default.
    """
    return f"{n} {singular if n == 1 else plural_form or singular + 's'}"


def consent_counts(trials) -> dict:
    """What a session asks, by kind: ``n_animations`` (stimulus trials, practice
    included), ``n_questions`` (questionnaire items answered by choosing, rating or a
    number), ``n_typed`` (items answered by typing text), ``n_stimuli`` (all trials, as
    earlier forms count them) and ``conditional``, the kinds (``"questions"``, ``"typed"``)
    with items asked only after certain answers (so their count is at most).

    Parameters
    ----------
    trials : list
        The session's trials (:mod:`studies.session.trials`).
    """
    from .session.trials import ItemTrial

    items = [t.item for t in trials if isinstance(t, ItemTrial)]
    typed = [i for i in items if i.typed]
    conditional = {kind for i in items if i.ask_if for kind in (("typed",) if i.typed else ("questions",))}
    return {"n_animations": len(trials) - len(items), "n_questions": len(items) - len(typed), "n_typed": len(typed),
            "n_stimuli": len(trials), "conditional": conditional}


def task_summary(texts: Texts, counts: dict, minutes: int) -> str:
    """The consent form's ``{{task_summary}}``: ``texts.task_summary`` filled, or a
    sentence naming each kind the session has, singular or plural ("On a computer screen,
    you will watch 52 short animations and answer a question about each, answer 2 further
    questions and type 1 short answer.").

    Parameters
    ----------
    texts : Texts
        The study's texts.
    counts : dict
        :func:`consent_counts`.
    minutes : int
        The session's estimated length.
    """
    if texts.task_summary:
        return texts.task_summary.format(duration_minutes=minutes, **{k: counts[k] for k in SUMMARY_FIELDS[:3]})
    a, q, t = counts["n_animations"], counts["n_questions"], counts["n_typed"]
    up_to = {kind: "up to " if kind in counts["conditional"] else "" for kind in ("questions", "typed")}
    acts = []
    if a:
        acts.append(f"watch {plural(a, 'short animation')} and answer a question about each")
    if q:
        acts.append(f"answer {up_to['questions']}{plural(q, 'further question' if a else 'question')}")
    if t:
        acts.append(f"type {up_to['typed']}{plural(t, 'short answer')}")
    if not acts:
        return "On a computer screen, you will read a few screens of text."
    listed = acts[0] if len(acts) == 1 else ", ".join(acts[:-1]) + " and " + acts[-1]
    return f"On a computer screen, you will {listed}."
