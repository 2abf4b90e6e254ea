"""The model's stance cut as a force plate's is (issue 31, item 1): between the vertical
force's rise through the contact threshold and its fall through it, checked against a finely
sampled trajectory, with exact derivatives checked against re-solved gaits; and the fit of a
noise-free plate trial made from a known gait recovers it (the loader's 5 % BW cut applied to
the data but not to the model biased K by +12 %)."""

import numpy as np
import pytest
from test_parameter_sensitivity import RTOL, STEP, _difference

from rollerwalk import ModelParameters, solve
from rollerwalk.data.fit import fit
from rollerwalk.data.gait_data import PERCENT
from rollerwalk.data.stances import CONTACT_THRESHOLD_BW, Trial, ensemble
from rollerwalk.data.synthetic import Noise, trial
from rollerwalk.model import paper
from rollerwalk.solve.sensitivity import stance_curves

FIELDS = dict(paper.PREFERRED_PARAMETERS)
SPEED = paper.PREFERRED_SPEED


@pytest.fixture(scope="module")
def gait():
    return solve(ModelParameters(**FIELDS), SPEED, rtol=RTOL, dt_out=0.0)


def test_the_cut_stance_is_the_trajectory_between_its_threshold_crossings():
    """Independent route: the trajectory at 0.02 ms, the crossings found by linear
    interpolation between its samples, the curve interpolated at % of that span."""
    gait = solve(ModelParameters(**FIELDS), SPEED, dt_out=2e-5)
    threshold = CONTACT_THRESHOLD_BW * gait.params.body_weight
    curves = stance_curves(gait, PERCENT, threshold=threshold)
    assert curves.fy[0] == pytest.approx(threshold, abs=1e-8 * threshold)
    assert curves.fy[-1] == pytest.approx(threshold, abs=1e-8 * threshold)
    stance = gait.stance()
    t, fy = stance["time"], stance["fy"]
    up = int(np.argmax(fy >= threshold))
    down = int(len(fy) - 1 - np.argmax(fy[::-1] >= threshold))
    start = t[up - 1] + (threshold - fy[up - 1]) / (fy[up] - fy[up - 1]) * (t[up] - t[up - 1])
    end = t[down] + (fy[down] - threshold) / (fy[down] - fy[down + 1]) * (t[down + 1] - t[down])
    assert 0 < start - t[0] < 0.1 * (t[-1] - t[0])  # a real cut, at both ends
    assert 0 < t[-1] - end < 0.1 * (t[-1] - t[0])
    at = start + PERCENT / 100 * (end - start)
    for exact, component in ((curves.fx, "fx"), (curves.fy, "fy")):
        np.testing.assert_allclose(exact, np.interp(at, t, stance[component]), atol=5e-3)


@pytest.mark.parametrize("names", [("stiffness", "angle"), ("stiffness", "angle", "radius")])
def test_cut_curve_derivatives_match_central_differences(gait, names):
    """The cut's ends move with the parameters: d tau / dp = -(dFy/dp) / (dFy/dt) there."""
    threshold = CONTACT_THRESHOLD_BW * gait.params.body_weight
    sens = stance_curves(gait, PERCENT, names, rtol=RTOL, threshold=threshold)
    m = PERCENT.size
    for column, name in enumerate(names):

        def curves(params):
            g = solve(params, SPEED, rtol=RTOL, dt_out=0.0)
            assert g.converged
            c = stance_curves(g, PERCENT, rtol=RTOL, threshold=threshold)
            return np.concatenate([c.fx, c.fy])

        numeric = _difference(curves, FIELDS, name, STEP[name])
        for exact, numeric_curve in ((sens.d_fx, numeric[:m]), (sens.d_fy, numeric[m:])):
            scale = np.abs(numeric_curve).max()
            np.testing.assert_allclose(exact[:, column], numeric_curve, atol=1e-5 * scale)


def _noise_free_fit(gait, **options):
    made = trial(gait, 8, seed=0, noise=Noise(0.0, 0.0, 0.0, 0.0))
    frame = Trial(
        made.rate,
        [f[0] for f in made.forces],
        [f[2] for f in made.forces],
        [c[0] for c in made.cops],
        made.events,
    )
    data = ensemble(frame, made.body_mass, made.speed, "noise-free")
    return data, fit(data, intervals=False, workers=1, **options)


def test_a_noise_free_plate_trial_of_a_known_gait_fits_back_to_it(gait):
    """8 stances at 1 kHz with no noise, through the plate loader's 5 % BW cut: K within
    0.5 % and Theta within 0.05 deg of the gait they were made from (+12 % in K before the
    model was cut the same way)."""
    data, result = _noise_free_fit(gait)
    assert data.contact_threshold_bw == CONTACT_THRESHOLD_BW
    assert result.params.stiffness == pytest.approx(FIELDS["stiffness"], rel=5e-3)
    assert result.params.angle == pytest.approx(FIELDS["angle"], abs=0.05)
    assert result.rms_fy_percent_bw < 0.1
