"""How balanced a counterbalanced study's sample is: participants per block order and list.

A counterbalanced study (``counterbalance`` in its YAML, :mod:`studies.counterbalance`)
records in each session header which block order and list the participant had
(``SessionInfo.counterbalance``); this module reads those headers through
:class:`~analysis.datafolder.DataFolder` and counts the participants (each once, however
many sessions they have; withdrawn participants left out). Every analysis report shows
the counts in its "Counterbalancing" section (:func:`add_balance`, called by
:meth:`analysis.htmlreport.HtmlReport.finish`): :func:`analysis.reporting.report_analysis`
names the data folder for the page it writes (:func:`reported`), and a study that does
not counterbalance gets no section.
"""
from __future__ import annotations

from contextlib import contextmanager
from contextvars import ContextVar

import pandas as pd

from analysis.tables import Column, Table

ARROW = " → "
#: the columns of :func:`assignments`
ASSIGNMENT_COLUMNS = ["participant_id", "session", "scheme", "order", "orders", "block_order", "list", "lists"]

_REPORTED: ContextVar = ContextVar("balance_reported", default=None)


def assignments(data) -> pd.DataFrame:
    """One row per counterbalanced session: the participant, session, scheme, block order
    (its number and the blocks joined by arrows) and list; withdrawn participants and
    sessions whose header has no ``counterbalance`` are left out.

    Parameters
    ----------
    data : analysis.datafolder.DataFolder
        The study's data folder (its session headers, read once).
    """
    rows = []
    for sidecar in data.sidecars:
        pid = sidecar.parts[-4][4:]
        cb = data.session_header(sidecar).get("counterbalance")
        if pid in data.withdrawn or not isinstance(cb, dict):
            continue
        rows.append({"participant_id": pid, "session": data.session_header(sidecar).get("session"),
                     "scheme": cb.get("scheme"), "order": cb.get("order"), "orders": cb.get("orders"),
                     "block_order": ARROW.join(cb.get("block_order", [])), "list": cb.get("list"),
                     "lists": cb.get("lists")})
    return pd.DataFrame(rows, columns=ASSIGNMENT_COLUMNS)


def balance_table(data) -> Table | None:
    """Participants per block order (rows) and list (columns), with totals; None when
    no session is counterbalanced. A participant counts once (their first session).

    Parameters
    ----------
    data : analysis.datafolder.DataFolder
        The study's data folder.
    """
    sessions = assignments(data)
    if sessions.empty:
        return None
    people = sessions.sort_values(["participant_id", "session"]).drop_duplicates("participant_id")
    n_lists = int(pd.to_numeric(people["lists"]).max())
    counts = (people.groupby(["order", "block_order"])["list"].value_counts().unstack(fill_value=0)
              .reindex(columns=range(1, n_lists + 1), fill_value=0))
    counts.columns = [f"list_{k}" for k in counts.columns]
    counts = counts.reset_index()
    counts["total"] = counts[[f"list_{k}" for k in range(1, n_lists + 1)]].sum(axis=1)
    total = {"order": float("nan"), "block_order": "all orders", **counts.drop(columns=["order", "block_order"]).sum()}
    table = pd.concat([counts, pd.DataFrame([total])], ignore_index=True).astype({"order": "Int64"})
    extra = {"order": Column("Order", "the block order's number (SessionInfo.counterbalance.order)", kind="int"),
             "block_order": Column("Block order", "the blocks in the order shown", kind="text"),
             **{f"list_{k}": Column(f"List {k}", f"participants with list {k} (the column counterbalance_list)",
                                    kind="int") for k in range(1, n_lists + 1)},
             "total": Column("Total", "participants with this block order", kind="int")}
    return Table("counterbalance", "Participants per block order and list", table, extra,
                 notes=(_verdict(people),))


def _verdict(people: pd.DataFrame) -> str:
    """Whether every block order and list has been used equally often, in words."""
    orders, lists = int(people["orders"].max()), int(people["lists"].max())
    cells = people.groupby(["order", "list"]).size().reindex(
        pd.MultiIndex.from_product([range(1, orders + 1), range(1, lists + 1)]), fill_value=0)
    what = (f"{len(people)} participant(s); scheme {people['scheme'].iloc[0]}, {orders} block order(s) x {lists} "
            f"list(s): balanced with a multiple of {orders * lists} participants numbered 1 to N without gaps")
    if cells.nunique() == 1:
        return f"{what}. Every block order and list is used equally often ({int(cells.iloc[0])} each)."
    return (f"{what}. NOT balanced: from {int(cells.min())} to {int(cells.max())} participants per order and list "
            f"(a sample that is not such a multiple, or ids skipped or withdrawn).")


@contextmanager
def reported(data):
    """While a report is written, the data folder whose counterbalancing its
    :meth:`~analysis.htmlreport.HtmlReport.finish` shows.

    Parameters
    ----------
    data : analysis.datafolder.DataFolder
        The data folder the report is computed from.
    """
    token = _REPORTED.set(data)
    try:
        yield data
    finally:
        _REPORTED.reset(token)


def add_balance(report, out, *, synthetic) -> None:
    """The "Counterbalancing" section (participants per block order and list) and its
    CSV table, for the data folder :func:`reported` names; nothing when there is none or
    it holds no counterbalanced session.

    Parameters
    ----------
    report : analysis.htmlreport.HtmlReport
        The page the section is added to.
    out : str or Path
        The report folder; ``counterbalance.csv`` and its JSON sidecar go there.
    synthetic : bool or str
        Whether the participants are simulated (the CSV's sidecar says so).
    """
    from analysis.tables import write_table

    data = _REPORTED.get()
    table = balance_table(data) if data is not None else None
    if table is None:
        return
    write_table(table, out, synthetic=synthetic)
    report.heading("Counterbalancing")
    report.table(table)   # its note says whether every order and list is used equally often
