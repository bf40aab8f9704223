"""The adult's landing: flat feet stop, the muscles brake the crouch (issue 11).

The simplest honest landing of the adult's chain (:class:`~.adult_body.AdultChain`):

1. **touch-down impact.** The soles meet the ground level (the in-air stage brings
   them level, :func:`~.adult_flight.level_landing`); the feet stop at once (a plastic
   impact): the generalized momentum of the chain's free coordinates (shank, thigh,
   pelvis) is conserved, the toes' and the feet's velocities go to 0 and the arms stop
   on the trunk, ``M_ff g'+ = M_f. g'- + M_ft v_toe``. The kinetic energy this loses is
   ``dissipated``; the ground's impulse is what the momenta imply and must push up
   inside the friction cone.
2. **braked crouch.** Feet flat, the chain moves by its own dynamics
   (:meth:`~.adult_body.AdultChain.forward`) under the muscles' torques. The torques
   are those a computed-torque controller asks for (the CoM down to a crouch, critically
   damped, :data:`GAINS`; forward as a centre of pressure at the capture point needs,
   kept inside the feet; the pelvis held at the pitch it arrived with, or brought to
   ``pelvis``),
   kept to what the muscles can give at full activation, both legs: up to the extensors'
   ``T0 f_a f_v`` (:meth:`jumplab.hill.HillMuscles.torque`) and down to minus the
   flexors' (hip flexors, hamstrings, dorsiflexors: Anderson et al.'s 2007 flexion rows,
   :func:`jumplab.hill.flexor_capacity`), held over each step. In a landing the joints
   flex, so the flexors shorten and give little (at touch-down of the 1.2 m jump 9, 37
   and 80 N m at ankle, knee and hip, where the controller asked for 958 N m of
   dorsiflexion): they cannot rescue a touch-down whose capture point lies behind the
   heels (:func:`capture`, quoted in the reason of a landing that does not hold). The ground
   force and its moment are affine in the torques, so of the torques the muscles can give
   the controller takes those nearest to what it asks whose ground force stays inside
   :data:`FRICTION_USE` of the friction cone and whose centre of pressure stays
   :data:`COP_MARGIN` inside the feet (:func:`allocate`: a three-variable quadratic
   programme solved exactly over its active sets); when no torques can, the nearest
   clipped extension torques (no flexion: pulling the feet up is what fails), and the step
   is judged as it comes. (Clipping alone, the controller's
   ankle and hip asks for flexion below 0 and the knee's extension alone drives the feet
   backward: a touch-down 0.34 m ahead of the CoM slipped at ``|F_z| / F_y = 1.11``.)
   Their work ``-tau . (change of flexion)`` is exact for a held torque and negative
   here (the muscles absorb): it goes into ``muscle_work``.

Every step is judged as the push is: the ground must push (``F_y > 0``, else the feet
leave it), the centre of pressure stays between heels and toes (else ``"fell"``, forward
or backward), friction inside ``mu``, every joint in its range. The landing ends
``"landed"`` when the body has come to rest standing (:func:`_at_rest`: CoM slower than
:data:`REST_SPEED`, the ground carrying its weight, the CoM above the feet).
"""

from __future__ import annotations

from itertools import combinations

import numpy as np

from ..hill import flexor_capacity
from .adult_body import _C, _TO_HILL, FLEX_ROWS
from .adult_flight import com_state

__all__ = ["GAINS", "LAND_PELVIS", "REST_SPEED", "FLEXORS", "impact", "land", "allocate", "capture"]

