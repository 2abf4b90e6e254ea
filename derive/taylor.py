"""Taylor-series coefficients of a phase's motion, as recurrences read off its right-hand side.

The right-hand side f(x, p) of a phase (:mod:`derive.kernels`) is decomposed into a
straight-line program of elementary operations on the state (sums, products, quotients,
integer powers, sin/cos pairs; parameters are constants).  Each operation has the classical
recurrence for the Taylor coefficients of its result from those of its operands (automatic
differentiation of series: Jorba & Zou 2005, Exp. Math. 14, 99, Sect. 3):

    c = a + b        c_k = a_k + b_k
    c = a b          c_k = sum_{j=0}^{k} a_j b_{k-j}
    c = a / b        c_k = (a_k - sum_{j=1}^{k} b_j c_{k-j}) / b_0
    s = sin u        s_k = (1/k) sum_{j=1}^{k} j u_j c_{k-j}
    c = cos u        c_k = -(1/k) sum_{j=1}^{k} j u_j s_{k-j}

(for u = a + b h, a guard's swing angle, the sums keep their j = 1 term: s_k = b c_{k-1} / k)

and the state's own coefficients follow from x' = f(x): x_{k+1} = f_k / (k + 1).  Evaluated
for k = 0, 1, ..., order - 1 in program order, this gives the solution's Taylor polynomial
to ``order`` about the current state.

The same program, differentiated operation by operation (forward mode on series), carries
the variational equations: with a perturbation direction d (a column of Phi = dx/du, or a
parameter), each row's tangent series follows from its operands' and their tangents',

    d(a b) = da b + a db,   d(a / b) = (da - (a / b) db) / b,   d sin u = cos u du, ...

and d of a parameter-only constant is its symbolic derivative (for the parameter columns:
d/dp of the constants of the right-hand side, the df/dp of the variational equations).  The
state's tangent coefficients are those of Phi(t0 + h) = sum_k Phi_k h^k, exactly the
derivative of the Taylor polynomial above with respect to its start (or parameter).

Each phase's guards (derive.kernels *_events, the swing angle Theta_td = Theta - omega t
written out with t a series t0 + h) are programs of their own on the state's coefficients,
so that a guard along a step is a polynomial in h whose roots are the events.

:mod:`derive.codegen` renders each program into ``generated/taylor.py``
(templates/taylor.py.jinja); ``rollerwalk/core/taylor.py`` steps with it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from . import variants
from .flight import flight_rhs
from .kernels import (
    DS_STATE,
    FL_STATE,
    SENSITIVITY_SYMBOLS,
    SS_STATE,
    double_support_actuation_rhs,
    double_support_events,
    double_support_rhs,
    flight_events,
    single_support_actuation_rhs,
    single_support_events,
    single_support_rhs,
)
from .symbols import L0, slack_length_definition
from .symbols import t as time


def single_support_actuated_rhs() -> sp.Matrix:
    """dx/dt of single support with the damped, actuated leg's terms."""
    return single_support_rhs() + single_support_actuation_rhs()


def double_support_actuated_rhs() -> sp.Matrix:
    """dx/dt of double support with the damped, actuated leg's terms."""
    return double_support_rhs() + double_support_actuation_rhs()


#: The phases given a Taylor program: (prefix of the generated function, its name, state
#: argument, right-hand side).  The damped, actuated leg's support phases have programs of
#: their own (flight has no such terms), so the paper's model pays nothing for them.
PHASES = (
    ("ss", "single support", SS_STATE, single_support_rhs),
    ("ds", "double support", DS_STATE, double_support_rhs),
    ("fl", "flight", FL_STATE, flight_rhs),
    (
        "ss_actuated",
        "single support with the damped, actuated leg",
        SS_STATE,
        single_support_actuated_rhs,
    ),
    (
        "ds_actuated",
        "double support with the damped, actuated leg",
        DS_STATE,
        double_support_actuated_rhs,
    ),
)

#: The guards of each support kind (prefix, name, state argument, guard values): the same
#: for the damped, actuated leg, whose terms change the motion, not the guards.
GUARDS = (
    ("ss", "single support", SS_STATE, single_support_events),
    ("ds", "double support", DS_STATE, double_support_events),
    ("fl", "flight", FL_STATE, flight_events),
)


@dataclass(frozen=True)
class Operation:
    """One step of a Taylor program: row ``target`` (and ``second``, the cosine of a sin/cos
    pair) of the coefficient table from the rows ``operands`` and the named constants
    ``constants`` (an Add's or a scaled row's parameter-only part)."""

    kind: str  # "sum", "scale", "product", "quotient", "reciprocal", "sin_cos", "sin_cos_linear"
    target: int
    operands: tuple[int, ...]
    constants: tuple[str, ...] = ()
    second: int = -1
    expression: str = ""


