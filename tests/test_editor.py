"""The expert editor without a browser: sessions on disk, request schemas, aggregation of
experts' sets (Eq. 7.5, Table 7.4, Fig. 7.8), visibility, and the command's errors."""
from __future__ import annotations

import json
import socket

import numpy as np
import pandas as pd
import pytest
from pydantic import ValidationError

from motion_core import generate_walk, read_bvh, write_bvh
from motion_core.errors import ParameterError
from motion_core.style import load_feature_set
from stimuli.projection import Camera
from stimuli.visibility import cm_per_unit, displacement_visibility
from studies.cli import main
from studies.editor import sessions as sessions_module
from studies.editor.schemas import FeatureSetModel, SessionFile, WorkRequest
from studies.editor.sessions import EditorError, PathRefused, SessionStore
from tests.browser_helpers import EditorProcess

THEMES = ["happy", "sad", "energetic", "tired", "feminine", "masculine"]


def rotation_dofs(path):
    return [d for d in read_bvh(path).dof_names if d.endswith("rotation")]


def feature_set(edits: dict) -> FeatureSetModel:
    return FeatureSetModel(features=[{"dof": dof, "rbfs": [{"alpha": a, "mu": m, "sigma2": s} for a, m, s in rbfs]}
                                     for dof, rbfs in edits.items()])


def finish_all(store, expert, theme_sets: dict, practice=None):
    """An expert who finishes the practice and every theme (in the order drawn for them)."""
    session = store.open(expert)
    store.save(expert, "practice", practice or feature_set({}), finish=True)
    for theme in session.order:
        store.save(expert, theme, theme_sets.get(theme, feature_set({})), finish=True)


# Three constructed experts (walker skeleton: LeftArm/RightArm are the shoulders, X is flexion)
EXPERTS = {
    "E1": {"LeftArm.Xrotation": [(6, 0.6, 0.01), (4, 0.2, 0.02)], "Neck.Xrotation": [(-5, 0.5, 0.25)]},
    "E2": {"LeftArm.Xrotation": [(8, 0.3, 0.04)], "RightArm.Xrotation": [(-6, 0.35, 0.03)]},
    "E3": {"LeftArm.Xrotation": [(2, 0.1, 0.01), (10, 0.5, 0.02), (-3, 0.9, 0.05)], "Neck.Xrotation": [(-7, 0.4, 0.16)]},
}
# hand computation of Eq. 7.5: sort each expert's RBFs by mu, average slot by slot over the
# experts who used the slot
HAND = {
    "LeftArm.Xrotation": [((4 + 8 + 2) / 3, (0.2 + 0.3 + 0.1) / 3, (0.02 + 0.04 + 0.01) / 3),  # slot 1: all three
                          ((6 + 10) / 2, (0.6 + 0.5) / 2, (0.01 + 0.02) / 2),                 # slot 2: E1, E3
                          (-3, 0.9, 0.05)],                                                   # slot 3: E3 only
    "RightArm.Xrotation": [(-6, 0.35, 0.03)],
    "Neck.Xrotation": [((-5 - 7) / 2, (0.5 + 0.4) / 2, (0.25 + 0.16) / 2)],
}


