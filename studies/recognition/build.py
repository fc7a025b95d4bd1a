"""Building the perception study of translated walks (Etemad 2014, 8.6, Table 8.2).

The translation ensembles (:mod:`motion_core.recognition`, Eqs. 8.9-8.10) are trained on
the study's classes with the last ``targets`` neutral walks held out; the middle cycle of
each held-out walk is translated towards every style. The translations are shown with
the held-out neutral cycles and ``originals`` recorded cycles of each style, as the style
translation study does (6.4.2), so that recognition of a translation can be read against
both. Every style is grouped with its opposite (:attr:`RecognitionStudy.pairs`) into one
forced-choice block whose choices are the pair and neutral: the column groups of Table
8.2.

The build also checks its stimuli by machine: the trained classifier ensembles (Eqs.
8.5-8.6) name the class of every stimulus, and the largest change a translation makes
to any joint angle of its neutral input is reported (a large one means the networks
extrapolate: fewer neurons help, ``translator.max_neurons``).
"""
from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from motion_core import write_bvh
from motion_core.style import gait_measures

from ..building import (STYLED_MARGIN, BuildError, StimulusRenderer, class_cycles, class_walks,
                        prepare_build_folder, rebuilt_whole, report_title, warn_fewer_cycles, write_build_report,
                        write_manifest, write_session_study)
from ..style.build import measures_lines
from .config import RecognitionStudy
from motion_core.infrastructure.docs import fill_doc

#: a translation that turns a joint further than this from its neutral input is flagged
LARGE_CHANGE_DEG = 90.0


class ExtrapolationWarning(UserWarning):
    """A translated walk turns a joint much further than the styles' training walks do."""


@fill_doc
@rebuilt_whole("recognition")
def build_recognition_study(study: RecognitionStudy, out, *, progress: bool = True, overwrite: bool = False) -> dict:
    """Train, translate and render the Table 8.2 study into ``out``: ``stimuli/``,
    ``motion/`` (the translations as BVH), ``model/`` (the trained system, loadable with
    :func:`motion_core.recognition.load_model`), ``manifest.json``, ``contact_sheet.png``,
    ``build_report.md`` and ``.json``, and the session ``study.yaml``. Returns the build
    report.

    Parameters
    ----------
    study : RecognitionStudy
        The Table 8.2 study, as :func:`studies.recognition.config.load_recognition_study`
        reads it.
    %(out_build)s
    %(progress)s
    %(overwrite_build)s
    """
    walks = {source.name: class_walks(source) for source in study.sources}
    targets, walks["neutral"] = _held_out(walks["neutral"], study.targets)   # checked before any folder is made
    out = prepare_build_folder(out, overwrite, ("stimuli", "motion"), kind="recognition")
    model = _train(study, walks, out)
    synthetic = any(s.synthetic for s in study.sources)
    render = StimulusRenderer(out, study.display, targets[0], margin=STYLED_MARGIN, synthetic=synthetic)
    report = {"study": study.name, "synthetic": synthetic, "trained_on": model.facts["counts"],
              "targets": [c.name for c in targets], "translator": study.network("translator"), "measures": [],
              "checks": []}
    stimuli = _render_all(study, walks, targets, model, render, report, out, progress)
    write_manifest(out, {"study": study.name, "builder": "recognition", "design": "recognition",
                         "synthetic": synthetic, "stimuli": render.stimuli})
    report["stimuli"] = len(render.stimuli)
    write_session_study(out / "study.yaml", study, ["neutral", *study.styles], _blocks(study, stimuli),
                        written_by="'affectlab recognition build' (Table 8.2)")
    write_build_report(out, report, _report_lines(report))
    return report


def _held_out(neutral_walks, n: int):
    """The middle accepted cycle of each of the last ``n`` neutral walks, and the walks
    left for training."""
    from motion_core.cycles import walk_cycles

    if len(neutral_walks) <= n:
        raise BuildError(f"neutral: {len(neutral_walks)} walk(s); holding out targets = {n} for translation leaves "
                         f"none to train on (give more neutral walks or fewer targets)")
    targets = []
    for walk in neutral_walks[-n:]:
        cycles = walk_cycles(walk, order="middle")
        if not cycles:
            raise BuildError(f"neutral walk {walk.name!r} (held out to be translated): no accepted gait cycle")
        targets.append(cycles[0])
    return targets, neutral_walks[:-n]


def _train(study: RecognitionStudy, walks: dict, out: Path):
    """The classifier and translation ensembles on every training walk, saved in
    ``out/model``."""
    from motion_core.recognition import cycle_set_from_walks, save_model, train_model

    cycle_set = cycle_set_from_walks(walks, neutral="neutral", cycles_per_class=study.cycles_per_class)
    for cls, count in cycle_set.counts().items():
        warn_fewer_cycles(cls, count["cycles"], study.cycles_per_class, len(walks[cls]))
    model = train_model(cycle_set, n_pcs=study.n_pcs, classifier=study.network("classifier"),
                        translator=study.network("translator"), name=study.name)
    save_model(model, out / "model")
    return model


