"""The additivity study's analysis (Etemad 2014, chapter 5): its data and model
(:mod:`~analysis.additivity.model`), significance tests
(:mod:`~analysis.additivity.stats`), figures (:mod:`~analysis.additivity.figures`) and
the result object with its report (:mod:`~analysis.additivity.report`)."""
