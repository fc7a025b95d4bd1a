"""The demo job: what ``make demo`` runs on the embedded default data.

It generates SYNTHETIC walks (every style, several actors and trials), trims the
standing frames, makes them treadmill walks, segments gait cycles, writes each cycle as
BVH, aligns each style's cycles with CoTW to the reference the similarity index picks
(Etemad 2014, ch. 4) and writes their average, and summarises it all in tables and
figures; renders the averages as point-light stimuli; runs the additivity study end
to end (build, simulated participants, analysis and report); extracts, translates
and synthesises style features, with a small synthesis study built, simulated and
analysed; and recognises the walker's styles with RBF network ensembles against KNN and
SVM (Table 8.1, a small run of both protocols), opening no window.
"""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from motion_core._plotting import agg_backend
from motion_core.infrastructure.shipped import shipped, shipped_path
from motion_core.infrastructure.storage import replace_file
from motion_core.infrastructure.docs import fill_doc


@fill_doc
def run_demo(output, *, actors: int = 3, trials: int = 2, cycles: int = 6, progress: bool = True) -> dict:
    """Run the demo into ``output``; return a summary dict (also written as summary.json).

    ``output`` must be new, empty or an earlier demo output (its marker,
    :data:`motion_core.infrastructure.outputs.MARKER`), which is replaced when the demo is complete, saying
    so (and left as it was if the demo fails); a file or a folder of anything else, or one
    with a symbolic link out of it, is refused before anything is written. A demo that
    fails in a new or empty folder leaves nothing.

    Parameters
    ----------
    output : str or Path
        The demo's folder.
    actors : int, default 3
        Walker actors (bodies and habits) per style, 1 to 50.
    trials : int, default 2
        Walks per actor and style, 1 to 50.
    cycles : int, default 6
        Gait cycles per walk.
    %(progress)s
    """
    from motion_core._checks import check_int
    from motion_core.infrastructure.outputs import MARKER, mark_output, output_state, recover_stale, replaced_in_place
    from motion_core.infrastructure.storage import removed_on_failure

    actors = check_int("actors", actors, minimum=1, maximum=50)
    trials = check_int("trials", trials, minimum=1, maximum=50)
    out = Path(output)
    recover_stale(out, in_place=True)              # what a killed earlier demo left beside it
    earlier = output_state(out, ours=_earlier_demo, what="demo output", marker=MARKER) == "earlier"
    with replaced_in_place(out, what="demo output") if earlier else removed_on_failure(out):
        mark_output(out, "demo")
        return _demo(out, actors, trials, cycles, progress)


