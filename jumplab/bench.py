"""Benchmarks: ``python -m jumplab.bench`` prints speed *ratios* measured in one run.

Tests never assert wall-clock times; this script measures them. Ratios compare
two ways of doing the same work on the same machine in the same process, so
they hold when the machine's speed drifts.

1. Batched CCD over 8000 pelvis (hip) targets, both legs, feet planted
   (:func:`jumplab.ik.solve_legs`), against the same CCD called target by target
   in a Python loop (timed on a subset, compared per target).
2. Batched CCD per target against ``ikpy`` (a benchmark-only dependency) on the
   same hip -> knee -> ankle chain with the same limits, solving to the same
   tolerance; both accuracies are printed. The same for ``ccd(knee_first=True)``
   (the knee from the law of cosines, then CCD on the hip), and CCD's convergence
   by knee bend, the thesis's CCD against knee_first.

3. The energy method's sample field on a 20^3 grid, vectorized against the same
   computation looped per sample, and its cost per sample at 10^3, 20^3, 30^3 and 40^3.

4. ``simulate()`` of the default 1.6 m forward jump: median wall time; then the dynamic
   mode's 1.0 m jump next to the thesis mode's, CPU time (item 6's first line): first the
   numba kernels are compiled or loaded from numba's cache (:func:`.dynamics.jit.warm_up`,
   reported apart), then the first call (it surveys the plans), then the warm calls timed.
5. Every course notebook executed in a fresh kernel: time per notebook and in all.
6. The dynamic mode: ``simulate(physics="dynamic")`` of the 1.0 m jump next to the
   thesis mode, and the CPU time of its primitives (survey, rigid flights, in-air
   planner).
7. The live widgets (:mod:`jumplab.bench_widgets`): a move of the 3-D view's target
   slider in the kernel (simulate, view update, messages to the browser) and every
   live widget of notebooks 01-07, control by control.

Options: ``--quick`` (small sizes, for the test suite), ``--seed N``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

from .bench_widgets import bench_live_widgets, bench_slider
from .character import thesis_character
from .ik import DEFAULT_TOL, LegStance, ccd, solve_legs
from .lessons.inverse_kinematics import leg_targets


def _best_of(fn, repeat):
    best = np.inf
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def hip_targets(n, rng):
    """n pelvis positions in the balanced box below the standing pelvis (m)."""
    return np.c_[
        rng.uniform(-0.08, 0.08, n), rng.uniform(0.55, 0.90, n), rng.uniform(-0.08, 0.08, n)
    ] + np.array([0.0, 0.0, 0.0])


def bench_batched_vs_loop(n=8000, n_loop=300, seed=0, out=sys.stdout):
    """Ratio of per-target time: CCD looped in Python vs CCD batched over n targets."""
    ch = thesis_character()
    sk = ch.skeleton
    stance = LegStance.from_pose(ch, sk.offsets[0], sk.rest_pose())
    rng = np.random.default_rng(seed)
    targets = hip_targets(n, rng)
    t_batch, res = _best_of(lambda: solve_legs(ch, targets, stance), 3)
    sub = targets[:n_loop]

    def loop():
        return [solve_legs(ch, p, stance) for p in sub]

    t_loop, looped = _best_of(loop, 1)
    same = all(np.array_equal(looped[i][0][0], res[0][i]) for i in range(len(sub)))
    per_b, per_l = t_batch / n, t_loop / len(sub)
    conv = float(np.mean(res[2] <= DEFAULT_TOL))
    print(
        f"[ik] batched CCD, {n} pelvis targets, both legs, 30 sweeps max: "
        f"{t_batch * 1e3:.1f} ms ({per_b * 1e6:.1f} us/target); converged {conv:.1%}",
        file=out,
    )
    print(
        f"[ik] same CCD looped in Python ({len(sub)} targets timed): "
        f"{per_l * 1e6:.1f} us/target; identical results: {same}",
        file=out,
    )
    print(
        f"[ik] ratio looped / batched per target: {per_l / per_b:.1f}x (expected >= 30x)", file=out
    )
    return per_l / per_b


def _ikpy_chain(sk, side):
    from ikpy.chain import Chain
    from ikpy.link import OriginLink, URDFLink

    hip, knee, ankle = (sk.index[f"{j}_{side}"] for j in ("hip", "knee", "ankle"))
    lim = sk.limits
    zero = np.zeros(3)
    links = [
        OriginLink(),
        URDFLink(
            "hip_pitch", zero, zero, rotation=np.array([1.0, 0, 0]), bounds=tuple(lim[hip, 0])
        ),
        URDFLink("hip_roll", zero, zero, rotation=np.array([0, 0, 1.0]), bounds=tuple(lim[hip, 2])),
        URDFLink(
            "knee",
            sk.offsets[knee],
            zero,
            rotation=np.array([1.0, 0, 0]),
            bounds=tuple(lim[knee, 0]),
        ),
        URDFLink("ankle", sk.offsets[ankle], zero, rotation=np.array([1.0, 0, 0]), bounds=(0, 0)),
    ]
    return Chain(links, active_links_mask=[False, True, True, True, False])


def bench_vs_ikpy(n=200, seed=1, out=sys.stdout):
    """Per-target time and accuracy: batched CCD vs ikpy, same leg chain and tolerance."""
    try:
        import ikpy  # noqa: F401
    except ImportError:
        print("[ikpy] ikpy is not installed (pip install -e '.[bench]'); skipped", file=out)
        return None
    import warnings

    sk = thesis_character().skeleton
    chain_ix, hip, eye, targets, _ = leg_targets(sk, n, seed, knee_deg=(40, 140))
    start = np.array([[-0.2, 0, 0], [0.4, 0, 0], [0, 0, 0]])
    args = (hip, eye, sk.offsets[chain_ix], sk.limits[chain_ix], targets, start)
    t_ccd, res = _best_of(lambda: ccd(*args, max_iter=100), 3)
    t_kf, res_kf = _best_of(lambda: ccd(*args, max_iter=100, knee_first=True), 3)
    chain = _ikpy_chain(sk, "l")
    init = [0.0, -0.2, 0.0, 0.4, 0.0]

    def run_ikpy():
        errs = []
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for t in targets:
                q = chain.inverse_kinematics(t, initial_position=init)
                errs.append(np.linalg.norm(chain.forward_kinematics(q)[:3, 3] - t))
        return np.array(errs)

    t_ikpy, ikpy_err = _best_of(run_ikpy, 1)
    per_c, per_k, per_i = t_ccd / n, t_kf / n, t_ikpy / n
    print(
        f"[ikpy] {n} leg targets: batched CCD {per_c * 1e6:.1f} us/target, "
        f"ikpy {per_i * 1e6:.1f} us/target; ratio ikpy / CCD {per_i / per_c:.1f}x",
        file=out,
    )
    print(
        f"[ikpy] CCD with knee_first (knee by law of cosines, CCD on the hip): "
        f"{per_k * 1e6:.1f} us/target, ratio ikpy / CCD knee_first {per_i / per_k:.1f}x; "
        f"converged {res_kf.converged.mean():.1%}, max error {res_kf.error.max():.2e} m",
        file=out,
    )
    print(
        f"[ikpy] accuracy (m): CCD median {np.median(res.error):.2e} max {res.error.max():.2e} "
        f"(tol {DEFAULT_TOL:g}, converged {res.converged.mean():.1%}); ikpy median "
        f"{np.median(ikpy_err):.2e} max {ikpy_err.max():.2e} "
        f"(within tol {np.mean(ikpy_err <= DEFAULT_TOL):.1%})",
        file=out,
    )
    return per_i / per_c, per_i / per_k


def bench_ccd_convergence(n=20000, seed=2, out=sys.stdout):
    """How many CCD sweeps random reachable leg targets need, by knee bend of the answer."""
    sk = thesis_character().skeleton
    chain_ix, hip, eye, targets, e = leg_targets(sk, n, seed, knee_deg=(0, 140))
    start = np.array([[-0.2, 0, 0], [0.4, 0, 0], [0, 0, 0]])
    knee = np.degrees(e[:, 1, 0])
    for knee_first in (False, True):
        res = ccd(
            hip,
            eye,
            sk.offsets[chain_ix],
            sk.limits[chain_ix],
            targets,
            start,
            max_iter=100,
            knee_first=knee_first,
        )
        name = "knee_first" if knee_first else "thesis CCD"
        for lo, hi in ((0, 20), (20, 40), (40, 90), (90, 140)):
            m = (knee >= lo) & (knee < hi)
            print(
                f"[ccd] {name:10s} knee {lo:3d}-{hi:3d} deg: converged in <=30 sweeps "
                f"{np.mean(res.converged[m] & (res.iterations[m] <= 30)):.1%}, in <=100 "
                f"{res.converged[m].mean():.1%}, median sweeps {np.median(res.iterations[m]):.0f}",
                file=out,
            )


def bench_sample_field(sizes=(10, 20, 30, 40), n_loop=200, out=sys.stdout):
    """The energy field (3.6.1): vectorized vs per-sample loop, and its growth with N."""
    from .sampling import energy_field, solve_legs_analytic

    ch = thesis_character()
    sk = ch.skeleton
    stance = LegStance.from_pose(ch, sk.offsets[0], sk.rest_pose())
    times, cpu, ratio = {}, {}, None
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(
        f"[field] load average {load:.1f} on {os.cpu_count()} cores (wall time includes "
        "waiting for a core; the CPU time does not)",
        file=out,
    )
    for g in sizes:
        # best of more calls where a call is short (10^3: 1 ms), so that a busy machine's
        # interruptions do not make the number
        repeat = 20 if g <= 10 else 3 if g <= 30 else 2
        times[g], cpu[g], field = _best_wall_cpu(lambda g=g: energy_field(ch, grid=g), repeat)
        print(
            f"[field] {g}^3 = {g**3} samples: {times[g] * 1e3:.1f} ms "
            f"({times[g] / g**3 * 1e6:.2f} us/sample; CPU time of this process "
            f"{cpu[g] / g**3 * 1e6:.2f} us/sample)",
            file=out,
        )
        if g == 20 or (g == sizes[-1] and ratio is None):
            sub = field.pelvis[:: max(1, g**3 // n_loop)]

            def loop():
                return [ch.muscle_energy(solve_legs_analytic(ch, p, stance)[1]).sum() for p in sub]

            t_loop, _ = _best_of(loop, 1)
            ratio = (t_loop / len(sub)) / (times[g] / g**3)
            print(
                f"[field] {g}^3 vectorized vs looped per sample ({len(sub)} timed): "
                f"{ratio:.0f}x (expected >= 50x)",
                file=out,
            )
    g0, g1 = sizes[0], sizes[-1]
    growth = (cpu[g1] / cpu[g0]) / ((g1 / g0) ** 3)
    print(
        f"[field] CPU cost per sample at {g1}^3 relative to {g0}^3: {growth:.2f} "
        "(1 = linear, < 1: a fixed cost per call spread over more samples)",
        file=out,
    )
    threads = _field_with_threads(ch, g1, 2)
    print(
        f"[field] {g1}^3 with blocks in 2 threads (sampling.FIELD_THREADS = 2): "
        f"{threads / g1**3 * 1e6:.2f} us/sample (1 thread: {times[g1] / g1**3 * 1e6:.2f})",
        file=out,
    )
    rows = {f"field us/sample at {g}^3 (target < 1)": times[g] / g**3 * 1e6 for g in sizes}
    rows.update({f"field CPU us/sample at {g}^3": cpu[g] / g**3 * 1e6 for g in sizes})
    rows[f"field us/sample at {g1}^3, 2 threads"] = threads / g1**3 * 1e6
    rows["field vectorized / looped per sample"] = ratio
    rows[f"field CPU cost per sample {g1}^3 / {g0}^3 (1 = linear)"] = growth
    return rows


def _best_wall_cpu(fn, repeat):
    """(best wall time, best CPU time of this process, last result) of ``fn()``, s.

    The CPU time is the one to compare when other programs share the cores: it leaves
    out the time the process waited for one."""
    wall, cpu, out = np.inf, np.inf, None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        wall, cpu = min(wall, time.perf_counter() - t0), min(cpu, time.process_time() - c0)
    return wall, cpu, out


def _field_with_threads(ch, g, threads):
    """Best wall time of ``energy_field(ch, grid=g)`` with ``threads`` threads, s."""
    from . import sampling

    saved = sampling.FIELD_THREADS
    sampling.FIELD_THREADS = threads
    try:
        return _best_of(lambda: sampling.energy_field(ch, grid=g), 2)[0]
    finally:
        sampling.FIELD_THREADS = saved


def bench_simulate(runs=15, out=sys.stdout):
    """Median wall time of simulate() for the default 1.6 m forward jump (target < 100 ms)."""
    from .controller import _FIELD_CACHE, JumpSpec, simulate

    ch = thesis_character()
    spec = JumpSpec(target=(0, 0, 1.6))
    _FIELD_CACHE.clear()
    t0 = time.perf_counter()
    simulate(ch, spec)
    cold = time.perf_counter() - t0
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        simulate(ch, spec)
        times.append(time.perf_counter() - t0)
    print(
        f"[simulate] 1.6 m forward: median {np.median(times) * 1e3:.1f} ms over {runs} runs "
        f"(min {min(times) * 1e3:.1f}, max {max(times) * 1e3:.1f}); first call, which also "
        f"samples the field: {cold * 1e3:.1f} ms (target < 100 ms)",
        file=out,
    )


def bench_notebooks(out=sys.stdout):
    """Execute every course notebook top to bottom in a fresh kernel; print the times."""
    from pathlib import Path

    try:
        import nbformat
        from nbclient import NotebookClient
    except ImportError:  # pragma: no cover - part of the lab extra
        print("[notebooks] nbclient is not installed; skipped", file=out)
        return None
    folder = Path(__file__).resolve().parents[1] / "instructor"  # the edition with solutions
    paths = sorted(folder.glob("[0-9][0-9]_*.ipynb"))
    if not paths:
        print(f"[notebooks] no notebooks under {folder}; skipped", file=out)
        return None
    total = 0.0
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        t0 = time.perf_counter()
        NotebookClient(
            nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(folder)}}
        ).execute()
        dt = time.perf_counter() - t0
        total += dt
        print(f"[notebooks] {path.name}: {dt:.1f} s", file=out)
    print(
        f"[notebooks] all {len(paths)} notebooks: {total:.1f} s (target < 120 s, each < 20 s)",
        file=out,
    )
    return total


def print_summary(rows, out=sys.stdout):
    """The ratios and per-sample costs measured in this run, one table."""
    rows = {k: v for k, v in rows.items() if v is not None}
    width = max(len(k) for k in rows)
    print(f"\n{'measured in this run':<{width}}  value", file=out)
    for k, v in rows.items():
        print(f"{k:<{width}}  {v:8.2f}", file=out)


def bench_dynamic(runs=3, out=sys.stdout, rows=None):
    """Time of ``simulate`` with ``physics="dynamic"`` (the honest jump, issue 9) for
    the 1.0 m forward jump at k = 40000, planning included (target < 300 ms), next to the
    thesis mode's in the same run; the first call also surveys the plans (cached per
    character). Best wall and CPU time of ``runs`` calls each (the CPU time leaves out
    the waits for a core on a shared machine). Returns dynamic / thesis (CPU); ``rows``
    (dict), when given, gets the summary table's rows."""
    from .controller import JumpSpec, simulate

    ch = thesis_character(40000)
    spec = JumpSpec(target=(0, 0, 1.0), physics="dynamic")
    thesis = JumpSpec(target=(0, 0, 1.0))
    jit, compiled = _compile_kernels(ch)
    c0 = time.process_time()
    res = simulate(ch, spec)
    cold = time.process_time() - c0
    dyn, dyn_cpu, _ = _best_wall_cpu(lambda: simulate(ch, spec), runs)
    kin, kin_cpu, _ = _best_wall_cpu(lambda: simulate(ch, thesis), runs)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(
        f"[simulate] numba kernels ready in {jit:.2f} s CPU ({compiled}); then the first "
        f"dynamic call (with the survey, cached per character) {cold:.2f} s CPU",
        file=out,
    )
    print(
        f"[simulate] 1.0 m forward, k = 40000: dynamic {dyn_cpu * 1e3:.0f} ms CPU "
        f"({dyn * 1e3:.0f} ms wall; planning included, warm; status {res.status}), "
        f"thesis mode {kin_cpu * 1e3:.0f} ms CPU "
        f"({kin * 1e3:.0f} ms wall): dynamic / thesis = {dyn_cpu / kin_cpu:.1f} "
        f"(target: dynamic < 300 ms; load average {load:.1f} on {os.cpu_count()} cores)",
        file=out,
    )
    if rows is not None:
        rows["dynamic simulate (1.0 m), ms CPU (target < 300)"] = dyn_cpu * 1e3
        rows["thesis simulate (1.0 m), ms CPU"] = kin_cpu * 1e3
        rows["dynamic / thesis simulate (1.0 m), CPU"] = dyn_cpu / kin_cpu
        rows["dynamic first call (survey), s CPU"] = cold
        rows["numba kernels compile or load, s CPU"] = jit
    return dyn_cpu / kin_cpu


