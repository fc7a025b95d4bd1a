"""One HTML report layout for every analysis: banner for simulated data, warnings,
sample, methods paragraph, tables, figures, software versions and date.

Every text that reaches the page goes through :func:`analysis.escaping.html_text`;
tables through :func:`analysis.tables.html_table`. The page is self-contained (figures
beside it as PNG files).
"""
from __future__ import annotations

import platform
import sys
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

from analysis.escaping import html_text
from analysis.tables import Table, write_text_atomic, html_table
from motion_core.infrastructure.docs import fill_doc

SIMULATED_BANNER = ("SIMULATED DATA. The participants of this report are simulated by affectlab's observer "
                    "model: no person took part. Do not cite these numbers as findings.")
SYNTHETIC_MOTION_BANNER = ("SYNTHETIC MOTION. The walks of this report come from affectlab's procedural walker, not "
                           "from motion capture: the numbers describe the walker, not how people walk. Do not cite "
                           "them as findings.")

#: the packages whose versions every report names
PACKAGES = ("affectlab", "numpy", "scipy", "pandas", "statsmodels", "pingouin", "scikit-learn", "matplotlib",
            "seaborn")

_CSS = ("body{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em;line-height:1.4}"
        "table.t{border-collapse:collapse;font-size:.85em;margin:.5em 0}"
        "table.t caption{text-align:left;font-weight:bold;padding:.3em 0;white-space:nowrap}"
        "table.t td,table.t th{padding:2px 8px;border-bottom:1px solid #ddd;text-align:left}"
        "table.t th{border-bottom:2px solid #888}"
        ".banner{background:#b00020;color:#fff;padding:.8em 1em;font-weight:bold;font-size:1.1em}"
        ".warning{background:#fff3cd;border:1px solid #e0c060;padding:.6em 1em;margin:.4em 0}"
        ".methods{background:#f4f4f8;border-left:4px solid #557;padding:.6em 1em}"
        ".note{font-size:.8em;color:#444;margin:.1em 0 .8em}figure{margin:1em 0}"
        "figcaption{font-size:.9em;color:#333}")


def software_versions() -> dict:
    """Package -> installed version (``"not installed"`` if missing), Python and the
    platform."""
    versions = {"python": platform.python_version(), "platform": f"{sys.platform} {platform.machine()}"}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


