"""In-air control: an articulated flight with exactly conserved angular momentum (issue 10).

At take-off the body is the character's point masses. In the air only gravity
acts, so the CoM ``c`` follows its parabola exactly and the angular momentum
``L`` about the CoM stays at its take-off value. People still move in the air:
the *shape* (every joint's Euler angles except the root's orientation) follows
a prescribed smooth trajectory (:class:`Shape`, a quintic from the take-off
pose, moving at the push's joint rates, to a landing pose at rest: hips and
knees flexed, trunk leaning), and the root's
world orientation ``R`` turns so that ``L`` stays constant.

With ``r_j(s)`` the offsets of the point masses from their CoM in the root's
frame (forward kinematics with the root at the origin, unrotated), the world
offsets are ``R r_j`` and the velocities ``c' + omega x R r_j + R r_j'``, so

    L = I(s, R) omega + R h(s, s'),   h = sum_j m_j r_j x r_j'

(``I`` the inertia about the CoM in the world, ``h`` the momentum of the
relative motion) and ``omega = R I_0(s)^-1 (R^T L - h)``: a torque-free
rotation whose inertia changes with the shape, integrated as a unit quaternion
by classical Runge-Kutta at :data:`H_AIR` (the shape's quantities at the
sub-step's start, middle and end; ``r'`` by a central difference of the
forward kinematics along the shape's velocity). With a still shape (``s' = 0``)
this is exactly :mod:`.flight`'s rigid flight.

Moving the limbs costs muscle work: the joint torques that drive the shape do
work equal to the change of the kinetic energy of the motion about the CoM
(gravity does no work on it), ``W(t) = T_rel(t) - T_rel(0)``, so kinetic +
potential - ``W`` stays constant. Touch-down is the first instant a joint or a
corner of a foot block reaches the ground or a box (signed distances; the
instant found inside the sub-step by :func:`.flight.first_touch`), as in :mod:`.flight`.
"""

from __future__ import annotations

import pickle
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np

from ..errors import JumpError, check_finite
from ..rotations import euler_to_matrix, matrix_to_euler
from . import inair_nb
from .flight import CLEARANCE, H_AIR, _gap, _qdot, first_touch, matrix
from .inair_ref import (  # noqa: F401 (the readable references, read as inair.* by the tests)
    _float_stepper,
    _root_frame_kinematics,
    reference_points,
    reference_state,
)
from .shape import Shape, launch

__all__ = [
    "TakeOff",
    "Shape",
    "launch",
    "takeoff_state",
    "fly_shaped",
    "flight_state",
    "touchdown",
]

#: Time step of the central difference that gives the shape's point velocities, s.
EPS = 1e-6


@dataclass(frozen=True)
class TakeOff:
    """The state the push leaves: where the flight starts.

    Attributes
    ----------
    com, com_velocity : (3,)
        CoM position (m) and velocity (m/s) at take-off.
    angular_momentum : (3,)
        About the CoM, kg m^2/s (conserved in the air).
    euler : (J, 3)
        Joint Euler angles at take-off, rad; row 0 is the root's world orientation.
    gravity : (3,)
        m/s^2.
    euler_rate : (J, 3), optional
        The joints' Euler-angle rates at take-off, rad/s (default 0: a pose at rest, as
        the locked flight leaves); the in-air shape starts with them (:class:`Shape`).
    """

    com: np.ndarray
    com_velocity: np.ndarray
    angular_momentum: np.ndarray
    euler: np.ndarray
    gravity: np.ndarray = (0.0, -10.0, 0.0)
    euler_rate: np.ndarray | None = None

    def __post_init__(self):
        for name in ("com", "com_velocity", "angular_momentum", "gravity"):
            v = check_finite(name, getattr(self, name))
            if v.shape != (3,):
                raise JumpError(f"{name} must be a 3-vector, got shape {v.shape}")
            object.__setattr__(self, name, v)
        e = check_finite("euler", self.euler)
        if e.ndim != 2 or e.shape[1] != 3:
            raise JumpError(f"euler must have shape (J, 3), got {e.shape}")
        object.__setattr__(self, "euler", e)
        rate = (
            np.zeros(e.shape)
            if self.euler_rate is None
            else check_finite("euler_rate", self.euler_rate)
        )
        if rate.shape != e.shape:
            raise JumpError(f"euler_rate must have shape {e.shape} like euler, got {rate.shape}")
        object.__setattr__(self, "euler_rate", rate)

    @property
    def rotation(self) -> np.ndarray:
        """The root's world orientation at take-off as a quaternion (w, x, y, z)."""
        return _quaternion(euler_to_matrix(self.euler[0]))


