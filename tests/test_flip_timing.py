"""Flip-locked trials: a real PsychoPy window under Xvfb whose buffer swap blocks until the
next tick of a simulated 60 Hz or 144 Hz display (as a swap waits for the vertical
blank), a stimulus whose every frame is its own grey level (read back from the buffer
each flip, so the test sees what was shown), and keys injected by the autopilot at known
times. The onset is the trial's first flip; each on-time flip shows the frame planned
for its refresh; the runner's own code makes no flip late (its CPU time between two flips
never reaches a refresh, and half a refresh in the median); repeated and dropped frames
are what the display showed; RTs are the injected keys' times minus the onset flip (to
1 ms through the window's events; through PsychHID, whose thread a loaded machine
delays, to a refresh)."""
import math
import os
import time

import pytest
from PIL import Image

from studies.session.timing import FrameLog, planned_frame

from .study_fixture import make_study

N_FRAMES, FPS = 30, 30.0


def grey(k: int) -> int:
    return 20 + 7 * k


def test_frame_log_counts_what_a_late_flip_repeats_and_drops():
    period = 1 / 60
    # 60 fps on 60 Hz; the flip that shows frame 3 is a refresh late: frame 2 stays two refreshes, and the
    # next flip shows the frame due then (5), so frame 4 is never shown
    log = FrameLog(60.0, 60.0)
    for tick, frame in [(0, 0), (1, 1), (2, 2), (4, 3), (5, 5), (6, 6)]:
        assert log.flipped(10.0 + tick * period + 0.0003, frame) == tick
    assert log.counts() == (1, 1)
    # 30 fps on 60 Hz: a late flip lengthens one frame, skips none
    log = FrameLog(30.0, 60.0)
    for tick in [0, 1, 3, 4, 5]:
        log.flipped(tick * period, planned_frame(log.next_refresh(), 30.0, 60.0))
    assert log.counts() == (1, 0)
    on_time = FrameLog(30.0, 144.0)
    for tick in range(50):
        on_time.flipped(tick / 144, planned_frame(tick, 30.0, 144.0))
    assert on_time.counts() == (0, 0)


class _FakeWin:
    """A window whose flip returns at once (Xvfb) and tells its time; the runner's work
    between flips is simulated by ``work`` (seconds before flip k)."""

    class _Handle:
        def push_handlers(self, **handlers):
            pass

    def __init__(self, work):
        self.winHandle, self.work, self.times = self._Handle(), work, []

    def flip(self):
        from psychopy import logging

        self.times.append(logging.defaultClock.getTime())
        return self.times[-1]


