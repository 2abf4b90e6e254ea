"""The phases of a half cycle and what is armed in each (docs/conventions.md, Fig. 2).

Phase codes: SS1 = single support on limb 1, DS = double support, SS2 = single support on
limb 2 until it is upright, FL = flight.  Which phase follows which is the gait's
(derive/layout.py GAITS): a walking half cycle is SS1 -> touchdown -> DS -> lift-off -> SS2,
a running one SS1 -> take-off -> FL -> touchdown -> SS2.  The compiled integrator calls
:func:`phase_rhs` and :func:`phase_events`, which dispatch to the generated kernels (numba
does not cache functions passed as arguments, so dispatch is by code).  Both are inlined into
their callers (``inline="always"``) so that, where the phase is known, the dispatch folds away
(see ``integrator.PHASE_SPECIALISED``); inside the integrator's reference-count-free
Runge-Kutta step the phase is a run-time argument (a branch per stage).

An augmented state is ``[x, Phi]``: the phase state x (4 or 6) followed, when ``ncol > 0``,
by the row-major sensitivity matrix Phi (n x ncol) of the variational equations: dx/du for
the initial state's columns, then dx/dp for ``npar`` parameter columns (the fit's gradient).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..generated import layout as lay
from ..generated.double_support import ds_events, ds_parameter_jacobian, ds_rhs, ds_rhs_jacobian
from ..generated.flight import fl_events, fl_parameter_jacobian, fl_rhs, fl_rhs_jacobian
from ..generated.single_support import ss_events, ss_parameter_jacobian, ss_rhs, ss_rhs_jacobian
from .actuation import add_parameter_rates, add_rates, add_rates_and_jacobian, is_actuated

SS1, DS, SS2, FL = lay.PHASE_SS1, lay.PHASE_DS, lay.PHASE_SS2, lay.PHASE_FL
PHASE_NAMES = lay.PHASE_NAMES
N_EVENTS_MAX = max(lay.N_SS_EVENTS, lay.N_DS_EVENTS, lay.N_FL_EVENTS)
#: EVENT_NEXT value of a guard that is not one of the gait's transitions (it reports a
#: failure), and of the transition that ends the half cycle.
NOT_A_TRANSITION, END_OF_HALF_CYCLE = -2, -1

#: State dimension of each phase.
STATE_SIZE = np.array(lay.PHASE_STATE_SIZE, dtype=np.int64)
#: Per gait and start margin (MARGIN_*): whether an upright start must satisfy it.
START_MARGIN_REQUIRED = np.array(lay.GAIT_START_MARGINS, dtype=np.bool_)

_EVENTS_OF_SUPPORT = {
    "single": (lay.SS_EVENT_DIRECTIONS, lay.SS_EVENT_OUTCOMES),
    "double": (lay.DS_EVENT_DIRECTIONS, lay.DS_EVENT_OUTCOMES),
    "flight": (lay.FL_EVENT_DIRECTIONS, lay.FL_EVENT_OUTCOMES),
}


def _event_tables():
    """Per gait, phase and event: armed (one of the gait's transitions, or a guard that
    reports a failure), the phase it starts (or END_OF_HALF_CYCLE / NOT_A_TRANSITION); per
    phase and event: the crossing direction and the outcome a failure reports (all from
    derive/layout.py)."""
    shape = (lay.N_GAITS, lay.N_PHASES, N_EVENTS_MAX)
    armed = np.zeros(shape, dtype=np.bool_)
    following = np.full(shape, NOT_A_TRANSITION, dtype=np.int64)
    direction = np.zeros(shape[1:], dtype=np.int64)
    outcome = np.full(shape[1:], lay.OUT_OK, dtype=np.int64)
    for phase in range(lay.N_PHASES):
        dirs, outcomes = _EVENTS_OF_SUPPORT[lay.PHASE_SUPPORT[phase]]
        direction[phase, : len(dirs)] = dirs
        outcome[phase, : len(outcomes)] = outcomes
        armed[:, phase, : len(outcomes)] = np.array(outcomes) != lay.OUT_OK
    for gait, transitions in enumerate(lay.GAIT_TRANSITIONS):
        for phase, event, next_phase in transitions:
            armed[gait, phase, event] = True
            following[gait, phase, event] = next_phase
    return armed, following, direction, outcome


#: armed[gait, phase, event], next phase EVENT_NEXT[gait, phase, event], direction[phase,
#: event] (+1 rising, -1 falling), outcome[phase, event] of a guard that is not a transition
EVENT_ARMED, EVENT_NEXT, EVENT_DIRECTION, EVENT_OUTCOME = _event_tables()


@njit(cache=True, error_model="numpy", inline="always")
def phase_rhs(phase, y, p, ncol, npar, out, jac, pcols, pjac):
    """d/dt of the augmented state ``y`` of ``phase``; ``jac`` (n, n) and ``pjac`` (n, N_SENS)
    are work arrays.  The last ``npar`` of the ``ncol`` sensitivity columns are parameter
    sensitivities dx/dp for the SENS_* columns ``pcols``: their rates have the inhomogeneous
    term df/dp (added by a separate call, so that the inlined stage loops stay small)."""
    if phase == DS:
        n = lay.N_DS
        if ncol > 0:
            ds_rhs_jacobian(y, p, out, jac)  # the rates as ds_rhs's, in one pass
        else:
            ds_rhs(y, p, out)
    elif phase == FL:
        n = lay.N_FL
        if ncol > 0:
            fl_rhs_jacobian(y, p, out, jac)  # the rates as fl_rhs's, in one pass
        else:
            fl_rhs(y, p, out)
    else:
        n = lay.N_SS
        if ncol > 0:
            ss_rhs_jacobian(y, p, out, jac)  # the rates as ss_rhs's, in one pass
        else:
            ss_rhs(y, p, out)
    if is_actuated(p):  # the damped, actuated leg's terms (core/actuation.py)
        if ncol > 0:
            add_rates_and_jacobian(phase, y, p, out, jac)
        else:
            add_rates(phase, y, p, out)
    for i in range(n):
        for c in range(ncol):
            acc = 0.0
            for k in range(n):
                acc += jac[i, k] * y[n + k * ncol + c]
            out[n + i * ncol + c] = acc
    if npar > 0:
        _add_parameter_rates(phase, y, p, ncol, npar, out, pcols, pjac)


@njit(cache=True, error_model="numpy", _nrt=False)
def _add_parameter_rates(phase, y, p, ncol, npar, out, pcols, pjac):
    """The parameter columns' df/dp, for the SENS_* columns ``pcols``."""
    if phase == DS:
        n = lay.N_DS
        ds_parameter_jacobian(y, p, pjac)
    elif phase == FL:
        n = lay.N_FL
        fl_parameter_jacobian(y, p, pjac)
    else:
        n = lay.N_SS
        ss_parameter_jacobian(y, p, pjac)
    add_parameter_rates(phase, y, p, pjac)
    first = ncol - npar
    for i in range(n):
        for j in range(npar):
            out[n + i * ncol + first + j] += pjac[i, pcols[j]]


@njit(cache=True, error_model="numpy", inline="always")
def phase_events(phase, y, p, t, out):
    """Guard values of ``phase`` at state ``y`` and time ``t`` from the half cycle's upright
    start (only the first n entries of y are read; a touchdown guard depends on t through the
    swing angle, derive/variants.py)."""
    if phase == DS:
        ds_events(y, p, out)
    elif phase == FL:
        fl_events(y, p, t, out)
    else:
        ss_events(y, p, t, out)
