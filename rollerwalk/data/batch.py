"""Fit many trials at once: ``python -m rollerwalk.fit DIR-or-GLOB --out results.csv``.

One tidy row per trial (COLUMNS, then the manifest's subject fields), appended and flushed as
each trial finishes, so a run that is stopped (Ctrl-C, ``kill -9``) resumes where it stopped
when started again with the same ``--out``: trials already in the table are skipped.  A trial
that cannot be fitted gets a row with its status and the reason, and the batch goes on.
Trials are fitted one per core (forked processes, :mod:`rollerwalk.solve.processes`).

Per-trial facts go in a manifest, ``trials.csv`` in the folder (or ``--trials FILE``): a
``file`` column (names relative to the manifest's folder), optional ``mass`` (kg), ``speed``
(m/s) and ``forward`` (+x, -y, ...) overriding the command line's for that trial, and any other
columns (subject, session, condition ...), copied into the trial's row.
"""

from __future__ import annotations

import csv
import fcntl
import glob
import math
import os
import signal
from pathlib import Path

from ..solve.processes import forked_map, interrupts
from ..solve.sweep_file import complete_lines
from .fit import FitError, FitInterrupted, fit
from .human import DataError, load

#: Parameters a fit may vary, each with its 95 % interval's columns <name>_low, <name>_high.
FITTED = ("stiffness", "angle", "radius", "retraction")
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
    "retraction",
    *(f"{n}_{end}" for n in FITTED for end in ("low", "high")),
    "interval_method",
    "weakly_identified",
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
#: The manifest a folder's batch reads when present, and the columns with a meaning.
MANIFEST = "trials.csv"
MANIFEST_FIELDS = ("file", "mass", "speed", "forward")
#: Trial statuses: fitted, no model gait within 1 SD (``no_fit``), unusable input.
STATUSES = ("fitted", "no_fit", "bad_input")


class BatchError(ValueError):
    """The batch cannot start (no trials, an output that is not a batch table ...)."""


def trial_paths(target: str) -> list[Path]:
    """The trials of a folder (files with SUFFIXES, sorted) or of a glob pattern."""
    path = Path(target)
    if path.is_dir():
        found = sorted(
            p
            for p in path.iterdir()
            if p.is_file() and p.suffix.lower() in SUFFIXES and p.name != MANIFEST
        )
    else:
        found = sorted(Path(p) for p in glob.glob(target) if Path(p).is_file())
    if not found:
        raise BatchError(f"no trials in {target} (files ending {', '.join(SUFFIXES)})")
    return found


def read_manifest(path: Path) -> tuple[dict[str, dict], tuple[str, ...]]:
    """({resolved trial path: its manifest row}, the subject columns) of a manifest CSV."""
    try:
        with open(path, newline="", encoding="utf-8") as handle:
            rows = list(csv.DictReader(handle))
    except (OSError, UnicodeDecodeError, csv.Error) as error:
        raise BatchError(f"{path}: cannot read the manifest ({error})") from None
    if not rows or "file" not in rows[0]:
        raise BatchError(f"{path}: a manifest needs a 'file' column and one row per trial")
    trials = {}
    for number, row in enumerate(rows, start=2):
        for name in ("mass", "speed"):
            text = (row.get(name) or "").strip()
            try:
                value = float(text) if text else None
            except ValueError:
                value = math.nan
            if value is not None and not (math.isfinite(value) and value > 0):
                raise BatchError(
                    f"{path}, line {number}: {name} must be a number > 0, got {text!r}"
                )
            row[name] = value
        row["forward"] = (row.get("forward") or "").strip() or None
        name = str((path.parent / (row["file"] or "").strip()).resolve())
        if name in trials:
            raise BatchError(f"{path}, line {number}: {row['file']} is listed twice")
        trials[name] = row
    return trials, tuple(n for n in rows[0] if n not in MANIFEST_FIELDS)


def _finished(out: Path, extra: tuple[str, ...]) -> set[str]:
    """Trials already in ``out``; a torn last line (a kill mid-write) is dropped."""
    if not out.exists() or out.stat().st_size == 0:
        return set()
    lines = complete_lines(out)
    header = lines[0].split(",") if lines else []
    if header[: len(COLUMNS)] != list(COLUMNS):
        raise BatchError(f"{out} exists and is not a rollerwalk batch table; it was left untouched")
    if tuple(header[len(COLUMNS) :]) != extra:
        raise BatchError(
            f"{out} was written with other manifest columns ({', '.join(header[len(COLUMNS) :])}"
            "): give another --out"
        )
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
        "retraction": params.retraction,
        **{
            f"{n}_{end}": bound
            for n, ends in result.intervals.items()
            for end, bound in zip(("low", "high"), ends)
        },
        "interval_method": result.interval_method,
        "weakly_identified": result.weak_direction is not None if result.interval_method else "",
        "stiffness_dimensionless": params.stiffness * params.height / params.body_weight,
        "rms_fx_percent_bw": result.rms_fx_percent_bw,
        "rms_fy_percent_bw": result.rms_fy_percent_bw,
        "cadence_model": result.gait.cadence,
        "step_length_model": result.gait.step_length,
        "stable": result.gait.stable,
    }


