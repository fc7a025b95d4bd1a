"""From the experts' saved sets to the feature sets synthesis uses (Etemad 2014, 7.5.2-7.6.3).

Per theme, every expert's finished set enters Eq. 7.5 (``motion_core.style.aggregate``:
per DOF, RBFs sorted by centre, averaged slot by slot over the experts who used that
slot). The averaged features are then grouped into entries as Table 7.4 words them: the
body part (left and right joints together, as the thesis's animators treated them),
the anatomical plane (the mapping the default sets use) and the kind of change (tilted,
a posture change, Fig. 7.9 type 1; increased or decreased swing, types 2-4). Entries are
ranked by how many experts edited them; ties by the larger peak of the averaged feature.

Written to the features folder (nothing is overwritten):

* ``<theme>.json``: the aggregated set, ranked, with ``metadata.aggregated_from_experts``;
  ``affectlab style synthesise --features`` and a synthesis study's ``feature_sets`` read it;
* ``table_7_4.csv`` (tidy: theme, rank, entry, body_part, plane, kind, experts, peak_deg,
  shape, dofs) and ``table_7_4.md`` (the thesis's layout, top 10 per theme);
* ``fig_7_8_body_parts.png``: experts who modified each body part, per theme;
* ``aggregation.json``: which experts entered which theme.
"""
from __future__ import annotations

import io
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from motion_core._plotting import agg_backend
from motion_core.infrastructure.storage import replace_file
from motion_core import read_bvh
from motion_core.families import joint_map
from motion_core.style import FeatureSet, aggregate, shape_type
from motion_core.style.rbf import Feature
from motion_core.style.themes import PLANES, THEMES, anatomical_channels, body_axes, tilt_direction

from .schemas import FeatureSetModel
from .sessions import EditorError, SessionStore

# Fig. 7.8's body parts (11, as the thesis's one-way ANOVA over F(10, 55) has), from the
# semantic joints; other joints (a dummy root, toes, fingers) are kept under their own name
BODY_PARTS = ("head", "neck", "shoulders", "elbows", "wrists", "torso U", "torso L", "hip", "thighs", "knees",
              "ankles")
_PART_OF = {"head": "head", "neck": "neck", "clavicle": "shoulders", "shoulder": "shoulders", "elbow": "elbows",
            "wrist": "wrists", "chest": "torso U", "spine": "torso L", "pelvis": "hip", "hip": "thighs",
            "knee": "knees", "ankle": "ankles", "toe": "toes", "fingers": "fingers"}
TOP = 10
OUTPUTS = ("table_7_4.csv", "table_7_4.md", "fig_7_8_body_parts.png", "aggregation.json")


@dataclass
class AggregationResult:
    """The aggregated sets per theme, the tidy Table 7.4, the body-part counts (Fig. 7.8)."""

    experts: dict                 # theme -> list of expert ids whose finished set entered
    sets: dict                    # theme -> FeatureSet
    table: object                 # pandas DataFrame, one row per entry
    body_parts: object            # pandas DataFrame: theme, body_part, experts
    files: list = field(default_factory=list)

    def summary(self) -> str:
        per = ", ".join(f"{t} {len(ids)}" for t, ids in self.experts.items())
        return (f"aggregated (Eq. 7.5) experts per theme: {per}; wrote {len(self.files)} files to "
                f"{Path(self.files[0]).parent if self.files else '-'} (feature sets, table_7_4.csv/.md, "
                f"fig_7_8_body_parts.png)")


class _Namer:
    """Body part, plane and kind of change of a DOF of the neutral."""

    def __init__(self, neutral):
        self.neutral = neutral
        sk = neutral.skeleton
        self.jm = joint_map(sk, family=neutral.metadata.get("family"))
        self.semantic = {j: s for s, j in self.jm.joints.items()}
        self.axes = body_axes(neutral, self.jm)
        self.plane_of = {}
        for planes in anatomical_channels(neutral).values():
            for plane, dof in planes.items():
                self.plane_of.setdefault(dof, PLANES[plane])

    def joint(self, dof: str) -> int:
        return self.neutral.skeleton.index(dof.rsplit(".", 1)[0])

    def part(self, dof: str) -> str:
        semantic = self.semantic.get(self.joint(dof))
        if semantic is None:
            return dof.rsplit(".", 1)[0]
        return _PART_OF[semantic.removeprefix("left_").removeprefix("right_")]

    def plane(self, dof: str) -> str:
        return self.plane_of.get(dof, dof.rsplit(".", 1)[1])

    def kind(self, feature: Feature) -> str:
        """tilted <direction>, increased swing or decreased swing (Table 7.4's words)."""
        curve = feature.evaluate(self.neutral.n_frames)
        if shape_type(feature.rbfs) == 1:
            j = self.joint(feature.dof)
            way = tilt_direction(self.neutral, j, feature.dof, float(np.mean(curve)),
                                 semantic=self.semantic.get(j, ""), axes=self.axes)
            return f"tilted {way}".strip()
        y = self.neutral.column(feature.dof)
        return "increased swing" if np.ptp(y + curve) >= np.ptp(y) else "decreased swing"


