"""Shared fixtures: the paper's Table 1 rows (rollerwalk.model.paper) solved once per session, the
derivation's audit and rendering done once, and the long independent subprocess runs of several
modules run side by side (``run_together``).

``make test`` spreads the suite over one pytest-xdist worker per core (``-n auto``, with
``--dist loadgroup`` from pyproject.toml): the ``together`` runs form one group, so one worker
starts them all at once, and the controller compiles the numerical kernels before any worker
starts, so the workers load them from the one cache instead of each compiling them."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path

import pytest

import rollerwalk
from rollerwalk import ModelParameters, solve
from rollerwalk.model import paper
from rollerwalk.solve.integration import ENVIRONMENT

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


@pytest.fixture(autouse=True)
def _integrator_environment():
    """A command run in this process sets ROLLERWALK_INTEGRATOR for its workers
    (cli/common.Parser): every test leaves the variable as it found it, so that no later test
    in the worker runs on another integrator."""
    before = os.environ.get(ENVIRONMENT)
    yield
    if before is None:
        os.environ.pop(ENVIRONMENT, None)
    else:
        os.environ[ENVIRONMENT] = before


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


DEBIAN_PYTHON = Path("/usr/bin/python3.11")
#: The cold start runs as a service account where it can (root, a system Python 3.11).
AS_SERVICE = os.geteuid() == 0 and DEBIAN_PYTHON.exists()
SERVICE_SCRATCH = Path(tempfile.gettempdir()) / "rollerwalk-numba-65534"
#: A first run on an empty cache: a gait and its variational half cycle, then, per compiled
#: function of the core and the generated kernels, how many signatures numba compiled.
COLD_START = """
import json, sys, numba
from rollerwalk import ModelParameters, simulate, solve
gait = solve(ModelParameters(), 1.35)
simulate(gait.params, gait.initial_L, gait.initial_theta_dot, variational=True)
copies = {}
for name, module in list(sys.modules.items()):
    if name.startswith("rollerwalk.core") or name.startswith("rollerwalk.generated"):
        for attr, value in vars(module).items():
            jitted = isinstance(value, numba.core.registry.CPUDispatcher)
            if jitted and value.py_func.__module__ == name:
                copies[attr] = len(value.signatures)
print(json.dumps(dict(converged=gait.converged, copies=copies)))
"""


@run_together("cold-start")
def _cold_start(folder):
    """COLD_START once for two tests (a cold compile is minutes of a core): as uid 65534
    with HOME=/nonexistent on a read-only copy of the package laid out as a wheel lays it
    out (rollerwalk/ with generated/ inside), compiling into SERVICE_SCRATCH
    (tests/test_numba_cache.py); else in a fresh interpreter with the empty cache ``folder``.
    Either way, tests/test_compile_once.py counts the copies it compiled."""
    if not AS_SERVICE:
        env = dict(os.environ, NUMBA_CACHE_DIR=str(folder))
        args = [sys.executable, "-c", COLD_START]
        return dict(args=args, capture_output=True, text=True, env=env, timeout=900)
    import site

    package = Path(rollerwalk.__file__).resolve().parent
    # pytest's tmp_path lies under a root-only folder: the service account needs its own
    top = Path(tempfile.mkdtemp(prefix="rollerwalk-ro-"))
    top.chmod(0o755)
    site_dir = top / "site"
    shutil.copytree(package, site_dir / "rollerwalk", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(
        ROOT / "generated",
        site_dir / "rollerwalk" / "generated",
        ignore=shutil.ignore_patterns("__pycache__"),
    )
    for path in [site_dir, *site_dir.rglob("*")]:
        path.chmod(0o555 if path.is_dir() else 0o444)
    dependencies = next(p for p in site.getsitepackages() if p.endswith("site-packages"))
    shutil.rmtree(SERVICE_SCRATCH, ignore_errors=True)
    env = {
        "HOME": "/nonexistent",
        "PATH": "/usr/bin:/bin",
        "PYTHONPATH": f"{site_dir}:{dependencies}",
    }
    args = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups", str(DEBIAN_PYTHON)]
    args += ["-c", COLD_START]
    return dict(
        args=args,
        capture_output=True,
        text=True,
        timeout=900,
        env=env,
        cwd="/",
        context=dict(top=top),
    )
