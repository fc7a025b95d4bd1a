"""Chapter 9: towards perceptual validity (Etemad 2014).

* ``significance`` - Figs. 9.2 and 9.3, their ANOVAs and the approval of the paradigm
  (9.4.1, 9.5.1): the questionnaire example ``perceptual_validity.yaml`` is built, 11
  experienced and 11 naive simulated respondents answer it in the runner's session
  format, and the questionnaire analysis (:mod:`analysis.questionnaire.answers`) gives the item
  and component means and the one-way ANOVAs (within-groups df, with the thesis's total
  df beside them, erratum ``ch9_total_df``); the repeated-measures ANOVAs are shown too.
* ``case_study`` - Fig. 9.6 (9.4.2): the example ``case_study.yaml``'s body cases are
  built on the run's motion (case 1 a feminine walk, case 2 the same walk with the arms
  of a punching clip, case 3 a tired walk) and rated by 23 simulated respondents. The
  SYNTHETIC walker has no punch, so on it case 2 is left out; the face cases were iFACE
  animations, which affectlab cannot make.

The respondents' means are set from the figures' shapes and the published F values
(:mod:`studies.reproduce.ch9_model`); every number is the median (and central 95%) over
the simulated studies, whose session files (of the first ten) stay in
``sessions/study-NNN``.
"""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from motion_core.infrastructure.shipped import shipped_path

from .registry import KEEP_SESSIONS, Chapter, Part, prune_sessions
from .results import FigureOut, PartResult, Reproduced, summarise
from motion_core.infrastructure.docs import fill_doc

# Each example as a file of its own: a folder of a zipped install cannot be had as a path
# before Python 3.12 (importlib.resources.as_file), a file can.
PV_EXAMPLE = shipped_path("studies.questionnaire", "examples/perceptual_validity.yaml")
CASE_EXAMPLE = shipped_path("studies.questionnaire", "examples/case_study.yaml")
PUNCH = "dataset-1_punch_normal_001.bvh"
FACE_MISSING = ("the face cases were iFACE animations (Fig. 9.4), which affectlab cannot make; the case study's face "
                "block takes the lab's own videos")
NO_PUNCH_ON_WALKER = ("case 2 joins a walk with the arms of a punching clip, and the SYNTHETIC walker has no actions: "
                      "run with --data (the Bandai folder with actions/)")
ONEWAY = "one-way"



def components(study) -> dict:
    """Component -> element ids of the significance block (the items' groups).

    Parameters
    ----------
    study : studies.questionnaire.config.QuestionnaireStudy
        The perceptual-validity questionnaire (its ``significance`` block).
    """
    block = next(b for b in study.blocks if b.name == "significance")
    out = {}
    for item in block.items:
        out.setdefault(item.group, []).append(item.id)
    return out


@fill_doc
def respondents(published):
    """The simulated respondents of chapter 9, calibrated to the published F values (:func:`~studies.reproduce.ch9_model.calibrated_respondents`).

    Parameters
    ----------
    %(published)s
    """
    from studies.questionnaire.config import load_questionnaire

    from .ch9_model import calibrated_respondents

    return calibrated_respondents(published, components(load_questionnaire(PV_EXAMPLE)))


@fill_doc
def simulate_studies(ctx, folder, study_dir, n: int, model, key: int) -> list:
    """``ctx.pick(8, 100)`` simulated studies of ``n`` respondents, each written to
    ``folder/sessions/study-NNN`` and analysed; returns the analyses. The session files
    of the first :data:`KEEP_SESSIONS` studies stay (those of a study take about 0.6 MB);
    every study's ANOVAs are written to ``folder/studies_anovas.csv``.

    Parameters
    ----------
    %(ctx_folder_part)s
    study_dir : Path
        The built questionnaire (its ``study.yaml``).
    n : int
        Respondents per study.
    model : studies.questionnaire.simulate.RespondentModel
        How they answer.
    key : int
        Seeds the studies (with the run's seed): each caller its own.
    """
    import pandas as pd

    from analysis.datafolder import DataFolder
    from analysis.questionnaire.report import compute_questionnaire
    from studies.questionnaire.simulate import simulate_sessions

    shutil.rmtree(folder / "sessions", ignore_errors=True)
    seeds = np.random.default_rng([ctx.seed, 9, key]).integers(0, 2 ** 31, ctx.pick(8, 100))
    out = []
    for k, seed in enumerate(seeds, 1):
        data = folder / "sessions" / f"study-{k:03d}"
        simulate_sessions(study_dir / "study.yaml", n, data, model=model, seed=int(seed))
        out.append(compute_questionnaire(DataFolder(data)))
        prune_sessions(data, k)
    pd.concat([a.anovas.assign(study=k) for k, a in enumerate(out, 1)], ignore_index=True).to_csv(
        folder / "studies_anovas.csv", index=False)
    return out


