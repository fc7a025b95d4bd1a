"""``affectlab preview STUDY_DIR|STUDY.yaml [--stimulus ID]``: play a study's stimuli, record nothing."""
import argparse


def add_parser(sub):
    p = sub.add_parser("preview", help="play a study's stimuli in the session window; nothing is recorded")
    p.add_argument("study", help="a built study folder (its study.yaml) or a study YAML")
    p.add_argument("--stimulus", metavar="ID", help="only this stimulus")
    p.add_argument("--screen", type=int, help="which screen: 0, 1, ... (default: the study's)")
    p.add_argument("--fullscreen", action="store_true")
    p.add_argument("--autopilot", metavar="PLAN.json", help=argparse.SUPPRESS)
    p.set_defaults(run=run)


def run(args):
    from pathlib import Path

    from studies.session.preview import preview

    path = Path(args.study)
    study = path / "study.yaml" if path.is_dir() else path
    shown = preview(study, stimulus=args.stimulus, screen=args.screen, fullscreen=args.fullscreen,
                    autopilot=args.autopilot)
    print(f"previewed {len(shown)} stimuli; nothing was recorded")
    return 0
