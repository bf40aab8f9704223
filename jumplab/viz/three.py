"""3-D playback of a jump in JupyterLab with pythreejs (thesis chapter 4).

Everything pythreejs-specific lives in this module, so it could be swapped for another
renderer without touching the rest of jumplab.

* :func:`show` - one jump: the blocky, armless character as a hierarchy of ``Object3D``
  nodes mirroring the joint tree (one box per bone, pelvis, torso, head and foot blocks),
  the ground with a grid, the scene's boxes, start and target markers, orbit controls and
  camera presets (side, front, top, follow).
* :func:`compare` - two or more jumps overlaid, each character tinted, one timeline.
* :func:`limit_editor` - the thesis's Handles (Figure 4.5): edit a joint's Euler ranges,
  see the allowed arcs at the joint, re-simulate.
* :class:`Viewer` - the object behind them (``widget.viewer``).

**Playback runs in the browser.** Every joint's local rotation is baked into a
``QuaternionKeyframeTrack`` named ``"<node name>.quaternion"`` (float32 times and
values, exactly :attr:`Animation.times` and :attr:`Animation.rotations`), the pelvis's
position into a ``VectorKeyframeTrack``; all tracks form one ``AnimationClip`` played by
one ``AnimationAction``. Play, pause, stop, loop and speed (``timeScale``) only send one
message to the browser; no Python runs per frame. Scrubbing sets the action's ``time``.

**Debug drawing** (Figures 4.1, 4.2, 4.4): ghosts every 0.5 s or 0.2 s, marker trails at
10 per second of simulated time on the pelvis and every leg joint, the CoM trace, the
support polygon with a moving CoM marker, rays for the take-off velocity, the thrust
acceleration and the displacement to the target, the sample field coloured by stored
energy with its candidates, and the IK targets (planted ankles). Each is built once as
static geometry (merged into a few buffers) and only shown or hidden.
"""

from __future__ import annotations

import dataclasses
import json
import math
import time

import ipywidgets as W
import numpy as np
import pythreejs as p3

from ..balance import character_balance
from ..character import Character, thesis_character
from ..controller import JumpResult, JumpSpec, simulate
from ..errors import JumpError
from ..rotations import axis_angle_matrix, matrix_to_quaternion, rotation_between
from ..scene import Scene
from ..skeleton import AXES, JointLimits

__all__ = ["show", "compare", "limit_editor", "Viewer", "payload_bytes"]

#: Per character: (torso/pelvis/head, left leg, right leg) colours. Character 0 is blue.
PALETTE = (
    ("#2f6fd0", "#6fa4f0", "#1c4a94"),
    ("#e07b00", "#f5ad55", "#9e5600"),
    ("#2e9d4f", "#6fd18b", "#1c6a33"),
    ("#8e44ad", "#bf86d8", "#5e2d73"),
    ("#c0392b", "#e88074", "#7d241b"),
)
#: Marker-trail joints (Figure 4.1: the pelvis and each leg joint) and their colours.
TRAIL_JOINTS = (
    "pelvis", "hip_l", "knee_l", "ankle_l", "toe_l", "heel_l",
    "hip_r", "knee_r", "ankle_r", "toe_r", "heel_r",
)  # fmt: skip
TRAIL_COLORS = (
    "#000000", "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
)  # fmt: skip
#: Toggleable layers: key -> button label.
LAYERS = {
    "ghosts": "ghosts",
    "trails": "marker trails",
    "com": "CoM trace",
    "support": "support + CoM",
    "rays": "v0 / a / to target",
    "field": "sample field",
    "ik": "IK targets",
}
GHOST_INTERVALS = (0.5, 0.2)
CAMERAS = ("side", "front", "top", "follow")
#: Ray scales: the velocity arrow is v0 x 0.2 s long, the acceleration arrow a x 0.02 s^2.
VELOCITY_SCALE = 0.2
ACCELERATION_SCALE = 0.02
GHOST_OPACITY = 0.25
BACKGROUND = "#eef1f5"
_VIRIDIS = np.array(
    [[0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551],
     [0.369, 0.789, 0.383], [0.993, 0.906, 0.144]]
)  # fmt: skip

# A unit cube as 24 vertices (4 per face, flat normals) and 36 indices.
_CUBE_NORMALS = np.repeat(np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1],
                                    [0, 0, -1]], float), 4, axis=0)  # fmt: skip


def _cube_template():
    verts = []
    for n in _CUBE_NORMALS[::4]:
        a = int(np.flatnonzero(n)[0])
        u, v = [i for i in range(3) if i != a]
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = np.zeros(3)
            p[a], p[u], p[v] = 0.5 * n[a], 0.5 * su, 0.5 * sv
            verts.append(p)
    verts = np.array(verts)
    idx = []
    for f in range(6):
        b = 4 * f
        tri = [(b, b + 1, b + 2), (b, b + 2, b + 3)]
        for t in tri:  # wind counter-clockwise seen from outside
            p0, p1, p2 = verts[list(t)]
            if np.dot(np.cross(p1 - p0, p2 - p0), _CUBE_NORMALS[b]) < 0:
                t = (t[0], t[2], t[1])
            idx.extend(t)
    return verts, np.array(idx)


_CUBE_VERTS, _CUBE_INDEX = _cube_template()


# ----------------------------------------------------------------------------- helpers


def _f32(a) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(a, dtype=np.float32))


def _rgb(hex_color: str) -> np.ndarray:
    h = hex_color.lstrip("#")
    return np.array([int(h[i : i + 2], 16) / 255.0 for i in (0, 2, 4)])


def _quat(r) -> list:
    return [float(x) for x in matrix_to_quaternion(np.asarray(r, dtype=float))]


