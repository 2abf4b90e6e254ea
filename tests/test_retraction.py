"""Swing-leg retraction (derive/variants.py): the swing limb's angle is Theta - omega t.

* At omega = 0 the variant is the paper's model, with the numbers the code gave before the
  variant existed (tests/data/fixed_leg_reference.json, commit 07a504a): bit for bit on this
  machine, asserted to 1e-12 relative.
* The shooter's Jacobian and the Floquet multipliers, which now carry the guard's and the
  reset's time terms through the saltation matrix, equal finite differences of the return map
  built only from simulate().
* Energy is conserved, and (massless limbs) a retracting gait has exactly the orbit and ground
  reactions of the fixed-angle gait at its touchdown angle Theta - omega t_td.
* A gait that retraction stabilises: a perturbation decays over 50 half cycles at the rate
  its multipliers predict.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import residual_jacobians

from rollerwalk import ModelParameters, simulate, solve
from rollerwalk.model import paper

REFERENCE = json.loads((Path(__file__).parent / "data" / "fixed_leg_reference.json").read_text())
PREFERRED = dict(paper.PREFERRED_PARAMETERS)
RTOL = 1e-12
#: The slow Table 1 row (1.07 m/s) with the retraction family that keeps its orbit: at
#: omega = 2 rad/s its complex multiplier pair has modulus ~0.97 (the fixed-leg gait: 1.42).
SLOW = dict(radius=0.3, stiffness=21000.0, speed=1.07, angle=23.5)


def _close(a, b, rel=1e-12):
    return a == pytest.approx(b, rel=rel, abs=1e-300)


@pytest.mark.parametrize("row", REFERENCE["table1"], ids=lambda r: f"{r['speed']} m/s")
def test_fixed_leg_is_the_paper_model_unchanged(row):
    gait = solve(
        ModelParameters(radius=0.3, stiffness=row["stiffness"], angle=row["angle"]), row["speed"]
    )
    assert gait.params.variant == "fixed_leg"
    got = gait.to_dict()
    for key in (
        "step_length",
        "cadence",
        "half_period",
        "double_support_time",
        "total_energy",
        "cop_excursion",
        "peak_fy_bw",
        "peak_fx_bw",
        "min_fx_bw",
    ):
        assert _close(got[key], row[key]), key
    assert _close(got["initial_state"]["L"], row["initial_state"]["L"])
    assert _close(got["initial_state"]["theta_dot"], row["initial_state"]["theta_dot"])
    np.testing.assert_allclose(
        got["floquet_multipliers"], row["floquet_multipliers"], rtol=1e-12, atol=1e-12
    )
    assert got["iterations"] == row["iterations"]


def test_fixed_leg_simulation_and_sensitivities_unchanged():
    ref = REFERENCE["simulate"]
    half = simulate(ModelParameters(), 0.68, 1.28, rtol=1e-12, variational=True)
    assert int(half.outcome) == ref["outcome"]
    times = [half.touchdown_time, half.liftoff_time, half.half_period]
    np.testing.assert_allclose(times, ref["t"], rtol=1e-12)
    assert _close(half.step_length, ref["step"])
    np.testing.assert_allclose(half.final_state, ref["x"], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(half.sensitivity, ref["phi"], rtol=1e-12, atol=1e-12)


def test_retraction_zero_is_the_fixed_leg_bit_for_bit():
    a = solve(ModelParameters(**PREFERRED), 1.35)
    b = solve(ModelParameters(**PREFERRED, retraction=0.0), 1.35)
    assert a.to_dict() == b.to_dict()
    np.testing.assert_array_equal(a.half.trajectory.data, b.half.trajectory.data)


@pytest.fixture(scope="module")
def retracting():
    gait = solve(ModelParameters(**PREFERRED, retraction=1.5), 1.35, rtol=RTOL)
    assert gait.converged, gait.failure_message
    assert gait.params.variant == "retraction"
    return gait


def _return_map(params, z):
    half = simulate(params, *z, rtol=RTOL, dt_out=0)
    assert half.outcome.name == "OK", half.outcome.message
    return half.final_state[1:]


def test_retraction_multipliers_equal_finite_differences(retracting):
    z0 = np.array([retracting.initial_L, retracting.initial_theta_dot, 0.0])
    h = 1e-6
    fd = np.column_stack(
        [
            (
                _return_map(retracting.params, z0 + h * e)
                - _return_map(retracting.params, z0 - h * e)
            )
            / (2 * h)
            for e in np.eye(3)
        ]
    )
    exact = retracting.half.sensitivity[1:, :]
    np.testing.assert_allclose(exact, fd, rtol=1e-6, atol=1e-6 * np.abs(fd).max())
    eig = sorted(np.linalg.eigvals(fd), key=lambda z: (round(abs(z), 6), z.imag))
    mult = sorted(retracting.multipliers, key=lambda z: (round(abs(z), 6), z.imag))
    np.testing.assert_allclose(eig, mult, rtol=1e-6, atol=1e-6)


def test_retraction_residual_jacobian_equals_finite_differences(retracting):
    jac, fd = residual_jacobians(retracting, 1.35)
    np.testing.assert_allclose(jac, fd, rtol=1e-6, atol=1e-6 * np.abs(fd).max())
    # the time terms matter: without them the speed row would be off by far more
    assert abs(jac[3, 0]) > 1e-3


def test_retraction_conserves_energy(retracting):
    energy = retracting.half.trajectory["total_energy"]
    assert np.ptp(energy) / energy.mean() < 1e-9


def test_retracting_gait_has_the_orbit_of_the_fixed_gait_at_its_touchdown_angle(retracting):
    fixed = solve(
        ModelParameters(**{**PREFERRED, "angle": retracting.touchdown_angle}),
        1.35,
        rtol=RTOL,
        guess=(retracting.initial_L, retracting.initial_theta_dot),
    )
    assert fixed.converged, fixed.failure_message
    assert fixed.touchdown_angle == pytest.approx(retracting.touchdown_angle, rel=1e-10)
    for name in (
        "initial_L",
        "initial_theta_dot",
        "step_length",
        "half_period",
        "double_support_time",
        "cop_excursion",
    ):
        assert getattr(fixed, name) == pytest.approx(getattr(retracting, name), rel=1e-10), name
    a, b = fixed.stance(), retracting.stance()
    bw = fixed.params.body_weight
    grid = np.linspace(1, 99, 99)
    for force in ("fx", "fy"):
        np.testing.assert_allclose(
            np.interp(grid, a["percent"], a[force]) / bw,
            np.interp(grid, b["percent"], b[force]) / bw,
            atol=1e-10,
        )
    # ... and a different return map: the multipliers are not the fixed gait's
    assert np.abs(np.abs(fixed.multipliers[1]) - np.abs(retracting.multipliers[1])) > 0.1


def test_retraction_stabilises_the_slow_table1_gait_and_a_perturbation_decays():
    fixed = solve(
        ModelParameters(radius=0.3, stiffness=SLOW["stiffness"], angle=SLOW["angle"]),
        SLOW["speed"],
        rtol=RTOL,
    )
    omega = 2.0
    angle = SLOW["angle"] + math.degrees(omega * fixed.half.touchdown_time)
    gait = solve(
        ModelParameters(radius=0.3, stiffness=SLOW["stiffness"], angle=angle, retraction=omega),
        SLOW["speed"],
        rtol=RTOL,
        guess=(fixed.initial_L, fixed.initial_theta_dot),
    )
    assert gait.converged and gait.initial_L == pytest.approx(fixed.initial_L, rel=1e-10)
    assert not fixed.stable and gait.stable
    modulus = abs(gait.multipliers[1])
    assert abs(gait.multipliers[1].imag) > 0.01 and modulus < 1
    # perturb in the plane of the complex pair (eigenvectors of the simulated return map)
    z0 = np.array([gait.initial_L, gait.initial_theta_dot, 0.0])
    h = 1e-6
    fd = np.column_stack(
        [
            (_return_map(gait.params, z0 + h * e) - _return_map(gait.params, z0 - h * e)) / (2 * h)
            for e in np.eye(3)
        ]
    )
    values, vectors = np.linalg.eig(fd)
    pair = int(np.argmax(np.abs(values.imag)))
    trivial = int(np.argmin(np.abs(values - 1.0)))
    basis = np.column_stack(
        [vectors[:, pair].real, vectors[:, pair].imag, vectors[:, trivial].real]
    )
    n = 50
    z = z0 + 1e-5 * basis[:, 0]
    radius = [1e-5 * np.hypot(*np.linalg.solve(basis, basis[:, 0])[:2])]
    for _ in range(n):
        z = _return_map(gait.params, z)
        radius.append(np.hypot(*np.linalg.solve(basis, z - z0)[:2]))
    radius = np.array(radius)
    np.testing.assert_allclose(radius[1:] / radius[:-1], modulus, rtol=2e-3)
    assert radius[-1] < 1.5 * modulus**n * radius[0]
