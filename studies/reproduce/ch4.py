"""Chapter 4: correlation-optimized time warping (Etemad 2014).

* ``timings`` - Table 4.3: UTW, DTW, CTW and CoTW (segment 40, slack 20) timed in this
  run on six pairs cut to the thesis's lengths (310, 166, 155, 328, 228, 102 frames);
* ``signals`` - Figs. 4.8-4.9 on a sinusoid and a sum of sinusoids, and Fig. 4.6 (c);
* ``search`` - Figs. 4.7, 4.10-4.12: one joint angle of a tired walk onto an energetic
  one over the (segment, slack) grid, without and with the distortion term (Eq. 4.8),
  and the posture correlation matrices of the two walks before and after CoTW;
* ``reference`` - Fig. 4.13: references for 15 trajectories (and 3 smoothed copies) by
  the similarity index (Eq. 4.9), mean, median, maximum and minimum;
* ``quality`` - Fig. 4.14 and its one-way ANOVAs on six pairs of walks.
"""
from __future__ import annotations

import numpy as np

from .registry import Chapter, Part
from .results import FigureOut, PartResult, Reproduced
from motion_core.infrastructure.docs import fill_doc

LENGTHS = (310, 166, 155, 328, 228, 102)          # Table 4.3's six sequences
TIMED = ("UTW", "DTW", "CTW", "CoTW")
#: the distortion weight v of Eq. 4.8 for Fig. 4.11's second warp (the thesis gives none)
DISTORTION_V = 1.0
QUALITY_CLASSES = ("energetic", "old", "tired", "feminine", "masculine", "young")   # dataset-2's six styles
WALKER_QUALITY = ("happy", "sad", "tired", "energetic", "feminine", "masculine")
ALL_CLASSES = ("neutral", "energetic", "tired", "feminine", "masculine", "old", "young", "happy", "sad")



def _treadmill(clip):
    from motion_core import remove_global_displacement, trim_idle

    return remove_global_displacement(trim_idle(clip))


# -- Table 4.3 -------------------------------------------------------------------------------
def _timing_walks(ctx) -> list:
    from motion_core import generate_walk

    src = ctx.source
    if src.real:
        return [w for d in ("dataset-1", "dataset-2") for c in ALL_CLASSES if src.has(c, d) for w in src.walks(c, d)]
    # long enough for the 361-frame input of the 328-frame pair
    return [generate_walk(s, actor_index=a, trial=1, cycles=12, fps=30)
            for s in ("neutral", "sad", "happy", "tired") for a in (1, 2)]


