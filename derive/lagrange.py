"""Equations of motion by Euler-Lagrange with the chain rule through L2(L1, theta1) (A.7-A.10).

The Lagrangian depends on (L1, L2, theta1); in double support L2 is a function of the
trailing limb's configuration through the closed loop, with partials dL2/dL1 = J[0, 0] and
dL2/dtheta1 = J[0, 1] of :func:`derive.constraint.velocity_jacobian`.  In single support the
swing spring is slack (L2 = L0) and those terms vanish.  The result is arranged as Eq. 1:

    mass_matrix * (theta1'', L1'') = forcing.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from .constraint import velocity_jacobian
from .kinematics import lagrangian
from .symbols import L0, LEADING, STANCE, TRAILING, rename_limb, t


@cache
def euler_lagrange_residuals() -> tuple[sp.Expr, sp.Expr]:
    """Left-hand sides of A.9 (the L1 equation) and A.10 (the theta1 equation), each = 0."""
    lag = lagrangian()
    limb = TRAILING
    d_lag_d_L2 = lag.diff(LEADING.L)
    jac = velocity_jacobian()
    residuals = []
    for coordinate, rate, d_L2_d_coordinate in (
        (limb.L, limb.L_dot, jac[0, 0]),
        (limb.theta, limb.theta_dot, jac[0, 1]),
    ):
        momentum_t = limb.to_functions(lag.diff(rate))
        d_dt_momentum = limb.to_symbols(momentum_t.diff(t))
        generalised = lag.diff(coordinate) + d_lag_d_L2 * d_L2_d_coordinate
        residuals.append(sp.expand(d_dt_momentum) - sp.expand(generalised))
    return residuals[0], residuals[1]


@cache
def matrix_form() -> tuple[sp.Matrix, sp.Matrix]:
    """(mass_matrix, forcing) of Eq. 1, rows (L1 equation, theta1 equation), unknowns
    (theta1'', L1'')."""
    accelerations = (TRAILING.theta_ddot, TRAILING.L_ddot)
    rows = euler_lagrange_residuals()
    mass_matrix = sp.Matrix([[sp.expand(r).coeff(a) for a in accelerations] for r in rows])
    zero_acc = {a: 0 for a in accelerations}
    forcing = sp.Matrix([-r.subs(zero_acc) for r in rows])
    return mass_matrix, forcing


def solve_2x2(mass_matrix: sp.Matrix, forcing: sp.Matrix) -> sp.Matrix:
    """Cramer's rule; det = -M^2 (L1 + R cos theta1)^2 is simplified explicitly."""
    det = sp.factor(sp.trigsimp(mass_matrix.det()))
    adjugate = mass_matrix.adjugate()
    return (adjugate * forcing) / det


@cache
def double_support_accelerations() -> sp.Matrix:
    """(theta1'', L1'') in double support, as functions of the six DS states and rates."""
    mass_matrix, forcing = matrix_form()
    return solve_2x2(mass_matrix, forcing)


@cache
def single_support_accelerations() -> sp.Matrix:
    """(theta'', L'') of the stance limb in single support (swing spring slack, L2 = L0)."""
    mass_matrix, forcing = matrix_form()
    forcing = forcing.subs(LEADING.L, L0)
    acc = solve_2x2(mass_matrix, forcing).applyfunc(lambda e: sp.simplify(e))
    return rename_limb(acc, TRAILING, STANCE)
