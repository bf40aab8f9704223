"""The outside check of the adult's dynamic jump in MuJoCo (issue 11).

:mod:`jumplab.mjcf` exports any character; for the adult (:func:`jumplab.adult_character`)
every body carries its rigid de Leva segment (mass, CoM, radii of gyration:
:func:`jumplab.mjcf.segment_inertials`), so MuJoCo's model has the adult's own mass
distribution, not only its point masses. :func:`check_jump` replays a
``physics="dynamic"`` jump of the adult (push, flight, landing) through MuJoCo's inverse
dynamics and sets what MuJoCo needs beside what our model says it had:

* the root force against :attr:`jumplab.Animation.grf` per frame (zero in flight);
* the whole body's angular momentum about its CoM against
  :attr:`jumplab.Animation.angular_momentum` (this one sees the segments' inertia:
  point masses alone miss the segments' own spin);
* the momentum the touch-down impact takes against the model's impact impulse.

**Where the stencils stop** (:func:`jump_breaks`). The touch-down is a plastic impact:
the velocity jumps between the flight's last frame and the landing's first, so no
finite-difference stencil may reach across it. The take-off is no break: the take-off
instant (the push's last frame, a fraction of a step after the one before it) is where
the ground force reaches zero in both components (as the push unloads the toes slide
with the ground's horizontal force on the friction cone's edge,
:mod:`jumplab.dynamics.adult_push`, so it vanishes with the vertical force), so the
velocity and the acceleration go on smoothly into the flight and a centred stencil may
span it (a stencil stopped there would be one-sided at the frame before it, where the
force bends as the toes start to slide: 2.1 % of body weight off instead of 0.7 %).

**A straight per-frame comparison.** Where the model's ground force jumps at a frame
(the landing holds its extension torques for each 1 ms step,
:func:`jumplab.dynamics.adult_landing.land`, so the force jumps by up to 0.09 body
weights from the end of one step to the start of the next) a centred difference of the
frames sees the mean of the two sides, and that mean is what
:attr:`jumplab.Animation.grf` records (:class:`jumplab.dynamics.adult_sim.Phase`): the
ground's impulse over the step centred on the frame, per second. So ``error`` compares
MuJoCo's root force with ``grf`` frame by frame, push, flight and landing alike.
"""

from __future__ import annotations

import numpy as np

from .dynamics.push import CONTACT_FLOOR
from .errors import JumpError, as_vector
from .kinematics import GRAVITY
from .mjcf import inverse_dynamics

__all__ = ["jump_breaks", "check_jump"]


def jump_breaks(stage) -> list[int]:
    """Frames that start a new smooth stretch of a dynamic jump's frames (module docstring).

    Parameters
    ----------
    stage : array_like of str, (F,)
        ``Animation.stage``: ``"windup"``, ``"thrust"``, ``"air"``, ``"landing"``.

    Returns
    -------
    list of int
        The first frame after each flight (the landing's, after the impact).
    """
    air = np.asarray(stage) == "air"
    return [int(i) for i in np.flatnonzero(~air[1:] & air[:-1]) + 1]


def _impulses(ids, grf, breaks, stage, g) -> np.ndarray:
    """Impulse (K, 3) N s of each touch-down, from MuJoCo's CoM velocities either side."""
    mass = ids["body_weight"] / float(np.linalg.norm(g))
    out = []
    for b in breaks:
        h = ids["times"][b] - ids["times"][b - 1]
        dp = mass * (ids["com_velocity"][b] - ids["com_velocity"][b - 1])
        out.append(dp - h * (grf[b] + mass * g))  # less the landing's first step
    return np.array(out).reshape(-1, 3)


def check_jump(character, animation, gravity=GRAVITY, inertia="auto") -> dict:
    """MuJoCo against a dynamic jump's own ground force, angular momentum and impact.

    Parameters
    ----------
    character : Character
        The adult the jump was simulated with (its segments give MuJoCo's inertias).
    animation : Animation
        A ``physics="dynamic"`` jump's frames with ``grf`` (F, 3) N,
        ``angular_momentum`` (F, 3) kg m^2/s and ``stage``.
    gravity : array_like, (3,)
        m/s^2.
    inertia : {"auto", "points", "segments"}
        MuJoCo's bodies (:func:`jumplab.mjcf.character_to_mjcf`).

    Returns
    -------
    dict
        :func:`jumplab.mjcf.inverse_dynamics`'s arrays, and: ``breaks``; ``stance``
        (F,) bool; ``error`` (F,) ``|root_force - grf|`` in body weights;
        ``vertical`` (F,) MuJoCo's vertical root force, body weights;
        ``friction`` (F,) ``|horizontal| / vertical`` (NaN in flight or below the
        model's own floor, :data:`jumplab.dynamics.push.CONTACT_FLOOR` body weights); ``spin_error`` (F,) ``|L_mujoco - L|`` kg m^2/s;
        ``impulse`` (K, 3) N s per touch-down.
    """
    g = as_vector("gravity", gravity)
    stage = np.asarray(animation.stage)
    grf = as_vector("animation.grf", animation.grf)
    if grf.shape != (len(stage), 3):
        raise JumpError(f"animation.grf must have shape ({len(stage)}, 3) N, got {grf.shape}")
    breaks = jump_breaks(stage)
    ids = inverse_dynamics(character, animation, g, breaks, inertia)
    bw, up = ids["body_weight"], -g / np.linalg.norm(g)
    force = ids["root_force"] / bw
    vertical = force @ up
    horizontal = np.linalg.norm(force - vertical[:, None] * up, axis=-1)
    stance = stage != "air"
    judged = stance & (vertical >= CONTACT_FLOOR)  # at take-off |F_h| / F_v is 0 / 0
    spin = ids["angular_momentum"] - np.asarray(animation.angular_momentum, dtype=float)
    return dict(
        ids,
        breaks=breaks,
        stance=stance,
        error=np.linalg.norm(ids["root_force"] - grf, axis=-1) / bw,
        vertical=vertical,
        friction=np.where(judged, horizontal / np.where(judged, vertical, 1.0), np.nan),
        spin_error=np.linalg.norm(spin, axis=-1),
        impulse=_impulses(ids, grf, breaks, stage, g),
    )