def test_aggregation_of_three_experts_is_eq_7_5_by_hand(neutral_bvh, tmp_path, capsys):
    store = SessionStore(tmp_path / "sessions", neutral_bvh, rotation_dofs(neutral_bvh))
    for expert, edits in EXPERTS.items():
        finish_all(store, expert, {"happy": feature_set(edits)},
                   practice=feature_set({"Head.Xrotation": [(20, 0.5, 0.2)]}))   # practice never counts
    out = tmp_path / "features"
    assert main(["editor", "aggregate", str(tmp_path / "sessions"), "-o", str(out)]) == 0
    happy = load_feature_set(out / "happy.json")
    assert happy.metadata["aggregated_from_experts"] == 3 and happy.metadata["experts"] == ["E1", "E2", "E3"]
    got = {f.dof: [(r.alpha, r.mu, r.sigma2) for r in f.rbfs] for f in happy.features}
    assert got.keys() == HAND.keys()
    for dof, rbfs in HAND.items():
        np.testing.assert_allclose(got[dof], rbfs, rtol=1e-12, err_msg=dof)
    # Table 7.4: shoulders (left and right, 3 experts) before the neck (2 experts)
    table = pd.read_csv(out / "table_7_4.csv")
    rows = table[table["theme"] == "happy"].sort_values("rank")
    assert list(rows["body_part"]) == ["shoulders", "neck"] and list(rows["experts"]) == [3, 2]
    assert list(rows["plane"]) == ["flexion", "flexion"]
    assert happy.entries() == list(rows["entry"])
    assert {f.dof for f in happy.top(1).features} == {"LeftArm.Xrotation", "RightArm.Xrotation"}
    assert "Shoulders:" in (out / "table_7_4.md").read_text()
    assert (out / "fig_7_8_body_parts.png").stat().st_size > 10_000
    assert json.loads((out / "aggregation.json").read_text())["experts"]["happy"] == ["E1", "E2", "E3"]
    # the aggregated set is what 'style synthesise --features' takes, unchanged
    assert main(["style", "synthesise", str(neutral_bvh), "--features", str(out / "happy.json"),
                 "-o", str(tmp_path / "happy.bvh"), "-k", "1"]) == 0
    capsys.readouterr()
    assert main(["editor", "aggregate", str(tmp_path / "sessions"), "-o", str(out)]) == 2   # nothing overwritten
    assert "already holds" in capsys.readouterr().err


def test_body_part_counts_follow_the_experts(neutral_bvh, tmp_path):
    from studies.editor.aggregate import aggregate_sessions

    store = SessionStore(tmp_path / "s", neutral_bvh, rotation_dofs(neutral_bvh))
    for expert, edits in EXPERTS.items():
        finish_all(store, expert, {"sad": feature_set(edits)})
    result = aggregate_sessions(tmp_path / "s", tmp_path / "out")
    sad = result.body_parts[result.body_parts["theme"] == "sad"].set_index("body_part")["experts"]
    assert sad["shoulders"] == 3 and sad["neck"] == 2 and sad["head"] == 0 and sad.sum() == 5
    assert len(result.sets["happy"].features) == 0 and result.sets["sad"].metadata["aggregated_from_experts"] == 3


def test_sessions_keep_order_time_and_turns(neutral_bvh, tmp_path, monkeypatch):
    store = SessionStore(tmp_path / "s", neutral_bvh, rotation_dofs(neutral_bvh))
    orders = {tuple(store.open(f"X{k}").order) for k in range(6)}
    assert all(sorted(o) == sorted(THEMES) for o in orders) and len(orders) > 1   # random per expert
    first = store.read("X0").order
    assert store.open("X0").order == first                                          # resuming keeps it
    with pytest.raises(EditorError, match="'happy' is not the current step of expert 'X0': practice"):
        store.save("X0", "happy", feature_set({}))
    clock = [1000.0]
    monkeypatch.setattr(sessions_module.time, "time", lambda: clock[0])
    store.heartbeat("X1", "practice")
    for gap in (10.0, 15.0, 600.0, 5.0):          # 600 s: the browser was closed; not counted
        clock[0] += gap
        store.heartbeat("X1", "practice")
    assert store.read("X1").steps["practice"].seconds == pytest.approx(30.0)
    with pytest.raises(EditorError, match="not a rotation channel"):
        store.save("X1", "practice", feature_set({"Hips.Xposition": [(1, 0.5, 0.1)]}))
    other = tmp_path / "other.bvh"
    write_bvh(generate_walk("sad", cycles=1), other)
    with pytest.raises(EditorError, match="holds sessions on another neutral"):
        SessionStore(tmp_path / "s", other, [])
    with pytest.raises(EditorError, match="expert id must be 1-32 letters or digits"):
        store.open("Jane Doe")
    (tmp_path / "s" / "experts" / "Y9").mkdir()
    (tmp_path / "s" / "experts" / "Y9" / "session.json").symlink_to(tmp_path / "other.bvh")
    with pytest.raises(PathRefused, match="outside the sessions folder"):
        store.read("Y9")


