"""The questionnaire analysis (Etemad 2014, chapter 9): answers as tidy tables and ANOVAs
(:mod:`.answers`), figures (:mod:`.figures`) and the result object with its report
(:mod:`.report`)."""
