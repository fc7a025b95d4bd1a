"""Reading configuration YAML (and JSON, a subset of it) safely, with errors that name
the file and line.

Hostile files fail fast with one line instead of a traceback or minutes of work: more
than :data:`MAX_BYTES`, binary content (NUL bytes), text that is not UTF-8, nesting deeper
than :data:`MAX_DEPTH`, or aliases that would expand the document beyond
:data:`MAX_NODES` nodes (a "billion laughs" bomb of a few kilobytes). Only YAML's safe
tags are constructed (``yaml.SafeLoader``).
"""
from __future__ import annotations

from pathlib import Path

from ..errors import ConfigError

MAX_BYTES = 4_000_000
MAX_DEPTH = 40
MAX_NODES = 200_000


def _loader_class():
    import yaml

    class CappedLoader(yaml.SafeLoader):
        """SafeLoader that refuses deep nesting while composing."""

        depth = 0

        def compose_node(self, parent, index):
            self.depth += 1
            if self.depth > MAX_DEPTH:
                mark = self.peek_event().start_mark
                raise ConfigError(f"nested deeper than {MAX_DEPTH} levels", self.name, mark.line + 1)  # noqa
            try:
                return super().compose_node(parent, index)
            finally:
                self.depth -= 1

    return CappedLoader


def _expanded_size(node, memo) -> int:
    """Nodes the document would have with every alias expanded (shared nodes counted at
    each use), computed once per node."""
    key = id(node)
    if key in memo:
        return memo[key]
    import yaml

    size = 1
    if isinstance(node, yaml.MappingNode):
        size += sum(_expanded_size(k, memo) + _expanded_size(v, memo) for k, v in node.value)
    elif isinstance(node, yaml.SequenceNode):
        size += sum(_expanded_size(v, memo) for v in node.value)
    memo[key] = min(size, MAX_NODES + 1)
    return memo[key]


def _lines(node, path=(), out=None) -> dict:
    """Key path (as pydantic writes it: keys and list indices) -> 1-based line."""
    import yaml

    out = {} if out is None else out
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            key = path + (k.value,)
            out.setdefault(key, k.start_mark.line + 1)
            _lines(v, key, out)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            out.setdefault(path + (i,), v.start_mark.line + 1)
            _lines(v, path + (i,), out)
    return out


def _text(path: Path, what: str) -> str:
    try:
        size = path.stat().st_size
        if size > MAX_BYTES:
            raise ConfigError(f"{what} is {size} bytes; at most {MAX_BYTES} are read", path)
        raw = path.read_bytes()
    except OSError as exc:
        raise ConfigError(f"cannot read {what}: {exc.strerror or exc}", path) from None
    if b"\x00" in raw:
        raise ConfigError(f"{what} is a binary file, not YAML text", path, raw[:raw.index(b'\x00')].count(b"\n") + 1)
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{what} is not UTF-8 text (byte {exc.start})", path,
                          raw[:exc.start].count(b"\n") + 1) from None


def read_yaml_with_lines(path, what: str):
    """``(data, lines)``: the parsed YAML of ``path`` and a map from key paths to lines.

    Parameters
    ----------
    path : str or Path
        The YAML (or JSON) file; at most :data:`MAX_BYTES` bytes of UTF-8 text.
    what : str
        The file's role in error messages (``"study file"``).

    Returns
    -------
    data : object
        The parsed document (``None`` for an empty one).
    lines : dict
        Key path (a tuple of keys and list indices, as pydantic writes locations) ->
        1-based line number in the file.

    Raises
    ------
    ConfigError
        If the file cannot be read, is too large, binary or not UTF-8, is not valid YAML,
        nests deeper than :data:`MAX_DEPTH` or expands beyond :data:`MAX_NODES` values.
    """
    path = Path(path)
    return parse_yaml(_text(path, what), path, what)


def parse_yaml(text: str, path, what: str, *, first_line: int = 1):
    r"""``(data, lines)`` of YAML ``text`` (from ``path``, starting at ``first_line``).

    Parameters
    ----------
    text : str
        The YAML text; at most :data:`MAX_BYTES` characters.
    path : str or Path
        Where the text comes from, for messages.
    what : str
        The text's role in error messages.
    first_line : int
        The line of ``path`` on which ``text`` starts (a YAML block inside a larger file);
        line numbers in ``lines`` and in syntax errors are counted in ``path``.

    Returns
    -------
    data : object
        The parsed document (``None`` for an empty one).
    lines : dict
        Key path (tuple of keys and list indices) -> 1-based line number in ``path``.

    Raises
    ------
    ConfigError
        If the text is too long, is not valid YAML, nests too deeply or expands beyond
        :data:`MAX_NODES` values.

    Examples
    --------
    >>> parse_yaml("study: demo\nblocks:\n  - type: rating\n", "study.yaml", "study file")
    ({'study': 'demo', 'blocks': [{'type': 'rating'}]}, {('study',): 1, ('blocks',): 2, ('blocks', 0): 3, ('blocks', 0, 'type'): 3})
    """
    import yaml

    if len(text) > MAX_BYTES:
        raise ConfigError(f"{what} is longer than {MAX_BYTES} characters", path)
    loader = _loader_class()(text)
    loader.name = str(path)
    try:
        node = loader.get_single_node()
        if node is None:
            return None, {}
        if _expanded_size(node, {}) > MAX_NODES:
            raise ConfigError(f"{what} expands to more than {MAX_NODES} values (aliases used over and over)", path)
        data = loader.construct_document(node)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise ConfigError(f"not valid YAML: {getattr(exc, 'problem', None) or exc}", path,
                          None if mark is None else mark.line + first_line) from None
    except RecursionError:
        raise ConfigError("nested too deeply to read", path) from None
    finally:
        loader.dispose()
    return data, {k: v + first_line - 1 for k, v in _lines(node).items()}


def read_yaml(path, what: str):
    """Parsed YAML of ``path``; ``what`` names the file's role in error messages.

    Parameters
    ----------
    path : str or Path
        The YAML (or JSON) file.
    what : str
        The file's role in error messages (``"monitor file"``).

    Returns
    -------
    object
        The parsed document (``None`` for an empty file).

    Raises
    ------
    ConfigError
        As :func:`read_yaml_with_lines`.
    """
    return read_yaml_with_lines(path, what)[0]
