"""``affectlab walker --style S --actor N --cycles K -o OUT.bvh``: a synthetic walk."""


def add_parser(sub):
    """Add the ``affectlab walker`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    from motion_core.walker import STYLES

    p = sub.add_parser("walker", help="write a SYNTHETIC walk from the procedural walker")
    p.add_argument("--style", default="neutral", choices=STYLES)
    p.add_argument("--actor", type=int, default=1, help="1-based actor (body and habits); default 1")
    p.add_argument("--trial", type=int, default=1, help="trial number (trial-to-trial variation); default 1")
    p.add_argument("--cycles", type=int, default=6, help="gait cycles at full speed; default 6")
    p.add_argument("--fps", type=float, default=60.0)
    p.add_argument("-o", "--output", required=True, help="the .bvh file to write (a .json sidecar goes beside it)")
    p.set_defaults(run=run)


def run(args):
    """Run ``affectlab walker``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``style``, ``actor`` and ``trial`` (1-based), ``cycles``,
        ``fps`` and ``output`` (the .bvh to write).
    """
    from motion_core.walker import generate_walk, write_walk

    clip = generate_walk(args.style, actor_index=args.actor, trial=args.trial, cycles=args.cycles, fps=args.fps)
    out = write_walk(clip, args.output)
    print(f"wrote {out}: SYNTHETIC {args.style} walk, actor {args.actor}, {clip.n_frames} frames at {clip.fps:g} fps")
    return 0
