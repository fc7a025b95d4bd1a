# The additivity study on the shared Bandai walks (not in this repository: they lie at
# ../shared/data beside the checkout). Normal is the neutral class; happy and sad come
# from dataset-1. Adding a class is one entry, e.g.
#   angry: {clips: [<path>/dataset-1_walk_angry_001.bvh, <path>/dataset-1_walk_angry_002.bvh]}
study: additivity
seed: 3
cycles_per_class: 16
neutral: neutral
classes:
  neutral: {clips: [../../../../shared/data/bandai/dataset-1/dataset-1_walk_normal_001.bvh]}
  happy: {folder: ../../../../shared/data/bandai/dataset-1, pattern: "dataset-1_walk_happy_*.bvh"}
  sad: {folder: ../../../../shared/data/bandai/dataset-1, pattern: "dataset-1_walk_sad_*.bvh"}
combinations: table_5_1
display: {width: 640, height: 480, mode: both, stimulus_height_deg: 10,
          monitor: {width_cm: 52.0, distance_cm: 60.0}}
consent_form: example
consent_values:
  study: "Perception of affect from limb motion"
  researcher_name: "A. Researcher"
  researcher_role: "principal investigator"
  researcher_email: "researcher@example.org"
  ethics_board: "the Research Ethics Board"
  ethics_protocol: "000-0000"
  ethics_contact: "ethics@example.org"
  withdrawal_deadline: "the end of the study"
  compensation: "There is no compensation."
