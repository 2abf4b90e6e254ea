"""Limit-cycle shooting: find L1(0), theta1_dot(0) (with L1_dot(0) = 0) of a periodic gait.

Every function takes the gait kind ``gait`` (layout GAIT_WALK or GAIT_RUN): which half cycle
(hybrid.py) the residual runs; the unknowns, residual and strategy are the same for both.

Residual of the half-cycle map (docs/conventions.md), for unknowns u = (L, theta_dot) at the
upright start of limb 1 (layout ``U_*``, ``RES_*``):

    r = [L2(tf) - L,  theta2_dot(tf) - theta_dot,  L2_dot(tf),  (c2 - c1)/tf - v]

Four equations in two unknowns: energy conservation and the time-reversal symmetry of the
model make them consistent, so a limit cycle is a zero of r.  The one strategy
(:func:`solve_periodic`), per start in ranked order:

1. a Levenberg-Marquardt search at the coarse tolerance COARSE_RTOL, with the exact Jacobian
   of r from the variational equations (hybrid.py), decides cheaply whether a gait is near;
2. chord steps at the requested rtol with that Jacobian refine it: the first step is checked
   by the gait's final half cycle itself (sensitivities and samples), so a converged solve
   runs no extra half cycle; if that check fails, the steps are redone each checked by a
   residual-only run (and so are later starts' refinements);
3. if the chord steps do not contract, a full search at the requested rtol from the coarse
   answer decides.

The first start that converges wins, else the closest attempt is reported.  Every search
returns a :data:`Search` record; the solve a :data:`Solution`.  Work is bounded whatever the
input: each phase by the integrator's MAX_STEPS, each solve by MAX_SOLVE_RHS right-hand-side
evaluations (``work``, the budget left, is handed down to every half cycle); either ends with
the STEP_LIMIT outcome.

Compile time: calls pass ``np.int64(0)`` sensitivity columns and
``np.bool_(True)``, never the literals 0 and True: numba compiles a callee once more for every
literal argument it meets, which compiled the whole half cycle twice on a first run.  And the
shooter's stages are inlined (numba IR, :data:`FOLDED`) into the one entry point
:func:`solve_periodic`: numba links every compiled callee into its caller and optimises the
result again, so as ten separate functions each re-optimised the whole half cycle (2-4 s each).
Only :func:`levenberg_marquardt`, which three stages call, stays a function of its own: one
compiled copy costs less than three inlined ones.  First run 75 -> ~47 s measured, the same
speed and results to the last bit.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np
from numba import njit

from ..generated import layout as lay
from ..generated.limb import slack_length
from ..generated.single_support import ss_start_min_length
from ..generated.transitions import upright_start
from .hybrid import half_cycle
from .records import (
    N_EVENT_TIMES,
    Columns,
    HalfCycleOutputs,
    Problem,
    Samples,
    StartGrid,
    Tolerances,
    plain,
)

#: One search from one start: converged, u (N_UNKNOWNS,), |r|, iterations, failure (OK or the
#: outcome code of the last failed trial) and dr/du (N_RESIDUALS, N_UNKNOWNS) at u.
Search = namedtuple("Search", ["converged", "u", "r_norm", "iterations", "failure", "jac"])
#: One residual evaluation: the half cycle's outcome code, r (N_RESIDUALS,), dr/du
#: (N_RESIDUALS, N_UNKNOWNS; NaN without sensitivities), and that half cycle's summary, final
#: state and sensitivities.
Residual = namedtuple("Residual", ["outcome", "r", "jac", "summary", "x_final", "phi_final"])
#: A whole solve: the winning (or closest) search, the outcome and phase reached by the gait's
#: final half cycle (whose outputs are written into the caller's records) and
#: ``rhs_evaluations``, the whole solve's, every half cycle it ran.
Solution = namedtuple(
    "Solution",
    [
        "converged",
        "u",
        "r_norm",
        "iterations",
        "failure",
        "final_outcome",
        "final_phase",
        "rhs_evaluations",
    ],
)

#: Options of the shooter's stages: inlined into their caller (module docstring), so only
#: solve_periodic and levenberg_marquardt are compiled (and link the half cycle) on their own.
FOLDED = dict(cache=True, error_model="numpy", inline="always")

#: Levenberg-Marquardt: iterations before a search gives up (a converging search needs < 10).
MAX_ITERATIONS = 40
#: A search whose |r| has not fallen by STALL_FACTOR over STALL_WINDOW iterations while far
#: from tolerance (|r| > STALL_FAR * tol) stalled; so has one that has not fallen by
#: CREEP_FACTOR over as many iterations at |r| > CREEP_FAR * tol: it creeps along a bound of
#: the admissible starts (e.g. L -> L0) towards a minimum of |r| that is not a zero.  Measured
#: on the 50 x 50 benchmark map and five other planes: the same gait sets, ~45 % less time on
#: points without a gait than running all MAX_ITERATIONS.
STALL_WINDOW = 4
STALL_FACTOR = 0.5
STALL_FAR = 1e3
CREEP_FACTOR = 0.9
CREEP_FAR = 10.0
#: Largest step per iteration in (L in m, theta_dot in rad/s): about a tenth of the admissible
#: range of each, so that a step from a good start cannot jump over the gait's basin.
MAX_STEP = np.array([0.02, 0.3])
#: Initial Marquardt damping (relative to diag J^T J), its change on a rejected / accepted
#: trial, and its bounds: the classic choices (Marquardt 1963; Nocedal & Wright, ch. 10).
INITIAL_DAMPING = 1e-3
DAMPING_FACTOR = 10.0
MIN_DAMPING = 1e-12
MAX_DAMPING = 1e12
#: A trial step shorter than this (relative to |u|) is below rounding: the residual is at its
#: floor and the search stops there.
STEP_FLOOR = 1e-14

#: Coarse stage: find the gait (or give up) at this integration tolerance and |r| first; its
#: absolute tolerance is ATOL_PER_RTOL * its rtol (states are O(1) in SI units).
COARSE_RTOL = 1e-6
COARSE_TOL = 1e-5
ATOL_PER_RTOL = 1e-2
#: Chord steps tried before the refinement falls back to a full search; each must shrink |r|
#: by CHORD_CONTRACTION (the coarse Jacobian is accurate to ~COARSE_RTOL, so a step gains
#: several digits; one step is enough for every gait of the test suite and figures).
CHORD_ITERATIONS = 4
CHORD_CONTRACTION = 0.1
#: Work bound of one solve: right-hand-side evaluations over all its half cycles.  A gait of
#: Table 1 takes ~2 x 10^4, a search from all 420 starts without a gait 6 x 10^4 (2.5 x 10^5
#: for the stiffest leg allowed), at rtol 1e-10 or 1e-14 alike; past it the solve stops with
#: the STEP_LIMIT outcome.  An absurd input such as a speed of 1e300 m/s took 30 s and more:
#: every start ran each phase to MAX_STEPS at ~1 us per evaluation (sines of huge angles).
MAX_SOLVE_RHS = 5_000_000


@njit(**FOLDED)
def residual(u, problem, tolerances, ncol):
    """The Residual record for unknowns u of ``problem`` (a :data:`records.Problem`);
    ``ncol`` sensitivity columns (0: no Jacobian)."""
    x0 = np.empty(lay.N_SS)
    upright_start(u, x0)
    no_samples = Samples(
        0.0,
        np.empty(0),
        np.empty(0),
        np.empty((0, lay.N_DS)),
        np.empty(0, dtype=np.int64),
        np.zeros(1, dtype=np.int64),
    )
    out = HalfCycleOutputs(
        np.empty(lay.N_SUMMARY),
        np.empty(lay.N_SS),
        np.empty((lay.N_SS, ncol)),
        np.empty(ncol),
        np.empty((N_EVENT_TIMES, ncol)),
    )
    outcome, _ = half_cycle(
        x0,
        problem.p,
        problem.gait,
        tolerances,
        Columns(np.int64(ncol), np.empty(0, dtype=np.int64)),
        no_samples,
        out,
    )
    summary, x_final, phi_final, step_grad, time_grad = out
    jac = np.full((lay.N_RESIDUALS, lay.N_UNKNOWNS), np.nan)
    if outcome != lay.OUT_OK:
        return Residual(outcome, np.full(lay.N_RESIDUALS, np.nan), jac, summary, x_final, phi_final)
    r = residual_of_run(u, problem.speed, summary, x_final)
    residual_jacobian(
        summary, phi_final, step_grad, time_grad[lay.SUM_T_FINAL], min(ncol, lay.N_UNKNOWNS), jac
    )
    return Residual(outcome, r, jac, summary, x_final, phi_final)


@njit(**FOLDED)
def _spend(work, summary):
    """Take a half cycle's RHS evaluations off the solve's budget ``work`` (RHS evaluations
    left, (1,)); a half cycle refused at its start did none (NaN)."""
    used = summary[lay.SUM_RHS_EVALUATIONS]
    if np.isfinite(used):
        work[0] -= np.int64(used)


@njit(**FOLDED)
def _budgeted_residual(work, u, problem, tolerances, ncol):
    """:func:`residual` while the solve's budget ``work`` lasts, else the STEP_LIMIT outcome."""
    if work[0] <= 0:
        summary = np.full(lay.N_SUMMARY, np.nan)
        return Residual(
            lay.OUT_STEP_LIMIT,
            np.full(lay.N_RESIDUALS, np.nan),
            np.full((lay.N_RESIDUALS, lay.N_UNKNOWNS), np.nan),
            summary,
            np.full(lay.N_SS, np.nan),
            np.full((lay.N_SS, ncol), np.nan),
        )
    run = residual(u, problem, tolerances, ncol)
    _spend(work, run.summary)
    return run


