"""SymPy symbols of the model, built from :mod:`derive.layout`.

A limb ``i`` has configuration (theta_i, L_i).  Time derivatives are taken on functions of
``t`` and converted to plain symbols (``theta1_dot`` ...) with :meth:`Limb.to_symbols`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import sympy as sp

from .layout import PARAMETERS

t = sp.Symbol("t", real=True)

_NONNEGATIVE = ("R", "omega", "damping")
_SIGNED = ("hip_torque", "push_off")

#: Parameters in layout order: M, g, H, R, K, Theta, omega, damping, hip_torque, push_off.
PARAMS: tuple[sp.Symbol, ...] = tuple(
    sp.Symbol(q.name, nonnegative=True)
    if q.name in _NONNEGATIVE
    else sp.Symbol(q.name, real=True)
    if q.name in _SIGNED
    else sp.Symbol(q.name, positive=True)
    for q in PARAMETERS
)
M, g, H, R, K, Theta, omega, damping, hip_torque, push_off = PARAMS

#: Spring slack length, :func:`slack_length_definition`.  Kept as its own symbol, as in the paper.
L0 = sp.Symbol("L0", positive=True)


def slack_length_definition() -> sp.Expr:
    """Definition of L0 (m): H - R, the upright unstretched height less the roller radius
    (docs/conventions.md).  The generated kernels compute it once from p in these terms."""
    return H - R


@dataclass(frozen=True)
class Limb:
    """Symbols of one limb: angle, spring length and their first two time derivatives."""

    suffix: str

    def _sym(self, stem: str, positive: bool = False) -> sp.Symbol:
        return (
            sp.Symbol(f"{stem}{self.suffix}", positive=True)
            if positive
            else sp.Symbol(f"{stem}{self.suffix}", real=True)
        )

    @cached_property
    def theta(self) -> sp.Symbol:
        return self._sym("theta")

    @cached_property
    def L(self) -> sp.Symbol:
        return self._sym("L", positive=True)

    @cached_property
    def theta_dot(self) -> sp.Symbol:
        return sp.Symbol(f"theta{self.suffix}_dot", real=True)

    @cached_property
    def L_dot(self) -> sp.Symbol:
        return sp.Symbol(f"L{self.suffix}_dot", real=True)

    @cached_property
    def theta_ddot(self) -> sp.Symbol:
        return sp.Symbol(f"theta{self.suffix}_ddot", real=True)

    @cached_property
    def L_ddot(self) -> sp.Symbol:
        return sp.Symbol(f"L{self.suffix}_ddot", real=True)

    @cached_property
    def theta_t(self) -> sp.Expr:
        """theta_i as a function of time."""
        return sp.Function(f"theta{self.suffix}", real=True)(t)

    @cached_property
    def L_t(self) -> sp.Expr:
        """L_i as a function of time."""
        return sp.Function(f"L{self.suffix}", positive=True)(t)

    @property
    def configuration(self) -> tuple[sp.Symbol, sp.Symbol]:
        return (self.theta, self.L)

    @property
    def rates(self) -> tuple[sp.Symbol, sp.Symbol]:
        return (self.theta_dot, self.L_dot)

    def to_symbols(self, expr):
        """Replace theta_i(t), L_i(t) and their derivatives by plain symbols."""
        pairs = (
            (self.theta_t, self.theta, self.theta_dot, self.theta_ddot),
            (self.L_t, self.L, self.L_dot, self.L_ddot),
        )
        out = expr
        # second derivatives first, so they are not read as d/dt of a first derivative
        for order in (2, 1, 0):
            out = out.subs(
                {
                    func.diff(t, order) if order else func: (sym, dot, ddot)[order]
                    for func, sym, dot, ddot in pairs
                }
            )
        return out

    def to_functions(self, expr):
        """Inverse of :meth:`to_symbols` for configuration and first derivatives."""
        return expr.subs({self.theta_dot: self.theta_t.diff(t), self.L_dot: self.L_t.diff(t)}).subs(
            {self.theta: self.theta_t, self.L: self.L_t}
        )


TRAILING = Limb("1")
LEADING = Limb("2")
#: The single-support stance limb (unsuffixed names: theta, L, theta_dot, L_dot).
STANCE = Limb("")


def rename_limb(expr, source: Limb, target: Limb):
    """Rename every symbol of ``source`` to the matching symbol of ``target``."""
    names = ("theta", "L", "theta_dot", "L_dot", "theta_ddot", "L_ddot")
    return expr.xreplace({getattr(source, n): getattr(target, n) for n in names})
