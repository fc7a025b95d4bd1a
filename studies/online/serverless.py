"""A site that runs without ``affectlab online serve``: ``online build --platform jatos|static``.

Without a server the page cannot ask for the study's information or a participant's plan,
so the build writes what the server would answer, into ``SITE/public/`` (the folder a web
host serves, or JATOS's study assets)::

    public/index.html          the page, its addresses relative (it may be served under any path),
                               a <meta name="affectlab-platform"> naming the platform
    public/static/...          the page's scripts and styles (as for ``self``)
    public/study/<path>        the study files the page fetches (site.json's ``public``: points
                               files, item media); never study.yaml, the manifest or an MP4 the
                               page does not show (classes and conditions stay off the web)
    public/study.json          :func:`studies.online.plan.study_info` (``GET /api/study``)
    public/plans/<k>.json      :func:`studies.online.plan.session_plan` of participant slot k
    public/platform.json       {"format": "affectlab-platform/1", "platform", "site", "slots", "post_url"}

Participant slots. The plan a participant runs depends on their id: block order and list
(:func:`studies.counterbalance.assign`, from the id's number) and each trial's drawn
inter-trial interval. So a participant's id is fixed by the slot the page runs, and the
import (:mod:`studies.online.importing`) records the session under exactly that id:
slot k is participant ``P{k:03d}`` (or the k-th id of the study's ``participants`` list).
The page chooses the slot, deterministically:

* ``?n=K`` in the address (1 to ``slots``), on every platform: the lab hands out numbered
  links, as it numbers lab participants, and a balanced sample is numbers 1 to N;
* else on JATOS ``((jatos.studyResultId - 1) mod slots) + 1``: JATOS numbers every study run
  on the server, so consecutive runs of one study take consecutive slots;
* else (a static site) the page refuses to start: it has no number to run.

Two runs in one slot from different platform ids are refused by the import (the slot's
id is taken); build with more ``slots`` than participants.

``site`` is a hash of everything the page was given (``study.json`` and every plan): each
record the page saves carries it, and the import refuses results of another build.
"""
from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

from motion_core.errors import ParameterError

from . import plan as plans

PLATFORM_FORMAT = "affectlab-platform/1"
DEFAULT_SLOTS = 200
MAX_SLOTS = 5000
SERVERLESS = ("jatos", "static")


def slot_ids(study, slots: int) -> list:
    """The participant id of each slot (slot k is ``ids[k - 1]``): ``P001, P002, ...`` or
    the study's ``participants`` list (then at most that many slots).

    Parameters
    ----------
    study : studies.config.Study
        The study.
    slots : int
        How many slots the site offers.
    """
    if study.participants:
        return list(study.participants)[:slots]
    return [f"P{k:03d}" for k in range(1, slots + 1)]


def check_slots(slots) -> int:
    """``slots`` checked: a whole number from 1 to :data:`MAX_SLOTS`.

    Parameters
    ----------
    slots : int or None
        The build's ``--slots`` (None: :data:`DEFAULT_SLOTS`).
    """
    if slots is None:
        return DEFAULT_SLOTS
    if isinstance(slots, bool) or not isinstance(slots, int) or not 1 <= slots <= MAX_SLOTS:
        raise ParameterError(f"--slots: must be a whole number from 1 to {MAX_SLOTS}; got {slots!r}")
    return slots


def check_post_url(url) -> str | None:
    """The static site's results address checked: ``https://`` (or ``http://127.0.0.1`` /
    ``localhost`` for a test), no credentials, no fragment.

    Parameters
    ----------
    url : str or None
        ``--post-url``.
    """
    if url is None:
        return None
    if not re.fullmatch(r"(https://[A-Za-z0-9.-]{1,253}(:\d{1,5})?|http://(127\.0\.0\.1|localhost)(:\d{1,5})?)"
                        r"(/[A-Za-z0-9._~/%-]*)?", url):
        raise ParameterError(f"--post-url: must be an https:// address (host, optional port and path; no user, "
                             f"query or fragment), or http://127.0.0.1 for a test; got {url[:80]!r}")
    return url


def origin(url: str) -> str:
    """``scheme://host[:port]`` of ``url``.

    Parameters
    ----------
    url : str
        An address :func:`check_post_url` accepted.
    """
    return re.match(r"[a-z]+://[^/]+", url).group(0)


def page_html(source: str, platform: str, post_url: str | None) -> str:
    """The page's ``index.html`` for a serverless platform: addresses relative, the
    platform named, jatos.js loaded (JATOS serves it beside the page), and for a static
    site a Content-Security-Policy (a static host sends no header of ours).

    Parameters
    ----------
    source : str
        The packaged ``index.html``.
    platform : {"jatos", "static"}
        The platform.
    post_url : str or None
        The static site's results address (allowed by the policy's ``connect-src``).
    """
    html = source.replace('="/static/', '="static/')
    head = [f'<meta name="affectlab-platform" content="{platform}">']
    if platform == "static":
        connect = "'self'" + (f" {origin(post_url)}" if post_url else "")
        head.append(f'<meta http-equiv="Content-Security-Policy" content="default-src \'self\'; connect-src '
                    f'{connect}; object-src \'none\'; base-uri \'none\'; form-action \'none\'">')
    else:
        head.append('<script src="jatos.js"></script>')      # served by JATOS itself, never vendored
    return html.replace('<meta charset="utf-8">', '<meta charset="utf-8">\n' + "\n".join(head), 1)


def serverless_files(study, platform: str, slots: int, post_url: str | None) -> tuple:
    """(path under ``public/`` -> bytes of every file the build computes, the site hash):
    ``study.json``, ``plans/<k>.json``, ``platform.json``.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    platform : {"jatos", "static"}
        The platform.
    slots : int
        How many participant slots (:func:`check_slots`).
    post_url : str or None
        The static site's results address.
    """
    info = plans.study_info(study)
    out = {"study.json": json.dumps(info, separators=(",", ":")).encode()}
    for k, pid in enumerate(slot_ids(study, slots), start=1):
        plan = plans.session_plan(study, pid, 1, 1, ())
        plan["slot"] = k
        repeats = [t for t in plan["trials"] if t.get("design", {}).get("repeat_timed_out")]
        if repeats:     # a repeat is planned once the server holds the timed-out row: no server, no repeat
            raise ParameterError(f"--platform {platform}: block {repeats[0]['block']!r} repeats timed-out trials "
                                 f"(design.repeat_timed_out), which only a served site can plan; use --platform "
                                 f"self (affectlab online serve) or turn the repeats off")
        out[f"plans/{k}.json"] = json.dumps(plan, separators=(",", ":")).encode()
    digest = hashlib.sha256()
    for name in sorted(out):
        digest.update(name.encode() + b"\0" + hashlib.sha256(out[name]).digest())
    site = digest.hexdigest()[:32]
    conf = {"format": PLATFORM_FORMAT, "platform": platform, "site": site, "study": study.name,
            "slots": len(out) - 1, "post_url": post_url}
    out["platform.json"] = json.dumps(conf, indent=1).encode()
    return out, site


def public_copies(page_files: dict, study_dir: Path, public: list) -> dict:
    """Path under ``public/`` -> source file of the page's files and the study's public files.

    Parameters
    ----------
    page_files : dict
        :func:`studies.online.site.page_files` (``index.html`` left out: it is rewritten).
    study_dir : Path
        The built study.
    public : list of str
        The study files the page may fetch (relative to the study).
    """
    out = {site: src for site, src in page_files.items() if site != "index.html"}
    out.update({f"study/{rel}": Path(study_dir) / rel for rel in public})
    return out
