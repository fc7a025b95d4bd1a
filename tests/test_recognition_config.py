"""The recognition data set's YAML: shipped examples and errors that name the key."""
from pathlib import Path

import pytest

from studies.recognition import load_cycle_set
from studies.recognition.config import (RecognitionConfigError, load_recognition_config,
                                        validate_recognition_config)
from tests.conftest import requires_bandai

EXAMPLES = Path(__file__).resolve().parents[1] / "studies" / "recognition" / "examples"
WALKER = {"walker": {"style": "neutral", "actors": 2, "trials": 1, "cycles": 3, "fps": 30}}


def test_synthetic_example_loads_cycles_with_takes():
    config = load_recognition_config(EXAMPLES / "synthetic.yaml")
    assert [s.name for s in config.sources] == ["neutral", "happy", "sad", "energetic", "tired"]
    assert config.network("classifier") == {"goal": 0.0, "spread": "median", "max_neurons": 10, "selection": "newrb"}
    assert config.figure_settings()["subspace"] == ("energetic", "tired")
    cycles = load_cycle_set(config)
    assert cycles.counts()["happy"] == {"cycles": 12, "takes": 6}


@requires_bandai
@pytest.mark.parametrize("name, classes", [
    ("bandai.yaml", ["neutral", "active", "elderly", "exhausted", "feminine", "masculine", "youthful"]),
    ("bandai_affect.yaml", ["neutral", "happy", "sad"])])
def test_bandai_examples_parse(name, classes):
    config = load_recognition_config(EXAMPLES / name)
    assert [s.name for s in config.sources] == classes
    assert all(f.is_file() for s in config.sources for f in s.files)


@pytest.mark.parametrize("change, message", [
    ({"colour": 1}, "unknown key 'colour'"),
    ({"styles": {}}, "styles: needs at least 1 item; got 0"),
    ({"styles": {"neutral": WALKER}}, "'neutral' is the neutral class"),
    ({"cycles_per_class": 1}, "cycles_per_class: Input should be greater than or equal to 2; got 1"),
    ({"classifier": {"spread": -2}}, "classifier.spread: Input should be greater than 0; got -2"),
    ({"translator": {"selection": "greedy"}}, "translator.selection: must be one of 'newrb' or 'residual'; got"),
    ({"translator": {"neurons": 5}}, "translator: unknown key 'neurons'"),
    ({"figures": {"subspace": ["happy", "angry"]}}, "figures.subspace: must name two classes"),
    ({"name": "my data"}, "name: must be 1 to 32 letters and digits"),
])
def test_errors_name_the_key(change, message):
    data = {"neutral": WALKER, "styles": {"happy": {"walker": {"style": "happy"}}}, **change}
    with pytest.raises(RecognitionConfigError, match=message):
        validate_recognition_config(data)


def test_file_errors_start_with_the_file_name(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text("neutral: {folder: nowhere}\nstyles: {sad: {walker: {}}}\n")
    with pytest.raises(RecognitionConfigError, match=r"^mine.yaml line 1: neutral.folder: no such folder"):
        load_recognition_config(path)
