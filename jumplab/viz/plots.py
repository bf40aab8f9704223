"""Matplotlib views of a jump (thesis chapter 4 and the figures and tables of chapter 5).

Everything here only reads a :class:`jumplab.JumpResult` (or a
:class:`jumplab.sampling.SampleField`); nothing re-runs a stage.

=====================  ===============  ============================================
function               thesis           draws
=====================  ===============  ============================================
:func:`project`        4.2              3-D points onto a camera preset's 2-D plane
:func:`animate`        4.2              the jump as self-contained HTML (JavaScript)
:func:`strip`          4.2, Tables 5.2  animation strip: frames side by side
:func:`strip_grid`     Tables 5.2-5.7   one strip per trial, rows labelled
:func:`composite`      Fig. 4.1-4.3     layered frames, marker trails, ghosts
:func:`field_scatter`  Fig. 3.4, 3.5    the sample field in 3-D, coloured
:func:`field_slices`   Fig. 3.5         2-D slices through the sample field
:func:`time_curves`    3.3, 3.6         heights, energy, joint angles, balance error
=====================  ===============  ============================================

Camera presets (y is up, the character faces +z):

* ``"side"``: horizontal z, vertical y. Seen from the character's right side, so
  a forward jump runs left to right, as the thesis's strips read.
* ``"front"``: horizontal x, vertical y, seen from in front (the character's
  left, +x, is on the right of the picture).
* ``"top"``: horizontal x, vertical z.
* ``"follow"``: the side view with the camera centred on the pelvis in every
  frame (a static :func:`project` is the same as ``"side"``).

Figures are made with :class:`matplotlib.figure.Figure` directly, not through
pyplot, so nothing is shown twice in a notebook and no global state changes;
nothing calls ``plt.show()``. Output is deterministic: the same result gives
the same pixels and the same HTML.

The character is drawn blocky, as the thesis's Unity model: one rectangle per
bone (joint to parent), the helper bones pelvis -> ilium and ankle -> sole
left out, a block per foot (heel to toe), painted far to near for the camera.
"""

from __future__ import annotations

import hashlib
import re
from numbers import Integral

import numpy as np
from matplotlib.animation import FuncAnimation
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.cm import ScalarMappable
from matplotlib.collections import PolyCollection
from matplotlib.colors import Normalize, to_rgba
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Rectangle

from ..controller import STAGES, Animation, JumpResult
from ..errors import JumpError, as_vector, check_in_range, check_positive
from ..scene import Scene

__all__ = [
    "VIEWS",
    "project",
    "animate",
    "strip",
    "strip_grid",
    "composite",
    "field_scatter",
    "field_slices",
    "time_curves",
]

#: Camera presets accepted by every ``view=`` argument.
VIEWS = ("side", "front", "top", "follow")

# (horizontal axis, vertical axis) of the world for each view
_PLANE = {"side": (2, 1), "front": (0, 1), "top": (0, 2), "follow": (2, 1)}
# (world axis, sign): larger value = nearer the camera (painted later)
_DEPTH = {"side": (0, -1.0), "front": (2, 1.0), "top": (1, 1.0), "follow": (0, -1.0)}
_LABELS = {
    "side": ("z (m)", "y (m)"),
    "front": ("x (m)", "y (m)"),
    "top": ("x (m)", "z (m)"),
    "follow": ("z (m)", "y (m)"),
}

#: Light shading of the stages in :func:`time_curves` (windup, thrust, air).
STAGE_COLORS = {"windup": "#fde3c0", "thrust": "#f9c9cf", "air": "#cfe5f7"}

_BODY_COLORS = {"torso": "#5b7db1", "left": "#e08a4b", "right": "#5fa463"}
_EDGE = "#1f1f1f"
_HELPERS = ("ilium", "sole")  # helper bones, not drawn
# child joint name (without side suffix) -> (half width, extension past both ends), m
_BONE_SHAPE = {
    "spine": (0.11, 0.03),
    "neck": (0.12, 0.02),
    "head": (0.09, 0.02),
    "hip": (0.07, 0.07),
    "knee": (0.055, 0.03),
    "ankle": (0.045, 0.03),
    "toe": (0.025, 0.01),
    "heel": (0.025, 0.01),
}
_TRAIL_JOINTS = ("pelvis", "hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r")
_MARGIN = 0.25  # m of empty space around the drawn motion


# --------------------------------------------------------------------------- checks


def _check_view(view) -> str:
    if view not in VIEWS:
        raise JumpError(f"view must be one of {VIEWS}, got {view!r}")
    return view


def _check_int(name, value, low=1) -> int:
    if isinstance(value, bool) or not isinstance(value, Integral) or value < low:
        raise JumpError(f"{name} must be a whole number >= {low}, got {value!r}")
    return int(value)


def _check_result(result) -> Animation:
    if not isinstance(result, JumpResult):
        raise JumpError(
            f"result must be a jumplab.JumpResult (from jumplab.simulate), "
            f"got {type(result).__name__}"
        )
    an = result.animation
    if an is None or len(an) < 1:
        raise JumpError("result has an empty animation: nothing to draw")
    return an


def _check_scene(scene, result=None) -> Scene:
    """``None`` (flat ground, simulate's default), a Scene, or anything with ``.scene`` (a Trial)."""
    if scene is None:
        scene = Scene.flat()
    elif not isinstance(scene, Scene) and isinstance(getattr(scene, "scene", None), Scene):
        scene = scene.scene
    if not isinstance(scene, Scene):
        raise JumpError(
            f"scene must be a jumplab.Scene or a jumplab.trials.Trial, got {type(scene).__name__}"
        )
    surf = getattr(result, "landing_surface", None)
    if surf is not None and surf >= len(scene.boxes):
        raise JumpError(
            f"scene has {len(scene.boxes)} boxes but the result landed on box {surf}: pass the "
            f"scene the jump was simulated in (scene=trial.scene)"
        )
    return scene


def _check_ax(ax, three_d=False):
    if ax is None:
        return None
    if not hasattr(ax, "figure") or not hasattr(ax, "add_collection"):
        raise JumpError(f"ax must be a matplotlib Axes, got {type(ax).__name__}")
    if three_d and not hasattr(ax, "zaxis"):
        raise JumpError("ax must be a 3-D Axes (projection='3d') for field_scatter")
    return ax


def _new_figure(figsize, dpi=100, canvas=True) -> Figure:
    fig = Figure(figsize=figsize, dpi=dpi)
    if canvas:
        FigureCanvasAgg(fig)
    return fig


# --------------------------------------------------------------------------- projection


