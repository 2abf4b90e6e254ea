"""The atlas: a grid's gaits as Parquet (K, Theta) planes, equal to single solves and to the
sweep of the same grid, resumable after a kill with every gait once, on a Dask cluster that
loses a worker mid-run, and read a plane at a time (by the explorer's map and a figure)."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from rollerwalk import ModelParameters, ParameterError, solve
from rollerwalk.atlas import Grid, open, planes, run
from rollerwalk.solve import sweep
from rollerwalk.solve.sweep import COLUMNS

ROOT = Path(__file__).resolve().parents[1]
#: 4 planes (R 0.2, 0.3 x v 1.2, 1.35) of 3 x 3 (K, Theta): 36 gaits, some without a cycle.
GRID = Grid(
    radius=(0.2, 0.3),
    stiffness=(20000.0, 22000.0, 24000.0),
    angle=(24.0, 25.0, 26.0),
    speed=(1.2, 1.35),
)
AXES = ["radius", "stiffness", "angle", "speed", "retraction"]
#: What a row computed along another continuation line may differ by: the shooter's rtol
#: (1e-10) carried into the measures, and into the multipliers through the return map.
MEASURE_RTOL, MULTIPLIER_TOL = 1e-8, 1e-6


@pytest.fixture(scope="module")
def atlas_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("atlas") / "atlas"
    run(GRID, out, workers=2, progress=False)
    return out


def _numeric(frame):
    return [c for c in frame.columns if c not in ("index", "converged", "failure", "gait")]


def test_every_gait_is_a_row_at_its_grid_point(atlas_dir):
    table = open(atlas_dir).select()
    assert list(table.columns) == list(COLUMNS)
    assert table["index"].tolist() == list(range(GRID.size))
    for row in table.itertuples():
        assert tuple(getattr(row, a) for a in AXES) == GRID.point(row.index)
    assert sorted(p.name for p in (atlas_dir / "planes").iterdir()) == [
        f"0000{n}.parquet" for n in range(4)
    ]


def test_atlas_rows_are_single_solves(atlas_dir):
    table = open(atlas_dir).select()
    for row in table.itertuples():
        params = ModelParameters(radius=row.radius, stiffness=row.stiffness, angle=row.angle)
        gait = solve(params, row.speed)
        assert row.converged == gait.converged, row.index
        if gait.converged:
            assert row.step_length == pytest.approx(gait.step_length, rel=MEASURE_RTOL)
            assert row.cadence == pytest.approx(gait.cadence, rel=MEASURE_RTOL)
            assert row.max_nontrivial_multiplier == pytest.approx(
                np.abs(gait.multipliers[1:]).max(), rel=MULTIPLIER_TOL
            )
    assert 0 < table["converged"].sum() < len(table)


def test_atlas_equals_the_sweep_of_its_grid(atlas_dir, tmp_path):
    """The sweep of the whole grid runs its lines along the speed, the atlas along Theta: the
    same gaits to the shooter's tolerance, the same failures."""
    reference = pd.read_csv(sweep.run(GRID, tmp_path / "map.csv", workers=2, progress=False))
    reference = reference.sort_values("index", ignore_index=True)
    table = open(atlas_dir).select()
    assert table["index"].tolist() == reference["index"].tolist()
    assert table["converged"].tolist() == reference["converged"].tolist()
    assert table["failure"].fillna("").tolist() == reference["failure"].fillna("").tolist()
    np.testing.assert_array_equal(table[AXES].to_numpy(), reference[AXES].to_numpy())
    for column in _numeric(table):
        if column in AXES or column in ("residual_norm", "iterations", "stable"):
            continue
        tolerance = (
            dict(rtol=MULTIPLIER_TOL, atol=MULTIPLIER_TOL)
            if "multiplier" in column
            else dict(rtol=MEASURE_RTOL, atol=0)
        )
        np.testing.assert_allclose(
            table[column].to_numpy(float), reference[column].to_numpy(float), **tolerance
        )


