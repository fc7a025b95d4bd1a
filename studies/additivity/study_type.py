"""The additivity study (Etemad 2014, chapter 5) as a study type: ``affectlab additivity
build|run|simulate|analyze|export``, its analysis and export also from a tidy CSV of
ratings (``--csv``)."""
from __future__ import annotations

from studies.study_types import NamedStudyType, option
from motion_core.infrastructure.docs import fill_doc


COLUMNS_OPTION = option(
    "--columns", metavar="SOURCE=TARGET,...",
    help="with --csv: which of the CSV's columns are affectlab's (another tool's export as it is), e.g. "
         "participant=participant_id,slider.response=rating; targets: participant_id, class, condition, regions, "
         "rating, validation_sequence, validation_perceived")


@fill_doc
def ratings_csv(data, csv: bool, columns: str | None):
    """``data`` as the ratings CSV to read: with ``columns``, a
    :class:`~analysis.csv_columns.MappedCSV` carrying the mapping (refused without ``csv``).

    Parameters
    ----------
    %(data_action)s
    csv : bool
        ``data`` is the path of a ratings CSV.
    columns : str or None
        ``--columns`` as typed.
    """
    from analysis.additivity.model import CSV_COLUMNS
    from analysis.csv_columns import MappedCSV, parse_columns
    from motion_core.errors import ParameterError

    if columns is None:
        return data
    if not csv:
        raise ParameterError("--columns maps the columns of a ratings CSV: give it with --csv")
    return MappedCSV(data, parse_columns(columns, CSV_COLUMNS))


class AdditivityStudyType(NamedStudyType):
    """Average walks, substitute limbs, render; ratings of affect per limb combination."""

    name = "additivity"
    help = "the additivity study of Etemad (2014), chapter 5"
    example = "studies/additivity/examples/synthetic.yaml"
    build_help = "average walks, substitute limbs, render the stimuli"
    run_help = "a real PsychoPy session on a built study folder"
    analyze_help = "tables, figures 5.5-5.9 and an HTML report"
    participants = 25
    rows = "ratings"
    schemas = {"additivity": "the additivity study (chapter 5)"}
    options = {
        "analyze": (
            option("--csv", action="store_true",
                   help="DATA is a tidy CSV of ratings (see analysis.additivity.model.from_csv)"),
            option("--withdrawn-from", metavar="DATA_DIR",
                   help="with --csv: refuse ratings of participants withdrawn from this study's data folder "
                        "(default: the CSV's folder)"),
            COLUMNS_OPTION),
        "export": (
            option("--csv", action="store_true", help="DATA is a tidy CSV of ratings"),
            COLUMNS_OPTION,
            option("--value", default="normalized", choices=("normalized", "rating"),
                   help="what the wide table and the SPSS file hold per class x condition (default normalized)"),
            option("--free-text", action="store_true",
                   help="include typed answers to the post-session questions; left out by default")),
    }

    config_model = ".config:AdditivityStudy"
    loader = ".config:load_additivity"
    builder = ".build:build_study"
    simulator = ".simulate:simulate_sessions"
    observer_answers, observer_model = ".simulate:observer_answers", ".simulate:ObserverModel"
    compute = "analysis.additivity.report:compute_additivity"
    exporter = "analysis.export:additivity_export"
    built = "built {stimuli} stimuli in {out} (study.yaml, manifest.json, build_report.md, contact_sheet.png)"

    @fill_doc
    def analyze(self, data, out, *, overwrite=False, csv=False, withdrawn_from=None, columns=None):
        """The additivity analysis (:func:`analysis.additivity.report.analyze`) of ``data``,
        its report written into ``out``; returns the result.

        Parameters
        ----------
        %(data_action)s
        %(out_report)s
        %(overwrite_report)s
        csv : bool, default False
            ``data`` is the path of a tidy ratings CSV.
        withdrawn_from : str or Path, optional
            With ``csv``: the data folder whose tombstones the CSV is checked against; default
            the CSV's own folder.
        columns : str, optional
            With ``csv``: ``SOURCE=TARGET,...``, which of the CSV's columns are affectlab's
            (:func:`analysis.csv_columns.parse_columns`).
        """
        from analysis.additivity.report import analyze

        data = ratings_csv(data, csv, columns)
        # a ratings CSV (--csv) is read as a path; a data folder comes read once
        return analyze(data, out, csv=csv, withdrawn_from=withdrawn_from, overwrite=overwrite)

    @fill_doc
    def analysis_summary(self, result, out):
        """The lines ``analyze`` prints.

        Parameters
        ----------
        %(result_summary)s
        """
        s = result.sample
        return "\n".join([f"analysed {s.n_included} of {len(s.participants)} participants (excluded by validation: "
                          f"{', '.join(sorted(s.excluded)) or 'none'}); report: {out}/report.html"]
                         + [f"warning: {note}" for note in result.notes])

    @fill_doc
    def export(self, data, *, csv=False, value="normalized", free_text=False, columns=None):
        """The additivity export (:func:`analysis.export.additivity_export`) of ``data`` (an
        :class:`analysis.export.Export`).

        Parameters
        ----------
        %(data_action)s
        csv : bool, default False
            ``data`` is the path of a tidy ratings CSV, checked against the tombstones of
            its home folder (:func:`consent.outputs.home_of`).
        value : {"normalized", "rating"}, default "normalized"
            What the wide table holds per class and condition.
        free_text : bool, default False
            Include the typed answers to the post-session questions.
        columns : str, optional
            With ``csv``: ``SOURCE=TARGET,...`` (:func:`analysis.csv_columns.parse_columns`).
        """
        from analysis.datafolder import DataFolder
        from analysis.export import additivity_export
        from consent.outputs import home_of

        data = ratings_csv(data, csv, columns)
        # a ratings CSV is checked against the tombstones of its own folder, as analyze does
        folder = DataFolder(home_of(data, csv=True)) if csv else data
        return additivity_export(folder, ratings_csv=data if csv else None, value=value, free_text=free_text)


STUDY_TYPE = AdditivityStudyType()
