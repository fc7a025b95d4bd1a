"""What every study builder shares: where a class's motion comes from, which of its cycles
are used, the guard that keeps a used build from changing, the stimulus renderer and the
session ``study.yaml`` that the runner reads.

The additivity, style and recognition builders and the demo all go through here, so a
class source (``clips``, ``folder`` + ``pattern`` or ``walker``) means the same thing in
every study definition.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, ClassVar, Literal

import yaml
from pydantic import Field, field_validator, model_validator

from motion_core.errors import AffectlabError, ConfigError, no_such
from motion_core.infrastructure.schema import ConfigModel, FileConfig, Float, Int, Label, RelativeFile, Str
from motion_core.infrastructure.storage import replace_file
from motion_core.walker import STYLES

from .config import Monitor, consent_form_file
from .session.items import QuestionnaireBlock
from .texts import BuildTexts
from motion_core.infrastructure.docs import fill_doc

__all__ = ["BUILDERS", "BuildDisplay", "BuildError", "BuildWarning", "BuilderStudy", "BUILT",
           "BUILT_BY_ALL", "ClassSource", "ClassSourceSpec", "STYLED_MARGIN", "StimulusRenderer",
           "WalkerSource", "build_quietly", "report_title", "write_build_report", "write_manifest",
           "class_cycles", "class_walks", "display_setup", "check_build_folder", "prepare_build_folder",
           "rebuilt_whole", "recover_build_folder", "session_display", "warn_fewer_cycles",
           "write_session_study"]


class BuildError(AffectlabError, RuntimeError):
    """Stimuli cannot be built from the given walks; the message says which class."""


@dataclass(frozen=True)
class ClassSource:
    """One class's motion: files, or the SYNTHETIC procedural walker (``walker`` holds its
    options: style, actors, trials, cycles, fps)."""

    name: str
    files: tuple
    walker: dict | None = None

    @property
    def synthetic(self) -> bool:
        return self.walker is not None


class WalkerSource(ConfigModel):
    """The SYNTHETIC procedural walker as a class's motion."""

    style: Literal[STYLES] | None = None
    actors: Annotated[int, Field(strict=True, ge=1, le=12)] = 3
    trials: Annotated[int, Field(strict=True, ge=1, le=20)] = 2
    cycles: Annotated[int, Field(strict=True, ge=2, le=60)] = 6
    fps: Annotated[float, Field(strict=True, gt=1, le=1000)] = 30.0


class ClassSourceSpec(ConfigModel):
    """Where one class's motion comes from: exactly one of ``clips`` (motion files),
    ``folder`` (with ``pattern``, default ``*.bvh``) or ``walker``. Relative paths are
    read from the YAML's folder."""

    clips: Annotated[list[RelativeFile], Field(min_length=1)] | None = None
    folder: Str | None = None
    pattern: Str = "*.bvh"
    walker: WalkerSource | None = None

    @field_validator("folder")
    @classmethod
    def _folder_exists(cls, folder, info):
        base = Path((info.context or {}).get("base", "."))
        if folder is not None and not (base / folder).is_dir():
            raise ValueError(no_such("folder", folder, base))
        return folder

    @model_validator(mode="after")
    def _exactly_one(self):
        given = [k for k in ("clips", "folder", "walker") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one of 'clips' (files), 'folder' (with 'pattern') or 'walker'; "
                             f"got {', '.join(given) or 'none'}")
        return self

    def resolve(self, name: str, base) -> ClassSource:
        """The class's files (a folder globbed) as a :class:`ClassSource`.

        Parameters
        ----------
        name : str
            The class's name, for the source and the messages (``classes.NAME.folder``).
        base : str or Path
            The folder a relative ``folder`` is read from (the YAML's).
        """
        if self.walker is not None:
            return ClassSource(name, (), {k: v for k, v in self.walker.model_dump().items() if v is not None})
        if self.clips is not None:
            return ClassSource(name, tuple(Path(f) for f in self.clips))
        folder = Path(base) / self.folder
        if not folder.is_dir():
            raise ConfigError(f"classes.{name}.folder: {no_such('folder', self.folder, base)}")
        files = tuple(sorted(folder.glob(self.pattern)))
        if not files:
            raise ConfigError(f"classes.{name}: no file in {self.folder!r} matches {self.pattern!r}")
        return ClassSource(name, files)


