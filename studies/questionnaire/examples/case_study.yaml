# The contextual-dependency case study (Etemad 2014, 9.4.2), body domain, on the shared
# Bandai data (not in this repository: it lies at ../shared/data beside the checkout).
# A context is described, then three cases are rated 1-10 for how valid they are in it:
#   case1  the agent's walk (a feminine walk, no unexpected action or theme);
#   case2  the same walk with the arms of a punching clip (an unexpected primary action),
#          joined by the additivity study's limb substitution, time-aligned by UTW;
#   case3  an exhausted walk (an unexpected secondary theme).
# Built with
#   affectlab questionnaire build case_study.yaml -o case_study
# The face domain runs on the lab's own videos: uncomment the 'face' block and point its
# items at the files (any MP4, GIF or image).
study: casestudy
seed: 23
display: {width: 480, height: 360, window_width: 1024, window_height: 768, mode: both}
consent_form: example
consent_values:
  study: "Perceptual validity in the animation of human motion: a case study"
  researcher_name: "A. Researcher"
  researcher_role: "principal investigator"
  researcher_email: "researcher@example.org"
  ethics_board: "the Research Ethics Board"
  ethics_protocol: "000-0000"
  ethics_contact: "ethics@example.org"
  withdrawal_deadline: "the end of the study"
  compensation: "There is no compensation."
blocks:
  - name: body
    type: motion_cases
    instructions: >-
      A travel agent has just described flight schedules for a holiday at a tropical
      resort to a customer, who is happy with the offer and buys the ticket. The agent
      prints the ticket and walks across the office to pick it up from the printer. You
      will see three animations of the agent's walk to the printer. Rate how valid each
      animation is for this scene, from 1 (not valid at all) to 10 (completely valid):
      keys 1-9 and 0 (for 10), or the mouse.
    question: "How valid is this animation of the agent walking to the printer?"
    scale: {min: 1, max: 10, low: "not valid at all", high: "completely valid"}
    order: shuffle
    cycles: 6
    cases:
      - id: case1
        walk: {clips: [../../../../shared/data/bandai/dataset-2/dataset-2_walk_feminine_001.bvh]}
      - id: case2
        walk: {clips: [../../../../shared/data/bandai/dataset-2/dataset-2_walk_feminine_001.bvh]}
        substitute:
          regions: A
          source: {clips: [../../../../shared/data/bandai/actions/dataset-1_punch_normal_001.bvh]}
      - id: case3
        walk: {clips: [../../../../shared/data/bandai/dataset-2/dataset-2_walk_exhausted_001.bvh]}
# - name: face
#   type: questionnaire
#   order: shuffle
#   instructions: >-
#     The same travel agent describes the flight schedules to the happy customer. Rate how
#     valid each animation of her face is for this scene, from 1 to 10.
#   items:
#     - {id: face1, type: rating, question: "How valid is this animation?", media: face/case1.mp4,
#        scale: {min: 1, max: 10, low: "not valid at all", high: "completely valid"}}
#     - {id: face2, type: rating, question: "How valid is this animation?", media: face/case2.mp4,
#        scale: {min: 1, max: 10, low: "not valid at all", high: "completely valid"}}
#     - {id: face3, type: rating, question: "How valid is this animation?", media: face/case3.mp4,
#        scale: {min: 1, max: 10, low: "not valid at all", high: "completely valid"}}
  - name: feedback
    type: questionnaire
    items:
      - {id: comments, type: free_text, max_length: 500,
         question: "Why did you rate the animations as you did? (optional)"}
