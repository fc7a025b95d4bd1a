"""Saved recognition models (issue 20): every damage of model.json or arrays.npz is one
line naming the file and the key, exit status 2, through `recognition predict` and
`recognition translate`; a compressed array that would inflate to gigabytes is refused
before it is inflated."""
import json
import shutil
import struct
import time
import zipfile
import zlib

import numpy as np
import pytest

from motion_core import generate_walk, write_walk
from motion_core.recognition import cycle_set_from_walks, save_model, train_model
from studies.cli import main

STYLES = ("neutral", "happy", "sad")


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    """A real model trained on SYNTHETIC walker walks, and a walk to recognise."""
    base = tmp_path_factory.mktemp("saved")
    walks = {s: [generate_walk(s, actor_index=a, trial=1, cycles=4, fps=30) for a in (1, 2)] for s in STYLES}
    model = train_model(cycle_set_from_walks(walks, cycles_per_class=6), n_pcs=4, classifier={"max_neurons": 4},
                        translator={"max_neurons": 4}, name="tiny")
    save_model(model, base / "model")
    write_walk(generate_walk("neutral", actor_index=3, trial=1, cycles=4, fps=30), base / "walk.bvh")
    return base


def copy_model(saved, tmp_path):
    out = tmp_path / "model"
    shutil.copytree(saved / "model", out)
    return out


def edit_json(folder, change):
    facts = json.loads((folder / "model.json").read_text())
    change(facts)
    (folder / "model.json").write_text(json.dumps(facts))


def edit_arrays(folder, change):
    with np.load(folder / "arrays.npz") as npz:
        arrays = {k: npz[k] for k in npz.files}
    change(arrays)
    np.savez(folder / "arrays.npz", **arrays)


def refused(saved, folder, capsys, fragment):
    """Both commands that load a model print one line holding ``fragment`` and exit 2."""
    for argv in (["recognition", "predict", str(folder), str(saved / "walk.bvh")],
                 ["recognition", "translate", str(folder), str(saved / "walk.bvh"), "--theme", "sad", "-o",
                  str(folder.parent / "out.bvh")]):
        assert main(argv) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and "Traceback" not in err, err
        assert "ModelError" in err and fragment in err, err
    assert not (folder.parent / "out.bvh").exists()


def test_the_undamaged_model_loads_through_both_commands(saved, capsys):
    assert main(["recognition", "predict", str(saved / "model"), str(saved / "walk.bvh")]) == 0
    assert main(["recognition", "translate", str(saved / "model"), str(saved / "walk.bvh"), "--theme", "sad", "-o",
                 str(saved / "sad.bvh")]) == 0
    capsys.readouterr()


