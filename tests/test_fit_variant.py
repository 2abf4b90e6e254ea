"""Fits with the damped, actuated leg (issue 32 item 4): ``fit --variant damped_actuated``.

Checked against a known truth, not against the fit itself: synthetic trials
(rollerwalk.data.synthetic) made from a damped gait, whose leg damping, stiffness and angle the
fit must find again, and from the paper's (undamped) gait, where the variant must not invent
damping nor be favoured by its Akaike criterion.  The command line's variant options are
refused in one line where they cannot apply.
"""

import json
from dataclasses import replace

import pytest
from test_fit import C3D, _cli

from rollerwalk import ModelParameters, solve
from rollerwalk.data import synthetic
from rollerwalk.data.fit import fit
from rollerwalk.data.loader import load
from rollerwalk.data.shipped import BY_LABEL
from rollerwalk.model import paper

SI02 = BY_LABEL["gaitalytics-SI02"]  # a shipped trial
PREFERRED = ModelParameters(**paper.PREFERRED_PARAMETERS)  # Table 1, paper.PREFERRED_SPEED m/s
SPEED = paper.PREFERRED_SPEED
#: The damped truth: a damping ratio about 0.1 (report/actuated.py's study), hip torque solved.
DAMPING = 3790.0
#: Noise of the synthetic trials: a tenth of the default smooth per-stance deviations.
QUIET = synthetic.Noise(step_cv=0.005, smooth_fx_bw=0.001, smooth_fy_bw=0.003, white_bw=0.002)


def _trial(tmp_path, params, solve_for=None):
    gait = solve(params, SPEED, solve_for=solve_for)
    assert gait.converged
    path = tmp_path / "trial.mot"
    synthetic.write_mot(path, synthetic.trial(gait, 8, seed=3, noise=QUIET))
    return load(path, params.mass, SPEED, None), gait


@pytest.mark.slow
def test_the_damped_fit_finds_the_damping_of_a_damped_trial(tmp_path):
    """A trial of the damped leg (b = 3790 N s/m^2, hip torque solved): the variant finds b,
    K and Theta again, fits far better than the paper's model, and its AIC says so."""
    data, truth = _trial(tmp_path, replace(PREFERRED, damping=DAMPING), "hip-torque")
    result = fit(data, variant="damped_actuated", solve_for="hip-torque", intervals=False)
    assert result.params.damping == pytest.approx(DAMPING, rel=0.05)
    assert result.params.stiffness == pytest.approx(PREFERRED.stiffness, rel=0.02)
    assert result.params.angle == pytest.approx(PREFERRED.angle, abs=0.2)
    assert result.params.hip_torque == pytest.approx(truth.params.hip_torque, rel=0.1)
    c = result.comparison
    assert c["damped_actuated"]["rms_fy_percent_bw"] < 0.5 * c["paper"]["rms_fy_percent_bw"]
    assert c["delta_aic"] < -2.0
    assert c["damping_ratio"] == pytest.approx(truth.damping_ratio, rel=0.05)


@pytest.mark.slow
def test_the_damped_fit_of_an_undamped_trial_stays_the_papers_model(tmp_path):
    """A trial of the paper's gait: the variant finds (almost) no damping, its rms is the
    paper model's, and its AIC does not favour it (one parameter more for nothing)."""
    data, _ = _trial(tmp_path, PREFERRED)
    result = fit(data, variant="damped_actuated", solve_for="hip-torque", intervals=False)
    c = result.comparison
    assert result.params.damping < 0.05 * DAMPING
    # nested models: the variant starts at the paper's optimum (b = 0), the same gait from the
    # square shooter, both solved to residual 1e-9: their scores agree to ~1e-7 relative here
    assert c["damped_actuated"]["cost"] <= c["paper"]["cost"] * (1 + 1e-6)
    assert c["delta_aic"] > -2.0
    paper = fit(data, intervals=False)  # the paper's own fit: the comparison's "paper" row
    assert c["paper"]["cost"] == pytest.approx(paper.cost, rel=1e-9)


@pytest.mark.parametrize(
    "options, message",
    [
        (["--solve-for", "push-off"], "--solve-for needs --variant damped_actuated"),
        (["--variant", "springy"], "invalid choice: 'springy'"),
        (["--variant", "damped_actuated", "--solve-for", "knee"], "invalid choice: 'knee'"),
    ],
)
def test_variant_options_are_refused_in_one_line(tmp_path, options, message):
    out = _cli(tmp_path / "none.csv", *options, "--plot", tmp_path / "f.png")
    assert out.returncode == 2
    assert message in out.stderr
    assert "Traceback" not in out.stderr


@pytest.mark.slow
def test_fit_json_reports_the_variant_and_the_comparison(tmp_path):
    """``fit --variant damped_actuated --json`` on the damped trial: the solved actuator, b,
    the damping ratio and the paper's model beside it, as strict JSON."""
    gait = solve(replace(PREFERRED, damping=DAMPING), SPEED, solve_for="push-off")
    path = tmp_path / "trial.mot"
    synthetic.write_mot(path, synthetic.trial(gait, 4, seed=5, noise=QUIET))
    out = _cli(
        path,
        "--mass",
        PREFERRED.mass,
        "--speed",
        SPEED,
        "--variant",
        "damped_actuated",
        "--solve-for",
        "push-off",
        "--no-intervals",
        "--json",
        "--plot",
        tmp_path / "f.png",
        "--no-progress",
    )
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert result["variant"] == "damped_actuated"
    assert result["solved_for"] == "push_off"
    assert result["push_off"] == pytest.approx(gait.params.push_off, rel=0.1)
    assert result["damping"] == pytest.approx(DAMPING, rel=0.1)
    assert set(result["model_comparison"]) >= {"paper", "damped_actuated", "delta_aic"}
    assert (tmp_path / "f.png").stat().st_size > 0


@pytest.mark.slow
def test_a_damping_pinned_at_zero_gets_an_interval_not_a_point():
    """The shipped C3D trial (5 stances, bootstrap) with the push-off channel: b stays at 0 and
    every replicate puts it there, to rounding; a 0-0 interval would claim b is known exactly.
    The profile's interval leaves the edge instead, and the note says so."""
    pytest.importorskip("ezc3d")
    data = load(C3D, SI02.mass, SI02.speed, None)
    result = fit(data, variant="damped_actuated", solve_for="push-off", bootstrap=20)
    low, high = result.intervals["damping"]
    assert result.params.damping < 1.0
    assert result.interval_method.startswith("bootstrap")
    assert low == 0.0 and high > 100.0
    assert any("interval is the profile" in note for note in result.notes)
