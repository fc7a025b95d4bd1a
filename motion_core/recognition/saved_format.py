"""What a saved recognition model must be before any of it is used: ``model.json``
validated by a pydantic model (unknown keys refused at every depth, types strict, the
keys consistent with one another), and ``arrays.npz`` checked member by member BEFORE it
is inflated.

A ``.npz`` is a zip archive of ``.npy`` files, and a zip member may inflate a thousand
times (a 2.5 MB member can hold a 2.3 GB array). So the archive's directory is read
first: the members must be exactly the arrays the JSON implies; each member's ``.npy``
header is read (a few hundred bytes) and its shape and type checked against the JSON
(frames, DOFs, PCs, classes, themes, at most ``max_neurons`` neurons); its size in the zip
directory must be exactly what that shape takes; and all members together may inflate
to at most :data:`MAX_INFLATED_BYTES`, and to at most :data:`MAX_INFLATE_RATIO` times the
archive's size once past :data:`RATIO_FLOOR_BYTES` (some shapes, such as the explained
variance's, are not fixed by the JSON, and many members within their bounds add up to
gigabytes). Only then are the arrays read, with
``allow_pickle=False`` (zipfile never inflates past the size the directory gives), and
their values checked: finite, spreads > 0, a rotation mask that selects the PCA's DOFs.

Every failure is one :class:`ModelError` naming the file and the key.
"""
from __future__ import annotations

import math
import zipfile
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, model_validator

from ..errors import ConfigError, MotionFormatError
from ..infrastructure.schema import ConfigModel, Int, Str, validate_config

FORMAT = "affectlab-recognition-model"
VERSION = 1
NETWORK_FIELDS = ("centers", "coef", "intercept", "selected", "learning_curve", "spread", "single_output")
SPACE_FIELDS = ("reference", "weights", "rotation_mask", "pca_mean", "components", "explained_variance_ratio")

#: a model.json larger than this is not one affectlab wrote (a few hundred kilobytes at most)
MAX_JSON_BYTES = 16 << 20
#: the most frames a reference cycle may have (a gait cycle at 1000 fps lasts ~1000)
MAX_FRAMES = 20_000
#: the most DOFs a skeleton may have
MAX_DOFS = 5_000
#: the .npy header numpy itself accepts at most
MAX_HEADER = 10_000
#: the most all of arrays.npz may inflate to (a model affectlab trains on a study's cycles
#: takes a few megabytes; the largest shapes the JSON allows would take far more)
MAX_INFLATED_BYTES = 512 << 20
#: trained float64 arrays compress about 1.1 times; zeros (a zip bomb) about 1000 times
MAX_INFLATE_RATIO = 50
#: below this total the ratio is not checked (small arrays of zeros compress well too)
RATIO_FLOOR_BYTES = 16 << 20


class ModelError(MotionFormatError):
    """A saved recognition model (``model.json``, ``arrays.npz``) is missing, damaged or
    inconsistent; the message names the file and the key."""


FiniteFloat = Annotated[float, Field(strict=True, allow_inf_nan=False)]
Spread = Literal["median"] | Annotated[float, Field(strict=True, gt=0, allow_inf_nan=False)]


class NetworkParams(ConfigModel):
    """An RBF network's parameters as ``get_params`` gives them."""

    goal: Annotated[float, Field(strict=True, ge=0, allow_inf_nan=False)]
    spread: Spread
    max_neurons: Annotated[int, Field(strict=True, ge=1)] | None
    selection: Literal["newrb", "residual"]


class ClassifierParams(NetworkParams):
    n_pcs: Annotated[int, Field(strict=True, ge=2, le=1000)]


class SpaceFacts(ConfigModel):
    dof_names: Annotated[list[Str], Field(min_length=1, max_length=MAX_DOFS)]
    heading_deg: FiniteFloat | None
    segment_length: Annotated[int, Field(strict=True, ge=1)]
    slack: Annotated[int, Field(strict=True, ge=0)]


class ClassCount(ConfigModel):
    cycles: Annotated[int, Field(strict=True, ge=1)]
    takes: Annotated[int, Field(strict=True, ge=1)]


