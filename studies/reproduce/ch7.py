"""Chapter 7: expert-driven perceptual shortcuts (Etemad 2014).

* ``rbf`` - Table 7.1's RMSE, Figs. 7.4-7.5: each style's secondary features (its first
  cycle CoTW-aligned onto a neutral cycle, minus the neutral) fitted by M Gaussian RBFs
  (:func:`motion_core.style.rmse_curve`); the share of 5 raters recognising the refitted
  walks is simulated at the thesis's rates.
* ``experts`` - 11 simulated experts (:mod:`studies.editor.simulate`) edit the neutral
  average in the editor's own session store, and the editor's aggregation (Eq. 7.5,
  :func:`studies.editor.aggregate.aggregate_sessions`) gives Table 7.4, Table 7.3, Fig.
  7.8 and Fig. 7.10. The experts use Table 7.4's entries (the thesis publishes no RBF
  parameters) and edit other DOFs with Table 7.3's posture shares.
* ``synthesis`` - Table 7.5, Figs. 7.12 and 7.14, Table 7.2: simulated studies of 16
  raters whose effects of weight and number of features are set from Table 7.5's F
  values (:func:`calibrated_observer`).
"""
from __future__ import annotations

import shutil

import numpy as np

from .registry import Chapter, Part
from .results import FigureOut, PartResult, Reproduced, summarise
from motion_core.infrastructure.docs import fill_doc

THEMES = ("happy", "sad", "energetic", "tired", "feminine", "masculine")
KS, WS = (1, 4, 7, 10), (0.4, 0.7, 1.0, 1.3)        # 7.6.4
SCALE = (1, 7)
#: cap on the joint refinement of an RBF fit (motion_core.style.rbf.decompose): with 7-8
#: RBFs on a 30-40 frame cycle the refinement can take over a thousand steps for a gain
#: below the second decimal
MAX_NFEV = 200



