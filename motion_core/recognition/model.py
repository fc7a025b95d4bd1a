"""A trained recognition and translation system (Etemad 2014, Fig. 8.3): the feature
space, one classifier ensemble per class and one translation ensemble per theme.

:func:`train_model` fits it on a :class:`~motion_core.recognition.dataset.CycleSet`;
:meth:`RecognitionModel.recognise` scores the gait cycles of a walk;
:meth:`RecognitionModel.translate_walk` restyles a neutral walk. Models are saved
without pickle (:mod:`~motion_core.recognition.storage`).
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from .._checks import check_option
from ..errors import ParameterError, SegmentationError
from .ensembles import RBFEnsembleClassifier, RBFTranslator
from .features import FeatureSpace, fit_features


@dataclass(frozen=True)
class CycleScore:
    """One cycle's recognition: the winning class, and per class its ensemble's votes
    (PCs predicted best, Eq. 8.5) and summed error (Eq. 8.6).

    Attributes
    ----------
    index : int
        The cycle's position among the cycles scored.
    frames : tuple of int
        ``(start, stop)`` frames of the cycle in the clip it was cut from.
    theme : str
        The winning class.
    votes : dict of str to int
        Per class, the target PCs its ensemble predicted best.
    errors : dict of str to float
        Per class, its ensemble's error summed over the targets (PC coefficient units).
    """

    index: int
    frames: tuple
    theme: str
    votes: dict
    errors: dict

    def to_dict(self) -> dict:
        return {"cycle": self.index, "frames": list(self.frames), "theme": self.theme,
                "scores": {c: {"votes": int(self.votes[c]), "error": float(self.errors[c])} for c in self.votes}}


@dataclass(frozen=True)
class WalkRecognition:
    """A walk's cycles and its majority theme (ties broken by the error summed over
    the cycles).

    Attributes
    ----------
    theme : str
    cycles : tuple of CycleScore
    """

    theme: str
    cycles: tuple

    def to_dict(self) -> dict:
        return {"theme": self.theme, "cycles": [c.to_dict() for c in self.cycles]}


def majority(scores) -> str:
    """The most frequent cycle theme; among equally frequent ones the lowest summed
    error over all cycles.

    Parameters
    ----------
    scores : sequence of CycleScore
        At least one.

    Returns
    -------
    str

    Examples
    --------
    >>> a = CycleScore(0, (0, 30), "sad", {"sad": 5, "happy": 4}, {"sad": 2.0, "happy": 3.0})
    >>> b = CycleScore(1, (30, 60), "happy", {"sad": 4, "happy": 5}, {"sad": 2.5, "happy": 2.0})
    >>> majority([a, b])
    'sad'
    """
    counts = Counter(s.theme for s in scores)
    top = max(counts.values())
    tied = [t for t, n in counts.items() if n == top]
    return min(tied, key=lambda t: sum(s.errors[t] for s in scores))


@dataclass
class RecognitionModel:
    """The fitted system.

    Attributes
    ----------
    space : FeatureSpace
    classifier : RBFEnsembleClassifier
        Multi-class: one ensemble per class, neutral included.
    translators : dict of str to RBFTranslator
        One per theme, from neutral cycles to the theme's, on the rotation DOFs.
    neutral : str
    facts : dict
        What it was trained on (classes, cycles, takes, parameters).
    """

    space: FeatureSpace
    classifier: RBFEnsembleClassifier
    translators: dict
    neutral: str
    facts: dict = field(default_factory=dict)

    @property
    def classes(self) -> tuple:
        return tuple(str(c) for c in self.classifier.classes_)

    @property
    def themes(self) -> tuple:
        return tuple(self.translators)

    def score_cycles(self, cycles) -> list:
        """:class:`CycleScore` of each gait cycle (clips of the training skeleton).

        Parameters
        ----------
        cycles : iterable of MotionClip
            Gait cycles; ``metadata["frame_range"]`` (from :meth:`MotionClip.subclip`) gives
            their frames.

        Returns
        -------
        list of CycleScore
            Empty for no cycles.

        Raises
        ------
        ParameterError
            If a cycle has another skeleton than the model's.
        """
        cycles = list(cycles)
        if not cycles:
            return []
        v = self.classifier.vote(self.space.transform(cycles))
        return [CycleScore(k, tuple(c.metadata.get("frame_range", (0, c.n_frames))), self.classes[v.winner[k]],
                           dict(zip(self.classes, v.votes[k].tolist())),
                           dict(zip(self.classes, v.summed_error[k].tolist())))
                for k, c in enumerate(cycles)]

    def recognise(self, walk) -> WalkRecognition:
        """Every accepted gait cycle of ``walk`` scored, and the walk's majority theme.

        Parameters
        ----------
        walk : MotionClip
            A walk of the training skeleton; its cycles are found as
            :func:`motion_core.cycles.walk_cycles` finds them.

        Returns
        -------
        WalkRecognition

        Raises
        ------
        SegmentationError
            If the walk has no accepted gait cycle.
        ParameterError
            If the walk has another skeleton than the model's.
        """
        from ..cycles import walk_cycles

        cycles = walk_cycles(walk, order="start")
        if not cycles:
            raise SegmentationError(f"{walk.name}: no accepted gait cycle to recognise")
        scores = self.score_cycles(cycles)
        return WalkRecognition(majority(scores), tuple(scores))

    def translate_angles(self, angles, theme: str) -> np.ndarray:
        """Aligned neutral values (n, n_frames, n_dofs) -> the theme's version; only the
        rotation DOFs change (the position channels are returned as given).

        Parameters
        ----------
        angles : array_like, shape (n, n_frames, n_dofs)
            Neutral cycles aligned onto the model's reference.
        theme : str
            One of :attr:`themes`.

        Returns
        -------
        ndarray, shape (n, n_frames, n_dofs)

        Raises
        ------
        ParameterError
            If ``theme`` is not one of the model's or ``angles`` has another shape.
        """
        check_option("theme", theme, self.themes)
        out = np.array(angles, float, copy=True)
        mask = self.space.rotation_mask
        out[..., mask] = self.translators[theme].predict(out[..., mask])
        return out

    def translate_walk(self, walk, theme: str):
        """The walk restyled as ``theme``: every gait cycle from the first to the last
        accepted one aligned onto the reference, its rotations replaced by the
        translation ensemble's output (Eqs. 8.9-8.10), mapped back onto the cycle's own
        frames and heading; the position channels (the root path) stay the walk's.

        Parameters
        ----------
        walk : MotionClip
            A neutral walk of the training skeleton.
        theme : str
            One of :attr:`themes`.

        Returns
        -------
        MotionClip
            The frames from the first accepted cycle's start to the last one's closing frame
            (after trimming still ends), named ``<walk>_as_<theme>``;
            ``metadata["translated"]`` names the theme, the cycles and the model.

        Raises
        ------
        ParameterError
            If ``theme`` is not one of the model's or the walk has another skeleton.
        SegmentationError
            If the walk has no accepted gait cycle.
        """
        check_option("theme", theme, self.themes)
        return _translate_walk(self, walk, theme)

    def translate_cycle(self, cycle, theme: str):
        """One gait cycle (a treadmill cycle of the training skeleton, such as
        :func:`motion_core.cycles.walk_cycles` gives) restyled as ``theme`` on its own
        frames and heading, as :meth:`translate_walk` does for each cycle of a walk; its
        position channels stay the cycle's, so a looping cycle keeps looping.

        Parameters
        ----------
        cycle : MotionClip
            One gait cycle on the training skeleton, without global displacement.
        theme : str
            The style to translate to, one of :attr:`themes`.
        """
        check_option("theme", theme, self.themes)
        own = _styled_frames(self, [cycle], theme)[0]
        values = np.where(self.space.rotation_mask, own, cycle.values)
        meta = dict(cycle.metadata, translated={"theme": theme, "cycles": 1, "model": self.facts.get("name")})
        return cycle.with_values(values, name=f"{cycle.name}_as_{theme}", metadata=meta)


def _styled_frames(model, clips, theme) -> list:
    """Each cycle's values with its rotations translated towards ``theme``: aligned onto
    the reference, translated (Eqs. 8.9-8.10), brought back onto the cycle's frames."""
    aligned = model.space.align(clips)
    styled = model.translate_angles(aligned.warped, theme)
    return [_own_frames(model, clip, styled[k], aligned.results[k].frame_map) for k, clip in enumerate(clips)]


