"""The StudyType protocol and its registry: every registered type provides every member,
and a new type is one package and one registration, as docs/howto/new_study_type.md says.

The how-to's files are written out of the page itself (its captioned code blocks) into a
temporary folder, registered, and run through ``studies.cli.main`` from build to export.
"""
from __future__ import annotations

import importlib
import inspect
import json
import re
import sys
from pathlib import Path

import pandas as pd
import pytest

from studies.cli import main
from studies.study_types import StudyType, check_study_type, get, members, names, register, unregister
from studies.study_types.protocol import DEFAULTED

HOWTO = Path(__file__).resolve().parents[1] / "docs" / "howto" / "new_study_type.md"
BLOCK = re.compile(r"```\{code-block\} (\w+)\n:caption: (\S+)\n\n(.*?)```", re.S)


def howto_files() -> dict:
    """Caption (a relative file name) -> the text of that code block of the how-to."""
    return {name: text for _, name, text in BLOCK.findall(HOWTO.read_text(encoding="utf-8"))}


def test_every_registered_type_provides_every_member_of_the_protocol():
    assert names()[:4] == ("additivity", "style", "recognition", "questionnaire")
    for name in names():
        kind = get(name)
        check_study_type(kind)                      # raises naming what is missing
        assert isinstance(kind, StudyType) and kind.name == name
        for member in members():
            if member not in DEFAULTED:             # the type's own, not the protocol's placeholder
                assert getattr(type(kind), member) is not vars(StudyType).get(member), (name, member)
        assert kind.config is not None and callable(kind.load)
        params = inspect.signature(kind.build).parameters
        assert {"progress", "overwrite"} <= set(params), name


def test_every_registered_type_builds_only_into_a_folder_the_rule_allows(tmp_path):
    from studies.building import BuildError

    folder = tmp_path / "notes"
    folder.mkdir()
    (folder / "mine.txt").write_text("the user's", encoding="utf-8")
    for name in names():
        with pytest.raises(BuildError, match="not empty and holds no earlier build"):
            get(name).build(None, folder)           # refused before the study is looked at
        assert sorted(p.name for p in folder.iterdir()) == ["mine.txt"], name


def test_a_type_that_lacks_a_member_or_clashes_is_refused_by_name():
    class NoExport(type(get("style"))):
        name = "noexport"
        export = StudyType.export                   # the protocol's placeholder, not an implementation

    with pytest.raises(TypeError, match=r"'noexport': missing export"):
        register(NoExport())

    class Badly(type(get("style"))):
        name = "Bad-Name"

    with pytest.raises(TypeError, match="one lower-case word"):
        register(Badly())
    with pytest.raises(ValueError, match="'style' is already registered"):
        register(type(get("style"))())
    assert "noexport" not in names() and register(get("style")) is get("style")


@pytest.fixture
def happier(tmp_path, monkeypatch):
    """The how-to's package written into a temporary folder, imported and registered."""
    files = howto_files()
    assert {"happier/__init__.py", "happier/build.py", "happier/simulate.py", "happier/analysis.py",
            "happier/study_type.py", "happier.yaml", "happier_cli.py"} <= set(files)
    for name, text in files.items():
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    module = importlib.import_module("happier.study_type")
    register(module.STUDY_TYPE)
    yield tmp_path
    unregister("happier")
    for name in [m for m in sys.modules if m == "happier" or m.startswith("happier.")]:
        del sys.modules[name]


