"""The full-stride shooter (solve/stride.py, issue 32 item 3): two half cycles, no mirror
symmetry assumed.  Checked by plain simulations of the two half cycles (periodicity, speed),
and by the stride map of a symmetric gait being the half-cycle map squared: its multipliers
are the squares of the half-cycle multipliers, for the paper's leg and the damped one."""

from dataclasses import replace

import numpy as np
import pytest

from rollerwalk import ModelParameters, ParameterError, simulate, solve, solve_stride
from rollerwalk.model import paper

PREFERRED = ModelParameters(**paper.PREFERRED_PARAMETERS)
DAMPED = replace(PREFERRED, damping=3790.0)


def _sorted(z):
    return np.array(sorted(np.asarray(z), key=lambda w: (-abs(w), w.imag)))


@pytest.mark.parametrize("params, solve_for", [(PREFERRED, None), (DAMPED, "hip-torque")])
def test_stride_from_the_symmetric_gait_is_that_gait(params, solve_for):
    gait = solve(params, 1.35, solve_for=solve_for)
    guess = (gait.initial_L + 1e-3, gait.initial_theta_dot - 0.01, gait.initial_L_dot + 1e-3)
    stride = solve_stride(params, 1.35, guess, solve_for=solve_for)
    assert stride.converged and stride.symmetric
    np.testing.assert_allclose(
        stride.initial_state,
        (gait.initial_L, gait.initial_theta_dot, gait.initial_L_dot),
        atol=1e-8,
    )
    np.testing.assert_allclose(
        np.abs(_sorted(stride.multipliers)), np.abs(_sorted(gait.multipliers**2)), rtol=1e-6
    )


def test_stride_is_periodic_by_plain_simulation():
    gait = solve(DAMPED, 1.35, solve_for="push-off")
    stride = solve_stride(
        DAMPED, 1.35, (gait.initial_L, gait.initial_theta_dot, 0.0), solve_for="push-off"
    )
    assert stride.converged
    x = np.array(stride.initial_state)
    distance, time = 0.0, 0.0
    for _ in range(2):
        half = simulate(stride.params, *x, rtol=1e-12, dt_out=0)
        x = half.final_state[1:]
        distance, time = distance + half.step_length, time + half.half_period
    np.testing.assert_allclose(x, stride.initial_state, atol=1e-8)
    assert distance / time == pytest.approx(1.35, abs=1e-8)


@pytest.mark.parametrize(
    "guess, kwargs, words",
    [
        ((0.68, 1.28), {}, "guess must be 3 finite numbers"),
        ((0.68, float("nan"), 0.0), {}, "guess must be 3 finite numbers"),
        ((0.68, 1.28, 0.0), {"solve_for": "knee"}, "solve_for must be one of"),
    ],
)
def test_bad_stride_input_names_the_argument(guess, kwargs, words):
    with pytest.raises(ParameterError, match=words):
        solve_stride(PREFERRED, 1.35, guess, **kwargs)


def test_damped_leg_needs_an_actuator_to_solve():
    with pytest.raises(ParameterError, match="say which actuator"):
        solve_stride(DAMPED, 1.35, (0.68, 1.28, 0.0))
