"""The energy-method jump as a stage machine, and :func:`simulate` (thesis 3.1, 3.6, 3.6.3).

"Our controller is made to be a module ... detecting and handling its condition at
each stage ... and ending control when it no longer has an appropriate response"
(chapter 1). The stages, each with an entry condition, a step and an exit:

1. **Path estimation** (3.5.1): ``v0``, ``a`` and the kinetic energy
   ``E_k = m |v0|^2 / 2`` the muscles must provide (3.6.1).
2. **Sample field** (3.6.1): every pelvis position of a grid in the balanced box,
   at once (:func:`jumplab.sampling.energy_field`); candidates store
   ``E_elastic >= (1 - eps) E_k``; the one with the least balance error wins.
   No candidate: status ``"infeasible"``, and the reason quotes both energies.
3. **Windup** (3.6.1, 3.3): the PD controller (k_p = k_d = 0.25) moves the pelvis
   towards the chosen sample frame by frame, the legs are re-solved with the
   feet planted, and the upper body rebalances with its own PD on the balance
   error. Exit: the pose stores the needed energy (and is bent at least
   ``min_windup_utilization``, the thesis's "forced degree of bend" for very
   strong muscles).
4. **Thrust** (3.6.3): explicit Euler; the pelvis velocity starts at 0 and gains
   ``a dt`` per frame. Exit: the legs are extended (every leg muscle's
   utilization below 0.1), or the next pelvis position is out of the planted legs'
   reach. With ``ik="ccd"`` the legs are solved by CCD warm-started from the
   previous frame; when CCD has not converged after ``ccd_iterations`` sweeps the
   clock is held and CCD iterates on ("we pause the simulation briefly and only
   iterate the solver until it converges"); held frames are counted.
5. **In air** (3.6.3): "the character translated by the calculated velocity from
   the path estimate", so at take-off the velocity switches to ``v0`` whatever
   the thrust reached (the result reports both), and ``v += g dt`` every frame:
   a parabola. The pose is frozen (no in-air controller in the thesis).
6. **Landing detection** (3.6.3): rays cast straight down from above the toe,
   heel and middle of each foot; while the body descends, the first frame in
   which a foot point reaches the surface below it ends the jump with status
   ``"landed"``. The contact time is solved exactly inside that frame (the flight
   is a known parabola), so the last frame is shorter than ``dt``.

The take-off point of the flight is the midpoint of the planted soles, which is
``spec.start``: the path estimate is for that point, and so the landing point
(midpoint of the soles at contact) is where the path estimate aimed.

**Torque methods** (``JumpSpec(method=...)``, :mod:`jumplab.torque`). Stages 2-4
change, the rest is shared: ``"torque_thesis"`` samples the thesis's 3.5.2
acceleration and accepts ``|a_des|^2 - a_des . a_calc <= eps |a_des|^2``, the
windup PD runs until the current pose passes that test, and the thrust turns each
leg joint with ``a_theta = tau / m`` (3.5.3); ``"torque"`` (corrected) uses the
J^T map of the joint torques to the feet, with gravity, and thrusts the pelvis
with that acceleration, feet planted. Both fly with v0 like the energy method and
report the speed their thrust really reached.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .balance import character_balance
from .control import WINDUP_KD, WINDUP_KP
from .errors import JumpError, as_vector, check_in_range, check_positive
from .ik import LegStance, ccd
from .kinematics import GRAVITY, kinetic_energy, takeoff_velocity, windup_acceleration
from .rotations import euler_to_matrix, matrix_to_euler
from .sampling import SampleField, energy_field, least_balance_error, solve_legs_analytic
from .scene import Scene
from .torque import (
    METHODS,
    TORQUE_MODELS,
    TorqueField,
    pose_acceleration,
    thesis_thrust_step,
    torque_field,
)

__all__ = ["JumpSpec", "Animation", "JumpResult", "simulate", "STAGES"]

#: Stage labels used in :attr:`Animation.stage`.
STAGES = ("windup", "thrust", "air")

_FOOT_POINTS = ("toe_l", "heel_l", "sole_l", "toe_r", "heel_r", "sole_r")


@dataclass(frozen=True)
class JumpSpec:
    """What the jump must do, and the controller's constants (thesis 3.2.1).

    Parameters
    ----------
    target : 3 floats
        Where the midpoint of the feet must land, m.
    t_air, t_windup : float
        Air time and thrust (windup) time, s, > 0 (thesis: 0.5 and 0.2).
    start : 3 floats
        Midpoint of the planted feet before the jump, m (on a surface).
    gravity : 3 floats
        m/s^2 (thesis: (0, -10, 0)).
    epsilon : float
        Error allowance in [0, 1). The thesis never states its value ("need to look
        this up"); we use 0.05.
    kp, kd : float
        Windup PD gains (thesis: 0.25, 0.25).
    balance_kp, balance_kd : float
        Upper-body rebalancing PD gains, rad of spine bend per m of balance error
        per m of lever (the thesis gives none).
    dt : float
        Frame time, s, in (0, t_windup] (default 1/60).
    grid : int or 3 ints
        Sample-field resolution (default 21 per axis). Odd sizes sample the
        character's mid-plane x = 0, where a symmetric character's deepest
        balanced crouches lie (at k = 20000: 339.9 J on 21^3, 334.8 J on 20^3).
    takeoff_utilization : float
        Legs are extended when every leg muscle's utilization is below this
        (thesis: 0.1).
    min_windup_utilization : float
        Least bend (largest leg utilization) the windup must reach.
    ik : {"analytic", "ccd"}
        How the legs are solved frame by frame. ``"ccd"`` is the thesis's solver
        with its held frames; ``"analytic"`` (default) is exact and fast.
    ccd_iterations : int
        CCD sweeps per frame, and per held frame (thesis: 30).
    max_held_frames : int
        Bound on held frames per thrust frame before the exact solution is used.
    max_windup_frames, max_air_time : int, float
        Bounds that keep a bad set-up from looping forever.
    method : {"energy", "torque_thesis", "torque"}
        Which windup/thrust to run: the energy method (3.6, default), the torque
        method exactly as 3.5 describes it, or the corrected torque method (joint
        torques mapped through the leg Jacobian, gravity included); see
        :mod:`jumplab.torque`.
    torque_model : {"energy", "thesis"}
        Joint torque of a muscle for ``method="torque"``: ``-dE/dtheta`` (default,
        consistent with the springs' energy) or the thesis's ``r_anchor k s``.
    """

    target: tuple
    t_air: float = 0.5
    t_windup: float = 0.2
    start: tuple = (0.0, 0.0, 0.0)
    gravity: tuple = tuple(GRAVITY)
    epsilon: float = 0.05
    kp: float = WINDUP_KP
    kd: float = WINDUP_KD
    balance_kp: float = 0.5
    balance_kd: float = 0.25
    dt: float = 1.0 / 60.0
    grid: object = 21
    takeoff_utilization: float = 0.1
    min_windup_utilization: float = 0.15
    ik: str = "analytic"
    ccd_iterations: int = 30
    max_held_frames: int = 20
    max_windup_frames: int = 600
    max_air_time: float = 60.0
    method: str = "energy"
    torque_model: str = "energy"

    def __post_init__(self):
        if self.method not in METHODS:
            raise JumpError(f"method must be one of {list(METHODS)}, got {self.method!r}")
        if self.torque_model not in TORQUE_MODELS:
            raise JumpError(
                f"torque_model must be one of {list(TORQUE_MODELS)}, got {self.torque_model!r}"
            )
        for name in ("target", "start", "gravity"):
            v = as_vector(name, getattr(self, name))
            if v.shape != (3,):
                raise JumpError(f"{name} must be one 3-vector (x, y, z), got shape {v.shape}")
            object.__setattr__(self, name, tuple(float(x) for x in v))
        for name in ("t_air", "t_windup"):
            object.__setattr__(self, name, float(check_positive(name, getattr(self, name), "s")))
        dt = float(check_positive("dt", self.dt, "s"))
        if dt > self.t_windup:
            raise JumpError(
                f"dt must lie in (0, t_windup] = (0, {self.t_windup:g}] s, got {self.dt!r}"
            )
        object.__setattr__(self, "dt", dt)
        object.__setattr__(
            self, "epsilon", float(check_in_range("epsilon", self.epsilon, 0, 1, high_open=True))
        )
        for name in ("kp", "kd", "balance_kp", "balance_kd"):
            check_in_range(name, getattr(self, name), 0, 1)
        check_in_range("takeoff_utilization", self.takeoff_utilization, 0, 1, low_open=True)
        check_in_range(
            "min_windup_utilization", self.min_windup_utilization, self.takeoff_utilization, 1
        )
        if self.ik not in ("analytic", "ccd"):
            raise JumpError(f"ik must be 'analytic' or 'ccd', got {self.ik!r}")
        for name in ("ccd_iterations", "max_held_frames", "max_windup_frames"):
            v = getattr(self, name)
            if int(v) != v or v < 1:
                raise JumpError(f"{name} must be a whole number >= 1, got {v!r}")
        check_positive("max_air_time", self.max_air_time, "s")

    @property
    def v0(self) -> np.ndarray:
        """Take-off velocity of the path estimate, m/s (3.5.1)."""
        return takeoff_velocity(self.target, self.t_air, self.start, self.gravity)

    @property
    def acceleration(self) -> np.ndarray:
        """Thrust acceleration ``v0 / t_windup``, m/s^2 (3.5.1, from rest)."""
        return windup_acceleration(self.v0, self.t_windup)


@dataclass
class Animation:
    """A pose per frame, everything the views need.

    Attributes
    ----------
    joint_names : tuple of str, (J,)
    times : ndarray, (F,)
        s from the start of the windup; uniform ``dt`` except the last frame,
        which is the exact moment of contact.
    positions : ndarray, (F, J, 3)
        World joint positions, m.
    rotations : ndarray, (F, J, 4)
        Local joint rotations as quaternions (x, y, z, w); the root's is the
        pelvis's world rotation.
    euler : ndarray, (F, J, 3)
        The same rotations as Euler angles (pitch, yaw, roll), rad.
    stage : ndarray of str, (F,)
        ``"windup"``, ``"thrust"`` or ``"air"``.
    com : ndarray, (F, 3)
        Centre of mass, m.
    elastic_energy : ndarray, (F,)
        Stored in the six leg muscles, J.
    balance_error : ndarray, (F, 2)
        (x, z) CoM offset from the centre of the start support polygon, m.
    """

    joint_names: tuple
    times: np.ndarray
    positions: np.ndarray
    rotations: np.ndarray
    euler: np.ndarray
    stage: np.ndarray
    com: np.ndarray
    elastic_energy: np.ndarray
    balance_error: np.ndarray

    def __len__(self):
        return len(self.times)

    def capture_indices(self, rate=10.0) -> np.ndarray:
        """Frames closest to every 1/rate s (the thesis captured 10 per second, chapter 5)."""
        r = float(check_positive("rate", rate, "Hz"))
        ticks = np.arange(0.0, self.times[-1] + 1e-12, 1.0 / r)
        return np.unique(np.abs(self.times[None, :] - ticks[:, None]).argmin(axis=1))

    def capture(self, rate=10.0) -> "Animation":
        """The animation sampled at ``rate`` Hz (the thesis's strips show one of five)."""
        i = self.capture_indices(rate)
        return Animation(
            self.joint_names, self.times[i], self.positions[i], self.rotations[i],
            self.euler[i], self.stage[i], self.com[i], self.elastic_energy[i],
            self.balance_error[i],
        )  # fmt: skip

    def joint(self, name: str) -> np.ndarray:
        """Positions (F, 3) of one joint."""
        return self.positions[:, self.joint_names.index(name)]


@dataclass
class JumpResult:
    """Outcome of :func:`simulate`.

    ``status`` is ``"landed"``, ``"infeasible"`` (no balanced crouch stores the
    energy; nothing was animated beyond the start pose) or ``"failed"`` (a stage
    could not finish: the windup did not reach the energy, the legs could not
    follow, or no surface was met); ``reason`` says why in plain words.
    """

    status: str
    reason: str
    spec: JumpSpec
    animation: Animation
    takeoff_velocity: np.ndarray
    needed_energy: float
    sample_field: SampleField | TorqueField | None = None
    landing_point: np.ndarray | None = None
    landing_surface: int | None = None
    thrust_velocity: np.ndarray | None = None
    diagnostics: dict = field(default_factory=dict)

    @property
    def landing_error(self) -> float:
        """Horizontal distance (m) from the landing point to the target (NaN if not landed)."""
        if self.landing_point is None:
            return float("nan")
        d = np.asarray(self.landing_point) - np.asarray(self.spec.target)
        return float(np.hypot(d[0], d[2]))


class _Recorder:
    """Collects frames; turns them into an :class:`Animation` at the end."""

    def __init__(self, character, centre_xz):
        self.ch = character
        self.centre = centre_xz
        self.t, self.euler, self.root, self.stage = [], [], [], []

    def add(self, t, root, euler, stage):
        self.t.append(float(t))
        self.root.append(np.array(root, dtype=float))
        self.euler.append(np.array(euler, dtype=float))
        self.stage.append(stage)

    def animation(self, positions=None):
        skel = self.ch.skeleton
        euler = np.array(self.euler)
        root = np.array(self.root)
        if positions is None:
            positions, _ = skel.forward_kinematics(root, euler)
        com = np.einsum("fjk,j->fk", positions, skel.masses) / skel.total_mass
        return Animation(
            skel.names, np.array(self.t), positions, skel.local_quaternions(euler), euler,
            np.array(self.stage), com, self.ch.muscle_energy(positions).sum(-1),
            com[:, [0, 2]] - self.centre,
        )  # fmt: skip


def _leg_chains(skel):
    ix = skel.index
    return {s: [ix[f"hip_{s}"], ix[f"knee_{s}"], ix[f"ankle_{s}"]] for s in "lr"}


def _leg_muscle_utilization(character, positions):
    return character.utilization(positions).max(axis=-1)


def _rebalance(character, euler, positions, centre_xz, prev_err, spec):
    """One frame of the upper-body PD (3.3): bend the spine against the balance error."""
    skel = character.skeleton
    ix = skel.index
    c = np.einsum("jk,j->k", positions, skel.masses) / skel.total_mass
    err = c[[0, 2]] - centre_xz
    upper = [ix["spine"], ix["neck"], ix["head"]]
    mu = skel.masses[upper]
    lever = max(
        float(np.linalg.norm((positions[upper] * mu[:, None]).sum(0) / mu.sum()
                             - positions[ix["spine"]])), 0.05)  # fmt: skip
    share = mu.sum() / skel.total_mass
    u = (spec.balance_kp * err + spec.balance_kd * (err - prev_err)) / (lever * share)
    e = euler.copy()
    # CoM forward (+z) -> bend back (negative pitch); CoM left (+x) -> roll towards -x (+roll)
    e[ix["spine"], 0] -= u[1]
    e[ix["spine"], 2] += u[0]
    e[ix["spine"]] = np.clip(e[ix["spine"]], skel.limits[ix["spine"], :, 0],
                             skel.limits[ix["spine"], :, 1])  # fmt: skip
    return e, err


class _Legs:
    """Solves the planted legs for one pelvis position per frame (analytic or warm CCD)."""

    def __init__(self, character, stance, spec):
        self.ch, self.stance, self.spec = character, stance, spec
        self.skel = character.skeleton
        self.chains = _leg_chains(self.skel)
        self.held = 0
        self.fallbacks = 0

    def solve(self, pelvis, euler_prev, hold=False):
        """Leg Euler angles for ``pelvis``; returns (euler (J,3), feasible)."""
        e_an, _, _, _, ok = solve_legs_analytic(self.ch, pelvis, self.stance)
        e = euler_prev.copy()
        legs = [j for c in self.chains.values() for j in c]
        if self.spec.ik == "analytic" or not ok[0]:
            e[legs] = e_an[0, legs]
            return e, bool(ok[0])
        for s, chain in self.chains.items():
            hip = pelvis + self.skel.offsets[chain[0]]
            start = euler_prev[chain]
            held = -1
            while True:
                res = ccd(hip, np.eye(3), self.skel.offsets[chain], self.skel.limits[chain],
                          self.stance.ankle[s], start, max_iter=self.spec.ccd_iterations)  # fmt: skip
                start = res.euler[0]
                held += 1
                if res.converged[0] or not hold or held >= self.spec.max_held_frames:
                    break
            self.held += held
            if not res.converged[0]:
                # CCD could not keep up within the bound: use the exact answer so the
                # planted foot does not slide, and count it
                self.fallbacks += 1
                start = e_an[0, chain]
            e[chain[:2]] = start[:2]
            shank = euler_to_matrix(start[0]) @ euler_to_matrix(start[1])
            ank = matrix_to_euler(shank.T @ self.stance.foot_rotation[s])
            e[chain[2]] = np.clip(ank, self.skel.limits[chain[2], :, 0],
                                  self.skel.limits[chain[2], :, 1])  # fmt: skip
        return e, True


def _feasible_step(legs, pelvis, step, euler, keep, hold=False):
    """Take the pelvis ``step`` if the planted legs can follow; else shrink part of it.

    With the feet flat the ankle's dorsiflexion limit bounds how far the pelvis may
    be ahead of the feet at a given depth, so a straight path from standing to a
    deep crouch (or back up and forward) can leave the reachable set although
    both ends lie inside it. Like a person who sits back before going down, the
    windup keeps the horizontal part of its step and slows the descent
    (``keep="horizontal"``); the thrust keeps rising and slows its forward or
    sideways part (``keep="vertical"``). Returns (pelvis, euler, ok).
    """
    step = np.asarray(step, dtype=float)
    vertical = np.array([0.0, step[1], 0.0])
    horizontal = step - vertical
    for f in (1.0, 0.5, 0.25, 0.125, 0.0):
        trial = horizontal + f * vertical if keep == "horizontal" else vertical + f * horizontal
        p = pelvis + trial
        e, ok = legs.solve(p, euler, hold=hold)
        if ok:
            return p, e, True
    return pelvis, euler, False


_FIELD_CACHE: dict = {}


def _field(character, grid, epsilon):
    """The sample field depends on the character only (not on the target): compute it once.

    A slider that moves the target then re-simulates without re-sampling. The cache
    keeps the last few characters (they are immutable, so a cached field is never stale).
    """
    key = (character, np.asarray(grid).tobytes(), float(epsilon))
    if key not in _FIELD_CACHE:
        if len(_FIELD_CACHE) >= 8:
            _FIELD_CACHE.pop(next(iter(_FIELD_CACHE)))
        _FIELD_CACHE[key] = energy_field(character, grid=grid, epsilon=epsilon)
    return _FIELD_CACHE[key]


_TORQUE_FIELD_CACHE: dict = {}


def _torque_options(spec):
    return {} if spec.method == "torque_thesis" else {"torque_model": spec.torque_model}


def _torque_field(character, spec):
    """The torque methods' sample field, cached like :func:`_field` (it does not depend on
    the target; the thesis's dp/dt readings and gravity are part of the key)."""
    key = (character, np.asarray(spec.grid).tobytes(), float(spec.epsilon), spec.method,
           spec.torque_model, spec.gravity, spec.t_windup, spec.dt)  # fmt: skip
    if key not in _TORQUE_FIELD_CACHE:
        if len(_TORQUE_FIELD_CACHE) >= 8:
            _TORQUE_FIELD_CACHE.pop(next(iter(_TORQUE_FIELD_CACHE)))
        _TORQUE_FIELD_CACHE[key] = torque_field(
            character, spec.method, spec.grid, spec.epsilon, gravity=spec.gravity,
            t_windup=spec.t_windup, dt=spec.dt, **_torque_options(spec))  # fmt: skip
    return _TORQUE_FIELD_CACHE[key]


def _torque_pose_acceleration(character, spec, pos, euler):
    """``a_calc`` (3,) of one pose for the spec's torque method."""
    return pose_acceleration(
        character,
        spec.method,
        pos[None],
        euler[None],
        gravity=spec.gravity,
        t_windup=spec.t_windup,
        dt=spec.dt,
        **_torque_options(spec),
    )[0]


def _torque_infeasible_reason(character, field_, spec, a):
    """Plain words for a torque field without candidates, with the spring scale that would do."""
    norm = float(np.linalg.norm(a))
    need = (1 - spec.epsilon) * norm
    best = field_.best_projection
    ahat = a / norm
    acc = field_.acceleration[field_.usable]
    if spec.method == "torque":
        g = np.array(spec.gravity)
        push = (acc - g) @ ahat  # the legs' share scales with k; gravity's does not
        lift = need - float(g @ ahat)
        how = ("the legs' joint torques, mapped through the leg Jacobians to the ground (J^T, "
               "gravity included),")  # fmt: skip
    else:
        push, lift = acc @ ahat, need
        how = "the thesis's muscle terms (3.5.2, no gravity)"
    ok = push > 0
    scale = float(np.min(lift / push[ok])) if ok.any() else float("inf")
    return (
        f"The jump needs a_des = {np.round(a, 2).tolist()} m/s^2 (|a_des| = {norm:.2f}; the test "
        f"|a_des|^2 - a_des . a_calc <= {spec.epsilon:g} |a_des|^2 asks for a_calc . a_hat_des >= "
        f"{need:.2f} m/s^2), but with the feet planted and balanced {how} accelerate the centre "
        f"of mass by at most {best:.2f} m/s^2 along a_des. Springs {scale:.3f} times as stiff "
        f"(k = {np.round(scale * character.k).astype(int).tolist()} N/m), a longer windup, a "
        f"longer air time or a nearer target would do it."
    )


def _thrust_planted(character, spec, legs, pelvis, euler, t, rec, centre, prev_bal, a):
    """Stage 4 with the feet planted (3.6.3): explicit Euler on the pelvis.

    The energy method accelerates by the constant ``a``; the corrected torque method
    by the pose's own ``(F_l + F_r) / m + g``. Returns (v, pelvis, euler, t, frames,
    take-off reason), or a failure reason (str).
    """
    skel = character.skeleton
    dt = spec.dt
    v = np.zeros(3)
    thrust_frames = 0
    while True:
        pos, _ = skel.forward_kinematics(pelvis, euler)
        if _leg_muscle_utilization(character, pos) < spec.takeoff_utilization:
            reason = "legs extended"
            break
        acc = a if spec.method == "energy" else _torque_pose_acceleration(character, spec, pos,
                                                                           euler)  # fmt: skip
        v_next = v + acc * dt
        p_next, e_next, ok = _feasible_step(legs, pelvis, v_next * dt, euler, keep="vertical",
                                            hold=True)  # fmt: skip
        if not ok:
            reason = "legs at full reach"
            break
        v_next = (p_next - pelvis) / dt  # what the pelvis really did this frame
        pos_next, _ = skel.forward_kinematics(p_next, e_next)
        e_next, prev_bal = _rebalance(character, e_next, pos_next, centre, prev_bal, spec)
        v, pelvis, euler = v_next, p_next, e_next
        t += dt
        thrust_frames += 1
        rec.add(t, pelvis, euler, "thrust")
        if spec.method == "torque" and v[1] <= 0:
            return (
                f"thrust: the legs' push fell below the body's weight before they extended "
                f"(a = {np.round(acc, 2).tolist()} m/s^2 after {thrust_frames} frames)."
            )
        if thrust_frames > 10 * int(np.ceil(spec.t_windup / dt)) + 100:
            return "thrust: the legs never extended."
    return v, pelvis, euler, t, thrust_frames, reason


def _thrust_torque_thesis(character, spec, pelvis, euler, t, rec):
    """Stage 4 of the torque method as 3.5.3 has it: ``a_theta = tau / m``, explicit Euler on
    every leg joint's angular velocity and angle, airborne at full extension
    (:func:`jumplab.torque.thesis_thrust_step`). Nothing keeps the feet planted."""
    skel = character.skeleton
    dt = spec.dt
    omega = np.zeros(len(character.muscles))
    v = np.zeros(3)
    frames = 0
    while True:
        pos, _ = skel.forward_kinematics(pelvis, euler)
        util = _leg_muscle_utilization(character, pos)
        if util < spec.takeoff_utilization:
            return v, pelvis, euler, t, frames, "legs extended"
        new_pelvis, new_euler, omega = thesis_thrust_step(character, pelvis, euler, omega, dt)
        if np.array_equal(new_euler, euler):
            return (
                f"thrust: every leg joint is at a limit or without torque while the legs are "
                f"still bent (utilization {util:.2f} >= {spec.takeoff_utilization:g})."
            )
        v = (new_pelvis - pelvis) / dt
        pelvis, euler = new_pelvis, new_euler
        t += dt
        frames += 1
        rec.add(t, pelvis, euler, "thrust")
        if frames > 10 * int(np.ceil(spec.t_windup / dt)) + 100:
            return (f"thrust: after {frames} frames of a_theta = tau / m the legs are still bent "
                    f"(utilization {util:.2f}).")  # fmt: skip


def _check_scene(spec, scene):
    if scene.contains(np.array(spec.target) + [0, 1e-9, 0]):
        raise JumpError(f"target {spec.target} lies inside a box of the scene; aim on a surface")
    below = scene.raycast_down(np.array(spec.start) + [0, 1e-6, 0])
    if not below.hit or below.distance > 1e-3:
        raise JumpError(
            f"start {spec.start} must be on a surface (the ground or a box top): the feet "
            f"would stand {below.distance:.3f} m above it"
        )


def simulate(character, spec: JumpSpec, scene: Scene | None = None) -> JumpResult:
    """Simulate the jump from ``spec.start`` to ``spec.target`` (thesis 3.6; 3.5 for the
    torque methods, ``spec.method``).

    Parameters
    ----------
    character : Character
    spec : JumpSpec
    scene : Scene, optional
        Default: flat ground.

    Returns
    -------
    JumpResult
        Never raises for a jump that merely cannot be done: the status says why.
        Same inputs give the same result, bit for bit (no randomness).

    Raises
    ------
    JumpError
        For invalid input (see :class:`JumpSpec`), a target inside a box, or a start
        that is not on a surface.
    """
    scene = Scene.flat() if scene is None else scene
    if not isinstance(spec, JumpSpec):
        raise JumpError(f"spec must be a jumplab.JumpSpec, got {type(spec).__name__}")
    _check_scene(spec, scene)
    skel = character.skeleton
    ix = skel.index
    start = np.array(spec.start)
    g = np.array(spec.gravity)
    dt = spec.dt

    # stage 1: path estimation
    v0 = spec.v0
    a = spec.acceleration
    m = character.mass
    e_k = float(kinetic_energy(m, v0))

    # the standing pose on the start surface
    root0 = start + skel.offsets[0]
    euler = skel.rest_pose()
    stance = LegStance.from_pose(character, root0, euler)
    pos0, _ = skel.forward_kinematics(root0, euler)
    centre = character_balance(character, pos0)["corners"].mean(0)[[0, 2]]
    rec = _Recorder(character, centre)
    rec.add(0.0, root0, euler, "windup")
    diag = {"needed_energy": e_k, "held_frames": 0, "ik_fallbacks": 0}

    def result(status, reason, **kw):
        return JumpResult(status, reason, spec, rec.animation(), v0, e_k, diagnostics=diag, **kw)

    # stage 2: the sample field (relative to the start: the box moves with the feet)
    if spec.method == "energy":
        field_ = replace(_field(character, spec.grid, spec.epsilon), needed_energy=e_k)
        field_.pelvis = field_.pelvis + start
        # the thesis's "forced degree of bend": a candidate must be bent enough for a thrust
        cand = field_.candidates & (field_.utilization.max(-1) >= spec.min_windup_utilization)
        diag["max_storable_energy"] = field_.max_storable
        if not cand.any():
            per_kg = 0.5 * float(np.dot(v0, v0))
            return result(
                "infeasible",
                f"The jump needs {e_k:.1f} J of kinetic energy (1/2 x {m:.1f} kg x "
                f"{np.linalg.norm(v0):.2f}^2 m^2/s^2), but while balanced with its feet planted "
                f"the character's muscles can store at most {field_.max_storable:.1f} J "
                f"(epsilon = {spec.epsilon:g} allows {100 * spec.epsilon:.0f} % less). A character "
                f"of this strength could make this jump weighing at most "
                f"{field_.max_storable / ((1 - spec.epsilon) * per_kg):.1f} kg, or with stronger "
                f"springs, a longer air time, or a nearer target.",
                sample_field=field_,
            )
        geometry = field_
        need = (1 - spec.epsilon) * e_k

        def windup_done(pos, euler):
            stored = float(character.muscle_energy(pos).sum())
            return (
                stored >= need
                and _leg_muscle_utilization(character, pos) >= spec.min_windup_utilization
            ), stored

        def windup_shortfall(stored):
            return f"the pose stores {stored:.1f} J of the {need:.1f} J needed."
    else:
        field_ = _torque_field(character, spec).with_desired(a)
        geometry = replace(field_.geometry, needed_energy=e_k)
        geometry.pelvis = geometry.pelvis + start
        field_.geometry = geometry
        cand = field_.candidates & (field_.utilization.max(-1) >= spec.min_windup_utilization)
        diag["max_storable_energy"] = geometry.max_storable
        diag["best_acceleration_projection"] = field_.best_projection
        if not cand.any():
            return result("infeasible", _torque_infeasible_reason(character, field_, spec, a),
                          sample_field=field_)  # fmt: skip
        a_tol = spec.epsilon * float(np.dot(a, a))

        def windup_done(pos, euler):
            a_now = _torque_pose_acceleration(character, spec, pos, euler)
            err = float(np.dot(a, a) - np.dot(a, a_now))
            return (
                err <= a_tol
                and _leg_muscle_utilization(character, pos) >= spec.min_windup_utilization
            ), a_now

        def windup_shortfall(a_now):
            return (f"the pose gives a_calc . a_hat_des = {np.dot(a_now, a) / np.linalg.norm(a):.2f}"
                    f" m/s^2 of the {(1 - spec.epsilon) * np.linalg.norm(a):.2f} m/s^2 needed.")  # fmt: skip

    chosen = least_balance_error(cand, field_.balance_error)
    goal = field_.pelvis[chosen]
    diag["chosen_sample"] = chosen
    diag["chosen_pelvis"] = goal

    legs = _Legs(character, stance, spec)

    # stage 3: windup. The PD drives the pelvis towards the chosen sample along a
    # chain of usable samples (the straight line may cross poses the legs cannot
    # take); the derivative acts on the pelvis's motion, so switching to the next
    # waypoint gives no kick.
    route = geometry.pelvis[geometry.path_from_standing(chosen)]
    diag["windup_route_samples"] = len(route)
    pelvis = root0.copy()
    prev_pelvis = pelvis.copy()
    prev_bal = np.zeros(2)
    t = 0.0
    spacing = float(np.min([np.ptp(geometry.pelvis[:, i]) / (n - 1) for i, n in
                            enumerate(geometry.shape)]))  # fmt: skip
    w = 0
    reached = None
    for _frame in range(spec.max_windup_frames):
        while w < len(route) - 1 and np.linalg.norm(route[w] - pelvis) < spacing:
            w += 1
        err = route[w] - pelvis
        step = spec.kp * err + spec.kd * (err - (route[w] - prev_pelvis))
        prev_pelvis = pelvis
        new_pelvis, new_euler, ok = _feasible_step(legs, pelvis, step, euler, keep="horizontal")
        if not ok:
            return result("failed", f"windup: the legs cannot reach the planted feet with the "
                          f"pelvis at {np.round(pelvis + step, 3).tolist()} m.", sample_field=field_)  # fmt: skip
        pos, _ = skel.forward_kinematics(new_pelvis, new_euler)
        new_euler, prev_bal = _rebalance(character, new_euler, pos, centre,
                                         prev_bal, spec)  # fmt: skip
        pelvis, euler = new_pelvis, new_euler
        t += dt
        rec.add(t, pelvis, euler, "windup")
        pos, _ = skel.forward_kinematics(pelvis, euler)
        done, reached = windup_done(pos, euler)
        if done:
            break
    else:
        return result("failed", f"windup: after {spec.max_windup_frames} frames "
                      + windup_shortfall(reached), sample_field=field_)  # fmt: skip
    diag["windup_frames"] = len(rec.t) - 1
    if spec.method == "energy":
        diag["windup_energy"] = reached
    else:
        diag["windup_energy"] = float(character.muscle_energy(pos).sum())
        diag["windup_acceleration"] = reached
    diag["windup_depth"] = float(root0[1] - pelvis[1])

    # stage 4: thrust
    if spec.method == "torque_thesis":
        out = _thrust_torque_thesis(character, spec, pelvis, euler, t, rec)
    else:
        out = _thrust_planted(character, spec, legs, pelvis, euler, t, rec, centre, prev_bal, a)
    if isinstance(out, str):
        return result("failed", out, sample_field=field_)
    v, pelvis, euler, t, thrust_frames, diag["takeoff_reason"] = out
    diag["thrust_frames"] = thrust_frames
    diag["held_frames"] = legs.held
    diag["ik_fallbacks"] = legs.fallbacks
    diag["takeoff_time"] = t
    diag["thrust_speed"] = float(np.linalg.norm(v))
    if spec.method != "energy":
        feet_ix = [ix[n] for n in _FOOT_POINTS]
        pos_end, _ = skel.forward_kinematics(pelvis, euler)
        diag["foot_slide"] = float(np.linalg.norm(pos_end[feet_ix] - pos0[feet_ix], axis=-1).max())

    # stage 5 and 6: in air, a rigid translation along the parabola; landing detection
    pos_to, _ = skel.forward_kinematics(pelvis, euler)
    feet = [ix[n] for n in _FOOT_POINTS]
    # the path estimate is for the feet's midpoint, which is `start` at take-off
    offset = pos_to - start  # every joint relative to the flight point
    above = 0.5  # rays start this far above each foot point (3.6.3: "starting above")
    n_air = int(np.ceil(spec.max_air_time / dt))
    tau_prev = 0.0
    landed = None
    min_clear = np.inf
    for k in range(1, n_air + 1):
        tau = k * dt
        p = start + v0 * tau + 0.5 * g * tau * tau
        fp = p + offset[feet]
        vy = v0[1] + g[1] * tau
        hits = scene.raycast_down(fp + [0, above, 0])
        surf = np.where(hits.hit, hits.point[:, 1], -np.inf)
        gap = fp[:, 1] - surf
        over = np.isfinite(gap)
        if vy < 0 and np.any(over & (gap <= 0)):
            landed = (tau_prev, tau, surf, hits.surface)
            break
        if over.any():  # how close the feet come to the scene in flight (< 0: they clip it)
            min_clear = min(min_clear, float(gap[over].min()))
        rec.add(diag["takeoff_time"] + tau, p + offset[0], euler, "air")
        tau_prev = tau
    diag["min_clearance_in_flight"] = min_clear
    if landed is None:
        return result("failed", f"in air: no surface below the feet within "
                      f"{spec.max_air_time:g} s of flight.", sample_field=field_,
                      thrust_velocity=v)  # fmt: skip
    t0, t1, surf, surface_ids = landed
    # exact contact: each foot point's height is y0 + v0y tau + g tau^2 / 2 (rigid flight)
    y0 = start[1] + offset[feet, 1]
    qa, qb = 0.5 * g[1], v0[1]
    taus = []
    for i in range(len(feet)):
        if not np.isfinite(surf[i]):
            continue
        cc = y0[i] - surf[i]
        disc = qb * qb - 4 * qa * cc
        if disc < 0:
            continue
        for r in ((-qb - np.sqrt(disc)) / (2 * qa), (-qb + np.sqrt(disc)) / (2 * qa)):
            if t0 - 1e-12 <= r <= t1 + 1e-12 and v0[1] + g[1] * r <= 0:
                taus.append((r, i))
    tc, first = min(taus) if taus else (t1, int(np.argmin(fp[:, 1] - surf)))
    p = start + v0 * tc + 0.5 * g * tc * tc
    rec.add(diag["takeoff_time"] + tc, p + offset[0], euler, "air")
    soles = p + offset[[ix["sole_l"], ix["sole_r"]]]
    landing = soles.mean(0)
    landing[1] = float(surf[first])
    diag["air_time"] = tc
    diag["landing_time"] = diag["takeoff_time"] + tc
    res = result(
        "landed",
        f"Landed {np.hypot(*(landing - np.array(spec.target))[[0, 2]]) * 100:.2f} cm from the "
        f"target after {tc:.3f} s in the air.",
        sample_field=field_, thrust_velocity=v, landing_point=landing,
        landing_surface=int(surface_ids[first]),
    )  # fmt: skip
    if spec.method != "energy":
        res.reason += (
            f" The thrust reached {np.linalg.norm(v):.2f} m/s of the path estimate's "
            f"{np.linalg.norm(v0):.2f} m/s; as in 3.6.3 the flight uses v0."
        )
    return res
