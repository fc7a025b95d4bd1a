"""Running a built study's real PsychoPy session under the autopilot, as the study-type
tests do: ``affectlab TYPE run`` called in the test's process (``tests.conftest.run_cli``:
a fresh interpreter would spend seconds importing PsychoPy for each session), answering as
a plan says."""
from __future__ import annotations

import json
import os

import pytest

from .conftest import run_cli


def need_display() -> None:
    """Skip the test when there is no X display for the session window."""
    if not os.environ.get("DISPLAY"):
        pytest.skip("no X display: install Xvfb (pytest-xvfb starts it) to run PsychoPy sessions")


def run_with_autopilot(kind: str, study, data, plan: dict, pid: str, tmp_path) -> None:
    """Run participant ``pid``'s session of the built ``study`` folder with ``affectlab
    KIND run``, the autopilot answering as ``plan``, into ``data``; the run must succeed."""
    plan_file = tmp_path / f"plan_{pid}.json"
    plan_file.write_text(json.dumps(plan))
    proc = run_cli(kind, "run", study, "--participant", pid, "--data", data, "--autopilot", plan_file,
                   env={"AFFECTLAB_KEY_FILE": tmp_path / "key"})
    assert proc.returncode == 0, proc.stderr
