"""Prescribed motions of the planted body: the quintic and the trunk's lean profile (issue 9).

Both the windup (pelvis and lean, :mod:`.windup`) and the push (the lean only,
:mod:`.push`) prescribe smooth motions with the same quintic. In the push the
trunk extends at the hips and lower back (people swing the trunk up and back as
the legs straighten): its pitch follows :class:`Trunk` while the pelvis stays
free, and the torque that makes it follow is muscle work, counted.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["quintic", "Trunk"]


def quintic(s, duration):
    """Quintic basis on ``s = t / T`` in [0, 1]: end position ``H`` and end velocity ``G``.

    ``p(t) = p0 + (p1 - p0) H(s) + v1 T G(s)`` starts at rest with no acceleration
    and ends at ``p1`` with velocity ``v1`` and no acceleration.

    Returns
    -------
    (H, H', H''), (G, G', G'') with derivatives per second (``'`` = d/dt).
    """
    s = np.clip(np.asarray(s, dtype=float), 0.0, 1.0)
    t = np.asarray(duration, dtype=float)
    s2, s3, s4, s5 = s**2, s**3, s**4, s**5  # each power once (the same bits each time)
    h = (
        10 * s3 - 15 * s4 + 6 * s5,
        (30 * s2 - 60 * s3 + 30 * s4) / t,
        (60 * s - 180 * s2 + 120 * s3) / t**2,
    )
    g = (
        t * (-4 * s3 + 7 * s4 - 3 * s5),
        -12 * s2 + 28 * s3 - 15 * s4,
        (-24 * s + 84 * s2 - 60 * s3) / t,
    )
    return h, g


@dataclass
class Trunk:
    """The trunk's lean during the push for N candidates: a quintic, then held.

    Attributes
    ----------
    start : (N,)
        Lean at release (the windup's final lean), rad (forward positive).
    end : (N,)
        Lean the trunk extends to, rad (negative: leaning back).
    duration : (N,)
        Time to get there from release, s (> 0); afterwards the lean is held.
    """

    start: np.ndarray
    end: np.ndarray
    duration: np.ndarray

    #: Extra integrated columns of the push's state (none: the lean is a function of time).
    states = 0

    @classmethod
    def of(cls, n, start, end=None, duration=0.2):
        """N candidates from scalars or arrays (``end`` defaults to ``start``: held)."""
        end = start if end is None else end
        return cls(
            *(
                np.broadcast_to(np.asarray(a, dtype=float), (n,)).copy()
                for a in (start, end, duration)
            )
        )

    def take(self, rows):
        """The candidates ``rows`` (index or mask)."""
        return Trunk(self.start[rows], self.end[rows], self.duration[rows])

    def initial(self, p, v):
        """The push's state at release: the pelvis's own (the lean is not integrated)."""
        return p, v

    def forward(self, body, p, v, t=0.0, active=None, toe=None):
        """:meth:`.body.PlantedBody.forward` with the lean prescribed at push time ``t`` (s)."""
        return body.forward(p, v, active, self.at(t), toe)

    def at(self, t):
        """``(theta, theta', theta'')`` (N,) at push time ``t`` (s, scalar or (N,))."""
        t = np.broadcast_to(np.asarray(t, dtype=float), self.start.shape)
        (h, dh, ddh), _ = quintic(t / self.duration, self.duration)
        step = self.end - self.start
        return self.start + step * h, step * dh, step * ddh
