"""Recognition and translation ensembles (Etemad 2014, chapter 8) on constructed cases,
the SYNTHETIC walker and one real Bandai problem."""
import numpy as np
import pytest
from sklearn.neighbors import KNeighborsClassifier
from sklearn.svm import SVC

from motion_core import generate_walk
from motion_core.errors import MotionFormatError, ParameterError
from motion_core.recognition import (BASELINES, RBFEnsembleClassifier, cycle_set_from_walks, evaluate,
                                     grouped_folds, load_model, make_baseline, save_model, thesis_folds,
                                     train_model, vote)
from motion_core.recognition import evaluation as evaluation_module
from motion_core.style import gait_measures
from tests.conftest import BANDAI, requires_bandai

STYLES = ("neutral", "happy", "sad")


def _walks(styles=STYLES, actors=(1, 2, 3), cycles=4):
    return {s: [generate_walk(s, actor_index=a, trial=1, cycles=cycles, fps=30) for a in actors] for s in styles}


@pytest.fixture(scope="module")
def walker_set():
    return cycle_set_from_walks(_walks(), cycles_per_class=6)


@pytest.fixture(scope="module")
def walker_model(walker_set):
    return train_model(walker_set)


def test_vote_counts_pcs_and_breaks_ties_by_summed_error():
    # sample 0: class 1 predicts PCs 1 and 3 best, class 0 PC 2 only -> class 1 by vote
    # sample 1: classes 0 and 2 win two PCs each, class 1 none -> tie; summed errors
    #           class 0: 1 + 1 + 9 + 9 = 20, class 2: 5 + 5 + 2 + 2 = 14 -> class 2
    first = vote([[[3.0, 1.0, 3.0], [1.0, 2.0, 1.0], [4.0, 4.0, 4.0]]])
    assert first.winner.tolist() == [1] and first.votes.tolist() == [[1, 2, 0]] and not first.tied[0]
    second = vote([[[1.0, 1.0, 9.0, 9.0], [6.0, 6.0, 6.0, 6.0], [5.0, 5.0, 2.0, 2.0]]])
    assert second.votes.tolist() == [[2, 0, 2]] and second.tied[0]
    assert second.summed_error.tolist() == [[20.0, 24.0, 14.0]]
    assert second.winner.tolist() == [2]


def test_ensemble_recognises_classes_by_how_pc1_predicts_the_others():
    # class "up": PC i = i * PC 1, class "down": PC i = -i * PC 1; PC 1 = a sin(t) with
    # a amplitude in [1, 2], so that new cycles fall among the training ones
    rng = np.random.default_rng(0)
    t = np.linspace(0, 2 * np.pi, 12, endpoint=False)

    def sample(sign, n):
        pc1 = rng.uniform(1, 2, size=(n, 1, 1)) * np.sin(t)[None, :, None]
        return pc1 * (sign * np.arange(1, 5))[None, None, :] + 0.01 * rng.normal(size=(n, 12, 4))

    X = np.concatenate([sample(1, 10), sample(-1, 10)])
    y = np.array(["up"] * 10 + ["down"] * 10)
    clf = RBFEnsembleClassifier(n_pcs=4, max_neurons=10).fit(X, y)
    assert [len(nets) for nets in clf.networks_] == [3, 3]
    new = np.concatenate([sample(1, 5), sample(-1, 5)])
    assert clf.predict(new).tolist() == ["up"] * 5 + ["down"] * 5
    assert clf.score(new, ["up"] * 5 + ["down"] * 5) == 1.0


def test_baselines_equal_a_direct_scikit_learn_call():
    rng = np.random.default_rng(1)
    X = rng.normal(size=(40, 6)) + np.repeat([[0.0], [0.8]], 20, axis=0)
    y = np.repeat(["a", "b"], 20)
    test = rng.normal(size=(15, 6)) + 0.4
    direct = {
        ("KNN", "Euclidean"): KNeighborsClassifier(1, metric="euclidean", algorithm="brute"),
        ("KNN", "City block"): KNeighborsClassifier(1, metric="cityblock", algorithm="brute"),
        ("KNN", "Cosine"): KNeighborsClassifier(1, metric="cosine", algorithm="brute"),
        ("KNN", "Correlation"): KNeighborsClassifier(1, metric="correlation", algorithm="brute"),
        ("SVM", "Linear"): SVC(kernel="linear"),
        ("SVM", "Quadratic"): SVC(kernel="poly", degree=2, coef0=1.0),
        ("SVM", "Cubic"): SVC(kernel="poly", degree=3, coef0=1.0),
        ("SVM", "GRBF"): SVC(kernel="rbf"),
    }
    assert set(direct) == set(BASELINES)
    for key, reference in direct.items():
        ours = make_baseline(*key).fit(X, y).predict(test)
        assert ours.tolist() == reference.fit(X, y).predict(test).tolist(), key
    with pytest.raises(ParameterError, match="parameter must be one of"):
        make_baseline("SVM", "Quartic")


def test_folds_thesis_one_cycle_per_class_grouped_never_share_a_take(walker_set):
    thesis = thesis_folds(walker_set)
    assert len(thesis) == 6
    for test in thesis:
        assert sorted(walker_set.labels[i] for i in test) == sorted(STYLES)
    grouped = grouped_folds(walker_set)
    assert len(grouped) == 3
    takes = np.array(walker_set.takes)
    for test in grouped:
        train = np.setdiff1d(np.arange(len(takes)), test)
        assert not set(takes[test]) & set(takes[train])
        assert sorted({walker_set.labels[i] for i in test}) == sorted(STYLES)
    assert sorted(np.concatenate(grouped).tolist()) == list(range(len(takes)))


