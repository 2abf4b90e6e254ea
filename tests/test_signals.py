"""Ctrl-C and a closed or full stdout end every command in one line or silently, with the
conventional status, never a traceback (issue 30, cases 16, 17, 18): the handling is in
place before a command's heavy imports (rollerwalk.cli.process.run_command)."""

import os
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROLLERWALK = [sys.executable, "-m", "rollerwalk"]
#: Exit 130, or (seen once in ten runs, interrupted inside numba's compiler) killed by SIGINT
#: after the one line: what a shell reports as 130 either way.
INTERRUPTED = (130, -signal.SIGINT)


def _interrupt(command, after, env=None, wait_for: bytes | None = None, timeout=120.0, cwd=None):
    """Run ``command``, send SIGINT ``after`` s after it started (or after ``wait_for`` has
    appeared on its stderr), and return (status, stderr)."""
    process = subprocess.Popen(
        command,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        env=env,
        cwd=cwd,
        # a terminal's Ctrl-C: SIGINT at its default (a background job inherits it ignored,
        # and the command would then rightly keep ignoring it)
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    try:
        err = b""
        if wait_for is not None:
            deadline = time.monotonic() + timeout
            while wait_for not in err:
                assert time.monotonic() < deadline, err
                if select.select([process.stderr], [], [], 1.0)[0]:
                    chunk = os.read(process.stderr.fileno(), 4096)
                    assert chunk, err  # ended before it was interrupted
                    err += chunk
        time.sleep(after)
        process.send_signal(signal.SIGINT)
        rest = process.communicate(timeout=timeout)[1]
        return process.returncode, (err + rest).decode()
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


ROOT = Path(__file__).resolve().parent.parent
STARTS = {
    "shoot": [],
    "sweep": ["--stiffness", "20000:24000:3", "--angle", "24:26:3", "--no-progress"],
    "fit": [
        str(ROOT / "data/gaitalytics-SI02/treadmill_events.c3d"),
        "--mass",
        "55.3",
        "--speed",
        "1.08",
    ],
}


@pytest.fixture(scope="module")
def startup() -> float:
    """Seconds a fresh interpreter takes to reach the process handling (its own start and
    site, then the stdlib-only imports before run_command): the one window a signal can still
    hit uncovered, ~0.1 s; measured here, since a loaded machine stretches it several-fold."""
    began = time.perf_counter()
    for _ in range(2):
        subprocess.run(
            [sys.executable, "-c", "import rollerwalk.cli.main"], capture_output=True, timeout=60
        )
    return (time.perf_counter() - began) / 2


@pytest.mark.parametrize(
    "command, after", [("shoot", 0.0), ("shoot", 0.3), ("shoot", 0.8), ("sweep", 0.3), ("fit", 0.3)]
)
def test_ctrl_c_while_a_command_starts_is_one_line(command, after, startup, tmp_path):
    """Case 17: the first second of a run is its imports (numpy, numba, the cached kernels);
    Ctrl-C there used to print the traceback of whatever was being imported."""
    args = STARTS[command] + (["--out", str(tmp_path / "map.csv")] if command == "sweep" else [])
    status, err = _interrupt([*ROLLERWALK, command, *args], 2 * startup + after, cwd=tmp_path)
    if status == 0:  # a warm start on a fast machine finished first: nothing to check
        pytest.skip("the command ended before the signal")
    assert status in INTERRUPTED, err
    assert "Traceback" not in err
    assert err.strip().splitlines()[-1].startswith(f"rollerwalk {command}: ")
    assert "interrupted" in err.strip().splitlines()[-1]


def test_ctrl_c_during_rollerwalk_compile_is_one_line(tmp_path):
    """Case 16: interrupted inside numba's compiler (an empty cache: the first stage compiles
    for half a minute), the stage's line ends with one sentence instead of numba's stack."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    status, err = _interrupt([*ROLLERWALK, "compile"], 2.0, env=env, wait_for=b"[1/5]")
    assert status in INTERRUPTED, err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert lines[-1].startswith("rollerwalk compile: [1/5]") and "interrupted" in lines[-1]
    assert len(lines) == 2 and "compiling the numerical kernels" in lines[0]  # the cold start


def _shoot(stdout, *args):
    return subprocess.run(
        [*ROLLERWALK, "shoot", *args], stdout=stdout, stderr=subprocess.PIPE, timeout=300
    )


def test_a_closed_stdout_ends_silently_with_141():
    """Case 18, ``rollerwalk shoot | true``: the reader is gone before the table is written."""
    read, write = os.pipe()
    os.close(read)
    try:
        done = _shoot(write)
    finally:
        os.close(write)
    assert done.returncode == 141 and done.stderr == b""


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
@pytest.mark.parametrize("args", [[], ["--json"], ["--help"]])
def test_a_full_stdout_is_one_line(args):
    """Case 18, ``rollerwalk shoot > /dev/full``: the table (or the help) cannot be written."""
    with open("/dev/full", "w") as full:
        done = _shoot(full, *args)
    lines = done.stderr.decode().strip().splitlines()
    assert done.returncode == 2 and len(lines) == 1, done.stderr
    assert lines[0] == (
        "rollerwalk shoot: error: cannot write to standard output: No space left on device"
    )


def test_a_reader_that_stops_early_gets_what_it_read():
    """``rollerwalk --help | head -3``: three lines, then silence (no traceback)."""
    done = subprocess.run(
        f"{sys.executable} -m rollerwalk shoot --help | head -3; exit ${{PIPESTATUS[0]}}",
        shell=True,
        executable="/bin/bash",
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert len(done.stdout.splitlines()) == 3 and done.stdout.startswith("usage: ")
    assert done.stderr == "" and done.returncode in (0, 141)