DAMAGE = [
    # arrays.npz: truncated, empty, missing
    ("truncated npz", lambda f: (f / "arrays.npz").write_bytes((f / "arrays.npz").read_bytes()[:5000]),
     "arrays.npz: not a readable .npz archive (BadZipFile"),
    ("empty npz", lambda f: (f / "arrays.npz").write_bytes(b""), "arrays.npz: not a readable .npz archive"),
    ("no npz", lambda f: (f / "arrays.npz").unlink(), "arrays.npz: missing"),
    # model.json: extra and mistyped keys, wrong types, spreads
    ("extra top-level key", lambda f: edit_json(f, lambda j: j.update(colour="red")),
     "model.json: (top level): unknown key 'colour'"),
    ("extra nested key", lambda f: edit_json(f, lambda j: j["space"].update(scale=2)),
     "model.json: space: unknown key 'scale'; allowed: dof_names, heading_deg, segment_length, slack"),
    ("mistyped key", lambda f: edit_json(f, lambda j: j.update(n_classifier_network=j.pop("n_classifier_networks"))),
     "model.json: (top level): unknown key 'n_classifier_network'"),
    ("a string for a number", lambda f: edit_json(f, lambda j: j["classifier"].update(max_neurons="4")),
     "model.json: classifier.max_neurons: "),
    ("a float for frames", lambda f: edit_json(f, lambda j: j["translator_frames"].update(sad=33.5)),
     "model.json: translator_frames.sad: "),
    ("zero spread in the JSON", lambda f: edit_json(f, lambda j: j["translator"]["sad"].update(spread=0)),
     "model.json: translator.sad.spread: "),
    ("a theme without a translator", lambda f: edit_json(f, lambda j: j["translator"].pop("sad")),
     "model.json: translator: must have one entry per theme"),
    ("neutral not a class", lambda f: edit_json(f, lambda j: j.update(neutral="calm")),
     "model.json: neutral: 'calm' is not one of the classes"),
    # array values and shapes
    ("zero spread", lambda f: edit_arrays(f, lambda a: a.update({"classifier/0/0/spread": np.array(0.0)})),
     "arrays.npz: classifier/0/0/spread: the spread must be > 0; got 0.0"),
    ("negative spread", lambda f: edit_arrays(f, lambda a: a.update({"translator/sad/3/spread": np.array(-2.0)})),
     "arrays.npz: translator/sad/3/spread: the spread must be > 0; got -2.0"),
    ("NaN", lambda f: edit_arrays(f, lambda a: a["components"].__setitem__((0, 0), np.nan)),
     "arrays.npz: components: holds a value that is not finite"),
    ("other frames", lambda f: edit_arrays(f, lambda a: a.update({"classifier/1/0/intercept": np.zeros(7)})),
     "arrays.npz: classifier/1/0/intercept: must have shape"),
    ("more neurons than allowed",
     lambda f: edit_arrays(f, lambda a: a.update({"classifier/2/1/centers": np.zeros((9, a["reference"].shape[0]))})),
     "arrays.npz: classifier/2/1/centers: 9 neurons; the network may have 1 to 4"),
    ("a missing array", lambda f: edit_arrays(f, lambda a: a.pop("translator/happy/0/coef")),
     "arrays.npz: missing array 'translator/happy/0/coef'"),
    ("an extra array", lambda f: edit_arrays(f, lambda a: a.update(extra=np.zeros(2))),
     "arrays.npz: unexpected array 'extra'"),
    ("integers for floats", lambda f: edit_arrays(f, lambda a: a.update(weights=a["weights"].astype(np.int64))),
     "arrays.npz: weights: must be an array of float64; got int64"),
    ("a pickled object", lambda f: write_member(f, "weights", object_npy()), "arrays.npz: weights: holds Python objects"),
]


def object_npy():
    """A .npy of dtype object (a pickle inside), written by hand: ``np.save`` would pickle."""
    header = "{'descr': '|O', 'fortran_order': False, 'shape': (3,), }"
    header += " " * ((64 - (10 + len(header) + 1) % 64) % 64) + "\n"
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + b"\x80\x04N."


def write_member(folder, key, data):
    """Replace one member of arrays.npz by raw ``.npy`` bytes."""
    path = folder / "arrays.npz"
    with zipfile.ZipFile(path) as zf:
        members = {i.filename: zf.read(i) for i in zf.infolist()}
    members[f"{key}.npy"] = data
    with zipfile.ZipFile(path, "w") as zf:
        for name, raw in members.items():
            zf.writestr(name, raw)


@pytest.mark.parametrize("name, damage, fragment", DAMAGE, ids=[d[0] for d in DAMAGE])
def test_a_damaged_model_is_one_line_naming_the_file_and_key(saved, tmp_path, capsys, name, damage, fragment):
    folder = copy_model(saved, tmp_path)
    damage(folder)
    refused(saved, folder, capsys, fragment)


def test_an_archive_that_lies_about_a_members_size_is_refused(saved, tmp_path, capsys):
    folder = copy_model(saved, tmp_path)
    path = folder / "arrays.npz"
    with zipfile.ZipFile(path) as zf:
        members = [(i, zf.read(i)) for i in zf.infolist()]
    with zipfile.ZipFile(path, "w") as zf:
        for info, raw in members:
            zf.writestr(info.filename, raw)
        target = next(i for i in zf.filelist if i.filename == "weights.npy")
        target.file_size += 1 << 30        # the central directory now promises a gigabyte more
    refused(saved, folder, capsys, "arrays.npz: weights: the archive says it inflates to")


