"""The adult in physics="dynamic" (issue 11): its own pipeline, push -> flight -> landing.

jumplab.stages.ADULT_PIPELINES, jumplab.dynamics.adult_sim / adult_flight / adult_landing.
"""

import numpy as np
import pytest

import jumplab as jl
from jumplab import stages
from jumplab.dynamics import adult_flight, adult_landing, adult_sim
from jumplab.dynamics.adult_controls import pose_coordinates
from jumplab.dynamics.adult_push import CONTACT_FLOOR, push

G = 10.0


@pytest.fixture(scope="module")
def ch():
    # the stored pushes were searched with the thesis's springs at k = 2000 (the default
    # 20000 holds no crouch: the springs alone lift more than the muscles can hold down)
    return jl.adult_character(k=2000.0)


@pytest.fixture(scope="module")
def chain(ch):
    return adult_sim.chain_of(ch)


@pytest.fixture(scope="module")
def jump(ch):
    """The adult's dynamic jump at a target inside its touch-down reach."""
    return jl.simulate(ch, jl.JumpSpec(target=(0, 0, 1.0), physics="dynamic"))


@pytest.fixture(scope="module")
def pushed(chain):
    return push(chain, adult_sim.controls_of(adult_sim.STORED["arms"]), dt=adult_sim.STEP)


def test_the_adult_has_its_own_pipeline(ch):
    spec = jl.JumpSpec(target=(0, 0, 1.0), physics="dynamic")
    assert [type(s) for s in stages.pipeline(spec, ch)] == list(stages.ADULT_PIPELINES["dynamic"])
    thesis = jl.thesis_character()
    assert [type(s) for s in stages.pipeline(spec, thesis)] == list(stages.PIPELINES["dynamic"])
    # the thesis mode is the thesis's for every character
    kin = jl.JumpSpec(target=(0, 0, 1.0))
    assert [type(s) for s in stages.pipeline(kin, ch)] == list(stages.PIPELINES["thesis"])


def test_a_target_beyond_any_standing_jump_is_infeasible_with_numbers(ch):
    res = jl.simulate(ch, jl.JumpSpec(target=(0, 0, 5.0), physics="dynamic"))
    assert res.status == "infeasible"
    assert "5.000 m asked" in res.reason and "m/s" in res.reason
    plan = res.diagnostics["plan"]
    assert plan["asked"] == pytest.approx(5.0) and plan["reach"] < 5.0
    assert f"{plan['reach']:.3f} m ahead" in res.reason


@pytest.mark.parametrize(
    "target, scene, words",
    [
        ((0.5, 0, 1.0), None, "planar"),
        ((0, 0, -0.5), None, "forward"),
        ((0, 0, 1.0), jl.Scene([jl.Box(center=(0, 0.1, 0.6), size=(1, 0.2, 0.2))]), "flat"),
    ],
)
def test_what_the_planar_adult_cannot_aim_at_is_said(ch, target, scene, words):
    res = jl.simulate(ch, jl.JumpSpec(target=target, physics="dynamic"), scene)
    assert res.status == "infeasible" and words in res.reason


def test_the_one_metre_jump_lands_on_target_and_stands(jump, ch):
    # the onset push (arms) at full effort touches down beyond 1 m, so the effort secant
    # can aim it; the landing holds the arrival pitch and brakes the body to rest
    assert jump.status == "landed", jump.reason
    plan = jump.diagnostics["plan"]
    assert plan["reach"] > 1.0 and 0.3 <= plan["effort"] < 1.0
    assert abs(plan["distance"] - 1.0) <= 0.01  # the feet's midpoint within 1 cm
    assert "cm from the target" in jump.reason
    an = jump.animation
    assert an.stage[-1] == "landing"
    # standing: the last frames' CoM is still (rest speed) and over the feet
    t, c = an.times[-3:], an.com[-3:]
    assert (
        np.abs(np.diff(c[:, 1:], axis=0) / np.diff(t)[:, None]).max() < 2 * adult_landing.REST_SPEED
    )
    assert c[-1, 1] > 0.5  # it arrived well ahead of the start, and on its feet
    assert np.all(an.grf[an.stage == "landing", 1] > 0)


