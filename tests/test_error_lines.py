"""Issue 20, "errors name their file": every OSError and decode error that reaches the
command line names its file; a mistyped path is printed whole, with how far it exists,
never cut where it differs from what is on disk; ``analyze`` (and ``export``) of another
study type's data says which type it is and which command reads it. Each through the
command line, as a user meets it."""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import pytest
import yaml

from .conftest import run_cli
from .study_fixture import make_study

ROOT = Path(__file__).resolve().parents[1]
CONSENT = json.loads((ROOT / "tests" / "consent_values.json").read_text())


def affectlab(*args, env=None):
    """The command as a user runs it, in this process (``run_cli``: exit status, output)."""
    return run_cli(*args, env=env)


def one_line(proc, *expected) -> str:
    """The command failed with one line on stderr (no traceback) holding every ``expected``."""
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    for text in expected:
        assert text in lines[0], (text, lines[0])
    return lines[0]


# -- OSError: OSError ---------------------------------------------------------------------------
def test_a_damaged_stimulus_names_its_file_not_oserror_oserror(tmp_path):
    """A session on a build whose MP4 cannot be decoded refused with "OSError: OSError":
    imageio-ffmpeg raises a bare OSError (no errno, no file), and only its class name was
    shown."""
    if not os.environ.get("DISPLAY"):
        pytest.skip("no X display: install Xvfb (pytest-xvfb starts it) to run PsychoPy sessions")
    study = make_study(tmp_path / "study")
    damaged = tmp_path / "study" / "stim" / "happy.mp4"
    damaged.write_bytes(damaged.read_bytes()[:300])        # cut, as by a full disk during rendering
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"consent": "agree", "fields": {"gender": "female", "age": "30"}, "delay_s": 0.02}))
    proc = affectlab("session", "run", study, "--data", tmp_path / "data", "--participant", "new", "--autopilot",
                     plan, env={"AFFECTLAB_KEY_FILE": str(tmp_path / "identity.key")})
    # the study's videos are decoded before anyone is claimed: the stimulus and its file are named
    line = one_line(proc, "MediaError", "stimulus happy", "stim/happy.mp4", "cannot be decoded")
    assert "OSError: OSError" not in line


# -- a decode error without the file ------------------------------------------------------------
def test_a_file_that_is_not_utf8_is_named(tmp_path):
    """``a file is not UTF-8 text (byte 9298)`` said neither which file nor where it is."""
    data = tmp_path / "data"
    data.mkdir()
    (data / "participants.tsv").write_bytes(b"participant_id\tage\n" + b"x" * 9279 + b"\xff\xfe\n")
    # the reader names the file it read (a DataFileError), never the CLI guessing it
    one_line(affectlab("participant", "list", "--data", data), "DataFileError",
             repr(str(data / "participants.tsv")), "is not UTF-8 text (byte 9298")


def test_a_decode_error_is_never_blamed_on_stderr_or_another_file(tmp_path):
    """The command line guessed the file from the traceback's frames, and the first file
    object there won: a decode error was printed as ``'<stderr>' (nothing of it exists ...)``.
    A decode error that carries no file now says so; it names no file it did not read."""
    import io

    from motion_core.errors import system_error_text

    other = tmp_path / "other.txt"
    other.write_text("an unrelated file, open in the frame that failed\n")

    def decode_while_others_are_open(path):
        stream = sys.stderr
        with open(path) as fh:
            buffer = io.StringIO(fh.read())
            return (b"ok\n" + b"\xff").decode("utf-8"), stream, buffer

    with pytest.raises(UnicodeDecodeError) as caught:
        decode_while_others_are_open(other)
    text = system_error_text(caught.value)
    assert text.startswith("(the file is not known): is not UTF-8 text (byte 3"), text
    assert "<stderr>" not in text and str(other) not in text and "other.txt" not in text


@pytest.mark.parametrize("where", ["sub-P001/ses-1/beh/sub-P001_ses-1_task-add_beh.tsv", "withdrawn.tsv"])
def test_a_data_file_that_is_not_utf8_is_named_by_its_reader(tmp_path, where):
    """Each reader of a file the user gives names it when it is not UTF-8 text: a session
    file read by an analysis, and the withdrawal list read by ``participant list``."""
    data = tmp_path / "data"
    (data / where).parent.mkdir(parents=True, exist_ok=True)
    (data / "participants.tsv").write_text("participant_id\tage\tgender\nsub-P001\t30\tfemale\n")
    (data / where).write_bytes(b"participant_id\tx\n" + b"\xe9t\xe9\n")
    if where == "withdrawn.tsv":
        proc = affectlab("participant", "list", "--data", data)
    else:
        from analysis.sessions import load_sessions
        from motion_core.errors import DataFileError

        with pytest.raises(DataFileError) as caught:
            load_sessions(data)
        assert caught.value.filename == str(data / where)
        return
    one_line(proc, "DataFileError", repr(str(data / where)), "is not UTF-8 text (byte 17")


