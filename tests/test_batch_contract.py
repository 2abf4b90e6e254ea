"""A batch fit's table is the output contract sweeps share (issue 30) and honours its manifest
(issue 31, item 4): a foreign file is never touched (the lock and the record are checked
before a torn line is repaired), a resume with other options is refused, the options are
checked as for one trial before any work, rows are keyed by resolved paths, every trial gets a
row whatever went wrong with it (entries that cannot be read included), and a manifest's
``height`` is the H each trial is fitted at and is recorded.

The trials are averaged curves of known model gaits, so a fit's answer is checked against the
gait it was made from.
"""

import fcntl
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from rollerwalk import ModelParameters, solve
from rollerwalk.data import batch
from rollerwalk.data.fit import model_curves
from rollerwalk.data.gait_data import PERCENT, GaitData

#: The gaits the trials are made from: (radius, K, Theta, H), all at 1.2 m/s and 70 kg.
TRUTH = dict(a=(0.3, 21000.0, 24.0, 1.0), b=(0.3, 19000.0, 23.0, 0.9))
SPEED, MASS = 1.2, 70.0
QUICK = ("--no-progress", "--no-intervals", "--workers", "1")


def _fit(*args, cwd=None, timeout=300):
    return subprocess.run(
        [sys.executable, "-m", "rollerwalk.fit", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=cwd,
    )


def _refused(done, fragment):
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1 and "Traceback" not in done.stderr, done.stderr
    assert fragment in done.stderr, done.stderr


@pytest.fixture
def fit_here(capsys, monkeypatch):
    """``rollerwalk.fit``'s main in this process, for runs refused before any work (a
    subprocess pays seconds of imports for each): returns what ``_fit`` does."""
    from rollerwalk.cli.fit import main

    def run(*args, cwd=None):
        if cwd is not None:
            monkeypatch.chdir(cwd)
        capsys.readouterr()
        try:
            status = main(list(map(str, args)))
        except SystemExit as done:
            status = done.code
        out, err = capsys.readouterr()
        return subprocess.CompletedProcess(args, status, out, err)

    return run


def _averaged(path: Path, radius, stiffness, angle, height, body_mass=MASS):
    gait = solve(
        ModelParameters(radius=radius, stiffness=stiffness, angle=angle, height=height, mass=MASS),
        SPEED,
    )
    fx, fy = model_curves(gait)
    sd = np.full(PERCENT.size, 0.02)
    GaitData(
        fx,
        sd,
        fy,
        sd,
        np.float64(SPEED),
        np.float64(gait.cadence),
        np.float64(0.05),
        np.float64(gait.step_length),
        np.float64(0.03),
        np.float64(body_mass),
    ).to_csv(path)
    return path


@pytest.fixture(scope="module")
def trials(tmp_path_factory):
    """Two model-gait trials, the second one's at H = 0.9 m (said by the manifest)."""
    folder = tmp_path_factory.mktemp("trials")
    for name, truth in TRUTH.items():
        _averaged(folder / f"{name}.csv", *truth)
    (folder / "trials.csv").write_text("file,height,subject\na.csv,,S1\nb.csv,0.9,S2\n")
    return folder


@pytest.fixture(scope="module")
def table(trials, tmp_path_factory):
    """A finished batch table of ``trials`` and its record, made with QUICK."""
    out = tmp_path_factory.mktemp("table") / "fits.csv"
    done = _fit(trials, "--out", out, *QUICK)
    assert done.returncode == 0, done.stderr
    return out


def _copy(table, tmp_path):
    out = tmp_path / "fits.csv"
    out.write_bytes(table.read_bytes())
    meta = Path(f"{table}.meta.json")
    if meta.exists():
        (tmp_path / "fits.csv.meta.json").write_bytes(meta.read_bytes())
    return out


def _files(folder: Path) -> dict:
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}


