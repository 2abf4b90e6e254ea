"""The three phases of a half cycle and what is armed in each (CONVENTIONS.md, Fig. 2).

Phase codes: SS1 = single support on limb 1 until touchdown, DS = double support until the
trailing limb lifts off, SS2 = single support on limb 2 until it is upright.  The compiled
integrator calls :func:`phase_rhs` and :func:`phase_events`, which dispatch to the generated
kernels (numba does not cache functions passed as arguments, so dispatch is by code).  Both
are inlined into their callers (``inline="always"``) so that, where the phase is known, the
dispatch folds away (see ``integrator.PHASE_SPECIALISED``); inside the integrator's
reference-count-free Runge-Kutta step the phase is a run-time argument (a branch per stage).

An augmented state is ``[x, Phi]``: the phase state x (4 or 6) followed, when ``ncol > 0``,
by the row-major sensitivity matrix Phi = dx/du (n x ncol) of the variational equations.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..generated import layout as lay
from ..generated.double_support import ds_events, ds_jacobian, ds_rhs
from ..generated.single_support import ss_events, ss_jacobian, ss_rhs
from .outcomes import Outcome

SS1, DS, SS2 = 0, 1, 2
PHASE_NAMES = ("single support (limb 1)", "double support", "single support (limb 2)")
N_EVENTS_MAX = max(lay.N_SS_EVENTS, lay.N_DS_EVENTS)

#: State dimension of each phase.
STATE_SIZE = np.array([lay.N_SS, lay.N_DS, lay.N_SS], dtype=np.int64)
#: Index of the event that ends each phase normally.
GOAL_EVENT = np.array([lay.SS_EV_TOUCHDOWN, lay.DS_EV_LIFTOFF, lay.SS_EV_UPRIGHT], dtype=np.int64)


def _event_tables():
    armed = np.zeros((3, N_EVENTS_MAX), dtype=np.bool_)
    direction = np.zeros((3, N_EVENTS_MAX), dtype=np.int64)
    outcome = np.full((3, N_EVENTS_MAX), int(Outcome.OK), dtype=np.int64)
    ss_outcomes = {lay.SS_EV_TAKEOFF: Outcome.TAKEOFF, lay.SS_EV_FALLING_BACKWARD:
                   Outcome.FALLING_BACKWARD, lay.SS_EV_BOTTOM_OUT: Outcome.BOTTOM_OUT}
    ds_outcomes = {lay.DS_EV_LEADING_UNLOAD: Outcome.LEADING_UNLOAD,
                   lay.DS_EV_FALLING_BACKWARD: Outcome.FALLING_BACKWARD,
                   lay.DS_EV_BOTTOM_OUT: Outcome.BOTTOM_OUT}
    for phase, n, dirs, failures in ((SS1, lay.N_SS_EVENTS, lay.SS_EVENT_DIRECTIONS, ss_outcomes),
                                     (DS, lay.N_DS_EVENTS, lay.DS_EVENT_DIRECTIONS, ds_outcomes),
                                     (SS2, lay.N_SS_EVENTS, lay.SS_EVENT_DIRECTIONS, ss_outcomes)):
        direction[phase, :n] = dirs
        armed[phase, GOAL_EVENT[phase]] = True
        for event, result in failures.items():
            armed[phase, event] = True
            outcome[phase, event] = int(result)
    return armed, direction, outcome


#: armed[phase, event], direction[phase, event] (+1 rising, -1 falling), outcome[phase, event]
EVENT_ARMED, EVENT_DIRECTION, EVENT_OUTCOME = _event_tables()


@njit(cache=True, error_model="numpy", inline="always")
def phase_rhs(phase, y, p, ncol, out, jac):
    """d/dt of the augmented state ``y`` of ``phase``; ``jac`` is an (n, n) work array."""
    if phase == DS:
        n = lay.N_DS
        ds_rhs(y, p, out)
        if ncol > 0:
            ds_jacobian(y, p, jac)
    else:
        n = lay.N_SS
        ss_rhs(y, p, out)
        if ncol > 0:
            ss_jacobian(y, p, jac)
    for i in range(n):
        for c in range(ncol):
            acc = 0.0
            for k in range(n):
                acc += jac[i, k] * y[n + k * ncol + c]
            out[n + i * ncol + c] = acc


@njit(cache=True, error_model="numpy", inline="always")
def phase_events(phase, y, p, out):
    """Guard values of ``phase`` at state ``y`` (only the first n entries are read)."""
    if phase == DS:
        ds_events(y, p, out)
    else:
        ss_events(y, p, out)
