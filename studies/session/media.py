"""Stimulus media decoded for the session window: videos into frames, images fitted into a box.

Shared by the trial screens (:mod:`studies.session.runner`), the questionnaire items
(:mod:`studies.session.questionnaire`) and the preview, so none of them imports another
for its media. Videos are decoded with imageio-ffmpeg, images with Pillow.
"""
from __future__ import annotations

from motion_core.errors import ParameterError

from ..questionnaire.items import media_kind


def load_frames(path, size):
    """Decode a stimulus video into PIL images.

    Parameters
    ----------
    path : str or Path
        A video file ffmpeg can read.
    size : (int, int)
        Width and height of the frames returned, pixels.

    Returns
    -------
    frames : list of PIL.Image.Image
        RGB frames in order.
    fps : float
        The video's frame rate, frames per second.

    Raises
    ------
    ParameterError
        If the video has no frames.
    """
    import imageio_ffmpeg
    from PIL import Image

    gen = imageio_ffmpeg.read_frames(str(path))
    meta = next(gen)
    w, h = meta["size"]
    frames = [Image.frombytes("RGB", (w, h), bytes(f)).resize(tuple(size)) for f in gen]
    if not frames:
        raise ParameterError(f"stimulus {path} has no frames")
    return frames, float(meta["fps"])


def video_facts(path) -> dict:
    """Frame rate (``fps``, frames per second) and duration (``duration_s``, seconds) of a
    video from its header; nothing is decoded."""
    import imageio_ffmpeg

    gen = imageio_ffmpeg.read_frames(str(path))
    try:
        meta = next(gen)
    finally:
        gen.close()
    return {"fps": float(meta["fps"]), "duration_s": float(meta.get("duration") or 0.0)}


def media_size(path, box) -> tuple:
    """The size, in pixels, that fits ``path`` (image or video) into ``box`` keeping its aspect."""
    if media_kind(path) == "image":
        from PIL import Image

        with Image.open(path) as im:
            w, h = im.size
    else:
        import imageio_ffmpeg

        gen = imageio_ffmpeg.read_frames(str(path))
        try:
            w, h = next(gen)["size"]
        finally:
            gen.close()
    scale = min(box[0] / w, box[1] / h)
    return (max(1, int(round(w * scale))), max(1, int(round(h * scale))))


def load_media(path, box):
    """``(frames, fps)`` of an image (one frame, fps 0) or a video, fitted into ``box`` (pixels)."""
    size = media_size(path, box)
    if media_kind(path) == "image":
        from PIL import Image

        with Image.open(path) as im:
            return [im.convert("RGB").resize(size)], 0.0
    return load_frames(path, size)