# -- a mistyped path cut exactly where the typo is ---------------------------------------------
def test_a_mistyped_path_is_printed_whole_with_how_far_it_exists(tmp_path):
    """``.../bandai/dataset1/dataset-1_wa...(74 chars)``: the path was cut to 60 characters,
    hiding the file name, and nothing said that the folder, not the file, was mistyped."""
    real = tmp_path / "shared" / "data" / "bandai" / "dataset-1"
    real.mkdir(parents=True)
    (real / "dataset-1_walk_normal_001.bvh").write_text("HIERARCHY\n")
    typo = tmp_path / "shared" / "data" / "bandai" / "dataset1" / "dataset-1_walk_normal_001.bvh"
    assert len(str(typo)) > 74
    spec = {"study": "add", "seed": 1, "cycles_per_class": 4, "neutral": "neutral",
            "classes": {"neutral": {"clips": [str(typo)]},
                        "happy": {"walker": {"style": "happy", "actors": 1, "trials": 1, "cycles": 3}}},
            "display": {"width": 160, "height": 120}, "consent_values": CONSENT}
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(spec))
    expected = (repr(str(typo)), f"{real.parent} exists but holds no 'dataset1'", "did you mean 'dataset-1'?")
    line = one_line(affectlab("additivity", "build", tmp_path / "study.yaml", "-o", tmp_path / "out"),
                    "ConfigError", "classes.neutral.clips[0]: no such file", *expected)
    assert "chars)" not in line and line.count(str(typo)) == 1      # whole, and not again as "got ..."
    # the same words for a motion file named on the command line (it said only the file's name)
    one_line(affectlab("info", typo), "MotionFormatError", *expected)


# -- analyze of another study type's data -------------------------------------------------------
WALKER = {"style": "neutral", "actors": 1, "trials": 1, "cycles": 3}
SPECS = {
    "additivity": {"study": "add", "seed": 1, "cycles_per_class": 4, "neutral": "neutral",
                   "classes": {c: {"walker": {**WALKER, "style": c, "trials": 2}} for c in ("neutral", "happy", "sad")},
                   "display": {"width": 160, "height": 120, "dot_radius": 2, "line_width": 1}},
    "style": {"study": "stylesynth", "design": "synthesis", "seed": 2, "cycles_per_class": 4,
              "neutral": {"walker": {**WALKER, "actors": 2, "cycles": 4}}, "themes": ["happy", "sad"], "k": [1, 4],
              "w": [0.7, 1.3], "inversion_w": -0.7, "display": {"width": 160, "height": 120}},
    "recognition": {"study": "translated", "seed": 4, "cycles_per_class": 6, "targets": 1, "originals": 1,
                    "neutral": {"walker": {**WALKER, "actors": 2, "trials": 2, "cycles": 4, "fps": 30}},
                    "styles": {s: {"walker": {**WALKER, "style": s, "actors": 2, "cycles": 4, "fps": 30}}
                               for s in ("happy", "sad", "tired")},
                    "display": {"width": 160, "height": 120}},
}


@pytest.fixture(scope="module")
def data_of(tmp_path_factory):
    """Simulated data of each study type, each written outside its study folder (so only
    the sessions themselves can say whose they are). Built in this process: the builds are
    not what is tested, and a process each would double the time."""
    from studies.cli import main

    base = tmp_path_factory.mktemp("types")
    out = {}
    for kind, spec in SPECS.items():
        (base / f"{kind}.yaml").write_text(yaml.safe_dump({**spec, "consent_values": CONSENT}))
    sources = {**{k: base / f"{k}.yaml" for k in SPECS},
               "questionnaire": ROOT / "studies" / "questionnaire" / "examples" / "perceptual_validity.yaml"}
    for kind, source in sources.items():
        assert main([kind, "build", str(source), "-o", str(base / f"{kind}_study"), "--quiet"]) == 0
        assert main([kind, "simulate", str(base / f"{kind}_study"), "--participants", "2", "-o",
                     str(base / f"{kind}_data")]) == 0
        out[kind] = base / f"{kind}_data"
    return out


@pytest.mark.parametrize("command, data", [("additivity", "questionnaire"), ("style", "additivity"),
                                           ("recognition", "style"), ("questionnaire", "recognition")])
def test_analyze_of_another_types_data_names_the_type_and_its_command(data_of, command, data, tmp_path):
    """``additivity analyze`` on a questionnaire data folder said "0 with ratings"."""
    folder = data_of[data]
    one_line(affectlab(command, "analyze", folder, "-o", tmp_path / "report"), "ParameterError",
             f"{folder} holds {data} sessions", f"use 'affectlab {data} analyze'",
             f"(not 'affectlab {command} analyze')")
    assert not (tmp_path / "report").exists()
    if command == "additivity":   # export too
        one_line(affectlab(command, "export", folder, "-o", tmp_path / "x.csv"), f"use 'affectlab {data} export'")
    # the sessions say whose they are, so their own command is not refused
    from studies.simulation import data_type

    assert data_type(folder) == data
