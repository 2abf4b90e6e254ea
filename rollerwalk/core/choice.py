"""The phase integrator of a half cycle, chosen when it is compiled, by the type of
``Tolerances.method`` (:mod:`records`): None for the DOP853 (``integrator.integrate_phase``),
an integer for the Taylor series (``taylor.taylor_integrate_phase``).

A run-time ``if`` on the method would have numba type and compile both integrators into every
half cycle, shooter and fit that calls one: measured on this machine, the cold compile of
``rollerwalk shoot`` went from 34 s to over 4 minutes.  As a type, the method gives each
program one integrator, and the Taylor one is compiled only where it is used.
"""

from __future__ import annotations

from numba import types
from numba.extending import overload

from .integrator import integrate_phase
from .taylor import taylor_integrate_phase


def integrate_chosen(phase, gait, t0, y0, p, columns, tolerances, h_start, samples):
    """Integrate ``phase`` to its first armed event with the integrator ``tolerances`` names
    (``integrate_phase``'s arguments and returns; the Taylor integrator ignores ``h_start``
    and counts steps as its RHS evaluations).  This is the Python version; compiled callers
    get the overload below."""
    if tolerances.method is None:
        return integrate_phase(phase, gait, t0, y0, p, columns, tolerances, h_start, samples)
    return taylor_integrate_phase(phase, gait, t0, y0, p, columns, tolerances, samples)


@overload(integrate_chosen, prefer_literal=True)
def _integrate_chosen(phase, gait, t0, y0, p, columns, tolerances, h_start, samples):
    if isinstance(tolerances.types[3], types.NoneType):

        def dop853(phase, gait, t0, y0, p, columns, tolerances, h_start, samples):
            return integrate_phase(phase, gait, t0, y0, p, columns, tolerances, h_start, samples)

        return dop853

    def taylor(phase, gait, t0, y0, p, columns, tolerances, h_start, samples):
        return taylor_integrate_phase(phase, gait, t0, y0, p, columns, tolerances, samples)

    return taylor
