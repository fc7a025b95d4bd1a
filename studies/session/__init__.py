"""PsychoPy lab sessions: one runner for every study type.

* :mod:`.runner`: the session from consent to debriefing (:func:`run_session`);
* :mod:`.screens`: consent, participant fields and message screens;
* :mod:`.trial`: one trial and the answer it records;
* :mod:`.layout`: the layout rule every screen follows (nothing overlaps);
* :mod:`.timing`: frame-rate checks and dropped frames;
* :mod:`.preflight`: checks made before a window opens.

PsychoPy itself is imported lazily, inside the functions that open windows.
"""
from .runner import SessionOutcome, run_session
from .screens import SessionAborted

__all__ = ["SessionAborted", "SessionOutcome", "run_session"]
