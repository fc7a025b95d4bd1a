"""Study types: what each provides (:class:`StudyType`) and the registry of them.

Each study type is one package (``studies/additivity``, ``studies/style``,
``studies/recognition``, ``studies/questionnaire``) whose ``study_type.py`` subclasses
:class:`NamedStudyType` (a :class:`StudyType` made of named functions) and names the
package's configuration, build, simulated answers, analysis and export; registering one instance of it (:func:`register`, or a line in
:data:`~studies.study_types.registry.BUILT_IN`) gives it its ``affectlab NAME build|run|
simulate|analyze|export`` commands (:mod:`studies.cli.study_commands`). The how-to
"Add a study type" in the docs adds a toy type this way.
"""
from .protocol import ACTIONS, Option, StudyType, check_study_type, members, option
from .named import NamedStudyType
from .registry import BUILT_IN, get, names, register, unregister

__all__ = ["ACTIONS", "BUILT_IN", "NamedStudyType", "Option", "StudyType", "check_study_type", "get", "members",
           "names", "option", "register", "unregister"]
