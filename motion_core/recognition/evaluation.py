"""Cross-validated recognition rates (Etemad 2014, 8.6, Table 8.1), two ways.

* ``"thesis"``: as the thesis did. The whole data set is aligned to one reference and
  one PCA is fitted on all of it; fold ``f`` tests the ``f``-th cycle of every class and
  trains on the rest (15- and 16-fold in the thesis, one sequence per class per fold).
  Cycles of one recording then sit on both sides of a split, and the test cycles helped
  choose the reference and the PCA: the rates are optimistic.
* ``"grouped"``: fold ``f`` tests every cycle of the ``f``-th take of every class, so no
  recording is on both sides; the reference (Eq. 4.9) and the PCA are fitted on the
  training cycles of the fold only, and the test cycles are warped onto that reference.
  This is the honest estimate of how a new recording would be recognised.

Problems: ``"binary"`` (each theme against neutral, as Table 8.1) and ``"multiclass"``
(every class at once). Every test prediction becomes one record (a dict) with the keys
``protocol, problem, classifier, parameter, fold, cycle, take, true, predicted``;
:mod:`analysis.recognition.evaluation` turns them into tables.
"""
from __future__ import annotations

import numpy as np

from .._checks import check_option
from ..errors import ParameterError
from .baselines import BASELINES, flat_features, make_baseline
from .ensembles import RBFEnsembleClassifier

PROTOCOLS = ("thesis", "grouped")
PROBLEMS = ("binary", "multiclass")
#: Table 8.1's rows: (family, parameter).
CLASSIFIERS = tuple(BASELINES) + (("RBFNN", "Gaussian"),)


def thesis_folds(cycle_set) -> list:
    """Test indices per fold: fold ``f`` holds the ``f``-th cycle of each class; as many
    folds as the smallest class has cycles.

    Parameters
    ----------
    cycle_set : CycleSet
        The labelled gait cycles (clips, their classes and takes, the neutral class).

    Returns
    -------
    list of ndarray of int
        Sorted positions in ``cycle_set``; cycles of larger classes beyond that count are
        never tested.

    Raises
    ------
    ParameterError
        If a class has fewer than two cycles.
    """
    per_class = [cycle_set.indices([c]) for c in cycle_set.classes]
    n = min(len(p) for p in per_class)
    if n < 2:
        raise ParameterError(f"the thesis protocol needs at least 2 cycles per class; counts: {cycle_set.counts()}")
    return [np.array(sorted(int(p[f]) for p in per_class)) for f in range(n)]


def grouped_folds(cycle_set) -> list:
    """Test indices per fold: fold ``f`` holds all cycles of the ``f``-th take of each
    class (takes in order of first appearance); as many folds as the class with the
    fewest takes has takes, the takes beyond that dealt round (take ``k`` in fold
    ``k mod n_folds``).

    Parameters
    ----------
    cycle_set : CycleSet
        The labelled gait cycles (clips, their classes and takes, the neutral class).

    Returns
    -------
    list of ndarray of int
        Positions in ``cycle_set``.

    Raises
    ------
    ParameterError
        If a class has fewer than two takes.
    """
    takes = {c: list(dict.fromkeys(t for lab, t in zip(cycle_set.labels, cycle_set.takes) if lab == c))
             for c in cycle_set.classes}
    n = min(len(t) for t in takes.values())
    if n < 2:
        raise ParameterError(f"the grouped protocol needs at least 2 takes per class; counts: {cycle_set.counts()}")
    fold_of = {t: k % n for c in takes for k, t in enumerate(takes[c])}
    folds = np.array([fold_of[t] for t in cycle_set.takes])
    return [np.flatnonzero(folds == f) for f in range(n)]


def _fold_features(cycle_set, test, n_pcs, shared):
    """PC trajectories of every cycle for one fold: the shared fit (thesis), or a fit on
    the fold's training cycles with the test cycles projected into it (grouped)."""
    from .features import fit_features

    if shared is not None:
        return shared
    train = np.setdiff1d(np.arange(len(cycle_set.clips)), test)
    fitted = fit_features([cycle_set.clips[i] for i in train], n_pcs=n_pcs)
    pcs = np.empty((len(cycle_set.clips),) + fitted.pcs.shape[1:])
    pcs[train] = fitted.pcs
    pcs[test] = fitted.space.transform([cycle_set.clips[i] for i in test])
    return pcs


def _classifier(family, parameter, n_pcs, rbf):
    if family == "RBFNN":
        return RBFEnsembleClassifier(n_pcs=n_pcs, **rbf)
    return make_baseline(family, parameter)


def _features_for(family, pcs):
    return pcs if family == "RBFNN" else flat_features(pcs)