@njit(cache=True, error_model="numpy")
def residual_jacobian(summary, phi_final, step_grad, t_final_grad, n_unknowns, jac):
    """dr/d(sensitivity column) into ``jac`` (N_RESIDUALS, up to ncol columns): a column
    c < ``n_unknowns`` is d/d(initial SS_L + c), the unknowns U_L and U_THETA_DOT (which r
    subtracts); later columns (parameters) enter r only through the half cycle."""
    tf = summary[lay.SUM_T_FINAL]
    step = summary[lay.SUM_STEP_LENGTH]
    for c in range(min(jac.shape[1], phi_final.shape[1])):
        own = c < n_unknowns
        jac[lay.RES_L, c] = phi_final[lay.SS_L, c] - (1.0 if own and c == lay.U_L else 0.0)
        jac[lay.RES_THETA_DOT, c] = phi_final[lay.SS_THETA_DOT, c] - (
            1.0 if own and c == lay.U_THETA_DOT else 0.0
        )
        jac[lay.RES_L_DOT, c] = phi_final[lay.SS_L_DOT, c]
        jac[lay.RES_SPEED, c] = (step_grad[c] * tf - step * t_final_grad[c]) / (tf * tf)


@njit(cache=True, error_model="numpy")
def residual_of_run(u, speed, summary, x_final):
    """r (N_RESIDUALS,) of a completed half cycle from the upright start of unknowns u."""
    r = np.empty(lay.N_RESIDUALS)
    r[lay.RES_L] = x_final[lay.SS_L] - u[lay.U_L]
    r[lay.RES_THETA_DOT] = x_final[lay.SS_THETA_DOT] - u[lay.U_THETA_DOT]
    r[lay.RES_L_DOT] = x_final[lay.SS_L_DOT]
    r[lay.RES_SPEED] = summary[lay.SUM_STEP_LENGTH] / summary[lay.SUM_T_FINAL] - speed
    return r


