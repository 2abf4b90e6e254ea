"""One stance's ground reactions exactly at given % stance, and their exact parameter
derivatives: the fit's curves and gradient (issue 14).

The curves are sampled on the dense output at the times the % points fall on (no
interpolation between samples, whose kinks made the fit's score rough at the 1e-5 level).  A
stance of limb 2 runs from its touchdown t_td to the half period T, then on as limb 1 of the
next half cycle from 0 to lift-off t_lo (symmetry), so % stance P falls at

    tau = P S / 100,  S = T + t_lo - t_td:  t = t_td + tau (limb 2) while tau < T - t_td,
    else t = tau - (T - t_td) (limb 1).

For the derivatives the half cycle carries dx/dp for the parameters R, K, Theta, omega beside
dx/du (core/hybrid.py).  At the limit cycle r(u*, p) = 0, so du*/dp = -r_u^+ r_p (least
squares: four consistent equations in two unknowns); a force at % point P has the total
derivative dF/dx (dx/du du*/dp + dx/dp) + dF/dp + (dF/dt) dt_P/dp.  Derivatives are per unit
of the ModelParameters field: radius m, stiffness N/m, angle deg, retraction rad/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.hybrid import N_EVENT_TIMES, half_cycle
from ..core.outcomes import Outcome
from ..core.samples import force_sensitivities
from ..core.shooting import ATOL_PER_RTOL, residual_jacobian
from ..generated import layout as lay
from .gait import T_MAX, Gait, gait_code

#: The ModelParameters field of each SENS_* column (layout.SENS_R, SENS_K, ...).
FIELDS = ("radius", "stiffness", "angle", "retraction")
#: d(p entry)/d(field): the angle field is in degrees, p's Theta in radians.
FIELD_SCALE = dict(radius=1.0, stiffness=1.0, angle=math.pi / 180.0, retraction=1.0)
#: A % point this close (s) below the end of the half cycle is taken from the next one's start
#: (as limb 1 at t = 0): the sensitivity run's T may differ from the gait's by ~rtol.
END_GUARD = 1e-9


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
    d_initial: np.ndarray | None = None  # (2, npar): d(L in m, theta_dot in rad/s)/dp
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


def _query_times(gait: Gait, percent: np.ndarray):
    """Times (sorted), their order back to ``percent``, and whether each % point is on limb 2
    (from touchdown to the end of the half cycle) rather than limb 1 (the next one's start)."""
    half = gait.half
    t_td, t_lo, t_end = half.touchdown_time, half.liftoff_time, half.half_period
    tau = np.asarray(percent, dtype=float) / 100.0 * (t_end + t_lo - t_td)
    on_limb2 = tau < t_end - t_td - END_GUARD
    times = np.where(on_limb2, t_td + tau, np.maximum(tau - (t_end - t_td), 0.0))
    order = np.argsort(times, kind="mergesort")
    return times[order], order, on_limb2


def stance_curves(
    gait: Gait, percent: np.ndarray, names=(), *, rtol: float = 1e-10
) -> StanceCurves:
    """One stance's Fx, Fy of a converged ``gait`` exactly at ``percent`` (% stance), and
    with ``names`` (ModelParameters fields among FIELDS) their exact derivatives."""
    if not gait.converged:
        raise ValueError("stance curves need a converged gait")
    unknown = [n for n in names if n not in FIELDS]
    if unknown:
        raise ValueError(f"no sensitivity for {unknown}: choose from {', '.join(FIELDS)}")
    percent = np.asarray(percent, dtype=float)
    p = gait.params.to_array()
    pcols = np.array([FIELDS.index(n) for n in names], dtype=np.int64)
    npar = pcols.size
    n_u = lay.N_UNKNOWNS if npar else 0
    ncol = n_u + npar
    x0 = np.zeros(lay.N_SS)
    x0[lay.SS_L], x0[lay.SS_THETA_DOT] = gait.initial_L, gait.initial_theta_dot
    times, order, on_limb2 = _query_times(gait, percent)
    count = times.size
    width = lay.N_DS * (1 + ncol)  # the widest augmented state: rows carry the sensitivities
    rec_t, rec_y = np.empty(count), np.empty((count, width))
    rec_phase, rec_count = np.empty(count, dtype=np.int64), np.zeros(1, dtype=np.int64)
    summary, x_final = np.empty(lay.N_SUMMARY), np.empty(lay.N_SS)
    phi_final, step_grad = np.empty((lay.N_SS, ncol)), np.empty(ncol)
    time_grad = np.empty((N_EVENT_TIMES, ncol))
    outcome, _ = half_cycle(
        x0,
        p,
        gait_code(gait.kind),
        rtol,
        rtol * ATOL_PER_RTOL,
        T_MAX,
        ncol,
        pcols,
        0.0,
        times,
        rec_t,
        rec_y,
        rec_phase,
        rec_count,
        summary,
        x_final,
        phi_final,
        step_grad,
        time_grad,
    )
    if outcome != lay.OUT_OK or rec_count[0] != count:
        raise ValueError(f"the gait's half cycle could not be re-run: {Outcome(outcome)}")
    du = np.zeros((n_u, npar))
    if npar:
        jac = np.full((lay.N_RESIDUALS, ncol), np.nan)
        residual_jacobian(summary, phi_final, step_grad, time_grad[lay.SUM_T_FINAL], n_u, jac)
        du = -np.linalg.lstsq(jac[:, :n_u], jac[:, n_u:], rcond=None)[0]
    forces, rates, d_forces = force_sensitivities(
        rec_t, rec_y, rec_phase, count, p, ncol, pcols, du
    )
    back = np.empty_like(order)
    back[order] = np.arange(count)
    limb2 = on_limb2[order]  # per recorded row

    def stance_limb(columns, component):
        """Per % point (in ``percent``'s order): ``component`` (0 Fx, 1 Fy) of the limb in
        stance there, from the rows' fx1, fy1, fx2, fy2 ``columns``."""
        mask = limb2.reshape((-1,) + (1,) * (columns.ndim - 2))
        return np.where(mask, columns[:, 2 + component], columns[:, component])[back]

    fx, fy = stance_limb(forces, 0), stance_limb(forces, 1)
    if not npar:
        return StanceCurves(percent, fx, fy)

    def total(grad):
        return grad[n_u:] + grad[:n_u] @ du

    d_td, d_lo, d_end = (total(time_grad[k]) for k in range(N_EVENT_TIMES))
    share = (percent / 100.0)[:, None]
    d_contact = d_end + d_lo - d_td
    # how each % point's time moves: t_td + tau on limb 2, tau - (T - t_td) on limb 1
    d_when = np.where(on_limb2[:, None], d_td + share * d_contact, share * d_contact - d_end + d_td)
    scale = np.array([FIELD_SCALE[n] for n in names])

    def total_force(component):
        """d(force at the moving % point)/dp: at its time, plus its rate times the time's move."""
        rate = stance_limb(rates, component)[:, None]
        return (stance_limb(d_forces, component) + rate * d_when) * scale

    return StanceCurves(
        percent,
        fx,
        fy,
        tuple(names),
        total_force(0),
        total_force(1),
        du * scale,
        float(summary[lay.SUM_T_FINAL]),
        d_end * scale,
        float(summary[lay.SUM_STEP_LENGTH]),
        total(step_grad) * scale,
    )
