"""The benchmark studies: what is measured, side by side with the obvious alternative in one
run.  Each ``bench_*`` returns plain numbers (JSON-ready); :mod:`benchmarks.report` renders them.

1. Half cycle: rollerwalk's compiled half cycle vs the same model lambdified from SymPy and
   integrated by scipy's solve_ivp (DOP853, same rtol, terminal events per phase).
2. Limit cycle: rollerwalk's shooter (exact Jacobian, with Floquet multipliers) vs MINPACK's
   Levenberg-Marquardt (``scipy.optimize.root(method="lm")``, finite-difference Jacobian) over
   the baseline simulator, from the same start.  ``fsolve`` itself needs as many equations as
   unknowns; the 4-equation residual needs its least-squares sibling from the same library.
3. Maps: limit cycles per second (with multipliers) for a 50 x 50 (K, Theta) map.
4. Start-up: ``python -m rollerwalk.shoot --json`` wall time, warm and cold numba cache.
5. Profile: where the time goes.
"""

from __future__ import annotations

import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.optimize import root

from derive.reference import lambdified_half_cycle
from rollerwalk import ModelParameters, simulate, solve
from rollerwalk.core.hybrid import run_half_cycle
from rollerwalk.core.records import (
    columns,
    half_cycle_outputs,
    problem,
    samples_every,
    start_grid,
    tolerances,
)
from rollerwalk.core.shooting import (
    GUESS_COMPRESSION,
    GUESS_INTERVAL,
    GUESS_RATE,
    MAX_SOLVE_RHS,
    default_guesses,
)
from rollerwalk.generated import layout as lay
from rollerwalk.model import paper
from rollerwalk.solve.periodic import T_MAX
from rollerwalk.solve.sweep import Grid, run

RTOL = 1e-10
TABLE1 = tuple((row.speed, row.stiffness, row.angle) for row in paper.TABLE1)
MAP = dict(
    radius=(0.3,),
    stiffness=tuple(np.linspace(15000, 35000, 50)),
    angle=tuple(np.linspace(20, 30, 50)),
    speed=(1.35,),
)
#: Speed-ups over the baselines; limit cycles/s on the 50 x 50 map; start-up (s), warm and
#: cold cache (targets: 5000 cycles/s, 0.4 s warm, 15 s of compilation on an empty cache).
TARGETS = dict(
    half_cycle_speedup=100.0,
    limit_cycle_speedup=100.0,
    map_cycles_per_s=5000.0,
    warm_start_s=0.4,
    cold_start_s=15.0,
)


def _cpu_ticks():
    """(steal, total) jiffies of all CPUs from /proc/stat; None where it is not readable."""
    try:
        fields = Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]
    except OSError:
        return None
    ticks = [int(v) for v in fields[:8]]  # user nice system idle iowait irq softirq steal
    return ticks[7], sum(ticks)


def host_state(function):
    """Run ``function``; return (its result, the host during it): the share of CPU time the
    hypervisor gave to other guests (steal) and the 1-minute load average at its end.  The
    absolute targets depend on these; the ratios much less."""
    before = _cpu_ticks()
    result = function()
    after = _cpu_ticks()
    steal = None
    if before and after and after[1] > before[1]:
        steal = (after[0] - before[0]) / (after[1] - before[1])
    return result, dict(steal_fraction=steal, load_average_1min=os.getloadavg()[0])


def median_time(function, repeats, warmup=2):
    for _ in range(warmup):
        function()
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        samples.append(time.perf_counter() - start)
    return statistics.median(samples)


#: Interleaved repetitions of the half cycle (core, API: 100 calls a sample) and its lambdify
#: baseline (one ~4 ms call a sample).
HALF_CYCLE_REPEATS = 30