def project(points, view="side") -> np.ndarray:
    """Project world points onto a camera preset's picture plane (thesis 4.2).

    Parameters
    ----------
    points : array_like, (..., 3)
        World positions, m (y up, the character faces +z).
    view : {"side", "front", "top", "follow"}
        ``"side"`` -> (z, y); ``"front"`` -> (x, y); ``"top"`` -> (x, z);
        ``"follow"`` is ``"side"`` re-centred per frame by the animations, and
        the same as ``"side"`` here.

    Returns
    -------
    ndarray, (..., 2)
        (horizontal, vertical) picture coordinates, m.

    Raises
    ------
    JumpError
        For an unknown view or points whose last axis is not 3.
    """
    h, v = _PLANE[_check_view(view)]
    p = as_vector("points", points)
    return np.stack([p[..., h], p[..., v]], axis=-1)


def _depth(points, view) -> np.ndarray:
    k, s = _DEPTH[view]
    return s * np.asarray(points)[..., k]


# --------------------------------------------------------------------------- the body


def _bones(names, parents):
    """(parent index, child index, half width, extension, colour group) of every drawn bone."""
    out = []
    ix = {n: i for i, n in enumerate(names)}
    for j, p in enumerate(parents):
        if p < 0:
            continue
        name = names[j]
        base, _, side = name.rpartition("_") if name[-2:] in ("_l", "_r") else (name, "", "")
        if base in _HELPERS:
            continue
        half, ext = _BONE_SHAPE.get(base, (0.04, 0.02))
        group = {"l": "left", "r": "right"}.get(side, "torso")
        out.append((int(p), j, half, ext, group))
    for s, group in (("l", "left"), ("r", "right")):  # a block per foot, heel to toe
        if f"heel_{s}" in ix and f"toe_{s}" in ix:
            out.append((ix[f"heel_{s}"], ix[f"toe_{s}"], 0.03, 0.0, group))
    return out


class _Body:
    """Every frame's bone rectangles in a view, ready for PolyCollections."""

    def __init__(self, an: Animation, view: str):
        bones = _bones(list(an.joint_names), _parents(an))
        self.view = view
        a = np.array([b[0] for b in bones])
        c = np.array([b[1] for b in bones])
        half = np.array([b[2] for b in bones])[:, None]
        ext = np.array([b[3] for b in bones])[:, None]
        self.colors = np.array([to_rgba(_BODY_COLORS[b[4]]) for b in bones])
        p2 = project(an.positions, view)  # (F, J, 2)
        pa, pc = p2[:, a], p2[:, c]
        d = pc - pa
        length = np.linalg.norm(d, axis=-1, keepdims=True)
        u = np.where(length > 1e-9, d / np.maximum(length, 1e-12), np.array([0.0, 1.0]))
        n = np.stack([-u[..., 1], u[..., 0]], axis=-1) * half
        a0, c0 = pa - u * ext, pc + u * ext
        self.quads = np.stack([a0 + n, c0 + n, c0 - n, a0 - n], axis=-2)  # (F, B, 4, 2)
        dep = _depth(an.positions, view)
        self.order = np.argsort(0.5 * (dep[:, a] + dep[:, c]), axis=1, kind="stable")
        self.points = p2
        self.pelvis = p2[:, 0]
        lo = self.quads.min(axis=(1, 2))
        hi = self.quads.max(axis=(1, 2))
        self.lo, self.hi = lo, hi  # (F, 2) per-frame extent of the drawn body

    def verts(self, i, offset=(0.0, 0.0)):
        o = self.order[i]
        return self.quads[i, o] + np.asarray(offset), self.colors[o]

    def collection(self, i, offset=(0.0, 0.0), alpha=1.0, **kw):
        v, col = self.verts(i, offset)
        pc = PolyCollection(list(v), facecolors=col, edgecolors=_EDGE, linewidths=0.6, **kw)
        pc.set_alpha(alpha)
        return pc


def _parents(an: Animation) -> np.ndarray:
    """Parent index of every joint of the animation, -1 for the root.

    An Animation stores joint names only; the tree is the thesis character's
    (:func:`jumplab.thesis_character`, whatever its springs or mass), looked up
    by name, so an animation of any subset of its joints can be drawn.
    """
    if "thesis" not in _PARENT_NAMES:
        from ..character import thesis_character

        sk = thesis_character().skeleton
        _PARENT_NAMES["thesis"] = {
            n: (sk.names[p] if p >= 0 else None) for n, p in zip(sk.names, sk.parents)
        }
    known = _PARENT_NAMES["thesis"]
    names = list(an.joint_names)
    unknown = [n for n in names if n not in known]
    if unknown:
        raise JumpError(f"cannot draw joints {unknown}: not joints of the thesis character")
    return np.array([names.index(known[n]) if known[n] in names else -1 for n in names])


_PARENT_NAMES: dict = {}


# --------------------------------------------------------------------------- the scene


def _window(body: _Body, frames, view, scene, target, follow):
    """Picture window (x0, x1, y0, y1) in m: fixed over ``frames`` or, for follow, its size."""
    lo = body.lo[frames].min(0)
    hi = body.hi[frames].max(0)
    if follow:
        size = (body.hi[frames] - body.lo[frames]).max(0) + 2 * _MARGIN
        return size
    pts = [lo, hi]
    if target is not None:
        pts.append(project(target, view))
    if view != "top":
        pts.append(np.array([lo[0], scene.ground_height]))
    for b in scene.boxes:
        blo, bhi = project(b.lo, view), project(b.hi, view)
        if bhi[0] >= lo[0] - 0.5 and blo[0] <= hi[0] + 0.5:  # near the motion: show it all
            pts += [np.maximum(blo, lo - 1.0), np.minimum(bhi, hi + 1.0)]
    pts = np.array(pts)
    a, b = pts.min(0) - _MARGIN, pts.max(0) + _MARGIN
    return np.array([a[0], b[0], a[1], b[1]])


def _draw_scene(ax, scene, view, target, offset=(0.0, 0.0), span=None, clip=None, zorder=1):
    """Ground, boxes and the target marker, shifted by ``offset``; returns the artists."""
    ox, oy = offset
    arts = []
    if view != "top" and span is not None:
        g = scene.ground_height + oy
        x0, x1 = span[0] + ox, span[1] + ox
        depth = max(span[3] - span[2], 1.0)
        arts.append(
            ax.add_patch(
                Rectangle(
                    (x0, g - depth),
                    x1 - x0,
                    depth,
                    facecolor="#e9e4d8",
                    edgecolor="none",
                    zorder=zorder,
                )  # fmt: skip
            )
        )
        arts += ax.plot([x0, x1], [g, g], color="#6b6256", lw=1.2, zorder=zorder + 0.1)
    for b in sorted(scene.boxes, key=lambda b: -_depth(np.asarray(b.center), view)):
        blo, bhi = project(b.lo, view), project(b.hi, view)
        arts.append(
            ax.add_patch(
                Rectangle(
                    (blo[0] + ox, blo[1] + oy),
                    *(bhi - blo),
                    facecolor="#c9c4bb",
                    edgecolor="#6b6256",
                    lw=0.8,
                    zorder=zorder + 0.2,
                    alpha=0.9,
                )  # fmt: skip
            )
        )
    if target is not None:
        t = project(target, view)
        arts += ax.plot([t[0] + ox], [t[1] + oy], marker="x", color="#c0392b", ms=8, mew=2,
                        ls="none", zorder=zorder + 50, label="target")  # fmt: skip
    if clip is not None:
        for a in arts:
            a.set_clip_path(clip)
    return arts