@njit(cache=True, error_model="numpy")
def _normal_equations(jac, r):
    """J^T J (2 x 2) and J^T r (2,), written out: no BLAS for a 4 x 2 product."""
    jtj = np.zeros((lay.N_UNKNOWNS, lay.N_UNKNOWNS))
    jtr = np.zeros(lay.N_UNKNOWNS)
    for i in range(lay.N_RESIDUALS):
        for a in range(lay.N_UNKNOWNS):
            jtr[a] += jac[i, a] * r[i]
            for b in range(lay.N_UNKNOWNS):
                jtj[a, b] += jac[i, a] * jac[i, b]
    return jtj, jtr


@njit(cache=True, error_model="numpy")
def _norm(r):
    return np.sqrt(np.sum(r * r))


@njit(cache=True, error_model="numpy")
def _gauss_newton_step(jac, r):
    """(J^T J)^-1 J^T r for the 4 x 2 Jacobian J."""
    jtj, jtr = _normal_equations(jac, r)
    det = jtj[0, 0] * jtj[1, 1] - jtj[0, 1] * jtj[0, 1]
    return (
        np.array([jtj[1, 1] * jtr[0] - jtj[0, 1] * jtr[1], jtj[0, 0] * jtr[1] - jtj[0, 1] * jtr[0]])
        / det
    )


