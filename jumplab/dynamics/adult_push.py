"""The adult's honest push: Hill muscles, a countermovement, the ground's limits (issue 11).

The adult stands still in a chosen pose (:class:`~.adult_body.AdultChain`), its
muscles holding it (the activations that make every joint's torque balance gravity
and the springs: a static start, solved, not assumed). At ``t = 0`` the
excitations drop to ``low`` and the body starts to sink; at each joint's
``onset`` (ankle, knee, hip) the excitation rises to ``high``, so the activations
rise *during* the descent (15 ms time constant, :mod:`jumplab.hill`), brake the dip
and reverse it into the push: a countermovement, not a pause at the bottom. The
arms may swing (:class:`ArmSwing`, the shoulder angle prescribed; the torque the arm
muscles need is computed and its work counted) or be held.

Each step of ``dt`` is split (Strang splitting: half a step of muscles, a step of
skeleton, half a step of muscles; each part energy-exact by construction):

1. **muscles** at the joints' current angles (:meth:`jumplab.hill.HillMuscles.step`
   with no joint motion): activations advance exactly, the contractile elements
   move against their tendons (implicit), their work ``ce_work`` is the change of
   the tendons' energy;
2. **skeleton**: classical RK4 of :meth:`AdultChain.forward` with the contractile
   elements held, so each tendon is a conservative spring ``k_t max(phi - ce, 0)``
   in series: the torque it applies does exactly the work its energy loses.

The ledger ``kinetic + potential + elastic - muscle_work + dissipated`` (elastic: the
thesis's springs plus the tendons; muscle work: the contractile elements' plus the
arms') is constant to RK4 accuracy.

Contact is checked at every step: while flat, the ground's moment about the toe
line must stay >= 0 (else the heels rise: the contact becomes the toe line) and the
centre of pressure must stay ahead of the heels (else "fell"); friction ``|F_z| /
F_y <= mu`` (else "slipped"), judged above :data:`~.push.CONTACT_FLOOR` of body weight
as :mod:`.push` does; every joint inside its range of motion (else "limits"). The
push ends when ``F_y`` reaches 0 ("ground let go": the instant found inside the
step by one shortened step) or a knee is straight ("legs extended").
"""

from __future__ import annotations

import numpy as np

from ..errors import JumpError
from ..hill import HillState
from .adult_body import _TO_HILL, FLEX_ROWS
from .adult_controls import ArmSwing, Controls, static_start
from .adult_result import _SCALARS, _VECTORS, AdultPush
from .push import CONTACT_FLOOR

__all__ = ["ArmSwing", "Controls", "AdultPush", "push", "static_start", "KNEE_STRAIGHT"]

#: Knee flexion (rad) at which the legs count as extended (take-off at full extension).
KNEE_STRAIGHT = 0.02


def _tendon_torques(chain, g, ce):
    """Tendon torques (N, 6) in Hill order and the joint totals (N, 3: ankle, knee, hip)."""
    hill = chain.character.hill
    flex = chain.flexion(g)[:, _TO_HILL]
    tq = hill.tendon_k * np.maximum(flex - ce, 0.0)
    return tq, tq[:, :3][:, ::-1] + tq[:, 3:][:, ::-1]


def _stage(chain, controls, t, g, gd, ce, toe, slide=None):
    """Accelerations and powers at one RK4 stage (the arms set to their prescription;
    ``slide`` the sliding toes' ``kappa``, :meth:`AdultChain.forward`)."""
    s, sd, sdd = controls.shoulder(t)
    g = g.copy()
    gd = gd.copy()
    g[:, 4], gd[:, 4] = s, sd
    gd[:, 0] = np.where(toe, gd[:, 0], 0.0)
    _, tq = _tendon_torques(chain, g, ce)
    d = chain.forward(g, gd, sdd, tq, toe, slide)
    d["p_arm"] = d["held"][:, 4] * sd
    d["p_mtu"] = -np.einsum("nj,nj->n", tq, gd @ FLEX_ROWS.T)
    d["g"], d["gd"], d["torques"] = g, gd, tq
    return d


