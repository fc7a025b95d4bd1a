"""What a study type provides: the :class:`StudyType` protocol.

A study type is a class that subclasses :class:`StudyType` and sets its members; one
instance of it is registered (:func:`studies.study_types.register`), and the command
line's driver (:mod:`studies.cli.study_commands`) makes ``affectlab NAME build|run|
simulate|analyze|export`` of it, with the type's own extra options and actions.

The members that read a file or compute import what they need when called, so that
registering the types (which every ``affectlab`` command does) stays cheap.
"""
from __future__ import annotations

import inspect
from dataclasses import dataclass, field
from typing import Any, ClassVar, Mapping, Protocol, runtime_checkable
from motion_core.infrastructure.docs import fill_doc

__all__ = ["ACTIONS", "DEFAULTED", "Option", "StudyType", "check_study_type", "members", "option"]

ACTIONS = ("build", "run", "simulate", "analyze", "export")
"""The actions every study type has, in the order ``affectlab NAME --help`` lists them."""


@dataclass(frozen=True)
class Option:
    """One extra command-line option of a shared action: what
    :meth:`argparse.ArgumentParser.add_argument` takes (``flags``, ``settings``). Its value
    is passed to the type's member of that action as a keyword (argparse's ``dest``)."""

    flags: tuple
    settings: Mapping = field(default_factory=dict)


def option(*flags: str, **settings) -> Option:
    """An :class:`Option`: ``option("--csv", action="store_true", help="...")``.

    Parameters
    ----------
    *flags : str
        The option's flags (``"--csv"``; ``"-o", "--output"``).
    **settings : dict
        The rest of :meth:`argparse.ArgumentParser.add_argument`'s keywords (``action``,
        ``default``, ``choices``, ``help``, ...).
    """
    return Option(tuple(flags), dict(settings))


@runtime_checkable
class StudyType(Protocol):
    """A study type: its configuration, build, simulated answers, analysis and export.

    Subclass it, set the data members and write the methods; the defaults (``options``,
    ``respondent``, ``rows``, ``schemas``, :meth:`add_actions`, :meth:`schema_model`,
    :meth:`reads_other_types`) fit a type with no extras and one configuration format,
    its study YAML.

    Attributes
    ----------
    name : str
        The subcommand (``affectlab NAME``), a lower-case word; also what the type's
        builder writes into ``manifest.json`` (``builder``) and the first line of the built
        ``study.yaml`` (``# written by 'affectlab NAME build'``), by which sessions and
        data folders are told apart.
    help : str
        The help of ``affectlab NAME``.
    example : str
        An example study YAML, named in the help of ``build``.
    build_help, run_help, analyze_help, export_help : str
        The help of each action.
    participants : int
        How many participants ``simulate`` writes by default.
    options : mapping
        Extra options of the shared actions: action name -> tuple of :class:`Option`.
    respondent : str
        What ``simulate`` calls one simulated participant (``respondent``).
    rows : str
        What the rows of the long export are (``ratings``, ``answers``).
    schemas : mapping
        The configuration formats the type reads, served by ``affectlab schema NAME``
        and the configuration reference: schema name -> what the file is. Empty (the
        default): one, the study YAML (:attr:`config`), under the type's name and
        described by ``help``; :meth:`schema_model` gives each one's model.
    """

    name: ClassVar[str]
    help: ClassVar[str]
    example: ClassVar[str]
    build_help: ClassVar[str]
    run_help: ClassVar[str]
    analyze_help: ClassVar[str]
    export_help: ClassVar[str]
    participants: ClassVar[int]
    options: ClassVar[Mapping] = {}
    respondent: ClassVar[str] = "participant"
    rows: ClassVar[str] = "answers"
    schemas: ClassVar[Mapping] = {}

    @property
    def config(self) -> type:
        """The configuration model (a pydantic model) of the study YAML."""

    @fill_doc
    def load(self, path) -> Any:
        """The study YAML at ``path`` read and validated into :attr:`config` (bad input:
        :class:`~motion_core.errors.ConfigError`, naming the file and key).

        Parameters
        ----------
        %(path_yaml)s
        """

    @fill_doc
    def build(self, study, out, *, progress: bool = True, overwrite: bool = False) -> dict:
        """Build ``study`` (from :meth:`load`) into the folder ``out``: stimuli,
        ``manifest.json``, ``build_report.md`` and the runnable ``study.yaml``; returns the
        build report. It keeps the output-folder rule (decorate the builder with
        :func:`studies.building.rebuilt_whole`): a folder of other things is refused
        before anything is read or written.

        Parameters
        ----------
        %(study_config)s
        %(out_build)s
        %(progress)s
        %(overwrite_build)s
        """

    @fill_doc
    def build_summary(self, report: dict, out) -> str:
        """The line ``build`` prints for ``report`` (unless ``--quiet``).

        Parameters
        ----------
        %(report_build)s
        %(out_built)s
        """

    @fill_doc
    def simulate(self, study_yaml, n: int, data_dir, *, seed: int = 0, progress: bool = False,
                 **options) -> list:
        """Write ``n`` simulated participants' sessions of the built ``study_yaml`` into
        ``data_dir`` in the runner's file format; returns their ids.

        Parameters
        ----------
        %(study_yaml_simulate)s
        %(options_action)s
        """

    @fill_doc
    def analyze(self, data, out, *, overwrite: bool = False, **options) -> Any:
        """Analyse ``data`` and write the report into ``out``; returns the result (an
        :class:`analysis.results.AnalysisResult`) that :meth:`analysis_summary` describes.
        ``data`` is the :class:`analysis.datafolder.DataFolder` of the study's data folder,
        read once for the driver's checks and the analysis (or the path of a CSV, for a
        type with a ``--csv`` option); :func:`analysis.reporting.report_analysis` of the
        type's compute function does the report folder, its registration for withdrawal
        and the display timing.

        Parameters
        ----------
        %(data_action)s
        %(out_report)s
        %(overwrite_report)s
        %(options_action)s
        """

    @fill_doc
    def analysis_summary(self, result, out) -> str:
        """The lines ``analyze`` prints for ``result`` (the report in ``out``).

        Parameters
        ----------
        %(result_summary)s
        """

    @fill_doc
    def export(self, data, **options):
        """The :class:`analysis.export.Export` (long and wide tables, labels) of ``data``
        (a :class:`analysis.datafolder.DataFolder`, or a CSV's path as for :meth:`analyze`).

        Parameters
        ----------
        %(data_action)s
        %(options_action)s
        """

    @fill_doc
    def add_actions(self, actions) -> None:
        """Add the type's own actions (before the shared ones) to the argparse
        sub-parsers ``actions`` of ``affectlab NAME``; each sets its ``run``. The default
        adds none.

        Parameters
        ----------
        %(actions_type)s
        """

    def observer(self) -> tuple:
        """The simulated participant ``simulate`` uses by default, as ``(answers, model)``:
        the answers function (:func:`studies.simulation.trial_answers`) and its model; the
        observer autopilot (``"responses": {"default": "observer"}``,
        :class:`studies.autopilot.Autopilot`) answers a real session with it. The default:
        the type has none (``NotImplementedError``)."""
        raise NotImplementedError(f"study type {self.name!r} has no simulated observer for the autopilot")

    def schema_model(self, name: str) -> type:
        """The pydantic model of the configuration format ``name`` (a key of
        :attr:`schemas`, or the type's name when that is empty); the default is
        :attr:`config`.

        Parameters
        ----------
        name : str
            One of the type's schema names (``affectlab schema NAME``).
        """
        return self.config

    def reads_other_types(self, data) -> bool:
        """Whether this type still reads ``data``, a data folder of another type's sessions
        (which ``analyze`` and ``export`` otherwise refuse).

        Parameters
        ----------
        data : analysis.datafolder.DataFolder
            A data folder whose sessions another study type wrote.
        """
        return False


