"""The adult's honest push (jumplab.dynamics.adult_body / adult_controls / adult_push, issue 11)."""

import numpy as np
import pytest

import jumplab as jl
from jumplab.dynamics.adult_body import FLEX_ROWS, AdultChain
from jumplab.dynamics.adult_controls import ArmSwing, Controls, static_start
from jumplab.dynamics.adult_push import CONTACT_FLOOR, push


@pytest.fixture(scope="module")
def chain():
    return AdultChain(jl.adult_character(k=2000.0), spine=0.3, elbow=0.2)


def test_chain_is_the_skeleton(chain):
    # the animation's joint angles reproduce the chain's points exactly
    rng = np.random.default_rng(0)
    g = rng.normal(0, 0.4, (6, 5))
    x = chain.positions(g)
    e, root = chain.euler(g)
    for i in range(len(g)):
        p, _ = chain.skeleton.forward_kinematics(root[i], e[i])
        assert p == pytest.approx(x[i], abs=1e-12)
    # the toes do not move; the flexions are the Euler pitches
    assert np.allclose(x[:, chain.skeleton.index["toe_l"], 1:], chain.toe)
    ix = chain.skeleton.index
    assert chain.flexion(g)[:, 1] == pytest.approx(e[:, ix["knee_l"], 0])
    assert chain.flexion(g)[:, 2] == pytest.approx(-e[:, ix["hip_r"], 0])


def test_exact_kinematics_and_energy(chain):
    rng = np.random.default_rng(1)
    g, gd = rng.normal(0, 0.4, (5, 5)), rng.normal(0, 1.0, (5, 5))
    yz, q, bias = chain.kinematics(g, gd)
    # velocities and velocity products against central differences of the positions
    names = chain.skeleton.names
    rows = [names.index(n if n in names else n + "_l") for n in chain.point_names]
    h = 1e-6
    num = (chain.positions(g + h * gd) - chain.positions(g - h * gd))[:, rows, 1:] / (2 * h)
    assert chain.velocities(q, gd) == pytest.approx(num, abs=1e-7)
    h = 1e-4
    x2 = chain.positions(g + h * gd) + chain.positions(g - h * gd) - 2 * chain.positions(g)
    assert bias == pytest.approx(x2[:, rows, 1:] / h**2, abs=1e-5)
    # the dynamics' points carry the whole body; M is symmetric positive definite
    assert chain.point_masses.sum() == pytest.approx(73.0)
    m = chain.dynamics(g, gd)["M"]
    assert m == pytest.approx(np.swapaxes(m, 1, 2))
    assert np.all(np.linalg.eigvalsh(m) > 0)
    # the springs' energy is the character's own, and its gradient is exact
    ch = chain.character
    inside = g * 0.3  # within the joint-end stops' free range
    assert chain.elastic(inside) == pytest.approx(
        ch.muscle_energy(chain.positions(inside)).sum(-1), rel=1e-9
    )
    num = np.stack(
        [(chain.elastic(g + h * e) - chain.elastic(g - h * e)) / (2 * h) for e in np.eye(5)], 1
    )
    assert chain.elastic_gradient(g) == pytest.approx(num, rel=1e-5, abs=1e-5)


def test_static_start_holds_still(chain):
    pose = np.radians([[12.7226, 23.1908, 14.0737], [5.0, 10.0, 80.0]])
    g, hs, ok, reason = static_start(chain, pose)
    assert ok[0] and reason[0] == ""
    assert not ok[1] and "cannot hold" in reason[1]
    # the tendons' torques at the solved activations give zero acceleration
    hill = chain.character.hill
    flex = chain.flexion(g)[:, [2, 1, 0, 2, 1, 0]]
    tq = hill.tendon_k * np.maximum(flex - hs.ce, 0.0)
    joints = tq[:, :3][:, ::-1] + tq[:, 3:][:, ::-1]
    d = chain.forward(g[:1], np.zeros((1, 5)), np.zeros(1), joints[:1], np.zeros(1, bool))
    assert np.abs(d["acc"][0, 1:4]).max() < 1e-9
    assert d["held"][0, 0] > 0  # the flat feet press their heels: CoP behind the toes
    assert np.all(hs.activation[0] <= 1) and np.all(hs.activation[0] >= 0)
    assert FLEX_ROWS.shape == (3, 5)