def _rk4(chain, controls, t, g, gd, ce, toe, h, slide):
    """One RK4 step of length ``h`` (N,) s; ``slide`` ``(kappa, z')`` (N,) of the toes.
    Returns (g, gd, first stage, arm work, MTU work, (the toes' travel, their new rate,
    the work friction dissipated))."""
    hh = h[:, None]
    kappa, zd = slide
    d1 = _stage(chain, controls, t, g, gd, ce, toe, kappa)
    v1, a1 = d1["gd"], d1["acc"]
    d2 = _stage(chain, controls, t + h / 2, g + hh / 2 * v1, v1 + hh / 2 * a1, ce, toe, kappa)
    v2, a2 = d2["gd"], d2["acc"]
    d3 = _stage(chain, controls, t + h / 2, g + hh / 2 * v2, v1 + hh / 2 * a2, ce, toe, kappa)
    v3, a3 = d3["gd"], d3["acc"]
    d4 = _stage(chain, controls, t + h, g + hh * v3, v1 + hh * a3, ce, toe, kappa)
    v4, a4 = d4["gd"], d4["acc"]
    g_new = g + hh / 6 * (v1 + 2 * v2 + 2 * v3 + v4)
    gd_new = v1 + hh / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
    s, sd, _ = controls.shoulder(t + h)
    g_new[:, 4], gd_new[:, 4] = s, sd
    g_new[:, 0] = np.where(toe, g_new[:, 0], 0.0)
    gd_new[:, 0] = np.where(toe, gd_new[:, 0], 0.0)
    ds = (d1, d2, d3, d4)
    w = [h / 6 * sum(c * d[k] for c, d in zip((1, 2, 2, 1), ds)) for k in ("p_arm", "p_mtu")]
    za = [d["slide_acc"] for d in ds]
    zv = (zd, zd + h / 2 * za[0], zd + h / 2 * za[1], zd + h * za[2])
    rk = (1, 2, 2, 1)
    travel = h / 6 * sum(c * v for c, v in zip(rk, zv))
    # the ground's horizontal force -kappa F_y at the toes moving at z': power -kappa F_y z'
    fric = h / 6 * sum(c * d["slide_kappa"] * d["slide_fy"] * v for c, d, v in zip(rk, ds, zv))
    return (
        g_new,
        gd_new,
        d1,
        w[0],
        w[1],
        (travel, zd + h / 6 * sum(c * a for c, a in zip(rk, za)), fric),
    )


def _heel_strike(chain, g, gd, toe):
    """Heels back on the ground (``phi < 0`` on the toes): a plastic impact.

    The heel rate goes to zero, the free coordinates change by the impulse that has no
    component on them (``M_FF dq_F = -M_Fphi dq_phi``), the arms keep their prescribed
    rate (their impulsive torque does the work ``Lambda_s s'``). Returns (hit, dissipated
    J, arm work J), each (N,).
    """
    hit = toe & (g[:, 0] < 0)
    lost, arm = np.zeros(len(g)), np.zeros(len(g))
    if not hit.any():
        return hit, lost, arm
    m = chain.dynamics(g[hit], gd[hit])["M"]
    v0 = gd[hit]
    dphi = -v0[:, 0]
    free = [1, 2, 3]
    dq = np.zeros_like(v0)
    dq[:, 0] = dphi
    rhs = -m[:, free, 0] * dphi[:, None]
    dq[:, free] = np.linalg.solve(m[:, free][:, :, free], rhs[..., None])[..., 0]
    v1 = v0 + dq
    impulse = np.einsum("nik,nk->ni", m, dq)
    arm[hit] = impulse[:, 4] * v0[:, 4]
    ke0 = 0.5 * np.einsum("ni,nik,nk->n", v0, m, v0)
    ke1 = 0.5 * np.einsum("ni,nik,nk->n", v1, m, v1)
    lost[hit] = ke0 - ke1 + arm[hit]
    g[hit, 0], gd[hit] = 0.0, v1
    return hit, lost, arm