@fill_doc
def run_timings(ctx, folder) -> PartResult:
    """Table 4.3: the run times of UTW, DTW, CTW and CoTW on pairs of joint-angle sequences of growing length.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from motion_core.warping import cotw, ctw_warp, dtw_warp, utw
    from motion_core.warping.comparison import cut_pairs, moving_joint_angles, time_warps

    pairs = cut_pairs([moving_joint_angles(w) for w in _timing_walks(ctx)], LENGTHS,
                      np.random.default_rng([ctx.seed, 43]))
    cotw(*pairs[-1], 40, 20)                      # compile (or load) the numba kernel before timing
    methods = {"UTW": lambda x, r: utw(x, r.shape[0]), "DTW": dtw_warp, "CTW": ctw_warp,
               "CoTW": lambda x, r: cotw(x, r, 40, 20)}
    repeats = ctx.pick(1, 3)
    times = time_warps(pairs, methods, repeats)
    label = f"{ctx.source.label()}: six pairs cut to the thesis's lengths, timed on this machine"
    result = PartResult()
    mean = {m: float(np.mean(times[m])) for m in TIMED}
    for m in TIMED:
        result.values[f"t4_3_{m.lower()}"] = Reproduced(mean[m], data=label, sd=float(np.std(times[m], ddof=1)))
    for key, (a, b) in {"cotw_utw": ("CoTW", "UTW"), "cotw_dtw": ("CoTW", "DTW"), "ctw_dtw": ("CTW", "DTW"),
                        "cotw_ctw": ("CoTW", "CTW")}.items():
        result.values[f"t4_3_ratio_{key}"] = Reproduced(mean[a] / mean[b], data=label)
    result.tables["Table 4.3 per pair: median milliseconds of "
                  f"{repeats} run(s), {pairs[0][1].shape[1]} DOFs"] = [
        {"reference frames": str(r.shape[0]), "input frames": str(x.shape[0]),
         **{m: f"{1e3 * times[m][k]:.2f}" for m in TIMED}} for k, (x, r) in enumerate(pairs)]
    result.figures.append(FigureOut("table_4_3", ctx.rel(folder / _timing_figure(mean, times, folder)),
                                    "Mean run time (± SD over the six pairs) in this run beside the thesis's MATLAB "
                                    "times, on a log scale.", synthetic_motion=not ctx.source.real))
    return result


def _timing_figure(mean, times, folder) -> str:
    from analysis.plotting import report_style, save_figure

    from .published import load_published

    pub = load_published()
    x = np.arange(len(TIMED))
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(6.4, 3.8), constrained_layout=True)
        ours = [mean[m] for m in TIMED]
        ax.bar(x - 0.2, ours, 0.4, yerr=[np.std(times[m], ddof=1) for m in TIMED], capsize=3, label="affectlab, this run")
        thesis = [pub.value(f"t4_3_{m.lower()}") for m in TIMED]
        ax.bar(x + 0.2, [v.value for v in thesis], 0.4, yerr=[v.sd for v in thesis], capsize=3,
               label="thesis (MATLAB, Table 4.3)", color="0.6")
        ax.set_yscale("log")
        ax.set_xticks(x, TIMED)
        ax.set(ylabel="seconds per warp (log scale)", title="Run time of the warping methods (cf. Table 4.3)")
        ax.legend(fontsize=8)
        return save_figure(fig, folder, "table_4_3", synthetic=False)


# -- Figs. 4.6 (c), 4.8, 4.9 ----------------------------------------------------------------
def signals(m: int = 80):
    """Fig. 4.8's pair: a sinusoid reference and, as input, a sum of sinusoids whose
    main one runs on a bent clock; shapes (m, 1).

    Parameters
    ----------
    m : int, default 80
        Frames of each signal.

    Returns
    -------
    x, ref : ndarray, shape (m, 1)
        The input and the reference.
    """
    t = np.arange(m) / (m - 1)
    ref = np.sin(2 * np.pi * 3 * t)
    clock = t + 0.045 * np.sin(2 * np.pi * t) + 0.02 * np.sin(4 * np.pi * t)
    x = np.sin(2 * np.pi * 3 * clock) + 0.3 * np.sin(2 * np.pi * 7 * t + 0.5)
    return x[:, None], ref[:, None]


def _warp_curve(x, ref, settings):
    """``(setting, correlation, warped or None)`` for each (lambda, delta); None where
    the segment is longer than half the sequence (no warping: the length-matched input)."""
    from motion_core.warping import cotw, utw, weighted_correlation

    out = []
    for lam, delta in settings:
        warped = cotw(x, ref, lam, delta).warped if lam <= ref.shape[0] // 2 else utw(x, ref.shape[0])
        out.append(((lam, delta), weighted_correlation(warped, ref), warped))
    return out


@fill_doc
def run_signals(ctx, folder) -> PartResult:
    """Figs. 4.6 (c), 4.8 and 4.9: CoTW of the sinusoid pair (:func:`signals`) over slacks and segment lengths.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    x, ref = signals()
    result = PartResult()
    slacks = _warp_curve(x, ref, [(23, d) for d in range(0, 20)])   # every slack: the plateau is a number
    best = max(c for _, c, _ in slacks)
    plateau = next(s[1] for s, c, _ in slacks if c >= best - 1e-3)
    result.values["f4_8_delta"] = Reproduced(plateau, data="computed: our sinusoids (m = 80)",
                                            note=f"correlation {slacks[0][1]:.3f} at slack 0, {best:.3f} at best")
    lambdas = _warp_curve(x, ref, [(lam, lam - 4) for lam in range(5, 41)])
    best_lam = max(lambdas, key=lambda r: r[1])[0][0]
    result.values["f4_9_lambda"] = Reproduced(best_lam, data="computed: our sinusoids (m = 80)")
    shown_d = [r for r in slacks if r[0][1] in (1, 3, 5, 7, 9, 13, 19)]
    shown_l = [r for r in _warp_curve(x, ref, [(lam, lam - 4) for lam in (5, 8, 10, 15, 23, 30, 45)])]
    result.figures.append(FigureOut("fig_4_8", ctx.rel(folder / _panels(x, ref, shown_d, "slack", folder, "fig_4_8")),
                                    f"Segment length 23, slack 1 to 19: the warp stops changing from slack "
                                    f"{plateau} on (correlation within 0.001 of its best, {best:.3f}).", computed=True))
    result.figures.append(FigureOut("fig_4_9", ctx.rel(folder / _panels(x, ref, shown_l, "segment", folder, "fig_4_9")),
                                    f"Segment lengths 5 to 45 with the largest slack (segment - 4); 45 is more than "
                                    f"half of the 80 frames, so nothing warps; the best is {best_lam}.", computed=True))
    walk = ctx.source.walks("neutral")[0]
    from motion_core.warping.comparison import moving_joint_angles

    a = moving_joint_angles(_treadmill(walk))
    d = int(np.argmax(a.var(axis=0)))
    shifted = np.corrcoef(a[:, d], a[:, d] + 30.0)[0, 1]
    result.values["f4_6_c"] = Reproduced(float(shifted), data=f"computed on {walk.name} ({ctx.source.label()}) + 30 deg")
    return result


