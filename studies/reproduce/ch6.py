"""Chapter 6: extracting movement, posture and time features (Etemad 2014).

* ``extraction`` - each stylistic input's features against a pool of neutral cycles
  (Eq. 6.14 picks one; :func:`motion_core.style.extract_style`): the cue-rate curves of
  Fig. 6.2, the movement and posture parts of Figs. 6.3-6.4, the mean rates of Fig. 6.6
  with its one-way ANOVAs over DOFs and over inputs, and the time parts of Table 6.3.
  Dataset-1 walks stand in for the thesis's CMU walks (sad and macho, then tired and
  energetic for its drunk and lavish ones, which Bandai lacks), dataset-2's six styles
  for its six Carleton inputs.
* ``speeds`` - Fig. 6.5: one neutral cycle played at four speeds.
* ``translation`` - the inputs' features added to another neutral cycle (6.4.2), with
  gait measures that show whether each moved the way its style does; Tables 6.4-6.5 by
  10 simulated raters whose answers follow the thesis's rates.
"""
from __future__ import annotations

import numpy as np

from .registry import Chapter, Part
from .results import FigureOut, PartResult, Reproduced
from motion_core.infrastructure.docs import fill_doc

#: the thesis's CMU inputs (Table 6.1) and our stand-ins in dataset-1
CMU_INPUTS = ("sad", "masculine", "tired", "energetic")
#: the thesis's six Carleton inputs (Table 6.2: tired/energetic walks, jumps, runs); dataset-2's six styles
CARLETON_INPUTS = ("energetic", "old", "tired", "feminine", "masculine", "young")
WALKER_CARLETON = ("happy", "sad", "tired", "energetic", "feminine", "masculine")
#: Table 6.3 index -> (class, dataset) of the input that stands in for it
TABLE_6_3 = {2: ("sad", "dataset-1"), 3: ("masculine", "dataset-1"), 7: ("tired", "dataset-2"),
             8: ("energetic", "dataset-2")}



def _dataset(ctx, dataset):
    """The dataset to read (the walker has one set of classes)."""
    return dataset if ctx.source.real else "dataset-1"


