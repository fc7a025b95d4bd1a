"""The display timing every report shows, in one place: per session where it ran (the
lab, or online with its browser and window), the measured and nominal refresh, the
trials' dropped and repeated frames, the keyboard backend and the autopilot, with a
warning when timing was not what the study specifies.

:attr:`analysis.datafolder.DataFolder.display_timing` reads the table from the session
headers and files; :func:`add_timing` (through :meth:`analysis.htmlreport.HtmlReport.finish`,
so every study type's report) writes it as ``display_timing.csv`` and adds the section.
Fields that older sessions did not record (``repeated_frames``, the header's
``clock.keyboard_backend``) read as "not recorded", never as zero.

A warning is shown when a session started with a timing warning of the runner, when more
than :data:`DROPPED_SHARE` of the refreshes it drew during trials were dropped, or when one
trial dropped or repeated more than :data:`TRIAL_FRAMES` frames: a dropped frame is an
interval over 1.5 refreshes (:mod:`studies.session.trial`); a few in a long session are
normal, but :data:`TRIAL_FRAMES` at 60 Hz is a visible stutter of about 50 ms in one
stimulus, and 1% is more than a display with working vertical sync drops.
"""
from __future__ import annotations

import pandas as pd

DROPPED_SHARE = 0.01
"""Warn when more than this share of a session's refreshes (during trials) were dropped."""
TRIAL_FRAMES = 3
"""Warn when one trial dropped, or repeated, more than this many frames."""
NOT_RECORDED = "not recorded"

TIMING_COLUMNS = ["participant_id", "session", "setting", "browser", "window", "measured_hz", "nominal_hz", "timing_warnings", "keyboard_backend",
                  "autopilot", "trials", "refreshes", "dropped_frames", "dropped_percent", "dropped_frames_max",
                  "trials_with_drops", "repeated_frames", "repeated_frames_max", "timed_out", "repeats"]
"""The columns of the display timing table, one row per session."""
SHOWN = tuple(c for c in TIMING_COLUMNS if c not in ("refreshes", "timing_warnings"))
"""The columns the page shows (the summary gives the refreshes, the warnings the sessions
that started with one; the CSV has all): narrow enough for a laptop's screen. Where every
session ran in the lab, the setting, browser and window columns are left off the page."""
ONLINE_ONLY = ("setting", "browser", "window")


LAB = "lab"


def browser_name(user_agent: str) -> str:
    """A browser's name, major version, system and kind of device from its user-agent
    string, e.g. ``"Firefox 128, Windows 10, desktop"``, by ua-parser's rules (the
    maintained ones of the uap-core project, not a pattern of ours); ``"unknown"`` for a
    string they do not know.

    Parameters
    ----------
    user_agent : str
        The ``navigator.userAgent`` the page sent.

    Examples
    --------
    >>> browser_name("Mozilla/5.0 (iPhone; CPU iPhone OS 17_4 like Mac OS X) AppleWebKit/605.1.15 "
    ...              "(KHTML, like Gecko) Version/17.4 Mobile/15E148 Safari/604.1")
    'Mobile Safari 17, iOS 17, iPhone'
    """
    from ua_parser import parse

    found = parse(str(user_agent)[:512])
    agent, system, device = found.user_agent, found.os, found.device
    if agent is None:
        return "unknown"
    parts = [f"{agent.family} {agent.major}".strip() if agent.major else agent.family]
    if system is not None:
        parts.append(f"{system.family} {system.major}" if system.major else system.family)
    parts.append(device.family if device is not None and device.family != "Other" else "desktop")
    return ", ".join(parts)


def _where(info: dict) -> tuple:
    """``(setting, browser, window)`` of a session header: the lab, or online with the
    platform, the browser and its window (CSS pixels and device pixel ratio)."""
    online = info.get("online")
    if not isinstance(online, dict):
        return LAB, "", ""
    browser = online.get("browser") if isinstance(online.get("browser"), dict) else {}
    kind = browser_name(browser.get("user_agent", "")) if browser.get("user_agent") else "unknown"
    if browser.get("mobile") or browser.get("touch"):
        kind += " (touch)" if "touch" not in kind else ""
    width, height, ratio = browser.get("width"), browser.get("height"), browser.get("device_pixel_ratio")
    window = f"{width}×{height} px" + (f" ×{float(ratio):g}" if ratio else "") if width and height else ""
    return f"online ({online.get('platform', 'unknown')})", kind, window


