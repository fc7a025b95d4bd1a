"""Shared figure handling for the analysis reports.

:func:`report_style` wraps the drawing of report figures: the Agg backend for the
duration (:func:`motion_core._plotting.agg_backend`) and seaborn's paper theme inside an
``rc_context``, so neither the caller's backend nor its rcParams change.
:func:`save_figure` writes PNG and SVG with a ``SIMULATED data`` footer on figures of
simulated data.
"""
from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

from motion_core._plotting import agg_backend
from motion_core.infrastructure.docs import fill_doc

SIMULATED_FOOTER = "SIMULATED data (affectlab observer model): no person took part"
SYNTHETIC_MOTION_FOOTER = "SYNTHETIC motion (affectlab's procedural walker): not motion capture"


@contextmanager
def report_style():
    """Agg backend and the report theme for the block; yields ``pyplot``."""
    import matplotlib
    import seaborn as sns

    with agg_backend() as plt, matplotlib.rc_context():
        sns.set_theme(style="whitegrid", context="paper")
        matplotlib.rcParams["svg.fonttype"] = "none"  # SVG text stays text: searchable and editable
        yield plt


@fill_doc
def save_figure(fig, folder, name: str, *, synthetic: bool | str, footer: str = SIMULATED_FOOTER) -> str:
    """Save ``fig`` as ``<name>.png`` and ``<name>.svg`` in ``folder``, close it and
    return the PNG's file name. Simulated data get a red ``footer`` below the axes
    (:data:`SYNTHETIC_MOTION_FOOTER` for figures of walker motion rather than of
    simulated participants); a text ``synthetic`` (a mixed sample's
    :attr:`~analysis.sample.Sample.synthetic`) is the footer itself.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure; it is closed.
    folder : str or Path
        The report folder (existing).
    name : str
        The files' stem.
    %(synthetic)s
    footer : str, default SIMULATED_FOOTER
        The footer of a wholly simulated figure.

    Returns
    -------
    str
        ``"<name>.png"``.
    """
    import matplotlib.pyplot as plt

    if synthetic:
        fig.text(0.5, -0.01, synthetic if isinstance(synthetic, str) else footer, ha="center", va="top", fontsize=8,
                 color="#b00020", fontweight="bold")
    # Lay the figure out and find its tight box once, for both files: savefig's own
    # bbox_inches="tight" draws the figure twice per file and its layout engine runs again
    # on each draw (this halves the time a report spends saving figures)
    fig.draw_without_rendering()
    box = fig.get_tightbbox().padded(0.1)
    fig.set_layout_engine("none")   # keeps the positions the draw above computed
    for ext in ("png", "svg"):
        fig.savefig(Path(folder) / f"{name}.{ext}", dpi=120, bbox_inches=box)
    plt.close(fig)
    return f"{name}.png"
