"""``affectlab questionnaire build|run|simulate|analyze|export``: questionnaires and the
perceptual-validity studies (Etemad 2014, chapter 9 and appendix B), end to end."""


def add_parser(sub):
    from . import _study

    actions = _study.add_study_type(sub, "questionnaire", "questionnaires and the perceptual-validity studies "
                                                          "(chapter 9)")
    _study.add_build(actions, "copy the items' media, render the motion cases, write the runnable study",
                     "studies/questionnaire/examples/perceptual_validity.yaml", run_build)
    _study.add_run(actions, "a real PsychoPy session on a built questionnaire study")
    s = _study.add_simulate(actions, run_simulate, participants=22)
    s.add_argument("--model", help="a respondent model YAML (see 'affectlab schema questionnaire-respondents')")
    a = _study.add_analyze(actions, "means and SE per item, group and component, ANOVAs, Figs. 9.2, 9.3, 9.6, "
                                    "report", run_analyze)
    a.add_argument("--free-text", action="store_true",
                   help="show typed answers (comments, short texts) in the report; left out by default")
    x = _study.add_export(actions, "the answers as a long or wide table, or an SPSS file with labels", run_export)
    x.add_argument("--free-text", action="store_true", help="include typed answers; left out by default")


def run_build(args):
    from studies.questionnaire.build import build_questionnaire
    from studies.questionnaire.config import load_questionnaire

    from ._study import build_with, plural

    return build_with(args, load_questionnaire, build_questionnaire, lambda r: (
        f"built {plural(len(r['blocks']), 'block')}, {plural(len(r['stimuli']), 'rendered case')} and "
        f"{plural(len(r['media']), 'media file')} in "
        f"{args.output} (study.yaml, manifest.json, build_report.md)"))


def run_simulate(args):
    from functools import partial

    from studies.questionnaire.simulate import RespondentModel, load_respondents, simulate_sessions

    from ._study import simulate_into

    model = load_respondents(args.model) if args.model else RespondentModel()
    return simulate_into(args, partial(simulate_sessions, model=model), "respondent")


def run_analyze(args):
    from analysis.questionnaire.report import compute_questionnaire
    from analysis.reporting import report_analysis

    from ._study import data_folder

    result = report_analysis(data_folder(args), args.output, compute_questionnaire, free_text=args.free_text,
                             overwrite=args.overwrite)
    print(result.summary())
    print(f"report: {args.output}/report.html")
    return 0


def run_export(args):
    from analysis.export import questionnaire_export

    from ._study import data_folder, export_to

    export = questionnaire_export(data_folder(args), free_text=args.free_text)
    return export_to(args, export, "answers")
