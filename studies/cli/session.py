"""``affectlab session run STUDY.yaml --participant ID|new --data DIR``: a PsychoPy session."""
import sys

from .actions import add_action, add_actions


def add_run_options(p, *, data_required: bool = True):
    """The options every ``run`` command takes (this one and each study type's).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The ``run`` command's parser.
    data_required : bool, default True
        Whether ``--data`` must be given (a built study's ``run`` defaults it to the study's
        ``data`` folder).
    """
    p.add_argument("--participant", required=True, help="pseudonymous id such as P007, or 'new' for the next free one")
    p.add_argument("--data", required=data_required, help="the study's BIDS data folder")
    p.add_argument("--private", help="consent records and identity store (default: DATA.private)")
    p.add_argument("--key-file", help="identity-store key (default: ~/.config/affectlab/identity.key)")
    p.add_argument("--experimenter", default="", help="who runs the session (kept in the consent record)")
    p.add_argument("--screen", type=int, help="which screen to open the window on: 0, 1, ... (default: the study's)")
    p.add_argument("--fullscreen", action="store_true")
    p.add_argument("--resume", action="store_true", help="continue the participant's last session")
    p.add_argument("--autopilot", metavar="PLAN.json", help="answer automatically (tests, planning)")


def add_parser(sub):
    """Add the ``affectlab session run`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    actions = add_actions(sub, "session", "run a study session in PsychoPy")
    r = add_action(actions, "run", "consent, participant fields, then the study's blocks", run)
    r.add_argument("study", help="the study YAML")
    add_run_options(r)


def run(args):
    """Run one PsychoPy session of a study YAML (:func:`studies.session.run_session`);
    returns the exit status (0 completed, 3 refused, 4 aborted).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``study`` (the study YAML), ``participant`` (an id or
        ``new``), ``data``, ``private``, ``key_file``, ``experimenter``, ``screen``,
        ``fullscreen``, ``resume`` and ``autopilot`` (a plan of answers, optional).
    """
    from studies.session import run_session

    outcome = run_session(args.study, participant=args.participant, data_dir=args.data, private_dir=args.private,
                          key_file=args.key_file, experimenter=args.experimenter, fullscreen=args.fullscreen,
                          screen=args.screen, resume=args.resume, autopilot=args.autopilot)
    print(f"session {outcome.status}: participant {outcome.participant_id or '-'}, session "
          f"{outcome.session or '-'}, {outcome.trials_written} trials written"
          + (f" to {outcome.data_file}" if outcome.data_file else ""))
    if outcome.status == "aborted":
        print("resume with --resume", file=sys.stderr)
    return {"completed": 0, "refused": 3, "aborted": 4}[outcome.status]
