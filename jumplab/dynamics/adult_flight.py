"""The adult in the air: a free flight from the push's own take-off state (issue 11).

After take-off only gravity acts on the adult, so two things are fixed by the
take-off state :func:`~.adult_push.push` reached and by nothing else:

* the centre of mass follows the parabola ``c(t) = c0 + v0 t + g t^2 / 2``;
* the angular momentum about it, ``L = sum_j m_j (r_j - c) x (v_j - c') + sum_k dI_k a_k'``
  (point masses plus the segments' own spin, :meth:`~.adult_body.AdultChain.spin`),
  stays what it was at take-off.

The muscles move the joints (the thesis's in-air stage brings the legs forward for
the landing, 3.6.3): the ankle, knee and hip flexions go to the landing pose (knee
:data:`LAND_KNEE`, hip :data:`LAND_HIP`, ankle chosen by :func:`level_landing`), the
shoulders stop where they are: each take-off rate is braked to rest over
:data:`BRAKE_TIME` (sooner where the joint would overshoot its range), then a smoothstep
reaches the pose at :data:`TUCK_FRACTION` of the ballistic flight time ``2 v_y / g``.
What the muscles cannot choose is how the whole body turns: with the chain's
coordinates ``g = (phi, phi + d, phi + d - k, phi + d - k + h, s)`` (``d, k, h`` the
prescribed ankle, knee and hip flexions) the feet's world angle ``phi`` is free and
follows from ``L`` (linear in the rates): ``phi' = (L0 - L(g, g'_shape)) / L(g, w)``,
``w = (1, 1, 1, 1, 0)`` (RK4). :func:`level_landing` picks the ankle's landing
dorsiflexion by secant steps so that the soles arrive level. The translation of the
chain puts its CoM on the parabola. The work the muscles do in the air is what the
prescribed motion needs: the change of kinetic, potential and spring energy (no other
force acts); the tendons keep the energy they had at take-off.

The flight ends when the soles reach the ground (``y = ground``) while the CoM falls
(the instant found by bisection inside the step), or ends ``"failed"`` when another
joint touches first or a joint leaves its range of motion. Conventions: y up, the
character faces +z, gravity (0, -10, 0), SI units.
"""

from __future__ import annotations

import numpy as np

from ..errors import JumpError
from .adult_body import _C

__all__ = ["LAND_KNEE", "LAND_HIP", "TUCK_FRACTION", "AdultFlight", "fly", "com_state"]

#: Knee and hip flexion the legs are brought to for the landing, rad (ours: feet ahead of
#: the CoM at touch-down, inside the adult's ranges of motion).
LAND_KNEE = np.radians(40.0)
LAND_HIP = np.radians(15.0)
#: Fraction of the ballistic flight time ``2 v_y / g`` over which the legs come forward.
TUCK_FRACTION = 0.6
#: The joints' take-off rates are braked to rest over this time, s (their overshoot is
#: ``v0 BRAKE_TIME / 2``), before they blend to the landing pose.
BRAKE_TIME = 0.03
#: Braking stops this far inside a joint's range, rad; and takes at least MIN_BRAKE s.
LIMIT_MARGIN = np.radians(1.0)
MIN_BRAKE = 0.005
#: Feet within this angle of level at touch-down count as flat, rad.
LEVEL = np.radians(1.0)
#: Bisection steps that find the touch-down instant inside the last step.
TOUCH_ITERATIONS = 12


