"""Building the style studies' stimuli and session definitions.

* synthesis (Etemad 2014, 7.6.4-7.6.5): the neutral average cycle (CoTW-aligned, as in the
  additivity study) plus each theme's ``k`` top features scaled by ``w``, every pair of the
  ``k x w`` design, and the inversion (all features at ``inversion_w``);
* translation (6.4.2): features extracted from stylistic cycles against a pool of neutral
  cycles (Eq. 6.14 picks one), translated onto other neutral cycles; the originals and the
  neutral targets are shown too, so recognition of translations can be read against both.

Every stimulus is rendered at one shared scale; the manifest lists each file's SHA-256.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from motion_core import write_bvh
from motion_core.alignment import average_cycles
from motion_core.style import (default_feature_set, extract_style, gait_measures, load_feature_set, synthesise,
                                  translate_style)
from motion_core.preparation import unwrap_angles
from stimuli.visibility import displacement_visibility

from ..building import (STYLED_MARGIN, BuildError, StimulusRenderer, class_cycles, class_walks,
                        prepare_build_folder, rebuilt_whole, report_title, write_build_report, write_manifest,
                        write_session_study)
from .config import StyleStudy
from motion_core.infrastructure.docs import fill_doc


@fill_doc
@rebuilt_whole("style")
def build_style_study(study: StyleStudy, out, *, progress: bool = True, overwrite: bool = False) -> dict:
    """Build the stimuli, manifest, report and session ``study.yaml`` in ``out``.

    Parameters
    ----------
    study : SynthesisStudy or TranslationStudy
        The style study (``design`` synthesis or translation), as
        :func:`studies.style.config.load_style_study` reads it.
    %(out_build)s
    %(progress)s
    %(overwrite_build)s
    """
    out = prepare_build_folder(out, overwrite, ("stimuli", "motion", "features"), kind="style")
    if study.design == "synthesis":
        report = _build_synthesis(study, out, progress)
    else:
        report = _build_translation(study, out, progress)
    return report


# -- synthesis -----------------------------------------------------------------------------
def _build_synthesis(study: StyleStudy, out: Path, progress: bool) -> dict:
    from tqdm import tqdm

    from stimuli.output import contact_sheet

    cycles = class_cycles(class_walks(study.neutral_source), study.cycles_per_class, name="neutral")
    if len(cycles) < 2:
        raise BuildError(f"neutral: found {len(cycles)} accepted cycle(s); need at least 2 to average")
    neutral = average_cycles(cycles, name="average_neutral")
    write_bvh(neutral, out / "motion" / "neutral.bvh")
    # a margin: styled clips reach further than the neutral one they came from
    synthetic = study.neutral_source.synthetic
    render = StimulusRenderer(out, study.display, neutral, margin=STYLED_MARGIN, synthetic=synthetic)
    kmax = max(study.k)
    total = 1 + len(study.themes) * (len(study.k) * len(study.w) + (study.inversion_w is not None))
    bar = tqdm(total=total, desc="style synthesis build", unit="stimulus", disable=not progress)
    sheet, titles = [render(neutral, "neutral", "neutral", "neutral", k=0, w=0.0).frames], ["neutral"]
    bar.update()
    report = {"study": study.name, "design": "synthesis", "synthetic": synthetic,
              "neutral_cycles": len(cycles), "themes": {}, "visibility": [],
              "display": {"width": render.style.width, "height": render.style.height,
                          "azimuth": render.camera.azimuth, "elevation": render.camera.elevation,
                          "scale_px_per_unit": render.scale}}

    def visible(clip, **facts):
        v = displacement_visibility(neutral, clip, camera=render.camera, scale=render.scale)
        report["visibility"].append({**facts, **v.to_dict()})
    for theme in study.themes:
        fset = (load_feature_set(study.feature_sets[theme]) if theme in study.feature_sets
                else default_feature_set(theme, neutral))
        fset.save(out / "features" / f"{theme}.json")
        report["themes"][theme] = {"entries": fset.entries(), "default_set": theme not in study.feature_sets,
                                   "skipped": fset.metadata.get("skipped", [])}
        for k in study.k:
            for w in study.w:
                clip = synthesise(neutral, fset, k=k, w=w)
                stim = render(clip, f"{theme}_k{k}_w{w:g}", theme, f"k{k}_w{w:g}", k=k, w=w)
                visible(clip, stim_id=f"{theme}_k{k}_w{w:g}", theme=theme, k=k, w=w)
                if k == kmax and w == max(study.w):
                    sheet.append(stim.frames)
                    titles.append(f"{theme} k{k} w{w:g}")
                bar.update()
        if study.inversion_w is not None:
            clip = synthesise(neutral, fset, k=kmax, w=study.inversion_w)
            stim = render(clip, f"{theme}_inverted", theme, f"k{kmax}_w{study.inversion_w:g}", k=kmax,
                          w=study.inversion_w)
            visible(clip, stim_id=f"{theme}_inverted", theme=theme, k=kmax, w=study.inversion_w)
            sheet.append(stim.frames)
            titles.append(f"{theme} w{study.inversion_w:g}")
            bar.update()
    bar.close()
    contact_sheet(sheet, out / "contact_sheet.png", titles=titles)
    write_manifest(out, {"study": study.name, "builder": "style", "design": "synthesis", "synthetic": synthetic,
                         "stimuli": render.stimuli})
    report["stimuli"] = len(render.stimuli)
    st = render.stimuli
    classes = list(study.themes) + ["neutral"]
    texts = study.texts
    blocks = [{"name": "validation", "type": "choice",
               "question": texts.question("validation", "Which style does this walk show?"),
               "choices": list(classes), "order": "fixed",
               "stimuli": [{"id": "neutral", "file": st[0]["file"], "class": "neutral", "condition": "neutral"}]},
              {"name": "ratings", "type": "rating", "question": texts.question("ratings", "How {class} is this walk?"),
               "scale": study.scale.model_dump(), "order": "shuffle_within_class",
               "stimuli": [_entry(s) for s in st if s["class"] != "neutral" and s["w"] > 0]}]
    if study.inversion_w is not None:
        blocks.append({"name": "inversion", "type": "rating",
                       "question": texts.question("inversion", "{class} (+) or its opposite (-)? 0 is neutral."),
                       "scale": study.inversion_scale.model_dump(), "order": "shuffle",
                       "stimuli": [_entry(s) for s in st if s["w"] < 0]})
    write_session_study(out / "study.yaml", study, classes, blocks,
                        written_by=f"'affectlab style build' ({study.design})")
    write_build_report(out, report, _synthesis_report_lines(study, report, len(cycles)))
    return report


def _synthesis_report_lines(study, report: dict, n_cycles: int) -> list:
    """``build_report.md`` of a synthesis build: the sets per theme and the visibility."""
    lines = [report_title(f"{study.name} (synthesis)", report["synthetic"]),
             "", f"Neutral average of {n_cycles} cycles; {report['stimuli']} stimuli; k = {list(study.k)}, "
             f"w = {list(study.w)}, inversion w = {study.inversion_w}.", "",
             "| theme | set | entries (ranked) |", "|---|---|---|"]
    for theme, r in report["themes"].items():
        lines.append(f"| {theme} | {'default (Table 7.4, starting point)' if r['default_set'] else 'file'} | "
                     f"{'; '.join(r['entries'])} |")
    return lines + visibility_lines(report["visibility"], report["display"])


def visibility_lines(rows: list, display: dict) -> list:
    """The build report's section on how far each stimulus moves the markers from the
    neutral, with the smallest weight's range up front (the stimuli a lab should pilot).

    Parameters
    ----------
    rows : list of dict
        Per stimulus: ``stim_id``, ``w``, ``mean_cm``, ``mean_px``, ``mean_pct_height``,
        ``max_cm``, ``max_px``, ``max_pct_height`` (cm and px None when not known).
    display : dict
        The build's display, its ``width`` and ``height`` in pixels.
    """
    if not rows:
        return []
    w_min = min(r["w"] for r in rows if r["w"] > 0)
    low = [r for r in rows if r["w"] == w_min]

    def num(v, digits=2):
        return "n/a" if v is None else f"{v:.{digits}f}"

    def spread(key, digits):
        values = [r[key] for r in low]
        return "n/a" if None in values else f"{min(values):.{digits}f}-{max(values):.{digits}f}"

    lines = ["", f"## How visible each stimulus is (markers' displacement from the neutral, "
                 f"{display['width']} x {display['height']} px display)", "",
             f"At the smallest weight w = {w_min:g} the markers move {spread('mean_cm', 2)} cm "
             f"({spread('mean_px', 1)} px) on average and {spread('max_cm', 2)} cm ({spread('max_px', 1)} px) at "
             f"most. Changes of a pixel or two may not be seen: pilot the weakest stimuli before running the study.",
             "",
             "| stimulus | mean cm | mean % height | mean px | largest cm | largest % height | largest px |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['stim_id']} | {num(r['mean_cm'])} | {r['mean_pct_height']:.2f} | {num(r['mean_px'], 1)} | "
                     f"{num(r['max_cm'])} | {r['max_pct_height']:.2f} | {num(r['max_px'], 1)} |")
    return lines


def _entry(s):
    return {"id": s["id"], "file": s["file"], "class": s["class"], "condition": s["condition"]}


# -- translation ---------------------------------------------------------------------------
def _build_translation(study: StyleStudy, out: Path, progress: bool) -> dict:
    from tqdm import tqdm

    from stimuli.output import contact_sheet

    need = study.neutral_pool + study.targets
    neutral_cycles = class_cycles(class_walks(study.neutral_source), max(need, study.cycles_per_class),
                                  order="middle", name="neutral",
                                  key="cycles_per_class" if study.cycles_per_class >= need
                                  else "neutral_pool + targets")
    if len(neutral_cycles) < need:
        raise BuildError(f"neutral: found {len(neutral_cycles)} accepted cycle(s); need neutral_pool "
                         f"{study.neutral_pool} + targets {study.targets} = {need}")
    pool, targets = neutral_cycles[:study.neutral_pool], neutral_cycles[study.neutral_pool:need]
    synthetic = study.neutral_source.synthetic or any(s.synthetic for s in study.style_sources)
    render = StimulusRenderer(out, study.display, targets[0], margin=STYLED_MARGIN, synthetic=synthetic)
    report = {"study": study.name, "design": "translation", "align": study.align, "synthetic": synthetic,
              "pool": [c.name for c in pool], "targets": [c.name for c in targets], "styles": {}, "measures": []}
    total = len(targets) + len(study.style_sources) * study.per_style * (1 + len(targets))
    bar = tqdm(total=total, desc="style translation build", unit="stimulus", disable=not progress)
    sheet, titles = [], []
    for j, tgt in enumerate(targets):
        stim = render(tgt, f"neutral_{j}", "neutral", "neutral", source=tgt.name)
        if j == 0:
            sheet.append(stim.frames)
            titles.append("neutral target")
        report["measures"].append({"style": "neutral", "kind": "neutral", "clip": tgt.name, **gait_measures(tgt)})
        bar.update()
    for style in study.style_sources:
        cycles = class_cycles(class_walks(style), study.per_style, order="middle", name=style.name, key="per_style")
        if not cycles:
            raise BuildError(f"style {style.name!r}: no accepted gait cycle in its walks")
        facts = []
        for i, cyc in enumerate(cycles):
            features = extract_style(cyc, pool)
            features.save(out / "features" / f"{style.name}_{i}.json")
            facts.append({"source": cyc.name, "neutral": features.metadata["neutral"],
                          "time_ratio": features.time_ratio, "omega_mean_hz": float(np.nanmean(features.omega)),
                          "omega_se_hz": float(np.nanstd(features.omega) / np.sqrt(np.isfinite(features.omega).sum()))})
            stim = render(unwrap_angles(cyc), f"{style.name}_{i}_original", style.name, "original", source=cyc.name)
            if i == 0:
                sheet.append(stim.frames)
                titles.append(f"{style.name} original")
            report["measures"].append({"style": style.name, "kind": "original", "clip": cyc.name,
                                       **gait_measures(cyc)})
            bar.update()
            for j, tgt in enumerate(targets):
                clip = translate_style(features, tgt, align=study.align)
                write_bvh(clip, out / "motion" / f"{style.name}_{i}_on{j}.bvh")
                stim = render(clip, f"{style.name}_{i}_on{j}", style.name, "translated", source=cyc.name,
                              target=tgt.name)
                if i == 0 and j == 0:
                    sheet.append(stim.frames)
                    titles.append(f"{style.name} translated")
                report["measures"].append({"style": style.name, "kind": "translated", "clip": clip.name,
                                           **gait_measures(clip)})
                bar.update()
        report["styles"][style.name] = facts
    bar.close()
    contact_sheet(sheet, out / "contact_sheet.png", titles=titles)
    write_manifest(out, {"study": study.name, "builder": "style", "design": "translation", "synthetic": synthetic,
                         "stimuli": render.stimuli})
    report["stimuli"] = len(render.stimuli)
    classes = [s.name for s in study.style_sources] + ["neutral"]
    blocks = [{"name": "recognition", "type": "choice",
               "question": study.texts.question("recognition", "Which style does this walk show?"),
               "choices": study.choice_list, "order": "shuffle", "stimuli": [_entry(s) for s in render.stimuli]}]
    write_session_study(out / "study.yaml", study, classes, blocks,
                        written_by=f"'affectlab style build' ({study.design})")
    write_build_report(out, report, _translation_report_lines(report))
    return report


def measures_table(measures: list) -> "object":
    """Mean gait measure per style and kind (neutral, original, translated).

    Parameters
    ----------
    measures : list of dict
        Per clip: ``clip``, ``style``, ``kind`` and the gait measures
        (:data:`motion_core.style.measures.MEASURES`).
    """
    import pandas as pd

    df = pd.DataFrame(measures)
    return df.drop(columns=["clip"]).groupby(["style", "kind"]).mean().reset_index()


def _translation_report_lines(report) -> list:
    lines = [report_title(f"{report['study']} (translation, align {report['align']})", report["synthetic"]), "",
             "| style | source cycle | neutral chosen (Eq. 6.14) | time ratio (Eq. 6.29) | omega mean ± SE (Hz) |",
             "|---|---|---|---|---|"]
    for style, facts in report["styles"].items():
        for f in facts:
            lines.append(f"| {style} | {f['source']} | {f['neutral']} | {f['time_ratio']:.2f} | "
                         f"{f['omega_mean_hz']:.2f} ± {f['omega_se_hz']:.2f} |")
    return lines + measures_lines(report["measures"])


def measures_lines(measures: list) -> list:
    """The build report's table of mean gait measures per style and kind.

    Parameters
    ----------
    measures : list of dict
        Per clip: ``clip``, ``style``, ``kind`` and the gait measures, as for
        :func:`measures_table`.
    """
    from motion_core.style.measures import MEASURES

    table = measures_table(measures)
    keys = list(MEASURES)
    lines = ["", "Gait measures (means): neutral targets, stylistic originals, translations.", "",
             "| style | kind | " + " | ".join(keys) + " |", "|---|---|" + "---|" * len(keys)]
    for _, row in table.iterrows():
        lines.append(f"| {row['style']} | {row['kind']} | " + " | ".join(f"{row[k]:.2f}" for k in keys) + " |")
    return lines
