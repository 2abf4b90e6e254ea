"""The speed as a stated uncertainty (issue 31, item 6): ``--speed V --speed-sd S`` widens each
95 % interval by what the speed's SD moves the fit, and says which share of the interval it is.
Checked against fits at V - S and V + S made here from the public API, the trial's step
lengths scaled by hand."""

import dataclasses
import json
import math
import subprocess
import sys

import pytest
from scipy.stats import norm
from test_fit import synthetic

from rollerwalk import ModelParameters
from rollerwalk.data.fit import fit
from rollerwalk.model import paper

TRUTH = ModelParameters(**paper.PREFERRED_PARAMETERS)
SPEED, SPEED_SD = 1.35, 0.04


@pytest.fixture(scope="module")
def data():
    return synthetic(TRUTH, SPEED, seed=1)


def test_the_speed_sd_adds_its_share_to_every_interval(data):
    plain = fit(data, workers=1)
    widened = fit(data, workers=1, speed_sd=SPEED_SD)
    assert widened.params.stiffness == plain.params.stiffness  # the optimum is the speed's
    moved = {}
    for sign in (-1, 1):
        speed = SPEED + sign * SPEED_SD
        at = dataclasses.replace(
            data,
            speed=speed,
            step_length=data.step_length * speed / SPEED,
            step_length_sd=data.step_length_sd * speed / SPEED,
        )
        moved[sign] = fit(at, workers=1, intervals=False).params
    z = norm.ppf(0.975)
    for name in ("stiffness", "angle"):
        centre = getattr(plain.params, name)
        from_speed = z * abs(getattr(moved[1], name) - getattr(moved[-1], name)) / 2
        (low, high), (low0, high0) = widened.intervals[name], plain.intervals[name]
        assert low == pytest.approx(centre - math.hypot(centre - low0, from_speed), rel=1e-9)
        assert high == pytest.approx(centre + math.hypot(high0 - centre, from_speed), rel=1e-9)
        mean_square = ((centre - low) ** 2 + (high - centre) ** 2) / 2
        assert widened.speed_share[name] == pytest.approx(from_speed**2 / mean_square, rel=1e-9)
        assert 0 < widened.speed_share[name] < 1
    assert widened.to_dict()["interval_speed_share"] == widened.speed_share
    assert plain.speed_share is None and plain.to_dict()["speed_sd"] == 0.0


@pytest.mark.parametrize("value", ["-0.1", "nan", "inf"])
def test_a_bad_speed_sd_is_one_line(tmp_path, value):
    out = subprocess.run(
        [sys.executable, "-m", "rollerwalk.fit", "x.csv", "--speed-sd", value],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    lines = out.stderr.strip().splitlines()
    assert out.returncode == 2 and len(lines) == 1 and "--speed-sd must be" in lines[0]


def test_the_api_names_a_bad_speed_sd(data):
    with pytest.raises(ValueError, match="speed_sd must be"):
        fit(data, speed_sd=-1.0)


@pytest.mark.slow
def test_the_cli_reports_the_speeds_share(data, tmp_path):
    path = tmp_path / "avg.csv"
    data.to_csv(path)
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "rollerwalk.fit",
            path,
            "--speed-sd",
            "0.04",
            "--json",
            "--plot",
            tmp_path / "f.png",
        ],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert result["speed_sd"] == 0.04 and set(result["interval_speed_share"]) == {
        "stiffness",
        "angle",
    }
