"""The adult lands farther (issue 11): flexors in the landing, the far push, 1.2 to 1.6 m.

jumplab.hill.flexor_capacity, jumplab.dynamics.adult_landing, adult_sim.plan.
"""

import numpy as np
import pytest

import jumplab as jl
from jumplab import hill
from jumplab.dynamics import adult_landing, adult_sim
from jumplab.dynamics.adult_push import CONTACT_FLOOR

G = 10.0


@pytest.fixture(scope="module")
def ch():
    return jl.adult_character(k=2000.0)  # the stored pushes' springs


@pytest.fixture(scope="module")
def farther(ch):
    """A jump beyond any landing of the stored arm-swing push (it lands up to 1.03 m)."""
    return jl.simulate(ch, jl.JumpSpec(target=(0, 0, 1.2), physics="dynamic"))


@pytest.fixture(scope="module")
def chain(ch):
    return adult_sim.chain_of(ch)


def test_the_flexors_are_anderson_et_al_2007s(ch):
    # isometric, at each row's own optimum: C1 m g h of the 73 kg, 1.75 m man, one leg
    rows = hill.ANDERSON_2007_FLEXION["male"]
    phi = np.array([rows[j][2] for j in ("hip", "knee", "ankle")] * 2)
    peak = hill.flexor_capacity(ch.hill, phi, np.zeros(6))
    want = [rows[j][0] * 73 * 9.81 * 1.75 for j in ("hip", "knee", "ankle")]
    assert peak == pytest.approx(want * 2, rel=1e-12)
    assert peak[:3] == pytest.approx([141.6, 109.0, 41.4], abs=0.1)
    # shortening flexors (the joint flexing: extension velocity < 0) give less, lengthening
    # more; the strength factor scales them as it scales the extensors
    slow = hill.flexor_capacity(ch.hill, phi, np.full(6, -3.0))
    fast = hill.flexor_capacity(ch.hill, phi, np.full(6, 3.0))
    assert np.all(slow < peak) and np.all(fast > peak)
    strong = jl.adult_character(k=2000.0, strength=1.5)
    assert hill.flexor_capacity(strong.hill, phi, np.zeros(6)) == pytest.approx(1.5 * peak)
    woman = jl.adult_character(k=2000.0, sex="female", mass=62.0, height=1.7)
    rows_f = hill.ANDERSON_2007_FLEXION["female"]
    phi_f = np.array([rows_f[j][2] for j in ("hip", "knee", "ankle")] * 2)
    got = hill.flexor_capacity(woman.hill, phi_f, np.zeros(6))[0]
    assert got == pytest.approx(rows_f["hip"][0] * 62.0 * 9.81 * 1.7, rel=1e-12)


def test_the_landing_can_flex_but_only_as_far_as_the_flexors_can(chain):
    # a touch-down pose with the feet ahead of the CoM; a controller asking for strong
    # flexion at the ankle and hip gets at most the flexors' capacity, inside the limits
    g = np.radians([0.0, -14.6, -44.6, -19.6, 97.7])
    gd = np.zeros(5)
    lo, hi = adult_landing._capacity(chain, g, gd)
    assert np.all(lo < 0) and np.all(hi > 0)
    tau = adult_landing.allocate(chain, g, gd, np.array([-900.0, 300.0, -300.0]), (lo, hi), 0.8)
    assert np.all(tau >= lo - 1e-9) and np.all(tau <= hi + 1e-9)
    assert tau[0] < 0  # the dorsiflexors pull the shank over the foot
    d = chain.forward(g[None], gd[None], np.zeros(1), tau[None], np.zeros(1, bool))
    gr = chain.ground(d, gd[None])
    fy, fz = gr["force"][0]
    assert fy > 0 and abs(fz) <= adult_landing.FRICTION_USE * 0.8 * fy * (1 + 1e-6)
    assert chain.heel[1] <= gr["cop_z"][0] <= chain.toe[1]


def test_the_capture_point_says_where_the_body_can_stop(chain):
    g = np.radians([0.0, -14.6, -44.6, -19.6, 97.7])
    still = adult_landing.capture(chain, g, np.zeros(5))
    assert still["speed"] == pytest.approx(0.0, abs=1e-12)
    assert still["point"] == pytest.approx(-still["behind"])  # at rest: the CoM itself
    moving = adult_landing.capture(chain, g, np.array([0.0, 1.0, 1.0, 1.0, 0.0]))
    assert moving["point"] > still["point"]  # turning forward: carried towards the toes


