"""Values from data files on their way into HTML and spreadsheets.

Everything a report shows that came from a data or configuration file (participant ids,
class names, conditions, titles) may be hostile: a participant id ``<script>...`` must
not run in the reader's browser, and a class named ``=HYPERLINK(...)`` must not become a
formula when a CSV table is opened in a spreadsheet. Every HTML report and every CSV
table of :mod:`analysis` goes through this module:

* :func:`html_text` - the text of any value, HTML-escaped (quotes too);
* :func:`spreadsheet_cell` / :func:`spreadsheet_safe` - a leading ``'`` for text cells that
  a spreadsheet would read as a formula (OWASP's "CSV injection" advice); numbers,
  including negative ones, stay numbers.
"""
from __future__ import annotations

import html

import pandas as pd

FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def html_text(value) -> str:
    """``value`` as text safe to place in HTML content or a quoted attribute.

    Parameters
    ----------
    value : object
        Anything; its ``str()`` is escaped (``&``, ``<``, ``>``, both quotes).

    Examples
    --------
    >>> html_text('<script>alert("x")</script>')
    '&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt;'
    """
    return html.escape(str(value), quote=True)


def spreadsheet_cell(value):
    """A cell value that no spreadsheet evaluates: text starting with one of
    ``= + - @``, a tab or a carriage return gets a leading ``'``. Anything that is not
    text, and text that is a plain number (``"-0.5"``), is returned unchanged.

    Parameters
    ----------
    value : object
        A cell of a table about to be written as CSV.

    Examples
    --------
    >>> spreadsheet_cell('=HYPERLINK("http://x","y")')
    '\\'=HYPERLINK("http://x","y")'
    >>> spreadsheet_cell(-0.5), spreadsheet_cell("-0.5"), spreadsheet_cell("happy")
    (-0.5, '-0.5', 'happy')
    """
    if not isinstance(value, str) or not value.startswith(FORMULA_STARTS):
        return value
    try:
        float(value)
    except ValueError:
        return "'" + value
    return value


def spreadsheet_safe(df: pd.DataFrame) -> pd.DataFrame:
    """A copy of ``df`` with every text cell (and text column name) made safe by
    :func:`spreadsheet_cell`; numeric columns are untouched.

    Parameters
    ----------
    df : DataFrame
        Any table.

    Returns
    -------
    DataFrame
        Same shape and dtypes; object and string columns passed through
        :func:`spreadsheet_cell`.
    """
    out = df.copy()
    for col in out.columns:
        if out[col].dtype == object or pd.api.types.is_string_dtype(out[col]):
            out[col] = out[col].map(spreadsheet_cell)
    out.columns = [spreadsheet_cell(c) for c in out.columns]
    return out
