"""Stimulus media decoded for the session window: videos into frames, images fitted into a box.

Shared by the trial screens (:mod:`studies.session.runner`), the questionnaire items
(:mod:`studies.session.questionnaire`) and the preview, so none of them imports another
for its media. Videos are decoded with imageio-ffmpeg, images with Pillow. A video that
cannot be decoded is one :class:`~motion_core.errors.MediaError` naming the stimulus
("stimulus happy_full (stimuli/happy_full.mp4): cannot be decoded: moov atom not
found; ..."), never ffmpeg's bare ``OSError``.
"""
from __future__ import annotations

from motion_core.errors import MediaError

from .items import media_kind


def load_frames(path, size, label=None):
    """Decode a stimulus video into PIL images.

    Parameters
    ----------
    path : str or Path
        A video file ffmpeg can read.
    size : (int, int)
        Width and height of the frames returned, pixels.
    label : str, optional
        How an error names the video (default ``"stimulus <path>"``).

    Returns
    -------
    frames : list of PIL.Image.Image
        RGB frames in order.
    fps : float
        The video's frame rate, frames per second.

    Raises
    ------
    MediaError
        If the video cannot be decoded or has no frames.
    """
    from PIL import Image

    from stimuli.video import frames_after, open_frames

    label = label or f"stimulus {path}"
    gen, meta = open_frames(path, label)
    w, h = meta["size"]
    frames = [Image.frombytes("RGB", (w, h), bytes(f)).resize(tuple(size)) for f in frames_after(gen, label)]
    if not frames:
        raise MediaError(f"{label}: cannot be decoded: it holds no frame")
    return frames, float(meta["fps"])


# (video, size) -> (its file's state, frames, fps), the most recently used last: a process that runs
# several sessions (a pilot's, the tests') decodes an unchanged stimulus once at a size, not per trial
_DECODED: dict = {}
DECODED_BUDGET = 16_000_000   # pixels kept over every video (48 MB of RGB)


def decoded_frames(path, size, label=None):
    """:func:`load_frames`, kept for the process: the same frames again while the file is
    unchanged (same inode, size, modification and change times), the most recently used
    up to :data:`DECODED_BUDGET` pixels in all. The frames are shared: never changed.

    Parameters
    ----------
    path : str or Path
        A video file ffmpeg can read.
    size : (int, int)
        Width and height of the frames returned, pixels.
    label : str, optional
        How an error names the video (default ``"stimulus <path>"``).
    """
    key, state = (str(path), tuple(int(v) for v in size)), _file_state(path)
    kept = _DECODED.pop(key, None)
    if kept is None or state is None or kept[0] != state:
        kept = (state, *load_frames(path, size, label))
    if state is not None:
        _DECODED[key] = kept
    while len(_DECODED) > 1 and sum(len(f) * k[1][0] * k[1][1] for k, (_, f, _) in _DECODED.items()) > DECODED_BUDGET:
        del _DECODED[next(iter(_DECODED))]   # the least recently used
    return kept[1], kept[2]


def stimulus_label(study, path) -> str:
    """``"stimulus <ids> (<file>)"``: the stimuli of ``study`` shown from ``path``, and
    the file relative to the study's folder (``"media <file>"`` for a questionnaire
    item's video).

    Parameters
    ----------
    study : studies.config.Study
        The study the session runs (its ``source`` is the study YAML).
    path : str or Path
        A video file of the study.
    """
    from pathlib import Path

    base = Path(study.source).parent
    try:
        rel = Path(path).relative_to(base)
    except ValueError:
        rel = Path(path)
    ids = sorted({s.id for b in study.blocks if b.type != "questionnaire" for s in b.stimuli
                  if str(s.file) == str(path)})
    return f"stimulus {', '.join(ids)} ({rel})" if ids else f"media {rel}"


def check_videos(study) -> dict:
    """Before a session: every video the study may show decoded from its first frame to
    its last (a damaged stimulus would otherwise stop the session half-way), and its
    facts (:func:`video_facts`) per file.

    Parameters
    ----------
    study : studies.config.Study
        The study the session runs (its ``source`` is the study YAML).

    Returns
    -------
    dict of str to dict
        ``{file: {"fps": ..., "duration_s": ...}}`` for :meth:`StudyConfig.video_files`.

    Raises
    ------
    MediaError
        ``"stimulus <id> (<file>): cannot be decoded: <ffmpeg's reason>"`` for the first
        video that does not decode.

    Notes
    -----
    A video that decoded whole earlier in the process and whose file has not changed since
    (same inode, size, modification and change times) is not decoded again.
    """
    from stimuli.video import check_decodes

    facts = {}
    for f in study.video_files():
        label = stimulus_label(study, f)
        seen = _file_state(f)
        if seen is not None and _CHECKED.get(str(f), (None,))[0] == seen:
            facts[f] = dict(_CHECKED[str(f)][1])   # decoded whole before, and not changed since
            continue
        facts[f] = video_facts(f, label)
        check_decodes(f, label)
        if seen is not None:
            _CHECKED[str(f)] = (seen, dict(facts[f]))
    return facts


# video file -> (its state when it decoded whole, its facts): a process that runs several
# sessions of a study (a pilot's, the tests') decodes each unchanged video once, not per session
_CHECKED: dict = {}


def _file_state(path):
    """What changes when a file is written or replaced (inode, size, modification and
    change times in ns); None when it cannot be read."""
    import os

    try:
        st = os.stat(path)
    except OSError:
        return None
    return (st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns)


def video_facts(path, label=None) -> dict:
    """Frame rate (``fps``, frames per second) and duration (``duration_s``, seconds) of a
    video from its header; nothing is decoded. A file ffmpeg cannot open is a
    :class:`MediaError` naming ``label`` (default ``"stimulus <path>"``).

    Parameters
    ----------
    path : str or Path
        The video.
    label : str, optional
        What an error calls the file; ``"stimulus <path>"`` by default.
    """
    from stimuli.video import open_frames

    gen, meta = open_frames(path, label or f"stimulus {path}")
    gen.close()
    return {"fps": float(meta["fps"]), "duration_s": float(meta.get("duration") or 0.0)}


def media_size(path, box) -> tuple:
    """The size, in pixels, that fits ``path`` (image or video) into ``box`` keeping its aspect.

    Parameters
    ----------
    path : str or Path
        An image or video (:func:`studies.session.items.media_kind`).
    box : (int, int)
        The largest width and height, pixels.
    """
    if media_kind(path) == "image":
        from PIL import Image

        with Image.open(path) as im:
            w, h = im.size
    else:
        from stimuli.video import open_frames

        gen, meta = open_frames(path, f"media {path}")
        gen.close()
        w, h = meta["size"]
    scale = min(box[0] / w, box[1] / h)
    return (max(1, int(round(w * scale))), max(1, int(round(h * scale))))


def load_media(path, box):
    """``(frames, fps)`` of an image (one frame, fps 0) or a video, fitted into ``box`` (pixels).

    Parameters
    ----------
    path : str or Path
        An image or video.
    box : (int, int)
        The largest width and height, pixels.
    """
    size = media_size(path, box)
    if media_kind(path) == "image":
        from PIL import Image

        with Image.open(path) as im:
            return [im.convert("RGB").resize(size)], 0.0
    return load_frames(path, size, f"media {path}")
