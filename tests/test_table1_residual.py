"""The Table 1 residual study (rollerwalk/report/table1_residual.py), checked against
independent routes on the preferred row and hypothesis (a), K / M lower than printed: the
continuation's fit is the gait a plain cold ``solve`` finds at that stiffness, with the same
cadence, double support and peak force; the branch's slope d cadence / d(K / M) is the
finite difference of two plain solves in the *mass* (the equations hold K / M alone); the
rounding window's ends are where a landed gait's cadence or step length is exactly half a
printed digit off; the upright speed the study reads is (R + L) theta_dot."""

from dataclasses import replace

import numpy as np
import pytest

from rollerwalk import solve
from rollerwalk.model import paper
from rollerwalk.report import actuated, table1_residual_doc
from rollerwalk.report import table1_residual as residual

ROW = paper.PREFERRED
RATIO = residual.HYPOTHESES[0]
#: Relative step of the mass in the finite difference of d cadence / d(K / M).
H_MASS = 1e-3


@pytest.fixture(scope="module")
def printed():
    return residual.printed_gait(ROW)


@pytest.fixture(scope="module")
def trace(printed):
    return residual.trace(ROW, printed, "stiffness", 0.93 * ROW.stiffness, ROW.stiffness)


@pytest.fixture(scope="module")
def fit(trace, printed):
    return residual.row_fit(RATIO, trace, residual.signature(residual.gait_point(printed)))


def test_the_fit_is_the_gait_a_plain_solve_finds(fit, printed):
    found = fit["fit"]
    assert 0.93 < found["value"] < 1.0
    assert found["d_cadence"] == pytest.approx(0.0, abs=1e-9)
    gait = solve(replace(printed.params, stiffness=found["parameter"]), ROW.speed, dt_out=2e-4)
    assert gait.converged, gait.failure_message
    assert gait.cadence == pytest.approx(ROW.cadence, abs=1e-8)  # measured 1.4e-9
    sig = found["signature"]
    assert gait.step_length == pytest.approx(sig["step_length"], abs=1e-8)
    assert gait.double_support_time == pytest.approx(sig["double_support_time"], abs=1e-8)
    assert gait.peak_forces_bw()["peak_fy_bw"] == pytest.approx(sig["peak_fy_bw"], abs=1e-8)


def test_cadence_falls_with_k_over_m_as_plain_solves_in_the_mass_say(fit, printed):
    up, down = (
        solve(replace(printed.params, mass=80.0 / (1 + s * H_MASS)), ROW.speed, dt_out=0.0)
        for s in (1, -1)
    )
    difference = (up.cadence - down.cadence) / (2 * H_MASS)
    assert np.sign(fit["slope"]) == np.sign(difference) == -1
    # the branch's cubic against the central difference: measured 8e-6 relative
    assert fit["slope"] == pytest.approx(difference, rel=1e-4)


def test_the_rounding_window_ends_are_half_a_digit_off(fit, trace):
    for value in fit["window"]:
        point = trace.land(RATIO.to_parameter(ROW, value))
        worst = max(
            abs(point["cadence"] - ROW.cadence), abs(point["step_length"] - ROW.step_length)
        )
        assert worst == pytest.approx(residual.ROUNDING, abs=1e-8)  # measured 6e-10
    inside = trace.land(RATIO.to_parameter(ROW, float(np.mean(fit["window"]))))
    assert abs(inside["cadence"] - ROW.cadence) < residual.ROUNDING
    assert abs(inside["step_length"] - ROW.step_length) < residual.ROUNDING


def test_the_upright_speed_is_the_sections_forward_velocity(printed):
    sig = residual.signature(residual.gait_point(printed))
    upright = (paper.RADIUS + printed.initial_L) * printed.initial_theta_dot
    assert sig["upright_speed"] == pytest.approx(upright, rel=1e-12)
    assert sig["upright_speed"] < ROW.speed < sig["touchdown_speed"]


def test_the_signature_forces_are_the_stance_features_of_a_plain_solve(printed):
    sig = residual.signature(residual.gait_point(printed))
    gait = solve(printed.params, ROW.speed, dt_out=residual.DT_OUT)
    features = actuated.stance_features(gait)
    assert sig["trough_fy_bw"] == pytest.approx(features["fy_trough"], abs=1e-9)
    assert sig["peak_fy_bw"] == pytest.approx(
        max(features["fy_first"], features["fy_second"]), abs=1e-9
    )
    assert sig["min_fx_bw"] == pytest.approx(features["fx_brake"], abs=1e-9)


def test_the_command_refuses_bad_input_in_one_line(tmp_path, capsys):
    assert table1_residual_doc.main([str(tmp_path / "missing")]) == 2
    assert table1_residual_doc.main(["a", "b"]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 2