@dataclass
class TaylorProgram:
    """A phase's right-hand side as a Taylor program: rows 0 .. n-1 are the state; ``rates``
    gives per state component the row (or the constant) its derivative is."""

    n_state: int
    constants: list[tuple[str, sp.Expr]] = field(default_factory=list)
    operations: list[Operation] = field(default_factory=list)
    rates: list[tuple[str, object]] = field(default_factory=list)
    n_rows: int = 0
    #: the row of the time series t0 + h (a guard program's), or -1
    time_row: int = -1

    def written_constants(self) -> list[str]:
        """The names the operations and rates use as constants, in first use."""
        names = [c for op in self.operations for c in op.constants]
        names += [str(source) for kind, source in self.rates if kind == "constant"]
        return list(dict.fromkeys(names))

    def constant_derivatives(self) -> list[tuple[str, list[tuple[int, sp.Expr]]]]:
        """Per constant the operations use that depends on a sensitivity parameter (layout
        SENS_* columns): its name and (column, derivative) pairs, with L0 = H - R written
        out (the tangents' df/dp)."""
        definitions = {name: expr for name, expr in self.constants}
        by_name = {s.name: s for s in (*SENSITIVITY_SYMBOLS, L0)} | {
            s.name: s for _, e in self.constants for s in e.free_symbols
        }
        derivatives = []
        for name in self.written_constants():
            expr = definitions.get(name, by_name.get(name))
            if expr is None:  # an integer
                continue
            expr = sp.sympify(expr).subs(L0, slack_length_definition())
            pairs = [
                (j, sp.diff(expr, s))
                for j, s in enumerate(SENSITIVITY_SYMBOLS)
                if sp.diff(expr, s) != 0
            ]
            if pairs:
                derivatives.append((name, pairs))
        return derivatives


class _Builder:
    """Decomposes expressions into a :class:`TaylorProgram` (each distinct subexpression
    once)."""

    def __init__(self, state: tuple[sp.Symbol, ...], first_row: int | None = None):
        self.rows: dict[sp.Expr, int] = {s: i for i, s in enumerate(state)}
        self.state = set(state)
        self.program = TaylorProgram(len(state), n_rows=len(state))
        if first_row is not None:  # a guard program: its rows after the phase's, and t
            self.program.n_rows = first_row
            self.program.time_row = self._new_row()
            self.rows[time] = self.program.time_row
            self.state.add(time)
        self.constant_names: dict[sp.Expr, str] = {}
        self.emitted: dict[tuple, int] = {}

    def _new_row(self) -> int:
        self.program.n_rows += 1
        return self.program.n_rows - 1

    def constant(self, expr: sp.Expr) -> str:
        """The name of a parameter-only expression, computed once before the recurrences (a
        parameter or an integer is written as itself)."""
        if isinstance(expr, (sp.Symbol, sp.Integer)):
            return str(expr)
        if expr not in self.constant_names:
            name = f"c{len(self.constant_names)}"
            self.constant_names[expr] = name
            self.program.constants.append((name, expr))
        return self.constant_names[expr]

    def is_constant(self, expr: sp.Expr) -> bool:
        return not (expr.free_symbols & self.state)

    def _emit(self, kind, operands, constants=(), expr=None, pair=False) -> int:
        """The row of a new operation, or of the same operation emitted before."""
        key = (kind, tuple(operands), tuple(constants))
        if key in self.emitted:
            return self.emitted[key]
        target = self._new_row()
        self.emitted[key] = target
        second = self._new_row() if pair else -1
        text = "" if expr is None else sp.sstr(expr)
        self.program.operations.append(
            Operation(kind, target, tuple(operands), tuple(constants), second, text)
        )
        return target

    def row(self, expr: sp.Expr) -> int:
        """The row holding the Taylor coefficients of the state-dependent ``expr``."""
        if expr in self.rows:
            return self.rows[expr]
        if isinstance(expr, sp.Add):
            const = sp.Add(*(a for a in expr.args if self.is_constant(a)))
            terms = [a for a in expr.args if not self.is_constant(a)]
            rows = [self.row(a) for a in self._over_common_denominators(terms)]
            constants = () if const == 0 else (self.constant(const),)
            result = rows[0] if len(rows) == 1 and not constants else None
            if result is None:
                result = self._emit("sum", rows, constants, expr)
        elif isinstance(expr, sp.Mul):
            result = self._product(expr)
        elif isinstance(expr, sp.Pow):
            result = self._power(expr)
        elif isinstance(expr, (sp.sin, sp.cos)):
            (argument,) = expr.args
            kind = "sin_cos_linear" if self._linear_in_time(argument) else "sin_cos"
            target = self._emit(kind, [self.row(argument)], (), expr, pair=True)
            self.rows[sp.sin(argument)] = target
            self.rows[sp.cos(argument)] = target + 1
            result = self.rows[expr]
        else:
            raise NotImplementedError(f"no Taylor recurrence for {type(expr).__name__}: {expr}")
        self.rows[expr] = result
        return result

    def _linear_in_time(self, expr: sp.Expr) -> bool:
        """True for a guard program's a + b t (a swing angle Theta - omega t): its series
        stops at h^1, so sin/cos of it take one term per coefficient, not a convolution."""
        others = expr.free_symbols & (self.state - {time})
        return time in expr.free_symbols and not others and sp.degree(expr, time) == 1

    def _denominator(self, term: sp.Expr) -> sp.Expr:
        """The state-dependent denominator of a sum's ``term`` (1 if it has none)."""
        factors = term.args if isinstance(term, sp.Mul) else (term,)
        below = [
            base**-exponent
            for base, exponent in (f.as_base_exp() for f in factors)
            if exponent.is_Integer and exponent < 0 and not self.is_constant(base)
        ]
        return sp.Mul(*below)

    def _over_common_denominators(self, terms: list[sp.Expr]) -> list[sp.Expr]:
        """A sum's state-dependent ``terms`` with those over the same denominator b written as
        one fraction (sum of numerators) / b: one quotient (a convolution, two in each
        tangent) instead of one per term.  Double support's rates hold up to six terms over
        L2 + R cos(theta2)."""
        groups: dict[sp.Expr, list[sp.Expr]] = {}
        for term in terms:
            groups.setdefault(self._denominator(term), []).append(term)
        merged = []
        for below, group in groups.items():
            if below == 1 or len(group) == 1:
                merged.extend(group)
            else:
                above = sp.Add(*(sp.Mul(term, below) for term in group))
                merged.append(sp.Mul(above, sp.Pow(below, -1), evaluate=False))
        return merged

    def _product(self, expr: sp.Mul) -> int:
        const = sp.Mul(*(a for a in expr.args if self.is_constant(a)))
        numerator, denominator = [], []
        for factor in expr.args:
            if self.is_constant(factor):
                continue
            base, exponent = factor.as_base_exp()
            if exponent.is_Integer and exponent < 0:
                denominator.append(base**-exponent)
            else:
                numerator.append(factor)
        value = self._chain(numerator)
        if denominator:
            below = self._chain(denominator)
            if value is None:
                return self._emit("reciprocal", [below], (self.constant(const),), expr)
            value = self._emit("quotient", [value, below], (), expr)
        if const != 1:
            value = self._emit("scale", [value], (self.constant(const),), expr)
        return value

    def _chain(self, factors) -> int | None:
        """The row of the product of state-dependent ``factors`` (None for no factor)."""
        value = None
        for factor in factors:
            row = self.row(factor)
            value = row if value is None else self._emit("product", [value, row])
        return value

    def _power(self, expr: sp.Pow) -> int:
        base, exponent = expr.args
        if not exponent.is_Integer:
            raise NotImplementedError(f"no Taylor recurrence for a non-integer power: {expr}")
        if exponent < 0:
            return self._emit("reciprocal", [self.row(base**-exponent)], (self.constant(1),), expr)
        value = self.row(base)
        for _ in range(int(exponent) - 1):
            value = self._emit("product", [value, self.row(base)], (), expr)
        return value