def _translate_walk(model, walk, theme):
    from ..cycles import extract_cycle, segment_cycles
    from ..preparation import remove_global_displacement, trim_idle

    trimmed = trim_idle(walk)
    treadmill = remove_global_displacement(trimmed)
    found = segment_cycles(treadmill)
    accepted = [k for k, c in enumerate(found) if c.accepted]
    if not accepted:
        raise SegmentationError(f"{walk.name}: no accepted gait cycle to translate")
    span = found[accepted[0]:accepted[-1] + 1]
    clips = [extract_cycle(treadmill, c) for c in span]
    first, end = span[0].start, span[-1].stop
    values = trimmed.values[first:end].copy()
    mask = model.space.rotation_mask
    for k, (cycle, clip, own) in enumerate(zip(span, clips, _styled_frames(model, clips, theme))):
        stop = span[k + 1].start if k + 1 < len(span) else end
        phase = (np.arange(cycle.start, stop) - cycle.start) % clip.n_frames
        values[cycle.start - first:stop - first, mask] = own[phase][:, mask]
    sub = trimmed.subclip(first, end)
    meta = dict(sub.metadata, translated={"theme": theme, "cycles": len(span), "model": model.facts.get("name")})
    return sub.with_values(values, name=f"{walk.name}_as_{theme}", metadata=meta)


