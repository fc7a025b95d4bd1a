"""One confusion table (analysis.confusion.confusion_table) behind the four tables the
analyses show: its edge cases, and each former function's table counted by hand."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis.additivity.model import validation_table
from analysis.confusion import confusion_table
from analysis.recognition.evaluation import confusion as classifier_confusion
from analysis.recognition.perception import block_confusion
from analysis.style.tables import confusion as style_confusion

SHOWN = pd.Series(["happy", "happy", "happy", "sad", "sad"], name="class")
NAMED = pd.Series(["happy", "sad", "happy", "sad", "angry"], name="response")


def test_rows_are_proportions_of_each_shown_label_with_their_count():
    table = confusion_table(SHOWN, NAMED)
    assert list(table.columns) == ["angry", "happy", "sad", "n"]
    assert table.loc["happy", ["angry", "happy", "sad"]].tolist() == pytest.approx([0, 2 / 3, 1 / 3])
    assert table.loc["sad", ["angry", "happy", "sad"]].tolist() == pytest.approx([0.5, 0, 0.5])
    assert table["n"].tolist() == [3, 2]


def test_a_label_never_named_gets_zeros_and_an_unlisted_one_is_not_counted():
    table = confusion_table(SHOWN, NAMED, columns=["sad", "happy", "neutral"])
    assert list(table.columns) == ["sad", "happy", "neutral", "n"]
    assert table["neutral"].tolist() == [0, 0]
    assert table.loc["sad", "n"] == 1 and table.loc["sad", "sad"] == 1.0     # the 'angry' answer is not counted


def test_rows_follow_the_order_given_and_labels_not_shown_are_left_out():
    table = confusion_table(SHOWN, NAMED, rows=["sad", "old", "happy"])
    assert list(table.index) == ["sad", "happy"]


def test_a_row_whose_answers_are_all_unlisted_has_no_proportions():
    table = confusion_table(SHOWN, NAMED, columns=["angry"])
    assert table.loc["happy", "n"] == 0 and np.isnan(table.loc["happy", "angry"])
    assert table.loc["sad", "angry"] == 1.0


def test_empty_input_gives_an_empty_table():
    empty = pd.Series([], dtype=object)
    assert confusion_table(empty, empty).empty
    table = confusion_table(empty, empty, columns=["happy", "sad"])
    assert table.empty and list(table.columns) == ["happy", "sad", "n"]


def test_every_analysis_table_is_the_same_table_counted_by_hand():
    df = pd.DataFrame({"block": "b", "condition": ["translated"] * 3 + ["original"] * 2,
                       "class": SHOWN, "response": NAMED})
    style = style_confusion(df).set_index("class")
    assert style.loc["happy", "happy"] == pytest.approx(2 / 3) and style.loc["sad", "angry"] == 0.5
    assert style["n"].tolist() == [3, 2]

    block = block_confusion(df, "b", choices=["happy", "sad", "angry"])
    assert list(block.columns) == ["class", "condition", "happy", "sad", "angry", "n"]
    assert block[["class", "condition"]].values.tolist() == [["happy", "translated"], ["sad", "original"]]
    assert block["angry"].tolist() == [0, 0.5] and block["n"].tolist() == [3, 2]

    pred = pd.DataFrame({"true": SHOWN, "predicted": NAMED})
    machine = classifier_confusion(pred, ["sad", "happy"])
    assert list(machine.index) == ["sad", "happy"] and list(machine.columns) == ["sad", "happy", "n"]
    assert machine.loc["sad", "sad"] == 1.0 and machine["n"].tolist() == [1, 3]

    val = pd.DataFrame({"sequence": SHOWN, "perceived": NAMED})
    table = validation_table(val).set_index("sequence")
    assert table.loc["happy", "happy"] == 66.7 and table.loc["sad", "angry"] == 50.0
    assert "n" not in table.columns
    assert list(validation_table(val.iloc[:0]).columns) == ["sequence"]
