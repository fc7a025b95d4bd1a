"""Every malformed-BVH case gives a MotionFormatError naming the file, line and reason."""
import numpy as np
import pytest

from motion_core import MotionFormatError, read_bvh

GOOD = """HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 5 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 90 0 0 0 0 1 2 3
0 91 0 0 0 0 2 3 4
"""


def write(tmp_path, text, name="walk.bvh"):
    path = tmp_path / name
    path.write_text(text)
    return path


def error_of(tmp_path, text):
    with pytest.raises(MotionFormatError) as info:
        read_bvh(write(tmp_path, text))
    return str(info.value)


def test_good_file_reads(tmp_path):
    clip = read_bvh(write(tmp_path, GOOD))
    assert clip.n_frames == 2 and clip.n_dofs == 9


def test_wrong_number_of_values_names_line_and_counts(tmp_path):
    text = GOOD.replace("0 91 0 0 0 0 2 3 4", "0 91 0 0 0 0 2 3")
    assert error_of(tmp_path, text) == "walk.bvh line 20: expected 9 channel values, got 8"


def test_non_numeric_value(tmp_path):
    text = GOOD.replace("0 91 0 0 0 0 2 3 4", "0 91 0 abc 0 0 2 3 4")
    assert error_of(tmp_path, text) == "walk.bvh line 20: value 4 (Hips.Zrotation) is not a number: 'abc'"


@pytest.mark.parametrize("bad", ["nan", "inf", "-Infinity", "NaN"])
def test_nan_or_inf(tmp_path, bad):
    text = GOOD.replace("0 90 0 0 0 0 1 2 3", f"0 90 0 0 0 0 1 {bad} 3")
    msg = error_of(tmp_path, text)
    assert msg.startswith("walk.bvh line 19: value 8 (Spine.Xrotation) is ")
    assert msg.endswith("; values must be finite")


#: a one-place change to the good file -> the one line the reader says about it
ONE_CHANGE = [
    pytest.param("0 91 0 0 0 0 2 3 4\n", "",
                 "walk.bvh line 19: truncated: the header says 2 frames, the file has 1", id="truncated_frames"),
    pytest.param("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrot Yrotation",
                 "walk.bvh line 9: unknown channel 'Xrot' for joint 'Spine'; allowed: "
                 "Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation", id="unknown_channel"),
    pytest.param("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 4 Zrotation Xrotation Yrotation",
                 "walk.bvh line 9: CHANNELS says 4 channels for joint 'Spine', lists 3",
                 id="channel_count_disagrees_with_list"),
    pytest.param("JOINT Spine", "JOINT Hips",
                 "walk.bvh line 6: duplicate joint name 'Hips' (first defined at line 2)", id="duplicate_joint_name"),
    pytest.param("Frames: 2", "Frames: 0", "walk.bvh line 17: Frames: 0: a clip needs at least one frame",
                 id="zero_frames"),
    pytest.param("Frame Time: 0.0333333\n", "", "walk.bvh line 18: expected 'Frame Time:', got '0 90 0 0 0 0 1 2 3'",
                 id="missing_frame_time"),
    pytest.param("Frame Time: 0.0333333", "Frame Time:", "walk.bvh line 18: Frame Time: is missing its value",
                 id="frame_time_without_value"),
]


@pytest.mark.parametrize("old, new, message", ONE_CHANGE)
def test_one_change_gives_one_line_naming_it(tmp_path, old, new, message):
    assert old in GOOD
    assert error_of(tmp_path, GOOD.replace(old, new)) == message


def test_truncated_inside_hierarchy(tmp_path):
    text = GOOD[: GOOD.index("    End Site")]
    msg = error_of(tmp_path, text)
    assert msg.startswith("walk.bvh line 9: unexpected end of file while reading the hierarchy")
    assert "truncated file or unbalanced braces" in msg


def test_more_frame_lines_than_the_header(tmp_path):
    text = GOOD + "0 92 0 0 0 0 2 3 4\n"
    assert error_of(tmp_path, text) == "walk.bvh line 21: the header says 2 frames, but more frame lines follow"


@pytest.mark.parametrize("value", ["0", "-0.01"])
def test_non_positive_frame_time(tmp_path, value):
    text = GOOD.replace("Frame Time: 0.0333333", f"Frame Time: {value}")
    assert error_of(tmp_path, text) == f"walk.bvh line 18: Frame Time: must be a positive number of seconds, got {value}"


def test_unbalanced_braces_missing_close(tmp_path):
    text = GOOD.replace("  }\n}\nMOTION", "  }\nMOTION")
    msg = error_of(tmp_path, text)
    assert msg.startswith("walk.bvh line 14: unexpected MOTION section while reading the hierarchy: "
                          "expected '}' closing joint 'Hips' (opened at line 2)")


def test_unbalanced_braces_extra_close(tmp_path):
    text = GOOD.replace("}\nMOTION", "}\n}\nMOTION")
    assert error_of(tmp_path, text) == "walk.bvh line 16: '}' without a matching '{'"


def test_no_motion_section(tmp_path):
    text = GOOD[: GOOD.index("MOTION")]
    assert error_of(tmp_path, text) == "walk.bvh line 16: no MOTION section: the file is truncated"


def test_offset_with_too_few_numbers(tmp_path):
    text = GOOD.replace("OFFSET 0 10 0", "OFFSET 0 10")
    assert error_of(tmp_path, text) == "walk.bvh line 8: OFFSET needs 3 numbers, got 2"


def test_empty_file(tmp_path):
    assert error_of(tmp_path, "") == "walk.bvh line 1: empty file: expected HIERARCHY"


def test_missing_file(tmp_path):
    with pytest.raises(MotionFormatError, match=r"^nothere.bvh: cannot read file"):
        read_bvh(tmp_path / "nothere.bvh")


def test_error_is_also_a_value_error_and_keeps_the_path(tmp_path):
    path = write(tmp_path, GOOD.replace("Frames: 2", "Frames: two"))
    with pytest.raises(ValueError) as info:
        read_bvh(path)
    assert info.value.path == path and info.value.line == 17
    assert "Frames: must be a whole number, got 'two'" in str(info.value)


def test_error_in_a_large_file_is_located(tmp_path):
    # the fast path fails; the slow scan must still find the exact line
    rows = ["0 90 0 0 0 0 1 2 3"] * 5000
    rows[3210] = "0 90 0 0 0 0 1 2"
    text = GOOD.replace("Frames: 2", "Frames: 5000").split("MOTION")[0]
    text += "MOTION\nFrames: 5000\nFrame Time: 0.01\n" + "\n".join(rows) + "\n"
    assert error_of(tmp_path, text) == "walk.bvh line 3229: expected 9 channel values, got 8"
    assert np.isfinite(read_bvh(write(tmp_path, text.replace("0 90 0 0 0 0 1 2\n", "0 90 0 0 0 0 1 2 3\n"),
                                      "ok.bvh")).values).all()
