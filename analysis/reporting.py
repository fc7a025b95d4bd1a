"""The one driver from a study's data folder to its report, for every study type.

Each study type computes its result from a :class:`~analysis.datafolder.DataFolder`
(``compute_additivity``, ``compute_style``, ``compute_translation_perception``,
``compute_questionnaire``: ``compute(data, **options) -> AnalysisResult``) and writes its
own page (:meth:`analysis.results.AnalysisResult.write_report`); what is around that is the
same for all and lives here once (:func:`report_analysis`): the report folder's guard
(:func:`analysis.htmlreport.report_folder`: checked before anything is read, an earlier
report replaced or put back), the registration of the report in the data folder for a
later withdrawal (:func:`consent.outputs.report_registered`) and the sessions' display
timing.
"""
from __future__ import annotations

from consent.outputs import report_registered

from analysis.balance import reported
from analysis.datafolder import DataFolder
from analysis.htmlreport import report_folder
from analysis.results import AnalysisResult


@report_folder
def report_analysis(data, out, compute, *, made_from=None, **options) -> AnalysisResult:
    """Compute a study type's result from ``data`` and write its report into ``out``.

    Parameters
    ----------
    data : DataFolder or str or Path
        The study's data folder; its registry lists the report (for a ratings CSV, the
        folder whose tombstones it is checked against: :func:`consent.outputs.home_of`).
    out : str or Path
        The report folder: new, empty or an earlier report (replaced when the analysis is
        complete, put back if it fails); any folder with ``overwrite=True``.
    compute : callable
        ``compute(data, **options) -> AnalysisResult``, e.g.
        :func:`analysis.additivity.report.compute_additivity`.
    made_from : str or Path, optional
        What the result was computed from when not the sessions of ``data`` (a ratings
        CSV): registered as the report's source, and the report has no display timing.
    overwrite : bool
        Write into a folder of other things (see :func:`analysis.htmlreport.report_folder`).
    **options
        Passed to ``compute``.

    Returns
    -------
    AnalysisResult
        What ``compute`` returned, its report written and registered.

    See Also
    --------
    analysis.datafolder.DataFolder : the data folder, each file read once.
    analysis.results.AnalysisResult : the base of every result.
    """
    data = DataFolder.of(data)
    result = with_pilot_note(compute(data, **options), data)
    with report_registered(data.path, out, result.report_name, result.participants, source=made_from), \
            reported(data if made_from is None else None):   # the page's counterbalancing section
        result.write_report(out, timing=None if made_from is not None else data.display_timing)
    return result


def with_pilot_note(result: AnalysisResult, data: DataFolder) -> AnalysisResult:
    """``result`` with a note (first on the page, printed by ``analyze``) naming its
    participants whose sessions the autopilot answered: real sessions of a pilot, which no
    person answered (:attr:`analysis.datafolder.DataFolder.piloted`).

    Parameters
    ----------
    result : AnalysisResult
        A study type's result (a dataclass with ``notes``).
    data : DataFolder
        The data folder it was computed from.
    """
    import dataclasses

    piloted = sorted(set(result.participants) & data.piloted)
    if not piloted or not hasattr(result, "notes"):
        return result
    shown = ", ".join(piloted[:5]) + (f" and {len(piloted) - 5} more" if len(piloted) > 5 else "")
    note = (f"The autopilot answered the sessions of {len(piloted)} of {len(result.participants)} participants "
            f"({shown}): a pilot of the study, not a person's data; do not report them as findings.")
    return dataclasses.replace(result, notes=(note, *result.notes))
