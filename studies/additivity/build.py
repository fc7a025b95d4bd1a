"""Building the additivity study's stimuli (Etemad 2014, 5.2.2-5.2.3; METHODS section 3).

Per class: gait cycles of every walk, turned to one heading, CoTW-aligned to the
reference the similarity index picks (Eq. 4.9), averaged on unwrapped angles (each cycle's angles first moved by whole
turns to the reference's turn, so a cycle unwrapped one turn higher cannot spoil the
mean). Each affective average is speed-matched to the neutral one by UTW; each
combination of regions takes those regions' DOFs from the affective average and the rest
from the neutral one. All stimuli are rendered at one shared scale.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml

from motion_core import (extract_cycle, generate_walk, joint_map, load_motion, remove_global_displacement,
                         segment_cycles, trim_idle, write_bvh)
from motion_core.cycles import closure_error
from motion_core.errors import AffectlabError
from motion_core.heading import face, heading
from motion_core.preparation import unwrap_angles
from motion_core.warping import align_all, select_reference, utw, weight_preset

from .config import AdditivityStudy


class BuildError(AffectlabError, RuntimeError):
    """The stimuli cannot be built from the given walks; the message says which class."""


def class_walks(source, seed: int):
    """The walks of one class: its files, or SYNTHETIC walker walks."""
    if source.walker is None:
        return [load_motion(f) for f in source.files]
    w = source.walker
    return [generate_walk(w.get("style", source.name), actor_index=a, trial=t, cycles=w.get("cycles", 6),
                          fps=w.get("fps", 30.0))
            for a in range(1, w.get("actors", 3) + 1) for t in range(1, w.get("trials", 2) + 1)]


def class_cycles(walks, limit: int, *, order: str = "start") -> list:
    """Accepted cycles of treadmill walks, taken round-robin over the walks up to ``limit``.

    ``order="middle"`` takes each walk's cycles from its middle outwards: the first and
    last cycles of a take are often the start-up and the slowing at the end of the
    walkway, poor stand-ins for a steady walk when only a few are used."""
    per_walk = []
    for walk in walks:
        walking = remove_global_displacement(trim_idle(walk))
        found = [extract_cycle(walking, c) for c in segment_cycles(walking, accepted_only=True)]
        if order == "middle":
            mid = (len(found) - 1) / 2
            found = [found[k] for k in sorted(range(len(found)), key=lambda k: (abs(k - mid), k))]
        per_walk.append(found)
    out = []
    while len(out) < limit and any(per_walk):
        for cycles in per_walk:
            if cycles and len(out) < limit:
                out.append(cycles.pop(0))
    return out


def same_turn(arrays, reference, rotation_mask):
    """Move each array's rotation DOFs by whole turns (360 degrees) so their mean is the
    nearest to the reference's: averaging unwrapped angles then means what it should."""
    out = []
    for a in arrays:
        a = a.copy()
        turns = np.round((reference[:, rotation_mask].mean(axis=0) - a[:, rotation_mask].mean(axis=0)) / 360.0)
        a[:, rotation_mask] += 360.0 * turns
        out.append(a)
    return out


