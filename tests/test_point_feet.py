"""R = 0 (point feet, the classic bipedal spring-mass walker) against an independent route.

The reference integrates Newton's law for the mass in Cartesian coordinates with straight
springs from point feet (derive/reference.py, SciPy DOP853 at rtol 1e-12): no limb angles, no
Lagrangian, no closed-loop Jacobian, none of rollerwalk's compiled code.
"""

import math

import pytest

from derive.reference import point_feet_half_cycle
from rollerwalk import ModelParameters, solve

CASES = [(20000.0, 20.0, 1.1), (15000.0, 24.0, 0.9), (25000.0, 18.0, 1.3), (30000.0, 22.0, 0.9)]


@pytest.mark.parametrize("stiffness, angle, speed", CASES)
def test_point_feet_gait_matches_cartesian_reference(stiffness, angle, speed):
    gait = solve(ModelParameters(radius=0.0, stiffness=stiffness, angle=angle), speed, rtol=1e-12)
    assert gait.converged, gait.failure_message
    ref = point_feet_half_cycle(
        80.0, 9.81, 1.0, stiffness, math.radians(angle), gait.initial_L, gait.initial_theta_dot
    )
    # docs/results.md states agreement to 1e-11 (observed <= 1e-12 on these cases)
    assert gait.step_length == pytest.approx(ref.step_length, rel=1e-11)
    assert gait.half_period == pytest.approx(ref.half_period, rel=1e-11)
    # the reference's end state is the same periodic state: mass over foot 2 at its start height
    assert ref.final_state[1] == pytest.approx(gait.initial_L, abs=1e-11)
