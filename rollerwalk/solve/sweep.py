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
import functools
import io
import itertools
import math
import re
import signal
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..generated.layout import GAIT_NAMES
from ..model.parameters import ModelParameters, ParameterError, check_speed
from .processes import POLL_S, forked_map, interrupts
from .sweep_file import SweepFile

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
    "gait",
    "L_initial",
    "theta_dot_initial",
    "step_length",
    "cadence",
    "half_period",
    "double_support_time",
    "flight_time",
    "stance_time",
    "duty_factor",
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
    gait: str = "walk"  # the kind searched for: walk, run or any (gait.solve)
    axes_values: tuple = field(init=False, repr=False)

    def __post_init__(self):
        values = tuple(tuple(float(v) for v in getattr(self, a)) for a in AXES)
        if any(len(v) == 0 for v in values):
            raise ParameterError("every axis needs at least one value")
        size = math.prod(len(v) for v in values)
        if size > MAX_POINTS:
            raise ParameterError(
                f"the grid has {size:,} points, more than the {MAX_POINTS:,} one sweep takes: "
                "split it into chunks (one --out each) or coarsen an axis"
            )
        if self.gait not in (*GAIT_NAMES, "any"):
            raise ParameterError(f"gait must be walk, run or any, got {self.gait!r}")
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
        gait=gait.kind if gait.converged else "",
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
            flight_time=gait.flight_time,
            stance_time=gait.stance_time,
            duty_factor=gait.duty_factor,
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
    kind = grid.gait
    for index in line:
        point = grid.point(index)
        radius, stiffness, angle, speed, retraction = point
        params = grid.params(radius, stiffness, angle, retraction)
        gait = None
        if guess is not None:
            gait = solve(params, speed, rtol=grid.rtol, guess=guess, dt_out=SWEEP_DT_OUT, gait=kind)
        if gait is None or not gait.converged:
            gait = solve(
                params,
                speed,
                rtol=grid.rtol,
                dt_out=SWEEP_DT_OUT,
                max_starts=SWEEP_STARTS,
                coarse=True,
                gait=kind,
            )
        guess = (gait.initial_L, gait.initial_theta_dot) if gait.converged else None
        # on a map of either kind, the neighbour's kind is the best guess for the next point
        kind = gait.kind if gait.converged and grid.gait == "any" else grid.gait
        rows.append(_row(index, point, gait))
    return rows


def solve_line_csv(grid: Grid, line: list[int]) -> tuple[int, str]:
    """(number of rows, their CSV lines): what a worker sends back, so that the process
    writing the file does no per-row work while the workers compute."""
    text = io.StringIO()
    rows = solve_line(grid, line)
    # every row has every column: a plain writer skips DictWriter's per-row key check
    csv.writer(text).writerows([row[column] for column in COLUMNS] for row in rows)
    return len(rows), text.getvalue()


def _solve_line_remote(args):
    grid, line = args
    return solve_line_csv(grid, line)


class SweepInterrupted(Exception):
    """SIGINT or SIGTERM stopped a sweep; every row finished before it is in the file."""

    def __init__(self, signum: int, written: int, total: int, out: Path):
        self.signum, self.written, self.total, self.out = signum, written, total, out
        name = signal.Signals(signum).name
        super().__init__(
            f"interrupted by {name}: {written} of {total} points are in {out}; run the same "
            "command again to resume"
        )

    @property
    def exit_status(self) -> int:
        return 128 + self.signum


def run(
    grid: Grid,
    out: Path,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
) -> Path:
    """Solve every grid point not already in ``out`` (CSV), appending rows as lines finish.

    The file is a contract (:mod:`rollerwalk.solve.sweep_file`): a foreign file or a sweep of
    another grid is refused untouched, and so is a second writer.  SIGINT/SIGTERM stop the
    sweep within a second or two with every finished row written (:class:`SweepInterrupted`).
    """
    with SweepFile(out, grid, COLUMNS) as target:
        todo = [[i for i in line if i not in target.done] for line in grid.lines()]
        todo = [line for line in todo if line]
        written = len(target.done)
        bar = _progress(grid.size, written, progress)
        try:
            with interrupts() as caught:
                for count, text in _execute(grid, todo, workers, scheduler, caught):
                    target.write(text)
                    written += count
                    bar.update(count)
                    if caught:
                        break
        finally:
            bar.close()
        if caught:
            raise SweepInterrupted(caught[0], written, grid.size, Path(out))
    return Path(out)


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


#: Largest grid one sweep takes: its index is held in memory and its table is one file.
MAX_POINTS = 1_000_000
#: Dask: how long a scheduler may take to answer, and to be without workers, before the
#: sweep stops with a message (s).
SCHEDULER_TIMEOUT_S = 5.0
WORKERLESS_TIMEOUT_S = 30.0


def _execute(grid, lines, workers, scheduler, caught):
    """Yield each line's (row count, CSV text) as it completes: Dask if a scheduler is given,
    else forked processes (:func:`rollerwalk.solve.processes.forked_map`).  Stops at once when
    ``caught`` (signals) is non-empty."""
    if not lines:
        return
    if scheduler:
        yield from _execute_dask(grid, lines, scheduler, caught)
        return
    yield from forked_map(functools.partial(solve_line_csv, grid), lines, workers, caught, "sweep")


def _execute_dask(grid, lines, scheduler, caught):
    try:
        from dask.distributed import Client
    except ImportError:
        raise ParameterError(
            "--scheduler needs the dask extra: pip install 'rollerwalk[dask]'"
        ) from None
    if not re.fullmatch(r"(tcp|tls|inproc|ucx)://[^\s/:]+(:\d+)?", scheduler):
        raise ParameterError(
            f"--scheduler {scheduler!r} is not a Dask scheduler address (e.g. tcp://host:8786)"
        )
    yield from _run_on_cluster(grid, lines, scheduler, caught, Client)


def _run_on_cluster(grid, lines, scheduler, caught, Client):
    try:
        client = Client(scheduler, timeout=SCHEDULER_TIMEOUT_S)
    except (OSError, TimeoutError) as error:
        raise ParameterError(f"no Dask scheduler answers at {scheduler}: {error}") from None
    try:
        pending = list(client.map(_solve_line_remote, [(grid, line) for line in lines], pure=False))
        workerless_since = None
        while pending:
            if caught:
                return
            done = [future for future in pending if future.done()]
            if not done:
                if not client.scheduler_info().get("workers"):
                    workerless_since = workerless_since or time.monotonic()
                    if time.monotonic() - workerless_since > WORKERLESS_TIMEOUT_S:
                        raise ParameterError(
                            f"the Dask cluster at {scheduler} has had no workers for "
                            f"{WORKERLESS_TIMEOUT_S:.0f} s; the rows finished so far are kept: "
                            "start workers and run the same command to resume"
                        )
                else:
                    workerless_since = None
                time.sleep(POLL_S)
                continue
            for future in done:
                pending.remove(future)
                try:  # the result lives on a worker: it is lost when every worker is
                    result = future.result(timeout=WORKERLESS_TIMEOUT_S)
                except TimeoutError:
                    raise ParameterError(
                        f"the Dask cluster at {scheduler} could not deliver a finished line for "
                        f"{WORKERLESS_TIMEOUT_S:.0f} s (no workers?); the rows finished so far "
                        "are kept: start workers and run the same command to resume"
                    ) from None
                except Exception as error:
                    raise ParameterError(
                        f"a line of the sweep failed on the Dask cluster ({error}); the rows "
                        "finished so far are kept: run the same command to resume"
                    ) from None
                yield result
    finally:
        client.close()
