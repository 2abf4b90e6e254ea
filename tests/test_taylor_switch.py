"""The Taylor integrator behind the switch (``integrator="taylor"``, ``--integrator taylor``):
half cycles with events, sensitivities and samples against the DOP853 at rtol 1e-13, the
independent SciPy references (the lambdified model, the Cartesian spring-mass runner) on the
Taylor integrator, Table 1's gaits on both, and the switch in the API, a sweep and the
commands."""

import json
import math

import numpy as np
import pytest

from derive.reference import lambdified_half_cycle, point_feet_running_half_cycle
from rollerwalk import ModelParameters, ParameterError, simulate, solve
from rollerwalk.cli.shoot import main as shoot_main
from rollerwalk.core import records
from rollerwalk.core.hybrid import run_half_cycle
from rollerwalk.generated import layout as lay
from rollerwalk.model import paper
from rollerwalk.solve.integration import ENVIRONMENT, current, using
from rollerwalk.solve.sweep import Grid, line_rows
from rollerwalk.solve.sweep_file import describe

PREFERRED = ModelParameters(radius=0.3, stiffness=22000.0, angle=25.25)
#: (parameters, speed, gait, parameter columns of the sensitivity run)
HALF_CYCLES = {
    "walk": (PREFERRED, 1.35, "walk", (lay.SENS_R, lay.SENS_K, lay.SENS_THETA)),
    "retracting walk": (
        ModelParameters(radius=0.3, stiffness=22000.0, angle=25.25, retraction=0.5),
        1.35,
        "walk",
        (lay.SENS_K, lay.SENS_OMEGA),
    ),
    "point-foot run": (
        ModelParameters(radius=0.0, stiffness=20000.0, angle=22.0),
        5.0,
        "run",
        (lay.SENS_K, lay.SENS_THETA),
    ),
}


def _half_cycle(x0, p, gait, method, rtol, pcols):
    ncol = 3 + len(pcols)
    out = records.half_cycle_outputs(ncol)
    samples = records.samples_every(0.01, 400)
    tolerances = records.tolerances(rtol, rtol * 1e-2, 10.0, method)
    code, _ = run_half_cycle(x0, p, gait, tolerances, records.columns(ncol, pcols), samples, out)
    return code, out, samples


@pytest.mark.parametrize("case", HALF_CYCLES)
def test_half_cycle_with_sensitivities_matches_dop853(case):
    """Event times, step length, final state, Phi (state and parameter columns), the step
    length's and event times' gradients and the samples: the Taylor integrator at tol 1e-12
    against the DOP853 at rtol 1e-13, within 1e-10 (observed 1e-13 .. 5e-13)."""
    params, speed, kind, pcols = HALF_CYCLES[case]
    gait = solve(params, speed, gait=kind, dt_out=0, rtol=1e-12)
    x0 = np.array([0.0, gait.initial_L, gait.initial_theta_dot, gait.initial_L_dot])
    code = lay.GAIT_WALK if kind == "walk" else lay.GAIT_RUN
    p = params.to_array()
    ref_code, ref, ref_samples = _half_cycle(x0, p, code, "dop853", 1e-13, pcols)
    got_code, got, got_samples = _half_cycle(x0, p, code, "taylor", 1e-12, pcols)
    assert got_code == ref_code == lay.OUT_OK
    assert got.summary[lay.SUM_RHS_EVALUATIONS] < ref.summary[lay.SUM_RHS_EVALUATIONS] / 10
    events = [lay.SUM_T_TOUCHDOWN, lay.SUM_T_LIFTOFF, lay.SUM_T_FINAL, lay.SUM_STEP_LENGTH]
    np.testing.assert_allclose(got.summary[events], ref.summary[events], rtol=0, atol=1e-10)
    np.testing.assert_allclose(got.x_final, ref.x_final, rtol=0, atol=1e-10)
    for name in ("phi_final", "step_grad", "time_grad"):
        a, b = getattr(got, name), getattr(ref, name)
        assert np.max(np.abs(a - b) / (1.0 + np.abs(b))) < 1e-10, name
    n = ref_samples.count[0]
    assert got_samples.count[0] == n
    np.testing.assert_array_equal(got_samples.phase[:n], ref_samples.phase[:n])
    np.testing.assert_allclose(got_samples.t[:n], ref_samples.t[:n], rtol=0, atol=1e-12)
    for i in range(n):  # a row holds the phase's state (4 or 6 entries)
        width = lay.PHASE_STATE_SIZE[ref_samples.phase[i]]
        np.testing.assert_allclose(
            got_samples.y[i, :width], ref_samples.y[i, :width], rtol=0, atol=1e-10
        )


