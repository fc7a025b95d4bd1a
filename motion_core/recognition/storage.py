"""Saving and loading a :class:`~motion_core.recognition.model.RecognitionModel` without
pickle: ``model.json`` (format, version, facts, parameters) beside ``arrays.npz``
(every array, read back with ``allow_pickle=False``).

Layout of ``arrays.npz``: the feature space's arrays under their own names
(``reference``, ``weights``, ``rotation_mask``, ``pca_mean``, ``components``,
``explained_variance_ratio``); network ``k`` of class ``c``'s ensemble under
``classifier/<c>/<k>/<field>``; the translator of theme ``t`` for rotation DOF ``d``
under ``translator/<t>/<d>/<field>``, with the fields of
:meth:`~motion_core.recognition.network.RBFNetwork.to_arrays`.

Loading checks everything before anything is used (:mod:`.saved_format`): the JSON
against a pydantic model, the archive's members against the JSON before they are
inflated.

Both files are written to temporary names, flushed to disk and renamed into place; a
folder that already holds a model is refused, so nothing is overwritten.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from ..errors import ParameterError
from .saved_format import FORMAT, NETWORK_FIELDS, VERSION, ModelError, read_arrays, read_model_json

__all__ = ["ModelError", "load_model", "save_model"]


def _durable_replace(tmp: Path, final: Path) -> None:
    with open(tmp, "rb+") as fh:
        os.fsync(fh.fileno())
    os.replace(tmp, final)


def check_model_folder(folder) -> Path:
    """``folder`` if a model may be saved there: new or empty (the output-folder rule of
    :mod:`motion_core.infrastructure.outputs`). A folder that holds a model is refused too: a saved
    model is an input of later predictions and translations, so it is never replaced.
    Call it before training, so that a refusal costs nothing.

    Parameters
    ----------
    folder : str or Path
        The folder the model is to be saved in (the command's ``-o``).

    Raises
    ------
    ParameterError
        If ``folder`` is a file, holds a model, holds other files, or holds a link out of it.
    """
    from motion_core.infrastructure.outputs import output_state

    folder = Path(folder)
    if output_state(folder, ours=lambda f: (f / "model.json").exists(), what="model",
                    marker="model.json") == "earlier":
        raise ParameterError(f"-o {folder} already holds a model (model.json); a saved model is never replaced: "
                             f"save into a new folder (nothing in {folder} was changed)")
    return folder


def save_model(model, folder) -> Path:
    """Write ``folder/model.json`` and ``folder/arrays.npz``; returns the JSON's path.

    Parameters
    ----------
    model : RecognitionModel
        A trained model (:func:`~motion_core.recognition.train_model`).
    folder : str or Path
        A new or empty folder (:func:`check_model_folder`); created if missing.

    Returns
    -------
    Path
        ``folder / "model.json"``.

    Raises
    ------
    ParameterError
        If ``folder`` is not new or empty (:func:`check_model_folder`).
    OSError
        If a file cannot be written.
    """
    folder = check_model_folder(folder)
    folder.mkdir(parents=True, exist_ok=True)
    arrays = dict(model.space.to_arrays())
    for c, nets in enumerate(model.classifier.networks_):
        for k, net in enumerate(nets):
            arrays.update({f"classifier/{c}/{k}/{f}": v for f, v in net.to_arrays().items()})
    for theme, tr in model.translators.items():
        for d, net in enumerate(tr.networks_):
            arrays.update({f"translator/{theme}/{d}/{f}": v for f, v in net.to_arrays().items()})
    facts = {"format": FORMAT, "version": VERSION, "neutral": model.neutral, "classes": list(model.classes),
             "themes": list(model.translators), "space": model.space.to_json(),
             "classifier": model.classifier.get_params(), "n_classifier_networks": len(model.classifier.networks_[0]),
             "translator": {t: tr.get_params() for t, tr in model.translators.items()},
             "translator_frames": {t: tr.n_frames_ for t, tr in model.translators.items()}, "facts": model.facts}
    tmp_npz = folder / "arrays.tmp.npz"
    np.savez(tmp_npz, **arrays)
    _durable_replace(tmp_npz, folder / "arrays.npz")
    tmp_json = folder / "model.json.tmp"
    tmp_json.write_text(json.dumps(facts, indent=1, default=_plain) + "\n", encoding="utf-8")
    _durable_replace(tmp_json, folder / "model.json")
    return folder / "model.json"


def _plain(value):
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"cannot store {type(value).__name__} in model.json")


def _network(arrays, prefix, params):
    from .network import RBFNetwork

    return RBFNetwork.from_arrays({f: arrays[f"{prefix}/{f}"] for f in NETWORK_FIELDS}, **params)


def load_model(folder):
    """The model saved in ``folder`` by :func:`save_model`.

    Parameters
    ----------
    folder : str or Path
        A folder :func:`save_model` wrote (``model.json`` and ``arrays.npz``).

    Returns
    -------
    RecognitionModel

    Raises
    ------
    ModelError
        (a :class:`~motion_core.errors.MotionFormatError`) naming the file and the key, if
        the folder has no ``model.json``, the JSON is unreadable, of another format or
        version, or breaks its schema, or the arrays are missing, damaged, of shapes the
        JSON does not imply, not finite, or would inflate past their shapes'
        size (:mod:`~motion_core.recognition.saved_format`); nothing is loaded first.
    """
    from .ensembles import RBFEnsembleClassifier, RBFTranslator
    from .features import FeatureSpace
    from .model import RecognitionModel

    folder = Path(folder)
    meta = read_model_json(folder)
    if not (folder / "arrays.npz").is_file():
        raise ModelError("missing: the model's arrays are not beside its model.json", folder / "arrays.npz")
    arrays = read_arrays(folder / "arrays.npz", meta)
    space = FeatureSpace.from_saved(meta.space.model_dump(), arrays)
    params = meta.classifier.model_dump()
    net_params = {k: params[k] for k in ("goal", "spread", "max_neurons", "selection")}
    clf = RBFEnsembleClassifier(**params)
    clf.classes_ = np.array(meta.classes)
    clf.networks_ = [[_network(arrays, f"classifier/{c}/{k}", net_params) for k in range(meta.n_classifier_networks)]
                     for c in range(len(meta.classes))]
    translators = {}
    for theme in meta.themes:
        params = meta.translator[theme].model_dump()
        tr = RBFTranslator(**params)
        tr.networks_ = [_network(arrays, f"translator/{theme}/{d}", params) for d in range(space.rotation_mask.sum())]
        tr.n_frames_ = tr.n_features_in_ = meta.translator_frames[theme]
        translators[theme] = tr
    return RecognitionModel(space, clf, translators, meta.neutral, meta.facts.model_dump())
