"""The command line: readable output, JSON keys, files written, and no traceback for user errors."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

CLI = [sys.executable, "-m", "rollerwalk.shoot"]
JSON_KEYS = {
    "converged",
    "failure",
    "initial_state",
    "step_length",
    "cadence",
    "half_period",
    "speed",
    "double_support_time",
    "stance_time",
    "total_energy",
    "cop_excursion",
    "peak_fy_bw",
    "peak_fx_bw",
    "min_fx_bw",
    "floquet_multipliers",
    "stable",
    "residual_norm",
    "iterations",
}


def run(*args):
    return subprocess.run(CLI + list(args), capture_output=True, text=True, timeout=300)


def test_json_output_has_the_documented_keys():
    out = run("--json", "--speed", "1.07", "--stiffness", "21000", "--angle", "23.5")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert JSON_KEYS <= result.keys()
    assert result["converged"] and result["failure"] is None
    assert set(result["initial_state"]) >= {"L", "theta_dot"}
    assert len(result["floquet_multipliers"]) == 3 and all(
        len(z) == 2 for z in result["floquet_multipliers"]
    )


def test_default_run_prints_the_preferred_gait_table():
    out = run()
    assert out.returncode == 0
    assert "step length" in out.stdout and "0.7031" in out.stdout
    assert "Floquet multipliers" in out.stdout


def test_csv_and_plot_are_written(tmp_path):
    pandas = pytest.importorskip("pandas")
    csv, png = tmp_path / "traj.csv", tmp_path / "gait.png"
    out = run("--csv", str(csv), "--plot", str(png))
    assert out.returncode == 0, out.stderr
    frame = pandas.read_csv(csv)
    assert {"t", "fx1", "fy1", "fx2_bw", "total_energy"} <= set(frame.columns)
    assert len(frame) > 100 and png.stat().st_size > 10_000


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--stiffness", "-5"], "stiffness must be > 0"),
        (["--stiffness", "0"], "stiffness must be > 0"),
        (["--radius", "1.2"], "must be smaller than height"),
        (["--radius", "1.0"], "must be smaller than height"),
        (["--angle", "0"], "angle must be in (0, 90)"),
        (["--angle", "90"], "angle must be in (0, 90)"),
        (["--angle", "abc"], "not a number"),
        (["--speed", "0"], "speed must be > 0"),
        (["--speed", "-1"], "speed must be > 0"),
        (["--mass", "nan"], "must be finite"),
        (["--rtol", "1"], "rtol must be"),
        (["--bogus"], "unrecognized arguments"),
    ],
)
def test_bad_input_exits_2_with_one_line(args, fragment):
    out = run(*args)
    assert out.returncode == 2
    assert "Traceback" not in out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0]


def test_no_limit_cycle_exits_1_with_reason():
    out = run("--stiffness", "15000", "--angle", "20", "--speed", "1.0")
    assert out.returncode == 1
    assert "Traceback" not in out.stderr
    assert "no limit cycle" in out.stderr and "no periodic gait" in out.stderr


def test_unwritable_output_path_is_reported(tmp_path):
    """Refused before the solve (nothing on stdout), in one line naming the folder."""
    out = run("--csv", str(tmp_path / "missing-dir" / "x.csv"))
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.count("\n") == 1 and "the folder" in out.stderr
    assert "missing-dir does not exist" in out.stderr


def test_json_of_a_failed_start_is_strict_json():
    """No start simulates at 10 m/s: the residual is infinite and the start NaN; the output
    must still parse with a strict parser (null, and not_finite says what it was)."""

    def reject(constant):
        raise ValueError(f"non-standard JSON constant {constant}")

    out = run("--json", "--speed", "10")
    assert out.returncode == 1
    result = json.loads(out.stdout, parse_constant=reject)
    assert result["converged"] is False and result["residual_norm"] is None
    assert result["not_finite"]["residual_norm"] == "inf"


def test_compile_says_what_it_compiles():
    """`rollerwalk compile` (the first run's compile as an explicit step, in `make run`): one
    line per stage with its time, then where the kernels are cached."""
    done = subprocess.run(
        [sys.executable, "-m", "rollerwalk", "compile"], capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr
    lines = done.stderr.strip().splitlines()
    from rollerwalk.cli.compile import _stages

    stages = sum("rollerwalk compile: [" in line and line.endswith(" s") for line in lines)
    assert stages == len(_stages())
    assert "every kernel is compiled" in lines[-1] and "cached in" in lines[-1]
    assert "\r" not in done.stderr  # no terminal: plain lines, no live rewriting


def test_compile_names_what_numba_is_compiling_on_a_terminal():
    """On a terminal, each function numba starts compiling rewrites the stage's line (the
    listener on numba's own compile events, seen with a fresh function)."""
    import io
    import re

    from numba import njit

    from rollerwalk.cli.compile import _compiling_ticker

    def add_one(x):
        return x + 1

    stream = io.StringIO()  # main() installs the ticker only when stderr is a terminal
    with _compiling_ticker("rollerwalk compile: [1/5] stage ...", stream, width=400):
        assert njit(add_one)(1) == 2
    assert re.search(
        r"\r.*\[1/5\] stage \.\.\. \d+ s: compiling .*add_one \(function 1\)", stream.getvalue()
    )
    njit(add_one)(2)  # the listener is gone after the stage
    assert stream.getvalue().count("add_one") == 1


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--plot", "gait"], "--plot gait: unknown file type '(none)'"),  # was gait.png
        (["--plot", "folder"], "--plot folder: is a folder"),  # was folder.png
        (["--plot", "gait.xyz"], "unknown file type '.xyz'"),  # was a traceback after the table
        (["--plot", ""], "--plot: empty path"),  # was ignored
        (["--csv", ""], "--csv: empty path"),  # was ignored
        (["--csv", "folder"], "--csv folder: is a folder"),
        (["--speed", "1e300"], "speed must be at most 31.3 m/s"),  # was minutes of solving
    ],
)
def test_an_output_or_speed_is_refused_before_any_work(tmp_path, args, fragment):
    """Issue 30, cases 7, 20 and 21: the path written is exactly the one typed, or the command
    refuses in one line (exit 2) before solving (nothing on stdout) and writes nothing."""
    (tmp_path / "folder").mkdir()
    out = subprocess.run(CLI + args, capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert out.returncode == 2 and out.stdout == ""
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], out.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["folder"]
    assert not list((tmp_path / "folder").iterdir())


