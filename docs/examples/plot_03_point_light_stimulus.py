"""
Render a point-light stimulus with a manipulation
=================================================

A point-light display shows a walker as 17 dots on the joints (Etemad 2014, 5.2.5);
:func:`stimuli.display.build_stimulus` projects a clip, applies the manipulations of
perception experiments (inversion, mirroring, scrambling, limited-lifetime dots, mask
dots, speed, looping) and draws the frames. Here one gait cycle of a **synthetic** sad
walk is drawn as the thesis's stimuli (lines under dots), upside down, and with a mask
of noise dots, then laid out with :func:`stimuli.output.contact_sheet`, the figure the
command ``affectlab stimuli sheet`` writes.
"""
# %%
# One gait cycle
# --------------
# A stimulus loops one cycle, so it is cut at the start of a cycle and ends just before
# the pose it started in.
import shutil
import tempfile
from pathlib import Path

from motion_core import generate_walk
from motion_core.cycles import walk_cycles
from stimuli.display import DisplayStyle, Manipulations, build_stimulus
from stimuli.output import contact_sheet

walk = generate_walk("sad", cycles=3, fps=30)
cycle = walk_cycles(walk, order="middle")[0]
print(cycle)

# %%
# Four versions of the stimulus
# -----------------------------
# The canvas is small to keep this page quick (a lab stimulus would be 800 x 600 or
# larger); the camera is the default, 15 degrees to the figure's left and 15 degrees
# above. Manipulations that break the figure apart (spatial or phase scrambling,
# limited-lifetime dots) leave no segments to draw, so they are asked for with
# ``mode="points"``. Every random choice (the noise dots' places, the scrambled
# offsets) comes from the seed and is kept in the stimulus's ``record``, which
# ``affectlab stimuli render`` writes into the set's manifest.
figure = DisplayStyle(width=200, height=200, dot_radius=3, line_width=2)
dots = DisplayStyle(width=200, height=200, dot_radius=3, mode="points")
versions = {
    "upright": (figure, Manipulations()),
    "inverted": (figure, Manipulations(invert=True)),
    "40 noise dots": (figure, Manipulations(noise_dots=40)),
    "spatially scrambled": (dots, Manipulations(spatial_scramble=True)),
}
stimuli = {name: build_stimulus(cycle, style=style, manipulations=m, seed=7)
           for name, (style, m) in versions.items()}
for name, stimulus in stimuli.items():
    r = stimulus.record
    print(f"{name:>19}: {r['frames']} frames, {r['duration_s']:.2f} s, "
          f"{r['dots']} dots, {r['scale_px_per_unit']:.2f} px per cm")

# %%
# The contact sheet
# -----------------
# Six key frames of each version, from the start of the cycle to its end (which is
# again the starting pose, so the loop has no jump).
out = Path(tempfile.mkdtemp(prefix="affectlab_stimulus_"))
sheet = contact_sheet([s.frames for s in stimuli.values()],
                      out / "contact_sheet.png",
                      titles=[f"SYNTHETIC sad\n{name}" for name in stimuli])
print(f"wrote {sheet}")

# %%
# *Key frames of one synthetic gait cycle (the procedural walker, not motion capture):
# upright, upside down, masked by 40 noise dots, and with every dot's mean position
# scrambled.*

# %%
# The sheet went to a temporary folder, removed once shown.
shutil.rmtree(out)
