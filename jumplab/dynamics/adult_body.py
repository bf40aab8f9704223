"""The planted adult in the sagittal plane: a serial chain from the toes (issue 11).

:class:`jumplab.dynamics.body.PlantedBody` moves the thesis body by its pelvis
position, the legs following by inverse kinematics; its active force acts on the
pelvis only and the heel rise and pelvis pitch carry no muscle. The adult's
muscles act on joints (:mod:`jumplab.hill`), and the plantarflexors are what lift
the heels, so the adult gets its own coordinates: both legs move together
(symmetric jump), and every joint of the skeleton is a point mass (thesis 3.3)
carried by a chain of segments rooted at the toe line,

    g = (phi, sigma, tau, psi, s)

the feet's heel rise ``phi`` (>= 0, about the toe line), the shanks' and thighs'
forward pitch ``sigma`` and ``tau`` (world angles about x: positive tips the
segment's top towards +z), the pelvis's pitch ``psi`` (the trunk rides on it with a
constant spine flexion ``spine``) and the shoulders' flexion ``s`` (both arms
together, elbows held at ``elbow`` flexion). The joint flexions are linear in ``g``:
ankle dorsiflexion ``sigma - phi``, knee flexion ``sigma - tau``, hip flexion ``psi -
tau``. Every point is ``x_j = toe + sum_k R(a_k) v_jk`` with segment angles ``a = C g
+ c0``, so Jacobians and velocity-product terms are exact (no differences):
``dx/da_k = R(a_k) perp(v_jk)`` and ``d^2x/da_k^2 = -R(a_k) v_jk``.

**Segment inertia.** The point masses put each de Leva segment's mass at its two end
joints (``1 - c`` and ``c`` of it), which gives the segment's centre of mass exactly
but a moment of inertia about it of ``m L^2 c (1 - c)``: 1.6 to 3.8 times de Leva's
``m (r L)^2`` for the thorax, thighs and shanks (a 73 kg adult's thorax: 1.16 against
0.55 kg m^2). A rigid segment's kinetic energy is ``m v_cm^2 / 2 + I_cm w^2 / 2``, so
adding ``dI = I_cm - m L^2 c (1 - c)`` for every piece rigid with a chain segment to
the mass matrix's segment-angle diagonal makes the chain's kinetic energy, momentum
and angular momentum those of rigid segments with de Leva's (1996) radii of gyration
(:attr:`AdultChain.spin_inertia`; ``segment_inertia=False`` keeps the point masses).

Lagrange's equations ``M g'' = sum_j m_j J_j^T (g_vec - b_j) - dE/dg + Q`` with the
thesis's springs ``E`` (their energy gradient by central differences) and the
muscles' generalized force ``Q = -B^T tau_ext`` (extension torques ``tau_ext`` of
both legs, ``B`` the flexion rows above). ``s`` is prescribed (its row gives the
shoulder torque the arm muscles supply); while the feet are flat ``phi`` is held by
the ground (its row gives the ground's moment about the toe line, which must stay
>= 0: the centre of pressure behind the toes), on the toes it is free.

Conventions as everywhere: y up, the character faces +z, gravity (0, -10, 0).
"""

from __future__ import annotations

import numpy as np

from ..errors import JumpError

__all__ = ["AdultChain", "FLEX_ROWS", "SEGMENTS", "PASSIVE_ANDERSON_1999"]

