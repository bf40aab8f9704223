"""The body of the sample field's fused pass (thesis section 3.6.1): joint positions, the
centre of mass, the support polygon and the muscles' bone angles, both legs at once.

:mod:`jumplab.field_kernel` hands over the world rotations of the clipped hips, knees and
ankles, as (2, N) arrays with the left leg first. Every joint below a hip is a *group*,
the left joint and its mirror image (``knee_l``, ``knee_r``) computed together as one
(3, 2, N) array; every other joint is the pelvis plus a constant. The formulas and their
order of summation are those of :meth:`Skeleton.forward_kinematics`,
:meth:`Character.muscle_angles` and :func:`jumplab.balance.character_balance` as the
general path evaluates them; each leg is summed on its own, so mirror-image legs cancel
exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .field_algebra import _clip, _dot

__all__ = ["BodyPlan", "Unpaired", "body_positions", "balance", "muscle_cosines"]

_SIDES = ("l", "r")


class Unpaired(Exception):
    """The legs are not mirror images joint for joint (the general path measures them)."""


def _per_leg(values):
    """A float when both legs have the same value (its products by 0 and 1 are skipped),
    else a (2, 1) array."""
    v = [float(x) for x in values]
    return v[0] if v[0] == v[1] else np.array(v)[:, None]


@dataclass
class _Group:
    joints: tuple  # (left, right) joint indices
    parent: int | None  # group of the parents, or None: both parents are fixed
    fixed_parent: np.ndarray | None  # (3, 2, 1) their offsets from the pelvis, m
    rot: str  # "hip", "knee" or "ankle": whose world rotation turns the offset
    offset: list  # 3 components (_per_leg), m
    mass: object  # _per_leg, kg; None where both are 0 (skipped, as the CoM skips them)


class BodyPlan:
    """Per-character constants of the body part (built once, see :func:`field_plan`).

    Raises :class:`Unpaired` when a joint below one hip has no mirror image below the other.
    """

    def __init__(self, character, legs):
        skel = character.skeleton
        role = {
            legs[r][li]: (n, li) for r, n in enumerate(("hip", "knee", "ankle")) for li in (0, 1)
        }
        src, self.fixed, rotated = {0: None}, {0: np.zeros(3)}, []
        for j in range(1, len(skel)):
            p = int(skel.parents[j])
            if src[p] is None:
                self.fixed[j] = self.fixed[p] + skel.offsets[j]
            else:
                rotated.append((j, p, src[p]))
            src[j] = role.get(j, src[p])
        self.groups, self.column = self._pair(skel, rotated)
        #: the columns of each rotation that turn an offset (the others are not needed)
        self.columns = {
            r: {k for g in self.groups if g.rot == r for k in range(3) if not _is_zero(g.offset[k])}
            for r in ("hip", "knee", "ankle")
        }
        m = [float(v) for v in skel.masses]
        self.m_fixed = sum(m[j] for j in self.fixed)
        self.f_fixed = np.array(
            [[sum(m[j] * float(f[i]) for j, f in self.fixed.items())] for i in (0, 2)]
        )
        self.m_total = sum(m)
        firsts = [
            min((r[0] for r in rotated if r[2][1] == li and m[r[0]] != 0.0), default=None)
            for li in (0, 1)
        ]
        self.leg_order = sorted(
            (li for li in (0, 1) if firsts[li] is not None), key=lambda li: firsts[li]
        )
        self._muscles(character)
        ix = skel.index
        self.toe, self.heel = (self._group_of(ix, name) for name in ("toe", "heel"))
        self.half = 0.5 * float(character.foot_width)

    def _pair(self, skel, rotated):
        """Groups of (left, right) rotated joints, in the order forward kinematics visits them."""
        left = [r for r in rotated if r[2][1] == 0]
        right = [r for r in rotated if r[2][1] == 1]
        if len(left) != len(right):
            raise Unpaired
        groups, column = [], {}
        for g, ((jl, pl, sl), (jr, pr, sr)) in enumerate(zip(left, right)):
            if sl[0] != sr[0] or (column.get(pl, (None,))[0] != column.get(pr, (None, 1))[0]):
                raise Unpaired
            parent = column[pl][0] if pl in column else None
            fixed = (
                None
                if parent is not None
                else np.stack([self.fixed[pl], self.fixed[pr]], 1)[..., None]
            )
            o = [_per_leg(skel.offsets[[jl, jr], i]) for i in range(3)]
            mass = _per_leg(skel.masses[[jl, jr]])
            mass = None if type(mass) is float and mass == 0.0 else mass
            groups.append(_Group((jl, jr), parent, fixed, sl[0], o, mass))
            column[jl], column[jr] = (g, 0), (g, 1)
        return groups, column

    def _group_of(self, ix, name):
        g = [self.column.get(ix[f"{name}_{s}"], (None, s)) for s in _SIDES]
        if g[0][0] is None or g[0][0] != g[1][0] or (g[0][1], g[1][1]) != (0, 1):
            raise Unpaired
        return g[0][0]

    def _muscles(self, character):
        """Columns of each muscle's joints in the position table, and the constant vectors."""
        fixed_used = sorted(
            {int(j) for j in np.ravel(character.muscle_indices()) if int(j) in self.fixed}
        )
        col = {j: n for n, j in enumerate(fixed_used)}
        for j, (g, li) in self.column.items():
            col[j] = len(fixed_used) + 2 * g + li
        self.fixed_used = np.array([self.fixed[j] for j in fixed_used]).T.reshape(3, -1, 1)
        idx = np.array(character.muscle_indices(), dtype=int).reshape(-1, 3)
        self.c, self.a, self.b = ([col[int(j)] for j in idx[:, n]] for n in range(3))
        self.const = []  # (which vector, muscle rows, values (3, rows, 1)) of fixed-to-fixed vectors
        for which, ends in (("u", 1), ("v", 2)):
            rows = [
                m
                for m, r in enumerate(idx)
                if int(r[0]) in self.fixed and int(r[ends]) in self.fixed
            ]
            if rows:
                vals = np.array(
                    [self.fixed[int(idx[m, ends])] - self.fixed[int(idx[m, 0])] for m in rows]
                )
                self.const.append((which, rows, vals.T[..., None]))
        self.pairs = self._pairs(idx, (self.c, self.a, self.b))

    def _pairs(self, idx, cols):
        """Muscle m and m + M/2 as a (left, right) pair whose three joints are adjacent
        columns of the position table: [(centre, proximal, distal first column, constant
        u or None, constant v or None)], or None (then the table is gathered by column)."""
        h, pairs = len(idx) // 2, []
        const = {(w, m): vals[:, n] for w, rows, vals in self.const for n, m in enumerate(rows)}
        for m in range(h):
            if len(idx) != 2 * h or any(col[m + h] != col[m] + 1 for col in cols):
                return None
            ends = []
            for w in "uv":
                got = [const.get((w, m + r)) for r in (0, h)]
                if (got[0] is None) != (got[1] is None):
                    return None
                ends.append(None if got[0] is None else np.stack(got, 1))  # (3, 2, 1)
            pairs.append((*(col[m] for col in cols), *ends))
        return pairs


