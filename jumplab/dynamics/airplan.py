"""Planning the in-air motion: land feet first, upright, on the target (issue 10, item 1).

The landing pose is four numbers: the hips' flexion and the knees' flexion
(both legs alike), the lower back's lean and the time the quintic takes to
get there from take-off (:class:`.inair.Shape`), and a fifth the ankles follow:
the pelvis pitch they are set for (ankle = -pitch - hip - knee, within their
limits: the soles are level when the pelvis lands at that pitch; the scan takes
pitch = -lean, the soles level with the trunk upright). :func:`plan_flight` scans a small grid of landing poses
(:func:`.inair.fly_shaped` at a coarse sub-step), keeps those that touch down
feet first and upright (the trunk within ``tilt_max`` of vertical, the CoM no
more than a foot length behind the feet's midpoint nor more than half a foot
ahead of it: over the support or behind it, ready to brake), and moves the
hips of the nearest by secant steps (at :data:`.flight.H_AIR`) until the feet's
midpoint lands within ``tolerance`` of the target, then levels the soles
(:func:`level_feet`: fly, measure the soles' pitch at touch-down, move the
ankles' pitch by it and aim the hips again, at most :data:`LEVEL_ROUNDS` times):
the landing (:mod:`.landing`) needs flat-footed contact. Or it says why not, in
numbers.

:func:`flight_frames` turns a planned flight into per-frame arrays like
:mod:`.frames` does, for splicing after the thrust's frames.
"""

from __future__ import annotations

import numpy as np

from ..errors import JumpError
from .inair import Shape, flight_state, fly_shaped, launch, touchdown
from .lateral import LATERAL_ROUNDS, ROLL_LEVEL, ankles, pelvis_roll, trunk_step

__all__ = [
    "landing_shape",
    "brake_time",
    "limit_excess",
    "plan_flight",
    "level_feet",
    "flight_frames",
    "handed_landing",
    "TILT_MAX",
    "GRID",
]

#: Largest pitch of the trunk from vertical at touch-down that counts as upright, deg
#: (people land forward jumps with the trunk 10-20 deg forward; more and the landing
#: must also stop the trunk's fall).
TILT_MAX = 15.0
#: Landing poses scanned: hips' and knees' flexion, lower back's lean (rad), time (s).
GRID = {
    "hip": (-1.8, -1.2, -0.7, -0.3, 0.0, 0.3),
    "knee": (0.0, 0.6, 1.2, 1.9),
    "lean": (-0.3, 0.2, 0.7),
    "duration": (0.3,),
}
#: Sub-step of the coarse scan, s (RK4: its landings differ from 1 ms by < 1e-6 m).
H_SCAN = 4e-3
#: Largest pitch of the soles from level at touch-down that counts as flat-footed, rad
#: (0.3 deg: the toe or heel 0.5 mm off the surface on the thesis foot; the landing
#: accepts 5 mm).
LEVEL = 0.005
#: Rounds of levelling the soles (:func:`level_feet`).
LEVEL_ROUNDS = 4
#: ``plan_flight(land=True)``, the jump that must also land and stand (issue 10): the
#: landing poses scanned (knees bent, ready to absorb; the lower back leaning forward so
#: the pelvis stays near level while the hips bring the feet ahead of the CoM), the
#: trunk's largest pitch at touch-down (deg: people land forward jumps with it 20-40
#: deg forward; the landing then checks the pelvis against its limit), and the landing
#: settings (:data:`.landing.SETTINGS`) the touch-down is checked with and landed with.
LAND_GRID = {
    "hip": (-1.2, -0.9, -0.6, -0.3),
    "knee": (0.3, 0.6, 0.9),
    "lean": (0.2, 0.5, 0.8),
    "duration": (0.3,),
}
LAND_TILT = 35.0
LANDING = {"stand_time": 1.5}
#: The friction the planner lands its touch-downs with where the landing surface has none
#: of its own (:meth:`jumplab.Scene.friction`'s default; the honest pipeline gives every
#: surface the jump's ``mu``, :mod:`jumplab.stages.dynamic`). The landing stage reuses such
#: a landing only when its surface has the same, :func:`handed_landing`.
LANDING_MU = 0.8
#: The foot points whose surfaces' least friction the landing has (as the landing stage's).
LANDING_FEET = ("toe_l", "heel_l", "sole_l", "toe_r", "heel_r", "sole_r")


