"""Hypothesis (f) of the Table 1 residual (benchmarks/table1_ode45.py): the shooter over
derive.reference's lambdified half cycle is checked at a tight DOP853 tolerance against our
compiled gait (an independent route to the same limit cycle), then at MATLAB ode45's default
tolerances it moves the preferred row's cadence by far less than the residual.  Slow: the
lambdified model takes ~16 s of SymPy to build once per process (each shot then ~0.3 s)."""

import pytest

from benchmarks import table1_ode45 as study
from rollerwalk import ModelParameters, solve
from rollerwalk.model import paper

ROW = paper.PREFERRED
PARAMS = ModelParameters(radius=paper.RADIUS, stiffness=ROW.stiffness, angle=ROW.angle)


@pytest.fixture(scope="module")
def ours():
    return solve(PARAMS, ROW.speed, dt_out=0.0)


@pytest.mark.slow
def test_the_shooter_finds_our_gait_at_a_tight_tolerance(ours):
    start = (ours.initial_L + 1e-3, ours.initial_theta_dot - 1e-2)
    shot = study.shoot(PARAMS, ROW.speed, start, study.TIGHT, study.SHOOTERS["square"])
    assert shot["residual_norm"] < 1e-9
    assert shot["L"] == pytest.approx(ours.initial_L, abs=1e-8)
    assert shot["theta_dot"] == pytest.approx(ours.initial_theta_dot, abs=1e-8)
    assert shot["cadence"] == pytest.approx(ours.cadence, abs=1e-8)


@pytest.mark.slow
def test_ode45_defaults_move_the_cadence_far_less_than_the_residual(ours):
    start = (ours.initial_L, ours.initial_theta_dot)
    shot = study.shoot(PARAMS, ROW.speed, start, study.ODE45, study.SHOOTERS["square"])
    assert shot["residual_norm"] < 1e-9
    residual = ROW.cadence - ours.cadence  # 0.020 steps/s
    assert abs(shot["cadence"] - ours.cadence) < 0.1 * residual  # measured 0.0003
