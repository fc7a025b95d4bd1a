# Ratings of synthesised and inverted styles (Etemad 2014, 7.6.4-7.6.5) on the average
# normal walk of the shared Bandai dataset-2 (at ../shared/data beside the checkout), with
# the default Table 7.4 feature sets (a starting point, not the thesis's values). An
# expert's own set replaces a default with e.g. feature_sets: {happy: experts/happy.json}.
study: stylesynthesis
design: synthesis
seed: 5
cycles_per_class: 16
neutral: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_normal_*.bvh"}
themes: [happy, sad, energetic, tired, feminine, masculine]
k: [1, 4, 7, 10]
w: [0.4, 0.7, 1.0, 1.3]
inversion_w: -0.7
scale: {min: 1, max: 7, low: "not at all", high: "very"}
inversion_scale: {min: -7, max: 7, low: "the opposite", high: "the theme"}
display: {width: 640, height: 480, mode: both, stimulus_height_deg: 10,
          monitor: {width_cm: 52.0, distance_cm: 60.0}}
consent_form: example
consent_values:
  study: "Perception of synthesised walking styles"
  researcher_name: "A. Researcher"
  researcher_role: "principal investigator"
  researcher_email: "researcher@example.org"
  ethics_board: "the Research Ethics Board"
  ethics_protocol: "000-0000"
  ethics_contact: "ethics@example.org"
  withdrawal_deadline: "the end of the study"
  compensation: "There is no compensation."
