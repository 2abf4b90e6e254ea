"""heyoka (Taylor's method with LLVM-compiled coefficient recurrences; the optional ``bench``
extra) on the peers' single-support problem (benchmarks/peers.py).

The ODE is the generated kernel's own SymPy expression (``single_support_rhs`` of
derive/kernels.py, with L0 = H - R) converted by ``heyoka.from_sympy``: the states are heyoka
variables named as in derive/symbols.py, the parameters heyoka runtime parameters in the
layout's order, so heyoka reads the same parameter array p as the generated kernel.

heyoka is driven from Python, one ``propagate_until`` per integration.  Its time is a loop of
N integrations less a loop of N trivial calls (the same reset of time and state, then a
``propagate_until`` to the start time, which takes no step): the Python call, the argument
conversion and the reset are not counted.  Scalar mode is ``taylor_adaptive``; batch mode is
``taylor_adaptive_batch`` with ``heyoka.recommended_simd_size()`` lanes (the CPU's double SIMD
width), every lane starting from the same state, its time divided by the lanes.
"""

from __future__ import annotations

import heyoka as hy
import numpy as np

from derive.kernels import PARAMETERS, SS_STATE, single_support_rhs
from derive.symbols import L0, slack_length_definition

#: the bracket of the search for the tolerance matching an end-state error, and its steps
SEARCH_TOLERANCES = (1e-12, 1e-6)
SEARCH_STEPS = 10


def system() -> tuple[list, int]:
    """heyoka's ODE system of single support, [(variable, dx/dt)] in the state's layout order,
    and how many leading entries of p it reads (heyoka wants exactly the parameters used)."""
    rhs = single_support_rhs().subs(L0, slack_length_definition())
    params = PARAMETERS.symbols
    n_pars = 1 + max(i for i, symbol in enumerate(params) if symbol in rhs.free_symbols)
    names = {symbol: hy.make_vars(symbol.name) for symbol in SS_STATE.symbols}
    names.update({symbol: hy.par[i] for i, symbol in enumerate(params[:n_pars])})
    return [(names[s], hy.from_sympy(e, names)) for s, e in zip(SS_STATE.symbols, rhs)], n_pars


class Loop:
    """N integrations of one heyoka integrator from ``x0`` at t = 0 to ``t_end`` (s), called
    as the peers' runs are: ``loop(n)`` -> (end state(s), None, steps); ``overhead(n)`` makes
    the same calls with no step; ``lanes`` trajectories per integration."""

    def __init__(self, integrator, x0, t_end):
        self.integrator, self.t_end = integrator, t_end
        self.batch = hasattr(integrator, "batch_size")
        self.lanes = integrator.batch_size if self.batch else 1
        self.start = np.repeat(x0[:, None], self.lanes, axis=1) if self.batch else x0.copy()

    def _reset(self):
        if self.batch:
            self.integrator.set_time(0.0)
        else:
            self.integrator.time = 0.0
        self.integrator.state[:] = self.start

    def _propagate(self, n, t):
        ta = self.integrator
        for _ in range(n):
            self._reset()
            outcome = ta.propagate_until(t)
        return [res[3] for res in ta.propagate_res] if self.batch else [outcome[3]]

    def __call__(self, n):
        steps = self._propagate(n, self.t_end)
        state = self.integrator.state
        return (state.T if self.batch else state).copy(), None, max(steps)

    def overhead(self, n):
        assert max(self._propagate(n, 0.0)) == 0
        return None


def _integrator(x0, p, tol, lanes=None):
    sys, n_pars = system()
    if lanes is None:
        return hy.taylor_adaptive(sys, x0, tol=tol, pars=p[:n_pars])
    return hy.taylor_adaptive_batch(
        sys,
        np.repeat(x0[:, None], lanes, axis=1),
        tol=tol,
        pars=np.repeat(p[:n_pars, None], lanes, axis=1),
    )


def scalar(x0, p, t_end, tol) -> Loop:
    """heyoka's scalar mode at tolerance ``tol`` on the phase."""
    return Loop(_integrator(x0, p, tol), x0, t_end)


def batch(x0, p, t_end, tol) -> Loop:
    """heyoka's batch mode at tolerance ``tol``, ``recommended_simd_size()`` lanes."""
    return Loop(_integrator(x0, p, tol, hy.recommended_simd_size()), x0, t_end)


def end_state(x0, p, t_end, tol) -> np.ndarray:
    """heyoka's scalar end state at tolerance ``tol``."""
    state, _, _ = scalar(x0, p, t_end, tol)(1)
    return state


def matching_tolerance(x0, p, t_end, exact, target) -> float | None:
    """The loosest tolerance found in SEARCH_TOLERANCES (bisection in log tol) whose scalar end
    state is within ``target`` (max abs) of ``exact``; None when the tightest is not."""
    lo, hi = SEARCH_TOLERANCES

    def good(tol):
        return np.max(np.abs(end_state(x0, p, t_end, tol) - exact)) <= target

    if good(hi):
        return hi
    if not good(lo):
        return None
    for _ in range(SEARCH_STEPS):
        mid = np.sqrt(lo * hi)
        lo, hi = (mid, hi) if good(mid) else (lo, mid)
    return float(lo)
