"""Helpers for notebook 05 (inverse kinematics, thesis section 3.4).

:func:`leg_targets` makes the reachable ankle targets the notebook's convergence
table and the benchmarks (:mod:`jumplab.bench`, :mod:`jumplab.reproduce`) solve;
:class:`PosesPicture` is the picture of the notebook's widget.
"""

from __future__ import annotations

import numpy as np

from ..ik import _chain_fk
from ..viz import diagrams

__all__ = ["leg_targets", "PosesPicture"]


def leg_targets(sk, n, seed, knee_deg):
    """Ankle targets from random in-limit poses of the left leg, hip socket at the origin.

    Hip pitch is drawn uniformly in [-100, 10] deg, hip roll in [-20, 35] deg and
    the knee in ``knee_deg``; forward kinematics of each pose gives a target that
    is reachable by construction (thesis 3.4, Algorithm 3.1 is then asked to find it).

    Parameters
    ----------
    sk : Skeleton
        The skeleton whose ``hip_l``, ``knee_l``, ``ankle_l`` chain is used.
    n : int
        Number of targets.
    seed : int
        Seed of ``numpy.random.default_rng``; the same seed gives the same targets.
    knee_deg : (float, float)
        Range of the knee pitch, degrees.

    Returns
    -------
    chain_ix : list of int
        The chain's joint indices.
    hip : ndarray, shape (n, 3)
        Hip positions, m (zeros).
    eye : ndarray, shape (n, 3, 3)
        Pelvis rotations (identity).
    targets : ndarray, shape (n, 3)
        Ankle positions, m.
    poses : ndarray, shape (n, 3, 3)
        The Euler angles (rad) that made the targets.
    """
    ix = sk.index
    chain_ix = [ix["hip_l"], ix["knee_l"], ix["ankle_l"]]
    rng = np.random.default_rng(seed)
    e = np.zeros((n, 3, 3))
    e[:, 0, 0] = rng.uniform(np.radians(-100), np.radians(10), n)
    e[:, 0, 2] = rng.uniform(np.radians(-20), np.radians(35), n)
    e[:, 1, 0] = rng.uniform(np.radians(knee_deg[0]), np.radians(knee_deg[1]), n)
    eye = np.broadcast_to(np.eye(3), (n, 3, 3))
    hip = np.zeros((n, 3))
    targets = _chain_fk(hip, eye, sk.offsets[chain_ix], e)[0][:, -1]
    return chain_ix, hip, eye, targets, e


class PosesPicture(diagrams.RedrawnFigure):
    """Notebook 05's widget picture: the exact pose (grey) and the CCD pose (blue) of the
    legs, from the side (left) and the front (right), x from -0.6 to 0.6 m.

    ``picture(character, exact, ccd)`` with two (J, 3) poses in m returns the Figure,
    drawn the first time and moved in place after (:class:`RedrawnFigure`).
    """

    figsize = (7, 3.5)
    views = ("side", "front")

    def build(self, fig, character, exact, ccd):
        for ax, view in zip(fig.subplots(1, 2), self.views):
            diagrams.skeleton_2d(character, exact, view, ax=ax, color="0.6")
            diagrams.skeleton_2d(character, ccd, view, ax=ax, color="#1565c0")
            ax.set_xlim(-0.6, 0.6)

    def move(self, fig, character, exact, ccd):
        for ax, view in zip(fig.axes, self.views):
            n = diagrams.move_skeleton_2d(ax.lines, character, exact, view)
            diagrams.move_skeleton_2d(ax.lines[n:], character, ccd, view)