def _is_zero(x):
    return type(x) is float and x == 0.0


def _turn(rot, o, memo):
    """``rot @ o`` for an offset ``o`` (3 components): (3, 2, N), or None if it is 0.

    ``rot`` is (3, 3, 2, N), column by column, or a list of 9 (row by row). The products
    by zero components of ``o`` are skipped and the others summed in order, as
    :func:`_dot` does; a column of ``rot`` with a constant entry goes through :func:`_dot`
    itself. ``memo`` keeps the products of a column by a float (the joints below the
    ankle share their offsets' y)."""
    t = None
    for k in range(3):
        if _is_zero(o[k]):
            continue
        if type(o[k]) is float and (id(rot), k, o[k]) in memo:
            p = memo[id(rot), k, o[k]]
            t = p if t is None else t + p
            continue
        if isinstance(rot, np.ndarray):  # columns first
            col = rot[k]
        elif all(type(x) is not float for x in rot[k::3]):
            col = np.array(rot[k::3])
        else:
            rows = [_dot(rot[3 * i : 3 * i + 3], o) for i in range(3)]
            shape = np.broadcast_shapes(*(np.shape(r) for r in rows))
            return np.array([np.broadcast_to(r, shape) for r in rows])
        p = col * o[k]
        if type(o[k]) is float:
            memo[id(rot), k, o[k]] = p
        t = p if t is None else t + p
    return t


def body_positions(plan, pp, world):
    """Positions of every group's joints, (3, 2, N) each, m.

    ``pp`` is the pelvis (3, N); ``world`` the world rotations {"hip", "knee", "ankle"}."""
    pos, memo = [], {}
    for g in plan.groups:
        base = pp[:, None, :] + g.fixed_parent if g.parent is None else pos[g.parent]
        t = _turn(world[g.rot], g.offset, memo)
        pos.append(base if t is None else base + t)
    return pos


def _com_xz(plan, pp, pos):
    """x and z of the centre of mass, (2, N): the fixed joints, then each leg on its own."""
    s = plan.m_fixed * pp[::2] + plan.f_fixed
    legs = None
    for g, p in zip(plan.groups, pos):
        if g.mass is not None:
            t = g.mass * p[::2]
            legs = t if legs is None else legs + t
    for li in plan.leg_order:
        s = s + legs[:, li]
    return s / plan.m_total


