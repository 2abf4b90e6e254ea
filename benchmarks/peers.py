"""The single-support phase against the peers a numba user would pick, side by side.

One problem for all: single support of the Table 1 preferred gait from its upright start to a
fixed end time (90 % of its touchdown time, so no event fires), DOP853 at rtol 1e-10,
atol 1e-12, every solver given the generated right-hand side:

* rollerwalk's compiled core (``integrate_phase``; it also evaluates the phase's five guards
  after every step, which the others do not);
* SciPy ``solve_ivp(method="DOP853")`` calling the generated @njit kernel (a numba user's first
  try);
* CyRK's C++ ``nbsolve2_ivp`` and numbalsoda's ``dop853`` with the kernel as a numba cfunc
  (the optional ``bench`` extra; skipped with a note when not installed);
* the C floor (benchmarks/c_floor.py): the same expressions and step in C, gcc -O3.

Each side runs INNER integrations in its own compiled loop (an @njit loop, or a loop in C), so
no per-call Python or foreign-call overhead is timed; repetitions are interleaved (one batch of
each in turn), so every side sees the same host moments.  The report gives medians and minima,
RHS evaluations (counted through the parameter array where a library does not report them) and
ns per RHS evaluation.
"""

from __future__ import annotations

import time

import numba
import numpy as np
from numba.core import cgutils
from numba.extending import intrinsic

from rollerwalk import ModelParameters, solve
from rollerwalk.generated import layout as lay
from rollerwalk.generated.single_support import ss_rhs
from rollerwalk.model import paper

RTOL, ATOL = 1e-10, 1e-12
END_FRACTION = 0.9
REPEATS, INNER = 25, 20


def problem():
    """(x0, p, t_end) of the preferred gait's single support."""
    gait = solve(ModelParameters(**paper.PREFERRED_PARAMETERS), paper.PREFERRED_SPEED)
    x0 = np.zeros(lay.N_SS)
    x0[lay.SS_L], x0[lay.SS_THETA_DOT] = gait.initial_L, gait.initial_theta_dot
    return x0, gait.params.to_array(), END_FRACTION * gait.half.touchdown_time


def _rollerwalk(x0, p, t_end):
    from rollerwalk.core.integrator import HIT_TIME_LIMIT, integrate_phase
    from rollerwalk.core.phases import SS1
    from rollerwalk.core.records import columns, samples_every, tolerances

    @numba.njit
    def loop(n, x0, p, no_columns, limits, no_samples):
        for _ in range(n):
            status, _, t, y, _, nfev = integrate_phase(
                SS1, lay.GAIT_WALK, 0.0, x0, p, no_columns, limits, -1.0, no_samples
            )
        return status == HIT_TIME_LIMIT and t == limits.t_max, y, nfev

    def run(n):
        limits = tolerances(RTOL, ATOL, t_end)
        ok, y, nfev = loop(n, x0, p, columns(0), limits, samples_every(0.0, 0))
        assert ok
        return y, nfev

    return run


def _scipy(x0, p, t_end):
    from scipy.integrate import solve_ivp

    out = np.empty(lay.N_SS)

    def fun(_t, y):
        ss_rhs(y, p, out)
        return out.copy()

    def run(n):
        for _ in range(n):
            sol = solve_ivp(fun, (0.0, t_end), x0, method="DOP853", rtol=RTOL, atol=ATOL)
        return sol.y[:, -1], sol.nfev

    return run


#: Calls of the callbacks below (the libraries do not report RHS evaluations); the callbacks
#: reach it through its address, compiled in as a constant.
CALLS = np.zeros(1, dtype=np.int64)
_CALLS_ADDRESS = CALLS.ctypes.data


@intrinsic
def _as_pointer(typingctx, address):
    """An integer address as a void pointer (for numba.carray)."""

    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], cgutils.voidptr_t)

    return numba.types.voidptr(address), codegen


@numba.njit
def _counted_rhs(y_ptr, dy_ptr, p_ptr):
    """The generated kernel over a C callback's pointers, counting its calls in CALLS."""
    y = numba.carray(y_ptr, lay.N_SS)
    dy = numba.carray(dy_ptr, lay.N_SS)
    prm = numba.carray(p_ptr, lay.N_PARAMS)
    ss_rhs(y, prm, dy)
    calls = numba.carray(_as_pointer(_CALLS_ADDRESS), 1, dtype=np.int64)
    calls[0] += 1


def _cyrk(x0, p, t_end):
    from CyRK import nbsolve2_ivp

    signature = numba.types.void(
        numba.types.CPointer(numba.types.float64),
        numba.types.float64,
        numba.types.CPointer(numba.types.float64),
        numba.types.CPointer(numba.types.float64),
    )

    @numba.cfunc(signature)
    def rhs(dy_ptr, _t, y_ptr, p_ptr):  # CyRK's order: dy, t, y, args
        _counted_rhs(y_ptr, dy_ptr, p_ptr)

    address = rhs.address

    @numba.njit
    def loop(n, x0, args, t_end):
        for _ in range(n):
            result = nbsolve2_ivp(
                address, (0.0, t_end), x0, method="DOP853", args=args, rtol=RTOL, atol=ATOL
            )
            y = result.y[:, -1].copy()
            result.free()
        return y

    def run(n):
        CALLS[0] = 0
        y = loop(n, x0, p, t_end)
        return y, int(CALLS[0]) // n

    return run


