"""Ground reactions per limb (Appendix B, Eqs. B.1-B.5), derived from statics of a massless limb.

A massless limb pinned to the mass and touching the ground at one point is a two-force member:
its ground reaction acts along the line from the contact point (COP) to the mass, and its
component along the spring axis e_L is the spring force F_L = K (L0 - L) (compression +).
Writing the reaction as lambda * d with d = r_mass - r_cop gives lambda = F_L / (d . e_L).
"""

from __future__ import annotations

import sympy as sp

from .kinematics import centre_of_pressure, limb_frame, mass_position
from .symbols import L0, K, Limb


def cop_to_mass(limb: Limb) -> sp.Matrix:
    """Vector d from the limb's contact point to the mass, in m."""
    return mass_position(limb) - sp.Matrix([centre_of_pressure(limb), 0])


def force_angle(limb: Limb) -> sp.Expr:
    """Angle phi of the reaction from the vertical, + forward, in rad (B.1)."""
    d = cop_to_mass(limb)
    return sp.atan2(d[0], d[1])


def spring_force(limb: Limb) -> sp.Expr:
    """Axial spring force F_L in N, compression positive (B.2)."""
    return K * (L0 - limb.L)


def ground_reaction(limb: Limb) -> sp.Matrix:
    """(Fx, Fy) in N of the ground on the limb (= the limb's push on the mass)."""
    d = cop_to_mass(limb)
    _, e_L = limb_frame(limb)
    along = sp.trigsimp(sp.expand(d.dot(e_L)))  # = L + R cos(theta)
    return spring_force(limb) / along * d


def perpendicular_force(limb: Limb) -> sp.Expr:
    """Component F_theta of the reaction along e_theta of Eq. A.2, in N (the quantity of B.3)."""
    e_theta, _ = limb_frame(limb)
    return sp.simplify(ground_reaction(limb).dot(e_theta))
