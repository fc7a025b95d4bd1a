"""``affectlab additivity build|run|simulate|analyze``: the additivity study, end to end."""


def add_parser(sub):
    p = sub.add_parser("additivity", help="the additivity study of Etemad (2014), chapter 5")
    actions = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    b = actions.add_parser("build", help="average walks, substitute limbs, render the stimuli")
    b.add_argument("study", help="the additivity YAML (e.g. studies/additivity/examples/synthetic.yaml)")
    b.add_argument("-o", "--output", required=True, help="the study folder to create")
    b.add_argument("--overwrite", action="store_true", help="replace a build already in that folder")
    b.add_argument("--quiet", action="store_true")
    b.set_defaults(run=run_build)
    add_run_parser(actions, "a real PsychoPy session on a built study folder")
    s = actions.add_parser("simulate", help="simulated participants (no window), same file format")
    s.add_argument("study_dir")
    s.add_argument("--participants", type=int, default=25)
    s.add_argument("-o", "--output", required=True, help="BIDS data folder to write")
    s.add_argument("--seed", type=int, default=0)
    s.set_defaults(run=run_simulate)
    a = actions.add_parser("analyze", help="tables, figures 5.5-5.9 and an HTML report")
    a.add_argument("data", help="a BIDS data folder, or a tidy CSV with --csv")
    a.add_argument("-o", "--output", required=True, help="report folder")
    a.add_argument("--csv", action="store_true", help="DATA is a tidy CSV of ratings (see analysis.additivity.from_csv)")
    a.set_defaults(run=run_analyze)
    x = add_export_parser(actions, "the ratings as a long or wide table, or an SPSS file with labels")
    x.add_argument("--csv", action="store_true", help="DATA is a tidy CSV of ratings")
    x.add_argument("--value", default="normalized", choices=("normalized", "rating"),
                   help="what the wide table and the SPSS file hold per class x condition (default normalized)")
    x.set_defaults(run=run_export)


def add_export_parser(actions, help_text):
    """The ``export`` action, shared by the additivity and style studies."""
    x = actions.add_parser("export", help=help_text)
    x.add_argument("data", help="a BIDS data folder")
    x.add_argument("-o", "--output", required=True, help="the file to write (.csv, or .sav for --format sav)")
    x.add_argument("--format", default="long", choices=("long", "wide", "sav"),
                   help="long: one row per answer; wide: one row per participant; sav: SPSS (the wide table)")
    x.add_argument("--overwrite", action="store_true", help="replace an existing file")
    return x


def add_run_parser(actions, help_text):
    """The ``run`` action of a built study folder (its ``study.yaml`` and ``data/``),
    shared by the additivity and style studies."""
    from .session import add_run_options

    r = actions.add_parser("run", help=help_text)
    r.add_argument("study_dir", help="a built study folder (its study.yaml; data in STUDY_DIR/data by default)")
    add_run_options(r, data_required=False)
    r.set_defaults(run=run_session)
    return r


def run_build(args):
    from studies.additivity.build import build_study
    from studies.additivity.config import load_additivity

    report = build_study(load_additivity(args.study), args.output, progress=not args.quiet,
                         overwrite=args.overwrite)
    print(f"built {report['stimuli']} stimuli in {args.output} (study.yaml, manifest.json, build_report.md, "
          f"contact_sheet.png)")
    return 0


def run_session(args):
    from pathlib import Path

    from studies.cli.session import run as run_generic

    args.study = str(Path(args.study_dir) / "study.yaml")
    args.data = args.data or str(Path(args.study_dir) / "data")
    return run_generic(args)


def run_simulate(args):
    from pathlib import Path

    from studies.additivity.simulate import simulate_sessions

    ids = simulate_sessions(Path(args.study_dir) / "study.yaml", args.participants, args.output, seed=args.seed,
                            progress=True)
    print(f"simulated {len(ids)} participants into {args.output} (SYNTHETIC)")
    return 0


def run_analyze(args):
    from analysis.additivity_report import analyze

    result = analyze(args.data, args.output, csv=args.csv)
    s = result.sample
    print(f"analysed {s.n_included} of {len(s.participants)} participants "
          f"(excluded by validation: {', '.join(sorted(s.excluded)) or 'none'}); report: {args.output}/report.html")
    for note in result.notes:
        print(f"warning: {note}")
    return 0


def run_export(args):
    from analysis.additivity import validation_failures
    from analysis.additivity_report import load
    from analysis.export import additivity_export, write_export

    loaded = load(args.data, csv=args.csv)
    export = additivity_export(loaded.data, excluded=validation_failures(loaded.data.validation),
                               demographics=loaded.demographics, value=args.value)
    path = write_export(export, args.output, args.format, overwrite=args.overwrite)
    print(f"wrote {path} ({args.format}: {len(export.long)} ratings of {len(export.wide)} participants)")
    return 0
