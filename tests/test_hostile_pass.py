"""Issue 30's second hostile-input pass (helper h2/reliab): what it found, fixed.

``explore --address ''`` was a tornado traceback; ``fit --speed 1e300`` was refused as a
"--radius/--height/--grid" error; ``rollerwalk`` without a command printed its usage on
stdout (a usage error goes to stderr, stdout stays clean for a pipe)."""

import subprocess
import sys

import pytest


def _run(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", *args], capture_output=True, text=True, timeout=120, cwd=cwd
    )


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["rollerwalk", "explore", "--address", ""], "--address is empty"),
        (["rollerwalk", "explore", "--address", "  "], "--address is empty"),
        (["rollerwalk", "fit", "x.csv", "--speed", "1e300"], "error: --speed must be at most"),
        (["rollerwalk", "fit", ".", "--out", "f.csv", "--speed", "40"], "--speed must be at most"),
    ],
)
def test_a_refusal_is_one_line_naming_the_option(tmp_path, args, fragment):
    done = _run(*args, cwd=tmp_path)
    assert done.returncode == 2 and done.stderr.count("\n") == 1, done.stderr
    assert fragment in done.stderr and "--grid" not in done.stderr
    assert list(tmp_path.iterdir()) == []


def test_no_command_is_a_usage_error_on_stderr(tmp_path):
    done = _run("rollerwalk", cwd=tmp_path)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.startswith("usage: rollerwalk {shoot,")
