"""The commands of every study type, made from the registry (:mod:`studies.study_types`).

``affectlab NAME ACTION`` for each registered type: ``build`` (stimuli and a runnable study
folder from a YAML), ``run`` (a PsychoPy session on the built folder), ``simulate``
(simulated participants in the runner's file format), ``analyze`` (tables, figures,
report) and ``export`` (long, wide or SPSS tables), with the type's extra options and,
before them, its own actions. What the actions share is done here once: a build's
warnings collected into ``build_report.md`` (:func:`studies.building.build_quietly`, which
also leaves no trace of a failed build), the checks that a folder is a built study and
that data are this type's, and the writing of an export; the type's members do the rest.
"""
from __future__ import annotations

from functools import partial
from pathlib import Path

from studies.study_types import get, names

from .actions import add_action, add_actions


def plural(n: int, noun: str) -> str:
    """``1 block``, ``2 blocks``, ``0 media files``.

    Parameters
    ----------
    n : int
        The count.
    noun : str
        The noun in the singular; an ``s`` is added unless ``n`` is 1.
    """
    return f"{n} {noun}{'' if n == 1 else 's'}"


def add_parser(sub) -> None:
    """``affectlab NAME ...`` of every registered study type.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``.
    """
    for name in names():
        add_study_type(sub, get(name))


def add_study_type(sub, kind) -> None:
    """``affectlab NAME ACTION`` of the study type ``kind``: its own actions, then the shared ones.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``.
    kind : studies.study_types.StudyType
        The study type.
    """
    actions = add_actions(sub, kind.name, kind.help)
    kind.add_actions(actions)
    add_build(actions, kind)
    add_run(actions, kind.run_help)
    add_simulate(actions, kind)
    add_analyze(actions, kind)
    add_export(actions, kind)


def _run_with_options(parser, kind, action: str, run):
    """Add ``kind``'s extra options of ``action`` to its parser, last, and set its ``run`` to
    ``run(kind, dests, args)``, ``dests`` being those options' names; returns the parser."""
    dests = tuple(parser.add_argument(*o.flags, **o.settings).dest for o in kind.options.get(action, ()))
    parser.set_defaults(run=partial(run, kind, dests))
    return parser


def _given(args, dests) -> dict:
    return {d: getattr(args, d) for d in dests}


def add_build(actions, kind):
    """The ``build`` action's parser; its ``run`` is :func:`build_into`.

    Parameters
    ----------
    actions : argparse._SubParsersAction
        The actions of ``affectlab NAME``.
    kind : studies.study_types.StudyType
        The study type.
    """
    b = add_action(actions, "build", kind.build_help, partial(build_into, kind))
    b.add_argument("study", help=f"the study YAML (e.g. {kind.example})")
    b.add_argument("-o", "--output", required=True, help="the study folder to create")
    b.add_argument("--overwrite", action="store_true", help="replace a build already in that folder")
    b.add_argument("--quiet", action="store_true", help="print only errors (warnings go to build_report.md)")
    return b


def build_into(kind, args) -> int:
    """The ``build`` action: read ``args.study`` with the type's ``load``, build it (its
    builder keeps the output-folder rule) with the warnings into ``build_report.md``, and
    print the type's summary line unless ``--quiet``.

    Parameters
    ----------
    kind : studies.study_types.StudyType
        The study type.
    args : argparse.Namespace
        The parsed command line: ``study`` (the study YAML), ``output``, ``overwrite`` and
        ``quiet``.
    """
    from studies.building import build_quietly

    study = kind.load(args.study)
    report = build_quietly(lambda: kind.build(study, args.output, progress=not args.quiet, overwrite=args.overwrite),
                           args.output, quiet=args.quiet)
    if not args.quiet:
        print(kind.build_summary(report, args.output))
    return 0


def add_run(actions, help_text: str):
    """The ``run`` action of a built study folder (its ``study.yaml``; data in ``data/``).

    Parameters
    ----------
    actions : argparse._SubParsersAction
        The actions of ``affectlab NAME``.
    help_text : str
        The action's help (the type's ``run_help``).
    """
    from .session import add_run_options

    r = add_action(actions, "run", help_text, run_built_session)
    r.add_argument("study_dir", help="a built study folder (its study.yaml; data in STUDY_DIR/data by default)")
    add_run_options(r, data_required=False)
    return r


def run_built_session(args):
    """The ``run`` action: a session of the built folder's ``study.yaml``, its data in
    ``STUDY_DIR/data`` unless ``--data`` says otherwise; returns the exit status.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``study_dir`` and the session options
        (:func:`studies.cli.session.add_run_options`).
    """
    from .session import run as run_session

    args.study = str(built_study(args.study_dir))
    args.data = args.data or str(Path(args.study_dir) / "data")
    return run_session(args)


