"""What an SPSS file holds, and texts longer than that split rather than cut.

The limits are those of ReadStat's SAV writer (which pyreadstat uses), in UTF-8 bytes
(``src/spss/readstat_sav_write.c``): a string variable is at most 32767 bytes wide in
SPSS (ReadStat writes longer widths as very long strings, which SPSS cannot hold); a
variable label is cut at ``MAX_LABEL_SIZE`` 256, a value label at
``MAX_VALUE_LABEL_SIZE`` 120, the file label at the header's 64; a document line is
``SPSS_DOC_LINE_SIZE`` 80. :func:`spss_ready` splits what would be cut, one
:class:`SpssLimitWarning` each.
"""
from __future__ import annotations

import re
import textwrap
import warnings

import pandas as pd

#: what an SPSS file holds, in UTF-8 bytes: a string, a variable label, a value label, a document line
SPSS_STRING_BYTES, SPSS_LABEL_BYTES, SPSS_VALUE_LABEL_BYTES, SPSS_DOCUMENT_LINE_BYTES = 32767, 256, 120, 80


class SpssLimitWarning(UserWarning):
    """A text longer than SPSS holds was split (an answer into several variables, a label
    into the label and the file's documents) rather than cut."""


def byte_chunks(text: str, limit: int) -> list[str]:
    """``text`` in pieces of at most ``limit`` UTF-8 bytes, never splitting a character.

    Parameters
    ----------
    text : str
        Any text.
    limit : int
        Bytes per piece, at least 4 (the longest UTF-8 character).

    Examples
    --------
    >>> byte_chunks("aébc", 2)
    ['a', 'é', 'bc']
    """
    data, pieces = text.encode("utf-8"), []
    while data:
        cut = min(limit, len(data))
        while cut < len(data) and data[cut] & 0xC0 == 0x80:   # a continuation byte: cut before its character
            cut -= 1
        pieces.append(data[:cut].decode("utf-8"))
        data = data[cut:]
    return pieces or [""]


def spss_ready(export) -> tuple:
    """The wide table, labels and value labels of ``export`` within SPSS's limits, and the
    file's documents: a text column with an answer longer than SPSS's strings becomes
    ``NAME``, ``NAME_2``, ... (parts of at most :data:`SPSS_STRING_BYTES` bytes, read in
    order); a variable or value label longer than SPSS keeps its first part and the whole
    text goes into the documents. Each split is one :class:`SpssLimitWarning` line.

    Parameters
    ----------
    export : analysis.export.Export
        A study's export: its wide table, variable labels and value labels.
    """
    wide, labels, value_labels, measures, documents = export.wide.copy(), dict(export.labels), {}, {}, []
    for column in export.wide.columns:
        if pd.api.types.is_numeric_dtype(export.wide[column]):
            continue
        texts = export.wide[column].map(lambda v: v if isinstance(v, str) else None)
        longest = max((len(t.encode("utf-8")) for t in texts.dropna()), default=0)
        if longest <= SPSS_STRING_BYTES:
            continue
        parts = texts.map(lambda t: byte_chunks(t, SPSS_STRING_BYTES) if t else [])
        n = int(parts.map(len).max())
        names = [column] + [variable_name(f"{column} {k}", list(wide.columns)) for k in range(2, n + 1)]
        at = list(wide.columns).index(column)
        wide = wide.drop(columns=column)
        for k, name in enumerate(names):
            wide.insert(at + k, name, parts.map(lambda p, k=k: p[k] if k < len(p) else ""))
            labels[name] = f"{export.labels.get(column, column)} (part {k + 1} of {n})"
            measures[name] = export.measure(column)
        warnings.warn(SpssLimitWarning(
            f"{column}: an answer of {longest} bytes is longer than an SPSS string ({SPSS_STRING_BYTES} bytes); "
            f"split into {', '.join(names)} (join them in order to read it)"))
    for column, label in list(labels.items()):
        labels[column] = _fitted(label, SPSS_LABEL_BYTES, f"label of {column}", documents)
    for column, codes in export.value_labels.items():
        value_labels[column] = {code: _fitted(str(text), SPSS_VALUE_LABEL_BYTES,
                                              f"value label {code_text(code)} of {column}", documents)
                                for code, text in codes.items()}
    return wide, labels, value_labels, measures, documents


def _fitted(text: str, limit: int, what: str, documents: list) -> str:
    """``text`` if SPSS holds it whole; else its first part (ending in "...") with the
    whole text added to ``documents`` in document lines, and a warning."""
    size = len(text.encode("utf-8"))
    if size <= limit:
        return text
    lines = [f"{what} in full:"] + textwrap.wrap(text, SPSS_DOCUMENT_LINE_BYTES)
    documents += [piece for line in lines for piece in byte_chunks(line, SPSS_DOCUMENT_LINE_BYTES)]
    warnings.warn(SpssLimitWarning(f"{what}: {size} bytes, longer than SPSS holds ({limit}); the file keeps its "
                                   f"first part and the whole text in its documents (SPSS: DISPLAY DOCUMENTS)"))
    return byte_chunks(text, limit - 3)[0] + "..."

def code_text(code) -> str:
    """A value code as written in a codebook or message: ``2`` for 2.0.

    Parameters
    ----------
    code : int, float or str
        The code of a value label.

    Examples
    --------
    >>> code_text(2.0), code_text(1), code_text(0.5)
    ('2', '1', '0.5')
    """
    return f"{code:g}" if isinstance(code, float) else str(code)

def variable_name(text: str, taken=()) -> str:
    """A valid, unique SPSS variable name for ``text``: letters, digits and ``_``,
    starting with a letter, at most 64 characters.

    Parameters
    ----------
    text : str
        What the variable holds (a column name, a label).
    taken : iterable of str, optional
        Names already used; the name differs from each ignoring case (``_2``, ``_3``, ...).

    Examples
    --------
    >>> variable_name("happy HT"), variable_name("ratings k4 w0.7"), variable_name("1st")
    ('happy_HT', 'ratings_k4_w0_7', 'v_1st')
    """
    name = re.sub(r"[^A-Za-z0-9_]", "_", str(text)).strip("_") or "v"
    if not name[0].isalpha():
        name = "v_" + name
    name, base, k = name[:64], name[:60], 1
    while name.lower() in {t.lower() for t in taken}:
        k += 1
        name = f"{base}_{k}"
    return name