def problem_classes(cycle_set, problems) -> list:
    """``(problem name, classes)``: one binary problem per theme (named by the theme),
    and ``"multiclass"`` with every class.

    Parameters
    ----------
    cycle_set : CycleSet
        The labelled gait cycles (clips, their classes and takes, the neutral class).
    problems : iterable of {"binary", "multiclass"}
        ``binary``: the neutral class against each theme; ``multiclass``: every class at
        once (:func:`problem_classes`).

    Returns
    -------
    list of (str, tuple of str)
        Binary problems pair the neutral class with each theme.
    """
    out = []
    if "binary" in problems:
        out += [(theme, (cycle_set.neutral, theme)) for theme in cycle_set.themes]
    if "multiclass" in problems:
        out.append(("multiclass", cycle_set.classes))
    return out


def evaluate(cycle_set, *, protocol: str = "thesis", problems=PROBLEMS, n_pcs: int = 10, rbf: dict | None = None,
             classifiers=CLASSIFIERS, features=None, progress: bool = False) -> list:
    """Cross-validate every classifier on every problem; one record per test prediction.

    Parameters
    ----------
    cycle_set : CycleSet
        The labelled gait cycles (clips, their classes and takes, the neutral class).
    protocol : {"thesis", "grouped"}, default "thesis"
        The folds: ``thesis``, the ``f``-th cycle of each class (:func:`thesis_folds`);
        ``grouped``, whole takes, so no take is in training and test (:func:`grouped_folds`).
    problems : iterable of {"binary", "multiclass"}
        ``binary``: the neutral class against each theme; ``multiclass``: every class at
        once (:func:`problem_classes`).
    n_pcs : int
        PCs per cycle (PC 1 is the ensembles' input, 2..n_pcs their targets; the
        baselines see all of them).
    rbf : dict, optional
        Parameters of :class:`RBFEnsembleClassifier` (goal, spread, max_neurons,
        selection).
    classifiers : iterable of (family, parameter)
        Rows of Table 8.1 (:data:`CLASSIFIERS`).
    progress : bool
        Show a progress bar over the folds.
    features : FittedFeatures, optional
        :func:`~motion_core.recognition.features.fit_features` of every cycle with
        ``n_pcs``, when the caller has it: the thesis protocol uses it instead of
        fitting the same reference and PCA again (the grouped one fits per fold).

    Returns
    -------
    list of dict
        One per test prediction, with the keys ``protocol``, ``problem``,
        ``classifier``, ``parameter``, ``fold``, ``cycle``, ``take``, ``true`` and
        ``predicted``.

    Raises
    ------
    ParameterError
        If ``protocol``, a problem or a classifier is unknown, the set has too few cycles
        or takes per class for the protocol, or the features cannot be fitted.
    """
    from .features import fit_features

    check_option("protocol", protocol, PROTOCOLS)
    for p in problems:
        check_option("problems", p, PROBLEMS)
    for c in classifiers:
        check_option("classifiers", tuple(c), CLASSIFIERS)
    folds = thesis_folds(cycle_set) if protocol == "thesis" else grouped_folds(cycle_set)
    shared = None
    if protocol == "thesis":
        shared = (features if features is not None else fit_features(cycle_set.clips, n_pcs=n_pcs)).pcs
        if shared.shape[0] != len(cycle_set.clips) or shared.shape[2] != n_pcs:
            raise ParameterError(f"features must hold {n_pcs} PCs of each of the {len(cycle_set.clips)} cycles; got "
                                 f"shape {shared.shape}")
    labels = cycle_set.label_array
    records = []
    for f, test in enumerate(_progress(folds, progress, f"{protocol} folds")):
        pcs = _fold_features(cycle_set, test, n_pcs, shared)
        in_test = np.isin(np.arange(len(labels)), test)
        for problem, classes in problem_classes(cycle_set, problems):
            rows = cycle_set.indices(classes)
            train, held = rows[~in_test[rows]], rows[in_test[rows]]
            for family, parameter in classifiers:
                model = _classifier(family, parameter, n_pcs, rbf or {})
                model.fit(_features_for(family, pcs[train]), labels[train])
                predicted = model.predict(_features_for(family, pcs[held]))
                records += [{"protocol": protocol, "problem": problem, "classifier": family, "parameter": parameter,
                             "fold": f, "cycle": int(i), "take": cycle_set.takes[i], "true": labels[i],
                             "predicted": str(p)} for i, p in zip(held, predicted)]
    return records


def _progress(items, show, what):
    if not show:
        return items
    from tqdm import tqdm

    return tqdm(items, desc=what, unit="fold")
