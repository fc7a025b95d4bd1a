"""``affectlab online serve|build``: the same study online (issue 23), its site built from
a built study and served by the data server that writes the lab's session files::

    affectlab online build STUDY_DIR -o SITE [--platform self|jatos|static] [--slots N] [--post-url URL]
                                             [--completion-code CODE]
    affectlab online import RESULTS -o DATA --study SITE [--private DIR] [--key-file F]
    affectlab online serve SITE --data DIR [--private DIR] [--key-file F] [--host H] [--port N]
                                [--allow-host NAME] [--completion-code CODE] [--allow-pilot]
    affectlab online pilot SITE --server URL --pilot-token TOKEN --participants N
                                [--model OBSERVERS.yaml] [--seed S] [--input keys|mouse|both]
"""
from .actions import add_action, add_actions

PLATFORMS = ("self", "jatos", "static")


def add_parser(sub):
    """Add the ``affectlab online`` parser and its actions to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        actions' ``run`` functions.
    """
    actions = add_actions(sub, "online", "the same study online: build its site, serve it and record the sessions")
    b = add_action(actions, "build", "write a study's web site (the page, its scripts, the study's stimuli)", run_build)
    b.add_argument("study", metavar="STUDY_DIR", help="a built study folder (study.yaml, manifest.json, stimuli)")
    b.add_argument("-o", "--out", required=True, metavar="SITE", help="the site folder to write (new)")
    b.add_argument("--platform", default="self", help=f"how the site is served: {', '.join(PLATFORMS)} "
                                                      f"(default self: 'affectlab online serve'; jatos: a .jzip "
                                                      f"JATOS imports; static: any web host)")
    b.add_argument("--slots", type=int, help="jatos, static: participant plans the site holds (default 200; "
                                             "participant n runs slot n: ?n=N in the link)")
    b.add_argument("--post-url", help="static: an https address each saved record is also posted to")
    b.add_argument("--completion-code", help="jatos: Prolific's completion code, JATOS's end redirect")
    i = add_action(actions, "import", "write the results of a JATOS or static site into the study's BIDS data "
                                      "folder (validated as the server validates; idempotent)", run_import)
    i.add_argument("results", metavar="RESULTS", help="JATOS's exported results (text or .jrzip) or the static "
                                                      "site's downloaded file")
    i.add_argument("-o", "--out", required=True, metavar="DATA", help="the study's BIDS data folder (created)")
    i.add_argument("--study", required=True, metavar="SITE", help="the site folder 'online build --platform "
                                                                  "jatos|static' wrote (the one deployed)")
    i.add_argument("--private", help="consent records and identity store (default: DATA.private)")
    i.add_argument("--key-file", help="identity-store key (default: ~/.config/affectlab/identity.key)")
    s = add_action(actions, "serve", "serve a site and write its sessions into the study's BIDS data folder",
                   run_serve)
    s.add_argument("site", metavar="SITE", help="the folder 'affectlab online build' wrote")
    s.add_argument("--data", required=True, help="the study's BIDS data folder (created; real sessions only)")
    s.add_argument("--private", help="consent records and identity store (default: DATA.private)")
    s.add_argument("--key-file", help="identity-store key (default: ~/.config/affectlab/identity.key)")
    s.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1; behind a TLS "
                                                       "reverse proxy keep it and add --allow-host)")
    s.add_argument("--port", type=int, default=0, help="port (default: a free one)")
    s.add_argument("--allow-host", action="append", default=[], metavar="NAME",
                   help="a Host name served besides 127.0.0.1 and localhost (the proxy's public name); repeatable")
    s.add_argument("--completion-code", help="Prolific's completion code: the page redirects to Prolific once "
                                             "every trial is stored")
    s.add_argument("--allow-pilot", action="store_true",
                   help="a pilot server: only 'online pilot' (with the token printed at start) takes part, and its "
                        "sessions are written simulated (DATA must hold no real session)")
    p = add_action(actions, "pilot", "pilot the whole online path: the real page in headless Chromium, answered as "
                                     "the study type's simulated observers (sessions written simulated)", run_pilot)
    p.add_argument("site", metavar="SITE", help="the folder 'affectlab online build' wrote (the study it runs)")
    p.add_argument("--server", required=True, metavar="URL",
                   help="the address of 'affectlab online serve SITE --data DIR --allow-pilot'")
    p.add_argument("--pilot-token", metavar="TOKEN",
                   help="the pilot token that server printed (default: $AFFECTLAB_PILOT_TOKEN)")
    p.add_argument("--participants", type=int, required=True, metavar="N", help="how many pilot participants")
    p.add_argument("--model", metavar="OBSERVERS.yaml",
                   help="the observer model (its keys: 'affectlab schema' of the type's model; default: the type's)")
    p.add_argument("--seed", type=int, default=0, help="the observers' seed, as 'simulate --seed' (default 0)")
    p.add_argument("--input", default="both", choices=("keys", "mouse", "both"),
                   help="how screens that take the mouse are answered (default both: keys for odd participants, "
                        "the mouse for even ones; trials and sliders always by keys)")


