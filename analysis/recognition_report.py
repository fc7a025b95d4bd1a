"""The recognition evaluation's report: CSV tables, Figs. 8.1, 8.2, 8.7 and 8.8 (Etemad
2014, chapter 8), Table 8.1 as a figure, confusion matrices and ``report.html``.

:func:`recognition_report` runs :func:`motion_core.recognition.evaluate` for each
protocol and writes everything into one new folder.
"""
from __future__ import annotations

import html
from contextvars import ContextVar
from pathlib import Path

import numpy as np
import pandas as pd

from motion_core.errors import ParameterError

from . import recognition as R
from .plotting import report_style, save_figure

_SYNTHETIC = ContextVar("synthetic", default=False)   # the figures of this report show simulated data


def _plt():
    import matplotlib.pyplot as plt

    return plt


def _save(fig, folder, name: str) -> str:
    return save_figure(fig, folder, name, synthetic=_SYNTHETIC.get())

#: Fig. 8.8's settings (Etemad 2014, 8.6): goal epsilon, neurons M, spread eta.
FIG_8_8_PANELS = (("goal", "training goal", "ε = {:g} deg² (MSE)", (0.0, 10.0)),
                  ("max_neurons", "number of neurons", "M = {:g} neurons at most", (15, 2)),
                  ("spread", "spread", "η = {:g} deg", (5.0, 15.0)))


def figure_8_1(ratio, n_pcs, folder) -> str:
    """Cumulative variance captured against the number of PCs."""
    plt = _plt()
    k = min(len(ratio), 20)
    cum = 100 * np.cumsum(ratio)[:k]
    fig, ax = plt.subplots(figsize=(5.5, 3.4), constrained_layout=True)
    ax.plot(np.arange(1, k + 1), cum, marker="o", ms=4)
    ax.axvline(n_pcs, color="grey", ls="--", lw=1)
    ax.annotate(f"{cum[min(n_pcs, k) - 1]:.1f}% with {n_pcs} PCs", (n_pcs, cum[min(n_pcs, k) - 1]),
                xytext=(8, -18), textcoords="offset points", fontsize=8)
    ax.set(xlabel="number of principal components", ylabel="variance captured (%)", ylim=(min(cum[0], 50) - 5, 101),
           xticks=range(1, k + 1, 2 if k > 10 else 1),
           title="Variance of the joint angles captured by the first PCs (cf. Fig. 8.1)")
    return _save(fig, folder, "fig_8_1_variance")


def figure_8_2(pcs, labels, pair, folder) -> str:
    """Frames of two classes' cycles in the PC1-PC2 and PC1-PC8 planes."""
    plt = _plt()
    high = min(8, pcs.shape[2])
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.8), constrained_layout=True)
    for ax, j in zip(axes, (2, high)):
        for cls, colour in zip(pair, ("tab:red", "tab:blue")):
            frames = pcs[labels == cls].reshape(-1, pcs.shape[2])
            ax.scatter(frames[:, 0], frames[:, j - 1], s=4, alpha=0.5, color=colour, label=cls)
        ax.set(xlabel="PC 1 coefficient", ylabel=f"PC {j} coefficient", title=f"PC 1 against PC {j}")
        ax.legend(markerscale=3)
    fig.suptitle(f"Gait-cycle frames of {pair[0]} and {pair[1]} in PC subspaces (cf. Fig. 8.2)")
    return _save(fig, folder, "fig_8_2_subspace")


def figure_8_7(curves, folder) -> str:
    """Training MSE against the number of neurons for the given networks."""
    plt = _plt()
    fig, axes = plt.subplots(1, len(curves), figsize=(4.6 * len(curves), 3.4), constrained_layout=True, squeeze=False)
    for ax, (title, unit, curve) in zip(axes[0], curves):
        ax.plot(np.arange(len(curve)), curve, marker="o", ms=3)
        ax.set(xlabel="RBF neurons added", ylabel=f"training MSE ({unit})", title=title)
    fig.suptitle("Learning curves of newrb-style RBF networks (cf. Fig. 8.7)")
    return _save(fig, folder, "fig_8_7_learning_curve")


def _translation_dof(fitted, labels, neutral, theme, wanted):
    """The named DOF, or the rotation DOF whose mean trajectory differs most (RMS)
    between the theme and neutral."""
    names = [n for n, r in zip(fitted.space.dof_names, fitted.space.rotation_mask) if r]
    if wanted is not None:
        if wanted not in names:
            raise ParameterError(f"figures.translation.dof: {wanted!r} is not a rotation DOF of the data; e.g. "
                                 f"{', '.join(names[:4])}")
        return names.index(wanted), wanted
    rot = fitted.angles[..., fitted.space.rotation_mask]
    gap = np.sqrt(((rot[labels == theme].mean(axis=0) - rot[labels == neutral].mean(axis=0)) ** 2).mean(axis=0))
    return int(np.argmax(gap)), names[int(np.argmax(gap))]


