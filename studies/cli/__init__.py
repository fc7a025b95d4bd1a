"""The ``affectlab`` command. Each subcommand lives in its own small module with two
functions: ``add_parser(subparsers)`` declares its options and ``run(args)`` calls library
code. Errors of the :class:`~motion_core.errors.AffectlabError` family, and what the
operating system or hostile input can throw at any command (``OSError`` such as a full
disk, ``UnicodeDecodeError``, ``RecursionError``, ``MemoryError``), print one line and
exit with status 2; a programming error still shows its traceback. The commands of the
study types (``affectlab additivity build`` ...) are made from the registry of study types
by :mod:`studies.cli.study_commands`."""
from __future__ import annotations

import argparse
import sys

from . import (consent, convert, cycles, demo, editor, info, online, participant, preview, reproduce, schema, session,
               stimuli, study_commands, walker, warp)

SUBCOMMANDS = (info, convert, walker, cycles, warp, stimuli, consent, session, preview, participant, study_commands,
               editor, online, demo, reproduce, schema)
"""The subcommands in the order ``affectlab --help`` lists them; :mod:`.study_commands` adds
one per registered study type (:mod:`studies.study_types`)."""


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
    """Run ``affectlab`` on ``argv``; returns the exit status (2 for bad input, its one line
    on stderr).

    Parameters
    ----------
    argv : list of str, optional
        The command line after ``affectlab``; ``sys.argv[1:]`` when omitted.
    """
    from motion_core.errors import AffectlabError

    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except AffectlabError as exc:
        return _fail(args, type(exc).__name__, str(exc))
    except (OSError, UnicodeDecodeError) as exc:
        from motion_core.errors import system_error_text

        return _fail(args, "OSError" if isinstance(exc, OSError) else "UnicodeDecodeError", system_error_text(exc))
    except RecursionError:
        return _fail(args, "RecursionError", "the input is nested too deeply to read")
    except MemoryError:
        return _fail(args, "MemoryError", "the input is too large to hold in memory")


def _fail(args, kind: str, message: str) -> int:
    text = " ".join(message.split())  # one line, whatever the message held
    print(f"affectlab {args.command}: error: {kind}: {text[:2000]}", file=sys.stderr)
    return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
