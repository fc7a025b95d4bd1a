"""Display timing: the measured frame rate against the monitor's nominal refresh, whether
each stimulus frame rate can be shown in whole refresh frames, and dropped frames.

A deviation of the measured rate over :data:`TOLERANCE` from the nominal one (a
display without vertical sync, a wrong monitor profile), or a stimulus rate the refresh
cannot show in whole frames (25 fps on 60 Hz shows frames for 2 and 3 refreshes in turn),
is warned about before the first trial and recorded in the session header.
"""
from __future__ import annotations

TOLERANCE = 0.05


def measure_refresh(win, nominal_hz: float) -> dict:
    """Measure the frame rate of ``win`` (PsychoPy's ``getActualFrameRate``) and compare it
    with ``nominal_hz``; returns the facts and a warning when they differ by over 5%.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    nominal_hz : float
        The monitor's refresh rate the study expects, Hz.
    """
    measured = win.getActualFrameRate(nIdentical=10, nMaxFrames=120, nWarmUpFrames=10, threshold=1)
    facts = {"nominal_frame_rate_hz": float(nominal_hz),
             "measured_frame_rate_hz": None if measured is None else round(float(measured), 2), "warnings": []}
    if measured is None:
        facts["warnings"].append(f"the frame rate could not be measured (flips too irregular); nominal "
                                 f"{nominal_hz:g} Hz assumed")
    elif abs(measured - nominal_hz) > TOLERANCE * nominal_hz:
        facts["warnings"].append(
            f"measured frame rate {measured:.1f} Hz differs from the monitor's nominal {nominal_hz:g} Hz by "
            f"{100 * abs(measured - nominal_hz) / nominal_hz:.0f}% (over {100 * TOLERANCE:.0f}%): flips are not "
            f"synchronised to the refresh (no vertical sync?) or display.monitor.refresh_hz is wrong; "
            f"stimulus timing is not what the study specifies")
    return facts


def whole_frame_warnings(stimulus_fps, refresh_hz: float) -> list[str]:
    """Warnings for stimulus frame rates that ``refresh_hz`` cannot show in whole frames.

    Parameters
    ----------
    stimulus_fps : iterable of float
        The stimuli's frame rates.
    refresh_hz : float
        The screen's refresh rate, Hz.

    Examples
    --------
    >>> whole_frame_warnings([30.0, 25.0], 60.0)
    ['stimuli at 25 fps cannot be shown in whole frames at 60 Hz (2.4 refreshes per frame): their frames will last unevenly']
    """
    out = []
    for fps in sorted(set(round(float(f), 3) for f in stimulus_fps)):
        ratio = refresh_hz / fps
        if abs(ratio - round(ratio)) > 0.02 or round(ratio) < 1:
            out.append(f"stimuli at {fps:g} fps cannot be shown in whole frames at {refresh_hz:g} Hz "
                       f"({ratio:.1f} refreshes per frame): their frames will last unevenly")
    return out


def dropped_frames_summary(rows) -> dict:
    """Dropped frames over a session's trials (rows of its session file).

    Parameters
    ----------
    rows : iterable of dict
        The session file's rows; those without a whole number of ``dropped_frames`` (item
        trials) are left out.
    """
    counts = [int(r["dropped_frames"]) for r in rows if str(r.get("dropped_frames", "")).isdigit()]
    return {"trials": len(counts), "dropped_total": sum(counts), "dropped_max": max(counts, default=0),
            "trials_with_drops": sum(c > 0 for c in counts)}
