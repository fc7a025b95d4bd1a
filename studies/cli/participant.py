"""``affectlab participant list|withdraw|contact|recover|unlock``: participants of one study."""
import shlex
import sys

from .actions import add_action, add_actions


def add_parser(sub):
    """Add the ``affectlab participant`` parser and its actions to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    actions = add_actions(sub, "participant", "list participants, withdraw one, look up one's contact")
    specs = (("list", "ids and status (never names)", run_list),
             ("withdraw", "delete all data, consent records and identity of one participant", run_withdraw),
             ("contact", "print one participant's identity (compensation, follow-up); the access is logged",
              run_contact),
             ("recover", "restore the identity store's previous generation when the current one is damaged",
              run_recover),
             ("unlock", "release the session claim of a session that no longer runs (asked first)", run_unlock))
    for name, helptext, run in specs:
        a = add_action(actions, name, helptext, run)
        if name in ("withdraw", "contact", "unlock"):
            a.add_argument("id", help="the participant id")
        a.add_argument("--data", required=True, help="the study's BIDS data folder")
        a.add_argument("--private", help="consent records and identity store (default: DATA.private)")
        a.add_argument("--key-file", help="identity-store key (default: ~/.config/affectlab/identity.key)")
        if name == "withdraw":
            a.add_argument("--yes", action="store_true", help="do not ask for confirmation")
            a.add_argument("--purge-outputs", action="store_true",
                           help="also remove the participant from every registered output made from the data: "
                                "their rows leave CSV tables, exports and SPSS files; reports, figures and other "
                                "files computed from every participant are deleted (says which for each)")
        if name == "unlock":
            a.add_argument("--yes", action="store_true", help="do not ask for confirmation")
        if name == "contact":
            a.add_argument("--who", default="", help="who looks the identity up (kept in the access log)")


def _registry(args):
    from consent.registry import StudyRegistry

    return StudyRegistry(args.data, args.private, args.key_file)


def run_list(args):
    """Print every participant's id, status, sessions, data and note as TSV (never names);
    returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``data`` (the study's data folder), ``private`` and
        ``key_file`` (optional).
    """
    rows = _registry(args).status()
    print("participant_id\tstatus\tsessions\tdata\tnote")
    for r in rows:
        print(f"{r['participant_id']}\t{r['status']}\t{r['sessions']}\t{r['data']}\t{r['note']}")
    return 0


def run_withdraw(args):
    """Withdraw one participant (asked first unless ``yes``), and with ``purge_outputs``
    remove them from the outputs that hold them; returns the exit status.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``id``, ``data`` (the study's data folder), ``private`` and
        ``key_file`` (optional), ``yes`` and ``purge_outputs``.
    """
    from consent.outputs import outputs_including
    from consent.registry import WithdrawnError, check_participant_id

    pid = check_participant_id(args.id)
    registry = _registry(args)
    state = registry.withdrawals().get(pid)
    done = state is not None and state[1] == "complete"
    held = outputs_including(args.data, pid)
    if done and not (args.purge_outputs and held):
        more = f"; {len(held)} output(s) still include them: --purge-outputs removes them" if held else ""
        raise WithdrawnError(f"participant {pid} has already withdrawn ({state[0]}){more}")
    if not args.yes:
        print(_question(pid, args.data, held, done, args.purge_outputs), end="", flush=True)
        if sys.stdin.readline().strip().lower() not in ("y", "yes"):
            print("nothing was changed")
            return 3
    if done:
        print(f"{pid} withdrew on {state[0]}; their data files are already deleted")
    else:
        removed = registry.withdraw(pid)
        print(f"withdrew {pid}: deleted {removed['files']} data files, {removed['consent_records']} consent "
              f"records, identity entry {'deleted' if removed['identity'] else 'none'}; tombstone written")
    if args.purge_outputs:
        return _purge(registry, args.data, pid, held)
    for out in held:
        print(_listed(out, pid))
    if held:
        print(f"{len(held)} output(s) still include {pid}: make them again, or run 'affectlab participant "
              f"withdraw {pid} --data {shlex.quote(str(args.data))} --purge-outputs' to remove {pid} from them")
    return 0


def _purge(registry, data, pid, held) -> int:
    """Take ``pid`` out of the outputs ``held``, saying what was done with each; status 1
    when some could not be cleaned."""
    from consent.purge import purge_outputs

    with registry.lock():
        outcomes = purge_outputs(data, pid, held)
    for o in outcomes:
        print(f"{o.action} {_shown(o.path)}: {o.detail}")
    left = [o for o in outcomes if o.action == "left"]
    if left:
        print(f"{len(left)} file(s) or folder(s) still hold {pid} (see 'left' above): remove {pid} from them by hand",
              file=sys.stderr)
    return 1 if left else 0


def _question(pid, data, held, done, purge) -> str:
    outputs = (f"remove {pid} from the {len(held)} output(s) made from it (rows deleted from tables and SPSS "
               f"files, reports deleted)") if purge and held else ""
    if done:
        return f"{pid} has withdrawn: {outputs}? This cannot be undone. [y/N] "
    return (f"Withdraw {pid}: delete every data file, the participants.tsv row, the consent records and the "
            f"identity of {pid} in {data}{', and ' + outputs if outputs else ''}? This cannot be undone. [y/N] ")


def _shown(path) -> str:
    """A path on one line (:func:`consent.outputs.shown`)."""
    from consent.outputs import shown

    return shown(path)


def _listed(out, pid) -> str:
    """One output that still holds ``pid``, with its files."""
    if out.kind == "report":
        tables = [f for f in out.files_of(pid) if f.suffix == ".csv" and _has_rows(f)]
        rows = "".join(f"\n  {pid}'s rows are in {_shown(f)}" for f in tables)
        return f"regenerate this {out.what or 'report'}, which included {pid}: {_shown(out.path)}{rows}"
    return f"this {out.what} includes {pid}: " + ", ".join(_shown(f) for f in out.files_of(pid))


def _has_rows(path) -> bool:
    try:
        with open(path, encoding="utf-8") as fh:
            return "participant_id" in fh.readline().strip().split(",")
    except (OSError, UnicodeDecodeError):
        return False


def run_contact(args):
    """Print one participant's identifying details (the access is logged); returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``id``, ``data`` (the study's data folder), ``private`` and
        ``key_file`` (optional) and ``who`` (who looks it up; default the login name).
    """
    import getpass

    identity = _registry(args).contact(args.id, who=args.who or getpass.getuser())
    if not identity:
        print(f"{args.id}: no identifying details were given")
    for key, value in identity.items():
        print(f"{key}\t{value}")
    return 0


def run_recover(args):
    """Restore the identity store's previous generation; returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``data`` (the study's data folder), ``private`` and
        ``key_file`` (optional).
    """
    count = _registry(args).identities.recover()
    print(f"restored the previous generation of the identity store: {count} participants")
    return 0


def run_unlock(args):
    """Release the session claim of a session that no longer runs (asked first unless
    ``yes``); returns the exit status.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``id``, ``data`` (the study's data folder), ``private`` and
        ``key_file`` (optional) and ``yes``.
    """
    from consent.registry import STALE_CLAIM_HOURS, check_participant_id, read_claim

    pid = check_participant_id(args.id)
    registry = _registry(args)
    path = registry.private_dir / "active" / f"{pid}.json"
    if not args.yes and path.exists():
        claim = read_claim(path)
        if claim.state not in ("running", "remote"):   # those are refused below without asking
            print(f"Release {pid}'s {claim.what}? Make sure no session of {pid} still runs "
                  f"(claims of another host count as stale after {STALE_CLAIM_HOURS:g} h). [y/N] ",
                  end="", flush=True)
            if sys.stdin.readline().strip().lower() not in ("y", "yes"):
                print("nothing was changed")
                return 3
    claim = registry.unlock(pid)
    print(f"unlocked {pid}: released the claim of host {claim.host}, process {claim.process}, since {claim.since}")
    return 0
