"""
Analyse a simulated additivity study
====================================

The additivity study (Etemad 2014, chapter 5) asks how strongly observers perceive an
affect when only some body regions (head H, torso T, arms A, legs L) move affectively
and the rest neutrally, and whether the single regions' ratings add up to the
multi-region ones (Eq. 5.2). This example builds a small study on the **synthetic**
walker, lets **simulated** participants (an observer model, no person) rate it, and
fits the additivity model. Nothing here is a finding about people.
"""
# %%
# Build the study
# ---------------
# The same configuration a study YAML holds
# (``studies/additivity/examples/synthetic.yaml`` is the full one), made smaller for
# this page: one affective class (happy) with the fourteen region combinations of
# Table 5.1, one actor and small videos.
import shutil
import tempfile
from pathlib import Path

from analysis.additivity import figures
from analysis.additivity.report import compute_additivity
from analysis.datafolder import DataFolder
from studies.additivity.build import build_study
from studies.additivity.config import validate_additivity
from studies.additivity.simulate import ObserverModel, simulate_sessions

work = Path(tempfile.mkdtemp(prefix="affectlab_additivity_"))
walker = {"actors": 1, "trials": 1, "cycles": 3}
study = validate_additivity({
    "study": "additivity", "seed": 3, "neutral": "neutral", "cycles_per_class": 3,
    "classes": {style: {"walker": {"style": style, **walker}}
                for style in ("neutral", "happy")},
    "combinations": "table_5_1",
    "display": {"width": 160, "height": 160, "mode": "both", "dot_radius": 2.5,
                "line_width": 1.5, "monitor": {"width_cm": 52.0, "distance_cm": 60.0}},
})
built = build_study(study, work / "study", progress=False)
print(f"{built['stimuli']} stimuli; synthetic motion: {built['synthetic']}")
stimulus_sheet = work / "study" / "contact_sheet.png"

# %%
# *The build's contact sheet: the average neutral and happy cycles of the synthetic
# walker (not motion capture), from which every stimulus is cut.*
#
# Simulated participants
# ----------------------
# :func:`~studies.additivity.simulate.simulate_sessions` writes session files exactly
# as the lab session does, marked SYNTHETIC. Each simulated observer perceives a
# stimulus as the sum of its regions' weights less an offset ``C`` (0.02 for happy),
# plus rating noise; a few fail the validation trials and are excluded, as in the
# thesis.
observers = ObserverModel(noise=0.5, p_fail_validation=0.05)
ids = simulate_sessions(work / "study" / "study.yaml", 12, work / "data",
                        model=observers, seed=1)
print(f"{len(ids)} simulated participants, {ids[0]} to {ids[-1]}")

# %%
# The analysis
# ------------
# :class:`~analysis.datafolder.DataFolder` reads the data folder, each file once (and
# knows that every participant is simulated);
# :func:`~analysis.additivity.report.compute_additivity` runs the study's analysis on
# it: the validation answers decide who is included, Eq. 5.1 normalises each
# participant's ratings between their neutral and full ratings, and the additivity
# model compares the calculated ratings (sum of the single-region means) with the
# perceived ones, without and with the cap at 1.
folder = DataFolder(work / "data")
print(f"simulated: {folder.simulated == set(ids)}")
result = compute_additivity(folder)
for pid, reason in result.sample.excluded.items():
    print(f"excluded {pid}: {reason}")
fit, capped = result.fit, result.fit_capped

# %%
# The fit per class: the correlation ``rho`` of calculated and perceived ratings, the
# regression line, and the offset ``C`` (calculated minus perceived) with its 95%
# confidence interval. The observer model's own offset for happy is 0.02, which ``C``
# should recover.
shown = ["class", "n_conditions", "rho", "slope", "intercept", "C", "C_ci_low",
         "C_ci_high", "n_participants"]
fit.classes[shown].style.hide(axis="index").format(precision=3)

# %%
# The thesis's Fig. 5.8, as the report draws it (its footer says the data are
# simulated):
regression = work / figures.figure_5_8(fit, capped, work, synthetic=True)

# %%
# ``affectlab additivity analyze DATA -o REPORT`` (or
# :func:`analysis.additivity.report.analyze`) writes the same analysis as a report:
# the significance tests and mixed models of ``result``, every figure and an HTML page.

# %%
# The study, the simulated data and the figure went to a temporary folder,
# removed once shown.
shutil.rmtree(work)

# sphinx_gallery_thumbnail_number = 2
