"""The single-support phase against the peers a numba user would pick, side by side.

One problem for all: single support of the Table 1 preferred gait from its upright start to a
fixed end time (90 % of its touchdown time, so no event fires), every solver given the same
right-hand side (the generated kernel, or for heyoka the same SymPy expression):

* rollerwalk's compiled core (``integrate_phase``, DOP853; it also evaluates the phase's five
  guards after every step, which the others do not);
* SciPy ``solve_ivp(method="DOP853")`` calling the generated @njit kernel (a numba user's first
  try);
* CyRK's C++ ``nbsolve2_ivp`` and numbalsoda's ``dop853`` with the kernel as a numba cfunc
  (the optional ``bench`` extra; skipped with a note when not installed);
* the C floor (benchmarks/c_floor.py): the same expressions and step in C, gcc -O3;
* rollerwalk's generated Taylor integrator (``core/taylor.py``, no guards yet);
* heyoka's Taylor integrator, scalar and batch mode (benchmarks/heyoka_peer.py; the ``bench``
  extra).

The DOP853 peers run at rtol RTOLS (atol = rtol / 100), the Taylor integrators at TAYLOR_TOLS
and at the tolerance where heyoka's scalar end state is as accurate as our DOP853's at rtol
1e-10 (:func:`benchmarks.heyoka_peer.matching_tolerance`); every row has its end-state error
against a tight reference, so the peers are compared at equal accuracy
(benchmarks/accuracy.py) as well as at equal tolerance.

Each side runs INNER integrations in its own compiled loop (an @njit loop, or a loop in C), so
no per-call Python or foreign-call overhead is timed; heyoka, called from Python, has the
time of as many trivial calls subtracted (benchmarks/heyoka_peer.py).  Repetitions are
interleaved (one batch of each in turn), so every side sees the same host moments.  The report
gives medians and minima, RHS evaluations (counted through the parameter array where a library
does not report them) or Taylor steps, and ns per RHS evaluation.
"""

from __future__ import annotations

import time
from functools import cache

import numba
import numpy as np
from numba.core import cgutils
from numba.extending import intrinsic

from rollerwalk import ModelParameters, solve
from rollerwalk.generated import layout as lay
from rollerwalk.generated.single_support import ss_rhs
from rollerwalk.model import paper

from .accuracy import equal_accuracy

RTOL, ATOL = 1e-10, 1e-12
#: the DOP853 peers' tolerances (atol = rtol * ATOL / RTOL): the headline RTOL and one each side
RTOLS = (1e-9, RTOL, 1e-11)
#: the Taylor integrators' tolerances (plus the matched one found at run time)
TAYLOR_TOLS = (1e-8, 1e-10, 1e-12)
END_FRACTION = 0.9
REPEATS, INNER = 25, 20


def problem():
    """(x0, p, t_end) of the preferred gait's single support."""
    gait = solve(ModelParameters(**paper.PREFERRED_PARAMETERS), paper.PREFERRED_SPEED)
    x0 = np.zeros(lay.N_SS)
    x0[lay.SS_L], x0[lay.SS_THETA_DOT] = gait.initial_L, gait.initial_theta_dot
    return x0, gait.params.to_array(), END_FRACTION * gait.half.touchdown_time


def _atol(rtol):
    return rtol * ATOL / RTOL


def _rollerwalk(x0, p, t_end, rtol):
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
        limits = tolerances(rtol, _atol(rtol), t_end)
        ok, y, nfev = loop(n, x0, p, columns(0), limits, samples_every(0.0, 0))
        assert ok
        return y, nfev, None

    return run


def _scipy_end(x0, p, t_end, rtol, atol):
    """SciPy's DOP853 over the generated kernel: (end state, RHS evaluations)."""
    from scipy.integrate import solve_ivp

    out = np.empty(lay.N_SS)

    def fun(_t, y):
        ss_rhs(y, p, out)
        return out.copy()

    sol = solve_ivp(fun, (0.0, t_end), x0, method="DOP853", rtol=rtol, atol=atol)
    return sol.y[:, -1], sol.nfev


def _scipy(x0, p, t_end, rtol):
    def run(n):
        for _ in range(n):
            y, nfev = _scipy_end(x0, p, t_end, rtol, _atol(rtol))
        return y, nfev, None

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


