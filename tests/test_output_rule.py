"""One output-folder rule for every command and library entry point (issue 20): a folder is
new, empty, or an earlier output of the same command, replaced and said so (a build only
with --overwrite, swapped in only when complete); a file or a folder of other things is
refused in one line with nothing changed; no symbolic link is followed out of the folder;
and --private never changes a folder it did not create."""
import hashlib
import json
import os
import shutil
import stat
from pathlib import Path

import pytest
import yaml

from studies.cli import main

from .test_additivity import SMALL
from .test_output_folders import _one_line as one_line


def _one_line(capsys, argv, *expected):
    """The command fails with one line holding ``expected`` (what was printed before is dropped)."""
    capsys.readouterr()
    return one_line(capsys, argv, *expected)


def _snapshot(folder: Path) -> dict:
    """Every entry under ``folder`` (links not followed): file bytes, link targets, modes."""
    out = {}
    for p in sorted(folder.rglob("*")):
        key = str(p.relative_to(folder))
        if p.is_symlink():
            out[key] = ("link", os.readlink(p))
        elif p.is_file():
            out[key] = ("file", p.read_bytes(), stat.S_IMODE(p.stat().st_mode))
        else:
            out[key] = ("dir", stat.S_IMODE(p.stat().st_mode))
    return out


@pytest.fixture
def outside(tmp_path_factory):
    """A file of the user's outside every output folder (never to be touched)."""
    folder = tmp_path_factory.mktemp("elsewhere")
    target = folder / "precious.txt"
    target.write_text("the user's own file\n")
    return target


# -- --private ---------------------------------------------------------------------------
def test_private_refuses_an_existing_shared_folder_and_leaves_its_mode(tmp_path, capsys):
    shared = tmp_path / "shared"
    shared.mkdir()
    os.chmod(shared, 0o1777)
    (tmp_path / "data").mkdir()
    argv = ["participant", "withdraw", "P001", "--data", str(tmp_path / "data"), "--private", str(shared),
            "--key-file", str(tmp_path / "key"), "--yes"]
    _one_line(capsys, argv, f"--private {shared}", "not private", "mode 1777", "nothing was changed")
    assert stat.S_IMODE(shared.stat().st_mode) == 0o1777 and not list(shared.iterdir())
    assert not (tmp_path / "key").exists()
    # a new folder is created private; an existing private one of the user's is taken as it is
    from consent.registry import StudyRegistry

    fresh = tmp_path / "fresh" / "private"
    old = os.umask(0)
    try:
        StudyRegistry(tmp_path / "data", fresh).ensure_private()
    finally:
        os.umask(old)
    assert stat.S_IMODE(fresh.stat().st_mode) == 0o700
    StudyRegistry(tmp_path / "data", fresh).ensure_private()
    os.chmod(fresh, 0o750)
    with pytest.raises(Exception, match="mode 0750"):
        StudyRegistry(tmp_path / "data", fresh)
    assert stat.S_IMODE(fresh.stat().st_mode) == 0o750


# -- demo --------------------------------------------------------------------------------
def test_demo_refuses_a_users_folder_and_changes_nothing(tmp_path, capsys, outside):
    mine = tmp_path / "mine"
    for sub in ("recognition", "additivity/simulated_data", "style/synthesis/simulated_data"):
        (mine / sub).mkdir(parents=True)
        (mine / sub / "notes.txt").write_text("mine\n")
    (mine / "cycles.csv").write_text("my,table\n")
    (mine / "summary.md").write_text("# my summary\n")
    before = _snapshot(mine)
    _one_line(capsys, ["demo", "-o", str(mine), "--actors", "1", "--trials", "1", "--quiet"],
              f"-o {mine}", "holds no earlier demo output", "nothing in")
    assert _snapshot(mine) == before
    # an earlier demo output with a link out of it: refused, the link's target untouched
    earlier = tmp_path / "earlier"
    earlier.mkdir()
    (earlier / "affectlab_output.json").write_text(json.dumps({"written_by": "affectlab", "command": "demo"}))
    (earlier / "cycles.csv").symlink_to(outside)
    before = _snapshot(earlier)
    _one_line(capsys, ["demo", "-o", str(earlier), "--actors", "1", "--trials", "1", "--quiet"],
              "cycles.csv is a symbolic link to", str(outside), "outside the folder")
    assert _snapshot(earlier) == before and outside.read_text() == "the user's own file\n"


