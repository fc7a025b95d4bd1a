"""Figures of an extraction: correlation against cue rate (Etemad 2014, Fig. 6.2) and the
parts of the main DOFs (Figs. 6.3-6.4)."""
from __future__ import annotations

import numpy as np

from .._plotting import agg_backend


def main_feature_dofs(features, count: int = 4) -> list[int]:
    """The ``count`` DOFs with the largest feature (movement + posture) range.

    Parameters
    ----------
    features : StyleFeatures
        Extracted features (:func:`motion_core.style.extraction.extract_style`).
    count : int
        The most DOFs returned.

    Returns
    -------
    list of int
        Column indices, largest range first; constant DOFs (NaN ``omega``) and DOFs without
        a feature are left out.
    """
    score = np.ptp(features.total(), axis=0)
    score[~np.isfinite(features.omega)] = 0
    return [int(i) for i in np.argsort(score)[::-1][:count] if score[i] > 0]


@agg_backend()
def plot_omega(curves: dict, path, *, count: int = 8):
    """``rho`` against ``omega`` for the DOFs in ``curves`` (an extraction's
    :attr:`~motion_core.style.StyleFeatures.curves`), the common rate curve ``G`` in
    black, each curve's chosen rate marked.

    Parameters
    ----------
    curves : dict
        Name -> (cue rates in Hz, correlations).
    path : str or Path
        The image file.
    count : int
        The most DOF curves drawn (those whose correlation varies most).

    Returns
    -------
    str or Path
        ``path``.
    """
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.2), constrained_layout=True)
    items = [(k, v) for k, v in curves.items() if k != "G (common rate)"]
    items.sort(key=lambda kv: -np.ptp(kv[1][1]))
    for name, (omega, rho) in items[:count]:
        line, = ax.plot(omega, rho, lw=1.0, label=str(name))
        k = int(np.argmax(rho))
        ax.plot(omega[k], rho[k], "o", color=line.get_color(), ms=4)
    if "G (common rate)" in curves:
        omega, g = curves["G (common rate)"]
        ax.plot(omega, g, color="black", lw=2.0, label="G (weighted mean)")
    ax.set_xlabel("cue rate omega (Hz)")
    ax.set_ylabel("correlation with warped neutral")
    ax.set_title("rho vs omega (cf. Etemad 2014, Fig. 6.2)")
    ax.legend(fontsize=7, ncol=2)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


@agg_backend()
def plot_parts(features, stylistic_values, path, *, count: int = 4):
    """Per main DOF: the input, the warped neutral, the movement and posture parts.

    Parameters
    ----------
    features : StyleFeatures
        Extracted features (:func:`motion_core.style.extraction.extract_style`); their
        warped neutral and parts are drawn.
    stylistic_values : ndarray, shape (n_frames, n_dofs)
        The input's (unwrapped) values the features were taken from.
    path : str or Path
        The image file.
    count : int
        The most DOFs (rows) drawn (:func:`main_feature_dofs`).

    Returns
    -------
    str or Path
        ``path``.
    """
    import matplotlib.pyplot as plt

    dofs = main_feature_dofs(features, count)
    fig, axes = plt.subplots(len(dofs), 2, figsize=(11, 2.3 * len(dofs)), sharex=True, constrained_layout=True,
                             squeeze=False)
    t = np.arange(features.n_frames) / features.fs
    for row, d in zip(axes, dofs):
        name = features.dof_names[d]
        row[0].plot(t, stylistic_values[:, d], color="tab:red", lw=1.4, label="stylistic input")
        if features.reference is not None:
            row[0].plot(t, features.reference[:, d], color="black", lw=1.2, label="neutral (CoTW-warped)")
        row[0].plot(t, stylistic_values[:, d] - features.movement[:, d], color="tab:blue", ls="--", lw=1.0,
                    label=f"cue spline ({features.omega[d]:.1f} Hz)")
        row[0].set_ylabel(name, fontsize=8)
        row[1].plot(t, features.movement[:, d], color="tab:green", lw=1.2, label="movement (Eq. 6.25)")
        row[1].plot(t, features.posture[:, d], color="tab:purple", lw=1.2, label="posture (Eq. 6.28)")
        row[1].axhline(0, color="0.7", lw=0.6)
    axes[0][0].legend(fontsize=7)
    axes[0][1].legend(fontsize=7)
    axes[-1][0].set_xlabel("time (s)")
    axes[-1][1].set_xlabel("time (s)")
    fig.suptitle(f"features of {features.metadata.get('stylistic', '?')} "
                 f"(time ratio {features.time_ratio:.2f}; cf. Figs. 6.3-6.4)", fontsize=9)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
