"""Path estimation: the point-mass kinematics of a jump (thesis section 3.5.1).

The character is treated as a point mass in a vacuum (no drag, no rotation).
Given where it starts (``x0``), where it must land (``x``), how long it may be in
the air (``t_air``) and gravity ``g``, the take-off velocity follows from
``x = x0 + v0 t_air + g t_air^2 / 2``:

.. math::  v_0 = \\frac{x - x_0}{t_{air}} - \\frac{g\\,t_{air}}{2}

and the constant acceleration that reaches it from ``v_i`` during the windup
(thrust) time is ``a = (v0 - v_i) / t_windup``.

Conventions: SI units (m, s), y is up, the character faces +z, and gravity
defaults to the thesis's ``(0, -10, 0)`` m/s^2 (section 3.2.1 rounds 9.81 to 10).
All functions broadcast: pass arrays of targets (..., 3) and of times (...) and
get arrays back, with no Python loop.
"""

from __future__ import annotations

import numpy as np

from .errors import JumpError, as_vector, check_finite, check_positive

__all__ = [
    "GRAVITY",
    "takeoff_velocity",
    "windup_acceleration",
    "ballistic",
    "kinetic_energy",
]

#: The thesis's gravity, m/s^2 (section 3.2.1: "-10 m/s^2 ... the negative value
#: indicates the downward direction").
GRAVITY = np.array([0.0, -10.0, 0.0])


def _times(name, t):
    """Validate a time (scalar or array) and add a trailing axis to broadcast with vectors."""
    return check_positive(name, t, "s")[..., None]


def takeoff_velocity(target, t_air, start=(0.0, 0.0, 0.0), gravity=GRAVITY) -> np.ndarray:
    """Velocity at take-off that lands a point mass on ``target`` after ``t_air``.

    Thesis section 3.5.1: ``v0 = (x - x0) / t_air - g t_air / 2``.

    Parameters
    ----------
    target : array_like, shape (..., 3)
        Destination ``x`` in m.
    t_air : float or array_like, shape (...)
        Time in the air in s, > 0.
    start : array_like, shape (..., 3), optional
        Take-off position ``x0`` in m (default the origin).
    gravity : array_like, shape (3,), optional
        Gravitational acceleration in m/s^2 (default the thesis's (0, -10, 0)).

    Returns
    -------
    ndarray, shape (..., 3)
        Take-off velocity ``v0`` in m/s.

    Raises
    ------
    JumpError
        If ``t_air <= 0`` or any input is NaN or infinite.
    """
    x = as_vector("target", target)
    x0 = as_vector("start", start)
    g = as_vector("gravity", gravity)
    t = _times("t_air", t_air)
    return (x - x0) / t - g * t / 2.0


def windup_acceleration(v0, t_windup, v_initial=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Constant acceleration that takes the body from ``v_initial`` to ``v0`` in ``t_windup``.

    Thesis section 3.5.1: ``a = (v0 - v_i) / t_windup``; ``v_i`` is the velocity
    before the jump (0 from standing), which lets a running character jump.

    Parameters
    ----------
    v0 : array_like, shape (..., 3)
        Take-off velocity in m/s.
    t_windup : float or array_like, shape (...)
        Thrust time in s, > 0.
    v_initial : array_like, shape (..., 3), optional
        Velocity before the jump in m/s (default 0).

    Returns
    -------
    ndarray, shape (..., 3)
        Acceleration ``a`` in m/s^2.
    """
    v0 = as_vector("v0", v0)
    vi = as_vector("v_initial", v_initial)
    t = _times("t_windup", t_windup)
    return (v0 - vi) / t


def ballistic(x0, v0, t, gravity=GRAVITY):
    """Position and velocity of a point mass in free flight (thesis section 3.6.3, in air).

    ``x(t) = x0 + v0 t + g t^2 / 2`` and ``v(t) = v0 + g t``: a parabola.

    Parameters
    ----------
    x0 : array_like, shape (..., 3)
        Position at t = 0 in m.
    v0 : array_like, shape (..., 3)
        Velocity at t = 0 in m/s.
    t : float or array_like, shape (...)
        Time since take-off in s, >= 0.
    gravity : array_like, shape (3,), optional
        m/s^2, default (0, -10, 0).

    Returns
    -------
    position, velocity : ndarray, shape (..., 3)
    """
    x0 = as_vector("x0", x0)
    v0 = as_vector("v0", v0)
    g = as_vector("gravity", gravity)
    tt = check_finite("t", t)
    if np.any(tt < 0):
        raise JumpError(f"t must be >= 0 s (valid range: [0, inf) s), got {t!r}")
    tt = tt[..., None]
    return x0 + v0 * tt + 0.5 * g * tt**2, v0 + g * tt


def kinetic_energy(mass, velocity) -> np.ndarray:
    """Kinetic energy ``E_k = m |v|^2 / 2`` in J (thesis section 3.6.1).

    Parameters
    ----------
    mass : float or array_like
        Total mass in kg, > 0.
    velocity : array_like, shape (..., 3)
        m/s.
    """
    m = check_positive("mass", mass, "kg")
    v = as_vector("velocity", velocity)
    return 0.5 * m * np.sum(v * v, axis=-1)