def test_bad_input():
    with pytest.raises(jl.JumpError, match="active muscles"):
        AdultChain(jl.thesis_character())
    with pytest.raises(jl.JumpError, match="low"):
        Controls(np.zeros((1, 3)), low=1.5, onset=0.1, high=1.0)
    ch = AdultChain(jl.adult_character(k=2000.0))
    with pytest.raises(jl.JumpError, match="dt"):
        push(ch, Controls(np.zeros((1, 3)), 0.0, 0.1, 1.0), dt=0.5)
    assert CONTACT_FLOOR > 0
    assert ArmSwing(0.5, 2.0, 0.2, 0.4).at(1.0, 1)[0] == pytest.approx(2.0)


#: The longest pushes the batched search found (jumplab.dynamics.adult_jump layout:
#: start pose deg, hip onset s, knee and ankle delays s, hip excitation, arms), with the
#: arms held and with them swinging back, then forward and up.
NO_ARMS = [20.2116, 47.1459, 62.1933, 0.187, 0.0699, 0.0979, 0.9007]
WITH_ARMS = [26.2739, 60.4853, 68.0175, 0.1236, 0.0981, 0.1439, 0.5704]
WITH_ARMS += [0.6414, 2.1709, 0.1651, 0.3534]


#: The longest onset pushes found (jumplab.dynamics.adult_onsets layout: start pose deg,
#: hip, knee and ankle onsets s, countermovement excitation, hip offset s, arms), by
#: search_onsets (cross-entropy, 96 x 10 at 2 ms, best of 16 re-pushed at 0.5 ms; the
#: arms' shoulder torque within shoulder_limit()).
BEST_HELD = [22.798, 59.013, 82.837, 0.15125, 0.3775, 0.31186, 0.080859, 0.73926]
BEST_ARMS = [24.0899, 65.8699, 94.9026, 0.123371, 0.319126, 0.316041, 0.0642439, 0.531903]
BEST_ARMS += [0.356862, 1.70561, 0.134489, 0.308384]


#: Relative change of the push's outcome when dt halves from 1 to 0.5 ms (measured: see
#: jumplab.dynamics.adult_push.push).
DT_TOLERANCE = 0.03


@pytest.fixture(scope="module")
def swing(chain):
    from jumplab.dynamics.adult_jump import controls_from_vector

    return push(chain, controls_from_vector([WITH_ARMS]), record=True)


def _series(res, key):
    return np.array([row[key][0] for row in res.history])


def test_push_takes_off_honestly(chain, swing):
    r = swing
    assert r.status[0] == "ground let go"
    # the ground never pulls, friction stays in the cone, the CoP inside the feet
    f = _series(r, "force")
    assert f[:-1, 0].min() > 0 and abs(f[-1, 0]) < 1e-3 * 730  # take-off at F_y = 0
    bw = chain.mass * 10.0
    judged = f[:, 0] >= CONTACT_FLOOR * bw
    assert np.all(np.abs(f[judged, 1]) <= 0.8 * f[judged, 0])
    cop = _series(r, "cop_z")
    flat = ~_series(r, "toe").astype(bool) & judged
    assert np.all(cop[flat] >= chain.heel[1]) and np.all(cop[judged] <= chain.toe[1] + 1e-9)
    # every frame inside the adult's ranges of motion
    e, _ = chain.euler(np.array([row["g"][0] for row in r.history]))
    assert np.all(chain.skeleton.within_limits(e, atol=1e-9))
    # take-off state is the push's own: the CoM velocity of the last frame
    assert r.com_velocity[0, 1:] == pytest.approx(_series(r, "vcom")[-1], abs=1e-9)
    assert r.com_velocity[0, 1] > 0 and r.com_velocity[0, 2] > 0


def test_energy_ledger_balances(swing):
    r = swing
    ledger = _series(r, "ledger")
    peak = _series(r, "kinetic").max()
    assert np.abs(ledger - ledger[0]).max() < 0.01 * peak
    assert r.ledger_error[0] < 0.01
    # the leg muscles did positive work; the tendon torques' integral of tau omega is
    # the contractile work minus what the tendons kept
    assert r.ce_work[0].sum() > 0 and r.muscle_work[0] > 0 and r.arm_work[0] > 0
    start = _series(r, "tendon")[0]
    # the first frame is after one step; the tendon held at the start is the static one
    assert r.mtu_work[0] == pytest.approx(
        r.ce_work[0].sum() - (r.tendon_energy[0] - start), rel=0.02, abs=2.0
    )


