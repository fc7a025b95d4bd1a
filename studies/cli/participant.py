"""``affectlab participant list|withdraw|contact|recover|unlock``: participants of one study."""
import sys


def add_parser(sub):
    p = sub.add_parser("participant", help="list participants, withdraw one, look up one's contact")
    actions = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    specs = (("list", "ids and status (never names)", run_list),
             ("withdraw", "delete all data, consent records and identity of one participant", run_withdraw),
             ("contact", "print one participant's identity (compensation, follow-up); the access is logged",
              run_contact),
             ("recover", "restore the identity store's previous generation when the current one is damaged",
              run_recover),
             ("unlock", "release the session claim of a session that no longer runs (asked first)", run_unlock))
    for name, helptext, run in specs:
        a = actions.add_parser(name, help=helptext)
        if name in ("withdraw", "contact", "unlock"):
            a.add_argument("id", help="the participant id")
        a.add_argument("--data", required=True, help="the study's BIDS data folder")
        a.add_argument("--private", help="consent records and identity store (default: DATA.private)")
        a.add_argument("--key-file", help="identity-store key (default: ~/.config/affectlab/identity.key)")
        if name == "withdraw":
            a.add_argument("--yes", action="store_true", help="do not ask for confirmation")
        if name == "unlock":
            a.add_argument("--yes", action="store_true", help="do not ask for confirmation")
        if name == "contact":
            a.add_argument("--who", default="", help="who looks the identity up (kept in the access log)")
        a.set_defaults(run=run)


def _registry(args):
    from consent.registry import StudyRegistry

    return StudyRegistry(args.data, args.private, args.key_file)


def run_list(args):
    rows = _registry(args).status()
    print("participant_id\tstatus\tsessions\tdata\tnote")
    for r in rows:
        print(f"{r['participant_id']}\t{r['status']}\t{r['sessions']}\t{r['data']}\t{r['note']}")
    return 0


def run_withdraw(args):
    from consent.registry import check_participant_id

    pid = check_participant_id(args.id)
    registry = _registry(args)
    if not args.yes:
        print(f"Withdraw {pid}: delete every data file, the participants.tsv row, the consent records and the "
              f"identity of {pid} in {args.data}? This cannot be undone. [y/N] ", end="", flush=True)
        if sys.stdin.readline().strip().lower() not in ("y", "yes"):
            print("nothing was changed")
            return 3
    removed = registry.withdraw(pid)
    print(f"withdrew {pid}: deleted {removed['files']} data files, {removed['consent_records']} consent "
          f"records, identity entry {'deleted' if removed['identity'] else 'none'}; tombstone written")
    for report in removed["reports_to_regenerate"]:
        print(f"regenerate this report, which included {pid}: {report}")
    return 0


def run_contact(args):
    import getpass

    identity = _registry(args).contact(args.id, who=args.who or getpass.getuser())
    if not identity:
        print(f"{args.id}: no identifying details were given")
    for key, value in identity.items():
        print(f"{key}\t{value}")
    return 0


def run_recover(args):
    count = _registry(args).identities.recover()
    print(f"restored the previous generation of the identity store: {count} participants")
    return 0


def run_unlock(args):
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