def landing_shape(
    character, start, hip, knee, lean, duration, pitch=None, roll=None, trunk_roll=None, rate=None
):
    """K landing trajectories (:class:`.inair.Shape`) from the take-off pose ``start``.

    ``hip`` (flexion negative, as the skeleton's pitch), ``knee``, ``lean`` (K,) rad,
    ``duration`` (K,) s, ``pitch`` (K,) rad the pelvis pitch at touch-down the ankles
    are set for (default ``-lean``), ``roll`` (K,) rad the hips' roll at touch-down (both
    legs alike, positive: the feet toward +x; the ankles' roll opposite, the soles level;
    default 0, the legs under the hips), ``trunk_roll`` (K,) rad the lower back's roll at
    touch-down (default 0, upright; :func:`_secant_side` levels the pelvis with it); each
    joint clipped to the skeleton's limits.
    ``rate`` (J, 3) rad/s: the joints' rates at take-off the trajectories start with
    (default at rest).
    """
    sk = character.skeleton
    ix, lim = sk.index, sk.limits
    hip, knee, lean = (np.atleast_1d(np.asarray(a, dtype=float)) for a in (hip, knee, lean))
    pitch = -lean if pitch is None else np.atleast_1d(np.asarray(pitch, dtype=float))
    roll = np.zeros_like(hip) if roll is None else np.atleast_1d(np.asarray(roll, dtype=float))
    end = np.repeat(np.asarray(start, dtype=float)[None], len(hip), 0)
    end[:, ix["spine"], 0] = lean
    # a trunk leaned sideways for the push lands upright, or as far as levels the pelvis
    end[:, ix["spine"], 2] = 0.0 if trunk_roll is None else trunk_roll
    ankle = ankles(hip, knee, pitch, roll)
    for s in "lr":
        end[:, ix[f"hip_{s}"], 0], end[:, ix[f"knee_{s}"], 0] = hip, knee
        # the legs swing back under the hips in roll: a sideways push leaves them slanted
        # (the pelvis over the leading foot) and the feet would land trailing the CoM
        end[:, ix[f"hip_{s}"], 2] = roll
        end[:, ix[f"ankle_{s}"], 0], end[:, ix[f"ankle_{s}"], 2] = ankle[:, 0], ankle[:, 2]
        end[roll != 0.0, ix[f"ankle_{s}"], 1] = ankle[roll != 0.0, 1]
    end = np.clip(end, lim[:, :, 0], lim[:, :, 1])
    duration = np.broadcast_to(np.asarray(duration, dtype=float), hip.shape)
    if rate is None or not np.any(rate):
        return Shape(start, end, duration)
    return Shape(start, end, duration, rate, brake_time(character, start, end, duration, rate))


#: Brake times tried, as fractions of the shape's duration (longest first).
BRAKES = 0.8 ** np.arange(16)
#: Instants of the shape at which the joint limits are checked, per duration.
CHECKS = 48


