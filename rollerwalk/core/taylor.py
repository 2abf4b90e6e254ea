"""Compiled Taylor-series integration of a phase, on the recurrences generated from the model.

``generated/taylor.py`` (derive/taylor.py) gives the Taylor coefficients of the solution about
a state to any order, of its tangents (the variational equations' Phi = dx/du and dx/dp) and
of the phase's guards along it.  A step evaluates those polynomials at the step size h of
Jorba & Zou (2005, Exp. Math. 14, 99, Sect. 3.2): for a tolerance eps, order
p = ceil(-ln(eps) / 2) + 1 and

    h = rho / e^2 * exp(-0.7 / (p - 1)),
    rho = min( (1 / N_{p-1})^(1 / (p-1)), (1 / N_p)^(1 / p) ),

N_j the largest |coefficient j| of the state and its tangents divided by
max(1, |x|_inf, |Phi|_inf) (eps absolute for a small state, relative for a large one).  Its
error per step is about eps; the dense output is the polynomial itself.

Events are roots of the guards' polynomials.  A guard whose |value| at the step's start
exceeds the bound sum_{k>=1} |g_k| h^k of its change over the step has no root in it and is
skipped; each other armed guard and its slope are evaluated at ``GUARD_SAMPLES`` equal
fractions of the step, and a subinterval in which its derivative
changes sign is split at that extremum (so a guard that rises through zero and falls back
within one subinterval, as the touchdown guard does at a symmetric run's take-off, is seen:
flight's polynomials are exact and its step is the whole time left).  The first piece where
it crosses zero in its direction (the rule of the DOP853's events, integrator.crossed)
brackets the root, and a safeguarded Newton iteration on the polynomial (bisection when
Newton leaves the bracket) finds it to ``EVENT_TIME_TOL``.  The earliest root over the
armed guards ends the phase, with the augmented state [x, Phi] there: what
hybrid.half_cycle's saltation needs, as from the DOP853.

The damped, actuated leg's support phases have programs of their own, chosen when its
parameters are set (as ``phases.phase_rhs`` adds its terms).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..generated.taylor import (
    TAYLOR_DERIVATIVES,
    TAYLOR_TABLE_ROWS,
    ds_actuated_taylor,
    ds_actuated_taylor_tangents,
    ds_taylor,
    ds_taylor_guards,
    ds_taylor_tangents,
    fl_taylor,
    fl_taylor_guards,
    fl_taylor_tangents,
    ss_actuated_taylor,
    ss_actuated_taylor_tangents,
    ss_taylor,
    ss_taylor_guards,
    ss_taylor_tangents,
)
from .actuation import is_actuated
from .integrator import (
    EVENT_TIME_TOL,
    HIT_STEP_LIMIT,
    HIT_TIME_LIMIT,
    REACHED_EVENT,
    STEP_FAILED,
    crossed,
    first_sample_index,
    next_sample_time,
    write_sample,
)
from .phases import DS, EVENT_ARMED, EVENT_DIRECTION, FL, N_EVENTS_MAX, STATE_SIZE

#: Jorba & Zou's safety factor exp(-0.7 / (p - 1)) and step factor 1 / e^2.
SAFETY_EXPONENT = -0.7
STEP_FACTOR = math.exp(-2.0)
#: Steps one phase may take before it gives up (a phase takes ~5).
MAX_TAYLOR_STEPS = 100_000
#: Points per step at which each armed guard and its slope are evaluated to bracket its first
#: root (with the split at an extremum, a piece holds one crossing unless the guard turns twice
#: in it).
GUARD_SAMPLES = 4
#: Relative margin of the no-root bound of a guard over a step (_cannot_vanish): well above
#: the rounding of its order + 1 terms and of the bracketing's Horner sums.
EXCLUSION_MARGIN = 1.0 + 1e-12
#: Iterations of the event's Newton-bisection (it converges in ~5).
MAX_ROOT_ITERATIONS = 60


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


@njit(cache=True, error_model="numpy", inline="always")
def taylor_tangents(phase, p, order, w, v, ncol, pcols, dq):
    """Tangents of the coefficients along ``ncol`` columns (after taylor_coefficients, from
    v[0 .. n-1, :, 0] = Phi), the last ``pcols.size`` of them parameters (SENS_*)."""
    if is_actuated(p) and phase != FL:
        if phase == DS:
            ds_actuated_taylor_tangents(p, order, w, v, ncol, pcols, dq)
        else:
            ss_actuated_taylor_tangents(p, order, w, v, ncol, pcols, dq)
    elif phase == DS:
        ds_taylor_tangents(p, order, w, v, ncol, pcols, dq)
    elif phase == FL:
        fl_taylor_tangents(p, order, w, v, ncol, pcols, dq)
    else:
        ss_taylor_tangents(p, order, w, v, ncol, pcols, dq)


@njit(cache=True, error_model="numpy", inline="always")
def taylor_guards(phase, t0, p, order, w, gw):
    """Coefficients of ``phase``'s guards along the step from time ``t0`` into ``gw``."""
    if phase == DS:
        ds_taylor_guards(t0, p, order, w, gw)
    elif phase == FL:
        fl_taylor_guards(t0, p, order, w, gw)
    else:
        ss_taylor_guards(t0, p, order, w, gw)