def bench_half_cycle():
    params = ModelParameters(**paper.PREFERRED_PARAMETERS)
    gait = solve(params, paper.PREFERRED_SPEED)
    L, rate = gait.initial_L, gait.initial_theta_dot
    p = params.to_array()
    core, nfev_ours = _half_cycle_call(params, paper.PREFERRED_SPEED)
    ours = simulate(params, L, rate, rtol=RTOL, dt_out=0)
    baseline = lambdified_half_cycle(p, L, rate, rtol=RTOL, atol=RTOL * 1e-2)
    agree = (
        abs(ours.step_length - baseline.step_length) / baseline.step_length,
        abs(ours.half_period - baseline.half_period) / baseline.half_period,
    )
    times = _interleaved(  # core, API and baseline in turn, so all see the same host
        dict(
            core=core,
            api=lambda: simulate(params, L, rate, rtol=RTOL, dt_out=0),
            baseline=lambda: lambdified_half_cycle(p, L, rate, rtol=RTOL, atol=RTOL * 1e-2),
        ),
        repeats=HALF_CYCLE_REPEATS,
        calls=dict(core=100, api=100),
    )
    t_core, t_api, t_base = (times[k]["median_s"] for k in ("core", "api", "baseline"))
    return dict(
        rollerwalk_core_min_s=times["core"]["min_s"],
        baseline_min_s=times["baseline"]["min_s"],
        rollerwalk_core_s=t_core,
        rollerwalk_api_s=t_api,
        baseline_s=t_base,
        speedup_core=t_base / t_core,
        speedup_api=t_base / t_api,
        rhs_evaluations_rollerwalk=nfev_ours,
        rhs_evaluations_baseline=baseline.rhs_evaluations,
        ns_per_rhs_rollerwalk=t_core / nfev_ours * 1e9,
        ns_per_rhs_baseline=t_base / baseline.rhs_evaluations * 1e9,
        step_length_relative_difference=agree[0],
        half_period_relative_difference=agree[1],
        agree_to_1e8=bool(max(agree) < 1e-8),
    )


def _baseline_residual(p, speed):
    def residual(u):
        ref = lambdified_half_cycle(p, u[0], u[1], rtol=RTOL, atol=RTOL * 1e-2)
        if ref is None:
            return np.full(4, 1e3)
        return np.array(
            [
                ref.final_state[1] - u[0],
                ref.final_state[2] - u[1],
                ref.final_state[3],
                ref.step_length / ref.half_period - speed,
            ]
        )

    return residual


#: Interleaved repetitions of each limit-cycle solve and of its baseline (0.1 s each).
LIMIT_CYCLE_REPEATS = 7


def bench_limit_cycles():
    rows = []
    for speed, stiffness, angle in TABLE1:
        params = ModelParameters(radius=0.3, stiffness=stiffness, angle=angle)
        p = params.to_array()
        starts, _, _ = default_guesses(
            problem(p, lay.GAIT_WALK, speed),
            tolerances(1e-10, 1e-12, T_MAX),  # the ranking reads t_max and the integrator
            start_grid(GUESS_COMPRESSION, GUESS_RATE, GUESS_INTERVAL),
            np.full(1, MAX_SOLVE_RHS),
        )
        start = tuple(starts[0])
        ours = solve(params, speed, guess=start, dt_out=0)
        residual = _baseline_residual(p, speed)

        def baseline(residual=residual, start=start):
            options = dict(xtol=1e-12, ftol=1e-12)
            return root(residual, np.array(start), method="lm", options=options)

        base = baseline()
        # the lambdas are timed at once, inside this iteration (B023 does not apply)
        times = _interleaved(
            dict(
                ours=lambda: solve(params, speed, guess=start, dt_out=0),  # noqa: B023
                full=lambda: solve(params, speed, dt_out=0),  # noqa: B023
                baseline=baseline,
            ),
            repeats=LIMIT_CYCLE_REPEATS,
            warmup=1,
            calls=dict(ours=20, full=5),
        )
        rows.append(
            dict(
                speed=speed,
                stiffness=stiffness,
                angle=angle,
                start=list(start),
                rollerwalk_s=times["ours"]["median_s"],
                rollerwalk_min_s=times["ours"]["min_s"],
                rollerwalk_default_guess_s=times["full"]["median_s"],
                baseline_s=times["baseline"]["median_s"],
                baseline_min_s=times["baseline"]["min_s"],
                speedup=times["baseline"]["median_s"] / times["ours"]["median_s"],
                baseline_converged=bool(np.linalg.norm(base.fun) < 1e-8),
                baseline_residual_evaluations=int(base.nfev),
                initial_state_difference=float(
                    np.abs(base.x - [ours.initial_L, ours.initial_theta_dot]).max()
                ),
            )
        )
    return rows


