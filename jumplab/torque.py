"""The torque method (thesis 3.5, 3.5.1-3.5.3): rebuilt as written, diagnosed, and corrected.

The thesis tried a torque-based windup before its energy method and reports that
it "failed for unknown reasons": its sample field (Figure 3.4) "seem[s] to
continuously increase from the one corner of the bounding box to the opposite
diagonally ... even with symmetric strengths", and its thrust gave "extreme
contortions". This module has three parts.

**1. The method as 3.5 describes it** (:func:`thesis_muscle_terms`,
:func:`thesis_acceleration`, ``method="torque_thesis"``). For every muscle, with
``c`` its centre joint, ``A`` its *major* anchor (on the bone towards the
``proximal`` joint, "the anchor point highest in the hierarchy", at
``proximal_fraction`` along that bone) and ``B`` its other anchor:

* ``F = -k s`` (N), ``s`` from the angle between the bones (3.2.2);
* ``tau = r F`` (N m) with ``r = |A - c|`` (m); direction ``d_A x d_B``, the
  cross product of the unit directions from ``c`` to the anchors (normalised);
* ``L = tau t_windup`` (N m s); ``p = L / r`` (N s) along the tangent at
  take-off, the direction in which the major anchor moves when it turns about
  the torque axis, ``tau_hat x d_A``;
* ``a = (1/m) dp/dt`` (m/s^2), ``m`` the character's total mass, summed over
  the six muscles. *What dp/dt is* is not said. ``dpdt="windup"`` (default)
  reads it as ``p / t_windup``, the rate that undoes ``L = tau t_windup``;
  ``"frame"`` as ``p / dt`` (change in one frame); ``"momentum"`` takes ``p / m``
  itself, which is a velocity. The readings only rescale the field (by
  ``t_windup / dt`` and ``t_windup``), so they move the candidate set but never
  its symmetry.

Samples are the energy method's balanced box (3.5.2.1), the candidate test is
``|a_des|^2 - a_des . a_calc <= eps |a_des|^2`` (:func:`acceleration_error`),
the least balance error wins, and the pelvis PD is ``u(i) = k_p E(i-1) + k_d
(E(i-1) - E(i-2))`` (the controller's windup loop). Thrust (3.5.3) integrates
every leg joint's bend with ``a_theta = tau / m`` by explicit Euler until the
legs are extended (:func:`thesis_thrust_step`).

**2. The symptom, measured** (:func:`torque_field`, :func:`mirror_asymmetry`,
:func:`figure_3_4_colours`, :func:`colour_asymmetry`, :func:`variant_asymmetry`;
numbers for the thesis character, symmetric k = 20000, 21^3 grid, 2240 usable
samples). *The equations as written are mirror-symmetric.* The torque is an
axial vector (a cross product) and the tangent ``tau_hat x d_A`` is a second
cross product, so the momentum is an ordinary (polar) vector again: mirroring
the pose mirrors every muscle's ``a``, and the field obeys ``a(-x) = M a(x)``
(``M`` flips x) to rounding: max |a(x) - M a(-x)| = 2e-13 m/s^2 against a mean
|a| of 69 m/s^2 (relative 3e-15). It stays symmetric for every reading of
dp/dt, for Unity's left-handed axes (a left-handed cross product flips *both*
cross products, which cancels), and for the 5.2 bone-angle flaw when the stored
rotation is read as a rotation angle or as the wrapped pitch (for a hinge its
supplement *is* the bone angle, which is why 5.2 says the flaw "was balanced
out"). With an upright pelvis over symmetric feet the two legs are always
translated copies of each other, so left-right asymmetry needs something that is
not a polar vector, or that treats the legs differently:

* ``direction="axis"`` (``p = L / r`` taken literally as a vector, so the
  momentum points *along the torque axis*): relative asymmetry 6.6, and the
  mean sideways acceleration is -4.8 m/s^2 (a_x <= 0 at every sample): the
  character "heavily favors one side". The knees' axes are +-x, and for a
  symmetric crouch the two axes are equal, not mirrored. This is the
  axial-versus-polar mistake, and it reproduces the bias.
* ``stored="euler_norm"`` with ``angle="stored"`` / ``"supplement"`` (the 5.2 flaw
  read from Euler angles wrapped to [0, 2 pi), Unity's ``localEulerAngles``): a
  roll of -5 deg reads 355 deg, so the springs on the two sides of x = 0
  differ: relative asymmetry 0.96 / 1.42, mean a_x 17 / -24 m/s^2. Reproduces
  it too.
* ``sign="mirrored"`` (the right leg's cross product in the opposite order, as
  when the left leg's code is mirrored by hand): the two legs cancel exactly and
  the field vanishes (a = 0 everywhere): no candidate, no windup.

*The picture can mislead on its own.* Figure 3.4's colours are Unity's
``Color(a.x, a.y, a.z)``, which clamps negative components to black. ``a_x`` of a
symmetric field is odd in x, so red shows on one side only, and the brightness
rises from one corner to the diagonally opposite one: 10 % mean mirror
difference for the field as written, 11 % (corners 0.79 to 1.09) for the
*corrected, exactly symmetric* field. The reviewer's margin question ("might this
be a visualization bug?") deserved a yes.

**3. What is wrong, and what is merely approximate** (each shown by a small
function, ``demo_*``).

Wrong (breaks physics or symmetry):

* *Summing joint contributions as free vectors* (:func:`demo_series_sum`): the
  hip, knee and ankle of one leg are in series and deliver *one* force to the
  ground; adding each muscle's "push" double counts and ignores how the leg's
  geometry turns torque into force at the foot (one leg in a 0.18 m crouch: 1159 N
  up by the sum, 303 N by the J^T relation with the energy torque).
* *One scalar r in p = L / r* (:func:`demo_lever_arm_cancels`): the same r as in
  ``tau = r F``, so ``p = F t_windup``: the lever arm cancels and moving the
  anchor changes nothing, although the force a joint torque exerts at the foot is
  torque / (distance to the foot).
* *The lever arm* (:func:`demo_lever_arm`): F acts along the muscle, and the
  torque that follows from the spring's own energy is ``-dE/dtheta = k r^2 sin
  theta`` (moment arm ``r sin(theta/2)``, r the bone width), not ``r_anchor F``:
  3.5.2's torque is 5.3 times too large at the knee and 4.6 at the ankle in that
  crouch (the hip's ilium anchor sits 0.05 m from the joint, ratio 1.05).
* *Gravity is missing* from the candidate test: the legs must provide
  ``m (a_des - g)``, not ``m a_des`` (300 N more for the 30 kg character,
  :func:`demo_mass_and_gravity`).
* *The axis/tangent and per-leg sign conventions* above
  (:func:`demo_torque_direction`).
* *a_theta = tau / m* (:func:`demo_thrust_units`): N m / kg = m^2/s^2, not
  rad/s^2 (the moment of inertia, kg m^2, is missing); the number changes by
  1e4 between m and cm. And each joint turns on its own, so nothing keeps the
  planted feet in place: the "contortions" of 3.5.3 (the feet slide 0.9-2.6 cm
  and the landing misses by 0.7-4 cm on the forward trials).
* *The test is instantaneous*: it asks for enough acceleration at one crouch,
  not for a stroke long enough to keep it up for t_windup (the pelvis must travel
  ``|v0| t_windup / 2``). The windup stops at the first crouch that passes (7 cm
  deep), the legs extend within a few frames, and the thrust reaches far less
  than the 3.2-4.6 m/s of v0: 0.5-0.9 m/s for the thesis's thrust, 1.2-1.7 m/s
  for the corrected one at k = 40000. As in the energy method (3.6.3) the flight
  then uses v0; the result says how fast the thrust really was.

Merely approximate:

* ``L = tau t_windup`` assumes a constant torque over the windup; with
  ``dpdt="windup"`` the units are right and the time cancels (``a = F / m``), so
  the "angular momentum" step adds nothing. ``"frame"`` makes a depend on the
  frame rate (x t_windup / dt = 12); ``"momentum"`` gives m/s, not m/s^2.
* ``m`` = the total mass, with massless legs (the legs hold about 40 % of it).
* The moments the legs apply to the pelvis, and so the body's rotation, are
  ignored; the controller keeps the pelvis upright as in the thesis.

**The corrected torque method** (``method="torque"``, :func:`leg_wrench`,
:func:`corrected_acceleration`). Each muscle's joint torque is mapped through its
leg's Jacobian: with the foot planted, the pelvis frame at the hip moves with
twist ``J dq`` (``J`` is 6 x n over the leg's free Euler axes, 6 for the default
ankle), and by virtual work the generalized joint torques ``Q`` and the wrench
``(F, M)`` the leg applies to the pelvis satisfy ``Q = J^T (F, M)``, solved
exactly for n = 6 (least squares otherwise). The feet push on the ground with
``-F``; the centre of mass accelerates with ``a = (F_l + F_r) / m + g``. The field
is mirror-symmetric for symmetric k (relative 1e-14), and with the energy torque
the legs' power ``F . v`` is exactly the rate at which the springs release their
energy (tested), so it agrees with the energy method's bookkeeping. Thrust:
explicit Euler on the pelvis with this acceleration, the legs re-solved with the
feet planted each frame, airborne at full extension.

At the thesis's k = 20000 (and 30 kg) the legs can push the centre of mass at
most 11.3, 10.4, 9.6 m/s^2 along a_des for the forward 1, 1.3, 1.6 m jumps,
where the test asks 15.2, 17.1, 19.3: springs 1.204, 1.386, 1.615 times as stiff
would do (1.885 for 1.9 m), and the result says so. With chapter 5's "more
accurate" k = 40000 all four forward jumps land on the target. With the thesis's
torque magnitude (``torque_model="thesis"``) k = 20000 is enough, because that
torque is about five times too large.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import JumpError, as_vector, check_in_range, check_positive
from .ik import LegStance
from .kinematics import GRAVITY
from .rotations import axis_angle_matrix, euler_to_matrix, matrix_to_euler
from .sampling import SampleField, energy_field, least_balance_error, solve_legs_analytic

__all__ = [
    "METHODS",
    "DPDT_READINGS",
    "ANGLE_READINGS",
    "STORED_READINGS",
    "DIRECTIONS",
    "SIGN_CONVENTIONS",
    "HANDEDNESS",
    "TORQUE_MODELS",
    "muscle_geometry",
    "stored_rotation_angle",
    "thesis_muscle_terms",
    "thesis_acceleration",
    "muscle_joint_torques",
    "leg_jacobian",
    "leg_wrench",
    "corrected_acceleration",
    "acceleration_error",
    "TorqueField",
    "torque_field",
    "pose_acceleration",
    "mirror_index",
    "mirror_asymmetry",
    "figure_3_4_colours",
    "colour_asymmetry",
    "VARIANTS",
    "variant_asymmetry",
    "thesis_thrust_step",
    "demo_torque_direction",
    "demo_lever_arm",
    "demo_lever_arm_cancels",
    "demo_series_sum",
    "demo_thrust_units",
    "demo_mass_and_gravity",
]

#: Values of ``JumpSpec.method``.
METHODS = ("energy", "torque_thesis", "torque")
#: Readings of dp/dt in ``a = (1/m) dp/dt`` (3.5.2).
DPDT_READINGS = ("windup", "frame", "momentum")
#: Which angle is fed into ``s(theta)``: the bone angle (3.2.2), the joint's stored
#: rotation (0 when straight), or its supplement (the flaw of 5.2).
ANGLE_READINGS = ("bone", "stored", "supplement")
#: How the stored rotation is read: rotation angle, Euler pitch wrapped to
#: [0, 2 pi), or the norm of all three wrapped Euler angles.
STORED_READINGS = ("quaternion", "euler_pitch", "euler_norm")
#: Direction of the momentum: tangent at take-off (as written) or the torque axis
#: (``p = L / r`` as a vector).
DIRECTIONS = ("tangent", "axis")
#: Cross-product order per leg: the same for both, or reversed for the right leg.
SIGN_CONVENTIONS = ("consistent", "mirrored")
#: Handedness of the cross product: ours (right) or Unity's (left).
HANDEDNESS = ("right", "left")
#: Joint torque of a muscle: ``"energy"`` = -dE/dtheta = k r^2 sin(theta) (r the
#: bone width); ``"thesis"`` = r_anchor k s (3.5.2).
TORQUE_MODELS = ("energy", "thesis")

_MIRROR = np.array([-1.0, 1.0, 1.0])


def _choice(name, value, options):
    if value not in options:
        raise JumpError(f"{name} must be one of {list(options)}, got {value!r}")
    return value


def _unit_or_zero(v, tol=1e-12):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.where(n > tol, v / np.where(n > tol, n, 1.0), 0.0), n[..., 0]


def _positions(character, positions):
    p = as_vector("positions", positions)
    j = len(character.skeleton)
    if p.ndim < 2 or p.shape[-2] != j:
        raise JumpError(f"positions must have shape (..., {j}, 3), got {p.shape}")
    return p


def _sides(character):
    """+1 for a left-leg muscle, -1 for a right-leg one (by the ``_l`` / ``_r`` suffix)."""
    return np.array([-1.0 if mu.name.endswith("_r") else 1.0 for mu in character.muscles])


# --------------------------------------------------------------------------- geometry


def muscle_geometry(character, positions, handedness="right"):
    """Per-muscle geometry of poses: anchors, directions, lever arm, bone angle (3.5.2).

    Parameters
    ----------
    character : Character
    positions : array_like, (..., J, 3)
        Joint positions, m.
    handedness : {"right", "left"}
        ``"left"`` evaluates the cross product with the left-hand rule (Unity3D's
        axes): the same numbers as the right-handed formula applied to the mirror
        image, mirrored back, i.e. ``-(d_A x d_B)``.

    Returns
    -------
    dict of ndarray, leading shape (..., M)
        ``centre``, ``major``, ``minor`` (anchor positions, m, (..., M, 3));
        ``d_major``, ``d_minor`` (unit directions from the centre to the anchors);
        ``lever`` (``r = |major - centre|``, m); ``theta`` (bone angle, rad, pi
        straight); ``normal`` (unit ``d_major x d_minor``, 0 where straight).
    """
    p = _positions(character, positions)
    _choice("handedness", handedness, HANDEDNESS)
    idx = character.muscle_indices()
    fp = np.array([mu.proximal_fraction for mu in character.muscles])[:, None]
    fd = np.array([mu.distal_fraction for mu in character.muscles])[:, None]
    c = p[..., idx[:, 0], :]
    major = c + fp * (p[..., idx[:, 1], :] - c)
    minor = c + fd * (p[..., idx[:, 2], :] - c)
    d_a, lever = _unit_or_zero(major - c)
    d_b, _ = _unit_or_zero(minor - c)
    # the bone angle from the joints (anchors at fraction 0 have no direction)
    u, _ = _unit_or_zero(p[..., idx[:, 1], :] - c)
    v, _ = _unit_or_zero(p[..., idx[:, 2], :] - c)
    cr = np.cross(u, v)
    theta = np.arctan2(np.linalg.norm(cr, axis=-1), np.sum(u * v, axis=-1))
    normal, _ = _unit_or_zero(np.cross(d_a, d_b))
    if handedness == "left":
        normal = -normal
    return {"centre": c, "major": major, "minor": minor, "d_major": d_a, "d_minor": d_b,
            "lever": lever, "theta": theta, "normal": normal}  # fmt: skip


def stored_rotation_angle(character, euler, reading="quaternion"):
    """The joint's *stored* rotation at every muscle's centre joint, rad (0 when straight).

    Section 5.2: "when the knee is fully extended, the joint angle stored in the
    object is 0, but the angle between the bones is pi". In the rest pose every
    muscle of the thesis character is straight, so the stored rotation measures
    the bend from there.

    Parameters
    ----------
    character : Character
    euler : array_like, (..., J, 3)
        Local Euler angles (pitch, yaw, roll), rad.
    reading : {"quaternion", "euler_pitch", "euler_norm"}
        ``"quaternion"``: the rotation angle of the local rotation, in [0, pi]
        (Unity's ``Quaternion.Angle``); ``"euler_pitch"``: pitch wrapped to
        [0, 2 pi) (Unity's ``localEulerAngles.x``); ``"euler_norm"``: the norm of
        all three angles, each wrapped to [0, 2 pi) (``localEulerAngles.magnitude``).

    Returns
    -------
    ndarray, (..., M)
    """
    _choice("stored", reading, STORED_READINGS)
    e = np.asarray(euler, dtype=float)[..., character.muscle_indices()[:, 0], :]
    if reading == "quaternion":
        r = euler_to_matrix(e)
        cos = np.clip(0.5 * (np.trace(r, axis1=-2, axis2=-1) - 1.0), -1.0, 1.0)
        return np.arccos(cos)
    w = np.mod(e, 2 * np.pi)
    w = np.where(w > 2 * np.pi - 1e-12, 0.0, w)  # -0.0 and tiny negatives read as 0
    if reading == "euler_pitch":
        return w[..., 0]
    return np.linalg.norm(w, axis=-1)


# --------------------------------------------------------------------------- thesis 3.5.2


def thesis_muscle_terms(character, positions, euler=None, *, t_windup=0.2, dt=1.0 / 60.0,
                        dpdt="windup", angle="bone", stored="quaternion", direction="tangent",
                        sign="consistent", handedness="right"):  # fmt: skip
    """Every step of 3.5.2 for every muscle of many poses (vectorized, no loop over poses).

    Parameters
    ----------
    character : Character
    positions : array_like, (..., J, 3)
        Joint positions, m.
    euler : array_like, (..., J, 3), optional
        Local Euler angles, rad; needed for ``angle="stored"`` / ``"supplement"``.
    t_windup, dt : float
        Windup time and frame time, s, > 0.
    dpdt : {"windup", "frame", "momentum"}
        Reading of ``dp/dt``: ``p / t_windup``, ``p / dt``, or ``p`` itself.
    angle : {"bone", "stored", "supplement"}
        The angle fed into ``s(theta) = 2 r cos(theta / 2)``: the bone angle (as
        3.2.2 intends), the stored rotation phi, or pi - phi (the 5.2 flaw).
    stored : {"quaternion", "euler_pitch", "euler_norm"}
        How phi is read (:func:`stored_rotation_angle`).
    direction : {"tangent", "axis"}
        Momentum along the tangent ``tau_hat x d_major`` (as written) or along the
        torque axis (``p = L / r`` read as a vector).
    sign : {"consistent", "mirrored"}
        Cross-product order of the right leg's muscles: the same as the left's,
        or reversed.
    handedness : {"right", "left"}
        Right- or left-handed (Unity) cross products.

    Returns
    -------
    dict of ndarray
        ``s`` (m), ``F`` (N, negative = restoring), ``r`` (m), ``torque`` (N m,
        (..., M, 3)), ``L`` (N m s), ``tangent`` (unit), ``p`` (N s, (..., M, 3)),
        ``a`` (per muscle, m/s^2 for the "windup" and "frame" readings, (..., M, 3))
        and ``a_total`` ((..., 3), summed over muscles).
    """
    tw = float(check_positive("t_windup", t_windup, "s"))
    fdt = float(check_positive("dt", dt, "s"))
    _choice("dpdt", dpdt, DPDT_READINGS)
    _choice("angle", angle, ANGLE_READINGS)
    _choice("direction", direction, DIRECTIONS)
    _choice("sign", sign, SIGN_CONVENTIONS)
    geo = muscle_geometry(character, positions, handedness)
    r_bone = np.array([mu.r for mu in character.muscles])
    k = character.k
    if angle == "bone":
        theta = geo["theta"]
    else:
        if euler is None:
            raise JumpError(f"euler is needed for angle={angle!r} (the joint's stored rotation)")
        phi = stored_rotation_angle(character, euler, stored)
        theta = phi if angle == "stored" else np.pi - phi
    s = 2.0 * r_bone * np.cos(theta / 2.0)  # = r sin(pi - theta) / sin(theta / 2), 3.2.2
    force = -k * s  # F = -k s
    r = geo["lever"]  # distance from the centre joint to the major anchor
    normal = geo["normal"]
    if sign == "mirrored":
        normal = normal * _sides(character)[:, None]
    torque = (r * force)[..., None] * normal  # tau = r F along d_A x d_B
    ang = torque * tw  # L = tau t_windup
    t_hat, _ = _unit_or_zero(torque)
    if direction == "tangent":
        tangent = np.cross(t_hat, geo["d_major"])  # the major anchor's motion about tau
        if handedness == "left":
            tangent = -tangent
    else:
        tangent = t_hat
    p_mag = np.linalg.norm(ang, axis=-1) / np.where(r > 0, r, 1.0)  # p = L / r
    p = p_mag[..., None] * tangent
    m = character.mass
    if dpdt == "windup":
        a = p / tw / m
    elif dpdt == "frame":
        a = p / fdt / m
    else:
        a = p / m
    return {"s": s, "F": force, "r": r, "torque": torque, "L": ang, "tangent": tangent,
            "p": p, "a": a, "a_total": a.sum(-2), "theta_used": theta}  # fmt: skip


def thesis_acceleration(character, positions, euler=None, **options) -> np.ndarray:
    """The thesis's instant linear acceleration ``a_calc`` (3.5.2) of many poses, (..., 3).

    Keyword options are those of :func:`thesis_muscle_terms`.
    """
    return thesis_muscle_terms(character, positions, euler, **options)["a_total"]


# --------------------------------------------------------------------------- corrected


def muscle_joint_torques(character, positions, model="energy") -> np.ndarray:
    """Torque vector (N m) each muscle applies to its distal bone, opening the joint, (..., M, 3).

    ``model="energy"``: ``-dE/dtheta = k r^2 sin(theta)`` with r the bone width
    (the torque whose work is the spring's energy, so that the torque and energy
    methods agree); ``model="thesis"``: ``r_anchor k s`` (3.5.2). The direction is
    ``d_major x d_minor`` normalised: rotating the distal bone about it opens the
    joint.
    """
    _choice("torque_model", model, TORQUE_MODELS)
    geo = muscle_geometry(character, positions)
    r_bone = np.array([mu.r for mu in character.muscles])
    if model == "energy":
        mag = character.k * r_bone**2 * np.sin(geo["theta"])
    else:
        mag = geo["lever"] * character.k * 2.0 * r_bone * np.cos(geo["theta"] / 2.0)
    return mag[..., None] * geo["normal"]


def _leg_dofs(character, side):
    """(joint index, Euler axis) of the leg's free degrees of freedom, hip to ankle."""
    skel = character.skeleton
    ix = skel.index
    dofs = []
    for name in ("hip", "knee", "ankle"):
        j = ix[f"{name}_{side}"]
        for a in range(3):
            lo, hi = skel.limits[j, a]
            if hi > lo:
                dofs.append((j, a))
    return dofs


def _euler_axes(parent_rot, euler):
    """World axes of the Euler rates of ``R = Rx(pitch) Ry(yaw) Rz(roll)``: (..., 3, 3) rows."""
    e = np.asarray(euler, dtype=float)
    zero = np.zeros_like(e[..., 0])
    rx = euler_to_matrix(np.stack([e[..., 0], zero, zero], -1))
    rxy = rx @ euler_to_matrix(np.stack([zero, e[..., 1], zero], -1))
    ex = parent_rot[..., :, 0]
    ey = (parent_rot @ rx)[..., :, 1]
    ez = (parent_rot @ rxy)[..., :, 2]
    return np.stack([ex, ey, ez], -2)


def leg_jacobian(character, positions, rotations, euler, side):
    """Jacobian ``J`` (..., 6, n) of the pelvis frame at the hip, foot planted, for one leg.

    Column q is the twist (linear velocity of the hip point; angular velocity of
    the pelvis) per unit rate of the leg's q-th free Euler angle (hip, knee,
    ankle; locked axes are skipped). With the foot fixed, turning a joint by
    ``dq`` about its axis ``u`` (the distal side relative to the proximal side)
    turns everything above it by ``-u dq`` about the joint, so the column is
    ``(-u x (hip - c), -u)``.

    Returns
    -------
    J : ndarray, (..., 6, n)
    dofs : list of (joint index, axis)
    axes : ndarray, (..., n, 3)
        The world axes ``u`` of the free Euler rates.
    """
    skel = character.skeleton
    dofs = _leg_dofs(character, side)
    p = np.asarray(positions, dtype=float)
    rot = np.asarray(rotations, dtype=float)
    e = np.asarray(euler, dtype=float)
    hip = p[..., skel.index[f"hip_{side}"], :]
    cols, axes = [], []
    for j, a in dofs:
        u = _euler_axes(rot[..., skel.parents[j], :, :], e[..., j, :])[..., a, :]
        c = p[..., j, :]
        cols.append(np.concatenate([-np.cross(u, hip - c), -u], -1))
        axes.append(u)
    return np.stack(cols, -1), dofs, np.stack(axes, -2)


def leg_wrench(character, positions, euler, torque_model="energy", rcond=1e-10):
    """Force and moment each leg applies to the pelvis, from its muscles' joint torques.

    The J^T relation: generalized joint torques ``Q = J^T (F, M)`` (virtual work,
    massless legs, quasi-static), solved for the wrench per leg (exactly when the
    leg has 6 free axes, by least squares otherwise). The foot pushes on the
    ground with ``-F``.

    Parameters
    ----------
    character : Character
    positions, euler : array_like, (N, J, 3)
        Joint positions (m) and local Euler angles (rad) of N poses.
    torque_model : {"energy", "thesis"}
        See :func:`muscle_joint_torques`.

    Returns
    -------
    dict
        ``force`` (N, 2, 3) N and ``moment`` (N, 2, 3) N m for (left, right);
        ``residual`` (N, 2), N m: |J^T w - Q| (0 when the leg has 6 free axes).
    """
    p = _positions(character, positions).reshape(-1, len(character.skeleton), 3)
    e = np.asarray(euler, dtype=float).reshape(p.shape)
    skel = character.skeleton
    _, rot = skel.forward_kinematics(p[:, 0], e)
    tq = muscle_joint_torques(character, p, torque_model)  # (N, M, 3)
    centre = character.muscle_indices()[:, 0]
    forces, moments, resid = [], [], []
    for side in "lr":
        jac, dofs, axes = leg_jacobian(character, p, rot, e, side)
        q = np.zeros(axes.shape[:-1])
        for i, (j, _a) in enumerate(dofs):
            mus = np.flatnonzero(centre == j)
            for mi in mus:
                q[:, i] += np.sum(axes[:, i] * tq[:, mi], -1)
        jt = np.swapaxes(jac, -1, -2)
        w = np.einsum("nij,nj->ni", np.linalg.pinv(jt, rcond=rcond), q)
        forces.append(w[:, :3])
        moments.append(w[:, 3:])
        resid.append(np.linalg.norm(np.einsum("nij,nj->ni", jt, w) - q, axis=-1))
    return {"force": np.stack(forces, 1), "moment": np.stack(moments, 1),
            "residual": np.stack(resid, 1)}  # fmt: skip


def corrected_acceleration(character, positions, euler, gravity=GRAVITY, torque_model="energy"):
    """CoM acceleration of the corrected method, ``(F_l + F_r) / m + g``, (N, 3) m/s^2."""
    g = as_vector("gravity", gravity)
    w = leg_wrench(character, positions, euler, torque_model)
    return w["force"].sum(1) / character.mass + g


# --------------------------------------------------------------------------- the field


def acceleration_error(a_desired, a_calc) -> np.ndarray:
    """``E = |a_des|^2 - a_des . a_calc`` in m^2/s^4 (3.5.2.1).

    Candidates have ``E <= eps |a_des|^2``, i.e. ``a_calc . a_hat_des >= (1 - eps) |a_des|``.
    """
    ad = as_vector("a_desired", a_desired)
    ac = as_vector("a_calc", a_calc)
    return np.sum(ad * ad, -1) - np.sum(ad * ac, -1)


@dataclass
class TorqueField:
    """A torque method's sample field: the energy method's geometry plus an acceleration.

    Attributes
    ----------
    method : str
        ``"torque_thesis"`` or ``"torque"``.
    geometry : SampleField
        The balanced-box samples (feasibility, balance, connectivity, route), as
        :func:`jumplab.sampling.energy_field` returns them.
    acceleration : ndarray, (N, 3)
        ``a_calc`` of every sample, m/s^2 (with gravity for ``"torque"``).
    options : dict
        The options the field was computed with.
    desired : ndarray, (3,) or None
        ``a_des``, m/s^2 (selects candidates).
    epsilon : float
    """

    method: str
    geometry: SampleField
    acceleration: np.ndarray
    options: dict
    desired: np.ndarray | None = None
    epsilon: float = 0.05

    @property
    def shape(self):
        return self.geometry.shape

    @property
    def pelvis(self) -> np.ndarray:
        return self.geometry.pelvis

    @property
    def usable(self) -> np.ndarray:
        return self.geometry.usable

    @property
    def balance_error(self) -> np.ndarray:
        return self.geometry.balance_error

    @property
    def utilization(self) -> np.ndarray:
        return self.geometry.utilization

    @property
    def error(self) -> np.ndarray:
        """``|a_des|^2 - a_des . a_calc`` per sample (NaN without a desired acceleration)."""
        if self.desired is None:
            return np.full(len(self.acceleration), np.nan)
        return acceleration_error(self.desired, self.acceleration)

    @property
    def candidates(self) -> np.ndarray:
        """Usable samples with ``E <= eps |a_des|^2`` (3.5.2.1), (N,) bool."""
        if self.desired is None:
            return np.zeros(len(self.acceleration), dtype=bool)
        need = self.epsilon * float(np.dot(self.desired, self.desired))
        return self.usable & (self.error <= need)

    @property
    def chosen(self) -> int | None:
        """The candidate with the least balance error, or None."""
        return least_balance_error(self.candidates, self.balance_error)

    @property
    def best_projection(self) -> float:
        """Largest ``a_calc . a_hat_des`` over usable samples, m/s^2 (what the field can give)."""
        if self.desired is None or not self.usable.any():
            return float("nan")
        d = self.desired / max(np.linalg.norm(self.desired), 1e-300)
        return float((self.acceleration[self.usable] @ d).max())

    def with_desired(self, a_desired, epsilon=None) -> "TorqueField":
        """A copy that selects candidates for ``a_desired`` (m/s^2)."""
        eps = self.epsilon if epsilon is None else float(
            check_in_range("epsilon", epsilon, 0, 1, high_open=True))  # fmt: skip
        return TorqueField(self.method, self.geometry, self.acceleration, self.options,
                           as_vector("a_desired", a_desired).reshape(3), eps)  # fmt: skip


def pose_acceleration(character, method, positions, euler, *, gravity=GRAVITY, t_windup=0.2,
                      dt=1.0 / 60.0, **options) -> np.ndarray:  # fmt: skip
    """``a_calc`` (N, 3) of poses for ``method`` "torque_thesis" or "torque"."""
    _choice("method", method, METHODS[1:])
    if method == "torque_thesis":
        return thesis_acceleration(character, positions, euler, t_windup=t_windup, dt=dt,
                                   **options)  # fmt: skip
    return corrected_acceleration(character, positions, euler, gravity, **options)


def torque_field(character, method="torque", grid=21, epsilon=0.05, a_desired=None, *,
                 gravity=GRAVITY, t_windup=0.2, dt=1.0 / 60.0, stance=None, **options):  # fmt: skip
    """Sample the balanced box and compute every sample's acceleration (3.5.2.1, Figure 3.4).

    Parameters
    ----------
    character : Character
    method : {"torque_thesis", "torque"}
    grid : int or 3 ints
        Samples along x, y, z (each >= 2); odd sizes include the mid-plane x = 0.
    epsilon : float
        Error allowance in [0, 1).
    a_desired : 3 floats, optional
        ``a_des`` (m/s^2) to select candidates.
    gravity : 3 floats
        m/s^2; used by ``"torque"`` only (the thesis's test has no gravity).
    t_windup, dt : float
        s; used by ``"torque_thesis"``'s dp/dt readings.
    stance : LegStance, optional
        Planted feet (default: the rest pose's).
    **options
        ``"torque_thesis"``: those of :func:`thesis_muscle_terms`; ``"torque"``:
        ``torque_model``.

    Returns
    -------
    TorqueField
    """
    _choice("method", method, METHODS[1:])
    allowed = ({"dpdt", "angle", "stored", "direction", "sign", "handedness"}
               if method == "torque_thesis" else {"torque_model"})  # fmt: skip
    bad = set(options) - allowed
    if bad:
        raise JumpError(f"unknown option(s) {sorted(bad)} for method {method!r}; "
                        f"choose from {sorted(allowed)}")  # fmt: skip
    eps = float(check_in_range("epsilon", epsilon, 0, 1, high_open=True))
    geom = energy_field(character, grid=grid, epsilon=eps, stance=stance)
    skel = character.skeleton
    if stance is None:
        stance = LegStance.from_pose(character, skel.offsets[0], skel.rest_pose())
    euler, pos, _, _, _ = solve_legs_analytic(character, geom.pelvis, stance)
    acc = pose_acceleration(character, method, pos, euler, gravity=gravity, t_windup=t_windup,
                            dt=dt, **options)  # fmt: skip
    opts = dict(options, gravity=tuple(np.asarray(gravity, float)), t_windup=t_windup, dt=dt)
    f = TorqueField(method, geom, acc, opts, None, eps)
    return f if a_desired is None else f.with_desired(a_desired)


# --------------------------------------------------------------------------- symmetry


def mirror_index(shape) -> np.ndarray:
    """Flat index of each grid sample's mirror image across x = 0 (x is the slowest axis)."""
    nx, ny, nz = (int(v) for v in shape)
    i, j, k = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    return np.ravel_multi_index((nx - 1 - i, j, k), (nx, ny, nz)).reshape(-1)


def mirror_asymmetry(field, mask=None) -> dict:
    """Left-right mirror difference of a field's accelerations, ``|a(x) - M a(-x)|``.

    Parameters
    ----------
    field : TorqueField
    mask : ndarray of bool, optional
        Samples to measure (default the usable ones whose mirror is usable).

    Returns
    -------
    dict
        ``max`` and ``mean`` of ``|a(x) - M a(-x)|`` (m/s^2), ``relative`` (max /
        mean |a|), ``mean_ax`` (the mean sideways component, m/s^2: 0 for a
        symmetric field over a symmetric set), ``mean_abs_a`` and ``count``.
    """
    mi = mirror_index(field.shape)
    if mask is None:
        mask = field.usable & field.usable[mi]
    a = field.acceleration
    d = np.linalg.norm(a - a[mi] * _MIRROR, axis=-1)[mask]
    if d.size == 0:
        raise JumpError("mask selects no samples")
    scale = float(np.linalg.norm(a[mask], axis=-1).mean())
    return {"max": float(d.max()), "mean": float(d.mean()),
            "relative": float(d.max() / scale) if scale > 0 else 0.0,
            "mean_ax": float(a[mask, 0].mean()), "mean_abs_a": scale,
            "count": int(mask.sum())}  # fmt: skip


def figure_3_4_colours(acceleration, scale=None, mode="clip") -> np.ndarray:
    """Colours of Figure 3.4: acceleration (x, y, z) -> (r, g, b) in [0, 1], (N, 3).

    ``mode="clip"`` is Unity's ``Color(a.x, a.y, a.z)`` after dividing by
    ``scale`` (default: the largest |component|): negative components are black.
    ``mode="signed"`` maps [-scale, scale] to [0, 1] so that signs show.
    """
    a = as_vector("acceleration", acceleration)
    _choice("mode", mode, ("clip", "signed"))
    s = float(np.abs(a).max()) if scale is None else float(check_positive("scale", scale))
    s = s if s > 0 else 1.0
    if mode == "clip":
        return np.clip(a / s, 0.0, 1.0)
    return np.clip(0.5 + 0.5 * a / s, 0.0, 1.0)


def colour_asymmetry(field, mode="clip", scale=None) -> dict:
    """How lopsided Figure 3.4 *looks*: mirror difference of the colours' brightness.

    Brightness is the sum of the three channels of :func:`figure_3_4_colours`.
    With ``mode="clip"`` (Unity's colours, negative components black) a perfectly
    mirror-symmetric field still looks lopsided: ``a_x`` is odd in x, so red shows
    only on the side where ``a_x > 0``.

    Returns
    -------
    dict
        ``relative``: mean ``|b(x) - b(-x)|`` / mean ``b``; ``gradient``: the
        least-squares slope of brightness against pelvis position (x, y, z), per m;
        ``corners``: mean brightness in the four (x, z) quadrants, keyed by the
        signs ``(sx, sz)``.
    """
    mi = mirror_index(field.shape)
    mask = field.usable & field.usable[mi]
    rgb = figure_3_4_colours(field.acceleration[field.usable], scale, mode)
    b = np.zeros(len(field.acceleration))
    b[field.usable] = rgb.sum(-1)
    mean_b = float(b[mask].mean())
    rel = float(np.abs(b - b[mi])[mask].mean() / mean_b) if mean_b > 0 else 0.0
    pp = field.pelvis[mask] - field.pelvis[mask].mean(0)
    x = np.c_[np.ones(len(pp)), pp]
    coef = np.linalg.lstsq(x, b[mask], rcond=None)[0]
    cz = 0.5 * (field.pelvis[:, 2].min() + field.pelvis[:, 2].max())
    cx = 0.5 * (field.pelvis[:, 0].min() + field.pelvis[:, 0].max())
    corners = {}
    for sx in (-1, 1):
        for sz in (-1, 1):
            q = mask & (np.sign(field.pelvis[:, 0] - cx) == sx) & (
                np.sign(field.pelvis[:, 2] - cz) == sz)  # fmt: skip
            corners[(sx, sz)] = float(b[q].mean()) if q.any() else float("nan")
    return {"relative": rel, "gradient": coef[1:], "corners": corners}


def _variants():
    base = {"angle": "bone", "stored": "quaternion", "direction": "tangent",
            "sign": "consistent", "handedness": "right", "dpdt": "windup"}  # fmt: skip
    out = {"as written": {}}
    out["dp/dt over one frame"] = {"dpdt": "frame"}
    out["dp/dt read as p"] = {"dpdt": "momentum"}
    out["left-handed cross (Unity)"] = {"handedness": "left"}
    out["right leg cross reversed"] = {"sign": "mirrored"}
    out["p = L/r along torque axis"] = {"direction": "axis"}
    out["axis + left-handed"] = {"direction": "axis", "handedness": "left"}
    out["axis + right leg reversed"] = {"direction": "axis", "sign": "mirrored"}
    for st in STORED_READINGS:
        out[f"5.2 flaw: stored ({st})"] = {"angle": "stored", "stored": st}
        out[f"5.2 flaw: supplement ({st})"] = {"angle": "supplement", "stored": st}
    return {k: dict(base, **v) for k, v in out.items()}


#: The implementation variants :func:`variant_asymmetry` measures (name -> options).
VARIANTS = _variants()


def variant_asymmetry(character=None, grid=21, variants=None, t_windup=0.2, dt=1.0 / 60.0):
    """Mirror asymmetry of the thesis field for each implementation variant (a DataFrame).

    The legs are solved once; every variant re-evaluates only the 3.5.2 formulas.
    Columns: the options, ``max``, ``mean``, ``relative`` and ``mean_ax`` of
    :func:`mirror_asymmetry`; ``mean_abs_a``; ``colour_asymmetry``, ``brightness_dx`` and
    ``brightness_dz`` of :func:`colour_asymmetry` (how lopsided the picture looks);
    ``vanishes`` (the field is 0 everywhere: the legs cancel) and ``symmetric``
    (``max <= 1e-9 max(mean |a|, 1 m/s^2)``).
    """
    import pandas as pd

    from .character import thesis_character

    ch = thesis_character() if character is None else character
    variants = VARIANTS if variants is None else variants
    base = torque_field(ch, "torque_thesis", grid, t_windup=t_windup, dt=dt)
    skel = ch.skeleton
    stance = LegStance.from_pose(ch, skel.offsets[0], skel.rest_pose())
    euler, pos, _, _, _ = solve_legs_analytic(ch, base.pelvis, stance)
    rows = []
    for name, opt in variants.items():
        acc = thesis_acceleration(ch, pos, euler, t_windup=t_windup, dt=dt, **opt)
        f = TorqueField("torque_thesis", base.geometry, acc, opt)
        m = mirror_asymmetry(f)
        c = colour_asymmetry(f)
        rows.append(
            dict(
                variant=name,
                **opt,
                **{k: m[k] for k in ("max", "mean", "relative", "mean_ax", "mean_abs_a")},
                colour_asymmetry=c["relative"],
                brightness_dx=c["gradient"][0],
                brightness_dz=c["gradient"][2],
            )
        )
    df = pd.DataFrame(rows).set_index("variant")
    df["vanishes"] = df["mean_abs_a"] < 1e-9
    df["symmetric"] = df["max"] <= 1e-9 * np.maximum(df["mean_abs_a"], 1.0)
    return df


# --------------------------------------------------------------------------- thrust 3.5.3


def thesis_thrust_step(character, root, euler, omega, dt, moved_mass=None, limits=True,
                       **options):  # fmt: skip
    """One explicit-Euler frame of the thesis's thrust (3.5.3): ``a_theta = tau / m``.

    Every leg muscle's joint opens about its torque axis: ``omega += (|tau| / m)
    dt``, then the distal bone turns by ``omega dt`` (the angle), and the Euler
    angles are clamped to the joint limits (3.2.2). The pelvis-rooted skeleton is
    then translated so that the soles' midpoint stays where it was: nothing keeps
    each foot planted, which is where the "contortions" come from.

    Parameters
    ----------
    character : Character
    root : array_like, (3,)
        Pelvis position, m.
    euler : array_like, (J, 3)
        Local Euler angles, rad.
    omega : array_like, (M,)
        Angular speed of every muscle's joint, in the thesis's units (m^2/s^2 * s:
        ``tau / m`` is not rad/s^2, see :func:`demo_thrust_units`).
    dt : float
        s.
    moved_mass : float, optional
        The "mass of the limb, which must take into account the mass of the rest
        of the body": default the total mass, kg.
    **options
        Options of :func:`thesis_muscle_terms` (the torque).

    Returns
    -------
    root, euler, omega : the new state
    """
    skel = character.skeleton
    h = float(check_positive("dt", dt, "s"))
    m = character.mass if moved_mass is None else float(check_positive("moved_mass", moved_mass,
                                                                      "kg"))  # fmt: skip
    e = np.array(euler, dtype=float)
    root = np.asarray(root, dtype=float)
    pos, rot = skel.forward_kinematics(root, e)
    ix = skel.index
    soles = 0.5 * (pos[ix["sole_l"]] + pos[ix["sole_r"]])
    terms = thesis_muscle_terms(character, pos, e, **options)
    tau = terms["torque"]
    mag = np.linalg.norm(tau, axis=-1)
    w = np.asarray(omega, dtype=float) + mag / m * h  # a_theta = tau / m
    axis, _ = _unit_or_zero(-tau)  # the restoring torque on the distal bone opens the joint
    # (tau = r F n with F < 0, so -tau is along +n = d_major x d_minor)
    centre = character.muscle_indices()[:, 0]
    for mi, j in enumerate(centre):
        if mag[mi] == 0:
            continue
        par = rot[skel.parents[j]]
        turn = axis_angle_matrix(axis[mi], w[mi] * h)
        local = par.T @ turn @ rot[j]
        e[j] = matrix_to_euler(local)
    if limits:
        e = skel.clamp(e)
    pos2, _ = skel.forward_kinematics(root, e)
    soles2 = 0.5 * (pos2[ix["sole_l"]] + pos2[ix["sole_r"]])
    return root + (soles - soles2), e, w


# --------------------------------------------------------------------------- demos


def _crouch(character, pelvis=(0.0, 0.75, 0.03)):
    skel = character.skeleton
    stance = LegStance.from_pose(character, skel.offsets[0], skel.rest_pose())
    euler, pos, _, _, ok = solve_legs_analytic(character, np.asarray(pelvis, float), stance)
    if not ok[0]:
        raise JumpError(f"pelvis {pelvis} is not a feasible crouch")
    return pos[0], euler[0]


def demo_torque_direction(character=None, offset=0.04, **options) -> dict:
    """Each leg's thesis acceleration in a crouch shifted ``offset`` m to the left and its mirror.

    For a symmetric method the right leg of the left-shifted pose equals the
    mirrored left leg of the right-shifted pose. Returns the per-leg sums
    (m/s^2) and ``mismatch``: ``|a(left-shifted) - M a(right-shifted)|``.
    """
    from .character import thesis_character

    ch = thesis_character() if character is None else character
    out = {}
    for tag, x in (("left-shifted", offset), ("right-shifted", -offset)):
        pos, e = _crouch(ch, (x, 0.75, 0.03))
        a = thesis_muscle_terms(ch, pos, e, **options)["a"]
        side = _sides(ch)
        out[tag] = {"left leg": a[side > 0].sum(0), "right leg": a[side < 0].sum(0),
                    "total": a.sum(0)}  # fmt: skip
    out["mismatch"] = float(np.linalg.norm(out["left-shifted"]["total"]
                                           - _MIRROR * out["right-shifted"]["total"]))  # fmt: skip
    return out


def demo_lever_arm(character=None, pelvis=(0.0, 0.75, 0.03)) -> dict:
    """Thesis torque (r_anchor k s) against the spring's energy torque (k r^2 sin theta), N m.

    The energy torque is the derivative of the stored energy, checked here by a
    finite difference of ``E(theta)``. Returns per-muscle arrays and their ratio.
    """
    from .character import thesis_character

    ch = thesis_character() if character is None else character
    pos, _ = _crouch(ch, pelvis)
    geo = muscle_geometry(ch, pos)
    th = geo["theta"]
    r = np.array([mu.r for mu in ch.muscles])
    thesis = geo["lever"] * ch.k * 2 * r * np.cos(th / 2)
    energy = ch.k * r**2 * np.sin(th)
    h = 1e-6
    e_of = lambda t: 0.5 * ch.k * (2 * r * np.cos(t / 2)) ** 2  # noqa: E731
    fd = -(e_of(th + h) - e_of(th - h)) / (2 * h)
    return {"muscles": [mu.name for mu in ch.muscles], "theta_deg": np.degrees(th),
            "thesis_torque": thesis, "energy_torque": energy, "finite_difference": fd,
            "ratio": thesis / np.where(energy > 0, energy, np.nan),
            "anchor_distance": geo["lever"]}  # fmt: skip


def demo_lever_arm_cancels(character=None, fractions=(0.25, 0.5, 0.75, 1.0),
                           pelvis=(0.0, 0.75, 0.03)) -> dict:  # fmt: skip
    """The thesis acceleration for several major-anchor fractions: it does not change.

    ``p = L / r`` divides by the same r as ``tau = r F``, so ``p = F t_windup``.
    Returns ``{fraction: a_total}`` (m/s^2) and ``spread`` (max deviation).
    """
    from .character import thesis_character
    from .muscles import Muscle

    ch0 = thesis_character() if character is None else character
    pos, e = _crouch(ch0, pelvis)
    res = {}
    for f in fractions:
        ms = tuple(Muscle(mu.name, mu.centre, mu.proximal, mu.distal, mu.k, mu.r, f,
                          mu.distal_fraction) for mu in ch0.muscles)  # fmt: skip
        ch = type(ch0)(ch0.skeleton, ms, ch0.bone_width, ch0.foot_width, ch0.name)
        res[f] = thesis_acceleration(ch, pos, e)
    vals = np.array(list(res.values()))
    return {"acceleration": res, "spread": float(np.abs(vals - vals[0]).max())}


def demo_series_sum(character=None, pelvis=(0.0, 0.75, 0.03)) -> dict:
    """One leg in a crouch: the thesis's sum of per-muscle pushes against the J^T force.

    The hip, knee and ankle are in series; the leg delivers one force. Returns the
    thesis's per-muscle ``m a`` (N) and their sum, and the J^T force of the same
    leg with the thesis torques and with the energy torques (N).
    """
    from .character import thesis_character

    ch = thesis_character() if character is None else character
    pos, e = _crouch(ch, pelvis)
    terms = thesis_muscle_terms(ch, pos, e)
    left = _sides(ch) > 0
    push = terms["a"][left] * ch.mass
    w_th = leg_wrench(ch, pos[None], e[None], "thesis")
    w_en = leg_wrench(ch, pos[None], e[None], "energy")
    return {"muscles": [mu.name for mu, lf in zip(ch.muscles, left) if lf],
            "thesis_pushes": push, "thesis_sum": push.sum(0),
            "jt_force_thesis_torque": w_th["force"][0, 0],
            "jt_force_energy_torque": w_en["force"][0, 0]}  # fmt: skip


def demo_thrust_units(tau=100.0, mass=30.0, radius=0.5) -> dict:
    """``a_theta = tau / m`` in two unit systems, against ``tau / I`` (I = m R^2).

    The same physical torque (N m) and mass, with lengths in m and in cm: a true
    angular acceleration (rad/s^2) is the same number in both, ``tau / m`` is not
    (it is m^2/s^2, scaling with length squared).
    """
    t = float(check_positive("tau", tau, "N m"))
    m = float(check_positive("mass", mass, "kg"))
    rr = float(check_positive("radius", radius, "m"))
    thesis_m = t / m
    thesis_cm = (t * 1e4) / m  # N m = 1e4 kg cm^2/s^2
    inertia_m = m * rr**2
    inertia_cm = m * (rr * 100) ** 2
    return {"thesis_in_m": thesis_m, "thesis_in_cm": thesis_cm,
            "physical_in_m": t / inertia_m, "physical_in_cm": t * 1e4 / inertia_cm}  # fmt: skip


def demo_mass_and_gravity(character=None, a_desired=(0.0, 12.5, 10.0), gravity=GRAVITY) -> dict:
    """What the muscles must supply: the thesis asks for ``m a_des``; physics for ``m (a_des - g)``.

    Returns both forces (N), their weight difference, and the force the legs
    would need for a real adult (de Leva's 73 kg) as a plausibility scale.
    """
    from .character import ADULT_MASS, thesis_character

    ch = thesis_character() if character is None else character
    ad = as_vector("a_desired", a_desired)
    g = as_vector("gravity", gravity)
    return {
        "mass": ch.mass,
        "thesis_force": ch.mass * ad,
        "physical_force": ch.mass * (ad - g),
        "missing_weight": -ch.mass * g,
        "adult_physical_force": ADULT_MASS * (ad - g),
    }
