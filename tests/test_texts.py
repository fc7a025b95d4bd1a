"""What a participant reads comes from the study YAML (``texts:``), with defaults that fit
any study's classes: no "emotion" for tired or energetic walks, the consent form's counts
by kind (animations, questions, typed answers) in the singular or plural, the study's
title shown, a label per participant field; and the configured texts are the ones the
session's screens lay out (real PsychoPy windows under Xvfb)."""
import os

import pytest
import yaml

from consent.forms import REQUIRED_SECTIONS
from consent.identity import IDENTIFYING_FIELDS
from motion_core.errors import ConfigError

from .study_fixture import CONSENT_VALUES, make_study, study_spec


def _spec(**changes):
    spec = study_spec()
    spec["consent_values"] = {**CONSENT_VALUES, "study": "How people walk"}
    spec.update(changes)
    return spec


def _load(folder, spec):
    from studies.config import load_study

    path = folder / "study.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return load_study(path)


def _built_study_yaml(tmp_path, classes, texts=None):
    """The study.yaml the additivity builder writes for ``classes`` (its stimulus files
    stand-ins: the runner's schema only needs them to exist)."""
    from studies.additivity.build import _write_session_study
    from studies.additivity.config import validate_additivity

    spec = {"study": "walks", "classes": {c: {"walker": {"style": c}} for c in classes},
            "neutral": classes[0], "consent_values": CONSENT_VALUES, **({"texts": texts} if texts else {})}
    study = validate_additivity(spec, base=tmp_path)
    (tmp_path / "stimuli").mkdir(parents=True)
    stimuli = [{"id": "neutral", "file": "stimuli/neutral.mp4", "class": classes[0], "condition": "neutral",
                "regions": "neutral"}]
    stimuli += [{"id": f"{c}_{k}", "file": f"stimuli/{c}_{k}.mp4", "class": c, "condition": k, "regions": k}
                for c in classes[1:] for k in ("full", "H")]
    for s in stimuli:
        (tmp_path / s["file"]).write_bytes(b"")
    _write_session_study(tmp_path / "study.yaml", study, stimuli)
    return yaml.safe_load((tmp_path / "study.yaml").read_text())


def test_defaults_for_tired_and_energetic_walks_never_say_emotion(tmp_path):
    from studies.config import default_instructions, validate_study
    from studies.texts import CHOICE_QUESTION, Texts

    built = _built_study_yaml(tmp_path / "a", ["neutral", "tired", "energetic"])
    validation = built["blocks"][0]
    assert validation["question"] == CHOICE_QUESTION and "texts" not in built
    study = validate_study(built, base=tmp_path / "a")
    shown = [default_instructions(b) for b in study.blocks] + [study.debriefing_text()]
    shown += [v for v in Texts().model_dump().values() if isinstance(v, str)]
    shown += list(Texts().fields.model_dump().values())
    assert not [t for t in shown if "emotion" in t.lower()]
    # an emotion study keeps the question it was published with
    emotions = _built_study_yaml(tmp_path / "b", ["neutral", "happy", "sad"])
    assert emotions["blocks"][0]["question"] == "Which emotion does this walk show?"
    # a label per field: "year" is the year of study, not "Your year (optional):"
    labels = Texts().fields
    assert set(labels.model_dump()) == {"gender", "age", *IDENTIFYING_FIELDS}
    assert labels.year == "Your year of study (optional):" and labels.email == "Your e-mail address (optional):"


def test_a_builders_texts_reach_the_built_study_and_unknown_blocks_are_refused(tmp_path):
    texts = {"title": "Walks", "fields": {"year": "Year of your degree (optional):"},
             "questions": {"validation": "Which word fits this walk?", "ratings": "How {class} does it look?"}}
    built = _built_study_yaml(tmp_path, ["neutral", "tired"], texts)
    assert [b["question"] for b in built["blocks"][:2]] == ["Which word fits this walk?", "How {class} does it look?"]
    assert built["texts"] == {"title": "Walks", "fields": {"year": "Year of your degree (optional):"}}
    from studies.additivity.config import validate_additivity
    from studies.style.config import validate_style_study

    spec = {"study": "walks", "classes": {"neutral": {"walker": {}}, "tired": {"walker": {}}},
            "texts": {"questions": {"validaton": "?"}}}
    with pytest.raises(ConfigError, match=r"texts.questions.validaton: no such block.*validation, ratings"):
        validate_additivity(spec, base=tmp_path)
    style = {"study": "s", "design": "translation", "neutral": {"walker": {}}, "styles": {"sad": {"walker": {}}},
             "texts": {"questions": {"recognition": "Which style?", "ratings": "?"}}}
    with pytest.raises(ConfigError, match=r"texts.questions.ratings: .*recognition$"):
        validate_style_study(style, base=tmp_path)
    with pytest.raises(ConfigError, match=r"texts.part_title: unknown field \{n\}; allowed: \{part\}, \{parts\}"):
        validate_additivity({**spec, "texts": {"part_title": "Part {n}"}}, base=tmp_path)


