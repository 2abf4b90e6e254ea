"""Issue 30, case 20 and case 3 at the root: a batch trial is isolated in its own process.

A trial whose process is killed outright (``kill -9``, the kernel's OOM killer) or runs past
the per-trial time limit gets its failed row with the reason, and the other trials go on;
before, the lost process stopped the whole batch, and every resume met that trial again.
"""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from rollerwalk.data import batch
from rollerwalk.solve.processes import forked_map, interrupts


def _kill_or_hang(item):
    """Die by SIGKILL on "kill", sleep past any limit on "hang", else return the item."""
    if item == "kill":
        os.kill(os.getpid(), signal.SIGKILL)
    if item == "hang":
        time.sleep(600)
    return item


@pytest.mark.parametrize("workers", [1, 2])
def test_a_lost_item_is_reported_and_the_others_go_on(workers):
    items = ["a", "kill", "b", "hang", "c"]
    started = time.monotonic()
    results = list(
        forked_map(
            _kill_or_hang,
            items,
            workers,
            [],
            "test",
            lost=lambda item, reason: (item, reason),
            time_limit=1.0,
        )
    )
    assert time.monotonic() - started < 30
    assert sorted(r for r in results if isinstance(r, str)) == ["a", "b", "c"]
    lost = dict(r for r in results if isinstance(r, tuple))
    assert lost == {
        "kill": "worker killed by signal 9 (SIGKILL)",
        "hang": "stopped after the 1 s time limit",
    }


def test_without_lost_a_dead_process_is_an_error():
    """The sweep's contract is unchanged: a lost process stops it with one line."""
    with pytest.raises(batch.ParameterError, match="a test process died .*signal 9"):
        list(forked_map(_kill_or_hang, ["a", "kill", "b"], 2, [], "test"))


def _planted(path, mass, speed, forward, options):
    """A trial that kills its process (k.csv), hangs (h.csv), or else finds no fit."""
    _kill_or_hang({"k.csv": "kill", "h.csv": "hang"}.get(path.name))
    return {**batch._blank_row(path, options), "status": "no_fit", "reason": "planted"}


def test_a_killed_or_slow_trial_gets_its_row_and_a_resume_goes_on(tmp_path, monkeypatch):
    folder = tmp_path / "trials"
    folder.mkdir()
    for name in ("a.csv", "k.csv", "h.csv", "b.csv"):
        (folder / name).write_text("")
    monkeypatch.setattr(batch, "fit_trial", _planted)
    out = tmp_path / "fits.csv"
    options = dict(progress=False, height=1.0, intervals=False, trial_time_limit=2.0)
    written, skipped = batch.run_batch(folder, out, workers=2, **options)
    assert (written, skipped) == (4, 0)
    rows = pd.read_csv(out).set_index(pd.read_csv(out)["file"].map(lambda f: Path(f).name))
    assert rows.loc["k.csv", "status"] == "error"
    assert rows.loc["k.csv", "reason"] == "not fitted: worker killed by signal 9 (SIGKILL)"
    assert rows.loc["h.csv", "reason"] == "not fitted: stopped after the 2 s time limit"
    assert list(rows.loc[["a.csv", "b.csv"], "status"]) == ["no_fit", "no_fit"]
    assert rows.loc["k.csv", "height"] == 1.0
    assert batch.run_batch(folder, out, workers=2, **options) == (0, 4)  # the resume goes on


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--out", "fits.csv", "--trial-time-limit", "0"], "--trial-time-limit must be > 0 s"),
        (["--out", "fits.csv", "--trial-time-limit", "nan"], "--trial-time-limit must be > 0 s"),
        (["--trial-time-limit", "5"], "--trial-time-limit does not apply to one trial"),
    ],
)
def test_a_bad_time_limit_is_one_line(tmp_path, args, fragment):
    done = subprocess.run(
        [sys.executable, "-m", "rollerwalk.fit", str(tmp_path), *args],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert done.returncode == 2 and done.stderr.count("\n") == 1, done.stderr
    assert fragment in done.stderr
    assert not (tmp_path / "fits.csv").exists()


def test_a_worker_that_ignores_the_signals_keeps_ignoring_them_in_nested_work():
    """A batch worker leaves SIGINT / SIGTERM to the main process (die_with_parent); the grid
    sweep inside its fit used to install its own handlers, so a terminal's Ctrl-C made the
    worker stop itself with a traceback.  With both ignored, interrupts() records nothing and
    leaves them ignored."""
    previous = {s: signal.signal(s, signal.SIG_IGN) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        with interrupts() as caught:
            assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
            os.kill(os.getpid(), signal.SIGINT)
        assert caught == []
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
    with interrupts() as caught:  # the main process: recorded, not raised
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.05)
    assert caught == [signal.SIGINT]