@fill_doc
def neutral_pool(ctx, dataset):
    """Three neutral cycles to choose from (Eq. 6.14) and another neutral cycle to
    translate onto, as the style benchmark takes them: early cycles of the first neutral
    take, a middle cycle of the last (dataset-1's one take: its fourth cycle).

    Parameters
    ----------
    %(ctx_reproduce)s
    dataset : {"dataset-1", "dataset-2"}
        The Bandai data set (the walker's walks for a synthetic run).

    Returns
    -------
    pool : list of MotionClip
        The three neutral cycles.
    target : MotionClip
        The cycle translated onto.
    """
    from motion_core.cycles import walk_cycles

    walks = ctx.source.walks("neutral", _dataset(ctx, dataset))
    first = walk_cycles(walks[0])
    if len(walks) > 1:
        last = walk_cycles(walks[-1])
        return (first[1:4] if len(first) >= 5 else first[:3]), last[len(last) // 2]
    return first[:3], first[3]


def _inputs(ctx, cls, dataset, *, all_takes: bool):
    """The second accepted cycle of each take of a class (the first is often a start-up)."""
    from motion_core.cycles import walk_cycles

    walks = ctx.source.walks(cls, _dataset(ctx, dataset))
    out = [walk_cycles(w) for w in (walks if all_takes else walks[:1])]
    return [c[1] if len(c) > 1 else c[0] for c in out]


@fill_doc
def run_extraction(ctx, folder) -> PartResult:
    """Chapter 6's extraction: each stylistic input's movement, posture and time features against the neutral pool (Eq. 6.14).

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from motion_core.style import extract_style

    result = PartResult()
    groups = {"cmu": ("dataset-1", CMU_INPUTS),
              "carleton": ("dataset-2", CARLETON_INPUTS if ctx.source.real else WALKER_CARLETON)}
    extracted = {}
    for key, (dataset, classes) in groups.items():
        pool, _ = neutral_pool(ctx, dataset)
        for cls in classes:
            if not ctx.source.has(cls, _dataset(ctx, dataset)):
                continue
            takes = _inputs(ctx, cls, dataset, all_takes=True)
            extracted[(key, cls)] = [extract_style(c, pool) for c in takes[:ctx.pick(1, len(takes))]]
    _time_ratios(ctx, extracted, result)
    _omega_anovas(ctx, extracted, groups, result)
    example = extracted[("cmu", "sad")][0]
    _example_figures(ctx, folder, example, result)
    result.figures.append(FigureOut("fig_6_6", ctx.rel(folder / _omega_figure(extracted, folder)),
                                    "Mean cue rate (± SE over DOFs) of the first take of each input, dataset-1 "
                                    "(stand-ins for the CMU walks) and dataset-2 (for the Carleton inputs).",
                                    synthetic_motion=not ctx.source.real))
    return result


def _time_ratios(ctx, extracted, result) -> None:
    rows = []
    for idx, (cls, dataset) in TABLE_6_3.items():
        group = "cmu" if dataset == "dataset-1" else "carleton"
        feats = extracted.get((group, cls))
        if not feats:
            result.missing[f"t6_3_{idx}"] = f"{ctx.source.label(dataset)} has no {cls} walk"
            continue
        ratios = [f.time_ratio for f in feats]
        result.values[f"t6_3_{idx}"] = Reproduced(float(np.mean(ratios)), data=(
            f"{ctx.source.label(_dataset(ctx, dataset))} {cls} ({len(ratios)} take(s), mean), one gait cycle each"))
    for (group, cls), feats in extracted.items():
        rows.append({"inputs": "dataset-1 (CMU stand-ins)" if group == "cmu" else "dataset-2 (Carleton stand-ins)",
                     "style": cls, "takes": str(len(feats)),
                     "time part m_input/m_neutral (mean, range)": f"{np.mean([f.time_ratio for f in feats]):.2f} "
                     f"({min(f.time_ratio for f in feats):.2f}-{max(f.time_ratio for f in feats):.2f})",
                     "neutral chosen (Eq. 6.14)": feats[0].metadata["neutral"]})
    result.tables["Time parts (Eq. 6.29) of every input"] = rows


def _omega_anovas(ctx, extracted, groups, result) -> None:
    """Fig. 6.6's ANOVAs: per group of inputs, the chosen rate over DOFs (DOFs moving in
    every input) and over inputs (every moving DOF an observation)."""
    from scipy import stats

    for key, (dataset, _) in groups.items():
        feats = [f[0] for (g, _), f in extracted.items() if g == key]
        if len(feats) < 2:
            continue
        data = f"{ctx.source.label(_dataset(ctx, dataset))}: {len(feats)} inputs, first take"
        by_input = [f.omega[np.isfinite(f.omega)] for f in feats]
        f_in = stats.f_oneway(*by_input)
        result.values[f"f6_6_anova_input_{key}"] = Reproduced(
            float(f_in.statistic), data=data, p=float(f_in.pvalue),
            df=(len(by_input) - 1, sum(map(len, by_input)) - len(by_input)))
        table = np.array([f.omega for f in feats])                 # (inputs, DOFs)
        shared = table[:, np.all(np.isfinite(table), axis=0)]
        f_dof = stats.f_oneway(*shared.T)
        result.values[f"f6_6_anova_dof_{key}"] = Reproduced(
            float(f_dof.statistic), data=data, p=float(f_dof.pvalue),
            df=(shared.shape[1] - 1, shared.size - shared.shape[1]))


def _example_figures(ctx, folder, features, result) -> None:
    from motion_core.preparation import unwrap_angles
    from motion_core.style.plots import main_feature_dofs, plot_omega, plot_parts

    name = features.metadata["stylistic"]
    syn = not ctx.source.real
    plot_omega(features.curves, folder / "fig_6_2.png")
    result.figures.append(FigureOut("fig_6_2", ctx.rel(folder / "fig_6_2.png"),
                                    f"Correlation with the warped neutral against the cue rate for the DOFs of "
                                    f"{name} that vary most; dots mark each DOF's chosen rate.", synthetic_motion=syn))
    # the stylistic input's own values (the features were extracted on its unwrapped angles)
    plot_parts(features, unwrap_angles(_input_clip(ctx)).values, folder / "fig_6_3_6_4.png")
    d = main_feature_dofs(features, 1)[0]
    result.values["f6_3_omega"] = Reproduced(float(features.omega[d]), data=f"{name}, {features.dof_names[d]}")
    parts = ctx.rel(folder / "fig_6_3_6_4.png")
    result.figures.append(FigureOut("fig_6_3", parts, f"Left column: the input, the warped neutral and the cue spline "
                                    f"(the rate in the legend; {features.dof_names[d]} at "
                                    f"{features.omega[d]:.1f} Hz on top); right: the movement part, input minus "
                                    f"spline (Eq. 6.25).", synthetic_motion=syn))
    result.figures.append(FigureOut("fig_6_4", parts, "Right column, purple: the posture part, the spline's mean "
                                    "offset from the neutral per inter-cue segment smoothed with p = 0.01 (Eqs. "
                                    "6.27-6.28).", synthetic_motion=syn))


def _input_clip(ctx):
    """The example input of Figs. 6.2-6.4 (the first dataset-1 sad take's second cycle)."""
    return _inputs(ctx, "sad", "dataset-1", all_takes=False)[0]


def _omega_figure(extracted, folder) -> str:
    from analysis.plotting import report_style, save_figure

    labels, means, ses, colours = [], [], [], []
    for (group, cls), feats in extracted.items():
        om = feats[0].omega[np.isfinite(feats[0].omega)]
        labels.append(f"{cls}\n({'CMU' if group == 'cmu' else 'Carleton'})")
        means.append(om.mean())
        ses.append(om.std(ddof=1) / np.sqrt(len(om)))
        colours.append("tab:blue" if group == "cmu" else "tab:orange")
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(8, 3.8), constrained_layout=True)
        ax.bar(range(len(means)), means, yerr=ses, capsize=3, color=colours)
        ax.set_xticks(range(len(means)), labels, fontsize=8)
        ax.set(ylabel="mean chosen cue rate omega (Hz, ± SE)", title="Cue rate per input (cf. Fig. 6.6): blue "
               "the stand-ins for the CMU walks, orange for the Carleton inputs")
        return save_figure(fig, folder, "fig_6_6", synthetic=False)