class TrainingFacts(ConfigModel):
    """What the model was trained on (``RecognitionModel.facts``)."""

    name: Str
    classes: list[Str]
    counts: dict[Str, ClassCount]
    n_pcs: Int
    classifier: ClassifierParams
    translator: NetworkParams
    sources: list[Str]


class ModelFile(ConfigModel):
    """``model.json`` of a saved recognition model (format version 1)."""

    format: Literal["affectlab-recognition-model"]
    version: Literal[1]
    neutral: Str
    classes: Annotated[list[Str], Field(min_length=2)]
    themes: Annotated[list[Str], Field(min_length=1)]
    space: SpaceFacts
    classifier: ClassifierParams
    n_classifier_networks: Annotated[int, Field(strict=True, ge=1)]
    translator: dict[Str, NetworkParams]
    translator_frames: dict[Str, Annotated[int, Field(strict=True, ge=2, le=MAX_FRAMES)]]
    facts: TrainingFacts

    @model_validator(mode="after")
    def _consistent(self):
        if len(set(self.classes)) != len(self.classes):
            raise ValueError("classes: a class is listed twice")
        if self.neutral not in self.classes:
            raise ValueError(f"neutral: {self.neutral!r} is not one of the classes {self.classes}")
        stray = [t for t in self.themes if t not in self.classes or t == self.neutral]
        if stray or len(set(self.themes)) != len(self.themes):
            raise ValueError(f"themes: must be distinct classes other than the neutral one; got {self.themes}")
        for key in ("translator", "translator_frames"):
            if sorted(getattr(self, key)) != sorted(self.themes):
                raise ValueError(f"{key}: must have one entry per theme {self.themes}; got "
                                 f"{sorted(getattr(self, key))}")
        if self.n_classifier_networks != self.classifier.n_pcs - 1:
            raise ValueError(f"n_classifier_networks: must be classifier.n_pcs - 1 = {self.classifier.n_pcs - 1}")
        missing = [c for c in self.classes if c not in self.facts.counts]
        if missing:
            raise ValueError(f"facts.counts: no count for class {missing[0]!r}")
        return self


def read_model_json(folder: Path) -> ModelFile:
    """``folder/model.json`` read and validated.

    Parameters
    ----------
    folder : Path
        A model folder, as :func:`motion_core.recognition.storage.save_model` wrote it.

    Raises
    ------
    ModelError
        If the file is missing, too large, not JSON, of another format or version, or
        breaks :class:`ModelFile` (naming the key).
    """
    import json

    path = folder / "model.json"
    if not path.is_file():
        raise ModelError("no model.json: not a model folder (make one with 'affectlab recognition train')", folder)
    try:
        if path.stat().st_size > MAX_JSON_BYTES:
            raise ModelError(f"larger than {MAX_JSON_BYTES >> 20} MB: not a model.json affectlab wrote", path)
        facts = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise ModelError(f"cannot read the model: {exc}", path) from None
    if not isinstance(facts, dict) or facts.get("format") != FORMAT:
        raise ModelError(f"not an affectlab recognition model (format {facts.get('format')!r})"
                         if isinstance(facts, dict) else "not an affectlab recognition model", path)
    if facts.get("version") != VERSION:
        raise ModelError(f"model format version {facts.get('version')!r}; this affectlab reads version {VERSION}",
                         path)
    try:
        return validate_config(ModelFile, facts, source=path)
    except ConfigError as exc:
        raise ModelError(exc.reason, path) from None


# -- arrays.npz ----------------------------------------------------------------------------
def _header(zf: zipfile.ZipFile, info: zipfile.ZipInfo, key: str, path: Path):
    """``(shape, dtype, header_bytes)`` of one ``.npy`` member, reading only its header."""
    from numpy.lib import format as npy

    try:
        with zf.open(info) as fh:
            version = npy.read_magic(fh)
            if version not in ((1, 0), (2, 0)):
                raise ValueError(f"format version {version[0]}.{version[1]}, which affectlab does not write")
            read = npy.read_array_header_1_0 if version == (1, 0) else npy.read_array_header_2_0
            shape, fortran, dtype = read(fh, max_header_size=MAX_HEADER)
            offset = fh.tell()
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise ModelError(f"{key}: not a readable .npy array ({exc})", path) from None
    if dtype.hasobject or fortran:
        raise ModelError(f"{key}: holds Python objects or a Fortran-ordered array; not written by affectlab", path)
    return tuple(shape), dtype, offset


