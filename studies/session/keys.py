"""Key presses and clicks with the time the device gave them, on PsychoPy's clock (the
one flips are stamped with), so a reaction time is the key's own time minus the onset
flip's, not the time a frame loop happened to read the key.

The keyboard is :class:`psychopy.hardware.keyboard.Keyboard` with its ``ptb`` backend
(psychtoolbox's PsychHID: its own thread stamps each key from the X server's input
events, a fraction of a millisecond after the press) when psychtoolbox imports and sees
a keyboard; else the ``event`` backend (pyglet's window events, stamped when the frame
loop dispatches them: one refresh of resolution). PsychoPy's Keyboard with the ``event``
backend keeps only the first key of each poll and stamps it with the poll time, so that
backend is read here through :func:`psychopy.event.getKeys` directly, which stamps each
key when pyglet dispatches it. ioHub is not started (a separate server process).

The screens still take their keys from the window (a key typed into another window
never counts, and a trial's Return is consumed by the trial, never seen by the next
screen); :meth:`KeyDevice.stamp` gives each one the device's time of the same key.

Keys the autopilot dispatches through pyglet reach the window but not PsychHID, which
reads the X server: their time is the window's, which is the moment they were
dispatched. :class:`XTestKeys` presses keys through the X server's XTEST extension
instead (Xvfb has it), so that they reach both, as a real keyboard's do; sessions do not
use it (an XTEST key goes to whichever window has the focus, and two sessions may share
a display), the flip-timing test and ``benchmarks/display_timing.py`` do.
"""
from __future__ import annotations

import ctypes
import ctypes.util

MATCH_SLACK_S = 0.030   # a device time may be this much after the window's (the device's thread can lag)
MATCH_WAIT_S = 0.005    # how long to wait for the device's copy of a key the window has already


class KeyDevice:
    """The keyboard the session's trials take their key times from.

    Parameters
    ----------
    backend : str, optional
        ``"ptb"`` or ``"event"``; by default ``"ptb"`` when psychtoolbox imports and sees a
        keyboard, else ``"event"``.
    """

    def __init__(self, backend: str | None = None):
        self.kb, self.backend, self.why = None, "event", ""
        self._pending = []   # (name, time) from the device, not yet given to a window key
        if backend in (None, "ptb"):
            try:
                from psychopy.hardware import keyboard

                kb = keyboard.Keyboard(backend="ptb")
                if kb.getBackend() != "ptb" or not kb.device._buffers:
                    raise RuntimeError(f"backend {kb.getBackend()!r}, {len(kb.device._buffers)} keyboards")
                self.kb, self.backend = kb, "ptb"
            except Exception as exc:  # noqa: BLE001 - no psychtoolbox, no HID access: the next backend
                self.why = f"ptb unavailable ({type(exc).__name__}: {exc})"

    def describe(self) -> dict:
        """The session header's record of the keyboard: backend, and why not ``ptb``."""
        return {"keyboard_backend": self.backend, **({"keyboard_note": self.why} if self.why else {})}

    def clear(self) -> None:
        """Forget every key the device has (before a trial: keys of earlier screens)."""
        if self.kb is not None:
            self.kb.clearEvents()
        self._pending.clear()

    def reset_on_flip(self, win) -> None:
        """Reset the keyboard's clock on the next flip (the onset), so PsychoPy's own
        ``rt`` of each key counts from it.

        Parameters
        ----------
        win : psychopy.visual.Window
            The window whose next flip is the onset.
        """
        if self.kb is not None:
            win.callOnFlip(self.kb.clock.reset)

    def _poll(self) -> None:
        if self.kb is None:
            return
        # released keys and keys still down: a quick tap between polls is reported only as released
        for press in self.kb.getKeys(waitRelease=False) + self.kb.getKeys(waitRelease=True):
            if not getattr(press, "_affectlab_seen", False):
                press._affectlab_seen = True   # a key reported down, then again when released
                self._pending.append((press.name, float(press.tDown)))

    def stamp(self, name: str, window_time: float, *, wait: bool = True) -> float:
        """The device's time of the key ``name`` the window got at ``window_time`` (both
        on PsychoPy's clock); the window's own time when the device has no such key.

        Parameters
        ----------
        name : str
            The key's name, as PsychoPy's event module gives it.
        window_time : float
            When the window dispatched it.
        wait : bool, default True
            Wait up to :data:`MATCH_WAIT_S` for the device's copy (False: keys only the
            window gets, such as the autopilot's dispatched ones).
        """
        import time

        give_up = time.perf_counter() + (MATCH_WAIT_S if self.kb is not None and wait else 0.0)
        while True:
            self._poll()
            for k, (key, t) in enumerate(self._pending):
                if key == name and t <= window_time + MATCH_SLACK_S:
                    # earlier unmatched presses of the key: the window never had them (another window's)
                    self._pending[:k + 1] = [p for p in self._pending[:k] if p[0] != name]
                    return t
            # the device's thread is normally first; on a loaded machine the window can be: wait a little
            if time.perf_counter() >= give_up:
                return window_time
            time.sleep(0.0005)


