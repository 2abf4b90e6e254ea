"""Exact parameter derivatives of a converged gait: the fit's gradient (issue 14).

The half cycle carries dx/dp for the parameters R, K, Theta, omega beside dx/du (the
variational equations with the explicit parameter terms, core/hybrid.py).  At the limit cycle
r(u*, p) = 0, so du*/dp = -r_u^+ r_p (least squares: r has four consistent equations in two
unknowns), and every sampled quantity's total derivative is dG/du du*/dp + dG/dp.  Derivatives
are per unit of the ModelParameters field: radius m, stiffness N/m, angle deg, retraction rad/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.hybrid import half_cycle
from ..core.integrator import recorded_width
from ..core.outcomes import Outcome
from ..core.samples import force_sensitivities
from ..core.shooting import ATOL_PER_RTOL, residual_jacobian
from ..generated import layout as lay
from .gait import T_MAX, Gait, gait_code

#: The ModelParameters field of each SENS_* column (layout.SENS_R, SENS_K, ...).
FIELDS = ("radius", "stiffness", "angle", "retraction")
#: d(p entry)/d(field): the angle field is in degrees, p's Theta in radians.
FIELD_SCALE = dict(radius=1.0, stiffness=1.0, angle=math.pi / 180.0, retraction=1.0)
#: Samples a sensitivity run can record beyond the half period's dt_out grid (event rows).
EXTRA_ROWS = 16


@dataclass(frozen=True)
class GaitSensitivity:
    """A gait's exact derivatives with respect to ``names`` (columns, in field units)."""

    names: tuple[str, ...]
    d_initial: np.ndarray  # (2, npar): d(L in m, theta_dot in rad/s at the upright start)/dp
    half_period: float  # s
    d_half_period: np.ndarray  # (npar,)
    step_length: float  # m
    d_step_length: np.ndarray  # (npar,)
    percent: np.ndarray  # one stance's samples in % stance (sorted), as Gait.stance()
    d_percent: np.ndarray  # (samples, npar)
    fx: np.ndarray  # N at those samples
    fy: np.ndarray
    d_fx: np.ndarray  # (samples, npar)
    d_fy: np.ndarray

    @property
    def cadence(self) -> float:
        """Steps per second, 1 / half period."""
        return 1.0 / self.half_period

    @property
    def d_cadence(self) -> np.ndarray:
        return -self.d_half_period / self.half_period**2

    def curves(self, percent: np.ndarray):
        """Fx, Fy (N) on ``percent`` (linear in the samples, as np.interp) and their exact
        derivatives (len(percent), npar), the samples' moving % positions included."""
        fx, d_fx = _interpolate(percent, self.percent, self.d_percent, self.fx, self.d_fx)
        fy, d_fy = _interpolate(percent, self.percent, self.d_percent, self.fy, self.d_fy)
        return fx, fy, d_fx, d_fy


def _interpolate(query, nodes, d_nodes, values, d_values):
    """np.interp(query, nodes, values) and its derivative when nodes and values move with the
    parameters (d_nodes, d_values: (len(nodes), npar)); the ends held as np.interp holds them."""
    j = np.clip(np.searchsorted(nodes, query, side="right") - 1, 0, nodes.size - 2)
    a, b = nodes[j], nodes[j + 1]
    width = b - a
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(width > 0.0, (query - a) / width, 1.0)
        d_s = (
            -(d_nodes[j] * (b - query)[:, None] + d_nodes[j + 1] * (query - a)[:, None])
            / (width**2)[:, None]
        )
    inside = (s > 0.0) & (s < 1.0)
    w = np.clip(s, 0.0, 1.0)
    step = values[j + 1] - values[j]
    d_w = np.where(inside[:, None], d_s, 0.0)
    value = values[j] + w * step
    d_value = d_values[j] + w[:, None] * (d_values[j + 1] - d_values[j]) + step[:, None] * d_w
    return value, d_value