class _Expected:
    """The arrays the JSON implies: key -> (kind, shape with None for a free size)."""

    def __init__(self, meta: ModelFile, frames: int, rotations: int):
        d, pcs = len(meta.space.dof_names), meta.classifier.n_pcs
        self.shapes = {"reference": ("f", (frames, d)), "weights": ("f", (d,)), "rotation_mask": ("b", (d,)),
                       "pca_mean": ("f", (rotations,)), "components": ("f", (pcs, rotations)),
                       "explained_variance_ratio": ("f", (None,))}
        self.neurons = {}
        for c, name in enumerate(meta.classes):
            for k in range(meta.n_classifier_networks):
                self._network(f"classifier/{c}/{k}", frames, meta.classifier, meta.facts.counts[name].cycles)
        for theme in meta.themes:
            pairs = min(meta.facts.counts[theme].cycles, meta.facts.counts[meta.neutral].cycles)
            for dof in range(rotations):
                self._network(f"translator/{theme}/{dof}", meta.translator_frames[theme], meta.translator[theme],
                              pairs)

    def _network(self, prefix, frames, params, samples):
        # never more neurons than training inputs, nor than max_neurons
        self.neurons[prefix] = min(samples, params.max_neurons or samples)
        for field, kind, shape in (("centers", "f", ("N", frames)), ("coef", "f", ("N", frames)),
                                   ("intercept", "f", (frames,)), ("selected", "i", ("N",)),
                                   ("learning_curve", "f", ("N+1",)), ("spread", "f", ()),
                                   ("single_output", "b", ())):
            self.shapes[f"{prefix}/{field}"] = (kind, shape)

    def check(self, key, shape, dtype, neurons: dict, path):
        kind, want = self.shapes[key]
        n = neurons.get(key.rsplit("/", 1)[0])  # the centres, checked first, fix a network's neurons
        want = tuple(n if w == "N" else (None if n is None else n + 1) if w == "N+1" else w for w in want)
        ok_kind = {"f": dtype.kind == "f" and dtype.itemsize == 8, "b": dtype.kind == "b",
                   "i": dtype.kind in "iu" and dtype.itemsize <= 8}[kind]
        if not ok_kind:
            raise ModelError(f"{key}: must be an array of {dict(f='float64', b='bool', i='integers')[kind]}; got "
                             f"{dtype}", path)
        if len(shape) != len(want) or any(w is not None and s != w for s, w in zip(shape, want)):
            shown = "(" + ", ".join("any" if w is None else str(w) for w in want) + ("," if len(want) == 1 else "") + ")"
            raise ModelError(f"{key}: must have shape {shown} as model.json implies; got {shape}", path)


