"""Table 1's residual, hypothesis (f): the paper's integration tolerance.

The paper integrated with MATLAB and shot with fsolve; MATLAB's ode45 is the Dormand-Prince
5(4) pair, by default at RelTol 1e-3, AbsTol 1e-6.  This study shoots the three Table 1 gaits
with that pair (SciPy's RK45) at those tolerances, through derive.reference's half cycle (the
SymPy model lambdified, phase by phase with terminal events; an independent route from the
compiled core), and compares the cadence and step length with our exact gaits and with the
paper's.  Two shooters: fsolve's square problem (L2(tf) = L1(0) and the mean speed, the two
conditions the paper names) and our four residuals by least squares.

    python -m benchmarks.table1_ode45 [--out FILE.json]

Writes benchmarks/table1_ode45.json by default; docs/results.md states the result (its
Table 1 residual section); tests/test_table1_residual.py checks the shooter on one row.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from unittest import mock

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import least_squares

from derive import reference
from rollerwalk import ModelParameters, solve
from rollerwalk.model import paper

#: MATLAB ode45's default tolerances, and the pair it uses (SciPy's name).
ODE45 = dict(method="RK45", rtol=1e-3, atol=1e-6)
#: A tight run of derive.reference's own integrator: the shooter's check.
TIGHT = dict(method="DOP853", rtol=1e-10, atol=1e-12)
#: Shooters: the residual rows used, (L, theta_dot, L_dot, mean speed).
SHOOTERS = dict(square=[0, 3], four=[0, 1, 2, 3])
OUT = Path(__file__).resolve().parent / "table1_ode45.json"


def half_cycle(params: ModelParameters, L: float, theta_dot: float, integration: dict):
    """derive.reference's half cycle from the upright (L m, theta_dot rad/s) with
    ``integration`` = (method, rtol, atol) of solve_ivp; None where a phase fails."""
    method = integration["method"]

    def with_method(*args, **kwargs):
        return solve_ivp(*args, **{**kwargs, "method": method})

    with mock.patch.object(reference, "solve_ivp", with_method):
        return reference.lambdified_half_cycle(
            params.to_array(), L, theta_dot, rtol=integration["rtol"], atol=integration["atol"]
        )


def shoot(params: ModelParameters, speed: float, start, integration: dict, rows) -> dict:
    """The limit cycle at mean ``speed`` with residual ``rows`` from ``start`` = (L,
    theta_dot), least squares with forward differences (fsolve's); its cadence and step."""

    def residual(u):
        half = half_cycle(params, u[0], u[1], integration)
        if half is None:
            return np.ones(len(rows))
        _, L, theta_dot, L_dot = half.final_state
        full = [L - u[0], theta_dot - u[1], L_dot, half.step_length / half.half_period - speed]
        return np.array(full)[rows]

    found = least_squares(residual, start, diff_step=1e-5, xtol=1e-12, ftol=1e-12, gtol=1e-12)
    half = half_cycle(params, *found.x, integration)
    return dict(
        L=float(found.x[0]),
        theta_dot=float(found.x[1]),
        residual_norm=float(np.linalg.norm(found.fun)),
        cadence=1.0 / half.half_period,
        step_length=half.step_length,
    )


def row_study(row) -> dict:
    """One Table 1 row: our gait, and each shooter's at ode45's defaults."""
    params = ModelParameters(radius=paper.RADIUS, stiffness=row.stiffness, angle=row.angle)
    ours = solve(params, row.speed, dt_out=0.0)
    start = (ours.initial_L, ours.initial_theta_dot)
    out = dict(speed=row.speed, ours=dict(cadence=ours.cadence, step_length=ours.step_length))
    for name, rows in SHOOTERS.items():
        shot = shoot(params, row.speed, start, ODE45, rows)
        shot.update(
            d_cadence=shot["cadence"] - ours.cadence,
            d_step=shot["step_length"] - ours.step_length,
            d_cadence_paper=shot["cadence"] - row.cadence,
        )
        out[name] = shot
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=OUT, help="the JSON written")
    args = parser.parse_args(argv)
    study = dict(integration=ODE45, rows=[row_study(row) for row in paper.TABLE1])
    args.out.write_text(json.dumps(study, indent=1) + "\n")
    for row in study["rows"]:
        cells = ", ".join(f"{name} {row[name]['d_cadence']:+.4f} steps/s" for name in SHOOTERS)
        print(f"{row['speed']} m/s: cadence at ode45's defaults less ours: {cells}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
