"""One way to read every configuration file: safe YAML, then a pydantic model.

Every YAML (or JSON) affectlab reads, from a study definition to an autopilot plan, is
described by a model built on :class:`ConfigModel` and read with :func:`load_config`:

* the YAML is parsed safely with caps (:mod:`motion_core.infrastructure.yaml_loading`): a file that is binary,
  not UTF-8, larger than a few megabytes, nested too deeply or full of aliases fails at
  once with one line;
* the model refuses unknown keys at every depth, wrong types (``choices: 5``, ``size:
  abc``, a list where a mapping belongs), out-of-range values and duplicates, and the
  error names the file, the line, the key's path (``blocks[1].scale.maximum``), what is
  allowed and what was given;
* relative paths are resolved against the folder of the YAML file (:data:`RelativeFile`),
  and a missing file's error says so.

``model.model_json_schema()`` documents each format; ``affectlab schema NAME`` prints it.
"""
from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated

from pydantic import (AfterValidator, BaseModel, ConfigDict, Field, PrivateAttr, Strict, ValidationError, ValidationInfo,
                      WrapValidator)

from .._checks import LABEL_PATTERN, check_label, short_repr
from ..errors import ConfigError, ParameterError, no_such

__all__ = ["Bool", "ConfigModel", "FileConfig", "Float", "Int", "Label", "PositiveFloat", "RelativeFile", "Str", "load_config",
           "unique_ids", "validate_config"]

Int = Annotated[int, Strict()]
"""A whole number; ``true`` or ``"5"`` are refused."""
Float = Annotated[float, Strict()]
"""A number (whole numbers are accepted); strings are refused."""
PositiveFloat = Annotated[float, Strict(), Field(gt=0)]
Bool = Annotated[bool, Strict()]
"""``true`` or ``false`` only."""
Str = Annotated[str, Strict()]


def unique_ids(entries, what: str = "id"):
    """``entries`` as they are when no two share an ``id``; else a ValueError naming the
    later entry (``[3].id: duplicate stimulus id 'a'``), for a list field's validator.

    Parameters
    ----------
    entries : sequence
        The list field's entries, each with an ``id`` attribute.
    what : str, default "id"
        What the ids name, for the error (``"stimulus id"``).
    """
    seen = set()
    for k, entry in enumerate(entries):
        if entry.id in seen:
            raise ValueError(f"[{k}].id: duplicate {what} {entry.id!r}")
        seen.add(entry.id)
    return entries


def _label(value):
    try:
        return check_label("a label", value)
    except ParameterError:
        raise ValueError(f"must be 1 to 32 letters and digits ({LABEL_PATTERN})") from None


Label = Annotated[str, Strict(), AfterValidator(_label)]
"""An identifier: 1 to 32 ASCII letters and digits (participant ids, study and class labels)."""


def _resolve_file(value, handler, info: ValidationInfo):
    text = handler(value)
    base = Path((info.context or {}).get("base", "."))
    path = (base / text) if not Path(text).is_absolute() else Path(text)
    if not path.is_file():
        raise ValueError(no_such("file", text, base))
    return str(path)


RelativeFile = Annotated[str, Strict(), WrapValidator(_resolve_file)]
"""A file path; relative paths are taken from the configuration file's folder. Becomes the
resolved path, and must exist."""


class ConfigModel(BaseModel):
    """Base of every configuration model: unknown keys refused, values checked on
    assignment, instances frozen."""

    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True, use_attribute_docstrings=True)


def _loc_text(loc) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out or "(top level)"


def _fields(node) -> dict:
    import dataclasses

    if isinstance(node, type) and dataclasses.is_dataclass(node):
        return {f.name: f for f in dataclasses.fields(node) if not f.name.startswith("_")}
    return getattr(node, "model_fields", None) or {}


def _unwrap(annotation):
    """A model class, ``("dict", inner)``, ``("union", [models])`` or None for a field's
    annotation (looking through ``Annotated``, ``Optional``, ``list`` and ``tuple``)."""
    import typing

    if isinstance(annotation, type) and _fields(annotation):
        return annotation
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is dict:
        return ("dict", _unwrap(args[1]) if len(args) == 2 else None)
    inner = [u for u in (_unwrap(a) for a in args) if u is not None]
    models = [u for u in inner if isinstance(u, type)]
    if len(models) > 1:
        return ("union", models)
    return inner[0] if inner else None


def _tags(model) -> set:
    import typing

    out = {model.__name__}
    for f in _fields(model).values():
        if typing.get_origin(f.annotation) is typing.Literal:
            out |= {str(a) for a in typing.get_args(f.annotation)}
    return out


