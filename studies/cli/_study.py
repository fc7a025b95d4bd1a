"""The actions every study type has, declared once: ``build`` (stimuli and a runnable
study folder from a YAML), ``run`` (a PsychoPy session on the built folder),
``simulate`` (simulated participants in the runner's file format), ``analyze`` (tables,
figures, report) and ``export`` (long, wide or SPSS tables). Each study type's CLI module
adds these with its own ``run_*`` functions and help texts, and its own extra actions."""
from __future__ import annotations

from pathlib import Path


def plural(n: int, noun: str) -> str:
    """``1 block``, ``2 blocks``, ``0 media files``."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


def add_study_type(sub, name: str, help_text: str):
    """The ``affectlab NAME ACTION`` parser of a study type; returns its actions."""
    p = sub.add_parser(name, help=help_text)
    return p.add_subparsers(dest="action", metavar="ACTION", required=True)


def build_with(args, load, build, summary) -> int:
    """The ``build`` action: read ``args.study`` with ``load``, ``build(study, out,
    progress=, overwrite=)`` with its warnings into ``build_report.md``, and print
    ``summary(report)`` unless ``--quiet``."""
    from studies.building import build_quietly

    study = load(args.study)
    report = build_quietly(lambda: build(study, args.output, progress=not args.quiet, overwrite=args.overwrite),
                           args.output, quiet=args.quiet)
    if not args.quiet:
        print(summary(report))
    return 0


def add_build(actions, help_text: str, example: str, run):
    b = actions.add_parser("build", help=help_text)
    b.add_argument("study", help=f"the study YAML (e.g. {example})")
    b.add_argument("-o", "--output", required=True, help="the study folder to create")
    b.add_argument("--overwrite", action="store_true", help="replace a build already in that folder")
    b.add_argument("--quiet", action="store_true", help="print only errors (warnings go to build_report.md)")
    b.set_defaults(run=run)
    return b


def add_run(actions, help_text: str):
    """The ``run`` action of a built study folder (its ``study.yaml``; data in ``data/``)."""
    from .session import add_run_options

    r = actions.add_parser("run", help=help_text)
    r.add_argument("study_dir", help="a built study folder (its study.yaml; data in STUDY_DIR/data by default)")
    add_run_options(r, data_required=False)
    r.set_defaults(run=run_built_session)
    return r


def run_built_session(args):
    from .session import run as run_session

    args.study = str(built_study(args.study_dir))
    args.data = args.data or str(Path(args.study_dir) / "data")
    return run_session(args)


def add_simulate(actions, run, *, participants: int):
    s = actions.add_parser("simulate", help="simulated participants (no window), the runner's file format")
    s.add_argument("study_dir", help="a built study folder")
    s.add_argument("--participants", type=int, default=participants, help=f"how many (default {participants})")
    s.add_argument("-o", "--output", required=True, help="the BIDS data folder to write")
    s.add_argument("--seed", type=int, default=0)
    s.set_defaults(run=lambda args: simulate_checked(args, run))
    return s


def simulate_checked(args, run) -> int:
    """The ``simulate`` action: ``study_dir`` must be a built study folder."""
    built_study(args.study_dir)
    return run(args)


def built_study(study_dir) -> Path:
    """The ``study.yaml`` of a built study folder; a missing folder or one without it
    is refused with one line naming the folder."""
    from motion_core.errors import ParameterError

    folder = Path(study_dir)
    if not folder.is_dir():
        raise ParameterError(f"{study_dir}: no such folder (give a built study folder, the -o of a build)")
    if not (folder / "study.yaml").is_file():
        raise ParameterError(f"{study_dir}: not a built study folder (no study.yaml)")
    return folder / "study.yaml"


def existing_data(data, what: str = "a BIDS data folder") -> Path:
    """``data`` if it exists; else one line saying it does not."""
    from motion_core.errors import ParameterError

    if not Path(data).exists():
        raise ParameterError(f"{data}: no such file or folder (give {what})")
    return Path(data)


def this_types_data(args) -> None:
    """The data of an ``analyze`` or ``export``: it must exist, and a data folder must not
    hold another study type's sessions (which would read as "0 with ratings"): one line
    names the type and the command that reads it. ``questionnaire`` reads the post-session
    items of every type's sessions: refused only when they hold none."""
    from motion_core.errors import ParameterError
    from studies.simulation import check_data_type

    existing_data(args.data, "a BIDS data folder, or a CSV with --csv" if hasattr(args, "csv") else
                  "a BIDS data folder")
    if getattr(args, "csv", False):
        return
    from analysis.datafolder import DataFolder

    args.data_folder = DataFolder(args.data)   # read once, by this check and the analysis or export after it
    try:
        check_data_type(args.data_folder, args.command, args.action)
    except ParameterError:
        if args.command != "questionnaire":
            raise
        from analysis.questionnaire.report import post_session_answers

        if post_session_answers(args.data_folder) is None:   # another study's post-session items are the questionnaire's
            raise


