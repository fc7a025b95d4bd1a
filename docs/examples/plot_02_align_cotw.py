"""
Align two walks with CoTW
=========================

Correlation-optimized time warping (CoTW, Etemad 2014, chapter 4) stretches and
squeezes an input walk, segment by segment, so that its channels line up with a
reference walk's: a slow, tired walk onto a brisk, energetic one, as in the thesis's
Figs. 4.8-4.12. Both walks here are **synthetic** (the built-in walker), two full
cycles each.
"""
# %%
# Two walks of different speed
# ----------------------------
# Both walk in place ("treadmill": the global displacement removed), so the
# alignment follows the limbs rather than the distance covered; the reference is
# another actor.
import shutil
import tempfile
from pathlib import Path

from motion_core import generate_walk, remove_global_displacement
from motion_core.preparation import unwrap_angles
from motion_core.warping import choose_parameters, cotw_clip, weight_preset
from motion_core.warping.plots import plot_search, plot_warp

tired = remove_global_displacement(generate_walk("tired", cycles=2, fps=30))
energetic = remove_global_displacement(
    generate_walk("energetic", actor_index=2, cycles=2, fps=30))
for clip in (tired, energetic):
    print(f"{clip.name}: {clip.n_frames} frames, {clip.duration:.2f} s "
          f"(cycle {clip.metadata['cycle_period']:.2f} s)")

# %%
# Choosing the segment length and the slack
# -----------------------------------------
# CoTW cuts the input into segments of about ``lambda`` frames whose ends may move by
# up to ``delta`` frames; Eq. 4.8 picks the pair with the largest correlation ``rho``
# to the reference, less ``v`` times the distortion ``h``. A small grid keeps this
# page quick; :func:`~motion_core.warping.choose_parameters` searches a finer one by
# default. The weights are the "full body" preset of Table 4.2.
weights = weight_preset(tired.skeleton, "full")
search = choose_parameters(
    unwrap_angles(tired).values, unwrap_angles(energetic).values, weights, v=0.5,
    segment_lengths=(10, 15, 20, 25, 30, 35, 40), slacks=(0, 3, 6, 9, 12),
    dof_names=tired.dof_names)
print(f"chosen: segment length lambda = {search.segment_length} frames, "
      f"slack delta = {search.slack} frames")

out = Path(tempfile.mkdtemp(prefix="affectlab_cotw_"))
search_figure = plot_search(search, out / "search.png")

# %%
# *The search over (lambda, delta) for the synthetic tired walk onto the synthetic
# energetic one; the ring marks the chosen pair, blank cells are pairs not allowed.*
#
# The warp
# --------
# :func:`~motion_core.warping.cotw_clip` gives the warped walk as a clip of the
# input's skeleton on the reference's frames, and the warp itself (segment
# boundaries, score). :func:`~motion_core.warping.plots.plot_warp` draws the four
# channels that move most: the reference in black, the input merely stretched to the
# same length (dashed) and the CoTW output in red, which follows the reference's
# timing.
warped, result = cotw_clip(tired, energetic, search.segment_length, search.slack)
print(f"{warped.name}: {warped.n_frames} frames")
print(f"segment boundaries on the reference: {result.boundaries.tolist()}")
print(f"score (weighted correlation, summed over segments): {result.score:.1f}")
warp_figure = plot_warp(tired, energetic, warped, result, out / "warp.png")
print(f"figures written to {out}")

# %%
# *Four channels of the synthetic walks before and after the warp.*

# %%
# The figures went to a temporary folder, removed once shown (keep ``out`` for
# your own walks).
shutil.rmtree(out)

# sphinx_gallery_thumbnail_number = 2
