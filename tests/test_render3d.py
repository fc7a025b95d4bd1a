"""The pyrender 3-D stick figure, in a subprocess: PYOPENGL_PLATFORM must be set before
OpenGL is first imported, which other tests (PsychoPy's windows) must not inherit."""
import ctypes.util
import subprocess
import sys
import textwrap

import pytest

from stimuli.render3d import RendererUnavailable, require_egl

SCRIPT = textwrap.dedent("""
    import numpy as np
    from motion_core import generate_walk, joint_map, marker_positions, remove_global_displacement
    from stimuli.render3d import StickFigureRenderer
    walk = remove_global_displacement(generate_walk(cycles=1))
    markers = marker_positions(walk.positions(), joint_map(walk.skeleton))
    frames = StickFigureRenderer(160, 120).render_clip(markers[:3])
    lit = (frames.max(axis=3) > 40).mean(axis=(1, 2))
    print(frames.shape, float(lit.min()), float(frames[:, 0, 0].max()))
""")


@pytest.mark.skipif(ctypes.util.find_library("EGL") is None, reason="Mesa EGL (libEGL) is not installed")
def test_pyrender_draws_a_non_empty_figure():
    proc = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, timeout=300,
                          env={**__import__("os").environ, "PYOPENGL_PLATFORM": "egl"})
    assert proc.returncode == 0, proc.stderr
    shape, lit, corner = proc.stdout.split(")")[0] + ")", *map(float, proc.stdout.split(")")[1].split())
    assert shape == "(3, 120, 160, 3)"
    assert 0.005 < lit < 0.5      # a figure, not an empty or a flooded image
    assert corner == 0.0          # background stays black


def test_wrong_platform_gives_a_clear_error(monkeypatch):
    monkeypatch.setenv("PYOPENGL_PLATFORM", "osmesa")
    with pytest.raises(RendererUnavailable, match=r"PYOPENGL_PLATFORM is 'osmesa'; the 3-D renderer needs 'egl'"):
        require_egl()


def test_missing_egl_library_is_named(monkeypatch):
    monkeypatch.delenv("PYOPENGL_PLATFORM", raising=False)
    monkeypatch.setattr(ctypes.util, "find_library", lambda name: None)
    with pytest.raises(RendererUnavailable, match=r"library libEGL, libGL not found \(Debian: apt-get install libegl1"):
        require_egl()
