"""Table 1 of the paper (simulated rows, R = 0.3 m) reproduced by our shooter.

The paper prints step length to 0.01 m and cadence to 0.01 steps/s; the tolerances below are
the issue's acceptance bounds (0.015 m, 0.03 steps/s).  Our exact values and the differences
are in docs/results.md.
"""

import numpy as np
import pytest
from conftest import TABLE1

STEP_TOL = 0.015  # m
CADENCE_TOL = 0.03  # steps/s


@pytest.mark.parametrize("row", range(3))
def test_table1_step_length_and_cadence(table1_gaits, row):
    speed, _, _, step_paper, cadence_paper = TABLE1[row]
    gait = table1_gaits[row]
    assert gait.converged, gait.failure_message
    assert gait.step_length == pytest.approx(step_paper, abs=STEP_TOL)
    assert gait.cadence == pytest.approx(cadence_paper, abs=CADENCE_TOL)
    # the shooter imposes step length / t_f = v; check it by an independent route: the mean of
    # the mass's forward velocity (limb kinematics of the samples, trapezoid rule at 1 ms)
    tr = gait.half.trajectory
    mean_velocity = np.trapezoid(tr["x_dot"], tr["t"]) / (tr["t"][-1] - tr["t"][0])
    assert mean_velocity == pytest.approx(speed, rel=1e-5)


def test_speed_trend_matches_paper(table1_gaits):
    """Faster rows (with stiffer limbs, larger angles) take longer steps at higher cadence."""
    steps = [g.step_length for g in table1_gaits]
    cadences = [g.cadence for g in table1_gaits]
    assert steps == sorted(steps) and cadences == sorted(cadences)
