"""The registry of study types: :func:`register`, :func:`get`, :func:`names`.

The built-in types are the modules of :data:`BUILT_IN`, each a package's
``study_type.py`` whose ``STUDY_TYPE`` is registered the first time the registry is
asked (imported by name, so that registering them costs only their small modules). A
type from elsewhere (a lab's own package) calls :func:`register` before
:func:`studies.cli.main` builds the command line.
"""
from __future__ import annotations

import importlib

from .protocol import check_study_type

__all__ = ["BUILT_IN", "get", "names", "register", "unregister"]

BUILT_IN = ("studies.additivity.study_type", "studies.style.study_type", "studies.recognition.study_type",
            "studies.questionnaire.study_type")
"""The modules of the built-in study types, in the order the command line lists them."""

_TYPES: dict = {}
_LOADED = False


def _load_built_in() -> None:
    global _LOADED
    if _LOADED:
        return
    _LOADED = True
    for module in BUILT_IN:
        register(importlib.import_module(module).STUDY_TYPE)


def register(study_type):
    """Register ``study_type`` (an instance of a :class:`~studies.study_types.StudyType`)
    under its ``name``; returns it. Registering the same object again does nothing; another
    type of a registered name, or whose configuration formats (``schemas``) take a name
    already served, is refused (``ValueError``), and a type that lacks a member of the
    protocol too (``TypeError``, :func:`~studies.study_types.protocol.check_study_type`).

    Parameters
    ----------
    study_type : StudyType
        An instance, providing every member of the protocol.
    """
    _load_built_in()
    check_study_type(study_type)
    known = _TYPES.get(study_type.name)
    if known is study_type:
        return study_type
    if known is not None:
        raise ValueError(f"study type {study_type.name!r} is already registered ({type(known).__qualname__}); "
                         f"unregister it first or choose another name")
    from studies.schemas import FORMATS, STUDY, formats_of

    taken = {n: "affectlab" for n in STUDY | FORMATS} | {n: k.name for k in _TYPES.values() for n in formats_of(k)}
    clash = sorted(set(formats_of(study_type)) & set(taken))
    if clash:
        raise ValueError(f"study type {study_type.name!r}: schema name(s) {', '.join(clash)} already taken (by "
                         f"{', '.join(sorted({taken[n] for n in clash}))}); choose others in its schemas")
    _TYPES[study_type.name] = study_type
    return study_type


def unregister(name: str) -> None:
    """Remove the type ``name`` from the registry (a test's or a notebook's own type).

    Parameters
    ----------
    name : str
        A registered type's name.
    """
    _load_built_in()
    if name not in _TYPES:
        raise KeyError(f"no study type {name!r}; registered: {', '.join(_TYPES)}")
    del _TYPES[name]


def get(name: str):
    """The registered study type ``name`` (``KeyError`` naming the registered ones).

    Parameters
    ----------
    name : str
        A registered type's name (``affectlab NAME``).
    """
    _load_built_in()
    try:
        return _TYPES[name]
    except KeyError:
        raise KeyError(f"no study type {name!r}; registered: {', '.join(_TYPES)}") from None


def names() -> tuple:
    """The registered types' names: the built-in ones, then others in registration order."""
    _load_built_in()
    return tuple(_TYPES)
