"""The reproduction's page: every figure beside its caption and every published number
beside its reproduction, per chapter (``affectlab reproduce``, :mod:`studies.reproduce`).

:func:`comparison_table` turns the comparisons into one tidy table (also written as a
spreadsheet-safe CSV with a JSON sidecar); :func:`counts` and :func:`largest_differences`
summarise it; :func:`write_page` writes ``index.html``. Every text on the page (file and
joint names, notes, reasons) goes through :func:`analysis.escaping.html_text`.
"""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from analysis.escaping import html_text
from analysis.htmlreport import software_versions
from analysis.tables import Column, Table, write_table, write_text_atomic

STATUS_TEXT = {"agrees": "agrees", "differs": "differs", "cannot": "cannot be reproduced", "notrun": "not run"}
# What an agreement rests on, from the reproduction's own record (Reproduced.simulated):
# numbers computed from the motion (Bandai or the walker) or from computed signals are a
# test of the methods; numbers from simulated participants or experts, whose parameters
# are set to the thesis's reported values, agree by construction.
BASIS_TEXT = {"data": "computed from the motion data or computed signals",
              "construction": "by construction (simulated participants or experts set to the thesis's values)"}
PART_STATUSES = ("computed", "reused", "skipped", "failed")
_COLUMNS = {
    "chapter": Column("Chapter", "thesis chapter", kind="int"),
    "id": Column("Id", "id of the value in studies/reproduce/published.yaml", kind="text"),
    "quantity": Column("Quantity", "what the number is", kind="text"),
    "where": Column("Where", "table or figure, section and page of the thesis", kind="text"),
    "published": Column("Published", "the value as the thesis prints it", kind="text"),
    "reproduced": Column("Reproduced", "the value this run found (simulated: median and central 95% of the studies)",
                         kind="text"),
    "data": Column("Data", "what the reproduction comes from: real motion, the SYNTHETIC walker, simulated "
                           "participants or experts, or a computation", kind="text"),
    "basis": Column("Basis", "data: computed from the motion data (Bandai or the SYNTHETIC walker) or from computed "
                             "signals; construction: from simulated participants or experts whose parameters are set "
                             "to the published values, so an agreement shows the pipeline regenerates the published "
                             "pattern, not a finding", kind="text"),
    "status": Column("Agreement", "agrees (within the tolerance), differs, cannot be reproduced, or not run (its "
                                  "part was not run in this run)",
                     kind="text"),
    "reason": Column("Reason", "the tolerance met, or why it differs or cannot be reproduced", kind="text"),
    "published_value": Column("Published value", "the published number", kind="number"),
    "reproduced_value": Column("Reproduced value", "the reproduced number", kind="number"),
    "tolerances_off": Column("Off by (tolerances)", "distance from the published value in units of its tolerance",
                             kind="number"),
}
_CSS = ("body{font-family:sans-serif;max-width:84em;margin:2em auto;padding:0 1em;line-height:1.4}"
        "table.t{border-collapse:collapse;font-size:.82em;margin:.5em 0;width:100%}"
        "table.t caption{text-align:left;font-weight:bold;padding:.3em 0}"
        "table.t td,table.t th{padding:2px 6px;border-bottom:1px solid #ddd;text-align:left;vertical-align:top}"
        "table.t th{border-bottom:2px solid #888}"
        "td.agrees{color:#176b2c;font-weight:bold}td.differs{color:#9a5b00;font-weight:bold}"
        "td.cannot{color:#555}td.notrun{color:#888;font-style:italic}"
        ".fig{display:grid;grid-template-columns:minmax(0,3fr) minmax(0,2fr);gap:1em;margin:1.2em 0;"
        "border-top:1px solid #ccc;padding-top:.8em}.fig img{max-width:100%;border:1px solid #eee}"
        ".badge{display:inline-block;padding:1px 6px;margin:2px 4px 2px 0;border-radius:3px;font-size:.8em;"
        "font-weight:bold;color:#fff}.sim{background:#b00020}.syn{background:#7a4e00}.real{background:#176b2c}"
        ".note{background:#fff3cd;border:1px solid #e0c060;padding:.5em 1em;margin:.4em 0}"
        ".info{background:#f4f4f8;border-left:4px solid #557;padding:.6em 1em}")


