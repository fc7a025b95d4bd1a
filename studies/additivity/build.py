"""Building the additivity study's stimuli (Etemad 2014, 5.2.2-5.2.3).

Per class: gait cycles of every walk averaged by :func:`motion_core.alignment.average_cycles`
(one heading, one turn, CoTW-aligned to the reference Eq. 4.9 picks). Each affective average is speed-matched to the neutral one by UTW; each
combination of regions takes those regions' DOFs from the affective average and the rest
from the neutral one. All stimuli are rendered at one shared scale.
"""
from __future__ import annotations


import numpy as np

from motion_core import joint_map, write_bvh
from motion_core.alignment import average_cycles
from motion_core.cycles import closure_error
from motion_core.warping import utw

from ..building import (BuildError, StimulusRenderer, class_cycles, class_walks, prepare_build_folder,
                        rebuilt_whole, report_title, write_build_report, write_manifest,
                        write_session_study)

from ..texts import choice_question
from .config import AdditivityStudy
from motion_core.infrastructure.docs import fill_doc


def substitute(neutral: np.ndarray, affective: np.ndarray, region_masks: dict, combination: str) -> np.ndarray:
    """The neutral average with the DOFs of ``combination``'s regions from the affective one.

    Parameters
    ----------
    neutral : ndarray, shape (n_frames, n_dofs)
        The neutral average's values.
    affective : ndarray, shape (n_frames, n_dofs)
        The affective average's values, on the same frames.
    region_masks : dict
        Region letter (H, T, A, L) -> boolean mask over the DOFs.
    combination : str
        The region letters taken from ``affective`` (:data:`motion_core.families.REGIONS`;
        ``"AL"``: arms and legs).
    """
    values = neutral.copy()
    for r in combination:
        values[:, region_masks[r]] = affective[:, region_masks[r]]
    return values


@fill_doc
@rebuilt_whole("additivity")
def build_study(study: AdditivityStudy, out, *, progress: bool = True, overwrite: bool = False) -> dict:
    """Build averages, substituted stimuli, videos, the manifest, a report and the study
    YAML for the session runner, in ``out``. Returns the build report.

    A folder that already holds a build is refused unless ``overwrite``: sessions recorded
    against its stimuli must not see them change underneath.

    Parameters
    ----------
    study : AdditivityStudy
        The additivity study, as :func:`studies.additivity.config.load_additivity` reads it.
    %(out_build)s
    %(progress)s
    %(overwrite_build)s
    """
    from tqdm import tqdm

    from stimuli.output import contact_sheet


    out = prepare_build_folder(out, overwrite, ("averages", "stimuli"), kind="additivity")
    report = {"study": study.name, "classes": {}, "synthetic": any(c.synthetic for c in study.sources)}
    averages = {}
    bar = tqdm(total=len(study.sources) * 2 + 1, desc="additivity build", unit="step", disable=not progress)
    for source in study.sources:
        cycles = class_cycles(class_walks(source), study.cycles_per_class, name=source.name)
        bar.update()
        if len(cycles) < 2:
            raise BuildError(f"class {source.name!r}: found {len(cycles)} accepted cycle(s); need at least 2")
        clip = average_cycles(cycles, name=f"average_{source.name}")
        values, ref = clip.values, clip.metadata["reference"]
        averages[source.name] = clip
        write_bvh(clip, out / "averages" / f"{source.name}.bvh")
        # the loop's seam: last frame to first, beside the ordinary step between frames
        err, rel = closure_error(clip, 0, len(values) - 1)
        steps = [100 * closure_error(clip, k, k + 1)[1] for k in range(0, len(values) - 1, max(1, len(values) // 8))]
        report["classes"][source.name] = {
            "cycles": len(cycles), "reference": ref, "frames": int(len(values)),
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
        for combo in study.combination_list:
            render(f"{cls}_{combo}", cls, combo, substitute(neutral.values, affective, masks, combo), cls)
    bar.update()
    bar.close()
    contact_sheet(sheet_rows, out / "contact_sheet.png", titles=sheet_titles)
    write_manifest(out, {"study": study.name, "builder": "additivity", "synthetic": report["synthetic"],
                         "stimuli": stimuli})
    report["stimuli"] = len(stimuli)
    report["region_joints"] = jmap.regions()
    write_build_report(out, report, _report_lines(report))
    _write_session_study(out / "study.yaml", study, stimuli)
    return report


def _report_lines(report) -> list:
    lines = [report_title(report["study"], report["synthetic"]), "",
             "| class | cycles | reference | frames | duration (s) | seam: last to first frame (% height) "
             "| ordinary frame step (% height) | speed ratio |",
             "|---|---|---|---|---|---|---|---|"]
    for cls, r in report["classes"].items():
        lines.append(f"| {cls} | {r['cycles']} | {r['reference']} | {r['frames']} | {r['duration_s']:.2f} | "
                     f"{r['closure_percent_height']:.2f} | {r['median_frame_step_percent']:.2f} | "
                     f"{r.get('speed_ratio', 1.0):.2f} |")
    return lines + ["", f"{report['stimuli']} stimuli; contact sheet of the averages: `contact_sheet.png`."]


def _write_session_study(path, study, stimuli):
    """The study YAML the session runner reads: validation on the averages, then ratings
    with the class order randomised and the stimuli randomised within each class. The
    validation asks which emotion a walk shows only when every choice is a known emotion
    (:func:`studies.texts.choice_question`); ``texts.questions`` sets either question."""
    validation = [{"id": f"validate_{s['class'] if s['condition'] == 'full' else 'neutral'}", "file": s["file"],
                   "class": s["class"], "condition": s["condition"], "regions": s["regions"]}
                  for s in stimuli if s["condition"] in ("neutral", "full")]
    ratings = []
    for cls in study.affective:
        ratings.append({"id": f"{cls}_neutral", "file": "stimuli/neutral.mp4", "class": cls, "condition": "neutral",
                        "regions": "none"})
        ratings += [{"id": s["id"], "file": s["file"], "class": cls, "condition": s["condition"],
                     "regions": s["regions"]} for s in stimuli if s["class"] == cls]
    texts = study.texts
    blocks = [{"name": "validation", "type": "choice",
               "question": texts.question("validation", choice_question(study.choices)),
               "choices": study.choices, "order": "shuffle", "stimuli": validation},
              {"name": "ratings", "type": "rating", "question": texts.question("ratings", "How {class} is this walk?"),
               "scale": study.scale.model_dump(), "order": "shuffle_within_class", "stimuli": ratings}]
    write_session_study(path, study, [c.name for c in study.sources], blocks,
                        written_by="'affectlab additivity build'")