@pytest.mark.parametrize(
    "params, speed, kind",
    [
        (PREFERRED, 1.35, "walk"),
        (ModelParameters(radius=0.3, stiffness=22000.0, angle=25.25, retraction=0.5), 1.35, "walk"),
        (ModelParameters(radius=0.3, stiffness=40000.0, angle=18.0), 5.0, "run"),
    ],
    ids=["walk", "retracting walk", "roller run"],
)
def test_taylor_half_cycle_matches_the_lambdified_model(params, speed, kind):
    """The independent implementation (SymPy lambdified, solve_ivp DOP853 at rtol 1e-12) on
    the Taylor integrator's half cycle, as tests/test_gait_physics.py and test_running.py do
    on the DOP853's: 1e-10."""
    gait = solve(params, speed, gait=kind, dt_out=0, rtol=1e-12, integrator="taylor")
    assert gait.converged, gait.failure_message
    ref = lambdified_half_cycle(
        params.to_array(), gait.initial_L, gait.initial_theta_dot, rtol=1e-12, atol=1e-14, gait=kind
    )
    ours = simulate(
        params, gait.initial_L, gait.initial_theta_dot, rtol=1e-12, dt_out=0, gait=kind,
        integrator="taylor",
    )  # fmt: skip
    assert ours.step_length == pytest.approx(ref.step_length, rel=1e-10)
    assert ours.half_period == pytest.approx(ref.half_period, rel=1e-10)
    assert ours.touchdown_time == pytest.approx(ref.touchdown_time, rel=1e-10)
    assert ours.liftoff_time == pytest.approx(ref.liftoff_time, rel=1e-10)
    np.testing.assert_allclose(ours.final_state, ref.final_state, rtol=0, atol=1e-10)


def test_point_foot_run_on_taylor_matches_the_cartesian_runner():
    """The spring-mass runner in Cartesian coordinates (derive/reference.py) on the Taylor
    integrator's periodic run: 1e-10 in step length and period."""
    gait = solve(
        ModelParameters(radius=0.0, stiffness=20000.0, angle=22.0),
        5.0,
        gait="run",
        rtol=1e-12,
        integrator="taylor",
    )
    assert gait.converged, gait.failure_message
    ref = point_feet_running_half_cycle(
        80.0, 9.81, 1.0, 20000.0, math.radians(22.0), gait.initial_L, gait.initial_theta_dot
    )
    assert gait.step_length == pytest.approx(ref.step_length, rel=1e-10)
    assert gait.half_period == pytest.approx(ref.half_period, rel=1e-10)
    assert gait.half.liftoff_time == pytest.approx(ref.liftoff_time, rel=1e-10)


@pytest.fixture(scope="module")
def table1_on_both():
    """Table 1's gaits: the DOP853 at rtol 1e-12 (its own error ~1e-12), the Taylor
    integrator at make run's rtol 1e-10."""
    pairs = []
    for row in paper.TABLE1:
        params = ModelParameters(radius=0.3, stiffness=row.stiffness, angle=row.angle)
        pairs.append(
            (
                solve(params, row.speed, rtol=1e-12),
                solve(params, row.speed, rtol=1e-10, integrator="taylor"),
            )
        )
    return pairs


MEASURES = (
    "step_length",
    "cadence",
    "half_period",
    "double_support_time",
    "stance_time",
    "peak_fy_bw",
    "peak_fx_bw",
    "min_fx_bw",
)


