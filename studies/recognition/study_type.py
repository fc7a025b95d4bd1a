"""Recognition and translation of styles with RBF network ensembles (Etemad 2014, chapter
8) as a study type: ``affectlab recognition evaluate|train|predict|translate`` (Table 8.1,
a trained model and its use) and ``affectlab recognition build|run|simulate|analyze|
export``, the perception study of translated walks (Table 8.2)."""
from __future__ import annotations

from studies.study_types import NamedStudyType
from motion_core.infrastructure.docs import fill_doc


class RecognitionStudyType(NamedStudyType):
    """The Table 8.2 study: which style do people see in walks a trained model translated?"""

    name = "recognition"
    help = "recognise and translate styles with RBF network ensembles"
    example = "studies/recognition/examples/translation_study.yaml"
    build_help = "the Table 8.2 study: train, translate held-out neutral walks, render, study.yaml"
    run_help = "a real PsychoPy session on a built Table 8.2 study"
    analyze_help = "Table 8.2: percent naming the style, neutral, the opposite; tests; report"
    participants = 20
    schemas = {"recognition": "a recognition data set (chapter 8)",
               "recognition-study": "the perception study of translated walks (chapter 8, Table 8.2)"}

    config_model = ".config:RecognitionStudy"
    schema_models = {"recognition": ".config:RecognitionConfig"}
    loader = ".config:load_recognition_study"
    builder = ".build:build_recognition_study"
    simulator = ".simulate:simulate_translation_sessions"
    observer_answers, observer_model = ".simulate:translation_answers", ".simulate:TranslationObserver"
    compute = "analysis.recognition.perception_report:compute_translation_perception"
    exporter = "analysis.recognition.perception_report:translation_perception_export"
    extra_actions = ".study_type:add_model_actions"      # evaluate, train, predict, translate

    @fill_doc
    def build_summary(self, report, out):
        """The line ``build`` prints.

        Parameters
        ----------
        %(report_build)s
        %(out_built)s
        """
        translated = [c for c in report["checks"] if c["condition"] == "translated"]
        agree = sum(c["classified_as"] == c["class"] for c in translated)
        return (f"built {report['stimuli']} stimuli in {out} (study.yaml, manifest.json, model/, build_report.md, "
                f"contact_sheet.png); the classifier names {agree} of {len(translated)} translations as their style")


@fill_doc
def add_model_actions(actions):
    """The actions on walks and models: ``evaluate``, ``train``, ``predict``, ``translate``.

    Parameters
    ----------
    %(actions_type)s
    """
    from studies.cli.actions import add_action

    e = add_action(actions, "evaluate", "Table 8.1 (KNN, SVM, RBFNN), ANOVAs, confusion, Figs. 8.1-8.8, report",
                   run_evaluate)
    e.add_argument("config", help="a recognition YAML (e.g. studies/recognition/examples/synthetic.yaml)")
    e.add_argument("-o", "--output", required=True, help="the report folder (new, empty, or an earlier report, "
                                                         "which is replaced)")
    e.add_argument("--overwrite", action="store_true",
                   help="write the report into a folder that holds other files (those of the same names are replaced)")
    e.add_argument("--protocol", default="both", choices=("thesis", "grouped", "both"),
                   help="thesis: folds of one cycle per class, one reference and PCA for all (as the thesis); "
                        "grouped: folds of whole takes, reference and PCA from the training takes; both (default)")
    e.add_argument("--quiet", action="store_true", help="no progress bars")
    t = add_action(actions, "train", "train the classifier and translation ensembles on every cycle", run_train)
    t.add_argument("config", help="a recognition YAML")
    t.add_argument("-o", "--output", required=True, help="model folder to create (model.json, arrays.npz)")
    r = add_action(actions, "predict", "the theme of every gait cycle of walks, and each walk's majority", run_predict)
    r.add_argument("model", help="a model folder from 'recognition train'")
    r.add_argument("files", nargs="+", help="walks of the training skeleton (.bvh, .amc, .c3d)")
    r.add_argument("--json", action="store_true",
                   help="print one JSON document: a list of {file, theme, cycles}")
    s = add_action(actions, "translate", "restyle a neutral walk with a theme's translation ensemble", run_translate)
    s.add_argument("model", help="a model folder from 'recognition train'")
    s.add_argument("neutral", help="the neutral walk")
    s.add_argument("--theme", required=True, help="one of the model's styles")
    s.add_argument("-o", "--output", required=True, help="the .bvh to write (must not exist)")