#: Segments of the chain, each turned by one angle ``a_k = C_k . g + c_k``.
SEGMENTS = ("foot", "shank", "thigh", "pelvis", "trunk", "upper_arm", "forearm")
#: Joint flexions ``B g`` (ankle dorsiflexion, knee flexion, hip flexion), rad.
FLEX_ROWS = np.array(
    [[-1.0, 1.0, 0.0, 0.0, 0.0], [0.0, 1.0, -1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 1.0, 0.0]]
)
#: Hill's / the springs' muscle order (hip, knee, ankle per leg) -> the chain's joints.
_TO_HILL = np.array([2, 1, 0, 2, 1, 0])
#: Joint-end stops (ours, not a study's): in the last STOP_MARGIN rad before each
#: flexion limit of ankle, knee and hip a linear passive torque rises to STOP_TORQUE
#: N m per leg at the limit (conservative: its energy is in the ledger's elastic).
STOP_MARGIN = np.radians(8.0)
STOP_TORQUE = 200.0
#: Passive joint moments of F. C. Anderson and M. G. Pandy ("A dynamic optimization
#: solution for vertical jumping in three dimensions", *Comput. Methods Biomech. Biomed.
#: Eng.* 2:201-231, 1999), one leg, as transcribed (``PassiveMomentsData.m``) in A.
#: Falisse et al.'s predictive-simulation code (*J. R. Soc. Interface* 16:20190402,
#: 2019): ``M(q) = k1 exp(k2 (q - th2)) + k3 exp(k4 (q - th1))`` N m in the direction
#: of increasing ``q`` (OpenSim's hip flexion, knee angle = minus the flexion, ankle
#: dorsiflexion, rad), per joint ``(k1, k2, k3, k4, th1, th2)`` (ankle, knee, hip). Their
#: damping ``-0.1 q'`` is left out (the ledger has no viscous term).
PASSIVE_ANDERSON_1999 = np.array(
    [
        [-2.03, 38.11, 0.18, -12.12, -0.74, 0.52],
        [-6.09, 33.94, 11.03, -11.33, -2.4, 0.13],
        [-2.44, 5.05, 1.51, -21.88, -0.6981, 1.81],
    ]
)
#: Sign of each OpenSim coordinate against our flexions (ankle, knee, hip).
_PASSIVE_SIGN = np.array([1.0, -1.0, 1.0])
#: Coordinates held by the ground (flat feet) or prescribed (arms): ``phi`` and ``s``.
PHI, SHOULDER = 0, 4

_C = np.array(
    [
        [1, 0, 0, 0, 0],
        [0, 1, 0, 0, 0],
        [0, 0, 1, 0, 0],
        [0, 0, 0, 1, 0],
        [0, 0, 0, 1, 0],
        [0, 0, 0, 1, -1],
        [0, 0, 0, 1, -1],
    ],
    dtype=float,
)


def _rot(a, v):
    """``R(a) v`` in the (y, z) plane: (..., K) angles, (J, K, 2) vectors -> (..., J, K, 2)."""
    c, s = np.cos(a)[..., None, :], np.sin(a)[..., None, :]
    y, z = v[..., 0], v[..., 1]
    return np.stack([c * y - s * z, s * y + c * z], -1)


def _chain_of(name):
    """The segments (and the joint pairs giving their vectors) from the toe to a joint."""
    side = name[-1] if name[-2:] in ("_l", "_r") else "l"
    t = f"toe_{side}"
    foot = {"toe": [], "heel": [("foot", t, f"heel_{side}")], "sole": [("foot", t, f"sole_{side}")]}
    legs = [("foot", t, f"ankle_{side}"), ("shank", f"ankle_{side}", f"knee_{side}")]
    legs += [("thigh", f"knee_{side}", f"hip_{side}")]
    base = name[:-2] if name[-2:] in ("_l", "_r") else name
    if base in foot:
        return foot[base]
    upto = {"ankle": 1, "knee": 2, "hip": 3}
    if base in upto:
        return legs[: upto[base]]
    pelvis = legs + [("pelvis", f"hip_{side}", name if base in ("ilium", "pelvis") else "spine")]
    if base in ("pelvis", "ilium", "spine"):
        return pelvis
    trunk = pelvis + [("trunk", "spine", name if base in ("neck", "head") else f"shoulder_{side}")]
    if base in ("neck", "head", "shoulder"):
        return trunk
    arm = trunk + [("upper_arm", f"shoulder_{side}", f"elbow_{side}")]
    if base == "elbow":
        return arm
    return arm + [("forearm", f"elbow_{side}", name)]


