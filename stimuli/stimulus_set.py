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
id, source, every parameter, frames, fps, duration, file names and SHA-256). Rendering is
deterministic: the same spec gives byte-identical PNG frames.
"""
from __future__ import annotations

import csv
import json
import os
from pathlib import Path

from motion_core._checks import check_int
from motion_core.errors import AffectlabError

from ._config import SpecError, from_mapping
from .display import DisplayStyle, Manipulations, build_stimulus, figure_points
from .output import contact_sheet, sha256, trajectory_plot, write_gif, write_mp4, write_pngs
from .projection import Camera, fit_to_canvas

OUTPUTS = ("mp4", "gif", "png", "contact_sheet", "trajectories")
TOP_KEYS = ("name", "seed", "scale", "outputs", "defaults", "stimuli")
STIMULUS_KEYS = ("id", "clip", "walker", "seed", "cycle", "treadmill", "camera", "style", "manipulations")
WALKER_KEYS = ("style", "actor", "trial", "cycles", "fps")


def load_spec(path) -> dict:
    """Read and validate a set's YAML; every error names the key."""
    from motion_core._yaml import read_yaml

    path = Path(path)
    data = read_yaml(path, "stimulus spec")
    return validate_spec(data, base=path.parent, source=path)


def _check_keys(where, data, allowed):
    if not isinstance(data, dict):
        raise SpecError(f"{where}: expected a mapping; got {type(data).__name__}")
    for key in data:
        if key not in allowed:
            raise SpecError(f"{where}: unknown key {key!r}; allowed: {', '.join(allowed)}")


def validate_spec(data, *, base=".", source="<spec>") -> dict:
    """Check a spec mapping and resolve it into concrete settings per stimulus."""
    base = Path(base)
    _check_keys("spec", data, TOP_KEYS)
    if not data.get("stimuli"):
        raise SpecError("spec: 'stimuli' must list at least one stimulus")
    seed = data.get("seed", 0)
    check_int("seed", seed, minimum=0)
    scale = data.get("scale", "shared")
    if scale not in ("shared", "per_clip"):
        raise SpecError(f"scale: must be one of 'shared', 'per_clip'; got {scale!r}")
    outputs = data.get("outputs", ["mp4", "contact_sheet"])
    if not isinstance(outputs, list):
        raise SpecError(f"outputs: expected a list of {', '.join(OUTPUTS)}; got {outputs!r}")
    for o in outputs:
        if o not in OUTPUTS:
            raise SpecError(f"outputs: unknown output {o!r}; allowed: {', '.join(OUTPUTS)}")
    defaults = data.get("defaults") or {}
    _check_keys("defaults", defaults, STIMULUS_KEYS[3:])
    resolved, seen = [], set()
    for k, item in enumerate(data["stimuli"]):
        where = f"stimuli[{k}]"
        _check_keys(where, item, STIMULUS_KEYS)
        sid = item.get("id")
        if not isinstance(sid, str) or not sid or any(c in sid for c in "/\\: "):
            raise SpecError(f"{where}.id: must be a name without spaces, slashes or colons; got {sid!r}")
        if sid in seen:
            raise SpecError(f"{where}.id: duplicate id {sid!r}")
        seen.add(sid)
        if ("clip" in item) == ("walker" in item):
            raise SpecError(f"{where}: give exactly one of 'clip' (a motion file) or 'walker' (synthetic)")
        if "clip" in item:
            clip_path = base / str(item["clip"])
            if not clip_path.is_file():
                raise SpecError(f"{where}.clip: no such file {str(clip_path)!r}")
            src = {"clip": str(clip_path)}
        else:
            _check_keys(f"{where}.walker", item["walker"], WALKER_KEYS)
            src = {"walker": dict(item["walker"])}
        merged = {key: item.get(key, defaults.get(key)) for key in STIMULUS_KEYS[3:]}
        for key in ("camera", "style", "manipulations"):
            merged[key] = {**(defaults.get(key) or {}), **(item.get(key) or {})}
        cycle = merged["cycle"] if merged["cycle"] is not None else "auto"
        if not (cycle in ("auto", "whole") or (isinstance(cycle, list) and len(cycle) == 2
                                              and all(isinstance(v, int) for v in cycle))):
            raise SpecError(f"{where}.cycle: must be 'auto', 'whole' or [start, stop]; got {cycle!r}")
        stim_seed = merged["seed"] if merged["seed"] is not None else seed + k
        check_int(f"{where}.seed", stim_seed, minimum=0)
        resolved.append({
            "id": sid, **src, "seed": int(stim_seed), "cycle": cycle,
            "treadmill": True if merged["treadmill"] is None else bool(merged["treadmill"]),
            "camera": from_mapping(Camera, merged["camera"], f"{where}.camera"),
            "style": from_mapping(DisplayStyle, merged["style"], f"{where}.style"),
            "manipulations": from_mapping(Manipulations, merged["manipulations"], f"{where}.manipulations"),
        })
    return {"name": str(data.get("name", Path(str(source)).stem)), "seed": seed, "scale": scale,
            "outputs": outputs, "stimuli": resolved, "source": str(source)}


def _load_clip(entry):
    from motion_core import extract_cycle, generate_walk, load_motion, segment_cycles

    if "clip" in entry:
        clip = load_motion(entry["clip"])
    else:
        w = entry["walker"]
        try:
            clip = generate_walk(w.get("style", "neutral"), actor_index=w.get("actor", 1), trial=w.get("trial", 1),
                                 cycles=w.get("cycles", 3), fps=w.get("fps", 60.0))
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
    """Render every stimulus of a validated spec into ``folder``; return the manifest."""
    from tqdm import tqdm

    import motion_core

    folder = Path(folder)
    if (folder / "manifest.json").exists() and not overwrite:
        raise SpecError(f"{folder} already holds a stimulus set (manifest.json); choose another folder "
                        f"or pass --overwrite")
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
        if "mp4" in spec["outputs"]:
            files.append(write_mp4(stim.frames, folder / f"{sid}.mp4", stim.fps))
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
                  "synthetic": _is_synthetic(entry, clip), "cycle": entry["cycle"], **stim.record,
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
    tmp = folder / "manifest.json.tmp"
    tmp.write_text(json.dumps(manifest, indent=2, default=str) + "\n", encoding="utf-8")
    os.replace(tmp, folder / "manifest.json")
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