# -- Table 7.1, Figs. 7.4-7.5 ----------------------------------------------------------------
@fill_doc
def run_rbf(ctx, folder) -> PartResult:
    """Table 7.1 and Figs. 7.4-7.5: the RBF fit of each theme's feature differences (error against the number of neurons).

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from motion_core.cycles import walk_cycles
    from motion_core.style import rmse_curve
    from motion_core.style.rbf import aligned_difference

    from .published import load_published

    neutral = walk_cycles(ctx.source.walks("neutral")[0])[0]
    Ms = ctx.pick((1, 3, 5, 7), tuple(range(1, 9)))
    curves, example = {}, None
    for theme in THEMES:
        sf, names = aligned_difference(walk_cycles(ctx.source.walks(theme)[0])[0], neutral)
        if ctx.quick:   # the 6 DOFs the style moves most
            top = np.argsort(np.ptp(sf, axis=0))[::-1][:6]
            sf, names = sf[:, top], [names[k] for k in top]
        curves[theme] = rmse_curve(sf, Ms, max_nfev=MAX_NFEV)
        if theme == "energetic":
            example = (sf, names)
    data = f"{ctx.source.label('dataset-1')}: first cycle of each style's first take onto a neutral cycle"
    result = PartResult()
    for M in (1, 3, 5, 7):
        for theme in THEMES:
            result.values[f"t7_1_rmse_{theme}_m{M}"] = Reproduced(curves[theme][M], data=data)
        result.values[f"t7_1_rmse_average_m{M}"] = Reproduced(float(np.mean([curves[t][M] for t in THEMES])), data=data)
    _recognition_of_refits(load_published(), ctx, result)
    syn = not ctx.source.real
    result.figures.append(FigureOut("fig_7_4", ctx.rel(folder / _example_figure(*example, folder)),
                                    "The two energetic (active) feature trajectories with the largest range and "
                                    "their least-squares fits by 5 Gaussian RBFs.", synthetic_motion=syn))
    result.figures.append(FigureOut("fig_7_5", ctx.rel(folder / _rmse_figure(curves, folder)),
                                    "Mean RMSE per DOF against the number of RBFs per style, the average in black, "
                                    "the thesis's averages (Table 7.1) as crosses.", synthetic_motion=syn))
    return result


def _recognition_of_refits(published, ctx, result) -> None:
    """Table 7.1's 'perc.' columns: 5 simulated raters per walk at the thesis's rates."""
    from studies.simulation import confusion_choices

    rng = np.random.default_rng([ctx.seed, 71])
    data = "simulated raters (5 per walk) at the thesis's rates"
    for M in (1, 3, 5, 7):
        shares = []
        for theme in THEMES:
            p = published.value(f"t7_1_perc_{theme}_m{M}").value
            answers = confusion_choices({theme: {"right": p, "wrong": 1 - p}}, 5, rng)
            shares.append(sum(a[theme] == "right" for a in answers) / 5)
            result.values[f"t7_1_perc_{theme}_m{M}"] = Reproduced(shares[-1], data=data, simulated=True)
        result.values[f"t7_1_perc_average_m{M}"] = Reproduced(float(np.mean(shares)), data=data, simulated=True)


def _example_figure(sf, names, folder) -> str:
    from analysis.plotting import report_style, save_figure
    from motion_core.style.rbf import cycle_time, decompose

    dofs = list(np.argsort(np.ptp(sf, axis=0))[::-1][:2])
    with report_style() as plt:
        fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), constrained_layout=True)
        for ax, d in zip(axes, dofs):
            t = cycle_time(len(sf))
            rbfs, rmse = decompose(sf[:, d], 5)
            ax.plot(t, sf[:, d], color="black", lw=1.6, label="feature (style - neutral)")
            ax.plot(t, sum(r(t) for r in rbfs), color="tab:red", lw=1.4, ls="--", label=f"5 RBFs (RMSE {rmse:.2f} deg)")
            for r in rbfs:
                ax.plot(t, r(t), color="tab:red", lw=0.6, alpha=0.5)
            ax.set(xlabel="cycle time", ylabel=f"{names[d]} (deg)")
            ax.legend(fontsize=7)
        fig.suptitle("Energetic features approximated by 5 Gaussian RBFs (cf. Fig. 7.4)")
        return save_figure(fig, folder, "fig_7_4", synthetic=False)


def _rmse_figure(curves, folder) -> str:
    from analysis.plotting import report_style, save_figure

    from .published import load_published

    pub = load_published()
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(6.6, 4.0), constrained_layout=True)
        for theme, curve in curves.items():
            ax.plot(list(curve), list(curve.values()), marker="o", ms=3, lw=1, label=theme)
        Ms = list(next(iter(curves.values())))
        ax.plot(Ms, [np.mean([c[M] for c in curves.values()]) for M in Ms], color="black", lw=2.2, label="average")
        ax.plot((1, 3, 5, 7), [pub.value(f"t7_1_rmse_average_m{M}").value for M in (1, 3, 5, 7)], "kx", ms=9, mew=2,
                label="thesis average (Table 7.1)")
        ax.set(xlabel="number of RBFs M", ylabel="mean RMSE per DOF (deg)",
               title="RBF fits of the secondary features (cf. Fig. 7.5)")
        ax.legend(fontsize=7, ncol=2)
        return save_figure(fig, folder, "fig_7_5", synthetic=False)


# -- Tables 7.3-7.4, Figs. 7.8 and 7.10 ------------------------------------------------------
@fill_doc
def run_experts(ctx, folder) -> PartResult:
    """Tables 7.3-7.4 and Figs. 7.8, 7.10: simulated experts' sessions in the feature editor, aggregated by Eq. 7.5.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from motion_core import write_bvh
    from motion_core.alignment import average_cycles
    from studies.editor.aggregate import aggregate_sessions
    from studies.editor.simulate import ExpertModel, simulate_expert_sessions

    from .published import load_published

    published = load_published()
    neutral = average_cycles(ctx.source.cycles("neutral", 16), name="average_neutral")
    for sub in ("sessions", "aggregated"):          # a recomputed part starts afresh
        shutil.rmtree(folder / sub, ignore_errors=True)
    write_bvh(neutral, folder / "neutral.bvh")
    model = ExpertModel(extra_posture={t: published.value(f"t7_3_posture_{t}").value / 100 for t in THEMES})
    n = int(published.value("ch7_experts").value)
    simulate_expert_sessions(folder / "neutral.bvh", folder / "sessions", n, model=model, seed=ctx.seed)
    agg = aggregate_sessions(folder / "sessions", folder / "aggregated")
    data = f"{n} simulated experts on the neutral average of {ctx.source.label('dataset-1')}"
    result = PartResult()
    result.values["ch7_experts"] = Reproduced(n, data=data, simulated=True)
    _table_7_3(agg, data, result)
    _table_7_4(agg, neutral, published, data, result)
    _figure_7_8(ctx, folder, agg, data, result)
    result.figures.append(FigureOut("fig_7_10", ctx.rel(folder / _figure_7_10(agg.table, folder)),
                                    "Peak of each top-ten averaged feature (degrees, divided by the largest), the "
                                    "number its shape type (Fig. 7.9: 1 tilt, 2-4 swings).", simulated=True,
                                    synthetic_motion=not ctx.source.real))
    result.notes.append(f"Simulated experts: {n} experts edited in affectlab's editor session store "
                        f"(ch7/experts/sessions) and were aggregated by the editor's Eq. 7.5 "
                        f"(ch7/experts/aggregated: table_7_4.csv/.md, feature sets per theme).")
    return result


