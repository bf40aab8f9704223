# %% [markdown]
# # 05 · Inverse kinematics: bending the legs with the feet planted
#
# *Thesis section 3.4, Algorithm 3.1.*
#
# **Learning goals.** After this notebook you can
#
# 1. explain cyclic coordinate descent (CCD) and run it step by step;
# 2. measure how fast it converges, and where it is slow;
# 3. check it against the closed-form two-bone solution;
# 4. see why joint limits are clamped after every rotation, and what a hinge ankle forbids.

# %%
from jumplab.lessons import setup

setup()

# %%
import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import jumplab as jl
from jumplab import ik
from jumplab.lessons.inverse_kinematics import PosesPicture, leg_targets
from jumplab.viz import diagrams

ch = jl.thesis_character()
sk = ch.skeleton
CHAIN = [sk.index[n] for n in ("hip_l", "knee_l", "ankle_l")]
HIP = sk.offsets[0] + sk.offsets[CHAIN[0]]
START = np.array([[-0.2, 0, 0], [0.4, 0, 0], [0, 0, 0]])  # a slightly bent leg


def solve(target, sweeps, start=START):
    return ik.ccd(
        HIP, np.eye(3), sk.offsets[CHAIN], sk.limits[CHAIN], target, start, max_iter=sweeps
    )


# %% [markdown]
# ## 1. The algorithm
#
# "Given the desired position for the hip, and the desired position of the root,
# the joint angles and positions of the knee and ankle are solved for" (3.4). With
# the pelvis placed where the controller wants it, each leg is a chain
# hip → knee → ankle whose end, the ankle, must reach the spot where the planted
# foot holds it. Algorithm 3.1:
#
# > repeat: for every joint $R$ from the end towards the root, rotate $R$ by the
# > rotation that turns $\vec{RE}$ (joint to end effector) onto $\vec{RD}$ (joint
# > to destination); until enough iterations or $E$ is close enough to $D$.
#
# After each rotation the joint's Euler angles are clamped to its limits. jumplab
# takes the step one Euler axis at a time (the exact best turn about that axis, then
# the clamp), which for the hinge knee is the classic CCD step. Below: the leg after
# 0, 1, 2, 3 and 10 sweeps, for an ankle target 0.3 m below the standing position.

# %%
target = HIP + np.array([0.0, -0.55, 0.05])
fig, axes = plt.subplots(1, 5, figsize=(12, 3.2), sharey=True)
for ax, sweeps in zip(axes, (0, 1, 2, 3, 10)):
    if sweeps == 0:
        e = START[None]
        pos = ik._chain_fk(HIP[None], np.eye(3)[None], sk.offsets[CHAIN], e)[0][0]
        err = np.linalg.norm(pos[-1] - target)
    else:
        r = solve(target, sweeps)
        pos, err = r.positions[0], r.error[0]
    diagrams.ccd_steps([pos[:, [2, 1]]], target[[2, 1]], ax=ax)
    ax.set_title(f"{sweeps} sweeps: {err * 1000:.1f} mm", fontsize=9)
    ax.set_xlim(-0.5, 0.5)
plt.show()

# %% [markdown]
# ## 2. How fast does it converge?
#
# The thesis: "100 iterations is enough to converge, with as few as 30 working well".
# We measure it on random reachable targets (made by forward kinematics of random
# legs inside the limits), to a tolerance of 0.1 mm, grouped by how bent the knee of
# the answer is.

# %%
chain_ix, hip, eye, targets, poses = leg_targets(sk, 2000, 5, knee_deg=(0, 140))
knee = np.degrees(poses[:, 1, 0])
rows = {}
for sweeps in (5, 10, 30, 100):
    r = ik.ccd(hip, eye, sk.offsets[chain_ix], sk.limits[chain_ix], targets, START, max_iter=sweeps)
    rows[f"{sweeps} sweeps"] = {
        f"knee {lo}-{hi} deg": r.converged[(knee >= lo) & (knee < hi)].mean()
        for lo, hi in ((0, 20), (20, 40), (40, 90), (90, 140))
    }