def test_pacing_keeps_an_absolute_schedule():
    from psychopy import logging

    from studies.session.screens import Screen

    # before flips 10, 12 and 14 the runner works 1.1 periods (a little late), before 20 1.6, before 30 3.5
    hz, work = 50.0, {10: 0.022, 12: 0.022, 14: 0.022, 20: 0.032, 30: 0.07}
    win = _FakeWin(work)
    screen = Screen(win, None, hz, pace=True)
    called, ticks = [], []
    for k in range(45):
        time.sleep(work.get(k, 0.0005))
        called.append(logging.defaultClock.getTime())
        screen.flip()
        ticks.append(screen.tick)
    t0, period = win.times[0], 1 / hz
    slot, went_at_once, waited, overshoot = 0, 0, 0, []
    for k in range(1, 45):
        due = t0 + (slot + 1) * period     # the next tick of the absolute schedule
        late = (called[k] - due) / period
        if late <= 0.5:    # on time, or a little late: this flip is that tick's
            slot += 1
        else:              # over half a period late: the next tick still ahead; the schedule never moves
            slot = math.ceil((called[k] - t0) / period)
        assert ticks[k] == slot, (k, late)
        target = t0 + slot * period
        went_at_once += 0 < late <= 0.5
        waited += late <= 0
        # never before its tick: at its tick, or at once when that has passed
        assert win.times[k] >= min(target, called[k]) - 1e-4
        overshoot.append(win.times[k] - max(target, called[k]))
    assert waited >= 30 and went_at_once >= 1   # most flips waited for their ticks; a little late went at once
    # sleep's overshoot (a loaded machine wakes a sleeper late, up to 15 ms seen) is not carried on
    assert sorted(overshoot)[len(overshoot) // 2] < 0.25 * period


@pytest.fixture(scope="module")
def study_path(tmp_path_factory):
    if not os.environ.get("DISPLAY"):
        pytest.skip("no X display: install Xvfb (pytest-xvfb starts it) to run PsychoPy windows")
    return make_study(tmp_path_factory.mktemp("flip"))


class TickDisplay:
    """Wraps a window's buffer swap so that it blocks until the next tick of a simulated
    ``hz`` display; reads the stimulus's centre pixel from the back buffer before each
    swap; records, per flip, the tick, the grey shown, the tick's time (what the flip
    returns) and the CPU time the runner's own code took since the last flip returned."""

    def __init__(self, win, hz, centre):
        self.win, self.period, self.centre = win, 1.0 / hz, centre
        self.t0, self.flips, self._left_cpu = None, [], None
        self._swap, self._flip = win.backend.swapBuffers, win.flip
        win.backend.swapBuffers, win.flip = self.swap, self.flip

    def _pixel(self):
        from pyglet import gl

        buf = (gl.GLubyte * 3)()
        x, y = int(self.centre[0] + self.win.size[0] / 2), int(self.centre[1] + self.win.size[1] / 2)
        gl.glReadPixels(x, y, 1, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, buf)
        return buf[0]

    def swap(self, flipThisFrame=True):
        from psychopy import logging

        clock = logging.defaultClock
        from pyglet import gl

        value = self._pixel()
        self._swap(flipThisFrame)
        gl.glFinish()   # software GL draws now, before the vertical blank, as a graphics card would
        now = clock.getTime()
        if self.t0 is None:
            self.t0, tick = now, 0
            self.tick = tick
        else:
            # the next vertical blank (never the last one's again: a flip right on a tick rounds down)
            tick = max(math.floor((now - self.t0) / self.period) + 1, self.tick + 1)
        self.tick = tick
        wait = self.t0 + tick * self.period - clock.getTime()
        if wait > 0:
            time.sleep(wait)
        self.flips[-1].update(tick=tick, grey=value)

    def flip(self, clearBuffer=True):
        """The window's flip, returning the time of the tick it was shown on (as a display
        that reports its vertical blank's time does: on a loaded machine the flip itself
        returns later, by up to a refresh and more, which this test is not about)."""
        cpu = time.thread_time()
        runner = None if self._left_cpu is None else cpu - self._left_cpu
        self.flips.append({"runner_cpu": runner})
        self._flip(clearBuffer)
        t = self.flips[-1]["t"] = self.t0 + self.flips[-1]["tick"] * self.period
        self._left_cpu = time.thread_time()
        return t


class FlipPilot:
    """The autopilot, its keys pressed when the display has shown ``at`` flips (not after
    a time: on a loaded machine flips come late), through its own path (XTEST or pyglet)."""

    def __new__(cls, display, at):
        from studies.autopilot import Autopilot

        class _Pilot(Autopilot):
            def tick(self, win):
                if self.queue and self.at and len(display.flips) >= self.at[0]:
                    self.at.pop(0)
                    self.queue[0] = (0.0, self.queue[0][1])   # due now
                super().tick(win)

        pilot = _Pilot({"responses": {"default": 2}, "change_first": True, "delay_s": 5.0})
        pilot.at = list(at)
        return pilot


def _child(study_path, hz, at, backend, queue):
    """Run one trial in a child process (the ptb keyboard's PsychHID thread must end with
    its process, before pytest-xvfb stops Xvfb) and send back what the test checks."""
    os.environ.pop("AFFECTLAB_KEYBOARD", None)
    from studies.config import load_study

    study = load_study(study_path)
    trial = next(t for t in study.trials("P001", 1) if study.block(t.block).type == "choice")
    row, flips, measured, pilot, screen, device = _run(study, trial, hz, at, backend)
    queue.put((row, flips, measured, pilot.injected, screen.clock.zero, screen.pace, device.backend))


def _run(study, trial, hz, at, backend):
    from psychopy import visual

    from studies.session import timing
    from studies.session.keys import KeyDevice, XTestKeys, keyboard_device
    from studies.session.screens import Screen
    from studies.session.trial import run_trial, trial_page

    block = study.block(trial.block)
    # a small window: software GL under Xvfb redraws and copies every pixel each flip
    win = visual.Window((480, 320), units="pix", allowGUI=False, winType="pyglet", color=[-1, -1, -1])
    try:
        size = (96, 72)
        centre = trial_page(win, block, block.question, size, "").get("stimulus").pos
        display = TickDisplay(win, hz, centre)
        measured = timing.measure_refresh(win, hz)
        device = keyboard_device() if backend == "device" else KeyDevice(backend="event")
        pilot = FlipPilot(display, at)
        pilot.xtest = XTestKeys.open() if device.backend == "ptb" else None
        screen = Screen(win, pilot, hz, pace=not measured["flips_wait_for_refresh"], device=device)
        frames = [Image.new("RGB", size, (grey(k),) * 3) for k in range(N_FRAMES)]
        display.flips.clear()
        display._left_cpu = None
        row = run_trial(screen, trial, block, frames, FPS, stimulus_size=size)
        if pilot.xtest is not None:
            pilot.xtest.close()
        return row, display.flips, measured, pilot, screen, device
    finally:
        win.close()


@pytest.mark.parametrize("hz,at,backend", [(144, (200, 400, 600), "device"), (60, (30, 60, 90), "device"),
                                           (60, (30, 60, 90), "event")])
def test_onsets_frames_and_rts_are_flip_locked(study_path, hz, at, backend):
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    queue = context.Queue()
    child = context.Process(target=_child, args=(study_path, hz, at, backend, queue))
    child.start()
    row, flips, measured, injected, zero, paced, device_backend = queue.get(timeout=240)
    child.join(60)
    assert measured["flips_wait_for_refresh"] and not paced   # the swap blocks: the runner does not pace
    assert measured["flip_interval_median_ms"] > 0.9 * 1000 / hz
    first = flips[0]
    # the onset is the time of the trial's first flip, which shows the stimulus's first frame
    assert abs(float(row["onset_s"]) - (first["t"] - zero)) < 1e-5
    assert first["grey"] == pytest.approx(grey(0), abs=2)
    shown = [round((f["grey"] - 20) / 7) for f in flips]
    ticks = [f["tick"] - first["tick"] for f in flips]
    on_time = [i for i in range(1, len(flips)) if ticks[i] == ticks[i - 1] + 1]
    assert len(flips) >= at[-1]
    # frame N is shown on the flip planned for it (every flip that was not late)
    assert all(shown[i] == planned_frame(ticks[i], FPS, hz) % N_FRAMES for i in on_time)
    # late flips: some happen on a shared machine (the process was not running, software GL was slow),
    # none because the runner's own code between two flips ran for over half a refresh
    late = [f for f, k, prev in zip(flips[1:], ticks[1:], ticks) if k > prev + 1]
    runner = sorted(f["runner_cpu"] for f in flips[1:])
    by_runner = [f for f in late if f["runner_cpu"] >= 1 / hz]
    assert by_runner == [], f"{len(by_runner)} of {len(flips)} flips late because of the runner's code"
    assert runner[len(runner) // 2] < 0.5 / hz   # the runner leaves the drawing most of each refresh
    # repeated and dropped frames are what the display showed
    truth = FrameLog(FPS, hz)
    for f in flips:
        truth.flips.append((f["tick"] - first["tick"], planned_frame(truth.next_refresh(), FPS, hz)))
    assert (int(row["repeated_frames"]), int(row["dropped_frames"])) == truth.counts()
    assert (int(row["repeated_frames"]) == 0) == (not late)
    # RTs: the injected keys' own times minus the onset flip
    keys = [(name, t, how) for screen_name, name, t, how in injected if screen_name == "trial"]
    assert [k[0] for k in keys] == ["1", "2", "return"]      # another answer first, then 2, then confirm
    assert {k[2] for k in keys} == ({"xtest"} if device_backend == "ptb" else {"pyglet"})
    # the window stamps a dispatched key at once; PsychHID's thread stamps an X key 0.2-0.6 ms after it on an
    # idle machine, later on a loaded one (this one ran at a load of 11 on 2 cores: up to 6.5 ms seen, on a
    # trial's first key); past 5 ms the window's time (the next flip's) is taken: at most a refresh
    tolerance = 0.001 if device_backend == "event" else 1 / hz
    errors = [float(row["first_rt_s"]) - (keys[0][1] - first["t"]), float(row["rt_s"]) - (keys[2][1] - first["t"])]
    assert all(-0.0002 < e < tolerance for e in errors), errors   # never before the press (0.1 ms rounding)
    assert row["response_key"] == "2" and row["changes"] == 1
    assert device_backend == ("event" if backend == "event" else "ptb")
    print(f"{hz} Hz, {device_backend}: {len(flips)} flips, {len(late)} late (none by the runner; its code "
          f"{1000 * runner[len(runner) // 2]:.2f} ms a frame, at most {1000 * runner[-1]:.2f}), "
          f"rt {row['rt_s']} s vs injected {keys[2][1] - first['t']:.4f} s; key errors "
          f"{', '.join(f'{1000 * e:.2f}' for e in errors)} ms")
