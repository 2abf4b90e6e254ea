"""Lines of generated code for the Taylor programs of derive/taylor.py: each phase's
coefficient recurrences, their tangents (the variational equations) and each support kind's
guards, as the template templates/taylor.py.jinja lays them out (``generated/taylor.py``).

In the generated code ``w[row, k]`` is coefficient k of a row's series, ``v[row, c, k]`` that
of its tangent along sensitivity column c, ``dq[i, c]`` the derivative of the i-th
parameter-dependent constant along column c (zero along the initial state's columns) and
``gw[e, k]`` coefficient k of guard e.
"""

from __future__ import annotations

from collections import Counter

import sympy as sp

from .kernels import PARAMETERS, SENSITIVITY_SYMBOLS
from .symbols import L0, slack_length_definition
from .taylor import GUARDS, PHASES, TaylorProgram, guard_programs, phase_programs

#: A Taylor operation's line of generated code, by kind (t: target row, a, b: operand rows,
#: c: the constant; the coefficient index is k).
_LINES = {
    "scale": "w[{t}, k] = {c} * w[{a}, k]",
    "product": "w[{t}, k] = _product(w, {a}, {b}, k)",
    "quotient": "w[{t}, k] = _quotient(w, {a}, {b}, {t}, k)",
    "reciprocal": "w[{t}, k] = _reciprocal({c}, w, {a}, {t}, k)",
    "sin_cos": "_sin_cos(w, {a}, {t}, {s}, k)",
    "sin_cos_linear": "_sin_cos_linear(w, {a}, {t}, {s}, k)",
}
#: The tangent of each kind along column c (d: the tangent of the constant, "0.0" when it
#: depends on no sensitivity parameter).
_TANGENT_LINES = {
    "scale": "v[{t}, c, k] = {c} * v[{a}, c, k]",
    "product": "v[{t}, c, k] = _tangent_product(w, v, {a}, {b}, c, k)",
    "quotient": "v[{t}, c, k] = _tangent_ratio(v[{a}, c, k], w, v, {b}, {t}, c, k)",
    "reciprocal": "v[{t}, c, k] = _tangent_ratio({d}, w, v, {a}, {t}, c, k)",
    "sin_cos": "_tangent_sin_cos(w, v, {a}, {t}, {s}, c, k)",
}
#: Longest right-hand-side expression written as a comment beside its operation.
_COMMENT = 48


def _comment(op) -> str:
    return f"  # {op.expression}" if op.expression and len(op.expression) <= _COMMENT else ""


def operation_line(op) -> str:
    """One operation of a Taylor program as a line of the k loop."""
    if op.kind == "sum":
        terms = [f"w[{r}, k]" for r in op.operands]
        terms += [f"({c} if k == 0 else 0.0)" for c in op.constants]
        line = f"w[{op.target}, k] = " + " + ".join(terms)
    else:
        a, b = (op.operands + (None,))[:2]
        c = op.constants[0] if op.constants else None
        line = _LINES[op.kind].format(t=op.target, a=a, b=b, c=c, s=op.second)
    return line + _comment(op)


def tangent_line(op, derivative_rows: dict[str, int]) -> str:
    """The tangent of one operation along column c, as a line of the (c, k) loops."""

    def d(name):
        row = derivative_rows.get(name)
        return None if row is None else f"dq[{row}, c]"

    if op.kind == "sum":
        terms = [f"v[{r}, c, k]" for r in op.operands]
        terms += [f"({d(c)} if k == 0 else 0.0)" for c in op.constants if d(c)]
        return f"v[{op.target}, c, k] = " + " + ".join(terms)
    a, b = (op.operands + (None,))[:2]
    c = op.constants[0] if op.constants else None
    dc = d(c) if c is not None else None
    zero_at_k = "0.0" if dc is None else f"({dc} if k == 0 else 0.0)"
    line = _TANGENT_LINES[op.kind].format(t=op.target, a=a, b=b, c=c, s=op.second, d=zero_at_k)
    if op.kind == "scale" and dc is not None:
        line += f" + {dc} * w[{a}, k]"
    return line


def _inputs(programs: list[TaylorProgram], extra: list[sp.Expr], printer) -> list[str]:
    """Lines binding the parameters (and L0) the programs' constants and ``extra`` use."""
    used = set().union(set(), *(e.free_symbols for p in programs for _, e in p.constants))
    used |= set().union(set(), *(e.free_symbols for e in extra))
    written = {name for p in programs for name in p.written_constants()}
    used |= {s for s in (*PARAMETERS.symbols, L0) if s.name in written}
    if L0 in used:
        used |= slack_length_definition().free_symbols
    lines = [f"{s.name} = p[{i}]" for i, s in enumerate(PARAMETERS.symbols) if s in used]
    if L0 in used:
        lines.append(f"L0 = {printer.doprint(slack_length_definition())}  # m")
    return lines