def add_simulate(actions, kind):
    """The ``simulate`` action's parser, with the type's extra options; its ``run`` is
    :func:`simulate_into`.

    Parameters
    ----------
    actions : argparse._SubParsersAction
        The actions of ``affectlab NAME``.
    kind : studies.study_types.StudyType
        The study type.
    """
    s = actions.add_parser("simulate", help="simulated participants (no window), the runner's file format")
    s.add_argument("study_dir", help="a built study folder")
    s.add_argument("--participants", type=int, default=kind.participants,
                   help=f"how many (default {kind.participants})")
    s.add_argument("-o", "--output", required=True, help="the BIDS data folder to write")
    s.add_argument("--seed", type=int, default=0)
    return _run_with_options(s, kind, "simulate", simulate_into)


def simulate_into(kind, dests, args) -> int:
    """The ``simulate`` action: ``study_dir`` must be a built study folder, and one this
    type's builder wrote (refused before anything is written); the type's ``simulate``
    writes the sessions, and one line says how many.

    Parameters
    ----------
    kind : studies.study_types.StudyType
        The study type.
    dests : tuple of str
        The ``dest`` names of the type's extra options of the action, passed on as keywords.
    args : argparse.Namespace
        The parsed command line: ``study_dir``, ``participants``, ``output`` (the data
        folder), ``seed`` and the extra options.
    """
    from studies.simulation import check_built_type

    study = built_study(args.study_dir)
    check_built_type(study, kind.name)
    ids = kind.simulate(study, args.participants, args.output, seed=args.seed, progress=True, **_given(args, dests))
    print(f"simulated {plural(len(ids), kind.respondent)} into {args.output} (SYNTHETIC)")
    return 0


def built_study(study_dir) -> Path:
    """The ``study.yaml`` of a built study folder; a missing folder or one without it
    is refused with one line naming the folder.

    Parameters
    ----------
    study_dir : str or Path
        The folder given (the ``-o`` of a build).
    """
    from motion_core.errors import ParameterError

    folder = Path(study_dir)
    if not folder.is_dir():
        raise ParameterError(f"{study_dir}: no such folder (give a built study folder, the -o of a build)")
    if not (folder / "study.yaml").is_file():
        raise ParameterError(f"{study_dir}: not a built study folder (no study.yaml)")
    return folder / "study.yaml"


def existing_data(data, what: str = "a BIDS data folder") -> Path:
    """``data`` if it exists; else one line saying it does not.

    Parameters
    ----------
    data : str or Path
        The data folder or file given.
    what : str, default "a BIDS data folder"
        What should have been given, for the message.
    """
    from motion_core.errors import ParameterError

    if not Path(data).exists():
        raise ParameterError(f"{data}: no such file or folder (give {what})")
    return Path(data)


def this_types_data(kind, args) -> None:
    """The data of an ``analyze`` or ``export``: it must exist, and a data folder must not
    hold another study type's sessions (which would read as "0 with ratings"): one line
    names the type and the command that reads it, unless the type still reads them
    (``reads_other_types``: the questionnaire reads any type's post-session items). A
    type whose data may be a CSV (a ``--csv`` option) skips the second check for one.

    Parameters
    ----------
    kind : studies.study_types.StudyType
        The study type.
    args : argparse.Namespace
        The parsed command line: ``data``, ``action`` and, for a type with it, ``csv``; the
        checked :class:`~analysis.datafolder.DataFolder` is set as ``data_folder``.
    """
    from motion_core.errors import ParameterError
    from studies.simulation import check_data_type

    existing_data(args.data, "a BIDS data folder, or a CSV with --csv" if hasattr(args, "csv") else
                  "a BIDS data folder")
    if getattr(args, "csv", False):
        return
    from analysis.datafolder import DataFolder

    args.data_folder = DataFolder(args.data)   # read once, by this check and the analysis or export after it
    try:
        check_data_type(args.data_folder, kind.name, args.action)
    except ParameterError:
        if not kind.reads_other_types(args.data_folder):
            raise


def read_data(args):
    """What a type's ``analyze`` and ``export`` take: the
    :class:`~analysis.datafolder.DataFolder` of ``args.data`` that :func:`this_types_data`
    checked (read once, for the check and the analysis), or the path of a CSV given with
    ``--csv``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``data`` (and ``csv``, ``data_folder`` when set).
    """
    from analysis.datafolder import DataFolder

    if getattr(args, "csv", False):
        return args.data
    return getattr(args, "data_folder", None) or DataFolder(args.data)