def _held_out_neutral(cycle_set):
    """The neutral cycles Fig. 8.8 keeps out of training: the last neutral take, or the
    last neutral cycle when there is only one take. Returns (indices, description)."""
    rows = cycle_set.indices([cycle_set.neutral])
    takes = list(dict.fromkeys(cycle_set.takes[i] for i in rows))
    if len(takes) > 1:
        return [int(i) for i in rows if cycle_set.takes[i] == takes[-1]], f"take {takes[-1]}"
    return [int(rows[-1])], f"the last cycle of the only neutral take, {takes[0]}"


def figure_8_8(cycle_set, theme, translator, dof, n_pcs, folder):
    """A held-out neutral cycle translated towards ``theme`` on one DOF under the
    thesis's contrasting goal, neuron and spread settings. Returns (file, facts)."""
    from motion_core.recognition import RBFTranslator, fit_features

    held_rows, held = _held_out_neutral(cycle_set)
    keep = [i for i in cycle_set.indices([cycle_set.neutral, theme]) if i not in held_rows]
    train = cycle_set.subset(keep)
    fitted = fit_features(train.clips, n_pcs=n_pcs)
    labels = train.label_array
    d, name = _translation_dof(fitted, labels, train.neutral, theme, dof)
    rot = fitted.angles[..., fitted.space.rotation_mask]
    n_rows, s_rows = np.flatnonzero(labels == train.neutral), np.flatnonzero(labels == theme)
    k = min(len(n_rows), len(s_rows))
    test = fitted.space.angles([cycle_set.clips[held_rows[0]]])[..., fitted.space.rotation_mask]
    plt = _plt()
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), constrained_layout=True, sharey=True)
    for ax, (key, what, label, values) in zip(axes, FIG_8_8_PANELS):
        ax.plot(test[0, :, d], color="black", lw=1.5, label="neutral input (held out)")
        ax.plot(rot[s_rows, :, d].mean(axis=0), color="grey", ls=":", lw=1.5, label=f"mean {theme} (training)")
        for v, style in zip(values, ("-", "--")):
            net = RBFTranslator(**{**translator, key: v}).fit(rot[n_rows[:k]][..., [d]], rot[s_rows[:k]][..., [d]])
            ax.plot(net.predict(test[..., [d]])[0, :, 0], ls=style, lw=1.5, label="output, " + label.format(v))
        ax.set(xlabel="frame of the reference cycle", title=f"varying the {what}")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2)
    axes[0].set_ylabel(f"{name} (deg)")
    fig.suptitle(f"Translation of a neutral cycle towards {theme} under different network settings (cf. Fig. 8.8)")
    return _save(fig, folder, "fig_8_8_translation"), {"dof": name, "held_out": held, "pairs": k}


def table_figure(acc, themes, folder) -> str:
    """Table 8.1 as heatmaps, one panel per protocol."""
    import seaborn as sns

    plt = _plt()
    protocols = list(dict.fromkeys(acc["protocol"]))
    fig, axes = plt.subplots(1, len(protocols), figsize=(1.2 + 1.1 * len(themes) * len(protocols), 4.2),
                             constrained_layout=True, squeeze=False)
    for ax, protocol in zip(axes[0], protocols):
        d = acc[(acc["protocol"] == protocol) & acc["problem"].isin(themes)]
        wide = d.pivot_table(index=["classifier", "parameter"], columns="problem", values="accuracy", sort=False)
        wide.index = [f"{c} {p}" for c, p in wide.index]
        sns.heatmap(wide[list(themes)], annot=True, fmt=".0f", vmin=50, vmax=100, cmap="viridis", cbar=False, ax=ax)
        ax.set(xlabel="theme (against neutral)", ylabel="classifier and parameter",
               title=f"{protocol} protocol: percent correct")
    fig.suptitle("Binary recognition rates, theme against neutral (cf. Table 8.1)")
    return _save(fig, folder, "table_8_1")