def test_a_frame_stands_only_with_its_weight_carried_over_the_feet(chain):
    # the bottom of a squat: the CoM stops for an instant while the ground pushes 1.7 body
    # weights, or stops behind the heels: neither is standing
    weight = chain.mass * G
    mid = 0.5 * (chain.heel[1] + chain.toe[1])
    frame = {"vcom": np.zeros(2), "force": np.array([weight, 0.0]), "com": np.array([0.8, mid])}
    assert adult_landing._at_rest(chain, frame, np.zeros(5))
    squat = dict(frame, force=np.array([1.7 * weight, 0.0]))
    behind = dict(frame, com=np.array([0.8, chain.heel[1] - 0.05]))
    moving = dict(frame, vcom=np.array([0.0, 2 * adult_landing.REST_SPEED]))
    for f in (squat, behind, moving):
        assert not adult_landing._at_rest(chain, f, np.zeros(5))


def test_the_far_push_lands_farther_and_stands(farther, ch):
    # 1.2 m: beyond every landing of the stored arm-swing push (its heels land far ahead
    # of a CoM turning back); the far push (less backward turn, hips flexed 70 deg in the
    # air) lands it within 1 cm and stands
    res = farther
    assert res.status == "landed", res.reason
    plan = res.diagnostics["plan"]
    assert abs(plan["distance"] - 1.2) <= 0.01  # the feet's midpoint within 1 cm
    take = res.diagnostics["takeoff"]
    assert take["angular_momentum"] > -8.0  # the arms push leaves at -15.4 kg m^2/s
    an, e = res.animation, res.energy
    land = an.stage == "landing"
    f = an.grf[land]
    bw = ch.mass * G
    assert f[:, 1].min() > -1e-3 * bw  # the ground never pulls
    judged = f[:, 1] >= CONTACT_FLOOR * bw
    assert np.all(np.abs(f[judged, 2]) <= 0.8 * f[judged, 1] + 1e-9)
    assert f[-1, 1] == pytest.approx(bw, rel=adult_landing.REST_FORCE)  # standing
    assert e["unaccounted"].abs().max() < 0.01 * e["kinetic"].max()
    stance = an.stage != "air"
    assert np.all(ch.skeleton.within_limits(an.euler[stance], atol=1e-6))


def test_one_point_three_metres_says_why_not_with_numbers(ch):
    # the far push's feet reach 1.32 m, but with the heels more than about 0.09 m ahead of
    # the CoM at touch-down the CoM stops behind the heels at the bottom of the squat and
    # the adult falls back: the nearest landing that stands is short by more than 1 cm,
    # and the reason gives it and every try
    res = jl.simulate(ch, jl.JumpSpec(target=(0, 0, 1.3), physics="dynamic"))
    assert res.status == "failed", res.reason
    plan = res.diagnostics["plan"]
    assert plan["reach"] > 1.3 and 1.2 < plan["distance"] < 1.29
    assert "Landed and stood" in res.reason and "cm from the target" in res.reason
    # the tries that do not stand fall (after the toes slide at take-off, the 1.300 m try
    # falls back; before it ended "failed")
    assert "tries: effort" in res.reason and ", fell" in res.reason
    assert "15 deg: 1.196 m" in res.reason and "far push 80 deg: 1.317 m" in res.reason


def test_a_far_landing_that_does_not_stand_quotes_its_capture_point(chain):
    # the far push at full effort with the hips flexed 80 deg: feet 1.317 m ahead; the CoM
    # stops behind the heels and the adult falls back (or slips)
    a = adult_sim.attempt(chain, adult_sim.STORED["far"], 1.0, hip=np.radians(80.0))
    assert a["distance"] == pytest.approx(1.317, abs=1e-3)
    assert a["status"] in ("failed", "fell")
    assert "capture point" in a["reason"] and "m behind the heels moving" in a["reason"]


def test_one_point_six_metres_says_why_not_with_numbers(ch):
    res = jl.simulate(ch, jl.JumpSpec(target=(0, 0, 1.6), physics="dynamic"))
    assert res.status == "infeasible", res.reason
    assert "1.600 m asked" in res.reason and "far push 80 deg: 1.317 m" in res.reason
    assert res.diagnostics["plan"]["reach"] == pytest.approx(1.497, abs=1e-3)