def comparison_table(comparisons) -> pd.DataFrame:
    """One row per published value (columns documented in this module's ``_COLUMNS``).

    Parameters
    ----------
    comparisons : iterable of (int, studies.reproduce.results.Comparison)
        Chapter number and comparison of each published value.
    """
    rows = []
    for chapter, c in comparisons:
        v, r = c.value, c.reproduced
        rows.append({"chapter": chapter, "id": v.id, "quantity": v.quantity,
                     "where": f"{v.where.item if v.where.item != 'text' else 'text'}, section {v.where.section}, "
                              f"p. {v.where.page}",
                     "published": v.printed(), "reproduced": r.text(v.units) if r is not None else "–",
                     "data": c.data, "basis": _basis(r), "status": c.status, "reason": c.reason, "published_value": v.value,
                     "reproduced_value": r.value if r is not None else None, "tolerances_off": c.difference})
    return pd.DataFrame(rows, columns=list(_COLUMNS))


def _basis(reproduced) -> str:
    if reproduced is None or reproduced.value is None:
        return ""
    return "construction" if reproduced.simulated else "data"


def agreements(table: pd.DataFrame) -> dict:
    """How many values agree computed from the data (``data``) and how many by construction
    (``construction``), as :data:`BASIS_TEXT` says.

    Parameters
    ----------
    table : pandas.DataFrame
        The :func:`comparison_table`.
    """
    agreed = table.loc[table["status"] == "agrees", "basis"]
    return {b: int((agreed == b).sum()) for b in BASIS_TEXT}


def agreements_text(n: dict) -> str:
    """``"3 agree computed from the motion data or computed signals; 20 agree by
    construction (...)"``: the line the page opens with and the command prints.

    Parameters
    ----------
    n : dict
        The :func:`agreements` counts (``data``, ``construction``).
    """
    return f"{n['data']} agree {BASIS_TEXT['data']}; {n['construction']} agree {BASIS_TEXT['construction']}"


def counts(table: pd.DataFrame) -> pd.DataFrame:
    """Per chapter (and in all) how many values agree, differ, cannot be reproduced, were
    or were not run.

    Parameters
    ----------
    table : pandas.DataFrame
        The :func:`comparison_table`.
    """
    wide = pd.crosstab(table["chapter"], table["status"]).reindex(columns=list(STATUS_TEXT), fill_value=0)
    wide.loc["all"] = wide.sum()
    return wide


def _summary_rows(table: pd.DataFrame) -> list:
    """The page's summary: per chapter (and in all) the agreements by basis, then the
    other statuses and the number of values."""
    n = counts(table)
    agreed = table[table["status"] == "agrees"]
    basis = pd.crosstab(agreed["chapter"], agreed["basis"]).reindex(index=n.index[:-1], columns=list(BASIS_TEXT),
                                                                    fill_value=0)
    basis.loc["all"] = basis.sum()
    return [[str(k), *[str(int(basis.loc[k, b])) for b in BASIS_TEXT],
             *[str(int(r[s])) for s in STATUS_TEXT if s != "agrees"], str(int(r.sum()))] for k, r in n.iterrows()]


def largest_differences(table: pd.DataFrame, n: int = 5) -> pd.DataFrame:
    """The ``n`` values that differ most, in units of their tolerance.

    Parameters
    ----------
    table : pandas.DataFrame
        The :func:`comparison_table`.
    n : int, default 5
        How many rows.
    """
    d = table[table["status"] == "differs"].copy()
    return d.sort_values("tolerances_off", ascending=False).head(n)


def _badges(fig) -> str:
    out = []
    if fig.simulated:
        out.append("<span class='badge sim'>SIMULATED participants</span>")
    if fig.synthetic_motion:
        out.append("<span class='badge syn'>SYNTHETIC walker</span>")
    if getattr(fig, "computed", False):
        out.append("<span class='badge syn'>computed signals, no motion data</span>")
    elif not fig.simulated and not fig.synthetic_motion:
        out.append("<span class='badge real'>from the motion data</span>")
    return "".join(out)


