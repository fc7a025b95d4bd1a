"""The one base of every study type's result, in the statsmodels way.

An analysis returns a result object that says what it found in three forms: text
(:meth:`AnalysisResult.summary`), tables by name (:meth:`AnalysisResult.tables`, the
same tables its report writes as CSV files) and HTML for a notebook
(:meth:`AnalysisResult._repr_html_`, every text escaped by
:func:`analysis.escaping.html_text`). Each also carries who was analysed
(``sample``), the warnings for the reader (``notes``) and whether its participants are
simulated (``synthetic``: True, False, or a text naming the simulated ones of a mixed
sample); a simulated result says SIMULATED in all three forms. A result of a study's data
folder also writes its report page (:meth:`AnalysisResult.write_report`), under the name
its registration gives (:attr:`AnalysisResult.report_name`); the folder, registration and
timing around it are :func:`analysis.reporting.report_analysis`'s.
"""
from __future__ import annotations

from typing import ClassVar

import pandas as pd

from analysis.escaping import html_text
from analysis.tables import COLUMNS, Column, Table, html_table
from motion_core.infrastructure.docs import fill_doc

#: rows of a table shown in a notebook before it is cut (the CSV files hold them all)
HTML_ROWS = 20


class AnalysisResult:
    """What every result has; a study type's result is a frozen dataclass deriving from it.

    Subclasses have the attributes ``sample`` (:class:`analysis.sample.Sample`, or None for
    a result without participants), ``synthetic`` and ``notes`` and define
    :meth:`summary` and :meth:`tables`; those written as a report from a data folder define
    :attr:`report_name` and :meth:`write_report`.

    Attributes
    ----------
    title : str
        The report page's heading, also the notebook's.
    report_name : str
        The report in words for the withdrawal's listing (``"additivity report"``).
    """

    title: ClassVar[str] = "Analysis"
    report_name: ClassVar[str] = "report"

    def summary(self) -> str:
        """The main results as text."""
        raise NotImplementedError

    def tables(self) -> dict:
        """The result's tables, file name -> :class:`~analysis.tables.Table` (or DataFrame)."""
        raise NotImplementedError

    @fill_doc
    def write_report(self, out, *, timing=None):
        """Write the tables, figures and ``report.html`` into ``out`` (with the sessions'
        display timing when given); returns the report's path.

        Parameters
        ----------
        %(out_report)s
        %(timing)s
        """
        raise NotImplementedError(f"{type(self).__name__} writes no report of its own")

    @property
    def participants(self) -> tuple:
        """Every participant with data (those a withdrawal must find in the report)."""
        sample = getattr(self, "sample", None)
        return tuple(sample.participants) if sample is not None else ()

    @property
    def simulated_label(self) -> str:
        """``""`` for real data, else the words that say the data are simulated."""
        synthetic = getattr(self, "synthetic", False)
        if not synthetic:
            return ""
        return "SIMULATED data (no person took part)" if synthetic is True else str(synthetic)

    def _repr_html_(self) -> str:
        """The title, a SIMULATED banner when so, the sample, the notes, the summary and
        the first rows of each table, every text escaped."""
        parts = [f"<h3>{html_text(self.title)}</h3>"]
        if self.simulated_label:
            parts.append(f"<p style='background:#b00020;color:#fff;padding:.3em .6em;font-weight:bold'>"
                         f"{html_text(self.simulated_label)}</p>")
        sample = getattr(self, "sample", None)
        if sample is not None:
            parts.append(f"<p>{html_text(sample.describe())}</p>")
        parts += [f"<p style='background:#fff3cd;padding:.2em .6em'>{html_text(n)}</p>"
                  for n in getattr(self, "notes", ())]
        parts.append(f"<pre>{html_text(self.summary())}</pre>")
        for name, table in self.tables().items():
            table = table if isinstance(table, Table) else _described(name, table)
            shown = table.data.head(HTML_ROWS)
            cut = len(table.data) - len(shown)
            parts.append(html_table(Table(table.name, table.title, shown, table.extra, shown=table.shown,
                                          notes=table.notes + ((f"{cut} more rows in {name}.csv",) if cut else ()))))
        return "<div>" + "".join(parts) + "</div>"


def _described(name: str, data: pd.DataFrame) -> Table:
    """A bare DataFrame as a :class:`~analysis.tables.Table`, its undocumented columns
    headed by their own names."""
    extra = {c: Column(str(c), str(c), kind="number" if pd.api.types.is_numeric_dtype(data[c]) else "text")
             for c in data.columns if c not in COLUMNS}
    return Table(name, name, data, extra)
