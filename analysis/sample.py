"""Who was analysed: the sample section of a report.

:class:`Sample` holds the participants with data, those included, those excluded and
why, how many withdrew, the age and gender of the included participants (from
``participants.tsv``) and which participants are simulated, and says it in words for the
report and the methods paragraph. Simulated is per participant: a report on a folder
that holds both (written before ``simulate`` and ``run`` refused to mix them) marks the
simulated ones and never calls a real participant simulated.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import pandas as pd
from motion_core.infrastructure.docs import fill_doc

#: below this many included participants a report warns that it is a pilot
MIN_PARTICIPANTS = 10


@dataclass(frozen=True)
@fill_doc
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
    simulated : tuple of str
        The participants whose sessions are simulated (see :func:`simulated_among`).
    """

    participants: tuple
    excluded: dict = field(default_factory=dict)
    withdrawn: int = 0
    demographics: pd.DataFrame = field(default_factory=lambda: pd.DataFrame(columns=["participant_id", "age",
                                                                                      "gender"]))
    simulated: tuple = ()

    @classmethod
    @fill_doc
    def of(cls, participants, excluded=None, *, withdrawn: int = 0, demographics=None,
           synthetic=False) -> "Sample":
        """The sample of an analysis: its participants, with the demographics when given
        and its simulated participants marked (:meth:`with_simulated`).

        Parameters
        ----------
        participants : iterable of str
            Every participant with data, sorted.
        excluded : dict, optional
            Participant id -> the reason for the exclusion; none by default.
        %(withdrawn_count)s
        %(demographics)s
        %(synthetic_ids)s
        """
        sample = cls(tuple(participants), dict(excluded or {}), withdrawn)
        if demographics is not None:
            sample = replace(sample, demographics=demographics)
        return sample.with_simulated(synthetic)

    def pilot_notes(self) -> list:
        """The warning of a pilot (fewer than :data:`MIN_PARTICIPANTS` included), as a
        list of one note, or an empty list."""
        if not self.is_pilot:
            return []
        return [f"Only {self.n_included} participant(s) (fewer than {MIN_PARTICIPANTS}): a pilot. Estimates are "
                f"imprecise and the tests have little power; do not report them as findings."]

    def with_simulated(self, synthetic) -> "Sample":
        """This sample with its simulated participants: ``synthetic`` is True (all), False
        (none) or the ids of the simulated ones
        (:func:`consent.provenance.simulated_participants`).

        Parameters
        ----------
        %(synthetic_ids)s
        """
        return replace(self, simulated=simulated_among(self.participants, synthetic))

    @property
    def synthetic(self) -> bool | str:
        """False when no participant is simulated, True when all are, else one line saying
        which are (the label of a mixed sample's report, figures and tables).

        >>> Sample(("P1", "P2", "P3"), simulated=("P3",)).synthetic
        '1 of 3 participants SIMULATED (P3), 2 real (P1, P2)'
        """
        simulated = [p for p in self.participants if p in set(self.simulated)]
        if not simulated or len(simulated) == len(self.participants):
            return bool(simulated)
        real = [p for p in self.participants if p not in set(simulated)]
        return (f"{len(simulated)} of {len(self.participants)} participants SIMULATED ({', '.join(simulated)}), "
                f"{len(real)} real ({', '.join(real)})")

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
        label = self.synthetic
        if label:
            text += "; " + (f"all {len(self.participants)} simulated (no person took part)" if label is True
                            else label)
        return text + f"; {self.n_included} analysed: {self.age_gender()}."


@fill_doc
def simulated_among(participants, synthetic) -> tuple:
    """The simulated ones of ``participants``: ``synthetic`` is True (all), False (none)
    or the ids of the simulated participants
    (:func:`consent.provenance.simulated_participants`).

    Parameters
    ----------
    participants : iterable of str
        Participant ids.
    %(synthetic_ids)s

    Returns
    -------
    tuple of str
        In the order of ``participants``.
    """
    if isinstance(synthetic, bool):
        return tuple(participants) if synthetic else ()
    return tuple(p for p in participants if p in set(synthetic))


@fill_doc
def simulated_tag(synthetic) -> str:
    """`` (SIMULATED data)`` for a simulated analysis, `` (2 of 5 participants
    SIMULATED ...)`` for a mixed one (:attr:`Sample.synthetic`), else nothing: for summaries.

    Parameters
    ----------
    %(synthetic)s
    """
    return "" if not synthetic else " (SIMULATED data)" if synthetic is True else f" ({synthetic})"