def test_countermovement_not_a_pause(swing):
    r = swing
    vy = _series(r, "vcom")[:, 0]
    act = _series(r, "activation")[:, :3]
    assert r.dip[0] > 0.02  # the CoM goes down first
    down = vy < -0.05
    rising = np.diff(act, axis=0, prepend=act[:1]) > 0
    # the hip and knee extensors (Hill order: hip, knee, ankle) switch on while the
    # body is still moving down: they brake the dip and turn it into the push
    assert np.any(down[:, None] & rising & (act > 0.2), axis=0)[:2].all()
    # it reverses: the lowest point is passed with the muscles on
    i = np.argmin(_series(r, "com")[:, 0])
    assert act[i].max() > 0.5 and vy[-1] > 0


def test_arm_swing_adds_take_off_speed(chain, swing):
    from jumplab.dynamics.adult_jump import controls_from_vector

    held = push(chain, controls_from_vector([NO_ARMS]))
    arms = swing
    assert held.took_off[0] and arms.took_off[0]
    assert held.arm_work[0] == 0.0 and arms.arm_work[0] > 0
    assert arms.speed[0] > 1.05 * held.speed[0]
    # and farther: Ashby & Heegaard (2002) measured 21 % more distance with the arms
    from jumplab.dynamics.adult_jump import com_distance

    d_arms, d_held = com_distance(arms, chain)[0], com_distance(held, chain)[0]
    assert d_arms > 1.1 * d_held > 0


def test_push_does_not_hang_on_the_step(chain):
    # the split step (muscles, skeleton, muscles) converges: halving dt from 1 to 0.5 ms
    # moves the take-off speed and the dip by less than DT_TOLERANCE of their values
    from jumplab.dynamics.adult_jump import controls_from_vector

    ctl = controls_from_vector([NO_ARMS])
    coarse, fine = push(chain, ctl, dt=1e-3), push(chain, ctl, dt=5e-4)
    assert coarse.took_off[0] and fine.took_off[0]
    assert abs(coarse.speed[0] / fine.speed[0] - 1) < DT_TOLERANCE
    assert abs(coarse.dip[0] / fine.dip[0] - 1) < DT_TOLERANCE
    assert abs(coarse.time[0] - fine.time[0]) < 5e-3  # of a 0.5 s push


def test_measurements_and_views(chain, swing):
    from jumplab.dynamics.adult_jump import compare, frames, ledger, metrics

    m = metrics(swing, chain).iloc[0]
    assert m["status"] == "ground let go"
    assert m["peak_grf_bw"] > 1.0 and m["dip"] > 0 and m["push_duration"] > 0.1
    assert np.isfinite(m["com_distance"]) and m["com_distance"] > 0
    table = ledger(swing)
    assert list(table.columns) == [
        "kinetic",
        "potential",
        "elastic",
        "muscle_work",
        "dissipated",
        "total",
    ]
    assert (table["dissipated"].diff().fillna(0) >= 0).all()
    total = table["kinetic"] + table["potential"] + table["elastic"] - table["muscle_work"]
    assert (total + table["dissipated"]).to_numpy() == pytest.approx(table["total"].to_numpy())
    root, euler = frames(swing, chain)
    assert euler.shape == (len(table), len(chain.skeleton), 3)
    assert np.all(chain.skeleton.within_limits(euler, atol=1e-9))
    cmp = compare(m, m)
    assert cmp.loc["distance gained by the arms", "ours"] == pytest.approx(0.0)
    assert (cmp["source"] != "").all()
    assert cmp.loc["distance, arms (ours: CoM)", "published"] == pytest.approx(2.09)


def test_plan_push_hits_a_distance_or_says_why(chain):
    from jumplab.dynamics.adult_jump import plan_push

    # 0.435 m: between the grid's efforts 0.95 and 1 (below 0.84 this old push's toes
    # slide as it unloads, the ground's force on the cone's edge jams the sliding feet,
    # and the held toes then slip: no take-off to plan on)
    effort, row, status = plan_push(chain, WITH_ARMS, 0.435)
    assert status == "planned" and 0.9 < effort < 1
    assert abs(row["com_distance"] - 0.435) <= 0.01
    effort, row, status = plan_push(chain, WITH_ARMS, 1.0)
    assert np.isnan(effort) and status.startswith("infeasible") and "at most" in status
    assert row["com_distance"] < 1.0