def bench_map(repeats=3):
    """The sweep CLI's own path (sweep.run: CSV, process pool), median wall time of repeats."""
    import pandas as pd

    grid = Grid(**MAP)
    out = {}
    for workers in (1, os.cpu_count() or 1):
        walls = []
        for _ in range(repeats):
            with tempfile.TemporaryDirectory() as tmp:
                path = Path(tmp) / "map.csv"
                t0 = time.perf_counter()
                run(grid, path, workers=workers, progress=False)
                walls.append(time.perf_counter() - t0)
                converged = int(pd.read_csv(path)["converged"].sum())
        elapsed = statistics.median(walls)
        out[f"workers_{workers}"] = dict(
            workers=workers,
            wall_s=elapsed,
            wall_s_runs=walls,
            points=grid.size,
            limit_cycles=converged,
            points_per_s=grid.size / elapsed,
            limit_cycles_per_s=converged / elapsed,
            coverage=converged / grid.size,
        )
    return out


#: The retraction variant beside the fixed leg: the preferred gait's parameters and the
#: 50 x 50 map, with the swing leg retracting at this rate (rad/s).
RETRACTION = 1.5


def _interleaved(functions: dict, repeats: int, warmup: int = 2, calls: dict | None = None) -> dict:
    """Median and minimum wall time per call of each function, timed in alternation (A B A B
    ...); ``calls[name]`` back-to-back calls make one sample of a fast function, so that each
    sample runs as it does in a loop, not on caches a slow neighbour has just emptied."""
    calls = {name: (calls or {}).get(name, 1) for name in functions}
    for _ in range(warmup):
        for function in functions.values():
            function()
    samples = {name: [] for name in functions}
    for _ in range(repeats):
        for name, function in functions.items():
            start = time.perf_counter()
            for _ in range(calls[name]):
                function()
            samples[name].append((time.perf_counter() - start) / calls[name])
    return {name: dict(median_s=statistics.median(s), min_s=min(s)) for name, s in samples.items()}


def _half_cycle_call(params, speed):
    """A compiled half cycle (no sensitivities, no samples) from params' periodic start, and
    its RHS evaluation count."""
    gait = solve(params, speed)
    p = params.to_array()
    x0 = np.zeros(lay.N_SS)
    x0[lay.SS_L], x0[lay.SS_THETA_DOT] = gait.initial_L, gait.initial_theta_dot
    # the records are made once: not timed
    limits, no_columns = tolerances(RTOL, RTOL * 1e-2, T_MAX), columns(0)
    no_samples, out = samples_every(0.0, 0), half_cycle_outputs(0)

    def call():
        run_half_cycle(x0, p, lay.GAIT_WALK, limits, no_columns, no_samples, out)

    call()
    return call, int(out.summary[lay.SUM_RHS_EVALUATIONS])


