"""Compile (or load from the cache) every numerical kernel now, with a line per stage.

    rollerwalk compile

numba compiles the kernels on first use, once per version of the compiled sources: a minute or
two on 2 cores (docs/benchmarks.md), after which every run loads them in about a second.  This
command does that work up front, saying what it is doing, instead of inside the first solve
(on a terminal, a stage's line names the function numba is compiling as it goes); ``make run``
runs it before the paper's gait.  ``--integrator taylor`` compiles the same stages on the
Taylor integrator (compiled apart, only where it is used: docs/integrators.md).  Exit status
0, or 130 when interrupted (Ctrl-C: one line; what was compiled is kept).
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time

from .common import Parser
from .process import EXIT_INTERRUPTED, run_command


def _stages():
    """(what, call) for each group of compiled entry points a user reaches."""
    import numpy as np

    from ..model import paper
    from ..model.parameters import ModelParameters
    from ..solve.periodic import continuation, simulate, solve
    from ..solve.sensitivity import stance_curves

    preferred, speed = ModelParameters(**paper.PREFERRED_PARAMETERS), paper.PREFERRED_SPEED
    gait = {}
    return (
        (
            "periodic gaits, Jacobians, Floquet multipliers",
            lambda: gait.setdefault("walk", solve(preferred, speed)),
        ),
        (
            "one half cycle with samples",
            lambda: simulate(preferred, gait["walk"].initial_L, gait["walk"].initial_theta_dot),
        ),
        (
            "continuation (sweeps, fits)",
            lambda: continuation(preferred, ModelParameters(stiffness=23000.0), speed, steps=2),
        ),
        (
            "fit curves and their exact parameter derivatives",
            lambda: stance_curves(
                gait["walk"], np.linspace(0.0, 100.0, 11), ("stiffness", "angle")
            ),
        ),
        (
            "running gaits",
            lambda: solve(
                ModelParameters(radius=0.0, stiffness=20000.0, angle=22.0), 5.0, gait="run"
            ),
        ),
    )


def _compiling_ticker(line: str, stream, width: int | None = None):
    """Context manager: while it is open, every function numba starts compiling rewrites the
    stage's ``line`` on the terminal ``stream`` with the time so far, that function's name and
    how many have been compiled (the first stage compiles for half a minute or so), cut to the
    terminal's ``width``."""
    from numba.core import event

    began = time.perf_counter()
    count = 0
    width = width or shutil.get_terminal_size().columns

    class Ticker(event.Listener):
        def on_start(self, started):
            nonlocal count
            count += 1
            function = getattr(started.data.get("dispatcher"), "py_func", None)
            name = getattr(function, "__qualname__", "?")
            module = getattr(function, "__module__", "") or ""
            shown = (
                f"{module.rsplit('.', 1)[-1]}.{name}" if module.startswith("rollerwalk") else name
            )
            text = (
                f"{line} {time.perf_counter() - began:.0f} s: compiling {shown} (function {count})"
            )
            stream.write(f"\r{text[: width - 1]}\033[K")  # one terminal row, no wrapping
            stream.flush()

        def on_end(self, ended):
            pass

    return event.install_listener("numba:compile", Ticker())


def main(argv=None, prog: str = "rollerwalk compile") -> int:
    Parser(
        prog=prog, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    ).parse_args(argv)
    import os

    start = time.perf_counter()
    stages = _stages()
    for number, (what, call) in enumerate(stages, start=1):
        began = time.perf_counter()
        line = f"{prog}: [{number}/{len(stages)}] {what} ..."
        print(line, end="", file=sys.stderr, flush=True)
        try:
            if sys.stderr.isatty():
                with _compiling_ticker(line, sys.stderr):
                    call()
                print(f"\r{line}\033[K", end="", file=sys.stderr)
            else:
                call()
        except KeyboardInterrupt:  # the stage's line ends, numba's stack is not shown
            print(
                f" interrupted; the kernels compiled so far are cached: run {prog} again to finish",
                file=sys.stderr,
                flush=True,
            )
            return EXIT_INTERRUPTED
        print(f" {time.perf_counter() - began:.1f} s", file=sys.stderr, flush=True)
    print(
        f"{prog}: every kernel is compiled ({time.perf_counter() - start:.0f} s); cached in "
        f"{os.environ.get('NUMBA_CACHE_DIR', 'numba default cache')}",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":
    run_command(main, "python -m rollerwalk.cli.compile")
