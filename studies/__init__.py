"""Studies: study definitions, the PsychoPy session runner and the command line.

PsychoPy is imported here only, and only lazily inside the functions that open a window,
so that ``import studies`` and the command line stay fast and work without a display.
"""
