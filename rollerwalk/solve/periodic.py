"""Python API: simulate a half cycle, solve for the periodic gait, follow it by continuation.

>>> from rollerwalk import ModelParameters, solve
>>> gait = solve(ModelParameters(radius=0.3, stiffness=22000, angle=25.25), speed=1.35)
>>> round(gait.step_length, 2), round(gait.cadence, 2)
(0.7, 1.92)
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ..core.hybrid import NCOL_FULL, run_half_cycle
from ..core.outcomes import Outcome
from ..core.phases import PHASE_NAMES
from ..core.records import (
    columns,
    half_cycle_outputs,
    problem,
    samples_every,
    start_grid,
)
from ..core.samples import run_evaluate_samples
from ..core.shooting import (
    ATOL_PER_RTOL,
    COARSE_COMPRESSION,
    COARSE_INTERVAL,
    COARSE_RATE,
    GUESS_COMPRESSION,
    GUESS_INTERVAL,
    GUESS_RATE,
    run_solve_periodic,
)
from ..generated import layout as lay
from ..model.parameters import (
    ModelParameters,
    ParameterError,
    check_count,
    check_number,
    check_params,
    check_rtol,
    check_sampling,
    check_speed,
)
from .actuated import START_SPEED_FACTORS, actuator_to_solve, solve_near, solve_square
from .integration import accepts_integrator, phase_tolerances
from .records import Gait, HalfCycle, gait_code
from .stability import floquet_multipliers
from .trajectory import Trajectory

#: Longest half cycle simulated before giving up (s).
T_MAX = 10.0
#: Shooter convergence: Euclidean norm of the residual (mixed SI units: m, rad/s, m/s).
RESIDUAL_TOL = 1e-9
#: How many ranked default starts the shooter tries before reporting no limit cycle.
MAX_STARTS = 12
#: Most straight-line steps of a :func:`continuation` (each one a warm-started solve).
MAX_STEPS = 10_000


@accepts_integrator
def simulate(
    params: ModelParameters,
    L: float,
    theta_dot: float,
    L_dot: float = 0.0,
    *,
    rtol: float = 1e-10,
    dt_out: float = 1e-3,
    t_max: float = T_MAX,
    variational: bool = False,
    gait: str = "walk",
) -> HalfCycle:
    """Simulate one half cycle of ``gait`` ("walk" or "run"); sample the trajectory every
    ``dt_out`` s (0: no samples).

    ``variational=True`` also integrates the sensitivities of the final state to the initial
    (L, theta_dot, L_dot) (``HalfCycle.sensitivity``, the Floquet analysis input).
    ``integrator``: "dop853" (the default) or "taylor" (solve/integration.py)."""
    rtol = check_rtol(rtol)
    code = gait_code(gait)
    t_max, dt_out = check_sampling(t_max, dt_out)
    p = check_params(params).to_array()
    x0 = np.zeros(lay.N_SS)  # upright: theta = 0
    x0[lay.SS_L] = check_number(L, "L", "m")
    x0[lay.SS_THETA_DOT] = check_number(theta_dot, "theta_dot", "rad/s")
    x0[lay.SS_L_DOT] = check_number(L_dot, "L_dot", "m/s")
    if not isinstance(variational, (bool, np.bool_)):
        raise ParameterError(f"variational must be True or False, got {variational!r}")
    ncol = NCOL_FULL if variational else 0
    run = _Buffers(dt_out, t_max, ncol)
    outcome, phase = run_half_cycle(
        x0,
        p,
        code,
        phase_tolerances(rtol, rtol * ATOL_PER_RTOL, t_max),
        columns(ncol),
        run.samples,
        run.out,
    )
    return run.half_cycle(params, p, x0[lay.SS_L :], gait, outcome, phase)


class _Buffers:
    """The records a compiled half cycle writes into (its samples every ``dt_out`` s up to
    ``t_max``, and its outputs with ``ncol`` sensitivity columns), and the
    :class:`HalfCycle` they describe."""

    def __init__(self, dt_out: float, t_max: float, ncol: int):
        capacity = int(t_max / dt_out) + 16 if dt_out > 0 else 0
        self.samples = samples_every(dt_out, capacity)
        self.out = half_cycle_outputs(ncol)

    def half_cycle(self, params, p, initial_state, kind, outcome, phase) -> HalfCycle:
        summary = self.out.summary
        trajectory = None
        if self.samples.dt_out > 0:
            step = summary[lay.SUM_STEP_LENGTH]
            step = step if np.isfinite(step) else 0.0
            trajectory = Trajectory(run_evaluate_samples(self.samples, p, step), params.body_weight)
        evaluations = summary[lay.SUM_RHS_EVALUATIONS]
        return HalfCycle(
            params,
            tuple(float(v) for v in initial_state),
            kind,
            Outcome(outcome),
            PHASE_NAMES[phase],
            float(summary[lay.SUM_T_TOUCHDOWN]),
            float(summary[lay.SUM_T_LIFTOFF]),
            float(summary[lay.SUM_T_FINAL]),
            float(summary[lay.SUM_STEP_LENGTH]),
            float(summary[lay.SUM_THETA1_LIFTOFF]),
            self.out.x_final,
            int(evaluations) if np.isfinite(evaluations) else 0,
            trajectory,
            self.out.phi_final if self.out.phi_final.shape[1] else None,
        )


@accepts_integrator
def solve(
    params: ModelParameters,
    speed: float,
    *,
    rtol: float = 1e-10,
    guess: tuple[float, float] | None = None,
    dt_out: float = 1e-3,
    max_starts: int = MAX_STARTS,
    coarse: bool = False,
    gait: str = "walk",
    solve_for: str | None = None,
) -> Gait:
    """Find the symmetric period-one gait of ``params`` at mean ``speed`` (m/s).

    The damped, actuated leg (``params.damping``, ``hip_torque``, ``push_off``) conserves no
    energy: ``solve_for`` ("hip-torque" or "push-off") names the actuator solved for the
    speed, its value in ``params`` left at 0 (solve/actuated.py; ``Gait.params`` holds the
    solved value).

    ``gait``: "walk" (double support, the paper's), "run" (flight), or "any" (the walk where
    one is found, else the run; with neither, the closer attempt).  ``guess`` = (L1(0) in m,
    theta1_dot(0) in rad/s; with ``solve_for``, a nearby solution's (L, theta_dot, L_dot,
    actuator) may be given instead, from which Newton starts); by default the ``max_starts``
    best of a ranked grid of starts are tried (``coarse``: a smaller grid, for sweeps that
    mostly warm-start).  ``dt_out`` is the trajectory sampling interval (s).  ``integrator``:
    "dop853" (the default) or "taylor" (solve/integration.py).
    Never raises for a missing limit cycle: see ``Gait.converged`` and ``failure``.
    """
    if gait == "any":
        options = dict(
            rtol=rtol, guess=guess, dt_out=dt_out, max_starts=max_starts, solve_for=solve_for
        )
        walk = solve(params, speed, coarse=coarse, gait="walk", **options)
        if walk.converged:
            return walk
        run = solve(params, speed, coarse=coarse, gait="run", **options)
        if run.converged or run.residual_norm < walk.residual_norm:
            return run
        return walk
    gait_code(gait)  # the kind is checked first
    speed = check_speed(speed, check_params(params))
    rtol = check_rtol(rtol)
    check_sampling(T_MAX, dt_out)
    grid = (
        (COARSE_COMPRESSION, COARSE_RATE, COARSE_INTERVAL)
        if coarse
        else (GUESS_COMPRESSION, GUESS_RATE, GUESS_INTERVAL)
    )
    max_starts = check_count(max_starts, "max_starts", 1, math.prod(len(a) for a in grid))
    if solve_for is not None or params.variant == "damped_actuated":
        return _solve_actuated(params, speed, solve_for, rtol, guess, dt_out, max_starts, gait)
    return _solve_passive(params, speed, gait, rtol, guess, dt_out, max_starts, grid)


def _solve_passive(params, speed, gait, rtol, guess, dt_out, max_starts, grid) -> Gait:
    """The paper's (conservative) gait of kind ``gait`` by the compiled shooter
    (core/shooting.py), from ``guess`` or the ranked start ``grid``."""
    code = gait_code(gait)
    p = params.to_array()
    start = np.full(2, np.nan) if guess is None else _check_guess(guess)
    run = _Buffers(dt_out, T_MAX, NCOL_FULL)
    solution = run_solve_periodic(
        problem(p, code, speed),
        phase_tolerances(rtol, rtol * ATOL_PER_RTOL, T_MAX),
        RESIDUAL_TOL,
        start,
        start_grid(*grid),
        max_starts,
        run.samples,
        run.out,
    )
    u = solution.u
    converged, failure = solution.converged, solution.failure
    if converged and solution.final_outcome != Outcome.OK:
        # the search converged on residuals alone, but the final run with sensitivities
        # ended otherwise: a gait grazing a guard (e.g. the spring just reaching slack length)
        converged, failure = False, solution.final_outcome
    if not converged:
        return Gait(
            params,
            speed,
            False,
            Outcome(int(failure)),
            float(u[lay.U_L]),
            float(u[lay.U_THETA_DOT]),
            float(solution.r_norm),
            int(solution.iterations),
            kind=gait,
        )
    half = run.half_cycle(
        params,
        p,
        (u[lay.U_L], u[lay.U_THETA_DOT], 0.0),
        gait,
        solution.final_outcome,
        solution.final_phase,
    )
    return Gait(
        params,
        speed,
        True,
        None,
        float(u[lay.U_L]),
        float(u[lay.U_THETA_DOT]),
        float(solution.r_norm),
        int(solution.iterations),
        half,
        floquet_multipliers(half.sensitivity),
        kind=gait,
    )


def _solve_actuated(params, speed, solve_for, rtol, guess, dt_out, max_starts, gait) -> Gait:
    """The damped, actuated leg's gait by the square shooter (solve/actuated.py), started from
    the paper's gait at the same (R, K, Theta, speed)."""
    field_name = actuator_to_solve(params, solve_for)
    if getattr(params, field_name) != 0.0:
        raise ParameterError(
            f"{field_name} is solved for (solve_for={solve_for!r}): leave it unset, got "
            f"{getattr(params, field_name)!r}"
        )
    if guess is not None and np.size(guess) == 4:  # a nearby solution: Newton from it
        found = solve_near(
            params, speed, field_name, _check_guess(guess, 4), gait=gait_code(gait), rtol=rtol
        )
        if found[0]:
            return _actuated_gait(params, speed, field_name, found, 0, rtol, dt_out, gait)
        guess = None
    passive = replace(params, damping=0.0, hip_torque=0.0, push_off=0.0)
    attempts = []  # the paper's gait the square shooter starts from, fastest speed first
    for factor in START_SPEED_FACTORS:
        start_speed = factor * speed
        start = solve(
            passive,
            start_speed,
            rtol=rtol,
            guess=guess,
            dt_out=0.0,
            max_starts=max_starts,
            gait=gait,
        )
        if start.converged:
            break
        attempts.append(start)
    else:  # none: report the attempt at the requested speed
        return replace(attempts[0], params=params, solved_for=field_name)
    found = solve_square(
        params,
        speed,
        field_name,
        (start.initial_L, start.initial_theta_dot),
        gait=gait_code(gait),
        rtol=rtol,
        start_speed=start_speed,
    )
    return _actuated_gait(params, speed, field_name, found, start.iterations, rtol, dt_out, gait)


