"""heyoka, a peer of the speed benchmark (benchmarks/heyoka_peer.py), integrates our model:
its right-hand side, converted from derive's SymPy expression by ``heyoka.from_sympy``, is
the generated ``ss_rhs`` at states around the preferred gait's single support, as the
integrator itself evaluates it (the first Taylor coefficients of a step), and its end state
of the benchmark's phase, in scalar and batch mode, is SciPy's DOP853 at rtol 1e-13.
Skipped without heyoka (the optional ``bench`` extra)."""

import numpy as np
import pytest

from rollerwalk import ModelParameters
from rollerwalk.generated import layout as lay
from rollerwalk.generated.single_support import ss_rhs

hy = pytest.importorskip("heyoka")
heyoka_peer = pytest.importorskip("benchmarks.heyoka_peer")
peers = pytest.importorskip("benchmarks.peers")


@pytest.fixture(scope="module")
def problem():
    return peers.problem()


def _states(rng, n):
    """Single-support states (theta, L, theta_dot, L_dot) around the preferred gait's."""
    low, high = np.array([-0.45, 0.55, 0.5, -1.0]), np.array([0.45, 0.7, 2.0, 1.0])
    return low + (high - low) * rng.random((n, lay.N_SS))


@pytest.mark.parametrize("radius", [0.3, 0.0, 0.4])
def test_heyoka_rhs_is_the_generated_kernel(radius):
    p = ModelParameters(radius=radius, stiffness=22000.0, angle=25.25).to_array()
    rng = np.random.default_rng(29)
    ta = heyoka_peer.scalar(np.array([0.0, 0.65, 1.3, 0.0]), p, 1.0, 1e-12).integrator
    out = np.empty(lay.N_SS)
    for x in _states(rng, 5):
        ta.time = 0.0
        ta.state[:] = x
        ta.step(write_tc=True)
        ss_rhs(x, p, out)
        heyoka = ta.tc[:, 1]  # the first Taylor coefficient: dx/dt at the step's start
        # theta'' is a difference of terms of size g / L and can be near 0: each entry is
        # relative to the larger of its value and its scale (g / L for theta'', g for L'')
        gravity = p[lay.P_G]
        scale = np.maximum(np.abs(out), [0.0, 0.0, gravity / x[lay.SS_L], gravity])
        assert np.max(np.abs(heyoka - out) / scale) <= 1e-14, (x, heyoka, out)


def test_heyoka_scalar_end_state_is_the_reference(problem):
    x0, p, t_end = problem
    end = heyoka_peer.end_state(x0, p, t_end, 1e-12)
    assert np.max(np.abs(end - peers.reference_end_state(x0, p, t_end))) <= 1e-11


def test_every_batch_lane_ends_on_the_reference(problem):
    x0, p, t_end = problem
    lanes, _, steps = heyoka_peer.batch(x0, p, t_end, 1e-12)(1)
    assert lanes.shape == (hy.recommended_simd_size(), lay.N_SS) and steps > 0
    assert np.max(np.abs(lanes - peers.reference_end_state(x0, p, t_end))) <= 1e-11
