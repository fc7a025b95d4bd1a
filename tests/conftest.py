"""Shared test fixtures.

Real data lives in ``../shared/data`` beside the checkout (or where
``AFFECTLAB_SHARED_DATA`` points). Tests that need it skip with the reason when it is
absent; CI always has it. Real files are read once per session and each test gets a copy.
"""
from __future__ import annotations

import contextlib
import io
import os
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

# psychtoolbox's PsychHID (the sessions' 'ptb' keyboard) keeps a thread on the X display that exits the
# process with status 1 when pytest-xvfb stops Xvfb, whatever the tests' outcome: sessions under test read
# keys from the window's events; tests/test_flip_timing.py runs the ptb keyboard in a child process
os.environ.setdefault("AFFECTLAB_KEYBOARD", "event")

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



# Python's own warning filters when PYTHONWARNINGS is unset (what a real process applies).
_PROCESS_WARNING_FILTERS = (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning)


def _print_warning(message, category, filename, lineno, file=None, line=None):
    sys.stderr.write(warnings.formatwarning(message, category, filename, lineno, line))


def run_cli(*args, env=None, stdin="") -> subprocess.CompletedProcess:
    """``affectlab ARGS`` called in this process (``studies.cli.main``), reported as
    ``subprocess.run`` would: the exit status (argparse's ``SystemExit`` included), standard
    output and standard error, with warnings printed to it as a fresh interpreter prints
    them. ``env`` is set for the call only; ``stdin`` is what is typed.

    A cold ``python -m studies`` costs one to two seconds of imports; the tests that need a
    real process (the console script, signals, a killed session, a server, a variable
    missing from the environment) keep theirs."""
    argv = [str(a) for a in args]
    saved_env = {name: os.environ.get(name) for name in (env or {})}
    out, err = io.StringIO(), io.StringIO()
    os.environ.update({name: str(value) for name, value in (env or {}).items()})
    saved_stdin, sys.stdin = sys.stdin, io.StringIO(stdin)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), warnings.catch_warnings():
            warnings.resetwarnings()
            for category in _PROCESS_WARNING_FILTERS:
                warnings.filterwarnings("ignore", category=category)
            if os.environ.get("PYTHONWARNINGS") == "ignore":
                warnings.simplefilter("ignore")
            warnings.showwarning = _print_warning
            from studies.cli import main

            try:
                code = main(argv)
            except SystemExit as exc:   # argparse: --help, --version, a usage error
                if isinstance(exc.code, str):
                    print(exc.code, file=sys.stderr)
                code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    finally:
        sys.stdin = saved_stdin
        for name, value in saved_env.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value
    return subprocess.CompletedProcess(argv, code, out.getvalue(), err.getvalue())


@pytest.fixture
def cli():
    """:func:`run_cli` as a fixture."""
    return run_cli


# -- scheduling on the xdist workers (pyproject: -n 2 --dist loadgroup --no-loadscope-reorder)
def _module_fixture_users(item) -> bool:
    """Whether ``item`` uses a module-scoped fixture (a build or a render shared by its module)."""
    info = getattr(item, "_fixtureinfo", None)
    if info is None:
        return False
    return any(defs and defs[-1].scope == "module" for defs in info.name2fixturedefs.values())


def pytest_collection_modifyitems(config, items):
    """Keep the tests of a module that share a module fixture on one worker (an
    ``xdist_group`` per module: the fixture is built once, not once per worker; the module's
    other tests go to either), and send the units holding a ``slow`` test first, so that no
    long test starts last while the other worker idles. Tests keep their order within each
    module."""
    unit_of, slow_count, grouped = {}, {}, set()
    for item in items:
        unit_of[item] = item.nodeid
        if _module_fixture_users(item):
            unit_of[item] = item.nodeid.split("::")[0]
            item.add_marker(pytest.mark.xdist_group(unit_of[item]))
            grouped.add(unit_of[item])
    for item in items:
        if item.get_closest_marker("slow"):
            slow_count[unit_of[item]] = slow_count.get(unit_of[item], 0) + 1
    # slow units first (those with the most slow tests before), then the grouped modules, then the rest
    rank = {item: (-slow_count[unit_of[item]] if unit_of[item] in slow_count else 1 if unit_of[item] in grouped
                   else 2) for item in items}
    items.sort(key=rank.__getitem__)   # stable: the order within each module is kept


@pytest.fixture(scope="module")
def browser():
    """Debian's Chromium, headless, driven by Playwright (tests.browser_helpers.launch_chromium),
    one per test module that asks for it."""
    from playwright.sync_api import sync_playwright

    from tests.browser_helpers import launch_chromium

    with sync_playwright() as p:
        b = launch_chromium(p)
        yield b
        b.close()