def com_state(chain, g, gd):
    """CoM (2: y, z) m, its velocity (2) m/s, angular momentum about it (x) kg m^2/s and the
    kinetic energy (J) of the chain at ``g``, ``gd`` (5,) with its toe at rest."""
    yz, q, _ = chain.kinematics(np.asarray(g, float)[None], np.zeros((1, 5)))
    vel = chain.velocities(q, np.asarray(gd, float)[None])[0]
    m = chain.point_masses
    c, vc = m @ yz[0] / chain.mass, m @ vel / chain.mass
    r, u = yz[0] - c, vel - vc
    spin = chain.spin(np.asarray(gd, float)[None])[0]
    lx = float(m @ (r[:, 0] * u[:, 1] - r[:, 1] * u[:, 0]) + spin)
    rates = np.asarray(gd, float) @ _C.T
    ke = 0.5 * float(np.einsum("ja,ja,j->", vel, vel, m)) + 0.5 * float(
        (rates * rates) @ chain.spin_inertia
    )
    return c, vc, lx, ke


def _blend(x0, v0, x1, brake, t, dur):
    """Brake the take-off rate ``v0`` to 0 over ``brake`` s (constant deceleration), then a
    smoothstep to ``x1`` ending at ``dur`` s; held after. Value and rate at ``t``."""
    xb = x0 + 0.5 * v0 * brake
    if t < brake:
        return x0 + v0 * (t - 0.5 * t * t / brake), v0 * (1.0 - t / brake)
    if t >= dur:
        return x1, 0.0
    u = (t - brake) / (dur - brake)
    return xb + (x1 - xb) * u * u * (3 - 2 * u), (x1 - xb) * 6 * u * (1 - u) / (dur - brake)


def _brake_times(chain, x0, v0):
    """Per prescribed joint (ankle, knee, hip), the time its take-off rate is braked over, s:
    at most :data:`BRAKE_TIME`, shorter where the joint would otherwise overshoot its range
    (stopping :data:`LIMIT_MARGIN` inside the limit it moves towards)."""
    out = np.full(3, BRAKE_TIME)
    for i, lim in enumerate(chain.flex_limits):
        edge = lim[1] - LIMIT_MARGIN if v0[i] > 0 else lim[0] + LIMIT_MARGIN
        room = max(abs(edge - x0[i]), 0.0)
        if abs(v0[i]) > 1e-9:
            out[i] = float(np.clip(2 * room / abs(v0[i]), MIN_BRAKE, BRAKE_TIME))
    return out


#: ``g = P x + phi w``: the prescribed (ankle, knee, hip, shoulder) and the feet's angle
#: ``phi``, the whole body's free turn.
_P = np.array([[0, 0, 0, 0], [1, 0, 0, 0], [1, -1, 0, 0], [1, -1, 1, 0], [0, 0, 0, 1.0]])
_W = np.array([1.0, 1, 1, 1, 0])


