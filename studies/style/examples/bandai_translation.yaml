# Recognition of translated styles (Etemad 2014, 6.4.2, Tables 6.4-6.5) on the shared Bandai
# walks of dataset-2 (not in this repository: they lie at ../shared/data beside the
# checkout). Features are extracted from two cycles per style against a pool of three
# normal cycles and translated onto two other normal cycles. Adding a style is one entry
# under styles; at most 8 styles (9 choices with neutral).
study: styletranslation
design: translation
seed: 5
cycles_per_class: 12
neutral: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_normal_*.bvh"}
styles:
  active: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_active_*.bvh"}
  elderly: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_elderly_*.bvh"}
  exhausted: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_exhausted_*.bvh"}
  feminine: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_feminine_*.bvh"}
  masculine: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_masculine_*.bvh"}
  youthful: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_youthful_*.bvh"}
per_style: 2
targets: 2
neutral_pool: 3
align: utw
display: {width: 640, height: 480, mode: both, stimulus_height_deg: 10,
          monitor: {width_cm: 52.0, distance_cm: 60.0}}
consent_form: example
consent_values:
  study: "Recognition of walking styles"
  researcher_name: "A. Researcher"
  researcher_role: "principal investigator"
  researcher_email: "researcher@example.org"
  ethics_board: "the Research Ethics Board"
  ethics_protocol: "000-0000"
  ethics_contact: "ethics@example.org"
  withdrawal_deadline: "the end of the study"
  compensation: "There is no compensation."