def test_demo_replaces_its_earlier_output_and_says_so(tmp_path, capsys, monkeypatch, outside):
    """The demo itself is swapped for a stand-in (the whole demo takes a minute): what is
    checked is the folder rule around it."""
    import studies.demo as demo

    ran = []
    monkeypatch.setattr(demo, "_demo", lambda out, *a: ran.append(sorted(p.name for p in out.iterdir())) or {})
    earlier = tmp_path / "earlier"
    (earlier / "recognition").mkdir(parents=True)
    (earlier / "recognition" / "report.html").write_text("old")
    (earlier / "summary.json").write_text(json.dumps({"synthetic": True, "walks": 7, "per_style": {}}))
    (earlier / "inside").symlink_to(earlier / "recognition")          # a link inside: removed as a link
    assert demo.run_demo(earlier, progress=False) == {}
    assert f"replacing the earlier demo output in {earlier}" in capsys.readouterr().err
    assert ran == [["affectlab_output.json"]]                          # emptied before the demo wrote
    assert sorted(p.name for p in earlier.iterdir()) == ["affectlab_output.json"]
    (earlier / "summary.md").write_text("the first demo's\n")
    before = _snapshot(earlier)

    def failing(out, *a):
        (out / "summary.md").write_text("half a demo")
        raise KeyboardInterrupt

    monkeypatch.setattr(demo, "_demo", failing)
    with pytest.raises(KeyboardInterrupt):
        demo.run_demo(earlier, progress=False)
    assert _snapshot(earlier) == before and sorted(p.name for p in tmp_path.iterdir()) == ["earlier"]
    with pytest.raises(Exception, match="holds no earlier demo output"):
        demo.run_demo(outside.parent, progress=False)                  # the library refuses too
    assert outside.read_text() == "the user's own file\n"


# -- reproduce ---------------------------------------------------------------------------
def test_reproduce_force_refuses_a_part_folder_linked_out_of_the_output(tmp_path, capsys, outside):
    out = tmp_path / "repro"
    (out / "ch5").mkdir(parents=True)
    (out / "manifest.json").write_text(json.dumps({"version": 1, "parts": {}}))
    (out / "ch5" / "perception").symlink_to(outside.parent, target_is_directory=True)
    before, elsewhere = _snapshot(out), _snapshot(outside.parent)
    _one_line(capsys, ["reproduce", "-o", str(out), "--chapter", "5", "--part", "perception", "--quick", "--force",
                       "--quiet"], "ch5/perception is a symbolic link to", "outside the folder")
    assert _snapshot(out) == before and _snapshot(outside.parent) == elsewhere


# -- builds and reports of the additivity study ------------------------------------------
@pytest.fixture(scope="module")
def additivity(tmp_path_factory):
    """A small built additivity study (its YAML beside it) and 4 simulated participants."""
    from studies.additivity.simulate import simulate_sessions

    root = tmp_path_factory.mktemp("rule")
    spec = root / "add.yaml"
    spec.write_text(yaml.safe_dump(SMALL))
    assert main(["additivity", "build", str(spec), "-o", str(root / "study"), "--quiet"]) == 0
    simulate_sessions(root / "study" / "study.yaml", 4, root / "data", seed=3)
    return spec, root / "study", root / "data"


def _checksums_match(study: Path) -> bool:
    manifest = json.loads((study / "manifest.json").read_text())
    return all(hashlib.sha256((study / s["file"]).read_bytes()).hexdigest() == s["sha256"]
               for s in manifest["stimuli"])


