"""Figures of the additivity study (after Etemad 2014, Figs. 5.5-5.9 and Table 5.2).

One function per figure; each draws with :func:`analysis.plotting.report_style`, titles
the figure in words, labels both axes, and returns the PNG's file name (an SVG is
written beside it). ``synthetic`` adds the simulated-data footer.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.additivity.model import SPECIAL, AdditivityFit, condition_order, limb_conditions
from analysis.plotting import report_style, save_figure
from motion_core.infrastructure.docs import fill_doc

REGIONS_LABEL = "regions with affective motion (H head, T torso, A arms, L legs)"
COMBINATION_LABEL = "multi-region condition (H head, T torso, A arms, L legs)"


@fill_doc
def figure_5_5(means: pd.DataFrame, folder, *, synthetic: bool) -> str:
    """Mean normalized rating (± SE) of every region combination, one bar per class.

    Parameters
    ----------
    means : pandas.DataFrame
        The condition means (:func:`~analysis.additivity.model.condition_means`).
    %(folder_figure)s
    %(synthetic)s
    """
    limb = means[~means["condition"].isin(SPECIAL)]
    order = condition_order(limb["condition"].unique())
    classes = sorted(limb["class"].unique())
    width = 0.8 / len(classes)
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(10, 3.8), constrained_layout=True)
        for k, cls in enumerate(classes):
            m = limb[limb["class"] == cls].set_index("condition").reindex(order)
            ax.bar(np.arange(len(order)) + (k - (len(classes) - 1) / 2) * width, m["mean"], width,
                   yerr=m["se"], capsize=2, label=cls)
        ax.set_xticks(range(len(order)), order)
        ax.set(xlabel=REGIONS_LABEL, ylabel="normalized rating (mean ± SE)", ylim=(0, 1.1),
               title="Perceived affect for each combination of affective regions (cf. Etemad 2014, Fig. 5.5)")
        ax.legend(title="class rated")
        return save_figure(fig, folder, "fig5_5_conditions", synthetic=synthetic)


@fill_doc
def figure_5_6(norm: pd.DataFrame, folder, *, synthetic: bool) -> str:
    """Mean normalized rating (± SE over participants) by number of affective regions.

    Parameters
    ----------
    %(norm_additivity)s
    %(folder_figure)s
    %(synthetic)s
    """
    by_n = limb_conditions(norm).groupby(["class", "participant_id", "n_limbs"], as_index=False)["normalized"].mean()
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(5.2, 3.8), constrained_layout=True)
        for cls, d in by_n.groupby("class"):
            g = d.groupby("n_limbs")["normalized"]
            ax.errorbar(g.mean().index, g.mean(), yerr=g.std() / np.sqrt(g.count()), marker="o", capsize=3,
                        label=cls)
        ax.set(xlabel="number of regions with affective motion", ylabel="normalized rating (mean ± SE)",
               xticks=sorted(by_n["n_limbs"].unique()), ylim=(0, 1))
        ax.set_title("Perceived affect rises with the number of\naffective regions (cf. Etemad 2014, Fig. 5.6)")
        ax.legend(title="class rated")
        return save_figure(fig, folder, "fig5_6_number_of_limbs", synthetic=synthetic)


@fill_doc
def figure_5_7(fit: AdditivityFit, capped: AdditivityFit, folder, *, synthetic: bool) -> str:
    """Per class: perceived and calculated (sum, and capped at 1) rating of every
    multi-region condition.

    Parameters
    ----------
    %(fit_capped_additivity)s
    %(folder_figure)s
    %(synthetic)s
    """
    classes = sorted(fit.conditions["class"].unique())
    with report_style() as plt:
        fig, axes = plt.subplots(1, len(classes), figsize=(5.2 * len(classes), 3.9), constrained_layout=True,
                                 squeeze=False, sharey=True)
        for ax, cls in zip(axes[0], classes):
            t = fit.conditions[fit.conditions["class"] == cls].set_index("condition")
            t = t.reindex(condition_order(t.index))
            tc = capped.conditions[capped.conditions["class"] == cls].set_index("condition").reindex(t.index)
            x = np.arange(len(t))
            ax.errorbar(x, t["perceived"], yerr=t["perceived_se"], marker="o", capsize=2, label="perceived")
            ax.errorbar(x, t["predicted"], yerr=t["predicted_se"], marker="s", capsize=2,
                        label="calculated (sum of single regions)")
            ax.plot(x, tc["predicted"], "k:", label="calculated, capped at 1")
            ax.set_xticks(x, t.index)
            ax.set(title=f"{cls}", xlabel=COMBINATION_LABEL, ylabel="normalized rating (mean ± SE)")
            ax.legend(fontsize=7)
        fig.suptitle("Perceived and calculated ratings of multi-region stimuli (cf. Etemad 2014, Fig. 5.7)")
        return save_figure(fig, folder, "fig5_7_perceived_vs_calculated", synthetic=synthetic)


def _fit_label(row, what: str) -> str:
    if not np.isfinite(row["slope"]):
        return f"{row['class']}{what}: no fit"
    sign = "−" if row["intercept"] < 0 else "+"
    return f"{row['class']}{what}: {row['slope']:.2f}x {sign} {abs(row['intercept']):.2f}, ρ = {row['rho']:.2f}"


@fill_doc
def figure_5_8(fit: AdditivityFit, capped: AdditivityFit, folder, *, synthetic: bool) -> str:
    """Perceived against calculated ratings with the linear fits; where capping at 1
    changes a class's calculated ratings (sad, in the thesis), the capped points and
    fit are drawn too (hollow markers, dashed line).

    Parameters
    ----------
    %(fit_capped_additivity)s
    %(folder_figure)s
    %(synthetic)s
    """
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(6.4, 5.2), constrained_layout=True)
        for k, (cls, t) in enumerate(fit.conditions.groupby("class")):
            colour = f"C{k}"
            _points_and_line(ax, t, fit.classes.set_index("class").loc[cls], colour, "o", "-", "")
            tc = capped.conditions[capped.conditions["class"] == cls]
            changed = ~np.isclose(tc["predicted"].to_numpy(), t["predicted"].to_numpy())
            if changed.any():
                _points_and_line(ax, tc, capped.classes.set_index("class").loc[cls], colour, "o", "--",
                                 " (capped at 1)", hollow=changed)
        top = max(1.0, float(fit.conditions["predicted"].max()) + 0.05)
        ax.plot([0, top], [0, top], color="0.6", lw=0.8, ls=":", label="perceived = calculated")
        ax.set(xlabel="calculated rating (sum of single-region means)", ylabel="perceived rating (mean)",
               xlim=(0, top), ylim=(0, 1.05))
        ax.set_title("Perceived against calculated affect of multi-region stimuli,\nwith linear fits "
                     "(cf. Etemad 2014, Fig. 5.8)")
        ax.legend(fontsize=7, loc="upper left")
        return save_figure(fig, folder, "fig5_8_regression", synthetic=synthetic)


def _points_and_line(ax, t, row, colour, marker, style, what, *, hollow=None):
    """Scatter ``t`` (only the ``hollow`` mask's points, hollow, when given) and its fit line."""
    row = dict(row, **{"class": t["class"].iloc[0]})
    if hollow is None:
        ax.scatter(t["predicted"], t["perceived"], marker=marker, s=28, color=colour)
    else:
        ax.scatter(t["predicted"][hollow], t["perceived"][hollow], marker=marker, s=40, edgecolors=colour,
                   facecolors="none", linewidths=1.2)
    xs = np.linspace(t["predicted"].min(), t["predicted"].max(), 10)
    if np.isfinite(row["slope"]):
        ax.plot(xs, row["slope"] * xs + row["intercept"], color=colour, ls=style, label=_fit_label(row, what))


@fill_doc
def figure_5_9(fit: AdditivityFit, capped: AdditivityFit, folder, *, synthetic: bool) -> str:
    """Calculated minus perceived rating per condition and the average offset C
    (dashed), per class; capped values too where capping changes them.

    Parameters
    ----------
    %(fit_capped_additivity)s
    %(folder_figure)s
    %(synthetic)s
    """
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(8.5, 3.9), constrained_layout=True)
        for k, (cls, t) in enumerate(fit.conditions.groupby("class")):
            tc = capped.conditions[capped.conditions["class"] == cls]
            versions = [(t, fit, "", "o")] + ([(tc, capped, " (capped at 1)", "s")]
                                             if not np.allclose(tc["predicted"], t["predicted"]) else [])
            for data, which, what, marker in versions:
                d = data.set_index("condition")
                d = d.reindex(condition_order(d.index))
                C = which.classes.set_index("class").loc[cls, "C"]
                ax.plot(d.index, d["difference"], marker=marker, color=f"C{k}", mfc="none" if what else f"C{k}",
                        ls=":" if what else "-", label=f"{cls}{what}: C = {C:.3f}")
                ax.axhline(C, color=f"C{k}", ls="--", lw=1)
        ax.axhline(0, color="0.5", lw=0.8)
        ax.set(xlabel=COMBINATION_LABEL, ylabel="calculated − perceived rating",
               title="Differences between calculated and perceived ratings; dashed: average offset C "
                     "(cf. Etemad 2014, Fig. 5.9)")
        ax.legend(fontsize=7)
        return save_figure(fig, folder, "fig5_9_offsets", synthetic=synthetic)


@fill_doc
def validation_figure(table: pd.DataFrame, folder, *, synthetic: bool) -> str:
    """Table 5.2 as a heat map: percent of answers naming each class per walk shown.

    Parameters
    ----------
    table : pandas.DataFrame
        Table 5.2 (:func:`~analysis.additivity.model.validation_table`): ``sequence`` and one
        column of percentages per class named.
    %(folder_figure)s
    %(synthetic)s
    """
    import seaborn as sns

    data = table.set_index("sequence")
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(1.6 + 0.9 * data.shape[1], 1.4 + 0.6 * data.shape[0]),
                               constrained_layout=True)
        sns.heatmap(data, annot=True, fmt=".1f", cmap="Blues", vmin=0, vmax=100, cbar=False, ax=ax)
        ax.set(title="Validation: percent of answers naming\neach class (cf. Etemad 2014, Table 5.2)",
               xlabel="class named by the participant", ylabel="average walk shown")
        return save_figure(fig, folder, "table5_2_validation", synthetic=synthetic)