def add_analyze(actions, kind):
    """The ``analyze`` action's parser, with the type's extra options; its ``run`` is
    :func:`analyze_into`.

    Parameters
    ----------
    actions : argparse._SubParsersAction
        The actions of ``affectlab NAME``.
    kind : studies.study_types.StudyType
        The study type.
    """
    a = actions.add_parser("analyze", help=kind.analyze_help)
    a.add_argument("data", help="a BIDS data folder")
    a.add_argument("-o", "--output", required=True, help="the report folder (new, empty, or an earlier report)")
    a.add_argument("--overwrite", action="store_true",
                   help="write the report into a folder that holds other files (those of the same names are replaced)")
    return _run_with_options(a, kind, "analyze", analyze_into)


def analyze_into(kind, dests, args) -> int:
    """The ``analyze`` action: the data must exist and be this study type's; the type's
    analysis checks its report folder itself, new, empty or an earlier report, any folder
    with ``--overwrite`` (see :func:`analysis.htmlreport.report_folder`), and removes what
    it created if it fails; its summary lines are printed.

    Parameters
    ----------
    kind : studies.study_types.StudyType
        The study type.
    dests : tuple of str
        The ``dest`` names of the type's extra options of the action, passed on as keywords.
    args : argparse.Namespace
        The parsed command line: ``data``, ``output`` (the report folder), ``overwrite`` and
        the extra options.
    """
    this_types_data(kind, args)
    result = kind.analyze(read_data(args), args.output, overwrite=args.overwrite, **_given(args, dests))
    print(kind.analysis_summary(result, args.output))
    return 0


def add_export(actions, kind):
    """The ``export`` action's parser, with the type's extra options; its ``run`` is
    :func:`export_into`.

    Parameters
    ----------
    actions : argparse._SubParsersAction
        The actions of ``affectlab NAME``.
    kind : studies.study_types.StudyType
        The study type.
    """
    x = actions.add_parser("export", help=kind.export_help)
    x.add_argument("data", help="a BIDS data folder")
    x.add_argument("-o", "--output", required=True, help="the file to write (.csv, or .sav for SPSS)")
    x.add_argument("--format", default=None, choices=("long", "wide", "sav"),
                   help="long: one row per answer; wide: one row per participant (with NAME.codebook.csv beside "
                        "it); sav: SPSS (the wide table, labelled); default: from the extension (.sav: sav, "
                        "else long)")
    x.add_argument("--overwrite", action="store_true", help="replace an existing file")
    return _run_with_options(x, kind, "export", export_into)


def export_into(kind, dests, args) -> int:
    """The ``export`` action: the data must exist and be this type's, and ``-o`` not be a
    folder (even with ``--overwrite``: a folder is never replaced by a file); then the
    type's :class:`analysis.export.Export` is written (:func:`write_export_as_asked`).

    Parameters
    ----------
    kind : studies.study_types.StudyType
        The study type.
    dests : tuple of str
        The ``dest`` names of the type's extra options of the action, passed on as keywords.
    args : argparse.Namespace
        The parsed command line: ``data``, ``output`` (the file), ``format``, ``overwrite``
        and the extra options.
    """
    from motion_core.errors import ParameterError

    this_types_data(kind, args)
    if Path(args.output).is_dir():
        raise ParameterError(f"-o {args.output}: is a folder; export writes a file (e.g. "
                             f"{Path(args.output).name}.csv), and a folder is never replaced")
    return write_export_as_asked(args, kind.export(read_data(args), **_given(args, dests)), kind.rows)


def write_export_as_asked(args, export, what: str = "answers") -> int:
    """Write an :class:`analysis.export.Export` as the ``export`` action's arguments ask
    and say what it wrote (``what``: the rows of the long table).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``output``, ``format``, ``overwrite``, ``data`` and, for a
        type with them, ``csv`` and ``withdrawn_from``.
    export : analysis.export.Export
        The tables to write.
    what : str, default "answers"
        What the long table's rows are (the type's ``rows``), for the line printed.
    """
    import warnings

    from analysis.export import SpssLimitWarning, export_format, write_export
    from consent.outputs import home_of

    fmt = export_format(args.output, args.format)
    home = home_of(args.data, csv=getattr(args, "csv", False), withdrawn_from=getattr(args, "withdrawn_from", None))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SpssLimitWarning)
        paths = write_export(export, args.output, fmt, overwrite=args.overwrite, data_dir=home)
    for w in caught:
        if issubclass(w.category, SpssLimitWarning):   # a text SPSS cannot hold whole: split, and said
            print(f"warning: {w.message}")
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    rows = f"{len(export.long)} {what} of {plural(len(export.wide), 'participant')}"
    if fmt == "wide":
        print(f"wrote {paths[0]} (wide: {rows}; choices and other coded columns as codes, their labels in the "
              f"codebook {paths[1]})")
    else:
        print(f"wrote {paths[0]} ({fmt}: {rows}{'; labels, value labels and measures inside' if fmt == 'sav' else ''})")
    return 0