def _quaternion(r):
    """Unit quaternion (w, x, y, z) of one rotation matrix (Shepperd's largest-term branch)."""
    t = np.trace(r)
    k = int(np.argmax([t, r[0, 0], r[1, 1], r[2, 2]]))
    if k == 0:
        s = 2.0 * np.sqrt(1.0 + t)
        q = [0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
    else:
        i, j, m = k - 1, k % 3, (k + 1) % 3
        s = 2.0 * np.sqrt(1.0 + r[i, i] - r[j, j] - r[m, m])
        q = np.zeros(4)
        q[0], q[1 + i] = (r[m, j] - r[j, m]) / s, 0.25 * s
        q[1 + j], q[1 + m] = (r[j, i] + r[i, j]) / s, (r[m, i] + r[i, m]) / s
    q = np.asarray(q, dtype=float)
    return q / np.linalg.norm(q) * (1.0 if q[0] >= 0 else -1.0)


def takeoff_state(jump, gravity=(0.0, -10.0, 0.0)):
    """The :class:`TakeOff` of a :class:`~jumplab.dynamics.DynamicJump` (its flight's start).

    The CoM's take-off velocity and ``L`` come from ``jump.takeoff``, the CoM's
    take-off position from the first air frame (back along the parabola), the
    joints' angles from the frozen pose of the air frames and the root's
    orientation from the last stance frame (the planted pelvis: the locked flight
    starts unrotated from it). ``gravity`` is the jump's, m/s^2.
    """
    st = np.asarray(jump.frames["stage"])
    air = np.flatnonzero(st == "air")
    if not air.size or air[0] == 0:
        raise JumpError("the jump has no stance and air frames (it never took off)")
    i = air[0]
    t = float(jump.frames["times"][i] - jump.takeoff["time"])
    v = np.asarray(jump.takeoff["com_velocity"], dtype=float)
    g = np.asarray(gravity, dtype=float)
    euler = np.array(jump.frames["euler"][i], dtype=float)
    euler[0] = jump.frames["euler"][i - 1][0]
    return TakeOff(
        jump.frames["com"][i] - v * t - 0.5 * g * t * t,
        v,
        jump.takeoff["angular_momentum"],
        euler,
        g,
    )


def _points(character, e):
    """Root-frame points (..., J + 8, 3): the joints, then the 4 corners of each foot block
    (compiled, :func:`.inair_nb.points`: the same bits as :func:`reference_points`)."""
    return inair_nb.points(character, e)


def _shape_state(character, shape, t):
    """Offsets from the CoM (K, N, P, 3), their rates, inertia (K, N, 3, 3) and ``h`` (K, N, 3)
    (compiled, :func:`.inair_nb.mass_state`: the same bits as :func:`reference_state`)."""
    if REFERENCE[0]:
        e, de = shape.at(t)
        ahead, behind = _points(character, np.stack([e + EPS * de, e - EPS * de]))  # one FK call
        return reference_state(character, ahead, behind, EPS)
    (h, dh), step, braked = shape.weights(t)
    b, db = np.zeros((2,) + h.shape) if braked is None else braked
    start, rate = (np.require(a, float, ["C", "W"]) for a in (shape.start, shape.rate))
    poses = inair_nb.central_poses(
        start, step, rate, np.stack([h, dh, b, db]), braked is not None, EPS
    )
    ahead, behind = _points(character, poses)
    lead, pts = ahead.shape[:-2], ahead.shape[-2:]
    a, b = (np.ascontiguousarray(x.reshape(-1, *pts)) for x in (ahead, behind))
    m = np.ascontiguousarray(character.skeleton.masses, dtype=float)
    out = inair_nb.mass_state(a, b, m, float(m.sum()), 2 * EPS)
    r, dr, inertia, h = (x.reshape(lead + x.shape[1:]) for x in out)
    return SimpleNamespace(r=r, dr=dr, inertia=inertia, h=h)


def _spin(q, inv, h, ang):
    """Quaternion rate (K, 4) for orientation ``q`` with body inertia inverse and ``h`` (K, ...)."""
    return _qdot(q, inv, np.broadcast_to(ang, q[:, 1:].shape), h)


def _step(q, inv, h, ang, dt):
    """One RK4 step of length ``dt`` (K,); ``inv``, ``h`` at the step's start, middle, end."""
    stages = [(inv[:, i], h[:, i]) for i in range(3)]
    return _rk4(q, stages, np.broadcast_to(ang, q[:, 1:].shape), dt)


def _rk4(q, stages, ang, dt):
    """:func:`_step` with the inverse inertia and ``h`` of the three stages as (K, ...) arrays."""
    dt = np.asarray(dt, dtype=float).reshape(-1, 1) * np.ones((len(q), 1))
    (i0, h0), (i1, h1), (i2, h2) = stages
    a = _qdot(q, i0, ang, h0)
    b = _qdot(q + 0.5 * dt * a, i1, ang, h1)
    c = _qdot(q + 0.5 * dt * b, i1, ang, h1)
    d = _qdot(q + dt * c, i2, ang, h2)
    out = q + dt * (a + 2 * b + 2 * c + d) / 6
    return out / np.linalg.norm(out, axis=-1, keepdims=True)


def _parabola(takeoff, t):
    t = np.asarray(t, dtype=float)[..., None]
    return takeoff.com + takeoff.com_velocity * t + 0.5 * takeoff.gravity * t * t


def _distance(points, scene):
    """Signed distance (...) of points to the nearest solid and which one (-1 ground, i box i)."""
    d = [points[..., 1] - scene.ground_height]
    for b in scene.boxes:
        q = np.abs(points - np.asarray(b.center, dtype=float)) - 0.5 * np.asarray(b.size, float)
        d.append(np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(-1), 0.0))
    d = np.stack(d, -1)
    return d.min(-1), d.argmin(-1) - 1