def test_segments_have_de_levas_inertia(chain):
    # the chain's kinetic energy 0.5 gd' M gd is the rigid segments': each de Leva piece
    # m v_cm^2 / 2 + I_cm w^2 / 2, its CoM at c of the way from its proximal joint
    from jumplab.dynamics.adult_body import _C, _PIECES, SEGMENTS

    rng = np.random.default_rng(3)
    g, gd = rng.normal(0, 0.3, (4, 5)), rng.normal(0, 2.0, (4, 5))
    m = chain.dynamics(g, gd)["M"]
    ke = 0.5 * np.einsum("ni,nik,nk->n", gd, m, gd)
    h = 1e-6
    x0, x1 = chain.positions(g - h * gd), chain.positions(g + h * gd)
    ix, w = chain.skeleton.index, gd @ _C.T
    rigid = np.zeros(len(g))
    owner = {p: SEGMENTS.index(k) for k, ps in _PIECES.items() for p in ps}
    for s in chain.character.segments:
        c = s.com_fraction
        cm = [(1 - c) * x[:, ix[s.proximal]] + c * x[:, ix[s.distal]] for x in (x0, x1)]
        v = (cm[1] - cm[0]) / (2 * h)
        rigid += 0.5 * s.mass * (v * v).sum(-1) + 0.5 * s.inertia[0] * w[:, owner[s.name]] ** 2
    assert ke == pytest.approx(rigid, rel=1e-7)
    # the point masses alone carry more: about twice the thorax's and thighs' inertia
    pts = AdultChain(chain.character, chain.spine, chain.elbow, segment_inertia=False)
    ke_pts = 0.5 * np.einsum("ni,nik,nk->n", gd, pts.dynamics(g, gd)["M"], gd)
    assert np.all(ke_pts > ke)


def test_onset_controls_switch_at_their_onsets():
    # each extensor holds `low` until its onset, is fully on after it, the hip off after
    # its offset (Bobbert & van Soest's stimulation onsets)
    from jumplab.dynamics.adult_jump import controls_from_vector
    from jumplab.dynamics.adult_onsets import controls_from_onsets, onsets_from_vector

    c = controls_from_onsets([[20, 50, 70, 0.2, 0.3, 0.25, 0.1, 0.4]])

    def u(t, t_end=None):  # Hill order: hip, knee, ankle of the left leg
        t1 = None if t_end is None else np.array([t_end])
        return c.excitation(np.array([t]), t1)[0, :3]

    assert u(0.1) == pytest.approx([0.1, 0.1, 0.1])
    assert u(0.22) == pytest.approx([1.0, 0.1, 0.1])
    assert u(0.27) == pytest.approx([1.0, 0.1, 1.0])
    assert u(0.35) == pytest.approx([1.0, 1.0, 1.0])
    assert u(0.45) == pytest.approx([0.0, 1.0, 1.0])
    # a step holding the onset counts the part of it after the onset
    assert u(0.19, 0.21)[0] == pytest.approx(0.55)
    # the older layout with the hip fully excited is the same control
    old = [20, 50, 70, 0.2, 0.1, 0.05, 1.0]
    a = controls_from_vector([old], low=0.1)
    b = controls_from_onsets(onsets_from_vector([old], low=0.1))
    for t in (0.1, 0.22, 0.27, 0.5, 2.0):
        assert a.excitation(np.array([t])) == pytest.approx(b.excitation(np.array([t])))
    with pytest.raises(jl.JumpError, match="columns"):
        controls_from_onsets([[1.0, 2.0, 3.0]])


def test_search_onsets_is_bounded_and_keeps_its_best(chain):
    from jumplab.dynamics.adult_onsets import ONSET_HIGH, ONSET_LOW, search_onsets

    p, row, hist = search_onsets(
        chain, arms=False, n=8, generations=2, start=BEST_HELD, final_dt=None, keep=4
    )
    assert len(hist) == 2 and hist[1] >= hist[0]  # the best so far never gets worse
    assert np.all(p >= ONSET_LOW[:8]) and np.all(p <= ONSET_HIGH[:8])
    # re-pushed at the same step, the archive's best is the history's best
    assert row["jump_distance"] == pytest.approx(hist[-1])
    with pytest.raises(jl.JumpError, match="n must"):
        search_onsets(chain, n=2)