class AdultFlight:
    """The in-air motion of one adult from take-off coordinates ``g0``, rates ``gd0`` (5,).

    The joints' take-off rates are braked, then they blend to the landing pose
    (``ankle`` dorsiflexion, ``knee``, ``hip`` flexion, rad; the shoulders stop) by
    ``tuck`` s after take-off; :meth:`rate` gives the feet's angular rate ``phi'`` (the
    whole body's turn) that keeps the take-off angular momentum. ``toe``: the toes'
    forward offset, m, and speed, m/s, at take-off where they slid
    (:attr:`~.adult_result.AdultPush.toe_offset`; default at rest at the chain's toes).
    """

    def __init__(
        self,
        chain,
        g0,
        gd0,
        ankle=0.0,
        knee=LAND_KNEE,
        hip=LAND_HIP,
        tuck=None,
        shoulder=None,
        toe=(0.0, 0.0),
    ):
        self.chain = chain
        g0, gd0 = np.asarray(g0, float), np.asarray(gd0, float)
        self.c0, self.v0, self.l0, _ = com_state(chain, g0, gd0)
        # a uniform translation moves the CoM with it and leaves the spin about it alone
        self.c0, self.v0 = self.c0 + [0.0, toe[0]], self.v0 + [0.0, toe[1]]
        self.grav = float(chain.gravity[1])
        if self.v0[0] <= 0:
            raise JumpError(f"take-off CoM velocity must rise, got v_y = {self.v0[0]:.3f} m/s")
        tuck = TUCK_FRACTION * 2 * self.v0[0] / -self.grav if tuck is None else tuck
        x0, v0 = chain.flexion(g0), chain.flexion(gd0)
        self.brake = np.append(_brake_times(chain, x0, v0), BRAKE_TIME)
        self.tuck = max(tuck, 2 * BRAKE_TIME)
        self.start = (np.append(x0, g0[4]), np.append(v0, gd0[4]))
        arms = g0[4] if shoulder is None else shoulder
        self.target = np.array([ankle, knee, hip, arms])
        self.phi0 = float(g0[0])

    def shape(self, t):
        """Prescribed (ankle, knee, hip, shoulder) (4,) and rates at ``t`` s after take-off."""
        (x0, v0), x1 = self.start, self.target
        out = [_blend(*args, t, self.tuck) for args in zip(x0, v0, x1, self.brake)]
        return np.array([o[0] for o in out]), np.array([o[1] for o in out])

    def coordinates(self, t, phi, rate=0.0):
        """``g`` and ``g'`` (5,) at ``t`` with the feet at angle ``phi`` turning at ``rate``."""
        x, xd = self.shape(t)
        return _P @ x + phi * _W, _P @ xd + rate * _W

    def rate(self, t, phi):
        """``phi'`` (rad/s) that keeps the take-off angular momentum at ``t``."""
        g, gd = self.coordinates(t, phi)
        _, _, l_shape, _ = com_state(self.chain, g, gd)
        _, _, l_turn, _ = com_state(self.chain, g, _W)
        return (self.l0 - l_shape) / l_turn

    def step(self, t, free, h):
        """One RK4 step of the feet's angle ``free`` over ``h`` s from ``t``."""
        k1 = self.rate(t, free)
        k2 = self.rate(t + h / 2, free + h / 2 * k1)
        k3 = self.rate(t + h / 2, free + h / 2 * k2)
        k4 = self.rate(t + h, free + h * k3)
        return free + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)

    def frame(self, t, free):
        """Everything one instant of the flight is: dict of ``g``, ``gd``, ``offset`` (the
        chain's translation, 2: y, z), ``offset_rate``, ``com``, ``vcom``, ``L``, ``kinetic``."""
        g, gd = self.coordinates(t, free, self.rate(t, free))
        c, vc, lx, ke_rel = com_state(self.chain, g, gd)
        com = self.c0 + self.v0 * t + 0.5 * np.array([self.grav, 0.0]) * t * t
        vcom = self.v0 + np.array([self.grav, 0.0]) * t
        off, off_rate = com - c, vcom - vc
        # the chain's kinetic energy with its toe moving at off_rate: cross term and shift
        ke = ke_rel + 0.5 * chain_mass(self.chain) * (vcom @ vcom - vc @ vc)
        return {
            "t": t,
            "g": g,
            "gd": gd,
            "offset": off,
            "offset_rate": off_rate,
            "com": com,
            "vcom": vcom,
            "L": lx,
            "kinetic": ke,
        }


def chain_mass(chain) -> float:
    """Total mass of the chain's points, kg."""
    return float(chain.point_masses.sum())


def _feet_gap(chain, fr, ground):
    """Height of the lowest sole point (toe, heel) above ``ground`` and of the lowest other
    joint, m, with that joint's name."""
    pos = chain.positions(fr["g"])[..., 1:] + fr["offset"]
    names = chain.skeleton.names
    feet = [i for i, n in enumerate(names) if n.split("_")[0] in ("toe", "heel", "sole")]
    rest = [i for i in range(len(names)) if i not in feet]
    other = int(np.argmin(pos[rest, 0]))
    return pos[feet, 0].min() - ground, pos[rest[other], 0] - ground, names[rest[other]]