def test_the_figure_is_written_exactly_where_asked(tmp_path):
    """An upper-case suffix is still its format; nothing else is written beside it."""
    out = run("--plot", str(tmp_path / "Gait.SVG"))
    assert out.returncode == 0, out.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["Gait.SVG"]
    assert (tmp_path / "Gait.SVG").read_text().lstrip().startswith("<?xml")


WARN_THEN_REFUSE = """
import warnings
from rollerwalk.cli.common import Parser
from rollerwalk.cli.process import run_command

def main():
    warnings.warn("overflow encountered in square", RuntimeWarning)
    Parser(prog="probe").error("speed must be at most 31.3 m/s")

run_command(main, "probe")
"""


def test_a_refusal_is_the_only_output(tmp_path):
    """Case 21: a warning raised by work done before an argument is refused (e.g. numpy's
    overflow while reading a file with speed 1e300) is not printed ahead of the one line."""
    synthetic = subprocess.run(
        [sys.executable, "-W", "always", "-c", WARN_THEN_REFUSE],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert synthetic.returncode == 2
    assert synthetic.stderr == "probe: error: speed must be at most 31.3 m/s\n"
    c3d = Path(__file__).resolve().parent.parent / "data/gaitalytics-SI02/treadmill_events.c3d"
    fit = subprocess.run(
        [sys.executable, "-m", "rollerwalk", "fit", str(c3d), "--mass", "55", "--speed", "1e300"],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=tmp_path,
    )
    assert fit.returncode == 2 and fit.stdout == ""
    lines = fit.stderr.strip().splitlines()
    assert len(lines) == 1 and "speed must be at most" in lines[0], fit.stderr


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--results="], "--results: empty path"),  # was ".": minutes of work, then an error
        (["--out="], "--out '': give a folder"),  # was the current folder
        (["--results", "summary.txt"], "unknown file type '.txt' (use .md)"),
        (["--workers", "0"], "--workers must be >= 1"),
        (["--results", "r.md", "--boundaries", "none.json"], "--boundaries 'none.json': no such"),
    ],
)
def test_figures_refuses_a_bad_output_before_any_work(tmp_path, args, fragment):
    out = subprocess.run(
        [sys.executable, "-m", "rollerwalk", "figures", *args],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.count("\n") == 1 and fragment in out.stderr
    assert not list(tmp_path.iterdir())
