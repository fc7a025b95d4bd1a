"""Consent: informed-consent forms, participant identity kept apart from the data, and
withdrawal.

* :func:`load_form` reads a versioned consent form (Markdown with the sections of Etemad
  2014, Appendix B.1; its SHA-256 is its version) as a :class:`ConsentForm`;
* :class:`IdentityStore` keeps names and contacts encrypted (Fernet), checked on every
  save, with the previous generation kept;
* :class:`StudyRegistry` hands out pseudonymous ids under one lock per study, records
  consents and refusals, withdraws participants as a transaction and keeps the data
  folder a valid BIDS dataset (:mod:`consent.bids`);
* :mod:`consent.outputs` registers every output made from the data (reports, exports)
  with the ids it includes, and :mod:`consent.purge` takes a withdrawn participant out
  of them (``participant withdraw --purge-outputs``).
"""
from motion_core._lazy import lazy_exports

_EXPORTS = {
    "ConsentForm": ".forms", "ConsentFormError": ".forms", "load_form": ".forms", "load_values": ".forms",
    "IdentityStore": ".identity", "IdentityStoreError": ".identity", "StudyRegistry": ".registry",
    "WithdrawnError": ".registry", "BusyError": ".registry", "check_participant_id": ".registry",
    "withdrawn_ids": ".registry",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