def _gaps(points, scene):
    """The first output of :func:`_distance` alone (the per-step test)."""
    return _distance(points, scene)[0] if scene.boxes else points[..., 1] - scene.ground_height


def _advance(character, takeoff, shape, q0, t0, dt, held=None):
    """Orientation (K, 4) and world points (K, P, 3) ``dt`` (K,) after ``q0`` at times ``t0``.

    ``held``: the shape's state if every row's shape is already still (it is the same at
    every later time: the quintic ends with zero rate), so it is not recomputed."""
    t = t0[:, None] + np.asarray(dt, dtype=float)[:, None] * np.array([0.0, 0.5, 1.0])
    s = _shape_state(character, shape, t) if held is None else _repeat(held, 3)
    ang = np.broadcast_to(takeoff.angular_momentum, (len(q0), 3))
    q = _step(q0, np.linalg.inv(s.inertia), s.h, ang, dt)
    x = _parabola(takeoff, t[:, 2])[:, None] + np.einsum("kab,kpb->kpa", matrix(q), s.r[:, 2])
    return q, x


def _touches(d, armed):
    return np.any((armed & (d <= 0)) | (d < -CLEARANCE), axis=-1)


def fly_shaped(character, takeoff, shape, scene, t_max=2.0, record=False, iterations=30, h=H_AIR):
    """Fly K shape trajectories from one take-off until a point touches a surface.

    Parameters
    ----------
    character : Character
    takeoff : TakeOff
    shape : Shape
        K trajectories from ``takeoff.euler``.
    scene : jumplab.Scene
    t_max : float
        Longest flight, s.
    record : bool
        Keep the orientation of every sub-step (for :func:`flight_state`).
    iterations : int
        Resolution of the touch-down instant inside its sub-step: ``h 2^-iterations``, as
        many bisection steps would give (:func:`.flight.first_touch` needs a few probes).
    h : float
        Rotation sub-step, s (:data:`H_AIR`; a planner's coarse scan may use more).

    Returns
    -------
    SimpleNamespace: ``time`` (K,) s since take-off (NaN if nothing touched by
    ``t_max``), ``point`` (K,) index of the first point to touch (joints, then
    the 8 foot corners), ``solid`` (K,) (-1 ground, i box i), ``where`` (K, 3) m
    that point, ``on_top`` (K,) whether it touched from above (the ground or a box's
    top, :meth:`jumplab.Scene.on_top`; a box's side is a collision), ``rotation`` (K, 4)
    root quaternion (w, x, y, z) at touch-down, ``steps`` (n, K, 4) when recorded
    (every sub-step from take-off, to touch-down or somewhat past it). The last few
    flights are kept (:data:`_FLOWN`): the same arguments again give a copy of the result.
    """
    args = (vars(takeoff), vars(shape), scene, t_max, record, iterations, h, REFERENCE[0])
    key = pickle.dumps(args)
    flown = next((f for c, k, f in _FLOWN if c is character and k == key), None)
    if flown is None:
        flown = _fly(character, takeoff, shape, scene, t_max, record, iterations, h)
        _FLOWN[:] = [(character, key, flown)] + _FLOWN[:3]
    copy = {k: np.copy(v) if isinstance(v, np.ndarray) else v for k, v in vars(flown).items()}
    return SimpleNamespace(**copy)


