"""The compiled landing loop and in-air sub-steps (issue 14): the numbers of the numpy code."""

import numpy as np
import pytest

import jumplab as jl
from jumplab.dynamics import airplan, inair, inair_nb, sink
from jumplab.dynamics.landing import land

CH = jl.thesis_character(k=40000)

#: Touch-downs that land and stand, tip over after a while, and hit a joint limit early.
TOUCHDOWNS = [
    {"pelvis": [0, 0.75, -0.05], "velocity": [0, -1.0, 0.3]},
    {"pelvis": [0, 0.76, -0.06], "velocity": [0, -1.5, 0.6], "lean": 0.1},
    {"pelvis": [0, 0.78, 0.0], "velocity": [0, -2.0, 1.0]},
]


def _same_landing(a, b):
    assert (a.status, a.reason) == (b.status, b.reason)
    for k in ("pelvis", "force", "cop", "positions", "q", "angular_momentum"):
        np.testing.assert_array_equal(getattr(a, k), getattr(b, k), err_msg=k)
    assert a.ledger.keys() == b.ledger.keys()
    for k in a.ledger:
        np.testing.assert_array_equal(a.ledger[k], b.ledger[k], err_msg=k)


def test_compiled_landing_is_the_numpy_loop(monkeypatch):
    """:func:`.sink.sink` (compiled chunks, checked at once) lands like
    :func:`.sink.reference_sink` (numpy, sub-step by sub-step): the same status, reason,
    tracks and ledger, bit for bit, for a landing that stands and two that fall."""
    fast = [land(CH, **td) for td in TOUCHDOWNS]
    monkeypatch.setattr(sink, "_compiled", lambda *a, **k: None)
    slow = [land(CH, **td) for td in TOUCHDOWNS]
    assert [r.status for r in fast] == ["landed", "fell", "fell"]
    assert "tips over" in fast[1].reason and "past its limit" in fast[2].reason
    for a, b in zip(fast, slow):
        _same_landing(a, b)


def test_the_landing_takes_the_compiled_path(monkeypatch):
    """A planted landing does not fall back to the numpy loop (a kernel that stopped
    compiling would, silently)."""

    def refuse(*a, **k):
        raise AssertionError("the numpy loop ran")

    monkeypatch.setattr(sink, "reference_sink", refuse)
    assert land(CH, **TOUCHDOWNS[0]).status == "landed"


def test_a_degenerate_landing_state_falls_back_to_numpy(monkeypatch):
    """Where the compiled integration reports a landing that failed before its end, the
    numpy loop lands it (here: a kernel that says every landing failed at once)."""
    calls = []
    real = sink.reference_sink
    monkeypatch.setattr(sink, "reference_sink", lambda *a: calls.append(1) or real(*a))
    integrate = sink.landing_nb.integrate

    def failing(*args):
        out = integrate(*args)
        return out[:5] + (np.zeros_like(out[5]),)

    monkeypatch.setattr(sink.landing_nb, "integrate", failing)
    got = land(CH, **TOUCHDOWNS[0])
    assert calls == [1] and got.status == "landed"


def _flights(duration=0.3):
    euler = CH.skeleton.rest_pose()
    takeoff = inair.TakeOff((0.0, 1.0, 0.0), (0.0, 2.0, 1.5), (0.5, 0.2, 0.0), euler)
    hips, knees = np.linspace(-1.4, -0.4, 6), np.linspace(0.4, 1.2, 6)
    return takeoff, airplan.landing_shape(CH, euler, hips, knees, 0.2, duration)


#: Flights: rows of :func:`_flights`, landing shape's duration s, sub-step s, recorded.
FLIGHTS = [
    ([0], 0.3, inair.H_AIR, True),  # one row on floats; still at touch-down
    ([1, 4], 0.3, inair.H_AIR, True),  # the planner's pairs
    (list(range(6)), 0.3, inair.H_AIR, True),  # the batched rates
    (list(range(6)), 0.3, 4e-3, False),  # the planner's coarse scan
    (list(range(6)), 0.9, inair.H_AIR, False),  # still moving at touch-down: numpy probes
]


