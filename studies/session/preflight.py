"""Checks made before a session window opens, so a participant never types their details
into a session that cannot be saved.

* the data folder and the private folder exist (or can be made), take a test file and have
  at least :data:`MIN_FREE_MB` free;
* the private folder is mode 0700 whatever the umask (its files are written 0600);
* the identity key file lies outside both folders (a key beside the data it protects
  protects nothing) and the identity store, if any, decrypts with it;
* the screen exists and is large enough for the window.
"""
from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

from motion_core.errors import ParameterError, StorageError
from motion_core.infrastructure.storage import describe_os_error

MIN_FREE_MB = 50


def check_folder(folder, what: str, *, min_free_mb: int = MIN_FREE_MB) -> None:
    """Make sure ``folder`` exists, is writable and has ``min_free_mb`` free.

    Parameters
    ----------
    folder : str or Path
        The folder (created if missing).
    what : str
        What it is, for the messages (``"data folder"``).
    min_free_mb : int, default MIN_FREE_MB
        Free space needed, megabytes.
    """
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=folder, prefix=".affectlab-write-test.")
        try:
            os.write(fd, b"x")
            os.fsync(fd)
        finally:
            os.close(fd)
            os.unlink(probe)
    except OSError as exc:
        raise StorageError(f"the {what} {folder} cannot be written: {describe_os_error(exc)}; nothing was "
                           f"recorded") from None
    free_mb = shutil.disk_usage(folder).free / 2 ** 20
    if free_mb < min_free_mb:
        raise StorageError(f"the {what} {folder} has {free_mb:.0f} MB free; a session needs at least "
                           f"{min_free_mb} MB")


def check_key_outside(key_file, *folders) -> None:
    """Refuse a key file inside the data or the private folder.

    Parameters
    ----------
    key_file : str or Path
        The identity store's key file.
    *folders : str or Path
        The data and private folders.
    """
    key = Path(key_file).resolve()
    for folder in folders:
        if key.is_relative_to(Path(folder).resolve()):
            raise ParameterError(f"the identity key file {key_file} is inside {folder}; keep it outside the data "
                                 f"and private folders (e.g. ~/.config/affectlab/identity.key), or the key travels "
                                 f"with what it protects")


def check_storage(registry) -> None:
    """Every storage check of the module docstring for one study's registry.

    Parameters
    ----------
    registry : consent.registry.StudyRegistry
        The study's registry: its data and private folders and identity store.
    """
    check_folder(registry.data_dir, "data folder")
    registry.ensure_private()
    check_folder(registry.private_dir, "private folder")
    check_key_outside(registry.identities.key_file, registry.data_dir, registry.private_dir)
    registry.identities.check_key()


def check_screen(index: int, size, source) -> tuple[int, int]:
    """The size of screen ``index``; refuse a missing screen, or a window (``size``, None
    for full screen) larger than it, before PsychoPy opens anything. (Under Xvfb, give the
    server 24-bit colour: pyglet waits forever for a window to map on a 16-bit screen.)

    Parameters
    ----------
    index : int
        The screen asked for, 0 first.
    size : (int, int) or None
        The window's width and height in pixels; None for full screen.
    source : str or Path or object
        The study file, named in a refusal (its ``name`` when it has one).
    """
    try:  # pyglet 1.5 (PsychoPy's pin) keeps displays in pyglet.canvas, 2.x in pyglet.display
        from pyglet.canvas import get_display
    except ImportError:  # pragma: no cover - pyglet 2
        from pyglet.display import get_display
    try:
        from pyglet.canvas.xlib import NoSuchDisplayException
    except ImportError:  # not an X11 system: nothing of this kind to catch
        NoSuchDisplayException = ()
    try:
        screens = get_display().get_screens()
    except NoSuchDisplayException as exc:
        raise ParameterError(f"no screen to open the session window on ({exc}); set DISPLAY, or run "
                             f"under Xvfb") from None
    if not 0 <= index < len(screens):
        raise ParameterError(f"--screen {index}: this display has {len(screens)} screen(s), numbered 0 to "
                             f"{len(screens) - 1}")
    screen = screens[index]
    if size is not None and (size[0] > screen.width or size[1] > screen.height):
        raise ParameterError(f"{getattr(source, 'name', source)}: display.size {size[0]}x{size[1]} is larger than "
                             f"screen {index} ({screen.width}x{screen.height}); give a smaller size or "
                             f"--fullscreen")
    return screen.width, screen.height
