"""Chapter 5: perception of affect from single and multiple limbs (Etemad 2014).

* ``averages`` - from the motion: neutral, happy and sad gait cycles CoTW-aligned and
  averaged, the affective ones speed-matched to neutral by UTW (5.2.2-5.2.3), the 14
  region substitutions of Table 5.1; Fig. 5.3 (marker loops) and Fig. 5.4 (key frames).
* ``perception`` - simulated studies of 25 participants (the thesis's number) through the
  additivity analysis (:mod:`analysis.additivity.model`, :mod:`analysis.additivity.stats`):
  validation answers follow Table 5.2; ratings follow the additivity observer
  (:class:`studies.additivity.simulate.ObserverModel`) with the thesis's offsets C and
  region levels whose sums follow from its numbers (see :data:`REGION_LEVELS`). Figs.
  5.5-5.9 and Table 5.2 of the first study; every number the median (and central 95%)
  over the studies.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from .registry import Chapter, Part
from .results import FigureOut, PartResult, summarise
from motion_core.infrastructure.docs import fill_doc

CLASSES = ("neutral", "happy", "sad")
#: Single-region levels of the simulated observers (on 0..1, neutral 0 and the full walk
#: 1). The thesis prints no single-region means (only Fig. 5.5), but its numbers fix their
#: sums: the mean calculated rating of the ten multi-region stimuli is 0.6 x the sum of
#: the four single-region means, and C plus the mean perceived rating implied by each
#: regression line (calculated = slope x perceived + intercept, see the errata) gives
#: about 0.6 for happy and 1.02 for sad: sums near 1.0 and 1.7 (1.8 here, so the uncapped
#: sad offset, which is not set, comes out near the thesis's). The split between regions
#: is ours (happy weaker from single regions, as 5.3 says).
REGION_LEVELS = {"happy": {"H": 0.15, "T": 0.20, "A": 0.35, "L": 0.30},
                 "sad": {"H": 0.50, "T": 0.50, "A": 0.35, "L": 0.45}}
#: rating noise of the simulated observers (scale units of the 7-point scale) and the
#: person-to-person spread of their levels: chosen so that the one-way F over conditions
#: comes out near the thesis's (its raters' noise is not published)
RATING_NOISE = 1.0
PERSON_SD = 0.12
#: spread of each combination's departure from the additive model in a study, chosen so
#: the SE of C over the ten combinations comes out near the thesis's (Fig. 5.9)
COMBINATION_SD = 0.07


# -- averages --------------------------------------------------------------------------------
@fill_doc
def run_averages(ctx, folder) -> PartResult:
    """The additivity study's average walks and stimuli (section 5.2): per class the average of its cycles, and the region substitutions of Table 5.1.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from motion_core import joint_map
    from motion_core.alignment import average_cycles
    from motion_core.cycles import closure_error
    from motion_core.warping import utw
    from studies.additivity.build import substitute
    from studies.additivity.config import table_5_1

    src = ctx.source
    limit = 16                        # the thesis's cycles per class (5.2.2)
    averages, used = {}, {}
    for cls in CLASSES:
        cycles = src.cycles(cls, limit)
        averages[cls] = average_cycles(cycles, name=f"average_{cls}")
        used[cls] = cycles
    neutral = averages["neutral"]
    jmap = joint_map(neutral.skeleton, family=neutral.metadata.get("family"))
    masks = {r: jmap.region_dofs(r) for r in "HTAL"}
    speed_matched = {c: (neutral if c == "neutral" else neutral.with_values(utw(averages[c].values, neutral.n_frames),
                                                                            name=f"{c}_speed_matched"))
                     for c in CLASSES}
    stimuli = [substitute(neutral.values, speed_matched[c].values, masks, combo)
               for c in ("happy", "sad") for combo in table_5_1()]
    result = PartResult()
    rows = []
    for cls in CLASSES:
        clip = averages[cls]
        _, rel = closure_error(clip, 0, clip.n_frames - 1)
        rows.append({"class": cls, "cycles averaged": str(len(used[cls])), "reference cycle": clip.metadata["reference"],
                     "frames": str(clip.n_frames), "duration (s)": f"{clip.n_frames / clip.fps:.2f}",
                     "speed ratio to neutral": f"{clip.n_frames / neutral.n_frames:.2f}",
                     "loop seam (% height)": f"{100 * rel:.2f}"})
    result.tables["Average walks (5.2.2): cycles, reference chosen by Eq. 4.9, and the loop's seam"] = rows
    result.notes.append(f"{len(stimuli)} region substitutions of Table 5.1 (14 per affective class) built from the "
                        f"speed-matched averages of {src.label('dataset-1')}, plus neutral and the two full walks.")
    syn = not src.real
    result.figures.append(FigureOut("fig_5_3", _trajectories(speed_matched, folder, ctx),
                                    "Right wrist, left ankle and head over one speed-matched average cycle of "
                                    "each class, about each path's mean; a smooth closed loop means the cycle "
                                    "repeats without a jump.", synthetic_motion=syn))
    result.figures.append(FigureOut("fig_5_4", _frames(speed_matched, folder, ctx),
                                    "Six key frames of each average walk (point lights and stick figure, frontal "
                                    "view raised 15 degrees).", synthetic_motion=syn))
    return result


