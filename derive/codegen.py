"""Render the kernels of :mod:`derive.kernels` into numba modules with jinja2 (``templates/``).

Output is deterministic: kernels and symbols are visited in declaration order, CSE runs with
``order="canonical"``, trigonometric atoms are named and sorted by SymPy's default sort key.
Every file opens with a header naming its template, the generator versions and a hash of the
symbolic inputs.  Writing also deletes numba's on-disk caches of the generated modules and of
the runtime that calls them, since numba does not notice a callee changed in another file.
"""

from __future__ import annotations

import difflib
import hashlib
import re
from dataclasses import dataclass
from pathlib import Path

import jinja2
import numpy as np
import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from . import layout
from .kernels import Kernel, modules
from .symbols import L0, slack_length_definition
from .taylor_code import taylor_context, taylor_inputs
from .variants import VARIANTS, Theta_td, swing_angle

ROOT = Path(__file__).resolve().parent.parent
TEMPLATES = ROOT / "templates"
GENERATED = ROOT / "generated"
#: Directories whose numba caches depend on the generated code.
NUMBA_CACHE_OWNERS = (GENERATED, ROOT / "rollerwalk")


class KernelPrinter(PythonCodePrinter):
    """Python printer that names math functions unqualified (``from math import ...``)."""

    def __init__(self):
        super().__init__({"fully_qualified_modules": False, "standard": "python3"})


@dataclass(frozen=True)
class RenderedKernel:
    name: str
    signature: str
    summary: str
    equation: str
    argument_docs: tuple[str, ...]
    output_doc: str
    input_lines: tuple[str, ...]
    intermediate_lines: tuple[str, ...]
    output_lines: tuple[str, ...]
    returns_scalar: bool
    ops: int
    derived_by: str


def _atom_name(atom: sp.Function) -> str:
    argument = sp.sstr(atom.args[0])
    argument = argument.replace(" - ", "_minus_").replace(" + ", "_plus_").replace("*", "")
    argument = argument.replace("-", "neg_")
    return f"{type(atom).__name__}_{re.sub(r'[^0-9A-Za-z_]', '', argument)}"


@dataclass(frozen=True)
class KernelTerms:
    """A kernel's expression as straight-line code, independent of the target language: the
    inputs it reads ((name, array, index)), whether it needs L0 = H - R and Theta_td, the
    named sin/cos atoms, the CSE intermediates and the reduced outputs (row-major)."""

    inputs: tuple[tuple[str, str, int], ...]
    uses_L0: bool
    uses_swing_angle: bool
    atoms: tuple[tuple[str, sp.Expr], ...]
    intermediates: tuple[tuple[str, sp.Expr], ...]
    outputs: tuple[sp.Expr, ...]
    argument_docs: tuple[str, ...]
    ops: int


def kernel_terms(kernel: Kernel) -> KernelTerms:
    """Expand, name trigonometric atoms and CSE a kernel (deterministic: canonical order)."""
    output = kernel.output
    # products of sin/cos of the state angles instead of sin(2 theta), sin(theta1 - theta2): fewer
    # transcendental calls per evaluation
    flat = [sp.expand_trig(e) for e in ([output] if kernel.returns_scalar else list(output))]
    used = set().union(*(sp.sympify(e).free_symbols for e in flat))

    inputs = []
    argument_docs = []
    for argument in kernel.arguments:
        if argument.scalar:
            (quantity,) = argument.quantities
            argument_docs.append(f"{argument.name}: {quantity.meaning} ({quantity.unit})")
            continue
        rows = []
        for index, (symbol, quantity) in enumerate(zip(argument.symbols, argument.quantities)):
            rows.append(f"{index}: {quantity.name} ({quantity.unit})")
            needed = (
                symbol in used
                or (symbol in slack_length_definition().free_symbols and L0 in used)
                or (symbol in swing_angle().free_symbols and Theta_td in used)
            )
            if needed:
                inputs.append((symbol.name, argument.name, index))
        argument_docs.append(f"{argument.name}: " + ", ".join(rows))

    atoms = sorted(
        set().union(*(sp.sympify(e).atoms(sp.sin, sp.cos) for e in flat)), key=sp.default_sort_key
    )
    atom_symbols = {atom: sp.Symbol(_atom_name(atom)) for atom in atoms}
    flat = [sp.sympify(e).xreplace(atom_symbols) for e in flat]
    replacements, reduced = sp.cse(flat, symbols=sp.numbered_symbols("w"), order="canonical")
    ops = sum(sp.count_ops(e) for _, e in replacements) + sum(sp.count_ops(e) for e in reduced)
    return KernelTerms(
        tuple(inputs),
        L0 in used,
        Theta_td in used,
        tuple((atom_symbols[a].name, a) for a in atoms),
        tuple((sym.name, e) for sym, e in replacements),
        tuple(reduced),
        tuple(argument_docs),
        int(ops + len(atoms)),
    )


