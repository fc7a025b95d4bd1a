"""C3D markers through ezc3d: a file written here is read back as a positions-only clip."""
import numpy as np
import pytest

from motion_core import MotionFormatError, read_c3d

ezc3d = pytest.importorskip("ezc3d")


def write_c3d(path, points, labels, rate=100.0):
    c3d = ezc3d.c3d()
    c3d["parameters"]["POINT"]["RATE"]["value"] = [rate]
    c3d["parameters"]["POINT"]["LABELS"]["value"] = tuple(labels)
    data = np.ones((4, points.shape[1], points.shape[0]))
    data[:3] = np.transpose(points, (2, 1, 0))
    c3d["data"]["points"] = data
    c3d.write(str(path))
    return path


def test_markers_round_trip_as_positions(tmp_path):
    rng = np.random.default_rng(1)
    points = rng.normal(size=(40, 3, 3)) * 100  # (frames, markers, xyz), mm
    clip = read_c3d(write_c3d(tmp_path / "walk.c3d", points, ["LASI", "RASI", "LKNE"]))
    assert clip.skeleton.names == ("LASI", "RASI", "LKNE")
    assert clip.fps == 100.0 and clip.metadata["up_axis"] == "z" and clip.metadata["positions_only"]
    np.testing.assert_allclose(clip.positions(), points, atol=1e-3)  # C3D stores float32


def test_gaps_are_interpolated_and_counted(tmp_path):
    t = np.arange(30, dtype=float)
    points = np.stack([np.stack([t, 2 * t, 3 * t], axis=1)] * 2, axis=1)  # linear in time
    points[10:13, 1] = np.nan
    clip = read_c3d(write_c3d(tmp_path / "gap.c3d", points, ["A", "B"]))
    assert clip.metadata["gaps"] == {"B": 3}
    np.testing.assert_allclose(clip.positions()[11, 1], [11, 22, 33], atol=1e-3)


def test_a_marker_never_seen_is_an_error(tmp_path):
    points = np.zeros((5, 2, 3))
    points[:, 1] = np.nan
    with pytest.raises(MotionFormatError, match=r"^dead.c3d: marker 'B' has no valid sample$"):
        read_c3d(write_c3d(tmp_path / "dead.c3d", points, ["A", "B"]))


def test_not_a_c3d_file(tmp_path):
    bad = tmp_path / "bad.c3d"
    bad.write_bytes(b"this is not c3d")
    with pytest.raises(MotionFormatError, match=r"^bad.c3d: not a readable C3D file"):
        read_c3d(bad)
