"""``affectlab convert IN OUT``: AMC/ASF, C3D or BVH in, BVH out."""


def add_parser(sub):
    """Add the ``affectlab convert`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    p = sub.add_parser("convert", help="convert AMC/ASF or BVH to BVH")
    p.add_argument("input", help="a .bvh or .amc file")
    p.add_argument("output", help="the .bvh file to write")
    p.add_argument("--asf", help="skeleton for an .amc file (default: the .asf beside it)")
    p.add_argument("--fps", type=float, help="frame rate of an .amc file (default 120)")
    p.set_defaults(run=run)


def run(args):
    """Run ``affectlab convert``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``input`` (a .bvh or .amc file), ``output`` (the .bvh to
        write), ``asf`` (an .amc's skeleton, optional) and ``fps`` (an .amc's frame rate,
        optional).
    """
    from motion_core.bvh import write_bvh
    from motion_core.errors import ParameterError
    from motion_core.io import load_motion

    if not args.output.lower().endswith(".bvh"):
        raise ParameterError(f"output must be a .bvh file; got {args.output!r}")
    clip = load_motion(args.input, asf=args.asf, fps=args.fps)
    if clip.metadata.get("positions_only"):
        raise ParameterError(f"{args.input}: C3D markers have no joint angles; BVH output needs a skeleton")
    out = write_bvh(clip, args.output)
    print(f"wrote {out} ({clip.n_frames} frames, {clip.n_dofs} DOFs)")
    return 0
