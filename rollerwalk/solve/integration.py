"""Which integrator a phase is integrated with: the ``integrator=`` of the API and the
``--integrator`` of every command (derive/layout.py INTEGRATORS): ``"dop853"``, the compiled
Dormand-Prince 8(5,3) (the default, and the cross-check), or ``"taylor"``, the Taylor series
generated from each phase's right-hand side (its tolerance is ``rtol``).

A call's ``integrator=`` holds for that call and all it runs; :func:`using` sets it for a block
(``with using("taylor"): trace_boundary(...)``); the environment variable
``ROLLERWALK_INTEGRATOR`` sets a process's default, and that of the worker processes it
starts (a command's ``--integrator`` sets it).  Both integrators give the same gaits to about
their tolerance (tests/test_taylor_switch.py).
"""

from __future__ import annotations

import functools
import inspect
import os
from contextlib import contextmanager
from contextvars import ContextVar

from ..core.records import INTEGRATORS, Tolerances, tolerances
from ..model.parameters import ParameterError

#: The environment variable of a process's default integrator.
ENVIRONMENT = "ROLLERWALK_INTEGRATOR"
DEFAULT = INTEGRATORS[0]
_chosen: ContextVar[str | None] = ContextVar("rollerwalk_integrator", default=None)


def check_integrator(name) -> str:
    """``name`` if it names an integrator, else a one-line ParameterError."""
    if not isinstance(name, str) or name not in INTEGRATORS:
        raise ParameterError(f"integrator must be one of {', '.join(INTEGRATORS)}, got {name!r}")
    return name


def current() -> str:
    """The integrator in force: the innermost :func:`using`, else ``ROLLERWALK_INTEGRATOR``,
    else dop853."""
    name = _chosen.get()
    if name is None:
        name = os.environ.get(ENVIRONMENT) or DEFAULT
        if name not in INTEGRATORS:
            raise ParameterError(
                f"{ENVIRONMENT} must be one of {', '.join(INTEGRATORS)}, got {name!r}"
            )
    return name


@contextmanager
def using(name: str | None):
    """Integrate with ``name`` inside the block (None: leave the choice as it is)."""
    if name is None:
        yield
        return
    token = _chosen.set(check_integrator(name))
    try:
        yield
    finally:
        _chosen.reset(token)


def phase_tolerances(rtol: float, atol: float, t_max: float) -> Tolerances:
    """The core's :data:`records.Tolerances` with the integrator in force."""
    return tolerances(rtol, atol, t_max, current())


def accepts_integrator(function):
    """``function`` with a keyword ``integrator=None`` (a name of INTEGRATORS; None: the one
    in force) that it runs under."""

    @functools.wraps(function)
    def with_integrator(*args, integrator=None, **kwargs):
        with using(integrator):
            return function(*args, **kwargs)

    signature = inspect.signature(function)
    keyword = inspect.Parameter("integrator", inspect.Parameter.KEYWORD_ONLY, default=None)
    with_integrator.__signature__ = signature.replace(
        parameters=[*signature.parameters.values(), keyword]
    )
    return with_integrator