def _trajectories(clips, folder, ctx) -> str:
    """One panel per marker, one closed loop per class, each about its own mean."""
    from stimuli.display import figure_points
    from stimuli.projection import Camera

    from analysis.plotting import report_style, save_figure
    from motion_core.families import MARKERS

    markers = ("right_wrist", "left_ankle", "head")
    screens = {cls: figure_points(clip, Camera(azimuth=15.0, elevation=15.0)) for cls, clip in clips.items()}
    with report_style() as plt:
        fig, axes = plt.subplots(1, len(markers), figsize=(3.6 * len(markers), 3.8), constrained_layout=True)
        for ax, m in zip(axes, markers):
            for cls, xy in screens.items():
                path = xy[:, MARKERS.index(m)] - xy[:, MARKERS.index(m)].mean(axis=0)
                loop = np.vstack([path, path[:1]])
                line, = ax.plot(loop[:, 0], loop[:, 1], lw=1.4, label=cls)
                ax.plot(*loop[0], "o", ms=4, color=line.get_color())
            ax.set(title=m.replace("_", " "), xlabel="screen x about the mean (skeleton units)")
            ax.set_aspect("equal", adjustable="datalim")
        axes[0].set_ylabel("screen y about the mean (skeleton units)")
        fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncol=3, fontsize=8,
                   title="average cycle")
        fig.suptitle(f"Marker paths over one average cycle, closed to the first frame (dot) "
                     f"({ctx.source.label('dataset-1')}; cf. Fig. 5.3)")
        return ctx.rel(folder / save_figure(fig, folder, "fig_5_3", synthetic=False))


def _frames(clips, folder, ctx) -> str:
    from stimuli.display import DisplayStyle, build_stimulus
    from stimuli.output import contact_sheet

    style = DisplayStyle(width=200, height=240, mode="both", dot_radius=3, line_width=2)
    rows = [build_stimulus(c, style=style).frames for c in clips.values()]
    path = contact_sheet(rows, folder / "fig_5_4.png", titles=list(clips))
    return ctx.rel(folder / path.name)



# -- perception ------------------------------------------------------------------------------
@fill_doc
def observer(published):
    """The simulated participants: the additivity observer with the thesis's offsets C
    (happy; sad capped at 1, which Eq. 5.2 subtracts after the cap) and :data:`REGION_LEVELS`.

    Parameters
    ----------
    %(published)s
    """
    from studies.additivity.simulate import ObserverModel

    offsets = {"happy": published.value("f5_9_c_happy").value, "sad": published.value("f5_9_c_sad_capped").value}
    return ObserverModel(classes={c: {"weights": dict(REGION_LEVELS[c]), "offset": offsets[c]} for c in offsets},
                         noise=RATING_NOISE, participant_sd=PERSON_SD, combination_sd=COMBINATION_SD,
                         p_fail_validation=0.0)


@fill_doc
def validation_confusion(published) -> dict:
    """Table 5.2 as shares: shown class -> {named class: share}.

    Parameters
    ----------
    %(published)s
    """
    return {shown: {named: published.value(f"t5_2_{shown}_{named}").value / 100.0 for named in CLASSES}
            for shown in ("happy", "neutral", "sad")}


@fill_doc
def simulate_study(model, confusion: dict, n: int, rng):
    """One simulated study: validation answers and ratings of ``n`` participants, as
    :class:`analysis.additivity.model.AdditivityData`.

    Parameters
    ----------
    model : studies.additivity.simulate.ObserverModel
        How the simulated participants rate (:func:`observer`).
    confusion : dict
        Table 5.2 as shares (:func:`validation_confusion`): how they answer the validation.
    n : int
        Participants.
    %(rng)s
    """
    from analysis.additivity.model import AdditivityData
    from studies.additivity.config import table_5_1
    from studies.additivity.simulate import simulate_ratings
    from studies.simulation import confusion_choices

    ratings = simulate_ratings(model, ("happy", "sad"), table_5_1(), n, rng)
    ids = sorted(ratings["participant_id"].unique())
    answers = confusion_choices(confusion, n, rng)
    val = pd.DataFrame([{"participant_id": pid, "sequence": shown, "perceived": named}
                        for pid, a in zip(ids, answers) for shown, named in a.items()])
    return AdditivityData(val, ratings)


