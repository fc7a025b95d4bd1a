"""A stimulus as 2-D points for a page to draw: the file format ``affectlab-points/1``.

Written beside every stimulus MP4 a build or a stimulus set renders
(``stimuli/<sid>.points.json``), from the same :class:`~stimuli.display.Stimulus`: the dot
positions after every manipulation (inversion, scrambling, limited lifetime, noise dots,
speed, loops), which dots are visible on each frame, the lines between dots and the
drawing style, so that a ``<canvas>`` (``stimuli/web/motion-player.js``) draws what the MP4
shows::

    {"format": "affectlab-points/1", "id": "walk_01", "fps": 30.0, "width": 640, "height": 480,
     "n_frames": 36, "n_dots": 17, "quantum": 0.125,
     "style": {"mode": "both", "background": [0, 0, 0], "dot_colour": [255, 255, 255],
               "line_colour": [170, 170, 170], "dot_radius": 4.0, "line_width": 2.0,
               "highlight": null},
     "edges": [[0, 1], ...], "points": "<base64>", "visible": "<base64>",
     "sha256_mp4": "<64 hex digits>", "synthetic": true}

- ``points``: base64 of little-endian int16, shape ``(n_frames, n_dots, 2)`` in C order
  (x then y; pixels, x right, y down, pixel centres at +0.5 as :mod:`stimuli.raster`
  draws them) in units of ``quantum`` pixels, rounded to the nearest (half to even):
  every decoded coordinate is within ``quantum / 2`` of the rendered one. The quantum is
  the finest of 1/8, 1/4, 1/2 and 1 pixel at which every coordinate fits int16 (1/8 pixel
  up to 4095 pixels off the canvas's corner; more is not a stimulus on a screen). A dot
  that is not visible has no position: its value is 0.
- ``visible``: base64 of :func:`numpy.packbits` (most significant bit first) of the
  ``(n_frames, n_dots)`` bool mask in C order, the unused bits of the last byte 0.
- ``edges``: dot index pairs joined by a line (a capsule of ``line_width``) when both are
  visible, drawn under the dots; empty when ``mode`` is ``points``. ``mode`` is the lab's
  (:class:`~stimuli.display.DisplayStyle`): ``points`` (dots), ``stick`` (lines only) or
  ``both`` (lines under dots).
- ``highlight``: null, or the dot drawn larger in its own colour
  (``{"dot": i, "colour": [r, g, b], "radius": px}``), drawn last.
- ``sha256_mp4``: the MP4 it was rendered with (null when no MP4 was written);
  ``synthetic``: the motion comes from the procedural walker.

Compact: a 2 s stimulus of 17 dots at 30 fps is 8 KB of points (a few percent of its
MP4). :func:`read_points` refuses a damaged or hostile file (not JSON, a key unknown or
missing, a value out of range, a payload of the wrong length, more than
:data:`MAX_POINTS` positions or :data:`MAX_BYTES` bytes) in one line naming the file and
the key, before anything is decoded into memory beyond the file itself.
"""
from __future__ import annotations

import base64
import binascii
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, model_validator

from motion_core.errors import ConfigError, DataFileError, ParameterError
from motion_core.infrastructure.schema import Bool, ConfigModel, validate_config

__all__ = ["FORMAT", "MAX_BYTES", "MAX_POINTS", "PointsFile", "PointsFileModel", "QUANTA", "points_document",
           "points_path", "read_points", "write_points"]

FORMAT = "affectlab-points/1"
QUANTA = (0.125, 0.25, 0.5, 1.0)
"""The quanta a file may use, finest first (pixels; powers of two, exact in binary)."""
MAX_POINTS = 4_000_000
"""At most this many positions (frames times dots) in one file: 30 minutes of 17 dots at
120 fps; a file claiming more is refused before its payload is decoded."""
MAX_BYTES = 32 << 20
"""A points file larger than this is refused unread."""

Channel = Annotated[int, Field(strict=True, ge=0, le=255)]
Rgb = tuple[Channel, Channel, Channel]
Pixels = Annotated[float, Field(strict=True, ge=0, le=1000, allow_inf_nan=False)]
Size = Annotated[int, Field(strict=True, ge=16, le=8192)]


class HighlightModel(ConfigModel):
    """The one dot drawn larger, in its own colour, after the others."""

    dot: Annotated[int, Field(strict=True, ge=0)]
    """Its index (< ``n_dots``)."""
    colour: Rgb
    """Red, green and blue, 0-255."""
    radius: Pixels
    """Its radius, pixels."""


