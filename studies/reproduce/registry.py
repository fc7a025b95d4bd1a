"""The chapters of the reproduction, their parts, and the run that reuses finished parts.

Each chapter module (``studies.reproduce.ch4`` ... ``ch9``) defines ``CHAPTER``, a
:class:`Chapter` of :class:`Part` objects. A part is one step with its own output folder
(``DIR/ch<N>/<part>/``) and its own entry in ``DIR/manifest.json``: the SHA-256 of its
inputs (the part's name, the run's settings, the content of every data file it reads,
the source of affectlab's packages and the versions of the libraries it calls) and where
its result lies. A rerun with the same inputs reads the saved result instead of
computing it again; ``force`` recomputes.

>>> sorted(CHAPTER_MODULES)
[4, 5, 6, 7, 8, 9]
"""
from __future__ import annotations

import hashlib
import json
import shutil
import sys
import time
import traceback
from dataclasses import dataclass, field
from datetime import datetime, timezone
from importlib import import_module, resources
from pathlib import Path
from typing import Callable

from motion_core.errors import AffectlabError, ParameterError
from motion_core.infrastructure.outputs import refuse_links_out
from motion_core.infrastructure.storage import replace_file

from .data import MotionSource
from .results import PartResult
from motion_core.infrastructure.docs import fill_doc
from stimuli.output import sha256

CHAPTER_MODULES = {n: f"studies.reproduce.ch{n}" for n in (4, 5, 6, 7, 8, 9)}
MANIFEST = "manifest.json"
#: packages whose source is part of every part's inputs (a change there recomputes). All of
#: ``studies`` is hashed, not its study-type folders: the builders share modules beside them
#: (``studies/building.py``, ``studies/simulation.py``), and a reuse of a stale part would
#: be worse than a recomputation.
CODE_PACKAGES = ("motion_core", "stimuli", "studies", "analysis", "consent")


@dataclass
class RunContext:
    """The settings of one reproduction run, shared by every part.

    ``quick`` trades precision for time (fewer simulated studies, smaller grids, fewer
    walker walks); :meth:`pick` chooses a setting by it.
    """

    out: Path
    quick: bool = False
    data: Path | None = None
    progress: bool = True
    seed: int = 2014
    source: MotionSource = field(init=False)

    def __post_init__(self):
        self.out = Path(self.out)
        self.data = None if self.data is None else Path(self.data)
        self.source = MotionSource(self.data, quick=self.quick)

    def pick(self, quick, full):
        """``quick`` in a quick run, else ``full``.

        Parameters
        ----------
        quick, full : object
            The setting of a quick and of a full run.
        """
        return quick if self.quick else full

    def rel(self, path) -> str:
        """``path`` (a file the run wrote) relative to the output folder, as the page and
        the saved results name it.

        Parameters
        ----------
        path : str or Path
            A file under :attr:`out`.
        """
        return str(Path(path).relative_to(self.out))

    def settings(self) -> dict:
        return {"quick": self.quick, "data": str(self.data) if self.data else None, "seed": self.seed}


@dataclass(frozen=True)
class Part:
    """One step of a chapter: ``run(ctx, folder)`` returns a :class:`PartResult`;
    ``inputs(ctx)`` names the data files it reads (hashed into the manifest)."""

    name: str
    run: Callable
    inputs: Callable = field(default=lambda ctx: [])
    title: str = ""


@dataclass(frozen=True)
class Chapter:
    number: int
    parts: tuple

    def folder(self, out: Path, part: Part) -> Path:
        """The folder of a part's outputs, ``out/ch<N>/<part>``.

        Parameters
        ----------
        out : Path
            The reproduction's folder.
        part : Part
            One of the chapter's parts.
        """
        return Path(out) / f"ch{self.number}" / part.name


def chapter(number: int) -> Chapter:
    """The :class:`Chapter` of ``number`` (4-9).

    Parameters
    ----------
    number : int
        A chapter number, 4 to 9.

    Raises
    ------
    ParameterError
        For another number.
    """
    if number not in CHAPTER_MODULES:
        raise ParameterError(f"chapter must be one of {', '.join(map(str, CHAPTER_MODULES))}; got {number!r}")
    return import_module(CHAPTER_MODULES[number]).CHAPTER


#: simulated studies whose session files a part keeps (the others' are removed once analysed)
KEEP_SESSIONS = 10


