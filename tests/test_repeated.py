"""analysis.repeated: a repeated-measures ANOVA of answers with no residual variance (a
pilot's observer sessions that all answered alike) is reported not estimable, not a crash
inside pingouin's Mauchly test."""
import numpy as np
import pandas as pd

from analysis.repeated import NO_RESIDUAL, rm_anova

VALUES = [0.5, 1.0, 0.0, 0.25, 0.25]


def table(n: int, offset: float, noise: float = 0.0, seed: int = 0) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    return pd.DataFrame([(s, c, v + s * offset + noise * rng.normal()) for s in range(n)
                         for c, v in zip("vwxyz", VALUES)], columns=["pid", "cond", "val"])


def test_identical_participants_are_not_estimable_with_their_degrees_of_freedom():
    for n, offset in ((2, 0.0), (3, 0.1)):   # pingouin: ZeroDivisionError; F of 1e16
        row = rm_anova(table(n, offset), "val", "cond", "pid").iloc[0]
        assert np.isnan(row["F"]) and np.isnan(row["p"]) and row["sphericity"] == NO_RESIDUAL
        assert (row["df1"], row["df2"]) == (4, 4 * (n - 1))


def test_varying_answers_are_tested():
    row = rm_anova(table(4, 0.0, noise=0.3), "val", "cond", "pid").iloc[0]
    assert np.isfinite(row["F"]) and 0 <= row["p"] <= 1 and row["sphericity"] != NO_RESIDUAL
