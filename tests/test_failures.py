"""Every failure mode of docs/conventions.md, each triggered by a state that really causes it."""

import pytest

from rollerwalk import ModelParameters, Outcome, simulate, solve


def _run(radius, stiffness, angle, L, theta_dot, **kw):
    return simulate(
        ModelParameters(radius=radius, stiffness=stiffness, angle=angle),
        L,
        theta_dot,
        dt_out=0,
        **kw,
    )


def test_takeoff_in_single_support():
    """A soft, fast stance springs back to L0 before the swing roller touches down."""
    h = _run(0.1, 1000.0, 21.51, 0.8998, 3.924)
    assert h.outcome is Outcome.TAKEOFF and h.phase_reached == "single support (limb 1)"


def test_falling_backward_in_double_support():
    """A slow mass meeting a steep, soft leading limb is pushed back: theta1_dot reaches 0."""
    h = _run(0.1, 3000.0, 36.68, 0.8882, 1.463)
    assert h.outcome is Outcome.FALLING_BACKWARD and h.phase_reached == "double support"


def test_falling_backward_before_upright():
    """Too little speed to vault over limb 2: it stops short of the vertical."""
    h = _run(0.1, 15000.0, 38.05, 0.8648, 0.061)
    assert h.outcome is Outcome.FALLING_BACKWARD and h.phase_reached == "single support (limb 2)"


def test_bottoming_out():
    """A very soft spring collapses until the mass reaches roller-centre height."""
    h = _run(0.3, 1000.0, 37.38, 0.6434, 2.932)
    assert h.outcome is Outcome.BOTTOM_OUT


def test_leading_limb_unloads_in_double_support():
    """A stiff, nearly slack trailing limb at a shallow angle: the leading spring re-extends
    first."""
    h = _run(0.3, 40000.0, 11.98, 0.6976, 0.313)
    assert h.outcome is Outcome.LEADING_UNLOAD and h.phase_reached == "double support"


def test_time_limit():
    """A gait that needs half a second cannot finish in 10 ms."""
    h = _run(0.3, 22000.0, 25.25, 0.6789, 1.283, t_max=0.01)
    assert h.outcome is Outcome.TIME_LIMIT


@pytest.mark.parametrize("L", [0.70, 0.75, 0.60])
def test_invalid_start(L):
    """A slack (L >= L0) spring, or a swing roller below ground (L < L0 cos Theta), cannot start."""
    assert _run(0.3, 22000.0, 25.25, L, 1.2).outcome is Outcome.INVALID_START


def test_no_limit_cycle_is_an_outcome_not_an_exception():
    """K = 15 kN/m, Theta = 20 deg has gaits near 1.3 m/s but none at 1.0 m/s: the shooter
    stalls at residual 0.23 from every start and says so."""
    gait = solve(ModelParameters(radius=0.3, stiffness=15000, angle=20), 1.0)
    assert not gait.converged
    assert gait.failure is Outcome.NOT_CONVERGED
    assert gait.residual_norm > 0.1 and "closest attempt" in gait.failure_message
    assert solve(ModelParameters(radius=0.3, stiffness=15000, angle=20), 1.3).converged


def test_time_limit_is_not_overshot():
    """A first step longer than the time limit is cut at t_max, so nothing after it is seen."""
    import numpy as np

    from rollerwalk.core.integrator import HIT_TIME_LIMIT, integrate_phase
    from rollerwalk.core.phases import SS1
    from rollerwalk.core.records import columns, samples_every, tolerances
    from rollerwalk.generated.layout import GAIT_WALK

    p = ModelParameters().to_array()
    x0 = np.array([0.0, 0.6789, 1.283, 0.0])
    status, _, t, _, _, _ = integrate_phase(
        SS1,
        GAIT_WALK,
        0.0,
        x0,
        p,
        columns(0),
        tolerances(1e-10, 1e-12, 0.01),
        0.05,
        samples_every(0.0, 0),
    )
    assert status == HIT_TIME_LIMIT and t == pytest.approx(0.01, abs=1e-15)


def test_gait_grazing_takeoff_is_reported_not_crashed():
    """Here the residual converges (|r| ~ 2e-10) on half cycles without sensitivities, but the
    spring grazes its slack length in single support, and the final run with sensitivities
    (which steps differently) may detect the take-off.  solve() must report exactly what that
    run found (it used to raise in eigvals): its verdict is compared with an independent
    simulate() of the reported start with the same tolerances and sensitivities."""
    params = ModelParameters(radius=0.3, stiffness=32241.37931034483, angle=25.25)
    gait = solve(
        params, 1.1724137931034484, guess=(0.6631638720932581, 1.0755636544092104), dt_out=2e-3
    )
    rerun = simulate(
        params, gait.initial_L, gait.initial_theta_dot, rtol=1e-10, dt_out=2e-3, variational=True
    )
    assert gait.residual_norm < 1e-9
    if rerun.outcome is Outcome.OK:
        assert gait.converged and gait.multipliers.size == 3
        assert gait.step_length == rerun.step_length
    else:
        assert rerun.outcome is Outcome.TAKEOFF
        assert not gait.converged and gait.failure is Outcome.TAKEOFF
        assert "take-off" in gait.failure_message


@pytest.mark.parametrize("guess", [(0.6,), (0.6, float("nan")), "ab"])
def test_bad_guess_is_a_parameter_error(guess):
    from rollerwalk import ParameterError

    with pytest.raises(ParameterError, match="guess"):
        solve(ModelParameters(), 1.35, guess=guess)
