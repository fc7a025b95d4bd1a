"""``affectlab recognition evaluate|train|predict|translate`` on SYNTHETIC walker files,
and one bad input per action (exit status 2, one line)."""
import json

import pandas as pd
import pytest
import yaml

from motion_core import generate_walk, load_motion, write_walk
from studies.cli import main

HOSTILE = 'walks <img src=x onerror="alert(1)"> & co'


@pytest.fixture(scope="module")
def config(tmp_path_factory):
    """A recognition YAML over walker BVH files in a folder whose name is markup."""
    root = tmp_path_factory.mktemp("recognition")
    folder = root / HOSTILE
    folder.mkdir()
    for style in ("neutral", "happy", "sad"):
        for actor in (1, 2):
            write_walk(generate_walk(style, actor_index=actor, trial=1, cycles=4, fps=30),
                       folder / f"{style}_{actor}.bvh")
    spec = {"name": "tiny", "neutral": {"folder": HOSTILE, "pattern": "neutral_*.bvh"},
            "styles": {s: {"folder": HOSTILE, "pattern": f"{s}_*.bvh"} for s in ("happy", "sad")},
            "cycles_per_class": 6, "classifier": {"max_neurons": 5}}
    path = root / "tiny.yaml"
    path.write_text(yaml.safe_dump(spec))
    return path


@pytest.fixture(scope="module")
def model_dir(config, tmp_path_factory):
    out = tmp_path_factory.mktemp("model") / "model"
    assert main(["recognition", "train", str(config), "-o", str(out)]) == 0
    return out


def _one_line_error(capsys, argv, fragment):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and fragment in err, err
    return err


def test_evaluate_writes_tables_figures_and_an_escaped_report(config, tmp_path, capsys):
    out = tmp_path / "report"
    assert main(["recognition", "evaluate", str(config), "-o", str(out), "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert "thesis RBFNN" in printed and "grouped KNN" in printed
    for name in ("report.html", "table_8_1_thesis.csv", "table_8_1_grouped.csv", "anova.csv", "predictions.csv",
                 "confusion.csv", "fig_8_1_variance.png", "fig_8_2_subspace.png", "fig_8_7_learning_curve.png",
                 "fig_8_8_translation.png", "table_8_1.png", "confusion_multiclass.png"):
        assert (out / name).is_file(), name
    page = (out / "report.html").read_text()
    assert "<img src=x" not in page and "&lt;img src=x onerror=&quot;alert(1)&quot;&gt; &amp; co" in page
    assert "Table 8.1, grouped protocol" in page
    # the shared layout: methods, software, human headers; CSVs without an index column, with sidecars
    assert "Methods (paragraph to paste)" in page and "scikit-learn" in page and "<th>Percent correct</th>" not in page
    assert "<th>Thesis mean</th>" in page and "SYNTHETIC MOTION" not in page     # files, not walker clips
    table = pd.read_csv(out / "table_8_1_thesis.csv")
    assert table.columns[:2].tolist() == ["classifier", "parameter"] and "Average" in set(table["parameter"])
    sidecar = json.loads((out / "table_8_1_thesis.json").read_text())
    assert sidecar["synthetic"] is False and sidecar["columns"]["happy"]["header"] == "happy"
    mine = tmp_path / "mine"            # an earlier report is replaced (tests/test_output_rule.py); the user's
    mine.mkdir()                        # folder is refused unless --overwrite
    (mine / "notes.txt").write_text("mine")
    _one_line_error(capsys, ["recognition", "evaluate", str(config), "-o", str(mine)], "holds no earlier report")
    assert [p.name for p in mine.iterdir()] == ["notes.txt"]


def test_evaluate_bad_config_and_impossible_protocol(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("neutral: {walker: {style: neutral}}\nstyles: {happy: {walker: {style: happy}}}\nfolds: 3\n")
    _one_line_error(capsys, ["recognition", "evaluate", str(bad), "-o", str(tmp_path / "r")],
                    "ConfigError: bad.yaml line 3: (top level): unknown key 'folds'")
    one_take = tmp_path / "one.yaml"
    walker = {"actors": 1, "trials": 1, "cycles": 4, "fps": 30}
    one_take.write_text(yaml.safe_dump({"neutral": {"walker": {"style": "neutral", **walker}},
                                        "styles": {"sad": {"walker": {"style": "sad", **walker}}}}))
    _one_line_error(capsys, ["recognition", "evaluate", str(one_take), "-o", str(tmp_path / "r2"), "--protocol",
                             "grouped", "--quiet"], "grouped protocol needs at least 2 takes per class")


def test_train_refuses_an_existing_model(config, model_dir, capsys):
    assert sorted(p.name for p in model_dir.iterdir()) == ["arrays.npz", "model.json"]
    _one_line_error(capsys, ["recognition", "train", str(config), "-o", str(model_dir)], "already holds a model")


def test_predict_prints_cycles_and_majority(model_dir, tmp_path, capsys):
    files = []
    for style in ("sad", "happy"):
        files.append(tmp_path / f"{style}.bvh")
        write_walk(generate_walk(style, actor_index=3, trial=2, cycles=4, fps=30), files[-1])
    assert main(["recognition", "predict", str(model_dir), *map(str, files), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [set(d) for d in doc] == [{"file", "theme", "cycles"}] * 2
    assert doc[0]["theme"] == "sad"
    for d in doc:   # the majority of the cycles' themes (ties by summed error)
        themes = [c["theme"] for c in d["cycles"]]
        assert themes.count(d["theme"]) == max(themes.count(t) for t in themes)
    cycle = doc[0]["cycles"][0]
    assert set(cycle["scores"]) == {"neutral", "happy", "sad"}
    assert sum(s["votes"] for s in cycle["scores"].values()) == 9   # one vote per PC 2..10
    assert main(["recognition", "predict", str(model_dir), str(files[0])]) == 0
    assert f"{files[0]}: sad (" in capsys.readouterr().out
    garbage = tmp_path / "garbage.bvh"
    garbage.write_text("HIERARCHY\nROOT Hips\n{\n")
    _one_line_error(capsys, ["recognition", "predict", str(model_dir), str(garbage)], "garbage.bvh")


def test_translate_writes_a_restyled_walk(model_dir, tmp_path, capsys):
    neutral = tmp_path / "neutral.bvh"
    write_walk(generate_walk("neutral", actor_index=3, trial=2, cycles=4, fps=30), neutral)
    out = tmp_path / "as_sad.bvh"
    assert main(["recognition", "translate", str(model_dir), str(neutral), "--theme", "sad", "-o", str(out)]) == 0
    assert "as sad" in capsys.readouterr().out
    clip = load_motion(out)
    assert clip.n_frames > 60
    _one_line_error(capsys, ["recognition", "translate", str(model_dir), str(neutral), "--theme", "angry", "-o",
                             str(tmp_path / "x.bvh")], "theme must be one of 'happy', 'sad'; got 'angry'")
    _one_line_error(capsys, ["recognition", "translate", str(model_dir), str(neutral), "--theme", "sad", "-o",
                             str(out)], "exists")