#: Natural frequency (rad/s) of the CoM's and the pelvis's critically damped approach.
GAINS = {"com": 6.0, "pelvis": 10.0}
#: A forward pelvis pitch a landing may be asked to reach, rad (as in a crouch). By default
#: the landing holds the pitch the trunk arrives with: turning a trunk that arrives leaning
#: back (the push leaves with backward angular momentum) forward takes the hip flexors
#: (with them the 1 m jump gets there and stands, 1.2 s after touch-down; with extensors
#: alone it slipped at |F_z|/F_y = 0.84 > 0.8, and inside the cone its feet leave the
#: ground).
LAND_PELVIS = 0.3
#: The crouch's CoM height as a fraction of the standing CoM height.
LAND_CROUCH = 0.85
#: The landing is over when the CoM moves slower than this, m/s (and the joints rest).
REST_SPEED = 0.05
#: ... and the ground carries the body's weight within this fraction of it.
REST_FORCE = 0.1
#: The centre of pressure aimed at: beyond the capture point by this fraction of the CoM's
#: offset from the feet's middle (brings the CoM back over the feet), and this far, m,
#: inside the heels and toes.
CENTRE = 0.5
COP_MARGIN = 0.03
#: The controller asks for at most this fraction of the friction the ground has.
FRICTION_USE = 0.7
#: Whether the landing has the flexors too (hip flexors, hamstrings, dorsiflexors).
FLEXORS = True
_FREE = [1, 2, 3]
#: Active sets of :func:`allocate`'s ten constraints (six bounds, two friction, two CoP)
#: by size: a three-variable programme's optimum has at most three active.
_ACTIVE = {k: np.array(list(combinations(range(10), k))) for k in (1, 2, 3)}


def _kinetic(chain, vel, gd):
    """Kinetic energy, J: point masses at velocities ``vel`` (U, 2) plus the segments' spin."""
    rates = np.asarray(gd, float) @ _C.T
    m = chain.point_masses
    return 0.5 * float(np.einsum("ja,ja,j->", vel, vel, m)) + 0.5 * float(
        (rates * rates) @ chain.spin_inertia
    )


def impact(chain, g, gd, v_toe):
    """Plastic impact of the level feet (module docstring, step 1).

    Parameters
    ----------
    g, gd : (5,)
        Chain coordinates and rates just before touch-down (the toe at rest in them).
    v_toe : (2,)
        The toes' velocity (y, z), m/s.

    Returns
    -------
    dict
        ``gd`` (5,) after, ``impulse`` (2,) of the ground, N s, ``lost`` J.
    """
    g, gd, v_toe = (np.asarray(x, float) for x in (g, gd, v_toe))
    zero = np.zeros((1, 5))
    d = chain.dynamics(g[None], zero)
    jac = chain.jacobian(d["jac"])[0]  # (U, 2, 5)
    m = chain.point_masses
    mm = d["M"][0]
    m_toe = np.einsum("j,jai->ia", m, jac)  # (5, 2): how the toe's motion carries momentum
    after = np.zeros(5)
    rhs = mm[_FREE] @ gd + m_toe[_FREE] @ v_toe
    after[_FREE] = np.linalg.solve(mm[np.ix_(_FREE, _FREE)], rhs)
    before_v = chain.velocities(d["jac"], gd[None])[0] + v_toe
    after_v = chain.velocities(d["jac"], after[None])[0]
    impulse = m @ (after_v - before_v)
    lost = _kinetic(chain, before_v, gd) - _kinetic(chain, after_v, after)
    return {"gd": after, "impulse": impulse, "lost": lost}


def _capacity(chain, g, gd):
    """Bounds ``(lo, hi)`` (3 each: ankle, knee, hip) of the extension torque both legs'
    muscles can give, N m: ``hi`` the extensors' largest, ``lo`` minus the flexors' largest
    (:func:`jumplab.hill.flexor_capacity`; 0 when :data:`FLEXORS` is False)."""
    hill = chain.character.hill
    flex = chain.flexion(g)[_TO_HILL]
    omega = -chain.flexion(gd)[_TO_HILL]
    tq = np.maximum(hill.torque(flex, omega, 1.0), 0.0)
    hi = tq[:3][::-1] + tq[3:][::-1]
    if not FLEXORS:
        return np.zeros(3), hi
    fl = np.maximum(flexor_capacity(hill, flex, omega), 0.0)
    return -(fl[:3][::-1] + fl[3:][::-1]), hi


def _wanted(chain, g, gd, target, mu):
    """Extension torques (3) the computed-torque controller asks for (module docstring);
    ``target``: CoM height, CoP line, pelvis pitch (rad)."""
    d = chain.dynamics(g[None], gd[None])
    jac = chain.jacobian(d["jac"])[0]
    m = chain.point_masses
    jc = np.einsum("j,jai->ai", m, jac) / chain.mass  # CoM Jacobian (2, 5)
    bc = m @ d["bias"][0] / chain.mass
    c = m @ d["yz"][0] / chain.mass
    w, wp = GAINS["com"], GAINS["pelvis"]
    vc = jc @ gd
    a_y = -w * w * (c[0] - target[0]) - 2 * w * vc[0]
    a_com = np.array([a_y, _horizontal(chain, c, vc, a_y, target[1], mu)])
    a_psi = -wp * wp * (g[3] - target[2]) - 2 * wp * gd[3]
    task = np.vstack([jc[:, _FREE], [0.0, 0.0, 1.0]])
    acc = np.zeros(5)
    acc[_FREE] = np.linalg.solve(task, np.append(a_com - bc, a_psi))
    q_free = (d["M"][0] @ acc - d["f"][0])[_FREE]
    return np.linalg.solve(-FLEX_ROWS[:, _FREE].T, q_free)


