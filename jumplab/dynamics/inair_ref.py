"""The numpy references of the in-air kernels compiled in :mod:`.inair_nb` (issue 14).

Readable forms of the same arithmetic, in the same order, kept as the oracles of the
compiled code (``tests/test_dynamics_compiled.py``, ``tests/test_dynamics_speed.py``) and
as :mod:`.inair`'s numpy path (``inair.REFERENCE``).
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from ..muscles import _cross  # np.cross's formula and bits, without its axis handling
from ..rotations import euler_to_matrix
from .flight import rate

__all__ = ["reference_points", "reference_state"]


def reference_points(character, e):
    """:func:`_points` in numpy (the readable reference of the compiled kernel)."""
    sk = character.skeleton
    ix, half = sk.index, 0.5 * character.foot_width
    x, rot = _root_frame_kinematics(sk, e)
    corners = []
    for s in "lr":
        side = rot[ix[f"ankle_{s}"]][..., :, 0] * half
        for end in ("toe", "heel"):
            p = x[..., ix[f"{end}_{s}"], :]
            corners += [p + side, p - side]
    return np.concatenate([x, np.stack(corners, -2)], -2)


def _root_frame_kinematics(skeleton, e):
    """The skeleton's forward kinematics with the root at the origin, unrotated, for the
    poses ``e`` (..., J, 3): positions (..., J, 3) and the list of world rotations.

    The same products as :meth:`jumplab.Skeleton.forward_kinematics`, but a joint whose
    angles are the same in every pose (most of them: a landing shape moves the trunk and
    the legs) gets one local rotation, and a joint whose chain to the root is fixed one
    world rotation and position, shared by the batch (to rounding, 1e-16).
    """
    e = np.asarray(e, dtype=float)
    flat = e.reshape(-1, *e.shape[-2:])
    vary = np.any(flat != flat[0], axis=0).any(-1)
    vary[0] = False  # the root is at the origin, unrotated
    fixed = euler_to_matrix(np.where(np.arange(len(vary))[:, None] == 0, 0.0, flat[0]))
    rot, pos = [fixed[0]], [np.zeros(3)]
    for j in range(1, len(vary)):
        p = skeleton.parents[j]
        local = euler_to_matrix(e[..., j, :]) if vary[j] else fixed[j]
        rot.append(rot[p] @ local)
        pos.append(pos[p] + rot[p] @ skeleton.offsets[j])
    return np.stack(np.broadcast_arrays(*pos, np.zeros(e.shape[:-2] + (3,))), -2)[..., :-1, :], rot


def reference_state(character, ahead, behind, eps):
    """The tail of :func:`.inair._shape_state` in numpy: from the points ``ahead`` and
    ``behind`` (K, N, P, 3), m, a central difference of ``eps`` s along the shape's
    velocity, the offsets from the CoM (K, N, P, 3), their rates, the inertia
    (K, N, 3, 3) and ``h`` (K, N, 3)."""
    m = character.skeleton.masses
    n = len(m)
    p, dp = 0.5 * (ahead + behind), (ahead - behind) / (2 * eps)  # p to O(eps^2): 1e-12 m
    c = np.einsum("...ja,j->...a", p[..., :n, :], m) / m.sum()
    dc = np.einsum("...ja,j->...a", dp[..., :n, :], m) / m.sum()
    r, dr = p - c[..., None, :], dp - dc[..., None, :]
    rj = r[..., :n, :]
    rr = np.einsum("...ja,...ja,j->...", rj, rj, m)
    inertia = rr[..., None, None] * np.eye(3) - np.einsum("...ja,...jb,j->...ab", rj, rj, m)
    h = np.einsum("...ja,j->...a", _cross(rj, dr[..., :n, :]), m)
    return SimpleNamespace(r=r, dr=dr, inertia=inertia, h=h)


def _float_stepper(s, angular_momentum, h):
    """:func:`_stepper`'s compiled rows (:func:`.inair_nb.rk4_rows`) on Python floats, one
    row at a time (the readable reference, the same bits, tested)."""
    k = len(s.h)
    invs, rels = np.linalg.inv(s.inertia).reshape(k, -1, 9).tolist(), np.asarray(s.h).tolist()
    ang = tuple(float(a) for a in angular_momentum)

    def step(q, j):
        rows = [
            _rk4_row(qk, [(invs[r][i], rels[r][i]) for i in (j, j + 1, j + 2)], ang, h)
            for r, qk in enumerate(q.tolist())
        ]
        out = np.array(rows)
        return out / np.linalg.norm(out, axis=-1, keepdims=True)

    return step


def _rk4_row(q, stages, ang, dt):
    """:func:`_rk4` of one row on floats, before the normalization (4 floats)."""
    (i0, h0), (i1, h1), (i2, h2) = stages
    a = rate(q, i0, ang, h0)
    b = rate([qi + 0.5 * dt * ai for qi, ai in zip(q, a)], i1, ang, h1)
    c = rate([qi + 0.5 * dt * bi for qi, bi in zip(q, b)], i1, ang, h1)
    d = rate([qi + dt * ci for qi, ci in zip(q, c)], i2, ang, h2)
    return [qi + dt * (ai + 2 * bi + 2 * ci + di) / 6 for qi, ai, bi, ci, di in zip(q, a, b, c, d)]
