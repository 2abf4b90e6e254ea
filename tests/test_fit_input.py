"""fit refuses bad input in one line (exit 2) before any long work, never with a traceback and
never with a silent wrong number: rows out of order, a cut C3D, a time column that does not
advance, FIFOs and devices, unwritable or unknown outputs, NaN, fractions for percent,
negative SDs, a flipped forward axis, empty files, a --speed that contradicts the file; and it
reads big tables in memory bounded by the numbers it uses."""

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from rollerwalk import ModelParameters, solve
from rollerwalk.data.averaged_csv import load_averaged_csv
from rollerwalk.data.fit import model_curves
from rollerwalk.data.gait_data import PERCENT, GaitData
from rollerwalk.data.shipped import BY_LABEL

SI02, GATK7 = BY_LABEL["gaitalytics-SI02"], BY_LABEL["gatk-subject7"]  # the shipped trials
ROOT = Path(__file__).resolve().parent.parent
C3D = SI02.file
GATK = GATK7.file


def _fit(*args, cwd, timeout=120):
    start = time.time()
    out = subprocess.run(
        [sys.executable, "-m", "rollerwalk.fit", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=cwd,
    )
    return out, time.time() - start


def _refused(out, fragment):
    assert out.returncode == 2, out.stderr
    assert out.stderr.count("\n") == 1 and "Traceback" not in out.stderr, out.stderr
    assert fragment in out.stderr, out.stderr


@pytest.fixture(scope="module")
def averaged(tmp_path_factory):
    """A valid averaged CSV (a model gait's curves) and its text."""
    gait = solve(ModelParameters(radius=0.3, stiffness=21000, angle=24.0), 1.2)
    fx, fy = model_curves(gait)
    sd = np.full(PERCENT.size, 0.02)
    path = tmp_path_factory.mktemp("avg") / "avg.csv"
    GaitData(
        fx,
        sd,
        fy,
        sd,
        np.float64(1.2),
        np.float64(gait.cadence),
        np.float64(0.05),
        np.float64(gait.step_length),
        np.float64(0.03),
        np.float64(70.0),
    ).to_csv(path)
    return path


def test_averaged_csv_written_from_numpy_floats_loads_back(averaged):
    data = load_averaged_csv(averaged)
    assert data.speed == 1.2 and data.body_mass == 70.0
    assert "np.float64" not in averaged.read_text()


def _edited(averaged, tmp_path, edit):
    lines = averaged.read_text().splitlines()
    header = [line for line in lines if line.startswith("#") or line.startswith("percent")]
    rows = [line.split(",") for line in lines[len(header) :]]
    header, rows = edit(header, rows)
    path = tmp_path / "edited.csv"
    path.write_text("\n".join(header + [",".join(r) for r in rows]) + "\n")
    return path


def _swap_rows(header, rows):
    rows[10], rows[20] = rows[20], rows[10]
    return header, rows


def _nan(header, rows):
    rows[5][3] = "nan"
    return header, rows


def _fraction(header, rows):
    for r in rows:
        r[0] = repr(float(r[0]) / 100)
    return header, rows


def _negative_sd(header, rows):
    rows[7][2] = "-0.02"
    return header, rows


def _flipped(header, rows):
    for r in rows:
        r[1] = repr(-float(r[1]))
    return header, rows


@pytest.mark.parametrize(
    "edit, fragment",
    [
        (_swap_rows, "must increase from row to row"),
        (_nan, "not a finite number"),
        (_fraction, "not a fraction"),
        (_negative_sd, "standard deviation"),
        (_flipped, "looks flipped"),
    ],
)
def test_bad_averaged_csv_is_refused(averaged, tmp_path, edit, fragment):
    out, _ = _fit(_edited(averaged, tmp_path, edit), cwd=tmp_path)
    _refused(out, fragment)


def test_speed_contradicting_an_averaged_csv_is_refused(averaged, tmp_path):
    out, _ = _fit(averaged, "--speed", "1.5", cwd=tmp_path)
    _refused(out, "conflicts")


def test_empty_file_is_refused(tmp_path):
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    out, _ = _fit(empty, cwd=tmp_path)
    _refused(out, "the file is empty")


def test_c3d_cut_short_is_refused(tmp_path):
    pytest.importorskip("ezc3d")
    cut = tmp_path / "cut.c3d"
    data = C3D.read_bytes()
    cut.write_bytes(data[: len(data) // 2])
    out, _ = _fit(cut, "--mass", "55.3", "--speed", "1.08", cwd=tmp_path)
    _refused(out, "incomplete")


def test_time_column_that_does_not_advance_is_refused(tmp_path):
    lines = GATK.read_text().splitlines()
    lines[20] = lines[19]  # a repeated time stamp
    table = tmp_path / "table.txt"
    table.write_text("\n".join(lines) + "\n")
    out, _ = _fit(table, "--mass", "67", "--speed", "1", cwd=tmp_path)
    _refused(out, "must increase")


def test_fifo_and_device_are_refused_at_once(tmp_path):
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    for target in (fifo, Path("/dev/zero")):
        out, elapsed = _fit(target, "--mass", "70", "--speed", "1", cwd=tmp_path, timeout=30)
        _refused(out, "not a regular file")
        assert elapsed < 10


@pytest.mark.parametrize(
    "plot, fragment",
    [
        ("missing/fit.png", "does not exist"),
        ("fit.xyz", "unknown file type"),
    ],
)
def test_unwritable_figure_is_refused_before_the_fit(averaged, tmp_path, plot, fragment):
    out, elapsed = _fit(averaged, "--plot", plot, cwd=tmp_path)
    _refused(out, fragment)
    assert elapsed < 10  # before the search, which takes longer


def test_a_big_force_table_is_read_in_bounded_memory(tmp_path):
    """10^6 rows: the loader keeps the used columns as numbers, not the text."""
    lines = GATK.read_text().splitlines()
    header, body = lines[0], [line.split() for line in lines[1:] if line.strip()]
    period = len(body) * 0.01
    big = tmp_path / "big.txt"
    with open(big, "w") as handle:
        handle.write(header + "\n")
        for k in range(1_000_000 // len(body) + 1):
            for row in body:
                handle.write(f"{float(row[0]) + k * period:.2f}\t" + "\t".join(row[1:]) + "\n")
    size = big.stat().st_size
    probe = (
        "import resource, sys\n"
        "from rollerwalk.data.force_table import load_force_table\n"
        "before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss\n"
        f"data = load_force_table({str(big)!r}, 67.2, 0.98)\n"
        "after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss\n"
        "print((after - before) * 1024, data.n_stances)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, timeout=300, cwd=ROOT
    )
    assert out.returncode == 0, out.stderr
    grown, stances = out.stdout.split()
    assert int(stances) > 1000
    assert int(grown) < 1.5 * size, int(grown) / size
