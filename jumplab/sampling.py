"""The sample field of the energy method (thesis sections 3.5.2.1 and 3.6.1, Figure 3.5).

"Samples were collected at regular intervals within a bounding box defined by
the character's supporting polygon, the ground, and the height of the
character's pelvis at full extension. The pelvis was repositioned and the
resulting elastic potential energy measured. Candidate samples were selected by
finding all samples with E_kinetic - E_elastic <= eps E_kinetic, and the
candidate with the lowest incurred balance error was selected" (3.6.1).

For every pelvis position of the grid, at once: both legs are solved with the
feet planted, the six muscles' elastic energy is summed, and the balance error
is measured. A sample is *feasible* when both legs reach their planted ankles
within every joint limit and the feet can lie flat. No Python loop runs over
samples.

**IK used here.** The field solves the legs with the closed-form two-bone
solution (:func:`jumplab.ik.two_bone_leg`), the exact point that the thesis's
CCD converges to; ``ik="ccd"`` uses batched CCD instead (slower: CCD needs many
sweeps where the answer is a nearly straight knee, see ``python -m
jumplab.bench``). Tests check the two agree wherever CCD converges.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from .balance import character_balance
from .errors import JumpError, check_in_range, whole
from .field_kernel import field_measures
from .ik import DEFAULT_TOL, LegStance, _rotation_angle, solve_legs, two_bone_leg
from .rotations import euler_to_matrix, matrix_to_euler

__all__ = [
    "SampleField",
    "balanced_box",
    "solve_legs_analytic",
    "legs_feasible",
    "solve_leg_angles",
    "energy_field",
    "least_balance_error",
]


def balanced_box(character, stance=None):
    """The box samples are drawn from: the support polygon's (x, z) rectangle x [ground, standing pelvis].

    Returns
    -------
    lo, hi : ndarray, (3,)
        Opposite corners, m.
    """
    key = ("box", *_geometry_key(character))
    if key not in _REST_CACHE:
        skel = character.skeleton
        rest, _ = skel.forward_kinematics(skel.offsets[0], skel.rest_pose())
        corners = character_balance(character, rest)["corners"]
        lo = np.array([corners[:, 0].min(), corners[:, 1].min(), corners[:, 2].min()])
        hi = np.array([corners[:, 0].max(), rest[0, 1], corners[:, 2].max()])
        _remember(key, (lo, hi))
    lo, hi = _REST_CACHE[key]
    return lo.copy(), hi.copy()


#: The box and the standing stance by character geometry (see :func:`_geometry_key`):
#: a small field would otherwise spend a third of its time re-deriving them.
_REST_CACHE: dict = {}


def _geometry_key(character) -> tuple:
    """Everything the rest pose's joint positions and support polygon depend on."""
    sk = character.skeleton
    names = tuple(sk.index.items())
    return (names, sk.parents.tobytes(), sk.offsets.tobytes(), float(character.foot_width))


def _remember(key, value):
    if len(_REST_CACHE) >= 64:  # bounded: a notebook editing a character makes new keys
        _REST_CACHE.clear()
    _REST_CACHE[key] = value


def _rest_stance(character):
    """:meth:`LegStance.from_pose` of the rest pose (feet where they stand), cached."""
    key = ("stance", *_geometry_key(character))
    if key not in _REST_CACHE:
        skel = character.skeleton
        _remember(key, LegStance.from_pose(character, skel.offsets[0], skel.rest_pose()))
    return _REST_CACHE[key]