def test_schemas_refuse_what_the_editor_cannot_save():
    rbf = {"alpha": 1.0, "mu": 0.5, "sigma2": 0.01}
    with pytest.raises(ValidationError, match="at most 3 items"):
        FeatureSetModel(features=[{"dof": "a.Xrotation", "rbfs": [rbf] * 4}])
    with pytest.raises(ValidationError, match="appears twice"):
        FeatureSetModel(features=[{"dof": "a.Xrotation", "rbfs": [rbf]}] * 2)
    with pytest.raises(ValidationError, match="finite number"):
        FeatureSetModel.model_validate_json('{"features": [{"dof": "a", "rbfs": [{"alpha": NaN, "mu": 0.5, "sigma2": 0.1}]}]}')
    with pytest.raises(ValidationError, match="greater than 0"):
        FeatureSetModel(features=[{"dof": "a", "rbfs": [{**rbf, "sigma2": 0.0}]}])
    with pytest.raises(ValidationError, match="Extra inputs"):
        WorkRequest.model_validate({"step": "practice", "set": {"features": []}, "path": "/etc/passwd"})
    with pytest.raises(ValidationError, match="step"):
        WorkRequest.model_validate({"step": "../happy", "set": {"features": []}})
    with pytest.raises(ValidationError, match="must hold each of"):
        SessionFile(expert="E1", created="now", neutral_sha256="0" * 64, order=["happy"] * 6, steps={}, current=None)


def test_visibility_of_a_known_shift_by_hand():
    walk = generate_walk("neutral", cycles=1)
    up = walk.values.copy()
    up[:, walk.dof_names.index("Hips.Yposition")] += 2.0      # every marker 2 cm higher
    v = displacement_visibility(walk, walk.with_values(up), camera=Camera(azimuth=15, elevation=15), scale=3.0)
    assert v.mean_cm == pytest.approx(2.0) and v.max_cm == pytest.approx(2.0)
    assert v.mean_pct_height == pytest.approx(200.0 / v.height_cm)
    # hand computation: orthographic view raised 15 degrees shortens a vertical by cos 15
    assert v.mean_px == pytest.approx(3.0 * 2.0 * np.cos(np.radians(15)))
    assert cm_per_unit(walk) == 1.0
    metres = walk.copy()
    metres.metadata["units"] = "m"
    assert cm_per_unit(metres) == 100.0
    with pytest.raises(ParameterError, match="must have the skeleton and frame count"):
        displacement_visibility(walk, walk.subclip(0, 10))
    assert "mean 2.00 cm" in v.summary()


@pytest.mark.parametrize("argv, message", [
    (["editor", "missing.bvh", "--out", "{tmp}/s"], "no such file"),
    (["editor", "walk.c3d", "--out", "{tmp}/s"], "give a neutral .bvh file or a built synthesis study folder"),
    (["editor", "a", "b", "c", "--out", "{tmp}/s"], "expected NEUTRAL.bvh|STUDY_DIR, or 'aggregate SESSIONS_DIR'"),
    (["editor", "aggregate", "{tmp}", "-o", "{tmp}/f", "--port", "5"], "--expert and --port belong to serving"),
    (["editor", "aggregate", "{tmp}", "-o", "{tmp}/f"], "not an editor sessions folder"),
    (["editor", "{neutral}", "--out", "{tmp}/s", "--expert", "Jane Doe"], "expert id must be 1-32 letters or digits"),
    (["editor", "{neutral}", "--out", "{tmp}/s", "--port", "70000"], "--port must be <= 65535"),
    (["editor", "{tmp}", "--out", "{tmp}/s"], "not a built synthesis study"),
])
def test_editor_command_errors_are_one_line(argv, message, neutral_bvh, tmp_path, capsys):
    args = [a.format(tmp=tmp_path, neutral=neutral_bvh) for a in argv]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err


def test_one_server_per_sessions_folder_and_a_busy_port(neutral_bvh, tmp_path, capsys):
    with EditorProcess(neutral_bvh, tmp_path / "s"):
        assert main(["editor", str(neutral_bvh), "--out", str(tmp_path / "s")]) == 2
        assert "in use by another editor server" in capsys.readouterr().err
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen(1)
        port = busy.getsockname()[1]
        assert main(["editor", str(neutral_bvh), "--out", str(tmp_path / "t"), "--port", str(port)]) == 2
        assert f"cannot listen on 127.0.0.1:{port}" in capsys.readouterr().err
