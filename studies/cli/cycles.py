"""``affectlab cycles FILE -o DIR``: one BVH per gait cycle and a CSV of their ranges."""


def add_parser(sub):
    """Add the ``affectlab cycles`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    p = sub.add_parser("cycles", help="segment a walk into loopable gait cycles")
    p.add_argument("file", help="a .bvh or .amc walk")
    p.add_argument("-o", "--output", required=True, help="folder for the cycle files and cycles.csv")
    p.add_argument("--asf", help="skeleton for an .amc file")
    p.add_argument("--method", default="auto", choices=("auto", "hip", "foot"))
    p.add_argument("--ranges", help="manual cycles instead: START:STOP[,START:STOP...] (STOP = closing frame)")
    p.add_argument("--all", action="store_true", help="also write cycles that were not accepted")
    p.set_defaults(run=run)


def parse_ranges(text):
    """``--ranges`` as ``(start, stop)`` pairs of frames; a part that is not ``START:STOP``
    is refused (ParameterError).

    Parameters
    ----------
    text : str
        ``START:STOP[,START:STOP...]``, integers, STOP the cycle's closing frame.
    """
    from motion_core.errors import ParameterError

    out = []
    for part in text.split(","):
        try:
            a, b = part.split(":")
            out.append((int(a), int(b)))
        except ValueError:
            raise ParameterError(f"--ranges: expected START:STOP pairs separated by commas; got {part!r}") from None
    return out


def run(args):
    """Run ``affectlab cycles``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``file`` (a .bvh or .amc walk), ``output`` (the folder for
        the cycles), ``asf``, ``method`` (``auto``, ``hip`` or ``foot``), ``ranges`` (manual
        cycles, optional) and ``all`` (also write rejected cycles).
    """
    from motion_core.cycles import cycles_from_ranges, segment_cycles, write_cycles
    from motion_core.io import load_motion

    clip = load_motion(args.file, asf=args.asf)
    if args.ranges:
        cycles = cycles_from_ranges(clip, parse_ranges(args.ranges))
    else:
        cycles = segment_cycles(clip, method=args.method)
    table = write_cycles(clip, cycles, args.output, include_rejected=args.all)
    accepted = sum(c.accepted for c in cycles)
    print(f"{clip.name}: {len(cycles)} cycles, {accepted} accepted; wrote {table}")
    return 0