def _leg_angles(character, pp, stance, atol):
    """Both legs of N pelvis positions ``pp`` (N, 3) in closed form: (euler (N, J, 3) with
    only the legs set and clamped, feasible (N,), {side: shank world rotation (N, 3, 3)}).

    Legs of equal bone lengths are solved in one batch of 2N (every operation acts
    element by element or on one 3x3 matrix at a time, so each leg gets the bits it gets
    alone, in half the numpy calls)."""
    skel = character.skeleton
    ix = skel.index
    joints = [[ix[f"{name}_{s}"] for s in "lr"] for name in ("hip", "knee", "ankle")]
    # bone lengths exactly as one leg alone computes them (a vector norm per bone)
    l1, l2 = ([np.linalg.norm(skel.offsets[j]) for j in side] for side in joints[1:])
    if l1[0] == l1[1] and l2[0] == l2[1]:
        hip = pp[:, None, :] + skel.offsets[joints[0]]  # (N, 2, 3): left, right
        he, ke, reach = two_bone_leg(hip, np.stack([stance.ankle[s] for s in "lr"]), l1[0], l2[0])
        shank = euler_to_matrix(he) @ euler_to_matrix(ke)
        feet = np.stack([stance.foot_rotation[s] for s in "lr"])
        ae = matrix_to_euler(np.swapaxes(shank, -1, -2) @ feet)
        legs = [(he[:, i], ke[:, i], ae[:, i], reach[:, i], shank[:, i]) for i in range(2)]
    else:
        legs = [_one_leg(skel, pp, stance, s, l1[i], l2[i]) for i, s in enumerate("lr")]
    euler = np.zeros((pp.shape[0], len(skel), 3))
    feasible = np.ones(pp.shape[0], dtype=bool)
    lim = skel.limits
    for i, (he, ke, ae, reach, _shank) in enumerate(legs):
        for j, e in ((joints[0][i], he), (joints[1][i], ke), (joints[2][i], ae)):
            inside = ((e >= lim[j, :, 0] - atol) & (e <= lim[j, :, 1] + atol)).all(axis=-1)
            feasible &= inside
            euler[:, j] = e.clip(lim[j, :, 0], lim[j, :, 1])  # (np.clip calls this)
        feasible &= reach
    return euler, feasible, {s: leg[4] for s, leg in zip("lr", legs)}


def _one_leg(skel, pp, stance, side, l1, l2):
    """(hip, knee, ankle Euler angles, reach, shank rotation) of one leg."""
    hip = pp + skel.offsets[skel.index[f"hip_{side}"]]
    he, ke, reach = two_bone_leg(hip, stance.ankle[side], l1, l2)
    shank = euler_to_matrix(he) @ euler_to_matrix(ke)
    ae = matrix_to_euler(np.swapaxes(shank, -1, -2) @ stance.foot_rotation[side])
    return he, ke, ae, reach, shank


def solve_leg_angles(character, pelvis_position, stance, atol=1e-9):
    """The legs' Euler angles and feasibility of :func:`solve_legs_analytic`, bit for bit,
    without the joint positions and errors (what a controller frame needs: about a third
    less work).

    Returns
    -------
    euler : ndarray, (N, J, 3)
        Only the leg joints are set (rad), clamped to their limits.
    feasible : ndarray of bool, (N,)
    """
    pp = np.asarray(pelvis_position, dtype=float).reshape(-1, 3)
    euler, feasible, _ = _leg_angles(character, pp, stance, atol)
    return euler, feasible


def solve_legs_analytic(character, pelvis_position, stance, atol=1e-9):
    """Whole-body poses with the pelvis at N positions, legs solved in closed form.

    Same outputs as :func:`jumplab.ik.solve_legs` (euler, positions, error,
    foot_error) plus ``feasible`` (N,): both legs reach, every joint within its
    limits (to ``atol`` rad) and both feet flat. Infeasible samples are returned
    clamped to the limits.
    """
    skel = character.skeleton
    ix = skel.index
    pp = np.asarray(pelvis_position, dtype=float).reshape(-1, 3)
    euler, feasible, shanks = _leg_angles(character, pp, stance, atol)
    foot_err = np.zeros(pp.shape[0])
    for s in "lr":
        foot = shanks[s] @ euler_to_matrix(euler[:, ix[f"ankle_{s}"]])
        foot_err = np.maximum(
            foot_err, _rotation_angle(np.swapaxes(foot, -1, -2) @ stance.foot_rotation[s])
        )
    positions, _ = skel.forward_kinematics(pp, euler)
    err = np.zeros(pp.shape[0])
    for s in "lr":
        err = np.maximum(
            err, np.linalg.norm(positions[:, ix[f"ankle_{s}"]] - stance.ankle[s], axis=-1)
        )
    return euler, positions, err, foot_err, feasible


