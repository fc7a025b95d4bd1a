"""The identity store: names, e-mails and phone numbers, encrypted at rest, kept apart
from the data.

One Fernet-encrypted JSON file (``cryptography``'s authenticated AES) maps pseudonymous
participant ids to their identifying fields. The key lives in its own file, by default
``~/.config/affectlab/identity.key`` (or ``AFFECTLAB_KEY_FILE``): keep it off shared
drives and back it up apart from the store; without it the store cannot be read.

Every save is checked before it counts: the new content is encrypted, written to a
unique temporary file, fsync'ed and renamed into place (:func:`motion_core.infrastructure.storage.replace_file`),
then read back from disk and decrypted; only a store that decrypts to exactly what was
meant is kept. The generation before it stays beside it (``identities.enc.previous``), so
a store damaged outside affectlab can be recovered (:meth:`IdentityStore.recover`).
Load-modify-save runs under a file lock, so concurrent writers never lose an entry.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

from motion_core.errors import ConsentError, StorageError

from motion_core.infrastructure.storage import replace_file

IDENTIFYING_FIELDS = ("name", "phone", "email", "programme", "year", "nationality")
PLATFORM_FIELDS = ("platform", "platform_id", "platform_study_id", "platform_session_id", "platform_hash")
"""An online participant's contact (:mod:`studies.online.participants`): the recruiting
platform, its ids, and the keyed hash that finds the entry again; never asked in the lab."""
MAX_FIELD_LENGTH = 200


class IdentityStoreError(ConsentError):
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
        The Fernet key; created (mode 0600) when neither it nor the store exists. By
        default ``AFFECTLAB_KEY_FILE``, else ``identity.key`` in the user's
        ``$XDG_CONFIG_HOME/affectlab`` (``~/.config/affectlab``).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> store = IdentityStore(folder / "identities.enc", key_file=folder / "identity.key")
    >>> store.add("P001", {"name": "Ada Lovelace", "email": ""})
    >>> store.get("P001"), store.remove("P001"), store.load()
    ({'name': 'Ada Lovelace'}, True, {})
    """

    def __init__(self, path, key_file=None):
        self.path = Path(path)
        self.key_file = Path(key_file) if key_file else default_key_file()

    @property
    def previous(self) -> Path:
        """The generation before the current one."""
        return self.path.with_name(self.path.name + ".previous")

    def _lock(self):
        from filelock import FileLock

        self.path.parent.mkdir(parents=True, exist_ok=True)
        return FileLock(str(self.path.with_name(self.path.name + ".lock")), timeout=60, mode=0o600)

    def _fernet(self, create: bool):
        from cryptography.fernet import Fernet

        if not self.key_file.exists():
            if self.path.exists():
                raise IdentityStoreError(
                    f"identity store {self.path} is encrypted with a key that is not at {self.key_file}; "
                    f"restore that key file (or set AFFECTLAB_KEY_FILE / pass --key-file)")
            if not create:
                return None
            replace_file(self.key_file, Fernet.generate_key(), mode=0o600)
        try:
            return Fernet(self.key_file.read_bytes().strip())
        except (ValueError, TypeError):
            raise IdentityStoreError(f"key file {self.key_file} does not hold a Fernet key") from None
        except OSError as exc:
            raise IdentityStoreError(f"cannot read key file {self.key_file}: {exc.strerror}") from None

    def _decrypt(self, fernet, path) -> dict:
        from cryptography.fernet import InvalidToken

        try:
            data = json.loads(fernet.decrypt(path.read_bytes()).decode("utf-8"))
        except (InvalidToken, ValueError):
            raise IdentityStoreError(f"identity store {path} cannot be decrypted with the key {self.key_file}: "
                                     f"wrong key or damaged file") from None
        except OSError as exc:
            raise IdentityStoreError(f"cannot read identity store {path}: {exc.strerror}") from None
        if not isinstance(data, dict):
            raise IdentityStoreError(f"identity store {path} does not hold a mapping of ids")
        return data

    def check_key(self) -> None:
        """Raise :class:`IdentityStoreError` unless the store (if any) decrypts with the key."""
        self.load()

    def load(self) -> dict:
        """All entries (decrypted); an error, never a guess, when the store is damaged."""
        if not self.path.exists():
            return {}
        fernet = self._fernet(create=False)
        try:
            return self._decrypt(fernet, self.path)
        except IdentityStoreError as exc:
            if self.previous.exists():
                raise IdentityStoreError(f"{exc}; the previous generation {self.previous.name} is kept: "
                                         f"'affectlab participant recover' restores it") from None
            raise

    def _save(self, entries: dict) -> None:
        fernet = self._fernet(create=True)
        plain = json.dumps(entries, sort_keys=True).encode("utf-8")
        current = self.path.read_bytes() if self.path.exists() else None
        if current is not None:
            self._decrypt(fernet, self.path)          # only a good generation becomes the previous one
            replace_file(self.previous, current, mode=0o600)
        replace_file(self.path, fernet.encrypt(plain), mode=0o600)
        if json.dumps(self._decrypt(fernet, self.path), sort_keys=True).encode("utf-8") != plain:
            if current is not None:
                replace_file(self.path, current, mode=0o600)
            raise StorageError(f"identity store {self.path}: what was written does not read back; "
                               f"the previous store was put back")

    def add(self, participant_id: str, fields: dict, *, keep_empty: bool = False) -> None:
        """Store the non-empty identifying fields of a participant (with ``keep_empty``, an
        entry even when there are none, so every consenting participant has one).

        An entry already held under that id is replaced. The key is created if neither it
        nor the store exists yet.

        Parameters
        ----------
        participant_id : str
            The pseudonymous id.
        fields : dict
            Some of :data:`IDENTIFYING_FIELDS` (and :data:`PLATFORM_FIELDS`); empty and None values are left out, the others
            stored as text of at most :data:`MAX_FIELD_LENGTH` characters.
        keep_empty : bool
            Store an entry even when no field is left.

        Raises
        ------
        IdentityStoreError
            If a field is unknown or too long, or the store or key cannot be used.
        StorageError
            If the store cannot be written or does not read back as written (the previous
            store is then put back).
        """
        kept = {k: str(v) for k, v in fields.items() if v not in (None, "")}
        unknown = set(kept) - set(IDENTIFYING_FIELDS) - set(PLATFORM_FIELDS)
        if unknown:
            raise IdentityStoreError(f"unknown identity field {sorted(unknown)[0]!r}; allowed: "
                                     f"{', '.join(IDENTIFYING_FIELDS + PLATFORM_FIELDS)}")
        long = [k for k, v in kept.items() if len(v) > MAX_FIELD_LENGTH]
        if long:
            raise IdentityStoreError(f"identity field {long[0]!r} is longer than {MAX_FIELD_LENGTH} characters")
        if not kept and not keep_empty:
            return
        with self._lock():
            entries = self.load()
            entries[participant_id] = kept
            self._save(entries)

    def get(self, participant_id: str) -> dict:
        """The identifying fields of one participant.

        Parameters
        ----------
        participant_id : str
            The pseudonymous id.

        Returns
        -------
        dict
            Empty when the store has no entry for the id.

        Raises
        ------
        IdentityStoreError
            If the store cannot be read or decrypted.
        """
        return self.load().get(participant_id, {})

    def remove(self, participant_id: str) -> bool:
        """Delete one entry (also from the previous generation, so nothing of it remains).

        Parameters
        ----------
        participant_id : str
            The pseudonymous id.

        Returns
        -------
        bool
            Whether the current store held the entry.

        Raises
        ------
        IdentityStoreError
            If the store or its previous generation cannot be decrypted.
        StorageError
            If the store cannot be written.
        """
        with self._lock():
            entries = self.load()
            if participant_id not in entries:
                self._scrub_previous(participant_id)
                return False
            del entries[participant_id]
            self._save(entries)
            self._scrub_previous(participant_id)
        return True

    def _scrub_previous(self, participant_id: str) -> None:
        if not self.previous.exists():
            return
        fernet = self._fernet(create=False)
        old = self._decrypt(fernet, self.previous)
        if participant_id in old:
            del old[participant_id]
            replace_file(self.previous, fernet.encrypt(json.dumps(old, sort_keys=True).encode("utf-8")), mode=0o600)

    def recover(self) -> int:
        """Put the previous generation back when the current store does not decrypt;
        returns how many entries the restored store holds."""
        with self._lock():
            fernet = self._fernet(create=False)
            if fernet is None:
                raise IdentityStoreError(f"no key at {self.key_file}: nothing can be recovered without it")
            if self.path.exists() and self._decrypts(fernet, self.path):
                raise IdentityStoreError(f"identity store {self.path} decrypts: nothing to recover")
            if not self.previous.exists():
                raise IdentityStoreError(f"no previous generation {self.previous} to recover from")
            entries = self._decrypt(fernet, self.previous)
            replace_file(self.path, self.previous.read_bytes(), mode=0o600)
            return len(entries)

    def _decrypts(self, fernet, path) -> bool:
        try:
            self._decrypt(fernet, path)
        except IdentityStoreError:
            return False
        return True
