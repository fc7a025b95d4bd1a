"""Draw docs/images/architecture.png: affectlab's packages and the one-way flow of data.

    .venv/bin/python scripts/architecture_diagram.py [OUT.png]

The boxes are the top-level packages (and the parts of them a developer looks for); the
arrows are the flow of data, files → motion_core → stimuli → studies → analysis. A package
imports those to its left (and ``motion_core.infrastructure``, which all stand on); the one
exception is the way back from data to the commands: ``studies``' command line, ``reproduce``
and the demo call ``analysis``, while ``analysis`` reads data files and never imports
``studies``.
"""
from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch  # noqa: E402

OUT = Path(__file__).resolve().parents[1] / "docs" / "images" / "architecture.png"

# (title, lines, x, width); all columns share one height
COLUMNS = [
    ("files", ["motion capture", "BVH · ASF/AMC · C3D", "study YAMLs", "", "session data", "(BIDS TSV + JSON)"], 0.0, 1.7),
    ("motion_core", ["clips, skeleton families", "preparation, gait cycles", "warping: UTW · DTW · CTW · CoTW",
                     "style: extraction, RBF", "recognition: ensembles", "synthetic walker"], 2.1, 2.9),
    ("stimuli", ["projection", "point-light and", "stick-figure rendering", "stimulus sets", "and manifests", "video · canvas points"],
     5.4, 2.1),
    ("studies", ["study types, one package each:", "additivity · style ·", "recognition · questionnaire",
                 "registry → CLI (affectlab TYPE …)", "session runner (PsychoPy) · online", "simulation · reproduce · editor"],
     7.9, 3.0),
    ("analysis", ["DataFolder (read once)", "one result base:", "summary() · tables()", "per type: model, stats,",
                  "figures, report", "exports: CSV · SPSS"], 11.3, 2.5),
]
TOP, HEIGHT = 4.2, 3.2


def draw(out: Path = OUT) -> Path:
    fig, ax = plt.subplots(figsize=(13.8, 5.4), dpi=110)
    for title, lines, x, width in COLUMNS:
        ax.add_patch(FancyBboxPatch((x, TOP - HEIGHT), width, HEIGHT, boxstyle="round,pad=0.04",
                                    facecolor="#f3f6fb" if title != "files" else "#fdf6e3", edgecolor="#34495e"))
        ax.text(x + width / 2, TOP - 0.32, title, ha="center", va="center", fontsize=12, weight="bold",
                family="monospace" if title != "files" else None)
        for k, line in enumerate(lines):
            ax.text(x + width / 2, TOP - 0.85 - 0.42 * k, line, ha="center", va="center", fontsize=9)
    for (_, _, x0, w0), (_, _, x1, _) in zip(COLUMNS, COLUMNS[1:]):
        ax.add_patch(FancyArrowPatch((x0 + w0 + 0.03, TOP - HEIGHT / 2), (x1 - 0.03, TOP - HEIGHT / 2),
                                     arrowstyle="-|>", mutation_scale=18, color="#c0392b", lw=2))
    # what all stand on, and what stands beside
    ax.add_patch(FancyBboxPatch((2.1, 0.05), 11.7, 0.6, boxstyle="round,pad=0.04", facecolor="#eaf2e3",
                                edgecolor="#34495e"))
    ax.text(7.95, 0.35, "motion_core.infrastructure: file schemas (pydantic) · YAML with line numbers · durable "
            "storage · the output-folder rule", ha="center", va="center", fontsize=9.5)
    ax.add_patch(FancyBboxPatch((7.9, 4.55), 3.0, 0.75, boxstyle="round,pad=0.04", facecolor="#fbeee6",
                                edgecolor="#34495e"))
    ax.text(9.4, 5.07, "consent", ha="center", va="center", fontsize=12, weight="bold", family="monospace")
    ax.text(9.4, 4.75, "forms · identity apart · withdrawal", ha="center", va="center", fontsize=9)
    ax.text(0.0, 5.05, "affectlab: data flows one way, left to right.\nanalysis reads the data files and never imports studies;\nstudies' commands call analysis.",
            ha="left", va="center", fontsize=10.5, style="italic")
    ax.set_xlim(-0.1, 13.9)
    ax.set_ylim(-0.05, 5.45)
    ax.axis("off")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    plt.close(fig)
    return out


if __name__ == "__main__":
    print(draw(Path(sys.argv[1]) if len(sys.argv) > 1 else OUT))
