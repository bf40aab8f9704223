"""The outside check of the adult (issue 11): its jump in MuJoCo, its ranges of motion.

jumplab.mjcf (segment inertials, finite-difference breaks), jumplab.mjcf_adult.
"""

import numpy as np
import pytest

import jumplab as jl
from jumplab import mjcf, mjcf_adult
from jumplab.differences import finite_differences
from jumplab.dynamics import adult_landing, adult_sim
from jumplab.dynamics.push import CONTACT_FLOOR

mujoco = pytest.importorskip("mujoco")  # the `test` extra installs it

G = np.array([0.0, -10.0, 0.0])
#: The adult's dynamic jump recorded at the model's own 1 ms step (every step is a frame:
#: the default 60 fps frames are a subset of these).
DENSE = dict(dt=adult_sim.STEP, max_air_time=2.0)


@pytest.fixture(scope="module")
def ch():
    return jl.adult_character(k=2000.0)  # as tests/test_adult_pipeline.py


@pytest.fixture(scope="module")
def dense(ch):
    """The landed 1.0 m jump, every 1 ms step recorded."""
    res = jl.simulate(ch, jl.JumpSpec(target=(0, 0, 1.0), physics="dynamic", **DENSE))
    assert res.status == "landed", res.reason
    return res


@pytest.fixture(scope="module")
def checked(ch, dense):
    return mjcf_adult.check_jump(ch, dense.animation, G)


def _random_poses(sk, rng, n):
    """Poses with every free axis inside its range, locked axes at 0; random root turn."""
    lo, hi = sk.limits[..., 0], sk.limits[..., 1]
    e = rng.uniform(lo, hi, size=(n, len(sk), 3))
    e[:, 0] = rng.uniform(-0.5, 0.5, size=(n, 3))
    return rng.normal(size=(n, 3)), e


# ------------------------------------------------------------------------- the export


def test_the_adults_mujoco_model_has_its_segment_table(ch):
    sk = ch.skeleton
    model = mjcf.mujoco_model(ch, G)
    assert model.body_mass.sum() == pytest.approx(ch.mass, rel=1e-12)
    segs = {s.name: s for s in ch.segments}
    # the thigh is rigid with the hip's body: de Leva's mass, CoM along it, inertia
    thigh, hip = segs["thigh_l"], model.body("hip_l")
    assert hip.mass[0] == pytest.approx(thigh.mass, rel=1e-12)
    knee = sk.offsets[sk.index["knee_l"]]
    np.testing.assert_allclose(hip.ipos, thigh.com_fraction * knee, atol=1e-12)
    np.testing.assert_allclose(np.sort(hip.inertia), np.sort(thigh.inertia), rtol=1e-9)
    # the foot runs along z: its longitudinal moment is about z, the sagittal about x
    foot = model.body("ankle_l")
    assert foot.mass[0] == pytest.approx(segs["foot_l"].mass, rel=1e-12)
    assert sorted(foot.inertia) == pytest.approx(sorted(segs["foot_l"].inertia), rel=1e-9)
    assert model.nv == 6 + len(mjcf.hinge_axes(ch))  # free root, arms, spine, legs


def test_mujocos_com_is_the_point_masses_com_in_every_pose(ch):
    # the point masses split each segment at its ends so that their CoM is the segment's
    # (jumplab.adult): MuJoCo's rigid segments must put the whole body's CoM there too
    sk = ch.skeleton
    root, euler = _random_poses(sk, np.random.default_rng(3), 32)
    ours, _ = sk.forward_kinematics(root, euler)
    com = np.einsum("nja,j->na", ours, sk.masses) / sk.total_mass
    model = mjcf.mujoco_model(ch, G)
    data = mujoco.MjData(model)
    qpos = mjcf._qpos(model, sk, root, euler)
    theirs = np.empty_like(com)
    for i, q in enumerate(qpos):
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        theirs[i] = data.subtree_com[1]
    assert np.abs(theirs - com).max() < 1e-12
    fk = mjcf.mujoco_forward_kinematics(ch, root, euler)
    assert np.abs(fk - ours).max() < 1e-9


def test_bad_inertia_choices_are_refused(ch):
    with pytest.raises(jl.JumpError, match="inertia"):
        mjcf.character_to_mjcf(ch, inertia="rods")
    with pytest.raises(jl.JumpError, match="segments"):
        mjcf.character_to_mjcf(jl.thesis_character(), inertia="segments")
    points = mjcf.mujoco_model(ch, G, inertia="points")
    masses = [points.body(name).mass[0] for name in ch.skeleton.names]
    np.testing.assert_allclose(masses, ch.skeleton.masses, rtol=0, atol=1e-15)