def _actuated_gait(params, speed, field_name, found, iterations, rtol, dt_out, gait) -> Gait:
    """The Gait of a square-shooter result ``found`` (solve/actuated.py), ``iterations`` spent
    before it."""
    converged, solved, z, norm, used, failure = found
    iterations += used
    initial = dict(initial_L=float(z[0]), initial_theta_dot=float(z[1]), initial_L_dot=float(z[2]))
    if not converged:
        return Gait(
            solved,
            speed,
            False,
            Outcome(int(failure)),
            residual_norm=float(norm),
            iterations=iterations,
            kind=gait,
            solved_for=field_name,
            **initial,
        )
    half = simulate(solved, z[0], z[1], z[2], rtol=rtol, dt_out=dt_out, variational=True, gait=gait)
    if half.outcome != Outcome.OK:
        return Gait(
            solved,
            speed,
            False,
            half.outcome,
            residual_norm=float(norm),
            iterations=iterations,
            kind=gait,
            solved_for=field_name,
            **initial,
        )
    return Gait(
        solved,
        speed,
        True,
        None,
        residual_norm=float(norm),
        iterations=iterations,
        half=half,
        multipliers=floquet_multipliers(half.sensitivity, conservative=False),
        kind=gait,
        solved_for=field_name,
        **initial,
    )