#: Longest sub-step of the muscles' implicit (first-order) step, s: the contractile
#: elements relax against their tendons within about a millisecond.
MUSCLE_SUBSTEP = 5e-4
#: Secant iterations that find the take-off instant inside the last step.
TAKEOFF_ITERATIONS = 3
#: Secant iterations that find where sliding toes stop inside a step.
STOP_ITERATIONS = 6
#: A CoM sinking below this height (m) has collapsed into the ground.
COLLAPSE_HEIGHT = 0.4
_STATE = ("g", "gd", "toe", "w_ce", "w_arm", "w_mtu", "lost", "kappa", "zt", "zd", "w_fric")


def _merge(d, sub, mask):
    """Write the rows ``mask`` of dict ``d`` from ``sub`` (array entries with a batch axis)."""
    for k, v in sub.items():
        if isinstance(v, np.ndarray) and v.ndim and k in d and len(d[k]) == len(mask):
            d[k] = d[k].copy()
            d[k][mask] = v


class _Steps:
    """Mixin of :class:`_Run`: stepping, take-off refinement, writing out."""

    def evaluate(self, t):
        d = _stage(self.chain, self.ctl, t, self.g, self.gd, self.hs.ce, self.toe, self.kappa)
        return d, self.chain.ground(d, d["gd"], self.zd)

    def snapshot(self):
        from ..hill import HillState

        snap = {k: np.copy(getattr(self, k)) for k in _STATE}
        snap["hs"] = HillState(self.hs.activation.copy(), self.hs.ce.copy())
        return snap

    def apply(self, state, incr, rows=None):
        rows = slice(None) if rows is None else rows
        (g, gd, hs, toe, kappa, zt, zd), (w_ce, w_arm, w_mtu, lost, w_fric) = state, incr
        self.g[rows], self.gd[rows], self.toe[rows] = g, gd, toe
        self.kappa[rows], self.zt[rows], self.zd[rows] = kappa, zt, zd
        self.w_fric[rows] += w_fric
        self.hs.activation[rows], self.hs.ce[rows] = hs.activation, hs.ce
        self.w_ce[rows] += w_ce
        self.w_arm[rows] += w_arm
        self.w_mtu[rows] += w_mtu
        self.lost[rows] += lost

    def _redo(self, go, prev, sub, t0, h):
        """The rows ``go`` stepped again from ``prev`` by ``h`` (n,) s: (stage, ground)."""
        from ..hill import HillState

        for k in _STATE:
            getattr(self, k)[go] = prev[k][go]
        self.hs.activation[go], self.hs.ce[go] = prev["hs"].activation[go], prev["hs"].ce[go]
        hs = HillState(self.hs.activation[go], self.hs.ce[go])
        slide = (self.kappa[go], self.zt[go], self.zd[go])
        out = _advance(
            self.chain, sub, t0, h, self.g[go], self.gd[go], hs, self.toe[go], slide, self.mu
        )
        self.apply(*out, rows=go)
        ds = _stage(
            self.chain,
            sub,
            t0 + h,
            self.g[go],
            self.gd[go],
            self.hs.ce[go],
            self.toe[go],
            self.kappa[go],
        )
        return ds, self.chain.ground(ds, ds["gd"], self.zd[go])

    def takeoff(self, go, prev, t0, dt, fy0, d, gr):
        """Redo the last step of the rows ``go`` to the instant ``F_y = 0``: secant
        iterations on the step's length (:data:`TAKEOFF_ITERATIONS`) from the bracket
        ``F_y(0) > 0 >= F_y(dt)``."""
        sub = self.ctl.subset(np.flatnonzero(go))
        a0, f0 = np.zeros(go.sum()), fy0[go]
        a1, f1 = np.ones(go.sum()), gr["force"][go, 0]
        for _ in range(TAKEOFF_ITERATIONS):
            a = np.clip(a1 - f1 * (a1 - a0) / np.where(f1 != f0, f1 - f0, 1.0), 1e-6, 1.0)
            ds, gs = self._redo(go, prev, sub, t0, a * dt)
            a0, f0, a1, f1 = a1, f1, a, gs["force"][:, 0]
        _merge(d, ds, go)
        _merge(gr, gs, go)
        return t0 + a1 * dt

    def finish(self, done, status, times, d, gr):
        """Write the rows ``done`` out and drop them from the batch."""
        o, c, i = self.out, self.chain, self.idx[done]
        o["status"][i], o["time"][i] = status[done], times[done]
        o["g"][i], o["gd"][i] = d["g"][done], d["gd"][done]
        took = np.isin(status[done], ("ground let go", "legs extended"))
        j = i[took]
        rows = np.flatnonzero(done)[took]
        vel = c.velocities(d["jac"][rows], d["gd"][rows])
        r = d["yz"][rows] - gr["com"][rows][:, None]
        lx = np.einsum("nj,j->n", r[..., 0] * vel[..., 1] - r[..., 1] * vel[..., 0], c.point_masses)
        lx = lx + c.spin(d["gd"][rows])
        z = np.zeros(len(j))
        o["com"][j] = np.column_stack([z, gr["com"][rows] + np.outer(self.zt[rows], [0, 1])])
        o["com_velocity"][j] = np.column_stack([z, gr["vcom"][rows]])
        o["angular_momentum"][j] = np.column_stack([lx, z, z])
        self._stats_out(done, i, d)

    def _stats_out(self, done, i, d):
        o, s, c = self.out, self.s, self.chain
        o["start_com"][i] = np.column_stack([np.zeros(len(i)), s["start"][done]])
        o["peak_force"][i], o["friction"][i] = s["peak"][done], s["friction"][done]
        o["cop_margin"][i] = s["margin"][done]
        o["dip"][i] = s["start"][done, 0] - s["low"][done]
        o["deepest"][i], o["t_deepest"][i] = s["deepest"][done], s["t_deepest"][done]
        o["reversal"][i], o["heel_time"][i] = s["reversal"][done], s["heel"][done]
        w = self.w_ce[done]
        o["ce_work"][i] = w[:, :3][:, ::-1] + w[:, 3:][:, ::-1]
        o["arm_work"][i], o["mtu_work"][i] = self.w_arm[done], self.w_mtu[done]
        o["peak_shoulder"][i] = s["shoulder"][done]
        o["toe_offset"][i], o["toe_rate"][i] = self.zt[done], self.zd[done]
        o["slip_time"][i], o["slip_work"][i] = s["slip"][done], self.w_fric[done]
        o["muscle_work"][i] = w.sum(-1) + self.w_arm[done]
        flex = c.flexion(d["g"][done])[:, _TO_HILL]
        from ..hill import HillState

        hs = HillState(self.hs.activation[done], self.hs.ce[done])
        o["tendon_energy"][i] = c.character.hill.tendon_energy(flex, hs).sum(-1)
        o["ledger_error"][i] = s["drift"][done] / np.maximum(s["ke"][done], 1e-9)

    def compact(self, keep):
        from ..hill import HillState

        self.idx = self.idx[keep]
        self.ctl = self.ctl.subset(np.flatnonzero(keep))
        for k in _STATE:
            setattr(self, k, getattr(self, k)[keep])
        self.hs = HillState(self.hs.activation[keep], self.hs.ce[keep])
        self.e0 = self.e0[keep]
        self.s = {k: v[keep] for k, v in self.s.items()}


