"""Screenshots of every session screen type, for the README and docs (docs/images/).

Run under a display (Xvfb is enough)::

    xvfb-run -s "-screen 0 1920x1200x24" .venv/bin/python scripts/session_screenshots.py [--size 1280x1024]

Each screen is built with the runner's own page functions (the ones the layout tests
check), drawn once with a real stimulus frame, and saved as
``docs/images/session_<screen>_<width>x<height>.png``.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def pages(win, study, stimulus_size, consent):
    from consent.registry import GENDERS
    from studies.session import screens
    from studies.session.trial import trial_page
    from studies.texts import part_heading

    texts = study.texts
    yield "consent", screens.consent_page(win, screens.consent_pages(win, consent)[0], 1, 3)
    yield "consent_last", screens.consent_page(win, screens.consent_pages(win, consent)[-1], 3, 3)
    yield "field_choice", screens.choice_field_page(win, texts.fields.gender, GENDERS, 0)
    yield "field_text", screens.text_field_page(win, texts.fields.age, "34")
    yield "instructions", screens.message_page(win, "instructions", part_heading(study, 1),
                                               study.blocks[1].instruction_text())
    for block, name in zip(study.blocks, ("choice", "rating", "bipolar")):
        page = trial_page(win, block, block.question.replace("{class}", "happy"), stimulus_size, "Trial 20 of 52")
        yield name, page
    yield "break", screens.message_page(win, "break", texts.break_title, texts.break_text)
    yield "debriefing", screens.message_page(win, "debriefing", texts.debriefing_title, study.debriefing_text())
    yield "end", screens.message_page(win, "end", texts.end_title, texts.end_text)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="1280x1024", help="window size WxH (default 1280x1024)")
    parser.add_argument("-o", "--output", default=str(ROOT / "docs" / "images"))
    args = parser.parse_args(argv)
    width, height = (int(v) for v in args.size.lower().split("x"))
    from PIL import Image
    from psychopy import visual

    from studies.config import load_study
    from studies.session.media import load_frames, video_facts
    from studies.session.runner import consent_text
    from tests.study_fixture import make_study
    from tests.test_session_flow import flow_spec, write_spec

    folder = Path(tempfile.mkdtemp())
    make_study(folder)
    stimulus_size = (320, 240) if height < 700 else (640, 480)
    study = load_study(write_spec(folder, flow_spec((width, height), stimulus_size)))
    facts = {str(s.file): video_facts(s.file) for b in study.blocks for s in b.stimuli}
    _, consent = consent_text(study, study.trials("P001", 1), facts)
    frames, _ = load_frames(study.blocks[0].stimuli[1].file, stimulus_size)
    win = visual.Window((width, height), units="pix", allowGUI=False, winType="pyglet")
    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    try:
        for name, page in pages(win, study, stimulus_size, consent):
            page.check()
            if "stimulus" in page.boxes():
                page.get("stimulus").image = frames[len(frames) // 3]
            answer = {"choice": "happy", "rating": 5, "bipolar": 3}.get(name)
            if "answer" in page.boxes():
                page.get("answer").text = f"Your answer: {answer} (Return to confirm)"
            if "slider" in page.boxes():
                page.get("slider").rating = answer
            page.draw()
            win.getMovieFrame(buffer="back")
            path = out / f"session_{name}_{width}x{height}.png"
            image = win.movieFrames.pop()
            Image.Image.save(image, path)
            win.clearBuffer()
            print(f"wrote {path}")
    finally:
        win.close()
    sheet = montage([out / f"session_{n}_{width}x{height}.png" for n in MONTAGE], out / "session_screens.png")
    print(f"wrote {sheet}")
    return 0


MONTAGE = ("consent", "field_choice", "instructions", "choice", "rating", "bipolar", "break", "debriefing")


def montage(paths, out, *, columns: int = 4, width: int = 400) -> Path:
    """The README's overview: the screens side by side, in session order."""
    from PIL import Image

    images = [Image.open(p).convert("RGB") for p in paths]
    height = int(width * images[0].height / images[0].width)
    rows = -(-len(images) // columns)
    sheet = Image.new("RGB", (columns * (width + 10) - 10, rows * (height + 10) - 10), (255, 255, 255))
    for k, im in enumerate(images):
        sheet.paste(im.resize((width, height)), ((k % columns) * (width + 10), (k // columns) * (height + 10)))
    sheet.save(out, optimize=True)
    return Path(out)


if __name__ == "__main__":
    sys.exit(main())