def test_a_plane_is_the_sweep_of_that_plane_to_the_bit(atlas_dir, tmp_path):
    plane = planes(GRID)[3]
    reference = pd.read_parquet(sweep.run(plane.grid, tmp_path / "p.parquet", progress=False))
    table = open(atlas_dir).plane(*plane.values)
    assert plane.values == (0.3, 1.35, 0.0)
    pd.testing.assert_frame_equal(table.drop(columns="index"), reference.drop(columns="index"))
    assert reference["index"].tolist() == list(range(9))  # the plane's own index ...
    for row in table.itertuples():  # ... and the atlas's
        assert tuple(getattr(row, a) for a in AXES) == GRID.point(row.index)


def test_a_plane_loads_alone(atlas_dir, tmp_path):
    """The other planes' files may be unreadable: a plane is read from its own file only."""
    copy = tmp_path / "copy"
    copy.mkdir()
    (copy / "planes").mkdir()
    (copy / "atlas.json").write_bytes((atlas_dir / "atlas.json").read_bytes())
    for n in range(4):
        source = atlas_dir / "planes" / f"0000{n}.parquet"
        (copy / "planes" / source.name).write_bytes(source.read_bytes() if n == 2 else b"junk")
    plane = open(copy).plane(radius=0.3, speed=1.2)
    pd.testing.assert_frame_equal(plane, open(atlas_dir).plane(radius=0.3, speed=1.2))
    assert set(plane["radius"]) == {0.3} and set(plane["speed"]) == {1.2} and len(plane) == 9


def test_selections_and_their_refusals(atlas_dir):
    atlas = open(atlas_dir)
    other = atlas.select(radius=0.3, stiffness=22000)  # the (Theta, v) plane at K = 22 kN/m
    assert len(other) == 6 and set(other["stiffness"]) == {22000.0}
    ranged = atlas.select(speed=(1.3, 2.0), columns=["index", "speed", "cadence"])
    assert list(ranged.columns) == ["index", "speed", "cadence"] and len(ranged) == 18
    assert atlas.complete and atlas.planes["finished"].all()
    assert atlas.value("radius", 0.3 + 1e-12) == 0.3
    with pytest.raises(ParameterError, match="the atlas has no radius 0.25"):
        atlas.plane(radius=0.25, speed=1.2)
    with pytest.raises(ParameterError, match="no axis 'damping'"):
        atlas.select(damping=0)
    with pytest.raises(ParameterError, match="not a rollerwalk atlas"):
        open(atlas_dir / "planes")


#: The explorer's map axes, shrunk to 5 x 4 (K, Theta) for a test.
MAP_AXES = dict(MAP_STIFFNESS=(18000.0, 26000.0, 5), MAP_ANGLES=(23.0, 27.0, 4))


@pytest.fixture(scope="module")
def map_atlas(tmp_path_factory):
    """An atlas of one plane on MAP_AXES at the explorer's default R 0.3 m, v 1.35 m/s."""
    axes = [tuple(np.linspace(*MAP_AXES[name])) for name in ("MAP_STIFFNESS", "MAP_ANGLES")]
    grid = Grid((0.3,), *axes, (1.35,))
    return open(run(grid, tmp_path_factory.mktemp("map") / "atlas", workers=1, progress=False))


def test_the_explorer_map_reads_an_atlas_plane(map_atlas, monkeypatch):
    """A plane of an atlas on the explorer's map axes is what the explorer computes."""
    from rollerwalk.explore import view

    for name, value in MAP_AXES.items():
        monkeypatch.setattr(view, name, value)
    expected = view.stability_map({"speed": 1.35})
    result = map_atlas.stability_map(0.3, 1.35)
    for key in ("stiffness", "angle", "largest"):
        np.testing.assert_array_equal(result[key], expected[key])
    assert np.isfinite(result["largest"]).any() and np.isnan(result["largest"]).any()


