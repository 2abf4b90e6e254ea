"""The named records the compiled core passes instead of positional argument lists.

Each is a namedtuple: numba types it as a tuple with named fields, and a call that takes one
compiles as if its fields were passed one by one (they are unpacked where they are read), so
a record costs nothing inside compiled code.  From Python, the entry points (``run_*``) hand
them over as plain tuples (:func:`plain`) and name them again on the compiled side.  Records
built in Python come from the constructors below, which fix every field's type (float64
scalars, int64 counts, C-contiguous arrays): a field of another type would compile the core
a second time for it (tests/test_compile_once.py).

- :data:`Tolerances`: how a phase is integrated (relative and absolute tolerance, time limit,
  integrator).
- :data:`Columns`: the sensitivity columns the variational equations carry.
- :data:`Samples`: where the trajectory is sampled and the buffers the samples go into.
- :data:`Scratch`: the work arrays of one phase's step loop.
- :data:`HalfCycleOutputs`: what a half cycle writes besides its samples.
- :data:`Problem` and :data:`StartGrid`: the limit-cycle problem the shooter solves and its
  ranked default starts.
- :data:`GroundReactions`: a sensitivity run's limb forces, their rates and derivatives.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np

from ..generated import layout as lay

#: Rows of the half cycle's ``time_grad``: the summary's event times, touchdown, lift-off and
#: the final time.
N_EVENT_TIMES = 3
assert (lay.SUM_T_TOUCHDOWN, lay.SUM_T_LIFTOFF, lay.SUM_T_FINAL) == (0, 1, 2)

#: The integrators of a phase (``Tolerances.method``, derive/layout.py INTEGRATORS): the
#: DOP853 of core/integrator.py, the Taylor series of core/taylor.py (its tolerance: rtol).
INTEGRATORS = lay.INTEGRATOR_NAMES
DOP853, TAYLOR = lay.INTEGRATOR_DOP853, lay.INTEGRATOR_TAYLOR
#: Integration of each phase: relative tolerance, absolute tolerance (in the states' SI
#: units), the longest half cycle t_max (s) and the integrator (DOP853 or TAYLOR).
Tolerances = namedtuple("Tolerances", ["rtol", "atol", "t_max", "method"])
#: Sensitivity columns: ``ncol`` in all, of which the last ``pcols.size`` are parameters (their
#: SENS_* indices ``pcols``, int64) and the first are the initial (L, theta_dot, L_dot).
Columns = namedtuple("Columns", ["ncol", "pcols"])
#: Samples of a half cycle: every ``dt_out`` s with the event rows, or (dt_out = 0) at the
#: sorted ``times`` alone, into rows ``t`` (s), ``y`` (the state, or the augmented state when
#: y is that wide) and ``phase``; ``count`` (1,) holds the rows written.
Samples = namedtuple("Samples", ["dt_out", "times", "t", "y", "phase", "count"])
#: Work arrays of one phase's step loop: the stages ``K`` (15, n), the interpolant ``F``
#: (7, n), a state-sized ``work`` vector, and the phase's Jacobians ``jac`` (nx, nx) and
#: ``pjac`` (nx, N_SENS; ``jac`` itself when no parameter column needs it).
Scratch = namedtuple("Scratch", ["K", "F", "work", "jac", "pjac"])
#: What a half cycle writes besides its samples: ``summary`` (layout SUM_*), the final limb-2
#: state ``x_final`` (4,) and, with sensitivity columns, ``phi_final`` (4, ncol), the step
#: length's ``step_grad`` (ncol,) and the event times' ``time_grad`` (N_EVENT_TIMES, ncol).
HalfCycleOutputs = namedtuple(
    "HalfCycleOutputs", ["summary", "x_final", "phi_final", "step_grad", "time_grad"]
)
#: The limit-cycle problem: the parameter array ``p``, the gait code (GAIT_WALK, GAIT_RUN) and
#: the speed (m/s) the gait must have.
Problem = namedtuple("Problem", ["p", "gait", "speed"])
#: The shooter's ranked default starts: lengths as multiples ``compression`` of the static
#: compression M g / K and fractions ``interval`` of the admissible interval, angular rates
#: as multiples ``rates`` of v / (L0 + R).
StartGrid = namedtuple("StartGrid", ["compression", "rates", "interval"])
#: Ground reactions of a sensitivity run's samples, per row the columns FORCE_COLUMNS:
#: ``forces`` (N), their time derivatives ``rates`` (N/s), and their total parameter
#: derivatives ``d_forces`` (rows, 4, npar).
GroundReactions = namedtuple("GroundReactions", ["forces", "rates", "d_forces"])
#: The columns of each GroundReactions table: limb 1's (Fx, Fy), then limb 2's.
FORCE_COLUMNS = ("fx1", "fy1", "fx2", "fy2")
FORCE_FX1, FORCE_FY1, FORCE_FX2, FORCE_FY2 = range(len(FORCE_COLUMNS))
N_FORCES = len(FORCE_COLUMNS)


def plain(*records) -> tuple:
    """The records as plain tuples, as the core's entry points for callers in Python take them
    (``run_half_cycle``, ``run_solve_periodic``, ...): numba types a plain tuple argument in its
    C fast path, but a namedtuple in Python, ~15 us a call against ~3 (measured on this
    machine), as much as a tenth of a half cycle."""
    return tuple(map(tuple, records))


def tolerances(rtol: float, atol: float, t_max: float, integrator: str = "dop853") -> Tolerances:
    """A :data:`Tolerances` record of float64 fields, with the integrator named in
    :data:`INTEGRATORS`."""
    return Tolerances(
        float(rtol), float(atol), float(t_max), np.int64(INTEGRATORS.index(integrator))
    )


def columns(ncol: int, pcols=()) -> Columns:
    """``ncol`` sensitivity columns, the last ``len(pcols)`` of them the SENS_* parameters."""
    return Columns(np.int64(ncol), np.ascontiguousarray(pcols, dtype=np.int64))


def samples_every(dt_out: float, capacity: int, width: int = lay.N_DS) -> Samples:
    """Buffers for ``capacity`` samples every ``dt_out`` s (0: none), rows ``width`` wide."""
    return Samples(
        float(dt_out),
        np.empty(0),
        np.empty(capacity),
        np.empty((capacity, width)),
        np.empty(capacity, dtype=np.int64),
        np.zeros(1, dtype=np.int64),
    )


def samples_at(times, width: int) -> Samples:
    """Buffers for one sample at each of the sorted ``times`` (s), rows ``width`` wide."""
    times = np.ascontiguousarray(times, dtype=np.float64)
    record = samples_every(0.0, times.size, width)
    return record._replace(times=times)


def half_cycle_outputs(ncol: int) -> HalfCycleOutputs:
    """Output arrays of a half cycle with ``ncol`` sensitivity columns (NaN until written)."""
    return HalfCycleOutputs(
        np.full(lay.N_SUMMARY, np.nan),
        np.full(lay.N_SS, np.nan),
        np.full((lay.N_SS, ncol), np.nan),
        np.full(ncol, np.nan),
        np.full((N_EVENT_TIMES, ncol), np.nan),
    )


def problem(p, gait: int, speed: float) -> Problem:
    """A :data:`Problem` record: ``p`` a float64 parameter array, ``gait`` a layout GAIT_*."""
    return Problem(np.ascontiguousarray(p, dtype=np.float64), np.int64(gait), float(speed))


def start_grid(compression, rates, interval) -> StartGrid:
    """A :data:`StartGrid` record of float64 arrays."""
    return StartGrid(
        *(np.ascontiguousarray(a, dtype=np.float64) for a in (compression, rates, interval))
    )
