"""Stability, the headline finding the paper did not report, checked by a route that shares
nothing with the compiled sensitivities: the half-cycle return map built only from
``simulate`` (state in, state out), differentiated by central differences and iterated.

The map acts on the upright state (L, theta_dot, L_dot) of the stance limb.  Its Jacobian's
eigenvalues must be the Floquet multipliers the shooter reports (variational equations and
saltation matrices), and a small perturbation along a non-trivial eigendirection must grow or
decay per half cycle at exactly the rate the multiplier's modulus predicts.
"""

import numpy as np
import pytest

from rollerwalk import ModelParameters, simulate, solve

RTOL = 1e-12
STEP = 1e-6
#: A stable gait of the Fig. 5 plane (R = 0.3 m, v = 1.35 m/s): the most strongly stable point
#: of the committed map, rounded (figures/fig5_map.csv).
STABLE = dict(radius=0.3, stiffness=16356.0, angle=20.339, speed=1.35)


def return_map(params, z):
    """Upright state (L, theta_dot, L_dot) after one half cycle from the upright state z."""
    half = simulate(params, *z, rtol=RTOL, dt_out=0)
    assert half.outcome.name == "OK", half.outcome.message
    return half.final_state[1:]


def fd_jacobian(params, z):
    return np.column_stack(
        [
            (return_map(params, z + STEP * e) - return_map(params, z - STEP * e)) / (2 * STEP)
            for e in np.eye(3)
        ]
    )


def fixed_point(gait):
    return np.array([gait.initial_L, gait.initial_theta_dot, 0.0])


@pytest.fixture(scope="module")
def stable_gait():
    gait = solve(
        ModelParameters(**{k: v for k, v in STABLE.items() if k != "speed"}),
        STABLE["speed"],
        rtol=RTOL,
    )
    assert gait.converged, gait.failure_message
    return gait


def _sorted(values):
    return sorted(values, key=lambda z: (round(abs(z), 6), z.imag))


@pytest.mark.parametrize("row", range(3))
def test_table1_multipliers_equal_eigenvalues_of_the_simulated_return_map(table1_gaits, row):
    gait = table1_gaits[row]
    eig = np.linalg.eigvals(fd_jacobian(gait.params, fixed_point(gait)))
    # central differences at h = 1e-6 on a map integrated at rtol 1e-12: error ~1e-6
    np.testing.assert_allclose(_sorted(eig), _sorted(gait.multipliers), atol=2e-5)


def test_stable_gait_multipliers_equal_eigenvalues_of_the_simulated_return_map(stable_gait):
    eig = np.linalg.eigvals(fd_jacobian(stable_gait.params, fixed_point(stable_gait)))
    np.testing.assert_allclose(_sorted(eig), _sorted(stable_gait.multipliers), atol=2e-5)


def test_every_table1_gait_is_unstable(table1_gaits):
    """README / docs/results.md: a flip multiplier near -1.9 at 1.35 and 1.59 m/s, a complex
    pair of modulus ~1.42 at 1.07 m/s (the moduli are checked against the simulated return map
    above)."""
    slow, preferred, fast = table1_gaits
    assert not any(g.stable for g in table1_gaits)
    assert abs(slow.multipliers[1].imag) > 0.1 and abs(slow.multipliers[1]) == pytest.approx(
        1.42, abs=0.01
    )
    for gait in (preferred, fast):
        worst = gait.multipliers[1]
        assert abs(worst.imag) < 1e-9 and worst.real < -1.5


def _eigen_coordinates(jacobian):
    """Real basis of the non-trivial invariant subspace (2 columns) and the trivial direction,
    with the multipliers: for a complex pair the basis is (Re v, Im v), in which the map is a
    rotation scaled by |lambda|."""
    values, vectors = np.linalg.eig(jacobian)
    trivial = int(np.argmin(np.abs(values - 1.0)))
    rest = [k for k in range(3) if k != trivial]
    if abs(values[rest[0]].imag) > 1e-9:
        basis = [vectors[:, rest[0]].real, vectors[:, rest[0]].imag]
    else:
        basis = [vectors[:, k].real for k in rest]
    return np.column_stack(basis + [vectors[:, trivial].real]), values[rest]