class BuildDisplay(ConfigModel):
    """How a builder renders stimuli (canvas size in pixels, figure, camera) and the
    session window it writes into ``study.yaml``."""

    width: Annotated[int, Field(strict=True, ge=16, le=8192)] = 640
    height: Annotated[int, Field(strict=True, ge=16, le=8192)] = 480
    mode: Literal["points", "stick", "both"] = "both"
    dot_radius: Annotated[float, Field(strict=True, ge=0, le=100)] = 4.0
    line_width: Annotated[float, Field(strict=True, ge=0, le=100)] = 2.0
    azimuth: Annotated[float, Field(strict=True, ge=-360, le=360)] = 15.0
    elevation: Annotated[float, Field(strict=True, gt=-90, lt=90)] = 15.0
    fps: Annotated[float, Field(strict=True, gt=1, le=1000)] | None = None
    window_width: Annotated[int, Field(strict=True, ge=16, le=16384)] = 1024
    window_height: Annotated[int, Field(strict=True, ge=16, le=16384)] = 768
    stimulus_height_deg: Annotated[float, Field(strict=True, gt=0, le=90)] | None = None
    monitor: Monitor = Monitor()


class BuilderStudy(FileConfig):
    """What every built study's YAML has: its label, seed, display, consent form and the
    number of cycles that feed an average."""

    study: Label
    seed: Annotated[int, Field(strict=True, ge=0)] = 0
    cycles_per_class: Annotated[int, Field(strict=True, ge=2, le=1000)] = 16
    display: BuildDisplay = BuildDisplay()
    consent_form: Str = "example"
    consent_values: dict[Str, Str | Int | Float] = {}
    post_session: list[QuestionnaireBlock] = []
    """Questionnaire blocks that end the session (background questions, comments; see
    ``affectlab schema study``); their media files are copied into the build."""
    texts: BuildTexts = Field(BuildTexts(), json_schema_extra={"default": {}})   # {}: every default
    """The session's texts and the built blocks' questions (:class:`studies.texts.BuildTexts`)."""

    question_blocks: ClassVar[tuple[str, ...]] = ()   # the blocks whose question texts.questions may set

    @property
    def name(self) -> str:
        return self.study

    @model_validator(mode="after")
    def _question_blocks(self):
        unknown = sorted(set(self.texts.questions) - set(self.question_blocks))
        if unknown:
            allowed = ", ".join(self.question_blocks) or "none (this study type's questions are set elsewhere)"
            raise ValueError(f"texts.questions.{unknown[0]}: no such block; the blocks whose question can be set: "
                             f"{allowed}")
        return self

    @field_validator("consent_form")
    @classmethod
    def _form_exists(cls, value, info):
        return consent_form_file(value, info)


def class_walks(source: ClassSource) -> list:
    """The walks of one class: its files read, or SYNTHETIC walker walks generated.

    Parameters
    ----------
    source : ClassSource
        One class's files, or the walker's options.
    """
    from motion_core import generate_walk, load_motion

    if source.walker is None:
        return [load_motion(f) for f in source.files]
    w = source.walker
    return [generate_walk(w.get("style", source.name), actor_index=a, trial=t, cycles=w.get("cycles", 6),
                          fps=w.get("fps", 30.0))
            for a in range(1, w.get("actors", 3) + 1) for t in range(1, w.get("trials", 2) + 1)]


class BuildWarning(UserWarning):
    """A build used less than its definition asked for (fewer gait cycles, say): it goes
    into the build report and, in full, onto the terminal (:func:`build_quietly`)."""


def warn_fewer_cycles(name: str, found: int, asked: int, walks: int, key: str = "cycles_per_class") -> None:
    """A :class:`BuildWarning` that class ``name`` gave ``found`` of the ``asked`` cycles.

    Parameters
    ----------
    name : str
        The class.
    found : int
        Accepted cycles found.
    asked : int
        Cycles the definition asked for.
    walks : int
        Walks they came from.
    key : str, default "cycles_per_class"
        The definition's key that asked, named in the warning.
    """
    import warnings

    if found < asked:
        warnings.warn(f"class {name!r}: {found} of the {asked} gait cycles asked for ({key}) found in its {walks} "
                      f"walk(s); the build uses {found}", BuildWarning, stacklevel=3)


