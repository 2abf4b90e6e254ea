"""Sweeps lose nothing and never crash (issue: lose nothing, never crash): the output file is
a contract checked on resume, one writer at a time, signals stop a sweep within 2 s with every
finished row kept, workers die with the sweep, write errors stop it at once, and grids too
large to run are refused before any work."""

import os
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parent.parent
SWEEP = [sys.executable, "-m", "rollerwalk.sweep", "--no-progress"]
#: 3600 points at rtol 1e-12, several seconds on one worker: long enough to interrupt.
GRID = ["--stiffness", "15000:35000:60", "--angle", "20:30:60", "--rtol", "1e-12"]
POINTS = 3600


def _sweep(*args, timeout=600, **kwargs):
    return subprocess.run(
        [*SWEEP, *args], capture_output=True, text=True, timeout=timeout, **kwargs
    )


def _rows(path):
    return path.read_text().count("\n") - 1 if path.exists() else 0


def _start(out, *extra):
    return subprocess.Popen(
        [*SWEEP, *GRID, "--out", str(out), *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def _wait_rows(out, n, timeout=300):
    deadline = time.time() + timeout
    while time.time() < deadline and _rows(out) < n:
        time.sleep(0.02)
    assert _rows(out) >= n


@pytest.mark.parametrize("content", [b"my notes\nkeep me\n", bytes(range(256)) * 8])
def test_foreign_file_is_refused_untouched(tmp_path, content):
    target = tmp_path / "notes.csv"
    target.write_bytes(content)
    out = _sweep("--out", str(target))
    assert out.returncode == 2 and out.stderr.count("\n") == 1
    assert "not a rollerwalk sweep" in out.stderr
    assert target.read_bytes() == content


def test_out_that_is_not_a_regular_file_is_refused(tmp_path):
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    out = _sweep("--out", str(fifo), timeout=30)
    assert out.returncode == 2 and "not a regular file" in out.stderr


@pytest.mark.parametrize(
    "change, fragment",
    [
        (["--mass", "70"], "parameters.mass 80.0 -> 70.0"),
        (["--rtol", "1e-9"], "parameters.rtol"),
        (["--stiffness", "20000"], "axes.stiffness"),
    ],
)
def test_resume_with_other_grid_or_parameters_is_refused(tmp_path, change, fragment):
    out = tmp_path / "map.csv"
    first = _sweep(
        "--stiffness", "20000,22000", "--angle", "25", "--out", str(out), "--workers", "1"
    )
    assert first.returncode == 0, first.stderr
    before = out.read_bytes()
    args = ["--stiffness", "20000,22000", "--angle", "25", "--out", str(out), "--workers", "1"]
    if change[0] == "--stiffness":
        args[1] = change[1]
    else:
        args += change
    again = _sweep(*args)
    assert again.returncode == 2 and fragment in again.stderr, again.stderr
    assert out.read_bytes() == before


SMALL = ["--stiffness", "20000,22000", "--angle", "25", "--workers", "1"]


@pytest.fixture(scope="module")
def small_sweep(tmp_path_factory):
    """A finished two-point sweep: (its table's bytes, its record's bytes)."""
    out = tmp_path_factory.mktemp("small") / "map.csv"
    done = _sweep(*SMALL, "--out", str(out))
    assert done.returncode == 0, done.stderr
    return out.read_bytes(), Path(f"{out}.meta.json").read_bytes()


def _damaged(small_sweep, tmp_path, table=None, record=None):
    out = tmp_path / "map.csv"
    out.write_bytes(table(small_sweep[0]) if table else small_sweep[0])
    Path(f"{out}.meta.json").write_bytes(record or small_sweep[1])
    return out


def _first_row(text: bytes) -> bytes:
    return text.splitlines(keepends=True)[1]


@pytest.mark.parametrize(
    "table, fragment",
    [
        (lambda t: t + b"7" + _first_row(t)[1:], "index 7 is off the grid of 2 points"),
        (lambda t: t + b"-1" + _first_row(t)[1:], "index -1 is off the grid"),
        (lambda t: t + _first_row(t), "0 appears twice"),
        (lambda t: t + t, "index 'index' is not an integer"),  # two tables concatenated
        (lambda t: t + b"garbage here\n", "line 4 is not a row of this sweep (1 cells"),
        (lambda t: t + b"2.5" + _first_row(t)[1:], "index '2.5' is not an integer"),
        (lambda t: t + bytes(range(128, 256)) + b"\n", "not CSV text"),
        (lambda t: b"a,b\n1,2\n3", "header is not a rollerwalk sweep table's"),  # case 1
    ],
    ids=[
        "off-grid",
        "negative",
        "duplicated",
        "concatenated",
        "garbage",
        "float",
        "binary",
        "foreign-torn",
    ],
)
def test_a_resume_refuses_rows_that_are_not_this_sweeps(small_sweep, tmp_path, table, fragment):
    """Cases 8 and 15 (and case 1 for a sweep): a resume used to keep rows off the grid and
    negative or duplicated indices, and gave a traceback on rows that are not integers; a
    foreign file under a sweep's record lost its torn last line.  Each is now one line,
    exit 2, and the table is left byte for byte."""
    out = _damaged(small_sweep, tmp_path, table)
    before = out.read_bytes()
    refused = _sweep(*SMALL, "--out", str(out))
    assert refused.returncode == 2 and refused.stderr.count("\n") == 1, refused.stderr
    assert fragment in refused.stderr and "left untouched" in refused.stderr
    assert out.read_bytes() == before


@pytest.mark.parametrize("record", [b"[1, 2]\n", b"3\n", b"null\n", b"\xff\xfe"])
def test_a_record_that_is_not_a_json_object_is_refused(small_sweep, tmp_path, record):
    """Case 15: a meta.json that is valid JSON but not an object gave a traceback."""
    out = _damaged(small_sweep, tmp_path, record=record)
    refused = _sweep(*SMALL, "--out", str(out))
    assert refused.returncode == 2 and refused.stderr.count("\n") == 1, refused.stderr
    assert "is not a JSON object" in refused.stderr
    assert out.read_bytes() == small_sweep[0]


def test_a_torn_last_row_of_a_sound_table_is_still_cut_and_resumed(small_sweep, tmp_path):
    """The repair still happens, once the table is known to be this sweep's."""
    out = _damaged(small_sweep, tmp_path, lambda t: t[: len(t) - 40])
    resumed = _sweep(*SMALL, "--out", str(out))
    assert resumed.returncode == 0, resumed.stderr
    lines = out.read_bytes().splitlines(keepends=True)
    assert lines[:2] == small_sweep[0].splitlines(keepends=True)[:2]
    assert sorted(pd.read_csv(out)["index"]) == [0, 1]


@pytest.mark.slow
def test_second_writer_is_refused_and_every_point_is_written_once(tmp_path):
    out = tmp_path / "map.csv"
    first = _start(out, "--workers", "1")
    _wait_rows(out, 5)
    second = _sweep(*GRID, "--out", str(out), "--workers", "1", timeout=60)
    assert second.returncode == 2 and "being written by another sweep" in second.stderr
    assert first.wait(timeout=600) == 0
    table = pd.read_csv(out)
    assert len(table) == POINTS and table["index"].is_unique


@pytest.mark.slow
@pytest.mark.parametrize("signum, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_signal_stops_within_2_s_keeps_every_row_and_resumes(tmp_path, signum, status):
    out = tmp_path / "map.csv"
    process = _start(out, "--workers", "2")
    _wait_rows(out, 20)
    os.killpg(process.pid, signum)  # as Ctrl-C does: the whole process group
    start = time.time()
    process.wait(timeout=30)
    assert time.time() - start < 2.0
    assert process.returncode == status
    stderr = process.stderr.read()
    assert stderr.count("\n") == 1 and "run the same command again to resume" in stderr
    assert "Traceback" not in stderr
    kept = pd.read_csv(out)
    assert kept["index"].is_unique and 0 < len(kept) < POINTS
    resumed = _sweep(*GRID, "--out", str(out), "--workers", "2")
    assert resumed.returncode == 0, resumed.stderr
    table = pd.read_csv(out)
    assert len(table) == POINTS and table["index"].is_unique
    pd.testing.assert_frame_equal(
        table.set_index("index").loc[kept["index"]].reset_index(),
        kept.reset_index(drop=True),
        check_like=True,
    )


def _children(pid):
    found = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.add(int(entry.name))
    return found


def _alive(pid):
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.slow
def test_workers_die_with_a_killed_sweep(tmp_path):
    out = tmp_path / "map.csv"
    process = _start(out, "--workers", "2")
    _wait_rows(out, 5)
    workers = _children(process.pid)
    assert len(workers) >= 2
    os.kill(process.pid, signal.SIGKILL)  # the main process only, not its group
    process.wait()
    deadline = time.time() + 10
    while time.time() < deadline and any(_alive(w) for w in workers):
        time.sleep(0.1)
    assert not any(_alive(w) for w in workers)


@pytest.mark.slow
def test_a_write_error_stops_the_sweep_at_once_with_one_line(tmp_path):
    """A file-size limit (RLIMIT_FSIZE, as a full disk would) makes the writes fail."""
    out = tmp_path / "map.csv"

    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (20_000, 20_000))

    start = time.time()
    result = subprocess.run(
        [*SWEEP, *GRID, "--out", str(out), "--workers", "1"],
        capture_output=True,
        text=True,
        timeout=600,
        preexec_fn=limit,
    )
    assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
    assert "cannot write" in result.stderr and "resume" in result.stderr
    assert _rows(out) < POINTS
    assert time.time() - start < 30


@pytest.mark.parametrize(
    "args",
    [
        ["--stiffness", "15000:35000:10000000"],
        ["--stiffness", "15000:35000:10000", "--angle", "20:30:10000", "--speed", "1:2:10000"],
    ],
)
def test_oversized_grid_is_refused_before_any_work(tmp_path, args):
    start = time.time()
    out = _sweep(*args, "--out", str(tmp_path / "big.csv"), timeout=60)
    assert out.returncode == 2 and out.stderr.count("\n") == 1
    assert "split it into chunks" in out.stderr
    assert not (tmp_path / "big.csv").exists()
    assert time.time() - start < 10


def test_fit_grid_too_large_is_refused(tmp_path):
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "rollerwalk.fit",
            str(ROOT / "data" / "gatk-subject7" / "rawdata.txt"),
            "--mass",
            "67",
            "--speed",
            "1",
            "--grid",
            "100000",
        ],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=tmp_path,
    )
    assert (
        out.returncode == 2
        and "split it into chunks" in out.stderr
        and "Traceback" not in out.stderr
    )


