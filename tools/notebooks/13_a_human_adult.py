# %% [markdown]
# # 13 · A human adult: does it jump like people do?
#
# *Thesis sections 3.2 and 3.3 (the character and its muscles) and 5.2 (future work),
# rebuilt for a real body with the honest dynamics of notebooks 11 and 12.*
#
# **Learning goals.** After this notebook you can
#
# 1. describe the adult model: de Leva's (1996) segments scaled by height and mass,
#    Hill-type extensors with Anderson et al.'s (2007) torques, tendons in series, arms;
# 2. write the equations of one muscle-tendon unit and of the planted chain;
# 3. read the adult's own push (a countermovement, not a pause) and its flight, each
#    from the state the model reached;
# 4. put the adult's numbers beside published human measurements, with their sources,
#    and say which agree and which do not;
# 5. measure what the arm swing adds.

# %%
from jumplab.lessons import setup

setup()

# %%
import numpy as np

import jumplab as jl
from jumplab.lessons import human_adult as ha
from jumplab.lessons.display import fields, prose, table

ch = ha.character()
weight = ch.mass * 10.0

# %% [markdown]
# ## 1. The adult model
#
# `jl.adult_character(mass=73, height=1.75, sex="male")` builds a body from published
# tables, not from a guess:
#
# * **segments** (feet, shanks, thighs, pelvis, trunk, head, upper arms, forearms, hands):
#   lengths, masses, centre-of-mass positions and radii of gyration from de Leva (1996),
#   *J. Biomech.* 29:1223-1230, scaled by stature and body mass; every joint carries the
#   mass the segments put at it (thesis 3.3), and the chain adds each segment's own
#   moment of inertia, $I = m (r L)^2$;
# * **ranges of motion** from the AAOS tables (ankle dorsiflexion loaded: 40°, Rabin and
#   Kozol 2012);
# * **muscles that act**: per leg joint (hip, knee, ankle) one extensor with a Hill-type
#   contractile element (CE) and a tendon in series (SE). With activation $a$ rising in
#   15 ms, the CE torque is
#
# $$\tau_{CE} = a\,T_0\, f_a(\varphi)\, f_v(\omega), \qquad
# f_a(\varphi) = \cos\!\big(\tfrac{\varphi - \varphi_0}{w}\big)\ \text{(Anderson et al. 2007)},$$
#
# with the peak isometric torque $T_0 = C_1\, m g h$ from Anderson, Madigan and
# Nussbaum (2007, Table 3) and Hill's torque-velocity curve $f_v$; the tendon is a
# spring $\tau_{SE} = k_t \max(\varphi - \varphi_{CE}, 0)$ that stores energy in the
# countermovement and returns it in the push. The thesis's springs stay, as passive
# tissue ($k$ = 2000 N/m here).
#
# The jump is planar (both legs together) and its coordinates are the feet's heel rise
# $\phi$, the shank's, thigh's and pelvis's pitch and the shoulders' flexion. Lagrange's
# equations with the tendon torques $Q$ and the ground's limits,
#
# $$M(g)\,\ddot g = f(g, \dot g) + Q, \qquad F_y \ge 0,\ |F_z| \le \mu F_y,\
# \text{CoP between heels and toes},$$
#
# and a ledger that must stay constant:
# $E_{kin} + E_{pot} + E_{el} - W_{muscle} + E_{dissipated}$.

# %%
fields(
    {
        "mass (kg)": ch.mass,
        "segments (de Leva 1996)": len(ch.segments),
        "joints": len(ch.skeleton),
        "peak isometric torque, one leg (N m)": dict(
            zip(ch.hill.names[:3], np.round(ch.hill.t0[:3], 0).tolist())
        ),
    }
)

# %% [markdown]
# ## 2. The adult's own jump
#
# `jl.simulate(adult, JumpSpec(target=..., physics="dynamic"))` runs the adult's
# pipeline (`jl.stages.ADULT_PIPELINES`): a stored push (searched once by
# `jumplab.dynamics.adult_onsets.search_onsets`: start pose, the stimulation onset of each
# extensor, the hip's offset, arm swing) whose full stimulation is scaled by one effort,
# found by secant steps so that the feet land on the target; its flight from the state
# the push reached (the CoM's parabola, the angular momentum about the CoM kept); and a
# landing (flat feet, the extensors braking the crouch and the flexors steadying it, the
# trunk held at the pitch it arrives with). The status and reason are what the model produced:

