"""Figures of the recognition evaluation (after Etemad 2014, Figs. 8.1, 8.2, 8.7, 8.8 and
Table 8.1).

One function per figure; each draws with :func:`analysis.plotting.report_style`, titles
the figure in words, labels both axes and returns the PNG's file name. ``synthetic``
(walker motion) adds the SYNTHETIC footer.
"""
from __future__ import annotations

import numpy as np

from motion_core.errors import ParameterError

from analysis.recognition import evaluation as R
from analysis.plotting import SYNTHETIC_MOTION_FOOTER, report_style, save_figure
from motion_core.infrastructure.docs import fill_doc

#: Fig. 8.8's settings (Etemad 2014, 8.6): goal epsilon, neurons M, spread eta.
FIG_8_8_PANELS = (("goal", "training goal", "ε = {:g} deg² (MSE)", (0.0, 10.0)),
                  ("max_neurons", "number of neurons", "M = {:g} neurons at most", (15, 2)),
                  ("spread", "spread", "η = {:g} deg", (5.0, 15.0)))


def _save(fig, folder, name: str, synthetic: bool) -> str:
    return save_figure(fig, folder, name, synthetic=synthetic, footer=SYNTHETIC_MOTION_FOOTER)


@fill_doc
def figure_8_1(ratio, n_pcs, folder, *, synthetic: bool) -> str:
    """Cumulative variance captured against the number of PCs.

    Parameters
    ----------
    ratio : array_like, shape (n_components,)
        The explained variance ratio of each PC, in order (the first 20 are drawn).
    n_pcs : int
        The PCs used, marked on the curve.
    %(folder_figure)s
    %(synthetic)s
    """
    k = min(len(ratio), 20)
    cum = 100 * np.cumsum(ratio)[:k]
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(5.5, 3.4), constrained_layout=True)
        ax.plot(np.arange(1, k + 1), cum, marker="o", ms=4)
        ax.axvline(n_pcs, color="grey", ls="--", lw=1)
        ax.annotate(f"{cum[min(n_pcs, k) - 1]:.1f}% with {n_pcs} PCs", (n_pcs, cum[min(n_pcs, k) - 1]),
                    xytext=(8, -18), textcoords="offset points", fontsize=8)
        ax.set(xlabel="number of principal components", ylabel="variance captured (%)",
               ylim=(min(cum[0], 50) - 5, 101), xticks=range(1, k + 1, 2 if k > 10 else 1),
               title="Variance of the joint angles captured by the first PCs (cf. Fig. 8.1)")
        return _save(fig, folder, "fig_8_1_variance", synthetic)


@fill_doc
def figure_8_2(pcs, labels, pair, folder, *, synthetic: bool) -> str:
    """Frames of two classes' cycles in the PC1-PC2 and PC1-PC8 planes.

    Parameters
    ----------
    pcs : ndarray, shape (n_cycles, n_frames, n_pcs)
        Each cycle's PC coefficients per frame.
    labels : ndarray of str, shape (n_cycles,)
        The class of each cycle.
    pair : sequence of two str
        The two classes drawn (red, blue).
    %(folder_figure)s
    %(synthetic)s
    """
    high = min(8, pcs.shape[2])
    with report_style() as plt:
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.8), constrained_layout=True)
        for ax, j in zip(axes, (2, high)):
            for cls, colour in zip(pair, ("tab:red", "tab:blue")):
                frames = pcs[labels == cls].reshape(-1, pcs.shape[2])
                ax.scatter(frames[:, 0], frames[:, j - 1], s=4, alpha=0.5, color=colour, label=cls,
                           rasterized=True)  # thousands of dots: raster in the SVG, axes and text stay vector
            ax.set(xlabel="PC 1 coefficient", ylabel=f"PC {j} coefficient", title=f"PC 1 against PC {j}")
            ax.legend(markerscale=3)
        fig.suptitle(f"Gait-cycle frames of {pair[0]} and {pair[1]} in PC subspaces (cf. Fig. 8.2)")
        return _save(fig, folder, "fig_8_2_subspace", synthetic)


