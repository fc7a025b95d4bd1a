"""``affectlab demo [-o DIR]``: the main job on the embedded, synthetic default data."""


def add_parser(sub):
    """Add the ``affectlab demo`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    p = sub.add_parser("demo", help="run the main job on the built-in SYNTHETIC walker (no data needed)")
    p.add_argument("-o", "--output", default="demo_output",
                   help="output folder: new, empty, or an earlier demo output (which is replaced); default demo_output")
    p.add_argument("--actors", type=int, default=3)
    p.add_argument("--trials", type=int, default=2)
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=run)


def run(args):
    """Run ``affectlab demo``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``output`` (the demo's folder), ``actors`` and ``trials``
        (of the synthetic walker) and ``quiet`` (no progress bar).
    """
    from studies.demo import run_demo

    summary = run_demo(args.output, actors=args.actors, trials=args.trials, progress=not args.quiet)
    print(f"demo: {summary['walks']} synthetic walks, {summary['accepted_cycles']} accepted cycles")
    print(f"demo: additivity study: {summary['additivity']['included_participants']} simulated participants, "
          f"offsets C {summary['additivity']['offsets_C']}")
    style = summary["style"]
    print(f"demo: style features: time ratio sad {style['extraction']['sad']['time_ratio']:.2f}, happy "
          f"{style['extraction']['happy']['time_ratio']:.2f}; synthesis study inversion means "
          f"{style['inversion_means']}")
    rates = summary["recognition"]["percent_correct"]
    print("demo: recognition (Table 8.1, grouped protocol): " + ", ".join(
        f"{k.split()[1]} {v:.1f}%" for k, v in rates.items() if k.startswith("grouped")))
    print(f"demo: output in {summary['output']}  (summary.md, cycles.png, alignment.png, stimuli/contact_sheet.png, "
          f"additivity/report/report.html, style/synthesis/report/report.html, recognition/report.html, walks/, "
          f"cycles/, averages/, stimuli/, style/)")
    return 0