def _table_7_3(agg, data, result) -> None:
    from motion_core.style import posture_movement_share

    for theme in THEMES:
        share = posture_movement_share(agg.sets[theme])
        result.values[f"t7_3_posture_{theme}"] = Reproduced(share["posture_pct"], data=data, simulated=True)
        result.values[f"t7_3_movement_{theme}"] = Reproduced(share["movement_pct"], data=data, simulated=True)


def _table_7_4(agg, neutral, published, data, result) -> None:
    """How many of the thesis's top ten entries per theme the aggregated top ten holds
    (an entry is found when one of its DOFs is among the top ten's)."""
    from motion_core.style.themes import TABLE_7_4, default_feature_set

    rows = []
    for theme in THEMES:
        default = default_feature_set(theme, neutral)
        dofs_of = {}
        for f in default.features:
            dofs_of.setdefault(f.label, set()).add(f.dof)
        ours = agg.table[agg.table["theme"] == theme].sort_values("rank").head(10)
        top = set(" ".join(ours["dofs"]).split())
        found = sum(bool(dofs_of.get(entry[0], set()) & top) for entry in TABLE_7_4[theme])
        result.values[f"t7_4_{theme}"] = Reproduced(found, data=data, simulated=True)
        for k, (entry, r) in enumerate(zip(TABLE_7_4[theme], ours.itertuples()), 1):
            rows.append({"theme": theme, "rank": str(k), "published (Table 7.4)": entry[0],
                         "reproduced (aggregated)": r.entry, "experts": f"{r.experts} of {len(agg.experts.get(theme, []))}"})
    result.tables["Table 7.4: the thesis's top ten beside the aggregated simulated experts' top ten"] = rows