@njit(cache=True, error_model="numpy")
def _stalled(history, iteration, r_norm, tol):
    """The stall and creep tests (STALL_WINDOW) on the |r| history of a search."""
    if iteration <= STALL_WINDOW:
        return False
    before = history[iteration - STALL_WINDOW]
    return (r_norm > STALL_FAR * tol and r_norm > STALL_FACTOR * before) or (
        r_norm > CREEP_FAR * tol and r_norm > CREEP_FACTOR * before
    )


@njit(cache=True, error_model="numpy")
def levenberg_marquardt(u0, problem, tolerances, tol, work):
    """Levenberg-Marquardt from u0 with the exact residual Jacobian, within the solve's
    budget ``work``; returns a Search."""
    u = u0.copy()
    outcome, r, jac, _, _, _ = _budgeted_residual(work, u, problem, tolerances, lay.N_UNKNOWNS)
    if outcome != lay.OUT_OK:
        return Search(False, u, np.inf, 0, outcome, jac)
    r_norm = _norm(r)
    damping = INITIAL_DAMPING
    last_failure = lay.OUT_OK
    history = np.full(MAX_ITERATIONS + 1, np.inf)
    for iteration in range(1, MAX_ITERATIONS + 1):
        history[iteration] = r_norm
        if r_norm < tol:
            return Search(True, u, r_norm, iteration - 1, lay.OUT_OK, jac)
        if _stalled(history, iteration, r_norm, tol):
            return Search(False, u, r_norm, iteration - 1, last_failure, jac)
        jtj, jtr = _normal_equations(jac, r)
        accepted = False
        while damping < MAX_DAMPING:
            a = jtj[0, 0] * (1.0 + damping)
            b = jtj[0, 1]
            d = jtj[1, 1] * (1.0 + damping)
            det = a * d - b * b
            step = np.array([-(d * jtr[0] - b * jtr[1]) / det, -(a * jtr[1] - b * jtr[0]) / det])
            scale = 1.0
            for k in range(lay.N_UNKNOWNS):
                if abs(step[k]) > MAX_STEP[k]:
                    scale = min(scale, MAX_STEP[k] / abs(step[k]))
            trial = u + scale * step
            t_outcome, t_r, t_jac, _, _, _ = _budgeted_residual(
                work, trial, problem, tolerances, lay.N_UNKNOWNS
            )
            if t_outcome == lay.OUT_OK and _norm(t_r) < r_norm:
                u, r, jac, r_norm = trial, t_r, t_jac, _norm(t_r)
                damping = max(damping / DAMPING_FACTOR, MIN_DAMPING)
                accepted = True
                break
            if t_outcome != lay.OUT_OK:
                last_failure = t_outcome
            elif _norm(step) * scale < STEP_FLOOR * (1.0 + _norm(u)):
                break  # no representable progress: the residual is at its floor
            damping *= DAMPING_FACTOR
        if not accepted:
            return Search(r_norm < tol, u, r_norm, iteration, last_failure, jac)
    return Search(r_norm < tol, u, r_norm, MAX_ITERATIONS, last_failure, jac)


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