def anova_values(analyses, block: str, factor: str, data: str, *, printed_total: bool) -> tuple[dict, list]:
    """Per group, the median one-way F over the studies (``printed_total``: the thesis
    printed the total df) and a row for the page beside the repeated-measures F.

    Parameters
    ----------
    analyses : list of analysis.questionnaire.report.QuestionnaireAnalysis
        The simulated studies' analyses.
    block : str
        The questionnaire block.
    factor : str
        The ANOVA's factor (``"item"`` or ``"component"``).
    data : str
        The data in words (the page's 'data' column).
    printed_total : bool
        Give the total df as the thesis printed it beside the within-groups df.
    """
    found, rows = {}, []
    for a in analyses:
        d = a.anovas[(a.anovas["block"] == block) & (a.anovas["factor"] == factor) & (a.anovas["note"] == "")]
        for r in d.itertuples():
            kind = "oneway" if r.test.startswith(ONEWAY) else "rm"
            entry = found.setdefault((r.group, kind), {"F": [], "p": [], "df": (int(r.df1), r.df2), "row": r})
            entry["F"].append(float(r.F))
            entry["p"].append(float(r.p))
    values = {}
    for (group, kind), e in found.items():
        if kind != "oneway":
            continue
        df = (e["df"][0], int(e["df"][1]))
        printed = (df[0], int(e["row"].df_total)) if printed_total else None
        values[group] = summarise(e["F"], data, df=df, printed_df=printed, p=float(np.median(e["p"])))
        rm = found.get((group, "rm"))
        rows.append({"group": group, "one-way F (median)": f"{values[group].value:.2f}",
                     "df (within)": f"{df[0]}, {df[1]}",
                     "df (total, N − 1)": f"{df[0]}, {int(e['row'].df_total)}",
                     "repeated-measures F (median)": f"{np.median(rm['F']):.2f}" if rm else "–",
                     "repeated-measures df (first study)":
                         f"{rm['row'].df1:g}, {rm['row'].df2:g} ({rm['row'].correction})" if rm else "–"})
    return values, rows