def _derivative_lines(derivatives, printer) -> list[str]:
    """The ``if column == j:`` blocks writing dq[i, c] for the parameter column c of
    sensitivity column j (layout SENS_*)."""
    by_column: dict[int, list[str]] = {}
    for row, (_, pairs) in enumerate(derivatives):
        for column, expr in pairs:
            by_column.setdefault(column, []).append(f"dq[{row}, c] = {printer.doprint(expr)}")
    lines = []
    for n, column in enumerate(sorted(by_column)):
        keyword = "if" if n == 0 else "elif"
        lines.append(f"{keyword} column == {column}:  # {SENSITIVITY_SYMBOLS[column].name}")
        lines += [f"    {line}" for line in by_column[column]]
    return lines


def _rate_lines(program: TaylorProgram, derivative_rows) -> tuple[list[str], list[str]]:
    """The state's next coefficient x_{k+1} = f_k / (k + 1), and its tangent's."""
    rates, tangents = [], []
    for i, (kind, source) in enumerate(program.rates):
        if kind == "row":
            rates.append(f"w[{i}, k + 1] = w[{source}, k] / (k + 1)")
            tangents.append(f"v[{i}, c, k + 1] = v[{source}, c, k] / (k + 1)")
            continue
        rates.append(f"w[{i}, k + 1] = ({source} if k == 0 else 0.0) / (k + 1)")
        row = derivative_rows.get(str(source))
        value = "0.0" if row is None else f"(dq[{row}, c] if k == 0 else 0.0) / (k + 1)"
        tangents.append(f"v[{i}, c, k + 1] = {value}")
    return rates, tangents


def _phase(prefix, name, state, rhs, program: TaylorProgram, printer) -> dict:
    derivatives = program.constant_derivatives()
    derivative_rows = {name: row for row, (name, _) in enumerate(derivatives)}
    rate_lines, tangent_rate_lines = _rate_lines(program, derivative_rows)
    counts = Counter(op.kind for op in program.operations)
    rows = ", ".join(f"{i}: {q.name}" for i, q in enumerate(state.quantities))
    return dict(
        prefix=prefix,
        summary=name,
        derived_by=f"{rhs.__module__}.{rhs.__qualname__}",
        argument_doc=f"x: {rows}; p: the parameter array; w: (>= {prefix.upper()}"
        f"_TAYLOR_ROWS, > order)",
        n_state=program.n_state,
        n_rows=program.n_rows,
        n_operations=len(program.operations),
        counts=", ".join(f"{n} {kind}" for kind, n in sorted(counts.items())),
        input_lines=_inputs([program], [e for _, pairs in derivatives for _, e in pairs], printer),
        constant_lines=[f"{n} = {printer.doprint(e)}" for n, e in program.constants],
        operation_lines=[operation_line(op) for op in program.operations],
        rate_lines=rate_lines,
        n_derivatives=len(derivatives),
        derivative_names=", ".join(name for name, _ in derivatives) or "none",
        derivative_lines=_derivative_lines(derivatives, printer),
        tangent_lines=[tangent_line(op, derivative_rows) for op in program.operations],
        tangent_rate_lines=tangent_rate_lines,
    )


def _guards(prefix, name, state, events, program: TaylorProgram, printer) -> dict:
    guard_lines = []
    for e, (kind, source) in enumerate(program.rates):
        value = f"w[{source}, k]" if kind == "row" else f"({source} if k == 0 else 0.0)"
        guard_lines.append(f"gw[{e}, k] = {value}")
    return dict(
        prefix=prefix,
        summary=name,
        derived_by=f"{events.__module__}.{events.__qualname__}",
        n_guards=len(program.rates),
        time_row=program.time_row,
        input_lines=_inputs([program], [], printer),
        constant_lines=[f"{n} = {printer.doprint(e)}" for n, e in program.constants],
        operation_lines=[operation_line(op) for op in program.operations],
        guard_lines=guard_lines,
        n_rows=program.n_rows,
    )


def taylor_context(printer) -> dict:
    """What templates/taylor.py.jinja renders: every phase's program and tangents, every
    support kind's guards (their rows after all the phases')."""
    programs = phase_programs()
    phases = [_phase(*spec, program, printer) for spec, (_, _, program) in zip(PHASES, programs)]
    first_row = max(program.n_rows for *_, program in programs)
    guards = [
        _guards(*spec, program, printer)
        for spec, (_, _, program) in zip(GUARDS, guard_programs(first_row))
    ]
    return dict(
        phases=phases,
        guards=guards,
        table_rows=max(g["n_rows"] for g in guards),
        n_derivatives=max(1, *(ph["n_derivatives"] for ph in phases)),
    )


def taylor_inputs() -> tuple:
    """What the rendering depends on (the header's digest)."""
    return (
        *(rhs() for *_, rhs in PHASES),
        *(events() for *_, events in GUARDS),
    )
