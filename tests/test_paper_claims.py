"""The paper's qualitative findings (Figs. 4-6), checked on our own numbers.

Parameters the paper does not state for these figures are the Table 1 preferred-speed values
(R = 0.3 m, K = 22 kN/m, Theta = 25.25 deg, v = 1.35 m/s), as in `make figures`.  Every claim
below holds in our model; the one that does not (the Discussion's "larger impact angle ...
higher cadence") is listed in docs/audit.md as a prose error and contradicted in
test_larger_angle_lowers_cadence.
"""

import math

import numpy as np
import pytest

from rollerwalk import ModelParameters, solve
from rollerwalk.model import paper

SPEED = paper.PREFERRED_SPEED


def _gaits(key, values, **fixed):
    base = dict(paper.PREFERRED_PARAMETERS) | fixed
    gaits = [solve(ModelParameters(**(base | {key: v})), SPEED) for v in values]
    assert all(g.converged for g in gaits)
    return gaits


def _strictly(values, increasing=True):
    diffs = np.diff(values)
    return bool(np.all(diffs > 0) if increasing else np.all(diffs < 0))


@pytest.fixture(scope="module")
def radius_series():
    return _gaits("radius", (0.0, 0.1, 0.2, 0.3, 0.4))


@pytest.fixture(scope="module")
def angle_series():
    return _gaits("angle", (21.0, 22.5, 24.0, 25.5, 27.0))


@pytest.fixture(scope="module")
def stiffness_series():
    return _gaits("stiffness", (16000.0, 19000.0, 22000.0, 25000.0, 28000.0), angle=24.0)


def test_fig4_larger_roller_lowers_peak_forces(radius_series):
    peaks = [g.peak_forces_bw() for g in radius_series]
    assert _strictly([p["peak_fy_bw"] for p in peaks], increasing=False)
    assert _strictly([p["peak_fx_bw"] for p in peaks], increasing=False)
    assert _strictly([-p["min_fx_bw"] for p in peaks], increasing=False)


def test_fig4_cop_excursion_linear_in_radius(radius_series):
    """'Approximately linear' in the paper; exactly 2 R Theta here, because a symmetric gait
    lifts off at theta1 = Theta and the roller rolls through 2 Theta."""
    radii = np.array([g.params.radius for g in radius_series])
    cop = np.array([g.cop_excursion for g in radius_series])
    np.testing.assert_allclose(cop, 2 * radii * math.radians(25.25), rtol=1e-8, atol=1e-12)


def test_fig5_larger_angle_longer_steps_lower_energy(angle_series):
    assert _strictly([g.step_length for g in angle_series])
    assert _strictly([g.total_energy for g in angle_series], increasing=False)


def test_larger_angle_lowers_cadence(angle_series):
    """Results section and Fig. 5: agrees.  (The Discussion's 'higher cadence' does not.)"""
    assert _strictly([g.cadence for g in angle_series], increasing=False)


def test_fig5_stiffer_limbs_more_energy(stiffness_series):
    assert _strictly([g.total_energy for g in stiffness_series])


def test_fig5_stiffness_has_smaller_effect_on_cadence_than_angle(angle_series, stiffness_series):
    """Over the ranges of Fig. 5 (here 21-27 deg and 16-28 kN/m) the angle moves cadence more."""

    def spread(gaits):
        cadence = [g.cadence for g in gaits]
        return (max(cadence) - min(cadence)) / np.mean(cadence)

    assert spread(stiffness_series) < spread(angle_series)


def test_fig6_larger_angle_larger_forces_longer_stance(angle_series):
    peaks = [g.peak_forces_bw() for g in angle_series]
    assert _strictly([p["peak_fy_bw"] for p in peaks])
    assert _strictly([p["peak_fx_bw"] for p in peaks])
    assert _strictly([g.stance_time for g in angle_series])


def test_fig6_stiffer_limbs_larger_vertical_force(stiffness_series):
    assert _strictly([g.peak_forces_bw()["peak_fy_bw"] for g in stiffness_series])
