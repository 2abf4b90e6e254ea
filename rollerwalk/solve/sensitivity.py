"""One stance's ground reactions exactly at given % stance, and their exact parameter
derivatives: the fit's curves and gradient.

The curves are sampled on the dense output at the times the % points fall on (no
interpolation between samples, whose kinks made the fit's score rough at the 1e-5 level).  A
stance of limb 2 runs from its touchdown t_td to the half period T, then on as limb 1 of the
next half cycle from 0 to lift-off t_lo (symmetry), so % stance P falls at

    tau = P S / 100,  S = T + t_lo - t_td:  t = t_td + tau (limb 2) while tau < T - t_td,
    else t = tau - (T - t_td) (limb 1).

With a contact threshold the stance is cut as a force plate's is: its % points span the
stance-clock times tau_a, tau_b where the stance limb's Fy rises through and falls through the
threshold (found on a grid, Hermite interpolation and Newton steps), and those ends move with
the parameters by d tau / dp = -(dFy/dp) / (dFy/dt) at fixed tau.  A point a hair before the
half cycle's end (the re-run's own end differs from the gait's by ~rtol) is sampled by
re-running with the seam at the re-run's event times.

For the derivatives the half cycle carries dx/dp for the parameters (R, K, Theta, omega and
the damped, actuated leg's b, tau, dL) beside dx/du (core/hybrid.py).  At the limit cycle
r(u*, p) = 0, so du*/dp = -r_u^+ r_p (least squares: four consistent equations in two
unknowns); a force at % point P has the total derivative dF/dx (dx/du du*/dp + dx/dp) + dF/dp
+ (dF/dt) dt_P/dp.  A gait of the square shooter (solve/actuated.py) has four unknowns, u =
(L, theta_dot, L_dot, the solved actuator a), and four residuals: du*/dp = -r_u^-1 r_p, the
actuator entering the forces both through the state and directly (dF/da).  Derivatives are
per unit of the ModelParameters field: radius m, stiffness N/m, angle deg, retraction rad/s,
damping N s/m^2, hip_torque N m, push_off m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..core.hybrid import run_half_cycle
from ..core.outcomes import Outcome
from ..core.records import (
    N_EVENT_TIMES,
    HalfCycleOutputs,
    Samples,
    columns,
    half_cycle_outputs,
    samples_at,
)
from ..core.samples import run_force_sensitivities
from ..core.shooting import ATOL_PER_RTOL, residual_jacobian
from ..generated import layout as lay
from .integration import phase_tolerances
from .periodic import T_MAX
from .records import Gait, gait_code

#: The ModelParameters field of each SENS_* column (layout.SENS_R, SENS_K, ...).
FIELDS = ("radius", "stiffness", "angle", "retraction", "damping", "hip_torque", "push_off")
#: The damped, actuated leg's fields: derivatives only for its gaits (solved by the square
#: shooter), whose energy the paper's shooter's least squares would wrongly assume conserved.
ACTUATION_FIELDS = ("damping", "hip_torque", "push_off")
#: d(p entry)/d(field): the angle field is in degrees, p's Theta in radians.
FIELD_SCALE = dict.fromkeys(FIELDS, 1.0) | dict(angle=math.pi / 180.0)
#: A % point this close (s) below the end of the half cycle is taken from the next one's start
#: (as limb 1 at t = 0): the sensitivity run's T may differ from the gait's by ~rtol.
END_GUARD = 1e-9
#: Contact-threshold cut: grid points over the contact that bracket the crossings, Newton
#: polishing steps at most, and the time (s) to which they are polished.
CUT_GRID = 201
CUT_NEWTON = 4
CUT_TOL = 1e-12


@dataclass(frozen=True)
class StanceCurves:
    """Fx, Fy (N) of one stance at ``percent``; with ``names``, their exact derivatives and
    the gait's (columns: names, in field units)."""

    percent: np.ndarray
    fx: np.ndarray
    fy: np.ndarray
    names: tuple[str, ...] = ()
    d_fx: np.ndarray | None = None  # (len(percent), npar)
    d_fy: np.ndarray | None = None
    #: (2, npar): d(L in m, theta_dot in rad/s)/dp; with an actuator solved (4, npar): d(L,
    #: theta_dot, L_dot in m/s, the actuator)/dp
    d_initial: np.ndarray | None = None
    half_period: float = math.nan  # s
    d_half_period: np.ndarray | None = None  # (npar,)
    step_length: float = math.nan  # m
    d_step_length: np.ndarray | None = None

    @property
    def cadence(self) -> float:
        """Steps per second, 1 / half period."""
        return 1.0 / self.half_period

    @property
    def d_cadence(self) -> np.ndarray:
        return -self.d_half_period / self.half_period**2