def test_the_manifest_height_is_the_trials_h_and_is_recorded(table):
    """Issue 31 item 4: each trial is fitted at its manifest height (else --height) and its
    row says which; fitted at the H it was made at, a model gait's K and Theta come back."""
    rows = pd.read_csv(table).set_index(pd.read_csv(table)["file"].map(lambda f: Path(f).name))
    assert list(rows.loc[["a.csv", "b.csv"], "status"]) == ["fitted", "fitted"]
    for name, (_, stiffness, angle, height) in TRUTH.items():
        row = rows.loc[f"{name}.csv"]
        assert row["height"] == height
        assert row["stiffness"] == pytest.approx(stiffness, rel=2e-3)
        assert row["angle"] == pytest.approx(angle, abs=0.05)
        assert row["stiffness_dimensionless"] == pytest.approx(
            row["stiffness"] * height / (MASS * 9.81), rel=1e-12
        )
    assert list(rows.loc[["a.csv", "b.csv"], "subject"]) == ["S1", "S2"]


@pytest.mark.parametrize(
    "content",
    [b"my,notes\n1,2\nthe last line has no newline", bytes(range(256)) * 4 + b"tail"],
    ids=["text", "binary"],
)
def test_a_foreign_file_without_a_final_newline_is_left_untouched(trials, tmp_path, content):
    """Case 1: the torn-line repair used to run before the header check (and the lock)."""
    foreign = tmp_path / "mine.csv"
    foreign.write_bytes(content)
    _refused(_fit(trials, "--out", foreign, *QUICK), "not a rollerwalk batch table")
    assert foreign.read_bytes() == content
    assert sorted(_files(tmp_path)) == ["mine.csv"]  # no record, no summary figure


def test_a_locked_table_is_refused_before_anything_is_read_or_cut(table, trials, tmp_path):
    """Case 1: the lock comes first; a torn line in a table another batch is writing is
    that batch's, not ours to cut."""
    out = _copy(table, tmp_path)
    torn = out.read_bytes() + b"/a/trial/being/written,fit"
    out.write_bytes(torn)
    with open(out, "rb") as holder:
        fcntl.flock(holder, fcntl.LOCK_EX)
        _refused(_fit(trials, "--out", out, *QUICK), "being written by another batch")
    assert out.read_bytes() == torn


@pytest.mark.parametrize(
    "change, fragment",
    [
        (["--height", "0.95"], "options.height None -> 0.95"),
        (["--mass", "60"], "options.mass None -> 60.0"),
        (["--speed", "1.2"], "options.speed None -> 1.2"),
        (["--grid", "7"], "options.grid_points 9 -> 7"),
        (["--radius", "0.25"], "options.radius 0.3 -> 0.25"),
        (["--fit-radius"], "options.fit_radius False -> True"),
        (["--refinement", "nelder-mead"], "options.method gauss-newton -> nelder-mead"),
        ([], "manifest.sha256"),  # the same command, the manifest edited
    ],
)
def test_a_resume_with_other_options_is_refused_untouched(
    table, trials, tmp_path, change, fragment, fit_here
):
    """Case 4: rows fitted under two sets of options must not mix in one table."""
    folder = trials
    if not change:  # a copy of the trials, fitted, then its manifest edited
        folder = tmp_path / "trials"
        folder.mkdir()
        for name in ("a.csv", "b.csv", "trials.csv"):
            (folder / name).write_bytes((trials / name).read_bytes())
        table = tmp_path / "first" / "fits.csv"
        table.parent.mkdir()
        assert _fit(folder, "--out", table, *QUICK).returncode == 0
        (folder / "trials.csv").write_text("file,height,subject\na.csv,,S1\nb.csv,0.95,S2\n")
    out = _copy(table, tmp_path)
    lines = out.read_bytes().splitlines(keepends=True)
    out.write_bytes(b"".join(lines[:-1]) + lines[-1][:25])  # a torn last row: a kill
    before = _files(tmp_path)
    _refused(fit_here(folder, "--out", out, *QUICK, *change), fragment)
    assert _files(tmp_path) == before