def session_timing(pid: str, info: dict, table: pd.DataFrame) -> dict:
    """One session's row of the display timing table.

    Parameters
    ----------
    pid : str
        The participant.
    info : dict
        The session header's ``SessionInfo`` (its ``screen``, ``clock``, ``autopilot``,
        ``timing_warnings``).
    table : pandas.DataFrame
        The session file's rows (``dropped_frames``, ``rt_s``, ``frame_interval_mean_ms``,
        ``repeated_frames`` when recorded).
    """
    screen = info.get("screen") if isinstance(info.get("screen"), dict) else {}
    clock = info.get("clock") if isinstance(info.get("clock"), dict) else {}

    def numbers(column):
        return pd.to_numeric(table[column], errors="coerce") if column in table else pd.Series(dtype=float)

    dropped, repeated = numbers("dropped_frames"), numbers("repeated_frames")
    late = table["timed_out"].astype(str).str.lower() == "true" if "timed_out" in table else pd.Series(dtype=bool)
    # refreshes drawn in a trial: its answer time over its mean frame interval (the runner
    # records no count); a timed-out trial has no answer time, but was drawn until its deadline
    # (stimulus_shown_s) and its drops are counted: left out, it would inflate the share.
    # Trials that lack both are left out of the share
    interval = numbers("frame_interval_mean_ms")
    seconds = numbers("rt_s").fillna(numbers("stimulus_shown_s").where(late)) if len(late) else numbers("rt_s")
    refreshes = (seconds * 1000 / interval.where(interval > 0)).where(dropped.notna())
    drawn = float(refreshes.sum()) if refreshes.notna().any() else float("nan")
    setting, browser, window = _where(info)
    backend = clock.get("keyboard_backend") or ("browser events" if setting != LAB else None)
    pilot = info.get("autopilot")
    return {"participant_id": pid, "session": info.get("session"), "setting": setting, "browser": browser,
            "window": window,
            "measured_hz": screen.get("measured_frame_rate_hz"), "nominal_hz": screen.get("nominal_frame_rate_hz"),
            "timing_warnings": len(info.get("timing_warnings", [])),
            "keyboard_backend": backend if isinstance(backend, str) and backend else NOT_RECORDED,
            "autopilot": (pilot.get("responses", "yes") if isinstance(pilot, dict) else "yes") if pilot else "no",
            "trials": int(dropped.notna().sum()), "refreshes": round(drawn) if drawn == drawn else drawn,
            "dropped_frames": float(dropped.sum()),
            "dropped_percent": 100 * float(dropped.sum()) / drawn if drawn and drawn == drawn else float("nan"),
            "dropped_frames_max": float(dropped.max()) if dropped.notna().any() else float("nan"),
            "trials_with_drops": int((dropped > 0).sum()),
            "repeated_frames": float(repeated.sum()) if repeated.notna().any() else float("nan"),
            "repeated_frames_max": float(repeated.max()) if repeated.notna().any() else float("nan"),
            "timed_out": int(late.sum()), "repeats": int(numbers("repeat_of").notna().sum())}


def timing_warnings(timing: pd.DataFrame) -> list[str]:
    """The warnings the display timing gives (see the module docstring), one per kind,
    naming the sessions.

    Parameters
    ----------
    timing : pandas.DataFrame
        The display timing table (:data:`TIMING_COLUMNS`).
    """
    def who(mask) -> str:
        rows = timing[mask]
        return ", ".join(f"{r.participant_id} (session {r.session})" for r in rows.itertuples())

    out = []
    started = timing["timing_warnings"] > 0
    if started.any():
        out.append(f"{int(started.sum())} session(s) started with a timing warning (frame rate off the monitor's "
                   f"nominal refresh by over 5%, or stimuli it cannot show in whole frames; see the session "
                   f"headers): {who(started)}.")
    share = timing["dropped_percent"] > 100 * DROPPED_SHARE
    if share.any():
        out.append(f"More than {100 * DROPPED_SHARE:g}% of the refreshes were dropped in {who(share)}.")
    for column, what in (("dropped_frames_max", "dropped"), ("repeated_frames_max", "repeated")):
        many = timing[column] > TRIAL_FRAMES
        if many.any():
            out.append(f"A trial {what} more than {TRIAL_FRAMES} frames in {who(many)}.")
    if out:
        out.append("Stimulus timing in these sessions was not what the study specifies; check the display "
                   "(vertical sync, refresh rate, other programs) before running more sessions.")
    return out


