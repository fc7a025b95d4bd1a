"""The recognition analyses (Etemad 2014, chapter 8): the evaluation of recognition models
(:mod:`~analysis.recognition.evaluation`, its report
:mod:`~analysis.recognition.evaluation_report`), the perception study of translated
walks (:mod:`~analysis.recognition.perception`, its report
:mod:`~analysis.recognition.perception_report`), and their figures
(:mod:`~analysis.recognition.figures`)."""