@njit(**FOLDED)
def default_guesses(problem, tolerances, grid, work):
    """Starting points ranked by residual norm (failed starts last), with their outcomes.

    From the :data:`records.StartGrid` ``grid``: lengths L = L0 - compression * M g / K and
    L0 cos(Theta) + interval * (L0 - L0 cos(Theta)), rates theta_dot = rates * v / (L + R).
    Returns (guesses (n, 2), norms (n,), outcomes (n,)).
    """
    p, speed = problem.p, problem.speed
    compression, rates, interval = grid
    ranking = Tolerances(
        RANKING_RTOL, RANKING_RTOL * ATOL_PER_RTOL, tolerances.t_max, tolerances.method
    )
    L0 = slack_length(p)
    static = p[lay.P_M] * p[lay.P_G] / p[lay.P_K]
    lowest = ss_start_min_length(p)
    lengths = np.concatenate((L0 - compression * static, lowest + interval * (L0 - lowest)))
    n = lengths.size * rates.size
    guesses = np.empty((n, lay.N_UNKNOWNS))
    norms = np.empty(n)
    outcomes = np.empty(n, dtype=np.int64)
    k = 0
    for L in lengths:
        for rate in rates:
            u = guesses[k]
            u[lay.U_L] = L
            u[lay.U_THETA_DOT] = rate * speed / (L + p[lay.P_R])
            outcome, r, _, _, _, _ = _budgeted_residual(work, u, problem, ranking, np.int64(0))
            outcomes[k] = outcome
            norms[k] = _norm(r) if outcome == lay.OUT_OK else np.inf
            k += 1
    order = _stable_order(norms)
    return guesses[order], norms[order], outcomes[order]


@njit(**FOLDED)
def _stable_order(values):
    """Indices that sort ``values`` ascending, ties (and NaN, last) in their original order:
    np.argsort(values, kind="mergesort") by insertion, which for the few dozen starts is as
    quick and spares a first run compiling numba's generic merge sort (~1 s)."""
    order = np.empty(values.size, dtype=np.int64)
    for i in range(values.size):
        j = i
        while j > 0 and _after(values[order[j - 1]], values[i]):
            order[j] = order[j - 1]
            j -= 1
        order[j] = i
    return order


@njit(**FOLDED)
def _after(a, b):
    """a sorts strictly after b (NaN after every number, as numpy sorts)."""
    return a > b or (np.isnan(a) and not np.isnan(b))


@njit(cache=True, error_model="numpy")
def typical_failure(outcomes):
    """Most common failure among start outcomes, preferring a physical one to INVALID_START."""
    counts = np.zeros(lay.N_OUTCOMES, dtype=np.int64)
    for code in outcomes:
        counts[code] += 1
    counts[lay.OUT_OK] = 0
    if counts.sum() > counts[lay.OUT_INVALID_START]:
        counts[lay.OUT_INVALID_START] = 0
    return np.argmax(counts)


@njit(**FOLDED)
def _starts(problem, tolerances, guess, grid, max_starts, work):
    """Starts to shoot from: ``guess`` (L, theta_dot), or when it is NaN the ``max_starts`` best
    of the ranked default starts of ``grid``.  Returns (starts (n, 2), OK, or the starts'
    typical outcome when none of them simulates: then n = 0)."""
    if np.isfinite(guess[0]):
        return guess.reshape(1, lay.N_UNKNOWNS).copy(), lay.OUT_OK
    ranked, norms, outcomes = default_guesses(problem, tolerances, grid, work)
    n_finite = 0
    for norm in norms:
        n_finite += np.isfinite(norm)
    if n_finite == 0:
        return ranked[:0].copy(), typical_failure(outcomes)
    return ranked[: min(n_finite, max_starts)].copy(), lay.OUT_OK


@njit(**FOLDED)
def _final_half_cycle(u, problem, tolerances, samples, out, work):
    """The gait's half cycle with sensitivities (``out.phi_final``'s columns) and samples
    (every ``samples.dt_out`` s), written into ``samples`` and ``out`` while the solve's
    budget ``work`` lasts; returns (outcome, phase)."""
    x0 = np.empty(lay.N_SS)
    upright_start(u, x0)
    samples.count[0] = 0
    if work[0] <= 0:
        return lay.OUT_STEP_LIMIT, np.int64(0)
    columns = Columns(np.int64(out.phi_final.shape[1]), np.empty(0, dtype=np.int64))
    outcome, phase = half_cycle(x0, problem.p, problem.gait, tolerances, columns, samples, out)
    _spend(work, out.summary)
    return outcome, phase


