"""Recognition and translation of styles (Etemad 2014, chapter 8): the data set's YAML
(:mod:`.config`) and its cycles (:func:`load_cycle_set`)."""
from __future__ import annotations


def load_cycle_set(config):
    """The gait cycles of every class of a :class:`~studies.recognition.config.RecognitionConfig`
    (the neutral class named ``neutral``), each with its take and source file.

    Parameters
    ----------
    config : studies.recognition.config.RecognitionConfig
        The recognition data set: its sources (one per class) and ``cycles_per_class``.
    """
    from motion_core.recognition import cycle_set_from_walks

    from ..building import class_walks

    walks = {source.name: class_walks(source) for source in config.sources}
    return cycle_set_from_walks(walks, neutral="neutral", cycles_per_class=config.cycles_per_class)