def study_numbers(data) -> dict:
    """Every chapter-5 number of one study: value id -> (value, df or None).

    Parameters
    ----------
    data : analysis.additivity.model.AdditivityData
        One (simulated) study's answers.
    """
    from scipy import stats

    from analysis.additivity import model as A
    from analysis.additivity.stats import thesis_anovas

    out = {"ch5_participants": (data.ratings["participant_id"].nunique(), None)}
    failed = A.validation_failures(data.validation)
    out["ch5_excluded"] = (len(failed), None)
    table = A.validation_table(data.validation).set_index("sequence")
    for shown in table.index:
        for named in table.columns:
            out[f"t5_2_{shown}_{named}"] = (float(table.loc[shown, named]), None)
    norm = A.normalise(data.ratings[~data.ratings["participant_id"].isin(failed)])
    for r in thesis_anovas(norm).itertuples():
        key = {"one-way over limb conditions": f"f5_5_anova_{r[2]}", "one-way over number of limbs": f"f5_6_anova_{r[2]}",
               "two-way: class x condition": "f5_5_interaction"}.get(r.test)
        if key:
            out[key] = (r.F, (int(r.df1), int(r.df2)))
    for fit, suffix in ((A.additivity(norm), ""), (A.additivity(norm, cap=True), "_capped")):
        for cls in ("happy", "sad"):
            if suffix and cls == "happy":
                continue            # the thesis caps only sad
            row = fit.classes.set_index("class").loc[cls]
            key = f"{cls}{suffix}"
            out[f"f5_7_rho_{key}"] = (row["rho"], None)
            out[f"f5_9_c_{key}"] = (row["C"], None)
            out[f"f5_9_se_{key}"] = (row["C_se"], None)
            cond = fit.conditions[fit.conditions["class"] == cls]
            line = stats.linregress(cond["perceived"], cond["predicted"])   # the thesis's direction (errata)
            out[f"f5_8_slope_{key}"] = (line.slope, None)
            out[f"f5_8_intercept_{key}"] = (line.intercept, None)
    return out


@fill_doc
def run_perception(ctx, folder) -> PartResult:
    """Simulated additivity studies at the thesis's size: the medians of their chapter-5 numbers over the studies, with their central 95%%.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from .published import load_published

    published = load_published()
    model, confusion = observer(published), validation_confusion(published)
    n = int(published.value("ch5_participants").value)
    studies = ctx.pick(10, 200)
    rng = np.random.default_rng([ctx.seed, 5])
    collected, first = {}, None
    for k in range(studies):
        data = simulate_study(model, confusion, n, rng)
        first = first or data
        for key, (value, df) in study_numbers(data).items():
            collected.setdefault(key, ([], df))[0].append(float(value))
    label = f"simulated participants ({studies} studies of {n}), stimuli from {ctx.source.label('dataset-1')}"
    result = PartResult()
    for key, (vals, df) in collected.items():
        result.values[key] = summarise(vals, label, df=df)
    result.figures += _perception_figures(first, folder, ctx)
    result.notes.append(
        f"Simulated participants: ratings of {n} observers per study follow R = min(sum of region levels, 1) - C "
        f"(Eq. 5.2 with min) with C = {model.classes['happy']['offset']} (happy) and "
        f"{model.classes['sad']['offset']} (sad, after the cap), rating noise {RATING_NOISE} scale points; "
        f"validation answers follow Table 5.2. The uncapped offset of sad, the correlations and the regression "
        f"lines are not set: they come out of the simulation.")
    return result


def _perception_figures(data, folder, ctx) -> list:
    from analysis.additivity import model as A
    from analysis.additivity import figures as F

    failed = A.validation_failures(data.validation)
    norm = A.normalise(data.ratings[~data.ratings["participant_id"].isin(failed)])
    fit, capped = A.additivity(norm), A.additivity(norm, cap=True)
    what = "one simulated study (the first)"
    files = [("fig_5_5", F.figure_5_5(A.condition_means(norm), folder, synthetic=True),
              f"Mean normalised rating (± SE) per combination, {what}."),
             ("fig_5_6", F.figure_5_6(norm, folder, synthetic=True), f"By number of affective regions, {what}."),
             ("fig_5_7", F.figure_5_7(fit, capped, folder, synthetic=True),
              f"Perceived and calculated ratings, {what}."),
             ("fig_5_8", F.figure_5_8(fit, capped, folder, synthetic=True),
              f"Perceived against calculated, {what}; the lines regress perceived on calculated (the thesis's "
              f"printed lines are calculated on perceived, see the errata)."),
             ("fig_5_9", F.figure_5_9(fit, capped, folder, synthetic=True),
              f"Calculated minus perceived and the offset C, {what}."),
             ("table_5_2", F.validation_figure(A.validation_table(data.validation), folder, synthetic=True),
              f"Validation answers of {what} (Table 5.2 as a figure).")]
    return [FigureOut(item, ctx.rel(folder / name), caption, simulated=True) for item, name, caption in files]


CHAPTER = Chapter(5, (
    Part("averages", run_averages, lambda ctx: ctx.source.data_files(CLASSES, ("dataset-1",)),
         "average walks and stimuli"),
    Part("perception", run_perception, title="simulated additivity studies"),
))
