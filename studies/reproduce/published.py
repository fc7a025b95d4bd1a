"""The thesis's published numbers, figures and errata, as one validated data file.

``published.yaml`` (beside this module) transcribes every number Etemad (2014) reports in
chapters 4-9 that a reproduction can be held against: each with the thesis's section,
page and table or figure, its units, the tolerance within which a reproduction agrees and
the reason a reproduction may differ. It also lists every figure and table of those
chapters (what :mod:`studies.reproduce` makes of it, or why it cannot) and the errata
affectlab corrects. :func:`load_published` reads it through :class:`Published`, so a
mistyped key, a value without a tolerance or an unknown erratum fails with the file,
line and key path.

>>> p = load_published()
>>> p.value("t4_3_cotw").value, p.value("t4_3_cotw").units
(10.01, 's')
>>> sorted({v.where.item for v in p.chapter(5).values})[:3]
['Fig. 5.5', 'Fig. 5.6', 'Fig. 5.7']
"""
from __future__ import annotations

import re
from functools import lru_cache
from typing import Annotated, Literal

from pydantic import AfterValidator, Field, model_validator

from motion_core.errors import ParameterError
from motion_core.infrastructure.schema import Float, Int, Str, load_config
from motion_core.infrastructure.schema import ConfigModel
from motion_core.infrastructure.shipped import shipped_path

PUBLISHED_FILE = shipped_path("studies.reproduce", "published.yaml")
CHAPTERS = (4, 5, 6, 7, 8, 9)
_ID = re.compile(r"^[a-z0-9][a-z0-9_.]{0,63}$")


def _check_id(value: str) -> str:
    if not _ID.match(value):
        raise ValueError(f"must be 1 to 64 lower-case letters, digits, '_' or '.', starting with a letter or "
                         f"digit ({_ID.pattern})")
    return value


Id = Annotated[str, AfterValidator(_check_id)]
Kind = Literal["F", "p", "rho", "slope", "intercept", "offset", "se", "accuracy", "percent", "proportion", "rmse",
               "ratio", "time", "frequency", "count", "parameter", "mean"]


class Where(ConfigModel):
    """Where the thesis reports a value or shows an item."""

    section: Str
    """Section number, e.g. ``"4.5.1"``."""
    page: Annotated[int, Field(strict=True, ge=1, le=300)]
    """Page of the thesis (of the table or figure the value belongs to)."""
    item: Str
    """``"Table 4.3"``, ``"Fig. 4.14"`` or ``"text"``."""

    def cite(self) -> str:
        item = "" if self.item == "text" else f"{self.item}, "
        return f"Etemad 2014, {item}section {self.section}, p. {self.page}"


class Tolerance(ConfigModel):
    """A reproduction agrees when ``|reproduced - published| <= max(abs, rel * |published|)``."""

    abs: Annotated[float, Field(strict=True, ge=0)] = 0.0
    rel: Annotated[float, Field(strict=True, ge=0)] = 0.0

    def allows(self, published: float, reproduced: float) -> bool:
        """Whether ``reproduced`` is within this tolerance of ``published``.

        Parameters
        ----------
        published : float
            The thesis's value.
        reproduced : float
            This run's value.
        """
        return abs(reproduced - published) <= max(self.abs, self.rel * abs(published)) + 1e-12

    def describe(self, units: str = "") -> str:
        """The tolerance in words (``"± 0.05 s or ± 10%"``, ``"exact"``).

        Parameters
        ----------
        units : str, optional
            The value's units, after an absolute tolerance.
        """
        parts = []
        if self.abs:
            parts.append(f"± {self.abs:g}{(' ' + units) if units else ''}")
        if self.rel:
            parts.append(f"± {100 * self.rel:g}%")
        return " or ".join(parts) if parts else "exact"