def _panels(x, ref, runs, what, folder, name) -> str:
    from analysis.plotting import report_style, save_figure

    with report_style() as plt:
        fig, axes = plt.subplots(len(runs), 1, figsize=(7.5, 1.35 * len(runs) + 0.6), sharex=True,
                                 constrained_layout=True)
        for ax, ((lam, delta), corr, warped) in zip(axes, runs):
            ax.plot(ref[:, 0], color="black", lw=1.4, label="reference")
            ax.plot(np.interp(np.linspace(0, len(x) - 1, len(ref)), np.arange(len(x)), x[:, 0]), color="tab:blue",
                    ls="--", lw=1.0, label="input (length-matched)")
            ax.plot(warped[:, 0], color="tab:red", lw=1.2, label="CoTW output")
            if lam <= len(ref) // 2:
                for b in range(lam, len(ref) - lam + 1, lam):
                    ax.axvline(b, color="0.75", lw=0.6)
            ax.set_ylabel(f"{what}\n{delta if what == 'slack' else lam}", fontsize=8)
            ax.text(0.99, 0.05, f"rho {corr:.3f}", transform=ax.transAxes, ha="right", fontsize=7)
        axes[0].legend(fontsize=7, ncol=3, loc="upper center", bbox_to_anchor=(0.5, 1.6))
        axes[-1].set_xlabel("frame")
        return save_figure(fig, folder, name, synthetic=False)


# -- Figs. 4.7, 4.10-4.12 -------------------------------------------------------------------
def _hip_flexion(clip) -> int:
    from motion_core import joint_map
    from motion_core.style.themes import anatomical_channel

    jm = joint_map(clip.skeleton, family=clip.metadata.get("family"))
    return clip.dof_names.index(anatomical_channel(clip, jm["right_hip"], "flex"))