# --------------------------------------------------------------------------- animate


def _playback_indices(an: Animation, fps, speed, max_frames):
    """Frames to show for playback at ``fps`` (speed x real time), the landing frame last."""
    idx = an.capture_indices(fps / speed)
    if idx[-1] != len(an) - 1:
        idx = np.append(idx, len(an) - 1)
    if max_frames is not None and len(idx) > max_frames:
        idx = idx[np.unique(np.round(np.linspace(0, len(idx) - 1, max_frames)).astype(int))]
    return idx


def animate(result, view="side", fps=30, speed=1.0, max_frames=None, scene=None,
            figsize=None, dpi=80, html_id=None) -> str:  # fmt: skip
    """The jump as a matplotlib animation in self-contained HTML (thesis 4.2).

    The HTML (``FuncAnimation.to_jshtml``) carries its frames as embedded PNGs
    and its own JavaScript player, so it works without the widget front end
    (``IPython.display.HTML(animate(res))``, or written to a file).

    Parameters
    ----------
    result : JumpResult
    view : {"side", "front", "top", "follow"}
        Camera preset (see :func:`project`); ``"follow"`` keeps the pelvis centred.
    fps : float
        Playback frames per second, > 0. The simulation's frames (``dt`` = 1/60 s)
        are subsampled to the nearest frame every ``speed / fps`` s of simulated
        time; the landing frame is always the last.
    speed : float
        Playback speed relative to real time, > 0 (0.25 = slow motion).
    max_frames : int, optional
        Cap on the number of frames (evenly thinned), >= 1.
    scene : Scene or Trial, optional
        The scene the jump was simulated in (default flat ground), drawn with the
        target marker.
    figsize : 2 floats, optional
        Inches; default 3.6 high and as wide as the picture needs (3 to 7.2).
    dpi : float
        Pixels per inch of each frame (small keeps the HTML light and fast).
    html_id : str, optional
        DOM id of the player. By default a hash of the frames (deterministic
        output; two identical animations on one page then share an id).

    Returns
    -------
    str
        HTML; each frame titled with its stage and time.
    """
    an = _check_result(result)
    view = _check_view(view)
    fps = float(check_positive("fps", fps, "frames/s"))
    speed = float(check_positive("speed", speed))
    if max_frames is not None:
        max_frames = _check_int("max_frames", max_frames)
    scene = _check_scene(scene, result)
    idx = _playback_indices(an, fps, speed, max_frames)
    body = _Body(an, view)
    follow = view == "follow"
    target = np.asarray(result.spec.target)
    # the base canvas's draw is a no-op: FuncAnimation's draw_idle then costs nothing and
    # each frame is drawn once, by savefig (an Agg canvas would draw every frame twice)
    if figsize is not None:
        figsize = check_positive("figsize", figsize, "in")
        if figsize.shape != (2,):
            raise JumpError(f"figsize must be (width, height) in inches, got {figsize!r}")
        figsize = tuple(float(v) for v in figsize)
    else:
        w = 3.6
        if not follow:
            s = _window(body, np.arange(len(an)), view, scene, target, False)
            w = float(np.clip(0.75 + 2.7 * (s[1] - s[0]) / (s[3] - s[2]), 3.0, 7.2))
        figsize = (w if not follow else 6.0, 3.6)
    fig = _new_figure(figsize, dpi, canvas=False)
    box = (
        0.6 / figsize[0],
        0.14,
        1 - 0.75 / figsize[0],
        0.76,
    )  # left, bottom, width, height (figure fractions)
    ax = fig.add_axes(box)
    all_frames = np.arange(len(an))
    if follow:
        size = _window(body, all_frames, view, scene, target, True)
        span = np.array([body.lo[:, 0].min() - size[0], body.hi[:, 0].max() + size[0],
                         body.lo[:, 1].min() - size[1], body.hi[:, 1].max() + size[1]])  # fmt: skip
        aspect = (box[3] * figsize[1]) / (box[2] * figsize[0])  # axes height / width
        size = np.array([max(size[0], size[1] / aspect), 0.0])
        size[1] = size[0] * aspect  # the window has the axes' shape: equal scales
    else:
        span = _window(body, all_frames, view, scene, target, False)
    _draw_scene(ax, scene, view, target, span=span)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(_LABELS[view][0])
    ax.set_ylabel(_LABELS[view][1])
    if not follow:
        ax.set_xlim(span[0], span[1])
        ax.set_ylim(span[2], span[3])
    poly = PolyCollection([], edgecolors=_EDGE, linewidths=0.6, zorder=10)
    ax.add_collection(poly)
    title = ax.set_title("")

    def draw(k):
        i = int(idx[k])
        v, col = body.verts(i)
        poly.set_verts(list(v))
        poly.set_facecolor(col)
        title.set_text(f"{an.stage[i]}   t = {an.times[i]:.2f} s")
        if follow:
            c = body.pelvis[i]
            ax.set_xlim(c[0] - size[0] / 2, c[0] + size[0] / 2)
            ax.set_ylim(c[1] - size[1] / 2, c[1] + size[1] / 2)
        return poly, title

    anim = FuncAnimation(fig, draw, frames=len(idx), init_func=lambda: draw(0),
                         interval=1000.0 / fps, repeat=True, blit=False)  # fmt: skip
    html = anim.to_jshtml(fps=fps, default_mode="loop")
    m = re.search(r"_anim_img([0-9a-f]+)", html)
    if m:
        old = m.group(1)
        new = html_id or hashlib.sha1(html.replace(old, "").encode()).hexdigest()[:32]
        if not re.fullmatch(r"[A-Za-z0-9_]+", new):
            raise JumpError(f"html_id must be letters, digits and '_', got {html_id!r}")
        html = html.replace(old, new)
    return html


# --------------------------------------------------------------------------- strips


def _strip_frames(an, every, rate, include_last):
    idx = an.capture_indices(rate)[::every]
    if include_last and idx[-1] != len(an) - 1:
        idx = np.append(idx, len(an) - 1)
    return idx