def _figure_7_8(ctx, folder, agg, data, result) -> None:
    from scipy import stats

    from analysis.plotting import report_style, save_figure
    from studies.editor.aggregate import BODY_PARTS

    parts = agg.body_parts[agg.body_parts["body_part"].isin(BODY_PARTS)]
    wide = parts.pivot(index="body_part", columns="theme", values="experts").reindex(index=list(BODY_PARTS),
                                                                                        columns=list(THEMES))
    for key, groups in (("parts", [r.to_numpy(float) for _, r in wide.iterrows()]),
                        ("themes", [c.to_numpy(float) for _, c in wide.items()])):
        f = stats.f_oneway(*groups)
        result.values[f"f7_8_anova_{key}"] = Reproduced(float(f.statistic), data=data, simulated=True,
                                                        df=(len(groups) - 1, wide.size - len(groups)), p=float(f.pvalue))
    result.values["f7_8_sad_shoulders"] = Reproduced(float(wide.loc["shoulders", "sad"]), data=data, simulated=True)
    result.values["f7_8_sad_neck"] = Reproduced(float(wide.loc["neck", "sad"]), data=data, simulated=True)
    with report_style() as plt:
        fig, axes = plt.subplots(2, 3, figsize=(12, 6.2), sharey=True, constrained_layout=True)
        for ax, theme in zip(axes.flat, THEMES):
            ax.bar(range(len(BODY_PARTS)), wide[theme], color="#3b6ea8")
            ax.set_xticks(range(len(BODY_PARTS)), BODY_PARTS, rotation=55, ha="right", fontsize=8)
            ax.set_title(theme)
        for ax in axes[:, 0]:
            ax.set_ylabel("experts who modified it")
        fig.suptitle("Experts who modified each body part (cf. Fig. 7.8)")
        name = save_figure(fig, folder, "fig_7_8", synthetic=True)
    result.figures.append(FigureOut("fig_7_8", ctx.rel(folder / name), f"Per theme, how many of the {data} "
                                    "edited each body part.", simulated=True, synthetic_motion=not ctx.source.real))


def _figure_7_10(table, folder) -> str:
    from analysis.plotting import report_style, save_figure

    top = table[table["rank"] <= 10]
    peak = top.pivot(index="rank", columns="theme", values="peak_deg").reindex(columns=list(THEMES))
    shape = top.pivot(index="rank", columns="theme", values="shape").reindex(columns=list(THEMES))
    norm = peak / np.nanmax(peak.to_numpy())
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(7, 5.2), constrained_layout=True)
        im = ax.imshow(norm.to_numpy(), cmap="viridis", vmin=0, vmax=1, aspect="auto")
        for (i, j), v in np.ndenumerate(shape.to_numpy()):
            if np.isfinite(v):
                ax.text(j, i, f"{int(v)}", ha="center", va="center", color="white" if norm.to_numpy()[i, j] < 0.5
                        else "black", fontsize=9)
        ax.set_xticks(range(len(THEMES)), THEMES)
        ax.set_yticks(range(len(peak)), [f"{r}" for r in peak.index])
        ax.grid(False)
        ax.set(xlabel="theme", ylabel="rank of the feature", title="Normalised peak of the top ten features, "
               "numbers the shape type (cf. Fig. 7.10)")
        fig.colorbar(im, ax=ax, label="peak / largest peak")
        return save_figure(fig, folder, "fig_7_10", synthetic=True)


# -- Table 7.5, Figs. 7.12 and 7.14, Table 7.2 -----------------------------------------------
@fill_doc
def calibrated_observer(published, *, noise: float = 0.6, person_sd: float = 0.05, base: float = 0.05):
    """A :class:`~studies.style.simulate.StyleObserver` whose per-theme slopes of w and k
    give Table 7.5's F values in expectation: for ``L`` levels of ``n_l`` ratings each,
    ``F - 1 ~ n_l * sum_l (mu_l - mu)^2 / ((L - 1) * s^2)`` with the level means ``mu_l =
    (hi - lo) * slope * x_l`` and ``s^2`` the variance of one rating (noise, the person's
    offset and rounding).

    Parameters
    ----------
    %(published)s
    noise : float, default 0.6
        The SD of one rating's noise, rating-scale units.
    person_sd : float, default 0.05
        The SD of a rater's own offset, on the 0..1 level (before it is mapped to the scale).
    base : float, default 0.05
        The level at w = 0 and k = 0, on 0..1 (mapped to the scale).
    """
    from studies.style.simulate import StyleObserver

    n = int(published.value("ch7_raters").value)
    span = SCALE[1] - SCALE[0]
    s2 = noise ** 2 + (person_sd * span) ** 2 + 1 / 12
    slopes = {}
    for theme in THEMES:
        own = {}
        for key, levels, n_l in (("w", np.asarray(WS), n * len(KS)), ("k", np.asarray(KS) / max(KS), n * len(WS))):
            F = published.value(f"t7_5_{theme}_{key}").value
            spread = ((levels - levels.mean()) ** 2).sum()
            own[f"slope_{key}"] = float(np.sqrt(max(F - 1, 0) * (len(levels) - 1) * s2 / (n_l * spread)) / span)
        slopes[theme] = own
    return StyleObserver(base=base, noise=noise, person_sd=person_sd, themes=slopes)


