"""Questionnaires (Etemad 2014, appendix B) and the perceptual-validity studies (chapter 9).

* :mod:`.items`: the item types a ``questionnaire`` block of a session study holds, and
  what the runner and the simulation share about their answers (no PsychoPy);
* :mod:`.config`: the questionnaire study YAML for ``affectlab questionnaire build``;
* :mod:`.build`: the runnable study folder (media copied, case-study stimuli rendered);
* :mod:`.simulate`: simulated respondents.

The screens are in :mod:`studies.session.questionnaire`, the analysis in
:mod:`analysis.questionnaire.answers`.
"""