def _earlier_demo(folder: Path) -> bool:
    """Whether ``folder`` holds an earlier demo output: its marker, or (written before the
    marker was) the demo's ``summary.json``."""
    from motion_core.infrastructure.outputs import is_output_of

    if is_output_of(folder, "demo"):
        return True
    try:
        summary = json.loads((folder / "summary.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return isinstance(summary, dict) and summary.get("synthetic") is True and {"walks", "per_style"} <= set(summary)


def _demo(out: Path, actors: int, trials: int, cycles: int, progress: bool) -> dict:
    """The demo itself, into the checked folder ``out``."""
    from tqdm import tqdm

    from motion_core import STYLES, generate_walk, remove_global_displacement, segment_cycles, trim_idle, write_walk
    from motion_core.cycles import extract_cycle, write_cycles
    from motion_core.preparation import idle_range

    (out / "walks").mkdir(parents=True, exist_ok=True)
    rows = []
    cycle_clips = {style: [] for style in STYLES}
    jobs = [(s, a, t) for s in STYLES for a in range(1, actors + 1) for t in range(1, trials + 1)]
    example = None
    for style, a, t in tqdm(jobs, desc="synthetic walks", unit="walk", disable=not progress):
        walk = generate_walk(style, actor_index=a, trial=t, cycles=cycles)
        write_walk(walk, out / "walks" / f"{walk.name}.bvh")
        start, stop = idle_range(walk)
        walking = trim_idle(walk)
        walking = remove_global_displacement(walking)
        found = segment_cycles(walking)
        cycle_clips[style] += [extract_cycle(walking, c) for c in found if c.accepted]
        write_cycles(walking, found, out / "cycles" / walk.name)
        if example is None and style == "neutral":
            example = (walking, found)
        for k, c in enumerate(found):
            rows.append({"walk": walk.name, "style": style, "actor": a, "trial": t, "cycle": k,
                         "start": c.start + start, "stop": c.stop + start, "duration_s": c.duration,
                         "true_period_s": walk.metadata["cycle_period"],
                         "closure_percent_height": 100 * c.closure_relative, "accepted": c.accepted})
    with open(out / "cycles.csv", "w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    per_style = {}
    for style in STYLES:
        acc = [r for r in rows if r["style"] == style and r["accepted"]]
        per_style[style] = {
            "walks": actors * trials, "cycles": sum(r["style"] == style for r in rows), "accepted": len(acc),
            "median_duration_s": float(np.median([r["duration_s"] for r in acc])) if acc else None,
            "median_true_period_s": float(np.median([r["true_period_s"] for r in acc])) if acc else None,
            "median_closure_percent": float(np.median([r["closure_percent_height"] for r in acc])) if acc else None,
        }
    alignment = _align_styles(cycle_clips, out / "averages", progress)
    for style, a in alignment.items():
        per_style[style].update(a)
    summary = {"output": str(out.resolve()), "synthetic": True, "walks": len(jobs),
               "accepted_cycles": sum(r["accepted"] for r in rows), "per_style": per_style}
    _plot(out / "cycles.png", rows, example)
    _plot_alignment(out / "alignment.png", per_style)
    summary["stimuli"] = _render_averages(out, progress)
    summary["additivity"] = _additivity_chain(out, progress)
    summary["style"] = _style_chain(out, cycle_clips, progress)
    summary["recognition"] = _recognition_chain(out, progress)
    replace_file(out / "summary.json", json.dumps(summary, indent=2) + "\n", mode=0o644)
    _write_markdown(out / "summary.md", summary)
    return summary


def _additivity_chain(out, progress):
    """The additivity study end to end on the SYNTHETIC walker: build the stimuli,
    simulate 22 participants (no window), analyse them into a report."""
    from analysis.additivity.report import compute_additivity
    from analysis.reporting import report_analysis
    from studies.additivity.build import build_study
    from studies.additivity.config import load_additivity
    from studies.additivity.simulate import simulate_sessions

    folder = out / "additivity"
    spec = shipped_path("studies.additivity", "examples/synthetic.yaml")
    build_study(load_additivity(spec), folder, progress=progress)    # run_demo emptied an earlier output
    data = folder / "simulated_data"
    simulate_sessions(folder / "study.yaml", 22, data, seed=1, progress=progress)
    result = report_analysis(data, folder / "report", compute_additivity)
    offsets = {r["class"]: round(float(r["C"]), 4) for _, r in result.fit.classes.iterrows()}
    return {"folder": str(folder), "report": str(folder / "report" / "report.html"),
            "included_participants": result.sample.n_included, "offsets_C": offsets}


def _style_chain(out, cycle_clips, progress):
    """Chapters 6-7 on the SYNTHETIC walker: extract sad and happy features against three
    neutral cycles and translate them onto a fourth (features, BVH, figures, measures);
    then a small synthesis study (6 themes, k in {1, 10}, w in {0.7, 1.3}, inversion)
    built, answered by 16 simulated participants and analysed."""
    import yaml

    from analysis.reporting import report_analysis
    from analysis.style.report import compute_style
    from motion_core import write_walk
    from motion_core.style import extract_style, gait_measures, translate_style
    from motion_core.style.plots import plot_omega, plot_parts
    from motion_core.preparation import unwrap_angles
    from studies.style.build import build_style_study
    from studies.style.config import validate_style_study
    from studies.style.simulate import simulate_style_sessions

    folder = out / "style"
    folder.mkdir(parents=True, exist_ok=True)
    pool, target = cycle_clips["neutral"][:3], cycle_clips["neutral"][3]
    measures = {"neutral target": gait_measures(target)}
    facts = {}
    for style in ("sad", "happy"):
        source = cycle_clips[style][1]
        features = extract_style(source, pool)
        curves = features.curves
        features.save(folder / f"{style}_features.json")
        plot_omega(curves, folder / f"{style}_omega.png")
        plot_parts(features, unwrap_angles(source).values, folder / f"{style}_parts.png")
        translated = translate_style(features, target)
        write_walk(translated, folder / f"synthetic_{style}_translated.bvh")
        measures[f"{style} original"] = gait_measures(source)
        measures[f"{style} translated"] = gait_measures(translated)
        facts[style] = {"time_ratio": features.time_ratio, "omega_median_hz": float(np.nanmedian(features.omega))}
    spec = {"study": "stylesynthesis", "design": "synthesis", "seed": 5, "cycles_per_class": 8,
            "neutral": {"walker": {"style": "neutral", "actors": 2, "trials": 2, "cycles": 4}},
            "k": [1, 10], "w": [0.7, 1.3], "inversion_w": -0.7, "display": {"width": 320, "height": 240},
            "consent_values": yaml.safe_load(shipped("studies.style", "examples/synthesis.yaml")
                                             .read_text(encoding="utf-8"))["consent_values"]}
    study_dir = folder / "synthesis"
    build_style_study(validate_style_study(spec), study_dir, progress=progress)
    data = study_dir / "simulated_data"
    simulate_style_sessions(study_dir / "study.yaml", 16, data, seed=2, progress=progress)
    report = report_analysis(data, study_dir / "report", compute_style)
    lines = ["| clip | " + " | ".join(measures["neutral target"]) + " |",
             "|---|" + "---|" * len(measures["neutral target"])]
    lines += [f"| {name} | " + " | ".join(f"{v:.2f}" for v in m.values()) + " |" for name, m in measures.items()]
    (folder / "measures.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    anova = report.anova
    main = anova[(anova["design"] == "between") & (anova["effect"] != "interaction")]
    return {"folder": str(folder), "extraction": facts, "report": str(study_dir / "report" / "report.html"),
            "anova_p_max_main": float(main["p"].max()),
            "inversion_means": {r.theme: round(float(r.mean), 2) for r in report.inversion.itertuples()}}


def _recognition_chain(out, progress):
    """Chapter 8 on the SYNTHETIC walker: Table 8.1 (RBF ensembles, KNN, SVM) for neutral,
    happy and sad under both protocols, from the shipped small data set
    (``studies/recognition/examples/synthetic_small.yaml``), into ``recognition/``."""
    from analysis.recognition.evaluation_report import recognition_report
    from studies.recognition import load_cycle_set
    from studies.recognition.config import load_recognition_config

    folder = out / "recognition"
    config = load_recognition_config(shipped_path("studies.recognition", "examples/synthetic_small.yaml"))
    facts = recognition_report(load_cycle_set(config), folder, n_pcs=config.n_pcs,
                               classifier=config.network("classifier"), translator=config.network("translator"),
                               figures=config.figure_settings(), name=config.name, progress=progress)
    rates = {f"{r['protocol']} {r['classifier']}": round(float(r["mean"]), 1) for r in facts["summary"]}
    return {"folder": str(folder), "report": str(folder / "report.html"), "percent_correct": rates}


def _render_averages(out, progress):
    """Render each style's average cycle as a looping point-light + stick-figure MP4,
    through a stimulus-set spec like any user's (stimuli_spec.yaml beside the set, whose
    folder then holds only what ``render_set`` writes)."""
    import yaml

    from stimuli.stimulus_set import load_spec, render_set

    folder = out / "stimuli"
    averages = sorted((out / "averages").glob("*.bvh"))
    spec = {"name": "demo-averages (SYNTHETIC)", "seed": 1, "scale": "shared",
            "outputs": ["mp4", "contact_sheet", "trajectories"],
            "defaults": {"cycle": "whole", "style": {"width": 400, "height": 300, "dot_radius": 3,
                                                     "line_width": 2},
                         "manipulations": {"loops": 3}},
            "stimuli": [{"id": p.stem.replace("synthetic_average_", ""), "clip": f"averages/{p.name}"}
                        for p in averages]}
    spec_path = out / "stimuli_spec.yaml"
    spec_path.write_text("# written by affectlab demo\n" + yaml.safe_dump(spec, sort_keys=False), encoding="utf-8")
    manifest = render_set(load_spec(spec_path), folder, progress=progress)
    return {"folder": str(folder), "count": len(manifest["stimuli"])}


def _align_styles(cycle_clips, folder, progress):
    """CoTW-align each style's cycles to the similarity-index reference and average them."""
    from tqdm import tqdm

    from motion_core import write_walk
    from motion_core.preparation import unwrap_angles
    from motion_core.warping import utw, weight_preset, weighted_correlation
    from motion_core.alignment import align_cycles

    folder.mkdir(parents=True, exist_ok=True)
    out = {}
    for style, clips in tqdm(cycle_clips.items(), desc="CoTW alignment", unit="style", disable=not progress):
        if len(clips) < 2:
            continue
        alignment = align_cycles(clips)
        u = weight_preset(clips[0].skeleton, "full")
        reference = alignment.aligned.reference.reference
        m = reference.shape[0]
        before = [weighted_correlation(utw(unwrap_angles(c).values, m), reference, u) for c in alignment.clips]
        after = [weighted_correlation(w, reference, u) for w in alignment.arrays]
        average = alignment.average(f"synthetic_average_{style}")
        write_walk(average, folder / f"{average.name}.bvh")
        out[style] = {"reference_cycle": alignment.reference.name, "segment_length": alignment.segment_length,
                      "slack": alignment.slack, "correlation_utw": float(np.mean(before)),
                      "correlation_cotw": float(np.mean(after))}
    return out


@agg_backend()
def _plot_alignment(path, per_style):
    import matplotlib.pyplot as plt

    styles = [s for s, v in per_style.items() if "correlation_cotw" in v]
    x = np.arange(len(styles))
    fig, ax = plt.subplots(figsize=(8, 3.6), constrained_layout=True)
    ax.bar(x - 0.2, [per_style[s]["correlation_utw"] for s in styles], 0.4, label="UTW (length-matched)", color="0.6")
    ax.bar(x + 0.2, [per_style[s]["correlation_cotw"] for s in styles], 0.4, label="CoTW", color="tab:red")
    ax.set_xticks(x, styles, rotation=20)
    ax.set(ylabel="mean correlation with the reference cycle", ylim=(0, 1),
           title="Cycles of each style aligned to their reference (SYNTHETIC walker)")
    ax.legend(loc="lower right")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _write_markdown(path, summary):
    lines = ["# affectlab demo: SYNTHETIC walks (procedural walker, not motion capture)", "",
             f"{summary['walks']} walks, {summary['accepted_cycles']} accepted gait cycles.", "",
             "| style | cycles | accepted | median duration (s) | true period (s) | median closure (% height) "
             "| correlation UTW | correlation CoTW |",
             "|---|---|---|---|---|---|---|---|"]
    for style, s in summary["per_style"].items():
        fmt = (lambda v: "-" if v is None else f"{v:.3f}")
        lines.append(f"| {style} | {s['cycles']} | {s['accepted']} | {fmt(s['median_duration_s'])} | "
                     f"{fmt(s['median_true_period_s'])} | {fmt(s['median_closure_percent'])} | "
                     f"{fmt(s.get('correlation_utw'))} | {fmt(s.get('correlation_cotw'))} |")
    add = summary.get("additivity")
    if add:
        lines += ["", f"Additivity study (SYNTHETIC walker, {add['included_participants']} simulated participants "
                      f"included): offsets C {add['offsets_C']}; report `additivity/report/report.html`."]
    sty = summary.get("style")
    if sty:
        lines += ["", f"Style features (SYNTHETIC walker): extraction {sty['extraction']}; translated clips and "
                      f"their gait measures in `style/` (`measures.md`, figures `*_omega.png`, `*_parts.png`). "
                      f"Synthesis study with 16 simulated participants: largest main-effect p "
                      f"{sty['anova_p_max_main']:.2g}; inversion means {sty['inversion_means']}; report "
                      f"`style/synthesis/report/report.html`."]
    rec = summary.get("recognition")
    if rec:
        lines += ["", f"Recognition of the walker's styles (Table 8.1, neutral against happy and sad, percent "
                      f"correct averaged over parameters and themes): {rec['percent_correct']}; report "
                      f"`recognition/report.html`."]
    lines += ["", "Averages of the CoTW-aligned cycles: `averages/` (BVH, SYNTHETIC); rendered as looping "
              "point-light + stick-figure videos in `stimuli/` (with `manifest.json`, `contact_sheet.png`). "
              "Figures: `cycles.png`, `alignment.png`."]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


@agg_backend()
def _plot(path, rows, example):
    import matplotlib.pyplot as plt

    from motion_core.cycles import gait_signal
    from motion_core.walker import STYLES

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), constrained_layout=True)
    if example is not None:
        clip, cycles = example
        sig = gait_signal(clip, "hip")
        t = np.arange(clip.n_frames) / clip.fps
        axes[0].plot(t, sig, color="0.2", lw=1.2)
        for c in cycles:
            colour = "tab:green" if c.accepted else "tab:red"
            axes[0].axvspan(c.start / clip.fps, c.stop / clip.fps, color=colour, alpha=0.12)
            axes[0].axvline(c.start / clip.fps, color=colour, lw=0.8)
        axes[0].set(xlabel="time (s)", ylabel="sin(hip flexion), left",
                    title=f"{clip.name}: cycles (green accepted, red not)")
    data = [[r["duration_s"] for r in rows if r["style"] == s and r["accepted"]] for s in STYLES]
    axes[1].boxplot(data, tick_labels=STYLES)
    axes[1].set(ylabel="cycle duration (s)", title="Accepted cycle durations by style (SYNTHETIC)")
    axes[1].tick_params(axis="x", rotation=30)
    fig.savefig(path, dpi=110)
    plt.close(fig)
