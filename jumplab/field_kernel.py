"""The sample field's fused pass (thesis section 3.6.1): one sweep from pelvis to measures.

For a block of pelvis samples with the feet planted, this computes what
:func:`jumplab.sampling.energy_field` keeps - the cosine of every muscle's bone angle,
the balance error, the inside-the-polygon flag and feasibility - without building
whole-body poses. Every joint but the legs' is at rest, so only the legs' rotations
differ from sample to sample. Both legs are one (2, N) array (left, right) per quantity,
the six varying joint axes one (6, 2, N) array, the joints below the hips (3, 2, N)
arrays (:mod:`jumplab.field_body`); what is the same for every sample (bone lengths, the
planted feet, the limits' cosines and sines, the body's layout) is computed once per
character and stance (:func:`field_plan`). Rotations are lists of 9 entries (row by row),
an entry a float where it is the same for every sample, and products by a float 0 or 1
are skipped (:mod:`jumplab.field_algebra`). Every operation acts element by element, so
stacking changes no bit: each sample gets exactly the numbers of the per-leg,
per-component pass of session 4 (checked on saved fields, every byte).

It computes what the general path computes (:func:`jumplab.sampling.solve_legs_analytic`
with :meth:`Skeleton.forward_kinematics`, :meth:`Character.muscle_angles` and
:func:`jumplab.balance.character_balance`) with the same formulas, but takes sines and
cosines from the geometry instead of from angles (``cos(arccos c) = c``, ``sin(arcsin t)
= t``, the hip's pitch from the sine and cosine of a difference of two directions),
compares an angle with a limit by the sign of the sine of their difference, gives a
clipped angle its limit's cosine and sine, and the muscles' cosines from dot products: no
inverse trigonometric function is called and no angle computed. Results agree with the
general path's to rounding (about 1e-15 relative; tests/test_field_kernel.py checks
1e-12), not bit for bit; flags are identical. Samples where the general path's answer
itself hangs on a rounding error (an angle on its +-pi branch cut, gimbal lock) are
redone with its own arithmetic.

Cost (``python -m jumplab.bench``, CPU time on this shared 2-core machine): a field's
fixed cost (the time of 2^3 samples) is about 0.5 ms, some 300 numpy calls (session 6:
0.62-0.67 ms; session 4's per-leg, per-component pass: 1.3-1.4 ms); then about 0.5-0.6 us
a sample. The fixed cost is numpy's per call, so the pass keeps calls few and cheap: an
operand that is not contiguous (a strided view, a broadcast constant) sends numpy through
its general iterator, about 2 us more a call than its fast path, so rows are taken one
by one where a view of several would be strided, results are written where the next step
reads them (``out=``, no stacking), rotations are stored column by column (what the
joints below turn), and what no output needs (the ankle's unused column, the knee
entries the flat feet never read) is not computed. Blocks of ``sampling.CHUNK`` samples
keep the working set small, and :func:`_settle_allocator` spares the page faults of
memory handed back and asked for again.
"""

from __future__ import annotations

import math

import numpy as np

from .balance import character_balance
from .field_algebra import _clip, _euler, _matmul
from .field_body import BodyPlan, Unpaired, _per_leg, balance, body_positions, muscle_cosines
from .ik import two_bone_leg
from .rotations import euler_to_matrix, matrix_to_euler

__all__ = ["field_measures", "field_plan"]

#: The nine Euler axes (hip, knee, ankle; x, y, z): the hip's yaw and the knee's yaw and
#: roll are 0 in every sample, the other six vary. They are stacked in this order (hip
#: pitch, ankle pitch and roll, ankle yaw, hip roll, knee): the three angles from atan2
#: first, as one slice, for the test of their branch cut (:func:`_legs`).
_VARYING = (0, 6, 8, 7, 2, 3)
_CONSTANT = (1, 4, 5)
#: Rows of the general path's order (hip pitch, roll, knee, ankle pitch, yaw, roll).
_GENERAL = (0, 4, 5, 1, 3, 2)


