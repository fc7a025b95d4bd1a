"""Figures of the questionnaire studies (after Etemad 2014, Figs. 9.2, 9.3 and 9.6).

One function per figure; each draws with :func:`analysis.plotting.report_style`, titles
the figure in words, labels both axes (the rating scale's labelled ends in the axis
label) and returns the PNG's file name.
"""
from __future__ import annotations

import textwrap

import numpy as np
import pandas as pd

from analysis.plotting import report_style, save_figure
from analysis.questionnaire.answers import ALL
from motion_core.infrastructure.docs import fill_doc

PALETTE = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown")


def _scale_label(scale: dict | None, what: str = "mean rating (± SE)") -> str:
    if not scale:
        return what
    ends = [f"{scale['min']} = {scale['low']}" if scale.get("low") else "",
            f"{scale['max']} = {scale['high']}" if scale.get("high") else ""]
    ends = ", ".join(e for e in ends if e)
    return f"{what}\n({ends})" if ends else what


def _limits(scale: dict | None, values) -> tuple:
    if scale:
        return min(0.0, scale["min"] - 0.5), scale["max"] + 0.5
    values = np.asarray(values, float)
    return 0, float(np.nanmax(values)) * 1.15 + 1e-9


def _shown_groups(means: pd.DataFrame) -> list:
    """The groups a figure shows: the named ones, or ``all`` when there are none."""
    named = [g for g in dict.fromkeys(means["group"]) if g != ALL]
    return named or [ALL]


@fill_doc
def items_figure(means: pd.DataFrame, folder, name: str, *, title: str, scale=None, synthetic: bool) -> str:
    """Mean rating (± SE) of each item, one bar per group, items top to bottom in their
    order, items of one ``item_group`` together under its name (Fig. 9.2).

    Parameters
    ----------
    means : pandas.DataFrame
        The item means of one block (:func:`~analysis.questionnaire.answers.item_means`).
    %(folder_questionnaire_figure)s
    %(synthetic)s
    """
    groups = _shown_groups(means)
    items = list(dict.fromkeys(means["item_id"]))
    info = means.drop_duplicates("item_id").set_index("item_id")
    rows, labels, y, heads = [], [], 0.0, []
    for k, item in enumerate(items):
        component = info.loc[item, "item_group"]
        if k == 0 or component != info.loc[items[k - 1], "item_group"]:
            if isinstance(component, str):
                heads.append((y, component))
                y += 0.9
        rows.append(y)
        labels.append(textwrap.shorten(f"{k + 1}. {info.loc[item, 'question']}", 58, placeholder="..."))
        y += 1.0
    height = 0.8 / len(groups)
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(8.6, 1.2 + 0.34 * y), constrained_layout=True)
        for g, group in enumerate(groups):
            d = means[means["group"] == group].set_index("item_id").reindex(items)
            pos = np.array(rows) - 0.4 + height * (g + 0.5)
            ax.barh(pos, d["mean"], xerr=d["se"].fillna(0), height=height, color=PALETTE[g % len(PALETTE)],
                    capsize=2, label=group, error_kw={"lw": 0.8})
        for y_head, component in heads:
            ax.text(0.0, y_head + 0.15, component, transform=ax.get_yaxis_transform(), ha="right", va="center",
                    fontweight="bold", fontsize=8)
        ax.set_yticks(rows, labels, fontsize=7.5)
        ax.set_ylim(y - 0.3, -0.7)
        ax.set_xlim(*_limits(scale, means["mean"] + means["se"].fillna(0)))
        ax.set_xlabel(_scale_label(scale))
        ax.set_ylabel("item")
        if len(groups) > 1:
            ax.legend(title="participants", fontsize=8, loc="lower right")
        ax.set_title(textwrap.fill(title, 80), fontsize=10)
        return save_figure(fig, folder, name, synthetic=synthetic)


@fill_doc
def groups_figure(means: pd.DataFrame, folder, name: str, *, title: str, scale=None, synthetic: bool) -> str:
    """Mean component score (± SE over participants), one bar per group (Fig. 9.3).

    Parameters
    ----------
    means : pandas.DataFrame
        The component means of one block (:func:`~analysis.questionnaire.answers.component_means`).
    %(folder_questionnaire_figure)s
    %(synthetic)s
    """
    groups = _shown_groups(means)
    components = list(dict.fromkeys(means["item_group"]))
    width = 0.8 / len(groups)
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(1.6 + 1.5 * len(components), 4.0), constrained_layout=True)
        x = np.arange(len(components))
        for g, group in enumerate(groups):
            d = means[means["group"] == group].set_index("item_group").reindex(components)
            ax.bar(x - 0.4 + width * (g + 0.5), d["mean"], width, yerr=d["se"].fillna(0), capsize=3,
                   color=PALETTE[g % len(PALETTE)], label=group)
        ax.set_xticks(x, [textwrap.fill(str(c), 14) for c in components])
        ax.set_ylim(*_limits(scale, means["mean"] + means["se"].fillna(0)))
        ax.set_xlabel("component (item group)")
        ax.set_ylabel(_scale_label(scale, "mean score (± SE over participants)"))
        if len(groups) > 1:
            ax.legend(title="participants", fontsize=8)
        ax.set_title(textwrap.fill(title, 80), fontsize=10)
        return save_figure(fig, folder, name, synthetic=synthetic)


@fill_doc
def cases_figure(means: pd.DataFrame, folder, name: str, *, title: str, scale=None, synthetic: bool) -> str:
    """Mean rating (± SE) of each case, one bar per block (e.g. body and face), cases in
    their order within each block (Fig. 9.6); with one block the ticks name its items.

    Parameters
    ----------
    means : pandas.DataFrame
        The item means of the case blocks (:func:`~analysis.questionnaire.answers.item_means`), each block a series.
    %(folder_questionnaire_figure)s
    %(synthetic)s
    """
    blocks = list(dict.fromkeys(means["block"]))
    n_cases = means.groupby("block")["item_id"].nunique().max()
    width = 0.8 / len(blocks)
    one = len(blocks) == 1      # one block: its item ids as ticks, not positions that could rename a case
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(2.2 + 1.4 * n_cases, 4.0), constrained_layout=True)
        for b, block in enumerate(blocks):
            d = means[means["block"] == block]
            x = np.arange(len(d)) - 0.4 + width * (b + 0.5)
            bars = ax.bar(x, d["mean"], width, yerr=d["se"].fillna(0), capsize=3, color=PALETTE[b % len(PALETTE)],
                          label=block)
            for bar, item in zip(bars if not one else [], d["item_id"]):   # several blocks: each bar's item
                ax.text(bar.get_x() + bar.get_width() / 2, 0.02, item, transform=ax.get_xaxis_transform(),
                        ha="center", va="bottom", fontsize=7, color="white")
        ax.set_xticks(np.arange(n_cases), list(means["item_id"]) if one else [f"case {k + 1}" for k in range(n_cases)])
        ax.set_ylim(*_limits(scale, means["mean"] + means["se"].fillna(0)))
        ax.set_xlabel(f"case ({blocks[0]} block)" if one else "case (in the order of the study definition)")
        ax.set_ylabel(_scale_label(scale))
        if not one:
            ax.legend(title="block", fontsize=8)
        ax.set_title(textwrap.fill(title, 80), fontsize=10)
        return save_figure(fig, folder, name, synthetic=synthetic)
