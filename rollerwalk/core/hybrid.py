"""One half gait cycle as one compiled call, from the upright instant of limb 1 to that of
limb 2: walking (Fig. 2) SS1 -> touchdown -> DS -> lift-off -> SS2 -> upright, running
SS1 -> take-off -> FL -> touchdown -> SS2 -> upright (derive/layout.py GAITS).

The start is the upright single-support state x0 = (theta = 0, L, theta_dot, L_dot) of limb 1
(roller origin c1 = 0).  With ``ncol = 3`` the variational equations carry Phi = dx/du for the
initial (L, theta_dot, L_dot) through every phase; at each transition the saltation matrix

    Phi+ = DR Phi- + (f+ - DR f-) (grad g . Phi-) / (grad g . f-)

(DR the reset Jacobian, f-/f+ the fields before/after, g the guard) moves them across, and the
terminal upright section projects them onto theta2 = 0.  This gives the exact Jacobian of the
half-cycle map used by the shooter and the Floquet analysis.

Parameter columns (``pcols``: SENS_* columns of (R, K, Theta, omega), after the state's) are
the same equations with the explicit parameter terms: d/dt Phi_p = J Phi_p + df/dp from zero,
the event time's -(dg/dp) / (grad g . f), the reset's dR/dp and the step length's ds/dp (the
fit's exact gradient, rollerwalk.solve.sensitivity).  A run whose sample buffer is wide enough
for the augmented state records the sensitivities with each sample.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..generated import layout as lay
from ..generated.double_support import (
    ds_event_gradients,
    ds_event_parameter_gradients,
    ds_rhs,
)
from ..generated.flight import (
    fl_event_gradients,
    fl_event_parameter_gradients,
    fl_event_time_derivatives,
    fl_rhs,
)
from ..generated.single_support import (
    ss_event_gradients,
    ss_event_parameter_gradients,
    ss_event_time_derivatives,
    ss_rhs,
    ss_start_margins,
)
from ..generated.transitions import (
    landing_reset,
    landing_reset_jacobian,
    landing_reset_parameter_jacobian,
    landing_reset_time_derivative,
    landing_step_length,
    landing_step_length_gradient,
    landing_step_length_parameter_gradient,
    landing_step_length_time_derivative,
    liftoff_reset,
    liftoff_reset_jacobian,
    liftoff_reset_parameter_jacobian,
    takeoff_reset,
    takeoff_reset_jacobian,
    takeoff_reset_parameter_jacobian,
    touchdown_reset,
    touchdown_reset_jacobian,
    touchdown_reset_parameter_jacobian,
    touchdown_reset_time_derivative,
    touchdown_step_length,
    touchdown_step_length_gradient,
    touchdown_step_length_parameter_gradient,
    touchdown_step_length_time_derivative,
)
from .actuation import add_rates, is_actuated
from .integrator import (
    HIT_STEP_LIMIT,
    HIT_TIME_LIMIT,
    PHASE_SPECIALISED,
    REACHED_EVENT,
    integrate_phase,
)
from .phases import (
    DS,
    END_OF_HALF_CYCLE,
    EVENT_NEXT,
    EVENT_OUTCOME,
    FL,
    NOT_A_TRANSITION,
    SS1,
    START_MARGIN_REQUIRED,
    STATE_SIZE,
)
from .records import TAYLOR, Columns, HalfCycleOutputs, Samples, Tolerances
from .taylor import taylor_integrate_phase

#: Sensitivity columns: perturbations of the initial (L, theta_dot, L_dot), the single-support
#: states from SS_L on (theta = 0 is fixed by the upright section).
NCOL_FULL = lay.N_SS - lay.SS_L


@njit(cache=True, error_model="numpy")
def _pack(x, phi, ncol):
    """Augmented state [x, Phi row-major]."""
    n = x.size
    y = np.empty(n * (1 + ncol))
    for k in range(n):  # element by element: see _put in samples.py
        y[k] = x[k]
        for c in range(ncol):
            y[n + k * ncol + c] = phi[k, c]
    return y


@njit(cache=True, error_model="numpy")
def _unpack(y, n, ncol):
    x = y[:n].copy()
    phi = np.empty((n, ncol))
    for k in range(n):
        for c in range(ncol):
            phi[k, c] = y[n + k * ncol + c]
    return x, phi


@njit(cache=True, error_model="numpy")
def _event_time_sensitivity(grad, g_t, f_minus, phi_minus):
    """dt_event/du = -(grad g . Phi) / (grad g . f + dg/dt) (``g_t``: the guard's explicit
    time derivative, zero but for a retracting swing limb's touchdown), and the denominator."""
    gf = 0.0
    for k in range(f_minus.size):
        gf += grad[k] * f_minus[k]
    gf += g_t
    ncol = phi_minus.shape[1]
    dt = np.empty(ncol)
    for c in range(ncol):
        acc = 0.0
        for k in range(f_minus.size):
            acc += grad[k] * phi_minus[k, c]
        dt[c] = -acc / gf
    return dt, gf


@njit(cache=True, error_model="numpy")
def _saltation(phi_minus, f_minus, dt, reset_jac, reset_t, f_plus):
    """Phi+ = DR Phi- - (f+ - DR f- - dR/dt) dt/du (``reset_t``: the reset's explicit time
    derivative)."""
    n_new, n_old = reset_jac.shape
    ncol = phi_minus.shape[1]
    phi_plus = np.empty((n_new, ncol))
    for i in range(n_new):
        mapped_f = 0.0
        for k in range(n_old):
            mapped_f += reset_jac[i, k] * f_minus[k]
        for c in range(ncol):
            acc = 0.0
            for k in range(n_old):
                acc += reset_jac[i, k] * phi_minus[k, c]
            phi_plus[i, c] = acc - (f_plus[i] - mapped_f - reset_t[i]) * dt[c]
    return phi_plus


@njit(cache=True, error_model="numpy")
def _append(samples, t, phase, x):
    """An event row of ``samples`` (a :data:`records.Samples`): time, phase and state x."""
    i = samples.count[0]
    if i < samples.t.size:
        samples.t[i] = t
        samples.phase[i] = phase
        for j in range(x.size):
            samples.y[i, j] = x[j]
        samples.count[0] += 1


@njit(cache=True, error_model="numpy")
def _event_parameter_gradient(phase, event, x, p, t):
    """dg/d(R, K, Theta, omega) of guard ``event`` of ``phase`` (N_SENS,)."""
    if phase == DS:
        all_ds = np.empty((lay.N_DS_EVENTS, lay.N_SENS))
        ds_event_parameter_gradients(x, p, all_ds)
        return all_ds[event].copy()
    if phase == FL:
        all_fl = np.empty((lay.N_FL_EVENTS, lay.N_SENS))
        fl_event_parameter_gradients(x, p, t, all_fl)
        return all_fl[event].copy()
    all_ss = np.empty((lay.N_SS_EVENTS, lay.N_SENS))
    ss_event_parameter_gradients(x, p, t, all_ss)
    return all_ss[event].copy()


@njit(cache=True, error_model="numpy")
def _add_event_parameter_terms(dt, g_p, gf, pcols):
    """The parameter columns' event times: dt/dp gains -(dg/dp) / (grad g . f + dg/dt)."""
    first = dt.size - pcols.size
    for j in range(pcols.size):
        dt[first + j] -= g_p[pcols[j]] / gf


@njit(cache=True, error_model="numpy")
def _add_reset_parameter_terms(phase, following, x, p, t, pcols, phi_plus, step_grad):
    """The parameter columns after a reset gain its dR/dp, and at a touchdown the step
    length's ds/dp."""
    n_new = phi_plus.shape[0]
    reset_p = np.empty((n_new, lay.N_SENS))
    step_p = np.zeros(lay.N_SENS)  # zero but at a touchdown (the step length is fixed there)
    if following == DS:
        touchdown_reset_parameter_jacobian(x, p, t, reset_p)
        touchdown_step_length_parameter_gradient(x, p, t, step_p)
    elif phase == DS:
        liftoff_reset_parameter_jacobian(x, p, reset_p)
    elif following == FL:
        takeoff_reset_parameter_jacobian(x, p, reset_p)
    else:
        landing_reset_parameter_jacobian(x, p, t, reset_p)
        landing_step_length_parameter_gradient(x, p, t, step_p)
    first = phi_plus.shape[1] - pcols.size
    for j in range(pcols.size):
        for i in range(n_new):
            phi_plus[i, first + j] += reset_p[i, pcols[j]]
        step_grad[first + j] += step_p[pcols[j]]


@njit(cache=True, error_model="numpy")
def start_is_valid(x0, p, gait):
    """The upright start satisfies the start margins ``gait`` requires (the generated
    ``ss_start_margins``: 0 < L < L0, and for walking the swing roller above the ground)."""
    margins = np.empty(lay.N_START_MARGINS)
    ss_start_margins(x0, p, margins)
    for k in range(lay.N_START_MARGINS):
        if START_MARGIN_REQUIRED[gait, k] and not margins[k] > 0.0:
            return False
    return True


@njit(cache=True, error_model="numpy")
def half_cycle(x0, p, gait, tolerances, columns, samples, out):
    """Run one half cycle of ``gait`` (GAIT_WALK or GAIT_RUN) from the upright state ``x0``
    of limb 1, integrated to ``tolerances`` (a :data:`records.Tolerances`), with the
    sensitivity ``columns`` (:data:`records.Columns`: the initial (L, theta_dot, L_dot), then
    parameters), sampled into ``samples`` (:data:`records.Samples`).

    Writes ``out`` (:data:`records.HalfCycleOutputs`): the summary (layout ``SUM_*``: limb 2's
    touchdown, limb 1's lift-off or take-off and the final time in s, step length in m, RHS
    evaluations (Taylor steps with that integrator), theta1 when limb 1 leaves the ground in
    rad), the final limb-2 state and,
    with sensitivity columns, its sensitivities and those of the step length and the event
    times.  Returns (Outcome code, phase reached).
    """
    out.summary[:] = np.nan
    if not start_is_valid(x0, p, gait):
        return lay.OUT_INVALID_START, SS1
    if x0[lay.SS_THETA_DOT] <= 0.0:
        return lay.OUT_FALLING_BACKWARD, SS1
    ncol = columns.ncol
    phi = np.zeros((lay.N_SS, ncol))
    for c in range(ncol - columns.pcols.size):
        phi[lay.SS_L + c, c] = 1.0
    y = _pack(x0, phi, ncol)
    phase = np.int64(SS1)  # not the literal SS1, for which numba compiled the helpers a third time
    if samples.dt_out > 0.0:
        _append(samples, 0.0, phase, x0)
    state = (0.0, y, -1.0, 0)
    while True:
        # two call sites, so two compiled copies of the phase loop: one specialised to double
        # support, one shared by the 4-state phases (phase != DS is known in it)
        if phase == DS:
            code, state, following = _run_phase(
                DS, gait, state, p, tolerances, columns, samples, out
            )
        else:
            code, state, following = _run_phase(
                phase, gait, state, p, tolerances, columns, samples, out
            )
        if code != lay.OUT_OK or following == END_OF_HALF_CYCLE:
            return code, phase
        phase = following


@njit(cache=True, error_model="numpy")
def _half_cycle_of_tuples(x0, p, gait, tolerances, columns, samples, out):
    """:func:`half_cycle` with its records given as plain tuples (:func:`run_half_cycle`)."""
    return half_cycle(
        x0,
        p,
        gait,
        Tolerances(*tolerances),
        Columns(*columns),
        Samples(*samples),
        HalfCycleOutputs(*out),
    )


def run_half_cycle(x0, p, gait, tolerances, columns, samples, out):
    """:func:`half_cycle` called from Python (its records passed on as plain tuples,
    records.plain)."""
    # tuple() one by one: this is the entry of every half cycle a Python caller runs
    return _half_cycle_of_tuples(
        x0, p, gait, tuple(tolerances), tuple(columns), tuple(samples), tuple(out)
    )


@njit(cache=True, error_model="numpy")
def _step_length_sensitivity(gradient, step_t, phi, f_minus, dt, step_grad):
    """step_grad = d(step length)/du at an event: the gradient applied to the state at the
    event time, Phi + f dt/du, plus the explicit time term (retraction)."""
    for c in range(phi.shape[1]):
        acc = 0.0
        for k in range(gradient.size):
            acc += gradient[k] * (phi[k, c] + f_minus[k] * dt[c])
        step_grad[c] = acc + step_t * dt[c]


@njit(cache=True, error_model="numpy", inline=PHASE_SPECIALISED)
def _run_phase(phase, gait, state, p, tolerances, columns, samples, out):
    """Integrate ``phase`` from ``state`` = (t, augmented y, next step size, RHS evaluations)
    to the first armed guard and carry state and sensitivities across the transition it
    starts (or, at the end of the half cycle, write the outputs).  Returns (Outcome code,
    state at the start of the next phase, next phase or END_OF_HALF_CYCLE)."""
    t, y, h, nfev = state
    if tolerances.method == TAYLOR:  # its steps counted as the RHS evaluations
        status, event, t, y, h, n_calls = taylor_integrate_phase(
            phase, gait, t, y, p, columns, tolerances, samples
        )
    else:
        status, event, t, y, h, n_calls = integrate_phase(
            phase, gait, t, y, p, columns, tolerances, h, samples
        )
    nfev += n_calls
    out.summary[lay.SUM_RHS_EVALUATIONS] = nfev
    # the helpers below run once per phase: one compiled copy serves every phase (the literal
    # DS of the double-support call site, kept for the step loop, would compile a second one)
    phase = np.int64(phase)
    if status != REACHED_EVENT:
        code = lay.OUT_INTEGRATION_FAILURE
        if status == HIT_TIME_LIMIT:
            code = lay.OUT_TIME_LIMIT
        elif status == HIT_STEP_LIMIT:
            code = lay.OUT_STEP_LIMIT
        return code, (t, y, h, nfev), NOT_A_TRANSITION
    following = EVENT_NEXT[gait, phase, event]
    if following == NOT_A_TRANSITION:
        return EVENT_OUTCOME[phase, event], (t, y, h, nfev), following
    n = STATE_SIZE[phase]
    ncol = columns.ncol
    x, phi = _unpack(y, n, ncol)
    if samples.dt_out > 0.0:
        _append(samples, t, phase, x)
    if following == END_OF_HALF_CYCLE:
        out.summary[lay.SUM_T_FINAL] = t
        for k in range(x.size):
            out.x_final[k] = x[k]
        if ncol > 0:
            _carry_sensitivities(phase, event, following, x, x, p, t, phi, columns.pcols, out)
        return lay.OUT_OK, (t, y, h, nfev), following
    x_new = _transition(phase, following, x, p, t, out.summary)
    if ncol > 0:
        phi = _carry_sensitivities(phase, event, following, x, x_new, p, t, phi, columns.pcols, out)
    if samples.dt_out > 0.0:
        _append(samples, t, following, x_new)
    return lay.OUT_OK, (t, _pack(x_new, phi, ncol), h, nfev), following


@njit(cache=True, error_model="numpy")
def _transition(phase, following, x, p, t, summary):
    """The state after the reset at the end of ``phase`` into ``following`` (a transition
    within the half cycle), with the event's summary entries written."""
    if following == DS:  # touchdown from single support
        summary[lay.SUM_T_TOUCHDOWN] = t
        summary[lay.SUM_STEP_LENGTH] = touchdown_step_length(x, p, t)
        x_new = np.empty(lay.N_DS)
        touchdown_reset(x, p, t, x_new)
    elif phase == DS:  # lift-off of the trailing limb
        summary[lay.SUM_T_LIFTOFF] = t
        summary[lay.SUM_THETA1_LIFTOFF] = x[lay.DS_THETA1]
        x_new = np.empty(lay.N_SS)
        liftoff_reset(x, p, x_new)
    elif following == FL:  # take-off from single support
        summary[lay.SUM_T_LIFTOFF] = t
        summary[lay.SUM_THETA1_LIFTOFF] = x[lay.SS_THETA]
        x_new = np.empty(lay.N_FL)
        takeoff_reset(x, p, x_new)
    else:  # touchdown from flight
        summary[lay.SUM_T_TOUCHDOWN] = t
        summary[lay.SUM_STEP_LENGTH] = landing_step_length(x, p, t)
        x_new = np.empty(lay.N_SS)
        landing_reset(x, p, t, x_new)
    return x_new


@njit(cache=True, error_model="numpy")
def _carry_sensitivities(phase, event, following, x, x_new, p, t, phi, pcols, out):
    """Carry the sensitivities Phi (N_state x ncol) across guard ``event`` of ``phase``, which
    starts ``following`` in state ``x_new``: the event time's sensitivity into
    ``out.time_grad``; at the end of the half cycle Phi(tf) into ``out.phi_final``, else the
    step length's sensitivity (at a touchdown, ``out.step_grad``) and Phi through the
    saltation of the reset.  Returns Phi after
    the event.  Only runs with sensitivity columns: a plain half cycle does none of this."""
    ncol = phi.shape[1]
    n = x.size
    f_minus = np.empty(n)
    if phase == DS:
        grad_ds = np.empty((lay.N_DS_EVENTS, lay.N_DS))
        ds_rhs(x, p, f_minus)
        ds_event_gradients(x, p, grad_ds)
        grad = grad_ds[event]
        g_t = 0.0  # the double-support guards do not depend on time
    elif phase == FL:
        grad_fl = np.empty((lay.N_FL_EVENTS, lay.N_FL))
        g_t_fl = np.empty(lay.N_FL_EVENTS)
        fl_rhs(x, p, f_minus)
        fl_event_gradients(x, p, t, grad_fl)
        fl_event_time_derivatives(x, p, t, g_t_fl)
        grad = grad_fl[event]
        g_t = g_t_fl[event]
    else:
        grad_ss = np.empty((lay.N_SS_EVENTS, lay.N_SS))
        g_t_ss = np.empty(lay.N_SS_EVENTS)
        ss_rhs(x, p, f_minus)
        ss_event_gradients(x, p, t, grad_ss)
        ss_event_time_derivatives(x, p, t, g_t_ss)
        grad = grad_ss[event]
        g_t = g_t_ss[event]
    if is_actuated(p):
        add_rates(phase, x, p, f_minus)
    dt, gf = _event_time_sensitivity(grad, g_t, f_minus, phi)
    if pcols.size > 0:
        _add_event_parameter_terms(dt, _event_parameter_gradient(phase, event, x, p, t), gf, pcols)
    if following == END_OF_HALF_CYCLE:
        for c in range(ncol):
            out.time_grad[lay.SUM_T_FINAL, c] = dt[c]
            for k in range(lay.N_SS):
                out.phi_final[k, c] = phi[k, c] + f_minus[k] * dt[c]
        return phi
    event_time = lay.SUM_T_TOUCHDOWN if following == DS or phase == FL else lay.SUM_T_LIFTOFF
    for c in range(ncol):  # limb 2 touches down, or limb 1 leaves the ground
        out.time_grad[event_time, c] = dt[c]
    n_new = x_new.size
    reset_jac = np.empty((n_new, n))
    reset_t = np.zeros(n_new)  # zero for the resets that do not depend on time
    f_plus = np.empty(n_new)
    if following == DS:  # touchdown from single support
        step_gradient = np.empty(lay.N_SS)
        touchdown_step_length_gradient(x, p, t, step_gradient)
        step_t = touchdown_step_length_time_derivative(x, p, t)
        _step_length_sensitivity(step_gradient, step_t, phi, f_minus, dt, out.step_grad)
        touchdown_reset_jacobian(x, p, t, reset_jac)
        touchdown_reset_time_derivative(x, p, t, reset_t)
        ds_rhs(x_new, p, f_plus)
    elif phase == DS:  # lift-off of the trailing limb
        liftoff_reset_jacobian(x, p, reset_jac)
        ss_rhs(x_new, p, f_plus)
    elif following == FL:  # take-off from single support
        takeoff_reset_jacobian(x, p, reset_jac)
        fl_rhs(x_new, p, f_plus)
    else:  # touchdown from flight
        step_gradient = np.empty(lay.N_FL)
        landing_step_length_gradient(x, p, t, step_gradient)
        step_t = landing_step_length_time_derivative(x, p, t)
        _step_length_sensitivity(step_gradient, step_t, phi, f_minus, dt, out.step_grad)
        landing_reset_jacobian(x, p, t, reset_jac)
        landing_reset_time_derivative(x, p, t, reset_t)
        ss_rhs(x_new, p, f_plus)
    if is_actuated(p):
        add_rates(following, x_new, p, f_plus)
    phi = _saltation(phi, f_minus, dt, reset_jac, reset_t, f_plus)
    if pcols.size > 0:
        _add_reset_parameter_terms(phase, following, x, p, t, pcols, phi, out.step_grad)
    return phi
