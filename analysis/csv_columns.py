"""Other tools' CSV files read as affectlab's tidy tables, through a column mapping.

A PsychoPy or jsPsych export names its columns its own way (``participant``,
``slider.response``, ``response``); ``--columns participant=participant_id,
slider.response=rating`` says which of its columns is which of affectlab's, so the file is
analysed as it is, never edited by hand. The mapping travels with the file's path as a
:class:`MappedCSV` (a path-like object: every place that names or locates the file keeps
working) and is applied when the file is read (:func:`read_csv`).

Written here rather than taken from a library: the whole of it is pandas' ``read_csv`` and
``rename`` plus the checks that make a wrong mapping one clear line (the column the file
lacks, the target affectlab does not read, two columns mapped onto one).
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from motion_core.errors import DataFileError, ParameterError

__all__ = ["MappedCSV", "parse_columns", "read_csv"]


@dataclass(frozen=True)
class MappedCSV(os.PathLike):
    """A CSV file and how its columns map onto affectlab's.

    Parameters
    ----------
    path : str or Path
        The CSV file.
    columns : dict, optional
        The file's column -> affectlab's column (:func:`parse_columns`); none: the file
        already uses affectlab's names.
    """

    path: Path
    columns: dict = field(default_factory=dict)

    def __post_init__(self):
        object.__setattr__(self, "path", Path(self.path))

    def __fspath__(self) -> str:
        return str(self.path)

    def __str__(self) -> str:
        return str(self.path)


def parse_columns(text: str, allowed, *, option: str = "--columns") -> dict:
    """``"theirs=ours,theirs2=ours2"`` as ``{"theirs": "ours", ...}``, each ``ours`` one of
    ``allowed``, none twice.

    Parameters
    ----------
    text : str
        The mapping as typed: comma-separated ``SOURCE=TARGET`` pairs (a source column
        whose name holds a comma cannot be mapped; rename it first).
    allowed : sequence of str
        The columns affectlab reads from this kind of file.
    option : str, default "--columns"
        The option's name, for the messages.

    Returns
    -------
    dict
        Source column -> target column, in the order given.

    Raises
    ------
    ParameterError
        If a pair is not ``SOURCE=TARGET``, a target is not in ``allowed``, or two sources
        map onto one target.

    Examples
    --------
    >>> parse_columns("participant=participant_id, slider.response=rating", ["participant_id", "rating"])
    {'participant': 'participant_id', 'slider.response': 'rating'}
    """
    mapping, allowed = {}, list(allowed)
    for pair in (p.strip() for p in str(text).split(",")):
        source, sep, target = (s.strip() for s in pair.partition("="))
        if not sep or not source or not target:
            raise ParameterError(f"{option}: {pair!r} is not SOURCE=TARGET (e.g. participant=participant_id)")
        if target not in allowed:
            raise ParameterError(f"{option}: {target!r} is not a column affectlab reads here; allowed: "
                                 f"{', '.join(allowed)}")
        if target in mapping.values():
            first = next(s for s, t in mapping.items() if t == target)
            raise ParameterError(f"{option}: both {first!r} and {source!r} are mapped to {target!r}")
        if source in mapping:
            raise ParameterError(f"{option}: {source!r} is mapped twice")
        mapping[source] = target
    return mapping


def read_csv(source, *, dtype=None) -> pd.DataFrame:
    """A CSV file as a DataFrame with affectlab's column names: ``source``'s mapping applied
    (a :class:`MappedCSV`), a plain path read as it is.

    Parameters
    ----------
    source : str, Path or MappedCSV
        The file, with its column mapping if any.
    dtype : dict, optional
        Column -> type, by affectlab's names (e.g. ``{"participant_id": str}``: ids are
        never read as numbers, so "007" stays "007").

    Raises
    ------
    DataFileError
        If the file cannot be read as CSV, lacks a column the mapping names (the message
        lists the file's columns), or already has a column the mapping would create.
    """
    columns = source.columns if isinstance(source, MappedCSV) else {}
    path = Path(source)
    theirs = {ours: name for name, ours in columns.items()}
    read_types = {theirs.get(name, name): kind for name, kind in (dtype or {}).items()}
    try:
        frame = pd.read_csv(path, dtype=read_types or None)
    except (OSError, UnicodeDecodeError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise DataFileError(f"cannot read the CSV: {exc}", path) from None
    missing = [name for name in columns if name not in frame.columns]
    if missing:
        shown = ", ".join(map(str, list(frame.columns)[:20])) + (" ..." if len(frame.columns) > 20 else "")
        raise DataFileError(f"--columns names column(s) {', '.join(map(repr, missing))}, which the file does not "
                            f"have; its columns: {shown}", path)
    clash = [ours for name, ours in columns.items() if ours in frame.columns and ours != name]
    if clash:
        raise DataFileError(f"--columns maps a column onto {', '.join(map(repr, clash))}, which the file has "
                            f"already; map that one instead, or rename it", path)
    return frame.rename(columns=columns)
