"""Limit-cycle shooting: find L1(0), theta1_dot(0) (with L1_dot(0) = 0) of a periodic gait.

Residual of the half-cycle map (CONVENTIONS.md), for unknowns u = (L, theta_dot) at the
upright start of limb 1:

    r = [L2(tf) - L,  theta2_dot(tf) - theta_dot,  L2_dot(tf),  (c2 - c1)/tf - v]

Four equations in two unknowns: energy conservation and the time-reversal symmetry of the
model make them consistent, so a limit cycle is a zero of r.  Levenberg-Marquardt runs in
compiled code with the exact Jacobian of r from the variational equations (hybrid.py).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..generated import layout as lay
from .hybrid import N_SUMMARY, STEP_LENGTH, T_FINAL, _INVALID_START, _OK, half_cycle
from .outcomes import Outcome

N_OUTCOMES = len(Outcome)
_NOT_CONVERGED = int(Outcome.NOT_CONVERGED)
N_RESIDUALS = 4
N_UNKNOWNS = 2
MAX_ITERATIONS = 40
#: A search whose residual has not halved over this many iterations, far from tolerance
#: (|r| > 1e3 tol), stalled; so has one whose residual has not dropped by CREEP_FACTOR over
#: as many iterations at |r| > 10 tol (it creeps along a bound of the admissible starts,
#: e.g. L -> L0, towards a minimum of |r| that is not a zero).
STALL_WINDOW = 4
CREEP_FACTOR = 0.9
#: Largest Newton step allowed per iteration: (m, rad/s).
MAX_STEP = np.array([0.02, 0.3])


@njit(cache=True, error_model="numpy")
def residual(u, p, speed, rtol, atol, t_max, ncol):
    """(outcome, r (4,), dr/du (4, 2), summary, x_final, phi_final) for unknowns u."""
    x0 = np.array([0.0, u[0], u[1], 0.0])
    rec_t = np.empty(0)
    rec_y = np.empty((0, 6))
    rec_phase = np.empty(0, dtype=np.int64)
    rec_count = np.zeros(1, dtype=np.int64)
    summary = np.empty(N_SUMMARY)
    x_final = np.empty(lay.N_SS)
    phi_final = np.empty((lay.N_SS, ncol))
    step_grad = np.empty(ncol)
    t_final_grad = np.empty(ncol)
    outcome, _ = half_cycle(x0, p, rtol, atol, t_max, ncol, 0.0, rec_t, rec_y, rec_phase,
                            rec_count, summary, x_final, phi_final, step_grad, t_final_grad)
    jac = np.full((N_RESIDUALS, N_UNKNOWNS), np.nan)
    if outcome != _OK:
        return outcome, np.full(N_RESIDUALS, np.nan), jac, summary, x_final, phi_final
    r = residual_of_run(u, speed, summary, x_final)
    tf = summary[T_FINAL]
    step = summary[STEP_LENGTH]
    for c in range(min(ncol, N_UNKNOWNS)):
        jac[0, c] = phi_final[lay.SS_L, c] - (1.0 if c == 0 else 0.0)
        jac[1, c] = phi_final[lay.SS_THETA_DOT, c] - (1.0 if c == 1 else 0.0)
        jac[2, c] = phi_final[lay.SS_L_DOT, c]
        jac[3, c] = (step_grad[c] * tf - step * t_final_grad[c]) / (tf * tf)
    return outcome, r, jac, summary, x_final, phi_final


@njit(cache=True, error_model="numpy")
def residual_of_run(u, speed, summary, x_final):
    """r (4,) of a completed half cycle from the upright start (0, u[0], u[1], 0)."""
    return np.array([x_final[lay.SS_L] - u[0], x_final[lay.SS_THETA_DOT] - u[1],
                     x_final[lay.SS_L_DOT], summary[STEP_LENGTH] / summary[T_FINAL] - speed])


@njit(cache=True, error_model="numpy")
def _normal_equations(jac, r):
    """J^T J (2 x 2) and J^T r (2,), written out: no BLAS for a 4 x 2 product."""
    jtj = np.zeros((N_UNKNOWNS, N_UNKNOWNS))
    jtr = np.zeros(N_UNKNOWNS)
    for i in range(N_RESIDUALS):
        for a in range(N_UNKNOWNS):
            jtr[a] += jac[i, a] * r[i]
            for b in range(N_UNKNOWNS):
                jtj[a, b] += jac[i, a] * jac[i, b]
    return jtj, jtr


@njit(cache=True, error_model="numpy")
def _norm(r):
    return np.sqrt(np.sum(r * r))


#: Coarse stage of the shooter: find the gait (or give up) at this tolerance first.
COARSE_RTOL = 1e-6
COARSE_TOL = 1e-5


@njit(cache=True, error_model="numpy")
def shoot(u0, p, speed, rtol, atol, t_max, tol):
    """Find a zero of the residual from u0: a coarse search at COARSE_RTOL decides whether there
    is a gait nearby (cheaply), then the requested rtol refines it to ``tol``: first by chord
    steps with the coarse search's Jacobian (residuals only, no variational equations), and by a
    full search if they do not converge.

    Returns (converged, u, |r|, iterations, outcome of the last failed trial or OK).
    """
    iterations = 0
    if rtol < COARSE_RTOL and tol < COARSE_TOL:
        found, u0, r_norm, iterations, failure, jac = levenberg_marquardt(
            u0, p, speed, COARSE_RTOL, COARSE_RTOL * 1e-2, t_max, COARSE_TOL)
        if not found:
            return False, u0, r_norm, iterations, failure
        converged, u, r_norm, more = chord_refine(u0, jac, p, speed, rtol, atol, t_max, tol)
        iterations += more
        if converged:
            return True, u, r_norm, iterations, _OK
    converged, u, r_norm, more, failure, _ = levenberg_marquardt(u0, p, speed, rtol, atol, t_max,
                                                                 tol)
    return converged, u, r_norm, iterations + more, failure


#: Chord steps tried before the refinement falls back to a full search; each must shrink |r|
#: by CHORD_CONTRACTION (the coarse Jacobian is accurate to ~COARSE_RTOL, so a step gains
#: several digits).
CHORD_ITERATIONS = 4
CHORD_CONTRACTION = 0.1


@njit(cache=True, error_model="numpy")
def chord_refine(u0, jac, p, speed, rtol, atol, t_max, tol):
    """Gauss-Newton steps with a fixed Jacobian ``jac`` from u0 (residual evaluations only).

    Returns (converged, u, |r|, steps taken).
    """
    u = u0.copy()
    previous = np.inf
    for steps in range(CHORD_ITERATIONS + 1):
        outcome, r, _, _, _, _ = residual(u, p, speed, rtol, atol, t_max, 0)
        if outcome != _OK:
            return False, u, np.inf, steps
        r_norm = _norm(r)
        if r_norm < tol:
            return True, u, r_norm, steps
        if r_norm > CHORD_CONTRACTION * previous or steps == CHORD_ITERATIONS:
            return False, u, r_norm, steps
        previous = r_norm
        u = u - _gauss_newton_step(jac, r)
    return False, u, np.inf, CHORD_ITERATIONS


@njit(cache=True, error_model="numpy")
def _gauss_newton_step(jac, r):
    """(J^T J)^-1 J^T r for the 4 x 2 Jacobian J."""
    jtj, jtr = _normal_equations(jac, r)
    det = jtj[0, 0] * jtj[1, 1] - jtj[0, 1] * jtj[0, 1]
    return np.array([jtj[1, 1] * jtr[0] - jtj[0, 1] * jtr[1],
                     jtj[0, 0] * jtr[1] - jtj[0, 1] * jtr[0]]) / det


@njit(cache=True, error_model="numpy")
def levenberg_marquardt(u0, p, speed, rtol, atol, t_max, tol):
    """Levenberg-Marquardt from u0 with the exact residual Jacobian.

    Returns (converged, u, |r|, iterations, outcome of the last failed trial or OK, dr/du).
    """
    u = u0.copy()
    outcome, r, jac, _, _, _ = residual(u, p, speed, rtol, atol, t_max, N_UNKNOWNS)
    if outcome != _OK:
        return False, u, np.inf, 0, outcome, jac
    r_norm = _norm(r)
    damping = 1e-3
    last_failure = _OK
    history = np.full(MAX_ITERATIONS + 1, np.inf)
    for iteration in range(1, MAX_ITERATIONS + 1):
        history[iteration] = r_norm
        if r_norm < tol:
            return True, u, r_norm, iteration - 1, _OK, jac
        if iteration > STALL_WINDOW and (
                (r_norm > 1e3 * tol and r_norm > 0.5 * history[iteration - STALL_WINDOW]) or
                (r_norm > 10.0 * tol and r_norm > CREEP_FACTOR * history[iteration - STALL_WINDOW])):
            return False, u, r_norm, iteration - 1, last_failure, jac
        jtj, jtr = _normal_equations(jac, r)
        accepted = False
        while damping < 1e12:
            a = jtj[0, 0] * (1.0 + damping)
            b = jtj[0, 1]
            d = jtj[1, 1] * (1.0 + damping)
            det = a * d - b * b
            step = np.array([-(d * jtr[0] - b * jtr[1]) / det, -(a * jtr[1] - b * jtr[0]) / det])
            scale = 1.0
            for k in range(N_UNKNOWNS):
                if abs(step[k]) > MAX_STEP[k]:
                    scale = min(scale, MAX_STEP[k] / abs(step[k]))
            trial = u + scale * step
            t_outcome, t_r, t_jac, _, _, _ = residual(trial, p, speed, rtol, atol, t_max, N_UNKNOWNS)
            if t_outcome == _OK and _norm(t_r) < r_norm:
                u, r, jac, r_norm = trial, t_r, t_jac, _norm(t_r)
                damping = max(damping / 10.0, 1e-12)
                accepted = True
                break
            if t_outcome != _OK:
                last_failure = t_outcome
            elif _norm(step) * scale < 1e-14 * (1.0 + _norm(u)):
                break  # no representable progress: the residual is at its floor
            damping *= 10.0
        if not accepted:
            return r_norm < tol, u, r_norm, iteration, last_failure, jac
    return r_norm < tol, u, r_norm, MAX_ITERATIONS, last_failure, jac


#: Default starting grid, as multiples of the static compression M g / K and of v / (L0 + R) ...
GUESS_COMPRESSION = np.array([1.0, 0.7, 1.3, 0.5, 1.7, 0.35, 2.2, 3.0, 0.2, 0.1])
GUESS_RATE = np.array([1.0, 0.9, 1.1, 0.8, 1.2, 0.7])
#: ... plus starts spread over the admissible interval L0 cos(Theta) < L < L0.
GUESS_INTERVAL = np.array([0.1, 0.3, 0.5, 0.7, 0.9, 0.95, 0.98])
#: A coarser grid for sweeps, where most points are warm-started from a neighbour instead.
COARSE_COMPRESSION = np.array([1.0, 0.5, 2.0, 0.2])
COARSE_RATE = np.array([1.0, 0.9, 1.1])
COARSE_INTERVAL = np.array([0.5, 0.9, 0.98])
#: Starts are ranked by their residual at this (looser) integration tolerance.
RANKING_RTOL = 1e-6


@njit(cache=True, error_model="numpy")
def default_guesses(p, speed, t_max, compression, rates, interval):
    """Starting points ranked by residual norm (failed starts last), with their outcomes.

    Lengths L = L0 - compression * M g / K and L0 cos(Theta) + interval * (L0 - L0 cos(Theta)),
    rates theta_dot = rates * v / (L + R).  Returns (guesses (n, 2), norms (n,), outcomes (n,)).
    """
    L0 = p[lay.P_H] - p[lay.P_R]
    static = p[lay.P_M] * p[lay.P_G] / p[lay.P_K]
    lowest = L0 * np.cos(p[lay.P_THETA])
    lengths = np.concatenate((L0 - compression * static, lowest + interval * (L0 - lowest)))
    n = lengths.size * rates.size
    guesses = np.empty((n, N_UNKNOWNS))
    norms = np.empty(n)
    outcomes = np.empty(n, dtype=np.int64)
    k = 0
    for L in lengths:
        for rate in rates:
            u = np.array([L, rate * speed / (L + p[lay.P_R])])
            outcome, r, _, _, _, _ = residual(u, p, speed, RANKING_RTOL, RANKING_RTOL * 1e-2,
                                              t_max, 0)
            guesses[k] = u
            outcomes[k] = outcome
            norms[k] = _norm(r) if outcome == _OK else np.inf
            k += 1
    order = np.argsort(norms, kind="mergesort")
    return guesses[order], norms[order], outcomes[order]


@njit(cache=True, error_model="numpy")
def typical_failure(outcomes):
    """Most common failure among start outcomes, preferring a physical one to INVALID_START."""
    counts = np.zeros(N_OUTCOMES, dtype=np.int64)
    for code in outcomes:
        counts[code] += 1
    counts[_OK] = 0
    if counts.sum() > counts[_INVALID_START]:
        counts[_INVALID_START] = 0
    return np.argmax(counts)


@njit(cache=True, error_model="numpy")
def _starts(p, speed, t_max, guess, compression, rates, interval, max_starts):
    """Starts to shoot from: ``guess`` (L, theta_dot), or when it is NaN the ``max_starts`` best
    of the ranked default starts.  Returns (starts (n, 2), OK, or the starts' typical outcome
    when none of them simulates: then n = 0)."""
    if np.isfinite(guess[0]):
        return guess.reshape(1, N_UNKNOWNS).copy(), _OK
    ranked, norms, outcomes = default_guesses(p, speed, t_max, compression, rates, interval)
    n_finite = 0
    for norm in norms:
        n_finite += np.isfinite(norm)
    if n_finite == 0:
        return ranked[:0].copy(), typical_failure(outcomes)
    return ranked[:min(n_finite, max_starts)].copy(), _OK


@njit(cache=True, error_model="numpy")
def _no_gait(closest):
    """Report of the closest failed search: a start that could not be simulated says why,
    a stalled search says NOT_CONVERGED."""
    converged, u, r_norm, iterations, failure = closest
    return False, u, r_norm, iterations, failure if not np.isfinite(r_norm) else _NOT_CONVERGED


@njit(cache=True, error_model="numpy")
def find_limit_cycle(p, speed, rtol, atol, t_max, tol, guess, compression, rates, interval,
                     max_starts):
    """Shoot from ``guess`` (L, theta_dot) or, when it is NaN, from the ``max_starts`` best of
    the ranked default starts; the first converged search wins, else the closest one.

    Returns (converged, u, |r|, iterations, failure: OK, the starts' typical outcome when no
    start simulates, the failed search's last outcome when its |r| is infinite, or
    NOT_CONVERGED).
    """
    starts, failure = _starts(p, speed, t_max, guess, compression, rates, interval, max_starts)
    if failure != _OK:
        return False, np.full(N_UNKNOWNS, np.nan), np.inf, 0, failure
    closest = (False, starts[0].copy(), np.inf, 0, _OK)
    for k in range(starts.shape[0]):
        attempt = shoot(starts[k], p, speed, rtol, atol, t_max, tol)
        if attempt[0]:
            return attempt
        if k == 0 or attempt[2] < closest[2]:
            closest = attempt
    return _no_gait(closest)


@njit(cache=True, error_model="numpy")
def solve_periodic(p, speed, rtol, atol, t_max, tol, guess, compression, rates, interval,
                   max_starts, dt_out, rec_t, rec_y, rec_phase, rec_count, summary, x_final,
                   phi_final):
    """find_limit_cycle, then the gait's half cycle with sensitivities (ncol = phi_final's
    columns) and samples, in one compiled call (one cached library loads for a whole solve).

    Fast path (it is what find_limit_cycle does, minus one half cycle): the coarse searches
    over the starts; from the first that converges, one chord step at ``rtol``, and the final
    half cycle itself checks |r| < tol.  If that check fails, find_limit_cycle repeats the
    whole search with every refinement checked, so the answer is the same as its own.

    Returns (converged, u, |r|, iterations, failure, final half-cycle outcome, phase reached);
    the half-cycle outputs are written as by :func:`hybrid.half_cycle`.
    """
    ncol = phi_final.shape[1]
    if rtol < COARSE_RTOL and tol < COARSE_TOL:
        starts, failure = _starts(p, speed, t_max, guess, compression, rates, interval,
                                  max_starts)
        if failure != _OK:
            return False, np.full(N_UNKNOWNS, np.nan), np.inf, 0, failure, _OK, 0
        closest = (False, starts[0].copy(), np.inf, 0, _OK)
        found = False
        for k in range(starts.shape[0]):
            found, u, r_norm, iterations, failure, jac = levenberg_marquardt(
                starts[k], p, speed, COARSE_RTOL, COARSE_RTOL * 1e-2, t_max, COARSE_TOL)
            if found:
                outcome, r, _, _, _, _ = residual(u, p, speed, rtol, atol, t_max, 0)
                if outcome == _OK:
                    u = u - _gauss_newton_step(jac, r)
                    outcome, phase = _final_half_cycle(u, p, rtol, atol, t_max, ncol, dt_out,
                                                       rec_t, rec_y, rec_phase, rec_count,
                                                       summary, x_final, phi_final)
                    if outcome == _OK:
                        r_norm = _norm(residual_of_run(u, speed, summary, x_final))
                        if r_norm < tol:
                            return True, u, r_norm, iterations + 1, _OK, outcome, phase
                break       # not refined this way: the checked search below decides
            if k == 0 or r_norm < closest[2]:
                closest = (found, u, r_norm, iterations, failure)
        if not found:
            converged, u, r_norm, iterations, failure = _no_gait(closest)
            return converged, u, r_norm, iterations, failure, _OK, 0
    converged, u, r_norm, iterations, failure = find_limit_cycle(
        p, speed, rtol, atol, t_max, tol, guess, compression, rates, interval, max_starts)
    if not converged:
        return converged, u, r_norm, iterations, failure, _OK, 0
    rec_count[0] = 0
    outcome, phase = _final_half_cycle(u, p, rtol, atol, t_max, ncol, dt_out, rec_t, rec_y,
                                       rec_phase, rec_count, summary, x_final, phi_final)
    return converged, u, r_norm, iterations, failure, outcome, phase


@njit(cache=True, error_model="numpy")
def _final_half_cycle(u, p, rtol, atol, t_max, ncol, dt_out, rec_t, rec_y, rec_phase,
                      rec_count, summary, x_final, phi_final):
    x0 = np.array([0.0, u[0], u[1], 0.0])
    return half_cycle(x0, p, rtol, atol, t_max, ncol, dt_out, rec_t, rec_y, rec_phase,
                      rec_count, summary, x_final, phi_final, np.empty(ncol), np.empty(ncol))
