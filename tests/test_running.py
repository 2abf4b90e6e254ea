"""Running (issue 18): single support -> take-off -> flight -> touchdown -> single support.

Independent routes: at R = 0, the spring-mass runner in Cartesian coordinates (straight
springs from point feet, ballistic flight, SciPy DOP853 at rtol 1e-12; derive/reference.py):
no limb angles, no Lagrangian, none of rollerwalk's compiled code; at R > 0, the same symbolic
model lambdified and integrated by SciPy.  The exact Jacobians (variational equations and
the saltation matrices of take-off and landing) against central differences, the Floquet
multipliers against the simulated return map, energy conservation through flight.
"""

import json
import math

import numpy as np
import pytest
from conftest import residual_jacobians

from derive.reference import lambdified_half_cycle, point_feet_running_half_cycle
from rollerwalk import ModelParameters, simulate, solve
from rollerwalk.cli.shoot import main as shoot_main

RTOL = 1e-12
#: Running gaits found on the (K, Theta) plane at 3 and 5 m/s (R = 0), stable and unstable.
POINT_FEET_RUNS = [
    (20000.0, 22.0, 5.0),
    (15000.0, 26.0, 5.0),
    (30000.0, 18.0, 5.0),
    (30000.0, 14.0, 3.0),
]
ROLLER_RUNS = [(0.3, 40000.0, 18.0, 5.0), (0.3, 15000.0, 22.0, 3.0)]


def _run(radius, stiffness, angle, speed, **options):
    gait = solve(
        ModelParameters(radius=radius, stiffness=stiffness, angle=angle),
        speed,
        rtol=RTOL,
        gait="run",
        **options,
    )
    assert gait.converged, gait.failure_message
    return gait


@pytest.fixture(scope="module")
def run_5ms():
    return _run(0.0, 20000.0, 22.0, 5.0)


@pytest.mark.parametrize("stiffness, angle, speed", POINT_FEET_RUNS)
def test_point_feet_run_matches_cartesian_spring_mass_runner(stiffness, angle, speed):
    gait = _run(0.0, stiffness, angle, speed)
    ref = point_feet_running_half_cycle(
        80.0, 9.81, 1.0, stiffness, math.radians(angle), gait.initial_L, gait.initial_theta_dot
    )
    # issue 18 asks 1e-7 in period and stride; docs/results.md states 1e-10 (observed <= 2e-12)
    assert gait.step_length == pytest.approx(ref.step_length, rel=1e-10)
    assert gait.half_period == pytest.approx(ref.half_period, rel=1e-10)
    assert gait.half.touchdown_time == pytest.approx(ref.touchdown_time, rel=1e-10)
    assert gait.half.liftoff_time == pytest.approx(ref.liftoff_time, rel=1e-10)
    # periodic by the reference too: back over the next foot at the start's height and speed
    x, y, x_dot, y_dot = ref.final_state
    assert y == pytest.approx(gait.initial_L, abs=1e-10)
    assert x_dot == pytest.approx(gait.initial_L * gait.initial_theta_dot, abs=1e-10)
    assert y_dot == pytest.approx(0.0, abs=1e-10)


@pytest.mark.parametrize("radius, stiffness, angle, speed", ROLLER_RUNS)
def test_roller_run_matches_scipy_on_the_lambdified_model(radius, stiffness, angle, speed):
    gait = _run(radius, stiffness, angle, speed)
    ref = lambdified_half_cycle(
        gait.params.to_array(),
        gait.initial_L,
        gait.initial_theta_dot,
        rtol=RTOL,
        atol=RTOL * 1e-2,
        gait="run",
    )
    assert ref is not None
    assert gait.step_length == pytest.approx(ref.step_length, rel=1e-10)
    assert gait.half_period == pytest.approx(ref.half_period, rel=1e-10)
    np.testing.assert_allclose(ref.final_state, gait.half.final_state, atol=1e-10)


