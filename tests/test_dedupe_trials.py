"""Trials are typed (studies.session.trials): a study's session is stimulus trials and
item trials in order, and the one simulate loop (studies.simulation.trial_answers) goes
through them once, giving each type's per-trial answer."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from studies.config import validate_study
from studies.session.trials import ItemTrial, StimulusTrial, item_trials
from studies.simulation import choice_key, rating_key, trial_answers

from .study_fixture import STYLES, study_spec


@pytest.fixture()
def study(tmp_path):
    (tmp_path / "stim").mkdir()
    for s in STYLES:
        (tmp_path / "stim" / f"{s}.mp4").write_bytes(b"")
    spec = study_spec()
    spec["blocks"][1]["practice"] = 2
    spec["blocks"].append({"name": "post", "type": "questionnaire", "items": [
        {"id": "animation", "type": "yes_no", "question": "Have you animated?"},
        {"id": "comments", "type": "free_text", "question": "Anything else?"}]})
    return validate_study(spec, base=tmp_path)


def test_a_session_is_stimulus_trials_then_item_trials_in_order(study):
    trials = study.trials("P001", 1)
    assert [t.trial_index for t in trials] == list(range(len(trials)))
    stimulus, items = trials[:-2], trials[-2:]
    assert all(isinstance(t, StimulusTrial) for t in stimulus) and all(isinstance(t, ItemTrial) for t in items)
    assert [t.item.id for t in items] == ["animation", "comments"] and item_trials(trials) == items
    assert [t.block for t in items] == ["post", "post"] and {t.block_index for t in items} == {2}
    practice = [t for t in stimulus if t.practice]
    assert len(practice) == 2 and all(t.block == "ratings" for t in practice)
    assert not any(t.practice for t in items)
    assert trials == study.trials("P001", 1)          # the same order again on resume


def test_a_trial_cannot_be_changed(study):
    trial = study.trials("P001", 1)[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        trial.practice = True


def test_the_loop_answers_every_trial_in_order_and_drops_the_ones_left_out(study):
    calls = []

    def participant(model, study_, pid, session, rng, trials):
        calls.append((pid, len(trials)))
        seen = []

        def answer(trial):
            seen.append(trial.trial_index)
            assert seen == list(range(len(seen)))      # in the session's order
            if isinstance(trial, ItemTrial):
                return None                             # left to the shared typical answer
            block = study_.block(trial.block)
            return choice_key(block, trial.stimulus.cls) if block.type == "choice" else rating_key(block, 9.6)

        return answer

    keys = trial_answers(participant)(None, study, "P002", 1, np.random.default_rng(0))
    trials = study.trials("P002", 1)
    assert calls == [("P002", len(trials))]             # set up once per participant
    assert sorted(keys) == [t.trial_index for t in trials if isinstance(t, StimulusTrial)]
    for t in trials[:3]:                                 # validation: each walk's own class
        assert keys[t.trial_index] == str(STYLES.index(t.stimulus.cls) + 1)
    assert {keys[t.trial_index] for t in trials if t.block == "ratings"} == {"7"}   # 9.6 clipped to the scale
