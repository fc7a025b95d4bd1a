# The additivity study on the built-in SYNTHETIC walker: neutral, happy and sad.
study: additivity
seed: 3
cycles_per_class: 16
neutral: neutral
classes:
  neutral: {walker: {style: neutral, actors: 3, trials: 2, cycles: 4}}
  happy: {walker: {style: happy, actors: 3, trials: 2, cycles: 4}}
  sad: {walker: {style: sad, actors: 3, trials: 2, cycles: 4}}
combinations: table_5_1
scale: {min: 1, max: 7, low: "not at all", high: "very"}
display: {width: 640, height: 480, mode: both, stimulus_height_deg: 10,
          monitor: {width_cm: 52.0, distance_cm: 60.0}}
consent_form: example
consent_values:
  study: "Perception of affect from limb motion (SYNTHETIC demonstration)"
  researcher_name: "A. Researcher"
  researcher_role: "principal investigator"
  researcher_email: "researcher@example.org"
  ethics_board: "the Research Ethics Board"
  ethics_protocol: "000-0000"
  ethics_contact: "ethics@example.org"
  withdrawal_deadline: "the end of the study"
  compensation: "There is no compensation."
# Questions after the last rating (any study can end with questionnaire blocks; the
# answers go into the same session files: 'affectlab questionnaire analyze DATA').
post_session:
  - name: debrief
    type: questionnaire
    instructions: "Three short questions to finish."
    items:
      - {id: looked_at, type: choice, question: "What did you mostly look at to judge the emotion?",
         choices: [head, torso, arms, legs, the whole body]}
      - {id: easy, type: agreement, question: "Rating the walks was easy."}
      - {id: comments, type: free_text, question: "Any comments? (optional)", max_length: 300}