def brake_time(character, start, end, duration, rate):
    """The longest brake time (K,) s that keeps every joint inside its limits (1e-6 rad).

    The take-off rates carry the joints on past where the push left them (a leg that
    was extending overshoots by ``16/81 v0 T_b``): the brake is the longest of
    :data:`BRAKES` ``x duration`` whose trajectory stays inside the skeleton's limits
    at :data:`CHECKS` instants; the shortest tried if none does (the limit is passed:
    :func:`limit_excess` says by how much). The rest-to-rest part is made once (as
    :meth:`Shape.at`, which adds the rates' term to it)."""
    best, still, d = np.full(len(end), np.nan), Shape(start, end, duration), np.asarray(duration)
    t = still.duration[:, None] * np.linspace(0.0, 1.0, CHECKS + 1)
    base, v = still.at(t)[0], Shape(start, end, duration, rate).rate  # v: row 0 cleared
    for f in BRAKES:
        b, _ = launch(t / (br := np.minimum(f * d, still.duration)[:, None]), br)
        fits = _excess(character, base + v * b[..., None, None]) <= 1e-6
        best = np.where(np.isnan(best) & fits, f * duration, best)
        if not np.isnan(best).any():
            break
    return np.where(np.isnan(best), BRAKES[-1] * duration, best)


def limit_excess(character, shape):
    """How far (K,) rad the shape's trajectories pass their joints' limits at worst."""
    return _excess(character, shape.at(shape.duration[:, None] * np.linspace(0, 1, CHECKS + 1))[0])


def _excess(character, e):
    """:func:`limit_excess` of the poses ``e`` (K, N, J, 3), rad."""
    lim = character.skeleton.limits
    e = e[..., 1:, :]  # the root's orientation is the flight's, not the shape's
    over = np.maximum(e - lim[1:, :, 1], 0) + np.maximum(lim[1:, :, 0] - e, 0)
    return over.max(axis=(1, 2, 3))


def _upright(td, tilt_max, foot):
    ahead = td.com_ahead
    return td.feet_first & (np.abs(td.tilt) <= tilt_max) & (ahead >= -foot) & (ahead <= foot / 2)


def _scan(character, takeoff, scene, grid, tilt_max, foot, roll=0.0, trunk=None):
    """Fly every landing pose of the grid: the poses (K, 6) = (hip, knee, lean, duration,
    the pelvis pitch the ankles are set for (``-lean``), the hips' roll ``roll``), with
    ``trunk`` (rad) a seventh, the lower back's roll, their touch-downs and which land feet
    first and upright."""
    g = {**GRID, **(grid or {})}
    p = np.stack(np.meshgrid(*map(np.asarray, g.values()), indexing="ij"), -1).reshape(-1, 4)
    p = np.column_stack([p, -p[:, 2], np.full(len(p), float(roll))])
    if trunk is not None:
        p = np.column_stack([p, np.full(len(p), float(trunk))])
    shape = landing_shape(character, takeoff.euler, *p.T, rate=takeoff.euler_rate)
    flown = fly_shaped(character, takeoff, shape, scene, iterations=12, h=H_SCAN)
    td = touchdown(character, takeoff, shape, flown)
    return p, td, _upright(td, tilt_max, foot)


#: Largest hips' roll at touch-down, rad (both legs alike: the tighter of the two hips'
#: abduction and adduction limits, 25 deg).
ROLL_MAX = 0.436


def _across(td, target):
    """The feet's miss (K,) across the facing (toward the facing's left, +x facing +z), m."""
    d = td.feet - target
    return d[:, 0] * td.facing[:, 2] - d[:, 2] * td.facing[:, 0]


def _secant_side(character, takeoff, scene, params, target, tolerance, tilt_max, foot, steps=6):
    """:func:`_secant` on two knobs: the hips' flexion moves the feet along the facing, their
    roll (``params[5]``) across it (a 2x2 secant Jacobian per step)."""
    p, sk = np.array(params, dtype=float), character.skeleton
    lo, hi = sk.limits[sk.index["hip_l"], 0]
    for _ in range(steps):
        trial = np.repeat(p[None], 3, 0)
        trial[1, 0] += 0.02 if p[0] + 0.02 <= hi else -0.02
        trial[2, 5] += 0.02 if p[5] + 0.02 <= ROLL_MAX else -0.02
        shape = landing_shape(character, takeoff.euler, *trial.T, rate=takeoff.euler_rate)
        td = touchdown(character, takeoff, shape, fly_shaped(character, takeoff, shape, scene))
        if not _upright(td, tilt_max, foot)[0]:
            return None
        miss = np.stack([np.einsum("ka,ka->k", td.feet - target, td.facing), _across(td, target)])
        err = float(np.hypot(*(td.feet[0] - target)[[0, 2]]))
        jac = (miss[:, 1:] - miss[:, :1]) / np.array([trial[1, 0] - p[0], trial[2, 5] - p[5]])
        if err <= 0.5 * tolerance or not np.all(np.isfinite(jac)) or abs(np.linalg.det(jac)) < 1e-9:
            break
        step = np.linalg.solve(jac, miss[:, 0])
        p[0], p[5] = np.clip(p[0] - step[0], lo, hi), np.clip(p[5] - step[1], -ROLL_MAX, ROLL_MAX)
    return trial[0], _row(td, 0), err