def capture(chain, g, gd) -> dict:
    """Where the CoM stands against the feet: ``behind`` (m the CoM is behind the heels),
    ``speed`` (its forward speed, m/s) and ``point`` (its capture point ``c_z + v_z / w0``,
    ``w0 = sqrt(g / h)``, m ahead of the heels; a point mass on a fixed height stops over
    it), with the chain at ``g``, ``gd`` (5,) and its feet flat."""
    c, vc, _, _ = com_state(chain, g, gd)
    w0 = np.sqrt(-chain.gravity[1] / max(c[0] - chain.toe[0], 0.1))
    heel = chain.heel[1]
    return {"behind": heel - c[1], "speed": vc[1], "point": c[1] + vc[1] / w0 - heel}


def _why_not(chain, g, gd) -> str:
    """The numbers that say whether the feet can hold the body (:func:`capture`)."""
    cp = capture(chain, g, gd)
    return (
        f"after the impact the CoM was {cp['behind']:.3f} m behind the heels moving "
        f"{cp['speed']:.2f} m/s forward, its capture point {cp['point']:+.3f} m from the heels "
        f"(foot {chain.toe[1] - chain.heel[1]:.3f} m)"
    )


def _horizontal(chain, c, vc, a_y, mid, mu):
    """The CoM's forward acceleration, m/s^2, that puts the centre of pressure (of a point
    mass at the CoM: ``p = c_z - a_z c_y / (a_y + g)``) at the capture point ``c_z + v_z /
    w0`` (``w0 = sqrt(g / c_y)``) moved :data:`CENTRE` of the CoM's offset beyond it from
    the feet's middle ``mid``, kept :data:`COP_MARGIN` inside the feet."""
    grav = -chain.gravity[1]
    height = max(c[0] - chain.toe[0], 0.1)
    want = c[1] + vc[1] / np.sqrt(grav / height) + CENTRE * (c[1] - mid)
    p = np.clip(want, chain.heel[1] + COP_MARGIN, chain.toe[1] - COP_MARGIN)
    cone = FRICTION_USE * mu * (a_y + grav)  # inside the friction cone, with room
    return float(np.clip((c[1] - p) * (a_y + grav) / height, -cone, cone))


def _ground_map(chain, g, gd):
    """The ground force (y, z) and its moment about the toe line as affine functions of the
    extension torques: ``(f0 (3,), a (3, 3))``, ``f(tau) = f0 + a tau``."""
    taus = np.vstack([np.zeros(3), np.eye(3)])
    gg, vv = np.repeat(g[None], 4, 0), np.repeat(gd[None], 4, 0)
    d = chain.forward(gg, vv, np.zeros(4), taus, np.zeros(4, bool))
    gr = chain.ground(d, vv)
    y = np.column_stack([gr["force"], gr["moment"]])
    return y[0], (y[1:] - y[0]).T


def _limits(chain, f0, a, lo, hi, mu):
    """Constraints ``G tau <= h`` (10 rows): the bounds, friction and the CoP margins."""
    c = FRICTION_USE * mu
    foot = chain.toe[1] - chain.heel[1]
    # rows of (F_y, F_z, M): F_z <= c F_y, -F_z <= c F_y, CoP (toe - M / F_y) inside
    w = np.array([[-c, 1, 0], [-c, -1, 0], [COP_MARGIN, 0, -1], [-(foot - COP_MARGIN), 0, 1]])
    big = np.vstack([np.eye(3), -np.eye(3), w @ a])
    h = np.concatenate([hi, -lo, -(w @ f0)])
    return big, h


