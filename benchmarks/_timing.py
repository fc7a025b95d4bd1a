"""Median wall-clock time of repeated calls (machines are noisy: report medians)."""
import statistics
import time


def median_seconds(fn, repeats: int) -> float:
    times = []
    for _ in range(max(1, repeats)):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)