class _StripLayout:
    """Which frames a strip shows and the window (x0, y0) of each panel; size W x H."""

    def __init__(self, result, every, rate, view, scene, include_last):
        self.an = _check_result(result)
        self.view = _check_view(view)
        self.every = _check_int("every", every)
        self.rate = float(check_positive("rate", rate, "Hz"))
        self.scene = _check_scene(scene, result)
        self.target = np.asarray(result.spec.target)
        self.frames = _strip_frames(self.an, self.every, self.rate, include_last)
        self.body = _Body(self.an, self.view)
        if self.view == "follow":
            w, h = _window(self.body, self.frames, self.view, self.scene, self.target, True)
            c = self.body.pelvis[self.frames]
            self.origins = c - [w / 2, h / 2]
            self.span = None
        else:
            s = _window(self.body, np.arange(len(self.an)), self.view, self.scene, self.target,
                        False)  # fmt: skip
            w, h = s[1] - s[0], s[3] - s[2]
            self.origins = np.tile([s[0], s[2]], (len(self.frames), 1))
            self.span = s
        self.size = np.array([w, h])

    def fit(self, size):
        """Grow every panel to ``size`` (W, H), keeping its content centred."""
        grow = np.asarray(size) - self.size
        self.origins = self.origins - grow / 2
        self.size = np.asarray(size, dtype=float)


_GAP = 0.06  # gap between panels, as a fraction of the panel width


def _draw_strip(ax, lay: _StripLayout, ncols=None, label_rows=True):
    w, h = lay.size
    gap = _GAP * w
    an = lay.an
    labels = []
    for k, i in enumerate(lay.frames):
        x0 = k * (w + gap)
        ox, oy = np.array([x0, 0.0]) - lay.origins[k]
        clip = Rectangle((x0, 0.0), w, h, transform=ax.transData)
        win = np.array([lay.origins[k][0], lay.origins[k][0] + w,
                        lay.origins[k][1], lay.origins[k][1] + h])  # fmt: skip
        _draw_scene(ax, lay.scene, lay.view, lay.target, (ox, oy), span=win, clip=clip)
        pc = lay.body.collection(i, (ox, oy), zorder=10)
        pc.set_gid(f"panel:{k}")
        pc.set_clip_path(clip)
        ax.add_collection(pc)
        ax.add_patch(Rectangle((x0, 0.0), w, h, fill=False, edgecolor="#999999", lw=0.8,
                               zorder=20))  # fmt: skip
        t = ax.text(x0 + w / 2, -0.03 * h, f"{an.times[i]:.2f} s\n{an.stage[i]}", ha="center",
                    va="top", fontsize=8)  # fmt: skip
        t.set_gid("panel-label")
        labels.append(t)
    n = ncols if ncols is not None else len(lay.frames)
    ax.set_xlim(-gap / 2, n * (w + gap) - gap / 2)
    ax.set_ylim(-0.22 * h, h * 1.01)
    ax.set_aspect("equal", adjustable="box")
    ax.set_anchor("W")
    ax.set_xticks([])
    ax.set_yticks([])
    for s in ax.spines.values():
        s.set_visible(False)
    return labels


def strip(result, every=5, rate=10, view="side", ax=None, scene=None, include_last=False,
          panel_height=1.8):  # fmt: skip
    """Animation strip: captured frames side by side, left to right (thesis 4.2, Tables 5.2-5.7).

    "Frame data was collected at a rate of 1 frame per 0.1s of simulation time
    ... We show one of five frames in the tables" (chapter 5).

    Parameters
    ----------
    result : JumpResult
    every : int
        Show one of every ``every`` captured frames, >= 1 (thesis: 5).
    rate : float
        Capture rate, Hz, > 0 (thesis: 10, a frame every 0.1 s).
    view : {"side", "front", "top", "follow"}
        ``"follow"`` centres each panel on the pelvis; the others use one fixed
        camera for all panels (as the thesis's), covering the whole motion.
    ax : matplotlib Axes, optional
        Draw into it (all panels in one Axes); default a new Figure.
    scene : Scene or Trial, optional
        Drawn in every panel (default flat ground).
    include_last : bool
        Add the landing frame as a last panel if the capture skipped it.
    panel_height : float
        Inches per panel for a new figure.

    Returns
    -------
    Figure, or the given Axes
        Panel ``k`` is the PolyCollection with gid ``"panel:k"``; each label
        (gid ``"panel-label"``) holds the frame's time (s, two decimals) and stage.
    """
    _check_ax(ax)
    lay = _StripLayout(result, every, rate, view, scene, include_last)
    check_positive("panel_height", panel_height, "in")
    own = ax is None
    if own:
        n = len(lay.frames)
        w, h = lay.size
        pw = panel_height * w / h
        fig = _new_figure((min(max(n * pw * (1 + _GAP), 2.5), 20.0), panel_height * 1.35))
        ax = fig.add_axes([0.01, 0.02, 0.98, 0.9])
    _draw_strip(ax, lay)
    if own:
        ax.set_title(f"one of every {lay.every} frames captured at {lay.rate:g} Hz "
                     f"({result.status})", fontsize=9)  # fmt: skip
        return ax.figure
    return ax


def strip_grid(results, every=5, rate=10, view="side", scenes=None, include_last=False,
               row_height=1.6) -> Figure:  # fmt: skip
    """One strip per trial, one row each, labelled (the layout of Tables 5.2-5.7).

    Every row uses the same scale (the largest panel of all rows), so the
    character is the same size throughout and the rows can be compared.

    Parameters
    ----------
    results : dict
        Row label -> JumpResult, or -> (JumpResult, Scene or Trial).
    every, rate, view, include_last
        As for :func:`strip`.
    scenes : dict, optional
        Row label -> Scene or Trial, for rows given as plain results.
    row_height : float
        Inches per row.

    Returns
    -------
    Figure
        One Axes per row, in the order of ``results``.
    """
    if not isinstance(results, dict) or not results:
        raise JumpError("results must be a non-empty dict of row label -> JumpResult")
    if scenes is not None and not isinstance(scenes, dict):
        raise JumpError(f"scenes must be a dict of row label -> Scene, got {type(scenes).__name__}")
    check_positive("row_height", row_height, "in")
    layouts = []
    for name, r in results.items():
        sc = (scenes or {}).get(name)
        if isinstance(r, tuple):
            if len(r) != 2:
                raise JumpError(f"results[{name!r}] must be a JumpResult or (JumpResult, scene)")
            r, sc = r
        layouts.append(_StripLayout(r, every, rate, view, sc, include_last))
    size = np.max([lay.size for lay in layouts], axis=0)
    ncols = max(len(lay.frames) for lay in layouts)
    for lay in layouts:
        lay.fit(size)
    pw = row_height * 0.8 * size[0] / size[1]
    fig = _new_figure((min(2.2 + ncols * pw * (1 + _GAP), 22.0), row_height * len(layouts) + 0.4))
    axes = fig.subplots(len(layouts), 1, squeeze=False)[:, 0]
    fig.subplots_adjust(left=0.16, right=0.99, top=1 - 0.3 / fig.get_figheight(), bottom=0.01,
                        hspace=0.05)  # fmt: skip
    for ax, name, lay in zip(axes, results, layouts):
        _draw_strip(ax, lay, ncols=ncols)
        ax.set_ylabel(str(name), rotation=0, ha="right", va="center", fontsize=9)
    fig.suptitle(f"one of every {layouts[0].every} frames captured at {layouts[0].rate:g} Hz",
                 fontsize=10)  # fmt: skip
    return fig


