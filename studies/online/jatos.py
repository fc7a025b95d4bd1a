"""``online build --platform jatos``: the site as a JATOS study archive (``.jzip``).

A JZIP (JATOS's "study archive", https://www.jatos.org/JATOS-Study-Archive-JZIP) is a ZIP
file holding the study's assets folder and a ``.jas`` file, the study properties as JSON
(``{"version": "3", "data": {uuid, title, description, groupStudy, linearStudy,
allowPreview, dirName, comments, jsonData, endRedirectUrl, studyEntryMsg, componentList:
[{uuid, title, htmlFilePath, reloadable, active, comments, jsonData}]}}``). The assets are
the serverless site (``SITE/public/``, :mod:`studies.online.serverless`); the one
component is its ``index.html``, reloadable (a reload resumes the session from the
browser's storage). The study's UUID is derived from the study's name (uuid5), so a
rebuilt archive imported again replaces the study in JATOS rather than adding a second one.

Not checked against a running JATOS (none is available here): that JATOS accepts the
archive (only its documented layout and example are followed; ``batchList`` is left out,
JATOS then makes its default batch) and that its jatos.js behaves as the page expects
(the tests run the page with a stand-in ``jatos`` object).
"""
from __future__ import annotations

import json
import re
import uuid
import zipfile
from pathlib import Path

JAS_VERSION = "3"
NAMESPACE = uuid.UUID("5a0c8d3e-affe-4c1b-9d7e-0a1b2c3d4e5f")
"""The namespace of the study's and component's UUIDs (uuid5 of the study name)."""
ZIP_TIME = (2020, 1, 1, 0, 0, 0)
PROLIFIC_END = "https://app.prolific.com/submissions/complete?cc={code}"
"""Every member's time: the same study gives the same archive."""


def dir_name(study) -> str:
    """The study assets folder's name in JATOS: ``affectlab_<study name>`` in letters,
    digits and ``_`` (JATOS's rule for directory names).

    Parameters
    ----------
    study : studies.config.Study
        The study.
    """
    return "affectlab_" + re.sub(r"[^A-Za-z0-9_]", "_", study.name)[:60]


def jas(study, title: str, completion_code: str | None = None) -> dict:
    """The ``.jas`` study properties of ``study``.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    title : str
        The study's title (shown in JATOS).
    completion_code : str, optional
        Prolific's completion code: JATOS redirects there when the page ends the study
        (``endRedirectUrl``, after the last record was appended).
    """
    key = f"affectlab:{study.name}"
    return {"version": JAS_VERSION, "data": {
        "uuid": str(uuid.uuid5(NAMESPACE, key)), "title": title or study.name,
        "description": f"affectlab study {study.name} version {study.version}: built by 'affectlab online build "
                       f"--platform jatos'; import the results with 'affectlab online import'",
        "groupStudy": False, "linearStudy": False, "allowPreview": False, "dirName": dir_name(study),
        "comments": "", "jsonData": None, "endRedirectUrl": PROLIFIC_END.format(code=completion_code) if completion_code else "", "studyEntryMsg": None,
        "componentList": [{"uuid": str(uuid.uuid5(NAMESPACE, key + ":session")), "title": "Session",
                           "htmlFilePath": "index.html", "reloadable": True, "active": True, "comments": "",
                           "jsonData": None}]}}


def write_jzip(public: Path, out: Path, study, title: str, completion_code: str | None = None) -> Path:
    """Write ``out`` (a ``.jzip``): the ``.jas`` file and ``public``'s files under the
    study's assets folder.

    Parameters
    ----------
    public : Path
        The serverless site folder (``SITE/public``).
    out : Path
        The archive to write (inside the site being built).
    study : studies.config.Study
        The study.
    title : str
        The study's title.
    completion_code : str, optional
        Prolific's completion code (:func:`jas`).
    """
    props = jas(study, title, completion_code)
    folder = props["data"]["dirName"]
    files = sorted(p for p in Path(public).rglob("*") if p.is_file())
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as z:
        info = zipfile.ZipInfo(f"{folder}.jas", ZIP_TIME)
        info.compress_type = zipfile.ZIP_DEFLATED
        z.writestr(info, json.dumps(props, indent=2) + "\n")
        for path in files:
            info = zipfile.ZipInfo(f"{folder}/{path.relative_to(public).as_posix()}", ZIP_TIME)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            z.writestr(info, path.read_bytes())
    return out
