"""Display timing: the measured frame rate against the monitor's nominal refresh, whether
each stimulus frame rate can be shown in whole refresh frames, and dropped frames.

A deviation of the measured rate over :data:`TOLERANCE` from the nominal one (a
display without vertical sync, a wrong monitor profile), or a stimulus rate the refresh
cannot show in whole frames (25 fps on 60 Hz shows frames for 2 and 3 refreshes in turn),
is warned about before the first trial and recorded in the session header.

Flips are timed on PsychoPy's clock (:class:`SessionClock`). Whether a flip waits for
the display's vertical blank is measured at the start (:func:`measure_refresh`); when it
does not (Xvfb), :class:`studies.session.screens.Screen` paces flips to an absolute
schedule. A stimulus's frames are mapped to refreshes (:func:`planned_frame`) and
:class:`FrameLog` counts the frames a late flip repeated or skipped.
"""
from __future__ import annotations

import math
import statistics

TOLERANCE = 0.05
BLOCKING = 0.5   # flips that take at least half a nominal period wait for the refresh
LATE = 1.5   # a flip interval over 1.5 refresh periods: a late flip
GRID_SLACK = 0.2   # refreshes: how far a timestamp may seem early of its refresh (the grid not yet found)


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
    interval = flip_interval(win)
    facts = {"nominal_frame_rate_hz": float(nominal_hz),
             "measured_frame_rate_hz": None if measured is None else round(float(measured), 2),
             "flip_interval_median_ms": round(1000 * interval, 3),
             "flips_wait_for_refresh": bool(interval >= BLOCKING / nominal_hz), "warnings": []}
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


def adopt_frame_rate(win, measured_hz) -> None:
    """Give ``win`` the frame rate :func:`measure_refresh` measured, as PsychoPy's window
    would have kept its own measurement when opened with ``checkTiming`` (its frame period,
    and the threshold over which it counts a flip interval as dropped): the window is
    opened without it, so the frame rate is measured once per session, not twice.

    Parameters
    ----------
    win : psychopy.visual.Window
        The window, opened with ``checkTiming=False``.
    measured_hz : float or None
        The measured frame rate; None when it could not be measured (PsychoPy then
        assumes 60 Hz).
    """
    win._monitorFrameRate = measured_hz
    win.monitorFramePeriod = 1.0 / measured_hz if measured_hz else 1.0 / 60
    win.refreshThreshold = win.monitorFramePeriod * 1.2


def flip_interval(win, flips: int = 20) -> float:
    """The median time between ``flips`` consecutive flips of ``win``, seconds: about a
    refresh period when flips wait for the vertical blank, far less when they do not.

    Parameters
    ----------
    win : psychopy.visual.Window
        The window (its flips are timed by their returned timestamps).
    flips : int, default 20
        Flips timed.
    """
    from psychopy import logging

    times = []
    for _ in range(flips + 1):
        win.flip()
        times.append(logging.defaultClock.getTime())
    return statistics.median(b - a for a, b in zip(times, times[1:]))


class SessionClock:
    """Seconds since the session started, on PsychoPy's clock
    (``psychopy.logging.defaultClock``: flips and key events are stamped on it, by
    psychtoolbox's ``GetSecs`` when psychtoolbox is installed)."""

    def __init__(self):
        from psychopy import clock, logging

        self._base = logging.defaultClock
        self.zero = self._base.getTime()
        self.timer = "psychtoolbox.GetSecs" if clock.havePTB else "timeit.default_timer"

    def now(self) -> float:
        """The session clock's time now, s."""
        return self._base.getTime() - self.zero

    def psychopy_now(self) -> float:
        """PsychoPy's clock now (the time base of flips and keys), s."""
        return self._base.getTime()

    def of(self, psychopy_time: float) -> float:
        """A time stamped on PsychoPy's clock (a flip's, a key's), on the session clock.

        Parameters
        ----------
        psychopy_time : float
            Seconds on ``psychopy.logging.defaultClock``.
        """
        return psychopy_time - self.zero

    def describe(self) -> dict:
        """The session header's ``clock`` (without the keyboard's entries)."""
        return {"name": "psychopy.logging.defaultClock", "timer": self.timer, "zero_s": round(self.zero, 6),
                "onset": "the first flip that shows the stimulus (the time the flip returned)"}


def planned_frame(refresh: int, fps: float, refresh_hz: float) -> int:
    """The stimulus frame (counted from the onset, not wrapped at the loop) planned for
    the ``refresh``-th refresh after the onset: ``floor(refresh * fps / refresh_hz)``.

    Parameters
    ----------
    refresh : int
        Refreshes since the onset flip (0: the onset).
    fps : float
        The stimulus's frame rate.
    refresh_hz : float
        The display's refresh rate.

    Examples
    --------
    >>> [planned_frame(k, 30, 60) for k in range(6)]
    [0, 0, 1, 1, 2, 2]
    >>> [planned_frame(k, 25, 60) for k in range(6)]
    [0, 0, 0, 1, 1, 2]
    """
    return int(math.floor(refresh * fps / refresh_hz + 1e-9))


class FrameLog:
    """Which refresh each flip of a trial landed on and which stimulus frame it showed;
    the frames a late flip showed longer than planned (repeated) or never (dropped).

    Parameters
    ----------
    fps : float
        The stimulus's frame rate.
    refresh_hz : float
        The display's refresh rate.
    """

    def __init__(self, fps: float, refresh_hz: float):
        self.fps, self.refresh_hz = fps, refresh_hz
        self.onset = None
        self.flips = []   # (refresh index, frame shown), in order
        self._grid = 0.0   # where the refreshes fall, in refreshes from the onset's timestamp (<= 0)

    def next_refresh(self) -> int:
        """The refresh the next flip is planned for: the one after the last flip's (the
        onset's is 0)."""
        return self.flips[-1][0] + 1 if self.flips else 0

    def flipped(self, t: float, frame: int) -> int:
        """Record a flip at ``t`` (PsychoPy's clock) that showed ``frame``; returns the
        refresh it landed on (the first flip is the onset, refresh 0).

        Parameters
        ----------
        t : float
            The flip's timestamp.
        frame : int
            The stimulus frame it showed (:func:`planned_frame` of its planned refresh).
        """
        if self.onset is None:
            self.onset = t
        # a flip's timestamp comes after its refresh, never before, by a varying delay (the driver, a
        # loaded machine): the refresh is the last one of the grid at or before it, the grid placed by the
        # flip stamped soonest after its refresh (the onset's own stamp may be late)
        u = (t - self.onset) * self.refresh_hz
        k = max(math.floor(u - self._grid + GRID_SLACK), self.next_refresh())
        self._grid = min(self._grid, u - k)
        self.flips.append((k, frame))
        return k

    def counts(self) -> tuple[int, int]:
        """``(repeated, dropped)``: stimulus frames shown on more refreshes than planned,
        and frames planned but never shown, up to the last flip's refresh."""
        if not self.flips:
            return 0, 0
        last = self.flips[-1][0]
        shown, planned = {}, {}
        for (k, frame), nxt in zip(self.flips, self.flips[1:] + [(last + 1, None)]):
            shown[frame] = shown.get(frame, 0) + nxt[0] - k   # on screen until the next flip
        for r in range(last + 1):
            f = planned_frame(r, self.fps, self.refresh_hz)
            planned[f] = planned.get(f, 0) + 1
        repeated = sum(n > planned.get(f, 0) for f, n in shown.items())
        return repeated, sum(f not in shown for f in planned)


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