def _compile_kernels(ch):
    """Call every compiled kernel of the dynamic mode once on a small state (the bench
    warms up before it times): ``(CPU s, "compiled" or "loaded from numba's cache")``."""
    from .dynamics import jit

    c0 = time.process_time()
    misses = jit.warm_up(ch)
    took = time.process_time() - c0
    return took, f"{misses} compiled, the rest loaded from numba's cache"


def bench_dynamic_parts(runs=3, out=sys.stdout):
    """CPU time of the dynamic mode's primitives (issue 14), at k = 40000: the survey of
    the plans along +z (its first call, target independent, then cached), the rigid
    flights of the surveyed plans that take off (scored against the 1.0 m target) and
    the in-air planner (:func:`.dynamics.airplan.plan_flight`: a scan of landing poses,
    then secant steps) for the example push of notebook 11, as it left the ground
    (infeasible: the scan only) and with a fifth of its spin (planned). Returns the
    seconds by name."""
    import importlib

    from .dynamics import airplan, inair, simulate_dynamic
    from .lessons.honest_jump import EXAMPLE_PLAN
    from .scene import Scene

    sv = importlib.import_module("jumplab.dynamics.survey")  # the module, not the function
    ch = thesis_character(40000)
    sv._survey.cache_clear()
    t0 = time.process_time()
    surv = sv.survey(ch, (0.0, 1.0))
    times = {"survey (first call)": time.process_time() - t0}
    target = np.array([0.0, 0.0, 1.0])
    times["rigid flights of the surveyed plans"] = _best_cpu(
        lambda: sv._score(ch, surv, target, Scene()), runs
    )
    takeoff = inair.takeoff_state(simulate_dynamic(ch, target, plan=dict(EXAMPLE_PLAN)))
    gentle = inair.TakeOff(takeoff.com, takeoff.com_velocity, (1.0, 0, 0), takeoff.euler)
    for name, (to, goal) in {
        "plan_flight, example take-off (scan)": (takeoff, (0, 0, -0.6)),
        "plan_flight, a fifth of its spin (scan + secant)": (gentle, (0, 0, -0.28)),
    }.items():
        times[name] = _best_cpu(lambda: airplan.plan_flight(ch, to, goal, Scene()), runs)  # noqa: B023
    for name, s in times.items():
        print(f"[dynamics] {name}: {s * 1e3:.0f} ms CPU", file=out)
    return times


