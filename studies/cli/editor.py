"""``affectlab editor``: the expert feature editor (Etemad 2014, 7.4-7.5).

Two forms, told apart by their number of positionals (a study folder literally named
``aggregate`` is written ``./aggregate``)::

    affectlab editor NEUTRAL.bvh|STUDY_DIR --out SESSIONS_DIR [--expert ID] [--port N]
    affectlab editor aggregate SESSIONS_DIR -o FEATURES_DIR
"""

USAGE = ("affectlab editor NEUTRAL.bvh|STUDY_DIR --out SESSIONS_DIR [--expert ID] [--port N]\n"
         "       affectlab editor aggregate SESSIONS_DIR -o FEATURES_DIR")


def add_parser(sub):
    """Add the ``affectlab editor`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    p = sub.add_parser("editor", usage=USAGE, help="the expert feature editor (a local web page) and aggregation",
                       description="Serve the expert feature editor on 127.0.0.1 (prints the address to open, "
                                   "with its token), or aggregate the experts' saved sets (Eq. 7.5).")
    p.add_argument("target", nargs="+", metavar="NEUTRAL.bvh|STUDY_DIR | aggregate SESSIONS_DIR",
                   help="a neutral BVH (best an average cycle) or a built synthesis study folder; "
                        "or 'aggregate' and a sessions folder")
    p.add_argument("-o", "--out", required=True,
                   help="serving: the sessions folder (created); aggregating: the features folder to write")
    p.add_argument("--expert", help="open this expert's session directly (letters and digits, 1-32; no names)")
    p.add_argument("--port", type=int, default=0, help="port on 127.0.0.1 (default: a free one)")
    p.set_defaults(run=run)


def run(args):
    """Run ``affectlab editor``: serve the editor, or aggregate with ``aggregate
    SESSIONS_DIR``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``target`` (a neutral BVH or a built synthesis study
        folder; or ``aggregate`` and a sessions folder), ``out``, ``expert`` (an expert id,
        optional) and ``port`` (0: a free one).
    """
    from motion_core._checks import check_int
    from motion_core.errors import ParameterError

    if len(args.target) == 2 and args.target[0] == "aggregate":
        if args.expert is not None or args.port != 0:
            raise ParameterError("--expert and --port belong to serving; 'editor aggregate' takes SESSIONS_DIR -o DIR")
        return run_aggregate(args.target[1], args.out)
    if len(args.target) != 1:
        raise ParameterError(f"expected NEUTRAL.bvh|STUDY_DIR, or 'aggregate SESSIONS_DIR'; got "
                             f"{' '.join(args.target)!r}")
    check_int("--port", args.port, minimum=0, maximum=65535)
    return run_serve(args.target[0], args.out, args.expert, args.port)


def run_serve(source_path, out, expert, port):
    """Serve the feature editor on 127.0.0.1 until Ctrl+C; returns 0.

    Parameters
    ----------
    source_path : str or Path
        A neutral BVH (best an average cycle) or a built synthesis study folder.
    out : str or Path
        The sessions folder: new, or one of earlier sessions to resume (checked first).
    expert : str or None
        Open this expert's session directly (1 to 32 letters and digits).
    port : int
        The port on 127.0.0.1, 0 to 65535; 0 takes a free one.
    """
    from studies.editor.server import serve
    from studies.editor.sessions import check_sessions_folder
    from studies.editor.source import load_source

    earlier = check_sessions_folder(out)   # before reading the neutral: a refused folder fails at once
    source = load_source(source_path)

    def announce(url):
        where = f"resuming the sessions in {out}" if earlier else f"new sessions folder {out}"
        print(f"affectlab editor: {source.file} ({source.neutral.n_frames} frames at {source.neutral.fps:g} fps), "
              f"{where}", flush=True)
        print(f"open {url}", flush=True)
        print("stop with Ctrl+C; every saved step stays in the sessions folder", flush=True)

    try:
        serve(source, out, expert=expert, port=port, announce=announce)
    except KeyboardInterrupt:  # pragma: no cover - interactive stop
        pass
    return 0


def run_aggregate(sessions, out):
    """Aggregate the experts' saved feature sets (Eq. 7.5) and print the summary; returns 0.

    Parameters
    ----------
    sessions : str or Path
        The editor's sessions folder.
    out : str or Path
        The features folder to write.
    """
    from studies.editor.aggregate import aggregate_sessions

    result = aggregate_sessions(sessions, out)
    print(result.summary())
    return 0
