"""Compiled evaluation of recorded half-cycle samples: both limbs, the mass, ground reactions,
COP and energy, one row per sample (columns :data:`COLUMNS`).

Ground x is measured from roller 1's origin c1 = 0 (the mass is over it at t = 0); roller 2's
origin is c2 = step length.  A limb not in contact is the massless swing limb held at
theta = -(Theta - omega t), L = L0 (derive/variants.py; after it leaves the ground it is shown
at its next upright start) with zero reaction and no COP (NaN); in flight the mass columns
are the flight state itself.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..generated import layout as lay
from ..generated.double_support import ds_energy, ds_energy_parts, ds_push_off_energy, ds_rhs
from ..generated.flight import fl_energy, fl_energy_parts
from ..generated.limb import (
    limb_outputs,
    limb_outputs_jacobian,
    limb_outputs_parameter_jacobian,
    swing_limb_state,
)
from ..generated.single_support import ss_energy, ss_energy_parts, ss_rhs
from ..generated.transitions import (
    liftoff_reset,
    liftoff_reset_jacobian,
    liftoff_reset_parameter_jacobian,
)
from .actuation import (
    add_limb_output_derivatives,
    add_limb_outputs,
    add_rates,
    is_actuated,
    rest_offset,
)
from .phases import DS, FL, SS1
from .records import FORCE_FX1, FORCE_FX2, FORCE_FY1, FORCE_FY2, N_FORCES, GroundReactions

#: Columns of :attr:`Trajectory.data` and their units (derive/layout.py TRAJECTORY_COLUMNS).
COLUMNS = lay.COLUMN_NAMES
UNITS = dict(zip(lay.COLUMN_NAMES, lay.COLUMN_UNITS))
#: Each limb's columns follow the single-support state order, the mass columns the order of
#: limb_outputs, the energy columns ENERGY_PARTS (checked when this module loads).
_LIMB_COLUMNS = (
    (lay.COL_THETA1, lay.COL_L1, lay.COL_THETA1_DOT, lay.COL_L1_DOT),
    (lay.COL_THETA2, lay.COL_L2, lay.COL_THETA2_DOT, lay.COL_L2_DOT),
)
assert all(cols == tuple(range(cols[0], cols[0] + lay.N_SS)) for cols in _LIMB_COLUMNS)
assert (lay.COL_X, lay.COL_Y, lay.COL_X_DOT, lay.COL_Y_DOT) == tuple(
    lay.COL_X + k for k in (lay.LIMB_X, lay.LIMB_Y, lay.LIMB_X_DOT, lay.LIMB_Y_DOT)
)
assert (lay.COL_KINETIC_ENERGY, lay.COL_SPRING_ENERGY, lay.COL_GRAVITATIONAL_ENERGY) == tuple(
    lay.COL_KINETIC_ENERGY + k
    for k in (lay.ENERGY_KINETIC, lay.ENERGY_SPRING, lay.ENERGY_GRAVITATIONAL)
)
assert (lay.FL_X, lay.FL_Y, lay.FL_X_DOT, lay.FL_Y_DOT) == (
    lay.LIMB_X,
    lay.LIMB_Y,
    lay.LIMB_X_DOT,
    lay.LIMB_Y_DOT,
)
_N_MASS = lay.LIMB_Y_DOT + 1


@njit(cache=True, error_model="numpy", inline="always")
def _put(row, start, values, count):
    """row[start : start + count] = values[:count], element by element: an array assigned to
    a slice compiles numba's broadcasting check and its error message (~2 s of a first run).
    Inlined: its callers pass literal layout offsets, each of which would compile a copy."""
    for k in range(count):
        row[start + k] = values[k]


@njit(cache=True, error_model="numpy")
def evaluate_samples(samples, p, step_length):
    """Table (rows, N_COLUMNS) of every sample recorded in ``samples`` (a
    :data:`records.Samples`) of a half cycle of step length ``step_length`` (m): one loop, each
    column group (time and phase, limb outputs, energies, the swing limb) written from the
    kernels of its phase in place, so no per-sample buffers pass between helpers."""
    rec_t, rec_y, rec_phase, count = samples.t, samples.y, samples.phase, samples.count[0]
    out = np.full((count, lay.N_COLUMNS), np.nan)
    swing = np.empty(lay.N_SS)
    waiting = np.empty(lay.N_SS)  # limb 1 after lift-off, shown at its next upright start
    swing_limb_state(p, 0.0, waiting)
    o1 = np.empty(lay.N_LIMB_OUTPUTS)
    o2 = np.empty(lay.N_LIMB_OUTPUTS)
    energy = np.empty(lay.N_ENERGY_PARTS)
    limb2 = np.empty(lay.N_SS)
    for i in range(count):
        phase = rec_phase[i]
        x = rec_y[i]
        out[i, lay.COL_T] = rec_t[i]
        out[i, lay.COL_PHASE] = phase
        if phase == DS:
            limb1 = x[: lay.N_SS]
            liftoff_reset(x, p, limb2)
            total = ds_energy(x, p)
            ds_energy_parts(x, p, energy)
            if is_actuated(p):  # the trailing spring from its rest length L0 + dL
                added = ds_push_off_energy(x, p)
                total += added
                energy[lay.ENERGY_SPRING] += added
        elif phase == FL:
            limb1 = waiting
            swing_limb_state(p, rec_t[i], swing)
            _put(limb2, 0, swing, lay.N_SS)
            total = fl_energy(x, p)
            fl_energy_parts(x, p, energy)
        elif phase == SS1:
            limb1 = x[: lay.N_SS]
            swing_limb_state(p, rec_t[i], swing)
            _put(limb2, 0, swing, lay.N_SS)
            total = ss_energy(x, p)
            ss_energy_parts(x, p, energy)
        else:
            limb1 = waiting
            _put(limb2, 0, x, lay.N_SS)
            total = ss_energy(x, p)
            ss_energy_parts(x, p, energy)
        row = out[i]
        _put(row, lay.COL_THETA1, limb1, lay.N_SS)
        _put(row, lay.COL_THETA2, limb2, lay.N_SS)
        limb_outputs(limb1, p, o1)
        limb_outputs(limb2, p, o2)
        if phase == SS1 or phase == DS:
            add_limb_outputs(limb1, p, rest_offset(p, phase == DS), o1)
        if phase != SS1 and phase != FL:
            add_limb_outputs(limb2, p, 0.0, o2)
        if phase == SS1 or phase == DS:  # mass kinematics through limb 1 (origin 0)
            _put(row, lay.COL_X, o1, _N_MASS)
            out[i, lay.COL_FX1] = o1[lay.LIMB_FX]
            out[i, lay.COL_FY1] = o1[lay.LIMB_FY]
            out[i, lay.COL_COP1] = o1[lay.LIMB_X_COP]
        else:
            out[i, lay.COL_FX1] = 0.0
            out[i, lay.COL_FY1] = 0.0
        if phase == FL:  # the mass from limb 1's origin, no limb in contact
            _put(row, lay.COL_X, x, _N_MASS)
            out[i, lay.COL_FX2] = 0.0
            out[i, lay.COL_FY2] = 0.0
        elif phase != SS1:  # limb 2 in contact, origin at the step length
            if phase != DS:
                _put(row, lay.COL_X, o2, _N_MASS)
                out[i, lay.COL_X] += step_length
            out[i, lay.COL_FX2] = o2[lay.LIMB_FX]
            out[i, lay.COL_FY2] = o2[lay.LIMB_FY]
            out[i, lay.COL_COP2] = step_length + o2[lay.LIMB_X_COP]
        else:
            out[i, lay.COL_FX2] = 0.0
            out[i, lay.COL_FY2] = 0.0
        if phase == DS:
            out[i, lay.COL_CONSTRAINT_X] = o1[lay.LIMB_X] - (step_length + o2[lay.LIMB_X])
            out[i, lay.COL_CONSTRAINT_Y] = o1[lay.LIMB_Y] - o2[lay.LIMB_Y]
        else:
            out[i, lay.COL_CONSTRAINT_X] = 0.0
            out[i, lay.COL_CONSTRAINT_Y] = 0.0
        _put(row, lay.COL_KINETIC_ENERGY, energy, lay.N_ENERGY_PARTS)
        out[i, lay.COL_TOTAL_ENERGY] = total
    return out


#: Limb 1's and limb 2's first column (Fx; Fy follows) in force_sensitivities' tables: int64
#: values, not literals, so that _limb_force is compiled once for both.
_LIMB1_FORCES, _LIMB2_FORCES = np.int64(FORCE_FX1), np.int64(FORCE_FX2)
assert (FORCE_FY1, FORCE_FY2) == (FORCE_FX1 + 1, FORCE_FX2 + 1)


@njit(cache=True, error_model="numpy")
def _limb_force(limb, d_limb, limb_rate, p, trailing, pcols, row, column, table):
    """Fx, Fy of a limb in contact (state ``limb``, its total derivative ``d_limb`` (4, npar)
    and time derivative ``limb_rate``; ``trailing``: the trailing limb in double support, rest
    length L0 + push-off) into row ``row``, columns ``column``, ``column + 1`` of the
    :data:`records.GroundReactions` ``table``: the forces, their rates (N/s) and their
    parameter derivatives."""
    forces, rates, d_forces = table
    values = np.empty(lay.N_LIMB_OUTPUTS)
    jac = np.empty((lay.N_LIMB_OUTPUTS, lay.N_SS))
    jac_p = np.empty((lay.N_LIMB_OUTPUTS, lay.N_SENS))
    limb_outputs(limb, p, values)
    limb_outputs_jacobian(limb, p, jac)
    limb_outputs_parameter_jacobian(limb, p, jac_p)
    add_limb_outputs(limb, p, rest_offset(p, trailing), values)
    add_limb_output_derivatives(limb, p, trailing, jac, jac_p)
    for k, output in enumerate((lay.LIMB_FX, lay.LIMB_FY)):
        forces[row, column + k] = values[output]
        rate = 0.0
        for m in range(lay.N_SS):
            rate += jac[output, m] * limb_rate[m]
        rates[row, column + k] = rate
        for j in range(pcols.size):
            acc = jac_p[output, pcols[j]]
            for m in range(lay.N_SS):
                acc += jac[output, m] * d_limb[m, j]
            d_forces[row, column + k, j] = acc


@njit(cache=True, error_model="numpy")
def force_sensitivities(samples, p, columns, du):
    """Ground reactions of a sensitivity run's samples, their rates and their exact
    parameter derivatives.

    Rows of ``samples.y`` are the augmented state [x, dx/dq] at fixed sample times, for the
    sensitivity ``columns`` q (:data:`records.Columns`: the n_u unknowns, then the parameters
    ``pcols``); ``du`` (n_u, npar) is the gait's d(unknowns)/dp, through which the unknowns'
    columns are chained.  Returns a :data:`records.GroundReactions`: forces (rows, 4) in the
    FORCE_COLUMNS order (N, zero off the ground), their time derivatives along the trajectory
    (rows, 4; N/s), and their total parameter derivatives at the sample's time (rows, 4,
    npar).  One loop over the samples with the phase's kernels called in place: the chain
    rule through d(unknowns)/dp needs every buffer of the sample at once."""
    ncol, pcols = columns
    rec_y, rec_phase, count = samples.y, samples.phase, samples.count[0]
    npar = pcols.size
    n_u = ncol - npar
    n_forces = N_FORCES
    table = GroundReactions(
        np.zeros((count, n_forces)), np.zeros((count, n_forces)), np.zeros((count, n_forces, npar))
    )
    limb2 = np.empty(lay.N_SS)
    limb2_rate = np.empty(lay.N_SS)
    rate = np.empty(lay.N_DS)
    reset_jac = np.empty((lay.N_SS, lay.N_DS))
    reset_p = np.empty((lay.N_SS, lay.N_SENS))
    for i in range(count):
        phase = rec_phase[i]
        n = lay.N_DS if phase == DS else lay.N_SS
        x = rec_y[i, :n]
        d_x = np.empty((n, npar))  # total dx/dp: the unknowns' columns chained through du
        for k in range(n):
            for j in range(npar):
                acc = rec_y[i, n + k * ncol + n_u + j]
                for a in range(n_u):
                    acc += rec_y[i, n + k * ncol + a] * du[a, j]
                d_x[k, j] = acc
        if phase == FL:
            continue
        if phase == DS:
            ds_rhs(x, p, rate)
        else:
            ss_rhs(x, p, rate[: lay.N_SS])
        if is_actuated(p):
            add_rates(phase, x, p, rate)
        if phase == SS1 or phase == DS:
            limb1, d_limb1 = x[: lay.N_SS], d_x[: lay.N_SS]
            _limb_force(limb1, d_limb1, rate, p, phase == DS, pcols, i, _LIMB1_FORCES, table)
        if phase == DS:
            liftoff_reset(x, p, limb2)
            liftoff_reset_jacobian(x, p, reset_jac)
            liftoff_reset_parameter_jacobian(x, p, reset_p)
            d_limb2 = np.empty((lay.N_SS, npar))
            for k in range(lay.N_SS):
                acc_rate = 0.0
                for m in range(n):
                    acc_rate += reset_jac[k, m] * rate[m]
                limb2_rate[k] = acc_rate
                for j in range(npar):
                    acc = reset_p[k, pcols[j]]
                    for m in range(n):
                        acc += reset_jac[k, m] * d_x[m, j]
                    d_limb2[k, j] = acc
            _limb_force(limb2, d_limb2, limb2_rate, p, False, pcols, i, _LIMB2_FORCES, table)
        elif phase != SS1:
            _limb_force(x, d_x, rate, p, False, pcols, i, _LIMB2_FORCES, table)
    return table
