"""``affectlab reproduce -o DIR``: regenerate the thesis's figures and tables (Etemad 2014,
chapters 4-9) beside the published values, into ``DIR/index.html``."""


def add_parser(sub):
    """Add the ``affectlab reproduce`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    p = sub.add_parser("reproduce", help="regenerate the thesis's figures and tables beside the published values")
    p.add_argument("-o", "--output", required=True, help="output folder (index.html, figures, manifest.json)")
    p.add_argument("--chapter", type=int, nargs="+", choices=(4, 5, 6, 7, 8, 9), default=[4, 5, 6, 7, 8, 9],
                   metavar="N", help="chapters to reproduce (4 to 9; default all)")
    p.add_argument("--data", default=None, metavar="BANDAI_DIR",
                   help="the Bandai folder (with dataset-1, dataset-2), e.g. ../shared/data/bandai; "
                        "without it the SYNTHETIC walker stands in")
    p.add_argument("--quick", action="store_true",
                   help="fewer simulated studies, smaller grids, fewer walks (about a minute; under 2 minutes on "
                        "two cores)")
    p.add_argument("--part", nargs="+", default=None, metavar="NAME",
                   help="run only these parts of the chapters (e.g. ch8.perception, or perception when one chosen "
                        "chapter has it); the others' saved results are reused when current")
    p.add_argument("--force", action="store_true", help="recompute every part, even one whose inputs are unchanged")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(run=run)


def run(args):
    """Run ``affectlab reproduce``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``output`` (the folder), ``chapter`` (chapters 4 to 9),
        ``data`` (the Bandai folder, optional), ``quick``, ``part`` (part names, optional),
        ``force`` (recompute unchanged parts) and ``quiet``.
    """
    from analysis.reproduction_report import agreements_text, parts_text
    from studies.reproduce import run_reproduction

    summary = run_reproduction(args.output, chapters=args.chapter, data=args.data, quick=args.quick, force=args.force,
                               progress=not args.quiet, parts=args.part)
    c = summary["counts"]
    skipped = [p["name"] for p in summary["parts"] if p["status"] == "skipped"]
    failed = [p["name"] for p in summary["parts"] if p["status"] == "failed"]
    print(f"reproduce: {summary['data']}; {parts_text(summary['parts'])} in {summary['seconds']:.0f} s")
    print(f"reproduce: {agreements_text(summary['agreements'])}")
    print(f"reproduce: {c['agrees']} agree in all, {c['differs']} differ (with the reason), {c['cannot']} cannot be "
          f"reproduced, {c['notrun']} not run (their parts were not run)")
    if skipped:
        print(f"reproduce: parts not run (not chosen by --part, no current saved result): {', '.join(skipped)}")
    if failed:
        print(f"reproduce: parts that could not run: {', '.join(failed)} (see the page)")
    print(f"reproduce: wrote {summary['page']}")
    return 0