def test_run_is_a_run(run_5ms):
    gait = run_5ms
    assert gait.kind == "run"
    assert gait.double_support_time == 0.0
    assert gait.flight_time > 0.05
    assert gait.duty_factor < 0.5
    # contact time = half period - flight time, from the phase times themselves
    assert gait.stance_time == pytest.approx(gait.half_period - gait.flight_time, rel=1e-12)
    phases = set(gait.half.trajectory.to_dataframe()["phase_name"])
    assert phases == {"single support (limb 1)", "flight", "single support (limb 2)"}


def test_no_force_in_flight_and_energy_is_conserved_through_it(run_5ms):
    data = run_5ms.half.trajectory.to_dataframe()
    flight = data["phase_name"] == "flight"
    assert flight.sum() > 50
    assert (data.loc[flight, ["fx1", "fy1", "fx2", "fy2"]] == 0.0).all().all()
    energy = data["total_energy"].to_numpy()
    assert np.ptp(energy) < 1e-8 * energy.mean()
    # ballistic: the vertical acceleration in flight is -g
    t, y_dot = data.loc[flight, "t"].to_numpy(), data.loc[flight, "y_dot"].to_numpy()
    assert np.polyfit(t, y_dot, 1)[0] == pytest.approx(-9.81, rel=1e-9)


def test_running_residual_jacobian_equals_finite_differences(run_5ms):
    exact, fd = residual_jacobians(run_5ms, 5.0)
    np.testing.assert_allclose(exact, fd, rtol=1e-5, atol=1e-6)


def test_running_multipliers_equal_eigenvalues_of_the_simulated_return_map(run_5ms):
    z0 = np.array([run_5ms.initial_L, run_5ms.initial_theta_dot, 0.0])
    step = 1e-6

    def return_map(z):
        half = simulate(run_5ms.params, *z, rtol=RTOL, dt_out=0, gait="run")
        assert half.outcome.name == "OK", half.outcome.message
        return half.final_state[1:]

    jacobian = np.column_stack(
        [(return_map(z0 + step * e) - return_map(z0 - step * e)) / (2 * step) for e in np.eye(3)]
    )
    key = lambda z: (round(abs(z), 6), z.imag)  # noqa: E731
    eig = sorted(np.linalg.eigvals(jacobian), key=key)
    np.testing.assert_allclose(eig, sorted(run_5ms.multipliers, key=key), atol=2e-5)


def test_a_walking_start_that_takes_off_flies_as_a_run():
    """Flight is reached where the walking model reports take-off: from the same start the
    walking half cycle stops with TAKEOFF, the running one flies on; up to the take-off the
    two integrate the same single support, sample for sample, bit for bit."""
    params = ModelParameters(radius=0.0, stiffness=20000.0, angle=22.0)
    walk = simulate(params, 0.95, 5.0, dt_out=1e-3)
    run = simulate(params, 0.95, 5.0, dt_out=1e-3, gait="run")
    assert walk.outcome.name == "TAKEOFF"
    assert run.outcome.name == "OK" and run.liftoff_time < run.touchdown_time
    before = walk.trajectory.data
    assert before[-1, 0] <= run.liftoff_time
    np.testing.assert_array_equal(before, run.trajectory.data[: len(before)])
    # a run's mid-stance is below its touchdown height: no walking start exists there
    assert simulate(params, 0.8938545518627143, 5.446099802607796, dt_out=0).outcome.name == (
        "INVALID_START"
    )


def test_any_gait_finds_the_walk_where_one_exists_else_the_run(preferred_gait, run_5ms):
    walk = solve(preferred_gait.params, 1.35, gait="any")
    assert walk.kind == "walk" and walk.step_length == preferred_gait.step_length
    run = solve(run_5ms.params, 5.0, rtol=RTOL, gait="any")
    assert run.kind == "run" and run.step_length == pytest.approx(run_5ms.step_length, rel=1e-9)