def _look_at(eye, target, up=(0.0, 1.0, 0.0)) -> list:
    """Quaternion of a camera at ``eye`` looking at ``target`` (cameras look down -z)."""
    z = np.asarray(eye, float) - np.asarray(target, float)
    z /= np.linalg.norm(z)
    x = np.cross(up, z)
    if np.linalg.norm(x) < 1e-9:
        x = np.cross((0.0, 0.0, 1.0), z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return _quat(np.stack([x, y, z], axis=1))


def _geometry(position, color=None, normal=None, index=None) -> p3.BufferGeometry:
    attrs = {"position": p3.BufferAttribute(_f32(position).reshape(-1, 3))}
    if color is not None:
        attrs["color"] = p3.BufferAttribute(_f32(color).reshape(-1, 3))
    if normal is not None:
        attrs["normal"] = p3.BufferAttribute(_f32(normal).reshape(-1, 3))
    kw = {}
    if index is not None:
        kw["index"] = p3.BufferAttribute(np.ascontiguousarray(index, dtype=np.uint32).ravel())
    return p3.BufferGeometry(attributes=attrs, **kw)


def _points(position, colors=None, color="#000000", size=0.03, name="") -> p3.Points:
    if colors is not None:
        mat = p3.PointsMaterial(size=size, vertexColors="VertexColors")
    else:
        mat = p3.PointsMaterial(size=size, color=color)
    return p3.Points(_geometry(position, colors), mat, name=name)


def _line(points, color, loop=False, segments=False, name="") -> p3.Object3D:
    cls = p3.LineSegments if segments else (p3.LineLoop if loop else p3.Line)
    return cls(_geometry(points), p3.LineBasicMaterial(color=color), name=name)


def _directional_light(position, intensity) -> p3.DirectionalLight:
    # Give the light its target and shadow: left out, pythreejs creates them in the browser
    # and syncs them back, and the kernel's echo of that fails in ipywidgets 8 ("Error
    # setting state: t.on is not a function" in the console).
    return p3.DirectionalLight(
        color="#ffffff", position=position, intensity=intensity, target=p3.Object3D(),
        shadow=p3.DirectionalLightShadow(camera=p3.OrthographicCamera(-5, 5, 5, -5, 0.5, 50)),
    )  # fmt: skip


def _energy_colors(e) -> np.ndarray:
    e = np.asarray(e, float)
    top = float(np.nanmax(e)) if e.size and np.nanmax(e) > 0 else 1.0
    t = np.clip(np.nan_to_num(e / top), 0.0, 1.0) * (len(_VIRIDIS) - 1)
    x = np.arange(len(_VIRIDIS))
    return np.stack([np.interp(t, x, _VIRIDIS[:, k]) for k in range(3)], axis=-1)


def _widgets_in(value):
    if isinstance(value, W.Widget):
        yield value
    elif isinstance(value, (list, tuple)):
        for v in value:
            yield from _widgets_in(v)
    elif isinstance(value, dict):
        for v in value.values():
            yield from _widgets_in(v)


def _reachable(*roots) -> list:
    seen: dict = {}
    stack = [w for r in roots for w in _widgets_in(r)]
    while stack:
        w = stack.pop()
        if w.model_id in seen:
            continue
        seen[w.model_id] = w
        for key in w.keys:
            try:
                stack.extend(_widgets_in(getattr(w, key)))
            except Exception:  # a trait that cannot be read carries no widget
                pass
    return list(seen.values())


def payload_bytes(*roots) -> int:
    """Bytes the browser receives for these widgets and every widget they reference:
    each state as JSON plus its binary buffers (how ipywidgets sends them)."""
    from ipywidgets.widgets.widget import _remove_buffers

    total = 0
    for w in _reachable(*roots):
        state, _paths, buffers = _remove_buffers(w.get_state())
        total += len(json.dumps(state)) + sum(memoryview(b).nbytes for b in buffers)
    return total


def _check_result(result, what="result") -> JumpResult:
    if not isinstance(result, JumpResult):
        raise JumpError(
            f"{what} must be a jumplab.JumpResult (from jumplab.simulate), "
            f"got {type(result).__name__}"
        )
    return result


def _check_character(character, result) -> Character:
    ch = thesis_character() if character is None else character
    if not isinstance(ch, Character):
        raise JumpError(f"character must be a jumplab.Character, got {type(ch).__name__}")
    names = tuple(result.animation.joint_names)
    if tuple(ch.skeleton.names) != names:
        raise JumpError(
            "character does not match the result's joints: pass the character that was "
            f"simulated (character=...); result joints {list(names)}, character joints "
            f"{list(ch.skeleton.names)}"
        )
    return ch


# ----------------------------------------------------------------------------- geometry


@dataclasses.dataclass(frozen=True)
class _Piece:
    """One box drawn in a joint's frame: centre, full size, rotation, colour slot."""

    joint: int
    center: np.ndarray
    size: np.ndarray
    rot: np.ndarray
    part: int  # 0 centre (pelvis, torso, head), 1 left, 2 right


def _part(name: str) -> int:
    return 1 if name.endswith("_l") else 2 if name.endswith("_r") else 0


def _pieces(character: Character) -> list:
    """The blocky character's boxes (thesis 3.2: boxes of bone width r on every bone).

    Pelvis, torso (spine to neck) and head (neck to head) are blocks; an ankle with toe
    and heel children gets a foot block ``foot_width`` wide from heel to toe; every other
    bone is an ``r x r`` box from the joint to its child. Bones hidden inside a block
    (pelvis to hips/spine/ilium, ankle to toe/heel/sole) are not drawn twice.
    """
    skel = character.skeleton
    r = float(character.bone_width)
    names = skel.names
    out = []
    eye = np.eye(3)
    for j, name in enumerate(names):
        kids = [int(c) for c in np.flatnonzero(skel.parents == j)]
        if not kids:
            continue
        offs = skel.offsets[kids]
        kid_names = [names[c] for c in kids]
        if j == 0:  # pelvis block around the hips, spine and ilium
            lo, hi = offs.min(0), offs.max(0)
            size = np.maximum(hi - lo + [2 * r, r, 0], [0.2, 0.12, 0.16])
            out.append(_Piece(j, (lo + hi) / 2, size, eye, 0))
            continue
        foot = [c for c, n in zip(kids, kid_names) if n.startswith(("toe", "heel", "sole"))]
        if len(foot) >= 2:
            p = skel.offsets[foot]
            lo = np.array([-character.foot_width / 2, p[:, 1].min(), p[:, 2].min()])
            hi = np.array([character.foot_width / 2, 0.0, p[:, 2].max()])
            out.append(_Piece(j, (lo + hi) / 2, hi - lo, eye, _part(name)))
        hip_x = abs(skel.offsets[skel.index["hip_l"], 0]) if "hip_l" in skel.index else 0.09
        for c, n in zip(kids, kid_names):
            if c in foot:
                continue
            off = skel.offsets[c]
            length = float(np.linalg.norm(off))
            if length < 1e-9:
                continue
            rot = rotation_between([0.0, 1.0, 0.0], off)
            if name.startswith("spine") and n.startswith("neck"):
                size = [max(0.24, 2 * hip_x + 2 * r), length, 0.16]
            elif n.startswith("head"):
                size = [0.16, length, 0.18]
            else:
                size = [r, length, r]
            out.append(_Piece(j, off / 2, np.array(size, float), rot, _part(n)))
    return out


def _merged_boxes(pieces, positions, world_rot):
    """One buffer of boxes for poses: positions (G, J, 3), world rotations (G, J, 3, 3)."""
    jj = np.array([p.joint for p in pieces])
    c = np.array([p.center for p in pieces])  # (P, 3)
    s = np.array([p.size for p in pieces])
    rb = np.array([p.rot for p in pieces])  # (P, 3, 3)
    rw = world_rot[:, jj] @ rb  # (G, P, 3, 3)
    centers = positions[:, jj] + np.einsum("gpij,pj->gpi", world_rot[:, jj], c)
    local = _CUBE_VERTS[None, :, :] * s[:, None, :]  # (P, 24, 3)
    verts = centers[:, :, None, :] + np.einsum("gpij,pvj->gpvi", rw, local)
    normals = np.einsum("gpij,vj->gpvi", rw, _CUBE_NORMALS)
    n_boxes = verts.shape[0] * verts.shape[1]
    index = (_CUBE_INDEX[None, :] + 24 * np.arange(n_boxes)[:, None]).ravel()
    return verts.reshape(-1, 3), normals.reshape(-1, 3), index


def _arc_points(axis_index, lo, hi, ref, radius, n=32) -> np.ndarray:
    """Line-segment endpoints of the allowed arc about one axis, plus two spokes: (2(n+2), 3)."""
    axis = np.eye(3)[axis_index]
    d = np.asarray(ref, float) - np.dot(ref, axis) * axis
    if np.linalg.norm(d) < 1e-6:
        d = np.eye(3)[(axis_index + 2) % 3]
    d = d / np.linalg.norm(d) * radius
    th = np.linspace(lo, hi, n + 1)
    pts = np.einsum("kij,j->ki", axis_angle_matrix(np.broadcast_to(axis, (n + 1, 3)), th), d)
    seg = np.stack([pts[:-1], pts[1:]], axis=1).reshape(-1, 3)
    spokes = np.array([[0, 0, 0], pts[0], [0, 0, 0], pts[-1]], float)
    return np.concatenate([seg, spokes])


# ----------------------------------------------------------------------------- viewer


class Viewer:
    """A pythreejs view of one or more jumps with client-side playback.

    Parameters
    ----------
    results : JumpResult or list of JumpResult
    names : list of str, optional
        Labels of the jumps (legend and status).
    character : Character or list of Character, optional
        What was simulated (default: :func:`jumplab.thesis_character`); needed for the
        joint tree and block sizes, which a result does not store.
    scene : Scene, optional
        Boxes to draw (default: flat ground).
    width, height : int
        Canvas size, px.

    Attributes
    ----------
    widget : ipywidgets.VBox
        What to display (also has ``widget.viewer``).
    renderer, scene3, clip, mixer, action, tracks, cameras, toggles, layers, status
    """

    def __init__(self, results, names=None, character=None, scene=None, width=640, height=400):
        results = [results] if isinstance(results, JumpResult) else list(results)
        if not results:
            raise JumpError("need at least one jumplab.JumpResult to show")
        for i, r in enumerate(results):
            _check_result(r, f"results[{i}]")
        if scene is None:
            scene = Scene.flat()
        if not isinstance(scene, Scene):
            raise JumpError(f"scene must be a jumplab.Scene, got {type(scene).__name__}")
        for name, v in (("width", width), ("height", height)):
            if int(v) != v or v < 16:
                raise JumpError(f"{name} must be a whole number of pixels >= 16, got {v!r}")
        self.width, self.height = int(width), int(height)
        self.scene = scene
        self._state = "stopped"
        self._layer_on = {k: False for k in LAYERS}
        self._ghost_interval = GHOST_INTERVALS[0]
        self._camera_name = "side"
        self.action = self.mixer = self.clip = None
        self.tracks: list = []
        self._dynamic: list = []
        self._set_inputs(results, names, character)

        self._build_static()
        self._build_ui()
        self._build_dynamic()
        self._apply_camera("side")
        self.widget = W.VBox(
            [self._controls_box, self.renderer, self.legend, self.status],
            layout=W.Layout(width="auto"),
        )
        self.widget.add_class("jumplab-viewer")
        self.widget.viewer = self

    # -- inputs
    def _set_inputs(self, results, names, character):
        results = [results] if isinstance(results, JumpResult) else list(results)
        for i, r in enumerate(results):
            _check_result(r, f"results[{i}]")
        if names is None:
            names = (
                ["jump"] if len(results) == 1 else [f"jump {i + 1}" for i in range(len(results))]
            )
        names = [str(n) for n in names]
        if len(names) != len(results):
            raise JumpError(f"names must give one label per result: {len(names)} != {len(results)}")
        chars = character if isinstance(character, (list, tuple)) else [character] * len(results)
        if len(chars) != len(results):
            raise JumpError(f"character must be one Character or {len(results)} of them")
        self.results = results
        self.names = names
        self.characters = [_check_character(c, r) for c, r in zip(chars, results)]

    # -- static parts: lights, ground, boxes, cameras, renderer
    def _extent(self):
        pts = []
        for r in self.results:
            pts += [r.spec.start, r.spec.target, *r.animation.positions[:, 0]]
            if r.landing_point is not None:
                pts.append(r.landing_point)
        for b in self.scene.boxes:
            pts += [b.lo, b.hi]
        pts = np.array(pts, float)
        lo, hi = pts.min(0), pts.max(0)
        hi[1] = max(hi[1] + 0.4, 1.9)
        lo[1] = min(lo[1], 0.0)
        return lo, hi

    def _build_static(self):
        lo, hi = self._extent()
        span = float(max(hi[0] - lo[0], hi[2] - lo[2], 2.0))
        size = float(2 * math.ceil(span + 3.0))
        mid = (lo + hi) / 2
        gx, gz = float(round(mid[0])), float(round(mid[2]))
        ground = p3.Mesh(
            p3.PlaneGeometry(size, size),
            p3.MeshLambertMaterial(color="#d9dde3"),
            position=[gx, -0.001, gz],
            quaternion=_quat(axis_angle_matrix([1.0, 0, 0], -np.pi / 2)),
            name="ground",
        )
        grid = p3.GridHelper(size, int(size * 2), "#8a929c", "#b8bec6", position=[gx, 0.0, gz])
        box_geo = p3.BoxGeometry(1, 1, 1)
        box_mat = p3.MeshLambertMaterial(color="#b08d63")
        boxes = [
            p3.Mesh(box_geo, box_mat, position=list(b.center), scale=list(b.size), name="box")
            for b in self.scene.boxes
        ]
        lights = [
            p3.AmbientLight(color="#ffffff", intensity=0.55),
            _directional_light([3.0, 6.0, 4.0], 0.6),
            _directional_light([-4.0, 3.0, -2.0], 0.25),
        ]
        self._static = [ground, grid, *boxes, *lights]
        self._unit_box = p3.BoxGeometry(1, 1, 1)

        # Camera presets, each with its own orbit controls; "follow" rides on the pelvis.
        # pythreejs's OrbitControls aim the camera at their target when they are created
        # in the browser, before a synced `target` arrives; so the world is shifted to put
        # the point of interest at the origin and every target stays (0, 0, 0).
        aspect = self.width / self.height
        fov = 40.0
        tan = math.tan(math.radians(fov / 2))
        look = np.array([mid[0], 0.5 * (hi[1] + lo[1]) - 0.1, mid[2]])
        height = hi[1] - lo[1] + 0.4

        def dist(h_span, v_span):
            return max(v_span / 2 / tan, h_span / 2 / (tan * aspect)) * 1.1

        d_side = dist(hi[2] - lo[2] + 1.0, height) + (hi[0] - lo[0]) / 2
        d_front = dist(hi[0] - lo[0] + 1.2, height) + (hi[2] - lo[2]) / 2
        d_top = dist(hi[0] - lo[0] + 1.2, hi[2] - lo[2] + 1.2) + look[1]
        eyes = {
            "side": np.array([-d_side, 0.25 * height, 0.0]),  # from the right: +z to the right
            "front": np.array([0.0, 0.25 * height, d_front]),
            "top": np.array([0.0, d_top, -1e-3 * d_top]),
        }
        self.origin = look
        self.world = p3.Group(name="world", position=[float(-v) for v in look],
                              children=tuple(self._static))  # fmt: skip
        self.scene3 = p3.Scene(children=(self.world,), background=BACKGROUND)
        self.cameras: dict = {}
        self.orbit: dict = {}
        for key, eye in eyes.items():
            cam = p3.PerspectiveCamera(
                fov=fov, aspect=aspect, near=0.05, far=500.0, position=[float(v) for v in eye],
                quaternion=_look_at(eye, [0.0, 0.0, 0.0]), name=f"camera_{key}",
            )  # fmt: skip
            self.cameras[key] = cam
            self.orbit[key] = p3.OrbitControls(controlling=cam)
        self.renderer = p3.Renderer(
            camera=self.cameras["side"],
            scene=self.scene3,
            controls=[self.orbit["side"]],
            width=self.width,
            height=self.height,
            antialias=True,
            _dom_classes=["jumplab-canvas"],
            _width=self.width,
            _height=self.height,
        )

    # -- UI
    def _build_ui(self):
        bw = W.Layout(width="auto")
        self.play_button = W.Button(description="play", icon="play", layout=bw)
        self.pause_button = W.Button(description="pause", icon="pause", layout=bw)
        self.stop_button = W.Button(description="stop", icon="stop", layout=bw)
        self.loop_toggle = W.ToggleButton(value=True, description="loop", icon="retweet",
                                          layout=bw)  # fmt: skip
        self.speed_slider = W.FloatSlider(
            value=1.0, min=0.1, max=2.0, step=0.1, description="speed", readout_format=".1f",
            continuous_update=True, layout=W.Layout(width="230px"),
        )  # fmt: skip
        self.time_slider = W.FloatSlider(
            value=0.0, min=0.0, max=1.0, step=1 / 60, description="time (s)",
            readout_format=".2f", continuous_update=True, layout=W.Layout(width="300px"),
        )  # fmt: skip
        self.play_button.on_click(lambda _b: self.play())
        self.pause_button.on_click(lambda _b: self.pause())
        self.stop_button.on_click(lambda _b: self.stop())
        self.loop_toggle.observe(lambda ch: self.set_loop(ch["new"]), "value")
        self.speed_slider.observe(lambda ch: self.set_speed(ch["new"]), "value")
        self.time_slider.observe(lambda ch: self.seek(ch["new"]), "value")
        self.toggles: dict = {}
        for key, label in LAYERS.items():
            t = W.ToggleButton(value=False, description=label, layout=bw)
            t.observe(lambda ch, key=key: self.set_layer(key, ch["new"]), "value")
            self.toggles[key] = t
        self.ghost_interval = W.ToggleButtons(
            options=[(f"{g:g} s", g) for g in GHOST_INTERVALS], value=GHOST_INTERVALS[0],
            tooltips=["ghost every 0.5 s", "ghost every 0.2 s"],
            style={"button_width": "64px"},
        )  # fmt: skip
        self.ghost_interval.observe(lambda ch: self.set_ghost_interval(ch["new"]), "value")
        self.camera_buttons = W.ToggleButtons(
            options=list(CAMERAS), value="side", description="camera",
            style={"button_width": "64px", "description_width": "50px"},
        )  # fmt: skip
        self.camera_buttons.observe(lambda ch: self.set_camera(ch["new"]), "value")
        self.legend = W.HTML(layout=W.Layout(display="none"))
        self.status = W.HTML()
        self.extra = W.HBox([])  # room for the target slider / editor controls
        self._controls_box = W.VBox(
            [
                W.HBox(
                    [
                        self.play_button,
                        self.pause_button,
                        self.stop_button,
                        self.loop_toggle,
                        self.speed_slider,
                        self.time_slider,
                    ]
                ),  # fmt: skip
                W.HBox([*self.toggles.values(), self.ghost_interval]),
                W.HBox([self.camera_buttons, self.extra]),
            ]
        )

    # -- dynamic parts: characters, clip, overlays (rebuilt when the results change)
    def _build_dynamic(self):
        anim_children = []
        tracks = []
        self.nodes: list = []  # per result: {joint index: Object3D}
        self._layers: dict = {k: [] for k in LAYERS}  # objects of each layer (overlays)
        self._anim_layers: dict = {k: [] for k in LAYERS}  # ... that the clip moves
        self._ghosts: dict = {g: [] for g in GHOST_INTERVALS}
        overlays = []
        multi = len(self.results) > 1
        for i, (res, ch) in enumerate(zip(self.results, self.characters)):
            prefix = f"c{i}_" if multi else ""
            colors = PALETTE[i % len(PALETTE)]
            root, nodes, tr = self._character(res, ch, prefix, colors)
            anim_children.append(root)
            tracks += tr
            self.nodes.append(nodes)
            tracks += self._com_markers(res, prefix, colors[0])
            overlays += self._overlays(res, ch, colors)
        # the follow rig: pelvis (x, z) of the first jump, at the start surface's height
        an = self.results[0].animation
        rig_path = an.positions[:, 0].copy()
        rig_path[:, 1] = self.results[0].spec.start[1]
        eye = np.array([-3.2, 1.1, 0.4])
        self.follow_camera = p3.PerspectiveCamera(
            fov=40.0, aspect=self.width / self.height, near=0.05, far=500.0,
            position=[float(v) for v in eye], quaternion=_look_at(eye, [0.0, 0.75, 0.0]),
            name="camera_follow",
        )  # fmt: skip
        rig = p3.Object3D(
            name="follow_rig", position=[float(v) for v in rig_path[0]],
            children=(self.follow_camera,),
        )  # fmt: skip
        anim_children.append(rig)
        # one group per layer: a toggle flips one `visible` (created visible or not, so
        # building sends no updates; pythreejs's ArrowHelper also fails on later updates)
        self._layer_groups: dict = {k: [] for k in LAYERS}
        for key, objs in self._anim_layers.items():
            if objs:
                grp = p3.Group(children=tuple(objs), visible=self._layer_on[key],
                               name=f"layer_{key}_animated")  # fmt: skip
                self._layer_groups[key].append(grp)
                anim_children.append(grp)
        self.cameras["follow"] = self.follow_camera
        self.anim_root = p3.Group(children=tuple(anim_children), name="animation_root")

        self.duration = float(max(r.animation.times[-1] for r in self.results))
        playable = len(an.times) >= 2 and self.duration > 0
        if playable:
            tracks.append(
                p3.VectorKeyframeTrack(
                    name="follow_rig.position", times=_f32(an.times), values=_f32(rig_path)
                )
            )
            self.tracks = tracks
            self.clip = p3.AnimationClip(name="jump", tracks=tuple(tracks), duration=self.duration)
            self.mixer = p3.AnimationMixer(self.anim_root)
            self.action = p3.AnimationAction(
                self.mixer, self.clip, self.anim_root,
                loop="LoopRepeat" if self.loop_toggle.value else "LoopOnce",
                clampWhenFinished=True, timeScale=float(self.speed_slider.value),
            )  # fmt: skip
        else:
            self.tracks, self.clip, self.mixer, self.action = [], None, None, None
        for b in (self.play_button, self.pause_button, self.stop_button, self.time_slider):
            b.disabled = not playable
        self.time_slider.unobserve_all("value")
        self.time_slider.max = max(self.duration, 1 / 60)
        self.time_slider.value = 0.0
        self.time_slider.observe(lambda ch: self.seek(ch["new"]), "value")

        self._ghost_groups = {
            g: p3.Group(
                children=tuple(self._ghosts[g]),
                visible=g == self._ghost_interval,
                name=f"ghosts_every_{g:g}_s",
            )  # fmt: skip
            for g in GHOST_INTERVALS
        }
        self._layers["ghosts"] = list(self._ghost_groups.values())
        for key, objs in self._layers.items():
            grp = p3.Group(children=tuple(objs), visible=self._layer_on[key], name=f"layer_{key}")
            self._layer_groups[key].append(grp)
            overlays.append(grp)
        self.overlay_root = p3.Group(children=tuple(overlays), name="overlays")
        self._dynamic = [self.anim_root, self.overlay_root]
        self.world.children = tuple(self._static) + tuple(self._dynamic)
        self._update_text()

    def _character(self, res, ch, prefix, colors):
        an = res.animation
        skel = ch.skeleton
        mats = [p3.MeshLambertMaterial(color=c) for c in colors]
        pieces = _pieces(ch)
        by_joint: dict = {}
        for p in pieces:
            by_joint.setdefault(p.joint, []).append(p)
        has_kids = {int(p) for p in skel.parents[1:]}
        nodes: dict = {}
        times = _f32(an.times)
        for j in reversed(range(len(skel))):  # children first: no later `children` updates
            if j != 0 and j not in has_kids:
                continue
            meshes = [
                p3.Mesh(
                    self._unit_box,
                    mats[p.part],
                    position=[float(v) for v in p.center],
                    scale=[float(v) for v in p.size],
                    quaternion=_quat(p.rot),
                )  # fmt: skip
                for p in by_joint.get(j, [])
            ]
            pos = an.positions[0, 0] if j == 0 else skel.offsets[j]
            node = p3.Object3D(
                name=f"{prefix}{skel.names[j]}", position=[float(v) for v in pos],
                quaternion=[float(v) for v in an.rotations[0, j]],
                children=tuple(meshes) + tuple(nodes[int(c)] for c in np.flatnonzero(
                    skel.parents == j) if int(c) in nodes),
            )  # fmt: skip
            nodes[j] = node
        nodes = dict(sorted(nodes.items()))
        tracks = [
            p3.QuaternionKeyframeTrack(
                name=f"{node.name}.quaternion", times=times, values=_f32(an.rotations[:, j])
            )
            for j, node in nodes.items()
        ]
        root = nodes[0]
        tracks.append(
            p3.VectorKeyframeTrack(
                name=f"{root.name}.position", times=times, values=_f32(an.positions[:, 0])
            )
        )
        return root, nodes, tracks

    def _com_markers(self, res, prefix, color):
        """A CoM ball and its ground shadow, animated by the clip (layer "support")."""
        an = res.animation
        ball = p3.Mesh(
            p3.SphereGeometry(0.035, 12, 8), p3.MeshBasicMaterial(color="#111111"),
            position=[float(v) for v in an.com[0]], name=f"{prefix}com_marker",
        )  # fmt: skip
        shadow_path = an.com.copy()
        shadow_path[:, 1] = res.spec.start[1] + 0.004
        shadow = p3.Mesh(
            p3.CircleGeometry(0.04, 16), p3.MeshBasicMaterial(color="#111111", side="DoubleSide"),
            position=[float(v) for v in shadow_path[0]],
            quaternion=_quat(axis_angle_matrix([1.0, 0, 0], -np.pi / 2)),
            name=f"{prefix}com_shadow",
        )  # fmt: skip
        times = _f32(an.times)
        tracks = [
            p3.VectorKeyframeTrack(name=f"{ball.name}.position", times=times, values=_f32(an.com)),
            p3.VectorKeyframeTrack(
                name=f"{shadow.name}.position", times=times, values=_f32(shadow_path)
            ),
        ]
        self._anim_layers["support"] += [ball, shadow]
        return tracks

    def _overlays(self, res, ch, colors):
        an = res.animation
        spec = res.spec
        skel = ch.skeleton
        ix = skel.index
        out = []
        # start, target and landing markers (always shown)
        flat = _quat(axis_angle_matrix([1.0, 0, 0], -np.pi / 2))
        for p, c, r0, r1 in ((spec.start, "#2ca02c", 0.10, 0.14), (spec.target, "#d62728",
                                                                  0.12, 0.18)):  # fmt: skip
            out.append(p3.Mesh(
                p3.RingGeometry(r0, r1, 32), p3.MeshBasicMaterial(color=c, side="DoubleSide"),
                position=[float(p[0]), float(p[1]) + 0.003, float(p[2])], quaternion=flat,
            ))  # fmt: skip
        if res.landing_point is not None:
            lp = res.landing_point
            out.append(p3.Mesh(
                p3.CircleGeometry(0.05, 16), p3.MeshBasicMaterial(color="#222222",
                                                                  side="DoubleSide"),
                position=[float(lp[0]), float(lp[1]) + 0.005, float(lp[2])], quaternion=flat,
            ))  # fmt: skip

        # ghosts (Figure 4.2): every 0.5 s and every 0.2 s, one merged buffer each
        pieces = _pieces(ch)
        for g in GHOST_INTERVALS:
            idx = an.capture_indices(1.0 / g)
            pos, rot = skel.forward_kinematics(an.positions[idx, 0], an.euler[idx])
            verts, normals, index = _merged_boxes(pieces, pos, rot)
            mesh = p3.Mesh(
                _geometry(verts, normal=normals, index=index),
                p3.MeshLambertMaterial(
                    color=colors[0], transparent=True, opacity=GHOST_OPACITY, depthWrite=False
                ),  # fmt: skip
                name=f"ghosts_{g:g}",
            )
            self._ghosts[g].append(mesh)
            self._layers["ghosts"].append(mesh)

        # marker trails (Figure 4.1): 10 per second of simulated time
        idx = an.capture_indices(10.0)
        joints = [n for n in TRAIL_JOINTS if n in ix]
        pts = an.positions[idx][:, [ix[n] for n in joints]]  # (K, T, 3)
        cols = np.broadcast_to(np.array([_rgb(TRAIL_COLORS[k % len(TRAIL_COLORS)])
                                         for k in range(len(joints))]), pts.shape)  # fmt: skip
        trails = _points(pts.reshape(-1, 3), cols.reshape(-1, 3), size=0.035, name="trails")
        self._layers["trails"].append(trails)

        # CoM trace
        com = _line(an.com, "#111111", name="com_trace")
        self._layers["com"].append(com)

        # support polygon of the start pose
        corners = character_balance(ch, an.positions[0])["corners"].copy()
        corners[:, 1] = spec.start[1] + 0.004
        poly = _line(corners, "#444444", loop=True, name="support_polygon")
        corner_pts = _points(corners, color="#444444", size=0.04)
        self._layers["support"] += [poly, corner_pts]

        # rays (Figure 4.4): take-off velocity, thrust acceleration, displacement to target
        stage = np.asarray(an.stage)
        thrust = np.flatnonzero(stage == "thrust")
        air = np.flatnonzero(stage == "air")
        i_to = int(air[0] - 1) if air.size else (int(thrust[-1]) if thrust.size else 0)
        i_th = int(thrust[0]) if thrust.size else 0
        rays = []
        for vec, origin, scale, color in (
            (np.asarray(res.takeoff_velocity, float), an.positions[i_to, 0], VELOCITY_SCALE,
             "#e6194b"),
            (np.asarray(spec.acceleration, float), an.positions[i_th, 0], ACCELERATION_SCALE,
             "#f58231"),
        ):  # fmt: skip
            n = float(np.linalg.norm(vec))
            if n > 1e-9:
                length = n * scale
                rays.append(p3.ArrowHelper(
                    dir=[float(v) for v in vec / n], origin=[float(v) for v in origin],
                    length=length, color=color, headLength=min(0.2 * length, 0.12),
                    headWidth=min(0.1 * length, 0.06),
                ))  # fmt: skip
        rays.append(_line([spec.start, spec.target], "#d62728", name="displacement"))
        self._layers["rays"] += rays

        # sample field: feasible samples coloured by stored energy, candidates, chosen
        sf = res.sample_field
        if sf is not None:
            ok = np.asarray(sf.feasible)
            field_pts = _points(sf.pelvis[ok], _energy_colors(sf.energy[ok]), size=0.012,
                                name="sample_field")  # fmt: skip
            parts = [field_pts]
            cand = np.asarray(sf.candidates)
            if cand.any():
                parts.append(_points(sf.pelvis[cand], color="#ff00aa", size=0.025,
                                     name="candidates"))  # fmt: skip
            chosen = res.diagnostics.get("chosen_sample")
            if chosen is not None:
                parts.append(_points(sf.pelvis[[int(chosen)]], color="#000000", size=0.06,
                                     name="chosen"))  # fmt: skip
            self._layers["field"] += parts

        # IK targets: the planted ankles
        ankles = [ix[n] for n in ("ankle_l", "ankle_r") if n in ix]
        if ankles:
            ik = _points(an.positions[0, ankles], color="#ffd700", size=0.07, name="ik_targets")
            self._layers["ik"].append(ik)
        return out

    def _update_text(self):
        rows = []
        for i, (n, r) in enumerate(zip(self.names, self.results)):
            col = PALETTE[i % len(PALETTE)][0]
            ok = r.status == "landed"
            rows.append(
                f"<span style='color:{col}'>&#9632;</span> <b>{n}</b>: "
                f"<span style='color:{'#1a7f37' if ok else '#b00020'}'>{r.status}</span> - "
                f"{r.reason}"
            )
        self.status.value = "<div style='line-height:1.4'>" + "<br>".join(rows) + "</div>"
        joints = [n for n in TRAIL_JOINTS if n in self.characters[0].skeleton.index]
        items = " ".join(
            f"<span style='white-space:nowrap'><span style='color:{TRAIL_COLORS[k]}'>&#9679;"
            f"</span> {n}</span>"
            for k, n in enumerate(joints)
        )
        self.legend.value = f"<div><b>marker trails</b> (every 0.1 s): {items}</div>"

    # -- public controls
    def play(self):
        """Start (or resume) playback in the browser."""
        if self.action is None:
            return
        if self._state == "playing" and not self.loop_toggle.value:
            self.action.stop()  # a finished one-shot clip restarts from the beginning
        self.action.play()
        self._state = "playing"

    def pause(self):
        if self.action is None:
            return
        self.action.pause()
        self._state = "paused"

    def stop(self):
        """Stop and show the start pose."""
        if self.action is None:
            return
        self.action.stop()
        self._state = "stopped"

    def seek(self, t):
        """Show the pose at ``t`` s (pauses a stopped animation there)."""
        if self.action is None:
            return
        t = float(np.clip(float(t), 0.0, self.duration))
        if self.action.time == t:
            self.action.send_state("time")
        else:
            self.action.time = t
        if self._state != "playing":
            # the browser applies a pose only while the action runs: run it for one frame
            self.action.play()
            self.action.pause()
            self._state = "paused"

    def set_speed(self, s):
        s = float(s)
        if not 0.1 - 1e-9 <= s <= 2.0 + 1e-9:
            raise JumpError(f"speed must lie in [0.1, 2], got {s!r}")
        if self.speed_slider.value != s:
            self.speed_slider.value = s
        if self.action is not None:
            self.action.timeScale = s

    def set_loop(self, on):
        if self.loop_toggle.value != bool(on):
            self.loop_toggle.value = bool(on)
        if self.action is not None:
            self.action.loop = "LoopRepeat" if on else "LoopOnce"

    def _show_layer(self, key):
        on = self._layer_on[key]
        for grp in self._layer_groups[key]:
            grp.visible = on
        if key == "ghosts":
            for g, grp in self._ghost_groups.items():
                grp.visible = g == self._ghost_interval
        if key == "trails":
            self.legend.layout.display = "block" if on else "none"

    def set_layer(self, key, on=True):
        """Show or hide one debug layer: one of :data:`LAYERS`."""
        if key not in LAYERS:
            raise JumpError(f"unknown layer {key!r}; choose one of {list(LAYERS)}")
        self._layer_on[key] = bool(on)
        if self.toggles[key].value != bool(on):
            self.toggles[key].value = bool(on)  # calls back here
            return
        self._show_layer(key)

    def set_ghost_interval(self, seconds):
        if seconds not in GHOST_INTERVALS:
            raise JumpError(f"ghost interval must be one of {GHOST_INTERVALS} s, got {seconds!r}")
        self._ghost_interval = seconds
        if self.ghost_interval.value != seconds:
            self.ghost_interval.value = seconds
        self._show_layer("ghosts")

    def _apply_camera(self, name):
        cam = self.cameras[name]
        self.renderer.camera = cam
        self.renderer.controls = [self.orbit[name]] if name in self.orbit else []

    def set_camera(self, name):
        """Switch to a camera preset: side, front, top or follow."""
        if name not in CAMERAS:
            raise JumpError(f"unknown camera {name!r}; choose one of {list(CAMERAS)}")
        self._camera_name = name
        if self.camera_buttons.value != name:
            self.camera_buttons.value = name
        self._apply_camera(name)

    def set_results(self, results, names=None, character=None):
        """Swap in new results: rebuilds the clip, the characters and the overlays.

        Names and characters carry over when the number of results stays the same."""
        new = [results] if isinstance(results, JumpResult) else list(results)
        same = len(new) == len(self.results)
        if names is None and same:
            names = self.names
        if character is None and same:
            character = self.characters
        old_action = self.action
        old = [old_action, *self._dynamic]
        was_playing = self._state == "playing"
        self._set_inputs(new, names, character)
        if old_action is not None:
            old_action.stop()
        self._state = "stopped"
        self._build_dynamic()
        if self._camera_name == "follow":
            self._apply_camera("follow")
        if was_playing:
            self.play()
        # Close what the swap before this one retired (the browser has long dropped it);
        # this swap's leftovers wait for the next one.
        retired, self._retired = getattr(self, "_retired", []), [w for w in old if w is not None]
        if retired:
            keep = {w.model_id for w in _reachable(self.widget, self.action, *self._retired)}
            for w in _reachable(*retired):
                if w.model_id not in keep:
                    w.close()
        return self

    def payload_bytes(self) -> int:
        """Bytes of widget state (JSON + binary buffers) the browser receives for this view."""
        return payload_bytes(self.widget, self.action)

    def _ipython_display_(self):  # pragma: no cover - notebook only
        from IPython.display import display

        display(self.widget)


# ----------------------------------------------------------------------------- API


def show(
    result,
    scene=None,
    width=640,
    height=400,
    *,
    character=None,
    spec=None,
    interactive_target=False,
    name=None,
    max_distance=3.0,
) -> W.VBox:
    """Play a jump in 3-D (thesis chapter 4).

    Parameters
    ----------
    result : JumpResult
        From :func:`jumplab.simulate`. A jump that did not land shows its start pose and
        its reason.
    scene : Scene, optional
        Its boxes are drawn (default: flat ground).
    width, height : int
        Canvas size, px.
    character : Character, optional
        The simulated character (default: the thesis character).
    spec : JumpSpec, optional
        With ``interactive_target``: the spec to vary (default ``result.spec``).
    interactive_target : bool
        Add a "target distance" slider: moving it re-simulates (in the kernel, once per
        release) and swaps the clip and geometry.
    max_distance : float
        Upper end of that slider, m.

    Returns
    -------
    ipywidgets.VBox
        With ``.viewer`` (a :class:`Viewer`).
    """
    _check_result(result)
    viewer = Viewer(result, [name] if name else None, character, scene, width, height)
    if interactive_target:
        _add_target_slider(viewer, spec if spec is not None else result.spec, max_distance)
    return viewer.widget


def _add_target_slider(viewer: Viewer, spec, max_distance):
    if not isinstance(spec, JumpSpec):
        raise JumpError(f"spec must be a jumplab.JumpSpec, got {type(spec).__name__}")
    start = np.array(spec.start)
    d = np.array(spec.target) - start
    dist = float(np.hypot(d[0], d[2]))
    direction = np.array([d[0], 0.0, d[2]]) / dist if dist > 1e-9 else np.array([0, 0, 1.0])
    slider = W.FloatSlider(
        value=round(dist, 2), min=0.0, max=float(max(max_distance, dist)), step=0.05,
        description="target distance", readout_format=".2f", continuous_update=False,
        style={"description_width": "initial"}, layout=W.Layout(width="340px"),
    )  # fmt: skip
    info = W.Label("m")
    viewer.target_slider = slider
    viewer.spec = spec
    character = viewer.characters[0]

    def on_change(change):
        target = start + direction * float(change["new"])
        target[1] = spec.target[1]
        t0 = time.perf_counter()
        try:
            new_spec = dataclasses.replace(viewer.spec, target=tuple(target))
            res = simulate(character, new_spec, viewer.scene)
        except JumpError as exc:
            info.value = f"m - {exc}"
            return
        t1 = time.perf_counter()
        viewer.spec = new_spec
        viewer.set_results(res)
        t2 = time.perf_counter()
        info.value = (
            f"m (simulated in {1e3 * (t1 - t0):.0f} ms, view rebuilt in {1e3 * (t2 - t1):.0f} ms)"
        )

    slider.observe(on_change, "value")
    viewer.extra.children = (slider, info)


def compare(results, names=None, scene=None, width=640, height=400, *, characters=None):
    """Overlay two or more jumps in one scene on one timeline, each character tinted.

    ``characters`` is one Character or one per result (default: the thesis character).
    """
    if isinstance(results, JumpResult) or not isinstance(results, (list, tuple)):
        raise JumpError("compare needs a list of two or more jumplab.JumpResult")
    if len(results) < 2:
        raise JumpError(f"compare needs two or more results, got {len(results)}")
    viewer = Viewer(list(results), names, characters, scene, width, height)
    return viewer.widget


class _LimitEditor:
    """The thesis's Handles (Figure 4.5) on top of a :class:`Viewer`."""

    ARC_COLORS = ("#e6194b", "#2ca02c", "#1f77b4")  # pitch (x), yaw (y), roll (z)
    ARC_RADII = (0.17, 0.14, 0.11)

    def __init__(self, character, spec, scene, width, height):
        if not isinstance(character, Character):
            raise JumpError(
                f"character must be a jumplab.Character, got {type(character).__name__}"
            )
        if not isinstance(spec, JumpSpec):
            raise JumpError(f"spec must be a jumplab.JumpSpec, got {type(spec).__name__}")
        self.character = character
        self.spec = spec
        self.scene = Scene.flat() if scene is None else scene
        result = simulate(character, spec, self.scene)
        self.viewer = Viewer(result, None, character, self.scene, width, height)
        skel = character.skeleton
        movable = [n for j, n in enumerate(skel.names) if np.ptp(skel.limits[j], axis=-1).any()]
        first = "knee_l" if "knee_l" in movable else movable[0]
        self.joint = W.Dropdown(options=movable, value=first, description="joint")
        self.sliders = {
            axis: W.FloatRangeSlider(
                min=-180.0,
                max=180.0,
                step=1.0,
                description=f"{axis} (deg)",
                readout_format=".0f",
                continuous_update=True,
                style={"description_width": "initial"},
                layout=W.Layout(width="420px"),
            )  # fmt: skip
            for axis in AXES
        }
        self.button = W.Button(description="re-simulate", icon="refresh", button_style="primary")
        self.message = W.Label()
        self.arcs = [p3.LineSegments(_geometry(np.zeros((2 * 34, 3))),
                                     p3.LineBasicMaterial(color=c, linewidth=2))
                     for c in self.ARC_COLORS]  # fmt: skip
        self.arc_group = p3.Group(children=tuple(self.arcs), name="limit_arcs")
        self._load_joint(first)
        self.joint.observe(lambda ch: self._load_joint(ch["new"]), "value")
        for s in self.sliders.values():
            s.observe(lambda _ch: self._draw_arcs(), "value")
        self.button.on_click(lambda _b: self.resimulate())
        self._set_message(result)
        self.widget = W.VBox(
            [
                W.HBox([self.joint, self.button]),
                *self.sliders.values(),
                self.message,
                self.viewer.widget,
            ]  # fmt: skip
        )
        self.widget.editor = self
        self.widget.viewer = self.viewer

    def _set_message(self, result):
        self.message.value = f"{result.status}: {result.reason}"

    def _load_joint(self, name):
        j = self.character.skeleton.index[name]
        lim = np.degrees(self.character.skeleton.limits[j])
        for k, axis in enumerate(AXES):
            self.sliders[axis].value = (float(lim[k, 0]), float(lim[k, 1]))
        self._attach_arcs()

    def _attach_arcs(self):
        """Put the arcs at the joint, in its parent's frame (where its Euler angles act)."""
        skel = self.character.skeleton
        j = skel.index[self.joint.value]
        p = int(skel.parents[j])
        for nodes in self.viewer.nodes:
            for node in nodes.values():
                if self.arc_group in node.children:
                    node.children = tuple(c for c in node.children if c is not self.arc_group)
        if self.arc_group in self.viewer.anim_root.children:
            ch = self.viewer.anim_root.children
            self.viewer.anim_root.children = tuple(c for c in ch if c is not self.arc_group)
        if p < 0:  # the root rotates in the world frame at the pelvis
            self.arc_group.position = [float(v) for v in self.viewer.nodes[0][0].position]
            self.viewer.anim_root.children = self.viewer.anim_root.children + (self.arc_group,)
        else:
            self.arc_group.position = [float(v) for v in skel.offsets[j]]
            parent = self.viewer.nodes[0][p]
            parent.children = parent.children + (self.arc_group,)
        self._draw_arcs()

    def _draw_arcs(self):
        skel = self.character.skeleton
        j = skel.index[self.joint.value]
        kids = np.flatnonzero(skel.parents == j)
        ref = skel.offsets[kids[0]] if kids.size else np.array([0.0, -1.0, 0.0])
        for k, axis in enumerate(AXES):
            lo, hi = np.radians(self.sliders[axis].value)
            pts = _arc_points(k, lo, hi, ref, self.ARC_RADII[k])
            self.arcs[k].geometry.attributes["position"].array = _f32(pts)
            self.arcs[k].visible = bool(hi > lo)

    def limits(self) -> JointLimits:
        """The edited ranges as JointLimits (raises JumpError if invalid)."""
        v = {axis: tuple(self.sliders[axis].value) for axis in AXES}
        return JointLimits.degrees(**v)

    def resimulate(self):
        """Build the character with the edited limits, simulate, update the view.

        Never raises: an invalid range or a failed jump is reported in ``message``."""
        name = self.joint.value
        try:
            skel = self.character.skeleton.with_limits(name, self.limits())
            character = dataclasses.replace(self.character, skeleton=skel)
            result = simulate(character, self.spec, self.scene)
        except JumpError as exc:
            self.message.value = f"invalid: {exc}"
            return None
        except Exception as exc:  # never raise from a button; say what happened
            self.message.value = f"error: {type(exc).__name__}: {exc}"
            return None
        self.character = character
        self.viewer.set_results(result, character=character)
        self._attach_arcs()
        self._set_message(result)
        return result


def limit_editor(character, spec, scene=None, width=640, height=400) -> W.VBox:
    """Edit one joint's Euler ranges (the thesis's Handles, Figure 4.5) and re-simulate.

    A dropdown picks the joint, three range sliders (pitch, yaw, roll, degrees) start at
    its limits and draw the allowed arcs at the joint (about the parent's x, y and z axes;
    red, green, blue). "re-simulate" builds a character with the edited limits and runs
    :func:`jumplab.simulate`; the status is shown in a Label. A yaw range outside
    +-90 deg or a jump that cannot be done is reported there, never raised.

    Returns a VBox with ``.editor`` and ``.viewer``.
    """
    return _LimitEditor(character, spec, scene, width, height).widget
