"""What a part of the reproduction returns, and how a reproduced number is held against
the published one.

A part (one step of a chapter, :mod:`studies.reproduce.registry`) returns a
:class:`PartResult`: reproduced numbers by published-value id (:class:`Reproduced`), the
figures it wrote (:class:`FigureOut`) and notes. Results are saved as JSON so a rerun
reuses them. :func:`compare` turns a published value and its reproduction (or none) into
a :class:`Comparison`: *agrees* (within the value's tolerance, degrees of freedom equal),
*differs* (with the reason: other data, simulated participants, an erratum), *cannot*
(the thesis's data or method is not available), or *notrun* (its part was not run in this
run: ``--part`` chose others and it had no current saved result).

>>> from studies.reproduce.published import load_published
>>> v = load_published().value("f4_6_c")
>>> compare(v, Reproduced(1.0, data="computed")).status
'agrees'
>>> compare(v, None, missing="no such walks").status
'cannot'
>>> compare(v, None, not_run="part ch4.x not run").status
'notrun'
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

STATUSES = ("agrees", "differs", "cannot", "notrun")


@dataclass(frozen=True)
class Reproduced:
    """A reproduced number.

    Attributes
    ----------
    value : float or None
        The reproduction (for simulated studies: the median over them).
    data : str
        What it comes from, in words (``"Bandai dataset-1 (motion capture)"``,
        ``"SYNTHETIC walker"``, ``"simulated participants (200 studies)"``).
    low, high : float, optional
        The central 95% of the simulated studies' values.
    sd : float, optional
        The spread reported beside it (as the published value's ``sd``).
    df : tuple of int, optional
        An F's degrees of freedom.
    p : float, optional
    simulated : bool
        Comes from simulated participants or experts.
    printed_df : tuple of int, optional
        The degrees of freedom as the thesis's own (mistaken) rule gives them, when they
        differ from ``df`` (e.g. its total df, erratum ``ch9_total_df``): a published df
        equal to them is read as that erratum, not as another design.
    note : str
        Anything the reader needs (which walks, which DOF).
    """

    value: float | None
    data: str = ""
    low: float | None = None
    high: float | None = None
    sd: float | None = None
    df: tuple | None = None
    p: float | None = None
    simulated: bool = False
    note: str = ""
    printed_df: tuple | None = None

    def text(self, units: str = "") -> str:
        """The reproduction as the page prints it.

        Parameters
        ----------
        units : str, optional
            The value's units, printed after it.
        """
        if self.value is None or not math.isfinite(self.value):
            return "–"
        text = _number(self.value)
        if self.sd is not None and math.isfinite(self.sd):
            text += f" ± {_number(self.sd)}"
        if self.df is not None:
            text = f"F({self.df[0]}, {self.df[1]}) = {text}"
        if self.p is not None and math.isfinite(self.p):
            text += ", p < 0.0001" if self.p < 1e-4 else f", p = {self.p:.3g}"
        if units:
            text += "%" if units == "%" else f" {units}"
        if self.low is not None and self.high is not None and self.high - self.low > 1e-9 * max(1.0, abs(self.value)):
            text += f" [95% of studies: {_number(self.low)} to {_number(self.high)}]"
        return text


def _number(v: float) -> str:
    if v == 0:
        return "0"
    if abs(v) >= 100:
        return f"{v:.1f}"
    if abs(v) >= 1:
        return f"{v:.3g}" if abs(v) < 10 else f"{v:.2f}".rstrip("0").rstrip(".")
    return f"{v:.3g}"


@dataclass(frozen=True)
class FigureOut:
    """A figure a part wrote: ``file`` relative to the output folder, the published
    item's id, our caption of what this one shows, and whether it shows simulated
    participants (``simulated``), the SYNTHETIC walker (``synthetic_motion``) or made-up
    signals rather than motion (``computed``)."""

    item: str
    file: str
    caption: str
    simulated: bool = False
    synthetic_motion: bool = False
    computed: bool = False


@dataclass
class PartResult:
    """Everything one part produced."""

    values: dict = field(default_factory=dict)      # published-value id -> Reproduced
    figures: list = field(default_factory=list)     # FigureOut
    notes: list = field(default_factory=list)       # str
    missing: dict = field(default_factory=dict)     # published-value id -> why it was not reproduced
    tables: dict = field(default_factory=dict)      # name -> list of row dicts (shown on the page)

    def add(self, value_id: str, value, **kw) -> None:
        """Record the reproduction of a published value.

        Parameters
        ----------
        value_id : str
            The published value's id.
        value : Reproduced, float or None
            The reproduction, or its number (None: not reproduced).
        **kw
            The other fields of :class:`Reproduced` when ``value`` is a number (``data``,
            ``sd``, ``df``, ``p``, ``note``, ...).
        """
        self.values[value_id] = value if isinstance(value, Reproduced) else Reproduced(
            None if value is None else float(value), **kw)

    def to_dict(self) -> dict:
        return {"values": {k: asdict(v) for k, v in self.values.items()},
                "figures": [asdict(f) for f in self.figures], "notes": list(self.notes),
                "missing": dict(self.missing), "tables": self.tables}

    @classmethod
    def from_dict(cls, data: dict) -> "PartResult":
        """A part's result as :meth:`to_dict` saved it (``result.json``).

        Parameters
        ----------
        data : dict
            The parsed JSON: ``values``, ``figures``, ``notes``, ``missing``, ``tables``.
        """
        values = {}
        for k, v in data.get("values", {}).items():
            v = {**v, **{k: tuple(v[k]) for k in ("df", "printed_df") if v.get(k) is not None}}
            values[k] = Reproduced(**v)
        return cls(values, [FigureOut(**f) for f in data.get("figures", [])], list(data.get("notes", [])),
                   dict(data.get("missing", {})), dict(data.get("tables", {})))

    def merge(self, other: "PartResult") -> None:
        """Add another part's values, figures, notes, reasons and tables to this one.

        Parameters
        ----------
        other : PartResult
            The other part's result (its values win over same-named ones).
        """
        self.values.update(other.values)
        self.figures += other.figures
        self.notes += other.notes
        self.missing.update(other.missing)
        self.tables.update(other.tables)


@dataclass(frozen=True)
class Comparison:
    """One row of the page's tables: a published value, its reproduction and the verdict."""

    value: object            # published.Value
    reproduced: Reproduced | None
    status: str              # one of STATUSES
    reason: str
    difference: float | None  # |reproduced - published| / max(tolerance, tiny), for ranking differences

    @property
    def data(self) -> str:
        return self.reproduced.data if self.reproduced is not None else ""


def compare(value, reproduced: Reproduced | None, *, missing: str = "", not_run: str = "") -> Comparison:
    """Hold ``reproduced`` against the published ``value`` (see the module); ``not_run``
    (why, e.g. the parts skipped) makes a value without reproduction or reason *notrun*
    rather than *cannot*.

    Parameters
    ----------
    value : studies.reproduce.published.Value
        The published value.
    reproduced : Reproduced or None
        This run's reproduction.
    missing : str, optional
        Why it could not be reproduced.
    not_run : str, optional
        Why its part did not run.
    """
    if value.cannot is not None:
        return Comparison(value, reproduced, "cannot", value.cannot, None)
    if reproduced is None or reproduced.value is None or not math.isfinite(reproduced.value):
        if not_run and not missing:
            return Comparison(value, reproduced, "notrun", not_run, None)
        return Comparison(value, reproduced, "cannot", missing or "not reproduced in this run", None)
    reason = value.differs.replace("{data}", reproduced.data or "the data used")
    df_note = ""
    if value.df is not None and reproduced.df is not None and tuple(value.df) != tuple(reproduced.df):
        if reproduced.printed_df is None or tuple(reproduced.printed_df) != tuple(value.df):
            return Comparison(value, reproduced, "differs", f"degrees of freedom differ: {reason}",
                              _scaled(value, reproduced))
        df_note = (f"; df {tuple(reproduced.df)} are the correct ones, the thesis printed {tuple(value.df)}"
                   + (f" (erratum {value.erratum})" if value.erratum else ""))
    if value.tolerance.allows(value.value, reproduced.value):
        return Comparison(value, reproduced, "agrees", f"within {value.tolerance.describe(value.units)}{df_note}", 0.0)
    return Comparison(value, reproduced, "differs", (reason or "no reason known") + df_note, _scaled(value, reproduced))


def _scaled(value, reproduced) -> float:
    """How far outside the tolerance a reproduction lies, in tolerances (for ranking)."""
    tol = value.tolerance
    width = max(tol.abs, tol.rel * abs(value.value), 1e-9) if tol is not None else max(abs(value.value), 1e-9)
    return abs(reproduced.value - value.value) / width


def summarise(values: list, data: str, **kw) -> Reproduced:
    """The median of a simulated quantity over studies with its central 95%.

    Parameters
    ----------
    values : list of float or None
        The quantity in each simulated study (None and non-finite values left out).
    data : str
        The data in words (the page's 'data' column).
    **kw
        Other fields of :class:`Reproduced` (``note``, ...).
    """
    import numpy as np

    arr = np.asarray([v for v in values if v is not None and math.isfinite(v)], float)
    if arr.size == 0:
        return Reproduced(None, data=data, simulated=True, **kw)
    lo, hi = (np.percentile(arr, [2.5, 97.5]) if arr.size > 1 else (None, None))
    return Reproduced(float(np.median(arr)), data=data, low=None if lo is None else float(lo),
                      high=None if hi is None else float(hi), simulated=True, **kw)