@fill_doc
def run_search(ctx, folder) -> PartResult:
    """Figs. 4.7 and 4.10-4.12: the parameter search of CoTW on a tired and an energetic walk.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from dataclasses import replace

    from motion_core.preparation import unwrap_angles
    from motion_core.warping import choose_parameters, cotw

    n_cycles = ctx.pick(3, 4)
    tired, energetic = (_cycles_of(ctx.source.walks(c)[0], n_cycles) for c in ("tired", "energetic"))
    d = _hip_flexion(tired)
    x, ref = (unwrap_angles(c).values[:, d:d + 1] for c in (tired, energetic))
    step = ctx.pick(4, 2)
    lambdas = np.arange(8, min(40, ref.shape[0] // 2) + 1, step)
    slacks = np.arange(0, lambdas.max() - 3, step)
    search = choose_parameters(x, ref, segment_lengths=lambdas, slacks=slacks)
    data = f"{tired.name} onto {energetic.name}, {tired.dof_names[d]} ({ctx.source.label('dataset-1')})"
    result = PartResult()
    result.values["f4_10_lambda"] = Reproduced(search.segment_length, data=data)
    result.values["f4_10_delta"] = Reproduced(search.slack, data=data)
    objective = search.rho - DISTORTION_V * np.abs(search.h)
    i, j = np.unravel_index(np.nanargmax(objective), objective.shape)
    with_h = replace(search, segment_length=int(lambdas[i]), slack=int(slacks[j]), objective=objective,
                     v=DISTORTION_V, result=cotw(x, ref, int(lambdas[i]), int(slacks[j])))
    syn = not ctx.source.real
    result.figures.append(FigureOut("fig_4_10", ctx.rel(folder / _grid_figure(search, with_h, folder, "fig_4_10", 1)),
                                    f"Correlation of the output with the reference over the grid, {data}, "
                                    f"{n_cycles} gait cycles each; the best cell (circled) is segment "
                                    f"{search.segment_length}, slack {search.slack}.", synthetic_motion=syn))
    result.figures.append(FigureOut("fig_4_12", ctx.rel(folder / _grid_figure(search, with_h, folder, "fig_4_12", 2)),
                                    f"The distortion h (Eq. 4.7) and rho - {DISTORTION_V:g}|h| over the same grid; "
                                    f"with the distortion the best cell (circled) moves to segment "
                                    f"{with_h.segment_length}, slack {with_h.slack}.", synthetic_motion=syn))
    result.figures.append(FigureOut("fig_4_11", ctx.rel(folder / _distortion_figure(x, ref, search, with_h, folder)),
                                    f"Top: warped with the best correlation alone (v = 0); bottom: with v = "
                                    f"{DISTORTION_V:g}, which trades some alignment for less distortion.",
                                    synthetic_motion=syn))
    result.figures.append(_posture_matrices(ctx, folder, tired, energetic))
    return result


def _cycles_of(walk, n: int):
    """The treadmill walk from its first accepted cycle's start to the end of its n-th."""
    from motion_core import segment_cycles

    clip = _treadmill(walk)
    found = segment_cycles(clip, accepted_only=True)[:n]
    return clip.with_values(clip.values[found[0].start:found[-1].stop], name=clip.name)


def _grid_figure(plain, with_h, folder, name, which) -> str:
    """Fig. 4.10 (``which`` 1: rho, best cell circled) or Fig. 4.12 (2: h, and rho - v|h|
    with its best cell circled)."""
    from analysis.plotting import report_style, save_figure

    panels = ([("rho: correlation with the reference", plain.rho, "viridis", plain)] if which == 1 else
              [("h: distortion (Eq. 4.7)", plain.h, "magma", None),
               (f"rho - {with_h.v:g}|h| (Eq. 4.8)", with_h.objective, "viridis", with_h)])
    with report_style() as plt:
        fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.0), constrained_layout=True, squeeze=False)
        for ax, (title, data, cmap, best) in zip(axes[0], panels):
            im = ax.imshow(np.ma.masked_invalid(data), origin="lower", aspect="auto", cmap=cmap)
            ax.set_xticks(range(len(plain.slacks)), plain.slacks, fontsize=7)
            ax.set_yticks(range(len(plain.segment_lengths)), plain.segment_lengths, fontsize=7)
            ax.set(xlabel="slack delta (frames)", ylabel="segment length lambda (frames)", title=title)
            ax.grid(False)
            if best is not None:
                ax.plot(list(plain.slacks).index(best.slack), list(plain.segment_lengths).index(best.segment_length),
                        marker="o", mfc="none", mec="red", ms=11, mew=2)
            fig.colorbar(im, ax=ax, shrink=0.85)
        return save_figure(fig, folder, name, synthetic=False)


