"""One error type and the input checks every stage shares.

Every public function of jumplab validates its inputs with these helpers, so a
bad value (a negative time, NaN, k <= 0, a joint limit with min > max) fails at
once with a message that names the parameter and the valid range, instead of
producing NaN deep inside a solver.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "JumpError",
    "as_vector",
    "check_positive",
    "check_finite",
    "check_in_range",
]


class JumpError(ValueError):
    """Invalid input to a jumplab function (a ``ValueError`` subclass).

    The message always names the offending parameter and its valid range.
    """


def check_finite(name: str, value) -> np.ndarray:
    """Return ``value`` as a float array, or raise if any entry is NaN or infinite."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise JumpError(f"{name} must be a number or an array of numbers, got {value!r}") from exc
    if not np.all(np.isfinite(arr)):
        raise JumpError(f"{name} must be finite (no NaN or infinity), got {value!r}")
    return arr


def check_positive(name: str, value, unit: str = "") -> np.ndarray:
    """Return ``value`` as a float array, or raise unless every entry is finite and > 0."""
    arr = check_finite(name, value)
    if np.any(arr <= 0):
        u = f" {unit}" if unit else ""
        raise JumpError(f"{name} must be > 0{u} (valid range: (0, inf){u}), got {value!r}")
    return arr


def check_in_range(
    name: str, value, low: float, high: float, *, low_open=False, high_open=False, unit=""
) -> np.ndarray:
    """Return ``value`` as a float array, or raise unless it lies in the given interval."""
    arr = check_finite(name, value)
    lo_ok = arr > low if low_open else arr >= low
    hi_ok = arr < high if high_open else arr <= high
    if not np.all(lo_ok & hi_ok):
        lb = "(" if low_open else "["
        rb = ")" if high_open else "]"
        u = f" {unit}" if unit else ""
        raise JumpError(
            f"{name} must lie in {lb}{low:g}, {high:g}{rb}{u}, got {np.asarray(value)!r}"
        )
    return arr


def as_vector(name: str, value) -> np.ndarray:
    """Return ``value`` as a float array whose last axis has length 3 (x, y, z), finite."""
    arr = check_finite(name, value)
    if arr.ndim == 0 or arr.shape[-1] != 3:
        raise JumpError(
            f"{name} must be a 3-vector (x, y, z) or an array of them with last axis 3, "
            f"got shape {arr.shape}"
        )
    return arr