def _render_kernel(kernel: Kernel, printer: KernelPrinter) -> RenderedKernel:
    """A kernel as straight-line Python; one with ``rates`` writes the rates kernel's terms
    first (into ``rates``), its own intermediates renamed v*, the inputs and sin/cos shared."""
    terms = kernel_terms(kernel)
    parts = [(kernel, terms, "out", {})]
    if kernel.rates is not None:
        renamed = {sp.Symbol(name): sp.Symbol("v" + name[1:]) for name, _ in terms.intermediates}
        parts = [
            (kernel.rates, kernel_terms(kernel.rates), "rates", {}),
            (kernel, terms, "out", renamed),
        ]
    inputs = dict.fromkeys(
        f"{name} = {array}[{index}]" for _, t, _, _ in parts for name, array, index in t.inputs
    )
    input_lines = list(inputs)
    if any(t.uses_L0 for _, t, _, _ in parts):
        slack = printer.doprint(slack_length_definition())
        input_lines.append(f"L0 = {slack}  # spring slack length (m)")
    if any(t.uses_swing_angle for _, t, _, _ in parts):
        angle = printer.doprint(swing_angle())
        input_lines.append(f"Theta_td = {angle}  # swing-limb angle at time t (rad)")
    atoms = {name: atom for _, t, _, _ in parts for name, atom in t.atoms}
    intermediate_lines = [f"{name} = {printer.doprint(a)}" for name, a in atoms.items()]
    output_lines = []
    for part, part_terms, array, renamed in parts:
        intermediate_lines += [
            f"{renamed.get(sp.Symbol(name), name)} = {printer.doprint(e.xreplace(renamed))}"
            for name, e in part_terms.intermediates
        ]
        output_lines += _output_lines(part, part_terms, array, renamed, printer)
    if kernel.returns_scalar:
        out_args = ""
    else:
        out_args = ", rates, out" if kernel.rates is not None else ", out"
    signature = ", ".join(a.name for a in kernel.arguments) + out_args
    return RenderedKernel(
        kernel.name,
        signature,
        kernel.summary,
        kernel.equation,
        tuple(terms.argument_docs),
        kernel.output_doc,
        tuple(input_lines),
        tuple(intermediate_lines),
        tuple(output_lines),
        kernel.returns_scalar,
        int(sum(t.ops for _, t, _, _ in parts)),
        kernel.derived_by,
    )


def _output_lines(kernel, terms, array, renamed, printer) -> list[str]:
    reduced = [e.xreplace(renamed) for e in terms.outputs]
    if kernel.returns_scalar:
        return [f"return {printer.doprint(reduced[0])}"]
    rows, cols = kernel.output.shape
    assign = "+=" if kernel.accumulate else "="
    return [
        f"{array}[{i}] {assign} {printer.doprint(reduced[i])}"
        if cols == 1
        else f"{array}[{i}, {j}] {assign} {printer.doprint(reduced[i * cols + j])}"
        for i in range(rows)
        for j in range(cols)
        if not (kernel.accumulate and reduced[i * cols + j] == 0)
    ]


def _environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )


def _header(template: str, digest: str) -> str:
    return (
        f"# Generated from templates/{template} by `python -m derive generate`.\n"
        "# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is "
        "stale.\n"
        f"# sympy {sp.__version__}, jinja2 {jinja2.__version__}; symbolic inputs sha256 {digest}"
    )


def _digest(*items) -> str:
    return hashlib.sha256(
        "\n".join(sp.srepr(i) if isinstance(i, sp.Basic) else repr(i) for i in items).encode()
    ).hexdigest()[:16]