def test_the_explorer_page_shows_an_atlas_plane_without_computing_it(map_atlas, monkeypatch):
    pytest.importorskip("panel")
    from rollerwalk.explore import app

    started = []
    monkeypatch.setattr(app.Explorer, "_compute_map", lambda self, *args: started.append(args))
    explorer = app.Explorer(atlas=map_atlas)
    assert (explorer.accepted["radius"], explorer.accepted["speed"]) == (0.3, 1.35)
    explorer._request_map(dict(explorer.accepted), "walk", 0.0)
    assert not started and explorer._map_running is None
    largest = map_atlas.stability_map(0.3, 1.35)["largest"]
    np.testing.assert_array_equal(explorer.map.cells.data["largest"], largest.ravel())
    assert f"of 20 points (from the atlas {map_atlas.path})" in explorer.map_note.object
    for other in (dict(speed=1.2), dict(mass=70.0)):  # no such plane: computed as before
        page = app.Explorer(atlas=map_atlas)
        page._request_map({**page.accepted, **other}, "walk", 0.0)
        assert page._map_running is not None
    assert len(started) == 2


def test_explore_refuses_a_folder_that_is_not_an_atlas_in_one_line(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "rollerwalk", "explore", "--no-data", "--atlas", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2 and out.stderr.count("\n") == 1, out.stderr
    assert "--atlas: " in out.stderr and "is not a rollerwalk atlas" in out.stderr


def test_the_plane_figure_draws_the_plane(atlas_dir, tmp_path):
    from rollerwalk.report.atlas_figure import plane_figure

    path = tmp_path / "plane.png"
    fig = plane_figure(open(atlas_dir), 0.3, 1.35, path=path)
    assert path.stat().st_size > 10_000
    mesh = fig.axes[0].collections[0]
    largest = open(atlas_dir).stability_map(0.3, 1.35)["largest"]
    drawn = np.ma.filled(mesh.get_array().astype(float), np.nan).reshape(largest.shape)
    np.testing.assert_array_equal(drawn, np.log10(largest))


def _cli(*args, timeout=300):
    return subprocess.run(
        [sys.executable, "-m", "rollerwalk", "atlas", "--no-progress", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
    )


SMALL_ARGS = ["--radius", "0.2,0.3", "--stiffness", "20000:24000:3", "--angle", "24:26:3"]


def test_the_command_writes_resumes_and_refuses(atlas_dir, tmp_path):
    out = tmp_path / "atlas"
    args = [*SMALL_ARGS, "--speed", "1.2,1.35", "--workers", "2", "--out", str(out)]
    done = _cli(*args, "--json")
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    table = open(out).select()
    assert summary["gaits"] == 36 and summary["planes"] == 4
    assert summary["limit_cycles"] == int(table["converged"].sum())
    pd.testing.assert_frame_equal(table, open(atlas_dir).select())
    files = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert _cli(*args).returncode == 0  # a finished atlas: nothing to do
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == files
    other = _cli(*SMALL_ARGS, "--speed", "1.2", "--out", str(out))
    assert other.returncode == 2 and other.stderr.count("\n") == 1
    assert "holds an atlas made with other options" in other.stderr
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == files


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--out", ""], "--out: empty path"),
        (["--out", "{tmp}/file.txt"], "is a file (give a folder)"),
        (["--out", "{tmp}/missing/atlas"], "does not exist"),
        (["--out", "{tmp}/notes"], "is a folder with files but no atlas.json"),
        (["--stiffness", "a:b:c"], "not an axis"),
        (["--workers", "0"], "--workers must be >= 1"),
        (["--speed", "1:1.5:101", "--radius", "0:0.4:100"], "more than the 10,000 files"),
        (["--scheduler", "nowhere"], "is not a Dask scheduler address"),
    ],
)
def test_bad_input_is_one_line_before_any_write(tmp_path, args, fragment):
    (tmp_path / "file.txt").write_text("x")
    (tmp_path / "notes").mkdir()
    (tmp_path / "notes" / "a.txt").write_text("mine")
    before = sorted(tmp_path.rglob("*"))
    args = [a.format(tmp=tmp_path) for a in args]
    out = _cli("--out", str(tmp_path / "atlas"), *args, timeout=60)
    assert out.returncode == 2 and out.stderr.count("\n") == 1, out.stderr
    assert fragment in out.stderr
    assert sorted(tmp_path.rglob("*")) == before


