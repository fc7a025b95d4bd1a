"""Pairs of real walks for the warping benchmarks (shared Bandai data, or the synthetic
walker when the data folder is absent)."""
from __future__ import annotations

import sys

import numpy as np
from _timing import BANDAI, ROOT

sys.path.insert(0, str(ROOT))

from motion_core import generate_walk, read_bvh  # noqa: E402
from motion_core.warping.comparison import cut_pairs, moving_joint_angles as joint_angles  # noqa: E402


def source_clips(synthetic: bool = False):
    """The walks the pairs are cut from (the synthetic walker's with ``synthetic``)."""
    files = [] if synthetic else sorted(BANDAI.glob("dataset-*/*.bvh"))
    if files:
        return [read_bvh(f) for f in files], "Bandai"
    return [generate_walk(s, trial=t, cycles=12, fps=30) for s in ("neutral", "sad", "happy", "tired")
            for t in (1, 2)], "synthetic walker"


def length_pairs(lengths, *, seed: int = 0, synthetic: bool = False):
    """For each length L: a reference of L frames and an input of about 1.1 L frames,
    cut from two different walks that are long enough."""
    clips, source = source_clips(synthetic)
    return cut_pairs([joint_angles(c) for c in clips], lengths, np.random.default_rng(seed)), source