def legs_feasible(character, pelvis_position, stance, atol=1e-9):
    """``feasible`` of :func:`solve_legs_analytic` alone (N,) bool (no forward kinematics)."""
    pp = np.asarray(pelvis_position, dtype=float).reshape(-1, 3)
    return _leg_angles(character, pp, stance, atol)[1]


def least_balance_error(candidates, balance_error) -> int | None:
    """The candidate sample with the smallest balance error, or None (sections 3.5.2.1, 3.6.1).

    "These plausible solutions are then ordered by their balance error ... The
    first result of this list is then chosen" - the rule both methods share.

    Parameters
    ----------
    candidates : array_like of bool, (N,)
    balance_error : array_like, (N, 2)
        m.
    """
    c = np.flatnonzero(candidates)
    if c.size == 0:
        return None
    return int(c[np.argmin(np.linalg.norm(np.asarray(balance_error)[c], axis=-1))])


def _grid_bfs(ok, seed):
    """Breadth-first steps over a boolean 3-D grid from flat index ``seed`` (26-neighbourhood).

    Vectorized: each step dilates the whole reached set at once.
    """
    dist = np.full(ok.shape, -1, dtype=int)
    s = np.unravel_index(seed, ok.shape)
    if not ok[s]:
        return dist
    dist[s] = 0
    front = np.zeros(ok.shape, dtype=bool)
    front[s] = True
    step = 0
    while front.any():
        step += 1
        pad = np.pad(front, 1)
        grown = np.zeros_like(front)
        n0, n1, n2 = ok.shape
        for o in np.ndindex(3, 3, 3):
            if o != (1, 1, 1):
                grown |= pad[o[0] : o[0] + n0, o[1] : o[1] + n1, o[2] : o[2] + n2]
        front = grown & ok & (dist < 0)
        dist[front] = step
    return dist