@njit(cache=True, error_model="numpy")
def taylor_step_size(w, v, n, ncol, order):
    """Jorba & Zou's step (module docstring) from the last two coefficients of the ``n``
    state rows and their tangents along ``ncol`` columns."""
    scale = 1.0
    for i in range(n):
        scale = max(scale, abs(w[i, 0]))
        for c in range(ncol):
            scale = max(scale, abs(v[i, c, 0]))
    rho = np.inf
    for j in (order - 1, order):
        largest = 0.0
        for i in range(n):
            largest = max(largest, abs(w[i, j]))
            for c in range(ncol):
                largest = max(largest, abs(v[i, c, j]))
        if largest > 0.0:
            rho = min(rho, (scale / largest) ** (1.0 / j))
    return rho * STEP_FACTOR * math.exp(SAFETY_EXPONENT / (order - 1))


@njit(cache=True, error_model="numpy")
def _horner(row, order, h):
    """sum_k row[k] h^k, k = 0 .. order."""
    value = row[order]
    for k in range(order - 1, -1, -1):
        value = value * h + row[k]
    return value


@njit(cache=True, error_model="numpy")
def taylor_evaluate(w, order, h, out):
    """out[i] = sum_k w[i, k] h^k for the state rows i < out.size."""
    for i in range(out.size):
        out[i] = _horner(w[i], order, h)


@njit(cache=True, error_model="numpy")
def _evaluate_augmented(w, v, n, ncol, order, h, out, m):
    """The first ``m`` entries of the augmented state [x, Phi row-major] at h along the step."""
    for i in range(min(n, m)):
        out[i] = _horner(w[i], order, h)
    for i in range(n):
        for c in range(ncol):
            if n + i * ncol + c < m:
                out[n + i * ncol + c] = _horner(v[i, c], order, h)


@njit(cache=True, error_model="numpy")
def _root(g, order, a, b, ga, gb):
    """The root of the polynomial g in the bracket (a, b] where it changes sign (g(a) = ga,
    g(b) = gb): Newton from the secant point, bisection when a step leaves the bracket."""
    x = b - gb * (b - a) / (gb - ga)
    if not (a < x <= b):
        x = 0.5 * (a + b)
    for _ in range(MAX_ROOT_ITERATIONS):
        value = g[order]
        slope = 0.0
        for k in range(order - 1, -1, -1):
            slope = slope * x + value
            value = value * x + g[k]
        if value == 0.0:
            return x
        if (value > 0.0) == (gb > 0.0):
            b, gb = x, value
        else:
            a, ga = x, value
        x_new = x - value / slope if slope != 0.0 else 0.5 * (a + b)
        if not (a < x_new < b):
            x_new = 0.5 * (a + b)
        if abs(x_new - x) < EVENT_TIME_TOL:
            return x_new
        x = x_new
    return x


@njit(cache=True, error_model="numpy")
def _crossing_in(g, slope, order, direction, a, b, ga, gb, sa, sb):
    """The first root in (a, b] where the polynomial g crosses zero in ``direction``, or NaN:
    an extremum inside (``slope``, g's derivative, sa at a and sb at b, changes sign) splits
    the interval there, so that a guard that touches zero and turns back within it is seen."""
    if (sa > 0.0) != (sb > 0.0) and sa != 0.0 and sb != 0.0:
        c = _root(slope, order - 1, a, b, sa, sb)
        gc = _horner(g, order, c)
        if crossed(direction, ga, gc):
            return _root(g, order, a, c, ga, gc)
        a, ga = c, gc
    if crossed(direction, ga, gb):
        return _root(g, order, a, b, ga, gb)
    return np.nan


@njit(cache=True, error_model="numpy")
def _cannot_vanish(g, order, h):
    """True when the polynomial g has no root in [0, h] (h > 0): |g_0| exceeds the bound
    sum_{k>=1} |g_k| h^k of |g(s) - g_0| there (with EXCLUSION_MARGIN for rounding), so every
    sample and extremum of the bracketing would have g_0's sign.  Most steps of a phase end
    here for every guard (measured: the bracketing was a third of a single-support step).
    A NaN anywhere is never skipped."""
    bound = abs(g[order])
    for k in range(order - 1, 0, -1):  # Horner, as the bracketing evaluates g
        bound = bound * h + abs(g[k])
    return abs(g[0]) > bound * h * EXCLUSION_MARGIN


