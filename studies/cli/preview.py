"""``affectlab preview STUDY_DIR|STUDY.yaml [--stimulus ID]``: play a study's stimuli, record nothing."""
import argparse


def add_parser(sub):
    """Add the ``affectlab preview`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    p = sub.add_parser("preview", help="play a study's stimuli in the session window; nothing is recorded")
    p.add_argument("study", help="a built study folder (its study.yaml) or a study YAML")
    p.add_argument("--stimulus", metavar="ID", help="only this stimulus")
    p.add_argument("--screen", type=int, help="which screen: 0, 1, ... (default: the study's)")
    p.add_argument("--fullscreen", action="store_true")
    p.add_argument("--autopilot", metavar="PLAN.json", help=argparse.SUPPRESS)
    p.set_defaults(run=run)


def run(args):
    """Run ``affectlab preview``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``study`` (a built study folder or a study YAML),
        ``stimulus`` (one stimulus id, optional), ``screen``, ``fullscreen`` and
        ``autopilot`` (a plan of keys, for tests).
    """
    from pathlib import Path

    from studies.session.preview import preview

    path = Path(args.study)
    study = path / "study.yaml" if path.is_dir() else path
    shown = preview(study, stimulus=args.stimulus, screen=args.screen, fullscreen=args.fullscreen,
                    autopilot=args.autopilot)
    print(f"previewed {len(shown)} stimuli; nothing was recorded")
    return 0
