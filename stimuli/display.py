"""Point-light and stick-figure stimuli from motion clips.

The point-light model is the 17-point set of Etemad (2014, 5.2.5); the stick figure
joins those points; "both" (the thesis's stimuli) draws the lines under the dots.
:func:`build_stimulus` goes from a clip to frames and a record of every parameter.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from motion_core._checks import check_int, check_option, check_positive
from motion_core.infrastructure.schema import Bool, Float, Int, Str
from motion_core.families import MARKERS, STICK_EDGES, joint_map, marker_positions
from motion_core.preparation import remove_global_displacement

from . import manipulations as mp
from ._config import CONFIG, Colour, SpecError, colour
from .projection import Camera, body_frame, fit_to_canvas, project
from .raster import rasterise
from motion_core.infrastructure.docs import fill_doc

EDGE_INDEX = np.array([(MARKERS.index(a), MARKERS.index(b)) for a, b in STICK_EDGES])
MODES = ("points", "stick", "both")


@dataclass(frozen=True, kw_only=True)
class DisplayStyle:
    """How a figure is drawn (pixels and 0-255 colours).

    Parameters
    ----------
    width, height : int
        The canvas, 16 to 8192 pixels.
    mode : {"points", "stick", "both"}
        Dots, lines between them, or lines under dots (the thesis's stimuli).
    dot_radius, line_width : float
        Pixels, >= 0 (0 leaves them out).
    dot_colour, line_colour, background : [r, g, b] or "#rrggbb"
        Colours, 0-255 per channel.
    figure_height : float
        Fraction of the canvas height the figure spans, in ``(0, 1]``.
    highlight : str, optional
        One of :data:`motion_core.families.MARKERS` drawn larger (1.6 dot radii) in
        ``highlight_colour``.
    highlight_colour : [r, g, b] or "#rrggbb"

    Raises
    ------
    ParameterError
        If a size is out of range or not an integer, ``mode`` or ``highlight`` is unknown,
        a radius or width is negative, or ``figure_height`` is not > 0.
    SpecError
        If ``figure_height`` exceeds 1 or a colour is malformed.
    """

    __pydantic_config__ = CONFIG

    width: Int = 800
    height: Int = 600
    mode: Str = "both"
    dot_radius: Float = 5.0
    line_width: Float = 3.0
    dot_colour: Colour = (255, 255, 255)
    line_colour: Colour = (170, 170, 170)
    background: Colour = (0, 0, 0)
    figure_height: Float = 0.8
    highlight: Str | None = None
    highlight_colour: Colour = (255, 60, 60)

    def __post_init__(self):
        check_int("width", self.width, minimum=16, maximum=8192)
        check_int("height", self.height, minimum=16, maximum=8192)
        check_option("mode", self.mode, MODES)
        check_positive("dot_radius", self.dot_radius, allow_zero=True)
        check_positive("line_width", self.line_width, allow_zero=True)
        check_positive("figure_height", self.figure_height)
        if self.figure_height > 1:
            raise SpecError(f"figure_height is a fraction of the canvas height, at most 1; got {self.figure_height}")
        for name in ("dot_colour", "line_colour", "background", "highlight_colour"):
            object.__setattr__(self, name, colour(name, getattr(self, name)))
        if self.highlight is not None:
            check_option("highlight", self.highlight, MARKERS)


@dataclass(frozen=True, kw_only=True)
class Manipulations:
    """What is done to the display; all random choices come from the stimulus seed.

    Parameters
    ----------
    invert, mirror : bool
        Upside down, left-right mirrored (about the figure's centre).
    spatial_scramble : bool
        Each dot's mean position moves to a random place in the figure's bounding box.
    phase_scramble : bool
        Each dot's trajectory is shifted in time by a random number of frames (the clip
        should be one cycle).
    lifetime_dots : int
        > 0: that many limited-lifetime dots on the stick segments replace the 17
        markers.
    lifetime_frames : int
        Frames each such dot lives, >= 1.
    noise_dots : int
        Mask dots added, >= 0.
    noise_area : float
        Scale (> 0) of the box the mask dots are placed in.
    speed : float
        Playback speed factor (> 0); > 1 is faster (fewer frames).
    loops : int
        Times the clip is repeated, >= 1.
    loop_blend : int
        Frames at the end of each repeat eased into the start (>= 0).

    Raises
    ------
    SpecError
        If a switch is not a bool.
    ParameterError
        If a count or a factor is out of range.
    """

    __pydantic_config__ = CONFIG

    invert: Bool = False
    mirror: Bool = False
    spatial_scramble: Bool = False
    phase_scramble: Bool = False
    lifetime_dots: Int = 0          # > 0: limited-lifetime dots replace the 17 markers
    lifetime_frames: Int = 6
    noise_dots: Int = 0
    noise_area: Float = 1.5
    speed: Float = 1.0
    loops: Int = 1
    loop_blend: Int = 0

    def __post_init__(self):
        for name in ("invert", "mirror", "spatial_scramble", "phase_scramble"):
            if not isinstance(getattr(self, name), bool):
                raise SpecError(f"{name} must be true or false; got {getattr(self, name)!r}")
        check_int("lifetime_dots", self.lifetime_dots, minimum=0)
        check_int("lifetime_frames", self.lifetime_frames, minimum=1)
        check_int("noise_dots", self.noise_dots, minimum=0)
        check_positive("noise_area", self.noise_area)
        check_positive("speed", self.speed)
        check_int("loops", self.loops, minimum=1)
        check_int("loop_blend", self.loop_blend, minimum=0)

    @property
    def breaks_figure(self) -> bool:
        """True when the dots are no longer the 17 markers in place (no stick figure)."""
        return self.spatial_scramble or self.phase_scramble or self.lifetime_dots > 0


@dataclass
class Stimulus:
    """A rendered stimulus: frames, the dots drawn, and the record for the manifest.

    Attributes
    ----------
    frames : ndarray of uint8, shape (n_frames, height, width, 3), or None
        None when built with ``render=False``.
    points : ndarray, shape (n_frames, n_dots, 2)
        Dot positions, pixels (x right, y down).
    visible : ndarray of bool, shape (n_frames, n_dots)
    fps : float
        Frames per second.
    record : dict
        Every parameter and random choice, for the manifest.
    """

    frames: np.ndarray            # (n_frames, height, width, 3) uint8
    points: np.ndarray            # (n_frames, n_dots, 2) pixels
    visible: np.ndarray           # (n_frames, n_dots) bool
    fps: float
    record: dict = field(default_factory=dict)


@fill_doc
def figure_points(clip, camera: Camera, *, treadmill: bool = True, jmap=None):
    """The 17 markers of a clip on screen (skeleton units), before any manipulation.

    Parameters
    ----------
    clip : MotionClip
        The motion to show; its skeleton's semantic joints place the markers.
    camera : Camera
        Where the viewer stands relative to the figure (azimuth, elevation, distance,
        projection).
    treadmill : bool
        Remove the global displacement first (the figure walks in place).
    %(jmap)s

    Returns
    -------
    ndarray, shape (n_frames, 17, 2)
        In the order of :data:`motion_core.families.MARKERS`; x to the viewer's right, y up.

    Raises
    ------
    SkeletonError
        If the family cannot be found or lacks a marker's joint.
    ParameterError
        If the hips cannot tell the facing, or (with ``treadmill``) no position channel
        moves.
    """
    if treadmill:
        clip = remove_global_displacement(clip)
    jmap = jmap or joint_map(clip.skeleton, family=clip.metadata.get("family"))
    markers = marker_positions(clip.positions(), jmap)
    frame = body_frame(markers, MARKERS.index("left_hip"), MARKERS.index("right_hip"), clip.up_axis)
    return project(markers, camera, frame)


@fill_doc
def build_stimulus(clip, *, camera: Camera = Camera(), style: DisplayStyle = DisplayStyle(),
                   manipulations: Manipulations = Manipulations(), seed: int = 0, treadmill: bool = True,
                   scale: float | None = None, render: bool = True) -> Stimulus:
    """Project, manipulate, fit and draw one clip.

    The order is fixed and recorded: inversion and mirror, speed, phase scrambling,
    spatial scrambling, limited lifetime, noise dots, looping. ``scale`` (pixels per
    skeleton unit) overrides the fit to ``style.figure_height`` so several clips can
    share one size.

    Parameters
    ----------
    clip : MotionClip
        The motion to show; its skeleton's semantic joints place the markers.
    camera : Camera
        Where the viewer stands relative to the figure (azimuth, elevation, distance,
        projection).
    style : DisplayStyle
        How the figure is drawn: frame size, dot size and colours, sticks, figure height.
    manipulations : Manipulations
        What is done to the display (scrambling, limited lifetime, noise dots, speed,
        inversion); none by default.
    %(seed)s
    treadmill : bool
        Remove the global displacement first.
    scale : float, optional
        Pixels per skeleton unit.
    render : bool
        Draw the frames; False computes points and record only (``frames`` is None).

    Returns
    -------
    Stimulus
        ``record`` holds the source, seed, camera, style, manipulations, their order, the
        scale, frames, fps, duration (s), number of dots and the random choices made.

    Raises
    ------
    SpecError
        If a manipulation that breaks up the figure (scrambling, limited lifetime) is asked
        with a mode that draws lines.
    SkeletonError, ParameterError
        As :func:`figure_points`, or if the figure has no height on screen.
    """
    if manipulations.breaks_figure and style.mode != "points":
        raise SpecError(f"mode {style.mode!r} draws the stick figure, which scrambling and limited "
                        f"lifetime break up; use mode 'points'")
    rng = np.random.default_rng(seed)
    xy = figure_points(clip, camera, treadmill=treadmill)
    facts = {}
    if manipulations.invert:
        xy = mp.invert(xy)
    if manipulations.mirror:
        xy = mp.mirror(xy)
    if manipulations.speed != 1.0:
        xy = mp.change_speed(xy, manipulations.speed)
    if manipulations.phase_scramble:
        xy, shifts = mp.phase_scramble(xy, rng)
        facts["phase_shifts_frames"] = shifts.tolist()
    if manipulations.spatial_scramble:
        xy, offsets = mp.spatial_scramble(xy, rng)
        facts["scramble_offsets"] = np.round(offsets, 6).tolist()
    figure = xy
    if manipulations.lifetime_dots:
        xy, placements = mp.limited_lifetime(figure, EDGE_INDEX, rng, n_dots=manipulations.lifetime_dots,
                                             lifetime=manipulations.lifetime_frames)
        facts["lifetime_replacements"] = int(np.sum(np.any(np.diff(placements, axis=0) != 0, axis=2)))
    if manipulations.noise_dots:
        noise, source = mp.noise_dots(figure, rng, n_dots=manipulations.noise_dots, area=manipulations.noise_area)
        xy = np.concatenate([xy, noise], axis=1)
        facts["noise_sources"] = source.tolist()
    closure = None
    if manipulations.loops > 1 or manipulations.loop_blend:
        xy, closure = mp.loop(xy, manipulations.loops, blend=manipulations.loop_blend)
    # the figure alone sets the size: noise dots must not shrink it
    fit = fit_to_canvas(figure, style.width, style.height, figure_height=style.figure_height, scale=scale)
    px = fit.to_pixels(xy)
    if closure is not None:
        facts["closure_error_px"] = float(closure * fit.scale)
    visible = np.ones(px.shape[:2], dtype=bool)
    edges = EDGE_INDEX if style.mode in ("stick", "both") else np.zeros((0, 2), dtype=int)
    highlight = MARKERS.index(style.highlight) if style.highlight and not manipulations.breaks_figure else -1
    frames = None
    if render:
        frames = rasterise(px, visible, edges, style, dots=style.mode in ("points", "both"), highlight=highlight)
    record = {"source": clip.name, "seed": int(seed), "treadmill": bool(treadmill), "camera": asdict(camera),
              "style": asdict(style), "manipulations": asdict(manipulations),
              "order": ["invert", "mirror", "speed", "phase_scramble", "spatial_scramble", "lifetime",
                        "noise", "loop"],
              "scale_px_per_unit": fit.scale, "frames": int(px.shape[0]), "fps": float(clip.fps),
              "duration_s": float(px.shape[0] / clip.fps), "dots": int(px.shape[1]), **facts}
    return Stimulus(frames=frames, points=px, visible=visible, fps=float(clip.fps), record=record)
