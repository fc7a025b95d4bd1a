"""Other tools' CSVs analysed as they are: ``--columns`` maps their columns onto affectlab's
(analysis.csv_columns), for the additivity study's ``analyze`` and ``export`` with ``--csv``."""
import numpy as np
import pandas as pd
import pytest

from analysis.additivity.model import CSV_COLUMNS, from_csv
from analysis.csv_columns import MappedCSV, parse_columns
from motion_core.errors import DataFileError, ParameterError
from tests.conftest import run_cli

PSYCHOPY = "participant=participant_id,affect=class,limbs=condition,slider.response=rating"


def psychopy_export(path, participants=6):
    """A CSV as PsychoPy's Builder writes it: its own names, ids as '01', a row per routine
    (instructions have no rating), the rating in ``slider.response``."""
    rng, rows = np.random.default_rng(1), []
    for p in range(1, participants + 1):
        rows.append({"participant": f"{p:02d}", "trial_type": "instructions"})
        for cls in ("happy", "sad"):
            for cond in ("neutral", "full", "H", "T", "A", "L", "HT", "AL", "HTAL"):
                base = {"neutral": 1, "full": 6}.get(cond, 1 + 1.2 * len(cond))
                rows.append({"participant": f"{p:02d}", "trial_type": "rating", "affect": cls, "limbs": cond,
                             "slider.response": int(np.clip(round(base + rng.normal(0, 0.7)), 1, 7)),
                             "rt": rng.uniform(1, 3)})
    pd.DataFrame(rows).to_csv(path, index=False)
    return path


def tidy(path):
    """The same ratings written with affectlab's own names."""
    df = pd.read_csv(path, dtype={"participant": str}).dropna(subset=["slider.response"])
    out = path.with_name("tidy.csv")
    df.rename(columns={"participant": "participant_id", "affect": "class", "limbs": "condition",
                       "slider.response": "rating"})[["participant_id", "class", "condition", "rating"]].to_csv(
        out, index=False)
    return out


def test_a_mapped_export_reads_as_the_same_ratings_in_affectlabs_names(tmp_path):
    source = psychopy_export(tmp_path / "export.csv")
    mapped = from_csv(MappedCSV(source, parse_columns(PSYCHOPY, CSV_COLUMNS)))
    direct = from_csv(tidy(source))
    pd.testing.assert_frame_equal(mapped.ratings, direct.ratings)
    assert mapped.ratings["participant_id"].iloc[0] == "01"      # an id is never read as the number 1
    assert len(mapped.ratings) == 6 * 2 * 9                      # the instruction rows are not ratings


def test_analyze_and_export_take_the_mapping_on_the_command_line(tmp_path):
    source = psychopy_export(tmp_path / "export.csv")
    refused = run_cli("additivity", "analyze", source, "--csv", "-o", tmp_path / "r0")
    assert refused.returncode == 2 and "missing column(s) class, participant_id, rating" in refused.stderr
    assert "--columns SOURCE=TARGET" in refused.stderr and not (tmp_path / "r0").exists()
    done = run_cli("additivity", "analyze", source, "--csv", "--columns", PSYCHOPY, "-o", tmp_path / "r1")
    assert done.returncode == 0, done.stderr
    assert "analysed 6 of 6 participants" in done.stdout and (tmp_path / "r1" / "report.html").is_file()
    # the report's means are the mapped file's own (the same data as affectlab's names give: above)
    means = pd.read_csv(tmp_path / "r1" / "condition_means.csv")
    assert set(means["class"]) == {"happy", "sad"} and len(means) == 2 * 9
    t = pd.read_csv(tidy(source), dtype={"participant_id": str})
    g = t.groupby(["participant_id", "class"])["rating"]
    t["norm"] = (t["rating"] - g.transform("min")) / (g.transform("max") - g.transform("min"))   # Eq. 5.1
    direct = t.groupby(["class", "condition"])["norm"].mean()
    assert means.set_index(["class", "condition"])["mean"].sort_index().to_numpy() == \
        pytest.approx(direct.sort_index().to_numpy())
    export = run_cli("additivity", "export", source, "--csv", "--columns", PSYCHOPY, "-o", tmp_path / "long.csv")
    assert export.returncode == 0, export.stderr
    long = pd.read_csv(tmp_path / "long.csv", dtype={"participant_id": str})
    assert set(long["participant_id"]) == {f"{p:02d}" for p in range(1, 7)} and len(long) == 108


@pytest.mark.parametrize("given, message", [
    ("participant", "'participant' is not SOURCE=TARGET"),
    ("participant=person", "'person' is not a column affectlab reads here; allowed: participant_id, class, "),
    ("a=rating,b=rating", "both 'a' and 'b' are mapped to 'rating'"),
    ("a=rating,a=class", "'a' is mapped twice"),
])
def test_a_wrong_mapping_is_one_line_naming_what_is_wrong(given, message):
    with pytest.raises(ParameterError, match=message.replace("(", r"\(")):
        parse_columns(given, CSV_COLUMNS)


def test_the_file_is_checked_against_the_mapping(tmp_path):
    source = psychopy_export(tmp_path / "export.csv", participants=1)
    with pytest.raises(DataFileError, match=r"export.csv: --columns names column\(s\) 'slider.rating', which the "
                                            r"file does not have; its columns: participant, trial_type"):
        from_csv(MappedCSV(source, {"slider.rating": "rating"}))
    clash = pd.read_csv(source).assign(rating=1)
    clash.to_csv(source, index=False)
    with pytest.raises(DataFileError, match=r"maps a column onto 'rating', which the file has already"):
        from_csv(MappedCSV(source, {"slider.response": "rating"}))
    proc = run_cli("additivity", "analyze", tmp_path, "--columns", "a=rating", "-o", tmp_path / "r")
    assert proc.returncode == 2 and "--columns maps the columns of a ratings CSV: give it with --csv" in proc.stderr