# -- Figs. 9.2 and 9.3 -----------------------------------------------------------------------
@fill_doc
def run_significance(ctx, folder) -> PartResult:
    """Figs. 9.2 and 9.3 and the approval: simulated perceptual-validity studies (:func:`simulate_studies`) and the medians of their ANOVAs.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from analysis.questionnaire.figures import groups_figure, items_figure
    from studies.questionnaire.build import build_questionnaire
    from studies.questionnaire.config import load_questionnaire

    from .published import load_published

    published = load_published()
    study_dir = folder / "study"
    shutil.rmtree(study_dir, ignore_errors=True)
    build_questionnaire(load_questionnaire(PV_EXAMPLE), study_dir, progress=False)
    model = respondents(published)
    n = int(published.value("ch9_raters").value)
    analyses = simulate_studies(ctx, folder, study_dir, n, model, 1)
    data = f"simulated raters ({len(analyses)} studies of {n // 2} experienced and {n // 2} naive)"
    result = PartResult()
    for factor, prefix, what in (("item", "f9_2", "18 elements"), ("component", "f9_3", "4 components")):
        values, rows = anova_values(analyses, "significance", factor, data, printed_total=True)
        for group, value in values.items():
            result.values[f"{prefix}_anova_{group}"] = value
        result.tables[f"ANOVAs over the {what} (median over the studies): one-way as the thesis, "
                      f"and repeated-measures"] = rows
    useful = [a.item_means[(a.item_means["item_id"] == "usefulness") & (a.item_means["group"] == "experienced")]
              .iloc[0] for a in analyses]
    result.values["ch9_approval"] = summarise([u["mean"] for u in useful], data,
                                              sd=float(np.median([u["sd"] for u in useful])))
    result.values["ch9_raters"] = Reproduced(float(np.median([a.sample.n_included for a in analyses])), data=data,
                                             simulated=True)
    first = analyses[0]
    means = first.item_means[first.item_means["block"] == "significance"]
    scale = {"min": 1, "max": 10, "low": "not important", "high": "very important"}
    fig2 = items_figure(means, folder, "fig_9_2", scale=scale, synthetic=True,
                        title="Mean importance (± SE) of the 18 elements by group, one simulated study (cf. Fig. 9.2)")
    fig3 = groups_figure(first.components["significance"], folder, "fig_9_3", scale=scale, synthetic=True,
                         title="Mean component score (± SE) by group, one simulated study (cf. Fig. 9.3)")
    result.figures += [
        FigureOut("fig_9_2", ctx.rel(folder / fig2), "Mean importance (± SE) of each element of Table 9.1 for "
                  "the experienced and naive raters of the first simulated study.", simulated=True),
        FigureOut("fig_9_3", ctx.rel(folder / fig3), "Each rater's mean rating of a component's elements, averaged "
                  "(± SE over raters) per group, first simulated study.", simulated=True)]
    result.notes.append(
        f"Simulated respondents (chapter 9, significance): the questionnaire example perceptual_validity.yaml, "
        f"built in ch9/significance/study, answered by {n} respondents per study (half experienced, set by the "
        f"background item) in the runner's session format (ch9/significance/sessions, the first "
        f"{KEEP_SESSIONS} studies; every study's ANOVAs in studies_anovas.csv). Element means keep the "
        f"shape the text gives Fig. 9.2 (e13 least important, e10 the experienced and e09 the naive raters' most "
        f"important); their spread within and between components is set so the expected F over the elements and "
        f"over the components of each group is the published one; the pooled F values come out. Usefulness "
        f"(asked of experienced raters) has mean 8.3 as published; its SD comes out. Rating noise "
        f"{model.noise}, person SD {model.person_sd} scale points. The F values are compared as they are; the "
        f"second df is the within-groups df (the thesis printed the total df, erratum ch9_total_df).")
    return result


# -- Fig. 9.6 --------------------------------------------------------------------------------
@fill_doc
def case_sources(ctx) -> tuple[dict, str, str]:
    """The case study's clips on the run's motion: case id -> (walk spec, substitution
    source spec or None), why case 2 is left out ("" when it is not) and the motion in
    words. No cases (and why) when no data set has both feminine and tired walks.

    Parameters
    ----------
    %(ctx_reproduce)s
    """
    if not ctx.source.real:
        return ({"case1": ({"walker": {"style": "feminine", "cycles": 10}}, None),
                 "case3": ({"walker": {"style": "tired", "cycles": 10}}, None)}, NO_PUNCH_ON_WALKER, ctx.source.label())
    found = [d for d in ("dataset-2", "dataset-1") if ctx.source.has("feminine", d) and ctx.source.has("tired", d)]
    if not found:
        return {}, (f"the body cases need feminine and tired walks of one data set, and neither dataset-1 nor "
                    f"dataset-2 of {ctx.source.bandai} has both"), ctx.source.label()
    dataset = found[0]
    feminine, tired = ctx.source.files("feminine", dataset)[0], ctx.source.files("tired", dataset)[0]
    cases = {"case1": ({"clips": [str(feminine)]}, None), "case3": ({"clips": [str(tired)]}, None)}
    punch = ctx.source.bandai / "actions" / PUNCH
    if not punch.is_file():
        return cases, f"case 2 needs the punching clip {punch}, which is not there", ctx.source.label(dataset)
    cases["case2"] = ({"clips": [str(feminine)]}, {"regions": "A", "source": {"clips": [str(punch)]}})
    return dict(sorted(cases.items())), "", f"{ctx.source.label(dataset)} and actions/{PUNCH}"


@fill_doc
def case_inputs(ctx) -> list:
    """The files the case study reads (hashed into the manifest).

    Parameters
    ----------
    %(ctx_reproduce)s
    """
    cases = case_sources(ctx)[0]
    files = [CASE_EXAMPLE]
    for walk, sub in cases.values():
        files += walk.get("clips", []) + ((sub or {}).get("source", {}).get("clips", []))
    return [Path(f) for f in files]


@fill_doc
def build_case_study(ctx, folder) -> tuple[Path, dict, str]:
    """The example case study with its cases on the run's motion, built into
    ``folder/study``; returns the folder, the build report, why case 2 is missing and the
    motion in words.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from motion_core.infrastructure.yaml_loading import read_yaml
    from studies.questionnaire.build import build_questionnaire
    from studies.questionnaire.config import validate_questionnaire

    spec = read_yaml(CASE_EXAMPLE, "questionnaire study")
    cases, missing, motion = case_sources(ctx)
    body = next(b for b in spec["blocks"] if b.get("name") == "body")
    body["cases"] = [{"id": cid, "walk": walk, **({"substitute": sub} if sub else {})}
                     for cid, (walk, sub) in cases.items()]
    study_dir = folder / "study"
    shutil.rmtree(study_dir, ignore_errors=True)
    report = build_questionnaire(validate_questionnaire(spec, base=CASE_EXAMPLE.parent, source=str(CASE_EXAMPLE)), study_dir,
                                 progress=False)
    return study_dir, report, missing, motion


