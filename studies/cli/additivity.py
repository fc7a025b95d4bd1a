"""``affectlab additivity build|run|simulate|analyze|export``: the additivity study, end to end."""


def add_parser(sub):
    from . import _study

    actions = _study.add_study_type(sub, "additivity", "the additivity study of Etemad (2014), chapter 5")
    _study.add_build(actions, "average walks, substitute limbs, render the stimuli",
                     "studies/additivity/examples/synthetic.yaml", run_build)
    _study.add_run(actions, "a real PsychoPy session on a built study folder")
    _study.add_simulate(actions, run_simulate, participants=25)
    a = _study.add_analyze(actions, "tables, figures 5.5-5.9 and an HTML report", run_analyze)
    a.add_argument("--csv", action="store_true", help="DATA is a tidy CSV of ratings (see analysis.additivity.model.from_csv)")
    a.add_argument("--withdrawn-from", metavar="DATA_DIR",
                   help="with --csv: refuse ratings of participants withdrawn from this study's data folder "
                        "(default: the CSV's folder)")
    x = _study.add_export(actions, "the ratings as a long or wide table, or an SPSS file with labels", run_export)
    x.add_argument("--csv", action="store_true", help="DATA is a tidy CSV of ratings")
    x.add_argument("--value", default="normalized", choices=("normalized", "rating"),
                   help="what the wide table and the SPSS file hold per class x condition (default normalized)")
    x.add_argument("--free-text", action="store_true",
                   help="include typed answers to the post-session questions; left out by default")


def run_build(args):
    from studies.additivity.build import build_study
    from studies.additivity.config import load_additivity

    from ._study import build_with

    return build_with(args, load_additivity, build_study, lambda r: (
        f"built {r['stimuli']} stimuli in {args.output} (study.yaml, manifest.json, build_report.md, "
        f"contact_sheet.png)"))


def run_simulate(args):
    from studies.additivity.simulate import simulate_sessions

    from ._study import simulate_into

    return simulate_into(args, simulate_sessions)


def run_analyze(args):
    from analysis.additivity.report import analyze

    from ._study import data_folder

    result = analyze(args.data if args.csv else data_folder(args), args.output, csv=args.csv,
                     withdrawn_from=args.withdrawn_from, overwrite=args.overwrite)
    s = result.sample
    print(f"analysed {s.n_included} of {len(s.participants)} participants "
          f"(excluded by validation: {', '.join(sorted(s.excluded)) or 'none'}); report: {args.output}/report.html")
    for note in result.notes:
        print(f"warning: {note}")
    return 0


def run_export(args):
    from pathlib import Path

    from analysis.datafolder import DataFolder
    from analysis.export import additivity_export

    from ._study import data_folder, export_to

    # a ratings CSV is checked against the tombstones of its own folder
    folder = DataFolder(Path(args.data).parent) if args.csv else data_folder(args)
    export = additivity_export(folder, ratings_csv=args.data if args.csv else None, value=args.value,
                               free_text=args.free_text)
    return export_to(args, export, "ratings")
