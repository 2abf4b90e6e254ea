"""The interval code on every path it can take, never a traceback (issue 31, item 7).

The case: a slow child's trial (22 kg, 0.6 m/s) fitted with ``--fit-radius`` at the default
H = 1 m died inside the bootstrap with "the gait's half cycle could not be re-run": a % point
that fell a hair before the end of the half cycle was asked of limb 2, but the re-run's own
end came ~1e-9 s earlier, so the point was never sampled.  Each path through
rollerwalk.data.uncertainty (bootstrap; profile; bootstrap failing over to the profile) runs
here through the command line, which turns a traceback into a failure."""

import json

import numpy as np
import pytest
from test_fit import _cli

from rollerwalk import ModelParameters, solve
from rollerwalk.data import synthetic
from rollerwalk.model import paper
from rollerwalk.solve.sensitivity import stance_curves

CHILD = dict(mass=22.0, height=0.6)
CHILD_SPEED = 0.6


@pytest.mark.parametrize(
    "params, speed",
    [
        (ModelParameters(**paper.PREFERRED_PARAMETERS), paper.PREFERRED_SPEED),
        (ModelParameters(radius=0.3858, stiffness=3138.0, angle=23.61, mass=22.0), CHILD_SPEED),
    ],
)
def test_points_just_before_the_half_cycle_end_are_sampled(params, speed):
    """% points 1e-12-1e-5 s before the seam between limb 2's end and limb 1's start: every
    one is sampled (it used to raise), and the curve is continuous across the seam (limb 2 at
    T is limb 1 at 0): within the force's change over 1e-5 s."""
    gait = solve(params, speed, dt_out=0.0)
    seam = gait.half.half_period - gait.half.touchdown_time
    tau = seam - np.logspace(-12, -5, 40)
    percent = 100.0 * tau / gait.stance_time
    plain = stance_curves(gait, percent)
    with_derivatives = stance_curves(gait, percent, ("stiffness", "angle"))
    for curve in (plain.fx, plain.fy, with_derivatives.fy):
        assert np.ptp(curve) < 1e-2  # N: the change over 1e-5 s at up to 1000 N/s
    assert np.all(np.isfinite(with_derivatives.d_fy))


@pytest.fixture(scope="module")
def child_trial(tmp_path_factory):
    """Six stances of a slow child's gait (22 kg, leg 0.6 m, 0.6 m/s) as an OpenSim .mot."""
    stiffness = 28.0 * CHILD["mass"] * 9.81 / CHILD["height"]
    truth = ModelParameters(radius=0.18, stiffness=stiffness, angle=25.25, **CHILD)
    gait = solve(truth, CHILD_SPEED)
    assert gait.converged
    path = tmp_path_factory.mktemp("child") / "child.mot"
    synthetic.write_mot(path, synthetic.trial(gait, 6, seed=1))
    return path


@pytest.mark.slow
@pytest.mark.parametrize("height", [1.0, CHILD["height"]])
def test_a_slow_childs_trial_with_fit_radius_gets_its_intervals(child_trial, tmp_path, height):
    """The issue's case (H = 1 m, a bootstrap replicate's refit reached the seam) and the same
    trial at the child's own leg length: exit 0 with a 95 % interval for R, K and Theta."""
    out = _cli(
        child_trial,
        "--mass",
        CHILD["mass"],
        "--speed",
        CHILD_SPEED,
        "--fit-radius",
        "--height",
        height,
        "--json",
        "--plot",
        tmp_path / "f.png",
        "--no-progress",
    )
    assert out.returncode == 0, out.stderr
    assert "Traceback" not in out.stderr
    result = json.loads(out.stdout)
    assert result["interval_method"].startswith("bootstrap over 6 stances")
    assert set(result["intervals"]) == {"stiffness", "angle", "radius"}
    for low, high in result["intervals"].values():
        assert low <= high
