"""Active leg muscles: Hill-type joint torque generators with a series tendon (issue 11).

The thesis's muscles are springs (section 3.2.2): they only return the energy the
windup put in. A person's extensors also *do work*. Here each leg joint (hip, knee,
ankle) gets one extensor torque generator, the joint-space form of A. V. Hill's
muscle (a contractile element, CE, in series with an elastic tendon, SE):

* **torque-angle**: ``f_a = cos(pi/2 (phi - phi_opt) / w)`` inside ``|phi - phi_opt| <
  w`` and 0 outside: the cosine of D. E. Anderson, M. L. Madigan and M. A. Nussbaum,
  "Maximum voluntary joint torque as a function of joint angle and angular velocity:
  model development and application to the lower limb", *J. Biomech.* 40:3105-3113,
  2007 (their ``cos(C2 (theta - C3))``: ``phi_opt = C3``, ``w = pi / (2 C2)``);
* **torque-velocity**: Hill's hyperbola for shortening (extension velocity
  ``omega > 0``), ``f_v = (1 - omega / omega_max) / (1 + omega / (A omega_max))``,
  zero at ``omega_max``, with the curvature ``A = a / F0 = 0.25`` (A. V. Hill, "The
  heat of shortening and the dynamic constants of muscle", *Proc. R. Soc. B*
  126:136-195, 1938; D. G. Thelen, *J. Biomech. Eng.* 125:70-77, 2003: 0.25). Anderson
  et al.'s velocity factor is the same hyperbola written through C4 (the velocity at
  75 % of the isometric torque) and C5 (at 50 %); fitted to dynamometer speeds far
  below a jump's, its own extrapolation is nearly linear for the hip (zero at 6.5
  rad/s) and never reaches zero for the ankle. We keep their half-torque velocity C5
  and Hill's curvature, which fixes ``omega_max = 6 C5`` (hip 19.1, knee 23.7, ankle
  21.3 rad/s for young men); at C4 this gives 0.69 / 0.75 / 0.81 of isometric where
  Anderson et al. have 0.75. For lengthening a hyperbola rising to the eccentric
  plateau ``F_len = 1.4`` (Thelen 2003; measured plateaus are 1.3-1.8 times
  isometric), joined to the concentric branch with a continuous slope;
* **activation**: ``da/dt = (u - a) / tau`` with ``tau = 15 ms`` while rising and
  ``50 ms`` while falling (Thelen 2003; OpenSim's defaults), integrated exactly per
  step (the excitation is held within a step);
* **tendon** (the series elastic element, SE): a linear torsional spring ``tau = k_t
  max(delta, 0)``, stretched by ``delta = phi - phi_ce`` (the joint's flexion beyond
  the CE's), with ``k_t = T0 / delta_0``; ``delta_0`` is the SE's angular stretch at
  peak isometric torque: a strain at T0 times a tendon slack length over a moment
  arm (orders of S. L. Delp et al., *IEEE Trans. Biomed. Eng.* 37:757-767, 1990:
  0.15 / 0.06 hip, 0.15 / 0.04 knee, 0.27 / 0.05 ankle). The strain is
  :data:`TENDON_STRAIN` = 8 %: a joint's series elasticity is all the tissue in
  series with the fibres, tendon *and* aponeurosis, and measured in vivo (ultrasound)
  at maximal isometric force the human vastus lateralis tendon + aponeurosis
  stretches 8 +- 1 % (S. Stafilidis et al., *Eur. J. Appl. Physiol.* 94:317-322, 2005;
  patellar tendon regions 3.7-7.9 %, S. J. Pearson et al., *Med. Sci. Sports Exerc.*
  46:1343-1351, 2014). F. E. Zajac's 3.3 % ("Muscle and tendon: properties, models,
  scaling, and application to biomechanics and motor control", *Crit. Rev. Biomed.
  Eng.* 17:359-411, 1989) is the isolated free tendon's (``tendon_strain=0.033`` in
  :func:`extensors`). The same 8 % is used at the hip and ankle (no whole-SE value
  for them is cited here), on the tendon slack lengths alone, which leaves the
  aponeurosis's own length out: Stafilidis et al. measured 27 mm of stretch at the
  vastus lateralis where 8 % of our 0.15 m gives 12 mm. The SE stores ``k_t delta^2
  / 2`` and returns it: the thesis's spring, in series (a catapult: it is stretched
  while the joint is slow and recoils as the joint speeds up, so the joint turns
  faster than the contractile element shortens).

**Peak isometric torques** are Anderson et al.'s (2007) Table 3, young adults (18-25
years; active undergraduates), one leg: ``T0 = C1 m g h`` with body mass ``m``, ``g =
9.81`` m/s^2 and stature ``h`` (their normalisation). Men: hip extension C1 = 0.161,
knee extension 0.163, ankle plantarflexion 0.095, i.e. 202, 204 and 119 N m for de
Leva's 73 kg at 1.75 m; women: 0.181, 0.159, 0.104 (their own rows: no female/male
ratio is applied). Angles of peak torque C3 = 0.932 rad (53 deg hip flexion), 1.133
rad (65 deg knee flexion), 0.408 rad (23 deg dorsiflexion) for men and 1.242, 1.274,
0.424 rad for women; Anderson et al.'s joint angles are 0 in the anatomical position
with flexion (dorsiflexion) positive. The numbers are read from the transcription of
Table 3 in RBDL's muscle addon (``Millard2016TorqueMuscle.cc``,
``Anderson2007Table3Mean``), where they are used the same way. :data:`ANDERSON_2007`
holds them.

**Flexors.** The same table's flexion rows (:data:`ANDERSON_2007_FLEXION`: hip flexion
C1 = 0.113, knee flexion 0.087, ankle dorsiflexion 0.033 for young men, i.e. 142, 109 and
41 N m for the 73 kg man) give the flexors' largest torque, :func:`flexor_capacity`
(tendon rigid, full activation, Hill's hyperbola through their C5). The push does not use
them (a jump's push is the extensors'); the landing does (:mod:`jumplab.dynamics.
adult_landing`).

Conventions: ``phi`` is the joint's *flexion* in rad (0 standing straight; for the
ankle, dorsiflexion); ``omega`` is the *extension* velocity in rad/s (``-dphi/dt``,
positive while the muscle shortens); torques are extension torques in N m; power
``tau omega`` in W is what the muscle-tendon unit delivers to the skeleton. Every
function is vectorized over a leading batch; the last axis runs over the muscles.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import JumpError, check_finite, check_in_range, real

__all__ = [
    "HillMuscle",
    "HillMuscles",
    "HillState",
    "ANDERSON_2007",
    "ANDERSON_2007_FLEXION",
    "flexor_capacity",
    "extensor_parameters",
    "TAU_ACTIVATION",
    "TAU_DEACTIVATION",
    "torque_angle",
    "torque_velocity",
    "velocity_for_force",
    "activate",
    "extensors",
]

#: Activation and deactivation time constants, s (Thelen 2003).
TAU_ACTIVATION = 0.015
TAU_DEACTIVATION = 0.050
#: Hill's curvature a / F0 and the eccentric plateau F_len / F0 (Thelen 2003).
CURVATURE = 0.25
ECCENTRIC = 1.4
#: Series-elastic (tendon + aponeurosis) strain at peak isometric force, in vivo
#: (Stafilidis et al. 2005; module docstring). Zajac's (1989) free tendon: 0.033.
TENDON_STRAIN = 0.08
#: Fastest CE lengthening the implicit tendon step resolves, in units of omega_max.
_MAX_LENGTHENING = 50.0
#: Bisection steps of the implicit tendon step (bracket / 2^46: below 1e-10 rad/s).
_BISECT = 46
#: Longest sub-step of :meth:`HillMuscles.step`, s.
MAX_SUBSTEP = 0.002


def torque_angle(phi, optimum, width) -> np.ndarray:
    """Active torque-angle factor in [0, 1]: ``cos(pi/2 (phi - opt) / w)``, 0 beyond ``w``.

    Anderson et al.'s (2007) cosine: 1 at ``optimum`` (rad), 0 at ``optimum +- width``
    (rad) and outside.
    """
    p = check_finite("phi", phi)
    x = (p - optimum) / width
    return np.where(np.abs(x) < 1.0, np.cos(0.5 * np.pi * np.clip(x, -1.0, 1.0)), 0.0)


def _slope_match(omega_max, eccentric, curvature):
    # the lengthening branch's velocity scale that makes df/domega continuous at 0
    return (eccentric - 1.0) * curvature * omega_max / (1.0 + curvature)


def torque_velocity(omega, omega_max, eccentric=ECCENTRIC, curvature=CURVATURE) -> np.ndarray:
    """Hill's torque-velocity factor: 1 isometric, 0 at ``omega_max``, -> ``eccentric`` lengthening.

    Parameters
    ----------
    omega : array_like
        Extension (shortening) velocity, rad/s; negative while lengthening.
    omega_max : float or array_like
        Fastest shortening, rad/s.
    """
    w = check_finite("omega", omega)
    x = np.clip(w / omega_max, 0.0, 1.0)
    concentric = (1.0 - x) / (1.0 + x / curvature)
    u = np.maximum(-w, 0.0)
    c = _slope_match(omega_max, eccentric, curvature)
    lengthening = (eccentric * u + c) / (u + c)
    return np.where(w >= 0, concentric, lengthening)


def velocity_for_force(f, omega_max, eccentric=ECCENTRIC, curvature=CURVATURE) -> np.ndarray:
    """Inverse of :func:`torque_velocity`: the CE velocity (rad/s) giving the factor ``f``.

    ``f <= 0`` gives ``omega_max``; ``f >= eccentric`` gives unbounded lengthening,
    returned as ``-inf``.
    """
    f = np.asarray(f, dtype=float)
    fc = np.clip(f, 0.0, 1.0)
    concentric = omega_max * (1.0 - fc) / (1.0 + fc / curvature)
    c = _slope_match(omega_max, eccentric, curvature)
    fe = np.clip(f, 1.0, eccentric)
    with np.errstate(divide="ignore"):
        lengthening = -c * (fe - 1.0) / (eccentric - fe)
    return np.where(f <= 1.0, concentric, lengthening)


def activate(a, u, dt, tau_act=TAU_ACTIVATION, tau_deact=TAU_DEACTIVATION) -> np.ndarray:
    """Activation after ``dt`` s of excitation ``u`` (both in [0, 1]), first order, exact.

    ``tau_act`` while rising (u > a), ``tau_deact`` while falling.
    """
    a = check_in_range("activation", a, 0.0, 1.0)
    u = check_in_range("excitation", u, 0.0, 1.0)
    tau = np.where(u > a, tau_act, tau_deact)
    return u + (a - u) * np.exp(-np.asarray(dt, dtype=float) / tau)


@dataclass(frozen=True)
class HillMuscle:
    """One joint's extensor torque generator (module docstring for sources).

    Parameters
    ----------
    name : str
        The joint it acts on, e.g. ``"knee_l"``.
    t0 : float
        Peak isometric torque, N m, > 0.
    optimum : float
        Flexion angle of peak torque, rad.
    width : float
        Half-width of the torque-angle cosine (optimum to zero torque), rad, > 0.
    omega_max : float
        Fastest extension, rad/s, > 0.
    tendon_stretch : float
        Tendon stretch at ``t0``, rad, > 0 (so ``k_t = t0 / tendon_stretch``).
    eccentric, curvature : float
        Eccentric plateau (> 1) and Hill's a / F0 (> 0).
    """

    name: str
    t0: float
    optimum: float
    width: float
    omega_max: float
    tendon_stretch: float
    eccentric: float = ECCENTRIC
    curvature: float = CURVATURE

    def __post_init__(self):
        for field, lo, hi in (
            ("t0", 0.0, 1e5),
            ("width", 0.0, 10.0),
            ("omega_max", 0.0, 1e3),
            ("tendon_stretch", 0.0, 10.0),
            ("curvature", 0.0, 10.0),
        ):
            real(f"{field} of {self.name}", getattr(self, field), lo, hi, low_open=True)
        real(f"eccentric of {self.name}", self.eccentric, 1.0, 3.0, low_open=True)
        real(f"optimum of {self.name}", self.optimum, -np.pi, np.pi)

    @property
    def tendon_k(self) -> float:
        """Tendon stiffness k_t, N m / rad."""
        return self.t0 / self.tendon_stretch


#: Anderson, Madigan & Nussbaum (2007), Table 3, young adults (18-25 y), extension
#: (plantarflexion) rows: sex -> joint -> (C1, C2 1/rad, C3 rad, C4 rad/s, C5 rad/s).
#: Peak torque C1 m g h; torque-angle cos(C2 (theta - C3)); C4, C5 the velocities at
#: 75 % and 50 % of the isometric torque.
ANDERSON_2007 = {
    "male": {
        "hip": (0.161, 0.958, 0.932, 1.578, 3.190),
        "knee": (0.163, 1.258, 1.133, 1.517, 3.952),
        "ankle": (0.095, 1.391, 0.408, 0.987, 3.558),
    },
    "female": {
        "hip": (0.181, 0.697, 1.242, 1.567, 3.164),
        "knee": (0.159, 1.187, 1.274, 1.393, 3.623),
        "ankle": (0.104, 1.399, 0.424, 0.862, 3.109),
    },
}
#: The same table's flexion (dorsiflexion) rows, young adults: hip flexion, knee flexion
#: and ankle dorsiflexion, same columns; C3 is the flexion of peak *flexion* torque (the
#: hip flexors peak with the hip 12 deg extended, the dorsiflexors with the ankle 11 deg
#: plantarflexed). For the 73 kg, 1.75 m man: 142, 109 and 41 N m per leg.
ANDERSON_2007_FLEXION = {
    "male": {
        "hip": (0.113, 0.738, -0.214, 2.095, 4.267),
        "knee": (0.087, 0.869, 0.522, 2.008, 5.233),
        "ankle": (0.033, 1.51, -0.187, 0.699, 1.94),
    },
    "female": {
        "hip": (0.127, 0.65, -0.35, 2.136, 4.349),
        "knee": (0.08, 0.873, 0.635, 1.698, 4.412),
        "ankle": (0.027, 1.079, -0.302, 0.864, 2.399),
    },
}
#: Gravity in Anderson et al.'s normalisation T0 = C1 m g h, m/s^2.
ANDERSON_G = 9.81
#: Reference subjects (de Leva 1996): sex -> (mass kg, stature m).
REFERENCE = {"male": (73.0, 1.75), "female": (61.99, 1.735)}
#: Series-elastic length over moment arm (m / m): times a strain at T0, the stretch (rad).
TENDON_LEVER = {"hip": 0.15 / 0.06, "knee": 0.15 / 0.04, "ankle": 0.27 / 0.05}
#: Tendon stretch at T0, rad: TENDON_STRAIN x slack length / moment arm (m / m).
TENDON_STRETCH = {j: TENDON_STRAIN * lever for j, lever in TENDON_LEVER.items()}
EXTENSOR_FIELDS = ("t0", "optimum", "width", "omega_max", "tendon_stretch")


def extensor_parameters(joint, sex="male", mass=None, height=None, tendon_strain=None) -> dict:
    """One joint's :class:`HillMuscle` fields from :data:`ANDERSON_2007` (module docstring).

    ``t0 = C1 m g h``, ``optimum = C3``, ``width = pi / (2 C2)``, ``omega_max = 6 C5``
    (Hill's curvature 0.25 through Anderson et al.'s half-torque velocity);
    ``tendon_strain`` (default :data:`TENDON_STRAIN`) the series element's strain at T0.
    """
    c1, c2, c3, _c4, c5 = ANDERSON_2007[sex][joint]
    m0, h0 = REFERENCE[sex]
    m = m0 if mass is None else mass
    h = h0 if height is None else height
    return {
        "t0": c1 * m * ANDERSON_G * h,
        "optimum": c3,
        "width": 0.5 * np.pi / c2,
        # f_v(C5) = 1/2 on Hill's hyperbola: omega_max = C5 (2 + 1 / A)
        "omega_max": c5 * (2.0 + 1.0 / CURVATURE),
        "tendon_stretch": (
            TENDON_STRETCH[joint] if tendon_strain is None else tendon_strain * TENDON_LEVER[joint]
        ),
    }


def flexor_capacity(extensors_, phi, omega) -> np.ndarray:
    """Largest flexion torque (..., M) N m, >= 0, of the flexors matching ``extensors_``.

    The flexors (hip flexors, hamstrings as knee flexors, ankle dorsiflexors) of
    :data:`ANDERSON_2007_FLEXION` at full activation, tendon taken rigid: ``T0 f_a(phi)
    f_v(-omega)`` with ``T0 = C1 m g h`` times the extensors' strength. The sex, mass,
    height and strength are those the extensors were made with: the sex is the row whose
    extension optimum the extensors have, ``m g h x strength`` their hip ``T0 / C1``.

    Parameters
    ----------
    extensors_ : HillMuscles
        From :func:`extensors` (the names say the joint: ``"hip_l"`` ...).
    phi : array_like, (..., M)
        Joint flexion, rad.
    omega : array_like, (..., M)
        Extension velocity, rad/s (the flexors shorten while it is negative).
    """
    joints = [m.name.split("_")[0] for m in extensors_.muscles]
    hip = extensors_.muscles[joints.index("hip")]
    sex = min(ANDERSON_2007, key=lambda s: abs(ANDERSON_2007[s]["hip"][2] - hip.optimum))
    mgh = hip.t0 / ANDERSON_2007[sex]["hip"][0]
    rows = np.array([ANDERSON_2007_FLEXION[sex][j] for j in joints])
    t0 = rows[:, 0] * mgh
    width, wmax = 0.5 * np.pi / rows[:, 1], rows[:, 4] * (2.0 + 1.0 / CURVATURE)
    fa = torque_angle(phi, rows[:, 2], width)
    return t0 * fa * torque_velocity(-np.asarray(omega, dtype=float), wmax)


@dataclass
class HillState:
    """The state of M muscles over a batch: activation and the CE's flexion angle.

    Attributes
    ----------
    activation : ndarray, (..., M)
        In [0, 1].
    ce : ndarray, (..., M)
        Flexion of the contractile element, rad (the tendon's stretch is ``phi - ce``).
    """

    activation: np.ndarray
    ce: np.ndarray


@dataclass(frozen=True)
class HillMuscles:
    """The active extensors of a character, one :class:`HillMuscle` per leg joint.

    ``muscles`` are in the order of the character's springs (:data:`jumplab.character.
    MUSCLE_ORDER`: L hip, L knee, L ankle, R hip, R knee, R ankle).
    """

    muscles: tuple

    def _p(self, field):
        return np.array([getattr(m, field) for m in self.muscles])

    @property
    def names(self) -> tuple:
        """Joint names, (M,)."""
        return tuple(m.name for m in self.muscles)

    @property
    def t0(self) -> np.ndarray:
        """Peak isometric torques, N m, (M,)."""
        return self._p("t0")

    @property
    def tendon_k(self) -> np.ndarray:
        """Tendon stiffnesses, N m / rad, (M,)."""
        return self._p("t0") / self._p("tendon_stretch")

    def capacity(self, phi, activation) -> np.ndarray:
        """Isometric CE torque ``a T0 f_a(phi)``, N m, (..., M)."""
        return activation * self.t0 * torque_angle(phi, self._p("optimum"), self._p("width"))

    def torque(self, phi, omega, activation) -> np.ndarray:
        """CE torque ``a T0 f_a(phi) f_v(omega)`` in N m, (..., M) (tendon taken rigid).

        Parameters
        ----------
        phi : array_like, (..., M)
            Joint flexion, rad.
        omega : array_like, (..., M)
            Extension velocity, rad/s.
        activation : array_like, (..., M)
            In [0, 1].
        """
        a = check_in_range("activation", activation, 0.0, 1.0)
        fv = torque_velocity(
            omega, self._p("omega_max"), self._p("eccentric"), self._p("curvature")
        )
        return self.capacity(phi, a) * fv

    def tendon_energy(self, phi, state) -> np.ndarray:
        """Elastic energy of the tendons, ``k_t max(phi - ce, 0)^2 / 2``, J, (..., M)."""
        d = np.maximum(np.asarray(phi, dtype=float) - state.ce, 0.0)
        return 0.5 * self.tendon_k * d * d

    def rest(self, phi, batch=()) -> HillState:
        """Relaxed muscles at flexion ``phi`` (..., M): activation 0, tendons slack-taut."""
        p = np.asarray(phi, dtype=float)
        p = np.broadcast_to(p, tuple(batch) + p.shape[:-1] + (len(self.muscles),))
        return HillState(np.zeros(p.shape), p.copy())

    def _ce_velocity(self, delta0, dq, cap, h):
        """Implicit CE velocity over one sub-step: ``k_t max(delta', 0) = cap f_v(omega_ce)``.

        ``delta' = delta0 + omega_ce h - dq`` grows with omega_ce and ``cap f_v``
        falls, so the root is unique; a fixed number of bisections finds it.
        """
        k = self.tendon_k
        wmax, ecc, cur = self._p("omega_max"), self._p("eccentric"), self._p("curvature")
        lo = np.broadcast_to(-_MAX_LENGTHENING * wmax, delta0.shape).copy()
        hi = np.broadcast_to(wmax, delta0.shape).copy()
        for _ in range(_BISECT):
            mid = 0.5 * (lo + hi)
            g = k * np.maximum(delta0 + mid * h - dq, 0.0) - cap * torque_velocity(
                mid, wmax, ecc, cur
            )
            up = g > 0
            hi = np.where(up, mid, hi)
            lo = np.where(up, lo, mid)
        return 0.5 * (lo + hi)

    def step(self, state, phi0, phi1, excitation, dt, substep=MAX_SUBSTEP):
        """Advance the muscles over one step while the joints move from ``phi0`` to ``phi1``.

        The joint flexion moves linearly within the step; the step is cut into equal
        sub-steps of at most :data:`MAX_SUBSTEP`. Each sub-step advances the
        activation exactly and solves the CE-tendon equilibrium implicitly (stable at
        any activation). The joint's work is summed with the trapezoid rule on the exact
        angle increments; the contractile element pulls with the tendon's force, so
        its work is the tendon's energy change plus the joint's work, and ``ce_work -
        joint_work`` equals the change of tendon energy to rounding, slack or taut.

        Parameters
        ----------
        state : HillState
        phi0, phi1 : array_like, (..., M)
            Joint flexion at the start and end of the step, rad.
        excitation : array_like, (..., M)
            Neural excitation u in [0, 1], held over the step.
        dt : float or array_like (...,)
            s, > 0; an array gives each member of the batch its own step.
        substep : float
            Longest sub-step, s (default :data:`MAX_SUBSTEP`). The implicit step is
            first order: the contractile element relaxes against its tendon in about a
            millisecond, so accurate dynamics want sub-steps well below that.

        Returns
        -------
        state : HillState
            At the end of the step.
        out : dict
            ``torque`` (..., M) N m at the end; ``joint_work`` (work the muscles did
            on the skeleton, ``integral tau omega dt``), ``ce_work`` (work of the
            contractile elements) and ``tendon_energy`` (at the end), J.
        """
        h_total = np.asarray(dt, dtype=float)
        if h_total.ndim == 0:
            h_total = real("dt", dt, 0.0, 10.0, low_open=True, unit="s")
        elif not np.all((h_total > 0) & (h_total <= 10.0)):
            raise JumpError(f"dt must be in (0, 10] s, got {h_total.min()}..{h_total.max()}")
        n = int(np.ceil(np.max(h_total) / real("substep", substep, 0.0, 1.0, low_open=True) - 1e-9))
        h = h_total / n if np.ndim(h_total) == 0 else (h_total / n)[..., None]
        p0, p1 = check_finite("phi0", phi0), check_finite("phi1", phi1)
        u = check_in_range("excitation", excitation, 0.0, 1.0)
        a, ce = state.activation, state.ce
        k = self.tendon_k
        tau = k * np.maximum(p0 - ce, 0.0)
        w_joint = np.zeros(np.broadcast_shapes(p0.shape, ce.shape))
        w_ce = np.zeros_like(w_joint)
        for i in range(n):
            pa = p0 + (p1 - p0) * (i / n)
            pb = p0 + (p1 - p0) * ((i + 1) / n)
            a = activate(a, u, h)
            cap = self.capacity(ce, a)
            # extension angles q = -phi: dq = -(pb - pa); the tendon stretch is q_ce - q
            omega_ce = self._ce_velocity(pa - ce, pa - pb, cap, h)
            ce_new = ce - omega_ce * h
            tau_new = k * np.maximum(pb - ce_new, 0.0)
            mean = 0.5 * (tau + tau_new)
            dw = mean * (pa - pb)
            w_joint = w_joint + dw
            # the CE pulls with the tendon's force (massless junction), so its work is
            # exactly what the tendon stored plus what the joint received; a trapezoid
            # over the CE's displacement would miscount a slack tendon turning taut
            e0 = 0.5 * k * np.maximum(pa - ce, 0.0) ** 2
            w_ce = w_ce + 0.5 * k * np.maximum(pb - ce_new, 0.0) ** 2 - e0 + dw
            ce, tau = ce_new, tau_new
        new = HillState(a, ce)
        return new, {
            "torque": tau,
            "joint_work": w_joint,
            "ce_work": w_ce,
            "tendon_energy": self.tendon_energy(p1, new),
        }


def extensors(
    side_names=("l", "r"), sex="male", mass=None, height=None, strength=1.0, tendon_strain=None
) -> HillMuscles:
    """Hip, knee and ankle extensors of both legs (Anderson et al. 2007, module docstring).

    Parameters
    ----------
    sex : {"male", "female"}
        Which of Anderson et al.'s young-adult rows.
    mass : float, optional
        Body mass, kg, in [20, 200]; default the reference subject (73 kg male,
        61.99 kg female, de Leva 1996).
    height : float, optional
        Stature, m, in [1.0, 2.3]; default 1.75 m male, 1.735 m female. Peak torques
        scale as ``m g h`` (Anderson et al.'s normalisation).
    strength : float
        Multiplies every peak torque, in (0, 5]; 1 is Anderson et al.'s mean young
        adult (their standard deviations are 20-30 % of the means).
    tendon_strain : float, optional
        Strain of the series elastic element at T0, in (0, 0.2]; default
        :data:`TENDON_STRAIN` (8 %, in vivo tendon + aponeurosis; 0.033: Zajac's
        free tendon).
    """
    if sex not in REFERENCE:
        raise JumpError(f"sex must be 'male' or 'female', got {sex!r}")
    m = None if mass is None else real("mass", mass, 20.0, 200.0, unit="kg")
    h = None if height is None else real("height", height, 1.0, 2.3, unit="m")
    f = real("strength", strength, 0.0, 5.0, low_open=True)
    e = (
        None
        if tendon_strain is None
        else real("tendon_strain", tendon_strain, 0.0, 0.2, low_open=True)
    )
    muscles = []
    for s in side_names:
        for joint in ("hip", "knee", "ankle"):
            p = extensor_parameters(joint, sex, m, h, e)
            p["t0"] *= f
            muscles.append(HillMuscle(f"{joint}_{s}", **p))
    return HillMuscles(tuple(muscles))
