"""What every benchmark shares: median wall-clock times (machines are noisy: report
medians), where the shared data lie, the ``--quick`` flag and the closing JSON line.

Every benchmark's last line is one JSON object with at least ``benchmark`` (the script's
name), ``quick``, ``ratio`` (the measured quantity over its ``baseline``, both measured
in the same run) and ``baseline`` (what the ratio is over, in words); its docstring
names every key after ``JSON line:`` (tests/test_benchmarks.py runs each with
``--quick`` and checks them).
"""
import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED_DATA = Path(os.environ.get("AFFECTLAB_SHARED_DATA", ROOT.parent / "shared" / "data"))
BANDAI = SHARED_DATA / "bandai"
QUICK_HELP = "the smallest size (seconds, not minutes): checks that the benchmark still runs"


def median_seconds(fn, repeats: int) -> float:
    times = []
    for _ in range(max(1, repeats)):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def add_quick(parser) -> None:
    """Add ``--quick`` (:data:`QUICK_HELP`) to an argument parser."""
    parser.add_argument("--quick", action="store_true", help=QUICK_HELP)


def timing_args(argv=None, *, repeats: int, description: str | None = None) -> argparse.Namespace:
    """The options of a benchmark that times with :func:`median_seconds`: ``--repeats``
    (default ``repeats``) and ``--quick``, which times once."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--repeats", type=int, default=repeats)
    add_quick(parser)
    args = parser.parse_args(argv)
    if args.quick:
        args.repeats = 1
    return args


def print_json(benchmark: str, *, quick: bool, ratio: float, baseline: str, **facts) -> None:
    """Print the closing JSON line (see the module docstring)."""
    name = Path(benchmark).stem
    print(json.dumps({"benchmark": name, "quick": quick, "ratio": ratio, "baseline": baseline, **facts}))


def needs_bandai(folder: Path) -> None:
    """Exit with one line when the shared Bandai data are absent."""
    if not folder.exists() or not any(folder.rglob("*.bvh")):
        sys.exit(f"no Bandai data at {folder} (set AFFECTLAB_SHARED_DATA to the shared data folder)")
