"""Where the reproduction's motion comes from: the shared Bandai walks, or the SYNTHETIC
walker when no data folder is given.

The thesis's classes map onto Bandai's styles as the data's README suggests (normal is
neutral, active energetic, exhausted or tired tired, elderly or old old, youthful or
childish young, masculine or masculinity masculine). Dataset-1 stands in for the thesis's
affect recordings (HDM05 happy/sad, CMU styles), dataset-2 for its Carleton recordings
(young, old, energetic, tired walks by one group of actors). The walker has neutral,
happy, sad, tired, energetic, feminine and masculine, no old or young.

>>> src = MotionSource(None, quick=True)
>>> src.real, src.has("old"), src.has("tired")
(False, False, True)
>>> len(src.walks("sad")) == src.walker_actors * src.walker_trials
True
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from motion_core.errors import ParameterError
from motion_core.infrastructure.docs import fill_doc

#: thesis class -> Bandai style in dataset-1 and dataset-2 (None: not recorded there)
BANDAI_STYLES = {
    "neutral": ("normal", "normal"), "happy": ("happy", None), "sad": ("sad", None),
    "tired": ("tired", "exhausted"), "energetic": ("active", "active"), "feminine": ("feminine", "feminine"),
    "masculine": ("masculinity", "masculine"), "old": ("old", "elderly"), "young": ("childish", "youthful"),
}
DATASETS = ("dataset-1", "dataset-2")
WALKER_CLASSES = ("neutral", "happy", "sad", "tired", "energetic", "feminine", "masculine")


@fill_doc
class MotionSource:
    """Walks and gait cycles of the thesis's classes.

    Parameters
    ----------
    bandai : path or None
        The Bandai folder (holding ``dataset-1`` and ``dataset-2``); None for the walker.
    quick : bool
        Fewer walker walks (the quick run).
    """

    def __init__(self, bandai, *, quick: bool = False):
        self.bandai = None if bandai is None else Path(bandai)
        if self.bandai is not None and not any((self.bandai / d).is_dir() for d in DATASETS):
            raise ParameterError(f"--data: {self.bandai} holds neither dataset-1 nor dataset-2 (the Bandai "
                                 f"walks; see ../shared/data/README.md)")
        self.walker_actors = 2 if quick else 3
        self.walker_trials = 2
        self.walker_cycles = 4 if quick else 6

    @property
    def real(self) -> bool:
        return self.bandai is not None

    def label(self, dataset: str | None = None) -> str:
        """The data in words, for the page's 'data' column.

        Parameters
        ----------
        dataset : str, optional
            The Bandai data set named; both by default.
        """
        if not self.real:
            return "SYNTHETIC walker"
        which = dataset or "dataset-1/-2"
        return f"Bandai {which} (motion capture)"

    def style_name(self, cls: str, dataset: str = "dataset-1") -> str | None:
        """The Bandai style name of a class in a data set (None where that set did not record it).

        Parameters
        ----------
        %(cls_motion)s
        %(dataset_bandai)s

        Raises
        ------
        ParameterError
            If ``cls`` is not a class of :data:`BANDAI_STYLES`.
        """
        if cls not in BANDAI_STYLES:
            raise ParameterError(f"class must be one of {', '.join(BANDAI_STYLES)}; got {cls!r}")
        return BANDAI_STYLES[cls][DATASETS.index(dataset)]

    def has(self, cls: str, dataset: str = "dataset-1") -> bool:
        """Whether there are walks of the class (the walker has :data:`WALKER_CLASSES`).

        Parameters
        ----------
        %(cls_motion)s
        %(dataset_bandai)s
        """
        if not self.real:
            return cls in WALKER_CLASSES
        return bool(self.files(cls, dataset))

    def files(self, cls: str, dataset: str = "dataset-1") -> list[Path]:
        """The Bandai takes of a class (empty for the walker or a style not recorded).

        Parameters
        ----------
        %(cls_motion)s
        %(dataset_bandai)s
        """
        if not self.real:
            return []
        style = self.style_name(cls, dataset)
        if style is None:
            return []
        return sorted((self.bandai / dataset).glob(f"{dataset}_walk_{style}_*.bvh"))

    def walks(self, cls: str, dataset: str = "dataset-1", *, limit: int | None = None) -> list:
        """The class's walks: its Bandai takes read, or walker walks generated.

        Parameters
        ----------
        %(cls_motion)s
        %(dataset_bandai)s
        limit : int, optional
            At most this many Bandai takes (all by default; the walker's count is fixed).

        Raises
        ------
        ParameterError
            If the source has no walks of the class.
        """
        if not self.has(cls, dataset):
            raise ParameterError(f"{self.label(dataset)} has no {cls!r} walks")
        if self.real:
            key = (cls, tuple(str(f) for f in self.files(cls, dataset)[:limit]), ())
        else:
            key = (cls, (), (("style", cls), ("actors", self.walker_actors), ("trials", self.walker_trials),
                             ("cycles", self.walker_cycles), ("fps", 30.0)))
        return [w.copy() for w in _cached_walks(key)]

    def cycles(self, cls: str, limit: int, dataset: str = "dataset-1", *, order: str = "start") -> list:
        """Up to ``limit`` accepted treadmill cycles of the class, taken round-robin over
        its walks (:func:`studies.building.class_cycles`).

        Parameters
        ----------
        %(cls_motion)s
        limit : int
            At most this many cycles.
        %(dataset_bandai)s
        order : {"start", "middle"}, default "start"
            Each walk's cycles in time order, or from the middle outwards.
        """
        from studies.building import class_cycles

        return class_cycles(self.walks(cls, dataset), limit, order=order)

    def data_files(self, classes, datasets=DATASETS) -> list[Path]:
        """Every file the given classes read (for the manifest's hashes).

        Parameters
        ----------
        classes : iterable of str
            Classes of walks.
        datasets : iterable of str, default DATASETS
            The Bandai data sets.
        """
        return [f for d in datasets for c in classes for f in self.files(c, d)] if self.real else []


@lru_cache(maxsize=64)
def _cached_walks(key):
    """The walks of ``(class, files, walker options)``, read or generated once per process
    (parts share them; callers get copies)."""
    from studies.building import ClassSource, class_walks

    cls, files, walker = key
    return tuple(class_walks(ClassSource(cls, tuple(Path(f) for f in files), dict(walker) or None)))
