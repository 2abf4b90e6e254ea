"""Honest uncertainty (issue 14, item 3): 95 % intervals for every fitted parameter (bootstrap
over stances where there are >= 3, else the profile of the objective), checked by an
independent brute-force profile and by their coverage over 40 noisy replicates of a known gait;
what the forces cannot tell apart is said."""

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar
from scipy.stats import f
from test_fit import C3D

from rollerwalk import ModelParameters, solve
from rollerwalk.data.fit import fit
from rollerwalk.data.gait_data import PERCENT, GaitData
from rollerwalk.data.loader import load
from rollerwalk.data.objective import FIT_DT_OUT, cost, model_curves
from rollerwalk.model import paper
from rollerwalk.solve.processes import forked_map

TRUTH = ModelParameters(**paper.PREFERRED_PARAMETERS)
SPEED = paper.PREFERRED_SPEED
REPLICATES = 40


@pytest.fixture(scope="module")
def truth_gait():
    return solve(TRUTH, SPEED, dt_out=FIT_DT_OUT)


def noisy(gait, seed, sd_fx, sd_fy):
    """The gait's curves with skewed noise (centred gamma, shape 2: a long positive tail) of the
    given per-sample SDs, which the data's SD columns state, as a lab's would."""
    fx, fy = model_curves(gait)
    rng = np.random.default_rng(seed)

    def skewed(sd):
        shape = 2.0
        return (rng.gamma(shape, 1.0, sd.size) - shape) / math.sqrt(shape) * sd

    return GaitData(
        fx + skewed(sd_fx),
        sd_fx,
        fy + skewed(sd_fy),
        sd_fy,
        SPEED,
        gait.cadence,
        0.03 * gait.cadence,
        gait.step_length,
        0.03 * gait.step_length,
        TRUTH.mass,
        source=f"noisy-{seed}",
    )


#: Noise asymmetric in stance too: quiet at heel strike, twice as loud at push-off (BW).
SD_FX = np.linspace(0.02, 0.04, PERCENT.size)
SD_FY = np.linspace(0.03, 0.06, PERCENT.size)


def test_intervals_cover_the_truth_in_95_percent_of_noisy_replicates(truth_gait, capsys):
    """40 replicates of the truth with skewed, heteroscedastic noise: the 95 % profile
    intervals hold the true K and Theta in ~38 of 40 (at least 35 asserted: a calibrated
    interval misses that often with probability 1.4 %), and say something (median K
    half-width under 10 % of K, where the search box is 145 % of K wide)."""

    def replicate(seed):
        result = fit(noisy(truth_gait, seed, SD_FX, SD_FY), workers=1)
        return result.interval_method, result.intervals["stiffness"], result.intervals["angle"]

    hits = dict(stiffness=0, angle=0)
    widths = []
    # the replicates are independent: fitted on every core (forked processes, in any order)
    for method, (low, high), (low_angle, high_angle) in forked_map(
        replicate, list(range(REPLICATES)), None, [], "coverage"
    ):
        assert method.startswith("profile of the objective")
        hits["stiffness"] += low <= TRUTH.stiffness <= high
        hits["angle"] += low_angle <= TRUTH.angle <= high_angle
        widths.append((high - low) / 2)
    with capsys.disabled():  # the coverage is reported in the test log, pass or fail
        print(
            f"\n95 % interval coverage over {REPLICATES} noisy replicates: K {hits['stiffness']}, "
            f"Theta {hits['angle']}; median K half-width {np.median(widths):.0f} N/m"
        )
    assert hits["stiffness"] >= 35 and hits["angle"] >= 35, hits
    assert np.median(widths) < 0.10 * TRUTH.stiffness


