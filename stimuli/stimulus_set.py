"""Stimulus sets: many clips rendered with shared settings, and their manifests.

A set is described in YAML::

    name: example
    seed: 7                      # stimulus k gets seed + k unless it gives its own
    scale: shared                # shared: one size for all (the largest fits); per_clip
    outputs: [mp4, png, contact_sheet]     # also: gif, trajectories
    defaults:                    # applied to every stimulus, each may override
      cycle: auto                # auto (first accepted gait cycle), whole, or [start, stop]
      treadmill: true
      camera: {azimuth: 15, elevation: 15}
      style: {width: 800, height: 600, mode: both}
      manipulations: {loops: 2}
    stimuli:
      - id: neutral
        clip: walks/neutral.bvh  # relative to this file; or
      - id: sad_inverted
        walker: {style: sad, actor: 2, cycles: 3}   # the built-in SYNTHETIC walker
        manipulations: {invert: true}

:func:`render_set` writes the files and ``manifest.json`` / ``manifest.csv`` (stimulus
id, source, every parameter, frames, fps, duration, file names and SHA-256); beside every
MP4 its points file (``<id>.points.json``, :mod:`stimuli.points_file`), listed with it. Rendering is
deterministic: the same spec gives byte-identical PNG frames.
"""
from __future__ import annotations

import csv
import json
from pathlib import Path

from typing import Annotated, Literal, Union

from pydantic import Field, field_validator, model_validator

from motion_core.errors import AffectlabError, ConfigError
from motion_core.infrastructure.schema import Bool, ConfigModel, RelativeFile, Str, unique_ids, validate_config
from motion_core.walker import STYLES

from ._config import SpecError
from .display import DisplayStyle, Manipulations, build_stimulus, figure_points
from .output import contact_sheet, sha256, trajectory_plot, write_gif, write_mp4, write_pngs
from .points_file import points_path, write_points
from .projection import Camera, fit_to_canvas

OUTPUTS = ("mp4", "gif", "png", "contact_sheet", "trajectories")
_SETTINGS = ("seed", "cycle", "treadmill", "camera", "style", "manipulations")


class WalkerClip(ConfigModel):
    """A SYNTHETIC walk from the procedural walker."""

    style: Literal[STYLES] = "neutral"
    actor: Annotated[int, Field(strict=True, ge=1, le=50)] = 1
    trial: Annotated[int, Field(strict=True, ge=1, le=100)] = 1
    cycles: Annotated[int, Field(strict=True, ge=1, le=60)] = 3
    fps: Annotated[float, Field(strict=True, gt=1, le=1000)] = 60.0


Cycle = Union[Literal["auto", "whole"], tuple[Annotated[int, Field(strict=True, ge=0)],
                                               Annotated[int, Field(strict=True, ge=1)]]]


class StimulusSettings(ConfigModel):
    """Settings a stimulus takes from ``defaults`` unless it gives its own."""

    seed: Annotated[int, Field(strict=True, ge=0)] | None = None
    cycle: Cycle | None = None
    treadmill: Bool | None = None
    camera: dict | None = None
    style: dict | None = None
    manipulations: dict | None = None