def _secant(
    character, takeoff, scene, params, target, tolerance, tilt_max, foot, steps=6, lateral=False
):
    """Move the hips until the feet land on ``target`` (secant steps at :data:`H_AIR`).

    Returns the last landing pose tried (4,) to (6,), its touch-down (one row) and miss (m),
    or None once a trial stops landing feet first and upright. ``lateral``: the hips' roll
    aims the feet across the facing too (:func:`_secant_side`, six-number poses).
    """
    if lateral:
        return _secant_side(character, takeoff, scene, params, target, tolerance, tilt_max, foot)
    p, sk = np.array(params, dtype=float), character.skeleton
    lo, hi = sk.limits[sk.index["hip_l"], 0]
    for _ in range(steps):
        trial = np.repeat(p[None], 2, 0)
        trial[1, 0] += 0.02 if p[0] + 0.02 <= hi else -0.02
        shape = landing_shape(character, takeoff.euler, *trial.T, rate=takeoff.euler_rate)
        td = touchdown(character, takeoff, shape, fly_shaped(character, takeoff, shape, scene))
        if not _upright(td, tilt_max, foot)[0]:
            return None
        miss = np.einsum("ka,ka->k", td.feet - target, td.facing)
        err = float(np.hypot(*(td.feet[0] - target)[[0, 2]]))
        slope = (miss[1] - miss[0]) / (trial[1, 0] - trial[0, 0])
        if err <= 0.5 * tolerance or not np.isfinite(slope) or abs(slope) < 1e-6:
            break
        p[0] = np.clip(p[0] - miss[0] / slope, lo, hi)
    return trial[0], _row(td, 0), err


def sole_pitch(character, positions):
    """Mean pitch of the soles (heel-to-toe lines) from level, rad, toe up positive."""
    ix = character.skeleton.index
    d = [positions[ix[f"toe_{s}"]] - positions[ix[f"heel_{s}"]] for s in "lr"]
    return float(np.mean([np.arctan2(a[1], np.hypot(a[0], a[2])) for a in d]))


def _flown(character, takeoff, scene, params, memo=None):
    """The :func:`.inair.flight_state` at the touch-down of landing pose ``params`` (5,) or (6,),
    None if it never touches down. ``memo`` (dict): flights already flown by
    ``params``' bits (:func:`level_feet` flies the pose :func:`_lands` then lands)."""
    key = np.asarray(params, dtype=float).tobytes()
    if memo is not None and key in memo:
        return memo[key]
    shape = _shape(character, takeoff, params)
    flown = fly_shaped(character, takeoff, shape, scene, record=True)
    st = None
    if np.isfinite(flown.time[0]):
        st = flight_state(character, takeoff, shape, flown.steps, flown.time)
    if memo is not None:
        memo[key] = st
    return st


def _flown_pitch(character, takeoff, scene, params, memo=None):
    """The soles' pitch (rad) at the touch-down of the landing pose ``params`` (5,) to (7,)."""
    return _flown_level(character, takeoff, scene, params, memo)[0]


