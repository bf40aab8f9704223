"""Compiling the dynamics' per-state kernels with numba (issue 14).

The planted body, the push and the landing evaluate thousands of single states one after
another; in numpy each evaluation is dozens of calls on arrays of a dozen joints, and the
calls' overhead, not the arithmetic, is the cost. The kernels in the ``*_nb`` modules
write the same arithmetic as plain loops, compiled once by numba. They keep numpy's
operation order and use the same C library's transcendental functions, so they give the
same bits as the numpy reference they replace (tested in ``tests/test_dynamics_speed.py``).

:func:`njit` compiles with numba's on-disk cache (beside the module, in ``__pycache__``)
so that only the first process pays the compile time; where no cache directory is
writable (a read-only install with no writable home) it compiles without the cache
instead of failing.
"""

from __future__ import annotations

import functools

import numpy as np

__all__ = ["njit", "warm_up", "KERNELS"]

#: Every kernel made by :func:`njit`, for :func:`warm_up`.
KERNELS = []


class Kernel:
    """A function numba compiles when the dynamics first need it.

    ``import numba`` alone raises a process's resident memory by about 130 MB (LLVM), so
    ``import jumplab`` must not pay it for a notebook that never runs the dynamic mode
    (issue 14's kernel memory bound). At the first call of any kernel every kernel
    defined so far becomes a numba dispatcher and replaces its own name in its module,
    so kernels that call each other compile against dispatchers, and a module reading
    ``body_nb.poses`` gets the dispatcher itself.
    """

    def __init__(self, fn):
        self.py_func = fn
        self.dispatcher = None
        functools.update_wrapper(self, fn)

    def __call__(self, *args):
        if self.dispatcher is None:
            _compile_all()
        return self.dispatcher(*args)

    @property
    def stats(self):
        """The dispatcher's compile statistics (``cache_hits``, ``cache_misses``)."""
        if self.dispatcher is None:
            _compile_all()
        return self.dispatcher.stats


def _compile_all():
    import numba

    for kernel in KERNELS:
        if kernel.dispatcher is None:
            fn = kernel.py_func
            try:
                kernel.dispatcher = numba.njit(cache=True)(fn)
            except RuntimeError:
                kernel.dispatcher = numba.njit(fn)
            fn.__globals__[fn.__name__] = kernel.dispatcher


def njit(fn):
    """``numba.njit(cache=True)(fn)`` at the first call of any kernel (:class:`Kernel`),
    or without the cache when numba finds no writable cache directory (it raises
    ``RuntimeError`` at decoration then)."""
    kernel = Kernel(fn)
    KERNELS.append(kernel)
    return kernel


def warm_up(character) -> int:
    """Run each of the dynamics' compiled kernels once on a small planted state of
    ``character`` (numba compiles, or loads from its cache, at a kernel's first call: a
    timing taken after this leaves that out). Returns how many kernel versions had to be
    compiled (0: all loaded from the cache)."""
    from types import SimpleNamespace

    from . import balance, inair, landing, push_nb, steer
    from .body import PlantedBody, lean_forces

    body = PlantedBody(character)
    p = np.append(body.ready, body.lean)[None]
    d, m, _, f = lean_forces(body, p, np.zeros((1, 4)))
    balance._flat_lean(body, d, balance._solve(m, f, [0, 1, 2]), np.zeros(1), np.ones(1))
    consts, fixed = balance._constants(body)
    for active in (None, np.zeros((1, 3))):  # the balance push's compiled calls, both kinds
        balance.balance_forward(body, p, np.zeros((1, 4)), np.zeros(1), np.ones(1), active)
        law = (np.zeros(1), np.ones(1))
        push_nb.integrate(p, np.zeros((1, 4)), active, law, fixed, consts, 1e-3, 1)
    q, qd = np.append(p, 0.0)[None], np.zeros((1, 5))
    s, k, c = landing._settings(1, {})
    d, m, f = steer.planted_state(body, q, qd)
    ctl = landing._controller(body, q, qd, k, c, s, 0.0)
    steer.command(body, d, m, f, ctl)
    steer.planted_command(body, q, qd, ctl)
    shape = SimpleNamespace(inertia=np.broadcast_to(np.eye(3), (1, 3, 3, 3)), h=np.zeros((1, 3, 3)))
    inair._stepper(shape, np.zeros(3), 1e-3)(np.array([[1.0, 0.0, 0.0, 0.0]]), 0)
    _warm_landing_and_flight(character, body, q, qd, ctl, shape)
    return sum(sum(k.stats.cache_misses.values()) for k in KERNELS)


def _warm_landing_and_flight(character, body, q, qd, ctl, shape):
    """:func:`warm_up`'s calls of the landing's integration (:func:`.landing_nb.integrate`)
    and the flight's compiled sub-steps and forward kinematics (:mod:`.inair_nb`), with
    the argument types of their real calls."""
    from types import SimpleNamespace

    from . import inair, inair_nb, landing_nb, sink, steer_nb
    from .body import _STEPS, H_BIAS, H_JAC, KNEE_MIN
    from .steer import FLOOR, MARGIN, REACH, SHANK, WEIGHTS

    gains = steer_nb.pack(body, ctl, 1, (FLOOR, MARGIN, REACH, WEIGHTS, SHANK))
    fixed = (_STEPS, body._geo, (KNEE_MIN, H_JAC, H_BIAS, H_BIAS**2), body.masses, body.gravity)
    z, live = np.zeros(1), np.ones(1, dtype=bool)
    landing_nb.integrate(q[:, [0, 1, 2, 3, 4]], qd, z, z, live, 1, sink.H_LAND, *fixed, gains)
    pose = character.skeleton.rest_pose()
    x = inair_nb.points(character, pose[None])
    inair._shape_state(character, inair.Shape(pose, pose[None], 0.3), np.zeros((1, 1)))
    rows = SimpleNamespace(live=np.zeros(1, dtype=int), flying=live.copy(), gap=z.copy())
    rows.qc, rows.armed = np.array([[1.0, 0.0, 0.0, 0.0]]), np.ones((1, x.shape[1]), dtype=bool)
    s = SimpleNamespace(
        inertia=shape.inertia, h=shape.h, r=np.broadcast_to(x[:, None], (1, 3) + x.shape[1:])
    )
    chunk = (np.zeros(3), 1e-3, np.ones(1), np.ones((1, 1)), 0.0)
    inair_nb.stepper(rows, s, chunk, rows.qc.copy(), None, 0)()  # the batched rows' rates
    inair_nb.stepper(rows, s, chunk, rows.qc.copy(), None, 1)()  # the few rows' rates
    held = SimpleNamespace(inertia=shape.inertia[:, :1], h=shape.h[:, :1], r=s.r[:, :1])
    inair_nb.ground_probe(held, z.repeat(3), rows.qc, z, rows.armed, (1.0, 0.0, -5.0), 0.0)(z)