#: The last flights of :func:`fly_shaped` (character, arguments, result): a planner flies
#: its chosen trajectory again to record it, and the jump flies it once more for frames.
_FLOWN = []


def _fly(character, takeoff, shape, scene, t_max, record, iterations, h):
    """:func:`fly_shaped` (its arguments)."""
    k = len(shape)
    q = np.tile(takeoff.rotation, (k, 1))
    s0 = _shape_state(character, shape, np.zeros((k, 1)))
    d0, _ = _distance(takeoff.com + np.einsum("kab,kpb->kpa", matrix(q), s0.r[:, 0]), scene)
    out = SimpleNamespace(
        rotation=q.copy(), armed=d0 > CLEARANCE, h=float(h), iterations=iterations
    )
    out.gap = _gap(d0, out.armed)  # each row's signed gap at its last sub-step (first_touch)
    out.time, out.point, out.solid = np.full(k, np.nan), np.full(k, -1), np.full(k, -2)
    out.where, out.on_top = np.full((k, 3), np.nan), np.zeros(k, dtype=bool)
    out.steps = [q.copy()] if record else None
    live, n, total = np.arange(k), 0, int(np.ceil(t_max / h))
    while n < total and live.size:
        held = shape.duration[live] <= n * h  # the shape is still from here on: one state
        m = min(STILL_CHUNK if held.all() else 64, total - n)
        if not held.all():  # end the chunk where a shape comes to rest: the rest is cheap
            m = min(m, max(1, _rest_step(shape.duration[live][~held], h) - n))
        done = [
            _chunk(character, takeoff, shape, scene, q, live[g], n, m, out, iterations)
            for g in (held, ~held)
            if g.any()
        ]
        live = np.sort(np.concatenate(done)) if done else live[:0]
        n += m
    out.steps = np.array(out.steps) if record else None
    del out.armed, out.gap, out.iterations
    return out


def _rest_step(duration, h):
    """The first sub-step ``n`` at which one of the shapes (durations, s) is still
    (``duration <= n h``, the test of :func:`fly_shaped`)."""
    n = np.ceil(duration / h)
    return int(np.where(duration <= n * h, n, n + 1).min())


def _states(character, shape, t):
    """:func:`_shape_state` at times ``t`` (N,) for every row; once per row if all are held."""
    if np.all(shape.duration <= t[0]):
        return _repeat(_shape_state(character, shape, np.full((len(shape), 1), t[0])), len(t))
    return _shape_state(character, shape, np.broadcast_to(t, (len(shape), len(t))))


def _repeat(s, n):
    """A :func:`_shape_state` at one time per row, as the same state at ``n`` times."""
    return SimpleNamespace(
        **{k: np.broadcast_to(v, v.shape[:1] + (n,) + v.shape[2:]) for k, v in vars(s).items()}
    )


