"""Speed of the expert editor in a real browser (Debian's Chromium via Playwright).

    .venv/bin/python benchmarks/editor_speed.py [--rounds 3] [--seconds 3] [--quick]

Per round, on the shared Bandai neutral average (or the SYNTHETIC walker's cycle when the
data are absent), with one joint selected and RBF 1 switched on:

* baseline: animation frames per second while nothing happens (the page only animates);
* drag: frames per second while the amplitude slider is dragged back and forth (each
  input event recomputes the RBF curves, both plots and the figure's offsets);
* latency: from the pointer event that moved the slider (its timeStamp, the time the
  browser received it) to the end of the next drawn frame (after three.js's render call
  in the requestAnimationFrame callback), for the oldest such event not yet drawn.

Prints medians over rounds and the ratio of drag to baseline fps. Targets (issue 16):
>= 50 frames/s while dragging, <= 50 ms from input to drawn frame. ``--quick``: one
round of 1 s, on the SYNTHETIC walker's cycle.

JSON line: benchmark, quick, ratio, baseline, source, rounds, seconds, idle_fps, drag_fps, latency_ms,
latency_p95_ms (ratio: the frames per second while dragging over those of the idle animation).
"""
from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from _timing import BANDAI, ROOT, add_quick, print_json

sys.path.insert(0, str(ROOT))

from tests.browser_helpers import CHROMIUM, EditorProcess, launch_chromium, open_editor  # noqa: E402


def neutral_file(folder: Path, quick: bool) -> tuple[Path, str]:
    from motion_core import extract_cycle, generate_walk, remove_global_displacement, segment_cycles, write_bvh

    bandai = BANDAI / "dataset-2"
    if not quick and sorted(bandai.glob("dataset-2_walk_normal_*.bvh")):
        from motion_core.alignment import average_cycles
        from studies.building import class_cycles, class_walks
        from studies.style.config import load_style_study

        study = load_style_study(ROOT / "studies" / "style" / "examples" / "bandai_synthesis.yaml")
        average = average_cycles(class_cycles(class_walks(study.neutral_source), study.cycles_per_class),
                                 name="average_neutral")
        return write_bvh(average, folder / "neutral.bvh"), "Bandai average"
    walk = remove_global_displacement(generate_walk("neutral", cycles=3))
    cycle = extract_cycle(walk, segment_cycles(walk, accepted_only=True)[1])
    return write_bvh(cycle, folder / "neutral.bvh"), "SYNTHETIC walker cycle"


def fps(frame_times_ms) -> float:
    """Frames per second from the median interval between frames."""
    gaps = [b - a for a, b in zip(frame_times_ms, frame_times_ms[1:])]
    return 1000.0 / statistics.median(gaps)


def one_round(page, seconds: float) -> dict:
    page.evaluate("() => window.affectlab.resetStats()")
    time.sleep(seconds)
    idle = page.evaluate("() => window.affectlab.stats()")
    box = page.locator("#rbf0-alpha").bounding_box()
    y = box["y"] + box["height"] / 2
    left, right = box["x"] + 0.1 * box["width"], box["x"] + 0.9 * box["width"]
    page.mouse.move(box["x"] + box["width"] / 2, y)
    page.mouse.down()
    page.evaluate("() => window.affectlab.resetStats()")
    t0, k = time.monotonic(), 0
    while time.monotonic() - t0 < seconds:
        page.mouse.move(right if k % 2 == 0 else left, y, steps=40)
        k += 1
    drag = page.evaluate("() => window.affectlab.stats()")
    page.mouse.up()
    return {"idle_fps": fps(idle["frameTimes"]), "drag_fps": fps(drag["frameTimes"]),
            "latency_ms": statistics.median(drag["latencies"]), "latency_p95_ms":
            sorted(drag["latencies"])[int(0.95 * (len(drag["latencies"]) - 1))], "inputs": len(drag["latencies"])}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=3.0, help="length of each idle and drag phase")
    add_quick(ap)
    args = ap.parse_args(argv)
    if args.quick:
        args.rounds, args.seconds = 1, 1.0
    if not CHROMIUM.exists():
        raise SystemExit(f"needs Debian's chromium at {CHROMIUM} (scripts/setup.sh installs it)")
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p:
        neutral, what = neutral_file(Path(tmp), args.quick)
        browser = launch_chromium(p)
        with EditorProcess(neutral, Path(tmp) / "sessions", expert="BENCH") as server:
            page = open_editor(browser, server.url)
            page.click("#close-instructions")
            page.select_option("#joint-select", index=7)
            page.check("#rbf0-on")
            rounds = [one_round(page, args.seconds) for _ in range(args.rounds)]
        browser.close()
    med = {k: statistics.median(r[k] for r in rounds) for k in rounds[0]}
    print(f"editor speed on the {what} ({args.rounds} rounds of {args.seconds:g} s; medians)")
    print(f"  baseline, idle animation      {med['idle_fps']:6.1f} frames/s")
    print(f"  while dragging a slider       {med['drag_fps']:6.1f} frames/s   (ratio to baseline "
          f"{med['drag_fps'] / med['idle_fps']:.2f}; target >= 50)")
    print(f"  input event -> drawn frame    {med['latency_ms']:6.1f} ms median, {med['latency_p95_ms']:.1f} ms 95th "
          f"percentile, {med['inputs']:.0f} inputs drawn per round (target <= 50 ms)")
    print_json(__file__, quick=args.quick, ratio=med["drag_fps"] / med["idle_fps"], baseline="the idle animation",
               source=what, rounds=args.rounds, seconds=args.seconds,
               **{k: med[k] for k in ("idle_fps", "drag_fps", "latency_ms", "latency_p95_ms")})


if __name__ == "__main__":
    main()