@pytest.mark.parametrize(
    "option, fragment",
    [
        (["--mass", "nan"], "--mass must be > 0 kg and finite, got nan"),
        (["--speed", "-1"], "--speed must be > 0 m/s and finite, got -1.0"),
        (["--grid", "2"], "--grid must be >= 3, got 2"),
        (["--bootstrap", "0"], "--bootstrap must be >= 20 replicates, got 0"),
        (["--workers", "0"], "--workers must be >= 1, got 0"),
        (["--radius", "-1"], "radius must be >= 0 m"),
        (["--height", "0"], "height must be > 0 m"),
        (["--grid", "100000"], "split it into chunks"),
        (["--forward", "sideways"], "--forward: a direction is +x"),
        (["--plot", ""], "--plot is empty"),
    ],
)
def test_a_batch_checks_its_options_as_one_trial_does_before_any_write(
    trials, tmp_path, option, fragment, fit_here
):
    """Case 5: batch mode used to skip these checks (fitting every trial at 80 kg for
    --mass nan, writing a failed row per trial, or a traceback per worker); now the same
    function refuses the same line in both modes, and nothing is written."""
    out = tmp_path / "fits.csv"
    batch_run = fit_here(trials, "--out", out, "--no-progress", *option)
    _refused(batch_run, fragment)
    assert not any(tmp_path.iterdir())
    single = fit_here(trials / "a.csv", "--no-progress", *option, cwd=tmp_path)
    _refused(single, fragment)
    assert single.stderr.split(": ", 1)[1] == batch_run.stderr.split(": ", 1)[1]


def test_rows_are_keyed_by_resolved_paths(trials, tmp_path):
    """Case 6: the same folder typed as a relative path, an absolute one, or ``.`` from
    inside it is the same batch."""
    out = tmp_path / "fits.csv"
    first = _fit(os.path.relpath(trials, tmp_path), "--out", out, *QUICK, cwd=tmp_path)
    assert first.returncode == 0, first.stderr
    assert "2 trials fitted now, 0 already" in first.stdout
    for target, cwd in ((trials, tmp_path), (".", trials)):
        again = _fit(target, "--out", out, *QUICK, cwd=cwd)
        assert again.returncode == 0, again.stderr
        assert "0 trials fitted now, 2 already" in again.stdout
    files = pd.read_csv(out)["file"]
    assert sorted(files) == [str(trials / "a.csv"), str(trials / "b.csv")]


def _bad_trials(trials, folder: Path) -> Path:
    """The good trial, an averaged CSV whose body mass is -5 kg, a C3D whose body mass is
    text, a FIFO and a folder named like a trial."""
    ezc3d = pytest.importorskip("ezc3d")
    folder.mkdir()
    (folder / "a.csv").write_bytes((trials / "a.csv").read_bytes())
    text = (trials / "a.csv").read_text()
    (folder / "negative.csv").write_text(text.replace("body_mass = 70", "body_mass = -5"))
    root = Path(__file__).resolve().parents[1]
    c3d = ezc3d.c3d(str(root / "data/gaitalytics-SI02/treadmill_events.c3d"))
    c3d.add_parameter("PROCESSING", "Bodymass", ["heavy"])
    c3d.write(str(folder / "text_mass.c3d"))
    os.mkfifo(folder / "pipe.csv")
    (folder / "folder.csv").mkdir()
    return folder


def test_every_trial_gets_its_row_whatever_failed_and_a_resume_goes_on(trials, tmp_path):
    """Cases 3 and 9: a trial that fails (a body mass <= 0 in the file, malformed C3D
    parameters, an entry that cannot be read) gets its row with the reason, the other
    worker's trials are fitted, the summary counts them all, and a resume does not stop on
    them."""
    folder = _bad_trials(trials, tmp_path / "trials")
    out = tmp_path / "fits.csv"
    command = (folder, "--out", out, "--no-progress", "--no-intervals", "--workers", "2")
    done = _fit(*command, "--speed", SPEED)
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    rows = pd.read_csv(out).set_index(pd.read_csv(out)["file"].map(lambda f: Path(f).name))
    assert sorted(rows.index) == sorted(
        ["a.csv", "negative.csv", "text_mass.c3d", "pipe.csv", "folder.csv"]
    )
    assert rows.loc["a.csv", "status"] == "fitted"
    assert rows.loc["a.csv", "stiffness"] == pytest.approx(TRUTH["a"][1], rel=2e-3)
    failed = rows.drop("a.csv")
    assert (failed["status"] != "fitted").all() and failed["reason"].str.len().min() > 10
    assert "body_mass must be > 0" in rows.loc["negative.csv", "reason"]
    for entry in ("pipe.csv", "folder.csv"):
        assert rows.loc[entry, "status"] == "bad_input"
        assert "not a regular file" in rows.loc[entry, "reason"]
    counts = {s: int((rows["status"] == s).sum()) for s in batch.STATUSES}
    assert ", ".join(f"{n} {s}" for s, n in counts.items()) in done.stdout
    again = _fit(*command, "--speed", SPEED)
    assert again.returncode == 0, again.stderr
    assert "0 trials fitted now, 5 already" in again.stdout


