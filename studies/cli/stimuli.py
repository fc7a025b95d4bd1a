"""``affectlab stimuli render SPEC.yaml -o DIR``: render a stimulus set and its manifests."""


def add_parser(sub):
    p = sub.add_parser("stimuli", help="point-light and stick-figure stimulus sets")
    actions = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    r = actions.add_parser("render", help="render every stimulus of a YAML spec")
    r.add_argument("spec", help="the stimulus-set YAML (see stimuli.stimulus_set)")
    r.add_argument("-o", "--output", required=True, help="folder for the files and manifest.json/.csv")
    r.add_argument("--overwrite", action="store_true", help="replace a set already in that folder")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.set_defaults(run=run_render)


def run_render(args):
    from stimuli.stimulus_set import load_spec, render_set

    manifest = render_set(load_spec(args.spec), args.output, progress=not args.quiet, overwrite=args.overwrite)
    print(f"rendered {len(manifest['stimuli'])} stimuli into {args.output} (manifest.json, manifest.csv)")
    return 0