def run_build(args):
    """Write the site of a built study (``studies.online.site.build_site``); returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``study`` (a built study folder), ``out`` (the site) and
        ``platform``.
    """
    from motion_core.errors import ParameterError

    if args.platform not in PLATFORMS:
        raise ParameterError(f"--platform: must be one of {', '.join(PLATFORMS)}; got {args.platform!r}")
    try:
        from studies.online.site import build_site
    except ModuleNotFoundError as exc:
        if exc.name != "studies.online.site":
            raise
        raise ParameterError("online build is not available in this installation (studies.online.site is "
                             "missing)") from None
    result = build_site(args.study, args.out, platform=args.platform, slots=args.slots, post_url=args.post_url,
                        completion_code=args.completion_code)
    print(f"wrote the site {args.out}" + (f": {result}" if isinstance(result, str) else ""))
    return 0


def run_import(args):
    """Import a JATOS or static site's results (``studies.online.importing``); returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``results``, ``out`` (the data folder), ``study`` (the
        site), ``private`` and ``key_file``.
    """
    from studies.online.importing import import_results

    print(import_results(args.results, args.out, args.study, args.private, args.key_file))
    return 0


def run_serve(args):
    """Serve a site until Ctrl+C, writing its sessions into ``--data``; returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``site``, ``data``, ``private``, ``key_file``, ``host``,
        ``port``, ``allow_host`` (a list), ``completion_code`` and ``allow_pilot``.
    """
    import re

    from motion_core._checks import check_int
    from motion_core.errors import ParameterError
    from studies.online.server import serve

    check_int("--port", args.port, minimum=0, maximum=65535)
    for name in args.allow_host:
        if not re.fullmatch(r"[A-Za-z0-9.-]{1,253}", name):
            raise ParameterError(f"--allow-host: must be a host name (letters, digits, '.', '-'); got {name[:60]!r}")

    def announce(url):
        print(f"affectlab online: serving {args.site}, sessions into {args.data}", flush=True)
        print(f"open {url}", flush=True)
        print("stop with Ctrl+C; every stored trial stays in the data folder", flush=True)

    def announce_pilot(token):
        print("pilot server: only 'affectlab online pilot' takes part; its sessions are written SIMULATED", flush=True)
        print(f"pilot token: {token}", flush=True)

    try:
        serve(args.site, args.data, args.private, args.key_file, args.host, args.port,
              allow_hosts=[h.lower() for h in args.allow_host], completion_code=args.completion_code,
              allow_pilot=args.allow_pilot, announce=announce, announce_pilot=announce_pilot)
    except KeyboardInterrupt:  # pragma: no cover - interactive stop
        pass
    return 0


def run_pilot(args):
    """Pilot the online path (``studies.online.pilot.pilot``): one progress line per
    participant; returns 0, or 2 after one line per participant that failed.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``site``, ``server``, ``pilot_token``, ``participants``,
        ``model``, ``seed`` and ``input``.
    """
    import os
    import sys

    from motion_core.errors import ParameterError
    from studies.online.pilot import pilot

    token = args.pilot_token or os.environ.get("AFFECTLAB_PILOT_TOKEN")
    if not token:
        raise ParameterError("--pilot-token: give the token 'affectlab online serve ... --allow-pilot' printed "
                             "(or set AFFECTLAB_PILOT_TOKEN); got none")
    results = pilot(args.site, args.server, args.participants, token=token, model=args.model, seed=args.seed,
                    input=args.input, progress=lambda line: print(line, flush=True))
    failed = [r for r in results if r.error]
    for r in failed:
        print(f"error: pilot participant {r.number}: {r.error}", file=sys.stderr, flush=True)
    print(f"piloted {len(results) - len(failed)} of {len(results)} participants into {args.server} (SIMULATED)")
    return 2 if failed else 0
