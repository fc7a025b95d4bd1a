"""The wheel works on its own: built from a copy of the sources, installed without its
dependencies into a temporary folder, and run from a folder outside the checkout with
only that folder on PYTHONPATH (the venv gives the dependencies; it also holds an
editable install of a checkout, so every run checks that the installed copy is the one
imported): ``reproduce --help``, a questionnaire example built from the installed
package's own YAML (the shipped consent form included), ``schema study``, and the
published values and the editor's page found through importlib.resources."""
import json
import os
import re
import shutil
import subprocess
import sys
import warnings
import zipfile
from pathlib import Path

import pytest

from tests.test_packaging import PACKAGES, ROOT, data_files

pytestmark = pytest.mark.slow
SOURCES = ("pyproject.toml", "README.md", *PACKAGES)
SECONDS = 600


def _run(args, cwd, env=None):
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=SECONDS)
    assert proc.returncode == 0, f"{' '.join(map(str, args))} exited {proc.returncode}:\n{proc.stderr[-3000:]}"
    return proc


def _isolation_flag() -> list:
    """``--no-build-isolation`` (offline, the venv's setuptools) when the venv's setuptools
    meets pyproject's ``[build-system] requires``; else pip's isolated build (fetching it),
    with a warning: scripts/setup.sh installs a setuptools that meets it."""
    from importlib.metadata import version

    import tomllib

    requires = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["build-system"]["requires"]
    needed = next((int(m.group(1)) for r in requires if (m := re.match(r"setuptools>=(\d+)", r))), 0)
    have = int(version("setuptools").split(".")[0])
    if have >= needed:
        return ["--no-build-isolation", "--no-index"]        # offline: nothing fetched
    warnings.warn(f"the venv's setuptools {version('setuptools')} is older than the build's setuptools>={needed}: "
                  f"the wheel is built in pip's isolated environment (run scripts/setup.sh)")
    return []


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """``(wheel, site folder, environment, working folder outside the checkout)``."""
    tmp = tmp_path_factory.mktemp("wheel")
    source = tmp / "source"                 # a copy: no build/ or egg-info left in the checkout
    source.mkdir()
    for name in SOURCES:
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, source / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy2(ROOT / name, source / name)
    _run([sys.executable, "-m", "pip", "wheel", str(source), "--no-deps", *_isolation_flag(), "-q",
          "-w", str(tmp / "dist")], cwd=tmp)
    [wheel] = sorted((tmp / "dist").glob("affectlab-*.whl"))
    site = tmp / "site"
    _run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-compile", "--target", str(site),
          str(wheel)], cwd=tmp)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update(PYTHONPATH=str(site), MPLBACKEND="Agg")
    work = tmp / "elsewhere"
    work.mkdir()
    return wheel, site, env, work


def test_the_wheel_holds_every_data_file_of_the_packages(installed):
    wheel = installed[0]
    names = set(zipfile.ZipFile(wheel).namelist())
    files = [f"{package}/{rel}" for package, rel in data_files()]
    assert "studies/questionnaire/examples/perceptual_validity.yaml" in files
    assert not [f for f in files if f not in names], "data files missing from the wheel"


def test_the_installed_copy_is_imported_and_finds_its_files(installed):
    _, site, env, work = installed
    code = ("import json, consent, motion_core, studies\n"
            "from consent.forms import example_form_path\n"
            "from studies.reproduce.published import PUBLISHED_FILE, load_published\n"
            "from motion_core.infrastructure.shipped import shipped_path\n"
            "print(json.dumps({'modules': [m.__file__ for m in (consent, motion_core, studies)],\n"
            "  'files': [str(PUBLISHED_FILE), str(example_form_path()),\n"
            "            str(shipped_path('studies.editor', 'static') / 'index.html')],\n"
            "  'chapters': len(load_published().chapters)}))\n")
    facts = json.loads(_run([sys.executable, "-c", code], cwd=work, env=env).stdout)
    for path in facts["modules"] + facts["files"]:
        assert Path(path).resolve().is_relative_to(site.resolve()), f"{path} is not the installed copy in {site}"
        assert Path(path).is_file(), path
    assert facts["chapters"] == 6


def test_reproduce_help_runs_from_the_wheel(installed):
    _, _, env, work = installed
    out = _run([sys.executable, "-m", "studies", "reproduce", "--help"], cwd=work, env=env).stdout
    assert out.startswith("usage: affectlab reproduce") and "--quick" in out and "--chapter" in out


def test_a_questionnaire_example_builds_from_the_wheel(installed):
    _, site, env, work = installed
    example = site / "studies" / "questionnaire" / "examples" / "perceptual_validity.yaml"
    out = _run([sys.executable, "-m", "studies", "questionnaire", "build", str(example), "-o", "pv"],
               cwd=work, env=env).stdout
    assert "built 3 blocks" in out
    study = (work / "pv" / "study.yaml").read_text(encoding="utf-8")
    assert "perceptualvalidity" in study and "e18" in study
    assert json.loads((work / "pv" / "manifest.json").read_text(encoding="utf-8"))


def test_schema_study_prints_the_json_schema_from_the_wheel(installed):
    _, _, env, work = installed
    schema = json.loads(_run([sys.executable, "-m", "studies", "schema", "study"], cwd=work, env=env).stdout)
    assert schema["type"] == "object" and "blocks" in schema["properties"]


def test_the_wheel_runs_as_a_zipped_install(installed):
    """The wheel file itself on PYTHONPATH (a zipped install: zipimport, no files on disk):
    the shipped files are still found, as temporary copies (importlib.resources.as_file),
    file by file, which Python 3.11 allows where a folder would not be."""
    wheel, _, env, work = installed
    zipped = dict(env, PYTHONPATH=str(wheel))
    code = ("import json, studies\n"
            "from studies.reproduce import ch9\n"
            "from studies.reproduce.published import load_published\n"
            "from studies.questionnaire.config import load_questionnaire\n"
            "from consent.forms import example_form_path\n"
            "print(json.dumps({'module': studies.__file__, 'examples': [str(ch9.PV_EXAMPLE), str(ch9.CASE_EXAMPLE)],\n"
            "  'blocks': len(load_questionnaire(ch9.PV_EXAMPLE).blocks), 'form': example_form_path().read_text()[:40],\n"
            "  'chapters': len(load_published().chapters)}))\n")
    facts = json.loads(_run([sys.executable, "-c", code], cwd=work, env=zipped).stdout)
    assert facts["module"].startswith(str(wheel)), facts["module"]      # imported from inside the zip
    # copies named after their file (importlib.resources.as_file adds a random prefix)
    assert [p.endswith(n) for p, n in zip(facts["examples"], ("perceptual_validity.yaml", "case_study.yaml"))] == \
        [True, True] and not any(p.startswith(str(wheel)) for p in facts["examples"])
    assert facts["blocks"] == 3 and facts["chapters"] == 6 and facts["form"].strip()
    out = _run([sys.executable, "-m", "studies", "reproduce", "--help"], cwd=work, env=zipped).stdout
    assert out.startswith("usage: affectlab reproduce")