def _best_cpu(fn, repeat):
    """Least CPU time (s) of ``repeat`` calls (CPU, not wall: the machine is shared)."""
    best = np.inf
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        best = min(best, time.process_time() - t0)
    return best


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m jumplab.bench", description=__doc__.split("\n")[0])
    p.add_argument("--quick", action="store_true", help="small sizes (for tests)")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    q = a.quick
    rows = {
        "CCD looped / batched per target": bench_batched_vs_loop(
            n=400 if q else 8000, n_loop=20 if q else 300, seed=a.seed
        ),
    }
    ikpy = bench_vs_ikpy(n=10 if q else 200, seed=a.seed + 1) or (None, None)
    rows["ikpy / batched CCD per target"] = ikpy[0]
    rows["ikpy / CCD knee_first per target (target >= 100)"] = ikpy[1]
    bench_ccd_convergence(n=500 if q else 20000, seed=a.seed + 2)
    rows.update(
        bench_sample_field(sizes=(5, 10) if q else (10, 20, 30, 40), n_loop=20 if q else 200)
    )
    bench_simulate(runs=3 if q else 15)
    bench_dynamic(runs=1 if q else 3, rows=rows)  # next to the thesis mode, same run
    rows["slider move in the kernel, ms"] = bench_slider(moves=2 if q else 5)
    if not q:
        bench_live_widgets()
        bench_dynamic_parts()
        bench_notebooks()
    print_summary(rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
