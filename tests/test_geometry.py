"""The generated geometry kernels against independent routes: the roller centre against the
contact point plus R along the ground's normal, the COP excursion against a numerical integral
of the rolling contact R theta_dot over a stance, the touchdown angle against a direct solve of
where the swing roller meets the ground, and the shortest upright start against the same
solve at theta = 0 (docs/conventions.md geometry)."""

import math

import numpy as np
import pytest
from scipy.integrate import trapezoid
from scipy.optimize import brentq

from derive.sampling import random_values
from derive.symbols import STANCE, H, K, M, R, Theta, g, omega
from rollerwalk import ModelParameters, solve
from rollerwalk.generated import layout as lay
from rollerwalk.generated.limb import limb_outputs, limb_roller_centre, slack_length
from rollerwalk.generated.single_support import ss_start_margins, ss_start_min_length

VALUES = random_values(200, seed=11)
RTOL = 1e-12
#: (radius, stiffness, angle, retraction, speed, gait): the preferred walk, a retracting walk
#: (touchdown angle below Theta) and a run with rollers (touchdown from flight).
GAITS = [
    (0.3, 22000.0, 25.25, 0.0, 1.35, "walk"),
    (0.3, 21000.0, 23.5, 1.5, 1.07, "walk"),
    (0.3, 40000.0, 18.0, 0.0, 5.0, "run"),
]
#: Trajectory sampling interval (s) for the stance integral: the trapezoid's error falls as
#: dt^2 (measured 0.8-7.5e-9 m at these gaits, 100 times that at dt = 1e-3 s).
DT_OUT = 1e-4


def _parameters(i: int) -> np.ndarray:
    p = np.zeros(lay.N_PARAMS)
    for symbol, index in ((M, lay.P_M), (g, lay.P_G), (H, lay.P_H), (R, lay.P_R)):
        p[index] = VALUES[symbol][i]
    p[lay.P_K], p[lay.P_THETA], p[lay.P_OMEGA] = VALUES[K][i], VALUES[Theta][i], VALUES[omega][i]
    return p


def _limb_state(i: int) -> np.ndarray:
    x = np.empty(lay.N_SS)
    x[lay.SS_THETA], x[lay.SS_L] = VALUES[STANCE.theta][i], VALUES[STANCE.L][i]
    x[lay.SS_THETA_DOT], x[lay.SS_L_DOT] = VALUES[STANCE.theta_dot][i], VALUES[STANCE.L_dot][i]
    return x


def test_roller_centre_is_the_contact_point_plus_r_along_the_ground_normal():
    """Mass position + limb_roller_centre = (x_cop, 0) + R (0, 1), both from limb_outputs, and
    the centre is L from the mass along the limb (theta from the vertical)."""
    outputs, offset = np.empty(lay.N_LIMB_OUTPUTS), np.empty(2)
    for i in range(len(VALUES[R])):
        x, p = _limb_state(i), _parameters(i)
        limb_outputs(x, p, outputs)
        limb_roller_centre(x, offset)
        mass = outputs[[lay.LIMB_X, lay.LIMB_Y]]
        contact = np.array([outputs[lay.LIMB_X_COP], 0.0])
        normal = np.array([0.0, 1.0])
        np.testing.assert_allclose(mass + offset, contact + p[lay.P_R] * normal, atol=1e-14)
        L, theta = x[lay.SS_L], x[lay.SS_THETA]
        assert math.hypot(*offset) == pytest.approx(L, rel=RTOL)
        assert math.atan2(-offset[0], -offset[1]) == pytest.approx(theta, abs=1e-14)


@pytest.fixture(scope="module", params=GAITS, ids=[f"{g[-1]}-{g[-2]}" for g in GAITS])
def gait(request):
    radius, stiffness, angle, retraction, speed, kind = request.param
    params = ModelParameters(radius=radius, stiffness=stiffness, angle=angle, retraction=retraction)
    found = solve(params, speed, rtol=1e-12, dt_out=DT_OUT, gait=kind)
    assert found.converged, found.failure_message
    return found


def test_cop_excursion_is_the_integral_of_the_rolling_contact(gait):
    """One stance of a limb by periodicity: limb 2 from its touchdown to t_f, then limb 1 from
    the upright to its lift-off; the contact point rolls R theta_dot dt throughout."""
    half, R_ = gait.half, gait.params.radius
    data = half.trajectory.data
    t, phase = data[:, lay.COL_T], data[:, lay.COL_PHASE]
    landed = np.isin(phase, (lay.PHASE_DS, lay.PHASE_SS2)) & (t >= half.touchdown_time)
    rising = np.isin(phase, (lay.PHASE_SS1, lay.PHASE_DS)) & (t <= half.liftoff_time)
    rolled = trapezoid(R_ * data[landed, lay.COL_THETA2_DOT], t[landed]) + trapezoid(
        R_ * data[rising, lay.COL_THETA1_DOT], t[rising]
    )
    assert gait.cop_excursion == pytest.approx(rolled, abs=1e-8)
    # the roller centres of a limb in contact are R above its COP samples
    for limb, cop, on in ((1, lay.COL_COP1, rising), (2, lay.COL_COP2, landed)):
        centres = half.trajectory.roller_centres(limb, on)
        np.testing.assert_allclose(centres[:, 0], data[on, cop], rtol=0, atol=1e-12)
        np.testing.assert_allclose(centres[:, 1], R_, rtol=0, atol=1e-12)


def test_touchdown_angle_is_where_the_swing_roller_meets_the_ground(gait):
    """At the touchdown sample the landing limb, spring slack, reaches the ground at the angle
    phi solving y - L0 cos(phi) = R (brentq), and its roller centre sits at height R."""
    half, p = gait.half, gait.params.to_array()
    data = half.trajectory.data
    landing = int(np.flatnonzero(data[:, lay.COL_T] == half.touchdown_time)[-1])
    row = data[landing]
    L0, R_ = slack_length(p), p[lay.P_R]
    phi = brentq(lambda a: row[lay.COL_Y] - L0 * math.cos(a) - R_, 0.0, math.pi / 2, xtol=1e-15)
    assert math.radians(gait.touchdown_angle) == pytest.approx(phi, abs=1e-12)
    assert row[lay.COL_THETA2] == pytest.approx(-phi, abs=1e-12)
    assert half.trajectory.roller_centres(2, [landing])[0, 1] == pytest.approx(R_, abs=1e-12)


def test_shortest_upright_start_puts_the_swing_roller_on_the_ground():
    """ss_start_min_length against brentq on the swing roller's height at an upright start
    (mass at R + L, swing limb at -Theta and L0): the swing_clearance margin changes sign."""
    swing, margins = np.zeros(lay.N_SS), np.empty(lay.N_START_MARGINS)
    offset = np.empty(2)
    for i in range(len(VALUES[R])):
        p = _parameters(i)
        swing[lay.SS_THETA], swing[lay.SS_L] = -p[lay.P_THETA], slack_length(p)
        limb_roller_centre(swing, offset)

        def height(L, R_=p[lay.P_R]):
            return (R_ + L) + offset[1] - R_  # the swing roller's centre above R

        shortest = brentq(height, 0.0, slack_length(p), xtol=1e-15)
        assert ss_start_min_length(p) == pytest.approx(shortest, rel=1e-13)
        for L, sign in ((shortest * (1 - 1e-9), -1), (shortest * (1 + 1e-9), 1)):
            ss_start_margins(np.array([0.0, L, 0.0, 0.0]), p, margins)
            assert np.sign(margins[lay.MARGIN_SWING_CLEARANCE]) == sign