def _flown_level(character, takeoff, scene, params, memo=None, lateral=False):
    """The soles' pitch (rad) at the touch-down of the landing pose ``params`` (5,) to (7,),
    and the pelvis's roll (rad, :func:`.lateral.pelvis_roll`; 0 unless ``lateral``)."""
    st = _flown(character, takeoff, scene, params, memo)
    if st is None:
        return np.nan, np.nan
    x = st["positions"][0]
    return sole_pitch(character, x), (pelvis_roll(character, x) if lateral else 0.0)


def level_feet(
    character, takeoff, scene, params, target, tolerance, tilt_max, foot, lateral=False, memo=None
):
    """Set the ankles so that the soles land level, keeping the feet on ``target``.

    Fixed-point rounds (at most :data:`LEVEL_ROUNDS`): fly the landing pose
    ``params`` (hip, knee, lean, duration[, pitch]), measure the soles' pitch at
    touch-down, move the pitch the ankles are set for by it (the soles' pitch is
    that pitch less the pelvis's own, :func:`landing_shape`), aim the hips again
    (:func:`_secant`). Returns ``(params (5,) or (6,), touch-down row, miss m, soles' pitch
    rad)``, or ``(None, ..., pitch)`` when the soles stay more than :data:`LEVEL` off
    level or the re-aimed flight stops landing upright within ``tolerance``. ``lateral``:
    aim with the hips' roll too (:func:`_secant`); a seven-number pose (the lower back's
    roll last) then also levels the pelvis (within :data:`.lateral.ROLL_LEVEL`, at most
    :data:`.lateral.LATERAL_ROUNDS` rounds, :func:`.lateral.trunk_step`): the planted landing holds the
    pelvis level and the trunk's roll. ``memo`` (dict) keeps the flights flown
    (:func:`_flown`).
    """
    p = np.array(params, dtype=float)
    p = np.append(p, -p[2]) if len(p) == 4 else p
    row, err, tilt = None, np.inf, np.nan  # the first round aims the hips afresh
    level = lateral and len(p) == 7  # the pelvis levelled too, by the lower back's roll
    rounds, last = LATERAL_ROUNDS if level else LEVEL_ROUNDS, None
    for k in range(rounds + 1):
        tilt, roll = _flown_level(character, takeoff, scene, p, memo, level)
        if not np.isfinite(tilt) or (
            abs(tilt) <= LEVEL and abs(roll) <= ROLL_LEVEL and err <= tolerance
        ):
            break
        if k == rounds:
            return None, row, err, tilt
        p[4] -= tilt  # toe-up pitch = set-for pitch - pelvis pitch at touch-down
        if level:
            p[6], last = trunk_step(character, p, roll, last), (p[6], roll)
        res = _secant(character, takeoff, scene, p, target, tolerance, tilt_max, foot, 6, lateral)
        if res is None:
            return None, row, err, tilt
        p, row, err = np.array(res[0]), res[1], res[2]
    return (p if np.isfinite(tilt) else None), row, err, tilt


def _lands(character, takeoff, scene, params, memo=None):
    """Whether the touch-down of landing pose ``params`` lands and stands: ``(why not,
    handed)``, ``why not`` empty when it stands, ``handed`` the landing as
    :func:`handed_landing` reuses it (``touchdown``, ``mu``, ``settings``, ``landing``)."""
    from .arrival import TouchDown, land_touchdown  # the landing imports the planted body

    st = _flown(character, takeoff, scene, params, memo)  # level_feet flew it: reused
    td = TouchDown.from_flight(character, st, 0)
    mu = landing_mu(character, scene, td)  # the landing surface's: on ice it slips here
    out = land_touchdown(character, td, mu=mu, **LANDING)
    handed = {"touchdown": td, "mu": mu, "settings": dict(LANDING), "landing": out}
    return ("" if out.status == "landed" else out.reason), handed