class Value(ConfigModel):
    """One published number."""

    id: Id
    quantity: Str
    """What the number is, in words."""
    kind: Kind
    value: Float
    sd: Float | None = None
    """The ± spread printed beside it (an SD or SE, as ``quantity`` says)."""
    df: tuple[Int, Int] | None = None
    """An F's degrees of freedom as printed."""
    p: Str | None = None
    """The p-value as printed (``"0.002"``, ``"< 0.0001"``, ``"n.s."``)."""
    units: Str = ""
    where: Where
    tolerance: Tolerance | None = None
    differs: Str = ""
    """Why a reproduction may differ (shown when it does); ``{data}`` names the data used."""
    cannot: Str | None = None
    """Why no reproduction is attempted; set, the value needs no tolerance."""
    erratum: Id | None = None
    """An erratum (by id) that bears on this value."""

    @model_validator(mode="after")
    def _tolerance_or_reason(self):
        if self.tolerance is None and self.cannot is None:
            raise ValueError(f"value {self.id!r} needs a 'tolerance' (or 'cannot' with the reason it is not "
                             f"reproduced)")
        if self.kind == "F" and self.df is None:
            raise ValueError(f"value {self.id!r}: an F needs its 'df'")
        return self

    def printed(self) -> str:
        """The value as the thesis prints it."""
        text = f"{self.value:g}"
        if self.sd is not None:
            text += f" ± {self.sd:g}"
        if self.df is not None:
            text = f"F({self.df[0]}, {self.df[1]}) = {text}"
        if self.p is not None:
            text += f", p {self.p}" if self.p[0] in "<>" else f", p = {self.p}"
        return text + (f" {self.units}" if self.units and self.units != "%" else ("%" if self.units == "%" else ""))


class Item(ConfigModel):
    """A figure or table of the thesis, and what the reproduction does with it."""

    id: Id
    label: Str
    """``"Fig. 4.7"`` or ``"Table 4.3"``."""
    where: Where
    caption: Str
    """Our description of what it shows (not the thesis's words)."""
    reproduced: bool = True
    reason: Str = ""
    """Why it is not reproduced (a photograph, a schematic, frames of a video)."""

    @model_validator(mode="after")
    def _reason_when_not(self):
        if not self.reproduced and not self.reason:
            raise ValueError(f"item {self.id!r} is not reproduced: give the 'reason'")
        return self


class Erratum(ConfigModel):
    """A mistake in the thesis that affectlab corrects (or reads around)."""

    id: Id
    where: Where
    printed: Str
    corrected: Str
    changes: Str
    """What the correction changes in the methods or the comparison."""


class Chapter(ConfigModel):
    number: Literal[CHAPTERS]
    title: Str
    items: list[Item]
    values: list[Value]


class Published(ConfigModel):
    """The whole transcription (``studies/reproduce/published.yaml``)."""

    thesis: Str
    chapters: Annotated[list[Chapter], Field(min_length=1)]
    errata: list[Erratum]

    @model_validator(mode="after")
    def _unique_and_known(self):
        seen = set()
        errata = {e.id for e in self.errata}
        for ch in self.chapters:
            for thing in (*ch.items, *ch.values):
                if thing.id in seen:
                    raise ValueError(f"id {thing.id!r} appears twice")
                seen.add(thing.id)
            for v in ch.values:
                if v.erratum is not None and v.erratum not in errata:
                    raise ValueError(f"value {v.id!r}: unknown erratum {v.erratum!r}; known: {', '.join(sorted(errata))}")
        return self

    def chapter(self, number: int) -> Chapter:
        """The chapter of ``number``.

        Parameters
        ----------
        number : int
            A chapter number (4 to 9).

        Raises
        ------
        ParameterError
            If the published values have no such chapter.
        """
        for ch in self.chapters:
            if ch.number == number:
                return ch
        raise ParameterError(f"chapter must be one of {', '.join(str(c.number) for c in self.chapters)}; "
                             f"got {number!r}")

    def value(self, value_id: str) -> Value:
        """The published value of ``value_id``.

        Parameters
        ----------
        value_id : str
            A value's id in ``published.yaml``.

        Raises
        ------
        ParameterError
            If there is none.
        """
        for ch in self.chapters:
            for v in ch.values:
                if v.id == value_id:
                    return v
        raise ParameterError(f"no published value {value_id!r}")

    def erratum(self, erratum_id: str) -> Erratum:
        """The erratum of ``erratum_id``.

        Parameters
        ----------
        erratum_id : str
            An erratum's id in ``published.yaml``.
        """
        return next(e for e in self.errata if e.id == erratum_id)


@lru_cache(maxsize=4)
def load_published(path=PUBLISHED_FILE) -> Published:
    """Read and validate the published values (cached per path).

    Parameters
    ----------
    path : str or Path, default PUBLISHED_FILE
        The YAML of the published values (the package's ``published.yaml``).
    """
    return load_config(Published, path, "published values")