@njit(**FOLDED)
def _chord_steps(u0, r0, jac, problem, tolerances, tol, work):
    """Chord steps from u0 (whose residual is r0) with the fixed Jacobian ``jac``, each checked
    by a residual-only half cycle.  Returns (converged, u, |r|, steps taken)."""
    u = u0.copy()
    r = r0
    previous = np.inf
    for steps in range(CHORD_ITERATIONS + 1):
        if steps > 0:
            outcome, r, _, _, _, _ = _budgeted_residual(work, u, problem, tolerances, np.int64(0))
            if outcome != lay.OUT_OK:
                return False, u, np.inf, steps
        r_norm = _norm(r)
        if not np.isfinite(r_norm):
            return False, u, np.inf, steps
        if r_norm < tol:
            return True, u, r_norm, steps
        if r_norm > CHORD_CONTRACTION * previous or steps == CHORD_ITERATIONS:
            return False, u, r_norm, steps
        previous = r_norm
        u = u - _gauss_newton_step(jac, r)
    return False, u, np.inf, CHORD_ITERATIONS


@njit(**FOLDED)
def _final_checked(search, problem, tolerances, tol, samples, out, work):
    """The gait's final half cycle (sensitivities, samples) at a search's answer, whose own
    residual is the one reported: a search converged on residual-only runs may miss ``tol``
    on the final run (it steps differently), so chord steps with the search's Jacobian refine
    it there.  Returns (Search with the final run's |r|, final outcome, final phase)."""
    u = search.u
    steps = 0
    while True:
        final, phase = _final_half_cycle(u, problem, tolerances, samples, out, work)
        if final != lay.OUT_OK:
            return search, final, phase
        r = residual_of_run(u, problem.speed, out.summary, out.x_final)
        r_norm = _norm(r)
        if r_norm < tol or steps == CHORD_ITERATIONS:
            converged = r_norm < tol
            failure = lay.OUT_OK if converged else lay.OUT_NOT_CONVERGED
            return (
                Search(converged, u, r_norm, search.iterations + steps, failure, search.jac),
                final,
                phase,
            )
        u = u - _gauss_newton_step(search.jac, r)
        steps += 1


@njit(**FOLDED)
def _refine(coarse, optimistic, problem, tolerances, tol, samples, out, work):
    """Stages 2 and 3 from a converged coarse Search.  ``optimistic``: the first chord step is
    checked by the gait's final half cycle itself (no extra run when it converges, as it does
    for nearly every gait); when that check fails, the chord steps are redone with each one
    checked by a residual-only run, then a full search at ``rtol`` decides, and later starts
    are refined that way from the outset.  Returns (Search, final outcome, final phase,
    optimistic for the next start)."""
    outcome, r0, _, _, _, _ = _budgeted_residual(work, coarse.u, problem, tolerances, np.int64(0))
    if optimistic and outcome == lay.OUT_OK:
        u = coarse.u - _gauss_newton_step(coarse.jac, r0)
        final, phase = _final_half_cycle(u, problem, tolerances, samples, out, work)
        if final == lay.OUT_OK:
            r_norm = _norm(residual_of_run(u, problem.speed, out.summary, out.x_final))
            if r_norm < tol:
                return (
                    Search(True, u, r_norm, coarse.iterations + 1, lay.OUT_OK, coarse.jac),
                    final,
                    phase,
                    True,
                )
    if outcome != lay.OUT_OK:
        r0 = np.full(lay.N_RESIDUALS, np.inf)
    converged, u, r_norm, steps = _chord_steps(
        coarse.u, r0, coarse.jac, problem, tolerances, tol, work
    )
    iterations = coarse.iterations + steps
    if converged:
        search = Search(True, u, r_norm, iterations, lay.OUT_OK, coarse.jac)
    else:
        full = levenberg_marquardt(coarse.u, problem, tolerances, tol, work)
        search = Search(
            full.converged,
            full.u,
            full.r_norm,
            iterations + full.iterations,
            full.failure,
            full.jac,
        )
        if not search.converged:
            return search, lay.OUT_OK, 0, False
    search, final, phase = _final_checked(search, problem, tolerances, tol, samples, out, work)
    return search, final, phase, False


