# %% [markdown]
# # 04 · Centre of mass and balance
#
# *Thesis section 3.3.*
#
# **Learning goals.** After this notebook you can
#
# 1. compute the centre of mass (CoM) of a pose from joint masses;
# 2. build the support polygon from the two feet and find its centre;
# 3. measure the 2-D balance error and decide whether a pose is balanced;
# 4. explain how the upper body rebalances with a PD controller while the legs bend.

# %%
from jumplab.lessons import setup

setup()

# %%
import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np

import jumplab as jl
from jumplab import balance, ik
from jumplab.lessons.balance import BalancePicture
from jumplab.viz import diagrams

ch = jl.thesis_character()
sk = ch.skeleton
rest_pos, _ = sk.forward_kinematics(sk.offsets[0], sk.rest_pose())
stance = ik.LegStance.from_pose(ch, sk.offsets[0], sk.rest_pose())

# %% [markdown]
# ## 1. Centre of mass
#
# "Joint positions are averaged, with a weight assigned to each joint based on the
# weight of the limb associated" (3.3):
#
# $$c = \frac{\sum_j m_j x_j}{\sum_j m_j}.$$
#
# Because jumplab puts half of each uniform block's mass at each end joint, this
# average is exactly the body's centre of mass for the blocky character.

# %%
com = balance.center_of_mass(rest_pos, sk.masses)
print(
    "CoM standing:",
    com.round(4),
    "m  (",
    (com[1] / 1.70 * 100).round(1),
    "% of the head's height )",
)

# %% [markdown]
# ## 2. The support polygon and the balance error
#
# "The outer edges of the feet forming two sides of a quad, a line between the two
# feet at the toes forming a third, and a line between the heels ... the fourth
# side", on the ground. The balance error is the vector from the polygon's centre
# to the CoM, projected onto the ground: a 2-D error (x, z). The character is
# balanced when the projected CoM lies inside the polygon.

# %%
b = balance.character_balance(ch, rest_pos)
print("corners (x, y, z):")
print(b["corners"].round(3))
print("balance error:", b["error"].round(6), " inside:", b["inside"])
diagrams.support_polygon(b["corners"], b["com"], balance.polygon_centre(b["corners"]))
plt.show()


# %% [markdown]
# Standing, the character is exactly balanced: its ankles sit above the middle of
# the blocky feet and the body is symmetric. Move the pelvis and the legs follow by
# inverse kinematics (notebook 05) with the feet planted: the CoM moves with it.
#
# ## 3. Play with it: move the pelvis, bend the upper body
#
# The sliders move the pelvis (the feet stay planted) and bend the spine. The top
# view shows the support polygon and the CoM; the side view the pose. Push the
# pelvis back and watch the CoM leave the polygon; then bend the upper body forward
# to bring it back.


# %%
# the widget's figure, drawn once and then moved in place (a redraw is faster)
picture = BalancePicture()


def balance_view(dx, dz, depth, spine_pitch, spine_roll):
    pelvis = sk.offsets[0] + np.array([dx, -depth, dz])
    upper = sk.rest_pose()
    upper[sk.index["spine"]] = np.radians([spine_pitch, 0.0, spine_roll])
    upper = sk.clamp(upper)
    euler, pos, err, foot_err, _ = ik.solve_legs(
        ch, pelvis, stance, upper_euler=upper, max_iter=100
    )
    if err[0] > 1e-3 or foot_err[0] > 1e-6:
        raise jl.JumpError(
            "the legs cannot reach the planted feet from there: "
            "move the pelvis back towards the feet"
        )
    b = balance.character_balance(ch, pos[0])
    # top view: diagrams.support_polygon; side view: diagrams.skeleton_2d and the CoM
    fig = picture(ch, b, pos[0])
    verdict = "balanced" if b["inside"] else "NOT balanced"
    return fig, f"balance error (x, z) = {np.round(b['error'] * 100, 1)} cm: {verdict}"


jl.widgets.live(
    balance_view,
    dx=w.FloatSlider(value=0.0, min=-0.15, max=0.15, step=0.01, description="pelvis x (m)"),
    dz=w.FloatSlider(value=-0.1, min=-0.3, max=0.3, step=0.01, description="pelvis z (m)"),
    depth=w.FloatSlider(value=0.3, min=0.0, max=0.6, step=0.01, description="crouch (m)"),
    spine_pitch=w.FloatSlider(value=0, min=-20, max=60, step=1, description="spine pitch"),
    spine_roll=w.FloatSlider(value=0, min=-30, max=30, step=1, description="spine roll"),
)

