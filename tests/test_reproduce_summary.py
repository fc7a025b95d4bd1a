"""Issue 20, "the reproduction summary": agreements computed from the motion data (or
computed signals) are counted apart from agreements by construction (simulated
participants or experts set to the thesis's values), on the page's first paragraph, in
its summary table, in comparison.csv and summary.json, and on the printed line."""
from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import pytest

from .conftest import run_cli

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """One quick run of a computed part (ch4.signals) and a simulated one (ch9.significance)."""
    out = tmp_path_factory.mktemp("repro") / "r"
    proc = run_cli("reproduce", "--quick", "--chapter", "4", "9", "--part", "ch4.signals", "ch9.significance",
                   "--quiet", "-o", out)
    assert proc.returncode == 0, proc.stderr
    with open(out / "comparison.csv", newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    return out, proc.stdout, rows


def test_agreements_are_split_by_what_they_rest_on(run):
    out, stdout, rows = run
    agreed = [r for r in rows if r["status"] == "agrees"]
    # the basis comes from the reproduction's own record: simulated people are "construction"
    by_construction = [r for r in agreed if r["basis"] == "construction"]
    from_data = [r for r in agreed if r["basis"] == "data"]
    assert by_construction and from_data and len(by_construction) + len(from_data) == len(agreed)
    assert all("simulated" in r["data"] for r in by_construction), by_construction
    assert not any("simulated" in r["data"] for r in from_data), from_data
    assert all(r["chapter"] == "4" for r in from_data) and all(r["chapter"] == "9" for r in by_construction)
    n_data, n_sim = len(from_data), len(by_construction)
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert summary["agreements"] == {"data": n_data, "construction": n_sim}
    assert summary["counts"]["agrees"] == n_data + n_sim
    # the printed summary line gives both counts
    assert (f"reproduce: {n_data} agree computed from the motion data or computed signals; {n_sim} agree by "
            f"construction (simulated participants or experts set to the thesis's values)") in stdout
    # the page's first paragraph says which is which, with both counts
    page = (out / "index.html").read_text(encoding="utf-8")
    first = re.search(r"<p[^>]*>(.*?)</p>", page, re.S).group(1)
    assert f"Of the {n_data + n_sim} published numbers this run agrees with, {n_data} are computed from the " \
           f"motion data" in first
    assert f"The other {n_sim} agree by construction" in first
    # and the summary table has one column for each
    assert "agrees: computed from the data" in page and "agrees: by construction" in page
    all_row = re.search(r"<tr><td>all</td><td>(\d+)</td><td>(\d+)</td>", page)
    assert all_row and (int(all_row.group(1)), int(all_row.group(2))) == (n_data, n_sim)
