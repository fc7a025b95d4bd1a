"""``affectlab info FILE [--json]``: what a motion file holds."""
import json


def add_parser(sub):
    """Add the ``affectlab info`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    p = sub.add_parser("info", help="frames, fps, joints, DOFs, skeleton family and regions of a motion file")
    p.add_argument("file", help="a .bvh, .amc or .c3d file")
    p.add_argument("--asf", help="skeleton for an .amc file (default: the .asf beside it)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run)


def run(args):
    """Run ``affectlab info``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``file`` (a .bvh, .amc or .c3d file), ``asf`` (an .amc's
        skeleton, optional) and ``json`` (print one JSON object).
    """
    from motion_core.io import describe, load_motion

    facts = describe(load_motion(args.file, asf=args.asf))
    if args.json:
        print(json.dumps(facts))
        return 0
    print(f"{facts['name']}{'  (SYNTHETIC)' if facts['synthetic'] else ''}")
    print(f"  frames    {facts['frames']} at {facts['fps']:g} fps ({facts['duration']:.2f} s)")
    print(f"  joints    {facts['n_joints']}, DOFs {facts['n_dofs']}")
    print(f"  family    {facts['family'] or 'not detected (give a joint map)'}")
    for letter, joints in facts["regions"].items():
        print(f"  region {letter}  {', '.join(joints) or '-'}")
    return 0