# ---------------------------------------------------------------- stencils that stop


def test_breaks_keep_a_velocity_jump_out_of_the_stencils():
    t = np.arange(12) * 0.01
    x = np.where(t < 0.055, 2.0 * t - 3.0 * t**2, 1.0 - 1.0 * t + 4.0 * t**2)
    v, a = finite_differences(t, x, breaks=[6])
    np.testing.assert_allclose(a, np.where(t < 0.055, -6.0, 8.0), atol=1e-8)
    np.testing.assert_allclose(v, np.where(t < 0.055, 2 - 6 * t, -1 + 8 * t), atol=1e-10)
    _, smeared = finite_differences(t, x)
    assert np.abs(smeared - a).max() > 100  # without the break the jump is a huge force
    with pytest.raises(jl.JumpError, match="breaks"):
        finite_differences(t, x, breaks=[12])
    with pytest.raises(jl.JumpError, match=">= 4 frames"):
        finite_differences(t, x, breaks=[2])


def test_jump_breaks_are_the_first_landing_frames():
    # the take-off is no break: its force reaches zero in both components (the toes slide
    # on the friction cone's edge), so the motion goes on smoothly into the flight
    stage = np.array(["windup"] * 4 + ["thrust"] * 4 + ["air"] * 5 + ["landing"] * 4)
    assert mjcf_adult.jump_breaks(stage) == [13]
    assert mjcf_adult.jump_breaks(stage[:8]) == []
    assert mjcf_adult.jump_breaks(np.concatenate([stage, stage[4:]])) == [13, 26]


# ------------------------------------------------------ the jump through MuJoCo


@pytest.mark.slow
def test_in_flight_the_adult_needs_no_root_force(dense, checked):
    air = dense.animation.stage == "air"
    assert air.sum() > 300
    flight = np.linalg.norm(checked["root_force"][air], axis=1) / checked["body_weight"]
    assert flight.max() < 0.002  # measured 0.02 % of body weight


@pytest.mark.slow
def test_the_push_needs_the_models_own_ground_force_in_every_frame(dense, checked):
    an = dense.animation
    push = np.flatnonzero(an.stage != "air")[: np.argmax(an.stage == "air")]
    err = checked["error"][push]
    assert err.max() < 0.012  # measured 0.95 % of body weight
    assert np.median(err) < 0.005
    # the take-off instant: the toes slid on the friction cone's edge as the push
    # unloaded, so both components of the recorded force reach zero together
    grf = an.grf[push[-1]] / checked["body_weight"]
    assert np.abs(grf).max() < 1e-3
    assert err[-1] < 0.01  # measured 0.57 %: a centred stencil spans the take-off


@pytest.mark.slow
def test_the_push_never_asks_the_ground_for_more_than_its_friction(dense, checked):
    # at any force level, not only above CONTACT_FLOOR: |F_z| <= mu F_y in every frame
    an = dense.animation
    stance = an.stage != "air"
    fy, fz = an.grf[stance, 1], an.grf[stance, 2]
    bw = checked["body_weight"]
    assert fy.min() > -2e-4 * bw  # the ground pushes (the take-off instant's secant: -0.07 N)
    assert np.all(np.abs(fz) <= 0.8 * np.abs(fy) * (1 + 1e-9))
    # the last frames before take-off are on the cone's edge: the toes slid there
    last = np.flatnonzero(an.stage == "thrust")[-2:]
    edge = np.abs(np.abs(an.grf[last, 2]) - 0.8 * np.abs(an.grf[last, 1]))
    assert edge.max() < 1e-6 * bw


@pytest.mark.slow
def test_the_landing_needs_the_models_own_ground_force_in_every_frame(dense, checked):
    an = dense.animation
    land = np.flatnonzero(an.stage == "landing")
    assert (
        checked["error"][land].max() < 0.02
    )  # measured 1.29 % (1.09 % before the landing had flexors), before 4.5 %


