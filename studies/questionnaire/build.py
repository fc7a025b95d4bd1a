"""Building a questionnaire study: a runnable folder with ``study.yaml``, ``media/`` (the
items' files, copied), ``stimuli/`` (the motion cases, rendered), ``manifest.json`` and
``build_report.md``.

A motion case (Etemad 2014, 9.4.2) is a stretch of whole gait cycles from the middle of
its walk (treadmill: global displacement removed), turned to the first case's heading.
A case with ``substitute`` takes the walk and replaces the DOFs of the given regions
(the region masks of :func:`motion_core.families.joint_map`) with those of the source
clip (:func:`studies.additivity.build.substitute`), whose still ends are cut and whose
unwrapped angles are time-aligned to the walk stretch by uniform time warping (UTW,
4.2.1). UTW, not CoTW: CoTW maximises the correlation of one action with another
performance of it, and a punch has nothing to correlate with in a walk; UTW keeps the
punches' own order and shape, stretched evenly by the ratio the build report gives.
"""
from __future__ import annotations

import warnings
from pathlib import Path

from motion_core import joint_map, write_bvh

from ..building import BuildError, STYLED_MARGIN, StimulusRenderer, class_walks, prepare_build_folder, \
    rebuilt_whole, report_title, write_build_report, write_manifest, write_session_study
from .config import QuestionnaireStudy
from .media import session_block
from motion_core.infrastructure.docs import fill_doc

STRETCH_WARNING = (0.67, 1.5)   # a UTW ratio outside this visibly changes the action's speed


def walk_stretch(walk, n_cycles: int):
    """``n_cycles`` consecutive accepted gait cycles from the middle of ``walk``'s
    treadmill version, as one clip (fewer, with a warning, when the take has fewer).

    Parameters
    ----------
    walk : MotionClip
        A walk on the ground (its idle ends are cut).
    n_cycles : int
        How many cycles.
    """
    from motion_core.cycles import segment_cycles
    from motion_core.preparation import idle_range, remove_global_displacement

    offset, end = idle_range(walk)
    walking = remove_global_displacement(walk.subclip(offset, end))
    cycles = segment_cycles(walking, accepted_only=True)
    if not cycles:
        raise BuildError(f"{walk.name}: no accepted gait cycle; a motion case needs a walk")
    if len(cycles) < n_cycles:
        warnings.warn(f"{walk.name}: only {len(cycles)} accepted gait cycles; the case shows {len(cycles)}, "
                      f"not {n_cycles}", stacklevel=2)
        n_cycles = len(cycles)
    first = (len(cycles) - n_cycles) // 2
    start, stop = cycles[first].start, cycles[first + n_cycles - 1].stop
    stretch = walking.subclip(start, stop)
    stretch.name = f"{walk.name}_cycles{first}-{first + n_cycles - 1}"
    stretch.metadata["source_frames"] = [int(offset + start), int(offset + stop)]   # of the file as read
    return stretch


def aligned_action(action, n_frames: int):
    """The action clip's values with its still ends cut and angles unwrapped, stretched
    by UTW to ``n_frames``; returns the values and the stretch ratio (output / input
    frames).

    Parameters
    ----------
    action : MotionClip
        The action clip (a gesture, a lift).
    n_frames : int
        The frames of the walk it is joined to.
    """
    from motion_core.preparation import idle_range, unwrap_angles
    from motion_core.warping import utw

    frames = idle_range(action)
    moving = unwrap_angles(action.subclip(*frames))
    return utw(moving.values, n_frames), n_frames / moving.n_frames, [int(f) for f in frames]


def joined_case(walk, action, regions: str):
    """``walk`` with the DOFs of ``regions`` from ``action``, time-aligned by UTW
    (Etemad 2014, 5.2.3 and 9.4.2). Returns the clip, the stretch ratio and the frames
    of the action used (``[start, stop)`` of the file as read).

    Parameters
    ----------
    walk : MotionClip
        The walk (a stretch of cycles, :func:`walk_stretch`).
    action : MotionClip
        The action whose regions replace the walk's; the same skeleton.
    regions : str
        The region letters taken from ``action`` (``"A"``: the arms).
    """
    from ..additivity.build import substitute

    if action.skeleton.names != walk.skeleton.names or action.n_dofs != walk.n_dofs:
        raise BuildError(f"{action.name} and {walk.name} have different skeletons; limb substitution needs one")
    jmap = joint_map(walk.skeleton, family=walk.metadata.get("family"))
    masks = {r: jmap.region_dofs(r) for r in regions}
    values, ratio, frames = aligned_action(action, walk.n_frames)
    joined = walk.with_values(substitute(walk.values, values, masks, regions), name=f"{walk.name}+{action.name}")
    return joined, ratio, frames


def _first_clip(spec, name: str, base):
    """The first clip of a class source (its first file, or one SYNTHETIC walker walk)."""
    from dataclasses import replace

    source = spec.resolve(name, base)
    return class_walks(replace(source, files=source.files[:1], walker=source.walker and {**source.walker,
                                                                                          "actors": 1,
                                                                                          "trials": 1}))[0]


