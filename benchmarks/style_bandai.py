"""Style extraction and translation on the shared Bandai walks (Etemad 2014, 6.4).

    .venv/bin/python benchmarks/style_bandai.py [--align utw|cotw] [--quick]

Per dataset, three early accepted cycles of the first normal walk form the neutral pool
(Eq. 6.14 picks one per input) and a middle cycle of the last normal walk is the
translation target (dataset-1 has one normal take of four cycles: the first three form
the pool and the fourth is the target). For every
stylistic take, its second accepted cycle is extracted and translated. Prints:

1. omega (mean ± SE over DOFs, Fig. 6.6) and the time part (Table 6.3) per class, with a
   one-way ANOVA of omega over classes (as the thesis's F for actions);
2. gait measures of the target, the stylistic originals and their translations, and for
   each measure whether the translation moved it the same way as the style (the
   fraction of takes that agree, and the mean share of the change reproduced).

Needs the shared data (AFFECTLAB_SHARED_DATA). ``--quick``: dataset-1, two takes.

JSON line: benchmark, quick, ratio, baseline, takes, omega_median_hz, time_ratio_range, same_direction,
extract_ms, translate_ms, cycles_ms (ratio: the median time of extracting a take's style
over the median time of reading and segmenting the take).
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time

import numpy as np
from _timing import BANDAI as DATA, ROOT, add_quick, needs_bandai, print_json

sys.path.insert(0, str(ROOT))

from motion_core import extract_cycle, read_bvh, remove_global_displacement, segment_cycles, trim_idle  # noqa: E402
from motion_core.style import MEASURES, extract_style, gait_measures, translate_style  # noqa: E402


def cycles_of(path):
    walk = remove_global_displacement(trim_idle(read_bvh(path)))
    return [extract_cycle(walk, c) for c in segment_cycles(walk, accepted_only=True)]


def main(argv=None):
    from scipy import stats
    from tqdm import tqdm

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--align", default="utw", choices=("utw", "cotw"), help="translation alignment")
    add_quick(ap)
    args = ap.parse_args(argv)
    needs_bandai(DATA)
    datasets = ("dataset-1",) if args.quick else ("dataset-1", "dataset-2")
    rows, measures, seconds = [], [], {"cycles": [], "extract": [], "translate": []}
    for ds in datasets:
        normals = sorted((DATA / ds).glob("*_walk_normal_*.bvh"))
        first = cycles_of(normals[0])
        if len(normals) > 1:
            # the target: a middle cycle (not the start-up or the slowing at the end of the
            # walkway) of another take
            pool = first[1:4] if len(first) >= 5 else first[:3]
            last = cycles_of(normals[-1])
            target = last[len(last) // 2]
        else:  # one normal take (dataset-1, 4 cycles): three for the pool, the last as target
            pool, target = first[:3], first[3]
        m_t = gait_measures(target)
        takes = sorted(p for p in (DATA / ds).glob("*.bvh") if "_normal_" not in p.name)[: 2 if args.quick else None]
        for path in tqdm(takes, desc=f"{ds} extract + translate", unit="take", disable=args.quick):
            cls = path.stem.split("_walk_")[1].rsplit("_", 1)[0]
            t0 = time.perf_counter()
            cyc = cycles_of(path)
            if len(cyc) < 2:
                continue
            t1 = time.perf_counter()
            f = extract_style(cyc[1], pool)
            t2 = time.perf_counter()
            out = translate_style(f, target, align=args.align)
            seconds["cycles"].append(t1 - t0)
            seconds["extract"].append(t2 - t1)
            seconds["translate"].append(time.perf_counter() - t2)
            omega = f.omega[np.isfinite(f.omega)]
            rows.append({"dataset": ds, "class": cls, "take": path.stem, "omega": omega, "time": f.time_ratio})
            m_s, m_o = gait_measures(cyc[1]), gait_measures(out)
            measures.append({"dataset": ds, "class": cls, "target": m_t, "style": m_s, "translated": m_o})
    print("\n## omega and time part per class\n")
    print("| dataset | class | takes | omega mean ± SE (Hz) | time ratio (mean, range) |\n|---|---|---|---|---|")
    for ds in datasets:
        groups = {}
        for r in rows:
            if r["dataset"] == ds:
                groups.setdefault(r["class"], []).append(r)
        for cls, rs in sorted(groups.items()):
            om = np.concatenate([r["omega"] for r in rs])
            times = [r["time"] for r in rs]
            print(f"| {ds} | {cls} | {len(rs)} | {om.mean():.2f} ± {om.std(ddof=1) / np.sqrt(len(om)):.2f} | "
                  f"{np.mean(times):.2f} ({min(times):.2f}-{max(times):.2f}) |")
        per_class = [np.concatenate([r["omega"] for r in rs]) for rs in groups.values()]
        if len(per_class) < 2:
            continue
        f = stats.f_oneway(*per_class)
        dfb, dfw = len(per_class) - 1, sum(len(x) for x in per_class) - len(per_class)
        print(f"| {ds} | one-way ANOVA of omega over classes | | F({dfb},{dfw}) = {f.statistic:.2f}, "
              f"p = {f.pvalue:.2g} | |")
    all_t = [r["time"] for r in rows]
    print(f"\nTime ratios span {min(all_t):.2f}-{max(all_t):.2f} (Table 6.3: 0.75-1.65); omega over all "
          f"DOFs and takes: median {np.median(np.concatenate([r['omega'] for r in rows])):.2f} Hz.")
    print(f"\n## gait measures: target, stylistic original, translation (align {args.align}; means over takes)\n")
    keys = [k for k in MEASURES]
    print("| dataset | class | measure | target | style | translated | same direction | share of change |\n"
          "|---|---|---|---|---|---|---|---|")
    agree_all = {k: [] for k in keys}
    for ds in datasets:
        classes = sorted({m["class"] for m in measures if m["dataset"] == ds})
        for cls in classes:
            ms = [m for m in measures if m["dataset"] == ds and m["class"] == cls]
            for k in keys:
                t = ms[0]["target"][k]
                s = np.mean([m["style"][k] for m in ms])
                o = np.mean([m["translated"][k] for m in ms])
                agree = [np.sign(m["translated"][k] - t) == np.sign(m["style"][k] - t) for m in ms]
                agree_all[k] += agree
                share = (o - t) / (s - t) if abs(s - t) > 1e-9 else float("nan")
                print(f"| {ds} | {cls} | {k} | {t:.2f} | {s:.2f} | {o:.2f} | {sum(agree)}/{len(agree)} | "
                      f"{share:.2f} |")
    print("\nSame direction over all takes: " + ", ".join(
        f"{k} {sum(v)}/{len(v)}" for k, v in agree_all.items()))
    ms = {key: 1e3 * statistics.median(v) for key, v in seconds.items()}
    print_json(__file__, quick=args.quick, ratio=ms["extract"] / ms["cycles"],
               baseline="reading and segmenting the take",
               takes=len(rows), omega_median_hz=float(np.median(np.concatenate([r["omega"] for r in rows]))),
               time_ratio_range=[min(all_t), max(all_t)],
               same_direction={k: sum(bool(a) for a in v) / len(v) for k, v in agree_all.items()},
               extract_ms=ms["extract"], translate_ms=ms["translate"], cycles_ms=ms["cycles"])


if __name__ == "__main__":
    main()
