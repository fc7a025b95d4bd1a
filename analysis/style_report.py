"""Figures, CSV tables and one HTML report for the style studies.

Synthesis data: Table 7.5 (two-way ANOVA per theme), Fig. 7.12 (ratings by weight and by
number of features), Fig. 7.14 (inversion ratings), Table 7.2 (validation of the neutral
walk). Translation data: Tables 6.4-6.5 (recognition of translations), with the
originals' and neutral targets' confusion beside them.
"""
from __future__ import annotations

import html
from pathlib import Path

import pandas as pd

from motion_core.errors import ParameterError

from . import style as S
from .sessions import load_sessions


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import seaborn as sns

    sns.set_theme(style="whitegrid", context="paper")
    return plt


def _save(fig, folder, name):
    import matplotlib.pyplot as plt

    for ext in ("png", "svg"):
        fig.savefig(folder / f"{name}.{ext}", dpi=120)
    plt.close(fig)
    return f"{name}.png"


def figure_7_12(means: pd.DataFrame, folder) -> str:
    """Per theme: mean rating against w (one line per k) and against k (one line per w)."""
    plt = _plt()
    themes = list(dict.fromkeys(means["theme"]))
    fig, axes = plt.subplots(2, len(themes), figsize=(2.6 * len(themes), 5.2), sharey=True, squeeze=False,
                             constrained_layout=True)
    for col, theme in enumerate(themes):
        d = means[means["theme"] == theme]
        for k, g in d.groupby("k"):
            axes[0][col].errorbar(g["w"], g["mean"], yerr=g["se"], marker="o", ms=3, capsize=2, label=f"k={k}")
        for w, g in d.groupby("w"):
            axes[1][col].errorbar(g["k"], g["mean"], yerr=g["se"], marker="s", ms=3, capsize=2, label=f"w={w:g}")
        axes[0][col].set_title(theme)
        axes[0][col].set_xlabel("weight w")
        axes[1][col].set_xlabel("number of features k")
    axes[0][0].set_ylabel("mean rating (± SE)")
    axes[1][0].set_ylabel("mean rating (± SE)")
    axes[0][-1].legend(fontsize=7)
    axes[1][-1].legend(fontsize=7)
    fig.suptitle("Perceived intensity by weight and number of features (cf. Etemad 2014, Fig. 7.12)")
    return _save(fig, folder, "figure_7_12")


def figure_7_14(inv: pd.DataFrame, folder, lo=-7, hi=7) -> str:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3.4), constrained_layout=True)
    ax.bar(inv["theme"], inv["mean"], yerr=inv["se"], capsize=3, color="tab:purple")
    ax.axhline(0, color="black", lw=0.8)
    ax.set_ylim(lo, hi)
    ax.set_ylabel("rating (+ theme, - opposite)")
    ax.set_title("Inverted features (negative w) (cf. Etemad 2014, Fig. 7.14)")
    return _save(fig, folder, "figure_7_14")


def confusion_figure(table: pd.DataFrame, folder, name, title) -> str:
    import seaborn as sns

    plt = _plt()
    data = table.drop(columns=["n"])
    fig, ax = plt.subplots(figsize=(1.0 + 0.8 * data.shape[1], 0.9 + 0.6 * data.shape[0]), constrained_layout=True)
    sns.heatmap(data, annot=True, fmt=".2f", vmin=0, vmax=1, cmap="Blues", cbar=False, ax=ax)
    ax.set_xlabel("perceived")
    ax.set_ylabel("shown")
    ax.set_title(title, fontsize=9)
    return _save(fig, folder, name)


def analyze_style(source, out) -> dict:
    """Read a BIDS data folder of a style study and write tables, figures and
    ``report.html`` into ``out``. Which analyses run follows the blocks present."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    df = load_sessions(source)
    if df.empty:
        raise ParameterError(f"{source}: no session files (sub-*/ses-*/beh/*_beh.tsv)")
    blocks = set(df["block"])
    facts = {"participants": int(df["participant_id"].nunique()), "blocks": sorted(blocks)}
    sections, figs = [], []
    if "ratings" in blocks:
        ratings = S.synthesis_ratings(df)
        anova = S.weight_feature_anova(ratings)
        means = S.cell_means(ratings)
        anova.to_csv(out / "table_7_5_anova.csv", index=False)
        means.to_csv(out / "figure_7_12_means.csv", index=False)
        figs.append(figure_7_12(means, out))
        wide = anova[anova["design"] == "between"].pivot(index="theme", columns="effect", values=["F", "p"])
        sections.append(("Table 7.5: two-way ANOVA, weight x number of features (between-subjects cells, as the "
                         "thesis)", wide))
        sections.append(("Repeated-measures ANOVA (within-subject design)",
                         anova[anova["design"] == "within"].set_index(["theme", "effect"])))
        facts["anova"] = anova.to_dict("records")
    if "inversion" in blocks:
        inv = S.inversion_summary(df)
        inv.to_csv(out / "figure_7_14_inversion.csv", index=False)
        figs.append(figure_7_14(inv, out))
        sections.append(("Inversion ratings (Fig. 7.14): one-sample t-test against 0", inv.set_index("theme")))
        facts["inversion"] = inv.to_dict("records")
    if "validation" in blocks:
        val = S.confusion(df, block="validation")
        val.to_csv(out / "table_7_2_validation.csv")
        sections.append(("Table 7.2: validation of the neutral walk", val))
    if "recognition" in blocks:
        for condition in ("translated", "original", "neutral"):
            d = df[(df["block"] == "recognition") & (df["condition"] == condition)]
            if d.empty:
                continue
            table = S.confusion(d)
            table.to_csv(out / f"recognition_{condition}.csv")
            figs.append(confusion_figure(table, out, f"recognition_{condition}",
                                         f"Recognition of {condition} walks (cf. Tables 6.4-6.5)"))
            sections.append((f"Recognition rates: {condition} walks (rows: shown, columns: perceived)", table))
            facts[f"recognition_{condition}"] = table.drop(columns=["n"]).to_dict()
    _html(out / "report.html", facts, sections, figs, synthetic=_synthetic(source))
    return facts


def _synthetic(source) -> bool:
    import json

    p = Path(source) / "dataset_description.json"
    return p.exists() and "SYNTHETIC" in json.loads(p.read_text(encoding="utf-8")).get("Name", "")


def _html(path, facts, sections, figs, *, synthetic):
    fmt = lambda df: df.to_html(float_format=lambda v: f"{v:.4g}", border=0, classes="t")  # noqa: E731
    body = "".join(f"<h2>{html.escape(title)}</h2>{fmt(table)}" for title, table in sections)
    imgs = "".join(f'<figure><img src="{html.escape(f)}" style="max-width:100%"></figure>' for f in figs)
    banner = "<p><b>SYNTHETIC data (simulated participants).</b></p>" if synthetic else ""
    doc = ("<!DOCTYPE html><html><head><meta charset='utf-8'><title>Style study analysis</title><style>"
           "body{font-family:sans-serif;max-width:70em;margin:auto} table.t{border-collapse:collapse}"
           "table.t td,table.t th{padding:2px 8px;border-bottom:1px solid #ddd}</style></head><body>"
           f"<h1>Style study analysis</h1>{banner}<p>{facts['participants']} participants; blocks: "
           f"{html.escape(', '.join(facts['blocks']))}.</p>{body}{imgs}</body></html>\n")
    path.write_text(doc, encoding="utf-8")
