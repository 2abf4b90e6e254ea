"""The three phases of a half cycle and what is armed in each (docs/conventions.md, Fig. 2).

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

SS1, DS, SS2 = lay.PHASE_SS1, lay.PHASE_DS, lay.PHASE_SS2
PHASE_NAMES = lay.PHASE_NAMES
N_EVENTS_MAX = max(lay.N_SS_EVENTS, lay.N_DS_EVENTS)

#: State dimension of each phase.
STATE_SIZE = np.array(lay.PHASE_STATE_SIZE, dtype=np.int64)
#: Index of the event that ends each phase normally.
GOAL_EVENT = np.array(lay.PHASE_GOAL_EVENT, dtype=np.int64)


def _event_tables():
    """Per phase and event: armed (the phase's goal, or a guard that reports a failure), its
    crossing direction, and the outcome it reports (all from derive/layout.py)."""
    armed = np.zeros((lay.N_PHASES, N_EVENTS_MAX), dtype=np.bool_)
    direction = np.zeros((lay.N_PHASES, N_EVENTS_MAX), dtype=np.int64)
    outcome = np.full((lay.N_PHASES, N_EVENTS_MAX), lay.OUT_OK, dtype=np.int64)
    for phase in range(lay.N_PHASES):
        if lay.PHASE_IS_DOUBLE[phase]:
            dirs, outcomes = lay.DS_EVENT_DIRECTIONS, lay.DS_EVENT_OUTCOMES
        else:
            dirs, outcomes = lay.SS_EVENT_DIRECTIONS, lay.SS_EVENT_OUTCOMES
        direction[phase, : len(dirs)] = dirs
        outcome[phase, : len(outcomes)] = outcomes
        armed[phase, : len(outcomes)] = np.array(outcomes) != lay.OUT_OK
        armed[phase, GOAL_EVENT[phase]] = True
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
def phase_events(phase, y, p, t, out):
    """Guard values of ``phase`` at state ``y`` and time ``t`` from the half cycle's upright
    start (only the first n entries of y are read; single-support touchdown depends on t
    through the swing angle, derive/variants.py)."""
    if phase == DS:
        ds_events(y, p, out)
    else:
        ss_events(y, p, t, out)