def test_a_failed_rebuild_leaves_the_earlier_build_runnable_and_untouched(additivity, tmp_path, monkeypatch, capsys):
    from motion_core.errors import StorageError
    from studies.building import StimulusRenderer

    spec, built, _ = additivity
    study = tmp_path / "study"
    shutil.copytree(built, study)
    before = _snapshot(study)
    real, calls = StimulusRenderer.__call__, []

    def failing(self, *args, **kwargs):          # the disk fills half-way through the stimuli
        calls.append(1)
        if len(calls) > 3:
            raise StorageError(f"{self.out / 'stimuli'}: the disk is full")
        return real(self, *args, **kwargs)

    monkeypatch.setattr(StimulusRenderer, "__call__", failing)
    _one_line(capsys, ["additivity", "build", str(spec), "-o", str(study), "--overwrite", "--quiet"],
              "the disk is full")
    assert len(calls) == 4 and _snapshot(study) == before and _checksums_match(study)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study"]          # no temporary folder left
    assert main(["additivity", "simulate", str(study), "--participants", "1", "-o", str(tmp_path / "d")]) == 0
    monkeypatch.setattr(StimulusRenderer, "__call__", real)
    # a complete rebuild replaces it, and says so
    capsys.readouterr()
    assert main(["additivity", "build", str(spec), "-o", str(study), "--overwrite", "--quiet"]) == 0
    assert f"replacing the earlier build in {study}" in capsys.readouterr().err
    assert _checksums_match(study) and (study / "study.yaml").is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d", "study"]


def test_analyze_says_it_replaces_an_earlier_report_and_follows_no_link(additivity, tmp_path, capsys, outside):
    _, _, data = additivity
    rep = tmp_path / "rep"
    assert main(["additivity", "analyze", str(data), "-o", str(rep)]) == 0
    (rep / "stale_figure.png").write_bytes(b"from an older analysis")
    capsys.readouterr()
    assert main(["additivity", "analyze", str(data), "-o", str(rep)]) == 0
    assert f"replacing the earlier report in {rep}" in capsys.readouterr().err
    assert not (rep / "stale_figure.png").exists() and (rep / "report.html").is_file()
    # an analysis that fails puts the earlier report back as it was
    (tmp_path / "nodata").mkdir()
    before = _snapshot(rep)
    _one_line(capsys, ["additivity", "analyze", str(tmp_path / "nodata"), "-o", str(rep)], "no session files")
    assert _snapshot(rep) == before and sorted(p.name for p in tmp_path.iterdir()) == ["nodata", "rep"]
    # a link planted in the earlier report, pointing out: refused, even with --overwrite
    (rep / "report.html").unlink()
    (rep / "report.html").symlink_to(outside)
    before = _snapshot(rep)
    for extra in ([], ["--overwrite"]):
        _one_line(capsys, ["additivity", "analyze", str(data), "-o", str(rep), *extra],
                  "report.html is a symbolic link to", "outside the folder")
        assert _snapshot(rep) == before and outside.read_text() == "the user's own file\n"


def test_the_guards_live_in_the_library_functions(additivity, tmp_path, outside):
    """Called from Python, not through the CLI, the builders and analyses check the folder."""
    from analysis.additivity.report import analyze
    from analysis.reporting import report_analysis
    from analysis.style.report import compute_style
    from studies.additivity.build import build_study
    from studies.additivity.config import validate_additivity
    from studies.building import BuildError

    _, built, data = additivity
    mine = outside.parent
    before = _snapshot(mine)
    with pytest.raises(BuildError, match="holds no earlier build"):
        build_study(validate_additivity(SMALL), mine, progress=False, overwrite=True)
    with pytest.raises(BuildError, match="already holds a built study"):
        build_study(validate_additivity(SMALL), built, progress=False)
    for analysis in (analyze, lambda data, out: report_analysis(data, out, compute_style)):
        with pytest.raises(Exception, match="holds no earlier report"):
            analysis(data, mine)
    assert _snapshot(mine) == before


# -- recognition evaluate ----------------------------------------------------------------
@pytest.fixture(scope="module")
def tiny_recognition(tmp_path_factory):
    path = tmp_path_factory.mktemp("recognition") / "tiny.yaml"
    walker = {"actors": 2, "trials": 1, "cycles": 4, "fps": 30}
    path.write_text(yaml.safe_dump({"name": "tiny", "neutral": {"walker": {"style": "neutral", **walker}},
                                    "styles": {"happy": {"walker": {"style": "happy", **walker}}},
                                    "cycles_per_class": 4, "classifier": {"max_neurons": 4}}))
    return path