@pytest.mark.parametrize("rows, duration, h, record", FLIGHTS)
def test_compiled_flights_are_the_numpy_ones(monkeypatch, rows, duration, h, record):
    """The compiled flight (:func:`.inair_nb.fly_rows` in chunks, the touch-downs after
    each chunk, their probes by :func:`.inair_nb.probe_ground` where the shapes are still,
    the shape states by :func:`.inair_nb.mass_state`) flies like the numpy sub-steps,
    probes and einsums (``inair.REFERENCE``): the same touch-downs and recorded
    orientations, bit for bit, on the compiled path."""
    takeoff, shape = _flights(duration)
    keys = ("time", "point", "solid", "where", "on_top", "rotation", "steps")
    monkeypatch.setattr(inair, "_FLOWN", [])  # fly them, not the kept flights
    probes, states = [], []
    real_probe, real_state = inair_nb.ground_probe, inair_nb.mass_state
    monkeypatch.setattr(inair_nb, "ground_probe", lambda *a: probes.append(1) or real_probe(*a))
    monkeypatch.setattr(inair_nb, "mass_state", lambda *a: states.append(1) or real_state(*a))
    fast = inair.fly_shaped(CH, takeoff, shape.take(rows), jl.Scene(), record=record, h=h)
    assert states and bool(probes) == (duration < 0.5)  # the compiled paths ran
    monkeypatch.setattr(inair, "REFERENCE", [True])
    n = len(states)
    slow = inair.fly_shaped(CH, takeoff, shape.take(rows), jl.Scene(), record=record, h=h)
    assert len(states) == n  # the numpy path alone
    assert np.all(np.isfinite(fast.time)) and len(np.unique(fast.time)) == len(rows)
    assert (fast.time.min() > duration) == (duration < 0.5)
    for k in keys[: 7 if record else 6]:
        np.testing.assert_array_equal(getattr(fast, k), getattr(slow, k), err_msg=k)
    again = inair.fly_shaped(CH, takeoff, shape.take(rows), jl.Scene(), record=record, h=h)
    assert len(states) == n and again.time is not slow.time  # kept, a copy
    np.testing.assert_array_equal(again.time, slow.time)


def test_compiled_shape_state_is_the_numpy_one():
    """:func:`.inair_nb.mass_state` gives :func:`.inair_ref.reference_state`'s offsets,
    rates, inertias and relative momenta bit for bit, for batches of moving and still
    shapes at one and many times."""
    _, shape = _flights(0.3)
    rng = np.random.default_rng(5)
    for t in (rng.uniform(0.0, 0.3, (6, 40)), np.full((6, 1), 0.5), rng.uniform(0, 0.4, (1, 3))):
        sh = shape.take(np.arange(len(t)))
        e, de = sh.at(t)
        ahead, behind = inair._points(CH, np.stack([e + inair.EPS * de, e - inair.EPS * de]))
        want = inair.reference_state(CH, ahead, behind, inair.EPS)
        got = inair._shape_state(CH, sh, t)
        for k in ("r", "dr", "inertia", "h"):
            np.testing.assert_array_equal(getattr(got, k), getattr(want, k), err_msg=k)
    assert np.ptp(want.h) > 0


def test_brake_times_are_the_shapes_limit_checks():
    """:func:`.airplan.brake_time` (the rest-to-rest part made once) picks the brakes the
    shapes' own limit checks (:func:`.airplan.limit_excess` of each trial) pick."""
    euler, ix = CH.skeleton.rest_pose(), CH.skeleton.index
    rate = np.zeros(euler.shape)
    for s in "lr":  # fast enough to carry some of the legs past their limits
        rate[ix[f"knee_{s}"], 0], rate[ix[f"hip_{s}"], 0] = 30.0, -30.0
    hips, knees = np.linspace(-1.4, -0.4, 8), np.linspace(0.4, 1.2, 8)
    shape = airplan.landing_shape(CH, euler, hips, knees, 0.2, 0.3)
    got = airplan.brake_time(CH, euler, shape.end, shape.duration, rate)
    want = np.full(len(hips), airplan.BRAKES[-1] * 0.3)
    for f in airplan.BRAKES[::-1]:  # the longest brake that fits wins
        trial = inair.Shape(euler, shape.end, shape.duration, rate, f * shape.duration)
        want = np.where(airplan.limit_excess(CH, trial) <= 1e-6, f * shape.duration, want)
    np.testing.assert_array_equal(got, want)
    assert len(np.unique(got)) > 1


def test_compiled_frame_points_are_the_numpy_forward_kinematics():
    """:func:`.inair_nb.points` (the 3x3 products fused as OpenBLAS adds them) gives
    :func:`.inair.reference_points` (numpy's ``@``): bit for bit on this machine's BLAS,
    to 1e-15 m on any."""
    _, shape = _flights()
    t = np.random.default_rng(9).uniform(0.0, 0.5, (6, 30))
    e, de = shape.at(t)
    e = np.stack([e + 1e-6 * de, e - 1e-6 * de])
    got, want = inair._points(CH, e), inair.reference_points(CH, e)
    assert got.shape == want.shape == e.shape[:-2] + (len(CH.skeleton) + 8, 3)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-15)