def _finished_sets(store: SessionStore) -> dict:
    """theme -> [(expert, FeatureSet)] of every finished theme in the folder."""
    out = {t: [] for t in THEMES}
    for expert in store.experts():
        session = store.read(expert)
        if session is None:
            continue
        for theme in THEMES:
            if session.steps[theme].status == "finished":
                data = store.load_set(expert, theme)
                out[theme].append((expert, FeatureSetModel.model_validate(data).to_feature_set(
                    source=store.path(expert, f"{theme}.json"))))
    return out


def _entries(theme: str, expert_sets: list, namer: _Namer):
    """Eq. 7.5 over one theme's sets, grouped and ranked into Table 7.4's entries."""
    averaged = aggregate([s for _, s in expert_sets], theme)
    groups = {}
    for f in averaged.features:
        groups.setdefault((namer.part(f.dof), namer.plane(f.dof)), []).append(f)
    rows = []
    for (part, plane), feats in groups.items():
        dofs = {f.dof for f in feats}
        n = sum(any(g.dof in dofs for g in s.features) for _, s in expert_sets)
        peak = max(float(np.max(np.abs(f.evaluate(namer.neutral.n_frames)))) for f in feats)
        lead = max(feats, key=lambda f: averaged.metadata["used_by"][f.dof])
        kind = namer.kind(lead)
        rows.append({"theme": theme, "entry": f"{part[0].upper() + part[1:]}: {kind} "
                                              f"({plane})", "body_part": part, "plane": plane, "kind": kind,
                     "experts": n, "peak_deg": peak, "shape": shape_type(lead.rbfs),
                     "dofs": " ".join(sorted(dofs)), "_features": feats})
    rows.sort(key=lambda r: (-r["experts"], -r["peak_deg"], r["entry"]))
    for rank, r in enumerate(rows, 1):
        r["rank"] = rank
    features = tuple(Feature(f.dof, f.rbfs, r["entry"]) for r in rows for f in r.pop("_features"))
    meta = {"aggregated_from_experts": len(expert_sets), "experts": [e for e, _ in expert_sets],
            "method": "Etemad (2014) Eq. 7.5: RBFs sorted by centre, averaged per slot over the experts using it",
            "used_by": averaged.metadata["used_by"], "neutral": namer.neutral.name}
    return FeatureSet(theme, features, meta), rows


def aggregate_sessions(sessions_dir, out) -> AggregationResult:
    """Aggregate every finished theme in ``sessions_dir`` into ``out`` (see the module).

    Parameters
    ----------
    sessions_dir : str or Path
        The editor's sessions folder (holding ``editor.json``).
    out : str or Path
        The folder the aggregated sets, Table 7.4 and Fig. 7.8 are written to.

    Raises
    ------
    EditorError
        If ``sessions_dir`` is not a sessions folder, or no expert finished a theme.
    """
    import pandas as pd

    sessions_dir, out = Path(sessions_dir), Path(out)
    if not (sessions_dir / "editor.json").is_file():
        raise EditorError(f"{sessions_dir}: not an editor sessions folder (no editor.json)")
    store = SessionStore(sessions_dir, sessions_dir / "neutral.bvh", [])
    found = _finished_sets(store)
    if not any(found.values()):
        raise EditorError(f"{sessions_dir}: no expert has finished a theme yet")
    taken = [name for name in (*OUTPUTS, *(f"{t}.json" for t in THEMES)) if (out / name).exists()]
    if taken:
        raise EditorError(f"{out} already holds {taken[0]}: aggregate into a new folder (nothing is overwritten)")
    namer = _Namer(read_bvh(sessions_dir / "neutral.bvh"))
    sets, rows, files = {}, [], []
    for theme, expert_sets in found.items():
        if expert_sets:
            sets[theme], theme_rows = _entries(theme, expert_sets, namer)
            rows += theme_rows
            files.append(out / f"{theme}.json")
            replace_file(files[-1], json.dumps(sets[theme].to_dict(), indent=2) + "\n", mode=0o644)
    table = pd.DataFrame(rows, columns=["theme", "rank", "entry", "body_part", "plane", "kind", "experts",
                                        "peak_deg", "shape", "dofs"])
    parts = _body_part_counts(found, namer)
    replace_file(out / "table_7_4.csv", table.to_csv(index=False), mode=0o644)
    replace_file(out / "table_7_4.md", table_markdown(table, {t: len(v) for t, v in found.items()}), mode=0o644)
    plot_body_parts(parts, out / "fig_7_8_body_parts.png")
    experts = {t: [e for e, _ in v] for t, v in found.items() if v}
    replace_file(out / "aggregation.json", json.dumps({"sessions": str(sessions_dir), "experts": experts},
                                                      indent=2) + "\n", mode=0o644)
    files += [out / name for name in OUTPUTS]
    return AggregationResult(experts, sets, table, parts, files)


