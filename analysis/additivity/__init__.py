"""The additivity study's analysis (Etemad 2014, chapter 5): its data and model
(:mod:`.model`), significance tests (:mod:`.stats`), figures (:mod:`.figures`) and the
result object with its report (:mod:`.report`)."""