_TYPE_LABELS = {"int", "float", "str", "bool", "list", "dict", "tuple", "none", "null"}


def _is_branch_label(part) -> bool:
    """True for the union-branch names pydantic puts in error paths (``constrained-float``,
    ``literal['median']``, ``list[str]``), which are not the user's keys."""
    return isinstance(part, str) and (any(c in part for c in "-[]()'") or part in _TYPE_LABELS)


def _walk(model, loc):
    """The user's key path in ``loc`` (pydantic adds union branch names and tags) and the
    model at its end."""
    parts, node = [], model
    for p in loc:
        if p == "[key]" or _is_branch_label(p):   # pydantic's marks for a mapping's key and union branches
            continue
        if isinstance(p, int):
            parts.append(p)
            continue
        if isinstance(node, tuple) and node[0] == "union":
            match = [m for m in node[1] if p in _tags(m)]
            if match:
                node = match[0]
                continue
        if isinstance(node, tuple) and node[0] == "dict":
            parts.append(p)
            node = node[1]
            continue
        parts.append(p)
        field = _fields(node).get(p) if isinstance(node, type) else None
        node = _unwrap(getattr(field, "annotation", None) or getattr(field, "type", None)) if field else None
    return tuple(parts), node


def _message(model, error: dict) -> tuple[str, tuple]:
    loc, _ = _walk(model, error["loc"])
    kind, given = error["type"], error.get("input")
    ctx = error.get("ctx") or {}
    if kind in ("extra_forbidden", "unexpected_keyword_argument"):
        _, parent = _walk(model, error["loc"][:-1])
        allowed = sorted(_fields(parent)) if isinstance(parent, type) else None
        tail = f"; allowed: {', '.join(allowed)}" if allowed else ""
        return f"{_loc_text(loc[:-1])}: unknown key {short_repr(loc[-1])}{tail}", loc
    if kind == "missing":
        return f"{_loc_text(loc)}: is required", loc
    if kind == "union_tag_invalid":
        loc = loc + (ctx.get("discriminator", "").strip("'"),)
        return (f"{_loc_text(loc)}: must be one of {ctx.get('expected_tags')}; got {short_repr(ctx.get('tag'))}",
                loc)
    if kind in ("too_short", "too_long"):
        bound = ctx.get("min_length") if kind == "too_short" else ctx.get("max_length")
        what = "at least" if kind == "too_short" else "at most"
        return f"{_loc_text(loc)}: needs {what} {bound} item{'s' if bound != 1 else ''}; got {ctx.get('actual_length')}", loc
    if kind == "literal_error":
        return f"{_loc_text(loc)}: must be one of {ctx.get('expected')}; got {short_repr(given)}", loc
    reason = error["msg"].removeprefix("Value error, ").removeprefix("Assertion failed, ")
    inner = _INNER_PATH.match(reason)
    if inner:  # a check across keys names the key it is about: "blocks[1].name: ..."
        loc = loc + _parse_path(inner.group(1))
        reason = inner.group(2)
    if isinstance(given, (dict, list)) or (isinstance(given, str) and repr(given) in reason):
        return f"{_loc_text(loc)}: {reason}", loc
    return f"{_loc_text(loc)}: {reason}; got {short_repr(given)}", loc


_INNER_PATH = re.compile(r"^((?:[A-Za-z_][A-Za-z0-9_]*|\[\d+\])(?:\[\d+\]|\.[A-Za-z_][A-Za-z0-9_]*)*): (.*)$", re.S)


def _parse_path(text: str) -> tuple:
    """``"blocks[1].name"`` -> ``("blocks", 1, "name")``."""
    out = []
    for name, index in re.findall(r"([A-Za-z_][A-Za-z0-9_]*)|\[(\d+)\]", text):
        out.append(int(index) if index else name)
    return tuple(out)