# --------------------------------------------------------------------------- composite


def _layer_images(body, frames, window, px):
    """Each frame's body alone, rendered to an RGBA image of ``px`` (width, height) pixels.

    The body's own coverage is the matte, so the layering needs no hand painting
    (the thesis matte-painted every layer, 4.2).
    """
    dpi = 100
    fig = _new_figure((px[0] / dpi, px[1] / dpi), dpi)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_axis_off()
    fig.patch.set_alpha(0.0)
    ax.patch.set_alpha(0.0)
    ax.set_xlim(window[0], window[1])
    ax.set_ylim(window[2], window[3])
    out = []
    for i in frames:
        pc = body.collection(i)
        ax.add_collection(pc)
        fig.canvas.draw()
        out.append(np.asarray(fig.canvas.buffer_rgba()).copy())
        pc.remove()
    return out


def composite(result, rate=10, view="side", alpha=0.75, every=1, scene=None, trails=False,
              trail_rate=10, ghost_every=None, ghost_alpha=0.3, layers=True, include_last=True,
              width=7.0, height_max=8.0, ax_title=True) -> Figure:  # fmt: skip
    """Composite frames in one image (thesis Figures 4.3 and 5.1), optional trails and ghosts.

    Frames captured at ``rate`` Hz are layered automatically: each is rendered
    alone (its own pixels are the matte), earlier frames beneath, and every
    layer above the first at ``alpha`` opacity ("layers above the first were
    given an opacity of 75%", 4.2).

    Parameters
    ----------
    result : JumpResult
    rate : float
        Capture rate of the layers, Hz, > 0 (thesis: 10).
    view : {"side", "front", "top", "follow"}
        ``"follow"`` is drawn as ``"side"`` (a composite needs one fixed camera).
    alpha : float
        Opacity of the layers above the first, in (0, 1] (thesis: 0.75).
    every : int
        Layer one of every ``every`` captured frames, >= 1.
    scene : Scene or Trial, optional
        Drawn beneath (default flat ground); the target is marked.
    trails : bool
        Marker trails (Figure 4.1): a point every 1/``trail_rate`` s on the pelvis
        and each leg joint, one colour per joint, with a legend.
    trail_rate : float
        Markers per second of simulated time, > 0 (thesis: 10).
    ghost_every : float, optional
        Ghosts (Figure 4.2): semi-transparent copies every ``ghost_every`` s
        (thesis: 0.5 or 0.2), beneath the layers.
    ghost_alpha : float
        Opacity of each ghost, in (0, 1].
    layers : bool
        Draw the layered frames (False: ghosts and/or trails only).
    include_last : bool
        Also layer the landing frame (the last) if the capture skipped it.
    width, height_max : float
        Figure width and largest height, inches (a tall picture is narrowed).
    ax_title : bool
        Title the axes with what is drawn.

    Returns
    -------
    Figure
        Layer ``k`` is the AxesImage with gid ``"layer:k"``, ghosts are
        PolyCollections ``"ghost:k"``, trails are scatters ``"trail:<joint>"``.
    """
    an = _check_result(result)
    view = _check_view(view)
    view = "side" if view == "follow" else view
    rate = float(check_positive("rate", rate, "Hz"))
    alpha = float(check_in_range("alpha", alpha, 0.0, 1.0, low_open=True))
    every = _check_int("every", every)
    trail_rate = float(check_positive("trail_rate", trail_rate, "Hz"))
    ghost_alpha = float(check_in_range("ghost_alpha", ghost_alpha, 0.0, 1.0, low_open=True))
    if ghost_every is not None:
        ghost_every = float(check_positive("ghost_every", ghost_every, "s"))
    width = float(check_positive("width", width, "in"))
    height_max = float(check_in_range("height_max", height_max, 1.5, np.inf, unit="in"))
    scene = _check_scene(scene, result)
    target = np.asarray(result.spec.target)
    body = _Body(an, view)
    win = _window(body, np.arange(len(an)), view, scene, target, False)
    ww, wh = win[1] - win[0], win[3] - win[2]
    # axes box exactly the window's aspect, so the layer images sit pixel on pixel
    left, right, bottom, top = 0.7, 0.2, 0.55, 0.4  # inches
    aw = width - left - right
    ah = aw * wh / ww
    if ah > height_max - bottom - top:  # a tall picture: fit the height instead
        ah = height_max - bottom - top
        aw = ah * ww / wh
        width = aw + left + right
    fig = _new_figure((width, ah + bottom + top))
    fw, fh = fig.get_size_inches()
    ax = fig.add_axes([left / fw, bottom / fh, aw / fw, ah / fh])
    _draw_scene(ax, scene, view, target, span=win)
    frames = _strip_frames(an, every, rate, include_last)
    if ghost_every is not None:
        for k, i in enumerate(an.capture_indices(1.0 / ghost_every)):
            pc = body.collection(i, alpha=ghost_alpha, zorder=3)
            pc.set_gid(f"ghost:{k}")
            ax.add_collection(pc)
    if layers:
        px = (max(int(round(aw * fig.dpi)), 1), max(int(round(ah * fig.dpi)), 1))
        for k, img in enumerate(_layer_images(body, frames, win, px)):
            im = ax.imshow(img, extent=tuple(win), origin="upper", alpha=1.0 if k == 0 else alpha,
                           zorder=5 + k * 1e-3, interpolation="nearest")  # fmt: skip
            im.set_gid(f"layer:{k}")
    if trails:
        names = list(an.joint_names)
        joints = [j for j in _TRAIL_JOINTS if j in names]
        ti = an.capture_indices(trail_rate)
        colors = [f"C{c}" for c in range(len(joints))]
        for j, c in zip(joints, colors):
            p = project(an.joint(j)[ti], view)
            sc = ax.scatter(p[:, 0], p[:, 1], s=14, color=c, edgecolors="white", linewidths=0.4,
                            zorder=50, label=j)  # fmt: skip
            sc.set_gid(f"trail:{j}")
        ax.legend(loc="upper left", fontsize=7, ncol=2, title="markers", title_fontsize=7)
    ax.set_xlim(win[0], win[1])
    ax.set_ylim(win[2], win[3])
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(_LABELS[view][0])
    ax.set_ylabel(_LABELS[view][1])
    if ax_title:
        parts = []
        if layers:
            parts.append(f"{len(frames)} frames at {rate / every:g} Hz, upper layers "
                         f"{alpha:.0%} opaque")  # fmt: skip
        if ghost_every is not None:
            parts.append(f"ghosts every {ghost_every:g} s")
        if trails:
            parts.append(f"markers at {trail_rate:g} Hz")
        ax.set_title("; ".join(parts) or "scene", fontsize=9)
    return fig


