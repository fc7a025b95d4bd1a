"""The thesis's baseline classifiers (Etemad 2014, 8.5.1-8.5.2, Table 8.1), from
scikit-learn, on the same features as the RBF ensembles (a cycle's PC trajectories,
flattened).

* 1-NN with Euclidean, city-block, cosine and correlation distance (Eqs. 8.12-8.15;
  brute-force search, which every one of those metrics allows);
* SVM (``SVC``, C = 1) with a linear kernel, polynomial kernels of degree 2 and 3
  (``(gamma <u, v> + 1)^d``, the inhomogeneous form of MATLAB's ``svmtrain``
  polynomial kernel, Eq. 8.16) and a Gaussian kernel (Eq. 8.17); ``gamma="scale"``
  (``1 / (n_features var(X))``), scikit-learn's default, since the thesis gives none.
"""
from __future__ import annotations

from .._checks import check_option

#: (family, parameter) -> scikit-learn constructor name and keyword arguments.
BASELINES = {
    ("KNN", "Euclidean"): ("KNeighborsClassifier", {"n_neighbors": 1, "metric": "euclidean", "algorithm": "brute"}),
    ("KNN", "City block"): ("KNeighborsClassifier", {"n_neighbors": 1, "metric": "cityblock", "algorithm": "brute"}),
    ("KNN", "Cosine"): ("KNeighborsClassifier", {"n_neighbors": 1, "metric": "cosine", "algorithm": "brute"}),
    ("KNN", "Correlation"): ("KNeighborsClassifier", {"n_neighbors": 1, "metric": "correlation",
                                                     "algorithm": "brute"}),
    ("SVM", "Linear"): ("SVC", {"kernel": "linear"}),
    ("SVM", "Quadratic"): ("SVC", {"kernel": "poly", "degree": 2, "coef0": 1.0, "gamma": "scale"}),
    ("SVM", "Cubic"): ("SVC", {"kernel": "poly", "degree": 3, "coef0": 1.0, "gamma": "scale"}),
    ("SVM", "GRBF"): ("SVC", {"kernel": "rbf", "gamma": "scale"}),
}


def make_baseline(family: str, parameter: str):
    """A fresh scikit-learn classifier for one row of Table 8.1.

    Parameters
    ----------
    family : {"KNN", "SVM"}
        KNN: k nearest neighbours; SVM: a support vector machine (the two baselines of Table
        8.1).
    parameter : str
        For KNN the distance (``"Euclidean"``, ``"City block"``, ``"Cosine"``,
        ``"Correlation"``), for SVM the kernel (``"Linear"``, ``"Quadratic"``,
        ``"Cubic"``, ``"GRBF"``).

    Returns
    -------
    sklearn.neighbors.KNeighborsClassifier or sklearn.svm.SVC
        Unfitted, configured as :data:`BASELINES` says.

    Raises
    ------
    ParameterError
        If ``family`` or ``parameter`` is not one of the table's.

    See Also
    --------
    motion_core.recognition.ensembles.RBFEnsembleClassifier : The RBF ensemble these are compared with.

    References
    ----------
    .. [1] Etemad 2014, sections 8.5.1-8.5.2, eqs. (8.12)-(8.17), Table 8.1: S. A.
       Etemad, *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> make_baseline("KNN", "Cosine")
    KNeighborsClassifier(algorithm='brute', metric='cosine', n_neighbors=1)
    """
    check_option("family", family, sorted({f for f, _ in BASELINES}))
    check_option("parameter", parameter, [p for f, p in BASELINES if f == family])
    from sklearn.neighbors import KNeighborsClassifier
    from sklearn.svm import SVC

    name, kwargs = BASELINES[(family, parameter)]
    return {"KNeighborsClassifier": KNeighborsClassifier, "SVC": SVC}[name](**kwargs)


def flat_features(pcs):
    """A cycle's PC trajectories as one vector: (n_samples, n_frames, n_pcs) ->
    (n_samples, n_frames * n_pcs).

    Parameters
    ----------
    pcs : ndarray, shape (n_samples, n_frames, n_pcs)
        Each cycle's trajectories of its principal components.

    Returns
    -------
    ndarray, shape (n_samples, n_frames * n_pcs)
        Frame-major: the PCs of frame 0, then of frame 1, ...
    """
    return pcs.reshape(pcs.shape[0], -1)
