"""Shared checks of user input; messages name the parameter, the allowed values and what
was given. Never use ``assert`` for user input: it disappears under ``python -O``."""
from __future__ import annotations

import re
from collections.abc import Iterable
from numbers import Real

import numpy as np

from .errors import ParameterError


def check_option(name: str, value, allowed: Iterable):
    """Return ``value`` if it is one of ``allowed``.

    Parameters
    ----------
    name : str
        The parameter's name, for the message.
    value : object
        The value given.
    allowed : iterable
        The accepted values, in the order the message lists them.

    Returns
    -------
    object
        ``value`` itself.

    Raises
    ------
    ParameterError
        If ``value`` is not in ``allowed``; the message lists the allowed values.

    Examples
    --------
    >>> check_option("method", "hip", ("hip", "foot"))
    'hip'
    >>> check_option("method", "knee", ("hip", "foot"))
    Traceback (most recent call last):
    ...
    motion_core.errors.ParameterError: method must be one of 'hip', 'foot'; got 'knee'
    """
    allowed = tuple(allowed)
    if value not in allowed:
        choices = ", ".join(repr(a) for a in allowed)
        raise ParameterError(f"{name} must be one of {choices}; got {value!r}")
    return value


def check_positive(name: str, value, *, allow_zero: bool = False) -> float:
    """Return ``value`` as float if it is a finite number > 0 (or >= 0).

    Parameters
    ----------
    name : str
        The parameter's name, for the message.
    value : int, float or numpy number
        The value given; ``bool`` is refused.
    allow_zero : bool
        Accept 0 as well.

    Returns
    -------
    float

    Raises
    ------
    ParameterError
        If ``value`` is not a number, not finite, or not above zero (below zero with
        ``allow_zero``).

    Examples
    --------
    >>> check_positive("rate", 120)
    120.0
    >>> check_positive("rate", 0)
    Traceback (most recent call last):
    ...
    motion_core.errors.ParameterError: rate must be a finite number > 0; got 0.0
    """
    if isinstance(value, bool) or not isinstance(value, (Real, np.number)):
        raise ParameterError(f"{name} must be a number; got {value!r}")
    value = float(value)
    ok = value >= 0 if allow_zero else value > 0
    if not np.isfinite(value) or not ok:
        bound = ">= 0" if allow_zero else "> 0"
        raise ParameterError(f"{name} must be a finite number {bound}; got {value!r}")
    return value


def check_int(name: str, value, *, minimum: int | None = None, maximum: int | None = None) -> int:
    """Return ``value`` as int if it is an integer within ``[minimum, maximum]``.

    Parameters
    ----------
    name : str
        The parameter's name, for the message.
    value : int or numpy integer
        The value given; ``bool`` and floats (even ``3.0``) are refused.
    minimum, maximum : int, optional
        Inclusive bounds; no bound when omitted.

    Returns
    -------
    int

    Raises
    ------
    ParameterError
        If ``value`` is not an integer or lies outside the bounds.

    Examples
    --------
    >>> check_int("cycles", 3, minimum=1)
    3
    >>> check_int("cycles", 0, minimum=1)
    Traceback (most recent call last):
    ...
    motion_core.errors.ParameterError: cycles must be >= 1; got 0
    """
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ParameterError(f"{name} must be an integer; got {value!r}")
    value = int(value)
    if minimum is not None and value < minimum:
        raise ParameterError(f"{name} must be >= {minimum}; got {value}")
    if maximum is not None and value > maximum:
        raise ParameterError(f"{name} must be <= {maximum}; got {value}")
    return value


def check_array(name: str, value, *, ndim: int | None = None, shape: tuple | None = None,
                finite: bool = True) -> np.ndarray:
    """Return ``value`` as a float64 array after checking its dimensions and values.

    ``shape`` may hold ``None`` for any size along an axis.

    Parameters
    ----------
    name : str
        The parameter's name, for the message.
    value : array_like
        The value given.
    ndim : int, optional
        Required number of dimensions.
    shape : tuple of int or None, optional
        Required shape; ``None`` in a place accepts any size along that axis.
    finite : bool
        Refuse NaN and infinite entries (the message gives the first one's index).

    Returns
    -------
    ndarray of float64

    Raises
    ------
    ParameterError
        If ``value`` is not numeric, is complex, has other dimensions or another shape,
        or (with ``finite``) holds a NaN or an infinity.

    Examples
    --------
    >>> check_array("x", [[1, 2], [3, 4]], shape=(None, 2)).dtype
    dtype('float64')
    >>> check_array("x", [1.0, float("nan")])
    Traceback (most recent call last):
    ...
    motion_core.errors.ParameterError: x must be finite; found nan at index (1,)
    """
    try:
        if np.iscomplexobj(value):   # float64 conversion would drop the imaginary part, only warning
            raise ParameterError(f"{name} must be real; got complex values")
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        if isinstance(exc, ParameterError):
            raise
        raise ParameterError(f"{name} must be numeric; {exc}") from None
    if ndim is not None and arr.ndim != ndim:
        raise ParameterError(f"{name} must have {ndim} dimensions; got shape {arr.shape}")
    if shape is not None:
        if arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape)):
            want = "(" + ", ".join("any" if s is None else str(s) for s in shape) + ")"
            raise ParameterError(f"{name} must have shape {want}; got {arr.shape}")
    if finite and not np.all(np.isfinite(arr)):
        bad = np.argwhere(~np.isfinite(arr))[0]
        raise ParameterError(f"{name} must be finite; found {arr[tuple(bad)]} at index {tuple(int(i) for i in bad)}")
    return arr


LABEL_PATTERN = "[A-Za-z0-9]{1,32}"
_LABEL = re.compile(LABEL_PATTERN)


def short_repr(value, limit: int = 60) -> str:
    """``repr(value)`` cut to ``limit`` characters, so hostile input cannot flood a message.

    Parameters
    ----------
    value : object
        Any value, typically one a user gave; its ``repr`` goes into an error message.
    limit : int
        The longest text returned, in characters.

    Returns
    -------
    str
        ``repr(value)``, or its first ``limit - 4`` characters followed by
        ``...(N chars)`` with ``N`` the full length.

    Examples
    --------
    >>> short_repr("x" * 100, 12)
    "'xxxxxxx...(102 chars)"
    """
    text = repr(value)
    return text if len(text) <= limit else f"{text[:limit - 4]}...({len(text)} chars)"


def check_label(name: str, value) -> str:
    """Return ``value`` if it is an identifier: 1 to 32 ASCII letters and digits, nothing
    else (no space, newline, dot or slash). Participant ids, study and class labels use it:
    they become folder and file names (BIDS labels) and table cells.

    Parameters
    ----------
    name : str
        What the value is, for the message (``"participant id"``).
    value : object
        The value given.

    Returns
    -------
    str
        ``value`` itself.

    Raises
    ------
    ParameterError
        If ``value`` is not a string matching ``[A-Za-z0-9]{1,32}``; the message shows it
        cut short (:func:`short_repr`).

    Examples
    --------
    >>> check_label("participant id", "P007")
    'P007'
    >>> check_label("participant id", "P009\\n")
    Traceback (most recent call last):
    ...
    motion_core.errors.ParameterError: participant id must be 1 to 32 letters and digits ([A-Za-z0-9]{1,32}); got 'P009\\n'
    """
    if not isinstance(value, str) or not _LABEL.fullmatch(value):
        raise ParameterError(f"{name} must be 1 to 32 letters and digits ({LABEL_PATTERN}); got {short_repr(value)}")
    return value