class _Run(_Steps):
    """The batch's state while it pushes; finished candidates are written out and dropped."""

    def __init__(self, chain, controls, mu, record):
        from ..hill import HillState

        n = len(controls)
        self.chain, self.mu, self.record = chain, mu, record
        g, hs, ok, reason = static_start(chain, controls.pose)
        self.out = {k: np.full(n, np.nan) for k in _SCALARS}
        self.out.update({k: np.full((n, w), np.nan) for k, w in _VECTORS.items()})
        self.out["status"] = np.where(ok, "timeout", reason).astype(object)
        i = np.flatnonzero(ok)
        self.idx, self.ctl = i, controls.subset(i)
        self.g, self.gd = g[i], np.zeros((len(i), 5))
        self.hs = HillState(hs.activation[i], hs.ce[i])
        m = len(i)
        self.toe = np.zeros(m, dtype=bool)
        self.w_ce, self.w_arm, self.w_mtu, self.lost = np.zeros((m, 6)), *np.zeros((3, m))
        self.kappa, self.zt, self.zd, self.w_fric = np.zeros((4, m))
        com = self._com(self.g)
        self.s = {"start": com, "low": com[:, 0].copy(), "deepest": chain.flexion(self.g)}
        self.s["t_deepest"], self.s["peak"] = np.zeros(m), np.zeros(m)
        self.s["friction"], self.s["margin"] = np.zeros(m), np.full(m, np.inf)
        self.s["maxflex"], self.s["reversal"] = chain.flexion(self.g), np.zeros((m, 3))
        self.s["heel"], self.s["drift"], self.s["ke"] = np.full(m, np.nan), np.zeros(m), np.zeros(m)
        self.s["shoulder"], self.s["slip"] = np.zeros(m), np.full(m, np.nan)
        self.e0 = self.energy(self.g, np.zeros(m), self.hs)
        self.history = [] if record else None

    def _com(self, g):
        x = self.chain.positions(g)
        return np.einsum("nja,j->na", x[..., 1:], self.chain.masses) / self.chain.mass

    def energy(self, g, kinetic, hs):
        """Ledger ``kinetic + potential + elastic - muscle_work + dissipated`` (N,) J."""
        c = self.chain
        flex = c.flexion(g)[:, _TO_HILL]
        tendon = c.character.hill.tendon_energy(flex, hs).sum(-1)
        work = self.w_ce.sum(-1) + self.w_arm
        return kinetic + c.potential(g) + c.elastic(g) + tendon - work + self.lost