def _limb_times(t_td: float, t_end: float, tau: np.ndarray):
    """Half-cycle times of stance-clock times ``tau`` (s since touchdown) for a half cycle with
    touchdown at ``t_td`` and end at ``t_end``, sorted, their order back to ``tau``, and
    whether each is on limb 2 (touchdown to the end of the half cycle) rather than limb 1 (the
    next one's start)."""
    on_limb2 = tau < t_end - t_td - END_GUARD
    times = np.where(on_limb2, t_td + tau, np.maximum(tau - (t_end - t_td), 0.0))
    order = np.argsort(times, kind="mergesort")
    return times[order], order, on_limb2


@dataclass(frozen=True)
class _Run:
    """One re-run half cycle sampled at stance-clock times: the stance limb's Fx, Fy (N), their
    rates (N/s) and, with parameters, their derivatives with the stance-clock time held fixed
    (points, 2, npar), and the gait's event-time and step derivatives."""

    fx: np.ndarray
    fy: np.ndarray
    rates: np.ndarray  # (points, 2)
    d_fixed: np.ndarray | None = None
    du: np.ndarray | None = None
    d_events: tuple | None = None  # d(t_td, t_lo, T)/dp
    half_period: float = math.nan
    step_length: float = math.nan
    d_step_length: np.ndarray | None = None


def _unknowns(gait: Gait) -> tuple[int, np.ndarray]:
    """The gait's unknowns as sensitivity columns: how many of the initial (L, theta_dot,
    L_dot) it solves (2 for the paper's shooter, 3 for the square one), and the SENS_* column
    of the actuator the square shooter solves (none for the paper's)."""
    if gait.solved_for is None:
        return lay.N_UNKNOWNS, np.zeros(0, dtype=np.int64)
    return 3, np.array([FIELDS.index(gait.solved_for)], dtype=np.int64)


def _gait_derivatives(gait, summary, phi_final, step_grad, time_grad, n_state, n_z):
    """dz/dp (n_z, npar) of the gait's unknowns z (its n_state initial rates, then a solved
    actuator) from one half cycle's sensitivities (columns: z, then the parameters).  At the
    limit cycle r(z, p) = 0: the paper's shooter has four consistent residuals in two unknowns
    (least squares), the square shooter four in four (solve/actuated.py; its L_dot is an
    unknown too, which r subtracts)."""
    ncol = phi_final.shape[1]
    jac = np.full((lay.N_RESIDUALS, ncol), np.nan)
    residual_jacobian(summary, phi_final, step_grad, time_grad[lay.SUM_T_FINAL], 2, jac)
    if n_state == 3:
        jac[lay.RES_L_DOT, lay.SS_L_DOT - lay.SS_L] -= 1.0  # column c is d/d(initial SS_L + c)
        return -np.linalg.solve(jac[:, :n_z], jac[:, n_z:])
    return -np.linalg.lstsq(jac[:, :n_z], jac[:, n_z:], rcond=None)[0]


class _Samples(NamedTuple):
    """A half cycle re-run with sensitivities, sampled at stance-clock times: the
    :data:`records.Samples` in time order (augmented state rows), ``order`` and ``on_limb2``
    as :func:`_limb_times` gives them, and the run's :data:`records.HalfCycleOutputs`
    (summary, final-state sensitivities (N_SS, ncol), step-length gradient (ncol,) and
    event-time gradients (N_EVENT_TIMES, ncol))."""

    samples: Samples
    order: np.ndarray
    on_limb2: np.ndarray
    out: HalfCycleOutputs