def _cyrk(x0, p, t_end, rtol):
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
    def loop(n, x0, args, t_end, rtol, atol):
        for _ in range(n):
            result = nbsolve2_ivp(
                address, (0.0, t_end), x0, method="DOP853", args=args, rtol=rtol, atol=atol
            )
            y = result.y[:, -1].copy()
            result.free()
        return y

    def run(n):
        CALLS[0] = 0
        y = loop(n, x0, p, t_end, rtol, _atol(rtol))
        return y, int(CALLS[0]) // n, None

    return run


def _numbalsoda(x0, p, t_end, rtol):
    from numbalsoda import dop853, lsoda_sig

    @numba.cfunc(lsoda_sig)
    def rhs(_t, y_ptr, dy_ptr, p_ptr):  # numbalsoda's order: t, u, du, data
        _counted_rhs(y_ptr, dy_ptr, p_ptr)

    address = rhs.address
    times = np.array([0.0, t_end])

    @numba.njit
    def loop(n, x0, data, rtol, atol):
        for _ in range(n):
            usol, success = dop853(address, x0, times, data=data, rtol=rtol, atol=atol)
        return success, usol[-1].copy()

    def run(n):
        CALLS[0] = 0
        success, y = loop(n, x0, p, rtol, _atol(rtol))
        assert success
        return y, int(CALLS[0]) // n, None

    return run


@cache
def _c_floor_library():
    """The C floor, compiled once for all its tolerance rows."""
    from .c_floor import CFloor

    return CFloor()


def _c_floor(x0, p, t_end, rtol):
    floor = _c_floor_library()

    def run(n):
        return *floor.integrate(x0, p, t_end, rtol, _atol(rtol), n), None

    return run


def _taylor(x0, p, t_end, tol):
    """rollerwalk's generated Taylor integrator (core/taylor.py) at tolerance ``tol``: no
    guards, and no RHS evaluations to count (its work is the coefficient recurrences)."""
    from rollerwalk.core.phases import SS1
    from rollerwalk.core.taylor import taylor_integrate

    @numba.njit
    def loop(n, x0, p, t_end, tol):
        y, steps = x0, 0
        for _ in range(n):
            y, steps = taylor_integrate(SS1, x0, p, t_end, tol)
        return y, steps

    def run(n):
        y, steps = loop(n, x0, p, t_end, tol)
        return y, None, steps

    return run


def _heyoka_scalar(x0, p, t_end, tol):
    from .heyoka_peer import scalar  # the optional bench extra: a missing heyoka is skipped

    return scalar(x0, p, t_end, tol)


def _heyoka_batch(x0, p, t_end, tol):
    from .heyoka_peer import batch

    return batch(x0, p, t_end, tol)


def reference_end_state(x0, p, t_end) -> np.ndarray:
    """The phase's end state from SciPy's DOP853 at rtol 1e-13, atol 1e-15: what every
    peer's end-state error is measured against."""
    return _scipy_end(x0, p, t_end, 1e-13, 1e-15)[0]


#: family -> its factory, called (x0, p, t_end, tolerance) -> run(n) -> (end state, RHS
#: evaluations or None, steps or None): the DOP853 peers at RTOLS, their RTOL row named as
#: the family, and the Taylor integrators at TAYLOR_TOLS.
DOP853_PEERS = {
    "rollerwalk": _rollerwalk,
    "scipy solve_ivp + generated @njit": _scipy,
    "CyRK nbsolve2_ivp": _cyrk,
    "numbalsoda dop853": _numbalsoda,
    "C floor (gcc -O3)": _c_floor,
}
TAYLOR_PEERS = {
    "rollerwalk Taylor": _taylor,
    "heyoka scalar": _heyoka_scalar,
    "heyoka batch": _heyoka_batch,
}


def _tol(tol: float) -> str:
    return f"{tol:.3g}".replace("e-0", "e-")


def peer_rows(matched: float | None = None) -> dict:
    """Row name -> (family, tolerance, factory); with ``matched``, only the Taylor
    integrators' rows at that tolerance."""
    rows = {}
    if matched is None:
        for family, make in DOP853_PEERS.items():
            for rtol in RTOLS:
                name = family if rtol == RTOL else f"{family} (rtol {_tol(rtol)})"
                rows[name] = (family, rtol, make)
    for family, make in TAYLOR_PEERS.items():
        for tol in TAYLOR_TOLS if matched is None else (matched,):
            suffix = "" if matched is None else ", matched"
            rows[f"{family} (tol {_tol(tol)}{suffix})"] = (family, tol, make)
    return rows


