"""Export of study data for SPSS, jamovi and R users.

Three formats of the same data:

* ``long`` - the tidy table, one row per answer (CSV);
* ``wide`` - one row per participant, one column per cell of the design (CSV);
* ``sav`` - the wide table as an SPSS file (pyreadstat) with variable labels (what
  each column holds, in words), value labels (coded columns such as ``included``,
  ``gender`` and a questionnaire's choices) and measures (nominal, ordinal, scale).

A wide CSV gets its codebook beside it (``NAME.codebook.csv``: variable, question,
code, label), since a CSV cannot carry the labels of its coded columns. The format
follows the file's extension (``.sav``: SPSS, else the long CSV) unless given; a format
that contradicts the extension (SPSS into ``.csv``, a CSV into ``.sav``) is refused.

:func:`additivity_export`, :func:`style_export` and :func:`questionnaire_export` build an
:class:`Export` from a study's data (its tables, or its :class:`~analysis.datafolder.DataFolder`); :func:`write_export` writes it in one of the formats. CSV cells are made
spreadsheet-safe (:mod:`analysis.escaping`); no existing file is overwritten unless
asked.

Exports of one study can be merged: every code comes from what the study defines
(:func:`gender_codes`, :func:`choice_order`, :func:`group_order`, the validation block's
choices), never from who took part. Every row says whether its participant is simulated
(``simulated``, from the session files) and the file says it too
(:attr:`Export.file_label`: the .sav's file label, the codebook's first row). A text
longer than SPSS holds is split, with a warning (:mod:`analysis.spss_limits`).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from motion_core._checks import check_option
from motion_core.errors import ParameterError, StorageError
from motion_core.infrastructure.storage import describe_os_error

from analysis.datafolder import DataFolder
from analysis.escaping import spreadsheet_safe
from analysis.spss_limits import SpssLimitWarning, code_text, spss_ready, variable_name  # noqa: F401 (SpssLimitWarning: what write_export warns)
from analysis.tables import write_text_atomic

FORMATS = ("long", "wide", "sav")


@dataclass(frozen=True)
class Export:
    """The long and wide tables of a study and the labels of the wide table's columns.

    Attributes
    ----------
    long : DataFrame
        One row per answer.
    wide : DataFrame
        One row per participant; column names are valid SPSS variable names.
    labels : dict
        Wide column -> its label in words.
    value_labels : dict
        Wide column -> {code: label} for coded columns.
    measures : dict
        Wide column -> SPSS measure (``nominal``, ``ordinal`` or ``scale``); columns not
        listed are nominal when coded or text, else scale.
    """

    long: pd.DataFrame
    wide: pd.DataFrame
    labels: dict
    value_labels: dict = field(default_factory=dict)
    measures: dict = field(default_factory=dict)

    def measure(self, column: str) -> str:
        """The SPSS measure of a wide column: as :attr:`measures` gives it, else
        ``nominal`` for a coded or text column and ``scale`` for a number.

        Parameters
        ----------
        column : str
            A column of :attr:`wide`.
        """
        if column in self.measures:
            return self.measures[column]
        numeric = pd.api.types.is_numeric_dtype(self.wide[column])
        return "nominal" if column in self.value_labels or not numeric else "scale"

    @property
    def file_label(self) -> str:
        """Whether the participants are simulated, in words (from the ``simulated``
        column; empty when not known, e.g. ratings from a CSV): the .sav's file label and
        the codebook's first row. At most 64 bytes, SPSS's file label."""
        return simulated_label(self.wide["simulated"]) if "simulated" in self.wide.columns else ""

    def codebook(self) -> pd.DataFrame:
        """Every wide column with its label (``question``) and, for a coded column, one
        row per code: ``variable``, ``question``, ``code``, ``label``, ``measure``; first
        a row ``(file)`` with :attr:`file_label` when it is known."""
        rows = [{"variable": "(file)", "question": self.file_label, "code": "", "label": "", "measure": ""}] \
            if self.file_label else []
        for column in self.wide.columns:
            base = {"variable": column, "question": self.labels.get(column, "")}
            codes = self.value_labels.get(column, {})
            rows += [{**base, "code": code_text(code), "label": label,
                      "measure": self.measure(column)} for code, label in codes.items()] or [
                {**base, "code": "", "label": "", "measure": self.measure(column)}]
        return pd.DataFrame(rows, columns=["variable", "question", "code", "label", "measure"])


def simulated_label(simulated) -> str:
    """The file label of a table whose ``simulated`` column (1/0 per participant) is
    ``simulated``: :attr:`Export.file_label`, also as a purge rewrites it
    (:mod:`consent.purge`).

    Parameters
    ----------
    simulated : sequence of int
        The ``simulated`` column, 1 (simulated) or 0 per participant.
    """
    n, k = len(simulated), int(pd.to_numeric(pd.Series(simulated)).sum())
    who = f"{n} participant{'' if n == 1 else 's'}"
    if n and k == n:
        return f"SYNTHETIC: simulated data ({who}, all simulated)"
    return f"MIXED: {k} of {who} simulated (column simulated)" if k else f"real data ({who}, none simulated)"




def _wide(long: pd.DataFrame, cells: list, value: str, describe) -> tuple:
    """Pivot ``long`` to one row per participant and one column per combination of
    ``cells`` (mean of ``value``); returns the table and the column labels."""
    pivot = long.pivot_table(index="participant_id", columns=cells, values=value, aggfunc="mean", sort=True)
    names, labels = [], {}
    for key in pivot.columns:
        key = key if isinstance(key, tuple) else (key,)
        name = variable_name(" ".join(str(k) for k in key), names)
        names.append(name)
        labels[name] = describe(*key)
    pivot.columns = names
    return pivot.reset_index(), labels


#: the codes of ``simulated``
SIMULATED_LABELS = {0: "real participant", 1: "simulated participant (SYNTHETIC)"}


def gender_codes(given=()) -> dict:
    """Gender -> code: the participant field's allowed values (:data:`consent.registry.GENDERS`)
    numbered in their order, the same in every export of every study whoever took part;
    a value the field does not allow (a hand-edited ``participants.tsv``) follows, in
    sorted order. ``n/a`` has no code (missing).

    Parameters
    ----------
    given : iterable of str, default ()
        The genders the participants gave; those the field does not allow are coded after
        the allowed ones.

    Examples
    --------
    >>> gender_codes()
    {'female': 1, 'male': 2, 'non-binary': 3, 'other': 4, 'prefer not to say': 5}
    """
    from consent.registry import GENDERS

    extra = sorted({str(g) for g in given} - set(GENDERS) - {"n/a", "", "nan"})
    return {g: k + 1 for k, g in enumerate([*GENDERS, *extra])}


def _with_participants(wide: pd.DataFrame, labels: dict, values: dict, demographics, simulated=None) -> tuple:
    """Add ``included`` (1/0, when ``values`` has it), ``simulated`` (1/0, when
    ``simulated`` maps ids to it) and, when known, ``age`` and ``gender`` (coded by
    :func:`gender_codes`) beside the participant id; returns the table, its column labels
    and its value labels."""
    front = pd.DataFrame({"participant_id": wide["participant_id"]})
    value_labels = {}
    if "included" in values:
        front["included"] = wide["participant_id"].map(values["included"]).astype(int)
        value_labels["included"] = {1: "included", 0: "excluded (failed validation)"}
    if simulated is not None:
        front["simulated"] = wide["participant_id"].map(lambda pid: int(bool(simulated.get(pid, False))))
        value_labels["simulated"] = dict(SIMULATED_LABELS)
    meta = {"participant_id": "participant id", "included": "included in the analysis",
            "simulated": "simulated participant (the session file says synthetic)"}
    if demographics is not None and not demographics.empty:
        d = demographics.drop_duplicates("participant_id").set_index("participant_id")
        front["age"] = wide["participant_id"].map(d["age"]).astype(float)
        codes = gender_codes(d["gender"].dropna())
        front["gender"] = wide["participant_id"].map(d["gender"]).map(codes).astype(float)
        value_labels["gender"] = {float(v): str(g) for g, v in codes.items()}
        meta.update(age="age (years)", gender="gender")
    out = pd.concat([front, wide.drop(columns="participant_id")], axis=1)
    return out, {**{k: v for k, v in meta.items() if k in out.columns}, **labels}, value_labels


def _long_marked(long: pd.DataFrame, simulated) -> pd.DataFrame:
    """``long`` with ``simulated`` (1/0) per row, when known."""
    if simulated is not None:
        long["simulated"] = long["participant_id"].map(lambda pid: int(bool(simulated.get(pid, False))))
    return long


def additivity_export(data, *, excluded: dict | None = None, demographics=None, value: str = "normalized",
                      validation_choices=None, items=None, free_text: bool = False, simulated=None,
                      ratings_csv=None) -> Export:
    """The additivity study's answers for export.

    Parameters
    ----------
    data : AdditivityData or DataFolder
        :func:`analysis.additivity.model.from_sessions` or ``from_csv``; or a study's data
        folder, whose answers, exclusions, demographics, validation choices, post-session
        items and simulated flags are then read from it (each file once), or with
        ``ratings_csv`` the answers of that tidy ratings CSV, checked against its tombstones.
    excluded : dict
        Participant id -> reason (:func:`analysis.additivity.model.validation_failures`);
        required unless ``data`` is a data folder.
    demographics : DataFrame, optional
        ``participants.tsv`` (:func:`analysis.sessions.read_participants`).
    value : {"normalized", "rating"}
        What the wide table holds per class x condition.
    validation_choices : list, optional
        The validation block's choices in the study's order (the session headers'
        ``choice_blocks``), which code the validation answers; without them, the
        classes answered, sorted.
    items : QuestionnaireData, optional
        The post-session questionnaire's answers (:func:`analysis.questionnaire.answers.from_sessions`),
        one column each; typed text only with ``free_text``.
    free_text : bool, default False
        Export the typed text of the post-session items too (left out by default: it may
        name people).
    simulated : dict, optional
        Participant id -> simulated (:attr:`analysis.datafolder.DataFolder.synthetic_participants`).
    ratings_csv : str or Path, optional
        With a data folder as ``data``: export the answers of this tidy ratings CSV,
        checked against the folder's tombstones, instead of its sessions.

    Returns
    -------
    Export
        ``long``: ``participant_id``, ``class``, ``condition``, ``n_limbs``, ``rating``
        (scale units), ``normalized`` (Eq. 5.1, 0..1), ``included``, ``exclusion``
        (and ``simulated``); ``wide``: ``participant_id``, ``included``, ``simulated``,
        ``age``, ``gender``, one ``validation_CLASS`` per average walk shown (the class
        named, coded), one column per class and condition, then one per post-session item.
    """
    from analysis.additivity.model import normalise

    check_option("value", value, ("normalized", "rating"))
    if isinstance(data, DataFolder):
        data, found = _additivity_folder(data, ratings_csv)
        return additivity_export(data, value=value, free_text=free_text, **found)
    long = normalise(data.ratings.astype({"participant_id": str}))
    long["included"] = ~long["participant_id"].isin(excluded)
    long["exclusion"] = long["participant_id"].map(lambda pid: excluded.get(pid, ""))
    what = "normalized rating (Etemad 2014, Eq. 5.1)" if value == "normalized" else "rating"
    wide, labels = _wide(long, ["class", "condition"], value, lambda cls, cond: f"{cls}, {cond}: {what}")
    value_labels, measures = {}, {}
    if not data.validation.empty:
        answers, more_labels, value_labels = _validation_columns(data.validation, validation_choices, list(labels))
        wide = wide[["participant_id"]].merge(answers, on="participant_id", how="left").merge(wide, on="participant_id")
        labels = {**more_labels, **labels}
    if items is not None:
        _, answers, more_labels, more_codes, measures = _item_columns(items, free_text, list(labels))
        wide = wide.merge(answers, on="participant_id", how="left")
        labels, value_labels = {**labels, **more_labels}, {**value_labels, **more_codes}
    included = dict(zip(long["participant_id"], long["included"]))
    wide, labels, more = _with_participants(wide, labels, {"included": included}, demographics, simulated)
    return Export(_long_marked(long.reset_index(drop=True), simulated), wide, labels, {**more, **value_labels},
                  measures)


def _additivity_folder(folder: DataFolder, ratings_csv=None) -> tuple:
    """The answers of an additivity data folder (or of a ratings CSV checked against it)
    and what the study defines, from the session headers: ``(data, keywords)`` for
    :func:`additivity_export`."""
    from analysis.additivity.model import validation_failures
    from analysis.additivity.report import read_additivity
    from analysis.questionnaire.report import post_session_answers

    loaded = read_additivity(folder, ratings_csv=ratings_csv)
    found = {"excluded": validation_failures(loaded.data.validation), "demographics": loaded.demographics}
    if ratings_csv is None:
        choice_blocks = folder.header_descriptions("choice_blocks")
        found.update(validation_choices=list(dict.fromkeys(c for choices in choice_blocks.values() for c in choices)),
                     items=post_session_answers(folder), simulated=folder.synthetic_participants)
    return loaded.data, found


def _validation_columns(validation: pd.DataFrame, choices, taken: list) -> tuple:
    """One column per average walk shown (``validation_CLASS``): the class the participant
    named, coded 1..k by the validation block's ``choices`` in the study's order (answers
    it does not list follow, sorted), so the codes are the study's, whoever took part.
    Returns the table (with ``participant_id``), the column labels and the value labels."""
    val = validation.astype({"participant_id": str, "sequence": str, "perceived": str})
    defined = [str(c) for c in choices or []]
    order = defined + sorted((set(val["sequence"]) | set(val["perceived"])) - set(defined))
    codes = {c: float(k + 1) for k, c in enumerate(order)}
    table = val.assign(code=val["perceived"].map(codes)).pivot_table(
        index="participant_id", columns="sequence", values="code", aggfunc="first")
    shown = [c for c in order if c in table.columns]
    names, labels = list(taken), {}
    for cls in shown:
        names.append(variable_name(f"validation {cls}", names))
        labels[names[-1]] = f"validation: the class named for the {cls} average walk"
    table = table[shown].set_axis(names[len(taken):], axis=1).reset_index()
    return table, labels, {name: {v: c for c, v in codes.items()} for name in labels}


def style_export(trials, *, demographics=None, simulated=None) -> Export:
    """A style study's answers for export.

    ``trials`` is session rows (:func:`analysis.sessions.load_sessions`), or a study's
    :class:`~analysis.datafolder.DataFolder`, whose rows, demographics and simulated flags
    are then taken.

    Parameters
    ----------
    trials : pandas.DataFrame or DataFolder
        Session rows, or the study's data folder.
    demographics : pandas.DataFrame, optional
        ``participants.tsv`` (:func:`analysis.sessions.read_participants`); taken from the
        folder when ``trials`` is one.
    simulated : dict, optional
        Participant id -> simulated (:attr:`analysis.datafolder.DataFolder.synthetic_participants`);
        taken from the folder when ``trials`` is one.

    Returns
    -------
    Export
        ``long``: ``participant_id``, ``block``, ``question_type``, ``stimulus_id``,
        ``class``, ``condition``, ``response`` (text), ``value`` (the rating, or 1/0
        for a choice naming the class shown) (and ``simulated``); ``wide``:
        ``participant_id``, ``simulated``, ``age``, ``gender``, then per block, class
        and condition the mean rating (rating blocks) or the proportion correct (choice
        blocks).
    """
    if isinstance(trials, DataFolder):
        from analysis.style.report import load_trials

        trials, demographics, simulated = load_trials(trials), trials.participants, trials.synthetic_participants
    cols = ["participant_id", "block", "question_type", "stimulus_id", "class", "condition", "response"]
    long = trials[cols].astype({"participant_id": str, "response": str}).reset_index(drop=True)
    choice = long["question_type"] == "choice"
    long["value"] = pd.to_numeric(long["response"], errors="coerce")
    long.loc[choice, "value"] = (long.loc[choice, "response"] == long.loc[choice, "class"]).astype(float)
    kind = dict(zip(long["block"], long["question_type"]))
    wide, labels = _wide(long, ["block", "class", "condition"], "value",
                         lambda b, c, d: f"{b}, {c}, {d}: " + ("proportion correct" if kind[b] == "choice"
                                                               else "mean rating"))
    wide, labels, value_labels = _with_participants(wide, labels, {}, demographics, simulated)
    return Export(_long_marked(long, simulated), wide, labels, value_labels)


def questionnaire_export(data, *, demographics=None, free_text: bool = False, simulated=None) -> Export:
    """Questionnaire answers for export (typed text only with ``free_text``).

    Parameters
    ----------
    data : QuestionnaireData or DataFolder
        :func:`analysis.questionnaire.answers.from_sessions`; or a study's data folder,
        whose answers, demographics and simulated flags are then taken.
    demographics : DataFrame, optional
        ``participants.tsv`` (:func:`analysis.sessions.read_participants`).
    free_text : bool, default False
        Export typed text answers too (left out by default: they may name people).
    simulated : dict, optional
        Participant id -> simulated (:attr:`analysis.datafolder.DataFolder.synthetic_participants`).

    Returns
    -------
    Export
        ``long``: ``participant_id``, ``group``, ``block``, ``item_id``, ``item_group``,
        ``question_type``, ``response``, ``value`` (and ``text_answer``, ``simulated``);
        ``wide``: ``participant_id``, ``simulated``, ``age``, ``gender``, ``group``
        (coded by the study's groups, :func:`group_order`), then one column per item:
        the rating or number, a choice coded 1..k (value labels name the answers), typed
        text only with ``free_text``.
    """
    if isinstance(data, DataFolder):
        from analysis.questionnaire.report import load_answers

        folder, data = data, load_answers(data).answers
        demographics, simulated = folder.participants, folder.synthetic_participants
    long, wide, labels, value_labels, measures = _item_columns(data, free_text)
    wide, labels, more = _with_participants(wide, labels, {}, demographics, simulated)
    groups = data.answers.drop_duplicates("participant_id").set_index("participant_id")["group"]
    group_codes = {g: k + 1 for k, g in enumerate(group_order(data.items, groups))}
    wide.insert(1, "group", wide["participant_id"].map(groups).map(group_codes).astype(float))
    labels = {"participant_id": labels.pop("participant_id"), "group": "participant group (set by a background item)",
              **labels}
    value_labels.update(more, group={float(v): str(g) for g, v in group_codes.items()})
    return Export(_long_marked(long, simulated), wide, labels, value_labels, measures)


def group_order(items: dict, groups) -> list:
    """The participant groups in the study's order: those its items' ``sets_group`` name
    (in the session headers), then ``all`` (no group set), then any other group given,
    sorted, so a group's code does not depend on who took part.

    Parameters
    ----------
    items : dict
        Item id -> its description in the session headers (``sets_group``: choice -> group).
    groups : iterable of str
        The groups the participants are in.
    """
    from analysis.questionnaire.answers import ALL

    defined = list(dict.fromkeys(str(g) for item in items.values() for g in (item.get("sets_group") or {}).values()))
    defined.append(ALL)
    return defined + sorted(set(map(str, groups)) - set(defined))


def _item_columns(data, free_text: bool, taken=()) -> tuple:
    """The questionnaire answers of ``data`` as a long table and a wide one (``participant_id``
    and one column per item, named apart from ``taken``), with the wide columns' labels,
    value labels and measures. Typed text is left out unless ``free_text``."""
    cols = ["participant_id", "group", "block", "item_id", "item_group", "question_type", "response", "value"]
    answers = data.answers
    typed = answers["question_type"].isin(("item_text", "item_free_text"))
    if not free_text:
        answers = answers[~typed]
    long = answers[cols + (["text_answer"] if free_text else [])].reset_index(drop=True)
    long["cell"] = long["value"].astype(object)
    codes, value_labels = {}, {}
    for item, d in long[long["question_type"].isin(("item_choice", "item_yes_no"))].groupby("item_id", sort=False):
        codes[item] = {a: k + 1 for k, a in enumerate(choice_order(data.items.get(item, {}), d["response"]))}
        long.loc[d.index, "cell"] = d["response"].map(codes[item]).astype(float)
    if free_text:
        long.loc[long["question_type"].isin(("item_text", "item_free_text")), "cell"] = long["text_answer"]
    wide = long.pivot_table(index="participant_id", columns="item_id", values="cell", aggfunc="first", sort=False)
    names, labels, measures = list(taken), {}, {}
    kinds = long.drop_duplicates("item_id").set_index("item_id")["question_type"]
    for item in wide.columns:
        names.append(variable_name(item, names))
        labels[names[-1]] = data.question(item)
        measures[names[-1]] = ITEM_MEASURES.get(kinds.get(item), "nominal")
        if item in codes:
            value_labels[names[-1]] = {float(v): str(a) for a, v in codes[item].items()}
    wide.columns = names[len(taken):]
    return long.drop(columns="cell"), wide.reset_index(), {"participant_id": "participant id", **labels}, \
        value_labels, measures


#: the SPSS measure of a questionnaire item's column, by its question type
ITEM_MEASURES = {"item_choice": "nominal", "item_yes_no": "nominal", "item_rating": "ordinal",
                 "item_agreement": "ordinal", "item_number": "scale", "item_text": "nominal",
                 "item_free_text": "nominal"}


def choice_order(item: dict, answers) -> list:
    """A choice item's answers in the order the study defines them (its description in
    the session header), so every choice gets the same code in every export, given or
    not; answers the description does not list (or every answer, for files written
    before the header listed choices) follow in sorted order.

    Parameters
    ----------
    item : dict
        The item's description in the session header (its ``choices``).
    answers : pandas.Series
        The answers given to it; missing ones are ignored.
    """
    defined = [str(c) for c in item.get("choices") or []]
    return defined + sorted(set(answers.dropna().astype(str)) - set(defined))


def export_format(path, fmt: str | None = None) -> str:
    """The format to write ``path`` in: ``fmt`` when given (``long``, ``wide`` or
    ``sav``), else from the extension (``.sav``: ``sav``, otherwise ``long``). A format
    that contradicts the extension is refused (ParameterError).

    Parameters
    ----------
    path : str or Path
        The file to write.
    fmt : {"long", "wide", "sav"}, optional
        The format asked for; from the extension when omitted.

    Examples
    --------
    >>> export_format("x.sav"), export_format("x.csv"), export_format("x.csv", "wide")
    ('sav', 'long', 'wide')
    """
    suffix = Path(path).suffix.lower()
    if fmt is None:
        return "sav" if suffix == ".sav" else "long"
    check_option("format", fmt, FORMATS)
    if (fmt == "sav") != (suffix == ".sav"):
        want = "a .sav file" if fmt == "sav" else "a .csv file"
        raise ParameterError(f"{path}: --format {fmt} writes {'an SPSS file' if fmt == 'sav' else 'a CSV table'}, "
                             f"but the file is named {suffix or 'without an extension'}; name {want}, or leave "
                             f"--format out to follow the extension")
    return fmt


def codebook_path(path) -> Path:
    """``NAME.codebook.csv`` beside the wide CSV ``NAME.csv``.

    Parameters
    ----------
    path : str or Path
        The wide CSV.
    """
    path = Path(path)
    return path.with_name(f"{path.stem}.codebook.csv")


def write_export(export: Export, path, fmt: str | None = None, *, overwrite: bool = False,
                 data_dir=None) -> list[Path]:
    """Write ``export`` as ``fmt`` (``long``, ``wide`` or ``sav``; default: from the
    extension, :func:`export_format`) to ``path``, a wide CSV with its codebook beside it
    (:func:`codebook_path`); refuses an existing file unless ``overwrite``. With
    ``data_dir`` (the data folder it was made from, :func:`consent.outputs.home_of`) the
    export is registered there for a later withdrawal. Returns the files written (the
    table first).

    Parameters
    ----------
    export : Export
        The tables to write (:func:`additivity_export`, :func:`style_export`,
        :func:`questionnaire_export`).
    path : str or Path
        The file to write.
    fmt : {"long", "wide", "sav"}, optional
        The format; from the extension when omitted (:func:`export_format`).
    overwrite : bool, default False
        Replace existing files (the table and, for ``wide``, its codebook).
    data_dir : str or Path, optional
        The data folder the export was made from, whose registry then lists it for a later
        withdrawal; not registered when omitted.
    """
    fmt = export_format(path, fmt)
    path = Path(path)
    paths = [path] + ([codebook_path(path)] if fmt == "wide" else [])
    for p in paths:
        if p.exists() and not overwrite:
            raise ParameterError(f"{p} exists; choose another file or pass --overwrite")
    if fmt == "sav":
        _write_sav(export, path)
    else:
        table = export.long if fmt == "long" else export.wide
        write_text_atomic(path, spreadsheet_safe(table).to_csv(index=False))
        if fmt == "wide":
            write_text_atomic(paths[1], spreadsheet_safe(export.codebook()).to_csv(index=False))
    if data_dir is not None:
        from consent.outputs import register_output

        ids = set(export.long["participant_id"].astype(str)) | set(export.wide["participant_id"].astype(str))
        register_output(data_dir, path, kind="export", what=EXPORT_NAMES[fmt], participants=ids, files=paths)
    return paths


#: each format in words, as a withdrawal lists the exports
EXPORT_NAMES = {"long": "long CSV export", "wide": "wide CSV export", "sav": "SPSS export"}


def _write_sav(export: Export, path: Path) -> None:
    """The wide table as an SPSS file (within SPSS's limits, :func:`spss_ready`; the file
    label says whether the participants are simulated), through a temporary file beside
    it; a failed write is one :class:`StorageError` naming the file and why."""
    import os
    import tempfile

    import pyreadstat

    wide, labels, value_labels, measures, documents = spss_ready(export)
    measures = {c: measures.get(c) or export.measure(c) for c in wide.columns}
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        os.close(fd)
    except OSError as exc:
        raise StorageError(f"{path}: cannot write the SPSS file: {describe_os_error(exc)}") from None
    try:
        pyreadstat.write_sav(wide, tmp, file_label=export.file_label, column_labels=labels,
                             variable_value_labels=value_labels, variable_measure=measures, note=documents or None)
        os.chmod(tmp, 0o644)         # an export is shared as any report is (mkstemp makes it 0600)
        os.replace(tmp, path)
    except (OSError, pyreadstat.PyreadstatError) as exc:
        reason = describe_os_error(exc) if isinstance(exc, OSError) else str(exc)
        raise StorageError(f"{path}: cannot write the SPSS file: {reason}") from None
    finally:
        Path(tmp).unlink(missing_ok=True)
