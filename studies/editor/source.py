"""The neutral walk an editor session works on, and what the page is sent about it.

The source is a neutral BVH (best an average cycle, as in Etemad 2014, 7.5.2) or a built
synthesis study folder, whose ``motion/neutral.bvh`` and display (size, camera, scale)
are then used, so that the editor's visibility figures are those of the study's stimuli.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from motion_core import read_bvh
from motion_core.cycles import body_height
from motion_core.errors import no_such
from motion_core.families import joint_map
from motion_core.style import synthesise
from motion_core.style.themes import PLANES, anatomical_channels, body_axes
from stimuli.projection import Camera
from stimuli.visibility import cm_per_unit, displacement_visibility

from .sessions import EditorError

DEFAULT_DISPLAY = {"width": 640, "height": 480}   # the style studies' default stimulus size
PLANE_LABELS = {"flex": "flexion (forward-back)", "abd": "abduction (sideways)", "twist": "twist (turn about the bone)"}


@dataclass
class EditorSource:
    """The neutral clip, its file, and the display it is judged at."""

    neutral: object           # MotionClip
    file: Path
    display: dict             # width, height (px), azimuth, elevation (deg), scale_px_per_unit
    study: str | None = None

    @property
    def camera(self) -> Camera:
        return Camera(azimuth=self.display["azimuth"], elevation=self.display["elevation"])

    def visibility(self, fset) -> dict:
        """Displacement of the markers when ``fset`` is added at w = 1 (cm, % height, px).

        Parameters
        ----------
        fset : motion_core.style.rbf.FeatureSet
            The features added to the neutral (weight 1).
        """
        styled = synthesise(self.neutral, fset)
        return displacement_visibility(self.neutral, styled, camera=self.camera,
                                       scale=self.display["scale_px_per_unit"]).to_dict()


def load_source(path) -> EditorSource:
    """A neutral ``.bvh`` or a built synthesis study folder; errors name the file.

    Parameters
    ----------
    path : str or Path
        A neutral ``.bvh`` file, or a built synthesis study's folder.

    Raises
    ------
    EditorError
        If it is neither, or does not exist.
    """
    path = Path(path)
    if path.is_dir():
        return _study_source(path)
    if path.suffix.lower() != ".bvh":
        raise EditorError(f"{path}: give a neutral .bvh file or a built synthesis study folder "
                          f"(convert other formats with 'affectlab convert')")
    if not path.is_file():
        raise EditorError(no_such("file", path))
    from studies.building import STYLED_MARGIN, BuildDisplay, display_setup

    neutral = read_bvh(path)
    _, camera, scale = display_setup(BuildDisplay(**DEFAULT_DISPLAY), neutral, margin=STYLED_MARGIN)
    return EditorSource(neutral, path, {**DEFAULT_DISPLAY, "azimuth": camera.azimuth, "elevation": camera.elevation,
                                        "scale_px_per_unit": scale})


def _study_source(folder: Path) -> EditorSource:
    report_file, bvh = folder / "build_report.json", folder / "motion" / "neutral.bvh"
    if not report_file.is_file() or not bvh.is_file():
        raise EditorError(f"{folder}: not a built synthesis study (needs build_report.json and motion/neutral.bvh; "
                          f"build one with 'affectlab style build')")
    report = json.loads(report_file.read_text(encoding="utf-8"))
    if report.get("design") != "synthesis" or "display" not in report:
        raise EditorError(f"{report_file}: design {report.get('design')!r} has no neutral average to edit, or the "
                          f"study was built before the report recorded its display; rebuild a synthesis study")
    return EditorSource(read_bvh(bvh), bvh, dict(report["display"]), study=report.get("study"))


def clip_payload(source: EditorSource) -> dict:
    """Everything the page needs to draw and edit the neutral: skeleton, channel values
    (full precision: the page's forward kinematics must match the library's), and per
    joint the anatomical axes (the mapping the default theme sets use).

    Parameters
    ----------
    source : EditorSource
        The neutral clip edited.
    """
    clip = source.neutral
    sk = clip.skeleton
    jm = joint_map(sk, family=clip.metadata.get("family"))
    semantic = {j: s for s, j in jm.joints.items()}
    axes = anatomical_channels(clip)
    joints = []
    for j, name in enumerate(sk.names):
        planes = axes.get(name, {})
        joints.append({"name": name, "parent": sk.parents[j], "offset": sk.offsets[j].tolist(),
                       "order": sk.rotation_orders[j], "rotation_columns": sk.rotation_columns(j),
                       "position_columns": sk.position_columns(j),
                       "axes": None if sk.axes is None else sk.axes[j].tolist(),
                       "end_site": None if sk.end_sites[j] is None else sk.end_sites[j].tolist(),
                       "semantic": semantic.get(j, ""),
                       "planes": [{"plane": p, "label": PLANE_LABELS[p], "dof": planes[p],
                                   "shared_with": [q for q in PLANES if q != p and planes[q] == planes[p]]}
                                  for p in PLANES if planes.get(p)]})
    return {"name": clip.name, "fps": clip.fps, "n_frames": clip.n_frames, "dof_names": clip.dof_names,
            "values": clip.values.tolist(), "up_axis": clip.up_axis, "joints": joints,
            "height": body_height(clip.positions(), clip.up_axis), "cm_per_unit": cm_per_unit(clip),
            "facing": body_axes(clip, jm).forward.tolist(),
            "display": source.display, "study": source.study}
