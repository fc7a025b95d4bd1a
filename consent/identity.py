"""The identity store: names, e-mails and phone numbers, encrypted at rest, kept apart
from the data.

One Fernet-encrypted JSON file (``cryptography``'s authenticated AES) maps pseudonymous
participant ids to their identifying fields. The key lives in its own file, by default
``~/.config/affectlab/identity.key`` (or ``AFFECTLAB_KEY_FILE``): keep it off shared
drives and back it up apart from the store; without it the store cannot be read.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

from motion_core.errors import AffectlabError

from .storage import replace_file

IDENTIFYING_FIELDS = ("name", "phone", "email", "programme", "year", "nationality")


class IdentityStoreError(AffectlabError, RuntimeError):
    """The identity store or its key cannot be used; the message says which file."""


def default_key_file() -> Path:
    env = os.environ.get("AFFECTLAB_KEY_FILE")
    if env:
        return Path(env)
    return Path(os.environ.get("XDG_CONFIG_HOME", Path.home() / ".config")) / "affectlab" / "identity.key"


class IdentityStore:
    """Encrypted id -> identifying fields.

    Parameters
    ----------
    path : path-like
        The encrypted store (outside the data folder).
    key_file : path-like, optional
        The Fernet key; created (mode 0600) when neither it nor the store exists.
    """

    def __init__(self, path, key_file=None):
        self.path = Path(path)
        self.key_file = Path(key_file) if key_file else default_key_file()

    def _fernet(self, create: bool):
        from cryptography.fernet import Fernet

        if not self.key_file.exists():
            if self.path.exists():
                raise IdentityStoreError(
                    f"identity store {self.path} is encrypted with a key that is not at {self.key_file}; "
                    f"restore that key file (or set AFFECTLAB_KEY_FILE)")
            if not create:
                return None
            replace_file(self.key_file, Fernet.generate_key(), mode=0o600)
        return Fernet(self.key_file.read_bytes().strip())

    def load(self) -> dict:
        """All entries (decrypted)."""
        from cryptography.fernet import InvalidToken

        if not self.path.exists():
            return {}
        fernet = self._fernet(create=False)
        try:
            return json.loads(fernet.decrypt(self.path.read_bytes()).decode("utf-8"))
        except InvalidToken:
            raise IdentityStoreError(f"identity store {self.path} cannot be decrypted with the key "
                                     f"{self.key_file}: wrong key or damaged file") from None

    def _save(self, entries: dict) -> None:
        token = self._fernet(create=True).encrypt(json.dumps(entries, sort_keys=True).encode("utf-8"))
        replace_file(self.path, token, mode=0o600)

    def add(self, participant_id: str, fields: dict) -> None:
        """Store the non-empty identifying fields of a participant."""
        kept = {k: str(v) for k, v in fields.items() if v not in (None, "")}
        unknown = set(kept) - set(IDENTIFYING_FIELDS)
        if unknown:
            raise IdentityStoreError(f"unknown identity field {sorted(unknown)[0]!r}; allowed: "
                                     f"{', '.join(IDENTIFYING_FIELDS)}")
        entries = self.load()
        if kept:
            entries[participant_id] = kept
            self._save(entries)

    def get(self, participant_id: str) -> dict:
        return self.load().get(participant_id, {})

    def remove(self, participant_id: str) -> bool:
        entries = self.load()
        if participant_id not in entries:
            return False
        del entries[participant_id]
        self._save(entries)
        return True
