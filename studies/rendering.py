"""Rendering a study's stimuli: point-light + stick-figure MP4s of clips at one shared
scale, each recorded (file, SHA-256, frames, fps, scale and the caller's facts) for the
manifest. Used by the additivity and the style study builders."""
from __future__ import annotations

from pathlib import Path


def display_setup(display: dict, scale_clip, *, margin: float = 1.0):
    """The drawing style, camera and scale (pixels per skeleton unit) of a study's
    ``display`` settings, the scale fitted to ``scale_clip`` and shrunk by ``margin``."""
    from stimuli.display import DisplayStyle, figure_points
    from stimuli.projection import Camera, fit_to_canvas

    style = DisplayStyle(width=display.get("width", 640), height=display.get("height", 480),
                         mode=display.get("mode", "both"), dot_radius=display.get("dot_radius", 4),
                         line_width=display.get("line_width", 2))
    camera = Camera(azimuth=display.get("azimuth", 15), elevation=display.get("elevation", 15))
    scale = margin * fit_to_canvas(figure_points(scale_clip, camera), style.width, style.height,
                                   figure_height=style.figure_height).scale
    return style, camera, scale


STYLED_MARGIN = 0.85
"""Scale margin for styled clips: they reach further than the neutral the scale is fitted to."""


class StimulusRenderer:
    """Render clips into ``out/stimuli`` with the study's ``display`` settings.

    The scale (pixels per skeleton unit) is fitted once to ``scale_clip`` and shrunk by
    ``margin`` (below 1 when styled clips may reach further than the one fitted)."""

    def __init__(self, out, display: dict, scale_clip, *, margin: float = 1.0):
        self.out = Path(out)
        (self.out / "stimuli").mkdir(parents=True, exist_ok=True)
        self.style, self.camera, self.scale = display_setup(display, scale_clip, margin=margin)
        self.stimuli = []

    def __call__(self, clip, sid, cls, condition, **facts):
        """Write ``stimuli/<sid>.mp4``; returns the rendered stimulus (frames etc.)."""
        from stimuli.display import Manipulations, build_stimulus
        from stimuli.output import sha256, write_mp4

        stim = build_stimulus(clip, camera=self.camera, style=self.style, manipulations=Manipulations(),
                              scale=self.scale, treadmill=False)
        path = write_mp4(stim.frames, self.out / "stimuli" / f"{sid}.mp4", clip.fps)
        self.stimuli.append({"id": sid, "class": cls, "condition": condition, "file": f"stimuli/{path.name}",
                             "sha256": sha256(path), "frames": int(stim.frames.shape[0]), "fps": float(clip.fps),
                             "scale_px_per_unit": self.scale, **facts})
        return stim
