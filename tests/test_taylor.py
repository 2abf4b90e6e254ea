"""The generated Taylor integrator (derive/taylor.py -> generated/taylor.py -> core/taylor.py).

Its coefficients are checked against repeated symbolic differentiation of the right-hand
side along the flow (Lie derivatives, a second route through SymPy), their tangents against
central differences, the guards' series against the guard kernels, and its integration of
each phase against SciPy's DOP853 at rtol 1e-13 (single and double support of the preferred
gait) or the exact parabola (flight).  The half cycle on it: tests/test_taylor_switch.py.
"""

import math
from dataclasses import replace

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from derive.kernels import DS_STATE, PARAMETERS, SS_STATE, double_support_rhs, single_support_rhs
from derive.symbols import L0, slack_length_definition
from rollerwalk import ModelParameters, solve
from rollerwalk.core.actuation import add_rates
from rollerwalk.core.phases import DS, FL, SS1
from rollerwalk.core.taylor import _cannot_vanish, taylor_integrate, taylor_order
from rollerwalk.generated import layout as lay
from rollerwalk.generated import taylor as generated_taylor
from rollerwalk.generated.double_support import ds_events, ds_rhs
from rollerwalk.generated.flight import fl_events
from rollerwalk.generated.single_support import ss_events, ss_rhs
from rollerwalk.generated.taylor import (
    DS_TAYLOR_ROWS,
    SS_TAYLOR_ROWS,
    TAYLOR_DERIVATIVES,
    TAYLOR_TABLE_ROWS,
    ds_taylor,
    ss_taylor,
)
from rollerwalk.generated.transitions import touchdown_reset

PREFERRED = ModelParameters(radius=0.3, stiffness=22000.0, angle=25.25)


@pytest.fixture(scope="module")
def preferred():
    return solve(PREFERRED, 1.35, dt_out=0)


def _lie_coefficients(state, rhs, x0, p, order):
    """Taylor coefficients x^(k)(0) / k! of x' = rhs at x0, k = 0 .. order, from repeated
    symbolic differentiation along the flow (parameters substituted first)."""
    values = dict(zip(PARAMETERS.symbols, p))
    f = sp.Matrix(rhs).subs(L0, slack_length_definition()).subs(values)
    x = sp.Matrix(state)
    derivative = x
    point = dict(zip(state, x0))
    out = []
    for k in range(order + 1):
        out.append([float(e.subs(point)) / math.factorial(k) for e in derivative])
        if k < order:
            derivative = derivative.jacobian(x) * f
    return np.array(out).T


@pytest.mark.parametrize(
    "state, rhs, kernel, rows, order",
    [
        (SS_STATE.symbols, single_support_rhs, ss_taylor, SS_TAYLOR_ROWS, 4),
        (DS_STATE.symbols, double_support_rhs, ds_taylor, DS_TAYLOR_ROWS, 3),
    ],
    ids=["single support", "double support"],
)
def test_coefficients_are_the_lie_derivatives(state, rhs, kernel, rows, order):
    rng = np.random.default_rng(7)
    p = ModelParameters(radius=0.25, stiffness=18000.0, angle=22.0, retraction=0.7).to_array()
    x0 = np.array([0.21, 0.66, 1.3, -0.11, -0.3, 0.64][: len(state)]) + rng.normal(
        0, 0.01, len(state)
    )
    w = np.zeros((rows, order + 1))
    kernel(x0, p, order, w)
    expected = _lie_coefficients(state, rhs(), x0, p, order)
    np.testing.assert_allclose(w[: len(state)], expected, rtol=1e-12, atol=1e-12)


def _scipy(rhs_kernel, x0, p, t_end):
    out = np.empty(x0.size)

    def fun(_t, y):
        rhs_kernel(y, p, out)
        return out.copy()

    return solve_ivp(fun, (0.0, t_end), x0, method="DOP853", rtol=1e-13, atol=1e-15).y[:, -1]


def test_single_support_matches_scipy(preferred):
    """The benchmark's problem: upright start to 90 % of the touchdown time."""
    p = PREFERRED.to_array()
    x0 = np.array([0.0, preferred.initial_L, preferred.initial_theta_dot, 0.0])
    t_end = 0.9 * preferred.half.touchdown_time
    x, steps = taylor_integrate(SS1, x0, p, t_end, 1e-12)
    assert steps > 0
    np.testing.assert_allclose(x, _scipy(ss_rhs, x0, p, t_end), rtol=0, atol=1e-11)


def test_double_support_matches_scipy(preferred):
    """From the touchdown state over half the double-support time."""
    p = PREFERRED.to_array()
    x0 = np.array([0.0, preferred.initial_L, preferred.initial_theta_dot, 0.0])
    t_touchdown = preferred.half.touchdown_time
    at_touchdown = _scipy(ss_rhs, x0, p, t_touchdown)
    start = np.empty(lay.N_DS)
    touchdown_reset(at_touchdown, p, t_touchdown, start)
    t_end = 0.5 * preferred.double_support_time
    x, steps = taylor_integrate(DS, start, p, t_end, 1e-12)
    assert steps > 0
    np.testing.assert_allclose(x, _scipy(ds_rhs, start, p, t_end), rtol=0, atol=1e-11)


