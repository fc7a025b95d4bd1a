"""Shared test fixtures.

Real data lives in ``../shared/data`` beside the checkout (or where
``AFFECTLAB_SHARED_DATA`` points). Tests that need it skip with the reason when it is
absent; CI always has it. Real files are read once per session and each test gets a copy.
"""
from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARED_DATA = Path(os.environ.get("AFFECTLAB_SHARED_DATA", ROOT.parent / "shared" / "data"))
BANDAI = SHARED_DATA / "bandai"
TEST_DATA = Path(__file__).resolve().parent / "data"


def bandai_files():
    return sorted(BANDAI.glob("dataset-*/*.bvh")) if BANDAI.is_dir() else []


requires_bandai = pytest.mark.skipif(
    not bandai_files(), reason=f"shared Bandai data not found at {BANDAI} (set AFFECTLAB_SHARED_DATA)")


_CACHE = {}


@pytest.fixture
def load_bandai():
    """Function returning a fresh copy of a Bandai clip; each file is parsed once per session."""
    from motion_core import read_bvh

    def load(path):
        path = Path(path)
        if path not in _CACHE:
            _CACHE[path] = read_bvh(path)
        return _CACHE[path].copy()

    return load


@pytest.fixture
def bandai_normal(load_bandai):
    if not bandai_files():
        pytest.skip(f"shared Bandai data not found at {BANDAI}")
    return load_bandai(BANDAI / "dataset-1" / "dataset-1_walk_normal_001.bvh")


@pytest.fixture(scope="session")
def neutral_bvh(tmp_path_factory):
    """One gait cycle of the SYNTHETIC walker's neutral walk as BVH (the editor's input)."""
    from motion_core import extract_cycle, generate_walk, remove_global_displacement, segment_cycles, write_bvh

    walk = remove_global_displacement(generate_walk("neutral", cycles=3))
    cycle = extract_cycle(walk, segment_cycles(walk, accepted_only=True)[1])
    return write_bvh(cycle, tmp_path_factory.mktemp("neutral") / "neutral_cycle.bvh")


@pytest.fixture
def cli(capsys, monkeypatch):
    """``cli(*args, env={...}, stdin="")``: ``affectlab ARGS`` called in this process
    (``studies.cli.main``), returning a ``subprocess.CompletedProcess`` with the exit status
    (argparse's ``SystemExit`` included), standard output and standard error. ``env``
    entries are set for the rest of the test. A cold ``python -m studies`` costs one to two
    seconds of imports; tests that need a real process (the console script, signals, a
    killed session, a server, a missing variable) keep theirs."""
    import io
    import subprocess
    import sys

    from studies.cli import main

    def run(*args, env=None, stdin=""):
        for name, value in (env or {}).items():
            monkeypatch.setenv(name, str(value))
        monkeypatch.setattr(sys, "stdin", io.StringIO(stdin))
        capsys.readouterr()
        try:
            code = main([str(a) for a in args])
        except SystemExit as exc:   # argparse: --help, --version, a usage error
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        out, err = capsys.readouterr()
        return subprocess.CompletedProcess(args, code, out, err)
    return run
