"""Video files through the ffmpeg that imageio-ffmpeg ships, with every failure caught.

imageio-ffmpeg's writer never looks at ffmpeg's exit status: on a full disk ffmpeg stops
("No space left on device") and the writer returns as if the file were complete. So here

* :func:`encode_mp4` runs ffmpeg itself, into a temporary file beside the target, reads
  its exit status and messages, decodes the result (:func:`check_frames`) and only then
  renames it into place, durably (:func:`replace_checked`, which the GIF writer uses
  too): a file that exists under its name decodes;
* :func:`check_frames` decodes the first and the last frame of a written video (one
  ffmpeg run; a stimulus of a few hundred frames has one keyframe, x264's default
  interval being 250, so seeking to the last frame would decode no less) and
  compares their mean colours with the frames that were sent, and asks for one frame past
  the last;
* :func:`check_decodes` decodes a found video whole (``-xerror``), for the session's
  preflight, which knows no frame count;
* :func:`open_frames` and :func:`frames_after` wrap imageio-ffmpeg's reader, whose
  failures are a bare ``OSError`` holding ffmpeg's whole output;
* :func:`reason` turns ffmpeg's or imageio-ffmpeg's messages into one short phrase.

Every failure is one :class:`~motion_core.errors.MediaError` naming the file.
"""
from __future__ import annotations

import os
import re
import subprocess
import tempfile
from fractions import Fraction
from pathlib import Path

import numpy as np

from motion_core.errors import MediaError

#: how far (levels of 255, in any colour channel) a decoded frame's mean colour may lie
#: from the sent one's: lossy H.264 keeps a frame's mean within a level or two even at
#: a poor ``crf`` or on noise, while a garbled decode (grey or green blocks over a dark
#: stimulus) moves it by tens
TOLERANCE = 16.0

_ADDRESS = re.compile(r"^(\[[^\]]*@ 0x[0-9a-f]+\]\s*)+")
_BANNER = ("ffmpeg version", "built with", "configuration:", "lib", "Input #", "Output #", "Stream ", "Duration:",
           "Metadata:", "Press [q]", "=== stderr ===", "Last message repeated")


def ffmpeg_exe() -> str:
    """The ffmpeg binary imageio-ffmpeg uses (its own, or ``IMAGEIO_FFMPEG_EXE``)."""
    import imageio_ffmpeg

    return imageio_ffmpeg.get_ffmpeg_exe()


def reason(message) -> str:
    """ffmpeg's reason in one phrase: the first and the last of its error lines (without
    the ``[muxer @ 0x...]`` prefixes and the version banner), at most 300 characters.

    Parameters
    ----------
    message : str or bytes
        ffmpeg's standard error, or an imageio-ffmpeg exception's text (which embeds it).

    Returns
    -------
    str
        ``"no message from ffmpeg"`` when there is nothing to quote.

    Examples
    --------
    >>> reason("[out#0/mp4 @ 0x55ea] Error muxing a packet\\n"
    ...        "[out#0/mp4 @ 0x55ea] Error closing file: No space left on device\\n")
    'Error muxing a packet; Error closing file: No space left on device'
    """
    if isinstance(message, bytes):
        message = message.decode("utf-8", "replace")
    if "=== stderr ===" in message:  # imageio-ffmpeg: its own sentence, then ffmpeg's output
        message = message.split("=== stderr ===", 1)[1]
    lines = []
    for raw in message.splitlines():
        line = _ADDRESS.sub("", raw.strip())
        if line and not line.startswith(_BANNER) and not line.endswith("misdetection possible!") \
                and line not in lines:
            lines.append(line)
    if not lines:
        return "no message from ffmpeg"
    text = lines[0] if len(lines) == 1 else f"{lines[0]}; {lines[-1]}"
    return text if len(text) <= 300 else text[:297] + "..."