def _distortion_figure(x, ref, plain, with_h, folder) -> str:
    from analysis.plotting import report_style, save_figure
    from motion_core.warping import utw

    x_lm = utw(x, ref.shape[0])
    with report_style() as plt:
        fig, axes = plt.subplots(2, 1, figsize=(8, 4.6), sharex=True, constrained_layout=True)
        for ax, s, title in ((axes[0], plain, "v = 0"), (axes[1], with_h, f"v = {with_h.v:g}")):
            ax.plot(ref[:, 0], color="black", lw=1.4, label="reference (energetic)")
            ax.plot(x_lm[:, 0], color="tab:blue", ls="--", lw=1.0, label="input (tired, length-matched)")
            ax.plot(s.result.warped[:, 0], color="tab:red", lw=1.2, label="CoTW output")
            ax.set(ylabel="hip flexion (deg)", title=f"{title}: segment {s.segment_length}, slack {s.slack}")
        axes[0].legend(fontsize=7, ncol=3)
        axes[1].set_xlabel("frame of the reference")
        return save_figure(fig, folder, "fig_4_11", synthetic=False)


def _posture_correlation(a, b) -> np.ndarray:
    """Correlation of every posture (frame) of ``a`` with every posture of ``b``, each DOF
    first standardised over both walks (so a DOF's mean does not decide)."""
    both = np.vstack([a, b])
    z = (both - both.mean(axis=0)) / np.where(both.std(axis=0) > 0, both.std(axis=0), 1.0)
    za, zb = z[:len(a)], z[len(a):]
    za = (za - za.mean(axis=1, keepdims=True)) / np.maximum(za.std(axis=1, keepdims=True), 1e-12)
    zb = (zb - zb.mean(axis=1, keepdims=True)) / np.maximum(zb.std(axis=1, keepdims=True), 1e-12)
    return za @ zb.T / a.shape[1]


def _posture_matrices(ctx, folder, a_clip, b_clip) -> FigureOut:
    from analysis.plotting import report_style, save_figure
    from motion_core.alignment import default_cotw_parameters
    from motion_core.warping import cotw, utw
    from motion_core.warping.comparison import joint_angle_pair

    a, b = joint_angle_pair(a_clip, b_clip)
    m = min(b.shape[0], ctx.pick(120, 200))
    b = b[:m]
    before = _posture_correlation(utw(a, m), b)
    lam, delta = default_cotw_parameters(m)
    after = _posture_correlation(cotw(a, b, lam, delta).warped, b)
    diag = (float(np.mean(np.diag(before))), float(np.mean(np.diag(after))))
    with report_style() as plt:
        fig, axes = plt.subplots(1, 2, figsize=(9, 4.2), constrained_layout=True)
        for ax, mat, title in ((axes[0], before, "before (UTW only)"), (axes[1], after, f"after CoTW ({lam}, {delta})")):
            im = ax.imshow(mat, vmin=-1, vmax=1, cmap="RdBu_r", origin="lower")
            ax.set(title=title, xlabel=f"frame of {b_clip.name}", ylabel=f"frame of {a_clip.name}")
        fig.colorbar(im, ax=axes, shrink=0.8, label="posture correlation")
        name = save_figure(fig, folder, "fig_4_7", synthetic=False)
    change = "rises" if diag[1] > diag[0] + 0.005 else "falls" if diag[1] < diag[0] - 0.005 else "hardly changes"
    return FigureOut("fig_4_7", ctx.rel(folder / name),
                     f"Whole-body postures (every moving joint angle, each standardised); the mean of the diagonal "
                     f"{change} with CoTW ({diag[0]:.3f} after UTW alone, {diag[1]:.3f} after CoTW).",
                     synthetic_motion=not ctx.source.real)


# -- Fig. 4.13 -------------------------------------------------------------------------------
def _foot_trajectories(ctx):
    """15 trajectories of the right ankle's flexion (first accepted cycle of 15 walks)
    and 3 heavily smoothed copies (low-pass), as (n_frames, 1) arrays with names."""
    from scipy.signal import butter, filtfilt

    from motion_core import joint_map
    from motion_core.cycles import walk_cycles
    from motion_core.preparation import unwrap_angles
    from motion_core.style.themes import anatomical_channel

    src = ctx.source
    dataset = "dataset-2" if src.real else "dataset-1"
    walks = [w for c in ALL_CLASSES if src.has(c, dataset) for w in src.walks(c, dataset)][:15]
    cycles = [walk_cycles(w)[0] for w in walks]
    jm = joint_map(cycles[0].skeleton, family=cycles[0].metadata.get("family"))
    dof = anatomical_channel(cycles[0], jm["right_ankle"], "flex")    # one channel for all (one skeleton)
    out = [(c.name, unwrap_angles(c).values[:, [c.dof_names.index(dof)]]) for c in cycles]
    b, a = butter(2, 0.12)
    out += [(f"{name} smoothed", filtfilt(b, a, arr, axis=0, padlen=min(len(arr) - 1, 9))) for name, arr in out[:3]]
    return out