def test_turning_a_trunk_that_arrives_leaning_back_forward_needs_the_hip_flexors(
    jump, ch, monkeypatch
):
    # the push leaves with backward angular momentum, so the trunk arrives pitched back;
    # bringing the pelvis forward to LAND_PELVIS on the ground takes the hip flexors: with
    # them the landing gets there and stands, with extensors alone (torques kept inside
    # the friction cone, allocate) the feet leave the ground (why the landing holds the
    # arrival pitch by default)
    chain = adult_sim.chain_of(ch)
    _, flight = adult_sim.takeoff_and_flight(
        chain, adult_sim.STORED["arms"], jump.diagnostics["plan"]["effort"]
    )
    td = flight.info["touchdown"]
    assert td["L"] < 0 and td["g"][3] < 0  # backward turn, trunk behind vertical
    args = (chain, td["g"], td["gd"], td["offset_rate"], adult_sim.STEP)
    held = adult_landing.land(*args)
    forced = adult_landing.land(*args, pelvis=adult_landing.LAND_PELVIS)
    assert held["status"] == "landed", held["reason"]
    assert forced["status"] == "landed", forced["reason"]
    assert forced["frames"][-1]["g"][3] == pytest.approx(adult_landing.LAND_PELVIS, abs=0.02)
    assert min(f["tau"][2] for f in forced["frames"]) < -50.0  # the hip flexors pulled
    monkeypatch.setattr(adult_landing, "FLEXORS", False)
    alone = adult_landing.land(*args, pelvis=adult_landing.LAND_PELVIS)
    assert alone["status"] != "landed"
    assert "slipped" in alone["reason"] or "left the ground" in alone["reason"]


def test_the_jump_is_the_models_and_its_ledger_balances(jump, ch):
    an, e = jump.animation, jump.energy
    assert any(ch.isdigit() for ch in jump.reason)  # the reason quotes numbers
    labels = list(dict.fromkeys(an.stage))
    assert labels == ["windup", "thrust", "air", "landing"]
    assert np.all(np.diff(an.times) > 0)
    # energy: the model's own ledger, closed within 1 % of the peak kinetic energy
    assert list(e.columns)[:5] == ["kinetic", "potential", "elastic", "muscle_work", "dissipated"]
    assert e["unaccounted"].abs().max() < 0.01 * e["kinetic"].max()
    assert e["muscle_work"].max() > 0  # the muscles pushed
    assert (np.diff(e["dissipated"]) >= -1e-9).all()
    # the frames are the chain's: every joint inside the adult's ranges of motion (the
    # root's "range" is the pelvis's world pitch: in the air the whole body turns)
    lim = ch.skeleton.limits[1:]
    joints = an.euler[:, 1:]
    assert np.all((joints >= lim[..., 0] - 1e-6) & (joints <= lim[..., 1] + 1e-6))
    stance = an.stage != "air"
    assert np.all(ch.skeleton.within_limits(an.euler[stance], atol=1e-6))
    assert an.grf.shape == (len(an), 3) and an.angular_momentum.shape == (len(an), 3)


def test_the_ground_only_pushes_inside_the_friction_cone(jump, ch):
    an = jump.animation
    bw = ch.mass * G
    stance = np.isin(an.stage, ("windup", "thrust", "landing"))
    f = an.grf[stance]
    assert f[:, 1].min() > -1e-3 * bw
    judged = f[:, 1] >= CONTACT_FLOOR * bw
    assert np.all(np.abs(f[judged, 2]) <= 0.8 * f[judged, 1] + 1e-9)
    assert np.all(an.grf[an.stage == "air"] == 0.0)
    # the push ends where the ground lets go: the take-off state is the push's own
    take = jump.diagnostics["takeoff"]
    assert take["com_velocity"][1] > 0
    assert jump.thrust_velocity == pytest.approx(take["com_velocity"])


def test_the_flight_is_a_parabola_with_its_angular_momentum_kept(jump, ch):
    an = jump.animation
    air = np.flatnonzero(an.stage == "air")
    t, c = an.times[air], an.com[air]
    # the skeleton's CoM of the recorded frames falls with g: a quadratic fits it exactly
    for axis, acc in ((1, -G), (2, 0.0)):
        fit = np.polyfit(t, c[:, axis], 2)
        assert 2 * fit[0] == pytest.approx(acc, abs=1e-6)
        assert np.abs(np.polyval(fit, t) - c[:, axis]).max() < 1e-9
    take = jump.diagnostics["takeoff"]
    lx = an.angular_momentum[air, 0]
    assert lx == pytest.approx(np.full(len(lx), take["angular_momentum"]), abs=1e-9)


