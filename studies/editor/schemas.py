"""What the editor page may send and what the editor saves, as pydantic models.

Every request body is parsed by one of these models before anything else happens; a
feature set then also goes through :func:`motion_core.style.rbf.feature_set_from_dict`,
the reader ``affectlab style synthesise --features`` uses, so a set the page can save is
one the CLI reads. Expert ids are letters and digits only (no names: Etemad 2014, 7.5
kept participants anonymous); steps are the practice task and the six themes.
"""
from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, StringConstraints, ValidationError, field_validator

from motion_core.style.rbf import FeatureSet, feature_set_from_dict
from motion_core.style.themes import THEMES

EXPERT_PATTERN = r"^[A-Za-z0-9]{1,32}$"
STEPS = ("practice",) + THEMES
MAX_RBFS = 3            # per DOF, as in the thesis's interface (7.4)
SESSION_FORMAT = "affectlab-editor-session"

ExpertId = Annotated[str, StringConstraints(pattern=EXPERT_PATTERN)]
Step = Literal["practice", "happy", "sad", "energetic", "tired", "feminine", "masculine"]
Theme = Literal["happy", "sad", "energetic", "tired", "feminine", "masculine"]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class RBFModel(_Strict):
    """One Gaussian RBF (Etemad 2014, Eq. 7.1) in cycle-relative time; alpha in degrees."""

    alpha: float = Field(ge=-180.0, le=180.0, allow_inf_nan=False)
    mu: float = Field(ge=-0.25, le=1.25, allow_inf_nan=False)
    sigma2: float = Field(gt=0.0, le=1.0, allow_inf_nan=False)


class FeatureModel(_Strict):
    dof: str = Field(min_length=1, max_length=128)
    label: str = Field(default="", max_length=200)
    rbfs: list[RBFModel] = Field(min_length=1, max_length=MAX_RBFS)


class FeatureSetModel(BaseModel):
    """A feature set in the project's format (``FeatureSet.to_dict``); one feature per DOF."""

    model_config = ConfigDict(extra="forbid")
    theme: str = Field(default="", max_length=64)
    metadata: dict = Field(default_factory=dict)
    features: list[FeatureModel] = Field(default_factory=list, max_length=512)

    @field_validator("features")
    @classmethod
    def _one_per_dof(cls, features):
        seen = set()
        for f in features:
            if f.dof in seen:
                raise ValueError(f"DOF {f.dof!r} appears twice; give all its RBFs (up to {MAX_RBFS}) in one feature")
            seen.add(f.dof)
        return features

    def to_feature_set(self, *, source="<editor page>") -> FeatureSet:
        """The set as a :class:`~motion_core.style.rbf.FeatureSet` (validated as a feature-set file is).

        Parameters
        ----------
        source : str, default "<editor page>"
            Where the set comes from, for messages.
        """
        return feature_set_from_dict(self.model_dump(), source=source)


class StartRequest(_Strict):
    expert: ExpertId


class StepRequest(_Strict):
    step: Step


class WorkRequest(_Strict):
    step: Step
    set: FeatureSetModel
    revision: int = Field(ge=0, description="the session's revision the page last received")


class SetRequest(_Strict):
    set: FeatureSetModel


class StepState(_Strict):
    status: Literal["pending", "active", "finished"] = "pending"
    seconds: float = Field(default=0.0, ge=0.0)
    started: str | None = None
    finished: str | None = None
    saves: int = Field(default=0, ge=0)
    last_seen: float | None = None      # server clock (time.time()) of the last heartbeat


class SessionFile(_Strict):
    """``experts/<ID>/session.json``: one expert's progress (Etemad 2014, 7.5.1)."""

    format: Literal["affectlab-editor-session"] = SESSION_FORMAT
    version: Literal[1] = 1
    expert: ExpertId
    created: str
    neutral_sha256: str = Field(pattern=r"^[0-9a-f]{64}$")
    order: list[Theme]
    steps: dict[Step, StepState]
    current: Step | None
    revision: int = Field(default=0, ge=0)   # one more on every save: a page that is behind is refused

    @field_validator("order")
    @classmethod
    def _a_permutation(cls, order):
        if sorted(order) != sorted(THEMES):
            raise ValueError(f"must hold each of {', '.join(THEMES)} once; got {order}")
        return order

    @field_validator("steps")
    @classmethod
    def _every_step(cls, steps):
        missing = [s for s in STEPS if s not in steps]
        if missing:
            raise ValueError(f"missing steps {', '.join(missing)}")
        return steps


def one_line(exc: ValidationError) -> str:
    """The first problem of a validation error as one line naming the field.

    Parameters
    ----------
    exc : pydantic.ValidationError
        The failed validation of a request's body.
    """
    err = exc.errors()[0]
    where = ".".join(str(p) for p in err["loc"]) or "body"
    given = err.get("input")
    shown = repr(given) if isinstance(given, (str, int, float)) and len(repr(given)) < 80 else type(given).__name__
    more = f" (and {len(exc.errors()) - 1} more)" if len(exc.errors()) > 1 else ""
    return f"{where}: {err['msg']}; got {shown}{more}"