@dataclass
class SampleField:
    """The energy method's samples (section 3.6.1) over a regular grid.

    Attributes
    ----------
    shape : tuple of 3 ints
        Grid resolution along x, y, z.
    pelvis : ndarray, (N, 3)
        Sampled pelvis positions, m (N = prod(shape), x slowest).
    energy : ndarray, (N,)
        Total elastic energy of the six muscles, J.
    muscle_energy : ndarray, (N, M)
        Per muscle, J, in the character's muscle order.
    utilization : ndarray, (N, M)
        Per muscle, (1 + cos theta) / 2: how bent each joint is (section 3.2.2).
    balance_error : ndarray, (N, 2)
        (x, z) CoM offset from the support polygon's centre, m.
    balanced : ndarray of bool, (N,)
        CoM projects inside the support polygon.
    feasible : ndarray of bool, (N,)
        Legs reach the planted feet within all joint limits, feet flat.
    needed_energy : float or None
        E_k = m |v0|^2 / 2 the jump needs, J.
    epsilon : float
        Error allowance of the candidate test.
    """

    shape: tuple
    pelvis: np.ndarray
    energy: np.ndarray
    muscle_energy: np.ndarray
    utilization: np.ndarray
    balance_error: np.ndarray
    balanced: np.ndarray
    feasible: np.ndarray
    needed_energy: float | None
    epsilon: float

    @property
    def usable(self) -> np.ndarray:
        """Feasible and balanced samples that the pelvis can reach from standing, (N,) bool.

        The thesis takes every balanced sample in the box. Some are islands: with
        the feet flat, the deepest crouches (sitting on the heels, the knee folded
        past 145 deg) are valid poses, but every path down to them from standing
        passes poses that break the ankle's limit. Only samples connected to the
        standing sample through feasible, balanced neighbours count here
        (:attr:`connected`); :attr:`max_storable_anywhere` shows what the islands
        would add.
        """
        return self.feasible & self.balanced & self.connected

    @property
    def connected(self) -> np.ndarray:
        """Samples joined to the standing pose by a chain of feasible, balanced grid neighbours."""
        return self.steps_from_standing >= 0

    @property
    def steps_from_standing(self) -> np.ndarray:
        """Grid steps (26-neighbourhood) from the standing sample through feasible,
        balanced samples; -1 where there is no such chain. (N,) int."""
        if getattr(self, "_steps", None) is None:
            self._steps = _grid_bfs(
                (self.feasible & self.balanced).reshape(self.shape), self.standing_index
            ).reshape(-1)
        return self._steps

    @property
    def standing_index(self) -> int:
        """Index of the feasible, balanced sample nearest the standing pelvis (top centre).

        (An even grid has no sample exactly at the standing pose, and straight legs
        cannot reach a pelvis beside it at full height.)"""
        lo, hi = self.pelvis.min(0), self.pelvis.max(0)
        standing = np.array([(lo[0] + hi[0]) / 2, hi[1], (lo[2] + hi[2]) / 2])
        d = np.linalg.norm(self.pelvis - standing, axis=-1)
        return int(np.argmin(np.where(self.feasible & self.balanced, d, np.inf)))

    def path_from_standing(self, index) -> np.ndarray:
        """Sample indices of a shortest chain of usable grid neighbours from standing to ``index``.

        The windup's PD follows it (the straight line may cross poses the legs
        cannot take). Ties go to the neighbour nearest the straight line, so the
        chain is as direct as the field allows. Empty if ``index`` is not connected.
        """
        steps = self.steps_from_standing.reshape(self.shape)
        cur = np.unravel_index(int(index), self.shape)
        if steps[cur] < 0:
            return np.zeros(0, dtype=int)
        grid_pos = self.pelvis.reshape(self.shape + (3,))
        a, b = grid_pos[cur], self.pelvis[self.standing_index]
        path = [cur]
        offsets = [np.array(o) - 1 for o in np.ndindex(3, 3, 3) if o != (1, 1, 1)]
        while steps[cur] > 0:
            best, best_d = None, np.inf
            for o in offsets:
                nb = tuple(np.asarray(cur) + o)
                if any(c < 0 or c >= n for c, n in zip(nb, self.shape)):
                    continue
                if steps[nb] != steps[cur] - 1:
                    continue
                p = grid_pos[nb]
                d = np.linalg.norm(np.cross(p - a, b - a)) / max(np.linalg.norm(b - a), 1e-12)
                if d < best_d - 1e-12:
                    best, best_d = nb, d
            cur = best
            path.append(cur)
        return np.array([np.ravel_multi_index(c, self.shape) for c in path[::-1]])

    @property
    def max_storable_anywhere(self) -> float:
        """Most energy of any feasible, balanced sample, reachable from standing or not, J."""
        m = self.feasible & self.balanced
        return float(self.energy[m].max()) if m.any() else 0.0

    @property
    def max_storable(self) -> float:
        """Most elastic energy any usable sample stores, J."""
        return float(self.energy[self.usable].max()) if self.usable.any() else 0.0

    @property
    def candidates(self) -> np.ndarray:
        """Usable samples with ``E_k - E_elastic <= eps E_k`` (section 3.6.1), (N,) bool."""
        if self.needed_energy is None:
            return np.zeros_like(self.usable)
        ek = self.needed_energy
        return self.usable & (ek - self.energy <= self.epsilon * ek)

    @property
    def chosen(self) -> int | None:
        """Index of the candidate with the least balance error, or None if there is none."""
        return least_balance_error(self.candidates, self.balance_error)


