"""
Train and apply a recognition model
===================================

The recognition system of Etemad (2014, chapter 8) aligns gait cycles onto one
reference with CoTW, projects them onto principal components, and lets one ensemble
of RBF networks per class predict the later PCs from the first: the class whose
ensemble predicts best wins (Eqs. 8.5-8.8). Translation ensembles restyle a neutral
cycle as a theme (Eqs. 8.9-8.10). Here it is trained on **synthetic** walks of the
walker's three built-in actors and applied to the walks of a fourth body, which it
has not seen.
"""
# %%
# Training walks
# --------------
# Three classes, three actors, one walk of four cycles each; up to twelve gait cycles
# per class, taken in turn from the walks.
import shutil
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from analysis.recognition.evaluation import confusion
from motion_core import generate_walk
from motion_core.cycles import walk_cycles
from motion_core.recognition import (cycle_set_from_walks, load_model, save_model,
                                     train_model)

classes = ("neutral", "happy", "sad")
training = {c: [generate_walk(c, actor_index=a, cycles=4, fps=30) for a in (1, 2, 3)]
            for c in classes}
cycle_set = cycle_set_from_walks(training, neutral="neutral", cycles_per_class=12)
for cls, count in cycle_set.counts().items():
    print(f"{cls}: {count['cycles']} cycles from {count['takes']} walks")

# %%
# Train, save, load
# -----------------
# :func:`~motion_core.recognition.train_model` fits the feature space (six PCs here),
# the classifier and one translator per theme;
# :func:`~motion_core.recognition.save_model` writes it as JSON and ``.npz`` arrays,
# which :func:`~motion_core.recognition.load_model` checks part by part when reading
# it back.
model = train_model(cycle_set, n_pcs=6, name="gallery example (SYNTHETIC walks)")
folder = Path(tempfile.mkdtemp(prefix="affectlab_model_")) / "model"
saved = save_model(model, folder)
model = load_model(folder)
print(f"classes {model.classes}, themes {model.themes}")
print(f"saved as {saved}")

# %%
# Recognise unseen walks
# ----------------------
# Two walks per class of actor 4 (a body drawn at random, seeded): every accepted
# gait cycle is scored, and the walk gets its cycles' majority class.
rows = []
for cls in classes:
    for trial in (1, 2):
        walk = generate_walk(cls, actor_index=4, trial=trial, cycles=4, fps=30)
        found = model.recognise(walk)
        print(f"{walk.name}: {found.theme}")
        rows += [{"true": cls, "predicted": c.theme} for c in found.cycles]
table = confusion(pd.DataFrame(rows), classes)

# %%
# The confusion table: the share of each class's cycles given each class (rows sum
# to 1).
shares = table.drop(columns="n").to_numpy(float)
fig, ax = plt.subplots(figsize=(5.2, 3.8), constrained_layout=True)
image = ax.imshow(shares, vmin=0, vmax=1, cmap="Blues")
for (i, j), share in np.ndenumerate(shares):
    ax.text(j, i, f"{share:.2f}", ha="center", va="center",
            color="white" if share > 0.6 else "black")
ax.set_xticks(range(len(classes)), classes)
ax.set_yticks(range(len(classes)),
              [f"{c} (n={n})" for c, n in zip(classes, table["n"])])
ax.set(xlabel="class recognised", ylabel="class walked (cycles of actor 4)")
fig.suptitle("Recognition of unseen SYNTHETIC walks\n"
             "(procedural walker, not motion capture)", fontsize=10)
fig.colorbar(image, ax=ax, label="share of cycles")
plt.show()

# %%
# Translate a neutral cycle
# -------------------------
# :meth:`~motion_core.recognition.RecognitionModel.translate_cycle` restyles one gait
# cycle of actor 4's neutral walk as happy: its rotations are replaced by the
# translation ensemble's output
# (:meth:`~motion_core.recognition.RecognitionModel.translate_walk` does the same for
# every cycle of a walk). The right shoulder (its X rotation) swings about as far as
# in the actor's own happy walk, which the model has not seen.
def middle_cycle(style):
    walk = generate_walk(style, actor_index=4, cycles=4, fps=30)
    return walk_cycles(walk, order="middle")[0]


neutral, happy = middle_cycle("neutral"), middle_cycle("happy")
as_happy = model.translate_cycle(neutral, "happy")
channel = "RightArm.Xrotation"
fig, ax = plt.subplots(figsize=(7, 3.2), constrained_layout=True)
for clip, colour, style, label in (
        (neutral, "0.45", "-", "neutral cycle (input)"),
        (as_happy, "tab:red", "-", "translated to happy"),
        (happy, "tab:blue", "--", "the actor's own happy cycle")):
    values = clip.column(channel)
    phase = 100 * np.arange(len(values)) / len(values)
    ax.plot(phase, values, color=colour, ls=style, lw=1.4, label=label)
ax.set(xlabel="gait cycle (%)", ylabel=f"{channel} (degrees)", xlim=(0, 100))
ax.set_title("Neutral to happy translation of a SYNTHETIC gait cycle "
             "(actor 4, unseen in training)", fontsize=10)
ax.legend(fontsize=8, loc="upper left")
plt.show()

# %%
# The model went to a temporary folder, removed once read back.
shutil.rmtree(folder.parent)
