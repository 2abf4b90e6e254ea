"""The double-support closed loop (Eq. 2, Eq. 3, A.5-A.6), derived from the position constraint.

Both rollers are on the ground and carry the same mass, so the mass position through limb 1
(roller origin c1 = 0) equals the mass position through limb 2 (origin c2):

    Phi(q1, q2) = r(q1; 0) - r(q2; c2) = 0,      q_i = (L_i, theta_i)  (the order of Eq. 2).

Differentiating once gives the velocity Jacobian q2' = J q1' (Eq. 2); differentiating that
gives the acceleration coupling q2'' = J q1'' + (dJ/dt) q1' (the correct counterpart of Eq. 3).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from .kinematics import mass_position
from .symbols import LEADING, TRAILING

#: Step length parameter: ground x of roller 2's origin relative to roller 1's.
c2 = sp.Symbol("c2", real=True)


def position_constraint() -> sp.Matrix:
    """Phi = r(limb 1) - r(limb 2), zero throughout double support (m)."""
    return mass_position(TRAILING) - mass_position(LEADING, c2)


def _q(limb):
    return sp.Matrix([limb.L, limb.theta])


def _qdot(limb):
    return sp.Matrix([limb.L_dot, limb.theta_dot])


def _qddot(limb):
    return sp.Matrix([limb.L_ddot, limb.theta_ddot])


@cache
def velocity_jacobian() -> sp.Matrix:
    """J with (L2', theta2') = J (L1', theta1') from dPhi/dt = 0 (Eq. 2, A.5, A.6)."""
    phi = position_constraint()
    d_phi_d_q1 = phi.jacobian(_q(TRAILING))
    d_phi_d_q2 = phi.jacobian(_q(LEADING))
    jac = -d_phi_d_q2.LUsolve(d_phi_d_q1)
    return jac.applyfunc(lambda e: sp.factor(sp.trigsimp(sp.simplify(e))))


def leading_rates() -> sp.Matrix:
    """(L2', theta2') in terms of the trailing limb's rates and both configurations."""
    return velocity_jacobian() * _qdot(TRAILING)


@cache
def jacobian_rate_times_rates() -> sp.Matrix:
    """(dJ/dt) q1', the velocity-product term of the acceleration coupling."""
    jac = velocity_jacobian()
    q1dot = _qdot(TRAILING)
    q2dot = leading_rates()
    jac_dot = sp.zeros(2, 2)
    for coordinate, rate in zip(list(_q(TRAILING)) + list(_q(LEADING)), list(q1dot) + list(q2dot)):
        jac_dot += jac.diff(coordinate) * rate
    return jac_dot * q1dot


def leading_accelerations() -> sp.Matrix:
    """(L2'', theta2'') = J (L1'', theta1'') + (dJ/dt)(L1', theta1'): Eq. 3 as it should read."""
    return velocity_jacobian() * _qddot(TRAILING) + jacobian_rate_times_rates()


def rates_and_accelerations_symbols():
    """The symbol vectors (q1', q1'', q2', q2'') in Eq. 2's (L, theta) order."""
    return _qdot(TRAILING), _qddot(TRAILING), _qdot(LEADING), _qddot(LEADING)