#: Most samples one field may take, by leg solver, so that a call stays within a few
#: seconds on a 2-core laptop (analytic: under 1 us a sample, 64^3 in ~0.2 s; CCD: about
#: 0.2 ms a sample, 24^3 in ~3 s).
FIELD_SAMPLES = {"analytic": 64**3, "ccd": 24**3}


def _grid_shape(grid, limit) -> np.ndarray:
    """``grid`` as 3 whole numbers >= 2 whose product is at most ``limit`` (JumpError)."""
    if type(grid) is int and 2 <= grid and grid**3 <= limit:  # the usual call, ~10 us less
        return np.full(3, grid)
    if isinstance(grid, (list, tuple, np.ndarray)):
        if len(grid) != 3:
            raise JumpError(f"grid must be one whole number or 3 (x, y, z), got {grid!r}")
        g = np.array([whole(f"grid[{i}]", v, 2, limit) for i, v in enumerate(grid)])
    else:
        g = np.full(3, whole("grid", grid, 2, limit))
    if int(np.prod(g)) > limit:
        raise JumpError(f"grid = {grid!r} gives {int(np.prod(g))} samples, more than {limit}")
    return g


def energy_field(
    character,
    needed_energy=None,
    grid=(20, 20, 20),
    epsilon=0.05,
    ik="analytic",
    stance=None,
    max_iter=100,
):
    """Sample the balanced box on a regular grid and measure every sample (section 3.6.1).

    Parameters
    ----------
    character : Character
    needed_energy : float, optional
        Kinetic energy the jump needs, J (selects candidates).
    grid : int or 3 ints
        Samples along x, y, z (each >= 2).
    epsilon : float
        Error allowance in [0, 1) (the thesis does not state its value).
    ik : {"analytic", "ccd"}
    stance : LegStance, optional
        Planted feet; default the rest pose's.

    Returns
    -------
    SampleField
    """
    if ik not in ("analytic", "ccd"):
        raise JumpError(f"ik must be 'analytic' or 'ccd', got {ik!r}")
    g = _grid_shape(grid, FIELD_SAMPLES[ik])
    if type(epsilon) is float and 0.0 <= epsilon < 1.0:  # (NaN fails): ~10 us less a call
        eps = epsilon
    else:
        eps = float(check_in_range("epsilon", epsilon, 0.0, 1.0, high_open=True))
    if stance is None:
        stance = _rest_stance(character)
    pelvis = _pelvis_grid(*balanced_box(character, stance), g)
    energy, me, util, err, inside, feasible = _measure_blocks(
        character, pelvis, stance, ik, max_iter
    )
    return SampleField(
        tuple(int(v) for v in g),
        pelvis,
        energy,
        me,
        util,
        err,
        inside,
        feasible,
        None if needed_energy is None else float(needed_energy),
        eps,
    )


def _pelvis_grid(lo, hi, g):
    """The regular grid of pelvis positions over the box [lo, hi], x slowest, (N, 3), m
    (cached by box and shape: a small field spent a sixth of its time building it)."""
    key = ("grid", lo.tobytes(), hi.tobytes(), tuple(int(v) for v in g))
    if key not in _REST_CACHE:
        axes = [np.linspace(lo[i], hi[i], int(g[i])) for i in range(3)]
        _remember(key, np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3))
    return _REST_CACHE[key].copy()


#: Samples per block: every block is one vectorized computation (about 0.5 ms of fixed
#: cost, see :mod:`jumplab.field_kernel`). Blocks keep the working arrays (stacked
#: (6, 2, N) and (3, 3, 2, N)) in the 2nd-level cache (CPU a sample at 20^3-40^3, load
#: 5-6: blocks of 2048 0.92-0.96 us, 4096 0.75-0.82, 8192 0.66-0.87, 16384 0.82-0.89).
CHUNK = 8192

