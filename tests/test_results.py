"""Results share one base (issue 21): every study type's result is an
:class:`analysis.results.AnalysisResult` with ``summary()`` (text), ``tables()`` (name ->
Table) and ``_repr_html_()`` (escaped); a simulated result says so in all three."""
import dataclasses
import functools

import numpy as np
import pandas as pd
import pytest

from analysis.escaping import html_text
from analysis.results import AnalysisResult
from analysis.tables import Table


@functools.lru_cache(maxsize=1)
def _additivity_real():
    from analysis.additivity import model as A
    from analysis.additivity.report import analyse
    from studies.additivity.config import table_5_1
    from studies.additivity.simulate import ObserverModel, simulate_ratings

    ratings = simulate_ratings(ObserverModel(), ["happy", "sad"], table_5_1(), 4, np.random.default_rng(1))
    ratings["participant_id"] = ratings["participant_id"].astype(str)
    data = A.AdditivityData(pd.DataFrame(columns=["participant_id", "sequence", "perceived"]), ratings)
    return analyse(data)


def additivity_result(synthetic):
    """The analysis of 4 simulated observers (fitted once: the mixed models take a while),
    labelled as ``synthetic`` says, as :func:`analysis.additivity.report.analyse` labels it."""
    real = _additivity_real()
    sample = real.sample.with_simulated(synthetic)
    return dataclasses.replace(real, sample=sample, synthetic=sample.synthetic)


def style_result(synthetic):
    from analysis.style.report import analyse_style
    from studies.style.simulate import StyleObserver, simulate_inversion_ratings

    trials = simulate_inversion_ratings(StyleObserver(), ["happy", "sad"], 5, np.random.default_rng(2))
    return analyse_style(trials, synthetic=synthetic)


def perception_result(synthetic):
    """Two blocks (happy | sad | neutral, and the same with the styles swapped), answers
    drawn with the walk's class named 60% of the time."""
    from analysis.recognition.perception_report import analyse_translation_perception

    rng, rows = np.random.default_rng(3), []
    choices = ["happy", "sad", "neutral"]
    for p in range(4):
        for k in range(18):
            cls = choices[k % 3]
            named = cls if rng.random() < 0.6 else choices[(k + 1) % 3]
            rows.append({"participant_id": f"P{p:03d}", "trial_index": k, "block": f"b{k % 2}",
                         "question_type": "choice", "class": cls, "condition": "neutral" if cls == "neutral" else
                         ("translated" if k % 4 < 2 else "original"), "response": named,
                         "response_key": str(choices.index(named) + 1)})
    return analyse_translation_perception(pd.DataFrame(rows), synthetic=synthetic)


def questionnaire_result(synthetic):
    from analysis.questionnaire import answers as Q
    from analysis.questionnaire.report import analyse_questionnaire

    rng, rows = np.random.default_rng(4), []
    for p in range(5):
        for item in ("r1", "r2", "r3"):
            rows.append({"participant_id": f"P{p:03d}", "block": "b", "item_id": item, "item_group": None,
                         "question_type": "item_rating", "stimulus_id": None, "response": str(rng.integers(1, 8)),
                         "text_answer": None, "group": None, "practice": False, "trial_index": len(rows)})
    items = {i: {"question": f"Rate <{i}>", "type": "rating", "block": "b", "scale": {"min": 1, "max": 7}}
             for i in ("r1", "r2", "r3")}
    return analyse_questionnaire(Q.from_sessions(pd.DataFrame(rows), items), synthetic=synthetic)


def evaluation_result(synthetic):
    from analysis.recognition.evaluation_report import RecognitionEvaluation

    summary = pd.DataFrame([{"protocol": "thesis", "classifier": "RBFNN", "mean": 91.0, "sd": 3.0, "cells": 2,
                             "thesis_mean": 93.5, "thesis_sd": 4.0}])
    facts = {"name": "walker <small>", "protocols": ["thesis"], "notes": [], "synthetic": synthetic,
             "summary": summary.to_dict("records")}
    from analysis.recognition.evaluation_report import COLUMNS

    return RecognitionEvaluation(facts, {"family_summary": Table("family_summary", "Averages", summary, COLUMNS)})


KINDS = {"additivity": additivity_result, "style": style_result, "perception": perception_result,
         "questionnaire": questionnaire_result, "evaluation": evaluation_result}


@pytest.mark.parametrize("kind", KINDS)
def test_every_result_has_summary_tables_and_html(kind):
    result = KINDS[kind](False)
    assert isinstance(result, AnalysisResult)
    text = result.summary()
    assert isinstance(text, str) and text and "SIMULATED" not in text
    tables = result.tables()
    assert tables and all(isinstance(t, Table) and t.name == name for name, t in tables.items())
    html = result._repr_html_()
    assert html.startswith("<div>") and f"<h3>{html_text(result.title)}</h3>" in html
    assert "SIMULATED" not in html and f"<pre>{html_text(text)}</pre>" in html
    first = next(iter(tables.values()))
    assert f"<caption>{html_text(first.title)}</caption>" in html     # each table, as the report shows it


@pytest.mark.parametrize("kind", KINDS)
def test_a_simulated_result_says_so_in_all_three(kind):
    result = KINDS[kind](True)
    assert result.synthetic is True
    assert "SIMULATED" in result.summary()
    assert "SIMULATED" in result._repr_html_()
    # tables: the report writes them with synthetic=True in every sidecar; the result says it
    assert result.simulated_label and all(isinstance(t.data, pd.DataFrame) for t in result.tables().values())


def test_a_mixed_sample_names_the_simulated_participants():
    result = additivity_result({"S0001"})
    assert isinstance(result.synthetic, str) and "SIMULATED (S0001)" in result.synthetic
    assert "SIMULATED (S0001)" in result.summary() and "SIMULATED (S0001)" in result._repr_html_()


def test_the_html_escapes_what_came_from_the_files():
    result = questionnaire_result(True)
    html = result._repr_html_()
    assert "<r1>" not in html and "&lt;r1&gt;" in html            # an item's question from a session header
    evaluation = evaluation_result(False)
    assert "walker <small>" in evaluation.summary()                   # text as it is
    assert "walker <small>" not in evaluation._repr_html_() and "walker &lt;small&gt;" in evaluation._repr_html_()


def test_the_evaluation_reads_as_its_facts():
    evaluation = evaluation_result(False)
    assert evaluation["summary"][0]["classifier"] == "RBFNN" and evaluation["notes"] == []
    assert evaluation.participants == () and "RBFNN   91.0 ±  3.0 % (thesis 93.5 ± 4.0)" in evaluation.summary()