class BatchInterrupted(Exception):
    """SIGINT or SIGTERM stopped a batch; every trial finished before it is in the table."""

    def __init__(self, signum: int, out: Path):
        self.exit_status = 128 + signum
        super().__init__(
            f"stopped by {signal.Signals(signum).name}; finished trials are in {out}: run the "
            "same command to resume"
        )


def run_batch(
    target,
    out,
    *,
    manifest=None,
    mass=None,
    speed=None,
    forward=None,
    progress=True,
    workers=None,
    **options,
):
    """Fit every trial of ``target`` into the table ``out``, ``workers`` trials at a time
    (default: one per core, each fit's grid then on one core); returns (rows written now,
    trials skipped because ``out`` already had them).  ``manifest``: per-trial mass, speed,
    forward and subject fields (default: ``trials.csv`` in a ``target`` folder, when there).
    Rows are written as trials finish (in that order); SIGINT / SIGTERM stop the batch with
    every finished row kept (:class:`BatchInterrupted`); a second batch writing the same
    table is refused."""
    out = Path(out)
    paths = trial_paths(str(target))
    if manifest is None and Path(target).is_dir() and (Path(target) / MANIFEST).is_file():
        manifest = Path(target) / MANIFEST
    listed, extra = read_manifest(Path(manifest)) if manifest is not None else ({}, ())
    unknown = sorted(set(listed) - {str(p.resolve()) for p in paths})
    if unknown:  # a typo would silently fit that trial with the command line's mass and speed
        raise BatchError(
            f"{manifest} lists {len(unknown)} file(s) that are not among the trials, e.g. "
            f"{unknown[0]}"
        )
    done = _finished(out, extra)
    todo = [p for p in paths if str(p) not in done]
    workers = min(workers or os.cpu_count() or 1, max(len(todo), 1))
    if workers > 1:
        options = {**options, "workers": 1}  # the trials share the cores, not each grid

    def one(path):
        facts = listed.get(str(path.resolve()), {})
        row = fit_trial(
            path,
            facts.get("mass") or mass,
            facts.get("speed") or speed,
            facts.get("forward") or forward,
            options,
        )
        return {**row, **{name: facts.get(name, "") for name in extra}}

    new = not out.exists() or out.stat().st_size == 0
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(paths), initial=len(paths) - len(todo), unit="trial")
    written = 0
    with open(out, "a", newline="") as handle, interrupts() as caught:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            raise BatchError(f"another batch is writing {out}; it was left untouched") from None
        writer = csv.DictWriter(handle, fieldnames=COLUMNS + extra)
        if new:
            writer.writeheader()
            handle.flush()
        try:
            for row in forked_map(one, todo, workers, caught, "batch"):
                writer.writerow({k: _cell(v) for k, v in row.items()})
                handle.flush()  # a killed batch keeps every finished trial
                written += 1
                if bar is not None:
                    bar.update()
                if caught:
                    break
        except (FitInterrupted, KeyboardInterrupt) as stop:  # a trial fitted in this process
            caught.append(getattr(stop, "signum", signal.SIGINT))
    if bar is not None:
        bar.close()
    if caught:
        raise BatchInterrupted(caught[0], out)
    return written, len(paths) - len(todo)


def _cell(value):
    return "" if isinstance(value, float) and not math.isfinite(value) else value


def summary_figure(out: Path, figure_path: Path) -> None:
    """One page across the trials of a batch table: K and Theta against speed (bars: the 95 %
    intervals), the rms errors, and how many trials were fitted / not fitted / unusable."""
    import pandas as pd

    from ..report.plotting import plt

    table = pd.read_csv(out)
    fitted = table[table["status"] == "fitted"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), constrained_layout=True)
    for ax, column, label in (
        (axes[0, 0], "stiffness", "K (N/m)"),
        (axes[0, 1], "angle", "Theta (deg)"),
    ):
        low, high = fitted[f"{column}_low"], fitted[f"{column}_high"]
        bars = [(fitted[column] - low).fillna(0), (high - fitted[column]).fillna(0)]
        ax.errorbar(fitted["speed"], fitted[column], yerr=bars, fmt="o", capsize=3)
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
