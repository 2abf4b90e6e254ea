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


def _cli(*args, timeout=120):
    return subprocess.run(
        [sys.executable, "-m", "rollerwalk.sweep", "--no-progress", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
    )


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--rtol", "1e-20"], "rtol must be a number in [1e-14, 1e-3]"),
        (["--rtol", "nan"], "rtol must be a number in [1e-14, 1e-3]"),
        (["--stiffness", "20000,nan,22000"], "every stiffness value must be finite"),
        (["--speed", "1.2,nan,1.4"], "every speed value must be finite"),
        (["--speed", "1.2,1e300"], "speed must be at most 31.3 m/s, got 1e+300"),
        (["--scheduler", ""], "--scheduler '' is not a Dask scheduler address"),
        (["--out", ""], "--out: empty path"),
        (["--out", "{tmp}"], "is a folder"),
        (["--out", "{tmp}/map.txt"], "unknown file type '.txt' (use .csv, .parquet)"),
        (["--out", "{tmp}/missing/map.csv"], "does not exist"),
    ],
)
def test_a_bad_option_is_refused_before_the_first_byte(tmp_path, args, fragment):
    """Issue 30, cases 13, 21 and 22: one line, no worker traceback, no meta.json or lock left
    to refuse the corrected command."""
    grid = ["--stiffness", "20000,22000", "--angle", "24,25"]  # two lines: worker processes
    args = [arg.format(tmp=tmp_path) for arg in args]
    out = _cli(*grid, "--out", str(tmp_path / "x.csv"), *args)
    assert out.returncode == 2 and list(tmp_path.iterdir()) == []
    assert out.stderr.count("\n") == 1 and fragment in out.stderr, out.stderr


def test_the_corrected_command_runs_after_a_refused_rtol(tmp_path):
    target = str(tmp_path / "x.csv")
    assert _cli("--stiffness", "20000,22000", "--rtol", "1e-20", "--out", target).returncode == 2
    fixed = _cli("--stiffness", "20000,22000", "--rtol", "1e-9", "--out", target)
    assert fixed.returncode == 0, fixed.stderr
    assert len(pd.read_csv(target)) == 2


def test_parquet_sweep_end_to_end(tmp_path):
    """Issue 30, case 22: the Parquet table holds the rows of the CSV sweep, in grid order,
    alone in its folder; a re-run is a no-op, another grid or a foreign file is refused."""
    grid = ["--stiffness", "20000,22000", "--angle", "5,25.25"]
    target = tmp_path / "atlas.parquet"
    out = _cli(*grid, "--out", str(target))
    assert out.returncode == 0, out.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["atlas.parquet"]
    table = pd.read_parquet(target)
    csv_dir = tmp_path.parent / f"{tmp_path.name}-csv"
    csv_dir.mkdir()
    assert _cli(*grid, "--out", str(csv_dir / "atlas.csv")).returncode == 0
    reference = _table(csv_dir / "atlas.csv")
    assert list(table["index"]) == [0, 1, 2, 3] and list(table.columns) == list(COLUMNS)
    assert table["converged"].tolist() == reference["converged"].tolist() == [False, True] * 2
    numeric = [c for c in COLUMNS if reference[c].dtype.kind == "f"]
    np.testing.assert_array_equal(table[numeric].to_numpy(), reference[numeric].to_numpy())
    assert table["failure"].fillna("").tolist() == reference["failure"].fillna("").tolist()

    before = target.read_bytes()
    assert _cli(*grid, "--out", str(target)).returncode == 0
    other = _cli("--stiffness", "20000", "--out", str(target))
    assert other.returncode == 2 and "another grid" in other.stderr
    assert target.read_bytes() == before
    foreign = tmp_path / "notes.parquet"
    foreign.write_bytes(b"PAR1 not ours")
    refused = _cli("--out", str(foreign))
    assert refused.returncode == 2 and "not a rollerwalk sweep" in refused.stderr
    assert foreign.read_bytes() == b"PAR1 not ours"


def test_parquet_without_pyarrow_is_refused_before_any_work(tmp_path, monkeypatch, capsys):
    from rollerwalk.cli.sweep import main

    monkeypatch.setitem(sys.modules, "pyarrow", None)  # as if it were not installed
    monkeypatch.setitem(sys.modules, "pyarrow.parquet", None)
    with pytest.raises(SystemExit) as stop:
        main(["--no-progress", "--stiffness", "20000,22000", "--out", str(tmp_path / "a.parquet")])
    assert stop.value.code == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "pip install 'rollerwalk[parquet]'" in error
    assert list(tmp_path.iterdir()) == []
