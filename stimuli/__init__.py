"""Stimuli: turning motion into what participants see.

Projection of joint positions to the screen (:class:`Camera`: azimuth, elevation,
orthographic or perspective), point-light and stick-figure displays of the 17-point model
(:class:`DisplayStyle`, :func:`build_stimulus`), the manipulations of biological-motion
research (:class:`Manipulations`: inversion, mirroring, scrambling, limited lifetime,
noise dots, speed, loops), a numba anti-aliased raster renderer, a pyrender 3-D stick
figure, video and image output (MP4, GIF, PNG, contact sheets), stimulus sets with their
manifests (:func:`load_spec`, :func:`render_set`) and how visible a style is
(:func:`displacement_visibility`). It reads from :mod:`motion_core` and never imports
PsychoPy.
"""
from motion_core._lazy import lazy_exports

_EXPORTS = {
    "Camera": ".projection", "DisplayStyle": ".display", "Manipulations": ".display", "Stimulus": ".display",
    "build_stimulus": ".display", "figure_points": ".display", "load_spec": ".stimulus_set",
    "render_set": ".stimulus_set", "validate_spec": ".stimulus_set", "write_mp4": ".output", "write_gif": ".output",
    "write_pngs": ".output", "contact_sheet": ".output", "build_sheet": ".output", "read_video_info": ".output",
    "displacement_visibility": ".visibility", "Visibility": ".visibility",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