def prune_sessions(folder: Path, k: int) -> None:
    """Remove ``folder``, the session files of a part's ``k``-th simulated study (from 1),
    once analysed, when ``k`` is past :data:`KEEP_SESSIONS` (a full run simulates 100
    studies per set; the first ones stay for the reader to recount).

    Parameters
    ----------
    folder : Path
        The session files of one simulated study.
    k : int
        The study's number among the part's, from 1.
    """
    if k > KEEP_SESSIONS:
        shutil.rmtree(folder, ignore_errors=True)


# -- inputs' hashes -----------------------------------------------------------------------
def package_folder(package: str) -> Path:
    """Where a package of :data:`CODE_PACKAGES` lies, as :mod:`importlib.resources` finds
    it (a checkout, site-packages, or a path inside a zipped install).

    Parameters
    ----------
    package : str
        A package name of :data:`CODE_PACKAGES` (``"motion_core"``).
    """
    return Path(str(resources.files(package)))


def _source_files(folder, name: str):
    """``(name, file)`` of every ``.py`` and ``.yaml`` file under ``folder`` (a package's
    :class:`~importlib.resources.abc.Traversable`), in the order of their names' parts."""
    for entry in sorted(folder.iterdir(), key=lambda e: e.name):
        entry_name = f"{name}/{entry.name}"
        if entry.is_dir():
            if entry.name != "__pycache__":
                yield from _source_files(entry, entry_name)
        elif entry.name.endswith((".py", ".yaml")):
            yield entry_name, entry


def code_hash() -> str:
    """SHA-256 over the source of :data:`CODE_PACKAGES` (file names and contents)."""
    h = hashlib.sha256()
    for package in CODE_PACKAGES:
        for name, source in _source_files(resources.files(package), package):
            h.update(name.encode())
            h.update(source.read_bytes())
    return h.hexdigest()


def library_versions() -> dict:
    """Python's and the installed versions of the libraries the parts call (numpy, scipy,
    pandas, statsmodels, pingouin, scikit-learn, matplotlib, seaborn): an upgrade
    recomputes."""
    from analysis.htmlreport import software_versions

    return {k: v for k, v in software_versions().items() if k not in ("affectlab", "platform")}


@fill_doc
def inputs_hash(ctx: RunContext, ch: Chapter, part: Part, code: str) -> tuple[str, dict]:
    """The part's inputs (for the manifest) and their SHA-256.

    Parameters
    ----------
    %(ctx_reproduce)s
    %(ch_part)s
    code : str
        The hash of the code (:func:`code_hash`): a result saved by other code is not current.
    """
    files = sorted({Path(f) for f in part.inputs(ctx)})
    inputs = {"part": f"ch{ch.number}.{part.name}", "settings": ctx.settings(), "code": code,
              "libraries": library_versions(), "files": {str(f): sha256(f) for f in files}}
    return hashlib.sha256(json.dumps(inputs, sort_keys=True).encode()).hexdigest(), inputs


# -- the run ------------------------------------------------------------------------------
@dataclass
class ChapterRun:
    """What a chapter's parts produced in this run (merged), and per part whether it
    was computed or reused and how long it took."""

    number: int
    result: PartResult
    parts: list          # dicts: name, status (computed/reused/skipped/failed), seconds, error
    #: part key -> the published-value ids it gave (reproduced or said why not) in this run,
    #: or, for a skipped or failed part, in its last saved result (None: never saved)
    value_ids: dict = field(default_factory=dict)

    def not_reproduced(self, value_id: str) -> tuple[str, str]:
        """For a value no part of this run gave: ``(not_run, missing)`` reasons for
        :func:`~studies.reproduce.results.compare`, from the skipped or failed part it
        belongs to (its last saved result names it; else every such part that never saved
        one); ``("", "")`` when no part was skipped or failed.

        Parameters
        ----------
        value_id : str
            A published value's id.
        """
        records = {p["name"]: p for p in self.parts if p["status"] in ("skipped", "failed")}
        owners = [k for k in records if value_id in (self.value_ids.get(k) or ())] or \
            [k for k in records if self.value_ids.get(k) is None]
        failed = [f"part {k} failed: {records[k].get('error', '')}" for k in owners if records[k]["status"] == "failed"]
        skipped = [k for k in owners if records[k]["status"] == "skipped"]
        not_run = (f"not run: part(s) {', '.join(skipped)} not chosen by --part and without a current saved result"
                   if skipped else "")
        return ("", "; ".join(failed + ([not_run] if not_run else []))) if failed else (not_run, "")


