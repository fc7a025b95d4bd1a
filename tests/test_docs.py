"""The documentation site builds without a warning, and its generated pages are current.

The Sphinx build (``sphinx-build -W --keep-going``) runs in a subprocess, as a person
would run it; it takes well under a minute.
"""
from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
CODE_PACKAGES = ("motion_core", "stimuli", "studies", "consent", "analysis")

# Looked up, not imported: pyglet, imported later by the in-process PsychoPy tests, takes
# ``sphinx`` in sys.modules for a documentation build of pyglet itself and gives a display
# without screens (pyglet/__init__.py sets sys.is_pyglet_doc_run), then PsychoPy crashes.
pytestmark = [pytest.mark.skipif(importlib.util.find_spec("sphinx") is None,
                                 reason="the docs extra is not installed (pip install -e .[docs])"),
              pytest.mark.slow]


@pytest.fixture(scope="module")
def built_site(tmp_path_factory):
    out = tmp_path_factory.mktemp("html")
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", str(DOCS), str(out)],
        cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, f"sphinx-build failed:\n{proc.stdout}\n{proc.stderr}"
    return out


def test_docs_build_without_warnings_and_hold_every_page(built_site):
    for page in ("index", "errata", "configuration", "editor", "methods/index", "methods/ch4_cotw",
                 "methods/ch5_additivity", "methods/ch6_extraction", "methods/ch7_rbf_synthesis",
                 "methods/ch8_recognition", "methods/ch9_validity", "howto/lab_session",
                 "howto/affect_class", "howto/reproduce_figure", "api/index"):
        assert (built_site / f"{page}.html").is_file(), page
    for package in CODE_PACKAGES:
        assert (built_site / "api" / "generated" / f"{package}.html").is_file(), package


def test_api_reference_documents_functions_from_their_docstrings(built_site):
    package = (built_site / "api" / "generated" / "motion_core.warping.html").read_text(encoding="utf-8")
    assert 'id="motion_core.warping.choose_parameters"' in package and "Parameters" in package
    # the function cotw shadows its module's name in the package: it gets that page
    page = (built_site / "api" / "generated" / "motion_core.warping.cotw.html").read_text(encoding="utf-8")
    assert 'id="motion_core.warping.cotw"' in page and "segment_length" in page


def test_errata_page_gives_the_corrected_degrees_of_freedom(built_site):
    text = (built_site / "errata.html").read_text(encoding="utf-8")
    assert "F(17, 180)" in text and "F(17, 197)" in text


def test_configuration_reference_is_what_the_schemas_generate():
    from studies.schemas import reference_markdown

    on_disk = (DOCS / "configuration.md").read_text(encoding="utf-8")
    assert on_disk == reference_markdown(), (
        "docs/configuration.md is out of date: run `affectlab schema --markdown > docs/configuration.md`")


def test_docstrings_cite_the_thesis_not_a_file_outside_the_repository():
    pattern = re.compile(r"METHODS\s*(section|§|\d)")
    offenders = [f"{path.relative_to(ROOT)}:{n}"
                 for package in CODE_PACKAGES for path in sorted((ROOT / package).rglob("*.py"))
                 for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
                 if pattern.search(line)]
    assert not offenders, offenders
