"""``affectlab participant list|withdraw``: participant status and withdrawal."""


def add_parser(sub):
    p = sub.add_parser("participant", help="list participants or withdraw one")
    actions = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    for name, helptext in (("list", "ids and status (never names)"),
                           ("withdraw", "delete all data, consent records and identity of one participant")):
        a = actions.add_parser(name, help=helptext)
        if name == "withdraw":
            a.add_argument("id", help="the participant id")
        a.add_argument("--data", required=True, help="the study's BIDS data folder")
        a.add_argument("--private", help="consent records and identity store (default: DATA.private)")
        a.add_argument("--key-file", help="identity-store key (default: ~/.config/affectlab/identity.key)")
        a.set_defaults(run=run_list if name == "list" else run_withdraw)


def _registry(args):
    from consent.registry import StudyRegistry

    return StudyRegistry(args.data, args.private, args.key_file)


def run_list(args):
    rows = _registry(args).status()
    print("participant_id\tstatus\tsessions")
    for r in rows:
        print(f"{r['participant_id']}\t{r['status']}\t{r['sessions']}")
    return 0


def run_withdraw(args):
    removed = _registry(args).withdraw(args.id)
    print(f"withdrew {args.id}: deleted {removed['files']} data files, {removed['consent_records']} consent "
          f"records, identity entry {'deleted' if removed['identity'] else 'none'}; tombstone written")
    return 0
