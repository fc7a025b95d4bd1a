"""``affectlab online build``: a built study as a site folder that ``affectlab online serve``
serves (format ``affectlab-site/1``)::

    SITE/index.html            the page (studies/online/web/index.html)
    SITE/static/               app.js, app.css, plugin-affectlab-motion.js, motion-player.js
                               (stimuli/web) and vendor/ (jsPsych and its plugins, with their
                               licences: scripts/build_online_assets.sh)
    SITE/study/                the built study as it is: study.yaml, manifest.json and every
                               file the study names (the server loads it with the lab's own
                               code, which reads the videos' headers), each stimulus's points
                               file beside its MP4 (same relative path as in the study)
    SITE/site.json             what was built: study, versions, platform, the files the page
                               may fetch (``public``) and every file's sha256
    SITE/public/, SITE/*.jzip  with ``--platform jatos|static`` only: the site without a server
                               (:mod:`studies.online.serverless`, :mod:`studies.online.jatos`)

The page draws every stimulus from its points file (``stimuli/<sid>.points.json``); the
stimulus MP4s are public only when the study shows videos (a questionnaire item's media);
otherwise they stay in ``study/`` for the server alone. A study built before points files
existed is refused in one line that says how to rebuild it.

The output folder follows the project's rule (:mod:`motion_core.infrastructure.outputs`):
new, empty or an earlier site (``site.json``), never a folder of other things; no link is
followed, out of the output or out of the study; the site is written beside the output
and takes its place only when complete.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from datetime import datetime, timezone
from pathlib import Path

from motion_core.errors import ParameterError
from stimuli.output import sha256

__all__ = ["FORMAT", "PLATFORMS", "build_site", "page_files"]

FORMAT = "affectlab-site/1"
PLATFORMS = ("self", "jatos", "static")
"""``self``: a site ``affectlab online serve`` serves; ``jatos``: also ``SITE/public/`` and
``SITE/<dir>.jzip``, a JATOS study archive (:mod:`studies.online.jatos`); ``static``: also
``SITE/public/``, a folder any web host serves, the results downloaded by the participant
(or posted to ``post_url``) and read by ``affectlab online import``
(:mod:`studies.online.serverless`)."""
PAGE_FILES = ("transport.js", "app.js", "app.css", "plugin-affectlab-motion.js")
RESERVED = ("index.html", "static", "api", "site.json")
"""First path parts a study's public file may not have (the page's own addresses)."""


def page_files() -> dict:
    """The page's files: site path -> the packaged source file (index.html, static/...).

    Returns
    -------
    dict of str to Path
        ``"index.html"``, ``"static/app.js"``, ..., ``"static/vendor/..."``.
    """
    from motion_core.infrastructure.shipped import shipped_path

    web = shipped_path("studies.online", "web")
    files = {"index.html": web / "index.html", "static/motion-player.js": shipped_path("stimuli", "web/motion-player.js")}
    files.update({f"static/{name}": web / name for name in PAGE_FILES})
    files.update({f"static/vendor/{p.name}": p for p in sorted((web / "vendor").iterdir()) if p.is_file()})
    missing = [site for site, src in files.items() if not src.is_file()]
    if missing:
        raise ParameterError(f"the page's files are incomplete ({', '.join(missing)} missing from {web}); "
                             f"reinstall affectlab (the vendored files: scripts/build_online_assets.sh)")
    return files


def _named_files(model, base: Path) -> set:
    """Every existing file inside ``base`` that the loaded study names (its fields hold
    resolved paths: stimuli, item media and examples, instructions, consent or debriefing
    files), found by walking the model's values."""
    found = set()

    def walk(value):
        if isinstance(value, dict):
            for v in value.values():
                walk(v)
        elif isinstance(value, (list, tuple)):
            for v in value:
                walk(v)
        elif isinstance(value, str) and os.path.isabs(value):
            path = Path(value)
            if path.is_file() and path.resolve().is_relative_to(base):
                found.add(path.resolve().relative_to(base).as_posix())
    walk(model.model_dump())
    return found


def _checked_source(study_dir: Path, rel: str) -> Path:
    """``study_dir / rel`` when neither it nor a folder on its way is a link; else refused."""
    path = study_dir
    for part in Path(rel).parts:
        path = path / part
        if path.is_symlink():
            raise ParameterError(f"{study_dir}: {path.relative_to(study_dir)} is a symbolic link; a site copies "
                                 f"the study's own files and follows no link (copy the file into the study)")
    return path


