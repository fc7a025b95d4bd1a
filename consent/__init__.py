"""Consent: informed-consent forms, participant identity and withdrawal.

Will hold versioned consent-form templates (the sections of Etemad 2014, Appendix B.1),
consent records, the encrypted identity store kept apart from the data, pseudonymous
participant ids and withdrawal, which deletes a participant's data and leaves a tombstone.
"""