def _pick(rows, new, old):
    """``new`` where ``rows`` (N,) else ``old``, through tuples of (N, ...) arrays."""
    if isinstance(new, tuple):
        return tuple(_pick(rows, a, b) for a, b in zip(new, old))
    if isinstance(new, HillState):
        return HillState(*_pick(rows, (new.activation, new.ce), (old.activation, old.ce)))
    if new is None:
        return old
    return np.where(rows.reshape((-1,) + (1,) * (np.ndim(new) - 1)), new, old)


def _split(chain, ctl, t, h, g, gd, ce, before, after, a, rows, out):
    """The rows ``rows`` of :func:`_rk4`'s ``out`` redone in two parts where the contact
    changes inside the step: ``a h`` under ``before``, the rest under ``after`` (each a
    ``(toe, (kappa, z'))`` contact; ``z' = None`` in ``after``: the rate the first part
    reached)."""
    (toe0, sl0), (toe1, (kappa1, zd1)) = before, after
    ga, gda, _, wa1, wm1, (z1, zd0, f1) = _rk4(chain, ctl, t, g, gd, ce, toe0, a * h, sl0)
    rest = np.maximum((1.0 - a) * h, 1e-12)
    zd1 = zd0 if zd1 is None else zd1  # the toes' rate carried on, or set (stopped)
    part = _rk4(chain, ctl, t + a * h, ga, gda, ce, toe1, rest, (kappa1, zd1))
    gb, gdb, _, wa2, wm2, (z2, zd2, f2) = part
    return _pick(rows, (gb, gdb, None, wa1 + wa2, wm1 + wm2, (z1 + z2, zd2, f1 + f2)), out)


def _crossing(c0, c1, rows):
    """Fraction (N,) of a step where ``c`` (linear in time) crosses zero (1 off ``rows``)."""
    return np.where(rows, np.clip(c0 / np.where(rows, c0 - c1, 1.0), 0.0, 1.0), 1.0)