def allocate(chain, g, gd, want, bounds, mu):
    """Extension torques (3) nearest ``want`` with ``lo <= tau <= hi`` (``bounds``, from
    :func:`_capacity`: flexors below 0, extensors above) whose ground force stays inside
    :data:`FRICTION_USE` of the friction cone and whose centre of pressure stays
    :data:`COP_MARGIN` inside the feet; the clipped ``want`` if none can.

    The least-squares programme is convex, so its optimum is the nearest feasible point of
    the candidates of all active sets of at most three constraints (batched solves).
    """
    lo, hi = bounds
    clipped = np.clip(want, lo, hi)
    big, h = _limits(chain, *_ground_map(chain, g, gd), lo, hi, mu)
    tol = 1e-9 * (1.0 + np.abs(h))
    if np.all(big @ clipped <= h + tol):
        return clipped
    best, err = None, np.inf
    for rows in _ACTIVE.values():
        gs, hs = big[rows], h[rows]  # (K, s, 3), (K, s)
        gram = gs @ gs.transpose(0, 2, 1)
        ok = np.abs(np.linalg.det(gram)) > 1e-12 * (1 + np.abs(gram).max(axis=(1, 2)) ** 3)
        if not ok.any():
            continue
        gs, hs, gram = gs[ok], hs[ok], gram[ok]
        lam = np.linalg.solve(gram, (gs @ want - hs)[..., None])
        tau = want - (gs.transpose(0, 2, 1) @ lam)[..., 0]
        feas = np.all(tau @ big.T <= h + tol, axis=1)
        if feas.any():
            e = np.linalg.norm(tau[feas] - want, axis=1)
            i = int(np.argmin(e))
            if e[i] < err:
                best, err = tau[feas][i], e[i]
    if best is None:  # no torques hold the limits: the extensors' share, judged as it comes
        return np.clip(want, 0.0, hi)
    return np.clip(best, lo, hi)  # bounds met to rounding


def _rk4(chain, g, gd, tau, h):
    """One RK4 step of the planted, flat-footed chain under held torques ``tau``."""
    no_arm, flat = np.zeros(1), np.zeros(1, bool)

    def acc(gg, vv):
        return chain.forward(gg[None], vv[None], no_arm, tau[None], flat)["acc"][0]

    k1v, k1a = gd, acc(g, gd)
    k2v, k2a = gd + h / 2 * k1a, acc(g + h / 2 * k1v, gd + h / 2 * k1a)
    k3v, k3a = gd + h / 2 * k2a, acc(g + h / 2 * k2v, gd + h / 2 * k2a)
    k4v, k4a = gd + h * k3a, acc(g + h * k3v, gd + h * k3a)
    g1 = g + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
    return g1, gd + h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a)


def _state(chain, g, gd, tau):
    """One landing frame's ground force, CoP, CoM, kinetic energy and angular momentum."""
    d = chain.forward(g[None], gd[None], np.zeros(1), tau[None], np.zeros(1, bool))
    gr = chain.ground(d, gd[None])
    c, vc, lx, ke = com_state(chain, g, gd)
    return {
        "force": gr["force"][0],
        "cop_z": float(gr["cop_z"][0]),
        "com": c,
        "vcom": vc,
        "L": lx,
        "kinetic": ke,
    }


def _judge(chain, st, g, mu) -> tuple:
    """``(status, reason)`` of one landing frame, ``("", "")`` while it goes on."""
    fy, fz = st["force"]
    if fy <= 0:
        return "failed", f"the feet left the ground while landing (F_y = {fy:.0f} N)"
    if not chain.heel[1] <= st["cop_z"] <= chain.toe[1]:
        side = "backward over the heels" if st["cop_z"] < chain.heel[1] else "forward over the toes"
        return "fell", (
            f"the centre of pressure left the feet ({st['cop_z'] - chain.heel[1]:.3f} m ahead "
            f"of the heels, foot {chain.toe[1] - chain.heel[1]:.3f} m long): it falls {side}"
        )
    if abs(fz) > mu * fy:
        return "failed", f"the feet slipped while landing (|F_z| / F_y = {abs(fz) / fy:.2f} > {mu})"
    f = chain.flexion(g)
    out = (f < chain.flex_limits[:, 0] - 1e-9) | (f > chain.flex_limits[:, 1] + 1e-9)
    if out.any():
        j = int(np.argmax(out))
        name = ("ankle", "knee", "hip")[j]
        return "failed", f"the {name} left its range while landing ({np.degrees(f[j]):.1f} deg)"
    return "", ""