def test_grouped_protocol_fits_reference_and_pca_on_training_folds_only(walker_set, monkeypatch):
    from motion_core.recognition import features

    fitted_on = []
    real = features.fit_features

    def spy(clips, **kw):
        fitted_on.append({id(c) for c in clips})
        return real(clips, **kw)

    monkeypatch.setattr(features, "fit_features", spy)
    records = evaluate(walker_set, protocol="grouped", problems=("binary",),
                       classifiers=[("KNN", "Euclidean"), ("RBFNN", "Gaussian")])
    folds = grouped_folds(walker_set)
    assert len(fitted_on) == len(folds)
    for ids, test in zip(fitted_on, folds):
        assert not ids & {id(walker_set.clips[i]) for i in test}
    assert {r["problem"] for r in records} == {"happy", "sad"}
    assert len(records) == 2 * 2 * 2 * 6   # themes x classifiers x (neutral + theme) x cycles
    assert all(r["take"] in walker_set.takes for r in records)
    assert np.mean([r["true"] == r["predicted"] for r in records]) > 0.9
    assert evaluation_module.PROTOCOLS == ("thesis", "grouped")


def test_thesis_protocol_reuses_given_features(walker_set):
    from motion_core.recognition import fit_features

    fitted = fit_features(walker_set.clips, n_pcs=6)
    kw = {"protocol": "thesis", "problems": ("multiclass",), "n_pcs": 6, "classifiers": [("KNN", "Euclidean")]}
    assert evaluate(walker_set, features=fitted, **kw) == evaluate(walker_set, **kw)
    with pytest.raises(ParameterError, match="features must hold 10 PCs of each of the 18 cycles"):
        evaluate(walker_set, protocol="thesis", features=fitted)


def test_translation_moves_gait_measures_the_styles_way(walker_model):
    neutral = generate_walk("neutral", actor_index=4, trial=2, cycles=4, fps=30)
    before = gait_measures(neutral)
    happy = walker_model.translate_walk(neutral, "happy")
    sad = walker_model.translate_walk(neutral, "sad")
    after_happy, after_sad = gait_measures(happy), gait_measures(sad)
    # the walker's happy swings its arms more and looks up; sad looks down, swings less
    assert after_happy["arm_swing_pct"] > before["arm_swing_pct"] + 3
    assert after_sad["arm_swing_pct"] < before["arm_swing_pct"] - 3
    assert after_sad["head_pitch_deg"] > before["head_pitch_deg"] + 3
    assert after_happy["head_pitch_deg"] < before["head_pitch_deg"]
    # the root path is the neutral's
    root = [c for c, name in enumerate(neutral.dof_names) if name.endswith("position")][:3]
    start = happy.metadata["frame_range"][0]
    assert np.allclose(happy.values[:, root], neutral.values[start:start + happy.n_frames, root])
    assert walker_model.recognise(happy).theme == "happy"
    # one looping cycle restyled on its own frames: the same direction, positions kept
    from motion_core.cycles import walk_cycles

    cycle = walk_cycles(neutral, order="middle")[0]
    sad_cycle = walker_model.translate_cycle(cycle, "sad")
    assert sad_cycle.n_frames == cycle.n_frames and np.allclose(sad_cycle.values[:, root], cycle.values[:, root])
    assert gait_measures(sad_cycle)["head_pitch_deg"] > gait_measures(cycle)["head_pitch_deg"] + 3


def test_model_save_load_gives_the_same_predictions(walker_model, tmp_path):
    path = save_model(walker_model, tmp_path / "model")
    assert sorted(p.name for p in path.parent.iterdir()) == ["arrays.npz", "model.json"]
    loaded = load_model(tmp_path / "model")
    walk = generate_walk("sad", actor_index=5, trial=1, cycles=4, fps=30)
    a, b = walker_model.recognise(walk), loaded.recognise(walk)
    assert a.to_dict() == b.to_dict()
    assert np.array_equal(walker_model.translate_walk(walk, "happy").values, loaded.translate_walk(walk, "happy").values)
    with pytest.raises(ParameterError, match="already holds a model"):
        save_model(walker_model, tmp_path / "model")
    facts = path.read_text().replace('"version": 1', '"version": 99')
    path.write_text(facts)
    with pytest.raises(MotionFormatError, match="version 99"):
        load_model(tmp_path / "model")


@requires_bandai
def test_bandai_active_against_normal_both_protocols(load_bandai):
    folder = BANDAI / "dataset-2"
    walks = {s: [load_bandai(folder / f"dataset-2_walk_{s}_{k:03d}.bvh") for k in range(1, 5)]
             for s in ("normal", "active")}
    cs = cycle_set_from_walks(walks, neutral="normal", cycles_per_class=8)
    for protocol in ("thesis", "grouped"):
        records = evaluate(cs, protocol=protocol, problems=("binary",),
                           classifiers=[("RBFNN", "Gaussian"), ("KNN", "Euclidean")])
        assert np.mean([r["true"] == r["predicted"] for r in records]) >= 0.9, protocol
