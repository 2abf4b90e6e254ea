"""Fitting the model to walking data: round trip from known parameters, the real trials, errors."""

import json
import subprocess
import sys

import numpy as np
import pytest

from rollerwalk import ModelParameters, solve
from rollerwalk.data.fit import FitError, fit, model_curves
from rollerwalk.data.gait_data import GaitData
from rollerwalk.data.shipped import BY_LABEL
from rollerwalk.model import paper

SI02, GATK7 = BY_LABEL["gaitalytics-SI02"], BY_LABEL["gatk-subject7"]  # the shipped trials
C3D = SI02.file
GATK = GATK7.file
#: Round-trip tolerance at 0.01 BW noise: K within 5 %, Theta within 0.5 deg, R within 0.05 m.
K_TOL, ANGLE_TOL, R_TOL = 0.05, 0.5, 0.05


def synthetic(params, speed, seed, noise=0.01, sd=0.03, relative_sd=0.03):
    gait = solve(params, speed)
    fx, fy = model_curves(gait)
    rng = np.random.default_rng(seed)
    return GaitData(
        fx + rng.normal(0, noise, fx.size),
        np.full(fx.size, sd),
        fy + rng.normal(0, noise, fy.size),
        np.full(fy.size, sd),
        speed,
        gait.cadence,
        relative_sd * gait.cadence,
        gait.step_length,
        relative_sd * gait.step_length,
        params.mass,
        source="synthetic",
    )


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_round_trip_recovers_stiffness_and_angle(seed):
    truth = ModelParameters(**paper.PREFERRED_PARAMETERS)
    result = fit(synthetic(truth, 1.35, seed), workers=1)
    assert result.params.stiffness == pytest.approx(22000, rel=K_TOL)
    assert result.params.angle == pytest.approx(25.25, abs=ANGLE_TOL)
    assert result.rms_fy_percent_bw < 2.0  # about the added noise, 1 % BW


def test_round_trip_recovers_radius():
    truth = ModelParameters(radius=0.2, stiffness=20000, angle=23.0)
    result = fit(synthetic(truth, 1.2, seed=5), fit_radius=True)
    assert result.params.radius == pytest.approx(0.2, abs=R_TOL)
    assert result.params.angle == pytest.approx(23.0, abs=2 * ANGLE_TOL)


def test_no_gait_within_one_sd_is_a_fit_error():
    data = synthetic(ModelParameters(), 1.35, seed=1)
    data.cadence *= 1.6  # no gait at this speed steps that fast
    with pytest.raises(FitError, match="no model gait within 1 SD"):
        fit(data)


def _cli(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "rollerwalk.fit", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=cwd,
    )


@pytest.mark.slow
def test_cli_fits_the_c3d_trial_and_writes_figure(tmp_path):
    pytest.importorskip("ezc3d")
    out = _cli(
        C3D,
        "--mass",
        55.3,
        "--speed",
        1.08,
        "--json",
        "--plot",
        tmp_path / "fit.png",
        "--export-csv",
        tmp_path / "avg.csv",
        "--bootstrap",  # the fewest replicates allowed: the fit, not its intervals, is checked
        20,
    )
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert abs(result["cadence_model"] - result["cadence_data"]) <= result["cadence_sd"]
    assert abs(result["step_length_model"] - result["step_length_data"]) <= result["step_length_sd"]
    assert result["rms_fx_percent_bw"] < 10 and result["rms_fy_percent_bw"] < 25
    assert (tmp_path / "fit.png").stat().st_size > 20_000
    again = _cli(tmp_path / "avg.csv", "--json", "--plot", tmp_path / "fit2.png")
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout)["stiffness"] == pytest.approx(result["stiffness"], rel=1e-6)


@pytest.mark.slow
def test_cli_default_figure_path(tmp_path):
    out = _cli(GATK, "--mass", 67.2, "--speed", 0.98, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert "rms error" in out.stdout and (tmp_path / "rawdata_fit.png").exists()


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["/no/such/file.c3d"], "no such file"),
        ([GATK], "needs --mass (kg) and --speed"),
        ([GATK, "--mass", "6.72", "--speed", "0.98"], "wrong units, wrong body mass"),
        ([GATK, "--mass", "-1", "--speed", "0.98"], "--mass must be > 0"),
    ],
)
def test_cli_bad_input_one_line(args, fragment):
    out = _cli(*args)
    assert out.returncode == 2 and "Traceback" not in out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0]


def test_cli_corrupt_c3d(tmp_path):
    pytest.importorskip("ezc3d")
    bad = tmp_path / "bad.c3d"
    bad.write_bytes(b"not a c3d file at all")
    out = _cli(bad, "--mass", 60, "--speed", 1.0)
    assert out.returncode == 2 and "not a readable C3D file" in out.stderr
    assert "Traceback" not in out.stderr


def test_ctrl_c_mid_fit_is_one_line_and_leaves_no_process(tmp_path):
    """SIGINT while the bootstrap's processes refit (2000 replicates: well past start-up):
    exit 130 with one line, no traceback, no figure, and no worker left running."""
    import signal
    import time

    plot = tmp_path / "f.png"
    command = [sys.executable, "-m", "rollerwalk.fit", str(C3D), "--mass", "55.3"]
    command += ["--speed", "1.08", "--bootstrap", "2000", "--plot", str(plot)]
    process = subprocess.Popen(
        command,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        # a terminal's Ctrl-C: SIGINT at its default (a background job inherits it ignored)
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    time.sleep(6.0)
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 130, err
    assert "Traceback" not in err
    assert err.strip().splitlines()[-1].endswith("fit: interrupted by SIGINT: no fit")
    assert not plot.exists()
    time.sleep(0.5)
    # the forked workers carry the main process's command line, and so its figure path
    left = subprocess.run(["pgrep", "-f", str(plot)], capture_output=True, text=True)
    assert left.stdout.strip() == ""
