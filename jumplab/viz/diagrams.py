"""Small teaching diagrams for the notebooks (matplotlib).

Each function draws one idea of the thesis on a given (or new) Axes and returns
the Axes: the spring across a bent joint (Figure 3.2/3.3), a leg or whole
skeleton in side or front view, the support polygon with the centre of mass
(section 3.3), and the steps of cyclic coordinate descent (Algorithm 3.1).
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "joint_spring",
    "skeleton_2d",
    "move_skeleton_2d",
    "support_polygon",
    "move_support_polygon",
    "ccd_steps",
    "RedrawnFigure",
]

_VIEWS = {"side": (2, 1), "front": (0, 1), "top": (0, 2)}


def _ax(ax, figsize=(4, 4)):
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=figsize)
    return ax


def joint_spring(theta, r=0.05, length=0.3, ax=None):
    """Two blocks of width ``r`` hinged at an edge, bent to ``theta``, with the stretched band.

    Thesis Figures 3.2 and 3.3: the centre of rotation sits at the inner edge of
    the blocks; the band on the outer edge stretches by s = 2 r cos(theta/2).
    """
    ax = _ax(ax)
    th = float(theta)
    # block 1 along +x from the hinge (origin), block 2 at angle theta from it; each
    # block lies on the side away from the other, so the hinge is their inner corner
    u1, n1 = np.array([1.0, 0.0]), np.array([0.0, -1.0])
    u2, n2 = np.array([np.cos(th), np.sin(th)]), np.array([-np.sin(th), np.cos(th)])
    for u, n, colour in ((u1, n1, "#90a4ae"), (u2, n2, "#b0bec5")):
        corners = np.array([[0, 0], length * u, length * u + r * n, r * n])
        ax.fill(corners[:, 0], corners[:, 1], color=colour, ec="k", lw=1)
    a, b = r * n1, r * n2  # outer corners at the hinge: the band runs between them
    ax.plot([a[0], b[0]], [a[1], b[1]], color="#c62828", lw=3)
    ax.plot(0, 0, "ko", ms=5)
    s = np.linalg.norm(a - b)
    ax.set_title(
        f"theta = {np.degrees(th):.0f} deg: s = {s * 100:.2f} cm\n"
        "(red: the band; dot: centre of rotation)",
        fontsize=9,
    )
    ax.set_aspect("equal")
    ax.axis("off")
    return ax


def skeleton_2d(
    character, positions, view="side", ax=None, color="k", alpha=1.0, label=None, joints=True
):
    """Draw a pose (J, 3) as bones between each joint and its parent, in a 2-D view."""
    ax = _ax(ax)
    bones, joint_xy = _skeleton_xy(character, positions, view)
    for n, (x, y) in enumerate(bones):
        ax.plot(
            x,
            y,
            color=color,
            alpha=alpha,
            lw=2,
            solid_capstyle="round",
            label=label if n == 0 else None,
        )
    if joints:
        ax.plot(*joint_xy, "o", color=color, alpha=alpha, ms=3)
    ax.set_aspect("equal")
    ax.set_xlabel({"side": "forward z (m)", "front": "sideways x (m)", "top": "x (m)"}[view])
    ax.set_ylabel("z (m)" if view == "top" else "height y (m)")
    return ax


def _skeleton_xy(character, positions, view):
    """The (x, y) in m of each bone :func:`skeleton_2d` draws (joint to parent, the
    ilium and sole helpers left out) and of the joints, in ``view``."""
    skel = character.skeleton
    i, j = _VIEWS[view]
    p = np.asarray(positions, dtype=float)
    bones = [
        ([p[skel.parents[k], i], p[k, i]], [p[skel.parents[k], j], p[k, j]])
        for k in range(1, len(skel))
        if not skel.names[k].startswith(("ilium", "sole"))
    ]
    return bones, (p[:, i], p[:, j])


def move_skeleton_2d(lines, character, positions, view="side"):
    """Move the lines :func:`skeleton_2d` drew (its bones, then its joints if drawn, in
    that order) to a new pose, in place: the picture of drawing it anew, without new
    artists (a live widget's redraw, issue 14). Returns how many lines it moved."""
    bones, joint_xy = _skeleton_xy(character, positions, view)
    moved = 0
    for line, xy in zip(lines, [*bones, joint_xy]):
        line.set_data(*xy)
        moved += 1
    return moved


def support_polygon(corners, com, centre=None, ax=None):
    """Top view of the support quad, its centre and the CoM's ground projection (section 3.3)."""
    ax = _ax(ax)
    c = np.asarray(corners, dtype=float)
    loop = np.vstack([c, c[:1]])
    ax.fill(loop[:, 0], loop[:, 2], color="#c8e6c9", ec="#2e7d32", label="support polygon")
    if centre is not None:
        ax.plot(centre[0], centre[2], "+", color="#2e7d32", ms=12, mew=2, label="centre")
    ax.plot(com[0], com[2], "o", color="#c62828", label="CoM (projected)")
    if centre is not None:
        ax.annotate(
            "",
            xy=(com[0], com[2]),
            xytext=(centre[0], centre[2]),
            arrowprops={"arrowstyle": "->", "color": "#c62828"},
        )
    ax.set(xlabel="sideways x (m)", ylabel="forward z (m)", aspect="equal")
    ax.legend(fontsize=8, loc="upper right")
    return ax


def move_support_polygon(ax, corners, com, centre=None):
    """Move what :func:`support_polygon` drew on ``ax`` (the first polygon, lines and
    annotation of the Axes) to new corners, CoM and centre (m), in place: the picture of
    drawing it anew (a live widget's redraw, issue 14)."""
    c = np.asarray(corners, dtype=float)
    loop = np.vstack([c, c[:1]])
    ax.patches[0].set_xy(np.column_stack((loop[:, 0], loop[:, 2])))
    lines = list(ax.lines)
    if centre is not None:
        lines.pop(0).set_data([centre[0]], [centre[2]])
        arrow = ax.texts[0]
        arrow.xy = (com[0], com[2])
        arrow.set_position((centre[0], centre[2]))
    lines[0].set_data([com[0]], [com[2]])


def ccd_steps(points_history, target, ax=None):
    """Draw the successive poses of a planar chain during CCD, lightest first, and the target."""
    ax = _ax(ax)
    hist = [np.asarray(h, dtype=float) for h in points_history]
    n = len(hist)
    for k, pts in enumerate(hist):
        alpha = 0.15 + 0.85 * (k + 1) / n
        ax.plot(pts[:, 0], pts[:, 1], "-o", color="#1565c0", alpha=alpha, ms=3, lw=2)
    ax.plot(*np.asarray(target)[:2], "x", color="#c62828", ms=10, mew=2, label="target")
    ax.set_aspect("equal")
    ax.legend(fontsize=8)
    return ax


class RedrawnFigure:
    """A live widget's figure drawn once and then moved in place (issue 14).

    Subclasses give ``figsize`` (in) and two methods of the same arguments:
    ``build(fig, *args)`` draws the picture on a new Figure the first time, and
    ``move(fig, *args)`` moves the artists it drew (``set_data``, ``set_xy``) on every
    later call. Each Axes' data limits are then recomputed and its autoscaled limits
    updated, so the picture is the one ``build`` would draw anew, without the new
    Figure, Axes, ticks and lines a redraw of notebooks 04 and 05 spent a third of its
    CPU time on. The Figure is not pyplot's (a notebook cell does not show it by itself).
    """

    figsize = (6.4, 4.8)

    def __init__(self):
        self.fig = None

    def __call__(self, *args):
        if self.fig is None:
            from matplotlib.figure import Figure

            self.fig = Figure(figsize=self.figsize)
            self.build(self.fig, *args)
        else:
            self.move(self.fig, *args)
            for ax in self.fig.axes:
                ax.relim()
                ax.autoscale_view()
        return self.fig

    def build(self, fig, *args):  # pragma: no cover - every subclass has its own
        raise NotImplementedError

    def move(self, fig, *args):  # pragma: no cover - every subclass has its own
        raise NotImplementedError