def test_recognition_evaluate_replaces_its_earlier_report_and_takes_overwrite(tiny_recognition, tmp_path, capsys):
    rep = tmp_path / "rep"
    rep.mkdir()
    (rep / "report.json").write_text(json.dumps({"written_by": "affectlab", "report": "Recognition"}))
    (rep / "report.html").write_text("an earlier report")
    argv = ["recognition", "evaluate", str(tiny_recognition), "--protocol", "thesis", "--quiet"]
    assert main([*argv, "-o", str(rep)]) == 0
    assert f"replacing the earlier report in {rep}" in capsys.readouterr().err
    assert "an earlier report" not in (rep / "report.html").read_text()
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("mine\n")
    _one_line(capsys, [*argv, "-o", str(mine)], "holds no earlier report", "--overwrite")
    assert sorted(p.name for p in mine.iterdir()) == ["notes.txt"]
    assert main([*argv, "-o", str(mine), "--overwrite"]) == 0
    assert (mine / "notes.txt").read_text() == "mine\n" and (mine / "report.html").is_file()


# -- a rebuild keeps what the build did not write; a killed run is put right -------------
def _users_entries(study: Path) -> None:
    """What a lab keeps in a study folder besides the build: notes, an (empty) data folder,
    simulated data, a report with its marker, an export, a link inside to the report."""
    (study / "notes.txt").write_text("participant 3 came late\n")
    (study / "data" / "sub-01").mkdir(parents=True)
    (study / "simulated").mkdir()
    (study / "simulated" / "sub-P005_beh.tsv").write_text("trial\trating\n1\t4\n")
    (study / "report").mkdir()
    (study / "report" / "report.json").write_text(json.dumps({"written_by": "affectlab", "report": "A"}))
    (study / "report" / "ratings.sav").write_bytes(b"\x00export")
    (study / "latest").symlink_to("report", target_is_directory=True)


def _of(snapshot: dict, *tops) -> dict:
    return {k: v for k, v in snapshot.items() if k.split("/")[0] in tops}


USERS = ("notes.txt", "data", "simulated", "report", "latest")


def test_a_rebuild_keeps_what_the_build_did_not_write_and_says_so(additivity, tmp_path, capsys):
    spec, built, _ = additivity
    study = tmp_path / "study"
    shutil.copytree(built, study)
    _users_entries(study)
    (study / "stimuli" / "stale.mp4").write_bytes(b"not in the new build")   # the build's own folder: replaced
    mine = _of(_snapshot(study), *USERS)
    capsys.readouterr()
    assert main(["additivity", "build", str(spec), "-o", str(study), "--overwrite", "--quiet"]) == 0
    err = capsys.readouterr().err
    assert f"replacing the earlier build in {study}" in err
    kept = [line for line in err.splitlines() if line.startswith("kept in")]
    assert kept == [f"kept in {study} what the build did not write: data, latest, notes.txt, report, simulated"]
    assert _of(_snapshot(study), *USERS) == mine and (study / "latest").is_symlink()
    assert not (study / "stimuli" / "stale.mp4").exists() and _checksums_match(study)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study"]


def test_a_killed_rebuild_is_put_right_on_the_next_run(additivity, tmp_path, capsys):
    """Killed between the swap's two renames: the earlier build is under .study.old-*, the
    complete new one (holding the user's entries, moved there) under .study.new-*."""
    _, built, _ = additivity
    spec = additivity[0]
    study = tmp_path / "study"
    shutil.copytree(built, study)
    before = _snapshot(study)
    new = tmp_path / ".study.new-k1ll3d00"
    shutil.copytree(built, new)
    _users_entries(new)
    mine = _of(_snapshot(new), *USERS)
    study.rename(tmp_path / ".study.old-k1ll3d00")
    capsys.readouterr()
    assert main(["additivity", "build", str(spec), "-o", str(study)]) == 2          # no --overwrite: refused
    err = capsys.readouterr().err
    assert f"restored the earlier output in {study} from .study.old-k1ll3d00" in err
    assert f"removed .study.new-k1ll3d00 beside {study}" in err and "already holds a built study" in err, err
    after = _snapshot(study)
    assert _of(after, *USERS) == mine and {k: v for k, v in after.items() if k not in mine} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study"]