@njit(cache=True, error_model="numpy")
def _first_event(phase, gait, gw, slopes, order, h):
    """(guard, time along the step) of the earliest armed guard crossing in (0, h], or
    (-1, h).  ``slopes``: work space for the guards' derivatives."""
    first = -1
    s_first = h
    for e in range(N_EVENTS_MAX):
        if not EVENT_ARMED[gait, phase, e] or _cannot_vanish(gw[e], order, h):
            continue
        for k in range(order):
            slopes[e, k] = (k + 1) * gw[e, k + 1]
        a, ga, sa = 0.0, gw[e, 0], slopes[e, 0]
        for i in range(1, GUARD_SAMPLES + 1):
            if first >= 0 and a >= s_first:
                break  # past an earlier guard's root
            b = h * i / GUARD_SAMPLES
            gb, sb = _horner(gw[e], order, b), _horner(slopes[e], order - 1, b)
            s = _crossing_in(
                gw[e], slopes[e], order, EVENT_DIRECTION[phase, e], a, b, ga, gb, sa, sb
            )
            if s == s:  # not NaN
                if first < 0 or s < s_first:
                    first, s_first = e, s
                break
            a, ga, sa = b, gb, sb
    return first, s_first


@njit(cache=True, error_model="numpy")
def _record(phase, t, s_end, samples, w, v, n, ncol, order, m, work):
    """Append samples inside (t, t + s_end] (the grid or the sorted times of ``samples``,
    integrator.next_sample_time) from the step's polynomials, rows of the first m entries of
    the augmented state."""
    k = first_sample_index(samples, t)
    while True:
        ts = next_sample_time(samples, k)
        if not (ts <= t + s_end):  # NaN: the buffer is full or the times are done
            break
        _evaluate_augmented(w, v, n, ncol, order, ts - t, work, m)
        write_sample(samples, ts, phase, work, m)
        k += 1.0


@njit(cache=True, error_model="numpy")
def taylor_integrate_phase(phase, gait, t0, y0, p, columns, tolerances, samples):
    """Integrate ``phase`` from (t0, y0) to the first event armed in it for ``gait`` with
    Taylor steps of tolerance ``tolerances.rtol``, carrying the sensitivity ``columns`` (a
    :data:`records.Columns`) and sampling into ``samples`` (:data:`records.Samples`), as
    ``integrator.integrate_phase`` does.

    Returns (status, event index, t_event, augmented y_event, last step size, steps taken).
    """
    ncol, pcols = columns
    n = y0.size
    nx = STATE_SIZE[phase]
    t_max = tolerances.t_max
    order = taylor_order(tolerances.rtol)
    w = np.empty((TAYLOR_TABLE_ROWS, order + 1))
    v = np.empty((TAYLOR_TABLE_ROWS, max(ncol, 1), order + 1))
    dq = np.empty((TAYLOR_DERIVATIVES, max(ncol, 1)))
    gw = np.empty((N_EVENTS_MAX, order + 1))
    slopes = np.empty((N_EVENTS_MAX, order))
    m_rec = n if samples.y.shape[1] >= n else nx
    work = np.empty(n)
    y = y0.copy()
    t = t0
    h = 0.0
    no_event = np.int64(-1)
    for steps in range(MAX_TAYLOR_STEPS):
        if t >= t_max:
            return HIT_TIME_LIMIT, no_event, t, y, h, steps
        taylor_coefficients(phase, y, p, order, w)
        if ncol > 0:
            for i in range(nx):
                for c in range(ncol):
                    v[i, c, 0] = y[nx + i * ncol + c]
            taylor_tangents(phase, p, order, w, v, ncol, pcols, dq)
        taylor_guards(phase, t, p, order, w, gw)
        h = min(taylor_step_size(w, v, nx, ncol, order), t_max - t)
        if not h > 10.0 * abs(np.nextafter(t, np.inf) - t):  # too small, or NaN
            return STEP_FAILED, no_event, t, y, h, steps
        event, s = _first_event(phase, gait, gw, slopes, order, h)
        _record(phase, t, s, samples, w, v, nx, ncol, order, m_rec, work)
        _evaluate_augmented(w, v, nx, ncol, order, s, y, n)
        if event >= 0:
            return REACHED_EVENT, event, t + s, y, h, steps + 1
        t = t_max if h == t_max - t else t + h
    return HIT_STEP_LIMIT, no_event, t, y, h, MAX_TAYLOR_STEPS


@njit(cache=True, error_model="numpy")
def taylor_integrate(phase, x0, p, t_end, tol):
    """Integrate ``phase`` from state ``x0`` at t = 0 to ``t_end`` (s) with Taylor steps of
    tolerance ``tol``, no guards.  Returns (state at t_end, steps taken; -1 when it gave up)."""
    order = taylor_order(tol)
    n = STATE_SIZE[phase]
    w = np.empty((TAYLOR_TABLE_ROWS, order + 1))
    no_tangents = np.empty((1, 1, 1))
    x = x0[:n].copy()
    t = 0.0
    for steps in range(MAX_TAYLOR_STEPS):
        if t >= t_end:
            return x, steps
        taylor_coefficients(phase, x, p, order, w)
        h = min(taylor_step_size(w, no_tangents, n, 0, order), t_end - t)
        taylor_evaluate(w, order, h, x)
        t = t_end if h == t_end - t else t + h
    return x, -1