def average_cycles(cycles):
    """CoTW-aligned average of cycles; returns (values, reference cycle, aligned set)."""
    if len(cycles) < 2:
        raise BuildError(f"need at least two cycles to average; got {len(cycles)}")
    sk = cycles[0].skeleton
    for c in cycles[1:]:
        if c.dof_names != cycles[0].dof_names:
            raise BuildError(f"cycle {c.name!r} has another skeleton than {cycles[0].name!r}")
    u = weight_preset(sk, "full")
    # takes that walk back and forth are turned to one heading first: a root angle means
    # the same lean only in the same direction
    target = heading(cycles[0])
    cycles = [face(c, target) for c in cycles]
    arrays = [unwrap_angles(c).values for c in cycles]
    choice = select_reference(arrays, u)
    arrays = same_turn(arrays, arrays[choice.index], sk.rotation_mask)
    m = arrays[choice.index].shape[0]
    lam = max(5, m // 4)
    aligned = align_all(arrays, lam, max(0, lam - 4), u, reference=choice.index)
    return aligned.mean(), cycles[choice.index], aligned


def substitute(neutral: np.ndarray, affective: np.ndarray, region_masks: dict, combination: str) -> np.ndarray:
    """The neutral average with the DOFs of ``combination``'s regions from the affective one."""
    values = neutral.copy()
    for r in combination:
        values[:, region_masks[r]] = affective[:, region_masks[r]]
    return values


def build_study(study: AdditivityStudy, out, *, progress: bool = True, overwrite: bool = False) -> dict:
    """Build averages, substituted stimuli, videos, the manifest, a report and the study
    YAML for the session runner, in ``out``. Returns the build report.

    A folder that already holds a build is refused unless ``overwrite``: sessions recorded
    against its stimuli must not see them change underneath."""
    from tqdm import tqdm

    from stimuli.output import contact_sheet

    from ..rendering import StimulusRenderer

    out = Path(out)
    if (out / "manifest.json").exists() and not overwrite:
        raise BuildError(f"{out} already holds a built study (manifest.json); build into a new folder, "
                         f"or pass --overwrite if no session has used it")
    (out / "averages").mkdir(parents=True, exist_ok=True)
    (out / "stimuli").mkdir(parents=True, exist_ok=True)
    report = {"study": study.name, "classes": {}, "synthetic": any(c.walker for c in study.classes)}
    averages, refs = {}, {}
    bar = tqdm(total=len(study.classes) * 2 + 1, desc="additivity build", unit="step", disable=not progress)
    for source in study.classes:
        cycles = class_cycles(class_walks(source, study.seed), study.cycles_per_class)
        bar.update()
        if len(cycles) < 2:
            raise BuildError(f"class {source.name!r}: found {len(cycles)} accepted cycle(s); need at least 2")
        values, ref, aligned = average_cycles(cycles)
        clip = ref.with_values(values, name=f"average_{source.name}",
                               metadata={**ref.metadata, "averaged_cycles": len(cycles)})
        averages[source.name], refs[source.name] = clip, ref
        write_bvh(clip, out / "averages" / f"{source.name}.bvh")
        # the loop's seam: last frame to first, beside the ordinary step between frames
        err, rel = closure_error(clip, 0, len(values) - 1)
        steps = [100 * closure_error(clip, k, k + 1)[1] for k in range(0, len(values) - 1, max(1, len(values) // 8))]
        report["classes"][source.name] = {
            "cycles": len(cycles), "reference": ref.name, "frames": int(len(values)),
            "duration_s": float(len(values) / clip.fps), "closure_error": float(err),
            "closure_percent_height": float(100 * rel), "median_frame_step_percent": float(np.median(steps)),
            "sources": sorted({c.name.split("_cycle")[0] for c in cycles})}
        bar.update()
    neutral = averages[study.neutral]
    jmap = joint_map(neutral.skeleton, family=neutral.metadata.get("family"))
    masks = {r: jmap.region_dofs(r) for r in study.regions}
    n_frames = neutral.n_frames
    renderer = StimulusRenderer(out, study.display, neutral, synthetic=report["synthetic"])
    sheet_rows, sheet_titles = [], []
    stimuli = renderer.stimuli

    def render(sid, cls, condition, values, rated_class):
        return renderer(neutral.with_values(values, name=sid), sid, cls, condition, rated_class=rated_class,
                        regions="+".join(condition) if condition not in ("neutral", "full") else condition)

    sheet_rows.append(render("neutral", study.neutral, "neutral", neutral.values, None).frames)
    sheet_titles.append(study.neutral)
    for cls in study.affective:
        affective = utw(averages[cls].values, n_frames)       # speed-matched to the neutral walk
        report["classes"][cls]["speed_ratio"] = float(averages[cls].n_frames / n_frames)
        full = render(f"{cls}_full", cls, "full", affective, cls)
        sheet_rows.append(full.frames)
        sheet_titles.append(cls)
        for combo in study.combinations:
            render(f"{cls}_{combo}", cls, combo, substitute(neutral.values, affective, masks, combo), cls)
    bar.update()
    bar.close()
    contact_sheet(sheet_rows, out / "contact_sheet.png", titles=sheet_titles)
    (out / "manifest.json").write_text(json.dumps({"study": study.name, "synthetic": report["synthetic"],
                                                   "stimuli": stimuli}, indent=2) + "\n")
    report["stimuli"] = len(stimuli)
    report["region_joints"] = jmap.regions()
    (out / "build_report.json").write_text(json.dumps(report, indent=2) + "\n")
    _write_report_md(out / "build_report.md", report)
    _write_session_study(out / "study.yaml", study, stimuli)
    return report


def _write_report_md(path, report):
    lines = [f"# Build report: {report['study']}" + ("  (SYNTHETIC walker)" if report["synthetic"] else ""), "",
             "| class | cycles | reference | frames | duration (s) | seam: last to first frame (% height) "
             "| ordinary frame step (% height) | speed ratio |",
             "|---|---|---|---|---|---|---|---|"]
    for cls, r in report["classes"].items():
        lines.append(f"| {cls} | {r['cycles']} | {r['reference']} | {r['frames']} | {r['duration_s']:.2f} | "
                     f"{r['closure_percent_height']:.2f} | {r['median_frame_step_percent']:.2f} | "
                     f"{r.get('speed_ratio', 1.0):.2f} |")
    lines += ["", f"{report['stimuli']} stimuli; contact sheet of the averages: `contact_sheet.png`."]
    path.write_text("\n".join(lines) + "\n")


def _write_session_study(path, study, stimuli):
    """The study YAML the session runner reads: validation on the averages, then ratings
    with the class order randomised and the stimuli randomised within each class."""
    validation = [{"id": f"validate_{s['class'] if s['condition'] == 'full' else 'neutral'}", "file": s["file"],
                   "class": s["class"], "condition": s["condition"], "regions": s["regions"]}
                  for s in stimuli if s["condition"] in ("neutral", "full")]
    ratings = []
    for cls in study.affective:
        ratings.append({"id": f"{cls}_neutral", "file": "stimuli/neutral.mp4", "class": cls, "condition": "neutral",
                        "regions": "none"})
        ratings += [{"id": s["id"], "file": s["file"], "class": cls, "condition": s["condition"],
                     "regions": s["regions"]} for s in stimuli if s["class"] == cls]
    spec = {"study": study.name, "version": "1", "seed": study.seed, "consent_form": study.consent_form,
            "consent_values": study.consent_values, "classes": [c.name for c in study.classes],
            "display": {"size": [study.display.get("window_width", 1024), study.display.get("window_height", 768)],
                        "stimulus_size": [study.display.get("width", 640), study.display.get("height", 480)],
                        "monitor": study.display.get("monitor", {}),
                        **({"stimulus_height_deg": study.display["stimulus_height_deg"]}
                           if "stimulus_height_deg" in study.display else {})},
            "blocks": [
                {"name": "validation", "type": "choice", "question": "Which emotion does this walk show?",
                 "choices": list(study.validation_choices), "order": "shuffle", "stimuli": validation},
                {"name": "ratings", "type": "rating", "question": "How {class} is this walk?",
                 "scale": dict(study.scale), "order": "shuffle_within_class", "stimuli": ratings}]}
    path.write_text("# written by 'affectlab additivity build'\n" + yaml.safe_dump(spec, sort_keys=False))