DEFAULTED = ("options", "respondent", "rows", "schemas", "add_actions", "schema_model", "observer",
             "reads_other_types")
"""The members :class:`StudyType` gives a default; a type must provide every other one."""


def members() -> tuple:
    """The names of the members of :class:`StudyType`, data members first."""
    data = tuple(StudyType.__annotations__)
    methods = tuple(name for name, value in vars(StudyType).items()
                    if not name.startswith("_") and (callable(value) or isinstance(value, property)))
    return data + tuple(m for m in methods if m not in data)


_KEYWORDS = {"build": ("progress", "overwrite"), "simulate": ("seed", "progress"), "analyze": ("overwrite",)}


def check_study_type(kind) -> None:
    """Refuse (``TypeError``, one line naming the type and the member) a study type that
    does not provide every member of :class:`StudyType`, or whose members do not take
    what the driver passes them.

    Parameters
    ----------
    kind : StudyType
        The study type to check, an instance.
    """
    import re

    label = getattr(kind, "name", type(kind).__name__)
    # looked up on the class (an instance's own attributes too), so that no property is
    # evaluated: ``config`` imports the model, which registering must not do
    own = getattr(kind, "__dict__", {})
    missing = [m for m in members() if m not in own and (not hasattr(type(kind), m) or m not in DEFAULTED and
                                                         getattr(type(kind), m) is vars(StudyType).get(m))]
    if missing:
        raise TypeError(f"study type {label!r}: missing {', '.join(missing)} (see studies.study_types.StudyType)")
    if not isinstance(kind.name, str) or not re.fullmatch(r"[a-z]+", kind.name):
        raise TypeError(f"study type {label!r}: name must be one lower-case word (a-z); got {kind.name!r}")
    texts = ("help", "example", "build_help", "run_help", "analyze_help", "export_help", "respondent", "rows")
    for text in texts:
        if not isinstance(getattr(kind, text), str) or not getattr(kind, text):
            raise TypeError(f"study type {label!r}: {text} must be a non-empty text; got {getattr(kind, text)!r}")
    if not isinstance(kind.participants, int) or kind.participants < 1:
        raise TypeError(f"study type {label!r}: participants must be a whole number >= 1; got "
                        f"{kind.participants!r}")
    unknown = set(kind.options) - {"simulate", "analyze", "export"}
    if unknown or not all(isinstance(o, Option) for opts in kind.options.values() for o in opts):
        raise TypeError(f"study type {label!r}: options maps simulate, analyze or export to Option()s; got "
                        f"{dict(kind.options)!r}")
    if not all(isinstance(k, str) and re.fullmatch(r"[a-z][a-z-]*", k) and isinstance(v, str) and v
               for k, v in kind.schemas.items()):
        raise TypeError(f"study type {label!r}: schemas maps lower-case names (a-z, -) to what each file is; got "
                        f"{dict(kind.schemas)!r}")
    for method, keywords in _KEYWORDS.items():
        taken = inspect.signature(getattr(kind, method)).parameters
        absent = [k for k in keywords if k not in taken]
        if absent:
            raise TypeError(f"study type {label!r}: {method}() must take the keyword(s) {', '.join(absent)}")
