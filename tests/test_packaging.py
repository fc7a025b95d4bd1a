"""The wheel holds every data file the packages read at run time: a non-editable install
runs ``reproduce`` (studies/reproduce/published.yaml) and the example studies."""
import fnmatch
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("motion_core", "stimuli", "studies", "consent", "analysis")
BUILD_INPUTS = ("studies/editor/assets",)   # sources of the vendored bundle, not read at run time


def package_data() -> dict:
    tomllib = pytest.importorskip("tomllib")
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    return config["tool"]["setuptools"]["package-data"]


def data_files():
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*")):
            rel = path.relative_to(ROOT).as_posix()
            if (path.is_file() and path.suffix not in (".py", ".pyc") and "__pycache__" not in path.parts
                    and not rel.startswith(BUILD_INPUTS)):
                yield package, path.relative_to(ROOT / package).as_posix()


def test_every_data_file_of_the_packages_goes_into_the_wheel():
    globs = package_data()
    files = list(data_files())
    assert ("studies", "reproduce/published.yaml") in files                # the check sees real files
    missing = [f"{package}/{rel}" for package, rel in files
               if not any(fnmatch.fnmatchcase(rel, g) for g in globs.get(package, []))]
    assert not missing, f"not in [tool.setuptools.package-data] of pyproject.toml: {missing}"


def test_no_module_finds_its_files_by_its_own_path():
    """Shipped files are read through importlib.resources (motion_core.infrastructure
    .shipped), which finds them wherever the package is installed; ``__file__`` is not
    used in the packages' code (docstrings and comments may name it)."""
    import io
    import tokenize

    users = []
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            tokens = tokenize.generate_tokens(io.StringIO(path.read_text(encoding="utf-8")).readline)
            users += [f"{path.relative_to(ROOT)}:{t.start[0]}" for t in tokens
                      if t.type == tokenize.NAME and t.string == "__file__"]
    assert (ROOT / "motion_core" / "infrastructure" / "shipped.py").is_file()
    assert not users, f"files found by __file__, not importlib.resources: {users}"


def test_the_shipped_files_are_found_through_importlib_resources():
    from motion_core.infrastructure.shipped import shipped, shipped_path

    assert shipped_path("studies.reproduce", "published.yaml") == ROOT / "studies" / "reproduce" / "published.yaml"
    assert (shipped_path("studies.editor", "static") / "index.html").is_file()
    assert "---" in shipped("consent", "forms/example.md").read_text(encoding="utf-8")
    with pytest.raises(FileNotFoundError, match="package-data"):
        shipped_path("studies.reproduce", "no_such.yaml")
