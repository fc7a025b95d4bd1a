# The perception study of translated walks (Etemad 2014, 8.6, Table 8.2) on the SYNTHETIC
# walker (no files needed): translation ensembles trained on neutral and four styles, two
# neutral walks held out and translated towards each style; choices are the style, its
# opposite and neutral (happy-sad, energetic-tired). Builds in well under a minute.
study: translationrecognition
seed: 3
neutral: {walker: {style: neutral, actors: 3, trials: 2, cycles: 4, fps: 30}}
styles:
  happy: {walker: {style: happy, actors: 3, trials: 2, cycles: 4, fps: 30}}
  sad: {walker: {style: sad, actors: 3, trials: 2, cycles: 4, fps: 30}}
  energetic: {walker: {style: energetic, actors: 3, trials: 2, cycles: 4, fps: 30}}
  tired: {walker: {style: tired, actors: 3, trials: 2, cycles: 4, fps: 30}}
cycles_per_class: 12
translator: {max_neurons: 5}     # the default here; the thesis: 5 to 10 neurons generalise
targets: 2
originals: 1
display: {width: 400, height: 300, mode: both}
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