@fill_doc
def run_case_study(ctx, folder) -> PartResult:
    """Fig. 9.6: the case study built on the run's motion (:func:`build_case_study`), answered by simulated respondents and analysed.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from analysis.questionnaire.answers import ALL
    from analysis.questionnaire.figures import cases_figure

    from .published import load_published

    published = load_published()
    cases, why, _ = case_sources(ctx)
    if not cases:
        ids = ("f9_6_anova_body", "f9_6_body_case3_rise", "ch9_case_raters")
        return PartResult(missing={"f9_6_anova_face": FACE_MISSING, **dict.fromkeys(ids, why)},
                          notes=[f"Chapter 9, case study: not built: {why}."])
    study_dir, report, case2_missing, motion = build_case_study(ctx, folder)
    n = int(published.value("ch9_case_raters").value)
    analyses = simulate_studies(ctx, folder, study_dir, n, respondents(published), 2)
    data = f"simulated raters ({len(analyses)} studies of {n}), body cases built from {motion}"
    result = PartResult()
    values, rows = anova_values(analyses, "body", "item", data, printed_total=False)
    result.tables["ANOVAs over the body cases (median over the studies): one-way as the thesis, and "
                  "repeated-measures"] = rows
    result.missing["f9_6_anova_face"] = FACE_MISSING
    if case2_missing:
        result.missing["f9_6_anova_body"] = result.missing["f9_6_body_case3_rise"] = case2_missing
    else:
        result.values["f9_6_anova_body"] = values[ALL]
        rises = []
        for a in analyses:
            m = a.item_means[(a.item_means["block"] == "body") & (a.item_means["group"] == ALL)].set_index("item_id")
            rises.append(100 * (m.loc["case3", "mean"] - m.loc["case2", "mean"]) / m.loc["case2", "mean"])
        result.values["f9_6_body_case3_rise"] = summarise(rises, data)
    result.values["ch9_case_raters"] = Reproduced(float(np.median([a.sample.n_included for a in analyses])),
                                                  data=data, simulated=True)
    first = analyses[0].item_means
    means = first[(first["block"] == "body") & (first["group"] == ALL)]
    scale = {"min": 1, "max": 10, "low": "not valid at all", "high": "completely valid"}
    name = cases_figure(means, folder, "fig_9_6", scale=scale, synthetic=True,
                        title="Mean validity rating (± SE) of the body cases, one simulated study (cf. Fig. 9.6)")
    shown = ", ".join(means["item_id"])
    result.figures.append(FigureOut("fig_9_6", ctx.rel(folder / name), f"Mean validity rating (± SE) of the body "
                                    f"cases ({shown}) built from {motion}, first simulated study. Not drawn: the "
                                    f"face cases ({FACE_MISSING})" + (f"; {case2_missing}." if case2_missing else "."),
                                    simulated=True, synthetic_motion=not ctx.source.real))
    facts = "; ".join(f"{s['id']}: {s['walk']}" + (f" + arms of {s['action']} (UTW, stretch {s['stretch_ratio']})"
                                                   if s.get("action") else "") for s in report["stimuli"])
    result.notes.append(
        f"Simulated respondents (chapter 9, case study): the example case_study.yaml's body cases, built in "
        f"ch9/case_study/study ({facts}), rated by {n} respondents per study (ch9/case_study/sessions, the "
        f"first {KEEP_SESSIONS} studies; every study's ANOVAs in studies_anovas.csv). Case 1 keeps its shape "
        f"(latent mean 8.3); case 3's expected rating is 16% above case 2's as published (9.5.2), and case 2 is "
        f"placed so the expected F over the three cases is the published body F. "
        + (f"Left out: {case2_missing}. " if case2_missing else "") + f"Face: {FACE_MISSING}.")
    return result


CHAPTER = Chapter(9, (
    Part("significance", run_significance, lambda ctx: [PV_EXAMPLE], "Figs. 9.2, 9.3, approval"),
    Part("case_study", run_case_study, case_inputs, "Fig. 9.6"),
))