@pytest.mark.parametrize("phase", ["single", "double"])
def test_the_damped_actuated_leg_is_integrated_with_its_terms(preferred, phase):
    """With damping, hip torque and push-off set, each support phase against SciPy on the
    passive kernel plus the variant's (rollerwalk.core.actuation.add_rates)."""
    p = replace(PREFERRED, damping=2000.0, hip_torque=4.0, push_off=0.01).to_array()
    x0 = np.array([0.0, preferred.initial_L, preferred.initial_theta_dot, 0.0])
    if phase == "single":
        code, start, t_end = SS1, x0, 0.9 * preferred.half.touchdown_time
    else:
        t_touchdown = preferred.half.touchdown_time
        start = np.empty(lay.N_DS)
        touchdown_reset(_scipy(ss_rhs, x0, p, t_touchdown), p, t_touchdown, start)
        code, t_end = DS, 0.5 * preferred.double_support_time

    def actuated(y, p, out):
        (ds_rhs if code == DS else ss_rhs)(y, p, out)
        add_rates(code, y, p, out)

    x, _ = taylor_integrate(code, start, p, t_end, 1e-12)
    passive, _ = taylor_integrate(code, start, PREFERRED.to_array(), t_end, 1e-12)
    expected = _scipy(actuated, start, p, t_end)
    np.testing.assert_allclose(x, expected, rtol=0, atol=1e-11)
    assert np.abs(passive - expected).max() > 1e-6  # the variant's terms are there


def test_flight_is_the_parabola():
    p = ModelParameters(radius=0.0, stiffness=20000.0, angle=22.0).to_array()
    x0 = np.array([0.1, 1.0, 5.0, 0.4])
    t = 0.09
    x, _ = taylor_integrate(FL, x0, p, t, 1e-12)
    g = p[lay.P_G]
    exact = [x0[0] + x0[2] * t, x0[1] + x0[3] * t - g * t * t / 2, x0[2], x0[3] - g * t]
    np.testing.assert_allclose(x, exact, rtol=0, atol=1e-14)


def test_order_follows_the_tolerance():
    """Jorba & Zou: ceil(-ln(tol) / 2) + 1."""
    assert taylor_order(1e-12) == 15
    assert taylor_order(1e-16) == 20


def _central(f, x, p, order, perturb, e):
    """Fourth-order central difference of the coefficient table along ``perturb(x, p, h)``."""
    tables = []
    for h in (2 * e, e, -e, -2 * e):
        w = np.zeros((TAYLOR_TABLE_ROWS, order + 1))
        f(*perturb(x, p, h), order, w)
        tables.append(w[: x.size])
    far_plus, plus, minus, far_minus = tables
    return (8 * (plus - minus) - (far_plus - far_minus)) / (12 * e)


RETRACTING = ModelParameters(radius=0.25, stiffness=18000.0, angle=22.0, retraction=0.7)
ACTUATED = ModelParameters(
    radius=0.25, stiffness=18000.0, angle=22.0, damping=300.0, hip_torque=5.0, push_off=0.01
)
SS_X = np.array([0.21, 0.66, 1.3, -0.11])
DS_X = np.array([0.21, 0.66, 1.3, -0.11, -0.3, 0.64])


@pytest.mark.parametrize(
    "prefix, x0, params, pcols",
    [
        ("ss", SS_X, RETRACTING, (lay.SENS_R, lay.SENS_K)),
        ("ds", DS_X, RETRACTING, (lay.SENS_R, lay.SENS_K)),
        ("fl", np.array([0.1, 0.9, 1.3, 0.4]), RETRACTING, (lay.SENS_R,)),
        ("ss_actuated", SS_X, ACTUATED, (lay.SENS_R, lay.SENS_DAMPING, lay.SENS_HIP_TORQUE)),
        ("ds_actuated", DS_X, ACTUATED, (lay.SENS_K, lay.SENS_DAMPING, lay.SENS_PUSH_OFF)),
    ],
)
def test_tangents_are_the_derivatives_of_the_coefficients(prefix, x0, params, pcols):
    """The tangent recurrences (the variational equations on the series) against fourth-order
    central differences of the coefficients in each initial state and parameter."""
    coefficients = getattr(generated_taylor, f"{prefix}_taylor")
    tangents = getattr(generated_taylor, f"{prefix}_taylor_tangents")
    p, n, order = params.to_array(), x0.size, 6
    pcols = np.array(pcols, dtype=np.int64)
    ncol = n + pcols.size
    w = np.zeros((TAYLOR_TABLE_ROWS, order + 1))
    v = np.zeros((TAYLOR_TABLE_ROWS, ncol, order + 1))
    coefficients(x0, p, order, w)
    v[:n, :n, 0] = np.eye(n)
    tangents(p, order, w, v, ncol, pcols, np.zeros((TAYLOR_DERIVATIVES, ncol)))
    for c in range(ncol):
        if c < n:
            unit = np.eye(n)[c]
            perturb = lambda x, p, h, unit=unit: (x + h * unit, p)  # noqa: E731
            e = 1e-4
        else:
            index = lay.SENS_PARAMETER_INDEX[pcols[c - n]]
            unit = np.eye(p.size)[index]
            perturb = lambda x, p, h, unit=unit: (x, p + h * unit)  # noqa: E731
            e = 1e-4 * max(1.0, abs(p[index]))
        expected = _central(coefficients, x0, p, order, perturb, e)
        scale = 1.0 + np.abs(expected)
        assert np.max(np.abs(v[:n, c] - expected) / scale) < 1e-7, (prefix, c)