@fill_doc
def run_reference(ctx, folder) -> PartResult:
    """Fig. 4.13: the reference a set of foot trajectories is aligned to, by each method of choosing it.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from analysis.plotting import report_style, save_figure
    from motion_core.alignment import default_cotw_parameters
    from motion_core.warping import align_all, select_reference, utw

    named = _foot_trajectories(ctx)
    arrays = [a for _, a in named]
    m = int(np.median([len(a) for a in arrays]))
    choices = {method: select_reference(arrays, method=method) for method in ("similarity", "mean", "median", "max", "min")}
    lam, delta = default_cotw_parameters(m)
    aligned = align_all(arrays, lam, delta, reference=choices["similarity"].index)
    with report_style() as plt:
        fig, axes = plt.subplots(2, 3, figsize=(11, 5.8), sharey=True, constrained_layout=True)
        for ax, (method, choice) in zip(axes.flat, choices.items()):
            for a in arrays:
                ax.plot(utw(a, m)[:, 0], color="0.75", lw=0.8)
            ax.plot(utw(choice.reference, m)[:, 0], color="tab:red", lw=2)
            ax.set_title(f"{method}" + (f": {named[choice.index][0]}" if choice.index is not None else ""), fontsize=8)
        for w in aligned.warped:
            axes.flat[5].plot(w[:, 0], color="tab:blue", lw=0.8)
        axes.flat[5].plot(aligned.reference.reference[:, 0], color="tab:red", lw=2)
        axes.flat[5].set_title(f"all warped onto the similarity choice (CoTW {lam}, {delta})", fontsize=8)
        for ax in axes[:, 0]:
            ax.set_ylabel("right ankle flexion (deg)")
        for ax in axes[1]:
            ax.set_xlabel("frame (length-matched)")
        fig.suptitle(f"References for {len(arrays)} trajectories (red), "
                     f"{ctx.source.label('dataset-2' if ctx.source.real else None)} (cf. Fig. 4.13)")
        name = save_figure(fig, folder, "fig_4_13", synthetic=False)
    picked = named[choices["similarity"].index][0]
    result = PartResult()
    result.figures.append(FigureOut("fig_4_13", ctx.rel(folder / name),
                                    f"15 first cycles of different walks and 3 low-passed copies; the similarity index "
                                    f"picks {picked}, an original trajectory, while the mean and median are computed "
                                    f"ones and the maximum and minimum zig-zag.", synthetic_motion=not ctx.source.real))
    return result


# -- Fig. 4.14 -------------------------------------------------------------------------------
def _quality_pairs(ctx) -> list:
    src = ctx.source
    if src.real:
        return [(c, src.walks(c, "dataset-2")[0], src.walks(c, "dataset-2")[2]) for c in QUALITY_CLASSES]
    return [(c, src.walks(c)[0], src.walks(c)[2]) for c in WALKER_QUALITY]


def quality_grid(m: int, n: int):
    """Segment lengths from 10 frames to a third of the reference and slacks from 2
    frames to the largest segment's bound (``delta <= lambda - 4``), ``n`` of each,
    spaced geometrically: short segments with small slack and long ones with large.

    Parameters
    ----------
    m : int
        Frames of the reference.
    n : int
        Values of each (fewer when rounding makes two equal).

    Returns
    -------
    lambdas, slacks : ndarray of int

    Examples
    --------
    >>> [a.tolist() for a in quality_grid(300, 3)]
    [[10, 32, 100], [2, 9, 45]]
    """
    lambdas = np.unique(np.geomspace(10, max(10, m // 3), n).round().astype(int))
    slacks = np.unique(np.geomspace(2, max(2, 0.45 * lambdas.max()), n).round().astype(int))
    return lambdas, slacks


@fill_doc
def run_quality(ctx, folder) -> PartResult:
    """Fig. 4.14: the quality of each warping method (distance and correlation after warping) over a grid of CoTW's parameters.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from scipy import stats

    from motion_core.warping.comparison import METHODS, joint_angle_pair, warp_quality

    rows, dist, corr, names = [], {m: [] for m in METHODS}, {m: [] for m in METHODS}, []
    for cls, a, b in _quality_pairs(ctx):
        names.append(cls)
        x, ref = joint_angle_pair(_treadmill(a), _treadmill(b))
        lambdas, slacks = quality_grid(ref.shape[0], ctx.pick(3, 5))
        q = warp_quality(x, ref, segment_lengths=lambdas, slacks=slacks)
        top = max(v["distance"] for v in q.values())
        for m in METHODS:
            dist[m].append(q[m]["distance"] / top)
            corr[m].append(q[m]["correlation"])
            rows.append({"pair": f"{a.name} / {b.name}", "method": m, "normalised distance": f"{q[m]['distance'] / top:.3f}",
                         "correlation": f"{q[m]['correlation']:.3f}", "still frames": str(q[m]["still_frames"]),
                         "CoTW (segment, slack)": f"({q[m]['segment_length']}, {q[m]['slack']})" if m == "CoTW" else ""})
    data = f"{ctx.source.label('dataset-2' if ctx.source.real else None)}: {len(dist['UTW'])} pairs of walks"
    result = PartResult()
    for key, table, methods in (("dist_all", dist, METHODS), ("dist_no_utw", dist, METHODS[1:]),
                                ("corr_all", corr, METHODS), ("corr_no_utw", corr, METHODS[1:])):
        groups = [table[m] for m in methods]
        f = stats.f_oneway(*groups)
        df = (len(groups) - 1, sum(map(len, groups)) - len(groups))
        result.values[f"f4_14_{key}"] = Reproduced(float(f.statistic), data=data, df=df, p=float(f.pvalue))
    result.tables["Fig. 4.14 per pair and method"] = rows
    result.figures.append(FigureOut("fig_4_14", ctx.rel(folder / _quality_figure(dist, corr, names, folder, data)),
                                    "Per pair of walks, each method's distance per frame per DOF to the reference "
                                    "(divided by the pair's largest) and correlation with it.",
                                    synthetic_motion=not ctx.source.real))
    return result


