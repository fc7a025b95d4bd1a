"""
Load and inspect a walk
=======================

A walk is a :class:`~motion_core.MotionClip`: a skeleton and one row of channel
values per frame. This example makes one with the built-in **synthetic** walker, reads
a real motion-capture walk (a Bandai-Namco BVH file) when the shared data folder is
there, says what each clip holds with :func:`~motion_core.describe`, and finds its
gait cycles with :func:`~motion_core.segment_cycles`.
"""
# %%
# A synthetic walk
# ----------------
# :func:`~motion_core.generate_walk` draws a walk from textbook gait curves: it is not
# motion capture, and its metadata says so (``synthetic``). Three full cycles at 30
# frames per second, with half a second of standing before and after.
import os
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from motion_core import describe, generate_walk, joint_map, load_motion, segment_cycles

walk = generate_walk("happy", cycles=3, fps=30)
facts = describe(walk)
print(walk.name)
print(f"{facts['frames']} frames at {facts['fps']:g} fps, {facts['duration']:.2f} s")
print(f"{facts['n_joints']} joints, {facts['n_dofs']} channels, "
      f"skeleton family {facts['family']!r}")
print(f"synthetic: {facts['synthetic']}")
print("first channels:", ", ".join(walk.dof_names[:4]), "...")

# %%
# The body regions of the additivity study (head, torso, arms, legs) are found from
# the joint names, so the same code works on other skeletons:
for region, joints in facts["regions"].items():
    print(f"{region}: {', '.join(joints)}")

# %%
# A real walk, when the data are there
# ------------------------------------
# The Bandai-Namco walks (CC BY-NC 4.0, Kobayashi et al. 2023) are not part of
# affectlab; the tests and these pages read them from the folder
# ``AFFECTLAB_SHARED_DATA`` names, or else from ``../shared/data`` (beside the
# checkout when run from it). Without them the example goes on with the synthetic
# walk alone.
data = Path(os.environ.get("AFFECTLAB_SHARED_DATA", "../shared/data"))
bvh = data / "bandai" / "dataset-2" / "dataset-2_walk_normal_001.bvh"
walks = {"SYNTHETIC walker, happy": walk}
if bvh.is_file():
    real = load_motion(bvh)
    real_facts = describe(real)
    walks["Bandai motion capture, normal (real)"] = real
    print(real.name)
    print(f"family {real_facts['family']}, {real_facts['n_joints']} joints, "
          f"{real_facts['duration']:.1f} s, up axis {real.up_axis}")
else:
    print(f"Note: no Bandai walk at {bvh}; showing the synthetic walk only "
          f"(set AFFECTLAB_SHARED_DATA to the shared data folder to read one).")

# %%
# Gait cycles
# -----------
# A cycle is one step of each foot, from one heel strike of the left foot to the
# next; :func:`~motion_core.segment_cycles` accepts the cycles that start and end in
# nearly the same pose, so they loop. The ankle heights show the steps: each foot
# lifts once per cycle. Heights are above the lowest point any joint reaches, in
# centimetres (both skeletons are in cm).
fig, axes = plt.subplots(len(walks), 1, figsize=(8, 2.7 * len(walks)), squeeze=False,
                         constrained_layout=True)
for ax, (title, clip) in zip(axes[:, 0], walks.items()):
    jmap = joint_map(clip.skeleton, family=clip.metadata.get("family"))
    up = "xyz".index(clip.up_axis)
    positions = clip.positions()
    floor = positions[:, :, up].min()
    t = np.arange(clip.n_frames) / clip.fps
    for side, colour in (("left", "tab:blue"), ("right", "tab:orange")):
        height = positions[:, jmap[f"{side}_ankle"], up] - floor
        ax.plot(t, height, color=colour, lw=1.2, label=f"{side} ankle")
    accepted = [c for c in segment_cycles(clip) if c.accepted]
    for k, cycle in enumerate(accepted):
        ax.axvspan(cycle.start / clip.fps, cycle.stop / clip.fps,
                   color="0.82" if k % 2 else "0.92", zorder=0)
    ax.set_title(f"{title}: {len(accepted)} accepted gait cycles (shaded)", fontsize=10)
    ax.set(xlabel="time (s)", ylabel="ankle height (cm)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
plt.show()

# %%
# Each cycle's closure error is the root-relative distance between its first and its
# closing pose (skeleton units, here centimetres); a small error loops without a jump.
for cycle in segment_cycles(walk):
    verdict = "accepted" if cycle.accepted else cycle.reason
    print(f"frames {cycle.start:3d}-{cycle.stop:3d}  {cycle.duration:.2f} s  "
          f"closure {cycle.closure_error:.2f} cm  {verdict}")