def landing_mu(character, scene, td):
    """The friction a touch-down ``td`` (:class:`.arrival.TouchDown`) lands with: the least
    of the surfaces under its foot points (:data:`LANDING_FEET`; :data:`LANDING_MU` where a
    surface has none of its own)."""
    ix = character.skeleton.index
    feet = td.positions[[ix[n] for n in LANDING_FEET]]
    return float(scene.friction(feet, LANDING_MU).min())


def handed_landing(plan, touchdown, mu, settings):
    """The landing the in-air planner already computed for this touch-down, or None.

    :func:`plan_flight` (``land=True``) lands its levelled touch-down to keep only one
    that stands; the landing stage needs the same landing of the same state. It is
    reused only when the touch-down (every point mass's position and velocity, the
    feet) is bit for bit the planner's and the friction and settings are the same: the
    same inputs, the same computation, the same result (issue 14: it halves the
    dynamic jump's landing cost)."""
    handed = (plan or {}).get("landed")
    if handed is None or handed["mu"] != mu or handed["settings"] != settings:
        return None
    td = handed["touchdown"]
    same = all(
        np.array_equal(getattr(td, k), getattr(touchdown, k))
        for k in ("positions", "velocities", "masses", "feet")
    )
    return handed["landing"] if same else None


def _shape(character, takeoff, params):
    """The landing trajectory of one landing pose ``params``, moving off with the take-off
    rates (:func:`landing_shape`)."""
    p = np.asarray(params, float)[:, None]
    return landing_shape(character, takeoff.euler, *p, rate=takeoff.euler_rate)


def _planned(character, takeoff, i, lvl, handed, info):
    """:func:`plan_flight`'s answer for scanned pose ``i`` refined and levelled (``lvl``,
    :func:`level_feet`'s tuple) and, when it was landed, its landing ``handed``."""
    return {
        "status": "planned",
        "reason": f"scanned pose {i} refined, soles levelled",
        "params": lvl[0],
        "shape": _shape(character, takeoff, lvl[0]),
        "touchdown": lvl[1],
        "error": lvl[2],
        "sole_pitch": lvl[3],
        "landed": handed,
        **info,
    }


def _level_and_land(character, takeoff, scene, params, aim, land):
    """:func:`level_feet` of a refined pose (``aim`` = target, tolerance, tilt_max, foot,
    lateral),
    then with ``land`` :func:`_lands` of the levelled touch-down, reusing its flight:
    ``(level_feet's tuple, why it fell or "", the handed landing or None)``."""
    memo = {}  # the levelled pose's flight, flown by level_feet, landed by _lands
    lvl = level_feet(character, takeoff, scene, params, *aim, memo=memo)
    if not land or lvl[0] is None:
        return lvl, "", None
    return (lvl, *_lands(character, takeoff, scene, lvl[0], memo))


def _row(td, i):
    return {k: v[i] for k, v in vars(td).items()}


def _foot_length(character):
    off = character.skeleton.offsets
    ix = character.skeleton.index
    return float(np.linalg.norm(off[ix["toe_l"]] - off[ix["heel_l"]]))


def _counts(p, td, ok):
    """The scan's feet positions along the facing (K,) and its counts: ``band`` (least and
    largest along the facing of the upright landings, m) and ``across`` (their mean feet
    position across it, x for a body facing +z, m: the push is moved by its miss)."""
    along = np.einsum("ka,ka->k", td.feet, td.facing)
    across = td.feet[:, 0] * td.facing[:, 2] - td.feet[:, 2] * td.facing[:, 0]
    return along, {
        "scanned": len(p),
        "feet_first": int(td.feet_first.sum()),
        "upright": int(ok.sum()),
        "band": (float(along[ok].min()), float(along[ok].max())) if ok.any() else None,
        "across": float(np.mean(across[ok])) if ok.any() else None,
    }


