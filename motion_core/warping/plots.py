"""Figures of a warp: reference, length-matched input and output of the main DOFs, with
the segment boundaries (like Etemad 2014, Figs. 4.8-4.9)."""
from __future__ import annotations

import numpy as np

from .._plotting import agg_backend


def main_dofs(reference, weights, count: int = 4) -> list[int]:
    """The ``count`` DOFs with the largest weighted variance in the reference.

    Parameters
    ----------
    reference : MotionClip
        Its angles are unwrapped first.
    weights : ndarray, shape (n_dofs,)
        DOF weights ``u`` (Eq. 4.5) that scale each DOF's variance.
    count : int
        The most DOFs returned.

    Returns
    -------
    list of int
        Column indices, largest weighted variance first; DOFs of zero score are left out.
    """
    from ..preparation import unwrap_angles

    values = unwrap_angles(reference).values
    score = values.var(axis=0) * weights
    return [int(i) for i in np.argsort(score)[::-1][:count] if score[i] > 0]


@agg_backend()
def plot_warp(clip, reference, warped, result, path, *, weights="full", count: int = 4):
    """Save a figure with one panel per main DOF.

    Each panel shows the reference, the length-matched input and the CoTW output of one
    DOF over the reference's frames, with the segment boundaries in grey.

    Parameters
    ----------
    clip : MotionClip
        The input.
    reference : MotionClip
        The clip ``clip`` was warped onto, drawn beside the input and the result.
    warped : MotionClip
        The input warped onto the reference (:func:`~motion_core.warping.cotw_clip`).
    result : CoTWResult
        The warp (boundaries and parameters for the title).
    path : str or Path
        The image file; its suffix picks the format.
    weights : {"full", "legs", "arms"} or array_like
        Weights that choose the main DOFs (:func:`main_dofs`).
    count : int
        The most panels.

    Returns
    -------
    str or Path
        ``path``.
    """
    import matplotlib.pyplot as plt

    from ..preparation import unwrap_angles
    from ._utw import utw
    from .weights import weight_preset

    u = weight_preset(clip.skeleton, weights) if isinstance(weights, str) else np.asarray(weights, float)
    dofs = main_dofs(reference, u, count)
    ref = unwrap_angles(reference).values
    x_lm = utw(unwrap_angles(clip).values, reference.n_frames)
    fig, axes = plt.subplots(len(dofs), 1, figsize=(10, 2.2 * len(dofs)), sharex=True, constrained_layout=True)
    axes = np.atleast_1d(axes)
    t = np.arange(reference.n_frames)
    for ax, d in zip(axes, dofs):
        ax.plot(t, ref[:, d], color="black", lw=1.6, label="reference")
        ax.plot(t, x_lm[:, d], color="tab:blue", lw=1.0, ls="--", label="input (length-matched)")
        ax.plot(t, warped.values[:, d], color="tab:red", lw=1.2, label="CoTW output")
        for b in result.boundaries:
            ax.axvline(b, color="0.6", lw=0.6)
        ax.set_ylabel(_dof_label(clip, d), fontsize=8)
    axes[0].legend(fontsize=8, loc="upper right")
    axes[0].set_title(f"CoTW {clip.name} -> {reference.name}, lambda {result.segment_length}, "
                      f"delta {result.slack} (grey: segment boundaries)", fontsize=9)
    axes[-1].set_xlabel("reference frame")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _dof_label(clip, d: int) -> str:
    """A channel's name with its unit: BVH rotations are degrees, positions the clip's units."""
    name = clip.dof_names[d]
    unit = "degrees" if name.endswith("rotation") else clip.metadata.get("units", "skeleton units")
    return f"{name}\n({unit})"


@agg_backend()
def plot_search(search, path):
    """The rho, h and rho - v|h| matrices over (lambda, delta), like Etemad (2014)
    Figs. 4.10 and 4.12; the chosen pair is marked.

    Parameters
    ----------
    search : ParameterSearch
        The result of :func:`motion_core.warping.choose_parameters`: rho and h over the grid
        of lambda and delta.
    path : str or Path
        The image file.

    Returns
    -------
    str or Path
        ``path``.
    """
    import matplotlib.pyplot as plt

    panels = (("rho (correlation)", search.rho, "viridis"), ("h (distortion)", search.h, "magma"),
              (f"rho - {search.v:g}|h|", search.objective, "viridis"))
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8), constrained_layout=True)
    for ax, (title, data, cmap) in zip(axes, panels):
        im = ax.imshow(np.ma.masked_invalid(data), origin="lower", aspect="auto", cmap=cmap)
        ax.set_xticks(range(len(search.slacks)), search.slacks, fontsize=7)
        ax.set_yticks(range(len(search.segment_lengths)), search.segment_lengths, fontsize=7)
        ax.set(xlabel="slack delta (frames)", ylabel="segment length lambda (frames)", title=title)
        i = list(search.segment_lengths).index(search.segment_length)
        j = list(search.slacks).index(search.slack)
        ax.plot(j, i, marker="o", mfc="none", mec="red", ms=10, mew=2)
        fig.colorbar(im, ax=ax, shrink=0.85)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