def bench_retraction(repeats=3):
    """The retraction variant against the fixed leg, interleaved: one half cycle (the preferred
    gait's parameters, omega = RETRACTION) and the 50 x 50 map on all cores."""
    import pandas as pd

    base = dict(paper.PREFERRED_PARAMETERS)
    fixed, fixed_nfev = _half_cycle_call(ModelParameters(**base), paper.PREFERRED_SPEED)
    retracting, retracting_nfev = _half_cycle_call(
        ModelParameters(**base, retraction=RETRACTION), paper.PREFERRED_SPEED
    )
    half = _interleaved(dict(fixed=fixed, retraction=retracting), 300)
    workers = os.cpu_count() or 1
    counts = {}

    def map_run(name, grid):
        def run_once():
            with tempfile.TemporaryDirectory() as tmp:
                path = Path(tmp) / "map.csv"
                run(grid, path, workers=workers, progress=False)
                counts[name] = int(pd.read_csv(path)["converged"].sum())

        return run_once

    maps = _interleaved(
        dict(
            fixed=map_run("fixed", Grid(**MAP)),
            retraction=map_run("retraction", Grid(**MAP, retraction=(RETRACTION,))),
        ),
        repeats,
        warmup=1,
    )
    points = Grid(**MAP).size
    return dict(
        retraction_rate=RETRACTION,
        half_cycle={
            name: dict(**half[name], rhs_evaluations=n, ns_per_rhs=half[name]["median_s"] / n * 1e9)
            for name, n in (("fixed", fixed_nfev), ("retraction", retracting_nfev))
        },
        half_cycle_time_ratio=half["retraction"]["median_s"] / half["fixed"]["median_s"],
        half_cycle_ns_per_rhs_ratio=(half["retraction"]["median_s"] / retracting_nfev)
        / (half["fixed"]["median_s"] / fixed_nfev),
        map={
            name: dict(
                **maps[name],
                workers=workers,
                points=points,
                limit_cycles=counts[name],
                limit_cycles_per_s=counts[name] / maps[name]["median_s"],
            )
            for name in ("fixed", "retraction")
        },
        map_time_per_point_ratio=maps["retraction"]["median_s"] / maps["fixed"]["median_s"],
    )


#: Cold starts measured (the median is reported).
COLD_RUNS = 3


def bench_startup():
    command = [sys.executable, "-m", "rollerwalk.shoot", "--json"]
    env = dict(os.environ)
    subprocess.run(command, check=True, capture_output=True, env=env)
    warm = []
    for _ in range(5):
        t0 = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True, env=env)
        warm.append(time.perf_counter() - t0)
    cold = []
    for _ in range(COLD_RUNS):  # each with an empty cache: numba compiles everything
        with tempfile.TemporaryDirectory() as cache:
            t0 = time.perf_counter()
            subprocess.run(
                command, check=True, capture_output=True, env=dict(env, NUMBA_CACHE_DIR=cache)
            )
            cold.append(time.perf_counter() - t0)
    return dict(
        warm_cache_s=statistics.median(warm),
        cold_cache_s=statistics.median(cold),
        cold_cache_runs_s=cold,
    )


def _median_probe(code, repeats=3):
    """Run ``code`` in fresh interpreters; medians of the numbers it prints, one per column."""
    runs = [
        tuple(
            map(
                float,
                subprocess.run(
                    [sys.executable, "-c", code], check=True, capture_output=True, text=True
                ).stdout.split(),
            )
        )
        for _ in range(repeats)
    ]
    return tuple(statistics.median(column) for column in zip(*runs))


def bench_profile():
    """Where the time goes: the RHS kernels alone, the map's points by kind (with the Python
    around a solve), and the fixed start-up costs."""
    t_ss, t_ds = _rhs_kernel_s()
    return dict(
        ss_rhs_ns=t_ss * 1e9,
        ds_rhs_ns=t_ds * 1e9,
        **_map_point_times(),
        **_fixed_startup(),
    )


def _rhs_kernel_s() -> tuple[float, float]:
    """Seconds per call of the generated single- and double-support RHS in a compiled loop."""
    from numba import njit

    from rollerwalk.generated.double_support import ds_rhs
    from rollerwalk.generated.single_support import ss_rhs

    @njit
    def loop_ss(x, p, out, n):
        for _ in range(n):
            ss_rhs(x, p, out)

    @njit
    def loop_ds(x, p, out, n):
        for _ in range(n):
            ds_rhs(x, p, out)

    p = ModelParameters().to_array()
    n = 200_000
    x4, x6, out = (
        np.array([0.1, 0.68, 1.3, 0.1]),
        np.array([0.3, 0.68, 1.4, 0.3, -0.3, 0.69]),
        np.empty(6),
    )
    t_ss = median_time(lambda: loop_ss(x4, p, out, n), 5) / n
    t_ds = median_time(lambda: loop_ds(x6, p, out, n), 5) / n
    return t_ss, t_ds


