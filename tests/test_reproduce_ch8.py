"""affectlab reproduce, chapter 8's ``perception`` part (Table 8.2): the study built on the
walker, answered by simulated raters in session files, analysed by the study's own
analysis; every Table 8.2 row reproduced or said why not, the figure labelled SIMULATED,
the rerun reusing the part, and the page's numbers recounted from the session files."""
from __future__ import annotations

import csv
import json

import numpy as np
import pandas as pd
import pytest

from studies.cli import main
from studies.reproduce.published import load_published


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("repro8") / "out"
    args = ["reproduce", "--quick", "--chapter", "8", "--part", "perception", "-o", str(out), "--quiet"]
    assert main(args) == 0
    return out, args


def _rows(out) -> dict:
    with open(out / "comparison.csv", newline="", encoding="utf-8") as fh:
        return {r["id"]: r for r in csv.DictReader(fh)}


def test_every_table_8_2_value_is_reproduced_or_says_why(run):
    out, _ = run
    rows = _rows(out)
    ids = [v.id for v in load_published().chapter(8).values if v.id.startswith("t8_2_") or v.id == "ch8_raters"]
    assert len(ids) == 19
    assert all(rows[i]["status"] in ("agrees", "differs", "cannot") for i in ids), {i: rows[i]["status"] for i in ids}
    # the walker has happy, sad, energetic and tired, not young or old
    for i in ids:
        theme = i.split("_")[2] if i.startswith("t8_2_") else None
        if theme in ("young", "old"):
            assert rows[i]["status"] == "cannot" and f"no {theme} walks" in rows[i]["reason"], rows[i]
        else:
            assert rows[i]["status"] in ("agrees", "differs") and rows[i]["reproduced"] not in ("", "–"), rows[i]
            assert "simulated raters" in rows[i]["data"], rows[i]
    assert "counted in the session files" in rows["ch8_raters"]["data"]


def test_page_draws_table_8_2_labelled_simulated(run):
    out, _ = run
    page = (out / "index.html").read_text(encoding="utf-8")
    assert "alt='Table 8.2'" in page and "SIMULATED participants" in page
    result = json.loads((out / "ch8" / "perception" / "result.json").read_text(encoding="utf-8"))
    fig = next(f for f in result["figures"] if f["item"] == "table_8_2")
    assert fig["simulated"] and fig["synthetic_motion"] and (out / fig["file"]).is_file()
    assert (out / "ch8" / "perception" / "walker" / "report" / "report.html").is_file()


def test_rerun_reuses_the_part(run, capsys):
    out, args = run
    capsys.readouterr()
    assert main(args) == 0
    printed = capsys.readouterr().out
    assert "2 parts: 0 computed, 1 reused, 1 not run in" in printed and "not run (their parts were not run)" in printed
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    status = {p["name"]: p["status"] for p in summary["parts"]}
    assert status == {"ch8.recognition": "skipped", "ch8.perception": "reused"}
    manifest = json.loads((out / "manifest.json").read_text(encoding="utf-8"))
    assert "ch8.perception" in manifest["parts"] and "ch8.recognition" not in manifest["parts"]


def test_reproduced_rates_recount_from_the_session_files(run):
    """Each study's share of translated walks named as their style, recounted by pandas
    from the raw session files; the part's number is the median over the studies."""
    out, _ = run
    result = json.loads((out / "ch8" / "perception" / "result.json").read_text(encoding="utf-8"))
    studies = sorted((out / "ch8" / "perception" / "walker" / "sessions").glob("study_*"))
    assert len(studies) == 10
    raters = []
    shares = {"happy": [], "sad": [], "energetic": [], "tired": []}
    neutral = {"happy": [], "sad": [], "energetic": [], "tired": []}
    for study in studies:
        files = sorted(study.glob("sub-*/ses-*/beh/*_beh.tsv"))
        assert len(files) == 10
        d = pd.concat([pd.read_csv(f, sep="\t") for f in files])
        raters.append(d["participant_id"].nunique())
        d = d[(d["condition"] == "translated") & ~d["practice"].astype(bool)]
        for theme in shares:
            mine = d[d["class"] == theme]
            shares[theme].append((mine["response"] == theme).mean())
            neutral[theme].append((mine["response"] == "neutral").mean())
    for theme in shares:
        assert result["values"][f"t8_2_{theme}_{theme}"]["value"] == pytest.approx(np.median(shares[theme]))
        assert result["values"][f"t8_2_{theme}_neutral"]["value"] == pytest.approx(np.median(neutral[theme]))
    assert result["values"]["ch8_raters"]["value"] == pytest.approx(np.median(raters))   # counted, not copied


def test_unknown_part_is_one_line(tmp_path, capsys):
    assert main(["reproduce", "--quick", "--chapter", "8", "--part", "nosuch", "-o", str(tmp_path)]) != 0
    err = capsys.readouterr().err.strip()
    assert "--part: no part 'nosuch'" in err and "ch8.perception" in err
    assert len(err.splitlines()) == 1 and "Traceback" not in err


def test_a_part_name_of_two_chosen_chapters_is_refused(tmp_path, capsys):
    assert main(["reproduce", "--quick", "--chapter", "5", "8", "--part", "perception", "-o", str(tmp_path / "o")]) != 0
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert "'perception'" in err and "ch5.perception, ch8.perception" in err
    assert not (tmp_path / "o").exists()                     # refused before anything is written