@njit(**FOLDED)
def _search(start, optimistic, problem, tolerances, tol, samples, out, work):
    """All stages from one start; returns (Search, final outcome, final phase, optimistic)."""
    if tolerances.rtol < COARSE_RTOL and tol < COARSE_TOL:
        coarse_tolerances = Tolerances(
            COARSE_RTOL, COARSE_RTOL * ATOL_PER_RTOL, tolerances.t_max, tolerances.method
        )
        coarse = levenberg_marquardt(start, problem, coarse_tolerances, COARSE_TOL, work)
        if not coarse.converged:
            return coarse, lay.OUT_OK, 0, optimistic
        return _refine(coarse, optimistic, problem, tolerances, tol, samples, out, work)
    search = levenberg_marquardt(start, problem, tolerances, tol, work)
    if not search.converged:
        return search, lay.OUT_OK, 0, optimistic
    search, final, phase = _final_checked(search, problem, tolerances, tol, samples, out, work)
    return search, final, phase, optimistic


@njit(cache=True, error_model="numpy")
def solve_periodic(problem, tolerances, tol, guess, grid, max_starts, samples, out):
    """The shooter (module docstring) in one compiled call: the gait of ``problem`` (a
    :data:`records.Problem`) to |r| < ``tol`` with its half cycles integrated to
    ``tolerances``, from ``guess`` (L, theta_dot), or when it is NaN from the ``max_starts``
    best ranked starts of ``grid`` (:data:`records.StartGrid`); the gait's final half cycle
    (sensitivity columns: out.phi_final's, samples every ``samples.dt_out`` s) is written into
    ``samples`` and ``out`` (:data:`records.HalfCycleOutputs`) as by :func:`hybrid.half_cycle`.

    Returns a Solution.  ``failure``: OK; STEP_LIMIT when the solve used up its budget
    (MAX_SOLVE_RHS) without a gait; the starts' typical outcome when no start simulates; the
    closest search's last failed trial when its |r| is infinite; or NOT_CONVERGED.
    """
    work = np.full(1, MAX_SOLVE_RHS, dtype=np.int64)
    starts, failure = _starts(problem, tolerances, guess, grid, max_starts, work)
    if failure != lay.OUT_OK:
        failure = lay.OUT_STEP_LIMIT if work[0] <= 0 else failure
        return Solution(
            False,
            np.full(lay.N_UNKNOWNS, np.nan),
            np.inf,
            0,
            failure,
            lay.OUT_OK,
            0,
            MAX_SOLVE_RHS - work[0],
        )
    closest = Search(
        False,
        starts[0].copy(),
        np.inf,
        0,
        lay.OUT_OK,
        np.full((lay.N_RESIDUALS, lay.N_UNKNOWNS), np.nan),
    )
    optimistic = np.bool_(True)  # not the literal True (module docstring)
    for k in range(starts.shape[0]):
        search, outcome, phase, optimistic = _search(
            starts[k], optimistic, problem, tolerances, tol, samples, out, work
        )
        if search.converged:
            return Solution(
                True,
                search.u,
                search.r_norm,
                search.iterations,
                lay.OUT_OK,
                outcome,
                phase,
                MAX_SOLVE_RHS - work[0],
            )
        if k == 0 or search.r_norm < closest.r_norm:
            closest = search
        if work[0] <= 0:
            break
    failure = closest.failure if not np.isfinite(closest.r_norm) else lay.OUT_NOT_CONVERGED
    failure = lay.OUT_STEP_LIMIT if work[0] <= 0 else failure
    return Solution(
        False,
        closest.u,
        closest.r_norm,
        closest.iterations,
        failure,
        lay.OUT_OK,
        0,
        MAX_SOLVE_RHS - work[0],
    )


@njit(cache=True, error_model="numpy")
def _solve_periodic_of_tuples(problem, tolerances, tol, guess, grid, max_starts, samples, out):
    """:func:`solve_periodic` with its records given as plain tuples (run_solve_periodic)."""
    return solve_periodic(
        Problem(*problem),
        Tolerances(*tolerances),
        tol,
        guess,
        StartGrid(*grid),
        max_starts,
        Samples(*samples),
        HalfCycleOutputs(*out),
    )


def run_solve_periodic(problem, tolerances, tol, guess, grid, max_starts, samples, out):
    """:func:`solve_periodic` called from Python (its records passed on as plain tuples,
    records.plain)."""
    problem, tolerances, grid, samples, out = plain(problem, tolerances, grid, samples, out)
    return _solve_periodic_of_tuples(
        problem, tolerances, tol, guess, grid, max_starts, samples, out
    )
