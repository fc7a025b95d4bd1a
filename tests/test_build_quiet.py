"""Builds keep their warnings in build_report.md: one line on the terminal, none with --quiet."""
import subprocess
import sys
import warnings

from studies.building import build_quietly


def test_warnings_go_into_the_build_report_with_a_count(tmp_path, capsys):
    (tmp_path / "build_report.md").write_text("# Build report\n")

    def build():
        for _ in range(3):
            warnings.warn("CoTW: constant within a segment: DOF 86 (segments 0, 1)", UserWarning)
        warnings.warn("another | kind", RuntimeWarning)
        return {"stimuli": 1}

    assert build_quietly(build, tmp_path, quiet=False) == {"stimuli": 1}
    report = (tmp_path / "build_report.md").read_text()
    assert "## Warnings while building" in report and "| 3 | UserWarning: CoTW: constant" in report
    assert "| 1 | RuntimeWarning: another / kind |" in report
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"4 warnings (2 kinds) while building; see {tmp_path / 'build_report.md'}"]
    build_quietly(build, tmp_path, quiet=True)
    assert capsys.readouterr().err == ""


def test_a_quiet_build_prints_nothing(tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_text("study: quiet\nseed: 1\ncycles_per_class: 3\n"
                    "classes:\n  neutral: {walker: {style: neutral, actors: 1, trials: 2, cycles: 3}}\n"
                    "  happy: {walker: {style: happy, actors: 1, trials: 2, cycles: 3}}\n"
                    "combinations: [H, HT]\ndisplay: {width: 96, height: 72}\n"
                    "consent_values: {n_stimuli: 1}\n")
    proc = subprocess.run([sys.executable, "-m", "studies", "additivity", "build", str(spec), "-o",
                           str(tmp_path / "out"), "--quiet"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == "" and proc.stderr == ""
    assert (tmp_path / "out" / "manifest.json").exists()