class StimulusEntry(StimulusSettings):
    """One stimulus: its id and exactly one of ``clip`` (a motion file) or ``walker``."""

    id: Annotated[str, Field(strict=True, min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.+-]+$")]
    clip: RelativeFile | None = None
    walker: WalkerClip | None = None

    @model_validator(mode="after")
    def _one_source(self):
        if (self.clip is None) == (self.walker is None):
            raise ValueError("give exactly one of 'clip' (a motion file) or 'walker' (synthetic)")
        return self


class StimulusSetSpec(ConfigModel):
    """A stimulus set (see the module docstring)."""

    name: Str | None = None
    seed: Annotated[int, Field(strict=True, ge=0)] = 0
    scale: Literal["shared", "per_clip"] = "shared"
    outputs: list[Literal[OUTPUTS]] = ["mp4", "contact_sheet"]
    defaults: StimulusSettings = StimulusSettings()
    stimuli: Annotated[list[StimulusEntry], Field(min_length=1)]

    @field_validator("stimuli")
    @classmethod
    def _unique(cls, stimuli):
        return unique_ids(stimuli)


def load_spec(path) -> dict:
    """Read and validate a set's YAML; every error names the file, line and key.

    Parameters
    ----------
    path : str or Path
        The set's YAML; clip paths in it are read relative to its folder.

    Returns
    -------
    dict
        As :func:`validate_spec`.

    Raises
    ------
    ConfigError
        If the file cannot be read, is not valid YAML, or breaks the format (unknown keys,
        a missing clip file, duplicate ids, settings the renderer refuses, ...).
    """
    from motion_core.infrastructure.yaml_loading import read_yaml_with_lines

    path = Path(path)
    data, lines = read_yaml_with_lines(path, "stimulus spec")
    return validate_spec(data, base=path.parent, source=path, lines=lines)


def validate_spec(data, *, base=".", source="<spec>", lines=None) -> dict:
    """Check a spec mapping and resolve it into concrete settings per stimulus.

    Parameters
    ----------
    data : dict
        The parsed YAML (the format in the module docstring).
    base : str or Path
        Folder that relative clip paths are read from.
    source : str or Path
        Where the data come from, for messages; its stem names an unnamed set.
    lines : dict, optional
        Key path -> line of the YAML, for messages.

    Returns
    -------
    dict
        ``name``, ``seed``, ``scale``, ``outputs``, ``source`` and ``stimuli``: per
        stimulus its ``id``, ``clip`` (resolved path) or ``walker`` (settings), ``seed``
        (its own, the defaults', else the set's seed plus its index), ``cycle``,
        ``treadmill`` and a :class:`Camera`, :class:`DisplayStyle` and
        :class:`Manipulations` merged from the defaults and its own settings.

    Raises
    ------
    ConfigError
        If the data break the format; a stimulus's merged settings are reported at that
        stimulus.
    """
    spec = validate_config(StimulusSetSpec, data, source=source, base=base, lines=lines)
    resolved = [_resolve(k, item, spec, source, lines) for k, item in enumerate(spec.stimuli)]
    return {"name": spec.name or Path(str(source)).stem, "seed": spec.seed, "scale": spec.scale,
            "outputs": list(spec.outputs), "stimuli": resolved, "source": str(source)}


class _Settings(ConfigModel):
    """The merged settings of one stimulus, with the renderer's own types."""

    camera: Camera
    style: DisplayStyle
    manipulations: Manipulations


def _resolve(k, item, spec, source, lines):
    """One stimulus's settings: its own, else the defaults', else the renderer's."""
    d = spec.defaults
    merged = {key: {**(getattr(d, key) or {}), **(getattr(item, key) or {})}
              for key in ("camera", "style", "manipulations")}
    try:
        settings = validate_config(_Settings, merged, source=source)
    except ConfigError as exc:  # the merged settings belong to this stimulus (with the defaults)
        reason = exc.reason.split(":", 1)
        line = (lines or {}).get(("stimuli", k, reason[0].split(".")[0]), (lines or {}).get(("stimuli", k)))
        raise ConfigError(f"stimuli[{k}].{exc.reason}", source, line) from None
    seed = item.seed if item.seed is not None else (d.seed if d.seed is not None else spec.seed + k)
    cycle = item.cycle if item.cycle is not None else (d.cycle or "auto")
    treadmill = item.treadmill if item.treadmill is not None else (True if d.treadmill is None else d.treadmill)
    src = {"clip": item.clip} if item.clip else {"walker": item.walker.model_dump()}
    return {"id": item.id, **src, "seed": int(seed), "cycle": list(cycle) if isinstance(cycle, tuple) else cycle,
            "treadmill": treadmill, "camera": settings.camera, "style": settings.style,
            "manipulations": settings.manipulations}


def _load_clip(entry):
    from motion_core import extract_cycle, generate_walk, load_motion, segment_cycles

    if "clip" in entry:
        clip = load_motion(entry["clip"])
    else:
        w = entry["walker"]
        try:
            clip = generate_walk(w["style"], actor_index=w["actor"], trial=w["trial"], cycles=w["cycles"],
                                 fps=w["fps"])
        except AffectlabError as exc:
            raise SpecError(f"stimuli[{entry['id']}].walker: {exc}") from None
    cycle = entry["cycle"]
    if cycle == "auto":
        found = segment_cycles(clip, accepted_only=True)
        if not found:
            raise SpecError(f"stimulus {entry['id']!r}: no accepted gait cycle in {clip.name!r}; "
                            f"give cycle: whole or [start, stop]")
        clip = extract_cycle(clip, found[0])
    elif isinstance(cycle, list):
        clip = clip.subclip(*cycle)
    return clip


def _is_synthetic(entry, clip) -> bool:
    """A walker entry, a clip whose metadata say so, or a clip file with the walker's
    JSON sidecar beside it (:func:`motion_core.walker.write_walk`, e.g. the demo's averages
    of walker cycles) is synthetic."""
    if "walker" in entry or clip.metadata.get("synthetic"):
        return True
    try:
        sidecar = json.loads(Path(entry["clip"]).with_suffix(".json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return isinstance(sidecar, dict) and sidecar.get("synthetic") is True


def render_set(spec: dict, folder, *, progress: bool = True, overwrite: bool = False) -> dict:
    """Render every stimulus of a validated spec into ``folder``; return the manifest.

    Parameters
    ----------
    spec : dict
        From :func:`load_spec` or :func:`validate_spec`.
    folder : str or Path
        New, empty or an earlier set (:mod:`motion_core.infrastructure.outputs`); created if missing.
    progress : bool
        Show a progress bar.
    overwrite : bool
        Render into a folder that already holds a set (its files of the same names are
        replaced).

    Returns
    -------
    dict
        The manifest also written as ``manifest.json`` (and, one row per stimulus, as
        ``manifest.csv``): the set, its spec, seed, scale, the software version, the
        contact sheet and per stimulus its sources, whether it is synthetic, its cycle,
        the record of :func:`~stimuli.display.build_stimulus` and its files with their
        SHA-256.

    Raises
    ------
    SpecError
        If the folder is a file, holds other files or a link out of it, or already holds
        a set (without ``overwrite``), a walker's settings
        are refused, or a clip has no accepted gait cycle for ``cycle: auto``.
    MotionFormatError
        If a clip file cannot be read.
    SegmentationError, SkeletonError, ParameterError
        If a clip cannot be segmented, has no known family, or its frames or settings do
        not fit.
    StorageError
        If the manifest cannot be written.
    """
    from tqdm import tqdm

    import motion_core

    from motion_core.infrastructure.outputs import output_state, replacing

    folder = Path(folder)
    state = output_state(folder, ours=lambda f: (f / "manifest.json").exists(), what="stimulus set",
                         marker="manifest.json", error=SpecError)
    if state == "earlier" and not overwrite:
        raise SpecError(f"{folder} already holds a stimulus set (manifest.json); choose another folder "
                        f"or pass --overwrite")
    if state == "earlier":
        replacing("stimulus set", folder)     # its files of the same names are replaced
    folder.mkdir(parents=True, exist_ok=True)
    clips = [_load_clip(e) for e in spec["stimuli"]]
    scale = None
    if spec["scale"] == "shared":  # one pixel size for all: the one at which the largest fits
        scales = []
        for entry, clip in zip(spec["stimuli"], clips):
            xy = figure_points(clip, entry["camera"], treadmill=entry["treadmill"])
            st = entry["style"]
            scales.append(fit_to_canvas(xy, st.width, st.height, figure_height=st.figure_height).scale)
        scale = min(scales)
    records, sheet_rows = [], []
    for entry, clip in tqdm(list(zip(spec["stimuli"], clips)), desc="stimuli", unit="stimulus",
                            disable=not progress):
        stim = build_stimulus(clip, camera=entry["camera"], style=entry["style"],
                              manipulations=entry["manipulations"], seed=entry["seed"],
                              treadmill=entry["treadmill"], scale=scale)
        files = []
        sid = entry["id"]
        synthetic = _is_synthetic(entry, clip)
        if "mp4" in spec["outputs"]:
            mp4 = write_mp4(stim.frames, folder / f"{sid}.mp4", stim.fps)
            # the same points beside it, for a page that draws the stimulus on a canvas
            files += [mp4, write_points(stim, points_path(mp4), sid=sid, sha256_mp4=sha256(mp4), synthetic=synthetic)]
        if "gif" in spec["outputs"]:
            files.append(write_gif(stim.frames, folder / f"{sid}.gif", stim.fps))
        if "png" in spec["outputs"]:
            files += write_pngs(stim.frames, folder / sid)
        if "trajectories" in spec["outputs"] and not entry["manipulations"].breaks_figure:
            # only meaningful while the dots are the 17 markers in place
            from motion_core.families import MARKERS

            files.append(trajectory_plot(stim.points[:, :17], MARKERS, folder / f"{sid}_trajectories.png",
                                         title=sid))
        # key frames of one cycle, not of all the loops
        sheet_rows.append(stim.frames[: stim.frames.shape[0] // entry["manipulations"].loops])
        record = {"id": sid, "sources": [entry.get("clip") or {"walker": entry["walker"]}],
                  "synthetic": synthetic, "cycle": entry["cycle"], **stim.record,
                  "files": [{"name": str(p.relative_to(folder)), "sha256": sha256(p)} for p in files]}
        records.append(record)
    if "contact_sheet" in spec["outputs"]:
        sheet = contact_sheet(sheet_rows, folder / "contact_sheet.png", titles=[e["id"] for e in spec["stimuli"]])
        sheet_file = {"name": sheet.name, "sha256": sha256(sheet)}
    else:
        sheet_file = None
    manifest = {"set": spec["name"], "spec": spec["source"], "seed": spec["seed"], "scale": spec["scale"],
                "software": {"affectlab": motion_core.__version__}, "contact_sheet": sheet_file,
                "stimuli": records}
    _write_manifests(folder, manifest)
    return manifest


def _write_manifests(folder, manifest):
    from motion_core.infrastructure.storage import replace_file

    replace_file(folder / "manifest.json", json.dumps(manifest, indent=2, default=str) + "\n", mode=0o644)
    columns = ["id", "source", "synthetic", "seed", "frames", "fps", "duration_s", "dots", "scale_px_per_unit",
               "camera", "style", "manipulations", "files", "sha256"]
    with open(folder / "manifest.csv", "w", newline="", encoding="utf-8") as fh:
        out = csv.writer(fh)
        out.writerow(columns)
        for r in manifest["stimuli"]:
            out.writerow([r["id"], json.dumps(r["sources"][0]), int(r["synthetic"]), r["seed"], r["frames"],
                          r["fps"], f"{r['duration_s']:.4f}", r["dots"], f"{r['scale_px_per_unit']:.6f}",
                          json.dumps(r["camera"]), json.dumps(r["style"]), json.dumps(r["manipulations"]),
                          ";".join(f["name"] for f in r["files"]), ";".join(f["sha256"] for f in r["files"])])
