"""The in-air shape: every joint's prescribed trajectory from take-off to landing (issue 10).

:class:`Shape` moves each joint off with the rate the push left it (so nothing is
locked at take-off: no kinetic energy thrown away) and brings it to rest at the
landing pose, the quintic of :func:`.trunk.quintic` plus :func:`launch`'s braking
term. :mod:`.inair` turns the root so that the angular momentum stays what it was.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import JumpError, check_finite, check_positive
from .trunk import quintic

__all__ = ["Shape", "launch"]


@dataclass(frozen=True)
class Shape:
    """K prescribed shape trajectories: quintics from the take-off pose and rates, then held.

    Each joint angle is the quintic Hermite curve ``p(t) = p0 + (p1 - p0) H(t / T) + v0
    T_b B(t / T_b)`` (:func:`launch`; ``T_b <= T`` the brake time): it leaves the take-off pose ``p0`` with the take-off rate
    ``v0`` and no acceleration (the body leaves the ground with the relative motion
    the push gave it, so nothing is lost at take-off) and reaches the landing pose
    ``p1`` at rest after ``T`` (the rates stopped by ``T_b``); the muscles brake the limbs on the way (their work is
    :func:`flight_state`'s ``muscle_work``). With ``v0 = 0`` it is the rest-to-rest
    quintic of :func:`.trunk.quintic`.

    Attributes
    ----------
    start : (J, 3)
        The take-off pose, rad (row 0, the root's orientation, is not part of the shape).
    end : (K, J, 3)
        The landing poses, rad.
    duration : (K,)
        Time to reach them from take-off, s (> 0).
    rate : (J, 3), optional
        The joints' Euler-angle rates at take-off, rad/s (default 0: from rest; row 0
        is not used).
    brake : (K,), optional
        Time over which the take-off rates are braked to rest, s (default
        ``duration``; at most ``duration``): the rate's term is ``v0 T_b B(t / T_b)``.
    """

    start: np.ndarray
    end: np.ndarray
    duration: np.ndarray
    rate: np.ndarray | None = None
    brake: np.ndarray | None = None

    def __post_init__(self):
        s = check_finite("start", self.start)
        e = check_finite("end", self.end)
        e = e[None] if e.ndim == 2 else e
        if e.shape[1:] != s.shape or s.ndim != 2:
            raise JumpError(f"end must have shape (K, {len(s)}, 3) like start, got {e.shape}")
        d = np.broadcast_to(check_positive("duration", self.duration, "s"), e.shape[:1])
        v = np.zeros(s.shape) if self.rate is None else np.array(check_finite("rate", self.rate))
        if v.shape != s.shape:
            raise JumpError(f"rate must have shape {s.shape} like start (rad/s), got {v.shape}")
        v[0] = 0.0  # the root's orientation is not prescribed
        object.__setattr__(self, "start", s)
        object.__setattr__(self, "end", np.array(e))
        object.__setattr__(self, "duration", np.array(d, dtype=float))
        object.__setattr__(self, "rate", v)
        b = d if self.brake is None else check_positive("brake", self.brake, "s")
        object.__setattr__(self, "brake", np.minimum(np.broadcast_to(b, d.shape), d))

    def __len__(self):
        return len(self.end)

    def take(self, rows):
        """The trajectories ``rows`` (index array)."""
        return Shape(self.start, self.end[rows], self.duration[rows], self.rate, self.brake[rows])

    def at(self, t):
        """Euler angles and their rates (K, N, J, 3) at flight times ``t`` (K, N), s."""
        (h, dh), step, braked = self.weights(t)
        e = self.start + step[:, None] * h[..., None, None]
        de = step[:, None] * dh[..., None, None]
        if braked is not None:  # the take-off rates, braked to rest by t = T
            b, db = braked
            e = e + self.rate * b[..., None, None]
            de = de + self.rate * db[..., None, None]
        return e, de

    def weights(self, t):
        """:meth:`at`'s parts at times ``t`` (K, N), s: the quintic's ``H`` and ``H'`` (K, N),
        the steps ``p1 - p0`` (K, J, 3) rad (row 0 zero: the root's orientation is not
        prescribed) and the launch term's ``T_b B`` and its rate (K, N) (:func:`launch`;
        None without take-off rates)."""
        t = np.asarray(t, dtype=float)
        (h, dh, _), _ = quintic(t / self.duration[:, None], self.duration[:, None])
        step = self.end - self.start
        step[:, 0] = 0.0
        if not np.any(self.rate):
            return (h, dh), step, None
        return (h, dh), step, launch(t / self.brake[:, None], self.brake[:, None])


def launch(u, duration):
    """Quintic basis of a start velocity: ``T B(u)`` and ``d(T B)/dt``, ``u = t / T`` in [0, 1].

    ``B = u - 6 u^3 + 8 u^4 - 3 u^5``: slope 1 and no curvature at ``u = 0``; value,
    slope and curvature 0 at ``u = 1`` (so ``v0 T B`` leaves with velocity ``v0`` and
    no acceleration and stops, held, at ``T``; it peaks at ``B(1/3) = 16/81``).
    """
    u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    u3, u4 = u**3, u**4  # each power once (the same bits each time)
    b = u - 6 * u3 + 8 * u4 - 3 * u**5
    return duration * b, 1 - 18 * u**2 + 32 * u3 - 15 * u4
