"""Pre-processing for recognition (Etemad 2014, 8.2): one time axis, then PCA.

Cycles are turned to one heading, their angles moved by whole turns to the reference's
and CoTW-aligned to one reference chosen by Eq. 4.9 (:mod:`motion_core.alignment`), so
every cycle becomes ``(n_frames, n_dofs)`` on the reference's time axis. PCA
(scikit-learn) is fitted on the frames of the cycles' rotation channels: the root
translation (and any other position channel, such as Bandai's constant bone offsets) is
left out, since metres and degrees do not mix (8.2). A cycle's features are then its
PC coefficient trajectories, ``(n_frames, n_pcs)``.

The thesis's Eqs. 8.1-8.4 centre each sequence on its own and write the covariance
across frames; a PCA common to all cycles, fitted on their stacked frames, is what
lets Fig. 8.2 put two sequences in one PC subspace, and is what is done here.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from .._checks import check_int
from ..errors import ParameterError


def _quiet_align(fn, *args, **kwargs):
    """Alignment with CoTW's warning about DOFs constant in a segment silenced: still
    fingers and constant bone offsets are expected in motion capture."""
    from ..warping.cotw import ZeroVarianceWarning

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ZeroVarianceWarning)
        return fn(*args, **kwargs)


@dataclass(frozen=True)
class FeatureSpace:
    """A fitted reference and PCA.

    Attributes
    ----------
    dof_names : tuple of str
    reference : ndarray, shape (n_frames, n_dofs)
        The reference cycle, turned to ``heading_deg`` and unwrapped (degrees, skeleton
        units).
    heading_deg : float or None
    weights : ndarray, shape (n_dofs,)
        CoTW's per-DOF weights.
    segment_length, slack : int
        CoTW's parameters.
    rotation_mask : ndarray of bool, shape (n_dofs,)
        The DOFs the PCA sees.
    pca_mean : ndarray, shape (n_rotation_dofs,)
    components : ndarray, shape (n_pcs, n_rotation_dofs)
    explained_variance_ratio : ndarray, shape (n_all_components,)
        Of every component of the fitted PCA, not only the kept ones (Fig. 8.1).
    """

    dof_names: tuple
    reference: np.ndarray
    heading_deg: float | None
    weights: np.ndarray
    segment_length: int
    slack: int
    rotation_mask: np.ndarray
    pca_mean: np.ndarray
    components: np.ndarray
    explained_variance_ratio: np.ndarray

    @property
    def n_frames(self) -> int:
        return self.reference.shape[0]

    @property
    def n_pcs(self) -> int:
        return self.components.shape[0]

    def align(self, clips):
        """The clips CoTW-aligned onto the reference (an :class:`AlignedSet`).

        Parameters
        ----------
        clips : iterable of MotionClip
            Cycles of the skeleton the space was fitted on; they are turned to
            ``heading_deg`` and matched to the reference's whole turns first.

        Returns
        -------
        AlignedSet
            ``warped`` of shape (n_clips, n_frames, n_dofs).

        Raises
        ------
        ParameterError
            If a clip has other DOFs than the space.
        """
        from ..alignment import align_onto

        clips = list(clips)
        for c in clips:
            if tuple(c.dof_names) != tuple(self.dof_names):
                raise ParameterError(f"clip {c.name!r} has another skeleton ({c.n_dofs} DOFs) than the "
                                     f"features were fitted on ({len(self.dof_names)} DOFs)")
        return _quiet_align(align_onto, clips, self.reference, weights=self.weights,
                            segment_length=self.segment_length, slack=self.slack, heading_deg=self.heading_deg)

    def angles(self, clips) -> np.ndarray:
        """Aligned values of ``clips``, shape (n_clips, n_frames, n_dofs).

        Parameters
        ----------
        clips : iterable of MotionClip
            Gait cycles of the training skeleton, each resampled to the space's frame count.

        Returns
        -------
        ndarray, shape (n_clips, n_frames, n_dofs)
            Degrees and skeleton units.

        Raises
        ------
        ParameterError
            As :meth:`align`.
        """
        return self.align(clips).warped

    def project(self, angles) -> np.ndarray:
        """PC coefficient trajectories of aligned values: (n, n_frames, n_dofs) ->
        (n, n_frames, n_pcs).

        Parameters
        ----------
        angles : array_like, shape (n, n_frames, n_dofs)
            Aligned values (:meth:`angles`); only the rotation DOFs are used.

        Returns
        -------
        ndarray, shape (n, n_frames, n_pcs)
        """
        angles = np.asarray(angles, float)
        return (angles[..., self.rotation_mask] - self.pca_mean) @ self.components.T

    def transform(self, clips) -> np.ndarray:
        """``project(angles(clips))``.

        Parameters
        ----------
        clips : iterable of MotionClip
            Gait cycles of the training skeleton, each resampled to the space's frame count.

        Returns
        -------
        ndarray, shape (n_clips, n_frames, n_pcs)

        Raises
        ------
        ParameterError
            As :meth:`align`.
        """
        return self.project(self.angles(clips))

    def to_arrays(self) -> dict:
        return {"reference": self.reference, "weights": self.weights, "rotation_mask": self.rotation_mask,
                "pca_mean": self.pca_mean, "components": self.components,
                "explained_variance_ratio": self.explained_variance_ratio}

    def to_json(self) -> dict:
        return {"dof_names": list(self.dof_names), "heading_deg": self.heading_deg,
                "segment_length": self.segment_length, "slack": self.slack}

    @classmethod
    def from_saved(cls, facts: dict, arrays) -> "FeatureSpace":
        """A space from what :meth:`to_json` and :meth:`to_arrays` gave.

        Parameters
        ----------
        facts : dict
            :meth:`to_json`'s mapping.
        arrays : mapping of str to ndarray
            :meth:`to_arrays`'s arrays (an open ``.npz``, say).

        Returns
        -------
        FeatureSpace

        Raises
        ------
        KeyError
            If an entry is missing.
        """
        return cls(tuple(facts["dof_names"]), np.asarray(arrays["reference"], float),
                   None if facts["heading_deg"] is None else float(facts["heading_deg"]),
                   np.asarray(arrays["weights"], float), int(facts["segment_length"]), int(facts["slack"]),
                   np.asarray(arrays["rotation_mask"], bool), np.asarray(arrays["pca_mean"], float),
                   np.asarray(arrays["components"], float), np.asarray(arrays["explained_variance_ratio"], float))


@dataclass(frozen=True)
class FittedFeatures:
    """A feature space and the features of the cycles it was fitted on.

    ``angles``: (n_cycles, n_frames, n_dofs); ``pcs``: (n_cycles, n_frames, n_pcs).

    Attributes
    ----------
    space : FeatureSpace
    angles : ndarray, shape (n_cycles, n_frames, n_dofs)
        The cycles aligned onto the reference.
    pcs : ndarray, shape (n_cycles, n_frames, n_pcs)
        Their PC coefficient trajectories.
    """

    space: FeatureSpace
    angles: np.ndarray
    pcs: np.ndarray


def fit_features(clips, *, n_pcs: int = 10, weights="full") -> FittedFeatures:
    """Choose the reference among ``clips`` (Eq. 4.9), align them to it and fit the PCA
    on their rotation channels.

    Parameters
    ----------
    clips : sequence of MotionClip
        Gait cycles of one skeleton (at least two).
    n_pcs : int
        Components kept (the thesis uses PC 1 to PC 10); at most the number of rotation
        DOFs and of frames in all.
    weights : str or array_like
        CoTW weights (:func:`motion_core.alignment.align_cycles`).

    Returns
    -------
    FittedFeatures

    Raises
    ------
    ParameterError
        If fewer than two clips are given, ``n_pcs`` is out of range, or the clips cannot
        be aligned (other skeletons, CoTW parameters that do not fit).
    SkeletonError
        If a weight preset is asked for a skeleton whose family is unknown.
    """
    from sklearn.decomposition import PCA

    from ..alignment import align_cycles
    from ..warping import weight_preset

    clips = list(clips)
    if len(clips) < 2:
        raise ParameterError(f"fitting features needs at least two cycles; got {len(clips)}")
    sk = clips[0].skeleton
    u = weight_preset(sk, weights) if isinstance(weights, str) else np.asarray(weights, float)
    aligned = _quiet_align(align_cycles, clips, weights=u)
    angles = aligned.aligned.warped
    frames = angles[..., sk.rotation_mask].reshape(-1, int(sk.rotation_mask.sum()))
    n_pcs = check_int("n_pcs", n_pcs, minimum=1, maximum=min(frames.shape))
    pca = PCA(svd_solver="full").fit(frames)
    space = FeatureSpace(tuple(sk.dof_names), aligned.aligned.reference.reference.copy(), aligned.heading_deg, u,
                         aligned.segment_length, aligned.slack, sk.rotation_mask.copy(), pca.mean_.copy(),
                         pca.components_[:n_pcs].copy(), pca.explained_variance_ratio_.copy())
    return FittedFeatures(space, angles, space.project(angles))