def _prepare(rows, x0, p, t_end):
    """Each row's run, built and warmed up (compiled); rows whose library is missing or
    fails to build are skipped with the reason."""
    runs, skipped = {}, {}
    for name, (_, tol, make) in rows.items():
        try:
            run = make(x0, p, t_end, tol)
            run(1)  # compile / warm up
            runs[name] = run
        except ImportError as error:
            skipped[name] = f"not installed ({error.name}): pip install 'rollerwalk[bench]'"
        except (RuntimeError, OSError) as error:
            skipped[name] = str(error)
    return runs, skipped


def _matched_tolerance(runs, x0, p, t_end, exact) -> float | None:
    """heyoka's tolerance for our DOP853's end-state error at RTOL (None without heyoka)."""
    if not any(name.startswith("heyoka scalar") for name in runs):
        return None
    from .heyoka_peer import matching_tolerance

    target = float(np.max(np.abs(runs["rollerwalk"](1)[0] - exact)))
    return matching_tolerance(x0, p, t_end, exact, target)


def _clock(call, n) -> float:
    start = time.perf_counter()
    call(n)
    return time.perf_counter() - start


def _time(runs, repeats, inner) -> dict:
    """Per row, per repetition: the time of one trajectory (s), and of its share of trivial
    calls where the run has them (``run.overhead``, subtracted later)."""
    times = {name: ([], []) for name in runs}
    scipy_inner = max(1, inner // 20)  # the interpreted peer is ~100x slower
    for _ in range(repeats):
        for name, run in runs.items():
            n = scipy_inner if name.startswith("scipy") else inner
            per = n * getattr(run, "lanes", 1)
            times[name][0].append(_clock(run, n) / per)
            if hasattr(run, "overhead"):
                times[name][1].append(_clock(run.overhead, n) / per)
    return times


def _entry(row, run, times, reference, exact) -> dict:
    family, tol, _ = row
    y, nfev, steps = run(1)
    full, trivial = times
    best = min(full) - (min(trivial) if trivial else 0.0)
    lanes = getattr(run, "lanes", 1)
    return dict(
        family=family,
        tolerance=tol,
        median_s=float(np.median(full)) - (float(np.median(trivial)) if trivial else 0.0),
        min_s=best,
        rhs_evaluations=None if nfev is None else int(nfev),
        ns_per_rhs=None if nfev is None else 1e9 * best / nfev,
        steps=None if steps is None else int(steps),
        lanes=lanes,
        call_overhead_s=min(trivial) * lanes if trivial else None,
        end_state_difference=float(np.max(np.abs(np.asarray(y) - reference))),
        end_state_error=float(np.max(np.abs(np.asarray(y) - exact))),
    )


def bench_peers(repeats=REPEATS, inner=INNER) -> dict:
    """Per row (peer and tolerance): median and minimum time of the phase per trajectory (s),
    RHS evaluations or steps where the peer reports them, the end state's largest difference
    from rollerwalk's and its error against a tight reference (:func:`reference_end_state`);
    and each peer's time at our DOP853's end-state error (benchmarks/accuracy.py)."""
    x0, p, t_end = problem()
    exact = reference_end_state(x0, p, t_end)
    rows = peer_rows()
    runs, skipped = _prepare(rows, x0, p, t_end)
    matched = _matched_tolerance(runs, x0, p, t_end, exact)
    if matched is not None:
        rows.update(peer_rows(matched))
        more, more_skipped = _prepare(peer_rows(matched), x0, p, t_end)
        runs.update(more)
        skipped.update(more_skipped)
    times = _time(runs, repeats, inner)
    reference = runs["rollerwalk"](1)[0]
    out = {name: _entry(rows[name], runs[name], times[name], reference, exact) for name in runs}
    ours = out["rollerwalk"]["min_s"]
    for entry in out.values():
        entry["ratio_to_rollerwalk"] = entry["min_s"] / ours
    return dict(
        peers=out,
        skipped=skipped,
        t_end=float(t_end),
        rtol=RTOL,
        atol=ATOL,
        matched_tolerance=matched,
        equal_accuracy=equal_accuracy(out, "rollerwalk"),
    )
