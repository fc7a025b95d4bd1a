"""``affectlab stimuli render SPEC.yaml -o DIR``: render a stimulus set and its manifests."""
from .actions import add_action, add_actions


def add_parser(sub):
    """Add the ``affectlab stimuli render|sheet`` parsers to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    actions = add_actions(sub, "stimuli", "point-light and stick-figure stimulus sets")
    r = add_action(actions, "render", "render every stimulus of a YAML spec", run_render)
    r.add_argument("spec", help="the stimulus-set YAML (see stimuli.stimulus_set)")
    r.add_argument("-o", "--output", required=True, help="folder for the files and manifest.json/.csv")
    r.add_argument("--overwrite", action="store_true", help="replace a set already in that folder")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    s = add_action(actions, "sheet", "key frames of every stimulus of a built study (all region combinations)",
                   run_sheet)
    s.add_argument("study_dir", help="a built study folder (with manifest.json)")
    s.add_argument("-o", "--output", required=True, help="FILE.png (long builds add FILE_2.png, ...)")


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