def plan_flight(
    character,
    takeoff,
    target,
    scene,
    grid=None,
    tilt_max=TILT_MAX,
    tolerance=0.01,
    tries=3,
    land=False,
    roll=None,
):
    """Choose the in-air motion that lands the feet's midpoint on ``target`` upright (dict).

    Parameters
    ----------
    character : Character
    takeoff : .inair.TakeOff
    target : 3 floats
        Where the feet's midpoint should touch down, m.
    scene : jumplab.Scene
    grid : dict, optional
        Overrides :data:`GRID`'s value lists.
    tilt_max : float
        Largest trunk pitch from vertical at touch-down, deg.
    tolerance : float
        Largest horizontal miss, m.
    tries : int
        Scanned poses refined, nearest first.
    land : bool
        Also land each levelled touch-down (:func:`.arrival.land_touchdown` with
        :data:`LANDING`, the landing surface's friction, :func:`landing_mu`) and keep only
        one that stands still.
    roll : float, optional
        The hips' roll at touch-down to start from, rad (:func:`landing_shape`); it then
        aims the feet across the facing (:func:`_secant_side`). None: no roll.

    Returns
    -------
    dict: ``status`` ("planned" or "infeasible"), ``reason``, ``params`` (hip, knee,
    lean, duration, the pelvis pitch the ankles are set for, the hips' roll),
    ``sole_pitch`` (the soles' pitch at touch-down, rad), ``shape`` (:class:`.inair.Shape`),
    ``touchdown`` (feet, com, tilt, com_ahead, feet_first, time), ``error`` (m), ``band``
    and ``across`` (:func:`_counts`), counts; with ``land``, ``landed``: the landing of the
    touch-down (:func:`handed_landing`).
    """
    target = np.asarray(target, dtype=float)
    if target.shape != (3,) or not np.all(np.isfinite(target)):
        raise JumpError(f"target must be one finite 3-vector (m), got {target!r:.60}")
    foot = _foot_length(character)
    lateral = roll is not None
    # a sideways flight starts its lower back's landing roll from the push's (level_feet
    # then levels the pelvis with it)
    trunk = takeoff.euler[character.skeleton.index["spine"], 2] if lateral else None
    p, td, ok = _scan(
        character, takeoff, scene, grid, tilt_max, foot, roll if lateral else 0.0, trunk
    )
    along, info = _counts(p, td, ok)
    err = np.where(ok, np.hypot(td.feet[:, 0] - target[0], td.feet[:, 2] - target[2]), np.inf)
    best, levels, falls = np.inf, [], []
    for i in np.argsort(err)[: tries if ok.any() else 0]:
        if not np.isfinite(err[i]):
            break
        args = (p[i], target, tolerance, tilt_max, foot, 6, lateral)
        if (res := _secant(character, takeoff, scene, *args)) is None:
            continue
        best = min(best, res[2])
        if res[2] > tolerance:
            continue
        lvl, fell, handed = _level_and_land(
            character, takeoff, scene, res[0], (target, tolerance, tilt_max, foot, lateral), land
        )
        levels.append(lvl[3])
        falls.append(fell)
        if lvl[0] is not None and not fell:
            return _planned(character, takeoff, i, lvl, handed, info)
    reason = _why_not(td, ok, (tilt_max, tolerance), foot, takeoff, along, best)
    reason += _unlevel(levels, falls)
    return {"status": "infeasible", "reason": reason, "params": None, "shape": None, **info}


def _unlevel(levels, falls):
    """What kept the landings on the target: soles not level, or the landing falling."""
    if any(falls):
        return "; levelled landings on the target fall: " + "; ".join(f for f in falls if f)
    if levels:
        return (
            f"; {len(levels)} landing(s) on the target could not level the soles: pitch "
            f"{np.degrees(np.abs(levels)).min():.2f} deg at best (<= {np.degrees(LEVEL):.2f} needed)"
        )
    return ""