@pytest.mark.parametrize(
    "prefix, events, x0, t0",
    [("ss", ss_events, SS_X, 0.13), ("ds", ds_events, DS_X, 0.0), ("fl", fl_events, None, 0.2)],
)
def test_guard_polynomials_are_the_guards_along_the_step(prefix, events, x0, t0):
    """Each guard's series, evaluated along a step, against the generated guard kernel at the
    state the step's polynomial gives (the retracting swing limb's touchdown guard depends on
    time through Theta - omega t)."""
    p = RETRACTING.to_array()
    x0 = np.array([0.1, 0.9, 1.3, 0.4]) if x0 is None else x0
    order = 14
    w = np.zeros((TAYLOR_TABLE_ROWS, order + 1))
    gw = np.zeros((6, order + 1))
    getattr(generated_taylor, f"{prefix}_taylor")(x0, p, order, w)
    getattr(generated_taylor, f"{prefix}_taylor_guards")(t0, p, order, w, gw)
    n_guards = getattr(generated_taylor, f"{prefix.upper()}_TAYLOR_GUARDS")
    for h in (0.0, 0.004, 0.011):
        x = np.array([np.polyval(w[i, order::-1], h) for i in range(x0.size)])
        expected = np.empty(n_guards)
        if prefix == "ds":
            events(x, p, expected)
        else:
            events(x, p, t0 + h, expected)
        along = [np.polyval(gw[e, order::-1], h) for e in range(n_guards)]
        np.testing.assert_allclose(along, expected, rtol=0, atol=1e-13)


def test_a_guard_is_skipped_only_when_it_has_no_root_in_the_step():
    """The no-root bound that lets a step skip a guard's bracketing (core/taylor.py
    _cannot_vanish), on random polynomials of the step's order, with coefficients of random
    scale and with every term of order one on [0, h] (g_k ~ h^-k): every polynomial it skips
    keeps its sign on 20001 points of [0, h] (numpy's polyval), none with a root planted in
    (0, h] is skipped, nor one a hair inside its bound, nor a NaN or a zero start."""
    rng = np.random.default_rng(29)
    order, h = 13, 0.05
    points = np.linspace(0.0, h, 20001)
    skipped = 0
    for trial in range(4000):
        if trial < 2000:
            g = rng.normal(size=order + 1) * 10.0 ** rng.uniform(-3, 3, size=order + 1)
        else:
            g = rng.normal(size=order + 1) * h ** -np.arange(order + 1.0)
            g[0] *= 20.0  # as often above its bound (~10) as below
        if trial % 2:  # plant a root at s in (0, h]: g(s) = 0
            g[0] -= np.polyval(g[::-1], h - rng.uniform(0.0, h))
        if _cannot_vanish(g, order, h):
            skipped += 1
            assert trial % 2 == 0, f"a guard with a root in the step was skipped ({trial})"
            assert np.all(np.sign(np.polyval(g[::-1], points)) == np.sign(g[0])), trial
    assert skipped > 1000  # the bound decides for most guards far from their root
    for _ in range(200):  # terms of one sign, a root just inside the step: |g_0| a hair below
        g = np.abs(rng.normal(size=order + 1)) * h ** -np.arange(order + 1.0)
        g[0] = -np.polyval(g[:0:-1], h * (1 - 1e-9)) * h * (1 - 1e-9)
        assert not _cannot_vanish(g, order, h)
    bound = np.sum(np.abs(g[1:]) * h ** np.arange(1.0, order + 1))
    for start, expected in ((bound * (1 + 1e-9), True), (bound * (1 - 1e-9), False)):
        for sign in (1.0, -1.0):
            g[0] = sign * start
            assert _cannot_vanish(g, order, h) == expected, (sign, start)
    g[0] = 0.0
    assert not _cannot_vanish(g, order, h)
    g[0], g[5] = 1e6, np.nan
    assert not _cannot_vanish(g, order, h)
