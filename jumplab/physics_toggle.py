"""The physics toggle of the jump widgets and the 3-D viewer: thesis | dynamic | both (issue 9).

A student sees the same target jumped by the thesis's kinematic shortcut
(``physics="thesis"``, section 3.6.3: the flight switched to the path estimate's
:math:`v_0`, about 70 ms) and by the honest dynamics (``physics="dynamic"``, under 2 s
of CPU once numba has compiled its kernels, about a minute the first time on a new install), switched in place or side by side ("both"). The thesis jump is simulated at once;
the dynamic one is computed **once per key** (the target and the spring constant k), on
demand, by :class:`DynamicJobs`:

* off the kernel's main thread, so the widget stays responsive (the thesis view, the
  sliders, playback) while a "computing..." status stands in for the dynamic picture;
* one at a time, with **one** waiting slot: a burst of moves while a computation runs
  leaves only its last key waiting (the others are dropped, counted in ``dropped``),
  so no stale dynamic work queues up (the widgets' :class:`~jumplab.widgets.Coalescer`
  already reduces a burst to its last value before it gets here);
* kept in a bounded LRU cache (:class:`ResultCache`, :data:`CACHE_SIZE` outcomes): going
  back to a target costs nothing. An exception is an outcome too, so a failing key is
  not recomputed in a loop;
* without a running event loop (a script, a test, nbval's build of a widget) the
  computation runs at once, in the caller's thread, so code sees its result.
"""

from __future__ import annotations

import asyncio
import collections
import threading
import time

__all__ = ["PHYSICS", "CACHE_SIZE", "ResultCache", "DynamicJobs", "physics_buttons", "COMPUTING"]

#: The toggle's options: the thesis's shortcut, the honest dynamics, both side by side.
PHYSICS = ("thesis", "dynamic", "both")
#: Dynamic outcomes a toggle keeps (each a JumpResult of a few hundred frames, < 1 MB).
CACHE_SIZE = 8
#: What stands in for the dynamic picture while it is computed.
COMPUTING = (
    "dynamic: computing the honest jump for this target (a second or two of CPU, once; "
    "the thesis view works meanwhile)..."
)


class ResultCache:
    """A bounded least-recently-used map: key -> outcome (a result or an exception).

    Parameters
    ----------
    maxsize : int
        Outcomes kept, >= 1; putting one more drops the least recently used.
    """

    def __init__(self, maxsize=CACHE_SIZE):
        from .errors import JumpError

        if int(maxsize) != maxsize or maxsize < 1:
            raise JumpError(f"cache_size must be a whole number >= 1, got {maxsize!r}")
        self.maxsize = int(maxsize)
        self._items = collections.OrderedDict()

    def get(self, key, default=None):
        """The outcome of ``key`` (now the most recently used), or ``default``."""
        if key not in self._items:
            return default
        self._items.move_to_end(key)
        return self._items[key]

    def put(self, key, outcome) -> None:
        self._items[key] = outcome
        self._items.move_to_end(key)
        while len(self._items) > self.maxsize:
            self._items.popitem(last=False)

    def __contains__(self, key) -> bool:
        return key in self._items

    def __len__(self) -> int:
        return len(self._items)

    def keys(self) -> list:
        """Keys from the least to the most recently used."""
        return list(self._items)


def _running_loop():
    try:
        return asyncio.get_running_loop()
    except RuntimeError:
        return None


