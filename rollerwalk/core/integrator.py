"""Compiled adaptive DOP853 (Dormand-Prince 8(5,3)) with dense output and event location.

A port of SciPy's ``DOP853`` (same Hairer coefficients, error norm and step-size control) to
numba (the coefficients are rendered into generated/dop853_tableau.py by ``make derive``, and
the step's linear combinations, literal coefficients and no zero terms, into
generated/dop853_step.py), integrating one phase of :mod:`rollerwalk.phases` until an armed
guard crosses zero in its direction.  The crossing is located on the 7th-order dense output
by the Illinois method to better than ``EVENT_TIME_TOL`` seconds.

The helpers of the step loop only read and write arrays they are given, and are compiled
without numba's reference counting (``REFCOUNT_FREE``): numba increments and decrements an
array's reference count, atomically, at every binding of it (an argument, an inlined call), and
in the stage loop that cost more than the arithmetic.  Measured side by side on the same
inputs, bit-identical results: the half cycle took 1.7x as long with reference counting.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..generated import dop853_tableau as _coef
from ..generated import layout as lay
from ..generated.dop853_step import dense_row, error_estimates, solution, stage_state
from .phases import EVENT_ARMED, EVENT_DIRECTION, N_EVENTS_MAX, STATE_SIZE, phase_events, phase_rhs
from .records import Scratch

N_STAGES = _coef.N_STAGES  # 12 stages of the 8th-order step
N_STAGES_EXTENDED = _coef.N_STAGES_EXTENDED  # + 3 stages for the dense output
INTERPOLATOR_POWER = _coef.INTERPOLATOR_POWER

SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0
ERROR_EXPONENT = -1.0 / 8.0  # -1 / (error estimator order 7 + 1)
EVENT_TIME_TOL = 1e-13  # s
#: Steps (accepted or rejected) one phase may take: a gait takes ~10^2 (10^3 at rtol 1e-14 or
#: the stiffest leg allowed); more ends the half cycle with the STEP_LIMIT outcome.
MAX_STEPS = 100_000

#: The step loop (integrate_phase) is inlined into its caller at numba-IR level, so each call
#: site compiles to its own loop in which the phase dispatch folds away
#: (:func:`rollerwalk.hybrid.half_cycle` has one site for double support and one for the
#: 4-state phases, single support and flight).  Measured side by side: ~3 % less time per
#: half cycle and per solve, at no measurable compile-time cost (~15 % while the stage loop
#: was inlined too, before it became a reference-count-free function; a third copy, one per
#: phase, gained nothing more).
PHASE_SPECIALISED = "always"
#: Options of the step-loop helpers: no allocation inside, so no reference counting needed.
REFCOUNT_FREE = dict(cache=True, error_model="numpy", _nrt=False)

# status of integrate_phase
REACHED_EVENT, HIT_TIME_LIMIT, STEP_FAILED, HIT_STEP_LIMIT = 0, 1, 2, 3


@njit(cache=True, error_model="numpy")
def _scaled_rms(v, scale):
    acc = 0.0
    for i in range(v.size):
        acc += (v[i] / scale[i]) ** 2
    return np.sqrt(acc / v.size)


@njit(cache=True, error_model="numpy")
def initial_step(phase, y, f, p, columns, tolerances, scratch):
    """Hairer's starting step estimate (as SciPy's ``select_initial_step``)."""
    ncol, pcols = columns
    rtol, atol = tolerances.rtol, tolerances.atol
    work = scratch.work
    scale = atol + np.abs(y) * rtol
    d0 = _scaled_rms(y, scale)
    d1 = _scaled_rms(f, scale)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    y1 = y + h0 * f
    phase_rhs(phase, y1, p, ncol, pcols.size, work, scratch.jac, pcols, scratch.pjac)
    d2 = _scaled_rms(work - f, scale) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / 8.0)
    return min(100.0 * h0, h1)


@njit(**REFCOUNT_FREE)
def _rk_step(phase, y, f, h, p, columns, scratch, y_new, f_new):
    """One DOP853 step of size h from (y, f = y'): the stages into ``scratch.K``, the 8th-order
    solution into ``y_new`` and its derivative into ``f_new``."""
    ncol, pcols = columns
    npar = pcols.size
    K, work, jac, pjac = scratch.K, scratch.work, scratch.jac, scratch.pjac
    n = y.size
    for i in range(n):
        K[0, i] = f[i]
    for s in range(1, N_STAGES):
        stage_state(s, y, h, K, work, n)
        phase_rhs(phase, work, p, ncol, npar, K[s], jac, pcols, pjac)
    solution(y, h, K, y_new, n)
    phase_rhs(phase, y_new, p, ncol, npar, f_new, jac, pcols, pjac)
    for i in range(n):
        K[N_STAGES, i] = f_new[i]


@njit(**REFCOUNT_FREE)
def _error_norm(K, h, y, y_new, rtol, atol):
    n = y.size
    err5 = 0.0
    err3 = 0.0
    for i in range(n):
        scale = atol + max(abs(y[i]), abs(y_new[i])) * rtol
        e5, e3 = error_estimates(K, i)
        err5 += (e5 / scale) ** 2
        err3 += (e3 / scale) ** 2
    if err5 == 0.0 and err3 == 0.0:
        return 0.0
    return abs(h) * err5 / np.sqrt((err5 + 0.01 * err3) * n)


@njit(**REFCOUNT_FREE)
def _dense_coefficients(phase, y_old, y_new, f_old, f_new, h, p, columns, scratch, m):
    """Fill scratch.F[:, :m] (7 x m): coefficients of the 7th-order interpolant of the first m
    state components on the last step.  m = nx (the state without sensitivities, whose
    derivative does not depend on them) needs only the plain RHS for the three extra stages."""
    ncol, pcols = columns
    K, F, work, jac, pjac = scratch
    ncol_stages = ncol if m == y_old.size else 0
    npar_stages = pcols.size if m == y_old.size else 0
    for s in range(N_STAGES + 1, N_STAGES_EXTENDED):
        stage_state(s, y_old, h, K, work, m)
        phase_rhs(phase, work, p, ncol_stages, npar_stages, K[s], jac, pcols, pjac)
    for i in range(m):
        delta = y_new[i] - y_old[i]
        F[0, i] = delta
        F[1, i] = h * f_old[i] - delta
        F[2, i] = 2.0 * delta - h * (f_new[i] + f_old[i])
        for k in range(INTERPOLATOR_POWER - 3):
            F[3 + k, i] = h * dense_row(k, K, i)


@njit(**REFCOUNT_FREE)
def dense_eval(F, y_old, x, out, m):
    """First m components of the interpolated state at fraction ``x`` in [0, 1] of the last
    step."""
    for i in range(m):
        v = 0.0
        for r in range(INTERPOLATOR_POWER):
            v += F[INTERPOLATOR_POWER - 1 - r, i]
            v *= x if r % 2 == 0 else 1.0 - x
        out[i] = v + y_old[i]


@njit(**REFCOUNT_FREE)
def crossed(direction, g_old, g_new):
    """A guard went from g_old to g_new through zero in its ``direction`` (+1 rising, -1
    falling): from strictly one side to zero or the other."""
    if direction > 0:
        return g_old < 0.0 <= g_new
    return g_old > 0.0 >= g_new


@njit(**REFCOUNT_FREE)
def _locate(phase, event, F, y_old, nx, t, h, p, g_old, g_new, work, g_work):
    """Fraction x in (0, 1] of the step (t, t + h] where guard ``event`` is zero (Illinois
    method)."""
    a, b = 0.0, 1.0
    ga, gb = g_old, g_new
    tol = EVENT_TIME_TOL / abs(h)
    side = 0
    x = 1.0
    x_previous = -1.0
    for _ in range(100):
        x = b - gb * (b - a) / (gb - ga)
        if not (a < x < b):
            x = 0.5 * (a + b)
        dense_eval(F, y_old, x, work, nx)
        phase_events(phase, work, p, t + x * h, g_work)
        gx = g_work[event]
        if gx == 0.0 or abs(x - x_previous) < tol:
            break
        x_previous = x
        if (gx > 0.0) == (gb > 0.0):
            b, gb = x, gx
            if side == -1:
                ga *= 0.5
            side = -1
        else:
            a, ga = x, gx
            if side == 1:
                gb *= 0.5
            side = 1
    return x


@njit(cache=True, error_model="numpy", inline=PHASE_SPECIALISED)
def integrate_phase(phase, gait, t0, y0, p, columns, tolerances, h_start, samples):
    """Integrate ``phase`` from (t0, y0) to the first event armed in it for ``gait``, with the
    sensitivity ``columns`` (a :data:`records.Columns`) and ``tolerances``
    (:data:`records.Tolerances`), from the step size ``h_start`` (<= 0: Hairer's estimate).

    Returns (status, event index, t_event, y_event, next step size, RHS evaluations).  When
    ``samples.dt_out > 0`` the state is sampled on the grid k * dt_out into ``samples``
    (:data:`records.Samples`), else at its sorted ``times`` (row i at times[i]).

    Over 80 lines on purpose: this is the step loop, inlined into each phase's caller, and its
    live state (t, y, h, the stages, the guards' old and new values, the sampling cursor) would
    have to pass through a helper call on every step; what a step does is already apart
    (``generated/dop853_step.py``, the event and sampling helpers above).
    """
    ncol, pcols = columns
    rtol, atol, t_max = tolerances.rtol, tolerances.atol, tolerances.t_max
    dt_out, sample_times, rec_count = samples.dt_out, samples.times, samples.count
    n = y0.size
    nx = STATE_SIZE[phase]
    # the phase as an int64 for the helpers called once per phase, event or sample: one
    # compiled copy of each serves both call sites (the step itself keeps the literal DS)
    any_phase = np.int64(phase)
    # a run whose rec_y is as wide as the augmented state records the sensitivities too
    m_rec = n if samples.y.shape[1] >= n else nx
    npar = pcols.size
    jac = np.empty((nx, nx))
    pjac = np.empty((nx, lay.N_SENS)) if npar > 0 else jac  # no allocation without parameters
    scratch = Scratch(
        np.empty((N_STAGES_EXTENDED, n)), np.empty((INTERPOLATOR_POWER, n)), np.empty(n), jac, pjac
    )
    F, work = scratch.F, scratch.work
    y = y0.copy()
    y_new = np.empty(n)
    f = np.empty(n)
    f_new = np.empty(n)
    g_old = np.empty(N_EVENTS_MAX)
    g_new = np.empty(N_EVENTS_MAX)
    g_work = np.empty(N_EVENTS_MAX)
    phase_rhs(phase, y, p, ncol, npar, f, jac, pcols, pjac)
    nfev = 1
    phase_events(phase, y, p, t0, g_old)
    h = h_start
    if h <= 0.0:
        h = initial_step(any_phase, y, f, p, columns, tolerances, scratch)
        nfev += 1
    t = t0
    rejected = False
    # an int64, not the literal -1: a literal event index returned here would compile the
    # caller's transition helpers once more, for that literal
    no_event = np.int64(-1)
    for _ in range(MAX_STEPS):
        if t >= t_max:
            return HIT_TIME_LIMIT, no_event, t, y, h, nfev
        h = min(h, t_max - t)  # never step past the time limit
        min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
        if h < min_step:
            return STEP_FAILED, no_event, t, y, h, nfev
        _rk_step(phase, y, f, h, p, columns, scratch, y_new, f_new)
        nfev += N_STAGES
        err = _error_norm(scratch.K, h, y, y_new, rtol, atol)
        if not np.isfinite(err):
            h *= MIN_FACTOR
            rejected = True
            continue
        if err >= 1.0:
            h *= max(MIN_FACTOR, SAFETY * err**ERROR_EXPONENT)
            rejected = True
            continue
        factor = MAX_FACTOR if err == 0.0 else min(MAX_FACTOR, SAFETY * err**ERROR_EXPONENT)
        if rejected:
            factor = min(1.0, factor)
        rejected = False

        phase_events(phase, y_new, p, t + h, g_new)
        crossing = False
        for e in range(N_EVENTS_MAX):
            crossing |= EVENT_ARMED[gait, phase, e] and crossed(
                EVENT_DIRECTION[phase, e], g_old[e], g_new[e]
            )
        sampling = dt_out > 0.0 or (
            rec_count[0] < sample_times.size and sample_times[rec_count[0]] <= t + h
        )
        if crossing or sampling:
            # the interpolant: of the whole augmented state on an event step (the state at
            # the event), else of what the samples record
            m = n if crossing else m_rec
            _dense_coefficients(any_phase, y, y_new, f, f_new, h, p, columns, scratch, m)
            nfev += 3
        first_event = -1
        x_event = 2.0
        for e in range(N_EVENTS_MAX):
            if (
                crossing
                and EVENT_ARMED[gait, phase, e]
                and crossed(EVENT_DIRECTION[phase, e], g_old[e], g_new[e])
            ):
                x = _locate(any_phase, e, F, y, nx, t, h, p, g_old[e], g_new[e], work, g_work)
                if x < x_event:
                    x_event, first_event = x, e
        x_end = x_event if first_event >= 0 else 1.0
        if dt_out > 0.0 or (
            rec_count[0] < sample_times.size and sample_times[rec_count[0]] <= t + x_end * h
        ):
            _record(any_phase, t, h, x_end, samples, F, y, m_rec, work)
        if first_event >= 0:
            y_event = np.empty(n)
            dense_eval(F, y, x_event, y_event, n)
            return REACHED_EVENT, first_event, t + x_event * h, y_event, h, nfev
        t = t + h
        for i in range(n):
            y[i] = y_new[i]
            f[i] = f_new[i]
        for e in range(N_EVENTS_MAX):
            g_old[e] = g_new[e]
        h *= factor
    return HIT_STEP_LIMIT, no_event, t, y, h, nfev


@njit(**REFCOUNT_FREE)
def next_sample_time(samples, k):
    """The time (s) of the next row of ``samples`` (:data:`records.Samples`): k * dt_out on
    its grid, or else its next sorted time; NaN when its buffer is full or its times are
    done."""
    i = samples.count[0]
    if i >= samples.t.size:
        return np.nan
    if samples.dt_out > 0.0:
        return k * samples.dt_out
    if i < samples.times.size:
        return samples.times[i]
    return np.nan


@njit(**REFCOUNT_FREE)
def first_sample_index(samples, t):
    """The k of the first grid time k * dt_out after t (s), or 0 when ``samples`` lists its
    times: where a step from t starts its next_sample_time cursor."""
    return np.floor(t / samples.dt_out) + 1.0 if samples.dt_out > 0.0 else 0.0


@njit(**REFCOUNT_FREE)
def write_sample(samples, ts, phase, values, m):
    """Append the row (ts, phase, values[:m]) to ``samples`` (:data:`records.Samples`)."""
    i = samples.count[0]
    samples.t[i] = ts
    samples.phase[i] = phase
    for j in range(m):
        samples.y[i, j] = values[j]
    samples.count[0] += 1


@njit(**REFCOUNT_FREE)
def _record(phase, t, h, x_end, samples, F, y_old, m, work):
    """Append dense samples inside (t, t + x_end h] to ``samples`` (:data:`records.Samples`):
    at multiples of its dt_out > 0, or else at the next of its sorted ``times`` (row i holds
    times[i]; a time before t, e.g. 0 at the start, is taken on the first step).  A row holds
    the first m components of the augmented state."""
    k = first_sample_index(samples, t)
    while True:
        ts = next_sample_time(samples, k)
        if not (ts <= t + x_end * h):  # NaN: the buffer is full or the times are done
            break
        dense_eval(F, y_old, (ts - t) / h, work, m)
        write_sample(samples, ts, phase, work, m)
        k += 1.0
