"""The recognition analyses (Etemad 2014, chapter 8): the evaluation of recognition
models (:mod:`.evaluation`, its report :mod:`.evaluation_report`), the perception study of
translated walks (:mod:`.perception`, its report :mod:`.perception_report`), and their
figures (:mod:`.figures`)."""