def class_cycles(walks, limit: int, *, order: str = "start", name: str | None = None,
                 key: str = "cycles_per_class") -> list:
    """Accepted cycles of the walks' treadmill versions, taken round-robin over the walks
    (so every take contributes) up to ``limit``; ``order`` as in
    :func:`motion_core.cycles.walk_cycles`. A builder names the class (``name``) and the
    definition's key that asked for ``limit`` (``key``): fewer cycles than that is a
    :class:`BuildWarning`.

    Parameters
    ----------
    walks : sequence of MotionClip
        The class's walks.
    limit : int
        At most this many cycles.
    order : str, default "start"
        Which cycles of a walk come first, as in :func:`motion_core.cycles.walk_cycles`.
    name : str, optional
        The class; with it, fewer cycles than ``limit`` is a :class:`BuildWarning`.
    key : str, default "cycles_per_class"
        The definition's key that asked for ``limit``, named in the warning.
    """
    from motion_core.cycles import round_robin, walk_cycles

    walks = list(walks)
    cycles = [c for _, c in round_robin([walk_cycles(walk, order=order) for walk in walks], limit)]
    if name is not None:
        warn_fewer_cycles(name, len(cycles), limit, len(walks), key)
    return cycles


#: what each builder's ``manifest.json`` says it is (its ``builder`` key)
BUILDERS = ("additivity", "style", "recognition", "questionnaire")

BUILT = {"additivity": ("averages",), "style": ("motion", "features"), "recognition": ("motion", "model"),
         "questionnaire": ()}
"""The folders each builder writes besides the ones every builder writes (:data:`BUILT_BY_ALL`);
a study type not listed (a registered one, :mod:`studies.study_types`) writes only those."""

BUILT_BY_ALL = ("manifest.json", "study.yaml", "build_report.md", "build_report.json", "contact_sheet.png",
                "stimuli", "media")
"""What every builder writes at the top of its folder (``media/``: the post-session items'
files); everything else in a build folder (its data folders, reports, exports, the user's
notes) is not the build's, and a rebuild keeps it."""


