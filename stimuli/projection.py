"""Projection of 3-D joint positions to the screen.

Points are first expressed in the body's own frame: up, facing direction (the median
over the clip of the direction the hips face) and the body's left. A camera at
``azimuth`` (degrees, positive towards the figure's left), ``elevation`` (degrees,
camera raised, looking down) and ``distance`` (in figure heights) looks at the figure's
centre. The thesis's default view is frontal with a 15 degree incline (Etemad 2014,
5.2.5): ``Camera()`` is azimuth 15, elevation 15.

Screen coordinates come out in skeleton units (orthographic) or scaled to them
(perspective), x to the viewer's right and y up; :func:`fit_to_canvas` then scales and
centres a clip to a fixed figure height in pixels and records the scale.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motion_core._checks import check_option, check_positive
from motion_core.errors import ParameterError
from motion_core.infrastructure.schema import Float, Str

from ._config import CONFIG

_AXES = {"x": 0, "y": 1, "z": 2}


@dataclass(frozen=True, kw_only=True)
class Camera:
    """Where the viewer stands relative to the figure.

    Parameters
    ----------
    azimuth : float
        Degrees about the vertical, positive towards the figure's left; 0 is in front.
    elevation : float
        Degrees, strictly between -90 and 90; positive raises the camera to look down.
    distance : float
        From the figure's centre, in figure heights (> 0); used by the perspective
        projection only.
    projection : {"orthographic", "perspective"}

    Raises
    ------
    ParameterError
        If ``projection`` is unknown, ``distance`` is not > 0, or ``elevation`` is out of
        range.
    """

    __pydantic_config__ = CONFIG

    azimuth: Float = 15.0
    elevation: Float = 15.0
    distance: Float = 4.0          # figure heights from the figure's centre
    projection: Str = "orthographic"

    def __post_init__(self):
        check_option("projection", self.projection, ("orthographic", "perspective"))
        check_positive("distance", self.distance)
        if not -90.0 < float(self.elevation) < 90.0:
            raise ParameterError(f"elevation must be between -90 and 90 degrees; got {self.elevation}")


def body_frame(positions: np.ndarray, left_hip: int, right_hip: int, up_axis: str = "y"):
    """Unit vectors (left, up, facing) of the body, from the hips over the whole clip.

    Parameters
    ----------
    positions : ndarray, shape (n_frames, n_points, 3)
        World positions of the markers (skeleton units); the hips' rows set the frame.
    left_hip, right_hip : int
        Indices of the hip points in ``positions``.
    up_axis : {"x", "y", "z"}
        The vertical axis of ``positions``.

    Returns
    -------
    left, up, facing : ndarray, shape (3,)
        ``facing`` is perpendicular to the median right-minus-left hip vector and to up.

    Raises
    ------
    ParameterError
        If ``up_axis`` is unknown, or the hips coincide or lie on a vertical line.
    """
    up = np.zeros(3)
    up[_AXES[check_option("up_axis", up_axis, tuple(_AXES))]] = 1.0
    across = np.median(positions[:, right_hip] - positions[:, left_hip], axis=0)
    facing = np.cross(up, across)
    norm = np.linalg.norm(facing)
    if norm < 1e-12:
        raise ParameterError("cannot tell which way the figure faces: the hips coincide or are vertical")
    facing /= norm
    left = np.cross(up, facing)
    return left, up, facing


def view_coordinates(positions: np.ndarray, camera: Camera, frame, centre=None) -> np.ndarray:
    """Points in the camera's frame: x to the viewer's right, y up, z towards the viewer
    (skeleton units, the figure's centre at the origin), shape (..., 3).

    Parameters
    ----------
    positions : ndarray, shape (..., 3)
        World positions of points (skeleton units).
    camera : Camera
        Where the viewer stands relative to the figure (azimuth, elevation, distance,
        projection).
    frame : tuple of 3 ndarray
        (left, up, facing) from :func:`body_frame`.
    centre : ndarray, shape (3,), optional
        The point the camera looks at; the centre of the points' bounding box by default.

    Returns
    -------
    ndarray, shape (..., 3)
    """
    left, up, facing = frame
    pts = np.asarray(positions, dtype=np.float64)
    if centre is None:
        flat = pts.reshape(-1, 3)
        centre = 0.5 * (flat.min(axis=0) + flat.max(axis=0))
    q = pts - centre
    body = np.stack([q @ left, q @ up, q @ facing], axis=-1)  # (l, u, f) coordinates
    a, e = np.radians(camera.azimuth), np.radians(camera.elevation)
    d = np.array([np.sin(a) * np.cos(e), np.sin(e), np.cos(a) * np.cos(e)])  # towards the camera
    right = np.cross(-d, [0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    cam_up = np.cross(right, -d)
    return np.stack([body @ right, body @ cam_up, body @ d], axis=-1)


def project(positions: np.ndarray, camera: Camera, frame, centre=None) -> np.ndarray:
    """Screen coordinates of 3-D points.

    Parameters
    ----------
    positions : ndarray, shape (n_frames, n_points, 3)
        World positions of the markers (skeleton units).
    camera : Camera
        Where the viewer stands relative to the figure (azimuth, elevation, distance,
        projection).
    frame : tuple of 3 ndarray
        (left, up, facing) from :func:`body_frame`.
    centre : ndarray, shape (3,), optional
        The point the camera looks at; the centre of the clip's bounding box by default.

    Returns
    -------
    ndarray, shape (n_frames, n_points, 2): x (viewer's right) and y (up), skeleton units.
        With a perspective camera the points are scaled by their depth, the camera
        ``distance`` times the clip's on-screen height away.

    Examples
    --------
    Seen from the front, the body's left (+x here) is on the viewer's right:

    >>> import numpy as np
    >>> pts = np.array([[[1.0, 0, 0], [0, 2.0, 0]]])
    >>> frame = (np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([0, 0, 1.0]))
    >>> project(pts, Camera(azimuth=0, elevation=0), frame, centre=np.zeros(3))[0]
    array([[1., 0.],
           [0., 2.]])
    """
    view = view_coordinates(positions, camera, frame, centre)
    x, y = view[..., 0], view[..., 1]
    if camera.projection == "perspective":
        height = np.ptp(y) or 1.0
        dist = camera.distance * height
        depth = dist - view[..., 2]            # distance from the camera along its axis
        x, y = x * dist / depth, y * dist / depth
    return np.stack([x, y], axis=-1)


@dataclass(frozen=True)
class CanvasFit:
    """Pixels per skeleton unit and the offset that places a clip on the canvas.

    Attributes
    ----------
    scale : float
        Pixels per skeleton unit.
    offset_x, offset_y : float
        Pixel position of the screen origin.
    width, height : int
        The canvas, pixels.
    """

    scale: float
    offset_x: float
    offset_y: float
    width: int
    height: int

    def to_pixels(self, xy: np.ndarray) -> np.ndarray:
        """Screen coordinates (y up) to pixel coordinates (y down, origin top-left).

        Parameters
        ----------
        xy : ndarray, shape (..., 2)
            Screen coordinates, skeleton units.

        Returns
        -------
        ndarray, shape (..., 2)
            Pixels.
        """
        out = np.empty_like(xy, dtype=np.float64)
        out[..., 0] = self.offset_x + self.scale * xy[..., 0]
        out[..., 1] = self.offset_y - self.scale * xy[..., 1]
        return out


def fit_to_canvas(xy: np.ndarray, width: int, height: int, *, figure_height: float = 0.8,
                  scale: float | None = None) -> CanvasFit:
    """Scale so the clip's full vertical extent (over all frames) is ``figure_height`` of
    the canvas, and centre its bounding box; or use a given ``scale`` (to match clips).

    Parameters
    ----------
    xy : ndarray, shape (n_frames, n_points, 2)
        Screen coordinates (:func:`project`), skeleton units.
    width, height : int
        The canvas, pixels.
    figure_height : float
        Fraction (> 0) of the canvas height the figure spans.
    scale : float, optional
        Pixels per skeleton unit, instead of the one ``figure_height`` gives.

    Returns
    -------
    CanvasFit

    Raises
    ------
    ParameterError
        If ``figure_height`` is not > 0, or (without ``scale``) the figure has no height.

    Examples
    --------
    >>> import numpy as np
    >>> fit = fit_to_canvas(np.array([[[0.0, 0.0], [0.0, 100.0]]]), 640, 480)
    >>> fit.scale, fit.to_pixels(np.array([0.0, 100.0])).tolist()
    (3.84, [320.0, 48.0])
    """
    check_positive("figure_height", figure_height)
    if scale is None:
        extent = float(np.ptp(xy[..., 1]))
        if extent <= 0:
            raise ParameterError("the figure has no height on screen: cannot scale it")
        scale = figure_height * height / extent
    cx = 0.5 * (xy[..., 0].min() + xy[..., 0].max())
    cy = 0.5 * (xy[..., 1].min() + xy[..., 1].max())
    return CanvasFit(scale=float(scale), offset_x=width / 2 - scale * cx, offset_y=height / 2 + scale * cy,
                     width=int(width), height=int(height))