def _check_guess(guess, size: int = 2) -> np.ndarray:
    """``guess`` as a finite vector: (L1(0) m, theta1_dot(0) rad/s), or with ``size`` 4 a
    damped, actuated gait's (L, theta_dot, L_dot m/s, solved actuator)."""
    try:
        start = np.array(guess, dtype=float).reshape(size)
    except (TypeError, ValueError):
        shape = "(L1(0) in m, theta1_dot(0) in rad/s)"
        if size == 4:
            shape = "(L1(0), theta1_dot(0), L1_dot(0), the solved actuator)"
        raise ParameterError(f"guess must be {shape}, got {guess!r}") from None
    if not np.isfinite(start).all():
        raise ParameterError(f"guess must be finite, got {guess!r}")
    return start


@accepts_integrator
def continuation(
    start: ModelParameters,
    end: ModelParameters,
    speed: float,
    *,
    steps: int = 20,
    rtol: float = 1e-10,
    gait: str = "walk",
) -> Gait:
    """Follow the gait of ``start`` to ``end`` in ``steps`` straight-line parameter steps, each
    warm-started from the last: an independent search that finds gaits a default guess misses,
    and loses the gait where its family ends (the returned Gait then says why)."""
    steps = check_count(steps, "steps", 1, MAX_STEPS)
    check_speed(speed, check_params(end, "end"))
    found = solve(check_params(start, "start"), speed, rtol=rtol, gait=gait)
    if not found.converged:
        return found
    a, b = np.array(_as_vector(start)), np.array(_as_vector(end))
    for s in np.linspace(0.0, 1.0, steps + 1)[1:]:
        params = ModelParameters(*(a + s * (b - a)))
        found = solve(
            params,
            speed,
            rtol=rtol,
            guess=(found.initial_L, found.initial_theta_dot),
            dt_out=0.01,
            gait=gait,
        )
        if not found.converged:
            return found
    return found


def _as_vector(params: ModelParameters) -> tuple[float, ...]:
    return (
        params.radius,
        params.stiffness,
        params.angle,
        params.mass,
        params.height,
        params.gravity,
        params.retraction,
        params.damping,
        params.hip_torque,
        params.push_off,
    )
