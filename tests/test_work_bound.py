"""Issue 30, case 20: the work of one solve is bounded whatever the input.

The argument checks refuse the absurd inputs that are known (a speed beyond a Froude number of
100, a leg stiffer than K H / (M g) = 10^5); the compiled shooter bounds what is left: each
phase by the integrator's MAX_STEPS, each solve by MAX_SOLVE_RHS right-hand-side evaluations,
reported as the STEP_LIMIT outcome.  A speed of 1e300 m/s, handed to the shooter past the
checks, took 30 s (every start ran each phase to MAX_STEPS, reported as a "time limit").  The
bound is generous: the gaits of Table 1 and a search from all 420 starts use a small part.
"""

import time

import numpy as np
import pytest

from rollerwalk import ModelParameters, Outcome, simulate
from rollerwalk.core import records, shooting
from rollerwalk.core.hybrid import NCOL_FULL
from rollerwalk.core.integrator import MAX_STEPS, N_STAGES
from rollerwalk.model import paper
from rollerwalk.solve import periodic as g

PREFERRED = ModelParameters(**paper.PREFERRED_PARAMETERS)
TABLE1 = [(row.speed, row.stiffness, row.angle) for row in paper.TABLE1]


def _shoot(params, speed, max_starts=g.MAX_STARTS):
    """The compiled shooter as ``rollerwalk.solve`` calls it, without the argument checks."""
    return shooting.run_solve_periodic(
        records.problem(params.to_array(), g.gait_code("walk"), speed),
        records.tolerances(1e-10, 1e-12, g.T_MAX),
        g.RESIDUAL_TOL,
        np.full(2, np.nan),
        records.start_grid(
            shooting.GUESS_COMPRESSION, shooting.GUESS_RATE, shooting.GUESS_INTERVAL
        ),
        max_starts,
        records.samples_every(0.0, 0),
        records.half_cycle_outputs(NCOL_FULL),
    )


def test_a_phase_past_its_step_budget_is_the_step_limit_not_a_time_limit():
    """An upright start at 10^300 rad/s: the phase runs out of steps long before 10 s of
    simulated time; the half cycle says so, having spent at least MAX_STEPS steps."""
    half = simulate(PREFERRED, 0.66, 1e300, dt_out=0.0)
    assert half.outcome is Outcome.STEP_LIMIT
    assert half.rhs_evaluations >= MAX_STEPS * N_STAGES
    assert "work limit" in half.outcome.message


def test_an_absurd_speed_past_the_checks_stops_at_the_solve_budget():
    started = time.monotonic()
    solution = _shoot(PREFERRED, 1e300)
    assert time.monotonic() - started < 60  # ~2 s alone on a core; was 30 s and more
    assert not solution.converged and Outcome(int(solution.failure)) is Outcome.STEP_LIMIT
    # the budget, overrun by at most the half cycle that crossed it (3 phases of MAX_STEPS)
    assert shooting.MAX_SOLVE_RHS <= solution.rhs_evaluations
    assert solution.rhs_evaluations <= shooting.MAX_SOLVE_RHS + 3 * MAX_STEPS * (N_STAGES + 4)


@pytest.mark.parametrize("speed, stiffness, angle", TABLE1)
def test_the_gaits_of_table_1_use_a_small_part_of_the_budget(speed, stiffness, angle):
    solution = _shoot(ModelParameters(radius=0.3, stiffness=stiffness, angle=angle), speed)
    assert solution.converged
    assert solution.rhs_evaluations < shooting.MAX_SOLVE_RHS / 100


def test_a_search_from_every_start_without_a_gait_stays_within_the_budget():
    """No gait at K = 5000 N/m, searched from all 420 starts: still "no periodic gait", a
    tenth of the budget at most."""
    solution = _shoot(ModelParameters(stiffness=5000), 1.35, max_starts=420)
    assert Outcome(int(solution.failure)) is Outcome.NOT_CONVERGED
    assert solution.rhs_evaluations < shooting.MAX_SOLVE_RHS / 10
