"""Questionnaires and the perceptual-validity studies (Etemad 2014, chapter 9 and appendix
B) as a study type: ``affectlab questionnaire build|run|simulate|analyze|export``. Its
analysis and export also read the post-session items of any other type's sessions."""
from __future__ import annotations

from studies.study_types import StudyType, option
from motion_core.infrastructure.docs import fill_doc


class QuestionnaireStudyType(StudyType):
    """Items (with media and rendered motion cases) answered by respondents."""

    name = "questionnaire"
    help = "questionnaires and the perceptual-validity studies (chapter 9)"
    example = "studies/questionnaire/examples/perceptual_validity.yaml"
    build_help = "copy the items' media, render the motion cases, write the runnable study"
    run_help = "a real PsychoPy session on a built questionnaire study"
    analyze_help = "means and SE per item, group and component, ANOVAs, Figs. 9.2, 9.3, 9.6, report"
    export_help = "the answers as a long or wide table, or an SPSS file with labels"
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

    @property
    def config(self):
        from .config import QuestionnaireStudy

        return QuestionnaireStudy

    def schema_model(self, name):
        """The study's model (:attr:`config`) or the simulated respondents' (``--model``).

        Parameters
        ----------
        name : str
            ``questionnaire`` or ``questionnaire-respondents``.
        """
        from .simulate import RespondentModel

        return RespondentModel if name == "questionnaire-respondents" else self.config

    @fill_doc
    def load(self, path):
        """The study YAML read and validated (as
        :meth:`studies.study_types.StudyType.load`).

        Parameters
        ----------
        %(path_yaml)s
        """
        from .config import load_questionnaire

        return load_questionnaire(path)

    @fill_doc
    def build(self, study, out, *, progress=True, overwrite=False):
        """Build the study into ``out`` (as :meth:`studies.study_types.StudyType.build`);
        returns the build report.

        Parameters
        ----------
        %(study_config)s
        %(out_build)s
        %(progress)s
        %(overwrite_build)s
        """
        from .build import build_questionnaire

        return build_questionnaire(study, out, progress=progress, overwrite=overwrite)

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
        from .simulate import RespondentModel, load_respondents, simulate_sessions

        respondents = load_respondents(model) if model else RespondentModel()
        return simulate_sessions(study_yaml, n, data_dir, model=respondents, seed=seed, progress=progress)

    @fill_doc
    def analyze(self, data, out, *, overwrite=False, free_text=False):
        """The questionnaire analysis
        (:func:`analysis.questionnaire.report.compute_questionnaire`) of ``data``, its
        report written into ``out``; returns the result.

        Parameters
        ----------
        %(data_action)s
        %(out_report)s
        %(overwrite_report)s
        %(free_text_report)s
        """
        from analysis.questionnaire.report import compute_questionnaire
        from analysis.reporting import report_analysis

        return report_analysis(data, out, compute_questionnaire, free_text=free_text, overwrite=overwrite)

    @fill_doc
    def analysis_summary(self, result, out):
        """The lines ``analyze`` prints.

        Parameters
        ----------
        %(result_summary)s
        """
        return f"{result.summary()}\nreport: {out}/report.html"

    @fill_doc
    def export(self, data, *, free_text=False):
        """The questionnaire export (:func:`analysis.export.questionnaire_export`) of
        ``data`` (an :class:`analysis.export.Export`).

        Parameters
        ----------
        %(data_action)s
        free_text : bool, default False
            Include the typed answers.
        """
        from analysis.export import questionnaire_export

        return questionnaire_export(data, free_text=free_text)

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
