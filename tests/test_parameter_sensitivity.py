"""Exact parameter sensitivities (the variational equations extended to R, K, Theta, omega)
against central differences of independent runs: one half cycle from a fixed start, and a
converged gait's start, half period, step length and stance forces at the % points (the fit's
curves and gradient), which are checked against a finely sampled trajectory."""

import numpy as np
import pytest

from rollerwalk import ModelParameters, simulate, solve
from rollerwalk.core.hybrid import run_half_cycle
from rollerwalk.core.records import columns, half_cycle_outputs, samples_every, tolerances
from rollerwalk.data.gait_data import PERCENT
from rollerwalk.generated import layout as lay
from rollerwalk.model import paper
from rollerwalk.solve.sensitivity import FIELDS, stance_curves

RTOL = 1e-12
#: Central-difference steps per field (m, N/m, deg, rad/s): truncation ~h^2, noise ~RTOL/h.
STEP = dict(
    radius=1e-5,
    stiffness=0.5,
    angle=1e-4,
    retraction=1e-5,
    damping=0.5,  # the damped, actuated leg's columns, nonzero at b = tau = dL = 0
    hip_torque=1e-3,
    push_off=1e-6,
)
CASES = [
    ("walk", dict(paper.PREFERRED_PARAMETERS), paper.PREFERRED_SPEED),
    ("walk, retracting", dict(paper.PREFERRED_PARAMETERS, retraction=1.5), paper.PREFERRED_SPEED),
    ("run", dict(radius=0.3, stiffness=15000.0, angle=22.0), 3.0),
]


def _shifted(fields, name, delta):
    moved = dict(fields)
    moved[name] = moved.get(name, 0.0) + delta
    return ModelParameters(**moved)


def _difference(run, fields, name, h):
    """d run(params)/d field by central differences, or second-order forward ones where the
    field cannot go below its value (retraction 0); ``run`` returns a float or an array."""
    if fields.get(name, 0.0) - h >= 0.0:
        return (run(_shifted(fields, name, h)) - run(_shifted(fields, name, -h))) / (2 * h)
    values = [run(_shifted(fields, name, k * h)) for k in (0, 1, 2)]
    return (-3 * values[0] + 4 * values[1] - values[2]) / (2 * h)


def _half_cycle_sensitivities(params, u, kind):
    """Final state, half period and step length derivatives of one half cycle from the
    upright start u with respect to every SENS_* parameter (the start held fixed)."""
    x0 = np.array([0.0, u[0], u[1], 0.0])
    ncol = lay.N_UNKNOWNS + lay.N_SENS
    out = half_cycle_outputs(ncol)
    outcome, _ = run_half_cycle(
        x0,
        params.to_array(),
        lay.GAIT_NAMES.index(kind),
        tolerances(RTOL, RTOL * 1e-2, 10.0),
        columns(ncol, np.arange(lay.N_SENS)),
        samples_every(0.0, 0),
        out,
    )
    assert outcome == lay.OUT_OK
    phi, step_grad, t_grad = out.phi_final, out.step_grad, out.time_grad
    first = lay.N_UNKNOWNS
    return phi[:, first:], t_grad[lay.SUM_T_FINAL, first:], step_grad[first:]


@pytest.mark.parametrize("label, fields, speed", CASES, ids=[c[0] for c in CASES])
def test_half_cycle_parameter_sensitivities_match_central_differences(label, fields, speed):
    kind = "run" if label == "run" else "walk"
    fields = dict(fields)
    gait = solve(ModelParameters(**fields), speed, rtol=RTOL, gait=kind, dt_out=0.0)
    assert gait.converged, gait.failure_message
    u = (gait.initial_L, gait.initial_theta_dot)
    phi, t_grad, step_grad = _half_cycle_sensitivities(gait.params, u, kind)
    for column, name in enumerate(FIELDS):
        scale = np.pi / 180 if name == "angle" else 1.0  # p's Theta is in rad

        def final(params):
            half = simulate(params, *u, rtol=RTOL, dt_out=0.0, gait=kind)
            return np.concatenate([half.final_state, [half.half_period, half.step_length]])

        numeric = _difference(final, fields, name, STEP[name]) / scale
        exact = np.concatenate([phi[:, column], [t_grad[column], step_grad[column]]])
        np.testing.assert_allclose(
            exact, numeric, rtol=1e-5, atol=1e-7 * max(1.0, np.abs(numeric).max())
        )


def test_stance_curves_are_the_trajectory_at_the_percent_points():
    """The curves sampled exactly at % stance against a finely sampled trajectory (0.1 ms)
    interpolated there: linear interpolation errs by ~F'' dt^2 / 8, under 0.01 N here."""
    gait = solve(ModelParameters(**paper.PREFERRED_PARAMETERS), paper.PREFERRED_SPEED, dt_out=1e-4)
    curves = stance_curves(gait, PERCENT)
    stance = gait.stance()
    for exact, component in ((curves.fx, "fx"), (curves.fy, "fy")):
        fine = np.interp(PERCENT, stance["percent"], stance[component])
        np.testing.assert_allclose(exact, fine, atol=1e-2)


@pytest.mark.parametrize(
    "names", [("stiffness", "angle"), ("stiffness", "angle", "radius", "retraction")]
)
def test_gait_sensitivities_match_central_differences_of_solved_gaits(names):
    """du*/dp through the shooter's residual, and the stance curves at the % points (their
    times move with the gait), against re-solved neighbouring gaits."""
    fields = dict(paper.PREFERRED_PARAMETERS, retraction=0.5)
    gait = solve(ModelParameters(**fields), 1.35, rtol=RTOL, dt_out=0.0)
    sens = stance_curves(gait, PERCENT, names, rtol=RTOL)
    plain = stance_curves(gait, PERCENT, rtol=RTOL)
    # the run with sensitivities steps differently: its curves agree to the tolerance
    np.testing.assert_allclose(sens.fx, plain.fx, atol=1e-6)
    np.testing.assert_allclose(sens.fy, plain.fy, atol=1e-6)
    for column, name in enumerate(names):

        def measures(params):
            g = solve(params, 1.35, rtol=RTOL, dt_out=0.0)
            assert g.converged
            c = stance_curves(g, PERCENT, rtol=RTOL)
            scalars = [g.initial_L, g.initial_theta_dot, g.half_period, g.step_length, g.cadence]
            return np.concatenate([scalars, c.fx, c.fy])

        numeric = _difference(measures, fields, name, STEP[name])
        scalars = [
            *sens.d_initial[:, column],
            sens.d_half_period[column],
            sens.d_step_length[column],
            sens.d_cadence[column],
        ]
        np.testing.assert_allclose(scalars, numeric[:5], rtol=1e-5, atol=1e-9)
        m = PERCENT.size
        for exact, numeric_curve in (
            (sens.d_fx, numeric[5 : 5 + m]),
            (sens.d_fy, numeric[5 + m :]),
        ):
            scale = np.abs(numeric_curve).max()
            np.testing.assert_allclose(exact[:, column], numeric_curve, atol=1e-5 * scale)