def _skeleton(chain, ctl, t, h, g, gd, ce, toe, slide, onset=None):
    """The skeleton's step of ``h`` (N,) s (:func:`_rk4`; ``slide`` the toes' ``(kappa,
    z')``), split where the contact changes inside it (each crossing linear in time):
    the centre of pressure may pass the toes (flat until the ground's moment about the toe
    line crosses zero, on the toes after); ``onset`` ``(rows, a, kappa)``: the held toes
    of ``rows`` slide from ``a h`` on (:func:`_advance`). Returns (:func:`_rk4`'s output,
    toe, kappa)."""
    kappa = slide[0]
    d = _stage(chain, ctl, t, g, gd, ce, toe, kappa)
    toe = toe | (d["held"][:, 0] < 0)  # the flat feet would need the ground to pull the heels
    out = _rk4(chain, ctl, t, g, gd, ce, toe, h, slide)
    end = _stage(chain, ctl, t + h, out[0], out[1], ce, toe, kappa)
    late = ~toe & (end["held"][:, 0] < 0)
    if late.any():
        a = _crossing(d["held"][:, 0], end["held"][:, 0], late)
        out = _split(chain, ctl, t, h, g, gd, ce, (toe, slide), (toe | late, slide), a, late, out)
        toe = toe | late
    if onset is not None:
        rows, a, kappa = onset
        out = _split(chain, ctl, t, h, g, gd, ce, (toe, slide), (toe, (kappa, None)), a, rows, out)
        return out, toe, kappa
    stick = (kappa != 0) & (kappa * out[5][1] < 0)
    if stick.any():  # the slip stops inside the step: the toes are held from there
        a = _stop(chain, ctl, t, h, g, gd, ce, toe, slide, stick, out[5][1])
        held = (toe, (np.zeros_like(kappa), np.zeros_like(kappa)))
        out = _split(chain, ctl, t, h, g, gd, ce, (toe, slide), held, a, stick, out)
        kappa = np.where(stick, 0.0, kappa)
    return out, toe, kappa


def _stop(chain, ctl, t, h, g, gd, ce, toe, slide, rows, zd1):
    """Fraction (N,) of the step at which the sliding toes of ``rows`` stop (``z' = 0``):
    secant iterations (:data:`STOP_ITERATIONS`) on the slide's length from the bracket
    ``z'(0) kappa > 0 > z'(h) kappa``; what is left of ``z'`` there is dropped as the
    toes are held (the tests bound the ledger)."""
    a0, f0 = np.zeros(len(h)), slide[1]
    a1, f1 = np.ones(len(h)), zd1
    for _ in range(STOP_ITERATIONS):
        a = np.clip(a1 - f1 * (a1 - a0) / np.where(f1 != f0, f1 - f0, 1.0), 0.0, 1.0)
        f = _rk4(chain, ctl, t, g, gd, ce, toe, np.maximum(a * h, 1e-12), slide)[5][1]
        a0, f0, a1, f1 = a1, f1, a, f
    return np.where(rows, a1, 1.0)


def _split_step(chain, ctl, t, h, g, gd, hs, toe, slide, onset=None):
    """One split step of length ``h`` (N,) s from time ``t``: muscles for ``h / 2``, the
    skeleton for ``h`` (:func:`_skeleton`), muscles for ``h / 2`` (Strang: second order in
    ``h``). ``slide``: the toes' ``(kappa, z, z')`` (N,) each.

    Returns the new ``(g, gd, hs, toe, kappa, z, z')``, the increments ``(ce_work (N, 6),
    arm work, MTU work, dissipated, of it by the sliding toes)`` and the ground force (N,
    2) N at the new state.
    """
    hill = chain.character.hill
    flex = chain.flexion(g)[:, _TO_HILL]
    hs, mo = hill.step(hs, flex, flex, ctl.excitation(t, t + h / 2), h / 2, MUSCLE_SUBSTEP)
    ce_work = mo["ce_work"]
    kappa, z, zd = slide
    out, toe, kappa = _skeleton(chain, ctl, t, h, g, gd, hs.ce, toe, (kappa, zd), onset)
    g, gd, _, w_arm, w_mtu, (travel, zd, fric) = out
    hit, lost, arm = _heel_strike(chain, g, gd, toe)
    toe = toe & ~hit
    flex = chain.flexion(g)[:, _TO_HILL]
    u = ctl.excitation(t + h / 2, t + h)
    hs, mo = hill.step(hs, flex, flex, u, h / 2, MUSCLE_SUBSTEP)
    # flat feet whose ground would now have to pull the heels down (the muscles' half
    # step, or a heel that just landed): from this instant the contact is the toe line
    final = _stage(chain, ctl, t + h, g, gd, hs.ce, toe, kappa)
    toe = toe | (final["held"][:, 0] < 0)
    state = (g, gd, hs, toe, kappa, z + travel, zd)
    incr = (ce_work + mo["ce_work"], w_arm + arm, w_mtu, lost + fric, fric)
    return state, incr, chain.ground(final, gd, zd)["force"]