# -- Fig. 6.5 --------------------------------------------------------------------------------
@fill_doc
def run_speeds(ctx, folder) -> PartResult:
    """Fig. 6.5: the time features extracted from the neutral cycle played at other speeds.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from analysis.plotting import report_style, save_figure
    from motion_core.style import extract_style
    from motion_core.warping import utw

    pool, _ = neutral_pool(ctx, "dataset-1")
    base = pool[0]
    d = int(np.argmax(base.values.var(axis=0) * base.skeleton.rotation_mask))
    runs = []
    for factor in (0.75, 1.0, 1.25, 1.5):
        m = int(round(base.n_frames * factor))
        clip = base.with_values(utw(base.values, m), name=f"{base.name} x{factor:g}")
        runs.append((factor, clip, extract_style(clip, [base]).time_ratio))
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(7, 3.6), constrained_layout=True)
        for factor, clip, ratio in runs:
            ax.plot(np.arange(clip.n_frames) / clip.fps, clip.values[:, d], label=f"played x{factor:g}: "
                    f"Phi_temporal = {ratio:.2f}")
        ax.set(xlabel="time (s)", ylabel=f"{base.dof_names[d]} (deg)",
               title="The time part of one neutral cycle played at four speeds (cf. Fig. 6.5)")
        ax.legend(fontsize=8)
        name = save_figure(fig, folder, "fig_6_5", synthetic=False)
    result = PartResult()
    result.figures.append(FigureOut("fig_6_5", ctx.rel(folder / name), "Stretched by UTW to 0.75-1.5 times its "
                                    "length, the cycle's extracted time part (Eq. 6.29) is the stretch itself.",
                                    synthetic_motion=not ctx.source.real))
    return result


# -- Tables 6.4-6.5 --------------------------------------------------------------------------
#: Table 6.4/6.5 rows reproduced: (value-id prefix, our class, dataset, the thesis's row label)
TRANSLATED = (("t6_4", "sad", "dataset-1", "sad"), ("t6_4", "masculine", "dataset-1", "macho"),
              ("t6_5", "tired", "dataset-2", "wtired"), ("t6_5", "energetic", "dataset-2", "wenergetic"))


@fill_doc
def run_translation(ctx, folder) -> PartResult:
    """Chapter 6's translations: the extracted styles added to another neutral cycle, and their gait measures beside the thesis's.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from motion_core.style import extract_style, gait_measures, translate_style

    from .published import load_published

    result, rows = PartResult(), []
    for table, cls, dataset, label in TRANSLATED:
        pool, target = neutral_pool(ctx, dataset)
        source = _inputs(ctx, cls, dataset, all_takes=False)[0]
        out = translate_style(extract_style(source, pool), target)
        t, s, o = gait_measures(target), gait_measures(source), gait_measures(out)
        agree = [k for k in t if np.sign(o[k] - t[k]) == np.sign(s[k] - t[k])]
        rows.append({"style": cls, "input": source.name, "translated onto": target.name,
                     "measures moved the style's way": f"{len(agree)} of {len(t)} ({', '.join(agree)})"})
    result.tables["Translations (6.4.2): gait measures of the translation against the neutral target"] = rows
    published = load_published()
    n = int(published.value("ch6_raters").value)
    _simulated_recognition(published, n, ctx, result)
    return result