def _earlier_build(out: Path) -> dict | None:
    """The ``manifest.json`` of an earlier build in ``out`` (a JSON object with the
    builders' ``study`` and ``stimuli`` keys), or None if ``out`` holds none."""

    try:
        manifest = json.loads((out / "manifest.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(manifest, dict) or not {"study", "stimuli"} <= set(manifest):
        return None
    return manifest


def _build_kind(manifest: dict) -> str:
    """Which builder wrote ``manifest`` (its ``builder`` key; told from its keys for
    builds made before the key was written)."""
    if isinstance(manifest.get("builder"), str):    # one of BUILDERS, or a registered study type's
        return manifest["builder"]
    design = manifest.get("design")
    if design == "recognition":
        return "recognition"
    if design in ("synthesis", "translation"):
        return "style"
    return "questionnaire" if "media" in manifest else "additivity"


def _session_files(data: Path) -> list:
    """The files under a study's data folder (sessions recorded against its stimuli),
    the session files (``*_beh.tsv``) first."""
    files = [p for p in data.rglob("*") if p.is_file()] if data.is_dir() else []
    return sorted(files, key=lambda p: (not p.name.endswith("_beh.tsv"), str(p)))


@fill_doc
def check_build_folder(out, overwrite: bool, *, kind: str | None = None) -> bool:
    """Check ``out`` as a build folder (the rule of :mod:`motion_core.infrastructure.outputs`); returns
    whether it holds an earlier build, to be replaced. Refused, nothing changed: a file; a
    non-empty folder that holds no earlier build (``manifest.json``) or one of another study
    type than ``kind`` (one of :data:`BUILDERS`); a folder with a symbolic link out of it;
    an earlier build unless ``overwrite`` (sessions recorded against its stimuli must not
    see them change); and even with ``overwrite`` one whose ``data`` (or ``data.private``)
    folder holds files. (What else the folder holds that is not the build's, a rebuild
    keeps: see :func:`rebuilt_whole`.)

    Parameters
    ----------
    out : str or Path
        The build folder (the command's ``-o``).
    overwrite : bool
        Replace an earlier build.
    %(kind_build)s
    """
    from motion_core.infrastructure.outputs import output_state

    out = Path(out)
    state = output_state(out, ours=lambda folder: _earlier_build(folder) is not None, what="build",
                         marker="no build manifest.json", error=BuildError)
    if state != "earlier":
        return False
    built = _build_kind(_earlier_build(out))
    if kind is not None and built != kind:
        an = "an" if kind[0] in "aeiou" else "a"
        raise BuildError(f"-o {out}: holds a built {built} study, not {an} {kind} study; build into a new "
                         f"folder (nothing in {out} was changed)")
    if not overwrite:
        raise BuildError(f"{out} already holds a built study (manifest.json); build into a new folder, "
                         f"or pass --overwrite if no session has used it")
    for data in ("data", "data.private"):
        sessions = _session_files(out / data)
        if sessions:
            raise BuildError(f"--overwrite: {out / data} holds {len(sessions)} file(s) of recorded data (e.g. "
                             f"{sessions[0].relative_to(out)}) recorded against this build's stimuli; build into a "
                             f"new folder (nothing in {out} was changed)")
    return True


@fill_doc
def prepare_build_folder(out, overwrite: bool, subfolders=("stimuli",), *, kind: str | None = None) -> Path:
    """Create a build folder, checked by :func:`check_build_folder` (nothing is created or
    changed when refused). The builders are decorated with :func:`rebuilt_whole`, so they
    call this on a new folder, never on an earlier build.

    Parameters
    ----------
    out : str or Path
        The build folder (the command's ``-o``).
    overwrite : bool
        Replace an earlier build.
    subfolders : sequence of str, default ("stimuli",)
        Folders created inside it.
    %(kind_build)s
    """
    out = Path(out)
    check_build_folder(out, overwrite, kind=kind)
    for sub in subfolders:
        (out / sub).mkdir(parents=True, exist_ok=True)
    return out


def _built_names(kind: str | None) -> set:
    """What a build of ``kind`` (of any kind: None) writes at the top of its folder."""
    return set(BUILT_BY_ALL).union(*(BUILT.get(k, ()) for k in ([kind] if kind else BUILDERS)))


@fill_doc
def recover_build_folder(out, kind: str | None = None) -> None:
    """Put right what a killed rebuild left beside ``out`` (the earlier build restored if it
    was moved aside, an unfinished new one removed after what is not a build's of ``kind``
    is moved back): :func:`motion_core.infrastructure.outputs.recover_stale`, before ``out`` is checked.

    Parameters
    ----------
    out : str or Path
        The build folder.
    %(kind_build)s
    """
    from motion_core.infrastructure.outputs import recover_stale

    built = _built_names(kind)
    recover_stale(out, in_place=False, carry=lambda name: name not in built)


def rebuilt_whole(kind: str):
    """Decorate a builder ``build(study, out, *, progress=True, overwrite=False)`` of study
    type ``kind``: ``out`` is checked (:func:`check_build_folder`) before anything is read or
    written, whoever calls it; a build into a new or empty folder that fails leaves no
    trace; and an earlier build (with ``overwrite``) is rebuilt in a temporary folder beside
    it that replaces it only when the build is complete (saying so then), so a
    failed or interrupted rebuild leaves the earlier build as it was, still runnable. What
    the earlier build folder holds that no build of ``kind`` writes (:data:`BUILT`: its
    data folders, reports, exports, notes) is moved into the new build, saying so. What a
    killed earlier rebuild left beside ``out`` is put right first
    (:func:`motion_core.infrastructure.outputs.recover_stale`).

    Parameters
    ----------
    kind : str
        The study type of the builder decorated (its ``name``).
    """
    import functools

    from motion_core.infrastructure.outputs import replaced_when_complete
    from motion_core.infrastructure.storage import removed_on_failure

    built = _built_names(kind)

    def not_built(name: str) -> bool:
        return name not in built

    def decorate(build):
        @functools.wraps(build)
        def guarded(study, out, *, overwrite: bool = False, **kwargs):
            out = Path(out)
            recover_build_folder(out, kind)
            if not check_build_folder(out, overwrite, kind=kind):
                with removed_on_failure(out):
                    return build(study, out, overwrite=overwrite, **kwargs)
            with replaced_when_complete(out, what="build", carry=not_built) as work:
                return build(study, work, overwrite=overwrite, **kwargs)
        return guarded
    return decorate


def build_quietly(build, out, *, quiet: bool):
    """Run ``build()`` (which writes ``out/build_report.md``) with its warnings collected:
    they go into the report's "Warnings while building" section, once per kind with a
    count, and the terminal gets one line saying how many (nothing with ``quiet``).
    Returns what ``build`` returns.

    A build into a new or empty folder that fails leaves no trace (the folder, and the
    folders of its path the build made, are removed). A failed ``--overwrite`` rebuild by a
    builder (see :func:`rebuilt_whole`) leaves the earlier build as it was.

    Parameters
    ----------
    build : callable
        ``build()``, the build with its arguments bound.
    out : str or Path
        The build folder, whose ``build_report.md`` gets the warnings.
    quiet : bool
        Print nothing (the warnings are still in the report).
    """
    import sys
    import warnings
    from collections import Counter

    from motion_core.infrastructure.storage import removed_on_failure

    recover_build_folder(out)           # before removed_on_failure looks at whether out is new
    with removed_on_failure(out), warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = build()
    kinds = Counter(f"{w.category.__name__}: {' '.join(str(w.message).split())}" for w in caught)
    if kinds:
        report = Path(out) / "build_report.md"
        lines = ["", "## Warnings while building", "", "| count | warning |", "|---|---|"]
        lines += [f"| {n} | {text.replace('|', '/')} |" for text, n in kinds.most_common()]
        with open(report, "a", encoding="utf-8") as fh:
            fh.write("\n".join(lines) + "\n")
        if not quiet:
            # what the build used instead of what was asked is said in full, once each
            for text in dict.fromkeys(' '.join(str(w.message).split()) for w in caught
                                      if issubclass(w.category, BuildWarning)):
                print(f"warning: {text}", file=sys.stderr)
            print(f"{sum(kinds.values())} warnings ({len(kinds)} kinds) while building; see {report}", file=sys.stderr)
    return result


@fill_doc
def session_display(display: BuildDisplay) -> dict:
    """The session window's ``display`` block from a builder's ``display`` settings
    (window size, stimulus size in pixels or degrees, monitor profile).

    Parameters
    ----------
    %(display_build)s
    """
    out = {"size": [display.window_width, display.window_height], "stimulus_size": [display.width, display.height],
           "monitor": display.monitor.model_dump(exclude_none=True)}
    if display.stimulus_height_deg is not None:
        out["stimulus_height_deg"] = display.stimulus_height_deg
    return out


def write_session_study(path, study, classes, blocks, *, written_by: str, media: dict | None = None,
                        **extra) -> None:
    """Write the ``study.yaml`` the session runner reads: the builder's study label, seed,
    consent form and display, the given classes and blocks, then the study's
    ``post_session`` blocks (their media copied beside, recorded in ``media``); ``extra``
    keys (e.g. ``debriefing``) are added as they are. The file is validated as the
    runner will read it; a problem raises :class:`BuildError`.

    Parameters
    ----------
    path : str or Path
        The ``study.yaml`` to write (in the build folder).
    study : BuilderStudy
        The builder's study configuration: label, seed, consent form, display, ``post_session``.
    classes : sequence of str
        The classes of the session.
    blocks : sequence of dict
        The session's blocks, as the runner reads them.
    written_by : str
        The first line's ``# written by ...`` (``'affectlab TYPE build'``), by which the built
        study's type is known.
    media : dict, optional
        Filled in: the post-session items' media files copied beside the study.
    **extra : dict
        Other top-level keys, written as they are (``debriefing``).
    """
    from .config import validate_study
    from .questionnaire.media import session_block

    media = {} if media is None else media
    blocks = list(blocks) + [session_block(b, Path(path).parent, media) for b in study.post_session]
    spec = {"study": study.name, "version": "1", "seed": study.seed, "consent_form": study.consent_form,
            "consent_values": dict(study.consent_values), "classes": list(classes),
            "display": session_display(study.display), "blocks": blocks, **extra}
    if study.texts.session_texts():
        spec["texts"] = study.texts.session_texts()
    try:
        validate_study(spec, base=Path(path).parent, source=Path(path))
    except ConfigError as exc:
        raise BuildError(f"the study the build would write is not valid: {exc}") from None
    text = f"# written by {written_by}\n" + yaml.safe_dump(spec, sort_keys=False, allow_unicode=True)
    replace_file(Path(path), text, mode=0o644)


def write_manifest(out, manifest: dict) -> None:
    """Replace ``out/manifest.json`` (what the build is, :data:`BUILDERS`) durably.

    Parameters
    ----------
    out : str or Path
        The build folder.
    manifest : dict
        What the build is: its builder, stimuli with their checksums, facts.
    """
    replace_file(Path(out) / "manifest.json", json.dumps(manifest, indent=2) + "\n", mode=0o644)


def report_title(title: str, synthetic: bool) -> str:
    """The first line of a ``build_report.md``: its title, and whether the walks are synthetic.

    Parameters
    ----------
    title : str
        The report's title.
    synthetic : bool
        The walks come from the procedural walker.
    """
    return f"# Build report: {title}" + ("  (SYNTHETIC walker)" if synthetic else "")


def write_build_report(out, report: dict, markdown: list) -> None:
    """Replace ``out/build_report.json`` (``report``; numpy numbers as floats) and
    ``out/build_report.md`` (the ``markdown`` lines) durably, as every builder does.

    Parameters
    ----------
    out : str or Path
        The build folder.
    report : dict
        The build report (counts and facts), as JSON.
    markdown : list of str
        The lines of ``build_report.md``.
    """
    out = Path(out)
    replace_file(out / "build_report.json", json.dumps(report, indent=2, default=float) + "\n", mode=0o644)
    replace_file(out / "build_report.md", "\n".join(markdown) + "\n", mode=0o644)


STYLED_MARGIN = 0.85
"""Scale margin for styled clips: they reach further than the neutral the scale is fitted to."""


@fill_doc
def display_setup(display: BuildDisplay, scale_clip, *, margin: float = 1.0):
    """The drawing style, camera and scale (pixels per skeleton unit) of a study's
    ``display`` settings, the scale fitted to ``scale_clip`` and shrunk by ``margin``.

    Parameters
    ----------
    %(display_build)s
    scale_clip : MotionClip
        The clip the scale is fitted to (the largest the study shows).
    margin : float, default 1.0
        Factor on the fitted scale; below 1 leaves room for clips that reach further.
    """
    from stimuli.display import DisplayStyle, figure_points
    from stimuli.projection import Camera, fit_to_canvas

    style = DisplayStyle(width=display.width, height=display.height, mode=display.mode,
                         dot_radius=display.dot_radius, line_width=display.line_width)
    camera = Camera(azimuth=display.azimuth, elevation=display.elevation)
    scale = margin * fit_to_canvas(figure_points(scale_clip, camera), style.width, style.height,
                                   figure_height=style.figure_height).scale
    return style, camera, scale


class StimulusRenderer:
    """Render clips into ``out/stimuli`` as point-light + stick-figure MP4s with the study's
    ``display`` settings, at one shared scale, each with its points file beside it
    (``<sid>.points.json``, :mod:`stimuli.points_file`: what a page draws on a canvas),
    recording each file (SHA-256, frames, fps, scale and the caller's facts; ``points``:
    the points file and its SHA-256) for the manifest.

    The scale (pixels per skeleton unit) is fitted once to ``scale_clip`` and shrunk by
    ``margin`` (below 1 when styled clips may reach further than the one fitted).
    ``synthetic`` (the study's walks come from the procedural walker) is recorded with
    every stimulus."""

    def __init__(self, out, display: BuildDisplay, scale_clip, *, margin: float = 1.0, synthetic: bool = False):
        self.out = Path(out)
        (self.out / "stimuli").mkdir(parents=True, exist_ok=True)
        self.style, self.camera, self.scale = display_setup(display, scale_clip, margin=margin)
        self.synthetic = bool(synthetic)
        self.stimuli = []

    def __call__(self, clip, sid, cls, condition, **facts):
        """Write ``stimuli/<sid>.mp4`` and ``stimuli/<sid>.points.json``; returns the rendered
        stimulus (frames etc.)."""
        from stimuli.display import Manipulations, build_stimulus
        from stimuli.output import sha256, write_mp4
        from stimuli.points_file import points_path, write_points

        stim = build_stimulus(clip, camera=self.camera, style=self.style, manipulations=Manipulations(),
                              scale=self.scale, treadmill=False)
        path = write_mp4(stim.frames, self.out / "stimuli" / f"{sid}.mp4", clip.fps)
        digest = sha256(path)
        # the same points, for a page that draws the stimulus on a canvas (affectlab online)
        points = write_points(stim, points_path(path), sid=sid, sha256_mp4=digest, synthetic=self.synthetic)
        self.stimuli.append({"id": sid, "class": cls, "condition": condition, "file": f"stimuli/{path.name}",
                             "sha256": digest, "points": {"file": f"stimuli/{points.name}", "sha256": sha256(points)},
                             "frames": int(stim.frames.shape[0]), "fps": float(clip.fps),
                             "scale_px_per_unit": self.scale, "synthetic": self.synthetic, **facts})
        return stim
