"""Compile (or load from the cache) every numerical kernel now, with a line per stage.

    rollerwalk compile

numba compiles the kernels on first use, once per version of the compiled sources: under a minute
on 2 cores (docs/benchmarks.md), after which every run loads them in about a second.  This
command does that work up front, saying what it is doing, instead of inside the first solve;
``make run`` runs it before the paper's gait.  Exit status 0.
"""

from __future__ import annotations

import argparse
import sys
import time

from .common import Parser, exit_cli


def _stages():
    """(what, call) for each group of compiled entry points a user reaches."""
    import numpy as np

    from ..model.parameters import ModelParameters
    from ..solve.gait import continuation, simulate, solve
    from ..solve.sensitivity import stance_curves

    preferred = ModelParameters()
    gait = {}
    return (
        (
            "periodic gaits, Jacobians, Floquet multipliers",
            lambda: gait.setdefault("walk", solve(preferred, 1.35)),
        ),
        (
            "one half cycle with samples",
            lambda: simulate(preferred, gait["walk"].initial_L, gait["walk"].initial_theta_dot),
        ),
        (
            "continuation (sweeps, fits)",
            lambda: continuation(preferred, ModelParameters(stiffness=23000.0), 1.35, steps=2),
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


def main(argv=None, prog: str = "rollerwalk compile") -> int:
    Parser(
        prog=prog, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    ).parse_args(argv)
    import os

    start = time.perf_counter()
    stages = _stages()
    for number, (what, call) in enumerate(stages, start=1):
        began = time.perf_counter()
        print(f"{prog}: [{number}/{len(stages)}] {what} ...", end="", file=sys.stderr, flush=True)
        call()
        print(f" {time.perf_counter() - began:.1f} s", file=sys.stderr, flush=True)
    print(
        f"{prog}: every kernel is compiled ({time.perf_counter() - start:.0f} s); cached in "
        f"{os.environ.get('NUMBA_CACHE_DIR', 'numba default cache')}",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":
    exit_cli(main())