# --------------------------------------------------------------------------- sample field


def _field_of(field):
    """(field, chosen) from a SampleField-like object or a JumpResult."""
    chosen = None
    if isinstance(field, JumpResult):
        res = field
        field = res.sample_field
        if field is None:
            raise JumpError("field: this result has no sample field")
        chosen = res.diagnostics.get("chosen_sample")
    pelvis = getattr(field, "pelvis", None)
    if pelvis is None:
        raise JumpError(
            f"field must be a jumplab.sampling.SampleField (or a JumpResult), "
            f"got {type(field).__name__}"
        )
    pelvis = np.asarray(pelvis, dtype=float)
    if pelvis.ndim != 2 or pelvis.shape[1] != 3 or len(pelvis) == 0:
        raise JumpError(f"field.pelvis must be (N, 3) with N >= 1, got shape {pelvis.shape}")
    if chosen is None:
        chosen = getattr(field, "chosen", None)
    return field, pelvis, chosen


def _energy_of(field):
    """Stored elastic energy per sample: the field's, or its geometry's (a torque field)."""
    e = getattr(field, "energy", None)
    if e is None:
        e = getattr(getattr(field, "geometry", None), "energy", None)
    return e


def _mask_of(field, n, show):
    if show == "all":
        return np.ones(n, dtype=bool)
    if show not in ("usable", "feasible"):
        raise JumpError(f"show must be 'usable', 'feasible' or 'all', got {show!r}")
    m = getattr(field, show, None)
    return np.ones(n, dtype=bool) if m is None else np.asarray(m, dtype=bool)


def field_scatter(field, color="energy", ax=None, values=None, show="usable", faint=True,
                  cmap="viridis", chosen=None, elev=18.0, azim=-60.0, size=6.0):  # fmt: skip
    """The sample field as a 3-D scatter (thesis Figures 3.5 and 3.4, section 3.6.1).

    Parameters
    ----------
    field : SampleField, TorqueField or JumpResult
        Anything with ``pelvis`` (N, 3) and, optionally, ``energy``, ``usable``,
        ``candidates``, ``chosen``. A result's field has its pelvis positions
        relative to the start, and the result's chosen sample (after the forced
        degree of bend) is marked.
    color : {"energy", "acceleration"}
        ``"energy"``: stored elastic energy, J, with a colorbar (Figure 3.5), the
        needed ``E_k`` and ``(1 - eps) E_k`` marked on it. ``"acceleration"``:
        ``values`` (N, 3) mapped x, y, z -> r, g, b, each normalised to its own
        range (Figure 3.4, the torque method).
    ax : 3-D Axes, optional
    values : array_like, (N, 3), optional
        Per-sample vectors for ``color="acceleration"`` (default the field's own
        ``acceleration``, as a :class:`jumplab.torque.TorqueField` has); they
        must be finite at the coloured samples.
    show : {"usable", "feasible", "all"}
        Which samples are coloured; the others are faint grey dots (``faint``) or
        hidden.
    cmap : str
    chosen : int, optional
        Sample to mark (default the result's or the field's choice).
    elev, azim, size
        Camera angles (deg) and marker size.

    Returns
    -------
    Figure, or the given Axes
        The coloured samples are the collection with gid ``"samples"``, in
        sample order; ``"candidates"`` and ``"chosen"`` mark the rest.
        Plotted as (x, z, y) so that y is up.
    """
    field, pelvis, default_chosen = _field_of(field)
    chosen = default_chosen if chosen is None else chosen
    n = len(pelvis)
    _check_ax(ax, three_d=True)
    if color not in ("energy", "acceleration"):
        raise JumpError(f"color must be 'energy' or 'acceleration', got {color!r}")
    mask = _mask_of(field, n, show)
    if mask.shape != (n,):
        raise JumpError(f"field.{show} must have shape ({n},), got {mask.shape}")
    if chosen is not None:
        chosen = _check_int("chosen", chosen, 0)
        if chosen >= n:
            raise JumpError(f"chosen must be a sample index in [0, {n}), got {chosen}")
    if color == "energy":
        if values is not None:
            raise JumpError("values is only used with color='acceleration' (energy is the field's)")
        e = _energy_of(field)
        if e is None or np.shape(e) != (n,):
            raise JumpError("color='energy' needs field.energy of shape (N,)")
        e = np.asarray(e, dtype=float)
        if not mask.any():
            raise JumpError(f"field has no {show} samples to colour")
        norm = Normalize(float(e[mask].min()), float(e[mask].max()))
        sm = ScalarMappable(norm=norm, cmap=cmap)
        rgba = sm.to_rgba(e[mask])
    else:
        if values is None:
            values = getattr(field, "acceleration", None)  # a torque field carries its own
        if values is None:
            raise JumpError("color='acceleration' needs values=, an (N, 3) array per sample")
        try:
            v = np.asarray(values, dtype=float)
        except (TypeError, ValueError) as exc:
            raise JumpError(f"values must be an (N, 3) array of numbers, got {values!r}") from exc
        if v.shape != (n, 3):
            raise JumpError(f"values must have shape ({n}, 3), got {v.shape}")
        if not mask.any():
            raise JumpError(f"field has no {show} samples to colour")
        if not np.all(np.isfinite(v[mask])):
            raise JumpError(f"values must be finite at every {show} sample")
        lo, hi = v[mask].min(0), v[mask].max(0)
        span = np.where(hi - lo > 0, hi - lo, 1.0)
        rgb = np.where(hi - lo > 0, (v[mask] - lo) / span, 0.5)
        rgba = np.c_[rgb, np.ones(len(rgb))]
        sm = None
    own = ax is None
    if own:
        fig = _new_figure((6.4, 5.2))
        ax = fig.add_subplot(projection="3d")
        ax.computed_zorder = False  # paint in call order: the chosen star on top
    x, y, z = pelvis.T
    if faint and (~mask).any():
        ax.scatter(x[~mask], z[~mask], y[~mask], s=1.0, color="#bbbbbb", alpha=0.15,
                   depthshade=False, gid="other samples")  # fmt: skip
    ax.scatter(x[mask], z[mask], y[mask], s=size, c=rgba, depthshade=False, gid="samples",
               label=f"{show} samples")  # fmt: skip
    cand = getattr(field, "candidates", None)
    if cand is not None and np.asarray(cand).any():
        c = np.asarray(cand, dtype=bool)
        ax.scatter(x[c], z[c], y[c], s=size * 4, facecolors="none", edgecolors="#d62728",
                   linewidths=0.6, depthshade=False, gid="candidates",
                   label="candidates")  # fmt: skip
    if chosen is not None:
        ax.scatter([x[chosen]], [z[chosen]], [y[chosen]], s=160, marker="*", color="#d62728",
                   edgecolors="black", linewidths=0.8, depthshade=False, gid="chosen",
                   label="chosen", zorder=10)  # fmt: skip
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_zlabel("y (m)")
    ax.view_init(elev=elev, azim=azim)
    ax.legend(loc="upper left", fontsize=7)
    if sm is not None:
        cb = ax.figure.colorbar(sm, ax=ax, shrink=0.7, pad=0.1)
        cb.set_label("stored elastic energy (J)")
        ek = getattr(field, "needed_energy", None)
        if ek is not None and norm.vmin <= ek <= norm.vmax:
            cb.ax.axhline(ek, color="#d62728", lw=1.5)
            eps = getattr(field, "epsilon", 0.0)
            cb.ax.axhline((1 - eps) * ek, color="#d62728", lw=1.0, ls="--")
        ax.set_title("sample field: stored elastic energy", fontsize=10)
    else:
        ax.set_title("sample field: acceleration x, y, z -> r, g, b (each normalised)", fontsize=10)
    return ax.figure if own else ax