def confusion_figure(pred, classes, folder) -> str:
    """Multi-class confusion of each family's best parameter, one row per protocol."""
    import seaborn as sns

    plt = _plt()
    multi = pred[pred["problem"] == "multiclass"]
    protocols = list(dict.fromkeys(multi["protocol"]))
    families = [f for f in R.FAMILIES if f in set(multi["classifier"])]
    size = 0.55 * len(classes) + 1.5
    fig, axes = plt.subplots(len(protocols), len(families), figsize=(size * len(families), size * len(protocols)),
                             constrained_layout=True, squeeze=False)
    for r, protocol in enumerate(protocols):
        for c, family in enumerate(families):
            d = multi[(multi["protocol"] == protocol) & (multi["classifier"] == family)]
            best = d.groupby("parameter")["correct"].mean().idxmax()
            table = R.confusion(d[d["parameter"] == best], classes).drop(columns=["n"])
            sns.heatmap(table, annot=True, fmt=".2f", vmin=0, vmax=1, cmap="Blues", cbar=False, ax=axes[r][c],
                        annot_kws={"fontsize": 7})
            axes[r][c].set(xlabel="predicted class", ylabel="true class",
                           title=f"{protocol}: {family} {best}")
            axes[r][c].tick_params(axis="y", labelrotation=0)
    fig.suptitle("Multi-class confusion (rows sum to 1): each family's best parameter")
    return _save(fig, folder, "confusion_multiclass")


def _learning_curves(fitted, cycle_set, theme, translation_dof):
    """Fig. 8.7's networks, grown to every training cycle: PC 1 -> PC 2 of ``theme``'s
    ensemble, and the translator of one DOF."""
    from motion_core.recognition import RBFNetwork

    labels = cycle_set.label_array
    rows = np.flatnonzero(labels == theme)
    pcs = fitted.pcs[rows]
    clf = RBFNetwork(spread="median").fit(pcs[:, :, 0], pcs[:, :, 1])
    names = [n for n, r in zip(fitted.space.dof_names, fitted.space.rotation_mask) if r]
    d = names.index(translation_dof)
    rot = fitted.angles[..., fitted.space.rotation_mask]
    n_rows = np.flatnonzero(labels == cycle_set.neutral)
    k = min(len(rows), len(n_rows))
    tr = RBFNetwork(spread="median").fit(rot[n_rows[:k], :, d], rot[rows[:k], :, d])
    return [(f"{theme} ensemble: PC 1 → PC 2", "PC units²", clf.learning_curve_),
            (f"{theme} translator: {translation_dof}", "deg²", tr.learning_curve_)]


def _run_protocols(cycle_set, protocols, skip_unavailable, n_pcs, classifier, progress):
    from motion_core.recognition import evaluate

    records, notes = [], []
    for protocol in protocols:
        try:
            records += evaluate(cycle_set, protocol=protocol, n_pcs=n_pcs, rbf=classifier, progress=progress)
        except ParameterError as exc:
            if not skip_unavailable or "protocol needs" not in str(exc):
                raise
            notes.append(f"The {protocol} protocol could not run: {exc}.")
    return records, notes


def recognition_report(cycle_set, out, *, protocols=("thesis", "grouped"), skip_unavailable: bool = False,
                       n_pcs: int = 10, classifier: dict | None = None, translator: dict | None = None,
                       figures: dict | None = None, name: str = "recognition", progress: bool = False) -> dict:
    """Evaluate ``cycle_set`` under each protocol and write the tables, figures and
    ``report.html`` into the new folder ``out`` (refused if it holds a report).

    ``skip_unavailable`` leaves out, with a note, a protocol the data cannot support
    (the grouped one needs two takes per class). Returns the facts shown in the report.
    """
    from motion_core.recognition import fit_features

    out = Path(out)
    if (out / "report.html").exists():
        raise ParameterError(f"{out} already holds a report (report.html); write into a new folder")
    out.mkdir(parents=True, exist_ok=True)
    figures = {"subspace": cycle_set.themes[:2], "translation_theme": cycle_set.themes[0], "translation_dof": None,
               **(figures or {})}
    translator = {"goal": 0.0, "spread": "median", "max_neurons": 10, "selection": "newrb", **(translator or {})}
    records, notes = _run_protocols(cycle_set, protocols, skip_unavailable, n_pcs, classifier, progress)
    pred = R.predictions_frame(records)
    acc = R.accuracy(pred)
    themes = list(cycle_set.themes)
    tables = {p: R.table_8_1(acc, p, themes) for p in dict.fromkeys(pred["protocol"])}
    summary, anova = R.family_summary(acc, themes), R.theme_anova(acc, themes)
    pred.to_csv(out / "predictions.csv", index=False)
    acc.to_csv(out / "accuracy.csv", index=False)
    summary.to_csv(out / "family_summary.csv", index=False)
    anova.to_csv(out / "anova.csv", index=False)
    R.confusion_long(pred).to_csv(out / "confusion.csv", index=False)
    for p, t in tables.items():
        t.to_csv(out / f"table_8_1_{p}.csv")
    fitted = fit_features(cycle_set.clips, n_pcs=n_pcs)
    theme = figures["translation_theme"]
    token = _SYNTHETIC.set(any(bool(c.metadata.get("synthetic")) for c in cycle_set.clips))
    try:
        with report_style():
            fig88, facts88 = figure_8_8(cycle_set, theme, translator, figures["translation_dof"], n_pcs, out)
            figs = [("Table 8.1 as a figure", table_figure(acc, themes, out)),
                    ("Multi-class confusion", confusion_figure(pred, cycle_set.classes, out)),
                    ("Fig. 8.1", figure_8_1(fitted.space.explained_variance_ratio, n_pcs, out)),
                    ("Fig. 8.2", figure_8_2(fitted.pcs, cycle_set.label_array, figures["subspace"], out)),
                    ("Fig. 8.7", figure_8_7(_learning_curves(fitted, cycle_set, theme, facts88["dof"]), out)),
                    ("Fig. 8.8", fig88)]
    finally:
        _SYNTHETIC.reset(token)
    facts = {"name": name, "n_pcs": n_pcs, "counts": cycle_set.counts(), "protocols": list(tables), "notes": notes,
             "summary": summary.to_dict("records"), "fig_8_8": facts88,
             "variance_captured": float(np.sum(fitted.space.explained_variance_ratio[:n_pcs]))}
    _html(out / "report.html", facts, tables, summary, anova, acc, figs, sorted(set(cycle_set.sources)))
    return facts


