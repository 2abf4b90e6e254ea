"""The C floor of the single-support phase: benchmarks/dop853_phase.c.jinja rendered from the
same SymPy expressions as the generated kernel (``derive.codegen.kernel_terms`` printed by
``sympy.ccode``) and the same rendered DOP853 combinations, compiled by gcc -O3 at benchmark
time and called through ctypes.  Nothing of it is installed or committed as built code.
"""

from __future__ import annotations

import ctypes
import shutil
import subprocess
import tempfile
from pathlib import Path

import jinja2
import numpy as np
import sympy as sp
from scipy.integrate._ivp import dop853_coefficients as coef

from derive.codegen import dop853_combinations, kernel_terms
from derive.kernels import all_kernels

HERE = Path(__file__).resolve().parent
CFLAGS = ("-O3", "-march=native", "-ffp-contract=off", "-fPIC", "-shared", "-std=c99")


def _rhs_lines() -> list[str]:
    kernels = all_kernels()
    terms = kernel_terms(kernels["ss_rhs"])
    lines = [f"const double {name} = {array}[{index}];" for name, array, index in terms.inputs]
    if terms.uses_L0:  # the generated slack_length kernel's expression, in C
        lines.append(f"const double L0 = {sp.ccode(kernels['slack_length'].in_parameters())};")
    lines += [f"const double {name} = {sp.ccode(e)};" for name, e in terms.atoms]
    lines += [f"const double {name} = {sp.ccode(e)};" for name, e in terms.intermediates]
    lines += [f"out[{i}] = {sp.ccode(e)};" for i, e in enumerate(terms.outputs)]
    return lines


def render() -> str:
    """The C source (a fixed-end-time DOP853 of single support)."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(HERE), trim_blocks=True, lstrip_blocks=True
    )
    step = dop853_combinations("K[{j}][i]")
    return env.get_template("dop853_phase.c.jinja").render(
        rhs_lines=_rhs_lines(),
        n=len(all_kernels()["ss_rhs"].output),
        n_stages=coef.N_STAGES,
        stages=[(s, " + ".join(terms)) for s, terms in step["stages"] if s < coef.N_STAGES],
        **{name: " + ".join(step[name]) for name in ("solution", "e5", "e3")},
    )


class CFloor:
    """The compiled C phase; ``integrate(y0, p, t_end, rtol, atol, n)`` runs it ``n`` times in
    C and returns the last (y_end, nfev)."""

    def __init__(self):
        if shutil.which("gcc") is None:
            raise RuntimeError("gcc not found")
        self._dir = tempfile.TemporaryDirectory(prefix="rollerwalk-cfloor-")
        source = Path(self._dir.name) / "phase.c"
        library = Path(self._dir.name) / "phase.so"
        source.write_text(render())
        subprocess.run(["gcc", *CFLAGS, str(source), "-o", str(library), "-lm"], check=True)
        self._lib = ctypes.CDLL(str(library))
        double_p = ctypes.POINTER(ctypes.c_double)
        self._lib.integrate_many.argtypes = [
            ctypes.c_long,
            double_p,
            double_p,
            ctypes.c_double,
            ctypes.c_double,
            ctypes.c_double,
            double_p,
            ctypes.POINTER(ctypes.c_long),
        ]
        self._out = np.empty(4)
        self._nfev = ctypes.c_long(0)
        self._ptr = lambda a: a.ctypes.data_as(double_p)

    def integrate(self, y0, p, t_end, rtol, atol, n=1):
        self._lib.integrate_many(
            n,
            self._ptr(y0),
            self._ptr(p),
            t_end,
            rtol,
            atol,
            self._ptr(self._out),
            ctypes.byref(self._nfev),
        )
        return self._out.copy(), int(self._nfev.value)
