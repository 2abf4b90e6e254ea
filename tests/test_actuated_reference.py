"""The damped, actuated variant's independent reference (derive/actuated_reference.py: Newton's
law for the mass in Cartesian coordinates, limb coordinates recovered by Newton on theta, SciPy
DOP853 at rtol 1e-12) checked against routes that share none of its code: the compiled
paper model (b = tau = dL = 0), the point-foot Cartesian reference (R = 0) and its own energy
balance (issue 32: dE/dt = damper power + actuator power, plus the push-off step)."""

import math

import numpy as np
import pytest

from derive.actuated_reference import (
    ActuatedReferenceFailure,
    actuated_half_cycle,
    actuated_reactions,
)
from derive.reference import point_feet_half_cycle
from rollerwalk import ModelParameters, simulate, solve
from rollerwalk.model import paper

PREFERRED = dict(radius=0.3, stiffness=22000.0, angle_rad=math.radians(25.25))
POINT_FEET = dict(radius=0.0, stiffness=20000.0, angle_rad=math.radians(20.0))
ACTUATED = dict(damping=3790.0, hip_torque=5.0, push_off=0.01)


@pytest.fixture(scope="module")
def preferred():
    """Table 1's preferred gait (1.35 m/s), its compiled half cycle and the reference's."""
    params = ModelParameters(**paper.PREFERRED_PARAMETERS)
    gait = solve(params, 1.35, rtol=1e-12)
    assert gait.converged, gait.failure_message
    start = (gait.initial_L, gait.initial_theta_dot)
    compiled = simulate(params, *start, rtol=1e-12, dt_out=1e-2)
    return start, compiled, actuated_half_cycle(*start, **PREFERRED)


def test_passive_limit_matches_compiled_half_cycle(preferred):
    _, compiled, ref = preferred
    for name in ("touchdown_time", "liftoff_time", "half_period", "step_length"):
        assert getattr(ref, name) == pytest.approx(getattr(compiled, name), rel=1e-9, abs=0), name
    # compiled final state (theta2, L2, theta2_dot, L2_dot) with theta2 = 0
    np.testing.assert_allclose(ref.final_state, compiled.final_state[1:], rtol=0, atol=1e-9)
    assert ref.final_energy == pytest.approx(ref.initial_energy, rel=1e-11)


def test_passive_limit_reactions_match_compiled_samples(preferred):
    _, compiled, ref = preferred
    trajectory = compiled.trajectory
    t = trajectory["t"]
    events = np.array([ref.touchdown_time, ref.liftoff_time, ref.half_period])
    keep = np.min(np.abs(t[:, None] - events[None, :]), axis=1) > 1e-6
    ours = actuated_reactions(ref, t[keep])
    names = ("fx1", "fy1", "fx2", "fy2", "cop1", "cop2")
    theirs = np.column_stack([trajectory[n][keep] for n in names])
    body_weight = 80.0 * 9.81
    forces = slice(0, 4)
    np.testing.assert_allclose(ours[:, forces], theirs[:, forces], rtol=0, atol=1e-9 * body_weight)
    np.testing.assert_allclose(ours[:, 4:], theirs[:, 4:], rtol=0, atol=1e-9, equal_nan=True)


def test_energy_balance_with_damping_torque_and_push_off(preferred):
    start, _, _ = preferred
    ref = actuated_half_cycle(*start, **PREFERRED, **ACTUATED)
    assert ref.damper_work < 0 < ref.actuator_work and ref.push_off_energy > 0
    change = ref.final_energy - ref.initial_energy
    supplied = ref.damper_work + ref.actuator_work + ref.push_off_energy
    assert abs(change) > 1.0  # J: the balance is not the passive model's conservation
    assert change == pytest.approx(supplied, abs=1e-9 * ref.initial_energy)


@pytest.fixture(scope="module")
def point_feet_start():
    """Start (L m, theta_dot rad/s) of the R = 0 gait at POINT_FEET and 1.1 m/s."""
    params = ModelParameters(radius=0.0, stiffness=20000.0, angle=20.0)
    gait = solve(params, 1.1)
    assert gait.converged, gait.failure_message
    return gait.initial_L, gait.initial_theta_dot


def test_point_feet_limit_matches_cartesian_point_feet_reference(point_feet_start):
    stiffness, angle = POINT_FEET["stiffness"], POINT_FEET["angle_rad"]
    point = point_feet_half_cycle(80.0, 9.81, 1.0, stiffness, angle, *point_feet_start)
    ref = actuated_half_cycle(*point_feet_start, **POINT_FEET)
    for name in ("touchdown_time", "liftoff_time", "half_period", "step_length"):
        assert getattr(ref, name) == pytest.approx(getattr(point, name), rel=1e-10, abs=0), name
    x, y, vx, vy = point.final_state  # mass over foot 2: L2 = y, theta2_dot = vx / y, L2_dot = vy
    np.testing.assert_allclose(ref.final_state, [y, vx / y, vy], rtol=0, atol=1e-10)


def test_point_foot_reaction_splits_into_spring_damper_and_torque(point_feet_start):
    """R = 0: the reaction along foot -> mass is K (L0 - L) - b (L0 - L) L', the one across it
    tau / L (the torque's moment arm is the limb), by hand from the free-body diagram."""
    L0, tau, b, K = 1.0, ACTUATED["hip_torque"], ACTUATED["damping"], POINT_FEET["stiffness"]
    ref = actuated_half_cycle(*point_feet_start, **POINT_FEET, **ACTUATED)
    times = np.linspace(0.0, ref.touchdown_time, 7)[1:-1]  # single support on foot 1 at x = 0
    forces = actuated_reactions(ref, times)
    for time, (fx, fy) in zip(times, forces[:, :2]):
        x, y, vx, vy = ref.phases[0].solution(time)[:4]
        L = math.hypot(x, y)
        axis, across = np.array([x, y]) / L, np.array([y, -x]) / L  # across: +theta direction
        L_dot = axis @ [vx, vy]
        assert axis @ [fx, fy] == pytest.approx(K * (L0 - L) - b * (L0 - L) * L_dot, rel=1e-12)
        assert across @ [fx, fy] == pytest.approx(tau / L, rel=1e-9)


def test_leading_limb_unloading_is_a_named_failure(preferred):
    start, _, _ = preferred
    with pytest.raises(ActuatedReferenceFailure) as failure:
        actuated_half_cycle(*start, **PREFERRED, push_off=0.2)
    assert failure.value.reason == "leading_unload" and failure.value.phase == "ds"