def _render_all(study, walks, targets, model, render, report, out, progress) -> dict:
    """Render the neutral targets, each style's originals and translations; returns
    ``{class: [stimulus, ...]}``."""
    from tqdm import tqdm
    from stimuli.output import contact_sheet

    total = len(targets) + len(study.styles) * (study.originals + len(targets))
    bar = tqdm(total=total, desc="recognition study build", unit="stimulus", disable=not progress)
    sheet, titles, stimuli = [], [], {"neutral": []}

    def show(clip, sid, cls, condition, title, **facts):
        stim = render(clip, sid, cls, condition, **facts)
        stimuli[cls].append(render.stimuli[-1])
        report["measures"].append({"style": cls, "kind": condition, "clip": clip.name, **gait_measures(clip)})
        neutral = targets[facts["target"]] if "target" in facts else None
        report["checks"].append({"stimulus": sid, "class": cls, "condition": condition,
                                 **_machine_check(model, clip, neutral)})
        if title:
            sheet.append(stim.frames)
            titles.append(title)
        bar.update()
    for j, target in enumerate(targets):
        show(target, f"neutral_{j}", "neutral", "neutral", "neutral (held out)" if j == 0 else "", source=target.name)
    for theme in study.styles:
        stimuli[theme] = []
        for i, cycle in enumerate(class_cycles(walks[theme], study.originals, order="middle", name=theme,
                                               key="originals")):
            show(cycle, f"{theme}_original_{i}", theme, "original", f"{theme} recorded" if i == 0 else "",
                 source=cycle.name)
        for j, target in enumerate(targets):
            clip = model.translate_cycle(target, theme)
            write_bvh(clip, out / "motion" / f"{theme}_on{j}.bvh")
            show(clip, f"{theme}_on{j}", theme, "translated", f"{theme} translated" if j == 0 else "",
                 source=target.name, target=j)
    bar.close()
    contact_sheet(sheet, out / "contact_sheet.png", titles=titles)
    return stimuli


def _machine_check(model, clip, neutral) -> dict:
    """The classifier ensembles' verdict on a stimulus and, for a translation, the
    largest change it made to a joint angle of its neutral input (degrees, the shorter
    way round); a change beyond :data:`LARGE_CHANGE_DEG` is warned about."""
    score = model.score_cycles([clip])[0]
    facts = {"classified_as": score.theme, "votes": score.votes}
    if neutral is not None:
        mask = model.space.rotation_mask
        change = np.abs((clip.values - neutral.values + 180.0) % 360.0 - 180.0)[:, mask].max(axis=0)
        k = int(np.argmax(change))
        dof = [n for n, r in zip(clip.dof_names, mask) if r][k]
        facts.update(largest_change_deg=float(change[k]), largest_change_dof=dof)
        if change[k] > LARGE_CHANGE_DEG:
            warnings.warn(ExtrapolationWarning(
                f"{clip.name}: the translation turns {dof} by {change[k]:.0f} degrees from its neutral input; the "
                f"networks may extrapolate (try fewer neurons, translator.max_neurons 3 to 5)"))
    return facts


def _entry(s: dict) -> dict:
    return {"id": s["id"], "file": s["file"], "class": s["class"], "condition": s["condition"]}


def _blocks(study: RecognitionStudy, stimuli: dict) -> list:
    """One forced-choice block per style and its opposite (the choices: the pair and
    neutral), holding the pair's translations and originals and the neutral targets."""
    blocks = []
    for k, (shown, choices) in enumerate(study.pairs):
        name = "".join(choices[:2])
        entries = [_entry(s) for cls in (*shown, "neutral") for s in stimuli[cls]]
        blocks.append({"name": name if len(name) <= 32 else f"pair{k + 1}", "type": "choice",
                       "question": study.question, "choices": choices, "order": "shuffle", "stimuli": entries})
    return blocks


def _report_lines(report: dict) -> list:
    counts = ", ".join(f"{c} {n['cycles']} cycles of {n['takes']} takes" for c, n in report["trained_on"].items())
    lines = [report_title(f"{report['study']} (translated walks, Table 8.2)", report["synthetic"]), "",
             f"Networks trained on {counts}; translator {report['translator']}. Held out and translated: "
             f"{', '.join(report['targets'])}.", "",
             "## Machine check (the trained classifier ensembles, Etemad 2014, Eqs. 8.5-8.6)", "",
             "| stimulus | shown as | condition | classified as | largest change from the neutral input |",
             "|---|---|---|---|---|"]
    for c in report["checks"]:
        change = (f"{c['largest_change_deg']:.1f} deg ({c['largest_change_dof']})" if "largest_change_deg" in c
                  else "–")
        lines.append(f"| {c['stimulus']} | {c['class']} | {c['condition']} | {c['classified_as']} | {change} |")
    agree = [c for c in report["checks"] if c["condition"] == "translated"]
    lines += ["", f"{sum(c['classified_as'] == c['class'] for c in agree)} of {len(agree)} translations are "
                  f"classified as the style they were translated towards."]
    return lines + measures_lines(report["measures"])