def render_all() -> dict[str, str]:
    """File name (relative to ``generated/``) -> file text."""
    env = _environment()
    printer = KernelPrinter()
    files = {}
    files["layout.py"] = _render_layout(env)
    module_docs = {}
    for module, (doc, kernels) in modules().items():
        rendered = [_render_kernel(k, printer) for k in kernels]
        functions = sorted(
            {
                name
                for r in rendered
                for line in r.intermediate_lines + r.output_lines
                for name in re.findall(r"\b(sin|cos|tan|atan2|atan|sqrt)\(", line)
            }
        )
        files[f"{module}.py"] = env.get_template("kernels.py.jinja").render(
            header=_header("kernels.py.jinja", _digest(*(k.output for k in kernels))),
            doc=doc,
            kernels=rendered,
            math_functions=functions,
        )
        module_docs[module] = (doc, [k.name for k in kernels])
    files["dop853_tableau.py"] = _render_tableau(env)
    files["dop853_step.py"] = _render_step(env)
    files["taylor.py"] = _render_taylor(env, printer)
    files["__init__.py"] = env.get_template("package_init.py.jinja").render(
        header=_header("package_init.py.jinja", _digest(module_docs)), modules=module_docs
    )
    return files


def _render_layout(env) -> str:
    """Index constants of every flat array, and the phase / event / outcome tables."""
    tables = {name: getattr(layout, name) for name in dir(layout) if name.isupper()}
    outcome_codes = {o.name: i for i, o in enumerate(layout.OUTCOMES)}
    events = {
        "single": layout.SINGLE_SUPPORT_EVENTS,
        "double": layout.DOUBLE_SUPPORT_EVENTS,
        "flight": layout.FLIGHT_EVENTS,
    }
    state_sizes = {
        "single": len(layout.SINGLE_SUPPORT_STATE),
        "double": len(layout.DOUBLE_SUPPORT_STATE),
        "flight": len(layout.FLIGHT_STATE),
    }
    phase_codes = {ph.name: i for i, ph in enumerate(layout.PHASES)}
    supports = {ph.name: ph.support for ph in layout.PHASES}
    margin_names = [m.name for m in layout.START_MARGINS]
    # per gait: (phase code, event index, next phase code or -1 for the end of the half cycle)
    transitions = [
        [
            (
                phase_codes[tr.phase],
                [e.name for e in events[supports[tr.phase]]].index(tr.event),
                phase_codes[tr.next] if tr.next else -1,
            )
            for tr in gait.transitions
        ]
        for gait in layout.GAITS
    ]
    required_margins = [
        [name in gait.start_margins for name in margin_names] for gait in layout.GAITS
    ]
    for gait in layout.GAITS:
        assert set(gait.start_margins) <= set(margin_names), gait
    return env.get_template("layout.py.jinja").render(
        header=_header("layout.py.jinja", _digest(*sorted(tables.items()), VARIANTS)),
        layout=layout,
        variants=VARIANTS,
        outcome_codes=outcome_codes,
        state_sizes=state_sizes,
        transitions=transitions,
        required_margins=required_margins,
    )


def _render_tableau(env) -> str:
    """The DOP853 coefficients as exact float literals (repr round-trips every double)."""
    from scipy.integrate._ivp import dop853_coefficients as coef

    def rows(array):
        array = np.asarray(array, dtype=float)
        if array.ndim == 1:
            return [", ".join(repr(float(v)) for v in array)]
        return ["[" + ", ".join(repr(float(v)) for v in row) + "]" for row in array]

    arrays = [(name, rows(getattr(coef, name))) for name in ("A", "B", "C", "D", "E3", "E5")]
    return env.get_template("dop853_tableau.py.jinja").render(
        header=_header("dop853_tableau.py.jinja", _digest(*(repr(a) for a in arrays))),
        n_stages=coef.N_STAGES,
        n_stages_extended=coef.N_STAGES_EXTENDED,
        interpolator_power=coef.INTERPOLATOR_POWER,
        arrays=arrays,
    )


def _terms(coefficients, operand) -> list[str]:
    """``c0 * K[0, i]``, ``c3 * K[3, i]``, ... over the nonzero coefficients, in order (the
    product written as the runtime's loops wrote it: ``operand(j, c)``)."""
    return [operand(j, repr(float(c))) for j, c in enumerate(coefficients) if c != 0.0]


