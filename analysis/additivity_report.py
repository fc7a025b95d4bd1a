"""Figures 5.5-5.9, Table 5.2, CSV tables and one HTML report for the additivity study."""
from __future__ import annotations

import html
from pathlib import Path

import numpy as np
import pandas as pd

from . import additivity as A
from .sessions import load_sessions, withdrawn_ids


def _save(fig, folder, name):
    for ext in ("png", "svg"):
        fig.savefig(folder / f"{name}.{ext}", dpi=120)
    import matplotlib.pyplot as plt

    plt.close(fig)
    return f"{name}.png"


def _order(conditions):
    """Neutral, then by number of regions, each group in Table 5.1's H, T, A, L order."""
    def key(c):
        if c in A.SPECIAL:
            return (0 if c == "neutral" else 99, ())
        return (len(c), tuple("HTAL".find(ch) for ch in c))
    return sorted(conditions, key=key)


def figures(norm, means, table, table_capped, summary, val_table, folder):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import seaborn as sns

    sns.set_theme(style="whitegrid", context="paper")
    out = {}
    classes = sorted(means["class"].unique())
    limb = means[~means["condition"].isin(A.SPECIAL)]
    order = _order(limb["condition"].unique())
    # 5.5: mean normalized rating per condition with SE
    fig, ax = plt.subplots(figsize=(10, 3.8), constrained_layout=True)
    width = 0.8 / len(classes)
    for k, cls in enumerate(classes):
        m = limb[limb["class"] == cls].set_index("condition").reindex(order)
        ax.bar(np.arange(len(order)) + (k - (len(classes) - 1) / 2) * width, m["mean"], width, yerr=m["se"],
               capsize=2, label=cls)
    ax.set_xticks(range(len(order)), order)
    ax.set(ylabel="normalized rating (mean ± SE)", xlabel="regions with affective motion", ylim=(0, 1.1),
           title="Fig. 5.5: perceived affect per limb combination")
    ax.legend()
    out["fig5_5"] = _save(fig, folder, "fig5_5_conditions")
    # 5.6: by number of limbs
    by_n = A.limb_conditions(norm).groupby(["class", "participant_id", "n_limbs"], as_index=False)["normalized"].mean()
    fig, ax = plt.subplots(figsize=(4.5, 3.5), constrained_layout=True)
    for cls, d in by_n.groupby("class"):
        g = d.groupby("n_limbs")["normalized"]
        ax.errorbar(g.mean().index, g.mean(), yerr=g.std() / np.sqrt(g.count()), marker="o", capsize=3, label=cls)
    ax.set(xlabel="number of affective regions", ylabel="normalized rating", xticks=[1, 2, 3], ylim=(0, 1),
           title="Fig. 5.6")
    ax.legend()
    out["fig5_6"] = _save(fig, folder, "fig5_6_number_of_limbs")
    if table.empty:
        return out
    # 5.7: perceived vs calculated per multi-limb condition
    fig, axes = plt.subplots(1, len(classes), figsize=(5 * len(classes), 3.5), constrained_layout=True, squeeze=False)
    for ax, cls in zip(axes[0], classes):
        t = table[table["class"] == cls].set_index("condition")
        t = t.reindex(_order(t.index))
        x = np.arange(len(t))
        ax.errorbar(x, t["perceived"], yerr=t["perceived_se"], marker="o", capsize=2, label="perceived")
        ax.errorbar(x, t["predicted"], yerr=t["predicted_se"], marker="s", capsize=2, label="calculated (sum)")
        tc = table_capped[table_capped["class"] == cls].set_index("condition").reindex(t.index)
        ax.plot(x, tc["predicted"], "k:", label="calculated, capped at 1")
        ax.set_xticks(x, t.index)
        ax.set(title=f"Fig. 5.7: {cls}", ylabel="normalized rating")
        ax.legend(fontsize=7)
    out["fig5_7"] = _save(fig, folder, "fig5_7_perceived_vs_calculated")
    # 5.8: scatter with regression lines
    fig, ax = plt.subplots(figsize=(4.8, 4.2), constrained_layout=True)
    for cls, t in table.groupby("class"):
        s = summary[(summary["class"] == cls) & (~summary["capped"])].iloc[0]
        ax.scatter(t["predicted"], t["perceived"], label=f"{cls}: {s['slope']:.2f}x {s['intercept']:+.2f}, "
                                                         f"rho {s['rho']:.2f}")
        xs = np.linspace(t["predicted"].min(), t["predicted"].max(), 10)
        ax.plot(xs, s["slope"] * xs + s["intercept"])
    lim = [0, max(1.0, float(table["predicted"].max()) + 0.05)]
    ax.plot(lim, lim, color="0.7", lw=0.8, ls="--")
    ax.set(xlabel="calculated (sum of single limbs)", ylabel="perceived", title="Fig. 5.8")
    ax.legend(fontsize=7)
    out["fig5_8"] = _save(fig, folder, "fig5_8_regression")
    # 5.9: differences and the average offset
    fig, ax = plt.subplots(figsize=(8, 3.5), constrained_layout=True)
    for cls, t in table.groupby("class"):
        t = t.set_index("condition")
        t = t.reindex(_order(t.index))
        line = ax.plot(t.index, t["difference"], marker="o", label=cls)[0]
        C = summary[(summary["class"] == cls) & (~summary["capped"])].iloc[0]["C"]
        ax.axhline(C, color=line.get_color(), ls="--", lw=1)
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set(ylabel="calculated − perceived", title="Fig. 5.9: differences and average offset C (dashed)")
    ax.legend()
    out["fig5_9"] = _save(fig, folder, "fig5_9_offsets")
    if not val_table.empty:
        fig, ax = plt.subplots(figsize=(4.2, 3.2), constrained_layout=True)
        sns.heatmap(val_table, annot=True, fmt=".1f", cmap="Blues", vmin=0, vmax=100, cbar=False, ax=ax)
        ax.set(title="Table 5.2: validation (% of participants)", xlabel="perceived", ylabel="sequence")
        out["table5_2"] = _save(fig, folder, "table5_2_validation")
    return out