def fly(chain, g0, gd0, ground=0.0, dt=1e-3, t_max=2.0, **pose):
    """Fly the adult from take-off (``g0``, ``gd0``, toe at rest) until the soles touch ``ground``.

    Returns ``(frames, status, reason)``: ``frames`` the list of :meth:`AdultFlight.frame`
    dicts every ``dt`` from take-off (t = 0) to the touch-down instant (last frame);
    ``status`` ``"touchdown"`` or ``"failed"``. ``pose``: ``ankle``, ``knee``, ``hip``,
    ``tuck``, ``toe`` of :class:`AdultFlight`.
    """
    fl = AdultFlight(chain, g0, gd0, **pose)
    phi, t = fl.phi0, 0.0
    frames = [fl.frame(0.0, phi)]
    for _ in range(int(np.ceil(t_max / dt))):
        nxt = fl.step(t, phi, dt)
        fr = fl.frame(t + dt, nxt)
        end = _judge(chain, fr, ground, t + dt)
        if end == "touchdown":
            frames.append(_touchdown(chain, fl, t, phi, dt, ground))
            return frames, "touchdown", ""
        frames.append(fr)
        if end:
            return frames, "failed", end
        t, phi = t + dt, nxt
    return frames, "failed", f"in air: no touch-down within {t_max:g} s"


def level_landing(chain, g0, gd0, ground=0.0, dt=1e-3, iterations=5, **pose):
    """The flight whose feet touch down level: the landing's ankle dorsiflexion found by
    secant steps on the feet's angle at touch-down (the body's turn is fixed by the
    take-off's angular momentum; only the ankle decides where the soles point), within the
    ankle's range. Returns :func:`fly`'s ``(frames, status, reason)`` of the last try."""
    lo, hi = chain.flex_limits[0] + [LIMIT_MARGIN, -LIMIT_MARGIN]
    a, out = 0.0, None
    prev = None
    for _ in range(int(iterations)):
        out = fly(chain, g0, gd0, ground, dt, ankle=a, **pose)
        phi = float(out[0][-1]["g"][0])
        if out[1] != "touchdown" or abs(phi) < LEVEL:
            break
        # phi = sigma - ankle at touch-down: dorsiflexing the ankle by d tilts the toes up by
        # about d, so the first step is phi itself; then secant
        step = phi if prev is None or prev[1] == phi else -phi * (a - prev[0]) / (phi - prev[1])
        prev, a = (a, phi), float(np.clip(a + step, lo, hi))
        if prev[0] == a:
            break
    return out


def _judge(chain, fr, ground, t) -> str:
    """``"touchdown"``, why the flight fails at frame ``fr``, or ``""``."""
    gap, other, name = _feet_gap(chain, fr, ground)
    if other < 0 and other < gap:
        return f"in air: the {name} touched the ground before the feet, {t:.3f} s after take-off"
    if gap <= 0 and fr["vcom"][0] < 0:
        return "touchdown"
    bad = _outside(chain, fr["g"])
    return f"in air, {t:.3f} s after take-off: {bad}" if bad else ""


def _touchdown(chain, fl, t, free, dt, ground):
    """The flight's frame at the instant the soles reach the ground inside ``(t, t + dt]``."""
    lo, hi = 0.0, dt
    for _ in range(TOUCH_ITERATIONS):
        mid = 0.5 * (lo + hi)
        gap, _, _ = _feet_gap(chain, fl.frame(t + mid, fl.step(t, free, mid)), ground)
        lo, hi = (mid, hi) if gap > 0 else (lo, mid)
    return fl.frame(t + hi, fl.step(t, free, hi))


def _outside(chain, g) -> str:
    """Which joint flexion (ankle, knee, hip) is outside the adult's range, or ``""``."""
    f = chain.flexion(g)
    lim = chain.flex_limits
    for name, v, (lo, hi) in zip(("ankle", "knee", "hip"), f, lim):
        if not lo - 1e-9 <= v <= hi + 1e-9:
            return (
                f"the {name} flexion {np.degrees(v):.1f} deg leaves its range "
                f"[{np.degrees(lo):.0f}, {np.degrees(hi):.0f}] deg"
            )
    return ""