def _run(gait: Gait, tau: np.ndarray, pcols: np.ndarray, rtol: float) -> _Run:
    """The half cycle of ``gait`` re-run and sampled at stance-clock times ``tau`` (s)."""
    p = gait.params.to_array()
    npar = pcols.size
    n_state, solved = _unknowns(gait) if npar else (0, np.zeros(0, dtype=np.int64))
    n_z = n_state + solved.size  # the unknowns' columns: initial rates, then the actuator
    pcols = np.concatenate([solved, pcols])
    ncol = n_state + pcols.size
    run = _sampled(gait, p, tau, ncol, pcols, rtol)
    count = tau.size
    du = np.zeros((n_z, npar))
    if npar:
        du = _gait_derivatives(
            gait,
            run.out.summary,
            run.out.phi_final,
            run.out.step_grad,
            run.out.time_grad,
            n_state,
            n_z,
        )
    # the solved actuator is a parameter column of the run: its forces' derivative at fixed
    # initial rates, chained through d actuator / dp below
    chained = np.zeros((n_state, pcols.size))
    chained[:, solved.size :] = du[:n_state]
    forces, rates, d_forces = run_force_sensitivities(run.samples, p, columns(ncol, pcols), chained)
    if solved.size:
        d_forces = d_forces[:, :, 1:] + d_forces[:, :, :1] * du[n_state]
    back = np.empty_like(run.order)
    back[run.order] = np.arange(count)
    limb2 = run.on_limb2[run.order]  # per recorded row

    def stance_limb(columns, component):
        """Per point (in ``tau``'s order): ``component`` (0 Fx, 1 Fy) of the limb in stance
        there, from the rows' fx1, fy1, fx2, fy2 ``columns``."""
        mask = limb2.reshape((-1,) + (1,) * (columns.ndim - 2))
        return np.where(mask, columns[:, 2 + component], columns[:, component])[back]

    rate = np.column_stack([stance_limb(rates, 0), stance_limb(rates, 1)])
    fx, fy = stance_limb(forces, 0), stance_limb(forces, 1)
    if not npar:
        return _Run(fx, fy, rate)

    def total(grad):
        return grad[n_z:] + grad[:n_z] @ du

    d_td, d_lo, d_end = (total(run.out.time_grad[k]) for k in range(N_EVENT_TIMES))
    # the half-cycle time of a fixed stance-clock time moves with t_td (and, on limb 1, -T)
    d_time = np.where(run.on_limb2[:, None], d_td, d_td - d_end)
    d_fixed = np.stack(
        [stance_limb(d_forces, c) + rate[:, c : c + 1] * d_time for c in (0, 1)], axis=1
    )
    return _Run(
        fx,
        fy,
        rate,
        d_fixed,
        du,
        (d_td, d_lo, d_end),
        float(run.out.summary[lay.SUM_T_FINAL]),
        float(run.out.summary[lay.SUM_STEP_LENGTH]),
        total(run.out.step_grad),
    )


def _sampled(
    gait: Gait, p: np.ndarray, tau: np.ndarray, ncol: int, pcols: np.ndarray, rtol: float
) -> _Samples:
    """The half cycle of ``gait`` re-run with ``ncol`` sensitivity columns (the initial rates,
    then the parameter columns ``pcols``) and sampled at stance-clock times ``tau`` (s)."""
    x0 = np.zeros(lay.N_SS)
    x0[lay.SS_L], x0[lay.SS_THETA_DOT] = gait.initial_L, gait.initial_theta_dot
    x0[lay.SS_L_DOT] = gait.initial_L_dot
    count = tau.size
    width = lay.N_DS * (1 + ncol)  # the widest augmented state: rows carry the sensitivities
    out = half_cycle_outputs(ncol)
    # the seam between limb 2's end and limb 1's start is placed at the gait's event times;
    # this run's own differ by ~rtol, and a point within that of the end would fall after the
    # end and never be sampled: then the run is repeated with the seam at its own times
    seam = (gait.half.touchdown_time, gait.half.half_period)
    for _ in range(2):
        times, order, on_limb2 = _limb_times(*seam, tau)
        samples = samples_at(times, width)
        outcome, _ = run_half_cycle(
            x0,
            p,
            gait_code(gait.kind),
            phase_tolerances(rtol, rtol * ATOL_PER_RTOL, T_MAX),
            columns(ncol, pcols),
            samples,
            out,
        )
        if outcome != lay.OUT_OK or samples.count[0] == count:
            break
        seam = (float(out.summary[lay.SUM_T_TOUCHDOWN]), float(out.summary[lay.SUM_T_FINAL]))
    if outcome != lay.OUT_OK or samples.count[0] != count:
        raise ValueError(
            f"the gait's half cycle could not be re-run: {Outcome(outcome).name}, "
            f"{samples.count[0]} of {count} samples"
        )
    return _Samples(samples, order, on_limb2, out)


def _crossings(gait: Gait, threshold: float, rtol: float) -> list[float | None]:
    """Stance-clock times (s) where the stance limb's Fy first rises through and last falls
    through ``threshold`` (N); None for an end where it is already above it at contact.
    A grid of CUT_GRID points brackets each, cubic Hermite on force and rate estimates it and
    Newton steps on re-run samples polish it to CUT_TOL."""
    contact = gait.stance_time
    none = np.zeros(0, dtype=np.int64)
    tau = np.linspace(0.0, contact, CUT_GRID)
    run = _run(gait, tau, none, rtol)
    above = run.fy >= threshold
    if not above.any():
        raise ValueError(f"the gait's vertical force never reaches the {threshold:g} N cut")
    first, last = int(np.argmax(above)), int(CUT_GRID - 1 - np.argmax(above[::-1]))
    ends = []
    for inside, outside in ((first, first - 1), (last, last + 1)):
        if outside < 0 or outside >= CUT_GRID:  # above the cut at contact: the event is the end
            ends.append(None)
            continue
        a, b = sorted((inside, outside))
        ends.append(_hermite_root(tau[a], tau[b], run.fy[[a, b]] - threshold, run.rates[[a, b], 1]))
    guesses = np.array([e for e in ends if e is not None])
    for _ in range(CUT_NEWTON):
        if not guesses.size:
            break
        polish = _run(gait, guesses, none, rtol)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = (polish.fy - threshold) / polish.rates[:, 1]
        if not np.all(np.isfinite(step)):  # a flat crossing: keep the Hermite estimate
            break
        guesses = np.clip(guesses - step, 0.0, contact)
        if np.all(np.abs(step) <= CUT_TOL):
            break
    found = iter(guesses)
    return [None if e is None else float(next(found)) for e in ends]