@pytest.mark.slow
def test_the_landings_frames_record_the_mean_of_the_held_steps_ends(ch, dense, checked):
    # the landing holds each step's torques from its start to its end; a frame's grf is
    # the mean of the force at the end of the step before and at the start of its own
    chain = adult_sim.chain_of(ch)
    effort = dense.diagnostics["plan"]["effort"]
    _, flight = adult_sim.takeoff_and_flight(chain, adult_sim.STORED["arms"], effort)
    td = flight.info["touchdown"]
    frames = adult_landing.land(chain, td["g"], td["gd"], td["offset_rate"], adult_sim.STEP)
    frames = frames["frames"]
    start = np.array([f["force"] for f in frames[1:]])
    end = np.array([f["force_end"] for f in frames[:-1]])  # each step's end, held torques
    land = np.flatnonzero(dense.animation.stage == "landing")
    assert len(land) == len(start)
    np.testing.assert_allclose(dense.animation.grf[land, 1:], 0.5 * (start + end), atol=1e-9)
    bw = checked["body_weight"]
    jump = np.linalg.norm(start - end, axis=1) / bw
    assert jump.max() > 0.05  # the held torques' force jumps (0.09 body weights)
    # MuJoCo against the step's start alone: what the record was before (4.5 %)
    start_only = np.linalg.norm(checked["root_force"][land, 1:] - start, axis=1) / bw
    assert start_only.max() > 2 * checked["error"][land].max()
    # both ends of every held step push up inside the friction cone
    both = np.vstack([start, end])
    assert both[:, 0].min() > 0 and np.all(np.abs(both[:, 1]) <= 0.8 * both[:, 0])


@pytest.mark.slow
def test_mujocos_ground_pushes_inside_the_friction_cone(dense, checked):
    stance = checked["stance"]
    # measured -0.57 % of body weight at the take-off instant, where the force bends to
    # zero inside the centred stencil (its error, 0.57 %, is in the check)
    assert checked["vertical"][stance].min() > -0.01
    friction = checked["friction"][stance]
    judged = np.isfinite(friction)
    assert judged.sum() > 0.9 * stance.sum()
    assert friction[judged].max() < 0.8  # the model's mu; measured 0.48
    assert np.all(checked["vertical"][stance & ~np.isfinite(checked["friction"])] < CONTACT_FLOOR)


@pytest.mark.slow
def test_the_touch_down_impulse_and_the_spin_are_mujocos_too(ch, dense, checked):
    an = dense.animation
    impact = dense.diagnostics["landing"]["impact_impulse"]  # (y, z) N s
    (mj,) = checked["impulse"]
    np.testing.assert_allclose(mj[1:], impact, rtol=0, atol=0.005 * np.linalg.norm(impact))
    # the angular momentum about the CoM: MuJoCo's rigid segments carry de Leva's inertia
    peak = np.abs(an.angular_momentum[:, 0]).max()
    assert peak > 10
    assert checked["spin_error"].max() < 0.005 * peak  # measured 0.28 %
    points = mjcf.inverse_dynamics(ch, an, G, checked["breaks"], inertia="points")
    miss = np.abs(points["angular_momentum"][:, 0] - an.angular_momentum[:, 0]).max()
    assert miss > 0.1 * peak  # point masses alone miss the segments' own spin (17 %)


# ------------------------------------------------------------- ranges of motion


def _closest_approach(sk, euler):
    """Smallest distance (rad) of any moving joint axis (not the root) from its limit."""
    lim, e = sk.limits[1:], euler[:, 1:]
    margin = np.minimum(e - lim[..., 0], lim[..., 1] - e)
    moving = np.ptp(e, axis=0) > 1e-9
    return margin[:, moving].min()


@pytest.mark.slow
def test_every_frame_keeps_every_joint_in_its_human_range(ch, dense):
    sk, an = ch.skeleton, dense.animation
    lim = sk.limits[1:]  # the root's "range" is the pelvis's world orientation, not a joint
    inside = (an.euler[:, 1:] >= lim[..., 0]) & (an.euler[:, 1:] <= lim[..., 1])
    assert inside.all()
    assert sk.within_limits(an.euler[an.stage != "air"], atol=0.0).all()
    # the closest: the hips' extension, 3.1 deg short of AAOS's 30 deg early in the flight
    close = _closest_approach(sk, an.euler)
    assert 0 < close < np.radians(5)
    hip = an.euler[:, sk.index["hip_l"], 0]
    assert np.isclose(lim[sk.index["hip_l"] - 1, 0, 1] - hip.max(), close)


@pytest.mark.slow
def test_the_held_arms_push_keeps_its_joints_in_range_and_its_flight_says_why_not(ch):
    chain = adult_sim.chain_of(ch)
    out = adult_sim.attempt(chain, adult_sim.STORED["held"], 1.0)
    euler, _ = chain.euler(out["push"].g)
    assert ch.skeleton.within_limits(euler, atol=0.0).all()
    assert _closest_approach(ch.skeleton, euler) >= 0
    # its flight is stopped where the hip would pass its extension range
    assert out["status"] == "failed" and "hip flexion -30.0 deg leaves its range" in out["reason"]