def data_folder(args):
    """The :class:`~analysis.datafolder.DataFolder` of ``args.data`` that
    :func:`this_types_data` checked (a new one when called without it)."""
    from analysis.datafolder import DataFolder

    return getattr(args, "data_folder", None) or DataFolder(args.data)


def simulate_into(args, simulate, who: str = "participant") -> int:
    """Run a study type's ``simulate(study_yaml, n, data_dir, seed=, progress=)`` for the
    ``simulate`` action's arguments and say what it wrote (``who``: one of them, e.g.
    ``respondent``). A study built by another type's builder is refused before anything
    is written."""
    from studies.simulation import check_study_type

    study = Path(args.study_dir) / "study.yaml"
    check_study_type(study, args.command)
    ids = simulate(study, args.participants, args.output, seed=args.seed, progress=True)
    print(f"simulated {plural(len(ids), who)} into {args.output} (SYNTHETIC)")
    return 0


def add_analyze(actions, help_text: str, run):
    a = actions.add_parser("analyze", help=help_text)
    a.add_argument("data", help="a BIDS data folder")
    a.add_argument("-o", "--output", required=True, help="the report folder (new, empty, or an earlier report)")
    a.add_argument("--overwrite", action="store_true",
                   help="write the report into a folder that holds other files (those of the same names are replaced)")
    a.set_defaults(run=lambda args: analyze_into(args, run))
    return a


def analyze_into(args, run) -> int:
    """The ``analyze`` action of every study type: the data must exist and be this study
    type's; the analysis (``run`` passes ``--overwrite`` on) checks its report folder
    itself, new, empty or an earlier report, any folder with ``--overwrite`` (see
    :func:`analysis.htmlreport.report_folder`), and removes what it created if it fails."""
    this_types_data(args)
    return run(args)


def add_export(actions, help_text: str, run):
    x = actions.add_parser("export", help=help_text)
    x.add_argument("data", help="a BIDS data folder")
    x.add_argument("-o", "--output", required=True, help="the file to write (.csv, or .sav for SPSS)")
    x.add_argument("--format", default=None, choices=("long", "wide", "sav"),
                   help="long: one row per answer; wide: one row per participant (with NAME.codebook.csv beside "
                        "it); sav: SPSS (the wide table, labelled); default: from the extension (.sav: sav, "
                        "else long)")
    x.add_argument("--overwrite", action="store_true", help="replace an existing file")
    x.set_defaults(run=lambda args: export_checked(args, run))
    return x


def export_checked(args, run) -> int:
    """The ``export`` action: the data must exist and ``-o`` not be a folder (even with
    ``--overwrite``: a folder is never replaced by a file)."""
    from motion_core.errors import ParameterError

    this_types_data(args)
    if Path(args.output).is_dir():
        raise ParameterError(f"-o {args.output}: is a folder; export writes a file (e.g. "
                             f"{Path(args.output).name}.csv), and a folder is never replaced")
    return run(args)


def export_to(args, export, what: str = "answers") -> int:
    """Write an :class:`analysis.export.Export` as the ``export`` action's arguments ask
    and say what it wrote (``what``: the rows of the long table)."""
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