@fill_doc
def figure_8_7(curves, folder, *, synthetic: bool) -> str:
    """Training MSE against the number of neurons for the given networks,
    ``(title, unit, curve)`` each.

    Parameters
    ----------
    curves : list of (str, str, array_like)
        ``(title, unit, curve)`` per network (:func:`learning_curves`): a panel each, the
        training MSE after each neuron added.
    %(folder_figure)s
    %(synthetic)s
    """
    with report_style() as plt:
        fig, axes = plt.subplots(1, len(curves), figsize=(4.6 * len(curves), 3.4), constrained_layout=True,
                                 squeeze=False)
        for ax, (title, unit, curve) in zip(axes[0], curves):
            ax.plot(np.arange(len(curve)), curve, marker="o", ms=3)
            ax.set(xlabel="RBF neurons added", ylabel=f"training MSE ({unit})", title=title)
        fig.suptitle("Learning curves of newrb-style RBF networks (cf. Fig. 8.7)")
        return _save(fig, folder, "fig_8_7_learning_curve", synthetic)


@fill_doc
def translation_dof(fitted, labels, neutral, theme, wanted):
    """The named DOF, or the rotation DOF whose mean trajectory differs most (RMS)
    between the theme and neutral: ``(index among rotation DOFs, name)``.

    Parameters
    ----------
    fitted : motion_core.recognition.features.FittedFeatures
        The feature space fitted to the training cycles (its angles and DOF names).
    labels : ndarray of str, shape (n_cycles,)
        The class of each fitted cycle.
    neutral : str
        The neutral class.
    %(theme)s
    wanted : str or None
        A rotation DOF's name, or None to pick the one that differs most.

    Raises
    ------
    ParameterError
        If ``wanted`` is not a rotation DOF of the data.
    """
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


@fill_doc
def figure_8_8(cycle_set, theme, translator, dof, n_pcs, folder, *, synthetic: bool):
    """A held-out neutral cycle translated towards ``theme`` on one DOF under the
    thesis's contrasting goal, neuron and spread settings. Returns (file, facts).

    Parameters
    ----------
    %(cycle_set)s
    %(theme)s
    translator : dict
        Parameters of :class:`~motion_core.recognition.RBFTranslator` (``goal``,
        ``spread``, ``max_neurons``, ``selection``); each panel varies one of them.
    dof : str or None
        The DOF translated (:func:`translation_dof`; None picks it).
    n_pcs : int
        PCs of the feature space fitted to the training cycles.
    %(folder_figure)s
    %(synthetic)s
    """
    from motion_core.recognition import RBFTranslator, fit_features

    held_rows, held = _held_out_neutral(cycle_set)
    keep = [i for i in cycle_set.indices([cycle_set.neutral, theme]) if i not in held_rows]
    train = cycle_set.subset(keep)
    fitted = fit_features(train.clips, n_pcs=n_pcs)
    labels = train.label_array
    d, name = translation_dof(fitted, labels, train.neutral, theme, dof)
    rot = fitted.angles[..., fitted.space.rotation_mask]
    n_rows, s_rows = np.flatnonzero(labels == train.neutral), np.flatnonzero(labels == theme)
    k = min(len(n_rows), len(s_rows))
    test = fitted.space.angles([cycle_set.clips[held_rows[0]]])[..., fitted.space.rotation_mask]
    with report_style() as plt:
        fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), constrained_layout=True, sharey=True)
        for ax, (key, what, label, values) in zip(axes, FIG_8_8_PANELS):
            ax.plot(test[0, :, d], color="black", lw=1.5, label="neutral input (held out)")
            ax.plot(rot[s_rows, :, d].mean(axis=0), color="grey", ls=":", lw=1.5, label=f"mean {theme} (training)")
            for v, style in zip(values, ("-", "--")):
                net = RBFTranslator(**{**translator, key: v}).fit(rot[n_rows[:k]][..., [d]],
                                                                  rot[s_rows[:k]][..., [d]])
                ax.plot(net.predict(test[..., [d]])[0, :, 0], ls=style, lw=1.5, label="output, " + label.format(v))
            ax.set(xlabel="frame of the reference cycle", title=f"varying the {what}")
            ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2)
        axes[0].set_ylabel(f"{name} (deg)")
        fig.suptitle(f"Translation of a neutral cycle towards {theme} under different network settings "
                     f"(cf. Fig. 8.8)")
        return _save(fig, folder, "fig_8_8_translation", synthetic), {"dof": name, "held_out": held, "pairs": k}