def _iterate(params, start, perturbation, n):
    """Deviations from the fixed point over n half cycles of the simulated map."""
    z = start + perturbation
    deviations = [perturbation]
    for _ in range(n):
        z = return_map(params, z)
        deviations.append(z - start)
    return np.array(deviations)


def test_perturbation_of_the_preferred_gait_grows_at_its_flip_multiplier(preferred_gait):
    """Along the eigendirection of the multiplier ~ -1.9 a 1e-7 perturbation flips sign and
    grows by |lambda| every half cycle: 8 half cycles amplify it ~180-fold."""
    z0 = fixed_point(preferred_gait)
    basis, values = _eigen_coordinates(fd_jacobian(preferred_gait.params, z0))
    dominant = int(np.argmax(np.abs(values)))
    deviations = _iterate(preferred_gait.params, z0, 1e-7 * basis[:, dominant], 8)
    along = np.linalg.solve(basis, deviations.T)[dominant]
    growth = along[1:] / along[:-1]
    predicted = preferred_gait.multipliers[1]
    assert abs(predicted.imag) < 1e-9 and predicted.real < -1.5
    np.testing.assert_allclose(growth, predicted.real, rtol=1e-3)
    assert np.linalg.norm(deviations[-1]) > 100 * np.linalg.norm(deviations[0])


def test_perturbation_of_a_stable_gait_decays_at_its_multiplier_modulus(stable_gait):
    """In the plane of the complex pair (modulus ~0.90) a 1e-5 perturbation spirals in: after
    50 half cycles it is |lambda|^50 ~ 0.4 % of its size, at the predicted rate throughout."""
    z0 = fixed_point(stable_gait)
    basis, _ = _eigen_coordinates(fd_jacobian(stable_gait.params, z0))
    n = 50
    deviations = _iterate(stable_gait.params, z0, 1e-5 * basis[:, 0], n)
    coordinates = np.linalg.solve(basis, deviations.T)
    radius = np.hypot(coordinates[0], coordinates[1])
    modulus = abs(stable_gait.multipliers[1])
    assert abs(stable_gait.multipliers[1].imag) > 0.01 and modulus < 0.95
    np.testing.assert_allclose(radius[1:] / radius[:-1], modulus, rtol=1e-3)
    assert np.linalg.norm(deviations[-1]) < 2 * modulus**n * np.linalg.norm(deviations[0])


def test_multipliers_are_numpys_eigenvalues_in_the_documented_order():
    """floquet_multipliers calls LAPACK's dgeev directly: the same values as np.linalg.eigvals
    (bit for bit), ordered trivial first, then by decreasing modulus, on random matrices with
    repeated, complex and near-identity spectra; non-finite entries raise as eigvals does."""
    from rollerwalk.generated import layout as lay
    from rollerwalk.solve.stability import floquet_multipliers

    rows = [lay.SS_L, lay.SS_THETA_DOT, lay.SS_L_DOT]
    assert rows == [1, 2, 3]  # the map's rows, phi[1:] below
    rng = np.random.default_rng(7)
    for k in range(2000):
        phi = rng.standard_normal((4, 3)) * 10.0 ** rng.integers(-2, 3)
        if k % 4 == 0:
            phi[1:] = np.eye(3) + 1e-3 * phi[1:]
        if k % 7 == 0:
            phi[1:, 2] = phi[1:, 1]
        if k % 11 == 0:
            phi[1:] = np.diag([1.0, -0.5, -0.5])
        got = floquet_multipliers(phi)
        values = np.linalg.eigvals(phi[1:, :3]).astype(complex)
        trivial = values[np.argmin(np.abs(values - 1.0))]
        assert got[0] == trivial
        np.testing.assert_array_equal(np.sort_complex(got), np.sort_complex(values))
        assert abs(got[1]) >= abs(got[2])
    with pytest.raises(np.linalg.LinAlgError):
        floquet_multipliers(np.full((4, 3), np.nan))
