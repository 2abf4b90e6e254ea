"""Map the gait space: limit cycles over grids of (R, K, Theta, v), in parallel, resumable.

An axis is one value, a comma list, or ``start:stop:count`` (inclusive, evenly spaced).  The
grid is cut into *lines* along the last axis that has more than one value; each line is solved
by continuation (each point warm-started from its converged neighbour, falling back to the
default guess).  Lines run on all cores (or on a Dask cluster with ``--scheduler``); finished
rows are appended to the CSV as each line completes, so an interrupted sweep resumes where it
stopped and never repeats or loses a point.  A point without a gait is a row with its reason.
"""

from __future__ import annotations

import csv
import io
import itertools
import math
import os
import sys
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path

import numpy as np

from ..model.parameters import ModelParameters, ParameterError, check_speed

#: Grid axes, in index order (the last one varies fastest).
AXES = ("radius", "stiffness", "angle", "speed", "retraction")
#: Columns of a result row (one per grid point), in file order.
COLUMNS = (
    "index",
    "radius",
    "stiffness",
    "angle",
    "speed",
    "retraction",
    "converged",
    "failure",
    "L_initial",
    "theta_dot_initial",
    "step_length",
    "cadence",
    "half_period",
    "double_support_time",
    "stance_time",
    "total_energy",
    "cop_excursion",
    "touchdown_angle",
    "peak_fy_bw",
    "peak_fx_bw",
    "min_fx_bw",
    "multiplier_0_re",
    "multiplier_0_im",
    "multiplier_1_re",
    "multiplier_1_im",
    "multiplier_2_re",
    "multiplier_2_im",
    "max_nontrivial_multiplier",
    "stable",
    "residual_norm",
    "iterations",
)
#: Default starts tried when a warm start fails (fewer than a single solve, for speed).
SWEEP_STARTS = 2
#: Trajectory sampling for the peak forces of a sweep row (s).
SWEEP_DT_OUT = 2e-3


@dataclass(frozen=True)
class Grid:
    """Axis values; the grid is their Cartesian product in AXES order (last axis fastest)."""

    radius: tuple[float, ...]
    stiffness: tuple[float, ...]
    angle: tuple[float, ...]
    speed: tuple[float, ...]
    retraction: tuple[float, ...] = (0.0,)
    mass: float = ModelParameters().mass
    height: float = ModelParameters().height
    gravity: float = ModelParameters().gravity
    rtol: float = 1e-10
    axes_values: tuple = field(init=False, repr=False)

    def __post_init__(self):
        values = tuple(tuple(float(v) for v in getattr(self, a)) for a in AXES)
        if any(len(v) == 0 for v in values):
            raise ParameterError("every axis needs at least one value")
        object.__setattr__(self, "axes_values", values)
        for r, k, a, v, w in itertools.product(*({min(x), max(x)} for x in values)):
            self.params(r, k, a, w)  # validates the corners (the domain is a box)
            check_speed(v)

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(v) for v in self.axes_values)

    @property
    def size(self) -> int:
        return math.prod(self.shape)

    def params(self, radius, stiffness, angle, retraction=0.0) -> ModelParameters:
        return ModelParameters(
            radius=radius,
            stiffness=stiffness,
            angle=angle,
            mass=self.mass,
            height=self.height,
            gravity=self.gravity,
            retraction=retraction,
        )

    def point(self, index: int) -> tuple[float, ...]:
        """The axis values of grid point ``index``, in AXES order."""
        multi = np.unravel_index(index, self.shape)
        return tuple(self.axes_values[a][i] for a, i in enumerate(multi))

    def lines(self) -> list[list[int]]:
        """Point indices grouped into continuation lines along the last varying axis."""
        varying = [a for a, n in enumerate(self.shape) if n > 1]
        axis = varying[-1] if varying else len(AXES) - 1
        indices = np.arange(self.size).reshape(self.shape)
        moved = np.moveaxis(indices, axis, -1)
        return [list(map(int, line)) for line in moved.reshape(-1, self.shape[axis])]


