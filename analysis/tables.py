"""The analysis's tables: documented columns, CSV files with JSON sidecars, HTML.

Every column an analysis table may hold is described once in :data:`COLUMNS` (header
shown in reports, description, unit, kind). :func:`write_table` writes a tidy CSV (code
names as headers, spreadsheet-safe cells) and beside it a JSON sidecar that documents
each column and says whether the data are simulated; :func:`html_table` renders the
same table for a report with the human headers, ``–`` for missing values (explained
below the table), confidence intervals beside their estimate, and every value escaped.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from motion_core.errors import ParameterError
from motion_core.infrastructure.storage import replace_file

from analysis.escaping import html_text, spreadsheet_safe
from motion_core.infrastructure.docs import fill_doc

MISSING = "–"
MISSING_NOTE = f"{MISSING}: not estimable from these data or not applicable to this row."


@dataclass(frozen=True)
class Column:
    """One documented column.

    ``kind`` decides how a report prints it: ``text``, ``int``, ``number`` (3
    decimals), ``percent`` (1 decimal), ``p`` (``< 0.001`` below that), ``bool``
    (yes/no)."""

    header: str
    description: str
    unit: str = ""
    kind: str = "number"


def _c(header, description, unit="", kind="number"):
    return Column(header, description, unit, kind)


COLUMNS: dict[str, Column] = {
    # identifiers and design
    "participant_id": _c("Participant", "pseudonymous participant id", kind="text"),
    "class": _c("Class", "affect or style class rated (or 'all' for a two-way test)", kind="text"),
    "theme": _c("Theme", "style theme of the synthesised stimuli", kind="text"),
    "condition": _c("Condition", "limb regions with affective motion (H head, T torso, A arms, L legs), "
                                 "or neutral / full", kind="text"),
    "sequence": _c("Sequence shown", "the average walk shown in the validation block", kind="text"),
    "n_limbs": _c("Regions", "number of regions with affective motion", "regions", "int"),
    "k": _c("Features k", "number of top-ranked features added", "features", "int"),
    "w": _c("Weight w", "weight of the added features (negative: inverted)"),
    "test": _c("Test", "the statistical test", kind="text"),
    "design": _c("Design", "between: ratings treated as independent (the thesis); within: repeated measures",
                 kind="text"),
    "effect": _c("Effect", "the tested term of the model", kind="text"),
    "capped": _c("Capped at 1", "calculated ratings capped at 1 (Etemad 2014, Eq. 5.2)", kind="bool"),
    # descriptive
    "mean": _c("Mean", "mean rating (normalized ratings are on 0..1)"),
    "sd": _c("SD", "standard deviation"),
    "se": _c("SE", "standard error of the mean (SD / sqrt(n))"),
    "n": _c("n", "number of ratings or participants averaged", kind="int"),
    "mean_ci_low": _c("Mean 95% CI low", "lower bound of the 95% confidence interval of the mean (t)"),
    "mean_ci_high": _c("Mean 95% CI high", "upper bound of the 95% confidence interval of the mean (t)"),
    "perceived": _c("Perceived", "mean normalized rating of the multi-region stimulus"),
    "perceived_se": _c("Perceived SE", "its standard error"),
    "predicted": _c("Calculated", "sum of the single-region mean ratings (capped at 1 when 'capped')"),
    "predicted_se": _c("Calculated SE", "Pythagorean sum of the single-region SEs"),
    "difference": _c("Calculated − perceived", "calculated minus perceived rating"),
    "predicted_capped": _c("Calculated, capped", "the calculated rating capped at 1"),
    "difference_capped": _c("Capped − perceived", "calculated rating capped at 1 minus perceived rating"),
    # tests
    "F": _c("F", "F statistic"),
    "chi2": _c("χ²", "likelihood-ratio statistic (2 Δ log-likelihood)"),
    "t": _c("t", "t statistic"),
    "df": _c("df", "degrees of freedom", kind="int"),
    "df1": _c("df (effect)", "degrees of freedom of the effect", kind="int"),
    "df2": _c("df (error)", "degrees of freedom of the error term", kind="int"),
    "p": _c("p", "p-value used for inference (corrected where a correction is named)", kind="p"),
    "p_uncorrected": _c("p (uncorrected)", "p-value without a sphericity correction", kind="p"),
    "correction": _c("Correction", "sphericity correction applied to p", kind="text"),
    "epsilon": _c("ε (GG)", "Greenhouse-Geisser epsilon"),
    "effect_size": _c("Effect size", "effect size of the test; the measure is named beside it"),
    "effect_size_measure": _c("Measure", "which effect size", kind="text"),
    "icc": _c("ICC", "intraclass correlation of the participant intercept (a random intercept alone)"),
    "converged": _c("Converged", "the mixed model's optimiser converged; a model that did not is not used "
                                 "for inference", kind="bool"),
    "random_effects": _c("Random effects", "the participant random-effects structure of the fit used (the "
                                           "richest that converged)", kind="text"),
    "optimizer": _c("Optimizer", "the optimizer of each model's fit used (statsmodels MixedLM.fit method)",
                    kind="text"),
    "model": _c("Model", "the fixed effects of the fit: condition, or intercept only (the null model)", kind="text"),
    "structure": _c("Structure", "the random-effects structure tried", kind="text"),
    "llf": _c("Log-likelihood", "maximum log-likelihood reached (ML)"),
    "outcome": _c("Outcome", "what came of the fit", kind="text"),
    "sphericity_W": _c("Mauchly's W", "Mauchly's test of sphericity: W"),
    "sphericity_p": _c("p (Mauchly)", "Mauchly's test of sphericity: p", kind="p"),
    "sphericity": _c("Sphericity", "Mauchly's test's conclusion and the correction it led to", kind="text"),
    "note": _c("Note", "what limits this row", kind="text"),
    # additivity
    "n_conditions": _c("Conditions", "number of multi-region conditions", kind="int"),
    "n_participants": _c("Participants", "number of participants", kind="int"),
    "rho": _c("ρ", "Pearson correlation of calculated and perceived ratings"),
    "rho_ci_low": _c("ρ 95% CI low", "Fisher-z 95% confidence interval of rho, lower bound"),
    "rho_ci_high": _c("ρ 95% CI high", "Fisher-z 95% confidence interval of rho, upper bound"),
    "rho_p": _c("p (ρ)", "p-value of rho (t test, n_conditions − 2 df)", kind="p"),
    "r_squared": _c("R²", "coefficient of determination of the regression"),
    "slope": _c("Slope", "regression of perceived on calculated: slope"),
    "slope_ci_low": _c("Slope 95% CI low", "95% CI of the slope (t), lower bound"),
    "slope_ci_high": _c("Slope 95% CI high", "95% CI of the slope (t), upper bound"),
    "intercept": _c("Intercept", "regression of perceived on calculated: intercept"),
    "intercept_ci_low": _c("Intercept 95% CI low", "95% CI of the intercept (t), lower bound"),
    "intercept_ci_high": _c("Intercept 95% CI high", "95% CI of the intercept (t), upper bound"),
    "C": _c("C", "additivity offset: mean over conditions of calculated − perceived (Eq. 5.2)"),
    "C_se": _c("SE (C)", "standard error of C over conditions (the thesis's)"),
    "C_ci_low": _c("C 95% CI low", "95% CI of C over conditions (t, n_conditions − 1 df), lower bound"),
    "C_ci_high": _c("C 95% CI high", "95% CI of C over conditions (t, n_conditions − 1 df), upper bound"),
    "C_participants": _c("C (participants)", "mean of the participants' own offsets (repeated design)"),
    "C_participants_se": _c("SE (C, participants)", "standard error of C over participants"),
    "C_participants_ci_low": _c("C (participants) 95% CI low", "95% CI over participants (t), lower bound"),
    "C_participants_ci_high": _c("C (participants) 95% CI high", "95% CI over participants (t), upper bound"),
    "d_z": _c("d_z", "Cohen's d_z of the participants' offsets against 0 (mean / SD)"),
    # display timing
    "session": _c("Session", "session number", kind="int"),
    "setting": _c("Setting", "where the session ran: 'lab' (the PsychoPy runner) or 'online (PLATFORM)' "
                  "(affectlab online serve; the platform the participant came from)", kind="text"),
    "browser": _c("Browser", "an online session's browser, its system and device (from its user agent, by "
                  "ua-parser; '(touch)': a touch screen); empty in the lab", kind="text"),
    "window": _c("Window", "an online session's browser window in CSS pixels, and its device pixel ratio; empty in "
                 "the lab", kind="text"),
    "measured_hz": _c("Measured rate", "frame rate measured at the start of the session", "Hz"),
    "nominal_hz": _c("Nominal rate", "the monitor's nominal refresh (display.monitor.refresh_hz)", "Hz"),
    "timing_warnings": _c("Timing warnings", "warnings the runner gave before the first trial", kind="int"),
    "trials": _c("Trials", "trials with timing recorded", kind="int"),
    "dropped_frames": _c("Dropped frames", "stimulus frames a late flip skipped, over the session",
                         "frames", "int"),
    "dropped_frames_max": _c("Most in one trial", "the most dropped frames in one trial", "frames", "int"),
    "keyboard_backend": _c("Keyboard", "the keyboard backend that timed the answers (session header "
                           "clock.keyboard_backend; 'not recorded' in older sessions)", kind="text"),
    "autopilot": _c("Autopilot", "how the autopilot answered the session ('no': a person answered)", kind="text"),
    "refreshes": _c("Refreshes", "refreshes drawn during trials, estimated as answer time over mean frame interval",
                    "frames", "int"),
    "dropped_percent": _c("Dropped (%)", "dropped frames as a share of the refreshes drawn", "%", "percent"),
    "trials_with_drops": _c("Trials with drops", "trials that dropped at least one frame", kind="int"),
    "repeated_frames": _c("Repeated frames", "stimulus frames shown more refreshes than planned, over the session "
                          "(empty: not recorded)", "frames", "int"),
    "repeated_frames_max": _c("Most repeated in a trial", "the most repeated frames in one trial", "frames", "int"),
    "timed_out": _c("Timed out", "trials with no answer by their deadline (not analysed)", kind="int"),
    "repeats": _c("Repeats", "timed-out trials shown again at the end of their block", kind="int"),
    # assumption checks
    "analysis": _c("Analysis", "the analysis whose assumption is checked", kind="text"),
    "check": _c("Check", "the assumption and its test", kind="text"),
    "statistic": _c("Statistic", "the test statistic (Shapiro-Wilk W, Mauchly's W)"),
    "conclusion": _c("Conclusion", "what follows for the analysis", kind="text"),
}


@dataclass(frozen=True)
class Table:
    """A named, titled, tidy table and the documentation of its columns.

    ``extra`` documents columns that depend on the data (e.g. one column per class of
    a confusion matrix); every other column must be in :data:`COLUMNS`. ``shown``
    names the columns a report shows (default: all; the CSV always has all)."""

    name: str
    title: str
    data: pd.DataFrame
    extra: dict = field(default_factory=dict)
    notes: tuple = ()
    shown: tuple = ()

    def column(self, name) -> Column:
        """The documentation of column ``name``: the table's own (``extra``) or the shared one.

        Parameters
        ----------
        name : str
            A column of the table.

        Raises
        ------
        ParameterError
            If neither documents ``name`` (every column written must be documented).
        """
        if name in self.extra:
            return self.extra[name]
        if name not in COLUMNS:
            raise ParameterError(f"table {self.name!r}: column {name!r} is not documented in analysis.tables")
        return COLUMNS[name]


def choice_columns(classes, what: str, *, percent: bool = False) -> dict:
    """Documentation of one column per chosen class (confusion and validation tables):
    proportions, or percentages with ``percent``.

    Parameters
    ----------
    classes : iterable
        The classes that can be chosen; each becomes a column named ``str(class)``.
    what : str
        What each column holds, before the class (``"proportion of answers naming"``).
    percent : bool, default False
        Percentages (unit ``%``) instead of proportions.
    """
    return {str(c): Column(str(c), f"{what} {c}", "%" if percent else "", "percent" if percent else "number")
            for c in classes}


@fill_doc
def write_table(table: Table, folder, *, synthetic: bool) -> Path:
    """Write ``<name>.csv`` (spreadsheet-safe, no index) and ``<name>.json`` (title,
    ``synthetic``, and per column its description, unit and report header) into
    ``folder``, each atomically. Returns the CSV's path.

    Parameters
    ----------
    table : Table
        The table and its column documentation.
    folder : str or Path
        The report (or export) folder, existing.
    %(synthetic)s
    """
    folder = Path(folder)
    sidecar = {"table": table.name, "title": table.title, "synthetic": bool(synthetic),
               **({"simulated_participants": synthetic} if isinstance(synthetic, str) else {}),
               "columns": {str(c): {"header": table.column(c).header, "description": table.column(c).description,
                                    "unit": table.column(c).unit} for c in table.data.columns},
               "missing": "empty cell", "notes": list(table.notes)}
    data = table.data.copy()
    for c in data.columns:  # counts and degrees of freedom stay whole numbers beside missing values
        if table.column(c).kind == "int" and pd.api.types.is_float_dtype(data[c]):
            finite = data[c].dropna()
            if (finite == finite.round()).all():
                data[c] = data[c].astype("Int64")
    csv_path = folder / f"{table.name}.csv"
    write_text_atomic(csv_path, spreadsheet_safe(data).to_csv(index=False))
    write_text_atomic(folder / f"{table.name}.json", json.dumps(sidecar, indent=2, ensure_ascii=False) + "\n")
    return csv_path


def write_text_atomic(path: Path, text: str) -> None:
    """Replace ``path`` with ``text`` atomically and durably (a reader never sees half a
    table), readable by everyone as a report is: :func:`motion_core.infrastructure.storage.replace_file`
    with mode 0644.

    Parameters
    ----------
    path : Path
        The file replaced (or created).
    text : str
        Its new contents, written as UTF-8.
    """
    replace_file(path, text, mode=0o644)


def format_value(value, kind: str) -> str:
    """A cell's text in a report (not yet escaped).

    Parameters
    ----------
    value : object
        The cell; None, NaN and ``pd.NA`` are missing (``–``).
    kind : {"number", "int", "percent", "p", "bool", "text"}
        How to print it (:class:`Column`).

    Examples
    --------
    >>> format_value(0.00001, "p"), format_value(0.0432, "p"), format_value(float("nan"), "number")
    ('< 0.001', '0.043', '–')
    >>> format_value(104.123, "number"), format_value(True, "bool"), format_value(13.0, "int")
    ('104.12', 'yes', '13')
    """
    if value is None or (isinstance(value, float) and math.isnan(value)) or value is pd.NA:
        return MISSING
    if kind == "text":
        return str(value)
    if kind == "bool":
        return "yes" if bool(value) else "no"
    try:
        v = float(value)
    except (TypeError, ValueError):
        return str(value)
    if kind == "int" and v.is_integer():
        return str(int(v))
    if kind == "p":
        return "< 0.001" if v < 0.001 else f"{v:.3f}"
    if kind == "percent":
        return f"{v:.1f}"
    return f"{v:.3f}" if abs(v) < 100 else f"{v:.2f}"


def _cells(table: Table):
    """Header and cell texts of the shown columns, each ``x``, ``x_ci_low``,
    ``x_ci_high`` triple in one column ``x [95% CI]``; a text column empty in every
    row (e.g. ``note`` when nothing limits any row) is left out."""
    data = table.data
    names = [str(c) for c in (table.shown or data.columns)]
    merged = {n for n in names if f"{n}_ci_low" in names and f"{n}_ci_high" in names}
    shown = [n for n in names if not any(n in (f"{m}_ci_low", f"{m}_ci_high") for m in merged)
             and not (table.column(n).kind == "text" and (data[n].isna() | data[n].astype(str).eq("")).all())]
    headers = [table.column(n).header + (" [95% CI]" if n in merged else "") for n in shown]
    rows, missing = [], False
    for _, r in data.iterrows():
        row = []
        for n in shown:
            col = table.column(n)
            text = format_value(r[n], col.kind)
            missing |= text == MISSING
            if n in merged and text != MISSING:
                text += f" [{format_value(r[f'{n}_ci_low'], col.kind)}, {format_value(r[f'{n}_ci_high'], col.kind)}]"
            row.append(text)
        rows.append(row)
    return headers, rows, missing


def html_table(table: Table) -> str:
    """The table as an HTML ``<table>`` with its title as caption; notes (and the
    meaning of ``–`` where a value is missing) below it. Every text is escaped.

    Parameters
    ----------
    table : Table
        The table; its ``shown`` columns (all by default) are printed.
    """
    headers, rows, missing = _cells(table)
    head = "".join(f"<th>{html_text(h)}</th>" for h in headers)
    body = "".join("<tr>" + "".join(f"<td>{html_text(c)}</td>" for c in row) + "</tr>" for row in rows)
    notes = list(table.notes) + ([MISSING_NOTE] if missing else [])
    foot = "".join(f"<p class='note'>{html_text(n)}</p>" for n in notes)
    return (f"<table class='t'><caption>{html_text(table.title)}</caption><thead><tr>{head}</tr></thead>"
            f"<tbody>{body}</tbody></table>{foot}")