def _hermite_root(t0, t1, f, df) -> float:
    """The root in [t0, t1] of the cubic Hermite interpolant of values f and slopes df."""
    h = t1 - t0
    # f(s) on s in [0, 1]: Hermite basis in power form
    c3 = 2 * f[0] - 2 * f[1] + h * (df[0] + df[1])
    c2 = -3 * f[0] + 3 * f[1] - h * (2 * df[0] + df[1])
    roots = np.roots([c3, c2, h * df[0], f[0]])
    real = [r.real for r in roots if abs(r.imag) < 1e-9 and -1e-9 <= r.real <= 1 + 1e-9]
    s = min(real, key=lambda r: abs(r - 0.5)) if real else f[0] / (f[0] - f[1])
    return t0 + float(np.clip(s, 0.0, 1.0)) * h


def stance_curves(
    gait: Gait, percent: np.ndarray, names=(), *, rtol: float = 1e-10, threshold: float = 0.0
) -> StanceCurves:
    """One stance's Fx, Fy of a converged ``gait`` exactly at ``percent`` (% stance), and
    with ``names`` (ModelParameters fields among FIELDS) their exact derivatives.  With a
    ``threshold`` (N), the stance is cut as a force plate's is: from where the vertical force
    rises through it to where it falls through it, its ends moving with the parameters by
    d tau / dp = -(dFy/dp) / (dFy/dt) there."""
    if not gait.converged:
        raise ValueError("stance curves need a converged gait")
    unknown = [n for n in names if n not in FIELDS]
    if unknown:
        raise ValueError(f"no sensitivity for {unknown}: choose from {', '.join(FIELDS)}")
    if gait.solved_for is None and set(names) & set(ACTUATION_FIELDS):
        raise ValueError(
            "derivatives in damping, hip_torque or push_off need a gait of the damped, "
            "actuated leg solved with solve_for (the paper's shooter assumes the energy kept)"
        )
    if gait.solved_for in names:
        raise ValueError(f"{gait.solved_for} is solved for the speed: it has no derivative")
    percent = np.asarray(percent, dtype=float)
    pcols = np.array([FIELDS.index(n) for n in names], dtype=np.int64)
    share = percent / 100.0
    cuts = _crossings(gait, threshold, rtol) if threshold > 0 else [None, None]
    start, end = (edge if cut is None else cut for cut, edge in zip(cuts, (0.0, gait.stance_time)))
    tau = np.concatenate([[start, end], start + share * (end - start)])
    run = _run(gait, tau, pcols, rtol)
    fx, fy = run.fx[2:], run.fy[2:]
    if not pcols.size:
        return StanceCurves(percent, fx, fy)
    d_td, d_lo, d_end = run.d_events
    # how the cut's ends move on the stance clock: with the events (no cut, or already
    # loaded there), else where Fy crosses the threshold
    d_ends = [np.zeros(pcols.size), d_end + d_lo - d_td]
    for k, cut in enumerate(cuts):
        if cut is not None and run.rates[k, 1] != 0.0:  # a tangent crossing: moves as the edge
            d_ends[k] = -run.d_fixed[k, 1] / run.rates[k, 1]
    d_tau = d_ends[0] + share[:, None] * (d_ends[1] - d_ends[0])
    scale = np.array([FIELD_SCALE[n] for n in names])

    def total_force(component):
        """d(force at the moving % point)/dp: at its stance-clock time, plus its rate times
        that time's move."""
        return (
            run.d_fixed[2:, component] + run.rates[2:, component : component + 1] * d_tau
        ) * scale

    return StanceCurves(
        percent,
        fx,
        fy,
        tuple(names),
        total_force(0),
        total_force(1),
        run.du * scale,
        run.half_period,
        d_end * scale,
        run.step_length,
        run.d_step_length * scale,
    )
