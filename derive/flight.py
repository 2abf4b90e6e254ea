"""Flight: the mass flies ballistically with both limbs off the ground (running).

State (docs/conventions.md): mass position (x, y) and velocity, x from the roller origin c of
the limb that took off.  The massless swing limb waits at -Theta_td with its spring slack,
so it touches down when its roller meets the ground,

    y - R - L0 cos(Theta_td) = 0        (the single-support touchdown guard, with L cos(theta)
                                         = y - R),

and becomes the stance limb at theta = -Theta_td, L = L0, with the rates that give the mass
its velocity (the inverse of :func:`derive.kinematics.mass_velocity`): nothing is lost at a
touchdown or a take-off, because the limbs are massless.
"""

from __future__ import annotations

import sympy as sp

from .kinematics import mass_position, mass_velocity
from .symbols import L0, STANCE, M, R, g
from .variants import Theta_td

x, y, x_dot, y_dot = sp.symbols("x y x_dot y_dot", real=True)
#: Flight state symbols in layout order (derive/layout.py FLIGHT_STATE).
FLIGHT = (x, y, x_dot, y_dot)


def flight_rhs() -> sp.Matrix:
    """d/dt (x, y, x_dot, y_dot) = (x_dot, y_dot, 0, -g): gravity alone acts on the mass."""
    return sp.Matrix([x_dot, y_dot, 0, -g])


def takeoff_state() -> sp.Matrix:
    """Flight state at take-off from the single-support state (origin: the stance roller's c,
    the mass position and velocity of Eq. A.2 through the stance limb)."""
    return sp.Matrix([*mass_position(STANCE), *mass_velocity(STANCE)])


def touchdown_guard() -> sp.Expr:
    """Height of the swing roller's lowest point above the ground, y - R - L0 cos(Theta_td)."""
    return y - R - L0 * sp.cos(Theta_td)


def touchdown_limb_rates() -> sp.Matrix:
    """(theta_dot, L_dot) of the new stance limb at theta = -Theta_td, L = L0 that give the
    mass velocity (x_dot, y_dot): the linear solve of Eq. A.2's velocity for the limb rates."""
    at_touchdown = {STANCE.theta: -Theta_td, STANCE.L: L0}
    velocity = mass_velocity(STANCE).xreplace(at_touchdown)
    rates = sp.Matrix([STANCE.theta_dot, STANCE.L_dot])
    matrix = velocity.jacobian(rates)
    solution = matrix.LUsolve(sp.Matrix([x_dot, y_dot]))
    return sp.Matrix([sp.simplify(e) for e in solution])


def touchdown_state() -> sp.Matrix:
    """Single-support state (theta, L, theta_dot, L_dot) of the limb that touches down."""
    rates = touchdown_limb_rates()
    return sp.Matrix([-Theta_td, L0, rates[0], rates[1]])


def touchdown_step_length() -> sp.Expr:
    """c2 - c1 at a touchdown from flight: the mass x (from c1) equals c2 + R theta2 +
    L0 sin(theta2) with theta2 = -Theta_td."""
    return x + R * Theta_td + L0 * sp.sin(Theta_td)


def flight_energy_parts() -> sp.Matrix:
    """(kinetic, spring, gravitational) energy in flight, J: both springs are slack."""
    return sp.Matrix([M * (x_dot**2 + y_dot**2) / 2, sp.Integer(0), M * g * y])
