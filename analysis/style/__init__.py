"""The style studies' analysis (Etemad 2014, chapters 6 and 7): tidy tables and ANOVAs
(:mod:`~analysis.style.tables`), figures (:mod:`~analysis.style.figures`) and the result
object with its report (:mod:`~analysis.style.report`)."""