def dop853_combinations(stage_value: str) -> dict:
    """The DOP853 step's linear combinations as lists of terms with literal coefficients, zero
    terms left out, in tableau order: ``stages`` [(s, terms)] of the step and the dense output,
    ``solution``, the error estimates ``e5`` and ``e3``, ``dense`` [(k, terms)].
    ``stage_value`` spells stage j's component i in the target language, e.g. ``K[{j}, i]``."""
    from scipy.integrate._ivp import dop853_coefficients as coef

    def coef_times_k(j, c):
        return f"{c} * {stage_value.format(j=j)}"

    def k_times_coef(j, c):
        return f"{stage_value.format(j=j)} * {c}"

    rows = [s for s in range(1, coef.N_STAGES_EXTENDED) if s != coef.N_STAGES]
    return dict(
        stages=[(s, _terms(coef.A[s, :s], coef_times_k)) for s in rows],
        solution=_terms(coef.B, coef_times_k),
        e5=_terms(coef.E5, k_times_coef),
        e3=_terms(coef.E3, k_times_coef),
        dense=[(k, _terms(row, coef_times_k)) for k, row in enumerate(coef.D)],
    )


def _render_step(env) -> str:
    """The step's linear combinations with literal coefficients (templates/dop853_step)."""
    from scipy.integrate._ivp import dop853_coefficients as coef

    return env.get_template("dop853_step.py.jinja").render(
        header=_header(
            "dop853_step.py.jinja",
            _digest(*(repr(np.asarray(getattr(coef, n)).tolist()) for n in "A B D E3 E5".split())),
        ),
        n_stages=coef.N_STAGES,
        n_stages_extended=coef.N_STAGES_EXTENDED,
        **dop853_combinations("K[{j}, i]"),
    )


def _render_taylor(env, printer) -> str:
    """Each phase's Taylor program, its tangents and each support kind's guards
    (derive/taylor.py, derive/taylor_code.py) as numba functions (templates/taylor)."""
    return env.get_template("taylor.py.jinja").render(
        header=_header("taylor.py.jinja", _digest(*taylor_inputs())), **taylor_context(printer)
    )


def stale_files(directory: Path = GENERATED, files: dict[str, str] | None = None) -> list[str]:
    """Names of generated files in ``directory`` that differ from a fresh rendering (or from
    ``files``, one made before: render_all()), missing or extra.  Empty when the directory
    matches the symbolic model byte for byte."""
    files = render_all() if files is None else files
    present = {p.name for p in Path(directory).glob("*.py")}
    stale = sorted(present ^ set(files))
    stale += sorted(
        name
        for name in files.keys() & present
        if (Path(directory) / name).read_text() != files[name]
    )
    return stale


def stale_diff(directory: Path = GENERATED, files: dict[str, str] | None = None) -> str:
    """Unified diff from the files in ``directory`` to a fresh rendering ('' when current)."""
    files = render_all() if files is None else files
    directory = Path(directory)
    chunks = []
    for name in sorted(set(files) | {p.name for p in directory.glob("*.py")}):
        path = directory / name
        old = path.read_text().splitlines(keepends=True) if path.exists() else []
        new = files.get(name, "").splitlines(keepends=True)
        chunks += difflib.unified_diff(
            old,
            new,
            f"{directory.name}/{name} (committed)",
            f"{directory.name}/{name} (rendered now)",
        )
    return "".join(chunks)


def clear_numba_caches(directories=NUMBA_CACHE_OWNERS) -> int:
    """Delete numba cache files (``*.nbi``, ``*.nbc``) under ``directories``; return the count."""
    removed = 0
    for directory in directories:
        for path in Path(directory).rglob("*.nb[ic]"):
            path.unlink()
            removed += 1
    return removed


def write_all(target: Path = GENERATED) -> list[Path]:
    """Write every generated file into ``target``; remove stale ones; clear numba caches."""
    target.mkdir(parents=True, exist_ok=True)
    files = render_all()
    written = []
    for name, text in files.items():
        path = target / name
        path.write_text(text)
        written.append(path)
    for stale in target.glob("*.py"):
        if stale.name not in files:
            stale.unlink()
    if target == GENERATED:
        clear_numba_caches()
    return written
