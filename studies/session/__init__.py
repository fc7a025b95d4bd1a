"""PsychoPy lab sessions: one runner for every study type.

* :mod:`.runner`: the session from consent to debriefing (:func:`run_session`);
* :mod:`.items`: the questionnaire items a session asks (their models, read by the
  study configurations, the runner and the simulated answers alike);
* :mod:`.screens`: consent, participant fields and message screens;
* :mod:`.trial`: one trial and the answer it records;
* :mod:`.design`: the trial design around and within a trial (fixation, interval,
  minimum viewing time, deadline, maximum presentation, repeats);
* :mod:`.layout`: the layout rule every screen follows (nothing overlaps);
* :mod:`.timing`: frame-rate checks and dropped frames;
* :mod:`.preflight`: checks made before a window opens.

PsychoPy itself is imported lazily, inside the functions that open windows.
"""
from motion_core._lazy import lazy_exports

# Lazy: the study configurations import :mod:`.items`, and the runner imports them.
_EXPORTS = {"SessionAborted": ".screens", "SessionOutcome": ".runner", "run_session": ".runner"}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
