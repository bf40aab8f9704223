"""The skeleton: a tree of joints, joint limits and forward kinematics (thesis 3.2, 3.2.2).

"A joint is an object with an associated position, an associated
transformation, a parent joint, and some number of child joints ... Each child
joint is connected to the parent by a rigid bone ... with the root of the tree
at the pelvis" (section 3.2.2). Each joint here carries:

* ``offset`` - where it sits in its parent's frame in the rest pose, m;
* ``mass`` - the share of limb mass stored at the joint, kg (section 3.3 averages
  joint positions weighted by these masses to get the centre of mass);
* ``limits`` - Euler ranges (pitch, yaw, roll) in rad; "we clamp the euler
  angles to their constrained regions after each rotation" (section 3.2.2).

A *pose* is an array of Euler angles, shape ``(..., J, 3)``, one local rotation
per joint (the root's is the pelvis's world rotation), plus a root position
``(..., 3)``. :func:`Skeleton.forward_kinematics` turns many poses into joint
positions at once.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .errors import JumpError, check_finite
from .rotations import euler_to_matrix, matrix_to_euler, matrix_to_quaternion

__all__ = ["JointLimits", "Joint", "Skeleton", "AXES"]

#: The Euler axes in the order poses store them: pitch (about x), yaw (y), roll (z).
AXES = ("pitch", "yaw", "roll")


@dataclass(frozen=True)
class JointLimits:
    """Euler ranges of a joint, each ``(min, max)`` in rad (thesis section 3.2.2).

    A fully prohibited axis has ``min == max == 0`` (the knee only pitches).
    ``yaw`` must stay inside (-pi/2, pi/2): it is the middle angle of the Euler
    decomposition (see :mod:`jumplab.rotations`).
    """

    pitch: tuple = (0.0, 0.0)
    yaw: tuple = (0.0, 0.0)
    roll: tuple = (0.0, 0.0)

    def __post_init__(self):
        for axis in AXES:
            lo, hi = check_finite(f"{axis} limit", getattr(self, axis))
            if lo > hi:
                raise JumpError(
                    f"{axis} limit has min > max ({np.degrees(lo):.1f} deg > "
                    f"{np.degrees(hi):.1f} deg); a joint limit needs min <= max"
                )
            bound = np.pi / 2 if axis == "yaw" else np.pi
            if lo < -bound - 1e-12 or hi > bound + 1e-12:
                raise JumpError(
                    f"{axis} limit must lie in [{-np.degrees(bound):g}, {np.degrees(bound):g}] deg, "
                    f"got ({np.degrees(lo):.1f}, {np.degrees(hi):.1f}) deg"
                )
            object.__setattr__(self, axis, (float(lo), float(hi)))

    @classmethod
    def degrees(cls, pitch=(0, 0), yaw=(0, 0), roll=(0, 0)) -> "JointLimits":
        """Build limits from ranges in degrees."""
        return cls(tuple(np.radians(pitch)), tuple(np.radians(yaw)), tuple(np.radians(roll)))

    def as_array(self) -> np.ndarray:
        """``(3, 2)`` array of (min, max) for pitch, yaw, roll in rad."""
        return np.array([self.pitch, self.yaw, self.roll], dtype=float)

    @property
    def is_hinge(self) -> bool:
        """True when only pitch may move (knee; the thesis's ankle)."""
        return self.yaw == (0.0, 0.0) and self.roll == (0.0, 0.0)


@dataclass(frozen=True)
class Joint:
    """One joint of the tree (section 3.2.2).

    Parameters
    ----------
    name : str
    parent : str or None
        None for the root (the pelvis).
    offset : tuple of 3 floats
        Rest position in the parent's frame, m (for the root: its world rest position).
    mass : float
        Mass stored at this joint, kg, >= 0.
    limits : JointLimits
    """

    name: str
    parent: str | None
    offset: tuple
    mass: float = 0.0
    limits: JointLimits = field(default_factory=JointLimits)

    def __post_init__(self):
        off = check_finite(f"offset of joint {self.name}", self.offset)
        if off.shape != (3,):
            raise JumpError(f"offset of joint {self.name} must be a 3-vector, got {self.offset!r}")
        m = float(check_finite(f"mass of joint {self.name}", self.mass))
        if m < 0:
            raise JumpError(f"mass of joint {self.name} must be >= 0 kg, got {self.mass!r}")
        object.__setattr__(self, "offset", tuple(float(x) for x in off))
        object.__setattr__(self, "mass", m)


class Skeleton:
    """A tree of joints in topological order (parents before children), root first.

    Array views for vectorized work: ``parents`` (J,) with -1 for the root,
    ``offsets`` (J, 3) m, ``masses`` (J,) kg, ``limits`` (J, 3, 2) rad.
    """

    def __init__(self, joints):
        joints = tuple(joints)
        if not joints:
            raise JumpError("a skeleton needs at least one joint")
        names = [j.name for j in joints]
        if len(set(names)) != len(names):
            raise JumpError(f"joint names must be unique, got {names}")
        index = {}
        parents = []
        for i, j in enumerate(joints):
            if j.parent is None:
                if i != 0:
                    raise JumpError(f"only the first joint may be the root, {j.name} has no parent")
                parents.append(-1)
            else:
                if j.parent not in index:
                    raise JumpError(
                        f"joint {j.name}: parent {j.parent!r} must come earlier in the list"
                    )
                parents.append(index[j.parent])
            index[j.name] = i
        if parents[0] != -1:
            raise JumpError("the first joint must be the root (parent None)")
        self.joints = joints
        self.names = tuple(names)
        self.index = index
        self.parents = np.array(parents)
        self.offsets = np.array([j.offset for j in joints])
        self.masses = np.array([j.mass for j in joints])
        self.limits = np.stack([j.limits.as_array() for j in joints])
        if self.total_mass <= 0:
            raise JumpError("total mass must be > 0 kg (give some joints a mass)")

    def __len__(self):
        return len(self.joints)

    def __repr__(self):
        return f"Skeleton({len(self)} joints, {self.total_mass:.2f} kg, root {self.names[0]!r})"

    @property
    def total_mass(self) -> float:
        """Sum of the joint masses, kg."""
        return float(self.masses.sum())

    def children(self, name: str) -> list[str]:
        """Names of the joints whose parent is ``name``."""
        i = self.index[name]
        return [self.names[c] for c in np.flatnonzero(self.parents == i)]

    def chain(self, start: str, end: str) -> list[int]:
        """Joint indices of the single chain from ``start`` down to ``end`` (inclusive)."""
        path = [self.index[end]]
        while path[-1] != self.index[start]:
            p = self.parents[path[-1]]
            if p < 0:
                raise JumpError(f"{end!r} is not below {start!r} in the joint tree")
            path.append(int(p))
        return path[::-1]

    def with_limits(self, name: str, limits: JointLimits) -> "Skeleton":
        """A copy with one joint's limits replaced (the thesis's Handles, Figure 4.5)."""
        if name not in self.index:
            raise JumpError(f"no joint named {name!r}; joints are {list(self.names)}")
        js = [
            Joint(j.name, j.parent, j.offset, j.mass, limits) if j.name == name else j
            for j in self.joints
        ]
        return Skeleton(js)

    def rest_pose(self, batch=()) -> np.ndarray:
        """Euler angles of the rest pose (all zeros), shape ``batch + (J, 3)``."""
        return np.zeros(tuple(batch) + (len(self), 3))

    def clamp(self, euler) -> np.ndarray:
        """Clamp Euler angles ``(..., J, 3)`` to every joint's limits (section 3.2.2)."""
        e = np.asarray(euler, dtype=float)
        return np.clip(e, self.limits[..., 0], self.limits[..., 1])

    def within_limits(self, euler, atol=1e-9) -> np.ndarray:
        """Boolean ``(...,)``: every joint of the pose within its limits (to ``atol`` rad)."""
        e = np.asarray(euler, dtype=float)
        ok = (e >= self.limits[..., 0] - atol) & (e <= self.limits[..., 1] + atol)
        return ok.all(axis=(-1, -2))

    def forward_kinematics(self, root_position, euler):
        """Joint positions and world rotations for many poses at once (section 3.2.2).

        "When a joint is transformed, the transformation is propagated to the
        children, with the parent as the origin of the child node's coordinate
        system." The loop runs over the J joints (17 for the thesis character);
        every step is vectorized over the batch of poses.

        Parameters
        ----------
        root_position : array_like, shape (..., 3)
            World position of the root (pelvis), m.
        euler : array_like, shape (..., J, 3)
            Local Euler angles (pitch, yaw, roll) per joint, rad.

        Returns
        -------
        positions : ndarray, shape (..., J, 3)
            World joint positions, m.
        rotations : ndarray, shape (..., J, 3, 3)
            World rotation of each joint's frame.
        """
        e = check_finite("euler", euler)
        if e.shape[-2:] != (len(self), 3):
            raise JumpError(f"euler must have shape (..., {len(self)}, 3), got {e.shape}")
        root = check_finite("root_position", root_position)
        batch = np.broadcast_shapes(e.shape[:-2], root.shape[:-1])
        local = euler_to_matrix(e)
        pos = np.empty(batch + (len(self), 3))
        rot = np.empty(batch + (len(self), 3, 3))
        pos[..., 0, :] = root
        rot[..., 0, :, :] = local[..., 0, :, :]
        for j in range(1, len(self)):
            p = self.parents[j]
            rot[..., j, :, :] = rot[..., p, :, :] @ local[..., j, :, :]
            pos[..., j, :] = pos[..., p, :] + rot[..., p, :, :] @ self.offsets[j]
        return pos, rot

    def local_quaternions(self, euler) -> np.ndarray:
        """Local rotations as unit quaternions ``(x, y, z, w)``, shape ``(..., J, 4)``."""
        return matrix_to_quaternion(euler_to_matrix(np.asarray(euler, dtype=float)))

    def euler_from_world(self, rotations) -> np.ndarray:
        """Local Euler angles ``(..., J, 3)`` from world rotations ``(..., J, 3, 3)``."""
        r = np.asarray(rotations, dtype=float)
        local = np.empty_like(r)
        local[..., 0, :, :] = r[..., 0, :, :]
        par = self.parents[1:]
        local[..., 1:, :, :] = np.swapaxes(r[..., par, :, :], -1, -2) @ r[..., 1:, :, :]
        return matrix_to_euler(local)
