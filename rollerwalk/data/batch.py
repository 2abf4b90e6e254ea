"""Fit many trials at once: ``python -m rollerwalk.fit DIR-or-GLOB --out results.csv``.

One tidy row per trial (COLUMNS), appended and flushed as each trial finishes, so a run that is
stopped (Ctrl-C, ``kill -9``) resumes where it stopped when started again with the same
``--out``: trials already in the table are skipped.  A trial that cannot be fitted gets a row
with its status and the reason, and the batch goes on.  Each fit's (K, Theta) grid runs on
the worker processes of :func:`rollerwalk.data.fit.fit`.
"""

from __future__ import annotations

import csv
import glob
import math
from pathlib import Path

from ..solve.sweep_file import complete_lines
from .fit import FitError, fit
from .human import DataError, load

#: Files a batch picks up in a folder (an averaged CSV or a force table may end .csv / .txt).
SUFFIXES = (".c3d", ".mot", ".sto", ".csv", ".txt")
COLUMNS = (
    "file",
    "status",
    "reason",
    "speed",
    "body_mass",
    "n_stances",
    "radius",
    "stiffness",
    "angle",
    "stiffness_dimensionless",
    "rms_fx_percent_bw",
    "rms_fy_percent_bw",
    "cadence_data",
    "cadence_model",
    "step_length_data",
    "step_length_model",
    "stable",
    "input_notes",
)
#: Trial statuses: fitted, no model gait within 1 SD (``no_fit``), unusable input.
STATUSES = ("fitted", "no_fit", "bad_input")


class BatchError(ValueError):
    """The batch cannot start (no trials, an output that is not a batch table ...)."""


def trial_paths(target: str) -> list[Path]:
    """The trials of a folder (files with SUFFIXES, sorted) or of a glob pattern."""
    path = Path(target)
    if path.is_dir():
        found = sorted(p for p in path.iterdir() if p.is_file() and p.suffix.lower() in SUFFIXES)
    else:
        found = sorted(Path(p) for p in glob.glob(target) if Path(p).is_file())
    if not found:
        raise BatchError(f"no trials in {target} (files ending {', '.join(SUFFIXES)})")
    return found


def _finished(out: Path) -> set[str]:
    """Trials already in ``out``; a torn last line (a kill mid-write) is dropped."""
    if not out.exists() or out.stat().st_size == 0:
        return set()
    lines = complete_lines(out)
    if not lines or lines[0].split(",") != list(COLUMNS):
        raise BatchError(f"{out} exists and is not a rollerwalk batch table; it was left untouched")
    return {row["file"] for row in csv.DictReader(lines)}


def fit_trial(path: Path, mass, speed, forward, options: dict) -> dict:
    """The row of one trial (never raises for a trial that cannot be fitted)."""
    row = dict.fromkeys(COLUMNS, "")
    row["file"] = str(path)
    try:
        data = load(path, mass, speed, forward)
    except (DataError, OSError) as error:
        return {**row, "status": "bad_input", "reason": str(error)}
    row.update(
        speed=data.speed,
        body_mass=data.body_mass,
        n_stances=data.n_stances,
        cadence_data=data.cadence,
        step_length_data=data.step_length,
        input_notes="; ".join(data.notes),
    )
    try:
        result = fit(data, **options)
    except FitError as error:
        return {**row, "status": "no_fit", "reason": str(error)}
    params = result.params
    return {
        **row,
        "status": "fitted",
        "radius": params.radius,
        "stiffness": params.stiffness,
        "angle": params.angle,
        "stiffness_dimensionless": params.stiffness * params.height / params.body_weight,
        "rms_fx_percent_bw": result.rms_fx_percent_bw,
        "rms_fy_percent_bw": result.rms_fy_percent_bw,
        "cadence_model": result.gait.cadence,
        "step_length_model": result.gait.step_length,
        "stable": result.gait.stable,
    }


def run_batch(target, out, *, mass=None, speed=None, forward=None, progress=True, **options):
    """Fit every trial of ``target`` into the table ``out``; returns (rows written now, trials
    skipped because ``out`` already had them)."""
    out = Path(out)
    paths = trial_paths(str(target))
    done = _finished(out)
    todo = [p for p in paths if str(p) not in done]
    new = not out.exists() or out.stat().st_size == 0
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(paths), initial=len(paths) - len(todo), unit="trial")
    written = 0
    with open(out, "a", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        if new:
            writer.writeheader()
            handle.flush()
        for path in todo:
            row = fit_trial(path, mass, speed, forward, options)
            writer.writerow({k: _cell(v) for k, v in row.items()})
            handle.flush()  # a killed batch keeps every finished trial
            written += 1
            if bar is not None:
                bar.update()
    if bar is not None:
        bar.close()
    return written, len(paths) - len(todo)


def _cell(value):
    return "" if isinstance(value, float) and not math.isfinite(value) else value


def summary_figure(out: Path, figure_path: Path) -> None:
    """One page across the trials of a batch table: K and Theta against speed, the rms
    errors, and how many trials were fitted / not fitted / unusable."""
    import pandas as pd

    from ..report.plotting import plt

    table = pd.read_csv(out)
    fitted = table[table["status"] == "fitted"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), constrained_layout=True)
    for ax, column, label in (
        (axes[0, 0], "stiffness", "K (N/m)"),
        (axes[0, 1], "angle", "Theta (deg)"),
    ):
        ax.plot(fitted["speed"], fitted[column], "o")
        ax.set(xlabel="speed (m/s)", ylabel=label)
    axes[1, 0].plot(fitted["speed"], fitted["rms_fx_percent_bw"], "o", label="Fx")
    axes[1, 0].plot(fitted["speed"], fitted["rms_fy_percent_bw"], "s", label="Fy")
    axes[1, 0].set(xlabel="speed (m/s)", ylabel="rms error (% BW)")
    axes[1, 0].legend()
    counts = table["status"].value_counts().reindex(STATUSES, fill_value=0)
    axes[1, 1].bar(counts.index, counts.values)
    axes[1, 1].set(ylabel="trials", title=f"{len(table)} trials")
    fig.suptitle(f"rollerwalk batch fit: {out.name}")
    fig.savefig(figure_path, dpi=110)
    plt.close(fig)
