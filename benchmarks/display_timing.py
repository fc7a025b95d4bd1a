"""A lab's check of its own display and keyboard, as a session uses them: the interval
between 1,000 consecutive flips of a PsychoPy window drawing a moving stimulus (paced as
the session paces them when flips do not wait for the vertical blank), the flips that
came late (over 1.5 refresh periods), and, where a key can be injected (an X display
with XTEST), the latency from a key press to the time recorded for it, by the keyboard
device the session uses (psychtoolbox's PsychHID when available) and by the window's
own events. Writes a histogram (PNG) and a small HTML page to keep with the study's
data; the last line printed is one JSON object.

    .venv/bin/python benchmarks/display_timing.py [--flips 1000] [--refresh-hz 60]
        [--size 800 600] [--fullscreen] [--screen 0] [--out display_timing] [--quick]

``--quick``: 100 flips and 5 key presses. Run it on the lab's machine, full screen on
the participant's screen, with the study's refresh rate; under Xvfb (no vertical blank)
it measures the session's pacing, not a display.

JSON line: benchmark, quick, ratio, baseline, flips, nominal_hz, measured_hz, paced,
keyboard_backend, interval_median_ms, interval_sd_ms, interval_max_ms, late_flips,
key_presses, key_latency_median_ms, key_latency_max_ms, window_latency_median_ms, figure,
page (ratio: the median flip interval over the nominal refresh period).
"""
from __future__ import annotations

import argparse
import base64
import html
import io
import json
import platform
import random
import statistics
import sys
import time
from pathlib import Path

from _timing import add_quick, print_json


def _args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--flips", type=int, default=1000)
    parser.add_argument("--presses", type=int, default=20)
    parser.add_argument("--refresh-hz", type=float, default=60.0, help="the display's nominal refresh rate")
    parser.add_argument("--size", type=int, nargs=2, default=(800, 600))
    parser.add_argument("--fullscreen", action="store_true")
    parser.add_argument("--screen", type=int, default=0)
    parser.add_argument("--out", default="display_timing", help="folder for the figure and the page")
    add_quick(parser)
    args = parser.parse_args(argv)
    if args.quick:
        args.flips, args.presses = 100, 5
    return args


def measure_flips(screen, n: int) -> list[float]:
    """Timestamps of ``n`` flips of ``screen`` (a session's Screen), a bar moving across."""
    from psychopy import visual

    win = screen.win
    bar = visual.Rect(win, width=40, height=win.size[1] * 0.6, fillColor="white", units="pix")
    times = []
    for k in range(n):
        bar.pos = ((k * 8) % win.size[0] - win.size[0] / 2, 0)
        bar.draw()
        times.append(screen.flip())
    return times


def measure_keys(screen, device, injector, n: int) -> list[tuple[float, float]]:
    """``n`` presses injected at random moments between flips: per press, the latency to
    the device's time and to the window's (ms)."""
    from psychopy import event, logging

    out = []
    for _ in range(n):
        device.clear()
        event.clearEvents("keyboard")
        for _ in range(random.randint(1, 4)):
            screen.flip()
        time.sleep(random.uniform(0, 1.0 / screen.refresh_hz))
        t = logging.defaultClock.getTime()
        injector.press("space")
        got = []
        deadline = time.perf_counter() + 1.0
        while not got and time.perf_counter() < deadline:
            screen.flip()
            got = event.getKeys(keyList=["space"], timeStamped=True)
        if got:
            window_t = got[0][1]
            out.append((1000 * (device.stamp("space", window_t) - t), 1000 * (window_t - t)))
    return out


def figure(intervals_ms, nominal_hz, latencies, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, MaxNLocator, NullFormatter

    panels = 2 if latencies else 1
    fig, axes = plt.subplots(1, panels, figsize=(6.5 * panels, 4.2), squeeze=False)
    ax = axes[0][0]
    period = 1000 / nominal_hz
    top = 4 * period   # longer intervals go in the last bin, so that a stall does not squash the rest
    beyond = [i for i in intervals_ms if i >= top]
    ax.hist([min(i, top * 0.999) for i in intervals_ms], bins=[top * k / 80 for k in range(81)], color="#4477aa")
    if beyond:
        ax.text(0.98, 0.6, f"last bar: {len(beyond)} intervals of 4 refreshes or more\n(longest {max(beyond):.0f} ms)",
                transform=ax.transAxes, ha="right", fontsize=8)
    ax.axvline(period, color="black", linestyle="--", label=f"one refresh ({period:.2f} ms at {nominal_hz:g} Hz)")
    ax.axvline(1.5 * period, color="#cc3311", linestyle=":", label="late beyond this (1.5 refreshes)")
    ax.set_yscale("log")   # a few late flips among a thousand stay visible
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("Time between one flip and the next (ms)")
    ax.set_ylabel("Number of flips (log scale)")
    ax.set_title(f"Flip intervals over {len(intervals_ms) + 1} flips")
    ax.legend(fontsize=8)
    if latencies:
        ax = axes[0][1]
        device = [a for a, _ in latencies]
        window = [b for _, b in latencies]
        top = max(device + window) * 1.05 + 0.1
        bins = [top * k / 40 for k in range(41)]
        ax.hist(window, bins=bins, alpha=0.6, color="#ee7733", label="window's events (one refresh resolution)")
        ax.hist(device, bins=bins, alpha=0.8, color="#009988", label="keyboard device (the session's RTs)")
        ax.set_xlabel("From the key press to the time recorded for it (ms)")
        ax.set_ylabel("Number of key presses")
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_title(f"Key-to-record latency, {len(latencies)} injected presses")
        ax.legend(fontsize=8)
    fig.tight_layout()
    from motion_core.infrastructure.storage import replace_file

    buffer = io.BytesIO()   # written whole or not at all
    fig.savefig(buffer, format="png", dpi=110)
    plt.close(fig)
    replace_file(path, buffer.getvalue(), mode=0o644)


def page(facts: dict, png: Path, path: Path) -> None:
    from motion_core.infrastructure.storage import replace_file

    rows = "".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(json.dumps(v))}</td></tr>"
                   for k, v in facts.items())
    image = base64.b64encode(png.read_bytes()).decode("ascii")
    replace_file(path, f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Display timing check</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}th{{text-align:left;padding-right:1em}}</style>
