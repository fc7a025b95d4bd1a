"""``affectlab stimuli render SPEC.yaml -o DIR``: render a stimulus set and its manifests."""


def add_parser(sub):
    """Add the ``affectlab stimuli render|sheet`` parsers to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    p = sub.add_parser("stimuli", help="point-light and stick-figure stimulus sets")
    actions = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    r = actions.add_parser("render", help="render every stimulus of a YAML spec")
    r.add_argument("spec", help="the stimulus-set YAML (see stimuli.stimulus_set)")
    r.add_argument("-o", "--output", required=True, help="folder for the files and manifest.json/.csv")
    r.add_argument("--overwrite", action="store_true", help="replace a set already in that folder")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.set_defaults(run=run_render)
    s = actions.add_parser("sheet", help="key frames of every stimulus of a built study (all region combinations)")
    s.add_argument("study_dir", help="a built study folder (with manifest.json)")
    s.add_argument("-o", "--output", required=True, help="FILE.png (long builds add FILE_2.png, ...)")
    s.set_defaults(run=run_sheet)


def run_render(args):
    """Render every stimulus of a stimulus-set YAML; returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``spec`` (the stimulus-set YAML), ``output`` (the folder),
        ``overwrite`` (replace a set there) and ``quiet`` (no progress bar).
    """
    from stimuli.stimulus_set import load_spec, render_set

    manifest = render_set(load_spec(args.spec), args.output, progress=not args.quiet, overwrite=args.overwrite)
    print(f"rendered {len(manifest['stimuli'])} stimuli into {args.output} (manifest.json, manifest.csv)")
    return 0


def run_sheet(args):
    """Draw key frames of every stimulus of a built study; returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``study_dir`` (a built study folder) and ``output``
        (``FILE.png``).
    """
    from stimuli.output import build_sheet

    pages = build_sheet(args.study_dir, args.output)
    print(f"wrote {', '.join(str(p) for p in pages)}")
    return 0
