"""Shared fixtures: the paper's Table 1 rows (rollerwalk.model.paper) solved once per session, the
derivation's audit and rendering done once, and the long independent subprocess runs of several
modules run side by side (``run_together``).

``make test`` spreads the suite over one pytest-xdist worker per core (``-n auto``, with
``--dist loadgroup`` from pyproject.toml): the ``together`` runs form one group, so one worker
starts them all at once, and the controller compiles the numerical kernels before any worker
starts, so the workers load them from the one cache instead of each compiling them."""

from __future__ import annotations

import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from rollerwalk import ModelParameters, solve
from rollerwalk.model import paper

#: Table 1 simulated rows (rollerwalk.model.paper, Whittington & Thelen 2009), R = 0.3 m:
#: (speed m/s, K N/m, Theta deg, step length m, cadence steps/s)
TABLE1 = tuple((r.speed, r.stiffness, r.angle, r.step_length, r.cadence) for r in paper.TABLE1)


ROOT = Path(__file__).resolve().parent.parent


def pytest_sessionstart(session):
    """Under xdist, the controller compiles (or loads) every kernel of the repository's cache
    once before the workers start, for each integrator (one process each, side by side): each
    worker's first solve would otherwise compile the same kernels at the same time (a minute
    of both cores on a fresh clone).  A compile that fails is left to the tests to report."""
    if getattr(session.config.option, "numprocesses", 0) and not hasattr(
        session.config, "workerinput"
    ):
        command = [sys.executable, "-m", "rollerwalk", "compile", "--integrator"]
        runs = [subprocess.Popen([*command, name], cwd=ROOT) for name in ("dop853", "taylor")]
        for run in runs:
            run.wait()


def _xdist_group(item) -> str | None:
    """The worker group of ``item`` under xdist: every ``together`` test in one (one worker
    starts all their runs at once), the users of the derivation's audit in one, and the tests
    of a module that share a module-scoped fixture in the module's (so each is built once, as
    in one process); None for a test that may run anywhere."""
    if item.get_closest_marker("together"):
        return "together"
    definitions = item._fixtureinfo.name2fixturedefs
    if "audit_findings" in definitions:
        return "audit"
    if any(d[-1].scope in ("module", "class") for d in definitions.values() if d):
        return item.module.__name__
    return None


def pytest_collection_modifyitems(items):
    for item in items:
        group = _xdist_group(item)
        if group:
            item.add_marker(pytest.mark.xdist_group(group))


@pytest.fixture(scope="session")
def table1_gaits():
    return [
        solve(ModelParameters(radius=paper.RADIUS, stiffness=K, angle=angle), speed)
        for speed, K, angle, _, _ in TABLE1
    ]


@pytest.fixture(scope="session")
def preferred_gait(table1_gaits):
    return table1_gaits[1]


def residual_jacobians(gait, speed):
    """(exact, central-difference) 4x2 Jacobians of the shooter's residual near ``gait``'s
    start (its kind, walk or run): the variational route against residual-only half cycles
    at tighter tolerance."""
    import numpy as np

    from rollerwalk.core.records import problem, tolerances
    from rollerwalk.core.shooting import residual
    from rollerwalk.solve.records import gait_code

    shot = problem(gait.params.to_array(), gait_code(gait.kind), speed)
    u = np.array([gait.initial_L, gait.initial_theta_dot]) * (1 + 1e-3)
    exact = residual(u, shot, tolerances(1e-12, 1e-14, 10.0), 2).jac
    tight = tolerances(1e-13, 1e-15, 10.0)
    h = 1e-6
    fd = np.column_stack(
        [
            (residual(u + h * e, shot, tight, 0).r - residual(u - h * e, shot, tight, 0).r)
            / (2 * h)
            for e in np.eye(2)
        ]
    )
    return exact, fd


@pytest.fixture(scope="session")
def audit_findings():
    """derive.audit.run_audit(), once: equation -> finding (several modules read them)."""
    from derive.audit import run_audit

    return {f.equation: f for f in run_audit()}


#: Long subprocess runs that share nothing (own cache, own output folder): name -> factory.
TOGETHER = {}


def run_together(name: str):
    """Register ``factory(folder) -> dict(args=[...], **subprocess.run keywords, context=...)``
    (or None when it cannot run here) under ``name``; a test marked
    ``@pytest.mark.together(name)`` gets its finished run from the ``together`` fixture (or
    the factory's or the run's error).

    A test waiting on a cold compile or a pipeline leaves a core idle; the first test that
    asks runs every selected one, as many at a time as there are cores (so none waits on
    another and its timeout means what it did alone), and waits for all of them. In one
    process no other test runs meanwhile; under xdist the ``together`` tests are one group
    (``_xdist_group``), so only one worker runs them, while the others go on."""

    def register(factory):
        TOGETHER[name] = factory
        return factory

    return register


@dataclass
class TogetherRun:
    """A finished run: its CompletedProcess, its folder, the factory's context."""

    done: subprocess.CompletedProcess
    folder: Path
    context: dict = field(default_factory=dict)


@pytest.fixture(scope="session")
def _together_runs(request, tmp_path_factory):
    names = sorted(
        {m.args[0] for item in request.session.items for m in item.iter_markers("together")}
    )

    def run(name, folder):
        call = TOGETHER[name](folder)
        if call is None:
            return None
        context = call.pop("context", {})
        return TogetherRun(subprocess.run(call.pop("args"), **call), folder, context)

    with ThreadPoolExecutor(os.cpu_count() or 1) as pool:
        futures = {name: pool.submit(run, name, tmp_path_factory.mktemp(name)) for name in names}
        wait(futures.values())
    return futures


@pytest.fixture
def together(request, _together_runs) -> TogetherRun:
    """The finished run of this test's ``together`` marker (its error, if it raised)."""
    return _together_runs[request.node.get_closest_marker("together").args[0]].result()
