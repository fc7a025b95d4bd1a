"""The documentation site builds without a warning, and its generated pages are current.

The Sphinx build (``sphinx-build -W --keep-going``) runs in a subprocess, as a person
would run it, on a copy of ``docs/`` so that the pages it generates (the API reference,
the examples gallery) are not written into the source tree. It runs the gallery's
scripts (which read a real walk where the shared data are). The whole build is about
85 s of CPU (it was 190 s before docs/furo_navigation.py and the numpydoc template cache
in docs/conf.py); on a loaded two-core machine it takes minutes of wall time by the load.
"""
from __future__ import annotations

import html
import importlib.util
import os
import re
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import SHARED_DATA

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
CODE_PACKAGES = ("motion_core", "stimuli", "studies", "consent", "analysis")
GENERATED = ("_build", "generated", "auto_examples", "sg_execution_times.rst", "__pycache__")
# example -> (figures its page must show, a line its output must hold)
EXAMPLES = {
    "plot_01_load_walk": (1, "synthetic: True"),
    "plot_02_align_cotw": (2, "chosen: segment length lambda"),
    "plot_03_point_light_stimulus": (1, "spatially scrambled: 40 frames"),
    "plot_04_additivity_study": (2, "simulated: True"),
    "plot_05_recognition": (2, "synthetic_walker_happy_actor4_trial01: happy"),
}

# Looked up, not imported: pyglet, imported later by the in-process PsychoPy tests, takes
# ``sphinx`` in sys.modules for a documentation build of pyglet itself and gives a display
# without screens (pyglet/__init__.py sets sys.is_pyglet_doc_run), then PsychoPy crashes.
pytestmark = [pytest.mark.skipif(importlib.util.find_spec("sphinx") is None,
                                 reason="the docs extra is not installed (pip install -e .[docs])"),
              pytest.mark.slow]


def _sphinx_env() -> dict:
    """The build's environment: this checkout's packages first, the shared data when there."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])))
    if SHARED_DATA.is_dir():
        env["AFFECTLAB_SHARED_DATA"] = str(SHARED_DATA)
    return env


def _build(source: Path, out: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", str(source), str(out)],
        cwd=source, capture_output=True, text=True, timeout=1200, env=_sphinx_env())


@pytest.fixture(scope="module")
def docs_copy(tmp_path_factory):
    """A copy of docs/ without what a build generates."""
    source = tmp_path_factory.mktemp("docs") / "docs"
    shutil.copytree(DOCS, source, ignore=shutil.ignore_patterns(*GENERATED))
    return source


@pytest.fixture(scope="module")
def built_site(docs_copy):
    out = docs_copy.parent / "html"
    proc = _build(docs_copy, out)
    assert proc.returncode == 0, f"sphinx-build failed:\n{proc.stdout}\n{proc.stderr}"
    return out


def test_docs_build_without_warnings_and_hold_every_page(built_site):
    for page in ("index", "errata", "configuration", "editor", "methods/index", "methods/ch4_cotw",
                 "methods/ch5_additivity", "methods/ch6_extraction", "methods/ch7_rbf_synthesis",
                 "methods/ch8_recognition", "methods/ch9_validity", "howto/lab_session",
                 "howto/affect_class", "howto/reproduce_figure", "howto/new_study_type", "howto/ratings_csv",
                 "howto/online_prolific", "architecture", "api/index",
                 "auto_examples/index"):
        assert (built_site / f"{page}.html").is_file(), page
    for package in CODE_PACKAGES:
        assert (built_site / "api" / "generated" / f"{package}.html").is_file(), package


def test_api_reference_documents_functions_from_their_docstrings(built_site):
    package = (built_site / "api" / "generated" / "motion_core.warping.html").read_text(encoding="utf-8")
    assert 'id="motion_core.warping.choose_parameters"' in package and "Parameters" in package
    # the function cotw shadows its module's name in the package: it gets that page
    page = (built_site / "api" / "generated" / "motion_core.warping.cotw.html").read_text(encoding="utf-8")
    assert 'id="motion_core.warping.cotw"' in page and "segment_length" in page


def _sidebar(page: str) -> str:
    return page[page.index('<div class="sidebar-tree">'):].split("</div>", 1)[0]


def test_the_sidebar_marks_the_branch_of_each_page(built_site):
    """docs/furo_navigation.py makes Furo's sidebar once per folder and marks each page's
    branch: its own entry (a link to itself, ``current-page``) and the open boxes of the
    entries above it; a page in another folder marks another branch."""
    warping = _sidebar((built_site / "api" / "generated" / "motion_core.warping.html").read_text(encoding="utf-8"))
    own = re.findall(r'<li class="([^"]*current-page[^"]*)"><a class="([^"]*)" href="([^"]*)">([^<]*)</a>', warping)
    assert own == [("toctree-l3 current has-children current-page", "current reference internal", "#",
                    "motion_core.warping")], own
    opened = re.findall(r'<input aria-label="Toggle navigation of ([^"]*)" checked=""', warping)
    assert opened == ["API reference", "motion_core", "motion_core.warping"], opened
    assert 'href="motion_core.warping.cotw.html"' in warping and 'href="../../methods/index.html"' in warping
    methods = _sidebar((built_site / "methods" / "ch4_cotw.html").read_text(encoding="utf-8"))
    assert re.findall(r'current-page"><a class="current reference internal" href="#">([^<]*)<', methods) == [
        "Chapter 4: correlation-optimized time warping (CoTW)"]
    assert re.findall(r'navigation of ([^"]*)" checked=""', methods) == ["Methods"]
    assert 'href="../api/generated/motion_core.warping.html"' in methods
    assert "current-page" not in _sidebar((built_site / "search.html").read_text(encoding="utf-8"))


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


def _png_size(path: Path) -> tuple[int, int]:
    """Width and height from a PNG's header (and that it is one)."""
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path.name} is not a PNG"
    return struct.unpack(">II", head[16:24])