def _quality_figure(dist, corr, names, folder, data) -> str:
    from analysis.plotting import report_style, save_figure
    from motion_core.warping.comparison import METHODS

    n = len(dist["UTW"])
    x = np.arange(n)
    with report_style() as plt:
        fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), constrained_layout=True)
        for ax, table, label in ((axes[0], dist, "normalised distance per frame per DOF"), (axes[1], corr, "correlation")):
            for k, m in enumerate(METHODS):
                ax.bar(x + (k - 1.5) * 0.2, table[m], 0.2, label=m)
            ax.set(xlabel="pair of walks (style)", ylabel=label)
            ax.set_xticks(x, names, rotation=20)
        axes[1].set_ylim(min(min(corr[m]) for m in METHODS) - 0.05, 1.0)
        axes[0].legend(fontsize=7, ncol=4)
        fig.suptitle(f"Alignment by method, {data} (cf. Fig. 4.14)")
        return save_figure(fig, folder, "fig_4_14", synthetic=False)


def _walk_files(ctx):
    return ctx.source.data_files(ALL_CLASSES)


CHAPTER = Chapter(4, (
    Part("timings", run_timings, _walk_files, "Table 4.3"),
    Part("signals", run_signals, _walk_files, "Figs. 4.6 (c), 4.8, 4.9"),
    Part("search", run_search, _walk_files, "Figs. 4.7, 4.10-4.12"),
    Part("reference", run_reference, _walk_files, "Fig. 4.13"),
    Part("quality", run_quality, _walk_files, "Fig. 4.14"),
))