def _read_manifest(out: Path) -> dict:
    """The manifest of an earlier reproduction in ``out`` (empty for a new or empty
    folder). Refused with one line: ``out`` a file, or a non-empty folder that is not an
    earlier reproduction's output (its ``manifest.json`` a JSON object with reproduce's
    ``version`` and ``parts``): the run would write over what is there; and an earlier
    output with a symbolic link out of it (a part folder linked elsewhere)."""
    if out.exists() and not out.is_dir():
        raise ParameterError(f"-o {out}: is a file, not a folder; give a new (or empty) folder, or an earlier "
                             f"reproduce output")
    if not out.is_dir() or not any(out.iterdir()):
        return {"version": 1, "parts": {}}
    path = out / MANIFEST
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        data = None
    if not isinstance(data, dict) or "version" not in data or not isinstance(data.get("parts"), dict):
        found = "no manifest.json" if not path.is_file() else "its manifest.json is not reproduce's"
        raise ParameterError(f"-o {out}: the folder is not empty and is not an earlier reproduce output ({found}: "
                             f"a JSON object with 'version' and 'parts'); give a new or empty folder (nothing in "
                             f"{out} was changed)")
    refuse_links_out(out)        # a part folder linked elsewhere would be written (and emptied) there
    return data


def _write_json(path: Path, data) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    replace_file(path, json.dumps(data, indent=1, ensure_ascii=False) + "\n", mode=0o644)


def _ours(warning) -> bool:
    """Whether a caught warning is one the reader of the page needs: any warning raised
    from affectlab's own packages (:data:`CODE_PACKAGES`), and any other that is not a
    deprecation (``DeprecationWarning``, ``FutureWarning`` and their subclasses, e.g.
    pandas' about a keyword pingouin passes), which concern the libraries' authors."""
    if not issubclass(warning.category, (DeprecationWarning, FutureWarning)):
        return True
    try:
        where = Path(warning.filename).resolve()
    except (OSError, TypeError, ValueError):
        return False
    return any(where.is_relative_to(package_folder(package)) for package in CODE_PACKAGES)


def _run_collecting_warnings(part: Part, ctx: RunContext, folder: Path):
    """Run the part with its warnings collected (not printed among the progress bars):
    ``(result, one note counting them by kind, or "")``; third-party deprecations are
    left out (see :func:`_ours`)."""
    import warnings
    from collections import Counter

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = part.run(ctx, folder)
    kinds = Counter(f"{w.category.__name__}: {' '.join(str(w.message).split())[:160]}" for w in caught if _ours(w))
    if not kinds:
        return result, ""
    top = "; ".join(f"{n} x {text}" for text, n in kinds.most_common(3))
    return result, f"{sum(kinds.values())} warning(s) of {len(kinds)} kind(s) while computing, e.g. {top}"


@fill_doc
def run_part(ctx: RunContext, ch: Chapter, part: Part, manifest: dict, code: str, *, force: bool,
             reuse_only: bool = False) -> tuple:
    """Run or reuse one part; returns ``(PartResult, record)``. With ``reuse_only`` a part
    whose saved result is not current is skipped (an empty result) rather than computed.

    Parameters
    ----------
    %(ctx_reproduce)s
    %(ch_part)s
    manifest : dict
        The reproduction's manifest (``parts``: the saved results' input hashes); updated.
    code : str
        The hash of the code (:func:`code_hash`): a result saved by other code is not current.
    force : bool
        Compute it even when its saved result is current.
    reuse_only : bool, default False
        Skip (not compute) a part whose saved result is not current.
    """
    key = f"ch{ch.number}.{part.name}"
    folder = ch.folder(ctx.out, part)
    saved = folder / "result.json"
    entry = manifest["parts"].get(key, {})
    t0 = time.perf_counter()
    try:     # the inputs too: a part whose inputs cannot be named on these data fails alone
        digest, inputs = inputs_hash(ctx, ch, part, code)
        if (reuse_only or not force) and entry.get("hash") == digest and saved.is_file():
            result = PartResult.from_dict(json.loads(saved.read_text(encoding="utf-8")))
            return result, {"name": key, "status": "reused", "seconds": entry.get("seconds", 0.0),
                            "finished": entry.get("finished", "")}
        if reuse_only:
            return PartResult(), {"name": key, "status": "skipped", "seconds": 0.0, "finished": ""}
        folder.mkdir(parents=True, exist_ok=True)
        result, caught = _run_collecting_warnings(part, ctx, folder)
    except Exception as exc:   # a part that cannot run on these data says why; the others go on
        why = f"{type(exc).__name__}: {' '.join(str(exc).split())}"
        if not isinstance(exc, AffectlabError):      # a bug, not the data: say where
            where = traceback.extract_tb(exc.__traceback__)[-1]
            why += f" (at {Path(where.filename).name}:{where.lineno})"
        result = PartResult(notes=[f"{key} could not run: {why}"])
        return result, {"name": key, "status": "failed", "seconds": time.perf_counter() - t0, "error": why}
    seconds = time.perf_counter() - t0
    if caught:
        result.notes.append(caught)
    _write_json(saved, result.to_dict())
    finished = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    manifest["parts"][key] = {"hash": digest, "seconds": round(seconds, 2), "finished": finished,
                              "result": ctx.rel(saved), "inputs": {
                                  "settings": inputs["settings"], "libraries": inputs["libraries"],
                                  "files": inputs["files"]}}
    _write_json(ctx.out / MANIFEST, manifest)
    return result, {"name": key, "status": "computed", "seconds": seconds, "finished": finished}