#: Threads measuring blocks at once (the analytic field, from ``2 * MIN_THREAD_BLOCK``
#: samples). numpy lets go of the GIL in its array loops, and blocks are independent
#: (every operation is per sample), so every sample gets the same bits with any number of
#: threads or blocks; 1 measures in the calling thread.
FIELD_THREADS = 1

#: Fewest samples a thread is given: below this, a block's fixed cost outweighs the gain.
MIN_THREAD_BLOCK = 8192


def _measure_blocks(character, pelvis, stance, ik, max_iter):
    """:func:`_measure` over blocks of at most ``CHUNK`` samples (in threads for the
    analytic field: as many equal blocks as a multiple of the threads), joined in order:
    energy, muscle energy, utilization, balance error, inside, feasible."""
    n = len(pelvis)
    threads = max(1, min(FIELD_THREADS, n // MIN_THREAD_BLOCK)) if ik == "analytic" else 1
    blocks = -(-n // CHUNK)
    blocks = -(-blocks // threads) * threads
    size = -(-n // blocks)
    starts = range(0, n, size)

    def one(start):
        return _measure(character, pelvis[start : start + size], stance, ik, max_iter)

    if threads > 1 and len(starts) > 1:
        with ThreadPoolExecutor(min(threads, len(starts))) as pool:
            parts = list(pool.map(one, starts))
    else:
        parts = [one(start) for start in starts]
    if len(parts) == 1:
        return parts[0]
    return tuple(np.concatenate(x) for x in zip(*parts))


def _measure(character, pelvis, stance, ik, max_iter):
    """Energy, muscle energy, utilization, balance and feasibility of one block of pelvis
    samples."""
    if ik == "analytic":
        # the fused pass: the general path below with solve_legs_analytic, to rounding
        cosines, err, inside, feasible = field_measures(character, pelvis, stance)
        return (*_spring_energy_t(character, cosines), err, inside, feasible)
    euler, pos, err, foot_err, _ = solve_legs(character, pelvis, stance, max_iter=max_iter)
    feasible = (err <= DEFAULT_TOL) & (foot_err < 1e-9) & character.skeleton.within_limits(euler)
    bal = character_balance(character, pos)
    util, err, inside = character.utilization(pos), bal["error"], bal["inside"]
    me = _spring_energy(character, util)
    return me.sum(-1), me, util, err, inside, feasible


def _spring_energy(character, utilization):
    """Character.muscle_energy from the utilization u = (1 + cos theta) / 2 of the same
    angles: k s^2 / 2 with s = 2 r cos(theta / 2) is 2 k r^2 u, no cosine needed."""
    return (np.array([2.0 * mu.k * mu.r * mu.r for mu in character.muscles])) * utilization


def _spring_energy_t(character, cosines):
    """(energy (N,), muscle energy (N, M), utilization (N, M)) from the cosines (M, N), J:
    :func:`_spring_energy` of ``(1 + cos) / 2``, muscle by muscle (rows of N, a few numpy
    calls instead of many small ones) and written transposed. The energy is the muscles'
    sum left to right, the bits of numpy's ``sum(-1)`` of (N, M) for M < 8 (checked on the
    475 field arrays and on random rows; from 8 on numpy sums pairwise: ``sum(-1)`` itself)."""
    k = np.array([2.0 * mu.k * mu.r * mu.r for mu in character.muscles])[:, None]
    n = cosines.shape[1]
    util, me = np.empty((n, len(k))), np.empty((n, len(k)))
    u = np.multiply(0.5, np.add(1.0, cosines), out=util.T)
    e = np.multiply(k, u, out=me.T)
    if not 2 <= len(e) < 8:
        return me.sum(-1), me, util
    energy = e[0] + e[1]
    for row in e[2:]:
        energy += row
    return energy, me, util