def test_cli_prints_a_running_gait_with_its_multipliers(capsys):
    argv = "--gait run --radius 0 --stiffness 20000 --angle 22 --speed 5 --json".split()
    assert shoot_main(argv) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["gait"] == "run" and result["converged"]
    assert len(result["floquet_multipliers"]) == 3
    assert result["flight_time"] > 0 and result["double_support_time"] == 0
    assert 0 < result["duty_factor"] < 0.5 and result["peak_fy_bw"] > 2


def test_unknown_gait_kind_is_a_one_line_error():
    from rollerwalk.model.parameters import ParameterError

    with pytest.raises(ParameterError, match="gait must be one of walk, run"):
        solve(ModelParameters(), 1.35, gait="hop")


def _runs_over_angle(stiffness, speed):
    """Running limit cycles at R = 0 over Theta = 10..34 deg in 0.5 deg steps."""
    gaits = []
    for angle in np.arange(10.0, 34.0, 0.5):
        params = ModelParameters(radius=0.0, stiffness=stiffness, angle=float(angle))
        gait = solve(params, speed, gait="run")
        if gait.converged:
            gaits.append(gait)
    return gaits


def test_self_stable_running_reproduces_seyfarth_2002():
    """Seyfarth, Geyer, Guenther & Blickhan 2002 (J Biomech 35:649), abstract: the point-foot
    spring-mass runner is self-stable "for certain angles of attack ... if the leg stiffness
    was properly adjusted and a minimum running speed was exceeded"; "at a given speed,
    running techniques fulfilling a stable movement pattern are characterized by an almost
    constant maximum leg force"; "with increasing speed, the leg adjustment becomes less
    critical".  Their maps are at fixed system energy, ours at fixed mean speed (M = 80 kg,
    L0 = 1 m as theirs).  Observed: at 5 m/s the most stable run for K = 12-50 kN/m (Theta
    29 -> 14 deg) peaks at 2.63-2.90 BW (+-5 %); at 3 m/s no run is stable; 1 stable angle
    per stiffness at 3.5 m/s, 5-7 at 5 m/s."""
    peaks = []
    for stiffness in (12000.0, 20000.0, 30000.0, 50000.0):
        fast = [g for g in _runs_over_angle(stiffness, 5.0) if g.stable]
        slow = [g for g in _runs_over_angle(stiffness, 3.0) if g.stable]
        medium = [g for g in _runs_over_angle(stiffness, 3.5) if g.stable]
        assert fast, f"no stable run at 5 m/s, K = {stiffness}"
        assert not slow, f"a stable run at 3 m/s, K = {stiffness}: below the minimum speed"
        assert len(fast) > len(medium) + 2  # the stable angle range widens with speed
        most_stable = min(fast, key=lambda g: abs(g.multipliers[1]))
        peaks.append(most_stable.peak_forces_bw()["peak_fy_bw"])
    peaks = np.array(peaks)
    assert np.ptp(peaks) < 0.2 * peaks.mean(), peaks  # stiffness varies 4-fold


def test_sweep_maps_runs_and_refuses_an_unknown_gait(tmp_path, capsys):
    import pandas as pd

    from rollerwalk.cli.sweep import main as sweep_main

    out = tmp_path / "runs.csv"
    argv = [
        *"--radius 0 --stiffness 20000 --angle 21:23:3 --speed 5 --gait run".split(),
        *"--workers 1 --no-progress --out".split(),
        str(out),
    ]
    assert sweep_main(argv) == 0
    table = pd.read_csv(out).sort_values("angle")
    assert table["converged"].all() and (table["gait"] == "run").all()
    assert (table["flight_time"] > 0).all() and (table["duty_factor"] < 0.5).all()
    middle = table.iloc[1]
    single = solve(ModelParameters(radius=0.0, stiffness=20000.0, angle=22.0), 5.0, gait="run")
    assert middle["step_length"] == pytest.approx(single.step_length, rel=1e-9)
    with pytest.raises(SystemExit) as stop:
        sweep_main([*argv[:-1], str(tmp_path / "other.csv"), "--gait", "hop"])
    assert stop.value.code == 2
    assert "invalid choice: 'hop'" in capsys.readouterr().err