PROTOCOL_TEXT = (
    "<b>thesis</b>: as Etemad (2014) did, one CoTW reference and one PCA for the whole data set and folds "
    "of one cycle per class, so cycles of one recording are on both sides of a split and the test cycles "
    "shaped the features; <b>grouped</b>: folds of whole takes, reference and PCA fitted on the training "
    "takes only. The grouped rates are the honest estimate for a new recording.")


def _table(df: pd.DataFrame, **kw) -> str:
    return df.to_html(float_format=lambda v: f"{v:.3g}", border=0, classes="t", na_rep="–", escape=True, **kw)


def _html(path, facts, tables, summary, anova, acc, figs, sources):
    e = html.escape
    counts = pd.DataFrame(facts["counts"]).T
    multi = acc[acc["problem"] == "multiclass"].pivot_table(index=["classifier", "parameter"], columns="protocol",
                                                            values="accuracy", sort=False)
    parts = [f"<h1>Recognition of walking styles: {e(facts['name'])}</h1>",
             "".join(f"<p><b>Note.</b> {e(n)}</p>" for n in facts["notes"]),
             "<h2>Data set</h2>", _table(counts),
             f"<p>The first {facts['n_pcs']} PCs capture {100 * facts['variance_captured']:.1f}% of the joint-angle "
             f"variance of all cycles.</p>",
             f"<h2>Protocols</h2><p>{PROTOCOL_TEXT}</p>",
             "<h2>Averages per classifier family (binary problems), beside the thesis's</h2>",
             _table(summary, index=False)]
    for protocol, table in tables.items():
        parts += [f"<h2>Table 8.1, {e(protocol)} protocol: percent correct, theme against neutral</h2>",
                  _table(table)]
    parts += ["<h2>One-way ANOVA of theme and of parameter per classifier family</h2>", _table(anova, index=False),
              "<h2>Multi-class recognition (all classes at once): percent correct</h2>", _table(multi)]
    parts += [f'<figure><img src="{e(f)}" alt="{e(t)}" style="max-width:100%"><figcaption>{e(t)}</figcaption>'
              f"</figure>" for t, f in figs]
    f88 = facts["fig_8_8"]
    parts.append(f"<p>Fig. 8.8 shows {e(f88['dof'])}; the networks were trained on {f88['pairs']} "
                 f"neutral/stylistic pairs without {e(f88['held_out'])}, whose (first) cycle is the input.</p>")
    parts.append("<details><summary>Source files</summary><ul>" + "".join(f"<li>{e(s)}</li>" for s in sources)
                 + "</ul></details>")
    doc = ("<!DOCTYPE html><html><head><meta charset='utf-8'><title>Recognition of walking styles</title><style>"
           "body{font-family:sans-serif;max-width:75em;margin:auto} table.t{border-collapse:collapse}"
           "table.t td,table.t th{padding:2px 8px;border-bottom:1px solid #ddd}</style></head><body>"
           + "".join(parts) + "</body></html>\n")
    tmp = path.with_suffix(".html.tmp")
    tmp.write_text(doc, encoding="utf-8")
    tmp.replace(path)
