"""Pairs of real walks for the warping benchmarks (shared Bandai data, or the synthetic
walker when the data folder is absent)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from motion_core import generate_walk, read_bvh  # noqa: E402
from motion_core.preparation import unwrap_angles  # noqa: E402

BANDAI = ROOT.parent / "shared" / "data" / "bandai"


def joint_angles(clip) -> np.ndarray:
    """Unwrapped rotation channels without the constant ones: the thesis's joint-angle
    trajectories (about 60 DOFs for Bandai)."""
    values = unwrap_angles(clip).values[:, clip.skeleton.rotation_mask]
    moving = values.std(axis=0) > 1e-6 * np.maximum(np.abs(values).max(axis=0), 1e-300)
    return values[:, moving]


def source_clips():
    files = sorted(BANDAI.glob("dataset-*/*.bvh"))
    if files:
        return [read_bvh(f) for f in files], "Bandai"
    return [generate_walk(s, trial=t, cycles=12, fps=30) for s in ("neutral", "sad", "happy", "tired")
            for t in (1, 2)], "synthetic walker"


def length_pairs(lengths, *, seed: int = 0):
    """For each length L: a reference of L frames and an input of about 1.1 L frames,
    cut from two different walks that are long enough."""
    clips, source = source_clips()
    rng = np.random.default_rng(seed)
    angles = [joint_angles(c) for c in clips]
    n = min(a.shape[1] for a in angles)
    pairs = []
    for L in lengths:
        L_in = int(round(1.1 * L))
        ok = [k for k, a in enumerate(angles) if a.shape[0] >= L_in]
        i, j = rng.choice(ok, 2, replace=False)
        pairs.append((angles[i][:L_in, :n], angles[j][:L, :n]))
    return pairs, source