# %% [markdown]
# ## 4. Rebalancing with the upper body (PD control)
#
# "The character bends forwards, backwards, left, and right to shift the weight of
# the upper body to offset the balance error created by the lower body pose. This
# is performed using a PD controller" (3.3). Each frame jumplab turns the spine by
#
# $$\Delta\,\text{pitch} = -\frac{k_p e_z + k_d (e_z - e_z^{prev})}{\ell\, f}, \qquad
#   \Delta\,\text{roll} = +\frac{k_p e_x + k_d (e_x - e_x^{prev})}{\ell\, f},$$
#
# with $\ell$ the lever from the spine to the upper body's CoM and $f$ its share of
# the mass (so the gains are dimensionless), clamped to the spine's limits. Here it
# is at work on a crouch with the pelvis pushed back:

# %%
pelvis = sk.offsets[0] + np.array([0.0, -0.35, -0.12])
euler, pos, _, _, _ = ik.solve_legs(ch, pelvis, stance, max_iter=100)
euler, pos = euler[0], pos[0]
centre = balance.polygon_centre(balance.character_balance(ch, pos)["corners"])[[0, 2]]
pd = jl.PID(kp=0.5, kd=0.25)
errors, pitches = [], []
up = [sk.index[n] for n in ("spine", "neck", "head")]
for frame in range(40):
    b = balance.character_balance(ch, pos)
    e = b["error"]
    errors.append(np.linalg.norm(e))
    lever = np.linalg.norm(
        (pos[up] * sk.masses[up, None]).sum(0) / sk.masses[up].sum() - pos[sk.index["spine"]]
    )
    share = sk.masses[up].sum() / sk.total_mass
    u = pd.step(e) / (lever * share)
    euler[sk.index["spine"], 0] -= u[1]
    euler[sk.index["spine"], 2] += u[0]
    euler = sk.clamp(euler)
    pitches.append(np.degrees(euler[sk.index["spine"], 0]))
    pos, _ = sk.forward_kinematics(pelvis, euler)
fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3))
a1.plot(np.array(errors) * 100)
a1.set(xlabel="frame", ylabel="|balance error| (cm)")
a2.plot(pitches)
a2.set(xlabel="frame", ylabel="spine pitch (deg)")
plt.show()
print(
    f"error: {errors[0] * 100:.1f} cm -> {errors[-1] * 100:.2f} cm; spine bent {pitches[-1]:.1f} deg forward"
)


# %% [markdown]
# ## 5. Exercise: the centre of mass
#
# Write `my_center_of_mass(positions, masses)` for `positions` of shape (J, 3) and
# `masses` of shape (J,).


# %%
def my_center_of_mass(positions, masses):
    ### BEGIN SOLUTION
    return (positions * masses[:, None]).sum(axis=0) / masses.sum()
    ### END SOLUTION


# %%
jl.checks.check_center_of_mass(my_center_of_mass)
### BEGIN HIDDEN TESTS
jl.checks.check_center_of_mass(my_center_of_mass, hidden=True)
### END HIDDEN TESTS

# %% [markdown]
# ## 6. Exercise: predict, then measure the balance error
#
# In the widget of section 3, the pelvis starts 0.1 m back (`pelvis z` −0.1 m) with a 0.3 m
# crouch. **Before you move it**, predict the forward ($z$) balance error (cm) when the
# pelvis goes 0.2 m back: does it double? Then set `pelvis z` to −0.2 m (x 0, crouch 0.3 m,
# spine 0) and put the $z$ error the widget prints into `my_measurement` (in cm).


# %%
def my_prediction():
    ### BEGIN SOLUTION
    return -5.0
    ### END SOLUTION


def my_measurement():
    ### BEGIN SOLUTION
    return -11.4
    ### END SOLUTION


# %%
jl.checks.check_balance_reading(my_prediction, my_measurement)

# %% [markdown]
# ## 7. Exercise: explain, with a number
#
# Why does the centre of mass need weights? Standing, compare the plain average of the joint
# positions (`rest_pos.mean(axis=0)`) with the weighted CoM of section 1. Explain the gap in
# a comment, then return the difference of their heights ($y$), in cm, as a positive number.


# %%
def com_height_gap_cm():
    ### BEGIN SOLUTION
    # Many light joints (feet, toes, hands, head) sit far from the heavy pelvis and thighs,
    # so the plain average lands where the mass is not.
    return float(abs(rest_pos.mean(axis=0)[1] - my_center_of_mass(rest_pos, sk.masses)[1]) * 100)
    ### END SOLUTION


# %%
jl.checks.check_com_weights(com_height_gap_cm)

# %% [markdown]
# ## Summary
#
# * CoM = mass-weighted mean of joint positions; standing, it is 0.98 m up, over the
#   centre of the feet.
# * The support polygon is the quad of the feet's outer edges, toe line and heel line;
#   the balance error is the CoM's ground projection minus its centre (x, z).
# * The upper body's PD controller bends the spine against the balance error, so the
#   legs can keep the crouch the energy method chose (notebook 06).
