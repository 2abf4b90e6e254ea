"""Shooting a non-conservative gait: the square limit-cycle problem of the damped, actuated leg.

With a damper or an actuator the energy is no longer conserved, and a gait need not be the
time-reversal-symmetric one of the paper's shooter (which fixes L_dot(0) = 0 and finds the
energy from the speed).  The half-cycle map is instead solved as a square problem, unknowns

    z = (L, theta_dot, L_dot at the upright start of limb 1,  a)

with ``a`` the actuator the user asks to be solved (hip_torque tau in N m, or push_off dL in m),
residuals r = (L2(tf) - L, theta2_dot(tf) - theta_dot, L2_dot(tf) - L_dot, (c2 - c1)/tf - v):
four equations, four unknowns.  The Jacobian is exact, from one half cycle with sensitivity
columns (the three initial rates, then ``a`` as a parameter column; core/hybrid.py).  The
solve follows a path from the paper's gait at the same (R, K, Theta, v), where z = (L,
theta_dot, 0, 0) solves it at b = 0, to the requested damping and given actuator (Newton with
step halving at each point of the path, the path step halved where Newton fails).  Where the
paper's model has no gait at v (fast walking), the path starts from its gait at the fastest of
START_SPEED_FACTORS x v that has one, and the speed moves along the path too.  At b = 0 and
tau solved, the paper's gait is the answer (tau = 0), the same to the shooter's tolerance.

Floquet multipliers are those of the 3-D section map at the solved actuator: none is trivial
(the energy is not conserved), so all three count for stability.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..core.hybrid import run_half_cycle
from ..core.records import columns, half_cycle_outputs, samples_every
from ..core.shooting import ATOL_PER_RTOL
from ..generated import layout as lay
from ..model.parameters import ModelParameters, ParameterError
from .integration import phase_tolerances

#: Actuators the square shooter can solve for: CLI/API name -> ModelParameters field.
SOLVABLE = {"hip-torque": "hip_torque", "push-off": "push_off"}
#: Newton iterations per path point, path points at most, and the residual tolerance (the
#: paper's shooter's, mixed SI units).
MAX_NEWTON = 12
MAX_PATH_POINTS = 64
RESIDUAL_TOL = 1e-9
#: Fractions of the requested speed tried, in order, for the paper's gait the path starts from.
START_SPEED_FACTORS = (1.0, 0.95, 0.9, 0.85, 0.8, 0.75, 0.7)
#: Largest Newton step in (L m, theta_dot rad/s, L_dot m/s, tau N m | dL m).
MAX_STEP = {
    "hip_torque": np.array([0.02, 0.3, 0.1, 20.0]),
    "push_off": np.array([0.02, 0.3, 0.1, 0.01]),
}


def solvable_field(solve_for: str) -> str:
    """The ModelParameters field of a ``solve_for`` name ("hip-torque" or "push-off")."""
    if solve_for not in SOLVABLE:
        raise ParameterError(f"solve_for must be one of {', '.join(SOLVABLE)}, got {solve_for!r}")
    return SOLVABLE[solve_for]


def actuator_to_solve(params: ModelParameters, solve_for: str | None) -> str | None:
    """The ModelParameters field ``solve_for`` names, or None for the paper's (conservative)
    leg; the damped, actuated leg without one is refused: its energy is not conserved."""
    if solve_for is not None:
        return solvable_field(solve_for)
    if params.variant == "damped_actuated":
        raise ParameterError(
            "with damping, hip torque or push-off set the energy is not conserved: say which "
            "actuator is solved for the speed (solve_for='hip-torque' or 'push-off')"
        )
    return None


def sensitivity_run(p, x0, pcols, ncol, gait, rtol):
    """One half cycle from the upright state ``x0`` with ``ncol`` sensitivity columns (the
    initial L, theta_dot, L_dot, then the parameters of the SENS_* columns ``pcols``), no
    samples: (outcome, final state, summary, d final / d columns (4, ncol), d step length,
    d half period)."""
    out = half_cycle_outputs(ncol)
    outcome, _ = run_half_cycle(
        x0,
        p,
        gait,
        phase_tolerances(rtol, rtol * ATOL_PER_RTOL, 10.0),
        columns(ncol, pcols),
        samples_every(0.0, 0),
        out,
    )
    summary, x_final, phi, step_grad, time_grad = out
    return outcome, x_final, summary, phi, step_grad, time_grad[lay.SUM_T_FINAL]


class ReturnMap:
    """r(z) and dr/dz of the limit-cycle problem over ``halves`` half cycles (1: the
    symmetric period-one gait, 2: a full stride, solve/stride.py) at fixed other parameters.
    z = (L, theta_dot, L_dot at the upright start of limb 1[, the actuator ``field``]);
    r = (the state after ``halves`` half cycles - z, the mean speed over them - v)."""

    def __init__(
        self, params: ModelParameters, field, speed: float, gait: int, rtol: float, halves: int = 1
    ):
        self.params, self.field, self.speed, self.gait = params, field, speed, gait
        self.rtol, self.halves = rtol, halves
        columns = {"hip_torque": [lay.SENS_HIP_TORQUE], "push_off": [lay.SENS_PUSH_OFF]}
        self.pcols = np.array(columns.get(field, []), dtype=np.int64)
        self.n = 3 + self.pcols.size

    def half(self, p, x0):
        """One half cycle from x0 with this map's sensitivity columns."""
        return sensitivity_run(p, x0, self.pcols, self.n, self.gait, self.rtol)

    def __call__(self, z):
        """(outcome, r, jac) at z; r and jac None when a half cycle fails."""
        z = np.asarray(z, dtype=float)
        params = (
            self.params if self.field is None else replace(self.params, **{self.field: float(z[3])})
        )
        p = params.to_array()
        rows = [lay.SS_L, lay.SS_THETA_DOT, lay.SS_L_DOT]
        x = np.zeros(lay.N_SS)
        x[rows] = z[:3]
        d_x = np.eye(3, self.n)  # d(upright state)/dz
        step, d_step = 0.0, np.zeros(self.n)
        time, d_time = 0.0, np.zeros(self.n)
        for _ in range(self.halves):
            outcome, x_final, summary, phi, step_grad, time_grad = self.half(p, x)
            if outcome != lay.OUT_OK:
                return outcome, None, None
            chain = np.eye(self.n)  # d(this half's start, actuator)/dz
            chain[:3] = d_x
            step += summary[lay.SUM_STEP_LENGTH]
            d_step += step_grad @ chain
            time += summary[lay.SUM_T_FINAL]
            d_time += time_grad @ chain
            d_x = phi[rows] @ chain
            x = np.zeros(lay.N_SS)
            x[rows] = x_final[rows]
        r = np.append(x[rows] - z[:3], step / time - self.speed)
        jac = np.empty((4, self.n))
        jac[:3] = d_x - np.eye(3, self.n)
        jac[3] = (d_step * time - step * d_time) / (time * time)
        return outcome, r, jac


