# The relative-significance study of the perceptual-validity paradigm (Etemad 2014,
# 9.4.1): a background question sets each participant's group (experienced or naive in
# animation of human motion), then the 18 elements of Table 9.1, each with its
# description and an example, are rated 1-10 for their importance. Built with
#   affectlab questionnaire build perceptual_validity.yaml -o pv_study
# The elements' components are recorded as item_group; the analysis averages by them.
study: perceptualvalidity
seed: 9
display: {window_width: 1024, window_height: 768, width: 480, height: 360}
consent_form: example
consent_values:
  study: "Perceptual validity in the animation of human motion"
  researcher_name: "A. Researcher"
  researcher_role: "principal investigator"
  researcher_email: "researcher@example.org"
  ethics_board: "the Research Ethics Board"
  ethics_protocol: "000-0000"
  ethics_contact: "ethics@example.org"
  withdrawal_deadline: "the end of the study"
  compensation: "There is no compensation."
blocks:
  - name: background
    type: questionnaire
    instructions: "First, two questions about your experience."
    items:
      - id: animation
        type: choice
        question: "Do you have experience in the animation of human motion?"
        choices: ["yes", "no"]
        sets_group: {"yes": experienced, "no": naive}
      - id: animation_level
        type: choice
        question: "What is your level of expertise in animation?"
        choices: [professional, experienced, working knowledge, beginner]
        ask_if: {item: animation, answer: ["yes"]}
      - id: mocap
        type: yes_no
        question: "Do you have experience in motion capture?"
  - name: significance
    type: questionnaire
    instructions: >-
      An animated character shows actions (what it does: walking, waving, raising the
      eyebrows) and expressions (how it feels or who it is: happy, tired, confident).
      Bodily actions and bodily expressions are shown by the body; facial actions and
      facial expressions by the face. The context is the scene and story the character is
      in. You will read 18 statements about what makes an animated character believable,
      each with an explanation and an example. Rate how important each one is, from 1
      (not important) to 10 (very important). Keys 1-9 and 0 (for 10), or the mouse.
    items:
      - {id: e01, group: association, type: rating, question: "Proper display of bodily actions",
         description: "The body's movements must show the action the animator intends, without distortion in space or time and without extra movements such as foot skate or tremor.",
         example: {text: "A walk shown too fast or upside down no longer reads as the same walk."},
         scale: &importance {min: 1, max: 10, low: "not important", high: "very important"}}
      - {id: e02, group: association, type: rating, question: "Proper display of facial actions",
         description: "The face's movements (nodding, blinking, raising the eyebrows) must show what the animator intends, in their natural timing.",
         example: {text: "A nod that is cut short looks like a twitch."}, scale: *importance}
      - {id: e03, group: association, type: rating, question: "Proper display of bodily expressions",
         description: "The visual cues of an emotion or a style in the body must be shown correctly and kept intact.",
         example: {text: "Swinging hips read as feminine only if the hip movement is shown as it was recorded."},
         scale: *importance}
      - {id: e04, group: association, type: rating, question: "Proper display of facial expressions",
         description: "The visual cues of an emotion in the face must be shown correctly and kept intact.",
         example: {text: "An inverted face makes fear, anger and disgust hard to recognise."}, scale: *importance}
      - {id: e05, group: contextual dependency, type: rating, question: "Bodily actions fit the context",
         description: "What the body does must be expected in the scene the character is in.",
         example: {text: "Dancing in the middle of a basketball game is odd, unless the team is celebrating a goal."},
         scale: *importance}
      - {id: e06, group: contextual dependency, type: rating, question: "Facial actions fit the context",
         description: "What the face does must be expected in the scene the character is in.",
         example: {text: "Winking at a customer during a serious conversation is out of place."}, scale: *importance}
      - {id: e07, group: contextual dependency, type: rating, question: "Bodily expressions fit the context",
         description: "The emotion or style the body shows needs a reason in the scene.",
         example: {text: "A bouncy, cheerful walk at a funeral causes disbelief."}, scale: *importance}
      - {id: e08, group: contextual dependency, type: rating, question: "Facial expressions fit the context",
         description: "The emotion the face shows needs a reason in the scene.",
         example: {text: "Laughing at a funeral is disturbing unless the story explains it."}, scale: *importance}
      - {id: e09, group: internal consistency, type: rating, question: "Bodily actions agree with each other",
         description: "The actions of different parts of the body must make sense together.",
         example: {text: "Nobody plays the guitar and kicks a football at the same moment."}, scale: *importance}
      - {id: e10, group: internal consistency, type: rating, question: "Facial actions agree with each other",
         description: "The actions of different parts of the face must make sense together.",
         example: {text: "Talking while the jaw stays shut looks wrong."}, scale: *importance}
      - {id: e11, group: internal consistency, type: rating, question: "Bodily expressions agree with each other",
         description: "The emotion shown by one part of the body must agree with the emotion shown by the others.",
         example: {text: "A slumped, sad torso with light, springy legs sends mixed signals."}, scale: *importance}
      - {id: e12, group: internal consistency, type: rating, question: "Facial expressions agree with each other",
         description: "The emotion shown by one part of the face must agree with the emotion shown by the others.",
         example: {text: "Angry, squeezed eyebrows do not go with happily raised cheeks."}, scale: *importance}
      - {id: e13, group: internal consistency, type: rating, question: "Bodily actions agree with facial actions",
         description: "What the body does and what the face does must make sense together.",
         example: {text: "Shouting with the face while the body gestures calmly looks odd."}, scale: *importance}
      - {id: e14, group: internal consistency, type: rating, question: "Bodily expressions agree with facial expressions",
         description: "The emotion of the body and the emotion of the face must agree.",
         example: {text: "A happy face on a body that droops with sadness is hard to believe."}, scale: *importance}
      - {id: e15, group: external consistency, type: rating, question: "Facial actions agree with facial expressions",
         description: "What the face does must suit the emotion it shows.",
         example: {text: "Fast, lively eyebrow movements do not suit a depressed face."}, scale: *importance}
      - {id: e16, group: external consistency, type: rating, question: "Bodily actions agree with bodily expressions",
         description: "What the body does must suit the emotion or style it shows.",
         example: {text: "Jumping up and down does not suit a character who is sad; fast actions suit excitement."},
         scale: *importance}
      - {id: e17, group: external consistency, type: rating, question: "Facial actions agree with bodily expressions",
         description: "What the face does must suit the emotion the body shows.",
         example: {text: "A broad grin does not suit a body slumped in exhaustion."}, scale: *importance}
      - {id: e18, group: external consistency, type: rating, question: "Bodily actions agree with facial expressions",
         description: "What the body does must suit the emotion the face shows.",
         example: {text: "Energetic dancing does not suit a face full of sorrow."}, scale: *importance}
  - name: overall
    type: questionnaire
    items:
      - id: usefulness
        type: rating
        question: "How useful is the paradigm as a whole to animators of human motion?"
        scale: {min: 1, max: 10, low: "not useful", high: "very useful"}
        ask_if: {item: animation, answer: ["yes"]}
      - {id: agree_guidelines, type: agreement,
         question: "The 18 elements are a helpful set of guidelines for animating characters."}
      - {id: comments, type: free_text, question: "Any comments on the paradigm? (optional)", max_length: 500}