(pd.DataFrame(rows).T * 100).round(1)

# %% [markdown]
# Percent of targets within 0.1 mm. CCD is fast for a bent knee and slow for a
# nearly straight one: near full extension a turn of the knee barely changes the
# reach, so every sweep fixes only a little. That is exactly where the legs are at
# the end of the **thrust**, and the thesis reports that there "the movement can
# sometimes proceed faster than the IK solver can converge, so we pause the
# simulation briefly and only iterate the solver until it converges" (3.6.3).
# jumplab's `JumpSpec(ik="ccd")` does the same and counts the held frames.
#
# A straight knee is also CCD's *dead point*: there $\vec{RE}$ and $\vec{RD}$ line up
# and no turn helps. jumplab keeps a 0.06° bend while iterating and never lets the
# knee straighten more than half-way in one sweep.
#
# ## 3. The closed-form check
#
# For this leg (hip yaw locked) the answer is unique and has a closed form: the law
# of cosines gives the knee, $|d|^2 = L_1^2 + L_2^2 + 2L_1L_2\cos q$, the sideways
# component the hip roll, the rest the hip pitch (`ik.two_bone_leg`).

# %%
r = ik.ccd(hip, eye, sk.offsets[chain_ix], sk.limits[chain_ix], targets, START, max_iter=100)
hip_e, knee_e, ok = ik.two_bone_leg(hip, targets, 0.42, 0.43)
both = r.converged & ok
knee_diff = np.degrees(np.abs(r.euler[both, 1, 0] - knee_e[both, 0]))
print(f"{both.sum()} converged targets: knee angles agree to {knee_diff.max():.3f} deg")
lim = sk.limits[chain_ix]
inside = np.all((r.euler >= lim[..., 0] - 1e-12) & (r.euler <= lim[..., 1] + 1e-12), axis=(1, 2))
print(f"CCD poses inside every joint limit: {inside.mean():.0%}")

# %% [markdown]
# ## 4. Play with it
#
# Move the pelvis and choose the most sweeps CCD may take (it stops sooner once it
# converges). Blue: CCD's answer; grey: the exact answer. The message gives CCD's
# remaining error, or says why the target is out of reach (too far, or past a joint
# limit).

# %%
stance = ik.LegStance.from_pose(ch, sk.offsets[0], sk.rest_pose())


def overreach(pelvis):
    """How far (m) the farther hip is beyond its straight leg's reach of the planted ankle."""
    ix = sk.index
    leg = np.linalg.norm(sk.offsets[ix["knee_l"]]) + np.linalg.norm(sk.offsets[ix["ankle_l"]])
    hips = [pelvis + sk.offsets[ix[f"hip_{s}"]] for s in "lr"]
    return max(np.linalg.norm(h - stance.ankle[s]) for h, s in zip(hips, "lr")) - leg


# the widget's figure, drawn once and then moved in place (a redraw is faster)
picture = PosesPicture()


def ik_view(x, depth, z, sweeps):
    pelvis = sk.offsets[0] + np.array([x, -depth, z])
    e, pos, err, foot_err, its = ik.solve_legs(ch, pelvis, stance, max_iter=int(sweeps))
    exact = jl.sampling.solve_legs_analytic(ch, pelvis, stance)
    # side and front views: diagrams.skeleton_2d of the exact pose (grey) and CCD's (blue)
    fig = picture(ch, exact[1][0], pos[0])
    if not exact[4][0]:
        gap = overreach(pelvis)
        why = (
            f"a hip is {gap * 100:.1f} cm beyond its straight leg: crouch deeper or bring "
            "the pelvis back over the feet"
            if gap > 0
            else "the legs reach, but only past a joint limit or with a foot tilted"
        )
        return fig, f"out of reach: {why}"
    return fig, (
        f"CCD stopped after {its[0]} of at most {int(sweeps)} sweeps: ankle "
        f"{err[0] * 1000:.2f} mm from its planted spot"
    )


