"""The examples gallery's image scraper for figures the library writes to files.

affectlab's figures are written by the library itself (:func:`stimuli.output.contact_sheet`,
:func:`motion_core.warping.plots.plot_warp`, the analysis reports' figures), which close
their matplotlib figure once the file is saved; sphinx-gallery's matplotlib scraper sees
only open figures. So an example keeps the path of each image it wants shown in a
variable (a :class:`pathlib.Path`, or a list of them), and this scraper puts every PNG
named so, written or rewritten since it was last shown, under the block that wrote it:
the page shows the very file a user running the script gets.
"""
from __future__ import annotations

import shutil
from pathlib import Path

from sphinx_gallery.scrapers import figure_rst

# Per example file: the images already shown and their modification times.
_shown: dict[str, dict[Path, int]] = {}


def _image_paths(value) -> list[Path]:
    """The PNG paths a global variable holds (itself, or the members of a list or tuple)."""
    candidates = value if isinstance(value, (list, tuple)) else [value]
    return [p for p in candidates if isinstance(p, Path) and p.suffix.lower() == ".png"]


def written_images(block, block_vars, gallery_conf) -> str:
    """sphinx-gallery scraper: the PNG files held in the example's variables that are new
    or changed since the previous block, oldest first, copied into the gallery's image
    folder; returns their reST."""
    shown = _shown.setdefault(str(block_vars["src_file"]), {})
    found = {}
    for value in list(block_vars["example_globals"].values()):
        for path in _image_paths(value):
            if path.is_file():
                found[path.resolve()] = path.stat().st_mtime_ns
    new = sorted((p for p, mtime in found.items() if shown.get(p) != mtime), key=found.get)
    copies = []
    for path, target in zip(new, block_vars["image_path_iterator"]):
        shutil.copyfile(path, target)
        shown[path] = found[path]
        copies.append(target)
    return figure_rst(copies, gallery_conf["src_dir"])
