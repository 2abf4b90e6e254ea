"""The sweep engine: same answers as single solves, any worker count, resumable after a kill,
and the same results on a Dask cluster."""

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest

from rollerwalk import ModelParameters, solve
from rollerwalk.solve.sweep import COLUMNS, Grid, run
from rollerwalk.solve.sweep_file import SweepFile

SMALL = Grid(
    radius=(0.3,), stiffness=(20000.0, 22000.0, 24000.0), angle=(24.0, 25.25, 26.5), speed=(1.35,)
)


def _table(path):
    return pd.read_csv(path).sort_values("index").reset_index(drop=True)


def test_rows_match_standalone_solves(tmp_path):
    out = run(SMALL, tmp_path / "map.csv", workers=1, progress=False)
    table = _table(out)
    assert list(table.columns) == list(COLUMNS) and len(table) == SMALL.size
    for row in table.itertuples():
        gait = solve(
            ModelParameters(radius=row.radius, stiffness=row.stiffness, angle=row.angle), row.speed
        )
        assert bool(row.converged) == gait.converged
        if gait.converged:
            assert row.step_length == pytest.approx(gait.step_length, rel=1e-8)
            assert row.max_nontrivial_multiplier == pytest.approx(
                np.abs(gait.multipliers[1:]).max(), rel=1e-5
            )


def test_worker_count_does_not_change_results(tmp_path):
    one = _table(run(SMALL, tmp_path / "one.csv", workers=1, progress=False))
    two = _table(run(SMALL, tmp_path / "two.csv", workers=2, progress=False))
    pd.testing.assert_frame_equal(one, two)


def test_rerun_skips_finished_points(tmp_path):
    out = run(SMALL, tmp_path / "map.csv", workers=1, progress=False)
    before = out.read_text()
    run(SMALL, out, workers=1, progress=False)
    assert out.read_text() == before


def test_torn_last_line_is_dropped(tmp_path):
    out = run(SMALL, tmp_path / "map.csv", workers=1, progress=False)
    text = out.read_text()
    out.write_text(text + "9,0.3,24000")  # a row cut short by a kill
    with SweepFile(out, SMALL, COLUMNS) as target:
        assert target.done == set(range(SMALL.size))
    assert out.read_text() == text


@pytest.mark.slow
def test_killed_sweep_resumes_without_lost_or_duplicated_rows(tmp_path):
    out = tmp_path / "map.csv"
    args = [
        sys.executable,
        "-m",
        "rollerwalk.sweep",
        "--stiffness",
        "18000:26000:12",
        "--angle",
        "23:27:12",
        "--out",
        str(out),
        "--workers",
        "1",
        "--no-progress",
    ]
    process = subprocess.Popen(
        args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    deadline = time.time() + 120
    while time.time() < deadline:
        if out.exists() and out.read_text().count("\n") > 30:
            break
        time.sleep(0.02)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    partial = pd.read_csv(out)
    assert 0 < len(partial) < 144, "the kill must land mid-sweep"
    subprocess.run(args, check=True, capture_output=True, timeout=600)
    table = pd.read_csv(out)
    assert len(table) == 144 and table["index"].is_unique
    assert set(table["index"]) == set(range(144))
    reference = _table(
        run(
            Grid(
                (0.3,),
                tuple(np.linspace(18000, 26000, 12)),
                tuple(np.linspace(23, 27, 12)),
                (1.35,),
            ),
            tmp_path / "uninterrupted.csv",
            workers=2,
            progress=False,
        )
    )
    resumed = table.sort_values("index").reset_index(drop=True)
    assert (resumed["converged"] == reference["converged"]).all()
    np.testing.assert_allclose(resumed["step_length"], reference["step_length"], rtol=1e-8)


@pytest.mark.slow
def test_dask_local_cluster_gives_same_rows(tmp_path):
    distributed = pytest.importorskip("distributed")
    local = _table(run(SMALL, tmp_path / "local.csv", workers=1, progress=False))
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        remote = _table(
            run(SMALL, tmp_path / "dask.csv", scheduler=cluster.scheduler_address, progress=False)
        )
    pd.testing.assert_frame_equal(local, remote)


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--stiffness", "a:b:c"], "not an axis"),
        (["--stiffness=-1,2"], "stiffness must be > 0"),
        (["--workers", "0"], "--workers must be >= 1"),
    ],
)
def test_bad_sweep_input_exits_2(tmp_path, args, fragment):
    out = subprocess.run(
        [sys.executable, "-m", "rollerwalk.sweep", "--out", str(tmp_path / "x.csv"), *args],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert fragment in out.stderr.strip().splitlines()[-1]


def test_not_a_sweep_table_is_refused(tmp_path):
    bogus = tmp_path / "x.csv"
    bogus.write_text("a,b\n1,2\n")
    out = subprocess.run(
        [sys.executable, "-m", "rollerwalk.sweep", "--out", str(bogus)],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 2 and "is not a rollerwalk sweep" in out.stderr
    assert bogus.read_text() == "a,b\n1,2\n"
