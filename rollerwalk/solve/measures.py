"""A gait's measures (docs/conventions.md), computed from its simulated half cycle.

Each function takes a :class:`~rollerwalk.solve.records.HalfCycle` ``half`` (the gait's,
from the upright start of limb 1 to that of limb 2) and, where a measure needs them, the
model's parameters; :class:`~rollerwalk.solve.records.Gait` reads them as properties.
"""

from __future__ import annotations

import math

import numpy as np

from ..generated import layout as lay
from ..generated.single_support import ss_energy
from ..generated.transitions import cop_excursion as _cop_excursion
from ..generated.transitions import touchdown_angle
from ..model.parameters import ModelParameters


def cadence(half) -> float:
    """Steps per second, 1 / t_f."""
    return 1.0 / half.half_period


def speed(half) -> float:
    """Mean forward speed, step length / t_f (m/s)."""
    return half.step_length / half.half_period


def double_support_time(half) -> float:
    """Both limbs on the ground, s (0 for a run)."""
    return max(half.liftoff_time - half.touchdown_time, 0.0)


def flight_time(half) -> float:
    """Both limbs off the ground, s (0 for a walk)."""
    return max(half.touchdown_time - half.liftoff_time, 0.0)


def stance_time(half) -> float:
    """Touchdown to lift-off of one limb (contact time): t_f + double-support time -
    flight time (s)."""
    return half.half_period + (half.liftoff_time - half.touchdown_time)


def duty_factor(half) -> float:
    """Fraction of the stride a limb is on the ground, stance time / (2 t_f): above 1/2
    for a walk, below for a run."""
    return stance_time(half) / (2.0 * half.half_period)


def touchdown_angle_rad(params: ModelParameters, half) -> float:
    """The swing limb's angle from the vertical at touchdown, Theta - omega t_td (rad; the
    generated touchdown_angle)."""
    return touchdown_angle(params.to_array(), half.touchdown_time)


def cop_excursion(params: ModelParameters, half) -> float:
    """Distance the contact point rolls in one stance, R (theta_liftoff + Theta_td), m (the
    generated cop_excursion)."""
    return _cop_excursion(params.to_array(), half.theta1_liftoff, half.touchdown_time)


def peak_compression(params: ModelParameters, trajectory) -> float:
    """L0 - L_min (m): the stance spring's largest compression over a
    :class:`~rollerwalk.solve.trajectory.Trajectory`'s samples."""
    data = trajectory.data
    if not len(data):
        raise ValueError("the peak compression needs trajectory samples: solve with dt_out > 0")
    shortest = min(np.nanmin(data[:, lay.COL_L1]), np.nanmin(data[:, lay.COL_L2]))
    return params.slack_length - float(shortest)


def damping_ratio(params: ModelParameters, compression: float) -> float:
    """zeta = b (L0 - L_min) / (2 sqrt(K M)) at a peak ``compression`` (m): the leg damper's
    coefficient there against the critical damping of the leg spring and the mass."""
    return params.damping * compression / (2.0 * math.sqrt(params.stiffness * params.mass))


def total_energy(params: ModelParameters, L: float, theta_dot: float, L_dot: float) -> float:
    """Eq. 4 in J at the upright state (L m, theta_dot rad/s, L_dot m/s) of limb 1."""
    x0 = np.zeros(lay.N_SS)
    x0[lay.SS_L], x0[lay.SS_THETA_DOT] = L, theta_dot
    x0[lay.SS_L_DOT] = L_dot
    return float(ss_energy(x0, params.to_array()))


def _stance_forces(half):
    """One full stance of a limb by periodicity, unsorted: the leading limb 2 from its
    touchdown to the end, then the same stance continued as limb 1 from t = 0 to lift-off.
    Returns the two sample slices and Fx, Fy (N) in that order."""
    if half.trajectory is None:
        raise ValueError(
            "this gait was solved without samples (dt_out=0): solve with "
            "dt_out > 0 for its stance and peak forces"
        )
    data = half.trajectory.data
    time = data[:, lay.COL_T]  # in sampling order (non-decreasing: events recur)
    early = slice(int(time.searchsorted(half.touchdown_time, "left")), None)  # t >= t_td
    late = slice(0, int(time.searchsorted(half.liftoff_time, "right")))  # t <= t_lo
    fx = np.concatenate([data[early, lay.COL_FX2], data[late, lay.COL_FX1]])
    fy = np.concatenate([data[early, lay.COL_FY2], data[late, lay.COL_FY1]])
    return early, late, fx, fy


def stance(half) -> dict[str, np.ndarray]:
    """One full stance of a limb: time (s) and % stance from its touchdown, Fx, Fy (N) and
    COP (m, from the limb's roller origin)."""
    data = half.trajectory.data
    early, late, fx, fy = _stance_forces(half)
    time = np.concatenate(
        [
            data[early, lay.COL_T] - half.touchdown_time,
            data[late, lay.COL_T] + half.half_period - half.touchdown_time,
        ]
    )
    cop = np.concatenate([data[early, lay.COL_COP2] - half.step_length, data[late, lay.COL_COP1]])
    order = np.argsort(time, kind="mergesort")
    time = time[order]
    return dict(
        time=time,
        percent=100.0 * time / stance_time(half),
        fx=fx[order],
        fy=fy[order],
        cop=cop[order],
    )


def peak_forces_bw(half, body_weight: float) -> dict[str, float]:
    """Peak Fy, peak Fx (propulsive) and min Fx (braking) of one stance, in body weights
    (``body_weight`` N)."""
    _, _, fx, fy = _stance_forces(half)
    return dict(
        peak_fy_bw=float(fy.max() / body_weight),
        peak_fx_bw=float(fx.max() / body_weight),
        min_fx_bw=float(fx.min() / body_weight),
    )
