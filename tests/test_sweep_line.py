"""A sweep with one varying axis is one continuation line: its rows reach the disk as they are
solved, a signal stops it within 2 s keeping them, a kill -9 loses at most the last half
second, a resume continues the line exactly as an uninterrupted sweep would, and a line too
long for one core is refused before any work (issue 30, case 2)."""

import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest

from rollerwalk.model.parameters import ParameterError
from rollerwalk.solve.sweep import MAX_LINE_POINTS, Grid, run
from rollerwalk.solve.sweep_file import meta_path

SWEEP = [sys.executable, "-m", "rollerwalk.sweep", "--no-progress"]
#: One line of 2000 points at rtol 1e-12: several seconds in one process.
LINE = ["--stiffness", "15000:35000:2000", "--rtol", "1e-12"]
POINTS = 2000


def _rows(path):
    return path.read_text().count("\n") - 1 if path.exists() else 0


def test_a_resumed_line_continues_as_an_uninterrupted_one_would(tmp_path):
    """Cut a finished one-line table after some rows (as a kill would) and resume: the rows
    after the cut are those of the uninterrupted sweep, to the last digit (the line carries
    its last row's gait into the next point, not a cold start)."""
    grid = Grid((0.25, 0.3), tuple(np.linspace(18000, 26000, 20)), (25.25,), (1.35,))
    whole = run(grid, tmp_path / "whole.csv", workers=1, progress=False)
    lines = whole.read_text().splitlines(keepends=True)  # in grid order: one worker
    for cut in (5, 23):  # inside the first line; inside the second, the first complete
        out = tmp_path / f"cut{cut}.csv"
        shutil.copy(meta_path(whole), meta_path(out))
        out.write_text("".join(lines[: 1 + cut]))
        run(grid, out, workers=2, progress=False)
        assert sorted(out.read_text().splitlines()) == sorted(whole.read_text().splitlines())


@pytest.mark.slow
@pytest.mark.parametrize(
    "signum, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143), (signal.SIGKILL, -9)]
)
def test_one_line_streams_rows_and_stops_at_once(tmp_path, signum, status):
    out = tmp_path / "line.csv"
    process = subprocess.Popen(
        [*SWEEP, *LINE, "--out", str(out)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    try:
        deadline = time.time() + 120
        while time.time() < deadline and _rows(out) < 10 and process.poll() is None:
            time.sleep(0.02)
        assert process.poll() is None, "rows must reach the disk while the line is solved"
        assert _rows(out) >= 10
        os.killpg(process.pid, signum)  # as Ctrl-C does: the whole process group
        start = time.time()
        process.wait(timeout=30)
        assert time.time() - start < 2.0
        assert process.returncode == status
        if signum != signal.SIGKILL:
            stderr = process.stderr.read()
            assert stderr.count("\n") == 1 and "run the same command again" in stderr, stderr
        kept, before = pd.read_csv(out), out.read_bytes()
        assert 10 <= len(kept) < POINTS and kept["index"].is_unique
        if signum == signal.SIGINT:
            resumed = subprocess.run(
                [*SWEEP, *LINE, "--out", str(out)], capture_output=True, text=True, timeout=600
            )
            assert resumed.returncode == 0, resumed.stderr
            table = pd.read_csv(out)
            assert sorted(table["index"]) == list(range(POINTS))
            assert out.read_bytes().startswith(before)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()


def test_an_axis_too_long_for_one_line_is_refused_before_any_work(tmp_path):
    start = time.time()
    out = subprocess.run(
        [*SWEEP, "--stiffness", "15000:35000:999999", "--out", str(tmp_path / "x.csv")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2 and out.stderr.count("\n") == 1, out.stderr
    assert "stiffness axis has 999,999 values" in out.stderr and "split it" in out.stderr
    assert list(tmp_path.iterdir()) == []
    assert time.time() - start < 10


def test_line_length_limit_is_the_last_varying_axis():
    long = tuple(np.linspace(15000, 35000, MAX_LINE_POINTS + 1))
    with pytest.raises(ParameterError, match="stiffness axis"):
        Grid((0.3,), long, (25.0,), (1.35,))
    # the same values on an axis that is not the line's: many short lines, accepted
    assert Grid((0.3,), long, (24.0, 25.0), (1.35,)).lines()[0] == [0, 1]
