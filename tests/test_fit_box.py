"""The fit's search box (issue 14, item 3): it scales with the subject (dimensionless K H / (M g)
and R / H), the refinement never leaves it, and a fit on its edge or on the 1-SD edge of the
cadence / step-length constraint says so."""

import math

import numpy as np
import pytest
from test_fit import ANGLE_TOL, K_TOL, synthetic

from rollerwalk import ModelParameters
from rollerwalk.data.fit import fit
from rollerwalk.data.gait_data import GaitData
from rollerwalk.data.objective import ANGLE_RANGE, STIFFNESS_RANGE_DIMENSIONLESS, search_box
from rollerwalk.model import paper


def test_the_box_is_the_papers_for_an_80_kg_1_m_subject_and_scales():
    adult = search_box(80.0, 1.0)
    assert adult["stiffness"] == pytest.approx((8000.0, 40000.0), rel=1e-12)
    assert adult["radius"] == (0.0, 0.4)
    child = search_box(12.0, 0.6)
    assert child["stiffness"] == pytest.approx(
        tuple(v * 12.0 * 9.81 / 0.6 for v in STIFFNESS_RANGE_DIMENSIONLESS), rel=1e-12
    )
    assert child["radius"] == pytest.approx((0.0, 0.24))
    assert child["angle"] == adult["angle"] == ANGLE_RANGE


def test_a_small_child_is_fitted_in_its_own_range():
    """A dynamically similar child (M = 12 kg, H = 0.6 m, the adult's K H / (M g) = 28 and
    Froude number): K = 5494 N/m, below the adult box's 8 kN/m, is recovered."""
    stiffness = 28.0 * 12.0 * 9.81 / 0.6
    truth = ModelParameters(radius=0.18, stiffness=stiffness, angle=25.25, mass=12.0, height=0.6)
    data = synthetic(truth, 1.35 * math.sqrt(0.6), seed=4)
    result = fit(data, radius=0.18, height=0.6, workers=1)
    assert result.params.stiffness == pytest.approx(stiffness, rel=K_TOL)
    assert result.params.angle == pytest.approx(25.25, abs=ANGLE_TOL)


def test_garbage_forces_are_fitted_inside_the_box():
    """Flat forces that no gait makes, with a real gait's cadence and step length: whatever the
    optimum, every fitted parameter lies in the box (the refinement used to leave it)."""
    real = synthetic(ModelParameters(), 1.35, seed=1)
    garbage = GaitData(
        np.zeros(101),
        np.full(101, 0.03),
        np.ones(101),
        np.full(101, 0.03),
        1.35,
        real.cadence,
        real.cadence_sd,
        real.step_length,
        real.step_length_sd,
        80.0,
        source="garbage",
    )
    result = fit(garbage, fit_radius=True, workers=1)
    box = search_box(80.0, 1.0)
    p = result.params
    for name, value in (("stiffness", p.stiffness), ("angle", p.angle), ("radius", p.radius)):
        low, high = box[name]
        assert low <= value <= high, (name, value)
    assert result.rms_fy_percent_bw > 10  # and it does not pretend to fit


def test_a_fit_on_the_constraint_edge_says_so():
    """Data whose forces want a gait the 1-SD region excludes: the fit ends on the edge of
    the constraint and reports it."""
    truth = ModelParameters(**paper.PREFERRED_PARAMETERS)
    data = synthetic(truth, 1.35, seed=2, relative_sd=0.02)
    data.cadence *= 1.03  # the forces' gait is 1.5 SD of cadence away
    result = fit(data, workers=1)
    assert "cadence" in result.constraint_edge
    assert any("constraint, not the forces, decides" in note for note in result.notes)
    assert result.to_dict()["on_constraint_edge"] == ["cadence"]


def test_a_body_height_given_as_the_leg_length_is_flagged():
    """--height 1.803 (a body height) for a 1 m leg: the box scales by 1 / H, so the true K
    (22 kN/m, K H / (M g) = 28 at H = 1 m) lies past its top; the fit says the H is longer
    than a leg and where it sits in the dimensionless box."""
    data = synthetic(ModelParameters(**paper.PREFERRED_PARAMETERS), paper.PREFERRED_SPEED, seed=1)
    result = fit(data, height=1.803, intervals=False, workers=1)
    assert any(n.startswith("H = 1.803 m is longer than a human leg") for n in result.notes)
    assert "stiffness" in result.box_edge
    edge = next(n for n in result.notes if n.startswith("K H / (M g) = "))
    assert "at H = 1.803 m: check that H is this subject's leg length" in edge
    dimensionless = result.params.stiffness * 1.803 / (80.0 * 9.81)
    assert f"K H / (M g) = {dimensionless:.1f}" in edge
    assert not any("longer than a human leg" in n for n in fit(data, intervals=False).notes)