def field_slices(field, axis="x", n=3, at=None, show="usable", cmap="viridis",
                 chosen=None) -> Figure:  # fmt: skip
    """Slices through the sample field: energy over the two other axes (thesis 3.6.1, Fig. 3.5).

    Parameters
    ----------
    field : SampleField or JumpResult
    axis : {"x", "y", "z"}
        The axis cut across; the slices show the other two as in the matching
        view (x: side, z horizontal, y up; z: front, x, y; y: top, x, z).
    n : int
        Number of slices, >= 1 and at most the grid size along ``axis``, evenly
        spaced; the one nearest the chosen sample is moved onto it.
    at : sequence of int, optional
        Grid indices along ``axis`` instead of ``n``.
    show : {"usable", "feasible", "all"}
        Samples outside it are left blank (grey).
    chosen : int, optional

    Returns
    -------
    Figure
        One Axes per slice and a shared energy colorbar; candidates dotted,
        the chosen sample starred, ``(1 - eps) E_k`` contoured.
    """
    field, pelvis, default_chosen = _field_of(field)
    chosen = default_chosen if chosen is None else chosen
    if axis not in ("x", "y", "z"):
        raise JumpError(f"axis must be 'x', 'y' or 'z', got {axis!r}")
    shape = tuple(int(s) for s in getattr(field, "shape", ()))
    if len(shape) != 3 or int(np.prod(shape)) != len(pelvis):
        raise JumpError(f"field.shape must be 3 sizes whose product is N = {len(pelvis)}")
    e = _energy_of(field)
    if e is None or np.shape(e) != (len(pelvis),):
        raise JumpError("field.energy must have shape (N,)")
    a = "xyz".index(axis)
    size = shape[a]
    cidx = None
    if chosen is not None:
        chosen = _check_int("chosen", chosen, 0)
        if chosen >= len(pelvis):
            raise JumpError(f"chosen must be a sample index in [0, {len(pelvis)}), got {chosen}")
        cidx = np.unravel_index(chosen, shape)
    if at is None:
        n = _check_int("n", n)
        if n > size:
            raise JumpError(f"n must be at most the grid size along {axis} ({size}), got {n}")
        at = np.unique(np.round(np.linspace(0, size - 1, n)).astype(int))
        if cidx is not None and cidx[a] not in at:
            at[np.argmin(np.abs(at - cidx[a]))] = cidx[a]
            at = np.unique(at)
    else:
        at = np.atleast_1d(np.asarray(at))
        if at.ndim != 1 or len(at) == 0 or not np.issubdtype(at.dtype, np.integer):
            raise JumpError(f"at must be a non-empty sequence of grid indices, got {at!r}")
        if at.min() < 0 or at.max() >= size:
            raise JumpError(f"at must lie in [0, {size - 1}] along {axis}, got {at.tolist()}")
    mask = _mask_of(field, len(pelvis), show).reshape(shape)
    E = np.asarray(e, dtype=float).reshape(shape)
    P = pelvis.reshape(shape + (3,))
    cand = getattr(field, "candidates", None)
    cand = None if cand is None else np.asarray(cand, dtype=bool).reshape(shape)
    h, v = {"x": (2, 1), "y": (0, 2), "z": (0, 1)}[axis]
    shown = E[mask]
    norm = Normalize(float(shown.min()), float(shown.max())) if shown.size else Normalize(0, 1)
    ek = getattr(field, "needed_energy", None)
    eps = getattr(field, "epsilon", 0.0)
    fig = _new_figure((2.6 * len(at) + 1.2, 3.2))
    axes = fig.subplots(1, len(at), squeeze=False)[0]
    for ax, i in zip(axes, at):
        sl = [slice(None)] * 3
        sl[a] = int(i)
        sl = tuple(sl)
        Es, Ms, Ps = E[sl], mask[sl], P[sl]  # 2-D over the two other axes, in axis order
        # rows/cols: the remaining axes in order; put v on rows, h on columns
        rem = [k for k in range(3) if k != a]
        Es2, Ms2, Ps2 = Es, Ms, Ps
        if rem[0] == h:  # rows are the horizontal axis: transpose
            Es2, Ms2, Ps2 = Es.T, Ms.T, np.swapaxes(Ps, 0, 1)
        hc, vc = Ps2[0, :, h], Ps2[:, 0, v]
        ax.set_facecolor("#eeeeee")
        qm = ax.pcolormesh(hc, vc, np.ma.masked_where(~Ms2, Es2), cmap=cmap, norm=norm,
                           shading="nearest")  # fmt: skip
        qm.set_gid(f"slice:{int(i)}")
        if ek is not None and Ms2.sum() > 3 and Es2[Ms2].min() < (1 - eps) * ek < Es2[Ms2].max():
            ax.contour(hc, vc, np.ma.masked_where(~Ms2, Es2), levels=[(1 - eps) * ek],
                       colors="#d62728", linewidths=0.8)  # fmt: skip
        if cand is not None:
            cs = cand[sl].T if rem[0] == h else cand[sl]
            if cs.any():
                hh, vv = np.meshgrid(hc, vc)
                ax.plot(hh[cs], vv[cs], ".", color="white", ms=2.5, gid="candidates")
        if cidx is not None and cidx[a] == i:
            c = pelvis[chosen]
            ax.plot([c[h]], [c[v]], marker="*", ms=13, color="#d62728", mec="black", mew=0.8,
                    ls="none", gid="chosen")  # fmt: skip
        ax.set_title(f"{axis} = {P[sl][0, 0, a]:.3f} m", fontsize=9)
        ax.set_xlabel("xyz"[h] + " (m)")
        ax.set_ylabel("xyz"[v] + " (m)")
        ax.set_aspect("equal", adjustable="box")
        ax.tick_params(labelsize=7)
    cb = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=list(axes), shrink=0.85)
    cb.set_label("stored elastic energy (J)")
    return fig