def _simulated_recognition(published, n, ctx, result) -> None:
    """Tables 6.4-6.5 answered by ``n`` raters whose choices follow the thesis's rows."""
    from studies.simulation import confusion_choices

    rng = np.random.default_rng([ctx.seed, 6])
    data = f"simulated raters ({n}); the translations come from {ctx.source.label()}"
    result.values["ch6_raters"] = Reproduced(n, data=data, simulated=True)
    for table, cls, dataset, label in TRANSLATED:
        keys = [v.id for v in published.chapter(6).values if v.id.startswith(f"{table}_{label}_")]
        row = {k.rsplit("_", 1)[1]: published.value(k).value for k in keys}
        row.setdefault("other", 0.0)
        row["other"] = max(0.0, 1.0 - sum(v for k, v in row.items() if k != "other"))
        answers = confusion_choices({label: row}, n, rng)
        for k in keys:
            named = k.rsplit("_", 1)[1]
            result.values[k] = Reproduced(sum(a[label] == named for a in answers) / n, data=data, simulated=True)


CHAPTER = Chapter(6, (
    Part("extraction", run_extraction,
         lambda ctx: ctx.source.data_files(("neutral", *CMU_INPUTS, *CARLETON_INPUTS)), "Figs. 6.2-6.4, 6.6, Table 6.3"),
    Part("speeds", run_speeds, lambda ctx: ctx.source.data_files(("neutral",), ("dataset-1",)), "Fig. 6.5"),
    Part("translation", run_translation, lambda ctx: ctx.source.data_files(("neutral", "sad", "masculine", "tired",
                                                                          "energetic")), "Tables 6.4-6.5"),
))