def test_jump_distance_is_toes_to_heels(chain, swing):
    from jumplab.dynamics.adult_jump import com_distance, jump_distance, landing_reach

    height, reach = landing_reach(chain)
    # in the landing posture the CoM is above the heels, the heels reach ahead of it
    assert 0.3 < height < 1.0 and reach > 0
    r = swing
    vy, vz = r.com_velocity[0, 1:]
    y0 = r.com[0, 1]
    t = (vy + np.sqrt(vy * vy + 20.0 * (y0 - height))) / 10.0
    assert y0 + vy * t - 5.0 * t * t == pytest.approx(height)  # the CoM lands there
    d = jump_distance(r, chain)[0]
    assert d == pytest.approx(r.com[0, 2] - chain.toe[1] + vz * t + reach)
    # it lands lower than it took off (legs reaching forward), so it flies farther
    assert y0 > height and d > com_distance(r, chain)[0] + reach


def test_anderson_passive_moments_are_conservative_and_resist():
    from jumplab.dynamics.adult_body import _passive

    ch = AdultChain(jl.adult_character(k=2000.0), spine=0.3, elbow=0.2, passive="anderson1999")
    rng = np.random.default_rng(5)
    g, h = rng.normal(0, 0.4, (4, 5)), 1e-6
    num = np.stack(
        [(ch.elastic(g + h * e) - ch.elastic(g - h * e)) / (2 * h) for e in np.eye(5)], 1
    )
    assert ch.elastic_gradient(g) == pytest.approx(num, rel=1e-5, abs=1e-5)
    # near the ends of the range the moment pushes back: deep dorsiflexion, hip
    # hyperextension, deep knee flexion
    resist = -_passive(np.radians([[35.0, 140.0, -50.0]]))[1][0]
    assert resist[0] < -50 and resist[1] < -10 and resist[2] > 50
    with pytest.raises(jl.JumpError, match="passive"):
        AdultChain(jl.adult_character(k=2000.0), passive="springs")


@pytest.fixture(scope="module")
def onset_pushes(chain):
    from jumplab.dynamics.adult_onsets import controls_from_onsets

    return tuple(push(chain, controls_from_onsets([p])) for p in (BEST_HELD, BEST_ARMS))


def test_onset_pushes_jump_farther_with_the_arms(chain, onset_pushes):
    from jumplab.dynamics.adult_jump import compare, metrics

    held, arms = (metrics(r, chain).iloc[0] for r in onset_pushes)
    table = compare(arms, held, estimate=True)
    ours = table.loc["distance toes to heels, arms (ours: estimate)"]
    assert ours["ours"] == pytest.approx(arms["jump_distance"]) and ours["published"] == 2.09
    for r, m, p in zip(onset_pushes, (held, arms), (BEST_HELD, BEST_ARMS)):
        # an honest take-off: the ground let go, inside the friction cone, the CoP never
        # behind the heels, the ledger closed
        assert m["status"] == "ground let go" and m["friction"] <= 0.8
        assert r.cop_margin[0] >= 0 and m["ledger_error"] < 0.01
        # the work that launched it is the muscles': the CoM's take-off kinetic energy
        # plus its rise cannot exceed the muscle work and the start's elastic energy
        g, hs, _, _ = static_start(chain, np.radians([p[:3]]))
        flex = chain.flexion(g)[:, [2, 1, 0, 2, 1, 0]]
        e0 = chain.character.hill.tendon_energy(flex, hs).sum() + chain.elastic(g)[0]
        rise = chain.mass * 10.0 * (r.com[0, 1] - r.start_com[0, 1])
        assert 0.5 * chain.mass * m["takeoff_speed"] ** 2 + rise < m["muscle_work"] + e0
        # proximal first: the hip extends before the knee and the ankle
        assert m["extension_hip"] < min(m["extension_knee"], m["extension_ankle"])
    # the arm swing adds take-off speed and distance (Ashby & Heegaard 2002: +12.7 %
    # speed, +21 % distance), and the shoulders did work for it
    assert arms["arm_work"] > 0 and held["arm_work"] == 0
    assert arms["takeoff_speed"] > 1.05 * held["takeoff_speed"]
    assert arms["com_distance"] > 1.1 * held["com_distance"]
    assert arms["jump_distance"] > 1.05 * held["jump_distance"]


