"""The ``affectlab`` command. Each subcommand lives in its own small module with two
functions: ``add_parser(subparsers)`` declares its options and ``run(args)`` calls library
code. Errors of the :class:`~motion_core.errors.AffectlabError` family print one line and
exit with status 2; nothing else is caught."""
from __future__ import annotations

import argparse
import sys

from . import (additivity, consent, convert, cycles, demo, info, participant, recognition, session, stimuli, style, walker,
               warp)

SUBCOMMANDS = (info, convert, walker, cycles, warp, stimuli, consent, session, participant, additivity, style, recognition,
               demo)


def build_parser() -> argparse.ArgumentParser:
    from motion_core import __version__

    parser = argparse.ArgumentParser(
        prog="affectlab",
        description="Perception studies of style and affect in human motion.")
    parser.add_argument("--version", action="version", version=f"affectlab {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for module in SUBCOMMANDS:
        module.add_parser(sub)
    return parser


def main(argv=None) -> int:
    from motion_core.errors import AffectlabError

    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except AffectlabError as exc:
        print(f"affectlab {args.command}: error: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