def _chunk(character, takeoff, shape, scene, q, live, n, m, out, iterations):
    """Fly the rows ``live`` for ``m`` sub-steps from sub-step ``n``; updates ``q``, ``out``.

    Returns the rows still in the air. The points are tested only where they can be
    near a surface: every point lies within ``reach`` of the CoM (the farthest over the
    chunk), so while the CoM is more than ``reach +`` :data:`CLEARANCE` from every solid
    none can touch (all are armed; the gap's lower bound is kept for
    :func:`.flight.first_touch`). Over flat ground the rows step compiled
    (:func:`.inair_nb.fly_rows`, the same bits) up to the sub-step where one touches.
    """
    t = out.h * (n + 0.5 * np.arange(2 * m + 1))
    s = _states(character, shape.take(live), t)
    r = s.r[:, :1] if s.r.strides[1] == 0 else s.r  # one state repeated: its reach once
    reach = np.sqrt(np.einsum("ktpa,ktpa->ktp", r, r)).max(axis=(1, 2))
    com = _parabola(takeoff, t[2::2])
    clear = _gaps(com, scene)[:, None] - reach  # (m, K) m
    rows = SimpleNamespace(live=live, flying=np.ones(len(live), dtype=bool), qc=q[live])
    rows.armed, rows.gap = out.armed[live], out.gap[live]
    chunk = (takeoff.angular_momentum, out.h, com[:, 1], clear, scene.ground_height)
    if scene.boxes or REFERENCE[0]:
        step = _stepper(s, takeoff.angular_momentum, out.h)
        for i in range(m):  # the numpy sub-steps
            _substep(character, takeoff, shape, scene, (step, s, t, clear), rows, i, q, out)
    else:  # compiled; the touch-downs after the chunk, each from its sub-step's start
        hit = inair_nb.stepper(rows, s, chunk, q, out.steps, SCALAR_ROWS)()
        still = np.all(shape.duration[live] <= t[0])  # ``s`` is one state (:func:`_states`)
        for i in np.unique(hit[hit[:, 0] >= 0, 0]).astype(int):
            h = np.flatnonzero(hit[:, 0] == i)
            args = (character, takeoff, shape.take(live[h]), scene, rows.qc[h], t[2 * i])
            held = SimpleNamespace(**{k: v[h, :1] for k, v in vars(s).items()}) if still else None
            ends = (rows.gap[h], hit[h, 1])
            _touchdown(*args, rows.armed[h], live[h], out, out.iterations, ends, held)
    q[live], out.armed[live], out.gap[live] = rows.qc, rows.armed, rows.gap
    return live[rows.flying]


def _substep(character, takeoff, shape, scene, chunk, rows, i, q, out):
    """Sub-step ``i`` of :func:`_chunk` (``chunk`` = its stepper, states, times and
    clearances) for its ``rows`` (their orientations ``qc``, ``armed`` points, ``gap``s,
    which are ``flying``): updates them, and ``out`` where one touches down."""
    step, s, t, clear = chunk
    live, flying, qc, armed, gap = rows.live, rows.flying, rows.qc, rows.armed, rows.gap
    q_new = step(qc, 2 * i)
    near = np.flatnonzero(flying & (clear[i] <= CLEARANCE))
    far = np.ones(len(live), dtype=bool)
    far[near] = False
    armed[far], gap[far] = True, clear[i][far]
    if near.size:
        x = _parabola(takeoff, t[2 * i + 2]) + np.einsum(
            "kab,kpb->kpa", matrix(q_new[near]), s.r[near, 2 * i + 2]
        )
        d = _gaps(x, scene)
        hit = _touches(d, armed[near])
        if hit.any():
            rows_hit, h = live[near[hit]], near[hit]
            args = (character, takeoff, shape.take(rows_hit), scene, qc[h], t[2 * i], armed[h])
            _touchdown(*args, rows_hit, out, out.iterations, (gap[h], _gap(d[hit], armed[h])))
        armed[near] |= d > CLEARANCE
        gap[near] = _gap(d, armed[near])
        flying[near[hit]] = False
    rows.qc = np.where(flying[:, None], q_new, qc)
    if out.steps is not None:
        q[live] = rows.qc
        out.steps.append(q.copy())


#: Sub-steps of a chunk of still shapes (:func:`fly_shaped`; 64 while one moves): their
#: states, reach and so every sub-step's numbers are the same in chunks of any size.
STILL_CHUNK = 256

#: ``[True]``: the numpy sub-steps and touch-down probes only (the compiled kernels'
#: reference, tested).
REFERENCE = [False]

#: Batches of at most this many trajectories step their rotation on floats, one row at
#: a time (:func:`.flight.rate`): for the planner's pairs of secant trials the array
#: overhead of a (K,) operation outweighs its arithmetic.
SCALAR_ROWS = 2


def _stepper(s, angular_momentum, h):
    """``step(q, j)``: the RK4 step (:func:`_rk4`) of the chunk's rows (K, 4) from the
    chunk's time ``j`` (its states ``s`` at ``j``, ``j + 1``, ``j + 2``) over ``h`` s."""
    k = len(s.h)
    inv = np.linalg.inv(s.inertia)
    if k <= SCALAR_ROWS:  # compiled: the one-row float loop (:func:`_float_stepper`)
        inv9, rel = np.ascontiguousarray(inv.reshape(k, -1, 9)), np.ascontiguousarray(s.h)
        ang = np.array(angular_momentum, dtype=float)
        return lambda q, j: inair_nb.rk4_rows(np.ascontiguousarray(q, float), inv9, rel, ang, h, j)
    ang = np.broadcast_to(angular_momentum, (k, 3))

    def step(q, j):
        return _rk4(q, [(inv[:, i], s.h[:, i]) for i in (j, j + 1, j + 2)], ang, h)

    return step


