"""PD / PID control in discrete frames (thesis section 3.2.1).

"As we work in discrete frames, our controller calculation is as follows":

.. math::  u(t) = k_p e(t) + k_i \\sum_{\\tau=0}^{t} e(\\tau) + k_d (e(t) - e(t-1))

with ``k_i = 0`` everywhere in the thesis ("our controllers are just PD
controllers"). The windup gains of chapter 5 are ``k_p = k_d = 0.25``.
Errors may be scalars or vectors (the pelvis's 3-D offset to the chosen sample,
the 2-D balance error); e(-1) is taken as 0 (the controller starts at rest).
"""

from __future__ import annotations

import numpy as np

from .errors import check_finite

__all__ = ["WINDUP_KP", "WINDUP_KD", "PID", "pid_series"]

#: Windup PD gains of the thesis (chapter 5).
WINDUP_KP = 0.25
WINDUP_KD = 0.25


def _gain(name, value):
    v = float(check_finite(name, value))
    if v < 0:
        from .errors import JumpError

        raise JumpError(f"{name} must be >= 0 (valid range: [0, inf)), got {value!r}")
    return v


class PID:
    """A discrete PID controller with state, stepped once per frame (section 3.2.1).

    Parameters
    ----------
    kp, ki, kd : float
        Gains, >= 0 (defaults: the thesis's windup PD, 0.25, 0, 0.25).

    Examples
    --------
    >>> pd = PID()
    >>> pd.step(1.0)   # 0.25 * 1 + 0.25 * (1 - 0)
    0.5
    >>> pd.step(1.0)   # derivative term is now 0
    0.25
    """

    def __init__(self, kp=WINDUP_KP, ki=0.0, kd=WINDUP_KD):
        self.kp = _gain("kp", kp)
        self.ki = _gain("ki", ki)
        self.kd = _gain("kd", kd)
        self.reset()

    def reset(self):
        """Forget the integral and the previous error."""
        self._sum = 0.0
        self._prev = 0.0

    def step(self, error):
        """Control output for this frame's error ``e(t)`` (scalar or array)."""
        e = check_finite("error", error)
        self._sum = self._sum + e
        out = self.kp * e + self.ki * self._sum + self.kd * (e - self._prev)
        self._prev = e
        return float(out) if out.ndim == 0 else out


def pid_series(errors, kp=WINDUP_KP, ki=0.0, kd=WINDUP_KD) -> np.ndarray:
    """Outputs u(0..T-1) for a whole error sequence ``(T, ...)`` at once (vectorized PID).

    Equal to stepping :class:`PID` through the sequence; useful for plots.
    """
    e = check_finite("errors", errors)
    kp, ki, kd = _gain("kp", kp), _gain("ki", ki), _gain("kd", kd)
    prev = np.concatenate([np.zeros_like(e[:1]), e[:-1]], axis=0)
    return kp * e + ki * np.cumsum(e, axis=0) + kd * (e - prev)