class HtmlReport:
    """A report page built top to bottom, then written with :meth:`write`.

    Parameters
    ----------
    title : str
        The page's heading.
    synthetic : bool or str
        Show the simulated-data banner at the top; a text (a mixed sample's
        :attr:`~analysis.sample.Sample.synthetic`) says which participants are simulated.
    banner : str
        Its text (:data:`SYNTHETIC_MOTION_BANNER` for reports on walker motion rather
        than on simulated participants).
    """

    def __init__(self, title: str, *, synthetic: bool, banner: str = SIMULATED_BANNER):
        self.title = title
        self.synthetic = synthetic
        self.created = datetime.now(timezone.utc)
        if isinstance(synthetic, str):   # some participants simulated, the others real
            banner = (f"SIMULATED AND REAL DATA. {synthetic}. The simulated ones come from affectlab's observer "
                      f"model. Do not cite these numbers as findings.")
        self._parts = [f"<p class='banner'>{html_text(banner)}</p>"] if synthetic else []

    def heading(self, text: str, level: int = 2) -> None:
        """Add a heading (escaped).

        Parameters
        ----------
        text : str
            The heading's text.
        level : int, default 2
            The HTML heading level, 1 to 6 (the page's title is the one ``h1``).
        """
        self._parts.append(f"<h{level}>{html_text(text)}</h{level}>")

    def paragraph(self, text: str, *, css: str = "") -> None:
        """Add a paragraph (escaped).

        Parameters
        ----------
        text : str
            The paragraph's text.
        css : str, optional
            A class of the page's style sheet (``"warning"``, ``"methods"``); none by default.
        """
        cls = f" class='{css}'" if css else ""
        self._parts.append(f"<p{cls}>{html_text(text)}</p>")

    def warning(self, text: str) -> None:
        """Add a warning paragraph (set in red).

        Parameters
        ----------
        text : str
            The warning's text.
        """
        self.paragraph(text, css="warning")

    def sample(self, sample, notes=(), *more: str) -> None:
        """The warnings (``notes``), then the sample section: who took part, who was
        analysed, and ``more`` paragraphs.

        Parameters
        ----------
        sample : analysis.sample.Sample
            Who took part and who was analysed (:meth:`~analysis.sample.Sample.describe`).
        notes : iterable of str, optional
            Warnings shown first (a result's ``notes``).
        *more : str
            Paragraphs added below the sample's.
        """
        for note in notes:
            self.warning(note)
        self.heading("Sample")
        for text in (sample.describe(), *more):
            self.paragraph(text)

    def methods(self, text: str) -> None:
        """The methods paragraph, set apart so it can be copied as it is.

        Parameters
        ----------
        text : str
            The methods paragraph (a result's ``methods_text``).
        """
        self.heading("Methods (paragraph to paste)")
        self.paragraph(text, css="methods")

    def front(self, notes, sample: str, methods: str) -> None:
        """What every report starts with: its warnings, the sample and the methods.

        Parameters
        ----------
        notes : iterable of str
            Warnings shown first (a result's ``notes``).
        sample : str
            The sample in words (:meth:`analysis.sample.Sample.describe`).
        methods : str
            The methods paragraph.
        """
        for note in notes:
            self.warning(note)
        self.heading("Sample")
        self.paragraph(sample)
        self.methods(methods)

    def table(self, table: Table) -> None:
        """Add a table (:func:`analysis.tables.html_table`).

        Parameters
        ----------
        table : analysis.tables.Table
            The table, its title the caption and its notes below it.
        """
        self._parts.append(html_table(table))

    def figure(self, filename: str, caption: str) -> None:
        """Add a figure: an image beside the page, and its caption.

        Parameters
        ----------
        filename : str
            The image's file name, relative to the page (:func:`analysis.plotting.save_figure`
            returns it).
        caption : str
            The caption, also the image's alternative text.
        """
        self._parts.append(f"<figure><img src='{html_text(filename)}' alt='{html_text(caption)}' "
                           f"style='max-width:100%'><figcaption>{html_text(caption)}</figcaption></figure>")

    def software(self) -> None:
        """Software versions and the date of the analysis."""
        self.heading("Software and date")
        versions = "; ".join(f"{k} {v}" for k, v in software_versions().items())
        self.paragraph(f"Analysed {self.created.strftime('%Y-%m-%d %H:%M UTC')} with {versions}.")

    def write(self, path) -> Path:
        """Write the page to ``path`` and the report marker (:data:`REPORT_MARKER`) beside it.

        Parameters
        ----------
        path : str or Path
            The page's file (``report.html``); its folder must exist.

        Returns
        -------
        Path
            ``path``.
        """
        doc = ("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
               f"<title>{html_text(self.title)}</title><style>{_CSS}</style></head><body>"
               f"<h1>{html_text(self.title)}</h1>{''.join(self._parts)}</body></html>\n")
        path = Path(path)
        mark_report_folder(path.parent, self.title)
        write_text_atomic(path, doc)
        return path

    def section(self, heading: str, tables=(), figures=()) -> None:
        """Add a section: its heading, its tables, then its figures.

        Parameters
        ----------
        heading : str
            The section's heading.
        tables : iterable of analysis.tables.Table
            Shown in order (:meth:`table`).
        figures : iterable of (str, str)
            Each figure's file name and caption (:meth:`figure`), in order.
        """
        self.heading(heading)
        for table in tables:
            self.table(table)
        for filename, caption in figures:
            self.figure(filename, caption)

    @fill_doc
    def finish(self, out, timing=None) -> Path:
        """What every analysis report ends with: the display timing (:func:`add_timing`)
        and the software versions; then the page is written to ``report.html`` in ``out``.

        Parameters
        ----------
        out : str or Path
            The report folder (it must exist).
        %(timing)s

        Returns
        -------
        Path
            The page written.
        """
        add_timing(self, timing, out, synthetic=self.synthetic)
        self.software()
        return self.write(Path(out) / "report.html")


REPORT_MARKER = "report.json"
"""The small file every report folder holds (``{"written_by": "affectlab", "report": ...}``):
what tells an earlier report, which a new analysis may replace, from a user's folder."""


def mark_report_folder(folder, title: str = "") -> None:
    """Leave the report marker in ``folder`` (created if missing).

    Parameters
    ----------
    folder : str or Path
        The report folder.
    title : str, optional
        The report's title, recorded in the marker.
    """
    import json

    from motion_core.infrastructure.storage import replace_file

    replace_file(Path(folder) / REPORT_MARKER, json.dumps({"written_by": "affectlab", "report": title}) + "\n",
                 mode=0o644)


