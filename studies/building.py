"""What every study builder shares: where a class's motion comes from, which of its cycles
are used, the guard that keeps a used build from changing, the stimulus renderer and the
session ``study.yaml`` that the runner reads.

The additivity, style and recognition builders and the demo all go through here, so a
class source (``clips``, ``folder`` + ``pattern`` or ``walker``) means the same thing in
every study definition.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from motion_core.errors import AffectlabError

WALKER_KEYS = ("style", "actors", "trials", "cycles", "fps")

__all__ = ["BuildError", "ClassSource", "StimulusRenderer", "class_cycles", "class_walks", "parse_class_source", "prepare_build_folder",
           "session_display", "write_session_study"]


class BuildError(AffectlabError, RuntimeError):
    """Stimuli cannot be built from the given walks; the message says which class."""


@dataclass(frozen=True)
class ClassSource:
    """One class's motion: files, or the SYNTHETIC procedural walker (``walker`` holds its
    options: style, actors, trials, cycles, fps)."""

    name: str
    files: tuple
    walker: dict | None = None

    @property
    def synthetic(self) -> bool:
        return self.walker is not None


def parse_class_source(where, cname, spec, base, fail) -> ClassSource:
    """One class's motion: ``clips`` (files), ``folder`` (+ ``pattern``) or ``walker``;
    ``fail(where, message)`` raises the caller's error type."""
    if not str(cname).isalnum():
        fail(where, "class names must be letters and digits only")
    if not isinstance(spec, dict) or sum(k in spec for k in ("clips", "folder", "walker")) != 1:
        fail(where, "give exactly one of 'clips' (files), 'folder' (with 'pattern') or 'walker'")
    for key in spec:
        if key not in ("clips", "folder", "pattern", "walker"):
            fail(where, f"unknown key {key!r}; allowed: clips, folder, pattern, walker")
    from motion_core.walker import STYLES

    files, walker = (), None
    if "clips" in spec:
        files = tuple(base / str(f) for f in spec["clips"] or [])
        for k, f in enumerate(files):
            if not f.is_file():
                fail(f"{where}.clips[{k}]", f"no such file {str(f)!r}")
    elif "folder" in spec:
        folder = base / str(spec["folder"])
        if not folder.is_dir():
            fail(f"{where}.folder", f"no such folder {str(folder)!r}")
        files = tuple(sorted(folder.glob(str(spec.get("pattern", "*.bvh")))))
    else:
        walker = dict(spec["walker"] or {})
        for key in walker:
            if key not in WALKER_KEYS:
                fail(f"{where}.walker", f"unknown key {key!r}; allowed: {', '.join(WALKER_KEYS)}")
        if walker.get("style", cname) not in STYLES:
            fail(f"{where}.walker.style", f"unknown style {walker.get('style', cname)!r}; "
                                          f"allowed: {', '.join(STYLES)}")
    if walker is None and not files:
        fail(where, "no motion files found")
    return ClassSource(str(cname), files, walker)


def class_walks(source: ClassSource) -> list:
    """The walks of one class: its files read, or SYNTHETIC walker walks generated."""
    from motion_core import generate_walk, load_motion

    if source.walker is None:
        return [load_motion(f) for f in source.files]
    w = source.walker
    return [generate_walk(w.get("style", source.name), actor_index=a, trial=t, cycles=w.get("cycles", 6),
                          fps=w.get("fps", 30.0))
            for a in range(1, w.get("actors", 3) + 1) for t in range(1, w.get("trials", 2) + 1)]


def class_cycles(walks, limit: int, *, order: str = "start") -> list:
    """Accepted cycles of the walks' treadmill versions, taken round-robin over the walks
    (so every take contributes) up to ``limit``; ``order`` as in
    :func:`motion_core.cycles.walk_cycles`."""
    from motion_core.cycles import round_robin, walk_cycles

    return [c for _, c in round_robin([walk_cycles(walk, order=order) for walk in walks], limit)]


def prepare_build_folder(out, overwrite: bool, subfolders=("stimuli",)) -> Path:
    """Create a build folder, refusing one that already holds a build (``manifest.json``)
    unless ``overwrite``: sessions recorded against its stimuli must not see them change."""
    out = Path(out)
    if (out / "manifest.json").exists() and not overwrite:
        raise BuildError(f"{out} already holds a built study (manifest.json); build into a new folder, "
                         f"or pass --overwrite if no session has used it")
    for sub in subfolders:
        (out / sub).mkdir(parents=True, exist_ok=True)
    return out


def session_display(display: dict) -> dict:
    """The session window's ``display`` block from a builder's ``display`` settings
    (window size, stimulus size in pixels or degrees, monitor profile)."""
    return {"size": [display.get("window_width", 1024), display.get("window_height", 768)],
            "stimulus_size": [display.get("width", 640), display.get("height", 480)],
            "monitor": display.get("monitor", {}),
            **({"stimulus_height_deg": display["stimulus_height_deg"]} if "stimulus_height_deg" in display else {})}


def write_session_study(path, study, classes, blocks, *, written_by: str) -> None:
    """Write the ``study.yaml`` the session runner reads: the builder's study label, seed,
    consent form and display, the given classes and blocks."""
    spec = {"study": study.name, "version": "1", "seed": study.seed, "consent_form": study.consent_form,
            "consent_values": study.consent_values, "classes": list(classes),
            "display": session_display(study.display), "blocks": blocks}
    Path(path).write_text(f"# written by {written_by}\n" + yaml.safe_dump(spec, sort_keys=False))


class StimulusRenderer:
    """Render clips into ``out/stimuli`` as point-light + stick-figure MP4s with the study's
    ``display`` settings, at one shared scale, recording each file (SHA-256, frames, fps,
    scale and the caller's facts) for the manifest.

    The scale (pixels per skeleton unit) is fitted once to ``scale_clip`` and shrunk by
    ``margin`` (below 1 when styled clips may reach further than the one fitted)."""

    def __init__(self, out, display: dict, scale_clip, *, margin: float = 1.0):
        from stimuli.display import DisplayStyle, figure_points
        from stimuli.projection import Camera, fit_to_canvas

        self.out = Path(out)
        (self.out / "stimuli").mkdir(parents=True, exist_ok=True)
        self.style = DisplayStyle(width=display.get("width", 640), height=display.get("height", 480),
                                  mode=display.get("mode", "both"), dot_radius=display.get("dot_radius", 4),
                                  line_width=display.get("line_width", 2))
        self.camera = Camera(azimuth=display.get("azimuth", 15), elevation=display.get("elevation", 15))
        self.scale = margin * fit_to_canvas(figure_points(scale_clip, self.camera), self.style.width,
                                            self.style.height, figure_height=self.style.figure_height).scale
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
                             "scale_px_per_unit": self.scale,
                             **facts})
        return stim