def test_the_profile_interval_matches_a_brute_force_profile(truth_gait):
    """The K interval's ends against a direct profile: K stepped on a fine grid, Theta
    minimised at each by Brent's method on the cost computed here, the ends where the cost
    crosses the F threshold (white noise here, so kappa = 1)."""
    data = noisy(truth_gait, 101, SD_FX, SD_FY)
    data.fx_mean = data.fx_mean * 0 + model_curves(truth_gait)[0]  # forces: noise in Fy only
    data.fy_mean = model_curves(truth_gait)[1] + np.random.default_rng(7).normal(0, 0.03, 101)
    data.fy_sd = np.full(101, 0.03)
    result = fit(data, workers=1)
    k_best, angle_best = result.params.stiffness, result.params.angle

    def profiled(stiffness):
        def score(angle):
            params = ModelParameters(radius=0.3, stiffness=stiffness, angle=angle)
            gait = solve(params, SPEED, dt_out=FIT_DT_OUT)
            return cost(data, *model_curves(gait)) if gait.converged else 1e9

        return minimize_scalar(
            score, bounds=(angle_best - 1.5, angle_best + 1.5), method="bounded"
        ).fun

    best = profiled(k_best)
    residuals = 2 * PERCENT.size
    e = np.concatenate(
        [
            (result.fx_model - data.fx_mean) / np.maximum(data.fx_sd, 0.02),
            (result.fy_model - data.fy_mean) / np.maximum(data.fy_sd, 0.02),
        ]
    )
    n = PERCENT.size  # lag-1 products within the Fx and the Fy series
    rho = max(0.0, ((e[: n - 1] * e[1:n]).sum() + (e[n:-1] * e[n + 1 :]).sum()) / (e @ e))
    assert rho < 0.3  # white noise: the threshold's kappa is near 1 (computed, not assumed)
    kappa = (1 + rho) / (1 - rho)
    threshold = best * kappa * f.ppf(0.95, 1, residuals / kappa - 2) / (residuals - 2)
    for end, sign in zip(result.intervals["stiffness"], (-1, 1)):
        grid = k_best + sign * np.linspace(0, 2.0 * abs(end - k_best), 41)
        rise = np.array([profiled(k) - best for k in grid])
        crossing = int(np.argmax(rise > threshold))
        assert crossing > 0, "the brute-force profile never crossed the threshold"
        # linear interpolation between the grid points around the crossing
        k0, k1, r0, r1 = grid[crossing - 1], grid[crossing], rise[crossing - 1], rise[crossing]
        brute = k0 + (threshold - r0) / (r1 - r0) * (k1 - k0)
        assert end == pytest.approx(brute, abs=0.03 * abs(brute - k_best)), (end, brute)


@pytest.fixture(scope="module")
def c3d_fit():
    pytest.importorskip("ezc3d")
    return fit(load(C3D, 55.3, 1.08))


def test_a_trial_with_stances_is_bootstrapped_over_them(c3d_fit):
    assert c3d_fit.interval_method == "bootstrap over 5 stances, 100 replicates (SE x t, 4 dof)"
    for name, value in (("stiffness", c3d_fit.params.stiffness), ("angle", c3d_fit.params.angle)):
        low, high = c3d_fit.intervals[name]
        assert low < high
        assert low <= value * 1.02 and value <= high * 1.02  # the optimum about inside
    assert c3d_fit.to_dict()["intervals"]["stiffness"] == list(c3d_fit.intervals["stiffness"])


def test_the_constraint_decided_fit_is_also_weakly_identified(c3d_fit):
    """The shipped trial: K and Theta trade off along one direction (stiffer with a steeper
    angle); the note names it."""
    note = next(n for n in c3d_fit.notes if n.startswith("weakly identified"))
    assert "(K +" in note and "with Theta -" in note
    weak = c3d_fit.to_dict()["weak_direction"]  # the same, for a program
    assert weak["stiffness"] > 0 > weak["angle"] and c3d_fit.weak_extent > 0.25


def test_well_determined_forces_give_no_identifiability_note(truth_gait):
    result = fit(noisy(truth_gait, 3, SD_FX / 4 + 0.015, SD_FY / 4 + 0.015), workers=1)
    assert not any(n.startswith("weakly identified") for n in result.notes)
    assert result.weak_direction is None


def test_a_replicate_resamples_stances_and_steps(c3d_fit):
    data = load(C3D, 55.3, 1.08)
    rng = np.random.default_rng(5)
    replicate = data.resampled(rng)
    rng = np.random.default_rng(5)  # the same draws, recomputed here
    stances = rng.integers(5, size=5)
    steps = rng.integers(len(data.step_times), size=len(data.step_times))
    np.testing.assert_array_equal(replicate.fy_mean, data.fy_stances[stances].mean(0))
    np.testing.assert_array_equal(replicate.fx_sd, data.fx_stances[stances].std(0, ddof=1))
    assert replicate.cadence == pytest.approx(np.mean(1 / data.step_times[steps]), rel=1e-14)
    assert replicate.step_length == pytest.approx(1.08 * data.step_times[steps].mean(), rel=1e-14)
    # the full sample's means are the loader's
    np.testing.assert_allclose(data.fy_stances.mean(0), data.fy_mean, rtol=0, atol=1e-15)