def is_report_folder(folder) -> bool:
    """Whether ``folder`` holds an earlier report (the marker, a JSON object written by affectlab).

    Parameters
    ----------
    folder : str or Path
        The folder looked into; a missing folder or an unreadable marker is no report.
    """
    import json

    try:
        marker = json.loads((Path(folder) / REPORT_MARKER).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return isinstance(marker, dict) and marker.get("written_by") == "affectlab"


@fill_doc
def report_state(out, *, overwrite: bool = False) -> str:
    """Check ``out`` as a report folder by the one output-folder rule
    (:mod:`motion_core.infrastructure.outputs`): ``"new"``, ``"empty"``, ``"earlier"`` (an earlier
    report: its marker) or, only with ``overwrite``, ``"foreign"`` (a folder of other
    things, whose same-named files the report replaces). Refused in one line, nothing
    changed: a file, a folder of other things without ``overwrite``, and any folder with a
    symbolic link out of it.

    Parameters
    ----------
    %(out_report)s
    overwrite : bool, default False
        Let a folder of other things through (``--overwrite``): the report's files are
        written over the same-named ones there.
    """
    from motion_core.infrastructure.outputs import output_state

    return output_state(out, ours=is_report_folder, what="report", marker=REPORT_MARKER, foreign_ok=overwrite,
                        hint=", or pass --overwrite to write the report's files over what is there")


def report_folder(analysis):
    """Decorate an analysis ``analysis(source, out, ..., overwrite=False)`` (its second
    argument the report folder) so that the folder is checked (:func:`report_state`) before
    anything is read or written, whoever calls it. An earlier report is replaced when the
    analysis is complete (saying so), and put back as it was if the analysis fails; what a
    failed analysis created in a new or empty folder is removed. The report is registered
    for a later withdrawal only then (:func:`consent.outputs.settled`): a put-back report
    keeps its own registration.

    Parameters
    ----------
    analysis : callable
        ``analysis(source, out, *args, **kwargs)`` writing a report into ``out``.

    Returns
    -------
    callable
        The checked analysis, with an ``overwrite=False`` keyword of its own.
    """
    import functools

    from consent.outputs import settled
    from motion_core.infrastructure.outputs import recover_stale, replaced_in_place
    from motion_core.infrastructure.storage import removed_on_failure

    @functools.wraps(analysis)
    def checked(source, out, *args, overwrite: bool = False, **kwargs):
        recover_stale(out, in_place=True)          # what a killed earlier run left beside it
        earlier = report_state(out, overwrite=overwrite) == "earlier"
        with settled(), replaced_in_place(out, what="report") if earlier else removed_on_failure(out):
            mark_report_folder(out)
            return analysis(source, out, *args, **kwargs)
    return checked


@fill_doc
def add_timing(report: HtmlReport, timing, out, *, synthetic: bool) -> None:
    """The "Display timing" section (frame rates and dropped frames per session, from
    :func:`analysis.sessions.display_timing`) and its CSV table; nothing for sessions
    without timing (simulated ones).

    Parameters
    ----------
    report : HtmlReport
        The page the section is added to.
    timing : pandas.DataFrame or None
        One row per session (:func:`analysis.sessions.display_timing`); None or empty adds
        nothing.
    out : str or Path
        The report folder; ``display_timing.csv`` and its JSON sidecar go there.
    %(synthetic)s
    """
    from analysis.tables import Table, write_table

    if timing is None or timing.empty:
        return
    table = Table("display_timing", "Display timing per session", timing)
    write_table(table, out, synthetic=synthetic)
    report.heading("Display timing")
    warned = int((timing["timing_warnings"] > 0).sum())
    late = int(timing["timed_out"].sum()) if "timed_out" in timing else 0
    late_text = (f"{late} trial(s) timed out (no answer by the deadline; left out of the analyses, "
                 f"{int(timing['repeats'].sum())} shown again); " if late else "")
    report.paragraph(f"{len(timing)} session(s); {int(timing['dropped_frames'].sum())} dropped frames in all "
                     f"(at most {int(timing['dropped_frames_max'].max())} in one trial); {late_text}{warned} "
                     f"session(s) started with a timing warning (frame rate off the monitor's nominal refresh by "
                     f"over 5%, or stimuli it cannot show in whole frames): see the session headers.")
    if warned:
        report.warning("Stimulus timing in the warned sessions was not what the study specifies; check the "
                       "display (vertical sync, refresh rate) before running more sessions.")
    report.table(table)
