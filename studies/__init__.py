"""Studies: study definitions, the PsychoPy session runner and the command line.

Study definitions are YAML validated by pydantic models (:class:`Study` for a session;
the additivity, style and recognition builders' own models); builders turn them into
stimuli and a runnable study folder (:func:`build_study`, :func:`build_style_study`,
:func:`build_recognition_study`);
:func:`run_session` runs a lab session (consent, fields, blocks) in PsychoPy;
simulated participants write the same files (:mod:`studies.simulation`); the
``affectlab`` command is :mod:`studies.cli`. Each study type (additivity, style,
recognition, questionnaire) is one package registered as a
:class:`~studies.study_types.StudyType` (:mod:`studies.study_types`), from which the
command line makes its ``build|run|simulate|analyze|export`` commands.

PsychoPy is imported here only, and only lazily inside the functions that open a window,
so that ``import studies`` and the command line stay fast and work without a display.
"""
from motion_core._lazy import lazy_exports

_EXPORTS = {
    "Study": ".config", "load_study": ".config", "run_session": ".session",
    "build_study": ".additivity.build", "load_additivity": ".additivity.config",
    "build_style_study": ".style.build", "load_style_study": ".style.config",
    "build_recognition_study": ".recognition.build", "load_recognition_study": ".recognition.config",
    "simulate_sessions": ".simulation", "autopilot_plan": ".simulation",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
