"""The style studies' analysis (Etemad 2014, chapters 6 and 7): tidy tables and ANOVAs
(:mod:`.tables`), figures (:mod:`.figures`) and the result object with its report
(:mod:`.report`)."""