def _summary(timing: pd.DataFrame) -> str:
    rates = pd.to_numeric(timing["measured_hz"], errors="coerce").dropna()
    nominal = sorted({f"{float(v):g}" for v in pd.to_numeric(timing["nominal_hz"], errors="coerce").dropna()})
    refresh = (f"refresh measured at {rates.min():.1f}–{rates.max():.1f} Hz" if len(rates) else
               f"refresh {NOT_RECORDED}") + (f" (nominal {', '.join(nominal)} Hz)" if nominal else "")
    drawn = timing["refreshes"].sum(min_count=1)
    dropped = int(timing["dropped_frames"].sum())
    share = f", {100 * dropped / drawn:.2f}% of about {int(drawn)} refreshes drawn" if drawn and drawn == drawn else ""
    most = timing["dropped_frames_max"].max()
    text = (f"{len(timing)} session(s); {refresh}; {dropped} dropped frames in all{share} (at most "
            f"{int(most) if most == most else 0} in one trial; {int(timing['trials_with_drops'].sum())} of "
            f"{int(timing['trials'].sum())} trials dropped any)")
    repeated = timing["repeated_frames"]
    if repeated.notna().any():
        text += (f"; {int(repeated.sum())} repeated frames (at most {int(timing['repeated_frames_max'].max())} in one "
                 f"trial" + (f"; {NOT_RECORDED} in {int(repeated.isna().sum())} session(s)" if repeated.isna().any()
                             else "") + ")")
    else:
        text += f"; repeated frames {NOT_RECORDED}"
    late = int(timing["timed_out"].fillna(0).sum())
    if late:
        text += (f"; {late} trial(s) timed out (no answer by the deadline; left out of the analyses, "
                 f"{int(timing['repeats'].fillna(0).sum())} shown again)")
    online = timing[timing["setting"].fillna(LAB) != LAB]
    if len(online):
        def counted(column):
            return ", ".join(f"{v} ({n})" for v, n in online[column].fillna("unknown").value_counts().items())
        rates = pd.to_numeric(online["measured_hz"], errors="coerce").dropna()
        text += (f"; {len(online)} of {len(timing)} sessions online: {counted('setting')}; browsers: "
                 f"{counted('browser')}" + (f"; their refresh {rates.min():.1f}–{rates.max():.1f} Hz" if len(rates)
                                             else ""))
    backends = timing["keyboard_backend"].value_counts()
    text += "; keyboard: " + ", ".join(f"{b} ({n} session{'s' if n > 1 else ''})" for b, n in sorted(backends.items()))
    return text + "."


def add_timing(report, timing, out, *, synthetic: bool) -> None:
    """The "Display timing" section (refresh, dropped and repeated frames, keyboard backend,
    warnings) and its CSV table ``display_timing.csv``; nothing for sessions without timing
    (simulated ones).

    Parameters
    ----------
    report : analysis.htmlreport.HtmlReport
        The page the section is added to.
    timing : pandas.DataFrame or None
        One row per session (:attr:`analysis.datafolder.DataFolder.display_timing`); None or
        empty adds nothing.
    out : str or Path
        The report folder; ``display_timing.csv`` and its JSON sidecar go there.
    synthetic : bool or str
        Whether the data are simulated (for the CSV's sidecar).
    """
    from analysis.tables import Table, write_table

    if timing is None or timing.empty:
        return
    timing = timing.reindex(columns=TIMING_COLUMNS)   # a table of an older reader: its missing columns empty
    for column in ("keyboard_backend", "autopilot"):
        timing[column] = timing[column].fillna(NOT_RECORDED)
    timing["setting"] = timing["setting"].fillna(LAB)
    for column in ("browser", "window"):
        timing[column] = timing[column].fillna("")
    any_online = bool((timing["setting"] != LAB).any())
    shown = SHOWN if any_online else tuple(c for c in SHOWN if c not in ONLINE_ONLY)
    table = Table("display_timing", "Display timing per session", timing, shown=shown)
    write_table(table, out, synthetic=synthetic)
    report.heading("Display timing")
    report.paragraph(_summary(timing))
    for text in timing_warnings(timing):
        report.warning(text)
    pilots = timing[~timing["autopilot"].isin(["no", NOT_RECORDED])]
    if len(pilots):
        report.warning(f"The autopilot answered {len(pilots)} of these sessions (a pilot of the study, not a "
                       f"person's data).")
    report.table(table)