def _shown_images(page: str) -> list[str]:
    return re.findall(r'<img[^>]+src="\.\./(_images/sphx_glr_[^"]+\.png)"', page)


@pytest.mark.parametrize("example", list(EXAMPLES))
def test_every_example_ran_and_its_page_shows_its_figures(built_site, example):
    figures, printed = EXAMPLES[example]
    page = (built_site / "auto_examples" / f"{example}.html").read_text(encoding="utf-8")
    images = [src for src in _shown_images(page) if "thumb" not in src]
    assert len(set(images)) >= figures, (example, images)
    for src in set(images):
        width, height = _png_size(built_site / src)
        assert width >= 300 and height >= 200, (src, width, height)
    assert printed in html.unescape(page), f"{example}: its output lacks {printed!r}"
    assert "Traceback" not in page and "Total running time of the script" in page


def test_gallery_index_links_every_example_with_a_thumbnail(built_site):
    index = (built_site / "auto_examples" / "index.html").read_text(encoding="utf-8")
    for example in EXAMPLES:
        assert f'href="{example}.html' in index, example
        assert re.search(rf'src="\.\./_images/sphx_glr_{example}_thumb\.png"', index), example
        _png_size(built_site / "_images" / f"sphx_glr_{example}_thumb.png")
    home = (built_site / "index.html").read_text(encoding="utf-8")
    assert 'href="auto_examples/index.html"' in home


def test_simulated_and_synthetic_examples_say_so(built_site):
    """The rule that simulated is never real: each page names its data as synthetic or
    simulated, and the additivity figure carries the footer the report draws."""
    for example in EXAMPLES:
        text = html.unescape((built_site / "auto_examples" / f"{example}.html").read_text(encoding="utf-8"))
        assert re.search(r"SYNTHETIC|SIMULATED|synthetic|simulated", text), example
    script = (DOCS / "examples" / "plot_04_additivity_study.py").read_text(encoding="utf-8")
    assert "synthetic=True" in script


def test_the_walk_example_reads_the_real_walk_or_says_it_cannot(built_site):
    page = html.unescape((built_site / "auto_examples" / "plot_01_load_walk.html").read_text(encoding="utf-8"))
    if (SHARED_DATA / "bandai" / "dataset-2" / "dataset-2_walk_normal_001.bvh").is_file():
        assert "dataset-2_walk_normal_001" in page and "family bandai" in page
    else:
        assert "Note: no Bandai walk at" in page


def test_the_walk_example_runs_without_the_data_folder(tmp_path):
    env = dict(_sphinx_env(), AFFECTLAB_SHARED_DATA=str(tmp_path / "absent"), MPLBACKEND="Agg")
    proc = subprocess.run([sys.executable, str(DOCS / "examples" / "plot_01_load_walk.py")], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode == 0, proc.stderr
    assert f"Note: no Bandai walk at {tmp_path / 'absent'}" in proc.stdout
    assert "accepted" in proc.stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == []   # wrote nothing where it ran


def test_the_build_leaves_the_examples_folder_as_it_was(built_site, docs_copy):
    """The scripts write into temporary folders, never beside themselves (a person
    building the docs in place keeps a clean checkout)."""
    assert sorted(p.name for p in (docs_copy / "examples").iterdir()) == sorted(
        p.name for p in (DOCS / "examples").iterdir() if p.name != "__pycache__")


def test_the_example_scripts_fit_the_page():
    """Furo's code column shows about 90 characters; longer lines hide behind a scroll bar."""
    long = [f"{path.name}:{n}" for path in sorted((DOCS / "examples").glob("*.py"))
            for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1) if len(line) > 88]
    assert not long, long


def test_a_failing_example_fails_the_build(tmp_path):
    """sphinx-gallery records a script's error and goes on; this configuration turns it
    into a failed build, so the gallery never shows a page of a broken script."""
    source = tmp_path / "docs"
    (source / "examples").mkdir(parents=True)
    (source / "examples" / "GALLERY_HEADER.rst").write_text("Examples\n========\n", encoding="utf-8")
    (source / "examples" / "plot_broken.py").write_text(
        '"""\nBroken\n======\n\nIt raises.\n"""\nraise ValueError("this example is broken")\n', encoding="utf-8")
    (source / "index.rst").write_text("Test\n====\n\n.. toctree::\n\n   auto_examples/index\n", encoding="utf-8")
    (source / "conf.py").write_text(
        "import runpy\n"
        f"_affectlab = runpy.run_path({str(DOCS / 'conf.py')!r})\n"
        "extensions = ['sphinx_gallery.gen_gallery']\n"
        "exclude_patterns = ['examples']\n"
        "sphinx_gallery_conf = dict(_affectlab['sphinx_gallery_conf'])\n", encoding="utf-8")
    proc = _build(source, tmp_path / "html")
    assert proc.returncode != 0
    assert "plot_broken.py" in proc.stdout + proc.stderr and "this example is broken" in proc.stdout + proc.stderr
