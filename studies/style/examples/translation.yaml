# Recognition of translated styles (Etemad 2014, 6.4.2, Tables 6.4-6.5) on the SYNTHETIC walker.
study: styletranslation
design: translation
seed: 5
neutral: {walker: {style: neutral, actors: 3, trials: 2, cycles: 4}}
styles:
  happy: {walker: {style: happy, actors: 2, trials: 1, cycles: 4}}
  sad: {walker: {style: sad, actors: 2, trials: 1, cycles: 4}}
  energetic: {walker: {style: energetic, actors: 2, trials: 1, cycles: 4}}
per_style: 2
targets: 2
neutral_pool: 3
align: utw
display: {width: 480, height: 360, mode: both}
consent_form: example
consent_values:
  study: "Recognition of translated walking styles (SYNTHETIC demonstration)"
  researcher_name: "A. Researcher"
  researcher_role: "principal investigator"
  researcher_email: "researcher@example.org"
  ethics_board: "the Research Ethics Board"
  ethics_protocol: "000-0000"
  ethics_contact: "ethics@example.org"
  withdrawal_deadline: "the end of the study"
  compensation: "There is no compensation."
