"""The one declaration of parameters, states and events (plain data, no SymPy).

Everything else (symbols, generated index constants, runtime validation, docs) is built from
these tables, so a name, unit or default is written exactly once.  Conventions:
``../shared/CONVENTIONS.md``.
"""

from __future__ import annotations

import math
from typing import NamedTuple


class Quantity(NamedTuple):
    name: str          # identifier used in code (and the symbol's name)
    unit: str          # SI unit
    default: float     # CONVENTIONS.md default (parameters only)
    meaning: str


#: Model parameters, in the order of the flat parameter array ``p``.
PARAMETERS: tuple[Quantity, ...] = (
    Quantity("M", "kg", 80.0, "point mass (whole-body centre of mass)"),
    Quantity("g", "m/s^2", 9.81, "gravitational acceleration"),
    Quantity("H", "m", 1.0, "height of the mass upright and unstretched; L0 = H - R"),
    Quantity("R", "m", 0.3, "roller-foot radius"),
    Quantity("K", "N/m", 22000.0, "limb stiffness"),
    Quantity("Theta", "rad", math.radians(25.25), "limb impact angle (from vertical)"),
)

#: Single support: the stance limb's state (limb 1 before touchdown, limb 2 after lift-off).
SINGLE_SUPPORT_STATE: tuple[Quantity, ...] = (
    Quantity("theta", "rad", math.nan, "stance limb angle from vertical, + when mass ahead"),
    Quantity("L", "m", math.nan, "stance spring length"),
    Quantity("theta_dot", "rad/s", math.nan, "stance limb angular velocity"),
    Quantity("L_dot", "m/s", math.nan, "stance spring lengthening rate"),
)

#: Double support: the trailing limb's four states plus the leading limb's configuration,
#: whose rates follow from the closed loop (Eq. 2).
DOUBLE_SUPPORT_STATE: tuple[Quantity, ...] = (
    Quantity("theta1", "rad", math.nan, "trailing limb angle"),
    Quantity("L1", "m", math.nan, "trailing spring length"),
    Quantity("theta1_dot", "rad/s", math.nan, "trailing limb angular velocity"),
    Quantity("L1_dot", "m/s", math.nan, "trailing spring lengthening rate"),
    Quantity("theta2", "rad", math.nan, "leading limb angle"),
    Quantity("L2", "m", math.nan, "leading spring length"),
)


class Event(NamedTuple):
    name: str
    direction: int     # +1: guard rises through zero, -1: falls through zero
    meaning: str


#: Guards of single support, in the order of the generated event vector.
SINGLE_SUPPORT_EVENTS: tuple[Event, ...] = (
    Event("touchdown", -1, "swing roller reaches the ground: L cos(theta) - L0 cos(Theta) falls to 0"),
    Event("takeoff", +1, "stance spring reaches slack length L0 before the step is done"),
    Event("upright", +1, "stance limb passes the vertical: theta rises to 0"),
    Event("falling_backward", -1, "stance limb angular velocity falls to 0"),
    Event("bottom_out", -1, "mass reaches roller-centre height: L cos(theta) falls to 0"),
)

#: Guards of double support.
DOUBLE_SUPPORT_EVENTS: tuple[Event, ...] = (
    Event("liftoff", +1, "trailing spring reaches slack length: L1 - L0 rises to 0"),
    Event("leading_unload", +1, "leading spring reaches slack length first: L2 - L0 rises to 0"),
    Event("falling_backward", -1, "trailing limb angular velocity falls to 0"),
    Event("bottom_out", -1, "mass reaches roller-centre height: L1 cos(theta1) falls to 0"),
)
