"""A small real study (three synthetic point-light videos, a choice and a rating block)
for the session tests."""
import json
import tempfile
from pathlib import Path

import yaml

from motion_core import extract_cycle, generate_walk, segment_cycles
from stimuli.display import DisplayStyle, build_stimulus
from stimuli.output import write_mp4

STYLES = ("neutral", "happy", "sad")
CONSENT_VALUES = json.loads((Path(__file__).with_name("consent_values.json")).read_text())


def study_spec():
    return {"study": "rating", "version": "1", "seed": 5, "consent_form": "example",
            "consent_values": CONSENT_VALUES, "classes": list(STYLES),
            "display": {"size": [640, 480], "stimulus_size": [160, 120]},
            "blocks": [
                {"name": "validation", "type": "choice", "question": "Which style?", "choices": list(STYLES),
                 "stimuli": [{"id": s, "file": f"stim/{s}.mp4", "class": s} for s in STYLES]},
                {"name": "ratings", "type": "rating", "question": "How {class} is it?",
                 "scale": {"min": 1, "max": 7, "low": "not", "high": "very"}, "order": "shuffle_within_class",
                 "stimuli": [{"id": f"{s}_r", "file": f"stim/{s}.mp4", "class": s} for s in STYLES]}]}


_RENDERED: dict[str, bytes] = {}   # style -> its MP4, rendered once per test process


def stimulus_video(style: str) -> bytes:
    """The MP4 of one synthetic cycle of ``style`` (rendered on first use, then reused: the
    same walker, the same bytes)."""
    if style not in _RENDERED:
        walk = generate_walk(style, cycles=2, fps=30)
        cycle = extract_cycle(walk, segment_cycles(walk, accepted_only=True)[0])
        stim = build_stimulus(cycle, style=DisplayStyle(width=160, height=120, dot_radius=2, line_width=1))
        with tempfile.TemporaryDirectory() as tmp:
            _RENDERED[style] = write_mp4(stim.frames, Path(tmp) / f"{style}.mp4", 30).read_bytes()
    return _RENDERED[style]


def make_study(folder: Path) -> Path:
    (folder / "stim").mkdir(parents=True, exist_ok=True)
    for style in STYLES:
        (folder / "stim" / f"{style}.mp4").write_bytes(stimulus_video(style))
    path = folder / "study.yaml"
    path.write_text(yaml.safe_dump(study_spec()))
    return path