class PointsStyleModel(ConfigModel):
    """How the dots and lines are drawn, as the lab renderer draws them (:mod:`stimuli.raster`)."""

    mode: Literal["points", "stick", "both"]
    """``points``: dots; ``stick``: the lines only; ``both``: lines under dots."""
    background: Rgb
    """The canvas colour, red, green and blue 0-255."""
    dot_colour: Rgb
    """The dots' colour."""
    line_colour: Rgb
    """The lines' colour."""
    dot_radius: Pixels
    """Dot radius, pixels (a disc antialiased over one pixel at its edge; 0: no dots)."""
    line_width: Pixels
    """Line width, pixels (a capsule of half this around each segment; 0: no lines)."""
    highlight: HighlightModel | None = None
    """The dot drawn larger, or null."""


class PointsFileModel(ConfigModel):
    """A points file (format ``affectlab-points/1``; see :mod:`stimuli.points_file`)."""

    format: Literal["affectlab-points/1"]
    """The format and its version."""
    id: Annotated[str, Field(strict=True, pattern=r"^[A-Za-z0-9_.+-]{1,128}$")]
    """The stimulus id (letters, digits and ``_ . + -``)."""
    fps: Annotated[float, Field(strict=True, gt=1, le=1000, allow_inf_nan=False)]
    """Frames per second."""
    width: Size
    """The canvas width, pixels."""
    height: Size
    """The canvas height, pixels."""
    n_frames: Annotated[int, Field(strict=True, ge=1, le=MAX_POINTS)]
    """Frames."""
    n_dots: Annotated[int, Field(strict=True, ge=1, le=10_000)]
    """Dots per frame."""
    quantum: Literal[QUANTA]
    """Pixels per unit of ``points``."""
    style: PointsStyleModel
    """How the figure is drawn."""
    edges: Annotated[list[tuple[Annotated[int, Field(strict=True, ge=0)], Annotated[int, Field(strict=True, ge=0)]]],
                     Field(max_length=10_000)]
    """Dot index pairs joined by lines."""
    points: Annotated[str, Field(strict=True, max_length=MAX_BYTES)]
    """Base64 of little-endian int16 (n_frames, n_dots, 2), units of ``quantum``."""
    visible: Annotated[str, Field(strict=True, max_length=MAX_BYTES)]
    """Base64 of the packed bits of the (n_frames, n_dots) visibility mask."""
    sha256_mp4: Annotated[str, Field(strict=True, pattern=r"^[0-9a-f]{64}$")] | None
    """The SHA-256 of the MP4 rendered with these points, or null."""
    synthetic: Bool
    """The motion comes from the procedural walker."""

    @model_validator(mode="after")
    def _consistent(self):
        count = self.n_frames * self.n_dots
        if count > MAX_POINTS:
            raise ValueError(f"n_frames: {self.n_frames} frames of {self.n_dots} dots are {count} positions, over "
                             f"the {MAX_POINTS} a points file may hold")
        for k, (a, b) in enumerate(self.edges):
            if max(a, b) >= self.n_dots:
                raise ValueError(f"edges[{k}]: dot indices must be below n_dots ({self.n_dots}); got [{a}, {b}]")
        if self.edges and self.style.mode == "points":
            raise ValueError(f"edges: must be empty when style.mode is 'points'; got {len(self.edges)} edges")
        if self.style.highlight is not None and self.style.highlight.dot >= self.n_dots:
            raise ValueError(f"style.highlight.dot: must be below n_dots ({self.n_dots}); got "
                             f"{self.style.highlight.dot}")
        # the payloads' lengths from the header, checked before decoding (4 base64 characters per 3 bytes)
        for key, size in (("points", 4 * count), ("visible", (count + 7) // 8)):
            expected = 4 * math.ceil(size / 3)
            if len(getattr(self, key)) != expected:
                raise ValueError(f"{key}: must be {expected} base64 characters ({size} bytes for {self.n_frames} "
                                 f"frames of {self.n_dots} dots); got {len(getattr(self, key))}")
        return self


@dataclass(frozen=True)
class PointsFile:
    """A points file decoded.

    Attributes
    ----------
    header : PointsFileModel
        Everything but the payloads' arrays (``id``, ``fps``, ``width``, ``height``,
        ``quantum``, ``style``, ``sha256_mp4``, ``synthetic``, ...).
    points : ndarray of float64, shape (n_frames, n_dots, 2)
        Pixels, multiples of the quantum.
    visible : ndarray of bool, shape (n_frames, n_dots)
    edges : ndarray of int64, shape (n_edges, 2)
    """

    header: PointsFileModel
    points: np.ndarray
    visible: np.ndarray
    edges: np.ndarray

    def frames(self) -> np.ndarray:
        """The frames as the lab renderer draws these points (:func:`stimuli.raster.rasterise`).

        Returns
        -------
        ndarray of uint8, shape (n_frames, height, width, 3)
        """
        from types import SimpleNamespace

        from .raster import rasterise

        h, st = self.header, self.header.style
        light = st.highlight
        style = SimpleNamespace(width=h.width, height=h.height, dot_radius=st.dot_radius, line_width=st.line_width,
                                background=st.background, dot_colour=st.dot_colour, line_colour=st.line_colour,
                                highlight_colour=light.colour if light else (0, 0, 0))
        return rasterise(self.points, self.visible, self.edges, style, dots=st.mode != "stick",
                         highlight=light.dot if light else -1, highlight_radius=light.radius if light else None)


def points_path(mp4) -> Path:
    """The points file beside a stimulus video: ``stimuli/<sid>.mp4`` -> ``stimuli/<sid>.points.json``.

    Parameters
    ----------
    mp4 : str or Path
        The video's path.
    """
    mp4 = Path(mp4)
    return mp4.with_name(f"{mp4.stem}.points.json")


def _quantum(points: np.ndarray) -> float:
    """The finest quantum at which every coordinate fits int16."""
    reach = float(np.max(np.abs(points))) if points.size else 0.0
    for q in QUANTA:
        if reach / q <= 32767:
            return q
    raise ParameterError(f"points: a stimulus's dots must lie within 32767 pixels of the canvas's corner; one is "
                         f"{reach:.0f} pixels off")


def points_document(stim, sid: str, *, sha256_mp4: str | None = None, synthetic: bool = False) -> dict:
    """The points file of a rendered stimulus, as a JSON-ready dict.

    The style, the lines and the highlighted dot are those
    :func:`~stimuli.display.build_stimulus` drew with (its ``record``: style and
    manipulations), the points and the visibility its ``points`` and ``visible``.

    Parameters
    ----------
    stim : stimuli.display.Stimulus
        The stimulus, from :func:`~stimuli.display.build_stimulus`.
    sid : str
        Its id.
    sha256_mp4 : str, optional
        The SHA-256 of the MP4 written from it.
    synthetic : bool, default False
        Its motion comes from the procedural walker.

    Returns
    -------
    dict
        Valid against :class:`PointsFileModel`.

    Raises
    ------
    ParameterError
        If ``stim`` has no record of its style, or a dot lies over 32767 pixels off the canvas.
    """
    from motion_core.families import MARKERS

    from .display import EDGE_INDEX, DisplayStyle, Manipulations

    if "style" not in stim.record:
        raise ParameterError(f"stimulus {sid!r}: its record has no style (build it with build_stimulus)")
    style = DisplayStyle(**stim.record["style"])
    manipulations = Manipulations(**stim.record.get("manipulations", {}))
    visible = np.asarray(stim.visible, dtype=bool)
    points = np.where(visible[..., None], np.asarray(stim.points, dtype=np.float64), 0.0)
    if not np.all(np.isfinite(points)):
        raise ParameterError(f"stimulus {sid!r}: a visible dot has no finite position")
    q = _quantum(points)
    units = np.rint(points / q).astype("<i2")
    edges = EDGE_INDEX if style.mode in ("stick", "both") else np.zeros((0, 2), dtype=int)
    highlight = None
    if style.highlight is not None and not manipulations.breaks_figure and style.mode != "stick":
        highlight = {"dot": MARKERS.index(style.highlight), "colour": list(style.highlight_colour),
                     "radius": float(style.dot_radius * 1.6)}
    n_frames, n_dots = visible.shape
    return {"format": FORMAT, "id": sid, "fps": float(stim.fps), "width": int(style.width),
            "height": int(style.height), "n_frames": int(n_frames), "n_dots": int(n_dots), "quantum": q,
            "style": {"mode": style.mode, "background": list(style.background), "dot_colour": list(style.dot_colour),
                      "line_colour": list(style.line_colour), "dot_radius": float(style.dot_radius),
                      "line_width": float(style.line_width), "highlight": highlight},
            "edges": [[int(a), int(b)] for a, b in edges],
            "points": base64.b64encode(units.tobytes(order="C")).decode("ascii"),
            "visible": base64.b64encode(np.packbits(visible.reshape(-1)).tobytes()).decode("ascii"),
            "sha256_mp4": sha256_mp4, "synthetic": bool(synthetic)}


def write_points(stim, path, *, sid: str | None = None, sha256_mp4: str | None = None,
                 synthetic: bool = False) -> Path:
    """Write a stimulus's points file atomically and durably (mode 0644).

    Parameters
    ----------
    stim : stimuli.display.Stimulus
        The stimulus, from :func:`~stimuli.display.build_stimulus`.
    path : str or Path
        The file (``stimuli/<sid>.points.json``: :func:`points_path`).
    sid : str, optional
        The stimulus id; the file name's stem before ``.points.json`` by default.
    sha256_mp4 : str, optional
        The SHA-256 of the MP4 written from the same stimulus.
    synthetic : bool, default False
        Its motion comes from the procedural walker.

    Returns
    -------
    Path

    Raises
    ------
    ParameterError
        As :func:`points_document`.
    StorageError
        If the file cannot be written (the previous version is then unchanged).
    """
    from motion_core.infrastructure.storage import replace_file

    path = Path(path)
    sid = sid if sid is not None else path.name.removesuffix(".points.json")
    document = points_document(stim, sid, sha256_mp4=sha256_mp4, synthetic=synthetic)
    validate_config(PointsFileModel, document, source=path)   # a writer bug is caught here, not by a page
    replace_file(path, json.dumps(document, separators=(",", ":")) + "\n", mode=0o644)
    return path


def _no_constant(name):
    raise ValueError(f"{name} is not a JSON number")


def _unique_keys(pairs):
    out = {}
    for key, value in pairs:
        if key in out:
            raise ValueError(f"key {key!r} appears twice")
        out[key] = value
    return out


def _base64(header, key: str, path) -> bytes:
    try:
        return base64.b64decode(getattr(header, key), validate=True)
    except binascii.Error as exc:
        raise DataFileError(f"{key}: not base64 ({exc})", path) from None


def read_points(path) -> PointsFile:
    """Read and check a points file; every problem is one line naming the file and the key.

    Parameters
    ----------
    path : str or Path
        A ``*.points.json`` file.

    Returns
    -------
    PointsFile

    Raises
    ------
    DataFileError
        If the file is over :data:`MAX_BYTES`, not UTF-8 JSON (or has a key twice, or
        NaN), breaks :class:`PointsFileModel`, or its payloads are not base64 or have
        padding bits set.
    OSError
        If it cannot be read.
    """
    path = Path(path)
    size = path.stat().st_size
    if size > MAX_BYTES:
        raise DataFileError(f"{size} bytes, over the {MAX_BYTES} a points file may have", path)
    raw = path.read_bytes()
    try:
        data = json.loads(raw.decode("utf-8"), object_pairs_hook=_unique_keys, parse_constant=_no_constant)
    except UnicodeDecodeError as exc:
        raise DataFileError(f"not UTF-8 text (byte {exc.start}: {exc.reason})", path) from None
    except json.JSONDecodeError as exc:
        raise DataFileError(f"not JSON: {exc.msg} (line {exc.lineno} column {exc.colno})", path) from None
    except ValueError as exc:
        raise DataFileError(f"not a points file: {exc}", path) from None
    if not isinstance(data, dict):
        raise DataFileError(f"(top level): must be a JSON object ({FORMAT}); got {type(data).__name__}", path)
    try:
        header = validate_config(PointsFileModel, data, source=path)
    except ConfigError as exc:   # its reason names the key; a points file is data, not configuration
        raise DataFileError(exc.reason, path) from None
    n, d = header.n_frames, header.n_dots
    units = np.frombuffer(_base64(header, "points", path), dtype="<i2")
    bits = np.frombuffer(_base64(header, "visible", path), dtype=np.uint8)
    if units.size != n * d * 2:
        raise DataFileError(f"points: must hold {n * d * 2} int16 values; got {units.size}", path)
    visible = np.unpackbits(bits, count=n * d).astype(bool).reshape(n, d)
    if bits.size != (n * d + 7) // 8 or np.unpackbits(bits)[n * d:].any():
        raise DataFileError(f"visible: must be {(n * d + 7) // 8} bytes with the unused bits of the last 0", path)
    points = units.astype(np.float64).reshape(n, d, 2) * header.quantum
    return PointsFile(header=header, points=points, visible=visible,
                      edges=np.asarray(header.edges, dtype=np.int64).reshape(-1, 2))
