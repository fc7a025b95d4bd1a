"""Questionnaires and the perceptual-validity studies (Etemad 2014, chapter 9 and appendix
B) as a study type: ``affectlab questionnaire build|run|simulate|analyze|export``. Its
analysis and export also read the post-session items of any other type's sessions."""
from __future__ import annotations

from studies.study_types import NamedStudyType, option
from motion_core.infrastructure.docs import fill_doc


class QuestionnaireStudyType(NamedStudyType):
    """Items (with media and rendered motion cases) answered by respondents."""

    name = "questionnaire"
    help = "questionnaires and the perceptual-validity studies (chapter 9)"
    example = "studies/questionnaire/examples/perceptual_validity.yaml"
    build_help = "copy the items' media, render the motion cases, write the runnable study"
    run_help = "a real PsychoPy session on a built questionnaire study"
    analyze_help = "means and SE per item, group and component, ANOVAs, Figs. 9.2, 9.3, 9.6, report"
    participants = 22
    respondent = "respondent"
    schemas = {"questionnaire": "a questionnaire study (appendix B; the perceptual-validity studies, chapter 9)",
               "questionnaire-respondents": "simulated questionnaire respondents ('questionnaire simulate --model')"}
    options = {
        "simulate": (option("--model", help="a respondent model YAML (see 'affectlab schema "
                                            "questionnaire-respondents')"),),
        "analyze": (option("--free-text", action="store_true",
                           help="show typed answers (comments, short texts) in the report; left out by default"),),
        "export": (option("--free-text", action="store_true", help="include typed answers; left out by default"),),
    }

    config_model = ".config:QuestionnaireStudy"
    schema_models = {"questionnaire-respondents": ".simulate:RespondentModel"}
    loader = ".config:load_questionnaire"
    builder = ".build:build_questionnaire"
    simulator = ".simulate:simulate_sessions"
    observer_answers, observer_model = ".simulate:respondent_answers", ".simulate:RespondentModel"
    compute = "analysis.questionnaire.report:compute_questionnaire"
    exporter = "analysis.export:questionnaire_export"

    @fill_doc
    def build_summary(self, report, out):
        """The line ``build`` prints.

        Parameters
        ----------
        %(report_build)s
        %(out_built)s
        """
        from studies.cli.study_commands import plural

        return (f"built {plural(len(report['blocks']), 'block')}, {plural(len(report['stimuli']), 'rendered case')} "
                f"and {plural(len(report['media']), 'media file')} in {out} (study.yaml, manifest.json, "
                f"build_report.md)")

    @fill_doc
    def simulate(self, study_yaml, n, data_dir, *, seed=0, progress=False, model=None):
        """Write simulated respondents' sessions (as
        :meth:`studies.study_types.StudyType.simulate`); returns their ids.

        Parameters
        ----------
        %(study_yaml_simulate)s
        model : str or Path, optional
            A respondent model YAML (:func:`studies.questionnaire.simulate.load_respondents`);
            the default :class:`~studies.questionnaire.simulate.RespondentModel` when omitted.
        """
        from .simulate import RespondentModel, load_respondents

        respondents = load_respondents(model) if model else RespondentModel()
        return super().simulate(study_yaml, n, data_dir, model=respondents, seed=seed, progress=progress)

    def reads_other_types(self, data):
        """Another study's sessions are the questionnaire's when they hold post-session items.

        Parameters
        ----------
        data : analysis.datafolder.DataFolder
            A data folder of another study type's sessions.
        """
        from analysis.questionnaire.report import post_session_answers

        return post_session_answers(data) is not None


STUDY_TYPE = QuestionnaireStudyType()
