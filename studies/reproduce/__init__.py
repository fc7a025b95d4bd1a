"""Reproduce the thesis (Etemad 2014, chapters 4-9) with one command: every figure and
table the methods can make, beside the published values.

* :mod:`.published` - the published numbers, figures and errata (``published.yaml``);
* :mod:`.registry` - chapters, parts, the manifest that lets reruns reuse finished parts;
* :mod:`.data` - the motion (Bandai walks or the SYNTHETIC walker);
* :mod:`.results` - reproduced values and their comparison with the published ones;
* ``ch4`` ... ``ch9`` - one module per chapter;
* :func:`run_reproduction` - all of it, then ``index.html``
  (:mod:`analysis.reproduction_report`).
"""
from __future__ import annotations

import json
import time
from pathlib import Path
from motion_core.infrastructure.docs import fill_doc


@fill_doc
def run_reproduction(out, *, chapters=(4, 5, 6, 7, 8, 9), data=None, quick: bool = False, force: bool = False,
                     progress: bool = True, parts=None) -> dict:
    """Run (or reuse) the chapters' parts into ``out`` and write ``index.html``; with
    ``parts`` (part names) only those parts run, the others' saved results are reused
    when current.

    Returns a summary: the page's path, the counts per agreement (``notrun``: values of
    parts not run; a failed part's values cannot be reproduced, the failure their reason),
    the agreements computed from the data apart from those by construction (``agreements``:
    ``data`` and ``construction``), the five largest differences, the seconds taken and per
    part whether it was computed, reused, skipped or failed (``part_counts``).

    Parameters
    ----------
    out : str or Path
        The reproduction's folder: new, empty or an earlier reproduction (updated).
    chapters : iterable of int, default (4, 5, 6, 7, 8, 9)
        The chapters run.
    data : str or Path, optional
        The Bandai folder (``dataset-1``, ``dataset-2``); the procedural walker's synthetic
        walks when omitted.
    quick : bool, default False
        Fewer simulated studies, smaller grids and fewer walker walks.
    force : bool, default False
        Compute every part again, even where a saved result is current.
    %(progress)s
    parts : iterable of str, optional
        Run only these parts (:func:`~studies.reproduce.registry.select_parts`); all by
        default.
    """
    from analysis.reproduction_report import (agreements, comparison_table, counts, largest_differences, part_counts,
                                              write_page)
    from motion_core.infrastructure.storage import replace_file

    from .published import load_published
    from .registry import RunContext, run_chapters
    from .results import compare

    t0 = time.perf_counter()
    ctx = RunContext(Path(out), quick=quick, data=data, progress=progress)
    published = load_published()
    runs = run_chapters(ctx, sorted(set(chapters)), force=force, parts=parts)
    results = {run.number: run.result for run in runs}
    comparisons = []
    for run in runs:
        r = run.result
        for v in published.chapter(run.number).values:
            not_run, failed = ("", "") if v.id in r.values or v.id in r.missing else run.not_reproduced(v.id)
            comparisons.append((run.number, compare(v, r.values.get(v.id), missing=r.missing.get(v.id, failed),
                                                    not_run=not_run)))
    parts = [p for run in runs for p in run.parts]
    seconds = time.perf_counter() - t0
    page = write_page(ctx.out, published, results, comparisons, data_label=ctx.source.label(), quick=quick,
                      seconds=seconds, parts=parts)
    table = comparison_table(comparisons)
    n = counts(table)
    summary = {"page": str(page), "data": ctx.source.label(), "quick": quick, "seconds": round(seconds, 1),
               "counts": {s: int(n.loc["all", s]) for s in n.columns}, "agreements": agreements(table), "parts": parts,
               "part_counts": part_counts(parts),
               "largest_differences": largest_differences(table)[["id", "quantity", "published", "reproduced",
                                                                  "tolerances_off", "reason"]].to_dict("records")}
    replace_file(ctx.out / "summary.json", json.dumps(summary, indent=1, ensure_ascii=False) + "\n", mode=0o644)
    return summary