def test_consent_counts_each_kind_in_the_singular_or_plural_and_shows_the_title(tmp_path):
    from studies.session.runner import consent_text

    items = {"name": "background", "type": "questionnaire", "items": [
        {"id": "animation", "type": "choice", "question": "Experience in animation?", "choices": ["yes", "no"]},
        {"id": "years", "type": "number", "question": "How many years?", "min": 0, "max": 60,
         "ask_if": {"item": "animation", "answer": ["yes"]}},
        {"id": "comments", "type": "free_text", "question": "Any comments?"}]}
    (tmp_path / "stim").mkdir()
    for name in ("neutral", "happy", "sad"):      # stand-ins: the counts need no video read
        (tmp_path / "stim" / f"{name}.mp4").write_bytes(b"")
    spec = _spec()
    spec["blocks"].append(items)
    study = _load(tmp_path, spec)
    trials = study.trials("P001", 1)
    facts = {str(s.file): {"duration_s": 1.0} for b in study.blocks if b.type != "questionnaire" for s in b.stimuli}
    form, text = consent_text(study, trials, facts)
    assert text.startswith("# How people walk\n")
    assert ("you will watch 6 short animations and answer a question about each, answer up to 2 further questions "
            "and type 1 short answer.") in text
    assert form.values["n_animations"] == "6" and form.values["n_typed"] == "1" and form.values["n_stimuli"] == "9"
    # one animation, nothing else, and a title from texts when consent_values has none
    one = _spec(texts={"title": "A single walk"})
    del one["consent_values"]["study"]
    one["blocks"] = one["blocks"][:1]
    one["blocks"][0]["stimuli"] = one["blocks"][0]["stimuli"][:1]
    study = _load(tmp_path, one)
    _, text = consent_text(study, study.trials("P001", 1), facts)
    assert "you will watch 1 short animation and answer a question about each. The session" in text
    assert text.startswith("# A single walk\n") and "further" not in text
    custom = _spec(texts={"task_summary": "You will see {n_animations} walks in about {duration_minutes} minutes."})
    study = _load(tmp_path, custom)
    _, text = consent_text(study, study.trials("P001", 1), facts)
    assert "You will see 6 walks in about 5 minutes." in text
    # the title heads the first instructions screen only, unless show_title is false
    from studies.texts import part_heading

    assert [part_heading(study, k, first=k == 0) for k in (0, 1)] == ["How people walk\nPart 1 of 2", "Part 2 of 2"]
    hidden = _load(tmp_path, _spec(texts={"show_title": False}))
    assert part_heading(hidden, 0, first=True) == "Part 1 of 2"


# every section a form needs, in one paragraph after the title: two blocks to lay out
SHORT_FORM = ("---\ntitle: short\nresearchers: [{name: R}]\nethics: {board: B}\n---\n# {{study}}\n\n"
              "{{task_summary}}\n" + "".join(f"## {s}\n" for s in REQUIRED_SECTIONS))


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    """The fixture's videos, and a one-page consent form (the example's pages take
    seconds to lay out, and other tests lay them out: here only its title matters)."""
    if not os.environ.get("DISPLAY"):
        pytest.skip("no X display: install Xvfb (pytest-xvfb starts it) to run PsychoPy sessions")
    path = tmp_path_factory.mktemp("texts")
    make_study(path)
    (path / "short.md").write_text(SHORT_FORM)
    return path


OVERRIDES = {"title": "How people walk", "part_title": "Section {part}/{parts}", "break_title": "Pause",
             "break_text": "Take a breath.", "practice_end_title": "Warm-up over", "practice_end_text": "Now for real.",
             "debriefing_title": "Cheers", "end_title": "All done", "end_text": "Call the experimenter.",
             "fields": {"year": "Year of your degree (optional):", "gender": "Gender:"},
             "field_hint": "Return: next (empty: skipped)"}


def _texts_by_page(pages) -> dict:
    """Page name -> each such page's texts (its elements' ``text``, footer included)."""
    out = {}
    for page in pages:
        out.setdefault(page.name, []).append([stim.text for _, stim, _ in page.items if hasattr(stim, "text")])
    return out


