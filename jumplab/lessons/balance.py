"""Helpers for notebook 04 (centre of mass and balance)."""

from __future__ import annotations

import numpy as np

from .. import balance, ik
from ..character import thesis_character
from ..errors import JumpError
from ..viz import diagrams

__all__ = ["balance_error", "BalancePicture"]


def balance_error(dx=0.0, dz=-0.1, depth=0.3, spine_pitch=0.0, spine_roll=0.0):
    """The balance error (x, z) in m of the pose the notebook's widget shows.

    The pelvis moves by ``(dx, -depth, dz)`` m from standing with the feet planted
    (inverse kinematics, thesis 3.4) and the spine bends by ``spine_pitch`` and
    ``spine_roll`` degrees; the error is the CoM's ground projection minus the
    support polygon's centre (thesis 3.3).
    """
    ch = thesis_character()
    sk = ch.skeleton
    stance = ik.LegStance.from_pose(ch, sk.offsets[0], sk.rest_pose())
    upper = sk.rest_pose()
    upper[sk.index["spine"]] = np.radians([spine_pitch, 0.0, spine_roll])
    pelvis = sk.offsets[0] + np.array([dx, -depth, dz])
    _, pos, err, foot_err, _ = ik.solve_legs(
        ch, pelvis, stance, upper_euler=sk.clamp(upper), max_iter=100
    )
    if err[0] > 1e-3 or foot_err[0] > 1e-6:
        raise JumpError(f"pelvis offset ({dx}, {-depth}, {dz}) m: the legs cannot reach the feet")
    return balance.character_balance(ch, pos[0])["error"]


class BalancePicture(diagrams.RedrawnFigure):
    """Notebook 04's widget picture (thesis 3.3): the support polygon, its centre and
    the projected CoM from above (left), the pose and its CoM from the side (right).

    ``picture(character, b, positions)`` with ``b`` from
    :func:`jumplab.balance.character_balance` and ``positions`` (J, 3) m returns the
    Figure, drawn the first time and moved in place after (:class:`RedrawnFigure`).
    """

    figsize = (8, 4)

    def build(self, fig, character, b, positions):
        top, side = fig.subplots(1, 2)
        centre = balance.polygon_centre(b["corners"])
        diagrams.support_polygon(b["corners"], b["com"], centre, ax=top)
        top.set_xlim(-0.3, 0.3)
        top.set_ylim(-0.3, 0.3)
        diagrams.skeleton_2d(character, positions, "side", ax=side)
        side.plot(b["com"][2], b["com"][1], "o", color="#c62828")
        side.set_xlim(-0.6, 0.6)

    def move(self, fig, character, b, positions):
        top, side = fig.axes
        centre = balance.polygon_centre(b["corners"])
        diagrams.move_support_polygon(top, b["corners"], b["com"], centre)
        n = diagrams.move_skeleton_2d(side.lines, character, positions, "side")
        side.lines[n].set_data([b["com"][2]], [b["com"][1]])