def test_the_howto_type_runs_build_simulate_analyze_export(happier, capsys, monkeypatch):
    monkeypatch.chdir(happier)
    assert main(["happier", "build", "happier.yaml", "-o", "happierstudy", "--quiet"]) == 0
    study = happier / "happierstudy"
    assert study.joinpath("study.yaml").read_text(encoding="utf-8").startswith("# written by 'affectlab happier build'")
    manifest = json.loads((study / "manifest.json").read_text(encoding="utf-8"))
    assert manifest["builder"] == "happier" and len(manifest["stimuli"]) == 4
    assert sorted(p.name for p in (study / "stimuli").glob("*.mp4")) == [
        "happier_0.mp4", "happier_1.mp4", "sadder_0.mp4", "sadder_1.mp4"]

    assert main(["happier", "simulate", "happierstudy", "-o", "happierstudy/simulated", "--participants", "6"]) == 0
    assert "simulated 6 participants into happierstudy/simulated (SYNTHETIC)" in capsys.readouterr().out
    assert len(list((study / "simulated").glob("sub-*/ses-1/beh/*_beh.tsv"))) == 6

    assert main(["happier", "analyze", "happierstudy/simulated", "-o", "happierstudy/report"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("analysed 6 participants (happier ") and "report: happierstudy/report/report.html" in out
    table = pd.read_csv(study / "report" / "happier.csv")
    assert list(table["class"]) == ["happier", "sadder"] and list(table["answers"]) == [12, 12]
    assert ((table["right"] >= 0) & (table["right"] <= 100)).all()
    assert "Walks named right" in (study / "report" / "report.html").read_text(encoding="utf-8")

    assert main(["happier", "export", "happierstudy/simulated", "-o", "happier.csv", "--format", "wide"]) == 0
    assert "wide: 24 answers of 6 participants" in capsys.readouterr().out
    wide = pd.read_csv(happier / "happier.csv")
    assert len(wide) == 6 and (happier / "happier.codebook.csv").is_file()


def test_the_howto_type_gets_its_schema_command(happier, capsys):
    from studies.schemas import reference_markdown

    assert main(["schema", "happier"]) == 0
    schema = json.loads(capsys.readouterr().out)
    assert schema["title"] == "HappierStudy" and schema["properties"]["walks_per_class"]["maximum"] == 12
    reference = reference_markdown()
    section = f"## `happier`: {get('happier').help}"
    assert section in reference
    # after the built-in types' formats, before the ones of no type
    assert reference.index("## `questionnaire-respondents`") < reference.index(section) < reference.index(
        "## `stimulus-set`")


def test_a_type_whose_schema_name_is_taken_is_refused(happier):
    class Clashing(type(get("happier"))):
        name = "clashing"
        schemas = {"clashing": "mine", "display": "the window"}

    with pytest.raises(ValueError, match=r"'clashing': schema name\(s\) display already taken"):
        register(Clashing())
    assert "clashing" not in names()


def test_the_howto_type_gets_the_shared_checks(happier, capsys, monkeypatch):
    monkeypatch.chdir(happier)
    (happier / "notes").mkdir()
    (happier / "notes" / "mine.txt").write_text("x", encoding="utf-8")
    assert main(["happier", "build", "happier.yaml", "-o", "notes", "--quiet"]) == 2
    assert "holds no earlier build" in capsys.readouterr().err
    assert main(["happier", "simulate", "notes", "-o", "sim"]) == 2
    assert "notes: not a built study folder (no study.yaml)" in capsys.readouterr().err
    other = happier / "other"
    other.mkdir()
    (other / "study.yaml").write_text("# written by 'affectlab style build'\nstudy: x\n", encoding="utf-8")
    assert main(["happier", "simulate", "other", "-o", "sim"]) == 2
    assert "use 'affectlab style simulate' (not 'affectlab happier simulate')" in capsys.readouterr().err
    assert not (happier / "sim").exists()


def test_registering_the_types_imports_none_of_their_models_or_builders():
    # every affectlab command registers every type: that must stay cheap (no pydantic
    # models, builders or analyses imported until an action runs)
    import subprocess

    code = ("import sys; from studies.study_types import get, names; [get(n) for n in names()]; "
            "print(sorted(m for m in sys.modules if m.startswith(('studies.', 'analysis')) and "
            "m.rsplit('.', 1)[-1] in ('config', 'build', 'simulate', 'building', 'report')))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                          cwd=Path(__file__).resolve().parents[1])
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"