def _study_files(study, study_dir: Path) -> tuple:
    """(every file of the study to copy, the ones the page may fetch), paths relative to
    ``study_dir``; refused when a stimulus has no points file."""
    from stimuli.points_file import points_path

    from ..session.items import media_kind

    base = study_dir.resolve()
    named = _named_files(study, base) | {"study.yaml", "manifest.json"}
    stimuli = sorted({Path(str(s.file)).resolve().relative_to(base).as_posix()
                      for b in study.blocks if b.type != "questionnaire" for s in b.stimuli})
    missing = [s for s in stimuli if not (base / points_path(s)).is_file()]
    if missing:
        raise ParameterError(f"{study_dir}: {missing[0]} has no points file ({points_path(missing[0]).as_posix()}; "
                             f"{len(missing)} of {len(stimuli)} stimuli have none): the study was built before "
                             f"points files were written; rebuild it with this affectlab (its type's build command "
                             f"with --overwrite, or into a new folder), then build the site")
    points = {points_path(s).as_posix() for s in stimuli}
    media = set()
    for block in study.blocks:
        if block.type == "questionnaire":
            for item in block.expanded():
                for f in (item.media, item.example and item.example.media):
                    if f:
                        media.add(Path(str(f)).resolve().relative_to(base).as_posix())
    shows_video = any(media_kind(m) == "video" for m in media)
    public = points | media | (set(stimuli) if shows_video else set())
    for rel in sorted(public):
        if Path(rel).parts[0] in RESERVED:
            raise ParameterError(f"{study_dir}: {rel}: a study's file may not lie under {Path(rel).parts[0]!r}, an "
                                 f"address of the page ({', '.join(RESERVED)}); move it and rebuild the study")
    return sorted(named | points), sorted(public)


def _serverless_copies(work: Path, study, study_dir: Path, platform: str, public: list, slots, post_url) -> tuple:
    """Write ``work/public``'s computed files (page, study info, plans); returns (the files
    to copy into it, the extra site.json entries)."""
    from motion_core.infrastructure.storage import replace_file

    from . import serverless

    computed, site_id = serverless.serverless_files(study, platform, slots, post_url)
    computed["index.html"] = serverless.page_html(page_files()["index.html"].read_text(encoding="utf-8"),
                                                  platform, post_url).encode()
    for rel, data in computed.items():
        (work / "public" / rel).parent.mkdir(parents=True, exist_ok=True)
        replace_file(work / "public" / rel, data, mode=0o644)
    copies = {f"public/{k}": v for k, v in serverless.public_copies(page_files(), study_dir, public).items()}
    return copies, {"site_id": site_id, "slots": len(computed) - 3, "post_url": post_url}


def _write_site(work: Path, study, study_dir: Path, platform: str, slots=None, post_url=None, code=None) -> dict:
    """Write the site into the empty folder ``work``; returns site.json's content."""
    import motion_core
    from motion_core.infrastructure.storage import fsync_folder, replace_file

    from ..texts import study_title

    files, public = _study_files(study, study_dir)
    copies = {site: src for site, src in page_files().items()}
    copies.update({f"study/{rel}": _checked_source(study_dir, rel) for rel in files})
    extra = {}
    if platform != "self":
        more, extra = _serverless_copies(work, study, study_dir, platform, public, slots, post_url)
        copies.update({site: _checked_source(study_dir, src.relative_to(study_dir).as_posix())
                       if Path(src).is_relative_to(study_dir) else src for site, src in more.items()})
    hashes = {}
    for site, src in sorted(copies.items()):
        dest = work / site
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, dest, follow_symlinks=False)
        with open(dest, "rb") as f:
            os.fsync(f.fileno())
        hashes[site] = sha256(dest)
    if platform == "jatos":
        from .jatos import dir_name, write_jzip

        jzip = write_jzip(work / "public", work / f"{dir_name(study)}.jzip", study, study_title(study), code)
        with open(jzip, "rb") as f:
            os.fsync(f.fileno())
        copies[jzip.name] = jzip
        hashes[jzip.name] = sha256(jzip)
    for path in sorted((work / "public").rglob("*")) if platform != "self" else ():
        rel = path.relative_to(work).as_posix()
        if path.is_file() and rel not in hashes:     # the computed files (page, study info, plans)
            hashes[rel] = sha256(path)
    for folder in sorted({(work / s).parent for s in hashes}, key=lambda p: len(p.parts), reverse=True):
        fsync_folder(folder)
    info = {"format": FORMAT, "written_by": "affectlab online build",
            "study": {"name": study.name, "version": study.version, "title": study_title(study)},
            "study_file": "study/study.yaml", "affectlab": motion_core.__version__, "platform": platform,
            "built_utc": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "public": public, **extra, "files": dict(sorted(hashes.items()))}
    replace_file(work / "site.json", json.dumps(info, indent=1) + "\n", mode=0o644)
    return info


