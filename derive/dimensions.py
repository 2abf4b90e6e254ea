"""A small dimension algebra over (kg, m, s) for checking that every term of an equation agrees.

:func:`dimension` returns the exponent triple of an expression or raises
:class:`DimensionMismatch` naming the first sum whose terms disagree (or a transcendental
function with a dimensioned argument).
"""

from __future__ import annotations

import sympy as sp

from .actuation import rest_offset
from .printed import F_L, F_THETA, F_X, F_Y, LAG, PHI, TE, L, T, V, theta
from .symbols import (
    L0,
    LEADING,
    PARAMS,
    STANCE,
    TRAILING,
    H,
    K,
    M,
    R,
    Theta,
    damping,
    g,
    hip_torque,
    omega,
    push_off,
    t,
)
from .variants import Theta_td

Dim = tuple[sp.Rational, sp.Rational, sp.Rational]  # exponents of kg, m, s

DIMENSIONLESS: Dim = (0, 0, 0)
MASS, LENGTH, TIME = (1, 0, 0), (0, 1, 0), (0, 0, 1)
ENERGY: Dim = (1, 2, -2)
FORCE: Dim = (1, 1, -2)


class DimensionMismatch(ValueError):
    """Terms of one sum (or a function argument) have different dimensions."""


def _combine(a: Dim, b: Dim, scale=1) -> Dim:
    return tuple(sp.Rational(x) + scale * sp.Rational(y) for x, y in zip(a, b))


def _units() -> dict[sp.Symbol, Dim]:
    units = {
        M: MASS,
        g: (0, 1, -2),
        H: LENGTH,
        R: LENGTH,
        K: (1, 0, -2),
        Theta: DIMENSIONLESS,
        omega: (0, 0, -1),
        damping: (1, -1, -1),  # N s/m^2
        hip_torque: ENERGY,  # N m
        push_off: LENGTH,
        rest_offset: LENGTH,
        Theta_td: DIMENSIONLESS,
        t: (0, 0, 1),
        L0: LENGTH,
        TE: ENERGY,
        V: ENERGY,
        T: ENERGY,
        LAG: ENERGY,
        PHI: DIMENSIONLESS,
        F_L: FORCE,
        F_THETA: FORCE,
        F_X: FORCE,
        F_Y: FORCE,
        theta: DIMENSIONLESS,
        L: LENGTH,
    }
    for limb in (TRAILING, LEADING, STANCE):
        units.update(
            {
                limb.theta: DIMENSIONLESS,
                limb.theta_dot: (0, 0, -1),
                limb.theta_ddot: (0, 0, -2),
                limb.L: LENGTH,
                limb.L_dot: (0, 1, -1),
                limb.L_ddot: (0, 1, -2),
            }
        )
    assert set(PARAMS) <= set(units)
    return units


UNITS = _units()


def dimension(expr) -> Dim:
    """Dimension of ``expr``; raises DimensionMismatch if it is not consistent."""
    expr = sp.sympify(expr)
    if expr.is_Number:
        return DIMENSIONLESS
    if expr.is_Symbol:
        return UNITS[expr]
    if expr.is_Add:
        dims = [(term, dimension(term)) for term in expr.args]
        first_term, first = dims[0]
        for term, dim in dims[1:]:
            if tuple(dim) != tuple(first):
                raise DimensionMismatch(
                    f"{sp.sstr(first_term)} [{_show(first)}] + {sp.sstr(term)} [{_show(dim)}]"
                )
        return first
    if expr.is_Mul:
        out = DIMENSIONLESS
        for factor in expr.args:
            out = _combine(out, dimension(factor))
        return out
    if expr.is_Pow:
        base, exponent = expr.args
        if not exponent.is_Number:
            raise DimensionMismatch(f"symbolic exponent in {sp.sstr(expr)}")
        return tuple(sp.Rational(x) * exponent for x in dimension(base))
    if isinstance(expr, sp.atan2):
        a, b = (dimension(arg) for arg in expr.args)
        if tuple(a) != tuple(b):
            raise DimensionMismatch(f"atan2 arguments differ: {sp.sstr(expr)}")
        return DIMENSIONLESS
    if isinstance(expr, (sp.sin, sp.cos, sp.tan, sp.atan)):
        if any(dimension(expr.args[0])):
            raise DimensionMismatch(f"dimensioned argument: {sp.sstr(expr)}")
        return DIMENSIONLESS
    raise DimensionMismatch(f"no dimension rule for {type(expr).__name__}: {sp.sstr(expr)}")


def consistent(*exprs) -> tuple[bool, str]:
    """(True, "") if every expression is dimensionally consistent, else (False, first mismatch)."""
    for expr in exprs:
        items = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
        for item in items:
            try:
                dimension(item)
            except DimensionMismatch as error:
                return False, str(error)
    return True, ""


def _show(dim: Dim) -> str:
    names = ("kg", "m", "s")
    parts = [f"{n}^{e}" if e != 1 else n for n, e in zip(names, dim) if e != 0]
    return " ".join(parts) or "1"
