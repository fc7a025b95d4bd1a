"""A report made of sections: :class:`Section` and :func:`write_sections`.

The questionnaire's and the style studies' reports are a list of sections, each tables
written as CSV (with their JSON sidecars), the tables shown (wide ones split into
readable parts) and figures drawn into the report folder; what a report writes and what
its ``tables()`` lists are the same sections, so the figures are drawn only when the
report is written.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from analysis.htmlreport import HtmlReport
from analysis.tables import write_table
from motion_core.infrastructure.docs import fill_doc

__all__ = ["Section", "write_sections"]


@dataclass(frozen=True)
class Section:
    """One part of a report.

    Attributes
    ----------
    heading : str
        The section's heading.
    written : list of analysis.tables.Table
        The tables written as CSV files.
    shown : list of analysis.tables.Table
        The tables shown on the page.
    figures : list of (callable, object, str)
        ``(draw, data, caption)``: ``draw(data, folder, synthetic=...)`` draws the figure
        into the report folder and returns its file name.
    """

    heading: str
    written: list
    shown: list
    figures: list = field(default_factory=list)


@fill_doc
def write_sections(result, out, sections, methods: str, *more: str, timing=None) -> Path:
    """Write a result's report of ``sections`` into ``out``: the sample section (with the
    result's notes and the paragraphs ``more``), the methods paragraph, then each section's
    tables (CSV + JSON sidecar, marked as the result's data are) and figures; returns the
    page's path.

    Parameters
    ----------
    result : analysis.results.AnalysisResult
        The result: its ``title``, ``sample``, ``notes`` and ``synthetic``.
    %(out_report)s
    sections : iterable of Section
        The report's sections, in order.
    methods : str
        The methods paragraph.
    *more : str
        Paragraphs of the sample section after the sample's description.
    %(timing)s
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    report = HtmlReport(result.title, synthetic=result.synthetic)
    report.sample(result.sample, result.notes, *more)
    report.methods(methods)
    for section in sections:
        for table in section.written:
            write_table(table, out, synthetic=result.synthetic)
        figures = [(draw(data, out, synthetic=result.synthetic), caption) for draw, data, caption in section.figures]
        report.section(section.heading, section.shown, figures)
    return report.finish(out, timing)