def newton(evaluate, z, limit):
    """Damped Gauss-Newton from z (least squares where r has more entries than z):
    (converged, z, |r|, iterations, last failed outcome)."""
    outcome, r, jac = evaluate(z)
    if r is None:
        return False, z, np.inf, 0, outcome
    failure = lay.OUT_OK
    for iteration in range(1, MAX_NEWTON + 1):
        norm = float(np.linalg.norm(r))
        if norm <= RESIDUAL_TOL:
            return True, z, norm, iteration - 1, failure
        try:
            step = np.linalg.lstsq(jac, -r, rcond=None)[0]
        except np.linalg.LinAlgError:
            return False, z, norm, iteration, lay.OUT_NOT_CONVERGED
        scale = min(1.0, float(np.min(limit[: step.size] / np.maximum(np.abs(step), 1e-300))))
        for _ in range(8):  # halve the step until the residual falls
            trial = z + scale * step
            outcome, r_new, jac_new = evaluate(trial)
            if r_new is not None and np.linalg.norm(r_new) < norm:
                z, r, jac = trial, r_new, jac_new
                break
            if r_new is None:
                failure = outcome
            scale *= 0.5
        else:
            return (
                False,
                z,
                norm,
                iteration,
                failure if failure != lay.OUT_OK else (lay.OUT_NOT_CONVERGED),
            )
    norm = float(np.linalg.norm(r))
    return norm <= RESIDUAL_TOL, z, norm, MAX_NEWTON, lay.OUT_NOT_CONVERGED


def solve_near(params: ModelParameters, speed: float, field: str, z0, *, gait: int, rtol):
    """Newton on the square problem of ``params`` at ``speed`` from a nearby solution ``z0`` =
    (L, theta_dot, L_dot, actuator) (a fit's small steps): the result tuple of
    :func:`solve_square`."""
    z0 = np.asarray(z0, dtype=float)
    evaluate = ReturnMap(params, field, speed, gait, rtol)
    converged, z, norm, iterations, failure = newton(evaluate, z0, MAX_STEP[field])
    solved = replace(params, **{field: float(z[3])})
    return converged, solved, z, norm, iterations, failure if not converged else lay.OUT_OK


def solve_square(
    params: ModelParameters,
    speed: float,
    field: str,
    start,
    *,
    gait: int,
    rtol,
    start_speed: float | None = None,
):
    """Follow the square problem from the paper's gait ``start`` = (L, theta_dot) of the
    passive model at ``start_speed`` (default ``speed``) to ``params`` at ``speed``, damping,
    the other actuator and the speed moving together along the path (``field`` is solved).
    Returns (converged, params with the solved actuator, z, |r|, iterations, failure
    outcome)."""
    start_speed = speed if start_speed is None else start_speed
    others = [name for name in ("damping", "hip_torque", "push_off") if name != field]
    target = {name: getattr(params, name) for name in others}
    passive = replace(params, damping=0.0, hip_torque=0.0, push_off=0.0)
    z = np.array([start[0], start[1], 0.0, 0.0])
    limit = MAX_STEP[field]
    s, ds, iterations = 0.0, 1.0, 0
    failure = lay.OUT_OK
    norm = np.inf
    for _ in range(MAX_PATH_POINTS):
        s_next = min(1.0, s + ds)
        point = replace(passive, **{name: s_next * value for name, value in target.items()})
        point_speed = start_speed + s_next * (speed - start_speed)
        evaluate = ReturnMap(point, field, point_speed, gait, rtol)
        converged, z_next, norm, used, failure = newton(evaluate, z, limit)
        iterations += used
        if converged:
            s, z = s_next, z_next
            if s >= 1.0:
                solved = replace(point, **{field: float(z[3])})
                return True, solved, z, norm, iterations, lay.OUT_OK
            ds = min(2.0 * ds, 1.0 - s)
        else:
            ds *= 0.5
            if ds < 1e-3:
                break
    solved = replace(params, **{field: float(z[3])})
    return (
        False,
        solved,
        z,
        norm,
        iterations,
        failure if failure != lay.OUT_OK else (lay.OUT_NOT_CONVERGED),
    )
