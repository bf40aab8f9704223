"""What the adult's push reached (:func:`jumplab.dynamics.adult_push.push`, issue 11)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["AdultPush"]


@dataclass
class AdultPush:
    """Outcome of :func:`push` for N candidates (NaN where a candidate never took off).

    Attributes
    ----------
    status : (N,) str
        ``"ground let go"`` or ``"legs extended"`` (took off); ``"fell"`` (centre of
        pressure behind the heels), ``"slipped"`` (friction beyond ``mu``), ``"limits"``
        (a joint outside its range), ``"collapsed"``, ``"timeout"`` or why the start
        pose cannot be held.
    time : (N,)
        Push duration from the release at ``t = 0`` to take-off, s.
    com, com_velocity, angular_momentum : (N, 3)
        At take-off: m, m/s, kg m^2/s about the CoM.
    g, gd : (N, 5)
        Chain coordinates and rates at take-off (or where the push failed).
    start_com : (N, 3)
        CoM of the start pose, m.
    peak_force : (N,)
        Largest vertical ground force, N.
    friction : (N,)
        Largest ``|F_z| / F_y`` (while ``F_y`` >= :data:`~.push.CONTACT_FLOOR` body weights).
    cop_margin : (N,)
        Least distance of the centre of pressure ahead of the heels while flat, m.
    dip : (N,)
        Depth of the countermovement: start CoM height minus the lowest, m.
    deepest : (N, 3)
        Flexions (ankle, knee, hip) at the lowest CoM, rad; ``t_deepest`` (N,) s.
    reversal : (N, 3)
        Time of each joint's greatest flexion (where it starts to extend), s.
    heel_time : (N,)
        When the heels rose, s (NaN: never).
    ce_work : (N, 3)
        Work of the contractile elements, both legs, per joint (ankle, knee, hip), J.
    arm_work : (N,)
        Work of the shoulder muscles on the prescribed arms, J.
    mtu_work : (N,)
        ``integral tau omega dt`` of the leg muscles (tendon torque times joint
        extension rate), J.
    tendon_energy : (N,)
        Energy left in the tendons at take-off, J.
    muscle_work : (N,)
        ``ce_work.sum + arm_work``, J.
    ledger_error : (N,)
        Largest drift of the energy ledger over the push / the peak kinetic energy.
    history : list of dict or None
        Per step (with ``record``).
    peak_shoulder : (N,) or None
        Largest shoulder torque the prescribed arm swing needed, both arms, N m.
    toe_offset, toe_rate : (N,) or None
        How far the toes slid forward, m, and their speed at take-off, m/s (0: held):
        as the push unloads the held toes can need more horizontal force than the
        friction cone gives below :data:`~.push.CONTACT_FLOOR`; from there they slide, the ground's
        force on the cone's edge (:meth:`~.adult_body.AdultChain.forward`).
    slip_time : (N,) or None
        End of the step in which the toes began to slide, s (NaN: never).
    slip_work : (N,) or None
        Work the sliding toes' friction dissipated (in the ledger's dissipated), J.
    """

    status: np.ndarray
    time: np.ndarray
    com: np.ndarray
    com_velocity: np.ndarray
    angular_momentum: np.ndarray
    g: np.ndarray
    gd: np.ndarray
    start_com: np.ndarray
    peak_force: np.ndarray
    friction: np.ndarray
    cop_margin: np.ndarray
    dip: np.ndarray
    deepest: np.ndarray
    t_deepest: np.ndarray
    reversal: np.ndarray
    heel_time: np.ndarray
    ce_work: np.ndarray
    arm_work: np.ndarray
    mtu_work: np.ndarray
    tendon_energy: np.ndarray
    muscle_work: np.ndarray
    ledger_error: np.ndarray
    history: list | None = None
    peak_shoulder: np.ndarray | None = None
    toe_offset: np.ndarray | None = None
    toe_rate: np.ndarray | None = None
    slip_time: np.ndarray | None = None
    slip_work: np.ndarray | None = None

    @property
    def took_off(self):
        """(N,) bool."""
        return np.isin(self.status, ("ground let go", "legs extended"))

    @property
    def angle(self):
        """Take-off angle of the CoM velocity above the horizontal, deg (N,)."""
        v = self.com_velocity
        return np.degrees(np.arctan2(v[:, 1], v[:, 2]))

    @property
    def speed(self):
        """Take-off speed, m/s (N,)."""
        return np.linalg.norm(self.com_velocity, axis=-1)


_SCALARS = ("time", "peak_force", "friction", "cop_margin", "dip", "t_deepest", "heel_time")
_SCALARS += ("arm_work", "mtu_work", "tendon_energy", "ledger_error", "muscle_work")
_SCALARS += ("peak_shoulder", "toe_offset", "toe_rate", "slip_time", "slip_work")
_VECTORS = {"com": 3, "com_velocity": 3, "angular_momentum": 3, "start_com": 3}
_VECTORS.update({"deepest": 3, "reversal": 3, "ce_work": 3, "g": 5, "gd": 5})
