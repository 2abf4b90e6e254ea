"""The runtime imports and solves without SymPy or jinja2, and finds its kernels as
rollerwalk.generated (not a top-level package called ``generated``)."""

import subprocess
import sys

BLOCKED_IMPORTS = r"""
import importlib.abc, sys
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("sympy", "jinja2", "derive", "generated"):
            raise ImportError("blocked for this test: " + name)
sys.meta_path.insert(0, Block())
import rollerwalk
gait = rollerwalk.solve(rollerwalk.ModelParameters(), 1.35)
assert gait.converged
assert not {"sympy", "jinja2"} & set(sys.modules)
print(rollerwalk.generated.__name__, round(gait.step_length, 4))
"""


def test_runtime_without_sympy_and_jinja2(tmp_path):
    out = subprocess.run(
        [sys.executable, "-c", BLOCKED_IMPORTS],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["rollerwalk.generated", "0.7031"]
