"""Chapter 8's ``perception`` part: Table 8.2, the translated walks named by raters
(Etemad 2014, 8.6).

For each set of the run's motion the Table 8.2 study (:class:`studies.recognition.config.
RecognitionStudy`) is built (:func:`studies.recognition.build.build_recognition_study`:
translation ensembles trained with :data:`TARGETS` neutral walks held out, each held-out
walk translated towards every style and rendered beside recorded walks of the style), then
answered by simulated raters in the session file format
(:func:`studies.recognition.simulate.simulate_translation_sessions`) and analysed by the
study's own analysis (:mod:`analysis.recognition.perception_report`). The raters' rates for
translated walks are Table 8.2's (:func:`observer`), so the reproduced table shows that the
pipeline returns the published pattern, not a new finding; every number is the median (and
central 95%) over the simulated studies (the raters too, counted in the session files), the
first study's full report and the first ten studies' session files are kept.

The sets: the walker's happy, sad, energetic and tired (no young or old); on the Bandai
data the thesis's HDM05 happy and sad walks are dataset-1's and its own young, old,
energetic and tired walks dataset-2's youthful, elderly, active and exhausted walks.
"""
from __future__ import annotations

import shutil

import numpy as np

from .registry import KEEP_SESSIONS, prune_sessions
from .results import FigureOut, PartResult, summarise
from motion_core.infrastructure.docs import fill_doc

THEMES = ("happy", "sad", "young", "old", "energetic", "tired")
#: Bandai set -> (dataset, the thesis's themes it holds), as in the recognition part
BANDAI_SETS = {"hdm05": ("dataset-1", ("happy", "sad")),
               "carleton": ("dataset-2", ("young", "old", "energetic", "tired"))}
WALKER_THEMES = ("happy", "sad", "energetic", "tired")
#: neutral walks held out of training and translated (the study's default)
TARGETS = 2


@fill_doc
def study_sets(ctx) -> dict:
    """Set name -> (dataset or None for the walker, the themes it can show).

    Parameters
    ----------
    %(ctx_reproduce)s
    """
    if not ctx.source.real:
        return {"walker": (None, WALKER_THEMES)}
    return {name: (dataset, tuple(t for t in themes if ctx.source.has(t, dataset)))
            for name, (dataset, themes) in BANDAI_SETS.items()}


def _clips(ctx, cls: str, dataset: str) -> list:
    """The Bandai takes of a class the study reads (a quick run: the first four)."""
    return ctx.source.files(cls, dataset)[:ctx.pick(4, None)]


@fill_doc
def perception_files(ctx) -> list:
    """Every data file the part reads (hashed into the manifest).

    Parameters
    ----------
    %(ctx_reproduce)s
    """
    if not ctx.source.real:
        return []
    return [f for dataset, themes in study_sets(ctx).values() for c in ("neutral", *themes)
            for f in _clips(ctx, c, dataset)]


def _source(ctx, cls: str, dataset) -> dict:
    src = ctx.source
    if dataset is None:
        return {"walker": {"style": cls, "actors": src.walker_actors, "trials": src.walker_trials,
                           "cycles": src.walker_cycles, "fps": 30.0}}
    return {"clips": [str(f) for f in _clips(ctx, cls, dataset)]}


@fill_doc
def study_definition(ctx, name: str, dataset, themes) -> dict:
    """The Table 8.2 study's YAML mapping for one set (the styles named as the thesis's themes).

    Parameters
    ----------
    %(ctx_reproduce)s
    name : str
        The set's name (:func:`study_sets`).
    dataset : str or None
        The Bandai data set, or None for the walker.
    themes : iterable of str
        The styles shown.
    """
    width, height = ctx.pick((200, 150), (400, 300))
    return {"study": f"reproduce{name}", "seed": ctx.seed, "neutral": _source(ctx, "neutral", dataset),
            "styles": {t: _source(ctx, t, dataset) for t in themes}, "cycles_per_class": ctx.pick(6, 15),
            "targets": TARGETS, "originals": 1, "display": {"width": width, "height": height, "mode": "both"}}


@fill_doc
def observer(published):
    """Simulated raters: a translated walk of a theme is named as the theme and as neutral
    at Table 8.2's rates (the opposite takes the rest, which is Table 8.2's third column);
    recorded and neutral walks, which the thesis does not report, at the observer's
    defaults.

    Parameters
    ----------
    %(published)s
    """
    from studies.recognition.simulate import TranslationObserver

    return TranslationObserver(rates={t: (published.value(f"t8_2_{t}_{t}").value,
                                          published.value(f"t8_2_{t}_neutral").value) for t in THEMES})


def _seed(ctx, name: str, k: int) -> int:
    return int(np.random.SeedSequence([ctx.seed, 82, sum(map(ord, name)), k]).generate_state(1)[0])


def _value_ids(theme: str) -> dict:
    """Answer kind of the analysis -> the published value's id."""
    from studies.recognition.config import OPPOSITES

    return {"recognised": f"t8_2_{theme}_{theme}", "neutral_named": f"t8_2_{theme}_neutral",
            "opposite_named": f"t8_2_{theme}_{OPPOSITES[theme]}"}