def _cycles(config_path):
    from studies.recognition import load_cycle_set
    from studies.recognition.config import load_recognition_config

    config = load_recognition_config(config_path)
    return config, load_cycle_set(config)


def run_evaluate(args):
    """``affectlab recognition evaluate``: Table 8.1, the ANOVAs and the report; returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``config`` (a recognition YAML), ``output`` (the report
        folder), ``overwrite``, ``protocol`` (``thesis``, ``grouped`` or ``both``) and
        ``quiet``.
    """
    from analysis.recognition.evaluation_report import recognition_report

    config, cycles = _cycles(args.config)
    protocols = ("thesis", "grouped") if args.protocol == "both" else (args.protocol,)
    facts = recognition_report(cycles, args.output, protocols=protocols, skip_unavailable=args.protocol == "both",
                               n_pcs=config.n_pcs, classifier=config.network("classifier"),
                               translator=config.network("translator"), figures=config.figure_settings(),
                               name=config.name, progress=not args.quiet, overwrite=args.overwrite)
    for note in facts["notes"]:
        print(f"note: {note}")
    for row in facts["summary"]:
        print(f"{row['protocol']:>8} {row['classifier']:<6} {row['mean']:5.1f} ± {row['sd']:4.1f} % "
              f"(thesis {row['thesis_mean']:.1f} ± {row['thesis_sd']:.1f})")
    print(f"wrote {args.output}/report.html, table_8_1_*.csv and figures")
    return 0


def run_train(args):
    """``affectlab recognition train``: the classifier and translation ensembles saved into
    a new model folder; returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``config`` (a recognition YAML) and ``output`` (the model
        folder).
    """
    from motion_core.recognition import save_model, train_model
    from motion_core.recognition.storage import check_model_folder

    check_model_folder(args.output)           # before the training, which takes a while
    config, cycles = _cycles(args.config)
    model = train_model(cycles, n_pcs=config.n_pcs, classifier=config.network("classifier"),
                        translator=config.network("translator"), name=config.name)
    path = save_model(model, args.output)
    counts = ", ".join(f"{c} {n['cycles']}" for c, n in cycles.counts().items())
    print(f"trained on {len(cycles.clips)} cycles ({counts}); wrote {path} and arrays.npz")
    return 0


def run_predict(args):
    """``affectlab recognition predict``: the theme of every gait cycle of each walk, and
    the walk's majority; returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``model`` (a model folder), ``files`` (walks of the
        training skeleton) and ``json`` (print one JSON document).
    """
    import json

    from motion_core import load_motion
    from motion_core.recognition import load_model

    model = load_model(args.model)
    results = [{"file": f, **model.recognise(load_motion(f)).to_dict()} for f in args.files]
    if args.json:
        print(json.dumps(results, indent=1))
        return 0
    for r in results:
        n = sum(c["theme"] == r["theme"] for c in r["cycles"])
        print(f"{r['file']}: {r['theme']} ({n} of {len(r['cycles'])} cycles)")
        for c in r["cycles"]:
            votes = ", ".join(f"{k} {v['votes']} ({v['error']:.3g})" for k, v in c["scores"].items())
            print(f"  cycle {c['cycle']} frames {c['frames'][0]}-{c['frames'][1]}: {c['theme']}; "
                  f"PCs won (summed error): {votes}")
    return 0


def run_translate(args):
    """``affectlab recognition translate``: a neutral walk restyled as ``theme``; returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``model`` (a model folder), ``neutral`` (the walk),
        ``theme`` (one of the model's) and ``output`` (a new .bvh).
    """
    from pathlib import Path

    from motion_core import load_motion, write_bvh
    from motion_core.errors import ParameterError
    from motion_core.recognition import load_model

    out = Path(args.output)
    if out.suffix.lower() != ".bvh":
        raise ParameterError(f"output must be a .bvh file; got {args.output!r}")
    if out.exists():
        raise ParameterError(f"{args.output} exists; choose a new file name")
    model = load_model(args.model)
    clip = model.translate_walk(load_motion(args.neutral), args.theme)
    write_bvh(clip, out)
    print(f"wrote {out}: {clip.n_frames} frames, {clip.metadata['translated']['cycles']} cycles as {args.theme}")
    return 0


STUDY_TYPE = RecognitionStudyType()