def _touchdown(
    character, takeoff, shape, scene, q0, t0, armed, rows, out, iterations, ends, held=None
):
    """The first contact inside the sub-step after ``t0`` (s) for the trajectories ``rows``
    (:func:`.flight.first_touch` to ``h 2^-iterations``; ``ends`` the gaps at the sub-step's
    start and end; ``held`` their still shapes' state if known: the same at any time)."""
    if held is None and np.all(shape.duration <= t0):
        held = _shape_state(character, shape, np.full((len(rows), 1), t0))
    t0 = np.full(len(rows), t0)

    def probe(dt):
        d, _ = _distance(_advance(character, takeoff, shape, q0, t0, dt, held)[1], scene)
        return _touches(d, armed), _gap(d, armed)

    fast = held is not None and not (scene.boxes or REFERENCE[0])  # compiled, the same bits
    if fast:
        fall = (takeoff.com[1], takeoff.com_velocity[1], 0.5 * takeoff.gravity[1])
        args = (held, takeoff.angular_momentum, q0, t0, armed, fall, scene.ground_height)
        probe = inair_nb.ground_probe(*args)
    hi = first_touch(probe, out.h, ends, iterations)
    if fast:  # :func:`_advance`'s points from the compiled orientations
        probe(hi)
        x = np.einsum("kab,kpb->kpa", matrix(probe.q), held.r[:, 0])
        q, x = probe.q, _parabola(takeoff, t0 + hi)[:, None] + x
    else:
        q, x = _advance(character, takeoff, shape, q0, t0, hi, held)
    d, which = _distance(x, scene)
    first = np.argmin(np.where(armed | (d < -CLEARANCE), d, np.inf), axis=-1)
    out.time[rows], out.rotation[rows] = t0 + hi, q
    out.point[rows], out.solid[rows] = first, which[np.arange(len(rows)), first]
    out.where[rows] = x[np.arange(len(rows)), first]
    out.on_top[rows] = scene.on_top(out.where[rows], out.solid[rows])


def flight_state(character, takeoff, shape, steps, times, h=H_AIR):
    """The point masses of one recorded flight at flight times ``times`` (N,), s.

    ``shape`` holds one trajectory, ``steps`` (n, 1, 4) its recorded orientations
    (:func:`fly_shaped` with ``record=True`` and sub-step ``h``, s); each time is
    reached from the sub-step before it by one partial RK4 step.

    Returns
    -------
    dict of (N, ...) arrays: ``rotation`` (quaternion), ``euler`` (N, J, 3) (row 0
    the root's world orientation), ``root``, ``positions`` and ``velocities``
    (N, J, 3), ``corners`` (N, 8, 3), ``com``, ``com_velocity``, ``omega`` (rad/s),
    ``angular_momentum`` (about the CoM from the point masses, kg m^2/s),
    ``kinetic``, ``potential``, ``relative`` (kinetic energy about the CoM) and
    ``muscle_work`` (cumulative work of the joint torques since take-off), J.
    """
    times = np.asarray(times, dtype=float)
    n, j = len(times), len(character.skeleton)
    i = np.minimum((times / h).astype(int), len(steps) - 1)
    one = shape.take(np.zeros(n, dtype=int))
    q, _ = _advance(character, takeoff, one, steps[i, 0], i * h, times - i * h)
    s = _shape_state(character, one, times[:, None])
    r = matrix(q)
    ang = np.broadcast_to(takeoff.angular_momentum, (n, 3))
    body = np.einsum("nba,nb->na", r, ang) - s.h[:, 0]
    omega = np.einsum("nab,nbc,nc->na", r, np.linalg.inv(s.inertia[:, 0]), body)
    off = np.einsum("nab,npb->npa", r, s.r[:, 0])
    rel = np.cross(omega[:, None], off) + np.einsum("nab,npb->npa", r, s.dr[:, 0])
    c, vc = _parabola(takeoff, times), takeoff.com_velocity + takeoff.gravity * times[:, None]
    m = character.skeleton.masses
    x, v = c[:, None] + off, vc[:, None] + rel
    t_rel = 0.5 * np.einsum("nja,nja,j->n", rel[:, :j], rel[:, :j], m)
    t_rel0 = _relative_energy(character, takeoff, shape)
    e, _ = one.at(times[:, None])
    euler = e[:, 0].copy()
    euler[:, 0] = matrix_to_euler(r)
    return {
        "rotation": q,
        "euler": euler,
        "root": x[:, 0],
        "positions": x[:, :j],
        "velocities": v[:, :j],
        "corners": x[:, j:],
        "com": c,
        "com_velocity": vc,
        "omega": omega,
        "angular_momentum": np.einsum("nja,j->na", np.cross(off[:, :j], rel[:, :j]), m),
        "kinetic": 0.5 * np.einsum("nja,nja,j->n", v[:, :j], v[:, :j], m),
        "potential": -np.einsum("nja,a,j->n", x[:, :j], takeoff.gravity, m),
        "relative": t_rel,
        "muscle_work": t_rel - t_rel0,
    }


