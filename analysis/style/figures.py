"""Figures of the style studies (after Etemad 2014, Figs. 7.12 and 7.14, Tables 6.4-6.5).

One function per figure; each draws with :func:`analysis.plotting.report_style`, titles
the figure in words, labels both axes and returns the PNG's file name.
"""
from __future__ import annotations

import pandas as pd

from analysis.plotting import report_style, save_figure
from motion_core.infrastructure.docs import fill_doc


@fill_doc
def figure_7_12(means: pd.DataFrame, folder, *, synthetic: bool) -> str:
    """Per theme: mean rating against w (one line per k, top row) and against k (one
    line per w, bottom row).

    Parameters
    ----------
    means : pandas.DataFrame
        The cell means (:func:`~analysis.style.tables.cell_means`): ``theme``, ``k``, ``w``,
        ``mean``, ``se``.
    %(folder_figure)s
    %(synthetic)s
    """
    themes = list(dict.fromkeys(means["theme"]))
    with report_style() as plt:
        fig, axes = plt.subplots(2, len(themes), figsize=(2.8 * len(themes) + 0.6, 5.6), sharey=True,
                                 squeeze=False, constrained_layout=True)
        for col, theme in enumerate(themes):
            d = means[means["theme"] == theme]
            for k, g in d.groupby("k"):
                axes[0][col].errorbar(g["w"], g["mean"], yerr=g["se"], marker="o", ms=3, capsize=2, label=f"k = {k}")
            for w, g in d.groupby("w"):
                axes[1][col].errorbar(g["k"], g["mean"], yerr=g["se"], marker="s", ms=3, capsize=2,
                                      label=f"w = {w:g}")
            axes[0][col].set_title(theme)
            axes[0][col].set_xlabel("weight w of the added features")
            axes[1][col].set_xlabel("number of features k")
        for row in (0, 1):
            axes[row][0].set_ylabel("mean rating (± SE)")
            axes[row][-1].legend(fontsize=7)
        fig.suptitle("Perceived intensity of the theme by weight and by number of added features "
                     "(cf. Etemad 2014, Fig. 7.12)")
        return save_figure(fig, folder, "figure_7_12", synthetic=synthetic)


@fill_doc
def figure_7_14(inv: pd.DataFrame, folder, *, synthetic: bool, lo: int = -7, hi: int = 7) -> str:
    """Mean inversion rating (± SE) per theme on the bipolar scale.

    Parameters
    ----------
    inv : pandas.DataFrame
        The inversion summary (:func:`~analysis.style.tables.inversion_summary`).
    %(folder_figure)s
    %(synthetic)s
    lo, hi : int, default -7 and 7
        The ends of the bipolar rating scale (the axis's range).
    """
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(6.4, 3.8), constrained_layout=True)
        ax.bar(inv["theme"], inv["mean"], yerr=inv["se"].fillna(0), capsize=3, color="tab:purple")
        ax.axhline(0, color="black", lw=0.8)
        ax.set(ylim=(lo, hi), xlabel="theme whose features were added with negative weight",
               ylabel="mean rating (± SE)\n+: the theme, −: its opposite")
        ax.set_title("Inverted features are seen as the opposite theme (cf. Etemad 2014, Fig. 7.14)")
        return save_figure(fig, folder, "figure_7_14", synthetic=synthetic)


@fill_doc
def confusion_figure(table: pd.DataFrame, folder, name: str, title: str, *, synthetic: bool) -> str:
    """A confusion table (:func:`analysis.style.tables.confusion`) as a heat map.

    Parameters
    ----------
    table : pandas.DataFrame
        A confusion table (:func:`~analysis.style.tables.confusion`).
    %(folder_figure)s
    name : str
        The figure files' stem.
    title : str
        The figure's title.
    %(synthetic)s
    """
    import seaborn as sns

    data = table.set_index("class").drop(columns=["n"])
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(2.0 + 0.8 * data.shape[1], 1.5 + 0.6 * data.shape[0]),
                               constrained_layout=True)
        sns.heatmap(data, annot=True, fmt=".2f", vmin=0, vmax=1, cmap="Blues", cbar=False, ax=ax)
        ax.set(xlabel="style named by the participant", ylabel="style shown")
        ax.set_title(title, fontsize=9)
        return save_figure(fig, folder, name, synthetic=synthetic)