def test_flight_from_the_push_keeps_momentum_and_lands_feet_first(chain, pushed):
    g0, gd0 = pushed.g[0], pushed.gd[0]
    c0, v0, l0, ke0 = adult_flight.com_state(chain, g0, gd0)
    # the chain's angular momentum about its CoM is the push's own figure at take-off
    assert l0 == pytest.approx(pushed.angular_momentum[0, 0], rel=1e-9)
    # the toes slid as the push unloaded: the chain moves with them
    toe = (pushed.toe_offset[0], pushed.toe_rate[0])
    assert 0 < toe[0] < 1e-3 and 0 < toe[1] < 0.2  # m, m/s
    assert v0 + [0.0, toe[1]] == pytest.approx(pushed.com_velocity[0, 1:], abs=1e-9)
    frames, status, _ = adult_flight.fly(chain, g0, gd0, knee=0.7, hip=0.26, toe=toe)
    assert frames[0]["vcom"] == pytest.approx(pushed.com_velocity[0, 1:], abs=1e-9)
    assert frames[0]["offset"] == pytest.approx([0.0, toe[0]], abs=1e-12)
    v1 = pushed.com_velocity[0, 1:]  # the whole chain moving with its toes adds m (v1^2 - v0^2) / 2
    ke1 = ke0 + 0.5 * chain.mass * (v1 @ v1 - v0 @ v0)
    assert frames[0]["kinetic"] == pytest.approx(ke1)
    # L by finite differences of the recorded points (not the rate formula itself)
    lx = np.array([f["L"] for f in frames])
    assert np.ptp(lx) < 1e-9 * abs(l0) + 1e-9
    fr = frames[len(frames) // 2]
    h = 1e-6
    pts = (
        chain.positions(fr["g"] + h * fr["gd"])[..., 1:]
        - chain.positions(fr["g"] - h * fr["gd"])[..., 1:]
    )
    vel = pts / (2 * h) + fr["offset_rate"]
    x = chain.positions(fr["g"])[..., 1:] + fr["offset"]
    m = chain.masses
    com = m @ x / m.sum()
    r, u = x - com, vel - m @ vel / m.sum()
    spin = chain.spin(fr["gd"][None])[0]
    assert m @ (r[:, 0] * u[:, 1] - r[:, 1] * u[:, 0]) + spin == pytest.approx(l0, rel=1e-6)
    if status == "touchdown":
        pos = chain.positions(frames[-1]["g"])[..., 1] + frames[-1]["offset"][0]
        ix = chain.skeleton.index
        soles = [ix[n] for n in ("toe_l", "heel_l")]
        assert pos[soles].min() == pytest.approx(0.0, abs=1e-6)
        assert frames[-1]["vcom"][0] < 0


def test_a_drop_landing_comes_to_rest_with_its_energy_counted(chain):
    g = pose_coordinates(np.radians([[15.0, 35.0, 15.0]]))[0]
    out = adult_landing.land(chain, g, np.zeros(5), np.array([-1.5, 0.0]))
    assert out["status"] == "landed", out["reason"]
    hit, fr = out["impact"], out["frames"]
    before = 0.5 * chain.mass * 1.5**2
    assert 0 < hit["lost"] < before and hit["impulse"][0] > 0
    assert fr[0]["kinetic"] == pytest.approx(before - hit["lost"], rel=1e-9)
    # the muscles absorb the rest: kinetic + potential + elastic - work stays put
    weight = chain.mass * G
    led = [
        f["kinetic"] + weight * f["com"][0] + chain.elastic(f["g"]) - f["muscle_work"] for f in fr
    ]
    assert np.ptp(led) < 0.01 * fr[0]["kinetic"]
    assert fr[-1]["muscle_work"] < 0
    force = np.array([f["force"] for f in fr])
    cop = np.array([f["cop_z"] for f in fr])
    assert force[:, 0].min() > 0 and force[:, 0].max() > weight  # it braked the fall
    assert np.all((cop >= chain.heel[1]) & (cop <= chain.toe[1]))
    assert np.linalg.norm(fr[-1]["vcom"]) < adult_landing.REST_SPEED
    # the torques never exceed what the extensors (> 0) and flexors (< 0) can give
    for f in fr:
        lo, hi = adult_landing._capacity(chain, f["g"], f["gd"])
        assert np.all(f["tau"] >= lo - 1e-9) and np.all(f["tau"] <= hi + 1e-9)


def test_plan_steps_the_effort_onto_the_target(chain, monkeypatch):
    # a jump whose landing distance grows with the effort: the secant must find 0.42 m
    def fake(chain, params, effort=1.0, ground=0.0, mu=0.8, hip=None, cache=None):
        d = 0.1 + 0.5 * effort**1.5
        info = {"speed": 2.0 * effort, "angle": 40.0}
        return {
            "effort": effort,
            "distance": d,
            "status": "landed",
            "reason": "at rest",
            "push": adult_sim.Phase("thrust", *[np.zeros(0)] * 6, {}, info=info),
            "flight": "flew",
        }

    monkeypatch.setattr(adult_sim, "attempt", fake)
    out = adult_sim.plan(chain, 0.42, adult_sim.STORED["arms"])
    assert out["status"] == "planned" and abs(out["distance"] - 0.42) <= 0.01
    assert out["tries"] <= 1 + adult_sim.PLAN_ITERATIONS
    far = adult_sim.plan(chain, 0.8, adult_sim.STORED["arms"])
    assert far["status"] == "infeasible" and "0.600 m ahead" in far["reason"]


def test_plan_aims_a_weaker_push_when_the_strongest_does_not_land(chain, monkeypatch):
    # full effort slips on landing; weaker pushes land: the secant still steps onto 0.42 m
    def fake(chain, params, effort=1.0, ground=0.0, mu=0.8, hip=None, cache=None):
        ok = effort < 0.9
        info = {"speed": 2.0 * effort, "angle": 40.0}
        return {
            "effort": effort,
            "distance": 0.1 + 0.5 * effort**1.5,
            "status": "landed" if ok else "failed",
            "reason": "at rest" if ok else "the feet slipped",
            "push": adult_sim.Phase("thrust", *[np.zeros(0)] * 6, {}, info=info),
            "flight": "flew",
        }

    monkeypatch.setattr(adult_sim, "attempt", fake)
    out = adult_sim.plan(chain, 0.42, adult_sim.STORED["arms"])
    assert out["status"] == "planned" and abs(out["distance"] - 0.42) <= 0.01
    # a target only the slipping efforts reach: their own status, with the tries' numbers
    top = adult_sim.plan(chain, 0.59, adult_sim.STORED["arms"])
    assert top["status"] in ("failed", "missed") and "effort" in top["reason"]


def test_an_adult_whose_muscles_cannot_hold_the_start_is_infeasible_and_drawn_standing():
    # at the default k = 20000 N/m the thesis's springs open the crouch harder than the
    # extensors (which only extend) can hold it: no push starts
    adult = jl.adult_character()
    res = jl.simulate(adult, jl.JumpSpec(target=(0, 0, 1.0), physics="dynamic"))
    assert res.status == "infeasible" and "cannot hold the start pose" in res.reason
    assert "20000" in res.reason
    assert len(res.animation) == 1 and res.animation.stage[0] == "windup"


def test_landing_torques_stay_inside_the_friction_cone_when_they_can(chain):
    # a touch-down pose with the feet ahead of the CoM: the knee's extension alone drives
    # the feet backward beyond the controller's share of the cone (0.7 x 0.8 = 0.56)
    g = np.radians([0.0, -14.6, -44.6, -19.6, 97.7])
    gd = np.zeros(5)
    lo, cap = bounds = adult_landing._capacity(chain, g, gd)

    def ground(tau):
        d = chain.forward(g[None], gd[None], np.zeros(1), tau[None], np.zeros(1, bool))
        gr = chain.ground(d, gd[None])
        return gr["force"][0], gr["cop_z"][0]

    want = np.array([0.0, cap[1], 0.0])
    (fy, fz), _ = ground(want)
    assert abs(fz) / fy > adult_landing.FRICTION_USE * 0.8  # what clipping alone would do
    tau = adult_landing.allocate(chain, g, gd, want, bounds, 0.8)
    (fy, fz), cop = ground(tau)
    assert abs(fz) <= adult_landing.FRICTION_USE * 0.8 * fy * (1 + 1e-6)
    assert chain.heel[1] + adult_landing.COP_MARGIN - 1e-9 <= cop
    assert cop <= chain.toe[1] - adult_landing.COP_MARGIN + 1e-9
    assert np.all(tau >= lo) and np.all(tau <= cap)
    # torques that already keep the limits are taken as asked
    easy = np.array([50.0, 100.0, 100.0])
    assert np.array_equal(adult_landing.allocate(chain, g, gd, easy, bounds, 0.8), easy)
