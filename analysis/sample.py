"""Who was analysed: the sample section of a report.

:class:`Sample` holds the participants with data, those included, those excluded and
why, how many withdrew, and the age and gender of the included participants (from
``participants.tsv``), and says it in words for the report and the methods paragraph.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import pandas as pd

#: below this many included participants a report warns that it is a pilot
MIN_PARTICIPANTS = 10


@dataclass(frozen=True)
class Sample:
    """The participants of one analysis.

    Attributes
    ----------
    participants : tuple of str
        Every participant with data, sorted.
    excluded : dict
        Participant id -> the reason for the exclusion.
    withdrawn : int
        Participants who withdrew (their data are never read).
    demographics : DataFrame
        ``participant_id``, ``age`` (years), ``gender`` from ``participants.tsv``
        (empty when the data came without one).
    """

    participants: tuple
    excluded: dict = field(default_factory=dict)
    withdrawn: int = 0
    demographics: pd.DataFrame = field(default_factory=lambda: pd.DataFrame(columns=["participant_id", "age",
                                                                                      "gender"]))

    @property
    def included(self) -> tuple:
        """The participants analysed, sorted."""
        return tuple(p for p in self.participants if p not in self.excluded)

    @property
    def n_included(self) -> int:
        return len(self.included)

    @property
    def is_pilot(self) -> bool:
        """Fewer than :data:`MIN_PARTICIPANTS` included."""
        return self.n_included < MIN_PARTICIPANTS

    def age_gender(self) -> str:
        """Age and gender of the included participants in words.

        >>> s = Sample(("P1", "P2", "P3"), {"P3": "failed validation"}, demographics=pd.DataFrame(
        ...     {"participant_id": ["P1", "P2", "P3"], "age": [20, 30, 99], "gender": ["female", "male", "male"]}))
        >>> s.age_gender()
        'age 20–30 years (mean 25.0, SD 7.1); 1 female, 1 male'
        """
        d = self.demographics[self.demographics["participant_id"].isin(self.included)]
        if d.empty:
            return "age and gender not recorded (no participants.tsv rows for them)"
        age = pd.to_numeric(d["age"], errors="coerce").dropna()
        parts = []
        if len(age):
            sd = f", SD {age.std(ddof=1):.1f}" if len(age) > 1 else ""
            parts.append(f"age {age.min():.0f}–{age.max():.0f} years (mean {age.mean():.1f}{sd})")
        if len(age) < len(d):
            parts.append(f"age not given by {len(d) - len(age)}")
        counts = d["gender"].fillna("n/a").value_counts()
        parts.append(", ".join(f"{n} {g}" for g, n in sorted(counts.items())))
        return "; ".join(parts)

    def describe(self) -> str:
        """One paragraph: how many took part, were excluded (and why), withdrew and
        were analysed."""
        text = f"{len(self.participants)} participant(s) with data"
        if self.withdrawn:
            text += f" ({self.withdrawn} further withdrew; their data were deleted and are never read)"
        if self.excluded:
            reasons = "; ".join(f"{pid}: {why}" for pid, why in sorted(self.excluded.items()))
            text += f"; {len(self.excluded)} excluded ({reasons})"
        else:
            text += "; none excluded"
        return text + f"; {self.n_included} analysed: {self.age_gender()}."
