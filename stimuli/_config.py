"""What the stimulus settings share: their errors, the pydantic configuration that lets
the set schema validate them (unknown keys refused) and colours."""
from __future__ import annotations

from typing import Annotated

from pydantic import BeforeValidator, ConfigDict

from motion_core.errors import ParameterError

CONFIG = ConfigDict(extra="forbid")


class SpecError(ParameterError):
    """A stimulus specification is wrong; the message names the key."""


def colour(name: str, value):
    """An RGB colour from 3 ints 0-255 or '#rrggbb'.

    Parameters
    ----------
    name : str
        The setting's name, for the message.
    value : str or sequence of 3 numbers
        ``"#rrggbb"`` (hexadecimal) or ``[r, g, b]`` with each value in 0-255 (floats are
        truncated).

    Returns
    -------
    tuple of 3 int

    Raises
    ------
    SpecError
        If ``value`` is neither.

    Examples
    --------
    >>> colour("dot_colour", "#ff8000"), colour("dot_colour", [0, 128, 255])
    ((255, 128, 0), (0, 128, 255))
    """
    if isinstance(value, str) and value.startswith("#") and len(value) == 7:
        try:
            return tuple(int(value[i:i + 2], 16) for i in (1, 3, 5))
        except ValueError:
            pass
    elif isinstance(value, (list, tuple)) and len(value) == 3 and all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and 0 <= v <= 255 for v in value):
        return tuple(int(v) for v in value)
    raise SpecError(f"{name} must be [r, g, b] with values 0-255 or '#rrggbb'; got {value!r}")


Colour = Annotated[tuple, BeforeValidator(lambda v: colour("colour", v))]