def test_shoulder_torque_is_measured_and_bounded(chain, swing, onset_pushes):
    from jumplab.dynamics.adult_onsets import shoulder_limit

    # the push keeps the largest torque the prescribed arms needed, as recorded
    rec = np.abs(_series(swing, "shoulder_torque")).max()
    assert swing.peak_shoulder[0] == pytest.approx(rec, rel=1e-9)
    # the searched arm swing stays within what young men's shoulders can hold (both
    # arms, static at 0 deg: 2 x 89.9 N m)
    assert shoulder_limit() == pytest.approx(179.8)
    assert onset_pushes[1].peak_shoulder[0] <= shoulder_limit()
    # held arms need a torque too (to stay hanging as the trunk turns), but do no work
    assert onset_pushes[0].peak_shoulder[0] > 0 and onset_pushes[0].arm_work[0] == 0


def test_the_stored_longest_pushes_reproduce_what_they_measured(chain):
    # adult_sim.STORED_ESTIMATE was found by search_onsets (not re-run here): pushed again
    # at 0.5 ms, its controls give the stored take-off and toes-to-heels estimate
    from jumplab.dynamics import adult_sim
    from jumplab.dynamics.adult_jump import metrics
    from jumplab.dynamics.adult_onsets import controls_from_onsets

    rows = [adult_sim.STORED_ESTIMATE[k] for k in ("arms", "held")]
    res = push(chain, controls_from_onsets(rows[:1]), dt=5e-4)
    held = push(chain, controls_from_onsets(rows[1:]), dt=5e-4)
    for r, key in ((res, "arms"), (held, "held")):
        m = metrics(r, chain).iloc[0]
        want = adult_sim.STORED_ESTIMATE_RESULT[key]
        assert m["status"] == "ground let go" and m["friction"] <= 0.8
        for col, v in want.items():
            assert m[col] == pytest.approx(v, rel=2e-3), (key, col)
    # longer than the pushes the pipeline aims (STORED), and the arms add distance
    assert want["jump_distance"] > 1.09  # held: STORED's held estimate is 1.07 m
    arms = adult_sim.STORED_ESTIMATE_RESULT["arms"]["jump_distance"]
    assert arms > 1.2 * adult_sim.STORED_ESTIMATE_RESULT["held"]["jump_distance"]
    assert res.angular_momentum[0, 0] > 0  # it leaves turning forward


def test_sliding_toes_get_the_cones_edge_and_keep_lagranges_equations(chain):
    # AdultChain.forward(slide=kappa): the toes free to slide forward, the ground's
    # horizontal force -kappa F_y; the chain's rows with the toes' translation z'' added
    # (M g'' + b z'' = f + Q) hold exactly, and held toes (kappa = 0) are unchanged
    rng = np.random.default_rng(0)
    g = np.array([0.3, 0.2, -0.1, 0.2, 1.0]) + 0.1 * rng.normal(size=(4, 5))
    gd, tq = rng.normal(size=(4, 5)), 100 * rng.normal(size=(4, 3))
    kappa, toe = np.array([0.8, -0.8, 0.0, 0.8]), np.array([True, True, False, False])
    s_acc = rng.normal(size=4)
    d = chain.forward(g, gd, s_acc, tq, toe, kappa)
    fy, fz = chain.ground(d, gd, np.zeros(4))["force"].T
    pushes = fy > 0
    assert pushes[[1, 3]].all()
    np.testing.assert_allclose(fz[pushes & (kappa != 0)], -(kappa * fy)[pushes & (kappa != 0)])
    # where the ground would pull, no friction: the toes slide freely (F_z = 0)
    assert np.allclose(fz[~pushes & (kappa != 0)], 0.0, atol=1e-9)
    held = chain.forward(g, gd, s_acc, tq, toe)
    np.testing.assert_array_equal(d["acc"][2], held["acc"][2])
    dyn = chain.dynamics(g, gd)
    b = np.einsum("j,nji->ni", chain.point_masses, chain.jacobian(dyn["jac"])[:, :, 1, :])
    rows = np.einsum("nik,nk->ni", dyn["M"], d["acc"]) + b * d["slide_acc"][:, None]
    rows = rows - dyn["f"] + tq @ FLEX_ROWS - d["held"]
    assert np.abs(rows).max() < 1e-9
