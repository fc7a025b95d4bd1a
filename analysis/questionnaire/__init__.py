"""The questionnaire analysis (Etemad 2014, chapter 9): answers as tidy tables and ANOVAs
(:mod:`~analysis.questionnaire.answers`), figures
(:mod:`~analysis.questionnaire.figures`) and the result object with its report
(:mod:`~analysis.questionnaire.report`)."""
