"""Compiled Taylor-series integration of one phase, on the recurrences generated from the model.

``generated/taylor.py`` (derive/taylor.py) gives the Taylor coefficients of the solution about
a state to any order; a step evaluates that polynomial at the step size h of Jorba & Zou (2005,
Exp. Math. 14, 99, Sect. 3.2): for a tolerance eps, order p = ceil(-ln(eps) / 2) + 1 and

    h = rho / e^2 * exp(-0.7 / (p - 1)),
    rho = min( (1 / N_{p-1})^(1 / (p-1)), (1 / N_p)^(1 / p) ),

N_j the largest |coefficient j| of the state divided by max(1, |x|_inf) (eps absolute for a
small state, relative for a large one).  Its error per step is about eps; the dense output is
the polynomial itself.

The damped, actuated leg's support phases have programs of their own (chosen when its
parameters are set, as ``phases.phase_rhs`` adds its terms).  This is the phase integrator
alone (to a given end time, no guards yet): the DOP853 of ``integrator.py`` stays the half
cycle's and the cross-check of this one.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..generated.taylor import (
    DS_ACTUATED_TAYLOR_ROWS,
    DS_TAYLOR_ROWS,
    FL_TAYLOR_ROWS,
    SS_ACTUATED_TAYLOR_ROWS,
    SS_TAYLOR_ROWS,
    ds_actuated_taylor,
    ds_taylor,
    fl_taylor,
    ss_actuated_taylor,
    ss_taylor,
)
from .actuation import is_actuated
from .phases import DS, FL, STATE_SIZE

#: Rows of the coefficient table of any phase.
TAYLOR_ROWS = max(
    SS_TAYLOR_ROWS, DS_TAYLOR_ROWS, FL_TAYLOR_ROWS, SS_ACTUATED_TAYLOR_ROWS, DS_ACTUATED_TAYLOR_ROWS
)
#: Jorba & Zou's safety factor exp(-0.7 / (p - 1)) and step factor 1 / e^2.
SAFETY_EXPONENT = -0.7
STEP_FACTOR = math.exp(-2.0)
#: Steps one phase may take before it gives up (a phase takes ~10).
MAX_TAYLOR_STEPS = 100_000


@njit(cache=True, error_model="numpy")
def taylor_order(tol):
    """Jorba & Zou's order for the tolerance ``tol``: ceil(-ln(tol) / 2) + 1, at least 2."""
    return max(2, int(math.ceil(-0.5 * math.log(tol))) + 1)


@njit(cache=True, error_model="numpy", inline="always")
def taylor_coefficients(phase, x, p, order, w):
    """Coefficients 0 .. order of ``phase``'s solution about ``x`` into ``w`` (rows 0 .. n-1:
    the state's), with the damped, actuated leg's terms when its parameters are set."""
    if is_actuated(p) and phase != FL:
        if phase == DS:
            ds_actuated_taylor(x, p, order, w)
        else:
            ss_actuated_taylor(x, p, order, w)
    elif phase == DS:
        ds_taylor(x, p, order, w)
    elif phase == FL:
        fl_taylor(x, p, order, w)
    else:
        ss_taylor(x, p, order, w)


@njit(cache=True, error_model="numpy")
def taylor_step_size(w, x, order):
    """Jorba & Zou's step (module docstring) from the state's last two coefficients."""
    n = x.size
    scale = 1.0
    for i in range(n):
        scale = max(scale, abs(x[i]))
    rho = np.inf
    for j in (order - 1, order):
        largest = 0.0
        for i in range(n):
            largest = max(largest, abs(w[i, j]))
        if largest > 0.0:
            rho = min(rho, (scale / largest) ** (1.0 / j))
    return rho * STEP_FACTOR * math.exp(SAFETY_EXPONENT / (order - 1))


@njit(cache=True, error_model="numpy")
def taylor_evaluate(w, order, h, out):
    """out[i] = sum_k w[i, k] h^k for the state rows i < out.size (Horner)."""
    for i in range(out.size):
        value = w[i, order]
        for k in range(order - 1, -1, -1):
            value = value * h + w[i, k]
        out[i] = value


@njit(cache=True, error_model="numpy")
def taylor_integrate(phase, x0, p, t_end, tol):
    """Integrate ``phase`` from state ``x0`` at t = 0 to ``t_end`` (s) with Taylor steps of
    tolerance ``tol``.  Returns (state at t_end, steps taken; -1 when it gave up)."""
    order = taylor_order(tol)
    n = STATE_SIZE[phase]
    w = np.empty((TAYLOR_ROWS, order + 1))
    x = x0[:n].copy()
    t = 0.0
    for steps in range(MAX_TAYLOR_STEPS):
        if t >= t_end:
            return x, steps
        taylor_coefficients(phase, x, p, order, w)
        h = min(taylor_step_size(w, x, order), t_end - t)
        taylor_evaluate(w, order, h, x)
        t = t_end if h == t_end - t else t + h
    return x, -1