class FieldPlan:
    """What the fused pass needs of a character and a stance, computed once (bone lengths,
    planted ankles, the feet's rotation, the limits' cosines and sines, the body's groups)."""

    def __init__(self, character, stance, atol):
        skel = character.skeleton
        ix, off = skel.index, skel.offsets
        legs = [[ix[f"{j}_{s}"] for s in "lr"] for j in ("hip", "knee", "ankle")]
        self.skel, self.stance, self.atol = skel, stance, atol
        self.l1, self.l2 = (_per_leg([np.linalg.norm(off[j]) for j in js]) for js in legs[1:])
        self.ankle = np.array([[[stance.ankle[s][i]] for s in "lr"] for i in range(3)])
        self.hip = np.array([off[legs[0], i][:, None] for i in range(3)])  # (3, 2, 1), m
        self.foot = [
            _per_leg([stance.foot_rotation[s].reshape(-1)[e] for s in "lr"]) for e in range(9)
        ]
        if all(_is(f, e) for f, e in zip(self.foot, np.eye(3).ravel().tolist())):
            self.foot = None  # flat feet: _matmul by it would skip every product
        self._limits(skel.limits[legs], atol)  # (joint, leg, axis, lo/hi)
        self.body = BodyPlan(character, legs)
        # hip yaw, knee yaw and roll at 0 (limits allow it): the hip and knee written out
        self.flat = all(
            _is(x, v) for i in _CONSTANT for x, v in zip(self.const_trig[i], (1.0, 0.0))
        )
        cols = self.body.columns["ankle"]  # the ankle's columns the joints below it turn
        self.ankle_cols = slice(min(cols, default=0), max(cols, default=0) + 1)

    def _limits(self, lim, atol):
        self.varying, ok, trig = _VARYING, np.ones((2, 1), dtype=bool), [None] * 9
        for i in _CONSTANT:  # the angle is 0: checked and clipped here, once
            per = []
            for li in (0, 1):
                lo, hi = lim[i // 3, li, i % 3].tolist()
                ok[li] &= (0.0 >= lo - atol) and (0.0 <= hi + atol)
                x = min(max(0.0, lo), hi)
                per.append((math.cos(x), math.sin(x)))
            trig[i] = tuple(_per_leg([p[n] for p in per]) for n in (0, 1))
        self.const_ok, self.const_trig = ok, trig
        b = np.array([[lim[i // 3, li, i % 3].tolist() for li in (0, 1)] for i in _VARYING])
        lo, hi = b[..., 0], b[..., 1]
        fast = (-np.pi < lo - atol) & (lo <= 0.0) & (0.0 <= hi) & (hi + atol < np.pi)
        self.by_angle = list(zip(*np.nonzero(~fast)))
        # lower edges (with the tolerance, exact) and upper edges, (2, 6, 2, 1) each
        self.lower = tuple(np.stack(x) for x in zip(_trig(lo - atol), _trig(lo)))
        self.upper = tuple(np.stack(x) for x in zip(_trig(hi + atol), _trig(hi)))
        self.bounds = np.moveaxis(b, -1, 0)[..., None]


def _is(x, value):
    """Whether ``x`` is the float constant ``value`` (not an array)."""
    return type(x) is float and x == value


def _trig(angles):
    """(cos, sin) of each angle (6, 2) as (6, 2, 1) arrays, by math.cos and math.sin."""
    c = [[math.cos(x) for x in row] for row in angles.tolist()]
    s = [[math.sin(x) for x in row] for row in angles.tolist()]
    return np.array(c)[..., None], np.array(s)[..., None]


def _settle_allocator():
    """Allocate and free one 16 MB array, once per process.

    A block's stacked arrays (100 kB to 1 MB each) are above glibc's initial 128 kB
    threshold for mapping memory, so each was mapped, faulted in page by page and given
    back: the page faults cost more than the arithmetic (blocks of 4096, 20^3: 5,100 faults
    and 2.8 us a sample; 30^3: 15,600 and 2.6 us). Freeing one mapped 16 MB block raises
    the threshold to 16 MB and the trim threshold to 32 MB, as glibc does after any such
    array (a 40^3 field frees several), so blocks reuse the heap: no fault, 0.7-0.9 us a
    sample. The
    cost is up to 32 MB of freed heap kept by the process instead of given back. Other
    allocators ignore it."""
    global _SETTLED
    if not _SETTLED:
        _SETTLED = True
        block = np.empty(1 << 21)  # 16 MB, never touched
        del block


_SETTLED = False

#: Plans by character and stance (content, not identity: a character can be edited).
_PLANS: dict = {}


def field_plan(character, stance, atol=1e-9):
    """The :class:`FieldPlan` of a character and a stance (cached), or None when the legs
    are not mirror images joint for joint."""
    skel = character.skeleton
    arrays = (skel.parents, skel.offsets, skel.limits, skel.masses, character._springs[0])
    feet = (x[s] for s in "lr" for x in (stance.ankle, stance.foot_rotation))
    key = (  # (_springs[0]: muscle_indices(), cached, the muscles are frozen)
        tuple(skel.index.items()),
        b"".join([a.tobytes() for a in (*arrays, *feet)]),
        float(character.foot_width),
        float(atol),
    )
    if key not in _PLANS:
        _settle_allocator()
        if len(_PLANS) >= 32:  # bounded: a notebook editing a character makes new keys
            _PLANS.clear()
        try:
            _PLANS[key] = FieldPlan(character, stance, atol)
        except Unpaired:
            _PLANS[key] = None
    return _PLANS[key]


def _unit_pair(x, y, out=(None, None)):
    """(cos, sin) of ``atan2(y, x)`` (NaN where x = y = 0: those rows are redone, see
    :func:`_exactly`), into ``out`` if given."""
    n = np.sqrt(x * x + y * y)
    return np.divide(x, n, out=out[0]), np.divide(y, n, out=out[1])


_NO_OUT = ([None] * 6, [None] * 6)  # numpy's out=None: a new array


def _two_bone(d, l1, l2, out=_NO_OUT):
    """:func:`jumplab.ik.two_bone_leg` on the hip-to-ankle vectors ``d`` (3, ...): (cos,
    sin) of the hip's pitch and roll and of the knee, and reachability. The cosines and
    sines go into ``out`` (rows 0, 4 and 5 of the stacked cos and sin, :func:`_legs`) if
    given."""
    d = np.asarray(d)
    c, s = out
    d0 = d[0]
    dd = d * d
    cos_q = (((dd[0] + dd[1]) + dd[2]) - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    reach = np.abs(cos_q) <= 1 + 1e-12  # -1 - 1e-12 <= cos_q <= 1 + 1e-12, exactly
    cq = _clip(cos_q, -1.0, 1.0, c[5])  # cos(arccos c) = c
    sq = np.sqrt((1.0 - cq) * (1.0 + cq), out=s[5])  # q in [0, pi]
    w = l1 + l2 * cq
    sr = _clip(d0 / w, -1.0, 1.0, s[4])  # sin(arcsin t) = t
    cr = np.sqrt((1.0 - sr) * (1.0 + sr), out=c[4])  # roll in [-pi/2, pi/2]
    # pitch = atan2(d2, d1) - atan2(-l2 sin q, -w cos roll): the difference's cos and sin
    y2, x2 = -l2 * sq, -(w * cr)
    pitch = _unit_pair(d[1] * x2 + d[2] * y2, d[2] * x2 - d[1] * y2, (c[0], s[0]))
    return pitch, (cr, sr), (cq, sq), reach


def _hip_knee(pitch, roll, q, out=None):
    """The hip's rotation (pitch, no yaw, roll) and its product with the knee's (pitch
    only): :func:`_matmul` of the two :func:`_euler` matrices, written out (the products by
    their constant 0 and 1 entries skipped as there, in the same order). The knee's nine
    entries go into ``out`` (9, ...) if given."""
    (ca, sa), (cc, sc), (cq, sq) = pitch, roll, q
    k = [None] * 9 if out is None else list(out)
    h3, h6 = np.multiply(ca, sc, out=k[3]), np.multiply(sa, sc, out=k[6])
    hip = [cc, -sc, 0.0, h3, ca * cc, -sa, h6, sa * cc, ca]
    # the knee's -sin q entries: x (-sq) + y = y - x sq and (-sc)(-sq) = sc sq, exactly
    knee = [
        cc if out is None else _copy(cc, out[0]),
        np.multiply(hip[1], cq, out=k[1]),
        np.multiply(sc, sq, out=k[2]),
        h3,
        _madd(hip[4], cq, hip[5], sq, k[4]),
        _msub(hip[5], cq, hip[4], sq, k[5]),
        h6,
        _madd(hip[7], cq, ca, sq, k[7]),
        _msub(ca, cq, hip[7], sq, k[8]),
    ]
    return hip, knee


def _shank(pitch, roll, q):
    """The entries 0, 3, 6, 7 and 8 of :func:`_hip_knee`'s knee (the others None): all
    that :func:`_ankle` reads with the feet's rotation the identity."""
    (ca, sa), (cc, sc), (cq, sq) = pitch, roll, q
    h7 = sa * cc
    return [cc, None, None, ca * sc, None, None, sa * sc, h7 * cq + ca * sq, ca * cq - h7 * sq]


def _madd(a, b, c, d, out):
    """``a * b + c * d`` (into ``out`` if given)."""
    t = np.multiply(a, b, out=out)
    t += c * d
    return t


def _msub(a, b, c, d, out):
    """``a * b - c * d`` (into ``out`` if given)."""
    t = np.multiply(a, b, out=out)
    t -= c * d
    return t


def _copy(x, out):
    np.copyto(out, x)
    return out


def _ankle(shank, foot, out=_NO_OUT):
    """:func:`jumplab.rotations.matrix_to_euler` of ``shank^T foot``: (cos, sin) of pitch,
    yaw and roll, into rows 1, 3 and 2 of ``out`` if given. (``foot`` None: the identity, and
    ``shank^T`` is the product.)"""
    c, s = out
    shank_t = [shank[3 * j + i] for i in range(3) for j in range(3)]
    r = shank_t if foot is None else _matmul(shank_t, foot)
    sy = _clip(r[2], -1.0, 1.0, s[3])
    yaw = (np.sqrt((1.0 - sy) * (1.0 + sy), out=c[3]), sy)
    return _unit_pair(r[8], -r[5], (c[1], s[1])), yaw, _unit_pair(r[0], -r[1], (c[2], s[2]))


#: Closer than this to a branch cut or to gimbal lock, an angle hangs on rounding: a pitch
#: or roll (atan2) near +-pi clips to one limit or to the other by the sign of a rounding
#: error, and the ankle's pitch and roll are undefined at 90 deg of yaw. Such samples
#: (out of reach, the knee folded or the leg sideways) are redone with the general path's
#: own arithmetic, so that they keep its answer.
_DEGENERATE = 1e-6


def _exactly(skel, pp, stance, side, rows, trig):
    """Replace, at ``rows``, the (cos, sin) ``trig`` (hip pitch, roll, knee, ankle pitch,
    yaw, roll) by those of the general path's angles (:func:`jumplab.sampling.solve_legs_analytic`)."""
    ix = skel.index
    h, k, a = (ix[f"{j}_{side}"] for j in ("hip", "knee", "ankle"))
    hip = np.stack([p[rows] for p in pp], -1) + skel.offsets[h]
    l1, l2 = np.linalg.norm(skel.offsets[k]), np.linalg.norm(skel.offsets[a])
    he, ke, _ = two_bone_leg(hip, stance.ankle[side], l1, l2)
    shank = euler_to_matrix(he) @ euler_to_matrix(ke)
    ae = matrix_to_euler(np.swapaxes(shank, -1, -2) @ stance.foot_rotation[side])
    for (c, s), e in zip(trig, (he[:, 0], he[:, 2], ke[:, 0], *ae.T)):
        c[rows], s[rows] = np.cos(e), np.sin(e)


def _legs(plan, pp):
    """(cos, sin) of the six varying Euler axes of both planted legs at once, unclipped, as
    (6, 2, N) arrays (rows in the order of ``_VARYING``; left, right), and reachability
    (2, N).

    Every operation acts element by element, so each leg gets the bits it gets alone; the
    results are written into the stacked arrays as they are made."""
    n = pp.shape[1]
    c, s = np.empty((6, 2, n)), np.empty((6, 2, n))
    d = plan.ankle - (pp[:, None, :] + plan.hip)  # hip to ankle, (3, 2, N)
    pitch, roll, q, reach = _two_bone(d, plan.l1, plan.l2, (c, s))
    shank = _shank(pitch, roll, q) if plan.foot is None else _hip_knee(pitch, roll, q)[1]
    _ankle(shank, plan.foot, (c, s))
    # NaN (no direction), an atan2 angle ~ +-pi (cos < 0, sin ~ 0) or cos yaw ~ 0
    cut = (c[:3] >= 0.0) | (np.abs(s[:3]) >= _DEGENERATE)  # hip pitch, ankle pitch, roll
    fine = (c[3] >= _DEGENERATE) & cut[0]
    fine &= cut[1]
    fine &= cut[2]
    if not fine.all():
        for li, side in enumerate("lr"):
            rows = np.flatnonzero(~fine[li])
            if rows.size:
                trig = [(c[i, li], s[i, li]) for i in _GENERAL]
                _exactly(plan.skel, pp, plan.stance, side, rows, trig)
    return c, s, reach


def _limits(plan, c, s):
    """Clip the six varying axes (c, s: (6, 2, N), in place) to the joint limits: (within
    them to ``atol``, (2, N); the nine clipped (cos, sin)).

    An angle x is compared with a limit e by the sign of sin(x - e) = cos e sin x - sin e
    cos x (limits around 0 within (-pi, pi), as joints have; at e = 0 this is the sign of
    sin x), taken as a comparison of the two products, which for floats is exactly the
    sign of their difference: no angle is computed. Other limits compare the angle.
    Clipping moves an angle onto a limit: its cosine and sine are the limit's. The three
    axes that are 0 (hip yaw, knee yaw and roll) were checked and clipped once, in the
    plan."""
    # [0]: outside the limit by more than atol, [1]: outside it (clipped), (6, 2, N) each
    lower = (plan.lower[0] * s < plan.lower[1] * c) & (s < 0.0)
    upper = (plan.upper[0] * s > plan.upper[1] * c) & (s >= 0.0)
    for i, li in plan.by_angle:  # limits far from 0: compare the angle itself
        x = np.arctan2(s[i, li], c[i, li])
        lo, hi = plan.bounds[:, i, li, 0]
        lower[0, i, li], upper[0, i, li] = ~(x >= lo - plan.atol), ~(x <= hi + plan.atol)
        lower[1, i, li], upper[1, i, li] = x < lo, x > hi
    ok = ~(lower[0] | upper[0]).any(0)
    if not plan.const_ok.all():  # a limit excludes 0 from hip yaw, knee yaw or roll
        ok &= plan.const_ok
    for edge, moved in ((plan.lower, lower[1]), (plan.upper, upper[1])):
        np.copyto(c, edge[0][1], where=moved)  # (fields always clip some: no any() first)
        np.copyto(s, edge[1][1], where=moved)
    trig = list(plan.const_trig)
    for n, i in enumerate(plan.varying):
        trig[i] = (c[n], s[n])
    return ok, trig


def _world(plan, trig):
    """World rotations of the clipped hip, knee and ankle: lists of 9, or arrays (3, 3, 2,
    N) of columns (``[k]`` is column k, contiguous: what :func:`field_body._turn` reads).
    The ankle's product has no constant entry, so it is one stacked product, summed in the
    same order as :func:`_dot`, of the ankle's columns ``plan.ankle_cols`` (what the joints
    below the ankle turn: the others are left unset)."""
    if plan.flat:
        k = np.empty((3, 3, *trig[0][0].shape))  # columns
        hip, _ = _hip_knee(trig[0], trig[2], trig[3], [k[i % 3, i // 3] for i in range(9)])
    else:  # a limit keeps a yaw or roll off 0
        hip = _euler(*trig[0], *trig[1], *trig[2])
        knee = _matmul(hip, _euler(*trig[3], *trig[4], *trig[5]))
        if any(type(x) is float for x in knee):
            ank = _euler(*trig[6], *trig[7], *trig[8])
            return {"hip": hip, "knee": knee, "ankle": _matmul(knee, ank)}
        k = np.array(knee).reshape(3, 3, *knee[0].shape).transpose(1, 0, 2, 3).copy()
    j = plan.ankle_cols
    ank = _euler(*trig[6], *trig[7], *trig[8], range(3)[j])
    a = k.transpose(1, 0, 2, 3)  # rows
    b = np.array([ank[3 * i : 3 * i + 3][j] for i in range(3)])
    w = np.empty_like(k)  # columns
    wj = np.multiply(a[:, 0, None], b[0], out=w.transpose(1, 0, 2, 3)[:, j])
    wj += a[:, 1, None] * b[1]  # row i: sum over k of a[i, k] b[k, j]
    wj += a[:, 2, None] * b[2]
    return {"hip": hip, "knee": k, "ankle": w}


def field_measures(character, pelvis, stance, atol=1e-9):
    """Bone angles' cosines, balance and feasibility of a block of planted-feet samples.

    Parameters
    ----------
    character : Character
    pelvis : ndarray, (N, 3)
        Pelvis positions, m.
    stance : LegStance
        The planted feet.
    atol : float
        Joint-limit tolerance, rad (as :func:`jumplab.sampling.solve_legs_analytic`).

    Returns
    -------
    cosines : ndarray, (M, N)
        cos of the bone angle at every muscle (:meth:`Character.muscle_angles`).
    balance_error : ndarray, (N, 2)
        m.
    inside : ndarray of bool, (N,)
    feasible : ndarray of bool, (N,)
    """
    plan = field_plan(character, stance, atol)
    if plan is None:
        return _general(character, pelvis, stance, atol)
    pp = np.ascontiguousarray(np.asarray(pelvis, dtype=float).reshape(-1, 3).T)
    with np.errstate(divide="ignore", invalid="ignore"):  # degenerate rows are redone
        c, s, reach = _legs(plan, pp)
        ok, trig = _limits(plan, c, s)
        feasible = (reach & ok).all(0)
        pos = body_positions(plan.body, pp, _world(plan, trig))
        err, inside = balance(plan.body, pp, pos)
        return muscle_cosines(plan.body, pp, pos), err, inside, feasible


def _general(character, pelvis, stance, atol):
    """field_measures by the general path (legs that are not mirror images)."""
    from .sampling import solve_legs_analytic  # sampling imports this module

    _, pos, _, _, feasible = solve_legs_analytic(character, pelvis, stance, atol)
    bal = character_balance(character, pos)
    return np.cos(character.muscle_angles(pos)).T, bal["error"], bal["inside"], feasible