def replace_checked(path: Path, write, check) -> None:
    """``write(tmp)`` a file beside ``path``, ``check(tmp)`` it, fsync it and rename it
    to ``path`` (mode 0644, as the builds' other files); on any failure the temporary
    file is removed and ``path`` is left as it was. The temporary name is made
    exclusively (``mkstemp``).

    Parameters
    ----------
    path : Path
        The file put in place; its folder must exist.
    write : callable
        ``write(tmp)`` writes the new file at the temporary path ``tmp`` (a str); an
        ``OSError`` it raises becomes a :class:`MediaError` naming ``path``.
    check : callable
        ``check(tmp)`` raises if the written file is wrong; ``path`` is then untouched.
    """
    from motion_core.infrastructure.storage import describe_os_error, fsync_folder

    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        try:
            write(tmp)
        except OSError as exc:
            raise MediaError(f"{path}: cannot be written: {describe_os_error(exc)}") from None
        check(tmp)
        os.chmod(tmp, 0o644)  # mkstemp made it private; stimuli are read by the lab's other accounts
        with open(tmp, "rb") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, path)
        tmp = None
        fsync_folder(path.parent)
    finally:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)


def encode_mp4(frames: np.ndarray, path: Path, rate: Fraction, crf: int) -> None:
    """Encode RGB ``frames`` as H.264 (yuv420p) at ``rate`` into ``path``, checked:
    ffmpeg's exit status and messages read, the file decoded (:func:`check_frames`),
    then put in place by :func:`replace_checked`.

    Parameters
    ----------
    frames : ndarray of uint8, shape (n_frames, height, width, 3)
        RGB frames; width and height even (yuv420p halves the chroma).
    path : Path
        The MP4 file written.
    rate : fractions.Fraction
        Frame rate, frames per second (a fraction, so that 30000/1001 stays exact).
    crf : int
        x264's constant rate factor, 0 (lossless) to 51; lower is better quality.

    Raises
    ------
    MediaError
        If ffmpeg fails (its reason, e.g. "No space left on device") or the file it wrote
        does not decode to the frames sent; ``path`` is then left as it was.
    """
    n, h, w, _ = frames.shape
    rate_arg = f"{rate.numerator}/{rate.denominator}"

    def write(tmp):
        cmd = [ffmpeg_exe(), "-y", "-nostdin", "-v", "error", "-f", "rawvideo", "-vcodec", "rawvideo", "-s",
               f"{w}x{h}", "-pix_fmt", "rgb24", "-r", rate_arg, "-i", "-", "-an", "-vcodec", "libx264", "-pix_fmt",
               "yuv420p", "-crf", str(crf), "-r", rate_arg, "-f", "mp4", tmp]
        # stderr into a file, not a pipe: a chatty ffmpeg cannot block on a full pipe
        with tempfile.TemporaryFile() as err:
            proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=err)
            try:
                for frame in frames:
                    proc.stdin.write(np.ascontiguousarray(frame, dtype=np.uint8).data)
                proc.stdin.close()
            except BrokenPipeError:
                pass  # ffmpeg stopped early; its exit status and messages say why
            status = proc.wait()
            err.seek(0)
            messages = err.read()
        if status != 0:
            raise MediaError(f"{path}: ffmpeg could not write the video (exit status {status}): {reason(messages)}")

    replace_checked(path, write, lambda tmp: check_frames(tmp, frames, name=path))


