"""The DOP853 step rendered from its tableau (generated/dop853_step.py) against loops over
SciPy's own coefficient table: the same sums in the same order, so equal bit for bit."""

import numpy as np
import pytest
from scipy.integrate._ivp import dop853_coefficients as coef

from rollerwalk.generated.dop853_step import dense_row, error_estimates, solution, stage_state

RNG = np.random.default_rng(853)
N = 10  # a double-support state with 4 sensitivity columns has 30; any size will do


def _loop(coefficients, K, i, coefficient_first=True):
    acc = 0.0
    for j, c in enumerate(coefficients):
        acc += c * K[j, i] if coefficient_first else K[j, i] * c
    return acc


@pytest.mark.parametrize("trial", range(20))
def test_rendered_step_equals_the_tableau_loops_bit_for_bit(trial):
    K = RNG.normal(size=(coef.N_STAGES_EXTENDED, N)) * 10.0 ** RNG.integers(-6, 6)
    y = RNG.normal(size=N)
    h = float(RNG.uniform(1e-6, 1e-1))
    work = np.empty(N)
    for s in [*range(1, coef.N_STAGES), *range(coef.N_STAGES + 1, coef.N_STAGES_EXTENDED)]:
        stage_state(s, y, h, K, work, N)
        want = np.array([y[i] + h * _loop(coef.A[s, :s], K, i) for i in range(N)])
        assert np.array_equal(work, want), s
    y_new = np.empty(N)
    solution(y, h, K, y_new, N)
    assert np.array_equal(y_new, [y[i] + h * _loop(coef.B, K, i) for i in range(N)])
    for i in range(N):
        e5, e3 = error_estimates(K, i)
        assert e5 == _loop(coef.E5, K, i, coefficient_first=False)
        assert e3 == _loop(coef.E3, K, i, coefficient_first=False)
        for k in range(len(coef.D)):
            assert dense_row(k, K, i) == _loop(coef.D[k], K, i)