def _saved_ids(folder: Path) -> set | None:
    """The published-value ids a part's last saved ``result.json`` gave (None: none saved
    or unreadable)."""
    try:
        data = json.loads((folder / "result.json").read_text(encoding="utf-8"))
        return set(data.get("values", {})) | set(data.get("missing", {}))
    except (OSError, ValueError, AttributeError):
        return None


def select_parts(numbers, parts) -> set | None:
    """The ``ch<N>.<part>`` keys that ``parts`` (part names, bare or as ``ch<N>.<part>``)
    choose among the chapters' parts; None (all) when ``parts`` is empty. A bare name that
    more than one of the chapters has (``perception``: chapters 5 and 8) is refused.

    Parameters
    ----------
    numbers : iterable of int
        The chapters of the run.
    parts : iterable of str or None
        Part names, bare (``"perception"``) or as ``ch<N>.<part>``.

    Raises
    ------
    ParameterError
        For a name no chosen chapter has, or a bare name two of them have.

    Examples
    --------
    >>> sorted(select_parts([5, 8], ["ch8.perception"]))
    ['ch8.perception']
    """
    if not parts:
        return None
    keys = {f"ch{n}.{p.name}": p.name for n in numbers for p in chapter(n).parts}
    unknown = [p for p in parts if p not in keys and p not in keys.values()]
    if unknown:
        raise ParameterError(f"--part: no part {unknown[0]!r} in chapter(s) {', '.join(map(str, numbers))}; "
                             f"the parts are {', '.join(keys)}")
    for p in parts:
        matches = [k for k, name in keys.items() if name == p]
        if p not in keys and len(matches) > 1:
            raise ParameterError(f"--part: {p!r} is a part of more than one chosen chapter; name one of "
                                 f"{', '.join(matches)}")
    return {k for k, name in keys.items() if k in parts or name in parts}


@fill_doc
def run_chapters(ctx: RunContext, numbers, *, force: bool = False, parts=None) -> list[ChapterRun]:
    """Run (or reuse) every part of the given chapters, one progress bar per chapter.
    With ``parts`` (see :func:`select_parts`) only those are run; the others are reused
    when their saved results are current and skipped otherwise.

    Parameters
    ----------
    %(ctx_reproduce)s
    numbers : iterable of int
        The chapters.
    force : bool, default False
        Compute every chosen part, even where a saved result is current.
    parts : iterable of str, optional
        The parts chosen (:func:`select_parts`); all by default.
    """
    from tqdm import tqdm

    chosen = select_parts(numbers, parts)
    manifest = _read_manifest(ctx.out)     # refuses a folder that is not an earlier reproduction's
    if manifest["parts"]:
        print(f"updating the earlier reproduction in {ctx.out}: "
              f"{'every chosen part recomputed' if force else 'parts whose inputs are unchanged reused'}",
              file=sys.stderr)
    ctx.out.mkdir(parents=True, exist_ok=True)
    _write_json(ctx.out / MANIFEST, manifest)   # the folder is a reproduction's from now on, even if no part ends
    code = code_hash()
    runs = []
    for number in numbers:
        ch = chapter(number)
        merged, records, ids = PartResult(), [], {}
        bar = tqdm(ch.parts, desc=f"chapter {number}", unit="part", disable=not ctx.progress)
        for part in bar:
            bar.set_postfix_str(part.name)
            result, record = run_part(ctx, ch, part, manifest, code, force=force, reuse_only=chosen is not None
                                      and f"ch{number}.{part.name}" not in chosen)
            merged.merge(result)
            records.append(record)
            ids[record["name"]] = (_saved_ids(ch.folder(ctx.out, part)) if record["status"] in ("skipped", "failed")
                                   else set(result.values) | set(result.missing))
        bar.close()
        runs.append(ChapterRun(number, merged, records, ids))
    return runs
