"""What a site folder holds for the server (:mod:`studies.online.site` writes it): the
study's ``study.yaml`` (``SITE/site.json``'s ``study_file``, else ``SITE/study/study.yaml``
or ``SITE/study.yaml``) and the study files the page may fetch (``site.json``'s
``public``, else every stimulus, its points file and each item's media), never a file
outside the study's folder.
"""
from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictStr, ValidationError

from motion_core.errors import ParameterError

from . import plan as plans
from .rows import one_line


def find_study(site) -> Path:
    """The built study's ``study.yaml`` in a site folder: ``SITE/study/study.yaml``, else
    ``SITE/study.yaml``.

    Parameters
    ----------
    site : str or Path
        The site folder.

    Raises
    ------
    ParameterError
        If it has neither.
    """
    site = Path(site)
    if not site.is_dir():
        raise ParameterError(f"SITE {site}: is not a folder; give the folder 'affectlab online build' wrote")
    info = site_info(site)
    if info is not None:
        path = site / info.study_file
        if ".." in Path(info.study_file).parts or Path(info.study_file).is_absolute() or not path.is_file():
            raise ParameterError(f"{site / 'site.json'}: study_file: must name the study.yaml inside the site; got "
                                 f"{info.study_file[:80]!r}")
        return path
    for candidate in (site / "study" / "study.yaml", site / "study.yaml"):
        if candidate.is_file():
            return candidate
    raise ParameterError(f"SITE {site}: holds no study (study/study.yaml); give the folder 'affectlab online build' "
                         f"wrote")


class SiteInfo(BaseModel):
    """What the server reads of ``SITE/site.json`` (:mod:`studies.online.site`): the study
    file and the study's files the page may fetch."""

    model_config = ConfigDict(extra="ignore")
    format: Literal["affectlab-site/1"]
    study_file: Annotated[StrictStr, Field(max_length=300)] = "study/study.yaml"
    public: Annotated[list[Annotated[StrictStr, Field(max_length=300)]], Field(max_length=100000)] = []


def site_info(site) -> SiteInfo | None:
    """``SITE/site.json`` checked, or None for a site without one.

    Parameters
    ----------
    site : str or Path
        The site folder.

    Raises
    ------
    ParameterError
        A ``site.json`` that is not JSON or not of the format, naming it and the key.
    """
    path = Path(site) / "site.json"
    if not path.is_file():
        return None
    try:
        return SiteInfo.model_validate_json(path.read_bytes())
    except ValidationError as exc:
        raise ParameterError(f"{path}: {one_line(exc)}") from None


def public_files(site):
    """The study files ``SITE/site.json`` lets the page fetch (paths relative to the
    study), or None without a ``site.json`` (then every stimulus and item file is).

    Parameters
    ----------
    site : str or Path
        The site folder.
    """
    info = site_info(site)
    return None if info is None else set(info.public)


def study_files(study, public=None) -> dict:
    """Site path -> file of everything the page may fetch of the study: each video, its
    points file beside it, each item's media (and nothing else of the folder); with
    ``public``, only those of them it lists.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    public : set of str, optional
        The paths the site's ``site.json`` makes public.
    """
    out = {}
    files = [str(s.file) for b in study.blocks for s in b.stimuli]
    for block in study.blocks:
        if block.type == "questionnaire":
            files += [str(f) for i in block.expanded() for f in (i.media, i.example and i.example.media) if f]
    base = Path(study.source).resolve().parent
    for f in files:
        if not Path(f).resolve().is_relative_to(base):
            continue   # a file outside the study folder (or a link out of it) is never served
        rel = plans.relative_file(study, f)
        out[rel] = Path(f)
        if rel.endswith(".mp4"):
            points = Path(f).with_suffix("").with_name(Path(f).stem + ".points.json")
            out[rel[:-4] + ".points.json"] = points
    return out if public is None else {k: v for k, v in out.items() if k in public}