#: de Leva's pieces rigid with each chain segment (both sides; the elbow and wrist held).
_PIECES = {
    "foot": ("foot_l", "foot_r"),
    "shank": ("shank_l", "shank_r"),
    "thigh": ("thigh_l", "thigh_r"),
    "pelvis": ("pelvis",),
    "trunk": ("thorax", "head"),
    "upper_arm": ("upper_arm_l", "upper_arm_r"),
    "forearm": ("forearm_l", "forearm_r", "hand_l", "hand_r"),
}


def _spin_inertia(character):
    """Per chain segment (K,), kg m^2: de Leva's sagittal moment about each piece's CoM
    minus the one its two end point masses already carry, ``m L^2 c (1 - c)``."""
    segs = {s.name: s for s in character.segments}
    out = np.zeros(len(SEGMENTS))
    for k, name in enumerate(SEGMENTS):
        for piece in _PIECES[name]:
            s = segs[piece]
            out[k] += s.inertia[0] - s.mass * s.length**2 * s.com_fraction * (1 - s.com_fraction)
    return out


def _passive(f):
    """Anderson and Pandy's passive moments of both legs at flexions ``f`` (..., 3):
    their energy (..., 3) J and its gradient ``dE/df`` (..., 3) N m (the moment that
    resists the flexion is ``-dE/df``); ``E = -integral M dq``, exact."""
    k1, k2, k3, k4, th1, th2 = PASSIVE_ANDERSON_1999.T
    q = f * _PASSIVE_SIGN
    a, b = np.exp(k2 * (q - th2)), np.exp(k4 * (q - th1))
    energy = -(k1 / k2) * a - (k3 / k4) * b
    moment = k1 * a + k3 * b  # along +q
    return 2.0 * energy, -2.0 * moment * _PASSIVE_SIGN


def _solve(m, f, s_acc, toe):
    """``g''`` (N, 5) of ``m g'' = f + held`` with the shoulder's acceleration ``s_acc``
    prescribed and ``phi`` held (flat) or free (``toe``); and ``held`` (N, 5)."""
    acc = np.zeros_like(f)
    acc[:, SHOULDER] = s_acc
    toe = np.asarray(toe, dtype=bool)
    for mode, free in ((False, [1, 2, 3]), (True, [0, 1, 2, 3])):
        sel = toe == mode
        if not sel.any():
            continue
        mf = m[sel][:, free][:, :, free]
        rhs = f[sel][:, free] - m[sel][:, free, SHOULDER] * acc[sel, SHOULDER, None]
        acc[np.ix_(sel, free)] = np.linalg.solve(mf, rhs[..., None])[..., 0]
    return acc, np.einsum("nik,nk->ni", m, acc) - f


