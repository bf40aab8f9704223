"""The in-air rotation's RK4 step for a few trajectories, compiled (issue 14).

:func:`rk4_rows` is the one-row float loop of :func:`.inair._stepper` (:func:`.inair._rk4_row`
with :func:`.flight.rate`, then the normalization): the planner's secant trials fly pairs of
trajectories for hundreds of sub-steps each, four rate evaluations per sub-step. The same
operations in the same order as the Python floats, so the same bits
(``tests/test_dynamics_speed.py``).
"""

from __future__ import annotations

import math

import numpy as np

from .flight import CLEARANCE
from .jit import njit

__all__ = ["rk4_rows", "fly_rows", "stepper", "probe_ground", "ground_probe"]


@njit
def _lane3(a0, a1, a2, b0, b1, b2):
    """``np.einsum`` of two contiguous 3-vectors: its two SIMD lanes (:func:`.balance_nb._dot`)."""
    return 0.0 + ((a2 * b2 + (a0 * b0 + 0.0)) + (a1 * b1 + 0.0))


@njit
def _rate(q, inv, ang, rel, out, table=False):
    """:func:`.flight.rate` of one quaternion ``q`` (4,) into ``out`` (4,): ``inv`` (9,) the
    body-frame inverse inertia, ``ang`` (3,) the angular momentum, ``rel`` (3,) the shape's
    own momentum. ``table``: as the batched :func:`.flight._qdot` adds instead (einsum's
    lanes for its contiguous products, its tables' order for the rate)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    r0, r1, r2 = 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)
    r3, r4, r5 = 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)
    r6, r7, r8 = 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)
    lx, ly, lz = ang[0], ang[1], ang[2]
    bx = r0 * lx + r3 * ly + r6 * lz - rel[0]
    by = r1 * lx + r4 * ly + r7 * lz - rel[1]
    bz = r2 * lx + r5 * ly + r8 * lz - rel[2]
    if table:
        cx = _lane3(inv[0], inv[1], inv[2], bx, by, bz)
        cy = _lane3(inv[3], inv[4], inv[5], bx, by, bz)
        cz = _lane3(inv[6], inv[7], inv[8], bx, by, bz)
        wx, wy = _lane3(r0, r1, r2, cx, cy, cz), _lane3(r3, r4, r5, cx, cy, cz)
        wz = _lane3(r6, r7, r8, cx, cy, cz)
        out[0] = 0.5 * -(wx * x + wy * y + wz * z)
        out[1] = 0.5 * ((wx * w + wy * z) - wz * y)
        out[2] = 0.5 * ((wy * w - wx * z) + wz * x)
        out[3] = 0.5 * ((wx * y - wy * x) + wz * w)
        return
    cx = inv[0] * bx + inv[1] * by + inv[2] * bz
    cy = inv[3] * bx + inv[4] * by + inv[5] * bz
    cz = inv[6] * bx + inv[7] * by + inv[8] * bz
    wx = r0 * cx + r1 * cy + r2 * cz
    wy = r3 * cx + r4 * cy + r5 * cz
    wz = r6 * cx + r7 * cy + r8 * cz
    out[0] = 0.5 * -(wx * x + wy * y + wz * z)
    out[1] = 0.5 * (w * wx + (wy * z - wz * y))
    out[2] = 0.5 * (w * wy + (wz * x - wx * z))
    out[3] = 0.5 * (w * wz + (wx * y - wy * x))


@njit
def _rk4_row(q, inv, rel, ang, dt, j, table, out, a, b, c, d, s):
    """:func:`rk4_rows` of one quaternion ``q`` (4,) into ``out`` (4,) (``inv`` (T, 9),
    ``rel`` (T, 3) its stages' states; ``a`` ... ``s`` (4,) scratch)."""
    _rate(q, inv[j], ang, rel[j], a, table)
    for i in range(4):
        s[i] = q[i] + 0.5 * dt * a[i]
    _rate(s, inv[j + 1], ang, rel[j + 1], b, table)
    for i in range(4):
        s[i] = q[i] + 0.5 * dt * b[i]
    _rate(s, inv[j + 1], ang, rel[j + 1], c, table)
    for i in range(4):
        s[i] = q[i] + dt * c[i]
    _rate(s, inv[j + 2], ang, rel[j + 2], d, table)
    norm = 0.0
    for i in range(4):
        out[i] = q[i] + dt * (a[i] + 2 * b[i] + 2 * c[i] + d[i]) / 6
        norm += out[i] * out[i]
    norm = math.sqrt(norm)
    for i in range(4):
        out[i] = out[i] / norm


@njit
def rk4_rows(q, inv, rel, ang, dt, j, table=False):
    """One RK4 step of ``dt`` s of K quaternions ``q`` (K, 4) from the chunk's time ``j``:
    the stages' inverse inertias ``inv`` (K, T, 9) and own momenta ``rel`` (K, T, 3) at
    ``j``, ``j + 1`` (twice) and ``j + 2``; ``ang`` (3,). Unit quaternions (K, 4).
    ``table``: the rates as the batched :func:`.inair._rk4` adds them (:func:`_rate`)."""
    out = np.empty_like(q)
    a, b, c, d, s = np.empty(4), np.empty(4), np.empty(4), np.empty(4), np.empty(4)
    for r in range(q.shape[0]):
        _rk4_row(q[r], inv[r], rel[r], ang, dt, j, table, out[r], a, b, c, d, s)
    return out


@njit
def _heights(q, rise, r, limits, armed, d):
    """The heights ``d`` (P,) over the ground of a body's points at orientation ``q`` (4,)
    (``rise`` the CoM's height, ``r`` (P, 3) the points' offsets, as
    :func:`.inair._distance` over flat ground): whether one touches (:func:`.inair._touches`
    with the points ``armed``) and the gap (:func:`.flight._gap`)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    m3, m4, m5 = 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)
    ground, clearance = limits
    touch, gap = False, np.inf
    for j in range(r.shape[0]):
        d[j] = rise + _lane3(m3, m4, m5, r[j, 0], r[j, 1], r[j, 2]) - ground
        touch |= (armed[j] and d[j] <= 0) or d[j] < -clearance
        gap = min(gap, d[j] if armed[j] else d[j] + clearance)
    return touch, gap


@njit
def fly_rows(qc, inv, rel, ang, dt, r, rise, clear, flying, armed, gap, limits, rec, table, hit):
    """The sub-steps of :func:`.inair._chunk` for its rows over flat ground: the rotation
    (:func:`rk4_rows`), then the heights over the ground (``rise`` (m,) the CoM's height at
    each sub-step's end, ``r`` (K, m, P, 3) the points' offsets then; ``limits`` = (the
    ground's height, :data:`.flight.CLEARANCE`)) of the rows near it (``clear`` (m, K) the
    CoM's clearance less the reach) and their arming and gaps. Updates ``qc``, ``armed``,
    ``gap`` in place and writes each sub-step's orientations into ``rec`` (m, K, 4). A row
    that touches stops ``flying`` with its state at its sub-step's start (``qc``,
    ``armed``, ``gap``: the numpy touch-down starts from them) and ``hit`` (K, 2) = its
    sub-step and its gap at the sub-step's end. ``table``: the rotation as the batched
    :func:`.inair._rk4` steps it (more than :data:`.inair.SCALAR_ROWS` rows)."""
    k, p = armed.shape
    clearance = limits[1]
    d = np.empty(p)
    for i in range(clear.shape[0]):
        q_new = rk4_rows(qc, inv, rel, ang, dt, 2 * i, table)
        for row in range(k):
            if hit[row, 0] >= 0:
                continue  # touched down in this chunk: kept as it was then
            if not (flying[row] and clear[i, row] <= clearance):
                armed[row, :] = True
                gap[row] = clear[i, row]
            else:
                touch, end = _heights(q_new[row], rise[i], r[row, i], limits, armed[row], d)
                if touch:
                    hit[row, 0], hit[row, 1], flying[row] = i, end, False
                    continue
                g = np.inf
                for j in range(p):
                    armed[row, j] |= d[j] > clearance
                    g = min(g, d[j] if armed[row, j] else d[j] + clearance)
                gap[row] = g
            if flying[row]:
                qc[row] = q_new[row]
        rec[i] = qc


@njit
def probe_ground(q0, inv, rel, ang, dt, t, fall, r, armed, limits):
    """The probe of :func:`.inair._touchdown` over flat ground for still shapes: each row's
    orientation ``dt`` (K,) s after ``q0`` (K, 4) (:func:`rk4_rows` of its own step, the
    batched rates: ``inv`` (K, 3, 9), ``rel`` (K, 3, 3) the shape's constant state),
    its CoM's height at ``t`` (K,) s after take-off (``fall`` = the take-off height,
    vertical velocity and half gravity, as :func:`.inair._parabola` adds them) and its
    points' heights (``r`` (K, P, 3)): whether one touches, the gap (K,) each and the
    orientations (K, 4)."""
    k = q0.shape[0]
    touch, gap, q = np.empty(k, dtype=np.bool_), np.empty(k), np.empty((k, 4))
    d = np.empty(r.shape[1])
    a, b, c, e, s = np.empty(4), np.empty(4), np.empty(4), np.empty(4), np.empty(4)
    y0, vy, half = fall
    for row in range(k):
        _rk4_row(q0[row], inv[row], rel[row], ang, dt[row], 0, True, q[row], a, b, c, e, s)
        rise = y0 + vy * t[row] + half * t[row] * t[row]
        touch[row], gap[row] = _heights(q[row], rise, r[row], limits, armed[row], d)
    return touch, gap, q


def stepper(rows, s, chunk, q, steps, scalar_rows):
    """``fast()``: :func:`fly_rows` of the ``rows`` of an :func:`.inair._chunk` over flat
    ground (their shape states ``s``; ``chunk`` = angular momentum kg m^2/s, sub-step s, the
    CoM's heights at the sub-steps' ends m, the clearances (m, K) m, the ground's height m):
    the rows' touch-downs (K, 2) (sub-step, or -1: still flying; the gap at its end, m).
    With ``steps`` (a list: the flight records) the orientations are appended to it, each
    with ``q`` (all rows' orientations, the chunk's ``rows.live`` updated). More than
    ``scalar_rows`` rows step as the batched :func:`.inair._rk4` does."""
    ang, h, rise, clear, ground = chunk
    k, n = s.inertia.shape[:2]
    one = s.inertia.strides[1] == 0  # one state repeated (a still shape): inverted once
    inv = np.linalg.inv(s.inertia[:, :1] if one else s.inertia).reshape(k, -1, 9)
    inv = np.ascontiguousarray(np.repeat(inv, n, axis=1) if one else inv)
    rel, ang = np.ascontiguousarray(s.h), np.array(ang, dtype=float)
    r = np.require(s.r[:, 2::2], requirements=["C", "W"])  # one signature: C, writable
    rise = np.ascontiguousarray(rise)
    rec, limits = np.empty((len(clear), k, 4)), (float(ground), CLEARANCE)

    def fast():
        hit = np.full((k, 2), -1.0)
        args = (rows.qc, inv, rel, ang, h, r, rise, clear, rows.flying, rows.armed, rows.gap)
        fly_rows(*args, limits, rec, k > scalar_rows, hit)
        if steps is not None:  # all rows' orientations after each sub-step
            block = np.repeat(q[None], len(clear), axis=0)
            block[:, rows.live] = rec
            steps.extend(block)
        return hit

    return fast


def ground_probe(held, ang, q0, t0, armed, fall, ground):
    """``probe(dt)`` of :func:`.inair._touchdown` over flat ground for rows whose shapes are
    still (``held``, their :func:`.inair._shape_state` at one time), compiled
    (:func:`probe_ground`): (touching (K,), gap (K,) m) ``dt`` (K,) s after the
    orientations ``q0`` (K, 4) at ``t0`` (K,) s; ``armed`` (K, P); ``fall`` the take-off
    CoM's height m, vertical velocity m/s and half gravity m/s^2; ``ground`` m. The
    orientations of its last call are ``probe.q`` (K, 4)."""
    k = len(q0)
    inv = np.linalg.inv(held.inertia).reshape(k, 1, 9)
    inv, rel = (np.ascontiguousarray(np.repeat(a, 3, axis=1)) for a in (inv, held.h))
    r = np.require(held.r[:, 0], requirements=["C", "W"])  # one signature: C, writable
    q0, ang = np.ascontiguousarray(q0, dtype=float), np.array(ang, dtype=float)
    args = (np.ascontiguousarray(armed), (float(ground), CLEARANCE))
    fall = tuple(float(f) for f in fall)

    def probe(dt):
        dt = np.ascontiguousarray(dt, dtype=float)
        touch, gap, probe.q = probe_ground(q0, inv, rel, ang, dt, t0 + dt, fall, r, *args)
        return touch, gap

    return probe


@njit
def _euler_matrix(a, b, c):
    """:func:`jumplab.rotations.euler_to_matrix` of one joint's angles (the same products)."""
    ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
    cc, sc = math.cos(c), math.sin(c)
    r = np.empty((3, 3))
    r[0, 0], r[0, 1], r[0, 2] = cb * cc, -cb * sc, sb
    r[1, 0], r[1, 1], r[1, 2] = sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb
    r[2, 0], r[2, 1], r[2, 2] = -ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb
    return r


@njit
def central_poses(start, step, rate, w, braked, eps):
    """The poses ``eps`` s ahead of and behind :meth:`.shape.Shape.at` along its rates,
    (2, K, N, J, 3) rad, as :func:`.inair._shape_state` adds them: ``start`` (J, 3),
    ``step`` (K, J, 3), ``rate`` (J, 3) the shape's (:meth:`.shape.Shape.weights`), ``w``
    (4, K, N) the quintic's ``H``, ``H'`` and the launch term's ``T_b B`` and rate (added
    only where ``braked``)."""
    k, n, nj = w.shape[1], w.shape[2], start.shape[0]
    out = np.empty((2, k, n, nj, 3))
    for r in range(k):
        for i in range(n):
            h, dh, b, db = w[0, r, i], w[1, r, i], w[2, r, i], w[3, r, i]
            for j in range(nj):
                for a in range(3):
                    e, de = start[j, a] + step[r, j, a] * h, step[r, j, a] * dh
                    if braked:
                        e, de = e + rate[j, a] * b, de + rate[j, a] * db
                    out[0, r, i, j, a], out[1, r, i, j, a] = e + eps * de, e - eps * de
    return out


@njit
def _mean(x, m, msum, out):
    """``np.einsum("ja,j->a", x, m) / msum`` of the point masses' rows of ``x`` (J, 3)
    into ``out`` (3,) (einsum adds them in order here)."""
    for a in range(3):
        acc = 0.0
        for j in range(m.shape[0]):
            acc += x[j, a] * m[j]
        out[a] = acc / msum


@njit
def _about_com(r, dr, m, inertia, h):
    """The inertia ``inertia`` (3, 3) and relative momentum ``h`` (3,) of the point masses
    ``m`` (J,) at offsets ``r`` (P, 3) from their CoM moving at ``dr`` (P, 3), as
    :func:`.inair_ref.reference_state`'s einsums add them (in order)."""
    rr = 0.0
    h[:] = 0.0
    for j in range(m.shape[0]):
        u, v = r[j], dr[j]
        for a in range(3):
            rr += u[a] * u[a] * m[j]
        h[0] += (u[1] * v[2] - u[2] * v[1]) * m[j]
        h[1] += (u[2] * v[0] - u[0] * v[2]) * m[j]
        h[2] += (u[0] * v[1] - u[1] * v[0]) * m[j]
    for a in range(3):
        for b in range(3):
            acc = 0.0
            for j in range(m.shape[0]):
                acc += r[j, a] * r[j, b] * m[j]
            inertia[a, b] = (rr - acc) if a == b else (0.0 - acc)  # rr 1 - acc, rr 0 - acc


@njit
def mass_state(ahead, behind, m, msum, eps2):
    """The tail of :func:`.inair._shape_state` for its points a central difference ahead
    of and behind the poses (N, P, 3) (the first ``len(m)`` the point masses ``m`` (J,),
    kg, ``msum`` their sum): the offsets from the CoM and their rates (N, P, 3), the
    inertias about the CoM (N, 3, 3) and the momenta of the relative motion (N, 3), with
    numpy's operations in its order (``eps2`` the difference's span, s)."""
    n, p = ahead.shape[0], ahead.shape[1]
    r, dr = np.empty((n, p, 3)), np.empty((n, p, 3))
    inertia, h = np.empty((n, 3, 3)), np.empty((n, 3))
    x, dx, c, dc = np.empty((p, 3)), np.empty((p, 3)), np.empty(3), np.empty(3)
    for i in range(n):
        for j in range(p):
            for a in range(3):
                x[j, a] = 0.5 * (ahead[i, j, a] + behind[i, j, a])
                dx[j, a] = (ahead[i, j, a] - behind[i, j, a]) / eps2
        _mean(x, m, msum, c)
        _mean(dx, m, msum, dc)
        for j in range(p):
            for a in range(3):
                r[i, j, a], dr[i, j, a] = x[j, a] - c[a], dx[j, a] - dc[a]
        _about_com(r[i], dr[i], m, inertia[i], h[i])
    return r, dr, inertia, h


def _fused():
    """LLVM's ``fma`` as a numba intrinsic: ``a b + c`` rounded once (the CPU's fused
    multiply-add, or the C library's where it has none). Made at the first use (importing
    numba costs a process some 130 MB, :mod:`.jit`)."""
    from llvmlite import ir
    from numba import types
    from numba.extending import intrinsic

    def codegen(context, builder, signature, args):
        f64 = ir.DoubleType()
        fnty = ir.FunctionType(f64, [f64, f64, f64])
        return builder.call(builder.module.declare_intrinsic("llvm.fma", [f64], fnty), args)

    def fma(typingctx, a, b, c):
        return types.float64(a, b, c), codegen

    return intrinsic(fma)


#: :func:`_fused`, set by :func:`points` before :func:`frame_points` compiles.
_fma = None


@njit
def _matmul(a, b, out):
    """``out = a @ b`` of 3x3 matrices as OpenBLAS's ``dgemm`` adds them (fused, k = 0, 1, 2)."""
    for i in range(3):
        for j in range(3):
            out[i, j] = _fma(a[i, 2], b[2, j], _fma(a[i, 1], b[1, j], a[i, 0] * b[0, j]))


@njit
def _matvec(a, v, p, out):
    """``out = p + a @ v`` (3x3, 3) with the product as OpenBLAS's ``dgemv`` adds it."""
    for i in range(3):
        out[i] = p[i] + _fma(a[i, 2], v[2], _fma(a[i, 0], v[0], a[i, 1] * v[1]))


@njit
def frame_points(e, vary, parents, offsets, feet, half):
    """:func:`.inair._points` of N poses ``e`` (N, J, 3): the root-frame forward kinematics
    (root at the origin, unrotated; the 3x3 products added as numpy's ``@`` does, by
    OpenBLAS: :func:`_matmul`, :func:`_matvec`), then the foot blocks' corners; (N, J + 8,
    3). ``vary`` (J,) the joints whose angles differ between the poses (the others'
    rotations are computed once, and so are the joints whose whole chain is fixed);
    ``feet`` (2, 3) the ankle, toe and heel of each foot, ``half`` half the foot's width, m."""
    n, nj = e.shape[0], e.shape[1]
    out = np.empty((n, nj + 8, 3))
    rot, pos, local = np.empty((nj, 3, 3)), np.empty((nj, 3)), np.empty((nj, 3, 3))
    moving = vary.copy()
    rot[0], pos[0], moving[0] = _euler_matrix(0.0, 0.0, 0.0), 0.0, False
    for j in range(1, nj):
        moving[j] |= moving[parents[j]]
        local[j] = _euler_matrix(e[0, j, 0], e[0, j, 1], e[0, j, 2])
    for i in range(n):
        for j in range(1, nj):
            if i > 0 and not moving[j]:
                continue  # its chain is fixed: as the first pose's
            p = parents[j]
            if vary[j] and i > 0:
                local[j] = _euler_matrix(e[i, j, 0], e[i, j, 1], e[i, j, 2])
            _matmul(rot[p], local[j], rot[j])
            _matvec(rot[p], offsets[j], pos[p], pos[j])
        out[i, :nj] = pos
        k = nj
        for s in range(2):
            side = rot[feet[s, 0], :, 0] * half
            for end in (feet[s, 1], feet[s, 2]):
                out[i, k], out[i, k + 1] = pos[end] + side, pos[end] - side
                k += 2
    return out


#: The last character and its constants for :func:`frame_points` (a plan flies one
#: character), one tuple replaced whole (a jump computed in another thread sees either).
_FRAME = [(None, None)]


def points(character, e):
    """:func:`frame_points` of poses ``e`` (..., J, 3): (..., J + 8, 3)."""
    global _fma
    if _fma is None:
        _fma = _fused()
    last = _FRAME[0]
    if last[0] is not character:
        sk, ix = character.skeleton, character.skeleton.index
        feet = np.array([[ix[f"{n}_{s}"] for n in ("ankle", "toe", "heel")] for s in "lr"])
        parents = np.asarray(sk.parents, dtype=np.int64)
        offsets = np.ascontiguousarray(sk.offsets, dtype=float)
        last = (character, (parents, offsets, feet, 0.5 * character.foot_width))
        _FRAME[0] = last
    e = np.asarray(e, dtype=float)
    flat = np.ascontiguousarray(e.reshape(-1, *e.shape[-2:]))
    vary = np.any(flat != flat[0], axis=0).any(-1)
    out = frame_points(flat, vary, *last[1])
    return out.reshape(e.shape[:-2] + out.shape[-2:])