def gait_sensitivity(
    gait: Gait, names=("stiffness", "angle"), *, dt_out: float = 1e-3, rtol: float = 1e-10
) -> GaitSensitivity:
    """The exact derivatives of a converged ``gait``'s start, half period, step length and
    one stance's ground reactions (sampled every ``dt_out`` s) with respect to ``names``
    (ModelParameters fields among FIELDS)."""
    if not gait.converged:
        raise ValueError("parameter sensitivities need a converged gait")
    unknown = [n for n in names if n not in FIELDS]
    if unknown:
        raise ValueError(f"no sensitivity for {unknown}: choose from {', '.join(FIELDS)}")
    p = gait.params.to_array()
    pcols = np.array([FIELDS.index(n) for n in names], dtype=np.int64)
    npar = pcols.size
    n_u = lay.N_UNKNOWNS
    ncol = n_u + npar
    x0 = np.zeros(lay.N_SS)
    x0[lay.SS_L], x0[lay.SS_THETA_DOT] = gait.initial_L, gait.initial_theta_dot
    capacity = int(2.0 * gait.half_period / dt_out) + EXTRA_ROWS
    width = recorded_width(lay.N_DS * (1 + ncol), lay.N_DS)
    rec_t, rec_y = np.empty(capacity), np.empty((capacity, width))
    rec_phase, rec_count = np.empty(capacity, dtype=np.int64), np.zeros(1, dtype=np.int64)
    summary, x_final = np.empty(lay.N_SUMMARY), np.empty(lay.N_SS)
    phi_final, step_grad, t_final_grad = np.empty((lay.N_SS, ncol)), np.empty(ncol), np.empty(ncol)
    outcome, _ = half_cycle(
        x0,
        p,
        gait_code(gait.kind),
        rtol,
        rtol * ATOL_PER_RTOL,
        T_MAX,
        ncol,
        pcols,
        dt_out,
        rec_t,
        rec_y,
        rec_phase,
        rec_count,
        summary,
        x_final,
        phi_final,
        step_grad,
        t_final_grad,
    )
    if outcome != lay.OUT_OK:
        raise ValueError(f"the gait's half cycle failed with sensitivities: {Outcome(outcome)}")
    jac = np.full((lay.N_RESIDUALS, ncol), np.nan)
    residual_jacobian(summary, phi_final, step_grad, t_final_grad, n_u, jac)
    du = -np.linalg.lstsq(jac[:, :n_u], jac[:, n_u:], rcond=None)[0]

    def total(grad):
        return grad[n_u:] + grad[:n_u] @ du

    count = int(rec_count[0])
    forces, d_forces, d_time = force_sensitivities(
        rec_t, rec_y, rec_phase, count, p, ncol, pcols, du
    )
    t = rec_t[:count]
    t_td, t_lo, half = (
        summary[k] for k in (lay.SUM_T_TOUCHDOWN, lay.SUM_T_LIFTOFF, lay.SUM_T_FINAL)
    )
    d_td = d_time[int(np.flatnonzero(t == t_td)[0])]
    d_lo = d_time[int(np.flatnonzero(t == t_lo)[0])]
    d_half = total(t_final_grad)
    # one stance as Gait.stance(): limb 2 from touchdown, then as limb 1 up to lift-off
    early, late = t >= t_td, t <= t_lo
    time = np.concatenate([t[early] - t_td, t[late] + half - t_td])
    d_stance_time = np.concatenate([d_time[early] - d_td, d_time[late] + d_half - d_td])
    contact = half + t_lo - t_td
    d_contact = d_half + d_lo - d_td
    order = np.argsort(time, kind="mergesort")
    time, d_stance_time = time[order], d_stance_time[order]
    fx = np.concatenate([forces[early, 2], forces[late, 0]])[order]
    fy = np.concatenate([forces[early, 3], forces[late, 1]])[order]
    d_fx = np.concatenate([d_forces[early, 2], d_forces[late, 0]])[order]
    d_fy = np.concatenate([d_forces[early, 3], d_forces[late, 1]])[order]
    scale = np.array([FIELD_SCALE[n] for n in names])
    return GaitSensitivity(
        tuple(names),
        du * scale,
        float(half),
        d_half * scale,
        float(summary[lay.SUM_STEP_LENGTH]),
        total(step_grad) * scale,
        100.0 * time / contact,
        100.0 * (d_stance_time * contact - time[:, None] * d_contact) / contact**2 * scale,
        fx,
        fy,
        d_fx * scale,
        d_fy * scale,
    )
