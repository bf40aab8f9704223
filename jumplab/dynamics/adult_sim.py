"""The adult's whole jump as frames: push, flight, landing, and the push that aims it (issue 11).

:func:`takeoff_and_flight` runs the adult's honest push
(:func:`~.adult_push.push` with :func:`controls_of`, recorded)
and the flight from the state it reached (:func:`~.adult_flight.level_landing`);
:func:`landing` lands it (:func:`~.adult_landing.land`). Each returns a :class:`Phase`:
per step the chain's coordinates, the chain's translation, the ground force, the
angular momentum about the CoM and the energy ledger (kinetic, potential, elastic,
muscle work, dissipated), so the stages (:mod:`jumplab.stages.adult_plan`,
:mod:`~jumplab.stages.adult_motion`, :mod:`~jumplab.stages.adult_landing`) only record.

:func:`plan` chooses how hard to push: the full stimulation of a stored onset push
(:data:`STORED`, found by :func:`~.adult_onsets.search_onsets`) scaled by one effort,
found by secant steps on the distance the feet land at, or ``"infeasible"`` with the
farthest landing the full-effort push reaches.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .adult_body import AdultChain
from .adult_flight import LAND_HIP, com_state, level_landing
from .adult_jump import controls_from_vector
from .adult_landing import land
from .adult_onsets import controls_from_onsets
from .adult_push import push

__all__ = [
    "STORED",
    "STORED_ESTIMATE",
    "STORED_ESTIMATE_RESULT",
    "STORED_VECTOR",
    "controls_of",
    "CHAIN",
    "STEP",
    "Phase",
    "chain_of",
    "takeoff_and_flight",
    "landing",
]
__all__ += ["plan", "plan_at", "attempt", "landing_distance", "LANDING_HIPS", "FAR_HIPS"]

#: The longest onset pushes :func:`~.adult_onsets.search_onsets` found for the 73 kg adult
#: (``k = 2000``, passive end stops; layout :data:`~.adult_onsets.ONSET_PARAMS`: start pose
#: deg, hip/knee/ankle onsets s, ``low``, hip offset s, arms), with the arm swing and with
#: the arms held (tests/test_adult_push.py measures them).
STORED = {
    "arms": [24.0899, 65.8699, 94.9026, 0.123371, 0.319126, 0.316041, 0.0642439, 0.531903]
    + [0.356862, 1.70561, 0.134489, 0.308384],
    "held": [22.798, 59.013, 82.837, 0.15125, 0.3775, 0.31186, 0.080859, 0.73926],
    # two thirds of the way from "arms" to STORED_ESTIMATE["arms"], onset by onset (ours,
    # chosen by measuring whole jumps): faster and flatter than "arms" (2.21 m/s at 52.5
    # deg) and leaving with less backward turn (-4.4 kg m^2/s), so with the hips flexed 70
    # deg in the air (FAR_HIPS) the feet touch down 1.226 m ahead, the heels 0.07 m ahead
    # of the CoM, and the landing stands ("arms" reaches 1.34 m with 30 deg, its heels
    # 0.33 m ahead of a CoM turning back: it slips)
    "far": [24.711528, 65.47104, 94.658359, 0.141247, 0.352673, 0.353042, 0.069811, 0.651499]
    + [0.353447, 1.809949, 0.130268, 0.299039],
}
#: The older pushes of :func:`~.adult_jump.search` (layout :data:`~.adult_jump.PARAMS`),
#: kept for comparison: they leave turning backward harder (-25.7 kg m^2/s with the arms).
STORED_VECTOR = {
    "arms": [26.2739, 60.4853, 68.0175, 0.1236, 0.0981, 0.1439, 0.5704]
    + [0.6414, 2.1709, 0.1651, 0.3534],
    "held": [20.2116, 47.1459, 62.1933, 0.187, 0.0699, 0.0979, 0.9007],
}
#: The longest pushes by the toes-to-heels estimate (:func:`~.adult_jump.jump_distance`)
#: that :func:`~.adult_onsets.search_onsets` found, started from :data:`STORED` (arms: 128
#: x 14 at 2 ms, seed 1; held: 128 x 14, seed 1; the best of 16 re-pushed at 0.5 ms):
#: faster (2.28 m/s arms, 1.90 m/s held), the knee straighter at take-off (24 deg), and
#: the arms' push leaves turning *forward* (+4.2 kg m^2/s), so in the air its legs trail
#: and the feet touch down short (0.59 m with :data:`~.adult_flight.LAND_HIP`): the
#: estimate assumes a landing posture the flight cannot reach. Kept to measure the
#: adult's longest standing jump (the estimate) with and without the arms;
#: :data:`STORED_ESTIMATE_RESULT` is what they measured (0.5 ms, tests reproduce it).
STORED_ESTIMATE = {
    "arms": [25.01770324692487, 65.27458610228005, 94.53806070344208, 0.15005143497592416]
    + [0.3691962965686465, 0.37126673694722, 0.0725529897288572, 0.7104040520115239]
    + [0.35176469294670465, 1.8613395716553898, 0.1281883263667556, 0.29443655015562537],
    "held": [22.423844225589946, 58.18290027497489, 86.06999071748416, 0.16075761847910763]
    + [0.3452373937040013, 0.280517918034309, 0.06667924032983026, 0.9740368179822726],
}
#: :func:`~.adult_jump.metrics` of :data:`STORED_ESTIMATE` at 0.5 ms: take-off speed m/s,
#: angle deg, toes-to-heels estimate m.
STORED_ESTIMATE_RESULT = {
    "arms": {"takeoff_speed": 2.275844, "takeoff_angle": 51.011445, "jump_distance": 1.476609},
    "held": {"takeoff_speed": 1.891488, "takeoff_angle": 50.965571, "jump_distance": 1.172574},
}
#: The chain's constant spine and elbow flexion (rad) the stored pushes were searched with.
CHAIN = {"spine": 0.3, "elbow": 0.2}
#: Step of the push, the flight and the landing, s (the push's 1 ms: within 2 % of 0.5 ms).
STEP = 1e-3
#: Secant steps of :func:`plan` after the full-effort try, and the lowest effort tried.
PLAN_ITERATIONS = 5
MIN_EFFORT = 0.3
#: In-air hip flexions :func:`plan` tries, in order, rad: the thesis's default
#: (:data:`~.adult_flight.LAND_HIP`) first, then the legs further forward.
LANDING_HIPS = tuple(np.radians([15.0, 30.0, 45.0]))
#: In-air hip flexions :func:`plan` tries with :data:`STORED` ``["far"]`` after those of
#: the first push, rad: that push turns back less, so its legs need more hip flexion to
#: come forward (at 90 deg, 1.41 m, its landing flexes the hip past its 120 deg range).
FAR_HIPS = tuple(np.radians([60.0, 70.0, 80.0]))


@dataclass
class Phase:
    """Frames of one part of the jump (F of them), in the chain's frame shifted by ``offset``.

    ``times`` (F,) s from the release; ``g``, ``gd`` (F, 5); ``offset`` (F, 2: y, z) m the
    chain's translation; ``angular_momentum`` (F, 3) kg m^2/s about the CoM; ``energy``
    dict of (F,) J: ``kinetic``, ``potential``, ``elastic``, ``muscle_work``
    (cumulative), ``dissipated`` (cumulative); ``status``, ``reason``; ``info`` what the
    phase measured (take-off, touch-down, impact).

    ``grf`` (F, 3) N is the ground force at each frame's instant, where the force the
    model applies jumps there the mean of its values just before and just after (the
    ground's impulse over the step centred on the frame, per second, to second order in
    the step): the landing holds its torques over each step, so its frames take the
    mean of the force at the end of the step before (:func:`~.adult_landing.land`'s
    ``force_end``) and at the start of their own; the push's split steps apply its
    tendons' torques with the contractile elements half a step behind and ahead of the
    frame, and the ground force, linear in them, at the frame's own state is that mean.
    Zero in the air (the take-off instant's force is zero: the toes slide on the friction
    cone's edge as the push unloads, :mod:`.adult_push`).
    """

    label: str
    times: np.ndarray
    g: np.ndarray
    gd: np.ndarray
    offset: np.ndarray
    grf: np.ndarray
    angular_momentum: np.ndarray
    energy: dict
    status: str = ""
    reason: str = ""
    info: dict = field(default_factory=dict)

    def __len__(self):
        return len(self.times)


def controls_of(params, effort=1.0):
    """The push controls of one stored row at ``effort``: an onset row (8 or 12 columns,
    :data:`~.adult_onsets.ONSET_PARAMS`), its extensors' full stimulation scaled by
    ``effort``; or an old :data:`~.adult_jump.PARAMS` row (7 or 11 columns)."""
    if len(params) in (8, 12):
        ctl = controls_from_onsets([params])
        ctl.high = ctl.high * float(effort)
        return ctl
    return controls_from_vector([params], effort)


def chain_of(character, gravity=(0.0, -10.0, 0.0)) -> AdultChain:
    """The planted chain of ``character`` with the stored pushes' spine and elbow."""
    return AdultChain(character, gravity=gravity, **CHAIN)


def _phase(label, rows, **kw):
    """A :class:`Phase` from per-frame dicts with ``t``, ``g``, ``gd``, ``offset``, ``grf``,
    ``L`` and the five energy keys."""
    keys = ("kinetic", "potential", "elastic", "muscle_work", "dissipated")
    lx = np.array([r["L"] for r in rows])
    return Phase(
        label,
        np.array([r["t"] for r in rows]),
        np.array([r["g"] for r in rows]),
        np.array([r["gd"] for r in rows]),
        np.array([r["offset"] for r in rows]),
        np.array([r["grf"] for r in rows]),
        np.column_stack([lx, np.zeros((len(lx), 2))]),
        {k: np.array([r[k] for r in rows]) for k in keys},
        **kw,
    )


def _push_rows(chain, res):
    """The recorded push's rows (the last at the take-off instant ``res.time``)."""
    rows = []
    for i, h in enumerate(res.history):
        g, gd = h["g"][0], h["gd"][0]
        last = i == len(res.history) - 1
        row = {"t": float(res.time[0]) if last else h["t"], "g": g, "gd": gd}
        row.update(offset=np.array([0.0, h["toe_offset"][0]]), grf=np.array([0.0, *h["force"][0]]))
        row["L"] = com_state(chain, g, gd)[2]
        row.update(kinetic=h["kinetic"][0], potential=h["potential"][0])
        row.update(elastic=h["springs"][0] + h["tendon"][0], muscle_work=h["muscle_work"][0])
        row["dissipated"] = h["dissipated"][0]
        rows.append(row)
    return rows


def _flight_rows(chain, frames, t0, base):
    """Flight frames as rows from take-off time ``t0``; ``base`` the take-off row (its
    tendons keep their energy; the muscles' work is what the motion needs)."""
    weight = chain.mass * -chain.gravity[1]
    tendon = base["elastic"] - chain.elastic(base["g"])
    rows, e0 = [], None
    for fr in frames:  # the first is the take-off instant: the push's last row has it
        row = {"t": t0 + fr["t"], "g": fr["g"], "gd": fr["gd"], "offset": fr["offset"]}
        row.update(grf=np.zeros(3), L=fr["L"], kinetic=fr["kinetic"])
        row["potential"] = base["potential"] + weight * (fr["com"][0] - frames[0]["com"][0])
        row["elastic"] = chain.elastic(fr["g"]) + tendon
        e = row["kinetic"] + row["potential"] + row["elastic"]
        e0 = e if e0 is None else e0
        row["muscle_work"] = base["muscle_work"] + e - e0
        row["dissipated"] = base["dissipated"]
        rows.append(row)
    return rows[1:]


def _pushed(chain, params, effort, mu, cache):
    """The recorded push of ``params`` at ``effort`` (memoised in ``cache`` by effort: the
    push does not depend on the in-air pose)."""
    key = round(float(effort), 12)
    if cache is None or key not in cache:
        res = push(chain, controls_of(params, effort), dt=STEP, mu=mu, record=True)
        if cache is None:
            return res
        cache[key] = res
    return cache[key]


def takeoff_and_flight(chain, params, effort=1.0, ground=0.0, mu=0.8, hip=None, cache=None):
    """The push of parameter row ``params`` at ``effort`` and the flight from its take-off.

    ``hip``: the hip flexion the legs are brought forward to in the air, rad (default
    :data:`~.adult_flight.LAND_HIP`); ``cache`` a dict memoising the pushes by effort.
    Returns ``(push, flight)`` :class:`Phase` s; ``flight`` is None when the push did not
    take off (``push.status`` says why). ``flight.info``: ``touchdown`` (the last frame's
    dict from :func:`~.adult_flight.fly`) and the flight's status.
    """
    res = _pushed(chain, params, effort, mu, cache)
    status = str(res.status[0])
    info = {"status": status, "speed": float(res.speed[0]), "angle": float(res.angle[0])}
    info.update(time=float(res.time[0]), result=res)
    if not res.took_off[0] or not res.history:
        k = sorted({float(mu.k) for mu in chain.character.muscles})
        info["status"] = (
            f"{status} (stored start pose: ankle, knee, hip flexion "
            f"{np.round(params[:3], 1).tolist()} deg; the thesis's springs k = {k} N/m)"
        )
        return _phase("thrust", _push_rows(chain, res), status="failed", info=info), None
    rows = _push_rows(chain, res)
    if res.com_velocity[0, 1] <= 0:  # "legs extended" while still sinking: no flight
        info["status"] = f"{status} with the CoM moving down ({res.com_velocity[0, 1]:.2f} m/s)"
        return _phase("thrust", rows, status="failed", info=info), None
    pushed = _phase("thrust", rows, status="took off", reason=status, info=info)
    hip = LAND_HIP if hip is None else float(hip)
    toe = (float(res.toe_offset[0]), float(res.toe_rate[0]))  # where the toes slid
    frames, fstatus, why = level_landing(chain, res.g[0], res.gd[0], ground, STEP, hip=hip, toe=toe)
    flight = _phase("air", _flight_rows(chain, frames, rows[-1]["t"], rows[-1]))
    flight.status, flight.reason = fstatus, why
    flight.info.update(touchdown=frames[-1], hip=hip)
    return pushed, flight


def landing_distance(chain, flight) -> float:
    """Forward distance, m, of the feet's midpoint (toes and heels) at touch-down from their
    midpoint at the start (the chain's toe and heel lines)."""
    td = flight.info["touchdown"]
    pos = chain.positions(td["g"])[..., 2] + td["offset"][1]
    ix = chain.skeleton.index
    mid = 0.5 * (pos[ix["toe_l"]] + pos[ix["heel_l"]])
    return float(mid - 0.5 * (chain.toe[1] + chain.heel[1]))


def _instant(before, fr):
    """A landing frame's ground force (y, z), N: the mean of the force just before its
    instant (the end of the step before, under that step's held torques) and just after
    (the start of its own step), as every frame's ``grf`` is (:class:`Phase`)."""
    return fr["force"] if before is None else 0.5 * (before + fr["force"])


def landing(chain, flight, mu=0.8, t_max=1.5) -> Phase:
    """Land the flight (:func:`~.adult_landing.land`) as a :class:`Phase` after it."""
    td = flight.info["touchdown"]
    out = land(chain, td["g"], td["gd"], td["offset_rate"], STEP, t_max, mu)
    weight = chain.mass * -chain.gravity[1]
    last = {k: v[-1] for k, v in flight.energy.items()}
    tendon = last["elastic"] - chain.elastic(td["g"])
    pe0 = last["potential"] - weight * td["com"][0]
    rows, before = [], None
    for fr in out["frames"]:
        row = {"t": flight.times[-1] + fr["t"], "g": fr["g"], "gd": fr["gd"]}
        row.update(offset=td["offset"], grf=np.array([0.0, *_instant(before, fr)]), L=fr["L"])
        before = fr.get("force_end")
        row.update(kinetic=fr["kinetic"], elastic=chain.elastic(fr["g"]) + tendon)
        row["potential"] = pe0 + weight * (fr["com"][0] + td["offset"][0])
        row["muscle_work"] = last["muscle_work"] + fr["muscle_work"]
        row["dissipated"] = last["dissipated"] + out["impact"]["lost"]
        rows.append(row)
    rows = rows[1:]  # the first is the touch-down instant, after the impact: the flight ends there
    info = {"impact": out["impact"], "after_impact": out["frames"][0] if out["frames"] else None}
    if not rows:
        return Phase("landing", *[np.zeros((0,))] * 6, {}, out["status"], out["reason"], info)
    return _phase("landing", rows, status=out["status"], reason=out["reason"], info=info)


def attempt(chain, params, effort=1.0, ground=0.0, mu=0.8, hip=None, cache=None) -> dict:
    """One whole jump: push, flight and (when the feet touched down first) the landing.

    ``hip`` and ``cache`` as :func:`takeoff_and_flight`. Returns a dict with ``effort``,
    ``hip`` (rad), ``push``, ``flight``, ``landing`` (:class:`Phase` s or None),
    ``status`` (``"landed"``, ``"fell"`` or ``"failed"``), ``reason`` and ``distance``:
    where the feet touched down, m ahead of the start (NaN without a touch-down).
    """
    pushed, flight = takeoff_and_flight(chain, params, effort, ground, mu, hip, cache)
    hip = LAND_HIP if hip is None else float(hip)
    out = {"effort": effort, "hip": hip, "push": pushed, "flight": flight, "landing": None}
    if flight is None:
        return dict(out, status="failed", reason=pushed.info["status"], distance=np.nan)
    if flight.status != "touchdown":
        return dict(out, status="failed", reason=flight.reason, distance=np.nan)
    out["distance"] = landing_distance(chain, flight)
    out["landing"] = landed = landing(chain, flight, mu)
    return dict(out, status=landed.status, reason=landed.reason)


def plan(chain, distance, params, tol=0.01, ground=0.0, mu=0.8, hips=None, far=None) -> dict:
    """The push, in-air hip flexion and effort whose whole jump lands ``distance`` m ahead.

    The legs come further forward in the air with more hip flexion, so the feet touch down
    further ahead (thesis 3.6.3: the in-air stage brings the legs forward for the
    landing); the landing is harder the further they are ahead of the CoM. The hip
    flexions ``hips`` (rad, default :data:`LANDING_HIPS`) of push ``params`` are tried in
    order (:func:`plan_at`, the pushes shared), then those of ``far`` (``(params, hips)``;
    default :data:`STORED` ``["far"]`` with :data:`FAR_HIPS`; ``()`` for none): the first
    whose jump is ``"planned"`` is the answer. Otherwise, when no try reaches the target,
    ``"infeasible"`` with the farthest touch-down (``reach``) and every hip flexion's;
    else the nearest landed try.
    """
    runs = [("", params, LANDING_HIPS if hips is None else hips)]
    far = (STORED["far"], FAR_HIPS) if far is None else far
    if len(far):
        runs.append(("far push ", *far))
    outs, names = [], []
    for name, p, hs in runs:
        cache = {}
        for hip in hs:
            out = plan_at(chain, distance, p, tol, ground, mu, hip, cache)
            if out["status"] == "planned":
                return dict(out, reach=max([out["reach"], *(o["reach"] for o in outs)]))
            outs.append(out)
            names.append(f"{name}{np.degrees(hip):.0f} deg")
    return _unplanned(outs, names, distance)


def _unplanned(outs, names, distance):
    """:func:`plan`'s answer when no hip flexion planned the jump."""
    reaches = np.array([o["reach"] for o in outs], float)
    reach = float(np.nanmax(reaches)) if np.isfinite(reaches).any() else np.nan
    each = ", ".join(f"{n}: {o['reach']:.3f} m" for n, o in zip(names, outs))
    live = [o for o in outs if o["status"] != "infeasible"]
    if not live:
        far = outs[int(np.argmax(np.nan_to_num(reaches, nan=-np.inf)))]
        why = f"{far['reason']} (farthest touch-down by in-air hip flexion: {each})"
        return dict(far, reason=why, reach=reach)
    best = min(live, key=lambda o: (o["status"] != "missed", abs(o["distance"] - distance)))
    why = f"{best['reason']} (touch-down reach by in-air hip flexion: {each})"
    return dict(best, reason=why, reach=reach)


def plan_at(chain, distance, params, tol=0.01, ground=0.0, mu=0.8, hip=None, cache=None) -> dict:
    """The effort whose whole jump lands ``distance`` m ahead with the in-air hip flexion
    ``hip`` (rad; default :data:`~.adult_flight.LAND_HIP`; ``cache`` shares the pushes).

    The full-effort :func:`attempt` first: when it does not take off, or its feet touch
    down short of ``distance`` by more than ``tol``, ``status`` is ``"infeasible"`` (the
    reason quotes both distances). Otherwise secant steps on the effort (at most
    :data:`PLAN_ITERATIONS`) on where the feet touch down, whether or not a try lands
    (a weaker push leaves with a different angular momentum, so a full-effort try that
    slips does not rule out a weaker one that lands). The landed try nearest the target
    is the answer: ``status`` ``"planned"`` (within ``tol``) or ``"missed"``; when no try
    landed, the try nearest the target with its own status and reason (the numbers of
    the tries appended). Returns the chosen :func:`attempt` dict with ``status``,
    ``reason``, ``reach`` (where the full-effort jump's feet touch down, m) and ``tries``.
    """
    full = attempt(chain, params, 1.0, ground, mu, hip, cache)
    reach = full["distance"]
    if full["flight"] is None:  # no effort can take off if the strongest cannot
        why = f"the adult's strongest stored push does not take off: {full['reason']}"
        return dict(full, status="infeasible", reason=why, reach=reach, tries=1)
    if distance > reach + tol:  # NaN (no touch-down) falls through to the attempt's status
        info = full["push"].info
        why = (
            f"the adult's strongest stored push (full effort, take-off {info['speed']:.2f} "
            f"m/s at {info['angle']:.1f} deg) touches down {reach:.3f} m ahead "
            f"(its landing: {full['status']}); {distance:.3f} m asked"
        )
        return dict(full, status="infeasible", reason=why, reach=reach, tries=1)
    if np.isnan(reach):
        return dict(full, reach=reach, tries=1)
    tries = _secant(chain, params, distance, tol, full, ground, mu, hip, cache)
    return _chosen(tries, distance, tol, reach)


def _secant(chain, params, distance, tol, full, ground, mu, hip=None, cache=None):
    """Secant steps on the effort from the full-effort try (bounded); all tries."""
    tries, prev = [full], full
    e = max(MIN_EFFORT, min(0.99, distance / full["distance"]))
    for _ in range(PLAN_ITERATIONS):
        if abs(prev["distance"] - distance) <= tol and prev["status"] == "landed":
            break
        now = attempt(chain, params, e, ground, mu, hip, cache)
        tries.append(now)
        if np.isnan(now["distance"]):  # no touch-down: halfway back to the last good effort
            e = 0.5 * (e + prev["effort"])
            continue
        slope = (now["distance"] - prev["distance"]) / (e - prev["effort"] or 1e-9)
        step = (now["distance"] - distance) / (slope if abs(slope) > 1e-6 else 1e-6)
        prev, e = now, float(np.clip(e - step, MIN_EFFORT, 1.0))
        if abs(now["distance"] - distance) <= tol:
            break
    return tries


def _chosen(tries, distance, tol, reach):
    """The landed try nearest ``distance`` (``"planned"`` / ``"missed"``), or the nearest
    try with its own status when none landed."""
    summary = "; ".join(
        f"effort {t['effort']:.3f}: {t['distance']:.3f} m, {t['status']}" for t in tries
    )
    landed = [t for t in tries if t["status"] == "landed"]
    pool = landed or [t for t in tries if np.isfinite(t["distance"])]
    best = min(pool, key=lambda t: abs(t["distance"] - distance))
    miss = abs(best["distance"] - distance)
    if not landed:
        why = f"{best['reason']} (no try landed; tries: {summary})"
        return dict(best, reason=why, reach=reach, tries=len(tries))
    why = (
        f"effort {best['effort']:.3f}: the feet land {best['distance']:.3f} m ahead, "
        f"{distance:.3f} m asked ({100 * miss:.1f} cm off)"
    )
    status = "planned" if miss <= tol else "missed"
    if status == "missed":  # what the tries nearer the target did
        why += f"; tries: {summary}"
    return dict(best, status=status, reason=why, reach=reach, tries=len(tries))