def _numbalsoda(x0, p, t_end):
    from numbalsoda import dop853, lsoda_sig

    @numba.cfunc(lsoda_sig)
    def rhs(_t, y_ptr, dy_ptr, p_ptr):  # numbalsoda's order: t, u, du, data
        _counted_rhs(y_ptr, dy_ptr, p_ptr)

    address = rhs.address
    times = np.array([0.0, t_end])

    @numba.njit
    def loop(n, x0, data):
        for _ in range(n):
            usol, success = dop853(address, x0, times, data=data, rtol=RTOL, atol=ATOL)
        return success, usol[-1].copy()

    def run(n):
        CALLS[0] = 0
        success, y = loop(n, x0, p)
        assert success
        return y, int(CALLS[0]) // n

    return run


def _c_floor(x0, p, t_end):
    from .c_floor import CFloor

    floor = CFloor()

    def run(n):
        return floor.integrate(x0, p, t_end, RTOL, ATOL, n)

    return run


def _taylor(tol):
    """rollerwalk's generated Taylor integrator (core/taylor.py) at tolerance ``tol``: no
    guards, and no RHS evaluations to count (its work is the coefficient recurrences)."""

    def make(x0, p, t_end):
        from rollerwalk.core.phases import SS1
        from rollerwalk.core.taylor import taylor_integrate

        @numba.njit
        def loop(n, x0, p, t_end):
            y = x0
            for _ in range(n):
                y, _ = taylor_integrate(SS1, x0, p, t_end, tol)
            return y

        def run(n):
            return loop(n, x0, p, t_end), None

        return run

    return make


def reference_end_state(x0, p, t_end) -> np.ndarray:
    """The phase's end state from SciPy's DOP853 at rtol 1e-13, atol 1e-15: what every
    peer's end-state error is measured against."""
    from scipy.integrate import solve_ivp

    out = np.empty(lay.N_SS)

    def fun(_t, y):
        ss_rhs(y, p, out)
        return out.copy()

    return solve_ivp(fun, (0.0, t_end), x0, method="DOP853", rtol=1e-13, atol=1e-15).y[:, -1]


PEERS = {
    "rollerwalk": _rollerwalk,
    "rollerwalk Taylor (tol 1e-8)": _taylor(1e-8),
    "rollerwalk Taylor (tol 1e-10)": _taylor(1e-10),
    "rollerwalk Taylor (tol 1e-12)": _taylor(1e-12),
    "scipy solve_ivp + generated @njit": _scipy,
    "CyRK nbsolve2_ivp": _cyrk,
    "numbalsoda dop853": _numbalsoda,
    "C floor (gcc -O3)": _c_floor,
}


def bench_peers(repeats=REPEATS, inner=INNER) -> dict:
    """Per peer: median and minimum time of the phase (s), RHS evaluations where the peer
    reports them, the end state's largest difference from rollerwalk's and its error against
    a tight reference (:func:`reference_end_state`)."""
    x0, p, t_end = problem()
    exact = reference_end_state(x0, p, t_end)
    runs, skipped = {}, {}
    for name, make in PEERS.items():
        try:
            runs[name] = make(x0, p, t_end)
            runs[name](1)  # compile / warm up
        except ImportError as error:
            skipped[name] = f"not installed ({error.name}): pip install 'rollerwalk[bench]'"
            runs.pop(name, None)
        except (RuntimeError, OSError) as error:
            skipped[name] = str(error)
            runs.pop(name, None)
    times = {name: [] for name in runs}
    scipy_inner = max(1, inner // 20)  # the interpreted peer is ~100x slower
    for _ in range(repeats):
        for name, run in runs.items():
            n = scipy_inner if name.startswith("scipy") else inner
            start = time.perf_counter()
            run(n)
            times[name].append((time.perf_counter() - start) / n)
    reference, _ = runs["rollerwalk"](1)
    out = {}
    for name, run in runs.items():
        y, nfev = run(1)
        median, best = float(np.median(times[name])), float(np.min(times[name]))
        out[name] = dict(
            median_s=median,
            min_s=best,
            rhs_evaluations=None if nfev is None else int(nfev),
            ns_per_rhs=None if nfev is None else 1e9 * best / nfev,
            end_state_difference=float(np.max(np.abs(np.asarray(y) - reference))),
            end_state_error=float(np.max(np.abs(np.asarray(y) - exact))),
        )
    ours = out["rollerwalk"]["min_s"]
    for entry in out.values():
        entry["ratio_to_rollerwalk"] = entry["min_s"] / ours
    return dict(peers=out, skipped=skipped, t_end=float(t_end), rtol=RTOL, atol=ATOL)