def test_an_unexpected_error_in_one_trial_is_its_row(trials, monkeypatch):
    """Case 3, isolation at the root: whatever a trial raises (here a bug planted in the
    fit) is that trial's row, status ``error`` with the exception named."""

    def broken(data, **options):
        raise IndexError("planted")

    monkeypatch.setattr(batch, "fit", broken)
    row = batch.fit_trial(trials / "a.csv", None, None, None, {"height": 1.0})
    assert row["status"] == "error" and "IndexError: planted" in row["reason"]
    assert row["body_mass"] == MASS and row["height"] == 1.0


def test_a_negative_body_mass_in_a_file_is_named_as_such(trials, tmp_path):
    """Case 21: the file's body mass of -5 kg used to be reported as a stiffness error."""
    path = tmp_path / "negative.csv"
    path.write_text((trials / "a.csv").read_text().replace("body_mass = 70", "body_mass = -5"))
    done = _fit(path, "--no-progress", "--no-intervals", cwd=tmp_path)
    _refused(done, "header body_mass must be > 0 kg")
    assert "stiffness" not in done.stderr


def test_a_manifest_that_is_a_fifo_is_refused_not_waited_on(trials, tmp_path):
    """Case 9 for the manifest: reading a FIFO would block the batch for ever."""
    fifo = tmp_path / "manifest.csv"
    os.mkfifo(fifo)
    done = _fit(trials, "--out", tmp_path / "fits.csv", "--trials", fifo, *QUICK, timeout=60)
    _refused(done, "not a regular file")
    assert not (tmp_path / "fits.csv").exists()


def test_a_manifest_speed_sd_is_the_trials_and_is_recorded(trials, tmp_path, monkeypatch):
    """Issue 31 item 4: a manifest's ``speed_sd`` column goes to that trial's fit (as
    ``fit(speed_sd=)``), the command line's (or none) to the others, and every row records the
    SD it was fitted with; a negative one is refused before any fit."""

    def recording(data, **options):  # in the trial's process: the options go in its row
        raise batch.FitError(json.dumps(options))

    monkeypatch.setattr(batch, "fit", recording)
    folder = tmp_path / "trials"
    folder.mkdir()
    for name in ("a.csv", "b.csv"):
        (folder / name).write_bytes((trials / name).read_bytes())
    (folder / "trials.csv").write_text("file,speed_sd,height\na.csv,,\nb.csv,0.04,0.9\n")
    out = tmp_path / "fits.csv"
    batch.run_batch(folder, out, progress=False, workers=1, height=1.0, intervals=False)
    reasons = pd.read_csv(out).set_index("file")["reason"]
    given = {Path(f).name: json.loads(reason) for f, reason in reasons.items()}
    assert "speed_sd" not in given["a.csv"] and given["a.csv"]["height"] == 1.0
    assert given["b.csv"]["speed_sd"] == 0.04 and given["b.csv"]["height"] == 0.9
    rows = pd.read_csv(out).set_index(pd.read_csv(out)["file"].map(lambda f: Path(f).name))
    assert list(rows.loc[["a.csv", "b.csv"], "speed_sd"]) == [0.0, 0.04]
    assert list(rows.loc[["a.csv", "b.csv"], "status"]) == ["no_fit", "no_fit"]
    (folder / "trials.csv").write_text("file,speed_sd\na.csv,-0.1\n")
    with pytest.raises(batch.BatchError, match="speed_sd must be a number >= 0 m/s"):
        batch.run_batch(folder, tmp_path / "other.csv", progress=False, workers=1)
    assert not (tmp_path / "other.csv").exists()
