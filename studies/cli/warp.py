"""``affectlab warp INPUT REFERENCE -o OUT.bvh [--segment N --slack N | --auto]``: CoTW."""


def add_parser(sub):
    """Add the ``affectlab warp`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    p = sub.add_parser("warp", help="align a clip to a reference by correlation-optimized time warping")
    p.add_argument("input", help="the clip to warp (.bvh or .amc)")
    p.add_argument("reference", help="the clip to align to (same skeleton)")
    p.add_argument("-o", "--output", required=True, help="the warped .bvh to write")
    p.add_argument("--segment", type=int, help="segment length lambda, frames")
    p.add_argument("--slack", type=int, help="slack delta, frames (at most segment - 4)")
    p.add_argument("--auto", action="store_true", help="search lambda and delta (Etemad 2014, Eq. 4.8)")
    p.add_argument("--distortion-weight", type=float, default=0.0, metavar="V",
                   help="weight v of the distortion in the search; default 0")
    p.add_argument("--weights", default="full", choices=("full", "legs", "arms"),
                   help="DOF weights of Table 4.2; default full")
    p.add_argument("--plot", metavar="FILE.png", help="draw reference, input and output of the main DOFs")
    p.add_argument("--search-plot", metavar="FILE.png",
                   help="with --auto: draw the rho, h and rho - v|h| matrices of the search")
    p.set_defaults(run=run)


def run(args):
    """Run ``affectlab warp``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``input`` and ``reference`` (clips of one skeleton),
        ``output`` (the warped .bvh), ``segment`` and ``slack`` (frames) or ``auto`` (search
        them, with ``distortion_weight``), ``weights`` (``full``, ``legs`` or ``arms``),
        ``plot`` and ``search_plot`` (PNG files, optional).
    """
    from motion_core.bvh import write_bvh
    from motion_core.errors import ParameterError
    from motion_core.io import load_motion
    from motion_core.warping.clips import cotw_clip, search_clip, warped_clip
    from motion_core.warping.plots import plot_search, plot_warp

    if args.auto and (args.segment is not None or args.slack is not None):
        raise ParameterError("give either --auto or --segment and --slack, not both")
    if not args.auto and (args.segment is None or args.slack is None):
        raise ParameterError("give --segment and --slack, or --auto to search them")
    if not args.output.lower().endswith(".bvh"):
        raise ParameterError(f"output must be a .bvh file; got {args.output!r}")
    if args.search_plot and not args.auto:
        raise ParameterError("--search-plot needs --auto")
    clip = load_motion(args.input)
    reference = load_motion(args.reference)
    if args.auto:
        search = search_clip(clip, reference, weights=args.weights, v=args.distortion_weight, progress=True)
        result = search.result                       # the search already warped with the chosen parameters
        warped = warped_clip(clip, reference, result)
        if args.search_plot:
            plot_search(search, args.search_plot)
            print(f"wrote {args.search_plot}")
    else:
        warped, result = cotw_clip(clip, reference, args.segment, args.slack, weights=args.weights)
    write_bvh(warped, args.output)
    print(f"wrote {args.output}: {warped.n_frames} frames (lambda {result.segment_length}, delta {result.slack}, "
          f"{len(result.eta)} segments, score {result.score:.3f})")
    if args.plot:
        plot_warp(clip, reference, warped, result, args.plot, weights=args.weights)
        print(f"wrote {args.plot}")
    return 0
