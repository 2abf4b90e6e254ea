"""The damped, actuated leg (variant ``damped_actuated``): its generalized forces and what they add.

Each stance limb i, with coordinates q_i = (L_i, theta_i) and rest length L0_i, carries besides
its spring (derive/layout.py, docs/physics.md):

* a compression-weighted damper along the limb, F_d = -b (L0_i - L_i) L_i' (N): zero at
  touchdown and lift-off, where L_i = L0_i, so the force stays continuous there;
* a hip torque tau on its angle theta_i (N m), + forward (it does work tau theta_i');
* push-off: the trailing limb's rest length is L0 + dL in double support, so its spring pushes
  K dL harder (L0_i = L0 + dL there, L0 elsewhere).

Their virtual work dW = Q_i . dq_i gives the generalized forces on each limb's own coordinates,

    Q_i = (K (L0_i - L0) - b (L0_i - L_i) L_i',  tau)          ((L, theta) order of Eq. 2),

the spring's own K (L0 - L_i) being in the Lagrangian already.  The Lagrange equations become
d/dt dL/dq' - dL/dq = Q; in double support q2 follows q1 through the closed loop, dq2 = J dq1
(Eq. 2), so the forces on the independent coordinates q1 are Q1 + J^T Q2 (the chain rule that
:mod:`derive.lagrange` applies to the potential).  The mass matrix of Eq. 1 is unchanged, so the
forces add the accelerations mass_matrix^-1 (Q1 + J^T Q2) to the paper's: at b = tau = dL = 0
they add exactly zero, and the generated kernels of the paper's model are untouched (the
compiled core adds these only when one of the three is set).

The axial force of a limb, spring plus damper, is (L0_i - L_i)(K - b L_i'): it vanishes where
the limb reaches its rest length, so lift-off and leading-limb unloading stay the guards
L_i = L0_i.  The limb's push on the mass F_i (its ground reaction, the limb being massless) is
the force whose virtual work is the limb's: F_i . dr/dL_i = Q_L, F_i . dr/dtheta_i = Q_theta; with
tau != 0 it is no longer on the line from the centre of pressure to the mass.  The energy of
Eq. 4 with each spring at its own rest length changes at the rate of the damper and actuator
power, sum_i [-b (L0_i - L_i) L_i'^2 + tau theta_i'], and by the push-off's rest-length step
(1/2 K [(L0 + dL - L1)^2 - (L0 - L1)^2]) at touchdown.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from .constraint import leading_rates, velocity_jacobian
from .kinematics import mass_position
from .lagrange import matrix_form, solve_2x2
from .symbols import (
    L0,
    LEADING,
    STANCE,
    TRAILING,
    K,
    Limb,
    damping,
    hip_torque,
    push_off,
    rename_limb,
)

#: Rest-length offset of a limb (m): push_off for the trailing limb in double support, else 0.
#: A symbol of its own in the limb kernels (a scalar argument), so one kernel serves both limbs.
rest_offset = sp.Symbol("rest_offset", real=True)


def generalized_forces(limb: Limb, offset=0, length_rate=None) -> sp.Matrix:
    """(Q_L in N, Q_theta in N m) of the damper, hip torque and push-off on ``limb``'s own
    (L, theta); ``offset`` is its rest-length offset, ``length_rate`` its L' (default the
    limb's own rate symbol)."""
    rate = limb.L_dot if length_rate is None else length_rate
    rest = L0 + offset
    return sp.Matrix([K * offset - damping * (rest - limb.L) * rate, hip_torque])


def limb_power(limb: Limb, offset=0, length_rate=None, angle_rate=None) -> sp.Expr:
    """Power of the damper and actuators on ``limb`` in W: Q . q' (the damper's share <= 0)."""
    l_rate = limb.L_dot if length_rate is None else length_rate
    a_rate = limb.theta_dot if angle_rate is None else angle_rate
    rest = L0 + offset
    return -damping * (rest - limb.L) * l_rate**2 + hip_torque * a_rate


def _accelerations(forces: sp.Matrix) -> sp.Matrix:
    """(theta'', L'') that generalized forces (rows: L equation, theta equation) add."""
    mass_matrix, _ = matrix_form()
    return solve_2x2(mass_matrix, forces)


@cache
def single_support_forces() -> sp.Matrix:
    """Q on the stance limb's (L, theta) in single support (rest length L0)."""
    return generalized_forces(STANCE)


@cache
def single_support_accelerations() -> sp.Matrix:
    """(theta'', L'') the damper and hip torque add in single support."""
    forces = rename_limb(single_support_forces(), STANCE, TRAILING)
    acc = _accelerations(forces).applyfunc(lambda e: sp.simplify(e))
    return rename_limb(acc, TRAILING, STANCE)


@cache
def double_support_forces() -> sp.Matrix:
    """Q1 + J^T Q2 on the trailing limb's (L1, theta1): push-off and both limbs' dampers and
    hip torques, the leading limb's mapped through the closed loop (Eq. 2)."""
    l2_dot, _ = leading_rates()
    trailing = generalized_forces(TRAILING, push_off)
    leading = generalized_forces(LEADING, 0, l2_dot)
    return trailing + velocity_jacobian().T * leading


@cache
def double_support_accelerations() -> sp.Matrix:
    """(theta1'', L1'') the push-off, dampers and hip torques add in double support."""
    return _accelerations(double_support_forces())


def push_off_energy() -> sp.Expr:
    """Energy (J) the push-off adds to Eq. 4 in double support: the trailing spring measured
    from its rest length L0 + dL instead of L0."""
    return sp.expand(K * (L0 + push_off - TRAILING.L) ** 2 / 2 - K * (L0 - TRAILING.L) ** 2 / 2)


def single_support_power() -> sp.Expr:
    """dE/dt of single support in W."""
    return limb_power(STANCE)


def double_support_power() -> sp.Expr:
    """dE/dt of double support in W (the leading limb's rates through Eq. 2)."""
    l2_dot, theta2_dot = leading_rates()
    return limb_power(TRAILING, push_off) + limb_power(LEADING, 0, l2_dot, theta2_dot)


def limb_force() -> sp.Matrix:
    """(Fx, Fy) in N that the damper, hip torque and push-off add to one limb's push on the
    mass (its ground reaction): F . dr/dq = Q, solved (rest-length offset ``rest_offset``)."""
    position = mass_position(STANCE)
    d_position = position.jacobian(sp.Matrix([STANCE.L, STANCE.theta]))  # columns dr/dL, dr/dth
    forces = generalized_forces(STANCE, rest_offset)
    force = d_position.T.LUsolve(forces)
    return force.applyfunc(lambda e: sp.simplify(e))
