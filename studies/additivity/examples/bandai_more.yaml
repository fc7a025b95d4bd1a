# The Bandai study with more classes from dataset-2: tired (exhausted) and energetic
# (active), against dataset-2's normal walks. Each class is one entry.
study: additivity2
seed: 4
cycles_per_class: 16
neutral: neutral
classes:
  neutral: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_normal_00[1-4].bvh"}
  tired: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_exhausted_00[1-4].bvh"}
  energetic: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_active_00[1-4].bvh"}
combinations: table_5_1
display: {width: 640, height: 480, mode: both, stimulus_height_deg: 10,
          monitor: {width_cm: 52.0, distance_cm: 60.0}}
consent_form: example
consent_values:
  study: "Perception of style from limb motion"
  researcher_name: "A. Researcher"
  researcher_role: "principal investigator"
  researcher_email: "researcher@example.org"
  ethics_board: "the Research Ethics Board"
  ethics_protocol: "000-0000"
  ethics_contact: "ethics@example.org"
  withdrawal_deadline: "the end of the study"
  compensation: "There is no compensation."