# --------------------------------------------------------------------------- time curves


def _stage_runs(an: Animation):
    """(stage, t_start, t_end) per run of equal stage labels.

    A frame is labelled with the stage that produced it, so a run of frames
    a..b covers the time from the previous run's last frame to frame b (the
    air span starts at the take-off time, the last thrust frame).
    """
    st = np.asarray(an.stage)
    t = np.asarray(an.times)
    cuts = np.flatnonzero(st[1:] != st[:-1]) + 1
    starts = np.r_[0, cuts]
    ends = np.r_[cuts - 1, len(st) - 1]
    return [(str(st[s]), float(t[s - 1] if s > 0 else t[0]), float(t[e]))
            for s, e in zip(starts, ends)]  # fmt: skip


def _leg_angles(an: Animation, character=None):
    """Bone angles (deg, 180 = straight) at hip, knee, ankle of each leg: name -> (F,)."""
    names = list(an.joint_names)
    if character is not None:
        if tuple(character.skeleton.names) != tuple(names):
            raise JumpError("character's skeleton does not match the animation's joints")
        ang = np.degrees(character.muscle_angles(an.positions))
        return {m.name: ang[:, k] for k, m in enumerate(character.muscles)}
    from ..muscles import bone_angle

    out = {}
    for s in "lr":
        triples = {
            f"hip_{s}": (f"hip_{s}", f"ilium_{s}", f"knee_{s}"),
            f"knee_{s}": (f"knee_{s}", f"hip_{s}", f"ankle_{s}"),
            f"ankle_{s}": (f"ankle_{s}", f"knee_{s}", f"sole_{s}"),
        }
        for key, (c, p, d) in triples.items():
            if c in names and p in names and d in names:
                out[key] = np.degrees(bone_angle(an.joint(c), an.joint(p), an.joint(d)))
    return out


def time_curves(result, character=None, figsize=(7.5, 8.0)) -> Figure:
    """Curves over time of one jump, stages shaded (thesis 3.3, 3.6.1, 3.6.3).

    Four stacked panels sharing the time axis: pelvis and CoM height; stored
    elastic energy against the needed kinetic energy ``E_k`` and the candidate
    threshold ``(1 - eps) E_k``; bone angles at the hips, knees and ankles
    (180 deg = straight, measured from joint positions as the muscles do); and
    the balance error (x, z).

    Parameters
    ----------
    result : JumpResult
    character : Character, optional
        Its muscles define the angles; default the hip (ilium-hip-knee), knee
        (hip-knee-ankle) and ankle (knee-ankle-sole) bone angles.
    figsize : 2 floats

    Returns
    -------
    Figure
        Stage spans are patches with gid ``"stage:<name>"`` on every panel,
        covering ``_stage_runs``: windup from 0, thrust from the last windup
        frame, air from take-off to contact.
    """
    an = _check_result(result)
    angles = _leg_angles(an, character)
    t = np.asarray(an.times)
    fig = _new_figure(figsize)
    axes = fig.subplots(4, 1, sharex=True)
    fig.subplots_adjust(left=0.11, right=0.8, top=0.95, bottom=0.07, hspace=0.12)
    runs = _stage_runs(an)
    mk = "o" if len(t) == 1 else None
    for ax in axes:
        seen = set()
        for stage, a, b in runs:
            sp = ax.axvspan(a, b, color=STAGE_COLORS.get(stage, "#eeeeee"), zorder=0, lw=0,
                            label=None if stage in seen else stage)  # fmt: skip
            sp.set_gid(f"stage:{stage}")
            seen.add(stage)
    ax = axes[0]
    ax.plot(t, an.positions[:, 0, 1], color="C0", marker=mk, label="pelvis")
    ax.plot(t, an.com[:, 1], color="C3", ls="--", marker=mk, label="centre of mass")
    ax.set_ylabel("height (m)")
    ax = axes[1]
    ax.plot(t, an.elastic_energy, color="C2", marker=mk, label="stored elastic")
    ek = float(result.needed_energy)
    eps = float(result.spec.epsilon)
    ax.axhline(ek, color="k", lw=1.0, label="needed $E_k$")
    ax.axhline((1 - eps) * ek, color="k", lw=1.0, ls=":", label=f"$(1-\\epsilon) E_k$, "
               f"$\\epsilon$ = {eps:g}")  # fmt: skip
    top = max(float(np.max(an.elastic_energy)), ek) * 1.08
    ax.set_ylim(-0.04 * top, top)
    ax.set_ylabel("energy (J)")
    ax = axes[2]
    for name, ang in angles.items():
        joint, _, side = name.rpartition("_")
        c = {"hip": "C0", "knee": "C1", "ankle": "C2"}.get(joint, "C7")
        ax.plot(t, ang, color=c, ls="-" if side == "l" else "--", marker=mk, label=name)
    ax.set_ylabel("bone angle (deg)")
    ax = axes[3]
    ax.plot(t, an.balance_error[:, 0], color="C4", marker=mk, label="x")
    ax.plot(t, an.balance_error[:, 1], color="C5", ls="--", marker=mk, label="z")
    ax.axhline(0.0, color="#777777", lw=0.6)
    ax.set_ylabel("balance error (m)")
    ax.set_xlabel("time (s)")
    if t[-1] > t[0]:
        ax.set_xlim(t[0], t[-1])
    for ax in axes:
        handles, labels = ax.get_legend_handles_labels()
        keep = [(h, lab) for h, lab in zip(handles, labels) if lab not in STAGES]
        ax.legend(*zip(*keep), loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7,
                  frameon=False)  # fmt: skip
        ax.tick_params(labelsize=8)
    stage_handles = [Patch(color=STAGE_COLORS[s], label=s) for s in STAGES]
    fig.legend(handles=stage_handles, loc="upper center", ncol=3, fontsize=8, frameon=False)
    axes[0].set_title(f"{result.status}: {len(t)} frames", fontsize=9, loc="left")
    return fig
