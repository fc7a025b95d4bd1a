"""A study type made of named functions: :class:`NamedStudyType`.

A type's package has its configuration, build, simulated answers, analysis and export as
functions; :class:`NamedStudyType` implements every member of the
:class:`~studies.study_types.StudyType` protocol by calling the function a data member
names, so that a type's ``study_type.py`` states only its texts, the names and what
differs (its summaries, its extras)::

    class HappierStudyType(NamedStudyType):
        name = "happier"
        ...
        config_model = ".build:HappierStudy"
        loader = ".build:load_happier"
        builder = ".build:build_happier"
        simulator = ".simulate:simulate_happier"
        compute = ".analysis:compute_happier"
        exporter = "analysis.export:style_export"

A name is ``"module:attribute"``; a module starting with ``.`` is the type's own package's
(the package of the module the class is defined in). A name is imported only when its
member is called, so that registering the type stays cheap.
"""
from __future__ import annotations

from importlib import import_module
from typing import ClassVar, Mapping

from motion_core.infrastructure.docs import fill_doc

from .protocol import StudyType

__all__ = ["NAMES", "NamedStudyType"]

NAMES = ("config_model", "loader", "builder", "simulator", "compute", "exporter")
"""The functions (and the model) every :class:`NamedStudyType` names."""


class NamedStudyType(StudyType):
    """A :class:`~studies.study_types.StudyType` whose members call the functions it names.

    Attributes
    ----------
    config_model : str
        The study YAML's configuration model (:attr:`config`).
    loader : str
        ``loader(path)``: the study YAML read and validated (:meth:`load`).
    builder : str
        ``builder(study, out, *, progress, overwrite)``, decorated with
        :func:`studies.building.rebuilt_whole` (:meth:`build`).
    simulator : str
        ``simulator(study_yaml, n, data_dir, *, seed, progress, **options)``
        (:meth:`simulate`).
    compute : str
        ``compute(data, **options) -> AnalysisResult``: the analysis whose report
        :func:`analysis.reporting.report_analysis` writes (:meth:`analyze`).
    exporter : str
        ``exporter(data, **options) -> analysis.export.Export`` (:meth:`export`).
    schema_models : mapping
        Schema name -> the name of its model, for a type whose ``schemas`` holds formats
        other than the study YAML's (:meth:`schema_model`); the others are :attr:`config`.
    extra_actions : str or None
        ``extra_actions(actions)``: adds the type's own actions (:meth:`add_actions`).
    observer_answers, observer_model : str or None
        The answers function and the model class of the simulated participant ``simulate``
        uses by default (:meth:`observer`); None: the type has none.
    built : str
        The line ``build`` prints (:meth:`build_summary`): a format of the build report's
        keys and ``out``, the study folder.

    ``export_help`` is by default the long, wide and SPSS tables of the type's ``rows``, and
    :meth:`analysis_summary` the result's ``summary()`` and the report's page.
    """

    config_model: ClassVar[str]
    loader: ClassVar[str]
    builder: ClassVar[str]
    simulator: ClassVar[str]
    compute: ClassVar[str]
    exporter: ClassVar[str]
    schema_models: ClassVar[Mapping] = {}
    extra_actions: ClassVar = None
    observer_answers: ClassVar = None
    observer_model: ClassVar = None
    built: ClassVar[str] = "built {stimuli} stimuli in {out}"

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        unnamed = [n for n in NAMES if not isinstance(getattr(cls, n, None), str)]
        if unnamed:
            raise TypeError(f"study type {cls.__qualname__}: name {', '.join(unnamed)} ('module:function'; see "
                            f"studies.study_types.NamedStudyType)")

    @property
    def export_help(self):
        """The help of ``export``: the type's ``rows`` as the tables it writes."""
        return f"the {self.rows} as a long or wide table, or an SPSS file with labels"

    def named(self, name: str):
        """The function (or class) ``name`` names, imported.

        Parameters
        ----------
        name : str
            ``"module:attribute"``; a module starting with ``.`` is the type's package's.
        """
        module, _, attribute = name.partition(":")
        package = type(self).__module__.rpartition(".")[0]
        return getattr(import_module(module, package if module.startswith(".") else None), attribute)

    @property
    def config(self):
        """The configuration model :attr:`config_model` names."""
        return self.named(self.config_model)

    def schema_model(self, name):
        """The model of the format ``name``: the one :attr:`schema_models` names, else
        :attr:`config`.

        Parameters
        ----------
        name : str
            One of the type's schema names.
        """
        return self.named(self.schema_models[name]) if name in self.schema_models else self.config

    @fill_doc
    def load(self, path):
        """The study YAML read and validated by :attr:`loader` (as
        :meth:`studies.study_types.StudyType.load`).

        Parameters
        ----------
        %(path_yaml)s
        """
        return self.named(self.loader)(path)

    @fill_doc
    def build(self, study, out, *, progress=True, overwrite=False):
        """Build the study into ``out`` with :attr:`builder` (as
        :meth:`studies.study_types.StudyType.build`); returns the build report.

        Parameters
        ----------
        %(study_config)s
        %(out_build)s
        %(progress)s
        %(overwrite_build)s
        """
        return self.named(self.builder)(study, out, progress=progress, overwrite=overwrite)

    @fill_doc
    def build_summary(self, report, out):
        """The line ``build`` prints: :attr:`built` of the report's keys and ``out``.

        Parameters
        ----------
        %(report_build)s
        %(out_built)s
        """
        return self.built.format(**report, out=out)

    @fill_doc
    def simulate(self, study_yaml, n, data_dir, *, seed=0, progress=False, **options):
        """Write simulated participants' sessions with :attr:`simulator` (as
        :meth:`studies.study_types.StudyType.simulate`); returns their ids.

        Parameters
        ----------
        %(study_yaml_simulate)s
        %(options_action)s
        """
        return self.named(self.simulator)(study_yaml, n, data_dir, seed=seed, progress=progress, **options)

    @fill_doc
    def analyze(self, data, out, *, overwrite=False, **options):
        """The analysis :attr:`compute` of ``data``, its report written into ``out`` by
        :func:`analysis.reporting.report_analysis`; returns the result.

        Parameters
        ----------
        %(data_action)s
        %(out_report)s
        %(overwrite_report)s
        %(options_action)s
        """
        from analysis.reporting import report_analysis

        return report_analysis(data, out, self.named(self.compute), overwrite=overwrite, **options)

    @fill_doc
    def analysis_summary(self, result, out):
        """The lines ``analyze`` prints: the result's ``summary()`` and the report's page.

        Parameters
        ----------
        %(result_summary)s
        """
        return f"{result.summary()}\nreport: {out}/report.html"

    @fill_doc
    def export(self, data, **options):
        """The export :attr:`exporter` makes of ``data`` (an :class:`analysis.export.Export`).

        Parameters
        ----------
        %(data_action)s
        %(options_action)s
        """
        return self.named(self.exporter)(data, **options)

    def observer(self):
        """The answers function and a default model of the simulated participant
        :attr:`observer_answers` and :attr:`observer_model` name (as
        :meth:`studies.study_types.StudyType.observer`)."""
        if self.observer_answers is None or self.observer_model is None:
            raise NotImplementedError(f"study type {self.name!r} has no simulated observer for the autopilot")
        return self.named(self.observer_answers), self.named(self.observer_model)()

    @fill_doc
    def add_actions(self, actions):
        """The actions :attr:`extra_actions` adds, if it names a function.

        Parameters
        ----------
        %(actions_type)s
        """
        if self.extra_actions is not None:
            self.named(self.extra_actions)(actions)
