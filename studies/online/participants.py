"""Online participants: a platform id (Prolific's ``PROLIFIC_PID``, ``STUDY_ID`` and
``SESSION_ID``, or a generic ``?id=`` of another pool) mapped to a pseudonymous
participant id through the study's own registry and identity store.

The platform id is an online participant's contact, kept where a lab participant's
e-mail is: in the encrypted identity store (:mod:`consent.identity`,
:data:`consent.identity.PLATFORM_FIELDS`), with the consent recorded by
:meth:`consent.registry.StudyRegistry.record_consent`. So ``affectlab participant
contact`` prints it (for payment or a follow-up) and ``participant withdraw`` deletes it
with everything else. To find a returning participant (a reload, a reopened tab), the
entry holds a keyed hash of the platform and id (HMAC-SHA256, its key derived from the
identity store's key file), which is compared, never the id in clear; nothing outside
the encrypted store holds the platform id or its hash.
"""
from __future__ import annotations

import hashlib
import hmac
import re

from motion_core.errors import ParameterError

PLATFORMS = ("prolific", "id")
PROLIFIC_ID = re.compile(r"[0-9a-f]{24}")
GENERIC_ID = re.compile(r"[A-Za-z0-9_.@+-]{1,64}")
HASH_CONTEXT = b"affectlab online platform id/1"


def check_platform(platform, platform_id, study_id=None, session_id=None) -> tuple:
    """The platform and its ids, checked: Prolific's are 24 lowercase hexadecimal digits
    (``PROLIFIC_PID``; ``STUDY_ID`` and ``SESSION_ID`` when given), a generic id 1 to 64
    letters, digits, ``_ . @ + -``.

    Parameters
    ----------
    platform : str
        ``prolific`` or ``id``.
    platform_id : str
        The participant's id on the platform.
    study_id, session_id : str, optional
        Prolific's study and session ids.

    Raises
    ------
    ParameterError
        Naming the key, what is allowed and (shortened) what was given.
    """
    if platform not in PLATFORMS:
        raise ParameterError(f"platform: must be one of {', '.join(PLATFORMS)}; got {str(platform)[:20]!r}")
    pattern, allowed = ((PROLIFIC_ID, "24 lowercase hexadecimal digits") if platform == "prolific" else
                        (GENERIC_ID, "1 to 64 letters, digits, '_', '.', '@', '+' or '-'"))
    for key, value in (("platform_id", platform_id), ("study_id", study_id), ("session_id", session_id)):
        if value is None and key != "platform_id":
            continue
        if key != "platform_id" and platform != "prolific":
            raise ParameterError(f"{key}: only Prolific sends one; got one with platform {platform!r}")
        if not isinstance(value, str) or not pattern.fullmatch(value):
            raise ParameterError(f"{key}: must be {allowed}; got {str(value)[:30]!r}")
    return platform, platform_id, study_id, session_id


def hash_key(identities) -> bytes:
    """The key of the platform-id hash: HMAC-SHA256 of a fixed context under the identity
    store's key (created, as the store would create it, when neither exists yet).

    Parameters
    ----------
    identities : consent.identity.IdentityStore
        The study's identity store.
    """
    identities._fernet(create=True)   # the store's own rule: a key is made only when there is no store
    return hmac.new(identities.key_file.read_bytes().strip(), HASH_CONTEXT, hashlib.sha256).digest()


def platform_hash(key: bytes, platform: str, platform_id: str) -> str:
    """The keyed hash of one platform id (hexadecimal).

    Parameters
    ----------
    key : bytes
        :func:`hash_key`.
    platform : str
        The platform.
    platform_id : str
        The id on it.
    """
    return hmac.new(key, f"{platform}\0{platform_id}".encode("utf-8"), hashlib.sha256).hexdigest()


def find_participant(registry, digest: str) -> str | None:
    """The participant whose identity entry holds the hash ``digest``, or None.

    Parameters
    ----------
    registry : consent.registry.StudyRegistry
        The study's registry.
    digest : str
        :func:`platform_hash` of the platform id.
    """
    for pid, entry in registry.identities.load().items():
        if hmac.compare_digest(str(entry.get("platform_hash", "")), digest):
            return pid
    return None


def enrol(registry, form, *, platform: str, platform_id: str, study_id=None, session_id=None, age, gender,
          fields: dict, check=None) -> tuple:
    """The participant id of a platform id: the one it already has, or, under the study
    lock, a new one claimed (``claim("new")``) with its consent recorded (age, gender, the
    optional fields and the platform's ids in the identity store). Returns ``(pid, new)``;
    a new participant's claim is held until the caller releases it.

    Parameters
    ----------
    registry : consent.registry.StudyRegistry
        The study's registry.
    form : consent.forms.ConsentForm
        The filled consent form agreed to.
    platform, platform_id, study_id, session_id : str
        :func:`check_platform`'s.
    age : int or str
        Years.
    gender : str
        One of :data:`consent.registry.GENDERS`.
    fields : dict
        The optional fields (:data:`studies.online.plan.ONLINE_FIELDS`).
    check : callable, optional
        ``check(pid)`` before a new participant is recorded (e.g. the study's
        ``participants`` list); raising refuses them and nothing is kept.

    Raises
    ------
    ParameterError
        A bad platform id, age or gender, or a field not asked online.
    WithdrawnError
        The participant withdrew.
    """
    from consent.registry import check_age, check_gender

    from .plan import ONLINE_FIELDS

    check_platform(platform, platform_id, study_id, session_id)
    age, gender = check_age(age), check_gender(gender)
    unknown = sorted(set(fields) - set(ONLINE_FIELDS))
    if unknown:
        raise ParameterError(f"fields.{unknown[0]}: not asked online; the fields are gender, age, "
                             f"{', '.join(ONLINE_FIELDS)}")
    digest = platform_hash(hash_key(registry.identities), platform, platform_id)
    with registry.lock():
        pid = find_participant(registry, digest)
        if pid is not None:
            registry.check_active(pid)
            return pid, False
        pid = registry.claim("new")
        try:
            if check is not None:
                check(pid)
            identity = {**{k: str(v)[:200] for k, v in fields.items() if v not in (None, "")},
                        "platform": platform, "platform_id": platform_id, "platform_study_id": study_id,
                        "platform_session_id": session_id, "platform_hash": digest}
            registry.record_consent(pid, form, experimenter=f"online ({platform})", age=age, gender=gender,
                                    identity=identity)
        except BaseException:
            registry.release(pid)
            raise
        return pid, True