def _at_rest(chain, st, gd) -> bool:
    """Whether a landing frame stands: CoM slower than :data:`REST_SPEED`, the joints slower
    than 4 of it (rad/s), the ground carrying the weight within :data:`REST_FORCE` (not the
    bottom of a squat, where the CoM stops for an instant) and the CoM above the feet."""
    weight = chain.mass * -chain.gravity[1]
    return bool(
        np.linalg.norm(st["vcom"]) < REST_SPEED
        and np.abs(gd).max() < 4 * REST_SPEED
        and abs(st["force"][0] - weight) < REST_FORCE * weight
        and chain.heel[1] <= st["com"][1] <= chain.toe[1]
    )


def land(chain, g, gd, v_toe, dt=1e-3, t_max=1.5, mu=0.8, pelvis=None):
    """Land the adult from its touch-down state (module docstring).

    Parameters
    ----------
    chain : AdultChain
    g, gd : (5,)
        Touch-down coordinates (feet level: ``g[0]`` within
        :data:`~.adult_flight.LEVEL` of 0, held there) and rates (toe at rest in them).
    v_toe : (2,)
        The toes' velocity at touch-down, m/s.
    dt, t_max : float
        Step and the longest landing, s.
    mu : float
        Friction coefficient.
    pelvis : float, optional
        Pelvis pitch the landing brings the trunk to, rad (e.g. :data:`LAND_PELVIS`);
        None (default): hold the pitch it arrives with.

    Returns
    -------
    dict
        ``frames`` (list of dicts: ``t`` from touch-down, ``g``, ``gd``, ``force`` (at the
        step's start), ``cop_z``, ``com``, ``vcom``, ``L``, ``kinetic``, ``muscle_work``
        (cumulative, J), ``tau``, ``force_end`` (N, the ground force at the step's end
        under the same held torques; both ends are judged), ``impact`` (:func:`impact`),
        ``status`` (``"landed"``, ``"fell"``, ``"failed"``) and ``reason``.
    """
    g = np.asarray(g, float).copy()  # the feet stay at the angle they arrived at (level)
    hit = impact(chain, g, gd, v_toe)
    gd = hit["gd"]
    stand = chain.masses @ chain.rest[:, 1:] / chain.mass
    psi = float(g[3]) if pelvis is None else float(pelvis)
    target = np.array([LAND_CROUCH * stand[0], 0.5 * (chain.toe[1] + chain.heel[1]), psi])
    work, frames = 0.0, []
    if hit["impulse"][0] <= 0 or abs(hit["impulse"][1]) > mu * hit["impulse"][0]:
        py, pz = hit["impulse"]
        need = abs(pz) / py if py > 0 else np.inf
        why = (
            f"the touch-down impulse (y, z) = ({py:.1f}, {pz:.1f}) N s needs friction "
            f"{need:.2f} > {mu:g} (or pulls): the feet slip as they land; {_why_not(chain, g, gd)}"
        )
        return {"frames": frames, "impact": hit, "status": "failed", "reason": why}
    status, reason = "failed", f"not at rest within {t_max:g} s of touch-down"
    for i in range(int(np.ceil(t_max / dt)) + 1):
        tau = allocate(chain, g, gd, _wanted(chain, g, gd, target, mu), _capacity(chain, g, gd), mu)
        st = _state(chain, g, gd, tau)
        st.update(t=i * dt, g=g.copy(), gd=gd.copy(), muscle_work=work, tau=tau)
        frames.append(st)
        end = _judge(chain, st, g, mu)
        if end[0]:
            status, reason = end
            break
        if _at_rest(chain, st, gd):
            status, reason = "landed", f"at rest {i * dt:.3f} s after touch-down"
            break
        g1, gd = _rk4(chain, g, gd, tau, dt)
        work -= float(tau @ (chain.flexion(g1) - chain.flexion(g)))
        # the torques are held to the step's end: the ground force there is applied too
        held = _state(chain, g1, gd, tau)
        st["force_end"] = held["force"]
        end = _judge(chain, held, g1, mu)
        if end[0]:
            status, reason = end[0], f"{end[1]} at the end of a held step"
            break
        g = g1
    if status != "landed":
        reason = f"{reason}; {_why_not(chain, frames[0]['g'], frames[0]['gd'])}"
    return {"frames": frames, "impact": hit, "status": status, "reason": reason}