def test_configured_texts_are_laid_out_and_a_long_one_stops_before_the_session(folder):
    from psychopy import visual

    from studies.session.layout import LayoutError
    from studies.session.runner import check_layouts, consent_text

    win = visual.Window((800, 600), units="pix", allowGUI=False, winType="pyglet")
    try:
        study = _load(folder, _spec(texts=OVERRIDES, consent_form="short.md"))
        facts = {str(s.file): {"duration_s": 1.0} for b in study.blocks for s in b.stimuli}
        _, text = consent_text(study, study.trials("P001", 1), facts)
        shown = _texts_by_page(check_layouts(win, study, (160, 120), text))
        assert "How people walk" in shown["consent"][0]
        assert "How people walk\nSection 1/2" in shown["instructions"][0] and "Section 2/2" in shown["instructions"][1]
        assert {"Pause", "Take a breath."} <= set(shown["break"][0])
        assert {"Warm-up over", "Now for real."} <= set(shown["practice_end"][0])
        assert {"All done", "Call the experimenter."} <= set(shown["end"][0]) and "Cheers" in shown["debriefing"][0]
        fields = [t for page in shown["fields"] for t in page]
        assert {"Gender:", "Year of your degree (optional):"} <= set(fields)
        assert any(t.endswith("Return: next (empty: skipped)") for t in fields)
        long = _spec(texts={"break_text": "Rest. " * 1000})
        long["blocks"] = long["blocks"][:1]      # one trial page to lay out besides
        with pytest.raises(LayoutError, match=r"the break screen does not fit"):
            check_layouts(win, _load(folder, long), (160, 120), text)
    finally:
        win.close()


@pytest.mark.slow   # a real session, in real time
def test_a_session_shows_the_configured_texts(folder, tmp_path, monkeypatch):
    from studies.autopilot import Autopilot
    from studies.session import run_session, screens

    monkeypatch.setenv("AFFECTLAB_KEY_FILE", str(tmp_path / "key"))
    messages, prompts = [], []
    real_message, real_type, real_choose = screens.message, screens.type_field, screens.choose_field

    def message(screen, name, title, text):
        messages.append((name, title, text))
        return real_message(screen, name, title, text)

    def type_field(screen, name, prompt, **kwargs):
        prompts.append((prompt, kwargs.get("hint")))
        return real_type(screen, name, prompt, **kwargs)

    def choose_field(screen, name, prompt, options):
        prompts.append((prompt, None))
        return real_choose(screen, name, prompt, options)

    monkeypatch.setattr(screens, "message", message)
    monkeypatch.setattr(screens, "type_field", type_field)
    monkeypatch.setattr(screens, "choose_field", choose_field)
    spec = _spec(texts=OVERRIDES, break_every=1, progress=False, consent_form="short.md")
    spec["blocks"] = spec["blocks"][:1]
    spec["blocks"][0].update(practice=1, stimuli=spec["blocks"][0]["stimuli"][:2])
    (folder / "session.yaml").write_text(yaml.safe_dump(spec, sort_keys=False))
    pilot = Autopilot({"consent": "agree", "fields": {"gender": "female", "age": "30"},
                       "responses": {"default": "random", "seed": 1}, "delay_s": 0.01})
    outcome = run_session(folder / "session.yaml", participant="new", data_dir=tmp_path / "data", autopilot=pilot)
    assert outcome.status == "completed" and outcome.trials_written == 3
    assert [m[:2] for m in messages] == [("instructions", "How people walk\nSection 1/1"),
                                         ("practice_end", "Warm-up over"), ("break", "Pause"),
                                         ("debriefing", "Cheers"), ("end", "All done")]
    assert ("practice_end", "Warm-up over", "Now for real.") in messages
    assert prompts[0] == ("Gender:", None)
    assert ("Year of your degree (optional):", "Return: next (empty: skipped)") in prompts
    assert ("Your e-mail address (optional):", "Return: next (empty: skipped)") in prompts


def test_default_instructions_say_what_the_trial_design_changes():
    from studies.config import ChoiceBlock, default_instructions
    from studies.session.design import TrialDesign

    # the instructions read only the block's question, choices and practice
    block = ChoiceBlock.model_construct(name="v", type="choice", question="Which?", choices=["a", "b"], practice=0)
    plain = default_instructions(block)
    assert "each repeats until you answer" in plain and "seconds" not in plain and "mark" not in plain
    timed = default_instructions(block, TrialDesign.model_validate(
        {"fixation": {"duration_s": 0.5}, "min_view_s": 1.0, "deadline_s": 6.5, "repeat_timed_out": True}))
    assert "until you answer" not in timed and "within 6.5 seconds" in timed and "shown again" in timed
    assert "small mark" in timed and "answer line appears after a moment" in timed
    assert "for 3 seconds at most" in default_instructions(block, TrialDesign(max_presentation_s=3.0))