def _rows_html(headers, rows, caption="", cls_of=None) -> str:
    head = "".join(f"<th>{html_text(h)}</th>" for h in headers)
    body = []
    for row in rows:
        cells = []
        for k, cell in enumerate(row):
            css = cls_of(k, row) if cls_of else ""
            cells.append(f"<td{f' class={css!r}' if css else ''}>{html_text(cell)}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    cap = f"<caption>{html_text(caption)}</caption>" if caption else ""
    return f"<table class='t'>{cap}<thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def _values_html(table: pd.DataFrame) -> str:
    basis = {"data": "computed from the data", "construction": "by construction", "": ""}
    rows = [[r.quantity, r.where, r.published, r.reproduced, r.data, basis[r.basis], STATUS_TEXT[r.status], r.reason]
            for r in table.itertuples()]
    status_col = 6
    return _rows_html(["Quantity", "Where (Etemad 2014)", "Published", "Reproduced", "Data", "Basis", "Agreement",
                       "Reason"],
                      rows, cls_of=lambda k, row: next(s for s, t in STATUS_TEXT.items() if t == row[k])
                      if k == status_col else "")


def _figures_html(chapter, result) -> str:
    parts, missing = [], []
    by_item = {}
    for f in result.figures:
        by_item.setdefault(f.item, []).append(f)
    for item in chapter.items:
        cite = item.where.cite()
        if not item.reproduced:
            missing.append([item.label, cite, item.caption, f"not reproduced: {item.reason}"])
            continue
        figs = by_item.get(item.id, [])
        if not figs:
            if item.label.startswith("Table"):      # a table: its numbers are in the table below
                continue
            missing.append([item.label, cite, item.caption, "not produced in this run"])
            continue
        for f in figs:
            parts.append(f"<div class='fig'><div><img src='{html_text(f.file)}' alt='{html_text(item.label)}'></div>"
                         f"<div><p><b>{html_text(item.label)}</b> ({html_text(cite)}): {html_text(item.caption)}</p>"
                         f"<p>{_badges(f)}</p><p>{html_text(f.caption)}</p></div></div>")
    if missing:
        parts.append(_rows_html(["Item", "Where", "What it shows", "Why it is not here"], missing,
                                caption="Figures and tables not drawn here"))
    return "".join(parts)


def write_page(out, published, chapter_results, comparisons, *, data_label: str, quick: bool, seconds: float,
               parts: list, notes=()) -> Path:
    """Write ``index.html`` (and ``comparison.csv`` with its sidecar) into ``out``.

    Parameters
    ----------
    out : str or Path
        The reproduction's output folder (existing).
    published : studies.reproduce.published.Published
        The thesis's published numbers, figures and errata that the reproduction is compared
        with.
    chapter_results : dict
        Chapter number -> merged PartResult of its parts.
    comparisons : list of (chapter, Comparison)
        Each reproduced number beside its published value, with the chapter it belongs to.
    data_label : str
        Where the motion came from, in words.
    quick : bool
        The run was ``--quick`` (fewer simulated studies, smaller grids); the page says so.
    seconds : float
        The run's wall-clock time, seconds.
    parts : list of dict
        Per part: name, status (computed, reused, skipped, failed), seconds.
    notes : iterable of str, optional
        Notes shown below the run's line.

    Returns
    -------
    Path
        ``out / "index.html"``.
    """
    out = Path(out)
    table = comparison_table(comparisons)
    write_table(Table("comparison", "Published and reproduced values", table, extra=_COLUMNS), out,
                synthetic=False)
    numbers = list(chapter_results)
    which = f"chapter {numbers[0]}" if len(numbers) == 1 else "chapters " + ", ".join(map(str, numbers))
    html = [f"<h1>{html_text('Reproduction of Etemad (2014), ' + which)}</h1>",
            f"<p class='info'>{html_text(_agreements_paragraph(agreements(table)))}</p>",
            f"<p class='info'>{html_text(_run_text(data_label, quick, seconds, parts))}</p>"]
    html += [f"<p class='note'>{html_text(t)}</p>" for t in notes]
    html.append("<h2>Summary</h2>")
    html.append(_rows_html(["Chapter", "agrees: computed from the data", "agrees: by construction",
                            *[t for s, t in STATUS_TEXT.items() if s != "agrees"], "values"],
                           _summary_rows(table), caption="Published numbers by agreement"))
    top = largest_differences(table)
    if not top.empty:
        html.append(_rows_html(["Quantity", "Published", "Reproduced", "Off by (tolerances)", "Reason"],
                               [[r.quantity, r.published, r.reproduced, f"{r.tolerances_off:.1f}", r.reason]
                                for r in top.itertuples()], caption="The five largest differences"))
    html.append("<p><a href='#errata'>Errata of the thesis corrected or read around</a> (after the chapters)</p>")
    for number, result in chapter_results.items():
        ch = published.chapter(number)
        html.append(f"<h2>{html_text(f'Chapter {number}: {ch.title}')}</h2>")
        html += [f"<p class='note'>{html_text(t)}</p>" for t in result.notes]
        html.append(_figures_html(ch, result))
        for name, rows in result.tables.items():
            if rows:
                headers = list(rows[0])
                html.append(_rows_html(headers, [[r.get(h, "") for h in headers] for r in rows], caption=name))
        html.append(_values_html(table[table["chapter"] == number]))
    html.append("<h2 id='errata'>Errata corrected or read around</h2>")
    html.append(_rows_html(["Where", "Printed", "Corrected", "What it changes"],
                           [[e.where.cite(), e.printed, e.corrected, e.changes] for e in published.errata]))
    html.append("<h2>Parts of this run</h2>")
    html.append(_rows_html(["Part", "Status", "Seconds", "Finished"],
                           [[p["name"], "not run" if p["status"] == "skipped" else p["status"],
                             f"{p['seconds']:.1f}", p.get("finished", "")] for p in parts]))
    html.append(f"<p>{html_text('Software: ' + '; '.join(f'{k} {v}' for k, v in software_versions().items()))}</p>")
    doc = ("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>Reproduction of Etemad (2014)</title>"
           f"<style>{_CSS}</style></head><body>{''.join(html)}</body></html>\n")
    write_text_atomic(out / "index.html", doc)
    return out / "index.html"


def part_counts(parts) -> dict:
    """How many parts were computed, reused, skipped (not run) and failed.

    Parameters
    ----------
    parts : list of dict
        Per part of the run: ``name``, ``status`` (one of :data:`PART_STATUSES`), ``seconds``.
    """
    return {s: sum(p["status"] == s for p in parts) for s in PART_STATUSES}


def parts_text(parts) -> str:
    """``"3 parts: 1 computed, 1 reused, 1 not run"`` (failed ones too, when there are).

    Parameters
    ----------
    parts : list of dict
        Per part of the run: ``name``, ``status``, ``seconds``.
    """
    n = part_counts(parts)
    text = f"{len(parts)} part{'s' if len(parts) != 1 else ''}: {n['computed']} computed, {n['reused']} reused"
    text += f", {n['skipped']} not run" if n["skipped"] else ""
    return text + (f", {n['failed']} failed" if n["failed"] else "")


def _agreements_paragraph(n: dict) -> str:
    total = n["data"] + n["construction"]
    if not total:
        return ("No published number agrees in this run. Agreements computed from the motion data (or computed "
                "signals) and agreements by construction (simulated participants or experts set to the thesis's "
                "values) are counted apart: the Basis column of comparison.csv says which is which.")
    return (f"Of the {total} published numbers this run agrees with, {n['data']} are computed from the motion data "
            f"(the Bandai walks or the SYNTHETIC walker) or from computed signals: these test the methods. The other "
            f"{n['construction']} agree by construction: where the thesis had people, the participants (and experts) "
            "are simulated with parameters set to the thesis's reported effects, so such numbers show the pipeline "
            "regenerates the published pattern, not new findings; their figures carry a SIMULATED label and the "
            "Basis column of comparison.csv says which is which.")


def _run_text(data_label, quick, seconds, parts) -> str:
    return (f"Motion data: {data_label}. {'Quick run (fewer simulated studies, smaller grids)' if quick else 'Full run'}"
            f" in {seconds:.0f} s; {parts_text(parts)} (reused: from an earlier run with the same inputs; not run: "
            "not chosen by --part and without a current saved result).")
