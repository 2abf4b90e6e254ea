"""Batch fitting (issue 14, item 2): every trial of a folder into one tidy, resumable table."""

import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from rollerwalk.data.human import load

C3D = Path(__file__).resolve().parents[1] / "data/gaitalytics-SI02/treadmill_events.c3d"
MASS, SPEED = 55.3, 1.08


def _fit(*args):
    return subprocess.run(
        [sys.executable, "-m", "rollerwalk.fit", *map(str, args)], capture_output=True, text=True
    )


@pytest.fixture(scope="module")
def trials(tmp_path_factory):
    pytest.importorskip("ezc3d")
    folder = tmp_path_factory.mktemp("trials")
    (folder / "a_trial.c3d").write_bytes(C3D.read_bytes())
    load(C3D, MASS, SPEED).to_csv(folder / "b_averaged.csv")
    (folder / "c_broken.csv").write_text("not a gait file\n")
    return folder


def test_a_folder_fits_into_one_row_per_trial(trials, tmp_path):
    out = tmp_path / "results.csv"
    done = _fit(trials, "--out", out, "--mass", MASS, "--speed", SPEED, "--no-progress")
    assert done.returncode == 0, done.stderr
    assert "3 trials fitted now, 0 already" in done.stdout
    table = pd.read_csv(out).set_index(pd.read_csv(out)["file"].map(lambda f: Path(f).name))
    assert list(table["status"]) == ["fitted", "fitted", "bad_input"]
    assert "no column" in table.loc["c_broken.csv", "reason"]
    c3d, averaged = table.loc["a_trial.c3d"], table.loc["b_averaged.csv"]
    for column in ("stiffness", "angle", "radius"):  # the same trial in two formats
        assert c3d[column] == pytest.approx(averaged[column], rel=1e-6)
    assert "frame: up = +z, forward = -y (detected)" in c3d["input_notes"]
    assert c3d["stiffness_dimensionless"] == pytest.approx(
        c3d["stiffness"] * 1.0 / (MASS * 9.81), rel=1e-12
    )
    assert (tmp_path / "results_summary.png").stat().st_size > 10_000


def test_a_stopped_batch_resumes(trials, tmp_path):
    out = tmp_path / "results.csv"
    assert (
        _fit(trials, "--out", out, "--mass", MASS, "--speed", SPEED, "--no-progress").returncode
        == 0
    )
    again = _fit(trials, "--out", out, "--mass", MASS, "--speed", SPEED, "--no-progress")
    assert "0 trials fitted now, 3 already" in again.stdout
    text = out.read_text()
    out.write_text(text[: text.rfind("\n", 0, len(text) - 1) + 20])  # a torn last row (kill)
    resumed = _fit(trials, "--out", out, "--mass", MASS, "--speed", SPEED, "--no-progress")
    assert "1 trials fitted now, 2 already" in resumed.stdout
    assert len(pd.read_csv(out)) == 3


def test_batch_input_errors_are_one_line(trials, tmp_path):
    foreign = tmp_path / "mine.csv"
    foreign.write_text("a,b\n1,2\n")
    refused = _fit(trials, "--out", foreign, "--no-progress")
    assert refused.returncode == 2 and "not a rollerwalk batch table" in refused.stderr
    assert foreign.read_text() == "a,b\n1,2\n"
    empty = _fit(tmp_path / "nothing*.c3d", "--out", tmp_path / "r.csv", "--no-progress")
    assert empty.returncode == 2 and "no trials in" in empty.stderr