def _advance(chain, ctl, t, h, g, gd, hs, toe, slide, mu):
    """:func:`_split_step`; where the held toes come to need more horizontal force than the
    friction cone gives (``|F_z| > mu F_y`` at the step's end, below
    :data:`CONTACT_FLOOR`: the push unloads; above it the push has "slipped"), the step is
    redone with the toes held until ``|F_z| - mu F_y`` (linear in time) crosses zero and
    sliding after, the ground's force on the cone's edge (``kappa = -mu sign F_z``,
    :meth:`AdultChain.forward`). Returns the state and the increments."""
    d = _stage(chain, ctl, t, g, gd, hs.ce, toe, slide[0])
    f0 = chain.ground(d, gd, slide[2])["force"]
    state, incr, f1 = _split_step(chain, ctl, t, h, g, gd, hs, toe, slide)
    sign = np.sign(f1[:, 1])
    c0, c1 = sign * f0[:, 1] - mu * f0[:, 0], sign * f1[:, 1] - mu * f1[:, 0]
    weight = chain.mass * -chain.gravity[1]
    rows = (slide[0] == 0) & (c1 > 0) & (f1[:, 0] < CONTACT_FLOOR * weight)
    if not rows.any():
        return state, incr
    onset = (rows, _crossing(c0, c1, rows), np.where(rows, -mu * sign, slide[0]))
    again, more, _ = _split_step(chain, ctl, t, h, g, gd, hs, toe, slide, onset)
    return _pick(rows, again, state), _pick(rows, more, incr)


def _status(run, t, d, gr):
    """Why each candidate stops at this state ('' = it goes on)."""
    c = run.chain
    fy, fz = gr["force"][:, 0], gr["force"][:, 1]
    judged = fy >= CONTACT_FLOOR * c.mass * -c.gravity[1]
    st = np.full(len(fy), "", dtype=object)
    euler, _ = c.euler(d["g"])
    st[~c.skeleton.within_limits(euler, atol=1e-9)] = "limits"
    # (the sliding toes' force is on the cone's edge: rounding is not a slip)
    st[judged & (np.abs(fz) > run.mu * fy * (1 + 1e-9))] = "slipped"
    st[judged & ~run.toe & (gr["cop_z"] < c.heel[1])] = "fell"
    st[gr["com"][:, 0] < COLLAPSE_HEIGHT] = "collapsed"
    st[c.flexion(d["g"])[:, 1] <= KNEE_STRAIGHT] = "legs extended"
    st[fy <= 0] = "ground let go"
    return st, judged


def _update(run, t, d, gr, judged, energy):
    """Fold one state into the running statistics."""
    s, c = run.s, run.chain
    fy = gr["force"][:, 0]
    s["peak"] = np.maximum(s["peak"], fy)
    ratio = np.abs(gr["force"][:, 1]) / np.where(judged, fy, 1.0)
    s["friction"] = np.where(judged, np.maximum(s["friction"], ratio), s["friction"])
    flat = judged & ~run.toe
    s["margin"] = np.where(flat, np.minimum(s["margin"], gr["cop_z"] - c.heel[1]), s["margin"])
    flex = c.flexion(d["g"])
    low = gr["com"][:, 0] < s["low"]
    s["low"] = np.where(low, gr["com"][:, 0], s["low"])
    s["deepest"] = np.where(low[:, None], flex, s["deepest"])
    s["t_deepest"] = np.where(low, t, s["t_deepest"])
    more = flex > s["maxflex"]
    s["maxflex"] = np.where(more, flex, s["maxflex"])
    s["reversal"] = np.where(more, t, s["reversal"])
    s["heel"] = np.where(np.isnan(s["heel"]) & run.toe, t, s["heel"])
    s["slip"] = np.where(np.isnan(s["slip"]) & (run.kappa != 0), t, s["slip"])
    s["ke"] = np.maximum(s["ke"], gr["kinetic"])
    s["shoulder"] = np.maximum(s["shoulder"], np.abs(d["held"][:, 4]))
    s["drift"] = np.maximum(s["drift"], np.abs(energy - run.e0))


