"""The build says what it used (issue 20): fewer gait cycles than the definition asks for
is a warning in build_report.md and on the terminal, for every builder that takes
cycles (additivity, style synthesis and translation, recognition), through the CLI."""
import json
import re

import pytest
import yaml

from studies.cli import main

from .conftest import ROOT

CONSENT = json.loads((ROOT / "tests" / "consent_values.json").read_text())
DISPLAY = {"width": 96, "height": 72, "dot_radius": 1, "line_width": 1}


def walker(style, actors=1, trials=1, cycles=4):
    return {"walker": {"style": style, "actors": actors, "trials": trials, "cycles": cycles, "fps": 30}}


SPECS = {
    "additivity": {"study": "add", "seed": 1, "cycles_per_class": 6, "neutral": "neutral", "combinations": ["H"],
                   "classes": {"neutral": walker("neutral", trials=2), "happy": walker("happy"),
                               "sad": walker("sad")}},
    "style synthesis": {"study": "synth", "design": "synthesis", "seed": 2, "cycles_per_class": 40,
                        "neutral": walker("neutral", actors=2), "themes": ["happy"], "k": [1], "w": [1.0]},
    "style translation": {"study": "trans", "design": "translation", "seed": 1, "neutral": walker("neutral", 2),
                          "cycles_per_class": 2, "styles": {"sad": walker("sad")}, "per_style": 9, "targets": 1,
                          "neutral_pool": 2},
    "recognition": {"study": "rec", "seed": 4, "neutral": walker("neutral", actors=2, trials=2),
                    "cycles_per_class": 30, "styles": {"sad": walker("sad", 2)}, "targets": 1, "originals": 9},
}
COMMANDS = {"additivity": ["additivity", "build"], "style synthesis": ["style", "build"],
            "style translation": ["style", "build"], "recognition": ["recognition", "build"]}
# what each must say it used: (class, the key that asked, how many it asked for)
EXPECTED = {"additivity": [("happy", "cycles_per_class", 6), ("sad", "cycles_per_class", 6)],
            "style synthesis": [("neutral", "cycles_per_class", 40)],
            "style translation": [("sad", "per_style", 9)],
            "recognition": [("neutral", "cycles_per_class", 30), ("sad", "cycles_per_class", 30),
                            ("sad", "originals", 9)]}
# classes that got all they asked for, and so are not named
ENOUGH = {"additivity": ["neutral"], "style translation": ["neutral"]}


@pytest.mark.parametrize("builder", list(SPECS))
def test_fewer_cycles_than_asked_is_a_warning_in_the_report_and_on_the_terminal(builder, tmp_path, capsys):
    spec = {**SPECS[builder], "display": DISPLAY, "consent_values": CONSENT}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(spec))
    assert main([*COMMANDS[builder], str(tmp_path / "s.yaml"), "-o", str(tmp_path / "built")]) == 0
    err = capsys.readouterr().err
    report = (tmp_path / "built" / "build_report.md").read_text()
    for cls, key, asked in EXPECTED[builder]:
        said = re.compile(rf"class '{cls}': (\d+) of the {asked} gait cycles asked for \({re.escape(key)}\) found "
                          rf"in its \d+ walk\(s\); the build uses \1")
        line = next((ln for ln in err.splitlines() if said.search(ln)), None)
        assert line is not None and line.startswith("warning: "), err
        assert int(said.search(line).group(1)) < asked
        assert re.search(rf"\| 1 \| BuildWarning: {said.pattern}", report), report
    for cls in ENOUGH.get(builder, []):
        assert f"class '{cls}': " not in err and f"class '{cls}': " not in report


def test_quiet_keeps_the_warning_in_the_report_only(tmp_path, capsys):
    spec = {**SPECS["style synthesis"], "display": DISPLAY, "consent_values": CONSENT}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(spec))
    assert main(["style", "build", str(tmp_path / "s.yaml"), "-o", str(tmp_path / "built"), "--quiet"]) == 0
    assert capsys.readouterr().err == ""
    assert "BuildWarning: class 'neutral': " in (tmp_path / "built" / "build_report.md").read_text()
