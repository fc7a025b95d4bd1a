"""Writing stimuli: MP4 (H.264 through imageio-ffmpeg, at the exact frame rate), GIF,
PNG frames; a contact sheet of key frames (like Etemad 2014, Fig. 5.4) and a trajectory
plot of chosen markers over a cycle (like Fig. 5.3)."""
from __future__ import annotations

import hashlib
from fractions import Fraction
from pathlib import Path

import numpy as np

from motion_core._checks import check_int, check_positive
from motion_core._plotting import agg_backend
from motion_core.errors import MediaError, ParameterError


def sha256(path) -> str:
    """The SHA-256 of a file's bytes, read in 1 MiB blocks.

    Parameters
    ----------
    path : str or Path
        The file to hash.

    Returns
    -------
    str
        64 hexadecimal digits.
    """
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def write_mp4(frames: np.ndarray, path, fps: float, *, crf: int = 18) -> Path:
    """H.264 (yuv420p) MP4 at exactly ``fps`` (passed to ffmpeg as a fraction), checked
    before it counts: ffmpeg's exit status read, the first and last frame decoded and
    compared with the ones sent (:mod:`stimuli.video`). The file is written under a
    temporary name and renamed into place, so ``path`` either holds a video that decodes
    or is left as it was.

    Width and height must be even (yuv420p). ``crf`` is x264's quality, 0-51.

    Parameters
    ----------
    frames : ndarray of uint8, shape (n_frames, height, width, 3)
        RGB frames.
    path : str or Path
        The file; its folders are created, an existing file is replaced.
    fps : float
        Frames per second (> 0), given to ffmpeg as the nearest fraction with a
        denominator of at most 1001.
    crf : int
        x264's constant rate factor: 0 is lossless, 51 the worst.

    Returns
    -------
    Path

    Raises
    ------
    ParameterError
        If ``fps`` is not > 0, ``crf`` is out of range, or the width or height is odd.
    MediaError
        If ffmpeg fails (a full disk, say) or the file does not decode to the frames
        sent; the message names the file and ffmpeg's reason.
    """
    from .video import encode_mp4

    fps = check_positive("fps", fps)
    crf = check_int("crf", crf, minimum=0, maximum=51)
    n, h, w, _ = frames.shape
    if w % 2 or h % 2:
        raise ParameterError(f"MP4 (H.264, yuv420p) needs an even width and height; got {w}x{h}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    encode_mp4(frames, path, Fraction(fps).limit_denominator(1001), crf)
    return path


def read_video_info(path) -> dict:
    """Frame count, size and frame rate of a video, by decoding it (imageio-ffmpeg).

    Parameters
    ----------
    path : str or Path
        A video file ffmpeg can decode (MP4, GIF, ...).

    Returns
    -------
    dict
        ``frames`` (int), ``size`` ((width, height) in pixels) and ``fps`` (float).

    Raises
    ------
    MediaError
        If the file cannot be decoded.
    """
    from .video import frames_after, open_frames

    gen, meta = open_frames(path)
    count = len(frames_after(gen, path))
    return {"frames": count, "size": tuple(meta["size"]), "fps": float(meta["fps"])}


def write_gif(frames: np.ndarray, path, fps: float) -> Path:
    """Animated GIF, looping forever. GIF stores delays in 10 ms steps, so the frame rate
    is the nearest those allow (say 30 fps plays at 1000/30 ms rounded to 30 ms).

    Parameters
    ----------
    frames : ndarray of uint8, shape (n_frames, height, width, 3)
        The rendered RGB frames, in order.
    path : str or Path
        The file; its folders are created, an existing file is overwritten.
    fps : float
        Frames per second, > 0.

    Returns
    -------
    Path

    Raises
    ------
    ParameterError
        If ``fps`` is not a finite number > 0.
    MediaError
        If the file cannot be written or does not decode (its frame count, the first
        and last frame); ``path`` is then left as it was.
    """
    from PIL import Image

    from .video import replace_checked

    fps = check_positive("fps", fps)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    images = [Image.fromarray(f) for f in frames]
    replace_checked(path, lambda tmp: images[0].save(tmp, format="GIF", save_all=True, append_images=images[1:],
                                                      duration=int(round(1000 / fps)), loop=0, optimize=False,
                                                      disposal=1),
                    lambda tmp: _check_gif(tmp, frames, path))
    return path


def _check_gif(tmp, frames, path) -> None:
    """The GIF at ``tmp`` holds the frames sent and its first and last decode
    (Pillow); a failure is one :class:`MediaError` naming ``path``."""
    from PIL import Image

    try:
        with Image.open(tmp) as im:
            count = getattr(im, "n_frames", 1)
            for k in (0, count - 1):
                im.seek(k)
                im.load()
    except (OSError, ValueError, EOFError) as exc:
        raise MediaError(f"{path}: the written GIF cannot be decoded: {exc}") from None
    # Pillow merges a frame identical to the one before it into that one's duration
    distinct = 1 + int(np.any(frames[1:] != frames[:-1], axis=(1, 2, 3)).sum())
    if count != distinct:
        raise MediaError(f"{path}: the written GIF holds {count} frames, not the {distinct} distinct ones sent")


def write_pngs(frames: np.ndarray, folder, prefix: str = "frame") -> list[Path]:
    """One PNG per frame, ``prefix_00000.png`` ...; deterministic (fixed zlib level).

    Parameters
    ----------
    frames : ndarray of uint8, shape (n_frames, height, width, 3)
        The rendered RGB frames, in order.
    folder : str or Path
        Created if missing; files of the same names are overwritten.
    prefix : str
        Start of every file name.

    Returns
    -------
    list of Path
        In frame order.
    """
    from PIL import Image

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for k, frame in enumerate(frames):
        p = folder / f"{prefix}_{k:05d}.png"
        Image.fromarray(frame).save(p, format="PNG", optimize=False, compress_level=6)
        paths.append(p)
    return paths


@agg_backend()
def contact_sheet(rows, path, *, n_frames: int = 6, titles=None) -> Path:
    """Key frames side by side, one row per stimulus (like Fig. 5.4).

    ``rows`` is a list of frame arrays (n_frames, h, w, 3).

    Parameters
    ----------
    rows : sequence of ndarray, each of shape (n, h, w, 3)
        One stimulus per row.
    path : str or Path
        The image file.
    n_frames : int
        Key frames per row (>= 1), evenly spaced from the first to the last frame and
        titled with their percentage of the cycle.
    titles : sequence of str, optional
        One label per row.

    Returns
    -------
    Path

    Raises
    ------
    ParameterError
        If ``n_frames`` is not an integer >= 1.
    """
    import matplotlib.pyplot as plt

    n_frames = check_int("n_frames", n_frames, minimum=1)
    fig, axes = plt.subplots(len(rows), n_frames, figsize=(1.8 * n_frames, 1.6 * len(rows)), squeeze=False)
    for r, frames in enumerate(rows):
        picks = np.linspace(0, len(frames) - 1, n_frames).round().astype(int)
        for c, k in enumerate(picks):
            ax = axes[r, c]
            ax.imshow(frames[k])
            ax.set_xticks([])
            ax.set_yticks([])
            if r == 0:
                ax.set_title(f"{100 * k / max(len(frames) - 1, 1):.0f}% of cycle", fontsize=7)
        if titles:
            axes[r, 0].set_ylabel(titles[r], fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)


def read_frames(path, n_frames: int = 6, *, label=None) -> np.ndarray:
    """``n_frames`` evenly spaced frames of a video, ``(n, h, w, 3)`` uint8 (imageio-ffmpeg).

    Parameters
    ----------
    path : str or Path
        A video file ffmpeg can decode (MP4, GIF, ...).
    n_frames : int
        Frames wanted; fewer if the video is shorter.
    label : str, optional
        How an error names the video (default its path), e.g. ``"stimulus happy_full"``.

    Returns
    -------
    ndarray of uint8, shape (n, height, width, 3)
        The first and the last frame included.

    Raises
    ------
    MediaError
        ``"<label>: cannot be decoded: <ffmpeg's reason>"``, also for a video without
        frames.
    """
    from .video import frames_after, open_frames

    label = label or path
    gen, meta = open_frames(path, label)
    w, h = meta["size"]
    raw = frames_after(gen, label)
    if not raw:
        raise MediaError(f"{label}: cannot be decoded: it holds no frame")
    frames = np.stack([np.frombuffer(f, np.uint8).reshape(h, w, 3) for f in raw])
    picks = np.linspace(0, len(frames) - 1, min(n_frames, len(frames))).round().astype(int)
    return frames[picks]


def build_sheet(folder, path, *, per_page: int = 40) -> list[Path]:
    """Every stimulus of a built study (its ``manifest.json``), six key frames each with
    its id, class and condition: every region combination, not only the averages. Long
    builds are split into pages of ``per_page`` rows (``path``, then ``path_2.png``, ...).

    Parameters
    ----------
    folder : str or Path
        A built study folder with ``manifest.json``.
    path : str or Path
        The first page's image file; later pages get ``_2``, ``_3``, ... before the
        suffix.
    per_page : int
        Rows per page.

    Returns
    -------
    list of Path
        The pages written.

    Raises
    ------
    ParameterError
        If the folder has no manifest or the manifest lists no stimuli.
    """
    import json

    folder, path = Path(folder), Path(path)
    manifest = folder / "manifest.json"
    if not manifest.is_file():
        raise ParameterError(f"{folder} holds no built study (manifest.json); build one first")
    stimuli = json.loads(manifest.read_text(encoding="utf-8")).get("stimuli", [])
    if not stimuli:
        raise ParameterError(f"{manifest}: lists no stimuli")
    pages = []
    for start in range(0, len(stimuli), per_page):
        chunk = stimuli[start:start + per_page]
        rows = [read_frames(folder / s["file"], label=f"stimulus {s['id']} ({s['file']})") for s in chunk]
        titles = [f"{s['id']}\n{s.get('class', '')} {s.get('condition', '')}".strip() for s in chunk]
        out = path if start == 0 else path.with_name(f"{path.stem}_{start // per_page + 1}{path.suffix}")
        pages.append(contact_sheet(rows, out, titles=titles))
    return pages


@agg_backend()
def trajectory_plot(points: np.ndarray, names, path, *, markers=("left_ankle", "right_wrist", "head"),
                    title: str = "") -> Path:
    """Screen trajectories of chosen markers over one cycle, closed back to the start
    (a well-segmented cycle draws smooth closed loops, Fig. 5.3).

    Parameters
    ----------
    points : ndarray, shape (n_frames, n_points, 2)
        Pixel coordinates (y down).
    names : sequence of str
        The points' names (:data:`motion_core.families.MARKERS`).
    path : str or Path
        The image file.
    markers : sequence of str
        The points drawn; the first frame is marked with a dot.
    title : str
        The figure's title; a default one when empty.

    Returns
    -------
    Path

    Raises
    ------
    ParameterError
        If a marker is not among ``names``.
    """
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(4.5, 6))
    for m in markers:
        if m not in names:
            raise ParameterError(f"unknown marker {m!r}; allowed: {', '.join(names)}")
        xy = points[:, list(names).index(m)]
        closed = np.vstack([xy, xy[:1]])
        ax.plot(closed[:, 0], closed[:, 1], label=m)
        ax.plot(*xy[0], "o", color=ax.lines[-1].get_color())
    ax.invert_yaxis()  # pixel rows grow downwards
    ax.set_aspect("equal")
    ax.legend(fontsize=8)
    ax.set(title=title or "marker trajectories over a cycle", xlabel="x (px)", ylabel="y (px)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)