def _timer(function, record):
    """``function``, calling ``record(result, seconds)`` after each call."""

    def timed(*args, **kwargs):
        start = time.perf_counter()
        result = function(*args, **kwargs)
        record(result, time.perf_counter() - start)
        return result

    return timed


def _map_point_times() -> dict:
    """Every fifth line of the map, solve() timed per point by whether it found a gait (and
    whether a search ran), with the Python around a converged solve and the CSV row."""
    from rollerwalk.solve import periodic as periodic_module
    from rollerwalk.solve import sweep as sweep_module

    grid = Grid(**MAP)
    spent = {True: [], False: []}  # solve() per point, by whether it found a gait
    python = []  # of a converged solve(): the time outside compiled code
    rows = []  # sweep._row per point
    compiled = []
    searched = []  # of a point without a gait: whether a search ran (some start simulated)

    def record_solve(gait, elapsed):
        spent[gait.converged].append(elapsed)
        if not gait.converged:
            searched.append(math.isfinite(gait.residual_norm))
        if gait.converged:
            python.append(elapsed - sum(compiled))
        compiled.clear()

    patches = [
        (sweep_module, "solve", record_solve),
        (periodic_module, "run_solve_periodic", lambda _, elapsed: compiled.append(elapsed)),
        (sweep_module, "_row", lambda _, elapsed: rows.append(elapsed)),
    ]
    originals = [getattr(module, name) for module, name, _ in patches]
    for (module, name, record), original in zip(patches, originals):
        setattr(module, name, _timer(original, record))
    try:
        for line in grid.lines()[::5]:
            sweep_module.solve_line(grid, line)
    finally:
        for (module, name, _), original in zip(patches, originals):
            setattr(module, name, original)
    total = sum(spent[True]) + sum(spent[False])
    failed = list(zip(spent[False], searched))
    by_search = {kind: [t for t, k in failed if k == kind] for kind in (True, False)}
    return dict(
        map_converged_ms=1e3 * float(np.mean(spent[True])),
        map_failed_ms=1e3 * float(np.mean(spent[False])),
        map_failed_share=sum(spent[False]) / total,
        map_failed_searched_ms=1e3 * float(np.mean(by_search[True])),
        map_failed_unsimulated_ms=1e3 * float(np.mean(by_search[False])),
        map_failed_searched_share=float(np.mean(searched)),
        map_converged_python_ms=1e3 * float(np.mean(python)),
        map_row_ms=1e3 * float(np.mean(rows)),
    )


def _fixed_startup() -> dict:
    """Seconds of start-up in fresh processes (medians): importing rollerwalk and its first
    solve, numba's import and CPU-target initialisation, and scipy.linalg's import."""
    imports, first_solve = _median_probe(
        "import time; t0 = time.perf_counter(); import rollerwalk; t1 = time.perf_counter(); "
        "rollerwalk.solve(rollerwalk.ModelParameters(), 1.35); t2 = time.perf_counter(); "
        "print(t1 - t0, t2 - t1)"
    )
    # numba's own fixed start-up: importing it, and the target initialisation that its first
    # cached load triggers (it imports numba's implementation registries, scipy.linalg included)
    numba_import, numba_target_init = _median_probe(
        "import time; t0 = time.perf_counter(); import numba; t1 = time.perf_counter(); "
        "from numba.core.registry import cpu_target; cpu_target.target_context.refresh(); "
        "print(t1 - t0, time.perf_counter() - t1)"
    )
    # of which importing scipy.linalg (numba's check for a BLAS) alone, numpy already loaded
    (scipy_linalg_import,) = _median_probe(
        "import time, numpy; t0 = time.perf_counter(); import scipy.linalg; "
        "print(time.perf_counter() - t0)"
    )
    return dict(
        import_s=imports,
        first_solve_s=first_solve,
        numba_import_s=numba_import,
        numba_target_init_s=numba_target_init,
        scipy_linalg_import_s=scipy_linalg_import,
    )
