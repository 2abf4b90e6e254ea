"""Exact parameter derivatives of a damped, actuated gait's stance curves (issue 32 item 4:
the variant's fit runs on them), against central differences of re-solved gaits.

The gait is the square shooter's (solve/actuated.py): its unknowns (L, theta_dot, L_dot, the
solved actuator) move with the parameters by the implicit-function theorem on its four
residuals (solve/sensitivity.py), and the solved actuator acts on the forces directly too (the
push-off's rest-length offset of the trailing limb in double support is one such term, derived
in derive/kernels.py).  The differences re-solve each neighbouring gait by Newton from the
centre one, cut at the same 5 % body-weight contact threshold as the fit's curves.
"""

from dataclasses import replace

import numpy as np
import pytest

from rollerwalk import ModelParameters, solve
from rollerwalk.model import paper
from rollerwalk.solve.sensitivity import stance_curves

PREFERRED = ModelParameters(**paper.PREFERRED_PARAMETERS, damping=3790.0)
SPEED = paper.PREFERRED_SPEED
PERCENT = np.linspace(0.0, 100.0, 21)
NAMES = ("stiffness", "angle", "damping", "radius")
STEP = dict(stiffness=1.0, angle=1e-4, damping=0.5, radius=1e-6)
THRESHOLD_BW = 0.05


def _curves(params, channel, guess):
    """The gait of ``params`` re-solved by Newton from ``guess``, and its cut stance curves."""
    gait = solve(params, SPEED, solve_for=channel, guess=guess)
    assert gait.converged
    return gait, stance_curves(gait, PERCENT, threshold=THRESHOLD_BW * params.body_weight)


@pytest.mark.parametrize("channel", ["hip-torque", "push-off"])
def test_actuated_stance_derivatives_match_central_differences(channel):
    gait = solve(PREFERRED, SPEED, solve_for=channel)
    solved = gait.solved_for
    bw = PREFERRED.body_weight
    sens = stance_curves(gait, PERCENT, NAMES, threshold=THRESHOLD_BW * bw)
    warm = (
        gait.initial_L,
        gait.initial_theta_dot,
        gait.initial_L_dot,
        getattr(gait.params, solved),
    )
    for column, name in enumerate(NAMES):
        h = STEP[name]
        sides = []
        for sign in (1.0, -1.0):
            moved = replace(PREFERRED, **{name: getattr(PREFERRED, name) + sign * h})
            g, c = _curves(moved, channel, warm)
            scalars = [g.initial_L, g.initial_theta_dot, g.initial_L_dot, getattr(g.params, solved)]
            sides.append((np.array(scalars + [g.half_period, g.step_length]), c.fx, c.fy))
        numeric = [(a - b) / (2 * h) for a, b in zip(sides[0], sides[1])]
        exact_scalars = np.concatenate(
            [sens.d_initial[:, column], [sens.d_half_period[column], sens.d_step_length[column]]]
        )
        np.testing.assert_allclose(exact_scalars, numeric[0], rtol=1e-5, atol=1e-9)
        for exact, numeric_curve in ((sens.d_fx, numeric[1]), (sens.d_fy, numeric[2])):
            scale = np.abs(numeric_curve).max()
            np.testing.assert_allclose(exact[:, column], numeric_curve, atol=1e-5 * scale)


def test_actuation_derivatives_are_refused_where_they_would_be_wrong():
    """The paper's shooter assumes the energy kept: no damping derivative of its gait; and the
    solved actuator has none (it is pinned by the speed)."""
    passive = solve(replace(PREFERRED, damping=0.0), SPEED)
    with pytest.raises(ValueError, match="solve_for"):
        stance_curves(passive, PERCENT, ("damping",))
    actuated = solve(PREFERRED, SPEED, solve_for="hip-torque")
    with pytest.raises(ValueError, match="solved for the speed"):
        stance_curves(actuated, PERCENT, ("hip_torque",))