def test_table1_gaits_are_the_same_on_both_integrators(table1_on_both):
    """make run's numbers with the Taylor integrator at its rtol 1e-10: Table 1's measures
    and multipliers within 1e-10 relative of the DOP853's at rtol 1e-12 (observed <= 3e-11)."""
    for reference, taylor in table1_on_both:
        assert taylor.converged
        a, b = reference.to_dict(), taylor.to_dict()
        for name in MEASURES:
            assert b[name] == pytest.approx(a[name], rel=1e-10, abs=1e-12), name
        np.testing.assert_allclose(
            np.sort_complex(taylor.multipliers),
            np.sort_complex(reference.multipliers),
            rtol=1e-9,
        )


def test_the_damped_actuated_gait_is_the_same_on_both_integrators():
    """The damped leg with the hip torque solved for the speed (its own programs on the
    Taylor side): the solved torque and the gait agree to 1e-9 relative."""
    params = ModelParameters(radius=0.3, stiffness=22000.0, angle=25.25, damping=2000.0)
    a = solve(params, 1.35, solve_for="hip-torque", rtol=1e-12)
    b = solve(params, 1.35, solve_for="hip-torque", rtol=1e-12, integrator="taylor")
    assert a.converged and b.converged
    assert b.params.hip_torque == pytest.approx(a.params.hip_torque, rel=1e-9)
    for name in ("step_length", "double_support_time", "peak_fy_bw"):
        assert b.to_dict()[name] == pytest.approx(a.to_dict()[name], rel=1e-9), name


def test_the_switch_and_its_errors(monkeypatch):
    assert current() == "dop853"
    with using("taylor"):
        assert current() == "taylor"
        with using(None):
            assert current() == "taylor"
    assert current() == "dop853"
    monkeypatch.setenv(ENVIRONMENT, "taylor")
    assert current() == "taylor"
    monkeypatch.setenv(ENVIRONMENT, "euler")
    with pytest.raises(ParameterError, match="ROLLERWALK_INTEGRATOR must be one of"):
        current()
    monkeypatch.delenv(ENVIRONMENT)
    with pytest.raises(ParameterError, match="integrator must be one of dop853, taylor"):
        solve(PREFERRED, 1.35, integrator="rk4")
    with pytest.raises(ParameterError, match="integrator must be one of"):
        Grid((0.3,), (22000.0,), (25.25,), (1.35,), integrator=3)


def test_a_sweep_records_and_uses_its_integrator():
    """A sweep's rows on the Taylor integrator equal the default's to the integration error,
    and its file's description names the integrator (a resume on the other one is refused)."""
    axes = ((0.3,), (22000.0, 24000.0), (25.25,), (1.35,))
    grid = Grid(*axes, integrator="taylor")
    rows = list(line_rows(grid, [0, 1]))
    reference = list(line_rows(Grid(*axes), [0, 1]))
    for got, expected in zip(rows, reference):
        assert got["converged"] and expected["converged"]
        for name in ("step_length", "cadence", "L_initial", "theta_dot_initial"):
            assert got[name] == pytest.approx(expected[name], rel=1e-9), name
    assert describe(grid, grid.columns)["parameters"]["integrator"] == "taylor"
    assert "integrator" not in describe(Grid(*axes), grid.columns)["parameters"]


def test_every_command_takes_integrator(capsys, monkeypatch):
    """--integrator sets the process's integrator (for the command's workers too): set here
    through monkeypatch first, so that the test leaves the environment as it found it."""
    monkeypatch.setenv(ENVIRONMENT, "dop853")
    argv = ["--radius", "0.3", "--stiffness", "22000", "--angle", "25.25", "--speed", "1.35"]
    assert shoot_main([*argv, "--json"]) == 0
    dop853 = json.loads(capsys.readouterr().out)
    assert shoot_main([*argv, "--json", "--integrator", "taylor"]) == 0
    taylor = json.loads(capsys.readouterr().out)
    assert current() == "taylor"  # the command set it, for its workers
    monkeypatch.setenv(ENVIRONMENT, "dop853")
    assert taylor["step_length"] == pytest.approx(dop853["step_length"], rel=1e-9)
    with pytest.raises(SystemExit) as stop:
        shoot_main([*argv, "--integrator", "euler"])
    assert stop.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "invalid choice: 'euler'" in err
