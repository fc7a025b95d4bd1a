"""Analysis: from session data files to tables, figures and reports.

Readers of the BIDS behavioural files sessions write (:class:`DataFolder`, each file read
once, and :func:`load_sessions`: withdrawn participants refused, practice trials left
out); every study type's result derives from :class:`AnalysisResult` (``summary()``,
``tables()``, HTML in a notebook), is computed from a :class:`DataFolder`
(:func:`compute_additivity`, :func:`compute_style`, :func:`compute_translation_perception`,
:func:`compute_questionnaire`) and written as a registered report by one driver
(:func:`report_analysis`); the additivity analysis of Etemad
(2014, chapter 5: :func:`analyze`, which also reads a ratings CSV, and
:class:`AdditivityAnalysis`), the style studies' (chapters 6-7: :class:`StyleAnalysis`),
the recognition evaluation (chapter 8: :func:`recognition_report`) and the perception
study of translated walks (Table 8.2: :class:`TranslationPerceptionAnalysis`), exports
for SPSS, jamovi and R
(:func:`additivity_export`, :func:`style_export`, :func:`write_export`), and the shared
report pieces (:class:`HtmlReport`, :class:`Table`). It reads files only and never
imports the study runner or PsychoPy.
"""
from motion_core._lazy import lazy_exports

_EXPORTS = {
    "DataFolder": ".datafolder", "AnalysisResult": ".results", "report_analysis": ".reporting",
    "compute_additivity": ".additivity.report", "compute_style": ".style.report",
    "compute_translation_perception": ".recognition.perception_report",
    "compute_questionnaire": ".questionnaire.report", "QuestionnaireAnalysis": ".questionnaire.report",
    "RecognitionEvaluation": ".recognition.evaluation_report",
    "load_sessions": ".sessions", "read_participants": ".sessions",
    "analyze": ".additivity.report", "AdditivityAnalysis": ".additivity.report",
    "StyleAnalysis": ".style.report",
    "recognition_report": ".recognition.evaluation_report",
    "TranslationPerceptionAnalysis": ".recognition.perception_report",
    "additivity_export": ".export", "style_export": ".export", "write_export": ".export",
    "HtmlReport": ".htmlreport", "Table": ".tables",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