class DynamicJobs:
    """Outcomes of ``compute(key)``, computed on demand one at a time and cached.

    Parameters
    ----------
    compute : callable
        ``compute(key)`` -> a result (e.g. a dynamic :class:`~jumplab.JumpResult`); an
        exception it raises is the key's outcome.
    cache_size : int
        Outcomes kept (:class:`ResultCache`).

    Attributes
    ----------
    cache : ResultCache
    computed, dropped, hits : int
        Computations run, waiting keys dropped for a newer one, requests the cache answered.
    cpu : dict
        key -> CPU time (s, of the computing thread) of its computation.
    running, waiting
        The key being computed and the one waiting (or None).
    """

    def __init__(self, compute, cache_size=CACHE_SIZE):
        self.compute = compute
        self.cache = ResultCache(cache_size)
        self.computed = self.dropped = self.hits = 0
        self.cpu: dict = {}
        self.running = self.waiting = None
        self._done = {}  # key -> the callback of its latest request
        self._thread = None

    def outcome(self, key):
        """The cached outcome of ``key`` (a result or an exception), or None."""
        return self.cache.get(key)

    def request(self, key, done=None):
        """The outcome of ``key`` if it is known; otherwise start (or queue) computing it
        and return None: ``done(key, outcome)`` is then called on the event loop.

        Without a running event loop the outcome is computed now and returned."""
        if key in self.cache:
            self.hits += 1
            return self.cache.get(key)
        loop = _running_loop()
        if loop is None:
            self._finish(key, self._run(key), None)
            return self.cache.get(key)
        self._done[key] = done
        if self.running is None:
            self._start(key, loop)
        elif key == self.running:  # the latest request wins: nothing else need wait
            self._drop_waiting()
        elif key != self.waiting:
            self._drop_waiting()
            self.waiting = key
        return None

    def _drop_waiting(self):
        if self.waiting is not None:
            self.dropped += 1
            self._done.pop(self.waiting, None)
        self.waiting = None

    def _run(self, key):
        t0 = time.thread_time()
        try:
            outcome = self.compute(key)
        except Exception as exc:  # noqa: BLE001 - an outcome to show, not to raise
            outcome = exc
        self.cpu[key] = time.thread_time() - t0
        self.computed += 1
        return outcome

    def _start(self, key, loop):
        self.running = key

        def work():
            outcome = self._run(key)
            loop.call_soon_threadsafe(self._finish, key, outcome, loop)

        self._thread = threading.Thread(target=work, name="jumplab-dynamic", daemon=True)
        self._thread.start()

    def _finish(self, key, outcome, loop):
        """On the event loop: cache the outcome, start the waiting key, tell the requester."""
        self.cache.put(key, outcome)
        done = self._done.pop(key, None)
        if loop is not None:
            self.running = None
            nxt, self.waiting = self.waiting, None
            if nxt is not None:
                self._start(nxt, loop)
        if done is not None:
            done(key, outcome)

    def join(self, timeout=60.0) -> bool:
        """Wait (at most ``timeout`` s) for the running computation's thread; whether it
        ended (its outcome reaches the cache on the event loop's next turn)."""
        thread = self._thread
        if thread is not None:
            thread.join(timeout)
        return thread is None or not thread.is_alive()


def physics_buttons(value="thesis"):
    """The toggle itself: ``physics`` ToggleButtons with the options :data:`PHYSICS`."""
    import ipywidgets as w

    from .errors import JumpError

    if value not in PHYSICS:
        raise JumpError(f"physics must be one of {list(PHYSICS)}, got {value!r}")
    buttons = w.ToggleButtons(
        options=list(PHYSICS),
        value=value,
        description="physics",
        tooltips=[
            "the thesis's kinematic shortcut (3.6.3): the flight starts with v0",
            "the honest dynamics: springs, muscles and the ground's limits (computed once)",
            "both, side by side",
        ],
        style={"button_width": "84px"},
    )
    buttons.add_class("jumplab-physics")
    return buttons


def verdict(label, outcome) -> str:
    """``"label: status: reason"`` of a result, or ``"label: ErrorName: message"``."""
    if isinstance(outcome, BaseException):
        return f"{label}: {type(outcome).__name__}: {outcome}"
    return f"{label}: {outcome.status}: {outcome.reason}"


def landed(outcome) -> bool:
    return not isinstance(outcome, BaseException) and outcome.status == "landed"