jl.widgets.live(
    ik_view,
    x=w.FloatSlider(value=0.0, min=-0.2, max=0.2, step=0.01, description="pelvis x (m)"),
    depth=w.FloatSlider(value=0.25, min=0.0, max=0.7, step=0.01, description="crouch (m)"),
    z=w.FloatSlider(value=-0.05, min=-0.3, max=0.3, step=0.01, description="pelvis z (m)"),
    sweeps=w.IntSlider(value=30, min=1, max=100, description="max sweeps"),
)

# %% [markdown]
# ## 5. What a hinge ankle forbids
#
# The thesis's ankle pitches only. With the foot planted flat, the shank then stays in
# the foot's side plane, and so do the knee and the hip: the pelvis cannot move
# sideways at all. jumplab's default ankle adds the subtalar joint's roll.

# %%
hinge = jl.thesis_character(ankle="hinge")
pelvis = sk.offsets[0] + np.array([0.05, -0.1, 0.0])
for name, c in (("thesis hinge ankle", hinge), ("jumplab ankle", ch)):
    s = ik.LegStance.from_pose(c, sk.offsets[0], sk.rest_pose())
    _, _, err, foot_err, _ = ik.solve_legs(c, pelvis, s, max_iter=100)
    print(
        f"{name:18s}: ankle error {err[0] * 1000:6.2f} mm, foot tilted {np.degrees(foot_err[0]):5.2f} deg"
    )


# %% [markdown]
# ## 6. Exercise: the CCD step in the plane
#
# Write `my_ccd_turn(joint, end, target)` for 2-D points: the signed angle (rad,
# counter-clockwise positive) that turns the direction joint→end onto joint→target.
# Use `atan2(cross, dot)`.


# %%
def my_ccd_turn(joint, end, target):
    u = np.asarray(end) - np.asarray(joint)
    v = np.asarray(target) - np.asarray(joint)
    ### BEGIN SOLUTION
    return np.arctan2(u[0] * v[1] - u[1] * v[0], u @ v)
    ### END SOLUTION


# %%
jl.checks.check_ccd_turn(my_ccd_turn)
### BEGIN HIDDEN TESTS
jl.checks.check_ccd_turn(my_ccd_turn, hidden=True)
### END HIDDEN TESTS

# %% [markdown]
# ## 7. Exercise: predict, then measure convergence
#
# In the widget of section 4 (pelvis x 0, crouch 0.25 m, z −0.05 m), **before you move it**,
# predict the ankle's error (mm) after only **3** sweeps of CCD. Then set `sweeps` to 3 and put
# the error the widget prints into `my_measurement` (in mm).


# %%
def my_prediction():
    ### BEGIN SOLUTION
    return 1.0
    ### END SOLUTION


def my_measurement():
    ### BEGIN SOLUTION
    return 172.93
    ### END SOLUTION


# %%
jl.checks.check_sweeps_reading(my_prediction, my_measurement)

# %% [markdown]
# ## 8. Exercise: explain, with a number
#
# Section 3's closed form finds the knee from the hip–ankle distance $|d|$ alone. Explain in a
# comment why one distance fixes the knee, then return the knee angle $q$ (degrees) for
# $|d|$ = 0.7 m (thigh 0.42 m, shank 0.43 m).


# %%
def knee_for_reach_deg():
    ### BEGIN SOLUTION
    # Thigh, shank and d form a triangle with known sides: the law of cosines gives its
    # angle at the knee, whatever the hip does.
    return float(np.degrees(np.arccos((0.7**2 - 0.42**2 - 0.43**2) / (2 * 0.42 * 0.43))))
    ### END SOLUTION


# %%
jl.checks.check_knee_from_reach(knee_for_reach_deg)

# %% [markdown]
# ## Summary
#
# * CCD turns one joint at a time, end to root, and clamps to the limits after every
#   turn: poses never break a limit; unreachable targets leave a residual instead.
# * It converges in a few sweeps for a bent knee and slowly for a nearly straight one,
#   the thesis's "IK cannot keep up" during the thrust.
# * The closed-form two-bone solution agrees with it and is what jumplab's sample field
#   uses (thousands of samples at once, exactly).
# * A pure hinge ankle pins the hips to the feet's plane; jumplab's ankle can roll.
