"""Batch fitting (issue 14, item 2): every trial of a folder into one tidy, resumable table.

The folder of the issue's "Done when": the shipped C3D, the GATK table, an averaged CSV and an
OpenSim .mot written from the shipped trial in another frame (forward = +x, y up, two plates),
with a manifest of per-trial mass, speed and subject; the same trial fits to the same
parameters in every format, within the stated 95 % intervals.
"""

import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from rollerwalk.data.loader import load
from rollerwalk.data.shipped import BY_LABEL

SI02, GATK7 = BY_LABEL["gaitalytics-SI02"], BY_LABEL["gatk-subject7"]  # the shipped trials
C3D = SI02.file
GATK = GATK7.file
MASS, SPEED = SI02.mass, SI02.speed


def _fit(*args):
    return subprocess.run(
        [sys.executable, "-m", "rollerwalk.fit", *map(str, args)], capture_output=True, text=True
    )


@pytest.fixture(scope="module")
def trials(tmp_path_factory):
    pytest.importorskip("ezc3d")
    from test_lab_frames import _write_mot

    ezc3d = pytest.importorskip("ezc3d")
    folder = tmp_path_factory.mktemp("trials")
    (folder / "a_trial.c3d").write_bytes(C3D.read_bytes())
    load(C3D, MASS, SPEED).to_csv(folder / "b_averaged.csv")
    (folder / "c_broken.csv").write_text("not a gait file\n")
    c3d = ezc3d.c3d(str(C3D), extract_forceplat_data=True)
    plates = c3d["data"]["platform"]
    _write_mot(
        folder / "d_trial.mot",
        float(c3d["header"]["analogs"]["frame_rate"]),
        [np.asarray(p["force"], dtype=float) for p in plates],
        [np.asarray(p["center_of_pressure"], dtype=float) * 1e-3 for p in plates],
    )
    (folder / "e_gatk.txt").write_bytes(GATK.read_bytes())
    leg = load(C3D, MASS, SPEED).leg_length  # the .mot states none: the manifest gives it
    (folder / "trials.csv").write_text(
        "file,mass,speed,height,subject\n"
        f"a_trial.c3d,{MASS},{SPEED},,SI02\nb_averaged.csv,,,,SI02\n"
        f"d_trial.mot,{MASS},{SPEED},{leg},SI02\ne_gatk.txt,67.2,0.98,,GATK-7\n"
    )
    return folder


def test_a_folder_fits_into_one_row_per_trial(trials, tmp_path):
    out = tmp_path / "results.csv"
    # 20 replicates, the fewest allowed: this checks the table, not the intervals' coverage
    # (tests/test_fit_coverage.py and benchmarks/fit_coverage.py do)
    done = _fit(trials, "--out", out, "--no-progress", "--bootstrap", 20)
    assert done.returncode == 0, done.stderr
    assert "5 trials fitted now, 0 already" in done.stdout
    table = pd.read_csv(out)
    table = table.set_index(table["file"].map(lambda f: Path(f).name)).sort_index()
    assert list(table["status"]) == ["fitted", "fitted", "bad_input", "fitted", "fitted"]
    assert "no column" in table.loc["c_broken.csv", "reason"]
    assert list(table["subject"].fillna("")) == ["SI02", "SI02", "", "SI02", "GATK-7"]
    assert table.loc["e_gatk.txt", "body_mass"] == 67.2  # the manifest's, per trial
    leg = load(C3D, MASS, SPEED).leg_length  # PROCESSING's, kept by the averaged CSV
    assert list(table["height"].fillna(0)) == [leg, leg, 0, leg, 1.0]  # .mot: the manifest's
    same = table.loc[["a_trial.c3d", "b_averaged.csv", "d_trial.mot"]]
    assert list(same["interval_method"].str.split().str[0]) == ["bootstrap", "profile", "bootstrap"]
    assert same["weakly_identified"].all()  # K and Theta trade off (tests/test_fit_intervals.py)
    for column in ("stiffness", "angle"):  # the same trial in three formats and two frames
        for value in same[column]:
            assert (same[f"{column}_low"] <= value).all(), (column, value)
            assert (value <= same[f"{column}_high"]).all(), (column, value)
    assert same.loc["a_trial.c3d", "stiffness"] == pytest.approx(
        same.loc["b_averaged.csv", "stiffness"], rel=1e-6
    )
    assert "frame: up = +z, forward = -y (detected)" in same.loc["a_trial.c3d", "input_notes"]
    assert "frame: up = +y, forward = +x (detected)" in same.loc["d_trial.mot", "input_notes"]
    c3d = table.loc["a_trial.c3d"]
    assert c3d["stiffness_dimensionless"] == pytest.approx(
        c3d["stiffness"] * c3d["height"] / (MASS * 9.81), rel=1e-12
    )
    assert (tmp_path / "results_summary.png").stat().st_size > 10_000