def _own_frames(model, clip, styled, frame_map):
    """Styled values on the reference's time axis brought back onto the cycle's frames
    (through CoTW's frame map) and turned back to the cycle's own heading."""
    from ..heading import face, turn

    ref_time = np.interp(np.arange(clip.n_frames), frame_map, np.arange(len(frame_map)))
    back = np.stack([np.interp(ref_time, np.arange(len(styled)), styled[:, d]) for d in range(styled.shape[1])],
                    axis=1)
    target = model.space.heading_deg
    if target is None:
        return back
    faced = face(clip, target)
    if faced is clip:  # already within face()'s tolerance: it did not turn
        return back
    turned = faced.with_values(np.where(model.space.rotation_mask, back, faced.values))
    return turn(turned, clip.metadata.get("turned_deg", 0.0) - faced.metadata["turned_deg"]).values


def train_model(cycle_set, *, n_pcs: int = 10, classifier: dict | None = None, translator: dict | None = None,
                name: str = "model") -> RecognitionModel:
    """Fit the feature space on every cycle, the multi-class ensembles on every class
    and one translator per theme.

    Translation pairs: the ``j``-th neutral cycle with the ``j``-th cycle of the theme
    (cycles in set order, taken in turn from the takes), as many pairs as the smaller
    class has cycles; the thesis does not say how it paired its sequences.

    Parameters
    ----------
    cycle_set : CycleSet
        The labelled gait cycles (clips, their classes and takes, the neutral class).
    n_pcs : int
        PCs of the feature space (PC 1 the ensembles' input).
    classifier : dict, optional
        Parameters of :class:`RBFEnsembleClassifier` other than ``n_pcs``.
    translator : dict, optional
        Parameters of :class:`RBFTranslator`.
    name : str
        The model's name, kept in ``facts``.

    Returns
    -------
    RecognitionModel

    Raises
    ------
    ParameterError
        If the features cannot be fitted (too few cycles, ``n_pcs`` out of range) or a
        parameter of the ensembles is invalid.
    """
    fitted = fit_features(cycle_set.clips, n_pcs=n_pcs)
    labels = cycle_set.label_array
    clf = RBFEnsembleClassifier(n_pcs=n_pcs, **(classifier or {})).fit(fitted.pcs, labels)
    mask = fitted.space.rotation_mask
    neutral_rows = cycle_set.indices([cycle_set.neutral])
    translators = {}
    for theme in cycle_set.themes:
        rows = cycle_set.indices([theme])
        k = min(len(rows), len(neutral_rows))
        if k < 1:
            raise ParameterError(f"theme {theme!r} has no cycles to pair with the neutral ones")
        translators[theme] = RBFTranslator(**(translator or {})).fit(fitted.angles[neutral_rows[:k]][..., mask],
                                                                     fitted.angles[rows[:k]][..., mask])
    facts = {"name": name, "classes": list(cycle_set.classes), "counts": cycle_set.counts(), "n_pcs": n_pcs,
             "classifier": clf.get_params(), "translator": RBFTranslator(**(translator or {})).get_params(),
             "sources": sorted(set(cycle_set.sources))}
    return RecognitionModel(fitted.space, clf, translators, cycle_set.neutral, facts)