@fill_doc
def table_figure(acc, themes, folder, *, synthetic: bool) -> str:
    """Table 8.1 as heatmaps, one panel per protocol.

    Parameters
    ----------
    %(acc_recognition)s
    %(themes_recognition)s
    %(folder_figure)s
    %(synthetic)s
    """
    import seaborn as sns

    protocols = list(dict.fromkeys(acc["protocol"]))
    with report_style() as plt:
        # the layout engine joins after the heat maps: seaborn draws the whole figure once per heat map
        # (to check its tick labels), and with constrained layout every such draw lays the figure out
        fig, axes = plt.subplots(1, len(protocols), figsize=(1.2 + 1.1 * len(themes) * len(protocols), 4.2),
                                 squeeze=False)
        for ax, protocol in zip(axes[0], protocols):
            d = acc[(acc["protocol"] == protocol) & acc["problem"].isin(themes)]
            wide = d.pivot_table(index=["classifier", "parameter"], columns="problem", values="accuracy", sort=False)
            wide.index = [f"{c} {p}" for c, p in wide.index]
            sns.heatmap(wide[list(themes)], annot=True, fmt=".0f", vmin=50, vmax=100, cmap="viridis", cbar=False,
                        ax=ax)
            ax.set(xlabel="theme (against neutral)", ylabel="classifier and parameter",
                   title=f"{protocol} protocol: percent correct")
        fig.suptitle("Binary recognition rates, theme against neutral (cf. Table 8.1)")
        fig.set_layout_engine("constrained")
        return _save(fig, folder, "table_8_1", synthetic)


@fill_doc
def confusion_figure(pred, classes, folder, *, synthetic: bool) -> str:
    """Multi-class confusion of each family's best parameter, one row per protocol.

    Parameters
    ----------
    %(pred_recognition)s
    classes : sequence of str
        The classes, in the order of rows and columns.
    %(folder_figure)s
    %(synthetic)s
    """
    import seaborn as sns

    multi = pred[pred["problem"] == "multiclass"]
    protocols = list(dict.fromkeys(multi["protocol"]))
    families = [f for f in R.FAMILIES if f in set(multi["classifier"])]
    size = 0.55 * len(classes) + 1.5
    with report_style() as plt:
        fig, axes = plt.subplots(len(protocols), len(families), figsize=(size * len(families),
                                                                         size * len(protocols)),
                                 squeeze=False)   # constrained layout after the heat maps, as in table_figure
        for r, protocol in enumerate(protocols):
            for c, family in enumerate(families):
                d = multi[(multi["protocol"] == protocol) & (multi["classifier"] == family)]
                best = d.groupby("parameter")["correct"].mean().idxmax()
                table = R.confusion(d[d["parameter"] == best], classes).drop(columns=["n"])
                sns.heatmap(table, annot=True, fmt=".2f", vmin=0, vmax=1, cmap="Blues", cbar=False, ax=axes[r][c],
                            annot_kws={"fontsize": 7})
                axes[r][c].set(xlabel="predicted class", ylabel="true class", title=f"{protocol}: {family} {best}")
                axes[r][c].tick_params(axis="y", labelrotation=0)
        fig.suptitle("Multi-class confusion (rows sum to 1): each family's best parameter")
        fig.set_layout_engine("constrained")
        return _save(fig, folder, "confusion_multiclass", synthetic)


@fill_doc
def learning_curves(fitted, cycle_set, theme, dof):
    """Fig. 8.7's networks, grown to every training cycle: PC 1 -> PC 2 of ``theme``'s
    ensemble, and the translator of one DOF; ``(title, unit, curve)`` each.

    Parameters
    ----------
    fitted : motion_core.recognition.features.FittedFeatures
        The feature space fitted to ``cycle_set``'s clips.
    %(cycle_set)s
    %(theme)s
    dof : str
        The rotation DOF whose translator is grown.
    """
    from motion_core.recognition import RBFNetwork

    labels = cycle_set.label_array
    rows = np.flatnonzero(labels == theme)
    pcs = fitted.pcs[rows]
    clf = RBFNetwork(spread="median").fit(pcs[:, :, 0], pcs[:, :, 1])
    names = [n for n, r in zip(fitted.space.dof_names, fitted.space.rotation_mask) if r]
    d = names.index(dof)
    rot = fitted.angles[..., fitted.space.rotation_mask]
    n_rows = np.flatnonzero(labels == cycle_set.neutral)
    k = min(len(rows), len(n_rows))
    tr = RBFNetwork(spread="median").fit(rot[n_rows[:k], :, d], rot[rows[:k], :, d])
    return [(f"{theme} ensemble: PC 1 → PC 2", "PC units²", clf.learning_curve_),
            (f"{theme} translator: {dof}", "deg²", tr.learning_curve_)]
