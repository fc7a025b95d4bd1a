"""Consent forms: versioned Markdown templates with a YAML header.

A form has the sections of Etemad (2014), Appendix B.1, as level-2 headings (see
``REQUIRED_SECTIONS``), a YAML header with its title, researchers and ethics approval,
and ``{{placeholders}}`` that a study fills in. Its version is the SHA-256 of the file
(the template), so any edit makes a new version and every consent record says exactly
which text was agreed to.
"""
from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass, field
from pathlib import Path

from typing import Annotated

from pydantic import Field, RootModel

from motion_core.infrastructure.yaml_loading import parse_yaml
from motion_core.errors import ConfigError, ConsentError, ParameterError
from motion_core.infrastructure.schema import Float, Int, Str
from motion_core.infrastructure.shipped import shipped_path

REQUIRED_SECTIONS = ("Researchers and contacts", "Purpose", "Task requirements", "Dissemination",
                     "Anonymity and confidentiality", "Risks", "Right to withdraw", "Compensation",
                     "Ethics approval")
_PLACEHOLDER = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_]*)\s*\}\}")


class ConsentFormError(ConsentError):
    """A consent form is malformed; the message names the file and what is missing."""

    def __init__(self, reason: str, path=None, line: int | None = None):
        where = " ".join(p for p in (Path(path).name if path else "", f"line {line}" if line else "") if p)
        super().__init__(f"{where}: {reason}" if where else reason)