def test_a_killed_report_rerun_is_put_right_on_the_next_run(additivity, tmp_path, capsys):
    _, _, data = additivity
    rep = tmp_path / "rep"
    assert main(["additivity", "analyze", str(data), "-o", str(rep)]) == 0
    before = _snapshot(rep)
    aside = tmp_path / ".rep.old-k1ll3d00"                # a rerun killed half-way: the old report aside
    aside.mkdir()
    for path in rep.iterdir():
        path.rename(aside / path.name)
    (rep / "report.json").write_text(json.dumps({"written_by": "affectlab", "report": "half"}))
    (rep / "half.png").write_bytes(b"half a figure")
    (tmp_path / ".rep.del-0ld0ld00").mkdir()              # killed while removing a replaced report
    (tmp_path / "nodata").mkdir()
    capsys.readouterr()
    assert main(["additivity", "analyze", str(tmp_path / "nodata"), "-o", str(rep)]) == 2
    err = capsys.readouterr().err
    assert f"restored the earlier output in {rep} from .rep.old-k1ll3d00" in err
    assert f"removed .rep.del-0ld0ld00 beside {rep}" in err and "no session files" in err
    assert _snapshot(rep) == before and sorted(p.name for p in tmp_path.iterdir()) == ["nodata", "rep"]


def test_a_killed_demo_rerun_is_put_right_on_the_next_run(tmp_path, capsys, monkeypatch):
    """The demo itself is a stand-in (as above): what is checked is the stale sibling."""
    import studies.demo as demo

    monkeypatch.setattr(demo, "_demo", lambda out, *a: {})
    out = tmp_path / "demo"
    aside = tmp_path / ".demo.old-k1ll3d00"
    aside.mkdir()
    (aside / "affectlab_output.json").write_text(json.dumps({"written_by": "affectlab", "command": "demo"}))
    (aside / "summary.md").write_text("the first demo's\n")
    out.mkdir()
    (out / "affectlab_output.json").write_text(json.dumps({"written_by": "affectlab", "command": "demo"}))
    (out / "cycles.csv").write_text("half a table")
    before = _snapshot(aside)

    def failing(out, *a):
        raise KeyboardInterrupt

    monkeypatch.setattr(demo, "_demo", failing)
    capsys.readouterr()
    with pytest.raises(KeyboardInterrupt):
        demo.run_demo(out, progress=False)
    assert f"restored the earlier output in {out} from .demo.old-k1ll3d00" in capsys.readouterr().err
    assert _snapshot(out) == before and sorted(p.name for p in tmp_path.iterdir()) == ["demo"]


def test_a_rebuild_interrupted_while_keeping_the_users_entries_puts_them_back(tmp_path, monkeypatch):
    """Library level: a block that fails, and an interruption while the kept entries move
    into the new version, both leave the earlier folder as it was, the user's entries in it."""
    import motion_core.infrastructure.outputs as outputs

    out = tmp_path / "study"
    (out / "stimuli").mkdir(parents=True)
    (out / "stimuli" / "a.mp4").write_bytes(b"old video")
    (out / "manifest.json").write_text("{}")
    for name in ("notes.txt", "report.txt", "zexport.csv"):
        (out / name).write_text(name)
    (out / "latest").symlink_to("report.txt")
    before = _snapshot(out)
    keep = lambda name: name not in ("stimuli", "manifest.json")     # noqa: E731
    with pytest.raises(RuntimeError):
        with outputs.replaced_when_complete(out, what="build", carry=keep) as work:
            (work / "manifest.json").write_text("{}")
            raise RuntimeError("render failed")
    assert _snapshot(out) == before
    real, calls = os.replace, []

    def interrupted(src, dst):
        calls.append(src)
        if len(calls) == 3:                                       # the third kept entry
            raise KeyboardInterrupt
        real(src, dst)

    monkeypatch.setattr(outputs.os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        with outputs.replaced_when_complete(out, what="build", carry=keep) as work:
            (work / "manifest.json").write_text('{"new": 1}')
    monkeypatch.setattr(outputs.os, "replace", real)
    assert len(calls) == 5 and _snapshot(out) == before                  # 2 moved, interrupted, 2 moved back
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study"]