def analyze(source, out, *, csv: bool = False) -> dict:
    """Run the whole analysis on a BIDS data folder (or a tidy CSV with ``csv=True``)
    and write figures, CSV tables and ``report.html`` into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if csv:
        val, rat = A.from_csv(source)
        gone = set()
    else:
        trials = load_sessions(source)  # refuses withdrawn participants' data
        if trials.empty:
            from motion_core.errors import ParameterError

            raise ParameterError(f"no session files (sub-*/ses-*/beh/*_beh.tsv) in {source}")
        val, rat = A.from_sessions(trials)
        gone = withdrawn_ids(source)
    val_table = A.validation_table(val)
    excluded = A.failed_validation(val) if not val.empty else []
    included = rat[~rat["participant_id"].isin(excluded)]
    norm = A.normalise(included)
    means = A.condition_means(norm)
    thesis = A.thesis_anovas(norm)
    rm = A.repeated_measures(norm)
    table, summary = A.additivity(norm)
    table_c, summary_c = A.additivity(norm, cap=True)
    summaries = pd.concat([summary, summary_c], ignore_index=True)
    for name, df in (("validation_table", val_table), ("condition_means", means), ("anova_thesis_layout", thesis),
                     ("anova_repeated_measures", rm), ("additivity_conditions", table),
                     ("additivity_conditions_capped", table_c), ("additivity_summary", summaries)):
        df.to_csv(out / f"{name}.csv", index=name == "validation_table")
    figs = figures(norm, means, table, table_c, summaries, val_table, out)
    n_in = int(norm["participant_id"].nunique())
    facts = {"participants": int(rat["participant_id"].nunique()), "excluded_validation": excluded,
             "included": n_in, "withdrawn": sorted(gone), "figures": figs}
    _html(out / "report.html", facts, val_table, thesis, rm, summaries, table, figs)
    return {**facts, "thesis_anova": thesis, "summary": summaries}


def _html(path, facts, val_table, thesis, rm, summaries, table, figs):
    fmt = lambda df: df.to_html(float_format=lambda v: f"{v:.4g}", border=0, classes="t")
    methods = (
        f"Ratings of {facts['participants']} participants were read from the session files; "
        f"{len(facts['excluded_validation'])} who named an average walk as another class in the validation block "
        f"were excluded (Etemad 2014, 5.3), leaving {facts['included']}. Withdrawn participants are never read. "
        "Each participant's ratings were normalized within each class to (R − R_min)/(R_max − R_min) (Eq. 5.1). "
        "The thesis's one-way ANOVAs over the limb conditions and over the number of limbs, and the two-way "
        "class × condition ANOVA, treat ratings as independent (statsmodels OLS); the repeated-measures ANOVA "
        "(pingouin, Greenhouse-Geisser corrected) and a linear mixed model with a participant random intercept "
        "(statsmodels, likelihood-ratio test) respect the repeated design. The calculated rating of a multi-limb "
        "stimulus is the sum of the mean single-limb ratings (SE: Pythagorean sum), optionally capped at 1; ρ is "
        "Pearson's correlation of calculated and perceived, the regression is perceived on calculated, and the "
        "offset C is the mean of calculated − perceived (SE over conditions; CI over participants' own offsets). "
        "The model is R(Σ limbs) = min(Σ R(limb), 1) − C (Eq. 5.2).")
    imgs = "".join(f'<figure><img src="{html.escape(f)}" style="max-width:100%"></figure>' for f in figs.values())
    doc = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>Additivity analysis</title><style>"
           "body{font-family:sans-serif;max-width:70em;margin:2em auto}table.t{border-collapse:collapse;font-size:.85em}"
           "table.t td,table.t th{padding:2px 8px;border-bottom:1px solid #ddd}</style></head><body>"
           f"<h1>Additivity of perceived affect from limb motion</h1><h2>Methods</h2><p>{html.escape(methods)}</p>"
           f"<h2>Validation (Table 5.2)</h2>{fmt(val_table)}"
           f"<p>Excluded: {', '.join(facts['excluded_validation']) or 'none'}.</p>"
           f"<h2>ANOVA, the thesis's layout</h2>{fmt(thesis)}<h2>Repeated-measures analyses</h2>{fmt(rm)}"
           f"<h2>Additivity</h2>{fmt(summaries)}<h3>Per condition</h3>{fmt(table)}<h2>Figures</h2>{imgs}"
           "</body></html>\n")
    Path(path).write_text(doc, encoding="utf-8")