class ConsentValues(RootModel[dict[Annotated[str, Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")], Str | Int | Float]]):
    """A form's placeholder values: ``name: value`` (text or numbers); every value is
    HTML-escaped where the form is written as HTML or PDF."""


def load_values(path) -> dict:
    """Placeholder values from a YAML file, validated.

    Parameters
    ----------
    path : str or Path
        A YAML mapping of placeholder names (identifiers) to text or numbers.

    Returns
    -------
    dict of str to str, int or float

    Raises
    ------
    ConfigError
        If the file cannot be read, is not valid YAML, or a name or value is not allowed.
    """
    from motion_core.infrastructure.schema import load_config

    return load_config(ConsentValues, path, "placeholder values").root


@dataclass(frozen=True)
class ConsentForm:
    """A parsed consent form.

    Attributes
    ----------
    path : Path
    version : str
        SHA-256 of the template file.
    header : dict
        The YAML header.
    body : str
        The Markdown text after the header (HTML comments removed).
    values : dict
        Placeholder values filled in (see :meth:`fill`).
    """

    path: Path
    version: str
    header: dict
    body: str
    values: dict = field(default_factory=dict)

    @property
    def title(self) -> str:
        return str(self.header.get("title", ""))

    def placeholders(self) -> list[str]:
        """Names of the ``{{placeholders}}`` not yet filled.

        Returns
        -------
        list of str
            Sorted; placeholders in the header count as well as those in the body.
        """
        text = self.body + " " + str(self.header)
        return sorted({m for m in _PLACEHOLDER.findall(text) if m not in self.values})

    def fill(self, **values) -> "ConsentForm":
        """A copy with placeholder values (the version stays that of the template).

        Parameters
        ----------
        **values
            Placeholder name -> value; they add to (and override) the values already filled.

        Returns
        -------
        ConsentForm
        """
        return ConsentForm(self.path, self.version, self.header, self.body, {**self.values, **values})

    def text(self, *, strict: bool = True, escape: bool = False) -> str:
        """The Markdown with placeholders replaced; with ``strict`` an unfilled one is an
        error; with ``escape`` each value is HTML-escaped (for the HTML and PDF forms: a
        value is text, never markup).

        Parameters
        ----------
        strict : bool
            Refuse unfilled placeholders; otherwise they stay as written.
        escape : bool
            HTML-escape every value.

        Returns
        -------
        str
            The body with its placeholders replaced (the header is not part of it).

        Raises
        ------
        ParameterError
            With ``strict``, if a placeholder is not filled.
        """
        import html as html_lib

        missing = self.placeholders()
        if strict and missing:
            raise ParameterError(f"consent form {self.path.name}: placeholders not filled: {', '.join(missing)}")

        def value(m):
            v = str(self.values.get(m.group(1), m.group(0)))
            return html_lib.escape(v) if escape else v

        return _PLACEHOLDER.sub(value, self.body)

    def html(self, *, strict: bool = True) -> str:
        """A printable HTML page (for paper sessions), with signature and date lines.

        Parameters
        ----------
        strict : bool
            Refuse unfilled placeholders.

        Returns
        -------
        str
            A whole HTML document; values and the title are escaped, and the form's version
            is printed at the foot.

        Raises
        ------
        ParameterError
            With ``strict``, if a placeholder is not filled.
        """
        import html as html_lib

        import markdown

        body = markdown.markdown(self.text(strict=strict, escape=True))
        title = html_lib.escape(self.title)
        return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{title}</title>"
                "<style>body{font-family:sans-serif;max-width:42em;margin:2em auto;line-height:1.45}"
                "h1{font-size:1.5em}h2{font-size:1.1em;margin-top:1.4em}.sign{margin-top:3em}"
                ".line{display:inline-block;border-bottom:1px solid #000;width:18em;margin-right:2em}</style>"
                f"</head><body>\n{body}\n<p class=\"sign\"><span class=\"line\">&nbsp;</span>"
                "<span class=\"line\">&nbsp;</span><br>Signature of participant &emsp;&emsp;&emsp;&emsp;&emsp;"
                "&emsp;&emsp;&emsp;&emsp; Date</p>\n"
                f"<p><small>Form version (SHA-256): {self.version}</small></p></body></html>\n")

    def pdf(self, path, *, strict: bool = True) -> Path:
        """Write the form as PDF (fpdf2), for paper sessions.

        Parameters
        ----------
        path : str or Path
            The PDF file; an existing one is overwritten.
        strict : bool
            Refuse unfilled placeholders.

        Returns
        -------
        Path

        Raises
        ------
        ParameterError
            With ``strict``, if a placeholder is not filled.
        """
        from fpdf import FPDF

        doc = FPDF(format="A4")
        doc.set_auto_page_break(True, margin=18)
        doc.add_page()
        doc.set_font("helvetica", size=11)
        import markdown

        body = markdown.markdown(self.text(strict=strict, escape=True))
        doc.write_html(body + "<p><br><br>______________________________ &nbsp;&nbsp; "
                       "____________________<br>Signature of participant &nbsp;&nbsp; Date</p>"
                       f"<p><font size=\"8\">Form version (SHA-256): {self.version}</font></p>")
        path = Path(path)
        doc.output(str(path))
        return path


def example_form_path() -> Path:
    """The example form shipped with affectlab."""
    return shipped_path("consent", "forms/example.md")


def load_form(path) -> ConsentForm:
    """Read and check a consent form (``"example"`` gives the shipped example).

    Parameters
    ----------
    path : str or Path
        A Markdown file with a YAML header between ``---`` lines (``title``,
        ``researchers`` and ``ethics`` required) and every section of
        :data:`REQUIRED_SECTIONS` as a ``## `` heading; or ``"example"``.

    Returns
    -------
    ConsentForm
        Its ``version`` is the SHA-256 of the file's bytes; HTML comments are removed from
        the body.

    Raises
    ------
    ConsentFormError
        If the file cannot be read, is not UTF-8, its header is missing, unclosed, not
        valid YAML or lacks a required key, or a required section is missing.

    Examples
    --------
    >>> form = load_form("example")
    >>> len(form.version), "Purpose" in form.body
    (64, True)
    """
    path = example_form_path() if str(path) == "example" else Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ConsentFormError(f"cannot read consent form: {exc.strerror}", path) from None
    try:
        text = raw.decode("utf-8-sig").replace("\r\n", "\n")
    except UnicodeDecodeError as exc:
        raise ConsentFormError(f"not UTF-8 text (byte {exc.start})", path) from None
    if not text.startswith("---\n"):
        raise ConsentFormError("a consent form starts with a YAML header between '---' lines", path, 1)
    end = text.find("\n---\n", 4)
    if end < 0:
        raise ConsentFormError("the YAML header is not closed by a '---' line", path)
    try:
        header, _ = parse_yaml(text[4:end], path, "consent form header", first_line=2)
    except ConfigError as exc:
        raise ConsentFormError(f"header: {exc.reason}", path, exc.line) from None
    header = header or {}
    if not isinstance(header, dict) or not header.get("title"):
        raise ConsentFormError("the header needs a 'title'", path, 2)
    for key in ("researchers", "ethics"):
        if not header.get(key):
            raise ConsentFormError(f"the header needs '{key}'", path, 2)
    body = re.sub(r"<!--.*?-->", "", text[end + 5:], flags=re.S).strip() + "\n"
    headings = [h.strip().rstrip("#").strip() for h in re.findall(r"^##\s+(.+)$", body, flags=re.M)]
    lower = {h.lower() for h in headings}
    missing = [s for s in REQUIRED_SECTIONS if s.lower() not in lower]
    if missing:
        raise ConsentFormError(f"missing sections (as '## ' headings): {', '.join(missing)}", path)
    return ConsentForm(path=path, version=hashlib.sha256(raw).hexdigest(), header=header, body=body)
