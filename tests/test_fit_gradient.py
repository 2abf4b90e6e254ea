"""The fit's Gauss-Newton refinement on the exact gradient (issue 14, item 4) against the
first version's Nelder-Mead on the same score: the same or a lower optimum, the same one from
any grid (even one with no gait in the 1-SD band), and a stationary point where the band does
not bind."""

import numpy as np
import pytest
from test_fit import C3D, synthetic

from rollerwalk import ModelParameters
from rollerwalk.data.fit import FitError, fit
from rollerwalk.data.gradient import Linearisation
from rollerwalk.data.loader import load
from rollerwalk.data.shipped import BY_LABEL
from rollerwalk.model import paper

SI02 = BY_LABEL["gaitalytics-SI02"]  # a shipped trial
MASS, SPEED = SI02.mass, SI02.speed
#: Nelder-Mead stops at XATOL = 1e-3 (kN/m, deg) and FATOL = 1e-6 on the score: it may end this
#: far (relative) above the optimum, never below it.
NM_SLACK = 1e-6


@pytest.fixture(scope="module")
def trials():
    return {
        "c3d": load(C3D, body_mass=MASS, speed=SPEED),
        "synthetic": synthetic(
            ModelParameters(**paper.PREFERRED_PARAMETERS), paper.PREFERRED_SPEED, 3
        ),
    }


@pytest.mark.parametrize("name", ["c3d", "synthetic"])
def test_gauss_newton_ends_at_or_below_nelder_mead(trials, name):
    data = trials[name]
    first = fit(data, grid_points=25, method="nelder-mead", intervals=False, workers=1)
    coarse = fit(data, intervals=False, workers=1)  # the default: 9 x 9 grid, Gauss-Newton
    fine = fit(data, grid_points=25, intervals=False, workers=1)
    assert coarse.cost <= first.cost * (1 + 1e-12)
    assert first.cost <= coarse.cost * (1 + NM_SLACK)
    # one optimum whatever the grid (K in N/m, Theta in deg)
    assert abs(coarse.params.stiffness - fine.params.stiffness) < 1.0
    assert abs(coarse.params.angle - fine.params.angle) < 1e-3


def test_a_grid_with_no_gait_in_the_band_still_fits(trials):
    """A 3 x 3 grid has no gait within 1 SD of the C3D trial's cadence and step length: the
    refinement walks into the band from the nearest grid gait and reaches the same fit."""
    data = trials["c3d"]
    with pytest.raises(FitError, match="no model gait within 1 SD"):
        fit(data, grid_points=3, method="nelder-mead", intervals=False, workers=1)
    sparse = fit(data, grid_points=3, intervals=False, workers=1)
    default = fit(data, intervals=False, workers=1)
    assert sparse.region_points == 0
    assert abs(sparse.params.stiffness - default.params.stiffness) < 1.0
    assert sparse.cost == pytest.approx(default.cost, rel=1e-9)


def test_interior_optimum_is_stationary(trials):
    """Away from the band's edge the optimum has a zero gradient, J^T r = 0, to within the
    refinement's tolerances (relative to the largest curvature of the score)."""
    from rollerwalk.data.objective import Objective, constraint_sds, grid_search

    data = trials["synthetic"]
    result = fit(data, intervals=False, workers=1)
    assert not result.constraint_edge
    search = grid_search(
        data,
        radius=0.3,
        fit_radius=False,
        fit_retraction=False,
        height=1.0,
        grid_points=9,
        workers=1,
        progress=False,
    )
    objective = Objective(data, search, *constraint_sds(data))
    x = np.array([result.params.stiffness / 1000.0, result.params.angle])
    point = Linearisation(objective, x, np.arange(2))
    gradient = point.jac.T @ point.r
    curvature = np.linalg.eigvalsh(point.jac.T @ point.jac)
    assert np.all(np.abs(gradient) < 1e-5 * curvature.max())  # Nelder-Mead: 2.4e-5