def _why_not(td, ok, limits, foot, takeoff, along, best):
    """Why no scanned landing pose was kept (``limits`` = the trunk's largest tilt, deg, and
    the largest miss, m): none feet first, none upright, or the target out of the upright
    landings' reach; when refining reached the target, that it did (what then kept them,
    soles or a fall, :func:`_unlevel` adds)."""
    tilt_max, tolerance = limits
    ff = td.feet_first
    spin = f"L = {np.linalg.norm(takeoff.angular_momentum):.2f} kg m^2/s"
    if not ff.any():
        return f"no scanned landing pose touches down feet first ({spin})"
    if not ok.any():
        lean = np.abs(td.tilt[ff])
        near = ff & (np.abs(td.tilt) <= tilt_max)
        ahead = td.com_ahead[near if near.any() else ff]
        return (
            f"no scanned landing pose is upright at touch-down ({spin}): of "
            f"{int(ff.sum())} feet-first landings the trunk is {lean.min():.1f}-{lean.max():.1f} "
            f"deg from vertical (<= {tilt_max:.0f} needed), the CoM "
            f"{ahead.min():.3f} to {ahead.max():.3f} m ahead of the feet "
            f"({-foot:.3f} to {foot / 2:.3f} needed"
            f"{' with the trunk upright' if near.any() else ''})"
        )
    reach = f"feet {along[ok].min():.3f} to {along[ok].max():.3f} m along the facing"
    if best <= tolerance:  # the landings reach the target: the soles or the landing failed
        return (
            f"the upright landings reach the target ({reach}; nearest after refining "
            f"{best:.3f} m, <= {tolerance:g} needed)"
        )
    return (
        f"the target is outside the upright landings' reach: {reach}; nearest after refining "
        f"{best:.3f} m (<= {tolerance:g} needed)"
    )


def flight_frames(character, takeoff, shape, scene, dt=1 / 60, times=None, t_max=2.0):
    """Per-frame arrays of one shaped flight, like :mod:`.frames` (for splicing).

    Frames sit at ``times`` (s since take-off; default ``k dt``) plus the exact
    touch-down instant as the last frame. Keys: ``times``, ``root``, ``euler``
    (F, J, 3), ``positions``, ``com``, ``com_velocity``, ``grf`` (zero),
    ``angular_momentum``, ``cop`` (NaN), ``friction`` (0), ``cop_margin`` (NaN),
    ``kinetic``, ``potential``, ``muscle_work`` (cumulative since take-off, J), and
    ``landing`` (touch-down time, first point and solid, feet, tilt, com_ahead, and
    every point mass's ``positions`` and ``velocities`` at touch-down, (J, 3)).
    """
    if len(shape) != 1:
        raise JumpError(f"flight_frames flies one shape trajectory, got {len(shape)}")
    flown = fly_shaped(character, takeoff, shape, scene, t_max=t_max, record=True)
    t_land = float(flown.time[0]) if np.isfinite(flown.time[0]) else float(t_max)
    t = np.arange(0.0, t_land, dt) if times is None else np.asarray(times, dtype=float)
    t = np.append(t[t < t_land - 1e-9], t_land)
    st = flight_state(character, takeoff, shape, flown.steps, t)
    n = len(t)
    names = list(character.skeleton.names) + [f"foot corner {i}" for i in range(8)]
    landing = _row(touchdown(character, takeoff, shape, flown), 0)
    landing |= {
        "point": names[flown.point[0]] if flown.point[0] >= 0 else None,
        "solid": "the ground" if flown.solid[0] == -1 else f"box {flown.solid[0]}",
        "solid_index": int(flown.solid[0]),
        # the touch-down state, for the landing (:meth:`.arrival.TouchDown.from_flight`)
        "positions": st["positions"][-1],
        "velocities": st["velocities"][-1],
    }
    keep = ("root", "euler", "positions", "com", "com_velocity", "angular_momentum")
    return {
        "times": t,
        **{k: st[k] for k in keep},
        "grf": np.zeros((n, 3)),
        "cop": np.full((n, 3), np.nan),
        "friction": np.zeros(n),
        "cop_margin": np.full(n, np.nan),
        "kinetic": st["kinetic"],
        "potential": st["potential"],
        "muscle_work": st["muscle_work"],
        "landing": landing,
    }
