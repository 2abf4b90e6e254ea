"""The derivation checked against itself by independent routes.

* Lagrange (chain rule through L2(L1, theta1)) vs Newton for the mass with two-force-member
  limbs (derive/cartesian.py): symbolically in single support, at 1000 random admissible
  states to 1e-12 relative in double support.
* The closed loop: the derived Jacobian keeps the position constraint stationary, and the
  leading limb's accelerations from the constraint equal those of the Newton route.
* Energy: dTE/dt = 0 along both phases' vector fields.
"""

import numpy as np
import pytest
import sympy as sp

from derive.cartesian import limb_accelerations, mass_acceleration
from derive.constraint import leading_accelerations, position_constraint, velocity_jacobian
from derive.kernels import DS_STATE, SS_STATE, double_support_rhs, single_support_rhs
from derive.kinematics import total_energy
from derive.lagrange import double_support_accelerations, matrix_form, single_support_accelerations
from derive.sampling import evaluate, max_relative_difference, random_values
from derive.symbols import LEADING, STANCE, TRAILING, M, R

VALUES = random_values(1000, seed=11)


@pytest.mark.slow
def test_single_support_lagrange_equals_newton_symbolically():
    newton = limb_accelerations(STANCE, mass_acceleration((STANCE,)))
    lagrange = single_support_accelerations()
    assert sp.simplify(newton - lagrange) == sp.zeros(2, 1)


def test_single_support_lagrange_equals_newton_numerically():
    newton = limb_accelerations(STANCE, mass_acceleration((STANCE,)))
    assert max_relative_difference(newton, single_support_accelerations(), VALUES) < 1e-12


def test_double_support_lagrange_equals_newton():
    newton = limb_accelerations(TRAILING, mass_acceleration((TRAILING, LEADING)))
    assert max_relative_difference(newton, double_support_accelerations(), VALUES) < 1e-12


def test_leading_limb_accelerations_from_constraint_equal_newton():
    """Eq. 3 as it should read (J q1'' + dJ/dt q1') agrees with limb 2's kinematics under
    the Newton acceleration: the corrected coupling is right, not just different."""
    acc = double_support_accelerations()
    from_constraint = leading_accelerations().subs(
        {TRAILING.theta_ddot: acc[0], TRAILING.L_ddot: acc[1]}
    )
    newton = limb_accelerations(LEADING, mass_acceleration((TRAILING, LEADING)))
    rates = {
        LEADING.L_dot: (velocity_jacobian() * sp.Matrix([TRAILING.L_dot, TRAILING.theta_dot]))[0],
        LEADING.theta_dot: (velocity_jacobian() * sp.Matrix([TRAILING.L_dot, TRAILING.theta_dot]))[
            1
        ],
    }
    newton = sp.Matrix([newton[1], newton[0]]).subs(rates)  # (L2'', theta2'') order
    assert max_relative_difference(from_constraint, newton, VALUES) < 1e-11


def test_jacobian_keeps_constraint_stationary():
    phi = position_constraint()
    q1 = sp.Matrix([TRAILING.L, TRAILING.theta])
    q2 = sp.Matrix([LEADING.L, LEADING.theta])
    q1dot = sp.Matrix([TRAILING.L_dot, TRAILING.theta_dot])
    rate = phi.jacobian(q1) * q1dot + phi.jacobian(q2) * velocity_jacobian() * q1dot
    assert sp.simplify(rate) == sp.zeros(2, 1)


def test_mass_matrix_determinant():
    """det = -M^2 (L1 + R cos theta1)^2: Eq. 1 is solvable whenever L1 + R cos theta1 != 0."""
    mass_matrix, _ = matrix_form()
    expected = -(M**2) * (TRAILING.L + R * sp.cos(TRAILING.theta)) ** 2
    assert sp.simplify(mass_matrix.det() - expected) == 0


@pytest.mark.parametrize("phase", ["single", "double"])
def test_energy_is_constant_along_vector_field(phase):
    if phase == "single":
        energy, rhs, state = total_energy(STANCE), single_support_rhs(), SS_STATE.symbols
    else:
        energy, rhs, state = (
            total_energy(TRAILING, LEADING.L),
            double_support_rhs(),
            DS_STATE.symbols,
        )
    gradient = sp.Matrix([energy]).jacobian(sp.Matrix(state))
    terms = [gradient[k] * rhs[k] for k in range(len(state))]
    parts = np.array([evaluate(term, VALUES) for term in terms])
    power = parts.sum(axis=0)
    scale = np.abs(parts).max(axis=0)
    assert np.max(np.abs(power) / scale) < 1e-12