# %%
res = ha.jump()
an = res.animation
took = {s: np.ptp(an.times[an.stage == s]) for s in dict.fromkeys(an.stage)}
prose(
    f"status: {res.status}. {res.reason} Stages (s): "
    + ", ".join(f"{s} {t:.2f}" for s, t in took.items())
)

# %% [markdown]
# The energy ledger of the whole jump, and its largest residual against the peak kinetic
# energy:

# %%
e = res.energy
table(
    e.iloc[:: max(1, len(e) // 8)].round(1),
    summary=f"largest residual {e['unaccounted'].abs().max():.3f} J of a "
    f"{e['kinetic'].max():.0f} J peak kinetic energy",
)

# %% [markdown]
# ## 3. Ours vs published
#
# The two stored pushes, with the arm swing and with the arms held, measured by
# `jumplab.dynamics.adult_jump.metrics`; every "ours" number below is computed here from
# the simulation, each published value comes with its source (`jumplab.human_data`).
# "distance ... (ours: CoM)" is the CoM's flight (from the toes to where the CoM comes
# back to its take-off height); a measured jump is toes to heels, so the rows "(ours:
# estimate)" add the CoM's lead over the toes at take-off, its fall to a landing crouch and
# the heels' reach ahead of the CoM in that crouch (`adult_jump.jump_distance`; the
# landing crouch is ours, not cited).

# %%
cmp = ha.comparison()
table(cmp, summary="ours vs published (NaN: no published value we could read)")

# %% [markdown]
# Joint angles at the deepest crouch, and the order in which the joints start to extend:

# %%
m = ha.measured()["arms"]
fields(
    {
        "deepest crouch (deg)": {k: round(v, 1) for k, v in ha.deepest_angles().items()},
        "extension starts at (s)": {
            j: round(float(m[f"extension_{j}"]), 3) for j in ("hip", "knee", "ankle")
        },
        "countermovement depth (m)": round(float(m["dip"]), 3),
    }
)

# %% [markdown]
# ### Farther: a longer push, the legs forward in the air, and which distances land
#
# **The longest push.** The same search (`search_onsets`, cross-entropy, 128 pushes x 14
# generations started from the stored pushes, the same muscles) finds longer pushes by the
# toes-to-heels estimate (`adult_sim.STORED_ESTIMATE`): faster, the knee straighter at
# take-off, the hip extensors switched off later. This is the adult's longest standing
# jump, with the arms and held, beside people's:

# %%
far = ha.longest()
table(
    ha.longest_table().round(2),
    summary=", ".join(
        f"{k}: {v['takeoff_speed']:.2f} m/s at {v['takeoff_angle']:.0f} deg, knee "
        f"{v['knee_at_takeoff']:.0f} deg at take-off, L {v['L']:+.1f} kg m²/s"
        for k, v in far.items()
    ),
)

# %% [markdown]
# The estimate assumes a landing posture. The longest push with the arms leaves turning
# *forward* ($L > 0$), and in the air the body keeps that turn: its legs trail and the feet come
# down short of the estimate, so the whole jump (section 2) keeps the stored push, which
# leaves turning backward and brings its feet forward.
#
# **The legs forward in the air.** The in-air stage brings the legs forward for the
# landing (thesis 3.6.3); the further the hips flex, the further ahead the feet touch
# down. The planner tries the in-air hip flexions `adult_sim.LANDING_HIPS` in turn, each
# with its effort secant. The landing is harder the further ahead the feet land: the
# landing's torques (extensors, and the flexors of Anderson et al. 2007: hip flexors,
# hamstrings, dorsiflexors) are chosen inside the friction cone and with the centre of
# pressure inside the feet (`adult_landing.allocate`), and it ends `"landed"` only when
# the body stands still with its weight over the feet. The arm-swing push leaves turning
# backward, so when its feet land far ahead the CoM cannot get over them: the feet slip or
# the body falls back. The planner then tries a second stored push, `"far"` (its onsets
# two thirds of the way to the longest push's: faster, and turning back less), with the
# hips flexed further in the air (`adult_sim.FAR_HIPS`). One whole jump per cell of a
# fixed grid (push x effort x in-air hip flexion):

# %%
rmap = ha.reach_map()
ok = rmap[rmap["landing"] == "landed"]
table(
    rmap.round(3),
    summary=(
        f"feet touch down {rmap['touch-down (m)'].min():.2f}-{rmap['touch-down (m)'].max():.2f} m; "
        f"{len(ok)} of {len(rmap)} land"
        + (f", the farthest at {ok['touch-down (m)'].max():.3f} m" if len(ok) else "")
    ),
)

# %% [markdown]
# ## 4. The adult beside the thesis character, in 3-D
#
# Orbit with the mouse. The adult's arms swing back in the countermovement and forward
# and up in the push; the thesis's blocky, armless 30 kg body jumps its kinematic jump.

# %%
jl.viz.compare([res, ha.thesis_jump()], names=["adult (dynamic)", "thesis character"])

# %% [markdown]
# The adult alone: switch on the ground force (`forces`) and the CoM's path (`com`) with
# the buttons, and watch the force vanish at take-off and the CoM fly its parabola.

# %%
jl.viz.show(res)

# %% [markdown]
# ## 5. In the air
#
# The take-off fixes the flight: the CoM's parabola and the angular momentum about the
# CoM, $L_x$ (positive turns the head forward, towards +z). The legs come forward for the
# landing; the body turns as $L$ allows.

# %%
take = res.diagnostics["takeoff"]
fields(
    {
        "take-off speed (m/s)": round(take["speed"], 2),
        "take-off angle (deg)": round(take["angle"], 1),
        "angular momentum at take-off (kg m²/s)": round(take["angular_momentum"], 2),
        "pelvis pitch at touch-down (deg)": (
            round(float(np.degrees(an.euler[an.stage == "air"][-1, 0, 0])), 1)
            if (an.stage == "air").any()
            else "no flight"
        ),
    }
)

# %% [markdown]
# ## 6. Exercise: how much farther with the arm swing?
#
# From the table of section 3, compute how much farther (in %) the CoM flies with the
# arm swing than with the arms held (Ashby and Heegaard, 2002, measured the gain of
# people's jumps: the table's row "distance gained by the arms").


# %%
def arm_gain_percent():
    ### BEGIN SOLUTION
    held = cmp.loc["distance, arms held (ours: CoM)", "ours"]
    arms = cmp.loc["distance, arms (ours: CoM)", "ours"]
    return 100 * (arms / held - 1)
    ### END SOLUTION


# %%
jl.checks.check_arm_gain(arm_gain_percent)

# %% [markdown]
# ## 7. Exercise: predict, then measure the push's peak force
#
# **Before you look at the table again**, predict the peak vertical ground force of the
# push with the arm swing, in body weights (we found no published standing long jump
# value to compare with). Then read it from section 3's table.


# %%
def my_prediction():
    ### BEGIN SOLUTION
    return 2.2
    ### END SOLUTION


def my_measurement():
    ### BEGIN SOLUTION
    return round(float(cmp.loc["peak vertical ground force, arms", "ours"]), 2)
    ### END SOLUTION


# %%
jl.checks.check_peak_force(my_prediction, my_measurement)

# %% [markdown]
# ## 8. Exercise: explain, with a number
#
# Explain in a comment where the adult's jump falls short of a person's, then return the
# take-off angular momentum about the CoM (kg m²/s, section 5) that decides how its
# flight ends.


# %%
def takeoff_spin():
    ### BEGIN SOLUTION
    # The push ends with the hip hyperextended and the trunk leaning back (no hip flexor
    # brakes it), so the body leaves the ground turning backward (L < 0). In the air the
    # legs can only move the body about its CoM: it keeps turning back and touches down
    # with the trunk behind vertical. The landing holds that pitch; turning the trunk
    # forward on the ground takes the hip flexors (extensors alone would need more
    # friction than there is). People take off turning forward and land leaning forward.
    return round(float(res.diagnostics["takeoff"]["angular_momentum"]), 2)
    ### END SOLUTION


# %%
jl.checks.check_takeoff_spin(takeoff_spin)

# %% [markdown]
# Where the adult stands against people, from the table (every number computed above):

# %%
row = cmp["ours"]
pub = cmp["published"]
est = "distance toes to heels, arms (ours: estimate)"
est_held = "distance toes to heels, arms held (ours: estimate)"
plan = res.diagnostics.get("plan", {})
prose(
    f"CoM flight with the arms {row['distance, arms (ours: CoM)']:.2f} m; toes to heels "
    f"(estimate) {row[est]:.2f} m with the arms and {row[est_held]:.2f} m held, against "
    f"measured jumps of {pub[est]:.2f} and {pub[est_held]:.2f} m; the whole dynamic jump's "
    f"feet reach at most {plan.get('reach', np.nan):.2f} m (full effort); arm gain "
    f"{row['distance gained by the arms']:.1f} % against {pub['distance gained by the arms']:.1f} %; "
    f"take-off angle {row['take-off angle, arms']:.0f} deg against "
    f"{cmp.loc['take-off angle, arms', 'low']:.0f}-{cmp.loc['take-off angle, arms', 'high']:.0f} deg; "
    f"push {row['push duration, arms']:.2f} s against about {pub['push duration, arms']:.1f} s "
    f"(a squat jump); extension order {cmp.loc['proximal-to-distal extension', 'unit'][3:-1]}; "
    f"knee still bent {row['knee flexion at take-off, arms']:.0f} deg at take-off; "
    f"take-off angular momentum {take['angular_momentum']:.1f} kg m²/s (backward), so "
    f"the trunk arrives pitched "
    f"{np.degrees(an.euler[an.stage == 'air'][-1, 0, 0]):.0f} deg; "
    f"the jump's status: {res.status}."
)

# %% [markdown]
# ## An outside check: MuJoCo
#
# Everything above is our model judging itself. MuJoCo, an independent physics engine
# (`pip install mujoco`, in jumplab's `test` extra), judges it from outside:
# `jumplab.mjcf.character_to_mjcf` writes the adult as an MJCF model (a free joint at the
# pelvis, one hinge per free joint axis, and every body carrying its rigid de Leva segment:
# mass, centre of mass, radii of gyration), and `jumplab.mjcf_adult.check_jump` replays the
# jump's frames through MuJoCo's inverse dynamics (`mj_inverse`; velocities and
# accelerations by finite differences, none reaching across the take-off or the
# touch-down's impact). The force MuJoCo needs at the free root is the external force
# beyond gravity: zero in flight, the ground's force in stance. At 60 frames per second
# the differences cannot follow a push whose force changes within a frame, so the same
# jump is also recorded at the model's own 1 ms step (`JumpSpec(dt=0.001)`: its frames
# include the 60 fps ones). In percent of body weight:

# %%
import pandas as pd

from jumplab import mjcf_adult

fine_res = jl.simulate(
    ch, jl.JumpSpec(target=(0, 0, ha.TARGET), physics="dynamic", dt=0.001, max_air_time=2.0)
)
checks = {
    "60 fps": mjcf_adult.check_jump(ch, an),
    "1 ms": mjcf_adult.check_jump(ch, fine_res.animation),
}
rows = {}
for name, c in checks.items():
    st = fine_res.animation.stage if name == "1 ms" else an.stage
    err, off = 100 * c["error"], np.argmax(st == "air") - 1  # the take-off instant
    before = np.arange(len(st)) < off
    worst = {
        "windup": err[st == "windup"].max(),
        "thrust, before the take-off instant": err[(st == "thrust") & before].max(),
        "the take-off instant": err[off],
        "flight: root force": 100
        * np.linalg.norm(c["root_force"][st == "air"], axis=1).max()
        / c["body_weight"],
        "landing": err[st == "landing"].max(),
    }
    rows[name] = worst
table(pd.DataFrame(rows).round(2), summary="worst frame, % of body weight")

# %% [markdown]
# At the model's own step MuJoCo agrees with the model's ground force within 2 % of body
# weight in every frame, compared frame by frame: within 0.5 % in the windup, 1 % in
# the thrust and at the take-off instant, no force in flight, 1.1 % in the landing. Two things in the model make that a straight
# comparison. As the push unloads, the toes would need more horizontal force than the
# friction cone gives (mu = 0.8) at a vertical force below 5 % of body weight: from
# there they slide, the ground's horizontal force on the cone's edge (0.05 mm in the last
# 2 ms), so at the take-off instant both components of the force reach zero together
# and the motion goes on smoothly into the flight (the stencils may span it).
# And where the model's force jumps at a frame (the landing holds its torques for each
# 1 ms step, so its force jumps by up to 0.09 body weights from the end of one step to
# the start of the next), `Animation.grf` records the mean of the force just before and
# just after the frame: the ground's impulse over the step centred on the frame, per
# second, which is what a centred difference sees. The angular momentum and the impact
# agree too:

# %%
fine = checks["1 ms"]
fa = fine_res.animation
peak_l = np.abs(fa.angular_momentum[:, 0]).max()
same = np.searchsorted(fa.times, an.times)
prose(
    f"The 60 fps frames are {len(an)} of the {len(fa)} frames at 1 ms (largest difference "
    f"of a joint's position {np.abs(fa.positions[same] - an.positions).max():.1e} m). "
    f"Angular momentum about the CoM: largest difference {fine['spin_error'].max():.3f} "
    f"of {peak_l:.1f} kg m²/s; touch-down impulse MuJoCo "
    f"{np.round(fine['impulse'][0][1:], 2).tolist()} N s, the model "
    f"{np.round(fine_res.diagnostics['landing']['impact_impulse'], 2).tolist()} N s; "
    f"MuJoCo's ground force: vertical at least {fine['vertical'][fine['stance']].min():.3f} "
    f"body weights, friction needed at most {np.nanmax(fine['friction']):.2f} (mu = 0.8)."
)

# %%
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(7.5, 3.0))
ax.plot(fa.times, fa.grf[:, 1] / weight, label="model: Animation.grf")
ax.plot(fa.times, fine["root_force"][:, 1] / weight, "--", label="MuJoCo, 1 ms frames")
ax.plot(an.times, checks["60 fps"]["root_force"][:, 1] / weight, ".", label="MuJoCo, 60 fps")
ax.set_xlabel("time (s)")
ax.set_ylabel("vertical force (body weights)")
ax.set_ylim(-0.5, 4)
ax.legend(fontsize=8)
ax.set_title("the ground force the adult's 1 m jump needs, ours and MuJoCo's")
fig.tight_layout()

# %% [markdown]
# ## Summary
#
# * The adult is built from published tables: de Leva's segments, Anderson et al.'s
#   extensor torques in Hill-type muscles with tendons in series, arms; its push is a
#   real countermovement, and its energy ledger closes.
# * The arm swing helps, as it does for people: more take-off speed and a longer CoM
#   flight (the table's rows beside Ashby and Heegaard's measurement).
# * The 1 m jump is the model's own from push to rest: the effort is aimed by secant
#   steps so that the feet land on the target, and the landing brakes the body to a
#   stand (section 2).
# * **Where the model falls short** (the numbers are in the cells above, computed from
#   the simulation): its longest push, toes to heels (estimate), is well short of a
#   measured standing long jump, though the arms add about as much as they add for
#   people; its take-off angle is steeper than people's and its push slower than a squat
#   jump's. The pushes that bring the feet forward leave turning backward (no hip flexor
#   brakes the trunk's back swing); the longest with the arms leaves turning forward and
#   its legs trail.
#   The legs brought further forward in the air reach beyond 1.3 m, but the farthest
#   landings that stand are the far push's, about 1.2 m (the reach map): beyond, the heels
#   touch down more than about 0.09 m ahead of the CoM, the CoM stops behind the heels at
#   the bottom of the squat and the adult falls back (the reason quotes its capture
#   point). The flexors, shortening while the joints flex, give too little to pull it over
#   its feet. A push that leaves faster and flatter, and a landing that steps, are the
#   next steps (issue 11).