def check_frames(path, frames: np.ndarray, *, name=None) -> None:
    """That the video at ``path`` decodes to ``frames``: its first and last frame decode
    with the mean colours of ``frames[0]`` and ``frames[-1]`` (within :data:`TOLERANCE`),
    and no frame follows the last. One ffmpeg run.

    Parameters
    ----------
    path : str or Path
        The video just written.
    frames : ndarray of uint8, shape (n_frames, height, width, 3)
        What was written.
    name : str or Path, optional
        The file named in the error (default ``path``).

    Raises
    ------
    MediaError
        Naming the file and what failed: ffmpeg's reason, a missing last frame, a frame
        too many, or a frame unlike the one sent.
    """
    name = path if name is None else name
    n, h, w, _ = frames.shape
    picks = "+".join(f"eq(n\\,{k})" for k in sorted({0, n - 1, n}))
    cmd = [ffmpeg_exe(), "-nostdin", "-v", "error", "-threads", "1", "-i", str(path), "-vf", f"select={picks}",
           "-fps_mode", "passthrough", "-f", "rawvideo", "-pix_fmt", "rgb24", "-"]
    done = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True)
    if done.returncode != 0:
        raise MediaError(f"{name}: the written video cannot be decoded: {reason(done.stderr)}")
    size = h * w * 3
    if len(done.stdout) % size:
        raise MediaError(f"{name}: the written video decodes to frames of another size than {w}x{h}")
    decoded = np.frombuffer(done.stdout, np.uint8).reshape(-1, h, w, 3)
    wanted = 1 if n == 1 else 2
    if len(decoded) < wanted:
        extra = f" ({reason(done.stderr)})" if done.stderr.strip() else ""
        raise MediaError(f"{name}: the written video's last frame (frame {n}) does not decode{extra}")
    if len(decoded) > wanted:
        raise MediaError(f"{name}: the written video holds more than the {n} frames sent")
    for got, sent, which in ((decoded[0], frames[0], "first"), (decoded[-1], frames[-1], "last")):
        diff = float(np.abs(got.mean(axis=(0, 1)) - sent.mean(axis=(0, 1))).max())
        if diff > TOLERANCE:
            raise MediaError(f"{name}: the written video's {which} frame decodes to another picture than was sent "
                             f"(its mean colour {diff:.0f} levels of 255 away)")


def check_decodes(path, label: str) -> None:
    """That a found video decodes from its first frame to its last (``-xerror``: ffmpeg
    stops at the first damaged frame), for checks before a session starts.

    Parameters
    ----------
    path : str or Path
        A stimulus video a study names.
    label : str
        How the error names it, e.g. ``"stimulus stimuli/happy_full.mp4"``.

    Raises
    ------
    MediaError
        ``"<label>: cannot be decoded: <ffmpeg's reason>"``.
    """
    cmd = [ffmpeg_exe(), "-nostdin", "-v", "error", "-xerror", "-threads", "1", "-i", str(path), "-f", "null", "-"]
    done = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True)
    if done.returncode != 0 or done.stderr.strip():
        raise MediaError(f"{label}: cannot be decoded: {reason(done.stderr)}")


def open_frames(path, label=None):
    """imageio-ffmpeg's frame generator for ``path`` and the header it reads first
    (``size``, ``fps``, ``duration``).

    Parameters
    ----------
    path : str or Path
        The video file.
    label : str, optional
        How the error names the file (the path by default).

    Returns
    -------
    generator, dict
        The generator of the remaining frames (bytes each) and the header.

    Raises
    ------
    MediaError
        ``"<label>: cannot be decoded: <ffmpeg's reason>"`` (``label`` defaults to the
        path) if ffmpeg cannot open the file: missing, truncated, not a video.
    """
    import imageio_ffmpeg

    try:
        gen = imageio_ffmpeg.read_frames(str(path))
        return gen, next(gen)
    except (OSError, RuntimeError, StopIteration) as exc:
        raise MediaError(f"{label or path}: cannot be decoded: {reason(str(exc))}") from None


def frames_after(gen, label) -> list:
    """The frames left in :func:`open_frames`'s generator, as a list of bytes.

    Parameters
    ----------
    gen : generator
        The generator :func:`open_frames` returned, its header already read.
    label : str or Path
        How the error names the file.

    Raises
    ------
    MediaError
        If the stream breaks off (a partial frame, ffmpeg failing mid-file).
    """
    try:
        return list(gen)
    except (OSError, RuntimeError) as exc:
        raise MediaError(f"{label}: cannot be decoded: {reason(str(exc))}") from None