def validate_config(model, data, *, source=None, base=None, lines: dict | None = None):
    """Validate ``data`` (parsed YAML) against ``model``; raise :class:`ConfigError` naming
    the file, the line and the key path of the first problem, then the others (up to
    :data:`MORE_LISTED`, each with its line and key path).

    Parameters
    ----------
    model : type[ConfigModel]
        The model to validate against.
    data : dict or None
        The parsed document; ``None`` (an empty file) is validated as ``{}``.
    source : str or Path, optional
        The file ``data`` came from, for messages.
    base : str or Path, optional
        Folder that relative :data:`RelativeFile` paths are resolved against; the folder of
        ``source`` (or the working folder) by default.
    lines : dict, optional
        Key path -> line, as :func:`motion_core.infrastructure.yaml_loading.read_yaml_with_lines` gives it; the
        message then names the line of the offending key.

    Returns
    -------
    ConfigModel
        An instance of ``model``.

    Raises
    ------
    ConfigError
        If ``data`` breaks the model. An unknown key is reported before the other problems
        (a misspelt key explains the missing one).

    Examples
    --------
    >>> class Display(ConfigModel):
    ...     size: Int = 800
    >>> validate_config(Display, {"size": 1024}).size
    1024
    >>> validate_config(Display, {"sise": 1024}, source="display.yaml", lines={("sise",): 3})
    Traceback (most recent call last):
    ...
    motion_core.errors.ConfigError: display.yaml line 3: (top level): unknown key 'sise'; allowed: size
    """
    context = {"base": str(base if base is not None else (Path(source).parent if source else "."))}
    try:
        return model.model_validate(data if data is not None else {}, context=context)
    except ValidationError as exc:
        # a misspelt key explains the "required" error of the right one: name it first
        errors = sorted(exc.errors(include_url=False), key=lambda e: e["type"] != "extra_forbidden")
        message, loc = _message(model, errors[0])
        line = _line_of(lines or {}, loc)
        raise ConfigError(message + _more(model, errors[1:], lines or {}), source, line) from None


MORE_LISTED = 5
"""How many further problems a configuration error lists after the first."""


def _more(model, errors: list, lines: dict) -> str:
    """`` (and 2 more problems: line 7: a.b: ...; line 9: c: ...)``, listing up to
    :data:`MORE_LISTED` of them with their lines (one line of text, as every error)."""
    if not errors:
        return ""
    listed = []
    for error in errors[:MORE_LISTED]:
        text, loc = _message(model, error)
        line = _line_of(lines, loc)
        listed.append(f"line {line}: {text}" if line else text)
    rest = f"; and {len(errors) - MORE_LISTED} more" if len(errors) > MORE_LISTED else ""
    return f" (and {len(errors)} more problem{'s' if len(errors) > 1 else ''}: {'; '.join(listed)}{rest})"


def _line_of(lines: dict, loc: tuple):
    """The YAML line of the deepest part of ``loc`` that the file has."""
    while loc:
        if loc in lines:
            return lines[loc]
        loc = loc[:-1]
    return None


def load_config(model, path, what: str):
    """Read ``path`` (YAML or JSON) as a ``what`` and validate it against ``model``.

    Parameters
    ----------
    model : type[ConfigModel]
        The pydantic model class the file's contents must satisfy (strict, extra keys
        refused).
    path : path-like
        The file; relative file paths inside it are read from its folder.
    what : str
        The file's role in error messages, e.g. ``"study definition"``.

    Returns
    -------
    ConfigModel
        An instance of ``model``.

    Raises
    ------
    ConfigError
        If the file cannot be read, is not valid (capped) YAML, or breaks the model; the
        message names the file, the line and the key path.
    """
    from .yaml_loading import read_yaml_with_lines

    path = Path(path)
    data, lines = read_yaml_with_lines(path, what)
    return validate_config(model, data, source=path, base=path.parent, lines=lines)


class FileConfig(ConfigModel):
    """A configuration read from a file: :attr:`source` is the file (or the label given
    for a mapping built in code) and ``_base`` the folder its relative paths are read
    from. Every study and data-set model derives from it, so each is loaded one way."""

    _source: Path = PrivateAttr(default=Path("<config>"))
    _base: Path = PrivateAttr(default=Path("."))

    @property
    def source(self) -> Path:
        """The file the configuration was read from."""
        return self._source

    @classmethod
    def load(cls, path, what: str):
        """Read and validate ``path`` (see :func:`load_config`); relative paths inside it
        are read from its folder.

        Parameters
        ----------
        path : str or Path
            The YAML (or JSON) file; it becomes :attr:`source`, its folder the base of
            relative paths.
        what : str
            The file's role in error messages, e.g. ``"study definition"``.

        Returns
        -------
        FileConfig
            An instance of the class it is called on.
        """
        config = load_config(cls, path, what)
        config._source, config._base = Path(path), Path(path).parent
        return config

    @classmethod
    def from_mapping(cls, data, *, base=".", source="<config>"):
        """Validate an already parsed mapping (see :func:`validate_config`); relative
        paths are read from ``base``.

        Parameters
        ----------
        data : dict or None
            The parsed document; ``None`` is validated as ``{}``.
        base : str or Path, default "."
            The folder relative paths are read from.
        source : str or Path, default "<config>"
            A label for the mapping in error messages, and its :attr:`source`.

        Returns
        -------
        FileConfig
            An instance of the class it is called on.
        """
        config = validate_config(cls, data, source=source, base=base)
        config._source, config._base = Path(source), Path(base)
        return config