@pytest.mark.parametrize("active", [False, True])
def test_compiled_balance_push_is_the_numpy_one(monkeypatch, active):
    """:func:`.balance.balance_forward` of flat-footed states in one compiled call
    (:func:`.balance_nb.flat_forward`) returns numpy's state dict, every entry bit for bit,
    with and without the legs' active force."""
    from jumplab.dynamics import PlantedBody, balance

    body = PlantedBody(CH, lean=0.1)
    rng = np.random.default_rng(21)
    n = 40
    pelvis = body.ready + rng.uniform(-0.15, 0.0, (n, 3)) * [0.3, 1.0, 0.5]
    p = np.column_stack([pelvis, rng.uniform(0.0, 1.0, n)])
    v = rng.normal(0.0, 1.0, p.shape)
    target, gain = rng.uniform(-2.0, 0.0, n), rng.uniform(5.0, 30.0, n)
    force = rng.normal(0.0, 50.0, (n, 3)) if active else None
    fast = balance.balance_forward(body, p, v, target, gain, force)
    monkeypatch.setattr(balance, "_flat_forward", lambda *a, **k: None)
    slow = balance.balance_forward(body, p, v, target, gain, force)
    assert fast.keys() == slow.keys()
    for k in slow:
        np.testing.assert_array_equal(fast[k], slow[k], err_msg=k)
    assert np.ptp(fast["lean_acc"]) > 0  # the law acted differently on the rows


def _release(body, active, record):
    """A balance push of crouches that end at different sub-steps, some for other reasons."""
    from jumplab.dynamics import release
    from jumplab.dynamics.balance import Balance

    n = 12
    offset = np.column_stack(
        [np.linspace(-0.03, 0.03, n), -np.linspace(0.04, 0.2, n), 0 * np.ones(n)]
    )
    force = np.tile([0.0, 0.0, 150.0], (n, 1)) + np.arange(n)[:, None] * [0, 0, 10.0]
    trunk = Balance.of(n, body.lean, np.linspace(-2.0, 0.0, n), np.linspace(5.0, 30.0, n))
    return release(
        body,
        body.ready + offset,
        np.tile([0.0, 0.0, 0.3], (n, 1)),
        mu=0.8,
        trunk=trunk,
        record=record,
        active=force if active else None,
    )


@pytest.mark.parametrize("active", [False, True])
def test_compiled_push_is_the_numpy_one(monkeypatch, active):
    """:func:`.push.release` of a flat-footed balance push by compiled chunks
    (:class:`.push_nb.Chunks`) gives the numpy sub-steps' :class:`.Release`, every field
    and the recorded history bit for bit, with and without the legs' active force."""
    import sys

    from jumplab.dynamics import PlantedBody, push_nb

    push = sys.modules["jumplab.dynamics.push"]  # the package exports a function ``push``
    body = PlantedBody(CH, lean=0.1)
    chunks = []
    real = push_nb.Chunks._integrate
    monkeypatch.setattr(
        push_nb.Chunks, "_integrate", lambda *a: chunks.append(real(*a)) or chunks[-1]
    )
    fast = _release(body, active, True)
    assert len(chunks) >= 3 and all(c is not None for c in chunks)  # compiled, 3+ chunks
    monkeypatch.setattr(push, "REFERENCE", [True])
    slow = _release(body, active, True)
    assert len(set(fast.time)) > 3  # candidates ended at different sub-steps
    np.testing.assert_array_equal(fast.reason, slow.reason)
    for k, a in vars(slow).items():
        if isinstance(a, np.ndarray) and a.dtype.kind == "f":
            np.testing.assert_array_equal(getattr(fast, k), a, err_msg=k)
    assert len(fast.history) == len(slow.history)
    for a, b in zip(fast.history, slow.history):
        for k in b:
            np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_warm_up_compiles_every_flight_kernel(monkeypatch):
    """After :func:`.jit.warm_up`, flights (one row, pairs, batches, the scan) add no new
    signature to any compiled kernel: numba compiles nothing in a timed run."""
    from jumplab.dynamics import jit

    jit.warm_up(CH)
    monkeypatch.setattr(inair, "_FLOWN", [])

    def signatures():
        return {id(k): len(k.dispatcher.signatures) for k in jit.KERNELS if k.dispatcher}

    before = signatures()
    for rows, duration, h, record in FLIGHTS:
        takeoff, shape = _flights(duration)
        inair.fly_shaped(CH, takeoff, shape.take(rows), jl.Scene(), record=record, h=h)
    assert signatures() == before and len(before) == len(jit.KERNELS)
