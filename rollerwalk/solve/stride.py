"""Full-stride limit cycles: two half cycles, no mirror symmetry assumed.

The paper's shooter (and the square shooter of solve/actuated.py) look for gaits whose half
cycle repeats: limb 2 upright in the state limb 1 started in.  A stride that is periodic only
over two half cycles (a limp, e.g. born where a multiplier of the half-cycle map passes -1) is
a fixed point of the stride map P o P.  Unknowns z = (L, theta_dot, L_dot at limb 1's upright[,
the solved actuator]); residuals (the state two half cycles later - z, the stride's mean speed
- v).  With the paper's leg energy conservation makes the four residuals in three unknowns
consistent (Gauss-Newton on the exact Jacobian); with the damped, actuated leg the actuator
makes the problem square.  Every variant is served: the half cycle is the one of ``params``.

A stride whose first half is itself periodic is the symmetric gait (``Stride.symmetric``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..core.outcomes import Outcome
from ..generated import layout as lay
from ..model.parameters import (
    ModelParameters,
    ParameterError,
    check_params,
    check_rtol,
    check_sampling,
    check_speed,
)
from .actuated import MAX_STEP, ReturnMap, actuator_to_solve, newton
from .integration import accepts_integrator
from .periodic import T_MAX, simulate
from .records import HalfCycle, gait_code
from .stability import floquet_multipliers, is_stable

#: |P(z) - z| below this (mixed SI units, as the residual) is the symmetric gait.
SYMMETRY_TOL = 1e-6
#: Largest Gauss-Newton step in (L m, theta_dot rad/s, L_dot m/s) for the paper's leg.
PASSIVE_STEP = np.array([0.02, 0.3, 0.1])


@dataclass(frozen=True)
class Stride:
    """A full-stride limit cycle (or why none was found): the two half cycles it is made of."""

    params: ModelParameters  # with the solved actuator, if one was solved
    speed_requested: float
    converged: bool
    failure: Outcome | None
    initial_state: tuple[float, float, float]  # (L m, theta_dot rad/s, L_dot m/s) of limb 1
    residual_norm: float
    iterations: int
    halves: tuple[HalfCycle, HalfCycle] | None = None
    #: the stride map's Floquet multipliers (the first trivial for the paper's leg)
    multipliers: np.ndarray | None = None
    solved_for: str | None = None

    @property
    def symmetric(self) -> bool | None:
        """Whether the stride is the symmetric gait (its first half cycle already periodic)."""
        if not self.converged:
            return None
        first = self.halves[0].final_state[[lay.SS_L, lay.SS_THETA_DOT, lay.SS_L_DOT]]
        return bool(np.linalg.norm(first - np.array(self.initial_state)) < SYMMETRY_TOL)

    @property
    def stable(self) -> bool | None:
        if self.multipliers is None:
            return None
        return is_stable(self.multipliers, conservative=self.solved_for is None)

    @property
    def step_lengths(self) -> tuple[float, float]:
        """The two steps of the stride (m): equal for the symmetric gait."""
        return tuple(h.step_length for h in self.halves)

    @property
    def speed(self) -> float:
        return sum(self.step_lengths) / sum(h.half_period for h in self.halves)


@accepts_integrator
def solve_stride(
    params: ModelParameters,
    speed: float,
    guess,
    *,
    solve_for: str | None = None,
    rtol: float = 1e-10,
    dt_out: float = 1e-3,
    gait: str = "walk",
) -> Stride:
    """The full-stride limit cycle of ``params`` at mean ``speed`` (m/s) nearest ``guess`` =
    (L m, theta_dot rad/s, L_dot m/s[, the actuator]) at limb 1's upright.  ``solve_for``
    ("hip-torque" or "push-off") as in :func:`rollerwalk.solve` (needed with damping, hip
    torque or push-off set).  Never raises for a missing limit cycle: see ``converged``."""
    speed, rtol = check_speed(speed, check_params(params)), check_rtol(rtol)
    code = gait_code(gait)
    check_sampling(T_MAX, dt_out)
    field = actuator_to_solve(params, solve_for)
    n = 3 if field is None else 4
    try:
        z0 = np.array(guess, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        z0 = np.empty(0)
    if z0.size not in (3, n) or not np.isfinite(z0).all():
        raise ParameterError(
            f"guess must be {n} finite numbers (L m, theta_dot rad/s, L_dot m/s"
            + (", the actuator" if n == 4 else "")
            + f"), got {guess!r}"
        )
    if z0.size < n:
        z0 = np.append(z0, getattr(params, field))
    evaluate = ReturnMap(params, field, speed, code, rtol, halves=2)
    limit = PASSIVE_STEP if field is None else MAX_STEP[field]
    converged, z, norm, iterations, failure = newton(evaluate, z0, limit)
    solved = params if field is None else replace(params, **{field: float(z[3])})
    state = tuple(float(v) for v in z[:3])
    if not converged:
        return Stride(
            solved, speed, False, Outcome(int(failure)), state, norm, iterations, solved_for=field
        )
    first = simulate(solved, *state, rtol=rtol, dt_out=dt_out, variational=True, gait=gait)
    second_start = first.final_state[[lay.SS_L, lay.SS_THETA_DOT, lay.SS_L_DOT]]
    second = simulate(solved, *second_start, rtol=rtol, dt_out=dt_out, variational=True, gait=gait)
    rows = [lay.SS_L, lay.SS_THETA_DOT, lay.SS_L_DOT]
    stride_map = np.zeros((lay.N_SS, 3))
    stride_map[rows] = second.sensitivity[rows] @ first.sensitivity[rows]
    multipliers = floquet_multipliers(stride_map, conservative=field is None)
    return Stride(
        solved,
        speed,
        True,
        None,
        state,
        norm,
        iterations,
        (first, second),
        multipliers,
        field,
    )