class AdultChain:
    """The adult with both feet planted, as a chain from the toes (module docstring).

    Parameters
    ----------
    character : Character
        With :attr:`Character.hill` (an :func:`jumplab.adult_character`).
    spine : float
        Constant spine flexion (forward lean of the upper trunk on the pelvis), rad.
    elbow : float
        Constant elbow flexion, rad, >= 0.
    gravity : 3 floats
        m/s^2.
    segment_inertia : bool
        Give the segments de Leva's moments of inertia (module docstring); False: the
        joints' point masses alone.
    passive : {"stops", "anderson1999"}
        The leg joints' passive moments: our linear end stops (:data:`STOP_TORQUE`), or
        Anderson and Pandy's (1999) measured exponentials
        (:data:`PASSIVE_ANDERSON_1999`) in their place.
    """

    def __init__(
        self,
        character,
        spine=0.0,
        elbow=0.0,
        gravity=(0.0, -10.0, 0.0),
        segment_inertia=True,
        passive="stops",
    ):
        if getattr(character, "hill", None) is None:
            raise JumpError("character must have active muscles (character.hill): an adult")
        sk = character.skeleton
        self.character, self.skeleton = character, sk
        self.spine, self.elbow = float(spine), float(elbow)
        self.gravity = np.asarray(gravity, dtype=float)
        self.masses, self.mass = sk.masses, sk.total_mass
        pos, _ = sk.forward_kinematics(sk.offsets[0], sk.rest_pose())
        self.rest = pos
        ix = sk.index
        self.toe = pos[ix["toe_l"], 1:].copy()
        self.heel = pos[ix["heel_l"], 1:].copy()
        self.c0 = np.array([0, 0, 0, 0, self.spine, self.spine, self.spine - self.elbow])
        v = np.zeros((len(sk), len(SEGMENTS), 2))
        for j, name in enumerate(sk.names):
            for seg, a, b in _chain_of(name):
                v[j, SEGMENTS.index(seg)] += pos[ix[b], 1:] - pos[ix[a], 1:]
        self.v = v
        # the dynamics needs one point per sagittal position: left and right joints share
        # theirs (symmetric jump), massless joints drop out
        base = [n[:-2] if n[-2:] in ("_l", "_r") else n for n in sk.names]
        keys = [b for i, b in enumerate(base) if b not in base[:i]]
        mass = np.array([sum(sk.masses[j] for j in range(len(sk)) if base[j] == b) for b in keys])
        first = [base.index(b) for b in keys]
        keep = mass > 0
        self.point_names = tuple(np.array(keys)[keep])
        self.point_masses = mass[keep]
        self.v_t = np.swapaxes(v[np.array(first)[keep]], 0, 1)  # (K, U, 2)
        self.sqrt_m = np.sqrt(self.point_masses)
        self.x_const = pos[:, 0]
        self.spring_kr2 = np.array([mu.k * mu.r**2 for mu in character.muscles])
        self.spin_inertia = _spin_inertia(character) if segment_inertia else np.zeros(len(_C))
        lim = sk.limits[[ix["ankle_l"], ix["knee_l"], ix["hip_l"]], 0]  # pitch (lo, hi)
        # flexions: dorsiflexion = -pitch, knee flexion = pitch, hip flexion = -pitch
        self.flex_limits = np.array([-lim[0, ::-1], lim[1], -lim[2, ::-1]])
        self.stop_k = 2 * STOP_TORQUE / STOP_MARGIN  # both legs
        # no stop as the knee straightens: the push ends there ("legs extended")
        self.stop_limits = self.flex_limits.copy()
        self.stop_limits[1, 0] = -np.inf
        if passive not in ("stops", "anderson1999"):
            raise JumpError(f"passive must be 'stops' or 'anderson1999', got {passive!r}")
        self.passive = passive

    def angles(self, g):
        """Segment angles ``a = C g + c0`` (..., 7), rad."""
        return np.asarray(g, dtype=float) @ _C.T + self.c0

    def positions(self, g):
        """Joint positions (..., J, 3), m, of coordinates ``g`` (..., 5)."""
        yz = self.toe + _rot(self.angles(g), self.v).sum(-2)
        x = np.broadcast_to(self.x_const, yz.shape[:-1])[..., None]
        return np.concatenate([x, yz], -1)

    def flexion(self, g):
        """(ankle dorsiflexion, knee flexion, hip flexion) (..., 3), rad."""
        return np.asarray(g, dtype=float) @ FLEX_ROWS.T

    def kinematics(self, g, gd):
        """The dynamics' points (:attr:`point_names`, U of them: left and right merged,
        massless joints left out): positions (N, U, 2 in yz), segment Jacobian ``dx/da``
        (N, K, U, 2) and velocity-product terms (N, U, 2); ``dx/dg = dx/da C``."""
        a = self.angles(g)
        ad = np.asarray(gd, dtype=float) @ _C.T
        c, s = np.cos(a)[:, :, None], np.sin(a)[:, :, None]  # (N, K, 1)
        vy, vz = self.v_t[..., 0], self.v_t[..., 1]  # (K, J)
        py, pz = c * vy - s * vz, s * vy + c * vz  # (N, K, J): R(a) v
        q = np.stack([-pz, py], -1)  # R(a) perp(v) = dR/da v
        w = (ad * ad)[:, :, None]
        bias = -np.stack([(py * w).sum(1), (pz * w).sum(1)], -1)
        yz = self.toe + np.stack([py.sum(1), pz.sum(1)], -1)
        return yz, q, bias

    @staticmethod
    def jacobian(q):
        """``dx/dg`` (N, J, 2, 5) from a segment Jacobian (N, K, J, 2)."""
        return np.einsum("nkja,ki->njai", q, _C)

    @staticmethod
    def velocities(q, gd):
        """Joint velocities (N, J, 2) of rates ``gd`` (N, 5)."""
        ad = np.asarray(gd, dtype=float) @ _C.T
        return np.einsum("nkja,nk->nja", q, ad)

    def elastic(self, g):
        """Elastic energy, J (...,): the thesis's six springs plus the joint-end stops.

        Each spring's bones meet at ``theta = pi - |flexion|`` in this planar chain, so
        ``k s^2 / 2`` with ``s = 2 r cos(theta / 2)`` is ``k r^2 (1 - cos f)`` (equal to
        :meth:`jumplab.Character.muscle_energy` of :meth:`positions`, tested). The stops
        (:data:`STOP_MARGIN`, :data:`STOP_TORQUE`) are ``k_s d^2 / 2`` in the last
        ``STOP_MARGIN`` before each limit of each leg joint (``d`` how far into it).
        """
        f = self.flexion(g)
        springs = np.sum(self.spring_kr2 * (1.0 - np.cos(f[..., _TO_HILL])), -1)
        if self.passive == "anderson1999":
            return springs + _passive(f)[0].sum(-1)
        d = self._into_stops(f)
        return springs + 0.5 * self.stop_k * np.sum(d * d, -1)

    def _into_stops(self, f):
        """Signed depth into the stops (..., 3): > 0 near the upper limit, < 0 the lower;
        both legs (the factor 2 is in :attr:`stop_k`)."""
        hi = np.maximum(f - (self.stop_limits[:, 1] - STOP_MARGIN), 0.0)
        lo = np.minimum(f - (self.stop_limits[:, 0] + STOP_MARGIN), 0.0)
        return hi + lo

    def elastic_gradient(self, g):
        """``dE/dg`` (N, 5), exact: ``sum_j (k_j r_j^2 sin f_j + k_s d_j) df_j/dg``."""
        f = self.flexion(g)
        per = self.spring_kr2 * np.sin(f[..., _TO_HILL])  # (N, 6), Hill order
        joints = per[..., :3][..., ::-1] + per[..., 3:][..., ::-1]
        if self.passive == "anderson1999":
            return (joints + _passive(f)[1]) @ FLEX_ROWS
        return (joints + self.stop_k * self._into_stops(f)) @ FLEX_ROWS

    def dynamics(self, g, gd):
        """Mass matrix (N, 5, 5) and the generalized forces of gravity, velocity products
        and springs (N, 5), plus the kinematics (``yz``, ``jac`` (segment), ``bias``).

        ``M = C^T W C`` with ``W_kl = sum_j m_j (dx_j/da_k . dx_j/da_l)`` (batched matmul)."""
        yz, q, bias = self.kinematics(g, gd)
        n = len(yz)
        a = (q * self.sqrt_m[:, None]).reshape(n, len(SEGMENTS), -1)  # (N, K, J*2)
        w = a @ np.swapaxes(a, 1, 2) + np.diag(self.spin_inertia)
        m = _C.T @ w @ _C
        grav = (self.gravity[1:] - bias) * self.sqrt_m[:, None]  # (N, J, 2)
        fk = (a @ grav.reshape(n, -1, 1))[..., 0]  # (N, K)
        f = fk @ _C - self.elastic_gradient(g)
        return {"M": m, "f": f, "yz": yz, "jac": q, "bias": bias}

    def forward(self, g, gd, s_acc, torques, toe, slide=None):
        """Accelerations ``g''`` (N, 5) under extension torques ``torques`` (N, 3) of both legs.

        ``s_acc`` (N,) the prescribed shoulder acceleration, rad/s^2; ``toe`` (N,) bool:
        on the toes (``phi`` free) or flat (``phi'' = 0``); ``slide`` (N,) optional: 0
        where the toes are held, ``kappa = mu sign(slip)`` where they slide (:meth:`_slide`).
        Returns the :meth:`dynamics` dict with ``acc`` (N, 5), ``held`` (N, 5): the
        generalized forces the prescribed rows need (``held[:, 0]`` the ground's moment
        about the toe line while flat, ``held[:, 4]`` the shoulder torque, N m), ``Q`` (N,
        5) the muscles', ``slide_acc`` (N,) the toes' forward acceleration, m/s^2,
        ``slide_fy`` (N,) the vertical ground force where they slide, N, and
        ``slide_kappa`` (N,) the friction applied (0 where that force would pull).
        """
        d = self.dynamics(g, gd)
        q = -np.asarray(torques, dtype=float) @ FLEX_ROWS
        f = d["f"] + q
        kappa = np.zeros(len(f)) if slide is None else np.asarray(slide, dtype=float)
        sliding = kappa != 0
        d["Q"], d["slide_acc"], d["slide_fy"] = q, np.zeros(len(f)), np.zeros(len(f))
        d["slide_kappa"] = kappa
        if not sliding.any():
            d["acc"], d["held"] = _solve(d["M"], f, s_acc, toe)
            return d
        for _ in range(2):
            m, fs, (b, cy, bz, wy) = self._slide(d, f, kappa, sliding)
            acc, held = _solve(m, fs, s_acc, toe)
            fy = np.einsum("nk,nk->n", cy, acc) + wy
            # no friction where the ground would pull (inside a push's last split step)
            pull = sliding & (fy < 0) & (kappa != 0)
            if not pull.any():
                break
            kappa = np.where(pull, 0.0, kappa)
        z = (-kappa * fy - np.einsum("nk,nk->n", b, acc) - bz) / self.mass
        d["acc"], d["held"] = acc, held
        d["slide_acc"], d["slide_fy"] = np.where(sliding, z, 0.0), np.where(sliding, fy, 0.0)
        d["slide_kappa"] = kappa
        return d

    def _slide(self, d, f, kappa, sliding):
        """The toes sliding forward under Coulomb friction: the chain's equations with the
        toes' forward position ``z`` eliminated (returns the mass matrix, the forces and the
        terms of ``z''``; rows not ``sliding`` unchanged).

        With ``x_j = toe + (0, z) + ...`` the rows of ``g`` gain ``b z''`` (``b = sum_j m_j
        dz_j/dg``, the velocity-product cross terms cancel: ``b`` is the gradient of ``m
        c_z``), the ``z`` row is ``m z'' + b . g'' + B_z = F_z`` (``B`` the points'
        velocity-product forces), and the ground gives ``F_z = -kappa F_y`` with ``F_y =
        c_y . g'' + B_y - m g_y``: the ground's horizontal force on the cone's edge, never
        more (the rest of what holding the toes would need is not applied); ``kappa = 0``
        where the ground pulls: sliding without friction."""
        jac = self.jacobian(d["jac"])  # (N, U, 2, 5)
        pm = self.point_masses
        cy, b = np.einsum("j,njai->nai", pm, jac).transpose(1, 0, 2)
        bias = np.einsum("j,nja->na", pm, d["bias"])
        wy = bias[:, 0] - self.mass * self.gravity[1]
        on = sliding[:, None] / self.mass
        k = kappa[:, None, None]
        m = d["M"] - (on[..., None] * b[:, :, None]) * (b[:, None, :] + k * cy[:, None, :])
        f = f + on * b * (bias[:, 1] + kappa * wy)[:, None]
        return m, f, (b, cy, bias[:, 1], wy)

    def accelerations(self, d):
        """Joint accelerations (N, J, 2 in yz) of a :meth:`forward` state (the ``gd`` it used
        is in the bias)."""
        return self.velocities(d["jac"], d["acc"]) + d["bias"]

    def ground(self, d, gd, toe_rate=None):
        """Ground force (N, 2: y, z) N, its moment about the toe line (N,) N m, the centre of
        pressure's z (N,) m (NaN where ``F_y <= 0``), CoM (N, 2) and its velocity (N, 2)
        in the chain's frame (its toes at :attr:`toe`); ``toe_rate`` (N,) m/s the toes'
        forward speed where they slide (``d["slide_acc"]`` their acceleration)."""
        acc = self.accelerations(d)
        if "slide_acc" in d:
            acc[..., 1] += d["slide_acc"][:, None]
        force = np.einsum("nja,j->na", acc - self.gravity[1:], self.point_masses)
        r = d["yz"] - self.toe
        ag = acc - self.gravity[1:]
        moment = np.einsum(
            "nj,j->n", r[..., 0] * ag[..., 1] - r[..., 1] * ag[..., 0], self.point_masses
        )
        moment = moment + (d["acc"] @ _C.T) @ self.spin_inertia
        fy = force[:, 0]
        cop = np.where(fy > 0, self.toe[1] - moment / np.where(fy > 0, fy, 1.0), np.nan)
        vel = self.velocities(d["jac"], gd)
        if toe_rate is not None:
            vel[..., 1] += np.asarray(toe_rate, dtype=float)[:, None]
        com = np.einsum("nja,j->na", d["yz"], self.point_masses) / self.mass
        vcom = np.einsum("nja,j->na", vel, self.point_masses) / self.mass
        out = {"force": force, "moment": moment, "cop_z": cop, "com": com, "vcom": vcom}
        spin = np.asarray(gd, dtype=float) @ _C.T
        out["kinetic"] = 0.5 * np.einsum("nja,nja,j->n", vel, vel, self.point_masses)
        out["kinetic"] = out["kinetic"] + 0.5 * (spin * spin) @ self.spin_inertia
        return out

    def spin(self, gd):
        """The segments' own angular momentum about their CoMs beyond the point masses',
        ``sum_k dI_k a_k'`` (N,) kg m^2/s (x, positive tips +y towards +z)."""
        return (np.asarray(gd, dtype=float) @ _C.T) @ self.spin_inertia

    def potential(self, g):
        """Gravitational potential, J (...,)."""
        return -np.einsum("...ja,a,j->...", self.positions(g), self.gravity, self.masses)

    def euler(self, g):
        """Joint Euler angles (..., J, 3) of coordinates ``g`` and the root position (..., 3):
        the skeleton's forward kinematics of them gives :meth:`positions` (tested)."""
        g = np.asarray(g, dtype=float)
        ix = self.skeleton.index
        e = np.zeros(g.shape[:-1] + (len(self.skeleton), 3))
        phi, sig, tau, psi, s = (g[..., i] for i in range(5))
        e[..., 0, 0], e[..., ix["spine"], 0] = psi, self.spine
        for side in "lr":
            e[..., ix[f"hip_{side}"], 0] = tau - psi
            e[..., ix[f"knee_{side}"], 0] = sig - tau
            e[..., ix[f"ankle_{side}"], 0] = phi - sig
            e[..., ix[f"shoulder_{side}"], 0] = -s
            e[..., ix[f"elbow_{side}"], 0] = -self.elbow
        root = self.positions(g)[..., 0, :]
        return e, root
