"""A first run compiles each helper of the half cycle once (CHANGELOG, "First run 45 -> 34 s").

numba compiles a separate copy of a function for every literal argument it sees.  The step
keeps the literal DS of the double-support call site on purpose (its phase dispatch folds
away), so ``_rk_step`` has two copies; every other helper of the compiled core must have one,
whatever literal a caller happens to pass.  Checked on the cold start of tests/conftest.py (a
fresh interpreter with an empty cache), where each dispatcher lists the signatures it
compiled.
"""

import json

import pytest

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


@pytest.mark.together("cold-start")
def test_every_helper_but_the_step_is_compiled_once(together):
    done = together.done
    assert done.returncode == 0, done.stderr
    copies = json.loads(done.stdout)["copies"]
    assert copies["half_cycle"] == 1 and copies["solve_periodic"] == 1  # the probe compiled
    several = {name: n for name, n in copies.items() if n > 1}
    assert several == SPECIALISED
