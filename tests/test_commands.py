"""The one ``rollerwalk`` command and every ``python -m`` entry: --help prints help and exits 0
without side effects, and each subcommand does the same work as its ``python -m`` form."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parent.parent
ROLLERWALK = Path(sys.executable).parent / "rollerwalk"
HELP_FORMS = [
    [str(ROLLERWALK), "--help"],
    [str(ROLLERWALK), "shoot", "--help"],
    [str(ROLLERWALK), "sweep", "--help"],
    [str(ROLLERWALK), "atlas", "--help"],
    [str(ROLLERWALK), "fit", "--help"],
    [str(ROLLERWALK), "figures", "--help"],
    [str(ROLLERWALK), "compile", "--help"],
    [sys.executable, "-m", "rollerwalk", "--help"],
    [sys.executable, "-m", "rollerwalk.shoot", "--help"],
    [sys.executable, "-m", "rollerwalk.sweep", "--help"],
    [sys.executable, "-m", "rollerwalk.fit", "--help"],
    [sys.executable, "-m", "rollerwalk.figures", "--help"],
    [sys.executable, "-m", "derive", "--help"],
    [sys.executable, "-m", "benchmarks.run", "--help"],
]


def _outputs():
    """Modification times of the files the long-running commands write."""
    files = [
        ROOT / "benchmarks" / "results.json",
        ROOT / "docs" / "benchmarks.md",
        ROOT / "docs" / "results.md",
        ROOT / "docs" / "audit.md",
    ]
    return [f.stat().st_mtime_ns for f in files]


def _run(command, cwd, timeout=300):
    home = cwd.parent / f"{cwd.name}-home"
    home.mkdir(exist_ok=True)
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin", "HOME": str(home)}
    return subprocess.run(
        command, capture_output=True, text=True, timeout=timeout, cwd=cwd, env=env
    )


@pytest.mark.parametrize("command", HELP_FORMS, ids=lambda c: " ".join([Path(c[0]).name, *c[1:]]))
def test_help_exits_0_and_writes_nothing(command, tmp_path):
    before = _outputs()
    out = _run(command, tmp_path)
    assert out.returncode == 0, out.stderr
    noise = [
        line for line in out.stderr.splitlines() if "compiling the numerical kernels" not in line
    ]
    assert "usage:" in out.stdout and not noise  # (a cold cache announces its compile)
    assert list(tmp_path.iterdir()) == []
    after = _outputs()
    assert before == after


def test_unknown_subcommand_is_one_line_exit_2(tmp_path):
    out = _run([str(ROLLERWALK), "walk"], tmp_path)
    assert out.returncode == 2 and out.stderr.count("\n") == 1 and "unknown command" in out.stderr


def test_rollerwalk_shoot_equals_python_m_shoot(tmp_path):
    a = _run([str(ROLLERWALK), "shoot", "--json"], tmp_path)
    b = _run([sys.executable, "-m", "rollerwalk.shoot", "--json"], tmp_path)
    assert a.returncode == b.returncode == 0, a.stderr + b.stderr
    assert json.loads(a.stdout) == json.loads(b.stdout)


def test_rollerwalk_sweep_writes_the_grid(tmp_path):
    out = _run(
        [
            str(ROLLERWALK),
            "sweep",
            "--stiffness",
            "21000,23000",
            "--angle",
            "25",
            "--out",
            "map.csv",
            "--workers",
            "1",
            "--no-progress",
        ],
        tmp_path,
    )
    assert out.returncode == 0, out.stderr
    table = pd.read_csv(tmp_path / "map.csv")
    assert sorted(table["stiffness"]) == [21000.0, 23000.0] and table["converged"].all()


@pytest.mark.slow
def test_rollerwalk_fit_fits_an_averaged_csv(tmp_path):
    """The averaged curves of a model gait, fitted back through the ``rollerwalk`` command."""
    from rollerwalk import ModelParameters, solve
    from rollerwalk.data.fit import model_curves
    from rollerwalk.data.gait_data import PERCENT, GaitData

    gait = solve(ModelParameters(radius=0.3, stiffness=20000, angle=24.0), 1.2)
    fx, fy = model_curves(gait)
    sd = np.full(PERCENT.size, 0.02)
    data = GaitData(
        fx, sd, fy, sd, 1.2, gait.cadence, 0.05, gait.step_length, 0.03, 80.0, source="model"
    )
    data.to_csv(tmp_path / "avg.csv")
    out = _run(
        [str(ROLLERWALK), "fit", "avg.csv", "--json", "--plot", "fit.png"], tmp_path, timeout=600
    )
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert result["stiffness"] == pytest.approx(20000, rel=0.05)
    assert result["angle"] == pytest.approx(24.0, abs=0.5)
    assert (tmp_path / "fit.png").stat().st_size > 10_000


def test_derive_summary_prints_the_equations_of_motion(tmp_path):
    out = _run([sys.executable, "-m", "derive", "summary"], tmp_path)
    assert out.returncode == 0, out.stderr
    assert "theta'' = " in out.stdout and "single_support.ss_rhs" in out.stdout


def test_every_benchmark_study_exists():
    from benchmarks import run

    assert all(callable(run.study(name)) for name in run.STUDIES)