class JumpPair:
    """The thesis jump and the dynamic jump of one target, for a live widget.

    Parameters
    ----------
    character : callable, optional
        ``character(k)`` -> the Character with spring constant ``k`` N/m (default
        :func:`jumplab.thesis_character`); called in the computing thread too, so it
        must build a new one (it is cheap: about 1 ms).
    cache_size : int
        Dynamic outcomes kept (:class:`ResultCache`).

    Attributes
    ----------
    jobs : DynamicJobs
        Its keys are ``(k, target)``: the dynamic mode does not read ``t_air`` or
        ``t_windup`` (the planner chooses the flight).
    thesis_results : ResultCache
        The thesis jumps, by ``(k, spec)`` (:meth:`thesis`).
    """

    def __init__(self, character=None, cache_size=CACHE_SIZE):
        from .character import thesis_character

        self.character = character or thesis_character
        self.jobs = DynamicJobs(self._dynamic, cache_size)
        self.thesis_results = ResultCache(cache_size)

    @staticmethod
    def key(k, spec) -> tuple:
        return (float(k), tuple(float(v) for v in spec.target))

    def _dynamic(self, key):
        from .controller import JumpSpec, simulate

        k, target = key
        return simulate(self.character(k), JumpSpec(target=target, physics="dynamic"))

    def thesis(self, k, spec):
        """The thesis jump of ``spec`` at spring constant ``k`` N/m, simulated once per
        (k, spec) while it is among the :data:`CACHE_SIZE` last asked for: a slider moved
        back and forth (notebook 07) redraws without re-simulating (about 70-100 ms of
        CPU a move). ``simulate`` is deterministic, so a kept result is the one it would
        return again; a JumpError (bad input) is raised each time, never kept."""
        from .controller import simulate

        key = (float(k), spec)
        result = self.thesis_results.get(key)
        if result is None:
            result = simulate(self.character(k), spec)
            self.thesis_results.put(key, result)
        return result

    def outcomes(self, k, spec, physics):
        """``{label: outcome}`` of the jumps ``physics`` asks for ("thesis", "dynamic" or
        both) and a :class:`~jumplab.widgets.Pending` when the dynamic one is being
        computed (its outcome is then missing), else None."""
        from .errors import JumpError
        from .widgets import Pending

        if physics not in PHYSICS:
            raise JumpError(f"physics must be one of {list(PHYSICS)}, got {physics!r}")
        out, pending = {}, None
        if physics != "dynamic":
            out["thesis"] = self.thesis(k, spec)
        if physics != "thesis":
            pending = Pending(None)
            outcome = self.jobs.request(self.key(k, spec), lambda *_: pending.fire())
            if outcome is not None:
                out["dynamic"], pending = outcome, None
        return out, pending


def strips(pair, k, spec, physics, **strip_kw):
    """What notebook 07's jump widget shows for ``physics``: the strip of each jump that
    landed (one row each, same scale, when both did) with its reason as the caption.

    A jump that did not land is its status and reason instead of its picture; when no
    jump is left to draw the answer is ``(None, statuses)``, the widget's status line in
    place of the picture (a :class:`~jumplab.JumpError` only when a computation raised one). While the dynamic jump is computed, the answer is a
    :class:`~jumplab.widgets.Pending` showing the thesis strip (if asked for) and the
    "computing" status, never an older picture.
    """
    from .errors import JumpError
    from .viz import plots

    out, pending = pair.outcomes(k, spec, physics)
    rows = {label: r for label, r in out.items() if landed(r)}
    notes = [verdict(label, r) for label, r in out.items() if not landed(r)]
    if pending is not None:
        notes.append(COMPUTING)
    if not rows:
        if pending is not None:
            pending.shown = " ".join(notes)
            return pending
        if any(isinstance(r, BaseException) for r in out.values()):
            raise JumpError("; ".join(notes))  # an error is shown as one
        return None, " ".join(notes)  # a status is not an error: a status line, no picture
    if len(rows) == 1:
        ((label, r),) = rows.items()
        fig = plots.strip(r, **strip_kw)
        reason = r.reason if physics == "thesis" else f"{label}: {r.reason}"
    else:
        fig = plots.strip_grid(rows, **strip_kw)
        reason = " ".join(f"{label}: {r.reason}" for label, r in rows.items())
    answer = (fig, " ".join([reason, *notes]))
    if pending is None:
        return answer
    pending.shown = answer
    return pending
