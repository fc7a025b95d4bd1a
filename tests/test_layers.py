"""The one-way flow of the layout, checked on every import of every module (also those
inside functions: an import a function hides is still a dependency).

files → motion_core → stimuli → studies → analysis: a package imports only those before
it, and ``consent`` only ``motion_core`` and ``analysis``'s tables; ``analysis`` never
imports ``studies`` (it reads data files), and only ``studies`` imports PsychoPy, never at
a module's top level.
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("motion_core", "stimuli", "studies", "consent", "analysis")
# what each package may import of the others
ALLOWED = {
    "motion_core": set(),
    "stimuli": {"motion_core"},
    "consent": {"motion_core", "analysis"},
    "analysis": {"motion_core", "consent"},
    "studies": {"motion_core", "stimuli", "consent", "analysis"},
}


def imports_of(path: Path):
    """``(imported top-level name, line, at module level)`` of every import in ``path``."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    top_level = {id(node) for node in tree.body}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        else:
            continue
        for name in names:
            yield name.split(".")[0], node.lineno, id(node) in top_level


def modules():
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            yield package, path


@pytest.mark.parametrize("package", PACKAGES)
def test_a_package_imports_only_the_packages_before_it(package):
    wrong = [f"{path.relative_to(ROOT)}:{line} imports {name}"
             for pkg, path in modules() if pkg == package
             for name, line, _ in imports_of(path)
             if name in PACKAGES and name != package and name not in ALLOWED[package]]
    assert not wrong, "\n".join(wrong)


def test_only_studies_imports_psychopy_and_only_inside_functions():
    wrong = [f"{path.relative_to(ROOT)}:{line}" + ("" if pkg == "studies" else " (outside studies)")
             for pkg, path in modules() for name, line, top in imports_of(path)
             if name in ("psychopy", "psychtoolbox") and (pkg != "studies" or top)]
    assert not wrong, "PsychoPy imported where it must not be:\n" + "\n".join(wrong)


def test_the_checker_sees_imports_hidden_in_functions(tmp_path):
    sample = tmp_path / "m.py"
    sample.write_text("import os\n\ndef f():\n    from studies.session import run_session\n")
    assert ("studies", 4, False) in list(imports_of(sample))
    assert ("os", 1, True) in list(imports_of(sample))