@fill_doc
def run_synthesis(ctx, folder) -> PartResult:
    """Table 7.5, Figs. 7.12 and 7.14 and Table 7.2: simulated synthesis and inversion studies of the calibrated observer (:func:`calibrated_observer`).

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from analysis.style.tables import cell_means, inversion_summary, weight_feature_anova
    from analysis.style.figures import figure_7_12, figure_7_14
    from studies.style.simulate import simulate_inversion_ratings, simulate_style_ratings

    from .published import load_published

    published = load_published()
    model = calibrated_observer(published)
    n = int(published.value("ch7_raters").value)
    studies = ctx.pick(10, 200)
    rng = np.random.default_rng([ctx.seed, 7])
    collected, first = {}, None
    for _ in range(studies):
        ratings = simulate_style_ratings(model, THEMES, KS, WS, n, rng, scale=SCALE)
        first = first if first is not None else ratings
        for r in weight_feature_anova(ratings, designs=("between",)).itertuples():
            key = f"t7_5_{r.theme}_{ {'weight': 'w', 'features': 'k', 'interaction': 'wk'}[r.effect] }"
            collected.setdefault(key, ([], (int(r.df1), int(r.df2))))[0].append(float(r.F))
    data = f"simulated raters ({studies} studies of {n})"
    result = PartResult()
    for key, (vals, df) in collected.items():
        result.values[key] = summarise(vals, data, df=df)
    result.values["ch7_raters"] = Reproduced(n, data=data, simulated=True)
    inversion = inversion_summary(simulate_inversion_ratings(model, THEMES, n, rng))
    result.figures.append(FigureOut("fig_7_12", ctx.rel(folder / figure_7_12(cell_means(first), folder, synthetic=True)),
                                    "Mean rating (± SE) by weight (top) and by number of features (bottom) per "
                                    "theme, one simulated study.", simulated=True))
    result.figures.append(FigureOut("fig_7_14", ctx.rel(folder / figure_7_14(inversion, folder, synthetic=True)),
                                    "Mean rating of walks synthesised with w = -0.7 on the -7..+7 scale, one "
                                    "simulated study (strengths of the opposite theme are the observer's: the "
                                    "thesis prints no means).", simulated=True))
    _validation(published, n, rng, result)
    result.notes.append(f"Simulated raters: rating = base + slope_w(theme) w + slope_k(theme) k / 10 + person + "
                        f"noise, slopes set so each theme's F of w and of k comes out as in Table 7.5 on average "
                        f"(no interaction, as the thesis found); noise {model.noise} scale points.")
    return result


def _validation(published, n, rng, result) -> None:
    """Table 7.2: the neutral input named by ``n`` simulated raters at the thesis's rates."""
    from studies.simulation import confusion_choices

    classes = ("neutral", *THEMES)
    row = {c: published.value(f"t7_2_{c}").value / 100 for c in classes}
    answers = confusion_choices({"neutral": row}, n, rng)
    for c in classes:
        result.values[f"t7_2_{c}"] = Reproduced(100 * sum(a["neutral"] == c for a in answers) / n,
                                                data=f"simulated raters ({n}) at the thesis's rates", simulated=True)


CHAPTER = Chapter(7, (
    Part("rbf", run_rbf, lambda ctx: ctx.source.data_files(("neutral", *THEMES), ("dataset-1",)), "Table 7.1, Figs. 7.4-7.5"),
    Part("experts", run_experts, lambda ctx: ctx.source.data_files(("neutral",), ("dataset-1",)),
         "Tables 7.3-7.4, Figs. 7.8, 7.10"),
    Part("synthesis", run_synthesis, title="Table 7.5, Figs. 7.12, 7.14, Table 7.2"),
))