def _is_site(folder: Path) -> bool:
    try:
        return json.loads((folder / "site.json").read_text(encoding="utf-8")).get("format") == FORMAT
    except (OSError, ValueError, AttributeError):
        return False


def build_site(study_dir, out, *, platform: str = "self", slots: int | None = None, post_url: str | None = None,
               completion_code: str | None = None) -> dict:
    """Build the site of a built study (see the module docstring) into ``out``.

    Parameters
    ----------
    study_dir : str or Path
        A built study's folder (``study.yaml``, ``manifest.json``, its stimuli with their
        points files).
    out : str or Path
        The site folder: new, empty or an earlier site (replaced, saying so).
    platform : {"self", "jatos", "static"}
        Where it runs: ``self``, a site ``affectlab online serve`` serves; ``jatos``, a
        JATOS study archive; ``static``, any web host (see :data:`PLATFORMS`).
    slots : int, optional
        ``jatos`` and ``static``: how many participant plans the site holds
        (:data:`studies.online.serverless.DEFAULT_SLOTS` by default).
    post_url : str, optional
        ``static``: an https address each saved record is also posted to.
    completion_code : str, optional
        ``jatos``: Prolific's completion code, JATOS's end redirect (``serve`` takes its own).

    Returns
    -------
    dict
        The site's ``site.json``.
    """
    from motion_core.infrastructure.outputs import output_state, recover_stale, replaced_when_complete

    from ..config import load_study

    from .serverless import check_post_url, check_slots

    if platform not in PLATFORMS:
        raise ParameterError(f"--platform: must be one of {', '.join(PLATFORMS)}; got {platform!r}")
    if platform == "self" and (slots is not None or post_url is not None):
        raise ParameterError("--slots, --post-url: only for --platform jatos or static (a served site assigns "
                             "participants itself)")
    if platform == "jatos" and post_url is not None:
        raise ParameterError("--post-url: only for --platform static (JATOS stores the results itself)")
    if completion_code is not None and (platform != "jatos" or not re.fullmatch(r"[A-Za-z0-9]{1,32}",
                                                                                 completion_code)):
        raise ParameterError(f"--completion-code: only for --platform jatos, 1 to 32 letters and digits; got "
                             f"{completion_code[:40]!r} with --platform {platform}")
    slots = check_slots(slots) if platform != "self" else None
    post_url = check_post_url(post_url)
    study_dir, out = Path(study_dir), Path(out)
    if not (study_dir / "study.yaml").is_file() or not (study_dir / "manifest.json").is_file():
        raise ParameterError(f"{study_dir}: not a built study (no study.yaml and manifest.json); build the study "
                             f"first (e.g. affectlab additivity build ... -o {study_dir})")
    for name in ("study.yaml", "manifest.json"):
        _checked_source(study_dir, name)
    if out.resolve().is_relative_to(study_dir.resolve()) or study_dir.resolve().is_relative_to(out.resolve()):
        raise ParameterError(f"-o {out}: the site must be a folder outside the study {study_dir} (and not hold it)")
    recover_stale(out, in_place=False)          # what a killed earlier build left beside it
    state = output_state(out, ours=_is_site, what="site", marker="site.json")
    # resolved: the files the study names are found by their absolute paths (a relative STUDY_DIR lost the MP4s)
    study = load_study(study_dir.resolve() / "study.yaml")
    if state == "earlier":
        with replaced_when_complete(out, what="site") as work:
            return _write_site(Path(work), study, study_dir, platform, slots, post_url, completion_code)
    out.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{out.name}.new-", dir=out.parent))
    os.chmod(work, 0o755)                      # served to a web server's user: mkdtemp's 0700 is not
    try:
        info = _write_site(work, study, study_dir, platform, slots, post_url, completion_code)
        if state == "empty":
            out.rmdir()
        os.replace(work, out)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    return info