@pytest.mark.slow
@pytest.mark.parametrize("address", ["garbage", "http://127.0.0.1:8786", "tcp://127.0.0.1:9"])
def test_bad_dask_scheduler_fails_within_5_s(tmp_path, address):
    """The connection gives up after SCHEDULER_TIMEOUT_S (5 s): the command takes at most
    that beyond twice its own start-up (the interpreter importing the sweep and distributed,
    timed beside it, so that a loaded machine slows both)."""
    pytest.importorskip("distributed")
    from rollerwalk.solve.sweep import SCHEDULER_TIMEOUT_S

    start = time.time()
    imports = "import distributed, rollerwalk.cli.sweep"
    subprocess.run([sys.executable, "-c", imports], check=True, timeout=60)
    start_up = time.time() - start
    start = time.time()
    out = _sweep("--out", str(tmp_path / "m.csv"), "--scheduler", address, timeout=60)
    assert out.returncode == 2 and "Traceback" not in out.stderr, out.stderr
    assert time.time() - start < SCHEDULER_TIMEOUT_S + 2 * start_up


def _free_port():
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.slow
@pytest.mark.parametrize(
    "victim, fragment", [("worker", "no workers"), ("scheduler", "failed on the Dask cluster")]
)
def test_a_dask_cluster_that_loses_every_worker_is_reported(tmp_path, victim, fragment):
    """A scheduler and one worker (no nanny) on loopback; the worker (or the scheduler) is
    killed mid-sweep: the sweep stops within the 30 s limit with our one line, none of
    distributed's log records, instead of waiting for ever."""
    pytest.importorskip("distributed")
    dask = Path(sys.executable).parent / "dask"
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    scheduler = subprocess.Popen(
        [str(dask), "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    worker = sweep = None
    try:
        time.sleep(2)
        worker = subprocess.Popen(
            [str(dask), "worker", address, "--no-nanny", "--nthreads", "1", "--no-dashboard"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            cwd=ROOT,
        )
        out = tmp_path / "m.csv"
        sweep = _start(out, "--scheduler", address)
        _wait_rows(out, 1, timeout=120)
        (worker if victim == "worker" else scheduler).kill()
        start = time.time()
        sweep.wait(timeout=90)
        assert time.time() - start < 45
        stderr = sweep.stderr.read()
        assert sweep.returncode == 2 and fragment in stderr, stderr
        assert stderr.count("\n") == 1, stderr  # ours only: none of distributed's records
    finally:
        for process in (sweep, worker, scheduler):
            if process is not None:
                process.kill()
                process.wait()
