"""A first run compiles each helper of the half cycle once (CHANGELOG, "First run 45 -> 34 s").

numba compiles a separate copy of a function for every literal argument it sees.  The step
keeps the literal DS of the double-support call site on purpose (its phase dispatch folds
away), so ``_rk_step`` has two copies; every other helper of the compiled core must have one,
whatever literal a caller happens to pass.  Checked in a fresh interpreter with an empty
cache, where each dispatcher lists the signatures it compiled.
"""

import json
import os
import sys

import pytest
from conftest import run_together

#: Helpers with a copy per phase kind on purpose: the step, specialised to double support, and
#: the phase dispatchers it calls: the parameter rates and the damped, actuated leg's terms
#: (core/actuation.py; each a few lines that pick a generated kernel by phase).
SPECIALISED = {
    "_rk_step": 2,
    "_add_parameter_rates": 2,
    "add_rates": 2,
    "add_rates_and_jacobian": 2,
    "add_parameter_rates": 2,
}

PROBE = """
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
print(json.dumps(copies))
"""


@run_together("compile-once")
def _probe(folder):
    """The probe in a fresh interpreter with an empty cache (``folder``)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(folder))
    return dict(
        args=[sys.executable, "-c", PROBE], capture_output=True, text=True, env=env, timeout=900
    )


@pytest.mark.together("compile-once")
def test_every_helper_but_the_step_is_compiled_once(together):
    done = together.done
    assert done.returncode == 0, done.stderr
    copies = json.loads(done.stdout)
    assert copies["half_cycle"] == 1 and copies["solve_periodic"] == 1  # the probe compiled
    several = {name: n for name, n in copies.items() if n > 1}
    assert several == SPECIALISED
