"""The recognition data set: gait cycles per class, each with the recording it came from.

The thesis's classes are a neutral class and any number of styles (Etemad 2014, 8.6).
Each cycle keeps its ``take`` (the recording, e.g. the BVH file) so that evaluation
(:mod:`~motion_core.recognition.evaluation`) can keep the cycles of one recording on one
side of a split.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ParameterError


@dataclass(frozen=True)
class CycleSet:
    """Gait cycles with their class, take and source.

    Parameters
    ----------
    clips : tuple of MotionClip
        Gait cycles (treadmill, one skeleton).
    labels : tuple of str
        Class of each cycle.
    takes : tuple of str
        The recording each cycle comes from (unique across classes).
    sources : tuple of str
        Where the recording came from (a file path, or the walker's description).
    neutral : str
        The neutral class.

    Raises
    ------
    ParameterError
        If the tuples differ in length, the neutral class has no cycle, the cycles have
        different skeletons, or a take belongs to two classes.
    """

    clips: tuple
    labels: tuple
    takes: tuple
    sources: tuple
    neutral: str

    def __post_init__(self):
        n = len(self.clips)
        if not (len(self.labels) == len(self.takes) == len(self.sources) == n):
            raise ParameterError(f"a cycle set needs one label, take and source per cycle; got {n} cycles, "
                                 f"{len(self.labels)} labels, {len(self.takes)} takes, {len(self.sources)} sources")
        if self.neutral not in self.labels:
            raise ParameterError(f"the neutral class {self.neutral!r} has no cycles; classes: "
                                 f"{', '.join(dict.fromkeys(self.labels))}")
        if len({tuple(c.dof_names) for c in self.clips}) != 1:
            raise ParameterError("all cycles of a recognition data set must share one skeleton")
        for take in set(self.takes):
            owners = {lab for lab, t in zip(self.labels, self.takes) if t == take}
            if len(owners) > 1:
                raise ParameterError(f"take {take!r} belongs to several classes ({', '.join(sorted(owners))})")

    @property
    def classes(self) -> tuple:
        """The neutral class first, then the others in order of appearance."""
        return (self.neutral,) + tuple(c for c in dict.fromkeys(self.labels) if c != self.neutral)

    @property
    def themes(self) -> tuple:
        """The classes other than neutral."""
        return self.classes[1:]

    @property
    def label_array(self) -> np.ndarray:
        return np.array(self.labels)

    def indices(self, classes) -> np.ndarray:
        """Positions of the cycles of ``classes``, in set order.

        Parameters
        ----------
        classes : iterable of str
            Class names of the set (e.g. ``happy``, ``neutral``); unknown names are refused.

        Returns
        -------
        ndarray of int
        """
        wanted = set(classes)
        return np.array([k for k, lab in enumerate(self.labels) if lab in wanted], dtype=int)

    def subset(self, indices) -> "CycleSet":
        """The cycles at ``indices``, as a new set with the same neutral class.

        Parameters
        ----------
        indices : iterable of int
            Positions in this set, in the order wanted.

        Returns
        -------
        CycleSet

        Raises
        ------
        ParameterError
            If the subset has no neutral cycle.
        """
        idx = [int(i) for i in indices]
        return CycleSet(tuple(self.clips[i] for i in idx), tuple(self.labels[i] for i in idx),
                        tuple(self.takes[i] for i in idx), tuple(self.sources[i] for i in idx), self.neutral)

    def counts(self) -> dict:
        """Cycles and takes per class."""
        return {c: {"cycles": self.labels.count(c),
                    "takes": len({t for lab, t in zip(self.labels, self.takes) if lab == c})} for c in self.classes}


def cycle_set_from_walks(walks_by_class, *, neutral: str = "neutral", cycles_per_class: int | None = None,
                         order: str = "middle") -> CycleSet:
    """Accepted gait cycles of each class's walks, taken in turn from every walk
    (:func:`motion_core.cycles.round_robin`), at most ``cycles_per_class`` per class.

    Parameters
    ----------
    walks_by_class : mapping of str to sequence of MotionClip
        One entry per class; each walk is one take, named by its ``metadata["source"]``
        (file) or else its ``name``.
    neutral : str
        The neutral class; it must be one of the keys.
    cycles_per_class : int, optional
        The most cycles per class; all accepted cycles when omitted.
    order : {"middle", "start"}
        Which cycles of a take come first (:func:`motion_core.cycles.walk_cycles`).

    Returns
    -------
    CycleSet
        Takes are ``"<class>:<source>"``; sources are resolved file paths or walk names.

    Raises
    ------
    ParameterError
        If a class has no accepted cycle, ``order`` is not allowed, or the set is invalid
        (see :class:`CycleSet`).
    SegmentationError
        If a walk's cycles cannot be found.
    """
    from ..cycles import round_robin, walk_cycles

    clips, labels, takes, sources = [], [], [], []
    for cls, walks in walks_by_class.items():
        walks = list(walks)
        picked = round_robin([walk_cycles(w, order=order) for w in walks], cycles_per_class)
        if not picked:
            raise ParameterError(f"class {cls!r}: no accepted gait cycle in its {len(walks)} walk(s)")
        for k, cycle in picked:
            path = walks[k].metadata.get("source")
            source = str(Path(path).resolve()) if path else walks[k].name
            clips.append(cycle)
            labels.append(str(cls))
            takes.append(f"{cls}:{source}")
            sources.append(source)
    return CycleSet(tuple(clips), tuple(labels), tuple(takes), tuple(sources), neutral)