def _record(run, t, d, gr, energy):
    c = run.chain
    row = {"t": t, "g": d["g"].copy(), "gd": d["gd"].copy(), "force": gr["force"].copy()}
    row.update({"cop_z": gr["cop_z"].copy(), "com": gr["com"].copy(), "vcom": gr["vcom"].copy()})
    row.update({"kinetic": gr["kinetic"].copy(), "potential": c.potential(d["g"])})
    row["springs"] = c.elastic(d["g"])
    flex = c.flexion(d["g"])
    row["tendon"] = c.character.hill.tendon_energy(flex[:, _TO_HILL], run.hs).sum(-1)
    row["muscle_work"] = run.w_ce.sum(-1) + run.w_arm
    row.update({"dissipated": run.lost.copy(), "ledger": energy.copy(), "flexion": flex})
    row.update({"torques": d["torques"].copy(), "activation": run.hs.activation.copy()})
    row.update({"toe": run.toe.copy(), "shoulder_torque": d["held"][:, 4].copy()})
    row.update({"toe_offset": run.zt.copy(), "toe_rate": run.zd.copy()})
    row["index"] = run.idx.copy()
    run.history.append(row)


def push(chain, controls, dt=5e-4, t_max=1.5, mu=0.8, record=False) -> AdultPush:
    """Push a batch of N adults off the ground (module docstring).

    Parameters
    ----------
    chain : AdultChain
    controls : Controls
        N pushes.
    dt : float
        Step, s, in (0, 0.01]. The splitting is first order in practice: during each
        skeleton step a muscle's contractile element is held, so even a relaxed muscle's
        tendon resists the joint's motion for that step. Measured (8 % series-elastic
        strain, segment inertias; the tests' pushes): halving dt from 1 to 0.5 ms moves
        the take-off speed by 0.8 % (arms swinging) and 2.1 % (arms held), the dip by
        1.9 % and 1.6 %, the push duration by 3 ms and 2 ms. Use 2 ms to search, 0.5 ms
        to report.
    t_max : float
        Longest push, s.
    mu : float
        Friction coefficient.
    record : bool
        Keep every step's state in ``history`` (for one or a few candidates).

    Returns
    -------
    AdultPush
    """
    if not 0 < dt <= 0.01:
        raise JumpError(f"dt must be in (0, 0.01] s, got {dt}")
    if not 0 < t_max <= 5:
        raise JumpError(f"t_max must be in (0, 5] s, got {t_max}")
    run = _Run(chain, controls, mu, record)
    if not len(run.idx):
        return AdultPush(**run.out, history=run.history)
    t = 0.0
    d, gr = run.evaluate(t)
    _update(run, t, d, gr, np.ones(len(run.idx), bool), run.e0)
    for _ in range(int(np.ceil(t_max / dt))):
        if not len(run.idx):
            break
        prev, fy0 = run.snapshot(), gr["force"][:, 0]
        h = np.full(len(run.idx), dt)
        slide = (run.kappa, run.zt, run.zd)
        run.apply(*_advance(chain, run.ctl, t, h, run.g, run.gd, run.hs, run.toe, slide, mu))
        t += dt
        d, gr = run.evaluate(t)
        st, judged = _status(run, t, d, gr)
        times = np.full(len(st), t)
        go = st == "ground let go"
        if go.any():
            times[go] = run.takeoff(go, prev, t - dt, dt, fy0, d, gr)
        energy = run.energy(d["g"], gr["kinetic"], run.hs)
        _update(run, t, d, gr, judged & ~go, energy)
        if record:
            _record(run, t, d, gr, energy)
        done = st != ""
        if done.any():
            run.finish(done, st, times, d, gr)
            run.compact(~done)
            d = {
                k: v[~done] if isinstance(v, np.ndarray) and v.ndim and len(v) == len(done) else v
                for k, v in d.items()
            }
            gr = {k: v[~done] for k, v in gr.items()}
    if len(run.idx):
        run.finish(
            np.ones(len(run.idx), bool),
            np.full(len(run.idx), "timeout", object),
            np.full(len(run.idx), t),
            d,
            gr,
        )
    return AdultPush(**run.out, history=run.history)
