"""Second, independent derivation: Newton's law for the mass in Cartesian coordinates.

No Lagrangian and no loop-closure Jacobian: the mass feels gravity and the reaction of each
stance limb (a massless two-force member, :func:`derive.reactions.ground_reaction`), so

    M (x'', y'') = sum_i F_i - (0, M g).

The limb accelerations follow from the kinematics r(q) of a limb in contact:
r'' = (dr/dq) q'' + (d/dt dr/dq) q', solved for q'' = (theta'', L'').  Agreement with
:mod:`derive.lagrange` is the cross-check (tests/test_derivation_crosscheck.py).
"""

from __future__ import annotations

import sympy as sp

from .kinematics import mass_position, mass_velocity
from .reactions import ground_reaction
from .symbols import Limb, M, g


def mass_acceleration(limbs_in_contact: tuple[Limb, ...]) -> sp.Matrix:
    """(x'', y'') in m/s^2 from Newton's law with the given limbs on the ground."""
    force = sp.Matrix([0, -M * g])
    for limb in limbs_in_contact:
        force += ground_reaction(limb)
    return force / M


def limb_accelerations(limb: Limb, acceleration: sp.Matrix) -> sp.Matrix:
    """(theta'', L'') of a limb in contact whose mass has the Cartesian ``acceleration``."""
    q = sp.Matrix([limb.theta, limb.L])
    qdot = sp.Matrix([limb.theta_dot, limb.L_dot])
    jac = mass_position(limb).jacobian(q)
    velocity_product = mass_velocity(limb).jacobian(q) * qdot  # (d/dt dr/dq) q'
    return jac.LUsolve(acceleration - velocity_product)


def mass_acceleration_point_feet(
    feet_x: tuple[sp.Symbol, ...], x: sp.Symbol, y: sp.Symbol, stiffness, slack_length
) -> sp.Matrix:
    """(x'', y'') for R = 0 with mass at (x, y) and point feet at ground x ``feet_x``.

    With point feet each limb is a straight spring from foot to mass; this form needs no limb
    angles at all and is what the point-foot cross-check integrates with SciPy.
    """
    force = sp.Matrix([0, -M * g])
    for foot in feet_x:
        length = sp.sqrt((x - foot) ** 2 + y**2)
        force += stiffness * (slack_length - length) / length * sp.Matrix([x - foot, y])
    return force / M