def _relative_energy(character, takeoff, shape):
    """Kinetic energy about the CoM at take-off of the first trajectory, J."""
    s = _shape_state(character, shape.take([0]), np.zeros((1, 1)))
    r = matrix(takeoff.rotation[None])[0]
    w = r @ np.linalg.solve(s.inertia[0, 0], r.T @ takeoff.angular_momentum - s.h[0, 0])
    n = len(character.skeleton)
    rel = np.cross(w, s.r[0, 0, :n] @ r.T) + s.dr[0, 0, :n] @ r.T
    return 0.5 * float(np.einsum("ja,ja,j->", rel, rel, character.skeleton.masses))


def touchdown(character, takeoff, shape, flown):
    """Where and how K flights touch down (NaN rows for flights that never do).

    Returns
    -------
    SimpleNamespace of (K,) arrays: ``feet`` (K, 3) the soles' midpoint, ``com``
    (K, 3), m; ``tilt`` the trunk's (pelvis-to-neck line's) pitch from vertical,
    deg, positive leaning toward the character's facing at take-off; ``com_ahead``
    the CoM's horizontal offset from the feet's midpoint along that facing, m (negative:
    behind the feet, toward the heels); ``feet_first`` (the first point to touch
    is a foot point or a foot block's corner, touching a surface from above: a foot
    against a box's side is a collision, not a landing); ``point``, ``solid``,
    ``where`` (K, 3) and ``on_top``: the first contact (:func:`fly_shaped`);
    ``facing`` (K, 3) unit horizontal.
    """
    sk = character.skeleton
    ix, n = sk.index, len(sk)
    t = np.nan_to_num(flown.time)
    s = _shape_state(character, shape, t[:, None])
    r = matrix(flown.rotation)
    x = _parabola(takeoff, t)[:, None] + np.einsum("kab,kpb->kpa", r, s.r[:, 0])
    feet = 0.5 * (x[:, ix["sole_l"]] + x[:, ix["sole_r"]])
    com = _parabola(takeoff, t)
    face = euler_to_matrix(takeoff.euler[0])[:, 2] * [1.0, 0.0, 1.0]  # facing at take-off
    face = np.broadcast_to(face, feet.shape).copy()
    face /= np.maximum(np.linalg.norm(face, axis=-1, keepdims=True), 1e-12)
    trunk = x[:, ix["neck"]] - x[:, ix["pelvis"]]
    tilt = np.degrees(np.arctan2(np.einsum("ka,ka->k", trunk, face), trunk[:, 1]))
    foot = [ix[p] for p in ("toe_l", "toe_r", "heel_l", "heel_r", "sole_l", "sole_r")]
    landed = np.isfinite(flown.time)
    nan = np.where(landed, 1.0, np.nan)
    return SimpleNamespace(
        feet=feet * nan[:, None],
        com=com * nan[:, None],
        tilt=tilt * nan,
        com_ahead=np.einsum("ka,ka->k", com - feet, face) * nan,
        feet_first=landed & (np.isin(flown.point, foot) | (flown.point >= n)) & flown.on_top,
        point=flown.point,
        solid=flown.solid,
        where=flown.where,
        on_top=flown.on_top,
        facing=face,
        time=flown.time,
    )
