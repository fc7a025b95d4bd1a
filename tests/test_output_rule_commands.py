"""The output-folder rule for the commands that write a stimulus set or a saved model:
a folder of the user's files, or one holding a link out of it, is refused in one line
and left as it was."""
from pathlib import Path

from .conftest import run_cli

ROOT = Path(__file__).resolve().parents[1]
WALKER_SET = ROOT / "stimuli" / "examples" / "walker_set.yaml"
SYNTHETIC_SMALL = ROOT / "studies" / "recognition" / "examples" / "synthetic_small.yaml"


def affectlab(*args):
    """The command in this process (``run_cli``): its exit status and output."""
    return run_cli(*args)


def refused(proc, *expected):
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    for text in expected:
        assert text in lines[0], (text, lines[0])


def users_folder(tmp_path):
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "notes.txt").write_text("the user's own file\n")
    return folder


def test_stimuli_render_refuses_a_folder_of_the_users_files(tmp_path):
    folder = users_folder(tmp_path)
    refused(affectlab("stimuli", "render", WALKER_SET, "-o", folder, "--quiet"), str(folder), "not empty")
    assert sorted(p.name for p in folder.iterdir()) == ["notes.txt"]
    # --overwrite replaces an earlier set, never a folder of other things
    refused(affectlab("stimuli", "render", WALKER_SET, "-o", folder, "--quiet", "--overwrite"), "not empty")
    assert (folder / "notes.txt").read_text() == "the user's own file\n"


def test_stimuli_render_never_writes_through_a_link_out_of_its_folder(tmp_path):
    outside = tmp_path / "outside.mp4"
    outside.write_bytes(b"the user's video")
    folder = tmp_path / "set"
    folder.mkdir()
    (folder / "manifest.json").write_text("{}")
    (folder / "happy.mp4").symlink_to(outside)
    refused(affectlab("stimuli", "render", WALKER_SET, "-o", folder, "--quiet", "--overwrite"),
            "symbolic link", str(outside))
    assert outside.read_bytes() == b"the user's video"


def test_recognition_train_refuses_the_users_folder_before_training(tmp_path):
    folder = users_folder(tmp_path)
    proc = affectlab("recognition", "train", SYNTHETIC_SMALL, "-o", folder)
    refused(proc, str(folder), "not empty")
    assert sorted(p.name for p in folder.iterdir()) == ["notes.txt"]
    (folder / "notes.txt").unlink()
    (folder / "model.json").write_text("{}")
    refused(affectlab("recognition", "train", SYNTHETIC_SMALL, "-o", folder), "already holds a model")
    assert (folder / "model.json").read_text() == "{}"