def test_a_stopped_batch_resumes(trials, tmp_path):
    out = tmp_path / "results.csv"
    quick = ("--out", out, "--no-progress", "--no-intervals")
    assert _fit(trials, *quick).returncode == 0
    again = _fit(trials, *quick)
    assert "0 trials fitted now, 5 already" in again.stdout
    text = out.read_text()
    out.write_text(text[: text.rfind("\n", 0, len(text) - 1) + 20])  # a torn last row (kill)
    resumed = _fit(trials, *quick)
    assert "1 trials fitted now, 4 already" in resumed.stdout
    assert len(pd.read_csv(out)) == 5


def test_batch_input_errors_are_one_line(trials, tmp_path):
    foreign = tmp_path / "mine.csv"
    foreign.write_text("a,b\n1,2\n")
    refused = _fit(trials, "--out", foreign, "--no-progress")
    assert refused.returncode == 2 and "not a rollerwalk batch table" in refused.stderr
    assert foreign.read_text() == "a,b\n1,2\n"
    empty = _fit(tmp_path / "nothing*.c3d", "--out", tmp_path / "r.csv", "--no-progress")
    assert empty.returncode == 2 and "no trials in" in empty.stderr
    manifest = tmp_path / "bad_manifest.csv"
    manifest.write_text("file,mass\na_trial.c3d,heavy\n")
    bad = _fit(trials, "--out", tmp_path / "r.csv", "--trials", manifest, "--no-progress")
    assert bad.returncode == 2
    assert bad.stderr.strip().splitlines()[-1].endswith("mass must be a number > 0 kg, got 'heavy'")
    typo = tmp_path / "typo_manifest.csv"
    typo.write_text(f"file,mass\n{trials}/a_trail.c3d,60\n")
    refused = _fit(trials, "--out", tmp_path / "r.csv", "--trials", typo, "--no-progress")
    assert refused.returncode == 2 and "not among the trials" in refused.stderr
    twice = tmp_path / "twice.csv"
    twice.write_text("file\na.c3d\na.c3d\n")
    refused = _fit(trials, "--out", tmp_path / "r.csv", "--trials", twice, "--no-progress")
    assert refused.returncode == 2 and "listed twice" in refused.stderr


def _wait_for_rows(out: Path, rows: int, process, timeout=300.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and process.poll() is None:
        if out.exists() and out.read_text().count("\n") >= rows + 1:
            return
        time.sleep(0.1)
    raise AssertionError(f"the batch wrote fewer than {rows} rows")


def test_sigterm_keeps_finished_trials_and_a_second_writer_is_refused(trials, tmp_path):
    """Trials run in parallel (two processes here); SIGTERM stops the batch at once with
    every finished row kept (exit 143, one line), a second batch on the same table meanwhile
    is refused untouched, and the same command then completes the table."""
    out = tmp_path / "results.csv"
    fewer = ("--bootstrap", "20")  # the fewest allowed: the trials' intervals still run
    command = [sys.executable, "-m", "rollerwalk.fit", str(trials), "--out", str(out)]
    command += ["--no-progress", "--workers", "2", *fewer]
    first = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        _wait_for_rows(out, 1, first)
        second = _fit(trials, "--out", out, "--no-progress", "--no-intervals")
        assert second.returncode == 2 and "being written by another batch" in second.stderr
        first.send_signal(signal.SIGTERM)
        _, stderr = first.communicate(timeout=30)
    finally:
        first.kill()
    assert first.returncode == 143, stderr
    assert "stopped by SIGTERM" in stderr.strip().splitlines()[-1]
    kept = len(pd.read_csv(out))
    assert 1 <= kept < 5
    resumed = _fit(trials, "--out", out, "--no-progress", *fewer)
    assert resumed.returncode == 0, resumed.stderr
    assert f"{5 - kept} trials fitted now, {kept} already" in resumed.stdout
    table = pd.read_csv(out)
    assert sorted(table["file"].map(lambda f: Path(f).name)) == [
        "a_trial.c3d",
        "b_averaged.csv",
        "c_broken.csv",
        "d_trial.mot",
        "e_gatk.txt",
    ]