@fill_doc
def run_perception(ctx, folder) -> PartResult:
    """Table 8.2 with simulated raters: a translation-perception study built, answered by :func:`observer`
    and analysed, per set of :func:`study_sets`.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from analysis.datafolder import DataFolder
    from analysis.recognition.perception_report import compute_translation_perception
    from analysis.reporting import report_analysis
    from studies.building import BuildError
    from studies.recognition.build import build_recognition_study
    from studies.recognition.config import RecognitionStudy
    from studies.recognition.simulate import simulate_translation_sessions

    from .published import load_published

    published = load_published()
    n = int(published.value("ch8_raters").value)
    studies = ctx.pick(10, 100)
    model = observer(published)
    result, collected, checks, built, raters = PartResult(), {}, [], [], []
    for name, (dataset, themes) in study_sets(ctx).items():
        out = folder / name
        shutil.rmtree(out, ignore_errors=True)        # a recomputed part builds and simulates afresh
        label = ctx.source.label(dataset)
        if not themes:
            continue
        study = RecognitionStudy.from_mapping(study_definition(ctx, name, dataset, themes), base=folder,
                                              source=f"<reproduce ch8 {name}>")
        try:
            report = build_recognition_study(study, out / "build", progress=False)
        except BuildError as exc:
            for t in themes:
                for vid in _value_ids(t).values():
                    result.missing[vid] = f"the Table 8.2 study cannot be built on {label}: {exc}"
            continue
        data = f"simulated raters ({studies} studies of {n}) naming translations of {label}"
        for k in range(studies):
            sessions = out / "sessions" / f"study_{k + 1:03d}"
            simulate_translation_sessions(out / "build" / "study.yaml", n, sessions, model=model,
                                          seed=_seed(ctx, name, k))
            analysis = (report_analysis(sessions, out / "report", compute_translation_perception) if k == 0 else
                        compute_translation_perception(DataFolder(sessions)))
            raters.append(analysis.sample.n_included)     # counted from the session files
            for r in analysis.rates[analysis.rates["condition"] == "translated"].itertuples():
                for column, vid in _value_ids(r.theme).items():
                    collected.setdefault(vid, (data, []))[1].append(getattr(r, column) / 100)
            prune_sessions(sessions, k + 1)
        built.append((name, label, len(themes)))
        checks += _machine_checks(name, report)
        result.figures.append(FigureOut("table_8_2", ctx.rel(out / "report" / "figure_table_8_2.png"),
                                        f"What simulated raters named the translated and the recorded walks of "
                                        f"{label}, one simulated study of {n} (the first; its full report: "
                                        f"ch8/perception/{name}/report/report.html).", simulated=True,
                                        synthetic_motion=not ctx.source.real))
    for vid, (data, values) in collected.items():
        result.values[vid] = summarise(values, data)
    if built:
        result.values["ch8_raters"] = summarise(raters, f"simulated raters counted in the session files, {studies} "
                                                        f"studies per set")
    _missing_themes(ctx, result)
    if checks:
        result.tables["Table 8.2's translations checked by machine: the trained classifier ensembles' verdict "
                      "(Eqs. 8.5-8.6) and the largest joint change from the neutral input"] = checks
    result.notes.append(_note(model, n, studies, built))
    return result


def _machine_checks(name: str, report: dict) -> list:
    rows = []
    for theme in dict.fromkeys(c["class"] for c in report["checks"] if c["condition"] == "translated"):
        mine = [c for c in report["checks"] if c["condition"] == "translated" and c["class"] == theme]
        rows.append({"set": name, "style": theme,
                     "translations classified as the style": f"{sum(c['classified_as'] == theme for c in mine)} "
                                                             f"of {len(mine)}",
                     "largest joint change (deg)": f"{max(c['largest_change_deg'] for c in mine):.0f}"})
    return rows


def _missing_themes(ctx, result) -> None:
    """Rows of themes the run's motion does not have: cannot, with the reason."""
    shown = {t for _, themes in study_sets(ctx).values() for t in themes}
    for theme in THEMES:
        if theme in shown:
            continue
        dataset = {t: d for d, themes in BANDAI_SETS.values() for t in themes}[theme]
        where = ctx.source.label(dataset if ctx.source.real else None)
        for vid in _value_ids(theme).values():
            result.missing.setdefault(vid, f"{where} has no {theme} walks")


def _note(model, n, studies, built) -> str:
    sets = "; ".join(f"{name}: {k} styles from {label}" for name, label, k in built) or "none could be built"
    rates = ", ".join(f"{t} {a:.1f}/{b:.1f}" for t, (a, b) in model.rates.items())
    return (f"Simulated raters (Table 8.2): each study of {n} raters answers every stimulus of the built Table 8.2 "
            f"study in the session file format (ch8/perception/<set>/sessions/study_NNN; the first {KEEP_SESSIONS} "
            f"studies' files are kept), {studies} studies per set ({sets}). A translated walk is named as its style / as neutral at Table 8.2's rates ({rates}), "
            f"the opposite otherwise; recorded walks of a style are named correctly at {model.p_original} and "
            f"neutral walks at {model.p_neutral} (the thesis does not report them). The reproduced rates therefore "
            f"return the published ones up to the sampling of {n} raters; the motion only shapes the stimuli "
            f"(see the machine check).")
