"""Every numbered equation of the paper exactly as printed, typos included.

Transcribed from ``../shared/seed/`` (J Biomech Eng 2009, 131:011013): Eq. 1-4, A.1-A.10,
B.1-B.5.  Nothing here is corrected; :mod:`derive.audit` compares each with the derivation.
Each printed relation is stored as the residual ``lhs - rhs`` (or a matrix of them), with the
printed left-hand side written in plain symbols where the paper names a quantity (TE, V, ...).
"""

from __future__ import annotations

import sympy as sp

from .symbols import L0, LEADING, STANCE, TRAILING, K, M, R, g, t

th1, L1, th1d, L1d, th1dd, L1dd = (
    TRAILING.theta,
    TRAILING.L,
    TRAILING.theta_dot,
    TRAILING.L_dot,
    TRAILING.theta_ddot,
    TRAILING.L_ddot,
)
th2, L2, th2d, L2d, th2dd, L2dd = (
    LEADING.theta,
    LEADING.L,
    LEADING.theta_dot,
    LEADING.L_dot,
    LEADING.theta_ddot,
    LEADING.L_ddot,
)
#: Named left-hand sides of the printed equations.
TE, V, T, LAG, PHI, F_L, F_THETA, F_X, F_Y = sp.symbols(
    "TE V T Lagrangian varphi F_L F_theta F_x F_y", real=True
)
#: The generic limb (i) of Appendix B.
theta, L = STANCE.theta, STANCE.L

S12, C12 = sp.sin(th1 - th2), sp.cos(th1 - th2)
DEN = L2 + R * sp.cos(th2)
#: A.5 and A.6 as printed (also the first row of Eq. 2).
A5_RHS = (L2 * C12 + R * sp.cos(th1)) / DEN
A6_RHS = (R * L2 * sp.sin(th2) - L1 * L2 * S12 - R * L1 * sp.sin(th1)) / DEN

EQ1_MASS = sp.Matrix(
    [
        [M * R * sp.sin(th1), M],
        [M * L1**2 + 2 * M * L1 * R * sp.cos(th1) + M * R**2, M * R * sp.sin(th1)],
    ]
)
EQ1_FORCING = sp.Matrix(
    [
        -M * R * th1d**2 * sp.cos(th1)
        + M * L1 * th1d**2
        + M * th1d**2 * R * sp.cos(th1)
        - M * g * sp.cos(th1)
        + K * L0
        - K * L1
        + (K * L0 - K * L2) * A5_RHS,
        -2 * M * L1 * L1d * th1d
        - 3 * M * L1d * th1d * R * sp.cos(th1)
        + M * L1 * th1d**2 * R * sp.sin(th1)
        + M * L1d * R * th1d * sp.cos(th1)
        + M * g * L1 * sp.sin(th1)
        + (K * L0 - K * L2) * A6_RHS,
    ]
)
EQ1_ACCELERATIONS = sp.Matrix([th1dd, L1dd])

EQ2_JACOBIAN = sp.Matrix([[A5_RHS, A6_RHS], [S12 / DEN, (R * sp.cos(th2) + L1 * C12) / DEN]])

EQ3_MATRIX = sp.Matrix(
    [
        [
            L2 * th1d * (L2 * th2d * C12 - L2d * S12) / th2d**2,
            -L2
            * (
                L2 * th2d * L1 * th1d * S12
                - L2 * th2d * L1d * C12
                + L2d * L1 * th1d * C12
                + L2d * L1d * S12
            )
            / th2d**2,
        ],
        [th1d * th2d * S12 / L2, th2d * (L1 * th1d * C12 + L1d * S12) / L2],
    ]
)

A2_COMPONENTS = sp.Matrix(
    [
        L1 * th1d + R * th1d * sp.cos(th1),  # along e_theta1
        L1d + R * th1d * sp.sin(th1),
    ]
)  # along e_L1
A3_RHS = M * (A2_COMPONENTS[0] ** 2 + A2_COMPONENTS[1] ** 2) / 2
A1_RHS = K * (L0 - L1) ** 2 / 2 + K * (L0 - L2) ** 2 / 2 + (R + L1 * sp.cos(th1)) * M * g
A4_RHS = (
    M
    * (
        L1**2 * th1d**2
        + 2 * L1 * th1d**2 * R * sp.cos(th1)
        + L1d**2
        + 2 * L1d * R * th1d * sp.sin(th1)
        + R**2 * th1d**2
    )
    / 2
    - M * g * R
    + M * g * L1 * sp.cos(th1)
    + K * L0**2
    - K * L0 * L1
    + K * L1**2 / 2
    - K * L0 * L2
    + K * L2**2 / 2
)
EQ4_RHS = (
    M * (A2_COMPONENTS[0] ** 2 + A2_COMPONENTS[1] ** 2) / 2
    + K * (L0 - L1) ** 2 / 2
    + K * (L0 - L2) ** 2 / 2
    + M * g * (R + L1 * sp.cos(th1))
)

A9_LHS = (
    M * (L1dd + R * th1dd * sp.sin(th1) + R * th1d**2 * sp.cos(th1))
    - M * L1 * th1d**2
    - M * th1d**2 * R * sp.cos(th1)
    + M * g * sp.cos(th1)
    - K * L0
    + K * L1
    - (K * L0 - K * L2) * A5_RHS
)
A10_LHS = (
    M * L1**2 * th1dd
    + 2 * M * L1 * th1dd * R * sp.cos(th1)
    + M * R**2 * th1dd
    + M * L1dd * R * sp.sin(th1)
    + 2 * M * L1 * L1d * th1d
    + 3 * M * L1d * th1d * R * sp.cos(th1)
    - M * L1 * th1d**2 * R * sp.sin(th1)
    - M * L1d * R * th1d * sp.cos(th1)
    - M * g * L1 * sp.sin(th1)
    - (K * L0 - K * L2) * A6_RHS
)

B1_RHS = sp.atan(L * sp.sin(theta) / (R + L * sp.cos(theta)))
B2_RHS = K * (L0 - L)
B3_RHS = -F_L * sp.tan(theta - PHI)
B4_RHS = sp.sqrt(F_L**2 + F_THETA**2) * sp.sin(PHI)
B5_RHS = sp.sqrt(F_L**2 + F_THETA**2) * sp.cos(PHI)


def euler_lagrange_operator(lagrangian, coordinate, rate, d_L2_d_coordinate):
    """A.7 / A.8 as printed: d/dt(dLag/d rate) - [dLag/d q + dLag/dL2 * dL2/dq]."""
    momentum_t = TRAILING.to_functions(lagrangian.diff(rate))
    d_dt = TRAILING.to_symbols(momentum_t.diff(t))
    return d_dt - (lagrangian.diff(coordinate) + lagrangian.diff(L2) * d_L2_d_coordinate)