def taylor_program(state: tuple[sp.Symbol, ...], rhs: sp.Matrix) -> TaylorProgram:
    """The Taylor program of x' = ``rhs`` (trigonometric sums expanded, as the kernels are)."""
    builder = _Builder(state)
    for component in rhs:
        component = sp.expand_trig(component)
        if builder.is_constant(component):
            builder.program.rates.append(("constant", builder.constant(component)))
        else:
            builder.program.rates.append(("row", builder.row(component)))
    return builder.program


def guard_program(state: tuple[sp.Symbol, ...], guards: sp.Matrix, first_row: int):
    """The Taylor program of the ``guards`` along the solution whose state coefficients are
    rows 0 .. n-1 (its ``rates`` are the guards' rows), its own rows from ``first_row`` on:
    the time series in the first, the swing angle Theta - omega t written out."""
    builder = _Builder(state, first_row)
    for guard in variants.in_parameters(guards):
        if builder.is_constant(guard):
            builder.program.rates.append(("constant", builder.constant(guard)))
        else:
            builder.program.rates.append(("row", builder.row(guard)))
    return builder.program


def phase_programs() -> list[tuple[str, object, TaylorProgram]]:
    """(prefix, state argument, program) of every phase in :data:`PHASES`."""
    return [(prefix, arg, taylor_program(arg.symbols, rhs())) for prefix, _, arg, rhs in PHASES]


def guard_programs(first_row: int) -> list[tuple[str, object, TaylorProgram]]:
    """(prefix, state argument, guard program) of every support kind in :data:`GUARDS`, its
    rows from ``first_row`` on (after every phase program's)."""
    return [
        (prefix, arg, guard_program(arg.symbols, guards(), first_row))
        for prefix, _, arg, guards in GUARDS
    ]
