"""Compiled evaluation of recorded half-cycle samples: both limbs, the mass, ground reactions,
COP and energy, one row per sample (columns :data:`COLUMNS`).

Ground x is measured from roller 1's origin c1 = 0 (the mass is over it at t = 0); roller 2's
origin is c2 = step length.  A limb not in contact is the massless swing limb held at
theta = -Theta, L = L0 with zero reaction and no COP (NaN).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..generated import layout as lay
from ..generated.double_support import ds_energy
from ..generated.limb import limb_outputs
from ..generated.single_support import ss_energy
from ..generated.transitions import liftoff_reset
from .phases import DS, SS1

#: Columns of :attr:`Trajectory.data` (units in brackets).
COLUMNS = (
    "t", "phase",
    "theta1", "L1", "theta1_dot", "L1_dot", "theta2", "L2", "theta2_dot", "L2_dot",
    "x", "y", "x_dot", "y_dot",
    "fx1", "fy1", "fx2", "fy2",
    "cop1", "cop2",
    "kinetic_energy", "spring_energy", "gravitational_energy", "total_energy",
    "constraint_x", "constraint_y",
)
UNITS = dict(t="s", phase="0 SS1, 1 DS, 2 SS2", theta1="rad", L1="m", theta1_dot="rad/s",
             L1_dot="m/s", theta2="rad", L2="m", theta2_dot="rad/s", L2_dot="m/s", x="m", y="m",
             x_dot="m/s", y_dot="m/s", fx1="N", fy1="N", fx2="N", fy2="N", cop1="m", cop2="m",
             kinetic_energy="J", spring_energy="J", gravitational_energy="J", total_energy="J",
             constraint_x="m", constraint_y="m")
_COL = {name: i for i, name in enumerate(COLUMNS)}
# first column of each group (groups are contiguous in COLUMNS)
C_T, C_PHASE, C_LIMB1, C_LIMB2, C_MASS = (_COL[n] for n in ("t", "phase", "theta1", "theta2", "x"))
C_F1, C_F2, C_COP1, C_COP2 = (_COL[n] for n in ("fx1", "fx2", "cop1", "cop2"))
C_KINETIC, C_SPRING, C_GRAVITY, C_TOTAL, C_CONSTRAINT = (_COL[n] for n in (
    "kinetic_energy", "spring_energy", "gravitational_energy", "total_energy", "constraint_x"))


@njit(cache=True, error_model="numpy")
def evaluate_samples(rec_t, rec_y, rec_phase, count, p, step_length):
    """Table (count, len(COLUMNS)) of every recorded sample."""
    out = np.full((count, len(COLUMNS)), np.nan)
    L0 = p[lay.P_H] - p[lay.P_R]
    swing = np.array([-p[lay.P_THETA], L0, 0.0, 0.0])
    o1 = np.empty(7)
    o2 = np.empty(7)
    limb2 = np.empty(4)
    for i in range(count):
        phase = rec_phase[i]
        x = rec_y[i]
        out[i, C_T] = rec_t[i]
        out[i, C_PHASE] = phase
        if phase == DS:
            limb1 = x[:4]
            liftoff_reset(x, p, limb2)
            total = ds_energy(x, p)
        elif phase == SS1:
            limb1 = x[:4]
            limb2[:] = swing
            total = ss_energy(x, p)
        else:
            limb1 = swing
            limb2[:] = x[:4]
            total = ss_energy(x, p)
        out[i, C_LIMB1:C_LIMB1 + 4] = limb1
        out[i, C_LIMB2:C_LIMB2 + 4] = limb2
        limb_outputs(limb1, p, o1)
        limb_outputs(limb2, p, o2)
        if phase == SS1 or phase == DS:   # mass kinematics through limb 1 (origin 0)
            out[i, C_MASS:C_MASS + 4] = o1[:4]
            out[i, C_F1:C_F1 + 2] = o1[4:6]
            out[i, C_COP1] = o1[6]
        else:
            out[i, C_F1:C_F1 + 2] = 0.0
        if phase != SS1:                  # limb 2 in contact, origin at the step length
            if phase != DS:
                out[i, C_MASS:C_MASS + 4] = o2[:4]
                out[i, C_MASS] += step_length
            out[i, C_F2:C_F2 + 2] = o2[4:6]
            out[i, C_COP2] = step_length + o2[6]
        else:
            out[i, C_F2:C_F2 + 2] = 0.0
        if phase == DS:
            out[i, C_CONSTRAINT] = o1[0] - (step_length + o2[0])
            out[i, C_CONSTRAINT + 1] = o1[1] - o2[1]
        else:
            out[i, C_CONSTRAINT:C_CONSTRAINT + 2] = 0.0
        vx = out[i, C_MASS + 2]
        vy = out[i, C_MASS + 3]
        out[i, C_KINETIC] = 0.5 * p[lay.P_M] * (vx * vx + vy * vy)
        out[i, C_SPRING] = 0.5 * p[lay.P_K] * ((L0 - limb1[1]) ** 2 + (L0 - limb2[1]) ** 2)
        out[i, C_GRAVITY] = p[lay.P_M] * p[lay.P_G] * out[i, C_MASS + 1]
        out[i, C_TOTAL] = total
    return out