def muscle_cosines(plan, pp, pos):
    """cos of the bone angle at every muscle (``u.v / (|u| |v|)``, in [-1, 1]), (M, N)."""
    table = np.concatenate([pp[:, None, :] + plan.fixed_used, *pos], axis=1)
    if plan.pairs is None:
        return _cosines(*_gathered(plan, table))
    n, k = table.shape[-1], len(plan.pairs)
    u, v = np.empty((3, k, 2, n)), np.empty((3, k, 2, n))
    for p, (c, a, b, const_u, const_v) in enumerate(plan.pairs):
        centre = table[:, c : c + 2]
        for vec, end, const in ((u, a, const_u), (v, b, const_v)):
            if const is None:
                np.subtract(table[:, end : end + 2], centre, out=vec[:, p])
            else:
                vec[:, p] = const
    out = np.empty((2, k, n))  # left muscles, then right: the character's order
    _cosines(u, v, out.transpose(1, 0, 2))
    return out.reshape(2 * k, n)


def _gathered(plan, table):
    """Each muscle's u and v (3, M, N), gathered from the table column by column."""
    centre = table[:, plan.c]
    vec = {"u": table[:, plan.a] - centre, "v": table[:, plan.b] - centre}
    for which, rows, vals in plan.const:
        vec[which][:, rows] = vals
    return vec["u"], vec["v"]


def _cosines(u, v, out=None):
    uv, uu, vv = ((x[0] * y[0] + x[1] * y[1]) + x[2] * y[2] for x, y in ((u, v), (u, u), (v, v)))
    return _clip(uv / np.sqrt(uu * vv), -1.0, 1.0, out)


def _outward(toe, heel, mid):
    """balance.support_polygon's outward side vector (x, z) of each foot, (2, 2, N).

    The side is cross(up, toe - heel) = (d_z, -d_x) with d = toe - heel, y dropped (a
    negation is exact, so this is the old (toe_z - heel_z, heel_x - toe_x) bit for bit)."""
    d = toe - heel
    sq = d * d
    n = np.sqrt(sq[1] + sq[0])  # (d_z^2 + d_x^2 in the old order)
    u = d[0] / n, d[1] / n
    gap = mid - mid[:, ::-1]  # from the other foot's middle to this one's
    away = u[1] * gap[0] - u[0] * gap[1]
    sign = np.where(away < 0.0, -1.0, 1.0)  # np.sign with 0 -> 1
    # (d_z, -d_x) / |d| times the sign: the old product by sign * (1, -1), exact for +-1
    out = np.empty_like(d)
    np.multiply(u[1], sign, out=out[0])
    np.multiply(u[0], -sign, out=out[1])
    return out


def balance(plan, pp, pos):
    """character_balance's ``error`` (N, 2) and ``inside`` (N,) from the joint positions."""
    com = _com_xz(plan, pp, pos)
    toe, heel = pos[plan.toe][::2], pos[plan.heel][::2]  # (x z, left right, N)
    side = plan.half * _outward(toe, heel, 0.5 * (toe + heel))
    # corners: left toe, right toe, right heel, left heel, and the first again (so that
    # the next corners are a view)
    ring = np.empty((2, 5, pp.shape[1]))
    np.add(toe, side, out=ring[:, :2])
    np.add(heel[:, ::-1], side[:, ::-1], out=ring[:, 2:4])
    ring[:, 4] = ring[:, 0]
    xz, nxt = ring[:, :4], ring[:, 1:]
    cross = xz[0] * nxt[1] - nxt[0] * xz[1]
    area = 0.5 * (((cross[0] + cross[1]) + cross[2]) + cross[3])
    moment = np.empty_like(com)
    for i in (0, 1):  # row by row: contiguous operands
        t = (xz[i] + nxt[i]) * cross
        np.add((t[0] + t[1]) + t[2], t[3], out=moment[i])
    degenerate = np.abs(area) < 1e-15
    if degenerate.any():
        mean = (((xz[:, 0] + xz[:, 1]) + xz[:, 2]) + xz[:, 3]) / 4
        centre = np.where(degenerate, mean, moment / (6 * np.where(degenerate, 1.0, area)))
    else:
        centre = moment / (6 * area)
    err = np.empty((pp.shape[1], 2))
    np.subtract(com, centre, out=err.T)
    return err, _inside(com, ring)


def _inside(com, ring):
    """balance.inside_polygon (even-odd crossings) of the CoM in the quad ``ring`` (2, 5,
    N; the first corner again last)."""
    px, pz = com
    x0, z0 = ring[:, :4]
    # where z1 == z0 the edge is not crossed whatever x_cross is (inf or NaN here)
    x_cross = x0 + (pz - z0) * (ring[0, 1:] - x0) / (ring[1, 1:] - z0)
    above = ring[1] > pz
    return np.logical_xor.reduce((above[:4] != above[1:]) & (px < x_cross), axis=0)
