"""Kinematics and energies of the mass on a rolling limb (Appendix A, Eqs. A.1-A.4 and Eq. 4).

Geometry (docs/conventions.md): roller ``i`` rolls without slip; with ``c_i`` the ground x of its
centre when theta_i = 0, the mass is at

    x = c_i + R theta_i + L_i sin(theta_i),   y = R + L_i cos(theta_i)

and the limb's contact point (centre of pressure) is at x = c_i + R theta_i on the ground.
"""

from __future__ import annotations

import sympy as sp

from .symbols import L0, LEADING, TRAILING, K, Limb, M, R, g, t


def centre_of_pressure(limb: Limb, c=0) -> sp.Expr:
    """Ground x of the limb's contact point, in m: it has rolled R theta from ``c``."""
    return c + R * limb.theta


def roller_centre(limb: Limb, c=0) -> sp.Matrix:
    """Centre (x, y) in m of the roller of a limb in contact: R above its contact point, along
    the ground's normal."""
    return sp.Matrix([centre_of_pressure(limb, c), R])


def mass_position(limb: Limb, c=0) -> sp.Matrix:
    """Mass position (x, y) in m through ``limb``, roller origin at ground x = ``c``: the
    roller centre plus L along the limb, L e_L."""
    return roller_centre(limb, c) + limb.L * limb_frame(limb)[1]


def mass_velocity(limb: Limb) -> sp.Matrix:
    """Cartesian mass velocity (m/s), by differentiating :func:`mass_position` in time."""
    position_t = limb.to_functions(mass_position(limb))
    return limb.to_symbols(position_t.diff(t))


def mass_acceleration_kinematic(limb: Limb) -> sp.Matrix:
    """Cartesian mass acceleration (m/s^2) in terms of the limb's q, q', q''."""
    velocity_t = limb.to_functions(mass_velocity(limb))
    return limb.to_symbols(velocity_t.diff(t))


def limb_frame(limb: Limb) -> tuple[sp.Matrix, sp.Matrix]:
    """Unit vectors (e_theta, e_L) perpendicular and parallel to the limb (Fig. A1)."""
    th = limb.theta
    return sp.Matrix([sp.cos(th), -sp.sin(th)]), sp.Matrix([sp.sin(th), sp.cos(th)])


def velocity_limb_components(limb: Limb) -> sp.Matrix:
    """Mass velocity components along (e_theta, e_L) of ``limb``, the form of Eq. A.2."""
    v = mass_velocity(limb)
    e_theta, e_L = limb_frame(limb)
    return sp.Matrix([sp.trigsimp(sp.expand(v.dot(e_theta))), sp.trigsimp(sp.expand(v.dot(e_L)))])


def kinetic_energy(limb: Limb = TRAILING) -> sp.Expr:
    """T = M |v|^2 / 2 in J (Eq. A.3); the limbs and rollers are massless."""
    v = mass_velocity(limb)
    return sp.expand(sp.trigsimp(sp.expand(M * (v[0] ** 2 + v[1] ** 2) / 2)))


def spring_energy(limb: Limb) -> sp.Expr:
    """Elastic energy K (L0 - L)^2 / 2 of one limb spring, in J."""
    return K * (L0 - limb.L) ** 2 / 2


def gravitational_energy(stance: Limb = TRAILING) -> sp.Expr:
    """M g y with y = R + L cos(theta) through a limb in contact, in J."""
    return M * g * mass_position(stance)[1]


def potential_energy() -> sp.Expr:
    """V of Eq. A.1: both springs plus gravity through the trailing limb, in J."""
    return spring_energy(TRAILING) + spring_energy(LEADING) + gravitational_energy(TRAILING)


def lagrangian() -> sp.Expr:
    """The Lagrangian T - V as a function of (L1, L2, theta1) and rates (Eq. A.4)."""
    return sp.expand(kinetic_energy(TRAILING) - potential_energy())


def total_energy(stance: Limb, other_spring_length=L0) -> sp.Expr:
    """TE of Eq. 4 through the stance limb; ``other_spring_length`` is the second spring's L."""
    return (
        kinetic_energy(stance)
        + spring_energy(stance)
        + K * (L0 - other_spring_length) ** 2 / 2
        + gravitational_energy(stance)
    )
