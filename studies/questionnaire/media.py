"""Questionnaire blocks into a build folder: the media files their items show are copied
into ``media/`` (so the folder is complete on the lab's computer, and a file changed
later cannot change a study that has run) and the block is written with those paths."""
from __future__ import annotations

import shutil
from pathlib import Path


def copy_media(path, out, copied: dict) -> str:
    """Copy ``path`` into ``out/media`` (once; a different file of the same name gets a
    numbered name) and return its path relative to ``out``. ``copied`` maps source
    paths to what they became and collects the manifest's entries.

    Parameters
    ----------
    path : str or Path
        A media file of the study definition.
    out : str or Path
        The build's folder.
    copied : dict
        Source path -> its manifest entry (``file``, ...); updated.
    """
    from stimuli.output import sha256

    source = Path(path).resolve()
    if str(source) in copied:
        return copied[str(source)]["file"]
    folder = Path(out) / "media"
    folder.mkdir(parents=True, exist_ok=True)
    target, k = folder / source.name, 1
    while target.exists() and sha256(target) != sha256(source):
        k += 1
        target = folder / f"{source.stem}_{k}{source.suffix}"
    shutil.copyfile(source, target)
    copied[str(source)] = {"file": f"media/{target.name}", "source": str(source), "sha256": sha256(target)}
    return copied[str(source)]["file"]


def session_block(block, out, copied: dict) -> dict:
    """A questionnaire block as the build's ``study.yaml`` holds it: media copied,
    instructions from a file inlined.

    Parameters
    ----------
    block : studies.session.items.QuestionnaireBlock
        A block of the questionnaire study.
    out : str or Path
        The build's folder; the media go into ``out/media``.
    copied : dict
        As :func:`copy_media`'s.
    """
    spec = block.model_dump(mode="json", exclude_none=True, exclude={"instructions_file"})
    spec["instructions"] = block.instruction_text() if block.instructions_file else block.instructions
    for item, item_spec in zip(block.items, spec["items"]):
        if item.media:
            item_spec["media"] = copy_media(item.media, out, copied)
        if item.example and item.example.media:
            item_spec["example"]["media"] = copy_media(item.example.media, out, copied)
    return spec
