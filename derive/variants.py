"""Model variants, declared as data next to the paper's model.

A variant names the parameters it adds (declared with units and defaults in
:data:`derive.layout.PARAMETERS`), what it changes in the half cycle, and the symbolic law that
makes the change.  One set of generated kernels serves every variant: each variant's law
reduces *exactly* to the paper's model when its parameters are at their defaults (for
retraction, omega = 0 makes omega t = 0), so the paper's model is the variant with every new
parameter at its default, and ``tests/test_retraction.py`` checks that its numbers are the
ones the code gave before the variant existed, bit for bit.

Retraction (Seyfarth, Geyer & Herr 2003, J Exp Biol 206:2547; Karssen et al. 2014, Robotica):
from the upright instant that starts each half cycle, the swing limb rotates rearward at a
constant rate, so its angle from the vertical is Theta - omega t.  Touchdown is when its
roller, spring slack, meets the ground at that angle: the guard depends on time, and so do
the touchdown reset (theta2 = -(Theta - omega t), L2 = L0) and the step length.  The limbs are
massless, so once a limb is on the ground its angle follows from the mass position: a periodic
retracting gait has the orbit of the fixed-angle gait at its touchdown angle; retraction
changes the return map around it, that is, stability.

The damped, actuated leg (derive/actuation.py): a leg damper, a hip torque and a push-off, the
toolkit's first non-conservative model.  Its terms enter as generalized forces and vanish
exactly at b = tau = dL = 0, where the compiled core does not even evaluate them.
"""

from __future__ import annotations

from typing import NamedTuple

import sympy as sp

from .symbols import Theta, omega, t


class Variant(NamedTuple):
    name: str
    parameters: tuple[str, ...]  # names in layout.PARAMETERS that the variant adds
    changes: tuple[str, ...]  # what of the half cycle it changes
    reference: str
    meaning: str


VARIANTS: tuple[Variant, ...] = (
    Variant(
        "fixed_leg",
        (),
        (),
        "Whittington & Thelen 2009",
        "the paper's model: the swing limb is held at -Theta until touchdown",
    ),
    Variant(
        "retraction",
        ("omega",),
        ("touchdown guard", "touchdown reset", "step length", "samples of the swing limb"),
        "Seyfarth, Geyer & Herr 2003; Karssen et al. 2014",
        "swing-leg retraction: the swing limb's angle is Theta - omega t from the upright "
        "start of each half cycle",
    ),
    Variant(
        "damped_actuated",
        ("damping", "hip_torque", "push_off"),
        (
            "equations of motion (generalized forces)",
            "lift-off guard (push-off rest length)",
            "ground reactions",
            "energy (no longer conserved)",
            "the limit-cycle problem (square: L_dot(0) and one actuator solved)",
        ),
        "Kim & Park 2011; Zelik & Kuo 2010; Donelan, Kram & Kuo 2002",
        "the damped, actuated leg: a compression-weighted damper -b (L0 - L) L' and a hip torque "
        "tau on each stance limb, and a push-off that lengthens the trailing limb's rest length "
        "by dL in double support (derive/actuation.py)",
    ),
)


#: The swing limb's angle from the vertical (magnitude, rad) at time t of the half cycle, as
#: its own symbol: the kernels use it, and the generated code computes it once as
#: ``Theta_td = Theta - omega*t``.  Kept symbolic, the paper's model's expressions keep their
#: exact form and operation order, with Theta_td = Theta at omega = 0.
Theta_td = sp.Symbol("Theta_td", real=True)


def swing_angle() -> sp.Expr:
    """Definition of Theta_td: the retraction law Theta - omega t (the limb itself is at
    -Theta_td, behind the mass's vertical)."""
    return Theta - omega * t


def time_derivative(expr: sp.Expr) -> sp.Expr:
    """Explicit time derivative of an expression whose only time dependence is Theta_td."""
    return sp.diff(expr, Theta_td) * sp.diff(swing_angle(), t)


def in_parameters(expr):
    """``expr`` with Theta_td replaced by its definition."""
    return expr.subs(Theta_td, swing_angle())