</head><body>
<h1>Display and keyboard timing check</h1>
<p>Flips of a PsychoPy window drawing a moving bar, paced as an affectlab session paces them, and key
presses injected through the X server, as <code>benchmarks/display_timing.py</code> measured them on
{html.escape(platform.node())}. Keep this page with the study's data: it says what the display and the
keyboard did on the day.</p>
<img src="data:image/png;base64,{image}" alt="Histogram of flip intervals and of key-to-record latencies"
 style="max-width:100%">
<table>{rows}</table>
</body></html>
""", mode=0o644)


def _checked_output(out: Path) -> str:
    """The output folder's state by the project's output rule (new, empty or an earlier
    check's; anything else, or a link out of it, refused in one line with exit status 2)
    before a window opens."""
    from motion_core.errors import ParameterError
    from motion_core.infrastructure.outputs import MARKER, is_output_of, output_state

    try:
        return output_state(out, ours=lambda f: is_output_of(f, "display_timing"), what="display timing check",
                            flag="--out", marker=MARKER)
    except ParameterError as exc:
        print(f"display_timing: {exc}", file=sys.stderr)
        raise SystemExit(2) from None


def main():
    args = _args()
    state = _checked_output(Path(args.out))
    from psychopy import logging, visual

    from studies.session import timing
    from studies.session.keys import XTestKeys, keyboard_device
    from studies.session.screens import Screen

    logging.console.setLevel(logging.ERROR)
    try:
        win = visual.Window(tuple(args.size), fullscr=args.fullscreen, screen=args.screen, units="pix",
                            color=[-1, -1, -1], allowGUI=False, winType="pyglet")
    except Exception as exc:  # noqa: BLE001 - no display: one line, exit 2
        print(f"display_timing: cannot open a window ({type(exc).__name__}: {exc}); is there a display?",
              file=sys.stderr)
        raise SystemExit(2) from None
    try:
        measured = timing.measure_refresh(win, args.refresh_hz)
        device = keyboard_device()
        screen = Screen(win, None, args.refresh_hz, pace=not measured["flips_wait_for_refresh"], device=device)
        times = measure_flips(screen, args.flips)
        injector = XTestKeys.open()
        latencies = measure_keys(screen, device, injector, args.presses) if injector else []
        if injector:
            injector.close()
    finally:
        win.close()
    intervals = [1000 * (b - a) for a, b in zip(times, times[1:])]
    period = 1000 / args.refresh_hz
    from motion_core.infrastructure.outputs import clear_folder, mark_output, replacing

    out = Path(args.out)
    if state == "earlier":   # only an earlier check's own files are replaced
        replacing("display timing check", out)
        clear_folder(out)
    mark_output(out, "display_timing")
    png, html_path = out / "display_timing.png", out / "display_timing.html"
    figure(intervals, args.refresh_hz, latencies, png)
    med = statistics.median(intervals)
    dev = [a for a, _ in latencies]
    facts = {"flips": len(times), "nominal_hz": args.refresh_hz, "measured_hz": measured["measured_frame_rate_hz"],
             "paced": screen.pace, "keyboard_backend": device.backend,
             "interval_median_ms": round(med, 3), "interval_sd_ms": round(statistics.pstdev(intervals), 3),
             "interval_max_ms": round(max(intervals), 3),
             "late_flips": sum(i > timing.LATE * period for i in intervals),
             "key_presses": len(latencies),
             "key_latency_median_ms": round(statistics.median(dev), 3) if dev else None,
             "key_latency_max_ms": round(max(dev), 3) if dev else None,
             "window_latency_median_ms": round(statistics.median(b for _, b in latencies), 3) if latencies else None,
             "figure": str(png), "page": str(html_path)}
    page({**facts, "machine": platform.platform(), "measured_at": time.strftime("%Y-%m-%d %H:%M:%S %Z")},
         png, html_path)
    print(f"{len(times)} flips at nominal {args.refresh_hz:g} Hz ({'paced by the session' if screen.pace else 'vsync'}): "
          f"median interval {med:.2f} ms, {facts['late_flips']} late; {len(latencies)} key presses "
          f"({device.backend}): median latency {facts['key_latency_median_ms']} ms; figure {png}, page {html_path}")
    print_json(__file__, quick=args.quick, ratio=med / period, baseline="the nominal refresh period", **facts)


if __name__ == "__main__":
    main()