def bomb_member(shape):
    """A raw-deflate stream that inflates to a ``.npy`` of float64 zeros of ``shape``,
    built from one compressed 16 MiB block repeated (so it costs milliseconds to make),
    and its inflated size."""
    header = "{'descr': '<f8', 'fortran_order': False, 'shape': %r, }" % (shape,)
    header += " " * ((64 - (10 + len(header) + 1) % 64) % 64) + "\n"
    head = b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode()

    def segment(data):  # a fresh compressor, fully flushed: byte-aligned, refers only to itself
        c = zlib.compressobj(9, zlib.DEFLATED, -15)
        return c.compress(data) + c.flush(zlib.Z_FULL_FLUSH)

    total = int(np.prod(shape)) * 8
    block = 1 << 24
    stream = segment(head) + segment(bytes(block)) * (total // block) + segment(bytes(total % block))
    stream += zlib.compressobj(9, zlib.DEFLATED, -15).flush()        # the final, empty block
    return stream, len(head) + total


def test_a_compressed_array_that_would_inflate_to_gigabytes_is_refused_before_inflating(saved, tmp_path, capsys):
    folder = copy_model(saved, tmp_path)
    path = folder / "arrays.npz"
    stream, inflated = bomb_member((96_000, 3_000))
    assert len(stream) < 3_000_000 and inflated > 2_300_000_000          # 2.x MB holding 2.3 GB
    with zipfile.ZipFile(path) as zf:
        members = [(i.filename, zf.read(i)) for i in zf.infolist() if i.filename != "classifier/0/0/coef.npy"]
    with zipfile.ZipFile(path, "w") as zf:
        for name, raw in members:
            zf.writestr(name, raw)
        zf.writestr(zipfile.ZipInfo("classifier/0/0/coef.npy"), stream)   # stored as given: the deflate bytes
        bomb = zf.filelist[-1]
        bomb.compress_type, bomb.file_size = zipfile.ZIP_DEFLATED, inflated  # ... and declared as deflated
    start = time.perf_counter()
    refused(saved, folder, capsys, "arrays.npz: classifier/0/0/coef: must have shape (")
    assert time.perf_counter() - start < 30      # inflating 2.3 GB twice would take far longer


def replace_member(path, name, stream, inflated):
    """``arrays.npz`` with member ``name`` replaced by the raw-deflate ``stream`` declared
    to inflate to ``inflated`` bytes."""
    with zipfile.ZipFile(path) as zf:
        members = [(i.filename, zf.read(i)) for i in zf.infolist() if i.filename != name]
    with zipfile.ZipFile(path, "w") as zf:
        for other, raw in members:
            zf.writestr(other, raw)
        zf.writestr(zipfile.ZipInfo(name), stream)
        bomb = zf.filelist[-1]
        bomb.compress_type, bomb.file_size = zipfile.ZIP_DEFLATED, inflated


def sum_of_others(folder):
    with zipfile.ZipFile(folder / "arrays.npz") as zf:
        return sum(i.file_size for i in zf.infolist() if i.filename != "explained_variance_ratio.npy")


@pytest.mark.parametrize("elements, fragment", [
    (70_000_000, "bytes in all; a model may take at most 536870912 (512 MiB)"),     # 560 MB
    (8_000_000, "times the archive's"),                                            # 64 MB of zeros in 0.1 MB
])
def test_arrays_whose_sizes_add_up_past_the_cap_are_refused_before_inflating(saved, tmp_path, capsys, elements,
                                                                             fragment):
    """Each member's size was checked against the shape its JSON implies, but nothing
    capped the total: the explained variance's length is free, so a ``(70_000_000,)``
    array of the right type and shape (0.5 MB compressed) passed every check and was
    inflated to 560 MB."""
    folder = copy_model(saved, tmp_path)
    stream, inflated = bomb_member((elements,))
    replace_member(folder / "arrays.npz", "explained_variance_ratio.npy", stream, inflated)
    start = time.perf_counter()
    refused(saved, folder, capsys, f"arrays.npz: the arrays would inflate to {inflated + sum_of_others(folder)}")
    assert time.perf_counter() - start < 10          # refused from the directory, never inflated
    assert main(["recognition", "predict", str(folder), str(saved / "walk.bvh")]) == 2
    assert fragment in capsys.readouterr().err      # and it says which cap