def _sizes(zf: zipfile.ZipFile, meta: ModelFile, path: Path) -> dict:
    """The members' headers checked against the JSON; returns ``{key: ZipInfo}``."""
    infos = {}
    for info in zf.infolist():
        if not info.filename.endswith(".npy"):
            raise ModelError(f"{info.filename!r}: not an array (.npy); not written by affectlab", path)
        infos[info.filename[:-4]] = info
    heads = {}
    for key in ("reference", "pca_mean"):  # they fix the frames and the rotation DOFs
        if key not in infos:
            raise ModelError(f"{key}: missing", path)
        heads[key] = _header(zf, infos[key], key, path)
    frames_shape, rot_shape = heads["reference"][0], heads["pca_mean"][0]
    if len(frames_shape) != 2 or not 2 <= frames_shape[0] <= MAX_FRAMES:
        raise ModelError(f"reference: must have shape (frames, {len(meta.space.dof_names)}) with 2 to {MAX_FRAMES} "
                         f"frames; got {frames_shape}", path)
    if len(rot_shape) != 1 or not 1 <= rot_shape[0] <= len(meta.space.dof_names):
        raise ModelError(f"pca_mean: must have shape (rotation DOFs,) with at most {len(meta.space.dof_names)}; got "
                         f"{rot_shape}", path)
    expected = _Expected(meta, frames_shape[0], rot_shape[0])
    missing = [k for k in expected.shapes if k not in infos]
    extra = [k for k in infos if k not in expected.shapes]
    if missing or extra:
        what = f"missing array {missing[0]!r}" if missing else f"unexpected array {extra[0]!r}"
        raise ModelError(f"{what} ({len(missing)} missing, {len(extra)} unexpected for the classes, themes and "
                         f"networks model.json gives)", path)
    neurons = {}
    for key in sorted(infos, key=lambda k: not k.endswith("/centers")):  # the centres first: they give N
        shape, dtype, offset = heads.get(key) or _header(zf, infos[key], key, path)
        if key.endswith("/centers"):
            prefix = key.rsplit("/", 1)[0]
            if len(shape) == 2 and not 1 <= shape[0] <= expected.neurons[prefix]:
                raise ModelError(f"{key}: {shape[0]} neurons; the network may have 1 to {expected.neurons[prefix]} "
                                 f"(its max_neurons and training cycles in model.json)", path)
            neurons[prefix] = shape[0] if shape else None
        expected.check(key, shape, dtype, neurons, path)
        size = offset + math.prod(shape) * dtype.itemsize
        if infos[key].file_size != size:
            raise ModelError(f"{key}: the archive says it inflates to {infos[key].file_size} bytes; its shape "
                             f"{shape} takes {size}", path)
    _total_size(infos.values(), path)
    return infos


def _total_size(infos, path: Path) -> None:
    """Refuse an archive whose members together would inflate past the caps, from the
    sizes its directory gives (zipfile never inflates a member past its given size)."""
    total = sum(info.file_size for info in infos)
    archive = path.stat().st_size
    if total > MAX_INFLATED_BYTES:
        raise ModelError(f"the arrays would inflate to {total} bytes in all; a model may take at most "
                         f"{MAX_INFLATED_BYTES} ({MAX_INFLATED_BYTES >> 20} MiB)", path)
    if total > RATIO_FLOOR_BYTES and total > MAX_INFLATE_RATIO * archive:
        raise ModelError(f"the arrays would inflate to {total} bytes in all, {total // max(archive, 1)} times the "
                         f"archive's {archive}; trained arrays compress at most {MAX_INFLATE_RATIO} times", path)


def read_arrays(path: Path, meta: ModelFile) -> dict:
    """Every array of ``arrays.npz``, checked (see the module docstring) before and after
    it is read.

    Parameters
    ----------
    path : Path
        The model folder's ``arrays.npz``.
    meta : ModelFile
        The folder's ``model.json``, read (:func:`read_model_json`): the arrays' expected
        keys, shapes and sizes.

    Raises
    ------
    ModelError
        Naming the file and the array's key.
    """
    try:
        with zipfile.ZipFile(path) as zf:
            _sizes(zf, meta, path)
    except (OSError, EOFError, zipfile.BadZipFile, zipfile.LargeZipFile) as exc:
        raise ModelError(f"not a readable .npz archive ({type(exc).__name__}: {exc})", path) from None
    try:
        with np.load(path, allow_pickle=False) as npz:
            arrays = {k: npz[k] for k in npz.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise ModelError(f"damaged array data ({type(exc).__name__}: {exc})", path) from None
    _check_values(arrays, path)
    return arrays


def _check_values(arrays: dict, path: Path) -> None:
    for key, value in arrays.items():
        if value.dtype.kind == "f" and not np.all(np.isfinite(value)):
            raise ModelError(f"{key}: holds a value that is not finite (NaN or infinite)", path)
        if key.endswith("/spread") and not float(value) > 0:
            raise ModelError(f"{key}: the spread must be > 0; got {float(value)!r}", path)
        if key.endswith("/learning_curve") and np.any(value < 0):
            raise ModelError(f"{key}: a mean squared error below 0", path)
    mask = arrays["rotation_mask"]
    if int(mask.sum()) != arrays["pca_mean"].shape[0]:
        raise ModelError(f"rotation_mask: selects {int(mask.sum())} DOFs; pca_mean has "
                         f"{arrays['pca_mean'].shape[0]}", path)