#: 8 planes (R 0.2, 0.3 x 4 speeds) of 6 x 6: 288 gaits, long enough for a kill mid-run.
KILLED_ARGS = ["--radius", "0.2,0.3", "--stiffness", "18000:26000:6", "--angle", "23:27:6"]
KILLED_ARGS += ["--speed", "1.1:1.4:4"]
KILLED_SIZE, KILLED_PLANE = 288, 36


def _rows_written(out: Path) -> int:
    partial = sum(max(p.read_text().count("\n") - 1, 0) for p in out.glob("planes/*.csv"))
    return partial + KILLED_PLANE * len(list(out.glob("planes/*.parquet")))


def _wait_rows(out: Path, count: int, timeout: float):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if out.is_dir() and _rows_written(out) >= count:
            return
        time.sleep(0.02)
    raise AssertionError(f"fewer than {count} rows in {out} after {timeout} s")


@pytest.mark.slow
def test_a_killed_atlas_resumes_with_every_gait_once(tmp_path):
    """kill -9 mid-run, then SIGTERM mid-resume (143, one line), then a resume to the end:
    every gait once, the rows of an uninterrupted run."""
    out = tmp_path / "atlas"
    command = [sys.executable, "-m", "rollerwalk", "atlas", "--no-progress", *KILLED_ARGS]
    command += ["--workers", "1", "--out", str(out)]
    process = subprocess.Popen(
        command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    _wait_rows(out, 20, timeout=180)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    killed = _rows_written(out)
    assert 0 < killed < KILLED_SIZE, "the kill must land mid-run"
    assert list(out.glob("planes/*.partial.csv")), "a plane was in progress"
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _wait_rows(out, killed + 20, timeout=180)
    process.send_signal(signal.SIGTERM)
    stderr = process.communicate(timeout=60)[1].decode()
    assert process.returncode == 143 and stderr.count("\n") == 1, stderr
    assert f"of {KILLED_SIZE} points are in {out}; run the same command again" in stderr
    assert _rows_written(out) < KILLED_SIZE, "the signal must land mid-run"
    resumed = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    table = open(out).select()
    assert table["index"].tolist() == list(range(KILLED_SIZE)) and open(out).complete
    assert not list(out.glob("planes/*.csv")) and not list(out.glob("planes/*.json"))
    reference = tmp_path / "uninterrupted"
    assert _cli(*KILLED_ARGS, "--workers", "2", "--out", str(reference)).returncode == 0
    pd.testing.assert_frame_equal(table, open(reference).select())


def _free_port():
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.slow
def test_a_dask_cluster_that_loses_a_worker_mid_run_gives_every_gait_once(tmp_path):
    """A scheduler and two workers (no nanny) on loopback; one worker is killed once rows
    arrive: its lines are solved again on the other, and each gait is written once."""
    pytest.importorskip("distributed")
    dask = Path(sys.executable).parent / "dask"
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    quiet = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    scheduler = subprocess.Popen(
        [str(dask), "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
        **quiet,
    )
    workers, atlas = [], None
    out = tmp_path / "atlas"
    try:
        time.sleep(2)
        for _ in range(2):
            workers.append(
                subprocess.Popen(
                    [str(dask), "worker", address, "--no-nanny", "--nthreads", "1"]
                    + ["--no-dashboard"],
                    cwd=ROOT,
                    **quiet,
                )
            )
        atlas = subprocess.Popen(
            [sys.executable, "-m", "rollerwalk", "atlas", "--no-progress", *KILLED_ARGS]
            + ["--scheduler", address, "--out", str(out)],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
        )
        _wait_rows(out, 1, timeout=180)
        workers[0].kill()
        assert atlas.poll() is None and _rows_written(out) < KILLED_SIZE, (
            "the kill must land mid-run"
        )
        atlas.wait(timeout=300)
        assert atlas.returncode == 0, atlas.stderr.read()
    finally:
        for process in (atlas, *workers, scheduler):
            if process is not None:
                process.kill()
                process.wait()
    table = open(out).select()
    assert table["index"].tolist() == list(range(KILLED_SIZE))
    reference = tmp_path / "local"
    assert _cli(*KILLED_ARGS, "--workers", "2", "--out", str(reference)).returncode == 0
    pd.testing.assert_frame_equal(table, open(reference).select())
