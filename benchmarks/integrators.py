"""The two integrators of a half cycle side by side (``make bench``'s ``integrators`` study):
the preferred gait's full half cycle, plain and with the shooter's 3 sensitivity columns, on
the DOP853 at rtol 1e-9 .. 1e-11 and the Taylor series at tol 1e-8 .. 1e-12, each row with its
error against the DOP853 at rtol 1e-13 (the largest of the event times', the step length's, the
final state's and, with columns, Phi's absolute differences); times are the minimum of
interleaved samples of 100 calls, with a matched Taylor row (the lowest order as accurate as
the DOP853 at rtol 1e-10); then each integrator's time at the DOP853's error at rtol 1e-10
(benchmarks/accuracy.py) and the 50 x 50 map on each.
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

import numpy as np

from rollerwalk import ModelParameters, solve
from rollerwalk.core.hybrid import run_half_cycle
from rollerwalk.core.records import columns, half_cycle_outputs, samples_every, tolerances
from rollerwalk.generated import layout as lay
from rollerwalk.model import paper
from rollerwalk.solve.periodic import T_MAX
from rollerwalk.solve.sweep import Grid, run

from .accuracy import equal_accuracy
from .measure import MAP, _interleaved

#: (integrator, tolerance) of each row; the DOP853 row at rtol 1e-10 is the reference
#: (REFERENCE_ROW).
ROWS = [("dop853", rtol) for rtol in (1e-9, 1e-10, 1e-11)] + [
    ("taylor", tol) for tol in (1e-8, 1e-10, 1e-12)
]
REFERENCE_RTOL = 1e-13
REFERENCE_ROW = "dop853 1e-10"
REPEATS = 9
CALLS = 100
#: Orders tried for the matched Taylor row: the lowest whose half cycle is as accurate as the
#: DOP853's at rtol 1e-10 (a Taylor step's size and error depend on the tolerance only through
#: its order, so one tolerance per order is the whole search; exp(-2 (p - 1) + 0.5) has order p).
MATCH_ORDERS = range(6, 14)


def _call(x0, p, method, tol, ncol):
    """A half cycle with ``ncol`` columns, its records made once (not timed), and its out."""
    limits = tolerances(tol, tol * 1e-2, T_MAX, method)
    cols, no_samples, out = columns(ncol), samples_every(0.0, 0), half_cycle_outputs(ncol)

    def call():
        run_half_cycle(x0, p, lay.GAIT_WALK, limits, cols, no_samples, out)

    call()
    return call, out


def _error(out, reference) -> float:
    picks = [lay.SUM_T_TOUCHDOWN, lay.SUM_T_LIFTOFF, lay.SUM_T_FINAL, lay.SUM_STEP_LENGTH]
    errors = [np.abs(out.summary[picks] - reference.summary[picks]).max()]
    errors.append(np.abs(out.x_final - reference.x_final).max())
    if out.phi_final.size:
        errors.append(np.abs(out.phi_final - reference.phi_final).max())
    return float(max(errors))


def _matched_tolerance(x0, p, ncol, reference, target) -> float | None:
    """The Taylor tolerance of the lowest order in MATCH_ORDERS whose half cycle is within
    ``target`` of ``reference`` (None when none is)."""
    for order in MATCH_ORDERS:
        tol = float(np.exp(-2.0 * (order - 1) + 0.5))
        if _error(_call(x0, p, "taylor", tol, ncol)[1], reference) <= target:
            return tol
    return None


def half_cycle_rows(ncol: int) -> dict:
    params = ModelParameters(**paper.PREFERRED_PARAMETERS)
    gait = solve(params, paper.PREFERRED_SPEED)
    x0 = np.array([0.0, gait.initial_L, gait.initial_theta_dot, 0.0])
    p = params.to_array()
    _, reference = _call(x0, p, "dop853", REFERENCE_RTOL, ncol)
    rows_made = [(method, tol, f"{method} {tol:.0e}") for method, tol in ROWS]
    calls, outs = {}, {}
    for method, tol, name in rows_made:
        calls[name], outs[name] = _call(x0, p, method, tol, ncol)
    target = _error(outs[REFERENCE_ROW], reference)
    matched = _matched_tolerance(x0, p, ncol, reference, target)
    if matched is not None:
        name = f"taylor {matched:.1e} (matched)"
        rows_made.append(("taylor", matched, name))
        calls[name], outs[name] = _call(x0, p, "taylor", matched, ncol)
    times = _interleaved(calls, repeats=REPEATS, calls=dict.fromkeys(calls, CALLS))
    rows = {}
    for method, tol, name in rows_made:
        rows[name] = dict(
            family=method,
            tolerance=tol,
            end_state_error=_error(outs[name], reference),
            min_s=times[name]["min_s"],
            median_s=times[name]["median_s"],
            steps_or_rhs=int(outs[name].summary[lay.SUM_RHS_EVALUATIONS]),
        )
    return dict(rows=rows, equal_accuracy=equal_accuracy(rows, REFERENCE_ROW))


def map_rates() -> dict:
    """The 50 x 50 map (sweep.run, all cores) on each integrator: limit cycles per second."""
    import pandas as pd

    out = {}
    workers = os.cpu_count() or 1
    for method in ("dop853", "taylor"):
        grid = Grid(**MAP, integrator=method)
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "map.csv"
            t0 = time.perf_counter()
            run(grid, path, workers=workers, progress=False)
            wall = time.perf_counter() - t0
            converged = int(pd.read_csv(path)["converged"].sum())
        out[method] = dict(
            workers=workers,
            wall_s=wall,
            limit_cycles=converged,
            limit_cycles_per_s=converged / wall,
        )
    out["taylor_over_dop853"] = (
        out["taylor"]["limit_cycles_per_s"] / out["dop853"]["limit_cycles_per_s"]
    )
    return out


def bench_integrators() -> dict:
    plain, sensitivities = half_cycle_rows(0), half_cycle_rows(3)
    return dict(half_cycle=plain, half_cycle_3_columns=sensitivities, map=map_rates())
