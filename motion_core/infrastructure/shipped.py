"""Files shipped inside affectlab's packages (the example YAMLs, the consent form, the
published values, the editor's page and scripts), found through :mod:`importlib.resources`.

Never by ``Path(__file__).parent``: an installed wheel, a zipped install or a frozen
application each put the package's files where the import system knows them, and
``importlib.resources`` asks it. Every such file is in ``[tool.setuptools.package-data]``
of ``pyproject.toml`` (tests/test_packaging.py checks both).
"""
from __future__ import annotations

import atexit
from contextlib import ExitStack
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:                       # importlib.resources.abc is new in Python 3.11
    from importlib.resources.abc import Traversable

_KEPT = ExitStack()        # real copies of files of a zipped install, removed when Python exits
atexit.register(_KEPT.close)


def shipped(package: str, relative: str) -> Traversable:
    """A file or folder of a package, as :mod:`importlib.resources` knows it.

    Parameters
    ----------
    package : str
        The package's dotted name, e.g. ``"studies.reproduce"``.
    relative : str
        The path inside the package, ``/``-separated, e.g. ``"examples/synthetic.yaml"``.

    Returns
    -------
    importlib.resources.abc.Traversable
        Readable with ``read_text`` and ``read_bytes`` wherever the package is installed.

    See Also
    --------
    shipped_path : the same as a file-system path, for code that needs one.

    Examples
    --------
    >>> shipped("consent", "forms/example.md").name
    'example.md'
    """
    found = resources.files(package)
    for part in relative.split("/"):
        found = found / part
    return found


def shipped_path(package: str, relative: str) -> Path:
    """A file or folder of a package as a real path, valid until Python exits.

    The package's own file where it is installed as files (a wheel unpacked into
    site-packages, an editable checkout); a temporary copy, made once, where it is not (a
    zipped install; a folder needs Python 3.12 there).

    Parameters
    ----------
    package : str
        The package's dotted name, e.g. ``"studies.editor"``.
    relative : str
        The path inside the package, ``/``-separated, e.g. ``"static"``.

    Returns
    -------
    Path
        An existing file or folder (relative paths in an example YAML resolve beside it).

    Raises
    ------
    FileNotFoundError
        If the package has no such file: a wheel built without it in ``package-data``.

    See Also
    --------
    shipped : the file as :mod:`importlib.resources` knows it, without a copy.

    Examples
    --------
    >>> shipped_path("studies.reproduce", "published.yaml").is_file()
    True
    """
    found = shipped(package, relative)
    if not found.is_file() and not found.is_dir():
        raise FileNotFoundError(f"{package}: no shipped file {relative!r} (is it in the package-data of "
                                f"pyproject.toml?)")
    return Path(_KEPT.enter_context(resources.as_file(found)))
