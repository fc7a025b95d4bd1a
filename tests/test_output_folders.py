"""Output folders: a command writes only into a new or empty folder, or into its own
earlier output of the same kind; anything else is refused with one line (status 2) and
left as it was. A failed build leaves nothing behind."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from studies.building import BuildError, build_quietly, prepare_build_folder
from studies.cli import main

QUESTIONNAIRE = Path(__file__).resolve().parents[1] / "studies" / "questionnaire" / "examples" / \
    "perceptual_validity.yaml"
RECOGNITION = Path(__file__).resolve().parents[1] / "studies" / "recognition" / "examples" / \
    "translation_study.yaml"


def _one_line(capsys, argv, *expected):
    assert main(argv) == 2
    captured = capsys.readouterr()
    err = captured.err.strip().splitlines()
    assert len(err) == 1, captured.err
    for text in expected:
        assert text in err[0], err[0]
    assert "Traceback" not in captured.err
    return err[0]


def _snapshot(folder: Path) -> dict:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _earlier_build(folder: Path, builder="questionnaire") -> Path:
    folder.mkdir(parents=True)
    (folder / "manifest.json").write_text(json.dumps({"study": "s", "builder": builder, "stimuli": []}))
    (folder / "study.yaml").write_text("study: s\n")
    return folder


# -- builds ------------------------------------------------------------------------------
def test_a_build_refuses_a_users_folder_and_leaves_it_as_it_was(tmp_path, capsys):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "study.yaml").write_text("my own study\n")
    (mine / "build_report.md").write_text("my own notes\n")
    before = _snapshot(mine)
    for extra in ([], ["--overwrite"]):
        _one_line(capsys, ["questionnaire", "build", str(QUESTIONNAIRE), "-o", str(mine), *extra],
                  "BuildError", str(mine), "not empty", "no earlier build")
        assert _snapshot(mine) == before and sorted(p.name for p in mine.iterdir()) == ["build_report.md",
                                                                                        "study.yaml"]


def test_the_shared_guard_accepts_new_empty_and_own_folders_only(tmp_path):
    assert prepare_build_folder(tmp_path / "new", False, ("stimuli",), kind="style") == tmp_path / "new"
    assert (tmp_path / "new" / "stimuli").is_dir()
    (tmp_path / "empty").mkdir()
    prepare_build_folder(tmp_path / "empty", False, kind="additivity")
    own = _earlier_build(tmp_path / "own")
    with pytest.raises(BuildError, match="already holds a built study.*--overwrite"):
        prepare_build_folder(own, False, kind="questionnaire")
    prepare_build_folder(own, True, kind="questionnaire")         # an earlier build of the same type, --overwrite
    with pytest.raises(BuildError, match="holds a built questionnaire study, not a recognition study"):
        prepare_build_folder(own, True, kind="recognition")
    # a manifest that is not a build's (not an object, or without the builders' keys) is the user's
    for text in ("[1, 2]", '{"name": "mine"}', "not json"):
        (own / "manifest.json").write_text(text)
        with pytest.raises(BuildError, match="holds no earlier build"):
            prepare_build_folder(own, True, kind="questionnaire")
        assert (own / "manifest.json").read_text() == text


def test_old_manifests_without_builder_key_are_told_by_their_keys(tmp_path):
    old = tmp_path / "old"
    old.mkdir()
    (old / "manifest.json").write_text(json.dumps({"study": "s", "design": "translation", "stimuli": []}))
    prepare_build_folder(old, True, kind="style")
    with pytest.raises(BuildError, match="built style study, not an additivity study"):
        prepare_build_folder(old, True, kind="additivity")


def test_overwrite_refuses_a_study_whose_data_folder_holds_sessions(tmp_path, capsys):
    study = _earlier_build(tmp_path / "study")
    session = study / "data" / "sub-01" / "ses-01" / "beh" / "sub-01_ses-01_task-q_beh.tsv"
    session.parent.mkdir(parents=True)
    session.write_text("a\tb\n")
    before = _snapshot(study)
    _one_line(capsys, ["questionnaire", "build", str(QUESTIONNAIRE), "-o", str(study), "--overwrite"],
              "BuildError", "--overwrite", str(study / "data"), "1 file(s) of recorded data", "sub-01")
    assert _snapshot(study) == before


def test_a_build_into_a_file_names_it(tmp_path, capsys):
    afile = tmp_path / "afile"
    afile.write_text("mine\n")
    _one_line(capsys, ["questionnaire", "build", str(QUESTIONNAIRE), "-o", str(afile)],
              f"-o {afile}: is a file, not a folder")
    assert afile.read_text() == "mine\n"


def test_a_failed_build_removes_only_what_it_created(tmp_path):
    def failing(out):
        def build():
            prepare_build_folder(out, True, ("stimuli", "motion"), kind="questionnaire")
            (out / "stimuli" / "a.mp4").write_bytes(b"x")
            (out / "motion" / "deep").mkdir()
            raise BuildError("late failure")
        return build

    new = tmp_path / "a" / "b" / "new"
    with pytest.raises(BuildError, match="late failure"):
        build_quietly(failing(new), new, quiet=True)
    assert not (tmp_path / "a").exists()                         # the folders of its path it made, too
    # (a failed rebuild of an earlier build: test_output_rule, through a builder)


def test_an_impossible_recognition_build_creates_no_folder(tmp_path, capsys):
    spec = tmp_path / "r.yaml"
    text = RECOGNITION.read_text().replace("targets: 2", "targets: 50")
    spec.write_text(text)
    for line in text.splitlines():                   # relative paths of the example stay readable
        assert "../" not in line
    out = tmp_path / "r4"
    _one_line(capsys, ["recognition", "build", str(spec), "-o", str(out)], "targets = 50")
    assert not out.exists()


# -- reproduce ---------------------------------------------------------------------------
@pytest.mark.parametrize("manifest", [None, "[1, 2]", '{"study": "q", "stimuli": []}', "{broken"])
def test_reproduce_refuses_a_folder_that_is_not_its_own(tmp_path, capsys, manifest):
    folder = tmp_path / "q"
    folder.mkdir()
    (folder / "keep.txt").write_text("mine\n")
    if manifest is not None:
        (folder / "manifest.json").write_text(manifest)
    before = _snapshot(folder)
    _one_line(capsys, ["reproduce", "-o", str(folder), "--chapter", "5", "--quick", "--quiet"],
              "ParameterError", f"-o {folder}", "not an earlier reproduce output")
    assert _snapshot(folder) == before


def test_reproduce_refuses_a_file(tmp_path, capsys):
    (tmp_path / "f").write_text("x")
    _one_line(capsys, ["reproduce", "-o", str(tmp_path / "f"), "--chapter", "5", "--quick", "--quiet"],
              "is a file, not a folder")


def test_reproduce_accepts_its_own_earlier_output(tmp_path):
    from studies.reproduce.registry import _read_manifest

    out = tmp_path / "r"
    out.mkdir()
    (out / "manifest.json").write_text(json.dumps({"version": 1, "parts": {"ch5.x": {"hash": "h"}}}))
    (out / "index.html").write_text("<html>")
    assert _read_manifest(out)["parts"] == {"ch5.x": {"hash": "h"}}
    assert _read_manifest(tmp_path / "new") == {"version": 1, "parts": {}}


# -- reports -----------------------------------------------------------------------------
@pytest.fixture
def answers(tmp_path):
    """Two simulated respondents of a one-item questionnaire (analysed in a second)."""
    import yaml

    from studies.questionnaire.simulate import RespondentModel
    from studies.simulation import simulate_sessions

    from .test_questionnaire import CONSENT

    spec = {"study": "tiny", "consent_values": CONSENT, "blocks": [{"name": "q", "type": "questionnaire", "items": [
        {"id": "pick", "type": "choice", "question": "Which?", "choices": ["a", "b"]}]}]}
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(spec))
    simulate_sessions(tmp_path / "study.yaml", 2, tmp_path / "data", answers=lambda *a: {0: "a"},
                      model=RespondentModel())
    return tmp_path / "data"


def test_analyze_refuses_a_users_folder_unless_overwrite(tmp_path, answers, capsys):
    myrep = tmp_path / "myrep"
    myrep.mkdir()
    (myrep / "report.html").write_text("my page")
    (myrep / "choices.csv").write_text("my,table\n")
    before = _snapshot(myrep)
    for study_type in ("questionnaire", "recognition", "additivity", "style"):
        _one_line(capsys, [study_type, "analyze", str(answers), "-o", str(myrep)],
                  "ParameterError", f"-o {myrep}", "holds no earlier report", "--overwrite")
        assert _snapshot(myrep) == before
    assert main(["questionnaire", "analyze", str(answers), "-o", str(myrep), "--overwrite"]) == 0
    assert (myrep / "report.html").read_text() != "my page"


def test_analyze_again_into_an_earlier_report(tmp_path, answers, capsys):
    rep = tmp_path / "rep"
    assert main(["questionnaire", "analyze", str(answers), "-o", str(rep)]) == 0
    assert json.loads((rep / "report.json").read_text())["written_by"] == "affectlab"
    capsys.readouterr()
    assert main(["questionnaire", "analyze", str(answers), "-o", str(rep)]) == 0
    assert f"replacing the earlier report in {rep}" in capsys.readouterr().err      # said, not done silently
    (tmp_path / "afile").write_text("x")
    _one_line(capsys, ["questionnaire", "analyze", str(answers), "-o", str(tmp_path / "afile")],
              "is a file, not a folder")


def test_a_failed_analysis_leaves_no_report_folder(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    _one_line(capsys, ["questionnaire", "analyze", str(tmp_path / "empty"), "-o", str(tmp_path / "r")],
              "no session files")
    assert not (tmp_path / "r").exists()


# -- error lines name the path -----------------------------------------------------------
def test_missing_inputs_are_named(tmp_path, capsys):
    missing = tmp_path / "nosuchdir"
    _one_line(capsys, ["questionnaire", "simulate", str(missing), "-o", str(tmp_path / "s5")],
              f"{missing}: no such folder")
    (tmp_path / "plain").mkdir()
    _one_line(capsys, ["additivity", "simulate", str(tmp_path / "plain"), "-o", str(tmp_path / "s5")],
              f"{tmp_path / 'plain'}: not a built study folder (no study.yaml)")
    _one_line(capsys, ["questionnaire", "run", str(missing), "--participant", "P01"], f"{missing}: no such folder")
    for study_type in ("questionnaire", "style"):
        _one_line(capsys, [study_type, "analyze", str(missing), "-o", str(tmp_path / "r")],
                  f"{missing}: no such file or folder")
        _one_line(capsys, [study_type, "export", str(missing), "-o", str(tmp_path / "x.csv")],
                  f"{missing}: no such file or folder")
    assert not (tmp_path / "s5").exists() and not (tmp_path / "r").exists()


def test_export_never_replaces_a_folder(tmp_path, answers, capsys):
    dcopy = tmp_path / "dcopy"
    dcopy.mkdir()
    (dcopy / "mine.txt").write_text("mine")
    _one_line(capsys, ["questionnaire", "export", str(answers), "-o", str(dcopy), "--overwrite"],
              f"-o {dcopy}: is a folder")
    assert (dcopy / "mine.txt").read_text() == "mine"


def test_exports_and_reports_are_readable_by_the_lab_whatever_the_temporary_files(tmp_path, answers):
    """Exports and reports are written through private temporary files (mkstemp: 0600)
    but land readable by others (0644), as any shared report; no temporary file stays."""
    import stat

    for name in ("x.csv", "x.sav"):
        assert main(["questionnaire", "export", str(answers), "-o", str(tmp_path / name)]) == 0
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == 0o644, name
    assert main(["questionnaire", "analyze", str(answers), "-o", str(tmp_path / "rep")]) == 0
    assert stat.S_IMODE((tmp_path / "rep" / "report.html").stat().st_mode) == 0o644
    assert not list(tmp_path.rglob("*.tmp"))