def case_clips(study: QuestionnaireStudy, block) -> list:
    """``(case, clip, facts)`` of every case of a ``motion_cases`` block.

    Parameters
    ----------
    study : QuestionnaireStudy
        The questionnaire study (its files are read from its folder).
    block : MotionCasesBlock
        A ``motion_cases`` block.
    """
    from motion_core.alignment import heading_or_none
    from motion_core.heading import face

    out, heading = [], None
    for case in block.cases:
        walk = walk_stretch(_first_clip(case.walk, case.id, study._base), block.cycles)
        heading = heading_or_none(walk) if heading is None else heading
        walk = face(walk, heading) if heading is not None else walk
        facts = {"walk": walk.name, "cycles": block.cycles, "walk_frames": walk.metadata["source_frames"]}
        if case.substitute:
            action = _first_clip(case.substitute.source, case.id, study._base)
            walk, ratio, frames = joined_case(walk, action, case.substitute.regions)
            facts.update(action=action.name, action_frames=frames, regions=case.substitute.regions,
                         time_alignment="UTW", stretch_ratio=round(float(ratio), 4))
            if not STRETCH_WARNING[0] <= ratio <= STRETCH_WARNING[1]:
                warnings.warn(f"case {case.id}: the action is stretched by {ratio:.2f} to the walk's length; "
                              f"choose 'cycles' so the walk lasts about as long as the action", stacklevel=2)
        out.append((case, walk, facts))
    return out


@fill_doc
@rebuilt_whole("questionnaire")
def build_questionnaire(study: QuestionnaireStudy, out, *, progress: bool = True, overwrite: bool = False) -> dict:
    """Build ``study`` into ``out`` (see the module docstring); returns the build report.
    A folder that already holds a build is refused unless ``overwrite``.

    Parameters
    ----------
    study : QuestionnaireStudy
        The questionnaire study, as :func:`studies.questionnaire.config.load_questionnaire`
        reads it.
    %(out_build)s
    %(progress)s
    %(overwrite_build)s
    """
    from tqdm import tqdm

    from stimuli.output import contact_sheet

    out = prepare_build_folder(out, overwrite, ("stimuli", "media"), kind="questionnaire")
    report = {"study": study.name, "synthetic": study.synthetic, "blocks": {}, "stimuli": []}
    media, blocks, sheet = {}, [], ([], [])
    cases = [b for b in study.blocks if b.type == "motion_cases"]
    bar = tqdm(total=sum(len(b.cases) for b in cases), desc="case stimuli", unit="case",
               disable=not progress or not cases)
    for block in study.blocks:
        if block.type == "questionnaire":
            blocks.append(session_block(block, out, media))
            report["blocks"][block.name] = {"type": "questionnaire", "items": len(block.expanded())}
            continue
        clips = case_clips(study, block)
        renderer = StimulusRenderer(out, study.display, clips[0][1], margin=STYLED_MARGIN, synthetic=study.synthetic)
        for case, clip, facts in clips:
            (out / "stimuli" / "motion").mkdir(exist_ok=True)
            write_bvh(clip, out / "stimuli" / "motion" / f"{case.id}.bvh")
            stim = renderer(clip, case.id, "n/a", "n/a", motion=f"stimuli/motion/{case.id}.bvh", **facts)
            sheet[0].append(stim.frames)
            sheet[1].append(case.id)
            bar.update()
        report["stimuli"] += renderer.stimuli
        blocks.append(_cases_block(block, renderer.stimuli))
        report["blocks"][block.name] = {"type": "motion_cases", "cases": [s["id"] for s in renderer.stimuli]}
    bar.close()
    if sheet[0]:
        contact_sheet(sheet[0], out / "contact_sheet.png", titles=sheet[1])
    extra = {"debriefing": study.debriefing} if study.debriefing else {}
    write_session_study(out / "study.yaml", study, [], blocks, written_by="'affectlab questionnaire build'",
                        media=media, **extra)
    report["media"] = list(media.values())
    write_manifest(out, {"study": study.name, "builder": "questionnaire", "synthetic": study.synthetic,
                         "stimuli": report["stimuli"], "media": report["media"]})
    write_build_report(out, report, _report_lines(report))
    return report


def _cases_block(block, stimuli) -> dict:
    """A ``motion_cases`` block as the session's questionnaire block: one rating per case."""
    questions = {c.id: c.question or block.question for c in block.cases}
    instructions = block.instructions
    if block.instructions_file:
        from ..session.screens import markdown_as_text

        instructions = markdown_as_text(Path(block.instructions_file).read_text(encoding="utf-8"))
    return {"name": block.name, "type": "questionnaire", "order": block.order, "instructions": instructions,
            "items": [{"id": s["id"], "type": "rating", "question": questions[s["id"]], "media": s["file"],
                       "media_id": s["id"], "scale": block.scale.model_dump()} for s in stimuli]}


def _report_lines(report) -> list:
    lines = [report_title(report["study"], report["synthetic"]), "",
             "| block | type | contents |", "|---|---|---|"]
    for name, b in report["blocks"].items():
        what = f"{b['items']} items" if b["type"] == "questionnaire" else ", ".join(b["cases"])
        lines.append(f"| {name} | {b['type']} | {what} |")
    if report["stimuli"]:
        lines += ["", "| case | walk (cycles) | frames | action joined | regions | time alignment | stretch ratio |",
                  "|---|---|---|---|---|---|---|"]
        for s in report["stimuli"]:
            lines.append(f"| {s['id']} | {s['walk']} ({s['cycles']}) | {s['frames']} | {s.get('action', '-')} | "
                         f"{s.get('regions', '-')} | {s.get('time_alignment', '-')} | {s.get('stretch_ratio', '-')} |")
        lines += ["", "Key frames of every case: `contact_sheet.png`; the cases' motion: `stimuli/motion/*.bvh`."]
    return lines + ["", f"{len(report['media'])} media file(s) copied into `media/`."]
