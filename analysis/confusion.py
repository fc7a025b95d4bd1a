"""One confusion table for every analysis: how often each label was named (or predicted)
for each label shown.

The style recognition rates (:func:`analysis.style.tables.confusion`), the translated
walks' answers per block (:func:`analysis.recognition.perception.block_confusion`), the
classifiers' confusion (:func:`analysis.recognition.evaluation.confusion`) and the
additivity validation table (:func:`analysis.additivity.model.validation_table`) are
this table, each shaped as its report shows it.
"""
from __future__ import annotations

import pandas as pd

__all__ = ["confusion_table"]


def confusion_table(shown, named, *, rows=None, columns=None) -> pd.DataFrame:
    """The proportion of answers naming each label per label shown (rows sum to 1), and ``n``.

    Parameters
    ----------
    shown : pandas.Series or list of pandas.Series
        The label shown with each answer (several series: one row per combination, e.g.
        class and condition).
    named : pandas.Series
        The label each answer named, aligned with ``shown``.
    rows : sequence, optional
        The rows to keep, in this order; labels not shown are left out. Default: every
        label shown, sorted.
    columns : sequence, optional
        The named labels to count, in this order: a label never named gets a column of
        zeros, an answer naming a label not listed is not counted (nor in ``n``).
        Default: every label named, sorted.

    Returns
    -------
    pandas.DataFrame
        Indexed by the shown label(s) (the series' names), one column per named label,
        then ``n``, the answers counted in the row. A row whose answers all name labels
        not in ``columns`` has ``n`` 0 and missing proportions. Empty input gives an
        empty table (with the ``columns`` given, and ``n``).
    """
    counts = pd.crosstab(shown, named)
    if rows is not None or columns is not None:
        counts = counts.reindex(index=None if rows is None else [r for r in rows if r in counts.index],
                                columns=None if columns is None else list(columns), fill_value=0)
    table = counts.div(counts.sum(axis=1), axis=0)
    table["n"] = counts.sum(axis=1)
    return table