def _body_part_counts(found: dict, namer: _Namer):
    """Experts who modified each body part, per theme (Fig. 7.8)."""
    import pandas as pd

    rows = []
    for theme, expert_sets in found.items():
        touched = [{namer.part(f.dof) for f in s.features} for _, s in expert_sets]
        extra = sorted(set().union(*touched) - set(BODY_PARTS)) if touched else []
        for part in (*BODY_PARTS, *extra):
            rows.append({"theme": theme, "body_part": part, "experts": sum(part in t for t in touched),
                         "of": len(expert_sets)})
    return pd.DataFrame(rows)


def table_markdown(table, n_experts: dict) -> str:
    """Table 7.4's layout: ranks down, themes across, each cell an entry and its count.

    Parameters
    ----------
    table : pandas.DataFrame
        The most used features: ``theme``, ``rank``, ``entry``, ``experts``.
    n_experts : dict of str to int
        Theme -> experts who finished it; themes without any are left out.
    """
    themes = [t for t in THEMES if n_experts.get(t)]
    lines = ["# Table 7.4: most used features per theme (aggregated expert sets, Eq. 7.5)", "",
             "Each cell: body part, kind of change (plane), and how many of the theme's experts edited it.", "",
             "| rank | " + " | ".join(f"{t} ({n_experts[t]} experts)" for t in themes) + " |",
             "|---|" + "---|" * len(themes)]
    for rank in range(1, TOP + 1):
        cells = []
        for t in themes:
            row = table[(table["theme"] == t) & (table["rank"] == rank)]
            cells.append("" if row.empty else f"{row.iloc[0]['entry']} ({row.iloc[0]['experts']}/{n_experts[t]})")
        if any(cells):
            lines.append(f"| {rank} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot_body_parts(parts, path) -> Path:
    """Fig. 7.8: one panel per theme, bars of the experts who modified each body part.

    Parameters
    ----------
    parts : pandas.DataFrame
        Per theme and body part, the experts who modified it (``theme``, ``experts``,
        ``of``: the theme's experts).
    path : str or Path
        The PNG written.
    """
    with agg_backend() as plt:
        return _plot_body_parts(plt, parts, path)


def _plot_body_parts(plt, parts, path) -> Path:
    themes = [t for t in THEMES if t in set(parts["theme"]) and parts[parts["theme"] == t]["of"].max() > 0]
    cols = 3
    rows = int(np.ceil(len(themes) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(13, 3.9 * rows), squeeze=False, sharey=True)
    top = int(parts["of"].max())
    for ax, theme in zip(axes.flat, themes):
        sub = parts[parts["theme"] == theme]
        ax.bar(range(len(sub)), sub["experts"], color="#3b6ea8")
        ax.set_xticks(range(len(sub)), sub["body_part"], rotation=50, ha="right", fontsize=10)
        ax.set_title(f"{theme} ({int(sub['of'].iloc[0])} experts)", fontsize=12)
        ax.set_ylim(0, top + 0.5)
        ax.set_yticks(range(0, top + 1))
        ax.set_ylabel("experts who modified it", fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    for ax in list(axes.flat)[len(themes):]:
        ax.set_visible(False)
    fig.suptitle("Fig. 7.8: number of experts who modified each body part", fontsize=13)
    fig.tight_layout()
    png = io.BytesIO()
    fig.savefig(png, format="png", dpi=110)
    plt.close(fig)
    replace_file(path, png.getvalue(), mode=0o644)
    return Path(path)