_DEVICE: list = []   # the process's KeyDevice: PsychoPy's keyboard is one per process, its backend fixed


def keyboard_device() -> KeyDevice:
    """The process's :class:`KeyDevice`, opened on first use (PsychoPy fixes a process's
    keyboard backend the first time a Keyboard is made); ``AFFECTLAB_KEYBOARD=event``
    chooses the window's events (the test suite sets it: PsychHID keeps a thread on the X
    display that ends the process with status 1 when pytest-xvfb stops Xvfb)."""
    import os

    if not _DEVICE:
        _DEVICE.append(KeyDevice("event" if os.environ.get("AFFECTLAB_KEYBOARD") == "event" else None))
    return _DEVICE[0]


def last_click_time() -> float:
    """When the left mouse button last went down, on PsychoPy's clock (the event module
    stamps it when pyglet dispatches the press; before any press: when its click clock
    was last reset, which is earlier than any trial's onset)."""
    from psychopy import event, logging

    return event.mouseTimes[0] + event.mouseClick[0].getLastResetTime() - logging.defaultClock.getLastResetTime()


_KEYSYMS = {"return": 0xFF0D, "left": 0xFF51, "right": 0xFF53, "up": 0xFF52, "down": 0xFF54,
            "escape": 0xFF1B, "space": 0x20, "backspace": 0xFF08}


class XTestKeys:
    """Key presses through the X server (XTEST), as a keyboard makes them: they reach
    PsychHID and the window. :meth:`open` gives None without an X display or XTEST."""

    def __init__(self, x11, xtst, display):
        self._x11, self._xtst, self._display = x11, xtst, display

    @classmethod
    def open(cls):
        """An injector on ``$DISPLAY``, or None when there is none."""
        try:
            x11 = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
            xtst = ctypes.CDLL(ctypes.util.find_library("Xtst") or "libXtst.so.6")
        except OSError:
            return None
        x11.XOpenDisplay.restype = ctypes.c_void_p
        x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
        x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
        x11.XFlush.argtypes = [ctypes.c_void_p]
        x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
        xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
        display = x11.XOpenDisplay(None)
        return cls(x11, xtst, ctypes.c_void_p(display)) if display else None

    def can_press(self, name: str) -> bool:
        """Whether ``name`` (a digit, a lower-case letter or a named key) has a key here.

        Parameters
        ----------
        name : str
            The key's PsychoPy name.
        """
        return self._keycode(name) != 0

    def _keycode(self, name: str) -> int:
        sym = _KEYSYMS.get(name, ord(name) if len(name) == 1 and (name.isdigit() or name.islower()) else 0)
        return self._x11.XKeysymToKeycode(self._display, sym) if sym else 0

    def press(self, name: str) -> None:
        """Press and release ``name``.

        Parameters
        ----------
        name : str
            The key's PsychoPy name (:meth:`can_press`).
        """
        code = self._keycode(name)
        self._xtst.XTestFakeKeyEvent(self._display, code, 1, 0)
        self._xtst.XTestFakeKeyEvent(self._display, code, 0, 0)
        self._x11.XFlush(self._display)

    def close(self) -> None:
        """Close the connection to the X server (before the window closes)."""
        if self._display is not None:
            self._x11.XCloseDisplay(self._display)
            self._display = None