def _row(index, point, gait) -> dict:
    row = dict.fromkeys(COLUMNS, "")
    row.update(dict(zip(AXES, point)))
    row.update(
        index=index,
        converged=gait.converged,
        failure="" if gait.failure is None else gait.failure.name.lower(),
        L_initial=gait.initial_L,
        theta_dot_initial=gait.initial_theta_dot,
        residual_norm=gait.residual_norm,
        iterations=gait.iterations,
    )
    if gait.converged:
        measures = dict(
            step_length=gait.step_length,
            cadence=gait.cadence,
            half_period=gait.half_period,
            double_support_time=gait.double_support_time,
            stance_time=gait.stance_time,
            total_energy=gait.total_energy,
            cop_excursion=gait.cop_excursion,
            touchdown_angle=gait.touchdown_angle,
            **gait.peak_forces_bw(),
        )
        row.update({k: float(v) for k, v in measures.items()}, stable=gait.stable)
        for k, z in enumerate(gait.multipliers):
            row[f"multiplier_{k}_re"], row[f"multiplier_{k}_im"] = float(z.real), float(z.imag)
        row["max_nontrivial_multiplier"] = float(np.abs(gait.multipliers[1:]).max())
    return row


def solve_line(grid: Grid, line: list[int]) -> list[dict]:
    """Solve one continuation line; returns one row per index, in order."""
    from .gait import solve

    rows = []
    guess = None
    for index in line:
        radius, stiffness, angle, speed, retraction = grid.point(index)
        params = grid.params(radius, stiffness, angle, retraction)
        gait = None
        if guess is not None:
            gait = solve(params, speed, rtol=grid.rtol, guess=guess, dt_out=SWEEP_DT_OUT)
        if gait is None or not gait.converged:
            gait = solve(
                params,
                speed,
                rtol=grid.rtol,
                dt_out=SWEEP_DT_OUT,
                max_starts=SWEEP_STARTS,
                coarse=True,
            )
        guess = (gait.initial_L, gait.initial_theta_dot) if gait.converged else None
        rows.append(_row(index, grid.point(index), gait))
    return rows


def finished_indices(path: Path) -> set[int]:
    """Indices already in the CSV at ``path``; a torn last line (from a kill) is removed."""
    if not path.exists():
        return set()
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        data = data[: data.rfind(b"\n") + 1]
        path.write_bytes(data)
    lines = data.decode().splitlines()
    if not lines:
        return set()
    if lines[0].split(",") != list(COLUMNS):
        raise ParameterError(f"{path} exists but is not a rollerwalk sweep table")
    return {int(line.split(",", 1)[0]) for line in lines[1:] if line}


def solve_line_csv(grid: Grid, line: list[int]) -> tuple[int, str]:
    """(number of rows, their CSV lines): what a worker sends back, so that the process
    writing the file does no per-row work while the workers compute."""
    text = io.StringIO()
    rows = solve_line(grid, line)
    csv.DictWriter(text, fieldnames=COLUMNS).writerows(rows)
    return len(rows), text.getvalue()


def _solve_line_remote(args):
    grid, line = args
    return solve_line_csv(grid, line)


def run(
    grid: Grid,
    out: Path,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
) -> Path:
    """Solve every grid point not already in ``out`` (CSV), appending rows as lines finish."""
    out = Path(out)
    done = finished_indices(out)
    todo = [[i for i in line if i not in done] for line in grid.lines()]
    todo = [line for line in todo if line]
    new_file = not out.exists() or out.stat().st_size == 0
    with open(out, "a", newline="") as handle:
        if new_file:
            csv.DictWriter(handle, fieldnames=COLUMNS).writeheader()
            handle.flush()
        bar = _progress(grid.size, len(done), progress)
        for count, text in _execute(grid, todo, workers, scheduler):
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
            bar.update(count)
        bar.close()
    return out


def _progress(total, initial, enabled):
    from tqdm import tqdm

    return tqdm(
        total=total,
        initial=initial,
        unit="gait",
        disable=not enabled,
        desc="limit cycles",
        file=sys.stderr,
    )


def _execute(grid, lines, workers, scheduler):
    """Yield each line's (row count, CSV text) as it completes: Dask if a scheduler is given,
    else processes."""
    if not lines:
        return
    if scheduler:
        try:
            from dask.distributed import Client
            from dask.distributed import as_completed as dask_completed
        except ImportError:
            raise ParameterError(
                "--scheduler needs the dask extra: pip install 'rollerwalk[dask]'"
            ) from None
        with Client(scheduler) as client:
            futures = client.map(_solve_line_remote, [(grid, line) for line in lines], pure=False)
            for future in dask_completed(futures):
                yield future.result()
        return
    workers = workers or os.cpu_count() or 1
    if workers == 1:
        for line in lines:
            yield solve_line_csv(grid, line)
        return
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("fork")) as pool:
        futures = [pool.submit(solve_line_csv, grid, line) for line in lines]
        for future in as_completed(futures):
            yield future.result()
