"""Map the gait space: limit cycles over grids of (R, K, Theta, v), in parallel, resumable.

A grid of the damped, actuated leg (``solve_for``) adds the axes of its given parameters
(damping b, and the actuator not solved) and columns for the solved one, L_dot(0) and zeta.

An axis is one value, a comma list, or ``start:stop:count`` (inclusive, evenly spaced).  The
grid is cut into *lines* along the last axis that has more than one value; each line is solved
by continuation (each point warm-started from its converged neighbour, falling back to the
default guess).  Lines run on all cores (or on a Dask cluster with ``--scheduler``); rows are
appended to the CSV as they are solved (at least every CHUNK_S seconds), so an interrupted sweep
resumes where it stopped, continuing each line from its last row, and never repeats or loses a
point.  A point without a gait is a row with its reason.  ``.parquet`` output is the finished
CSV converted (pyarrow, the ``parquet`` extra) and carries the same record.
"""

from __future__ import annotations

import contextlib
import csv
import io
import itertools
import json
import logging
import math
import os
import re
import signal
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..generated.layout import GAIT_NAMES
from ..model.parameters import ModelParameters, ParameterError, check_rtol, check_speed
from .actuated import solvable_field
from .integration import check_integrator
from .periodic import solve
from .processes import POLL_S, forked_map, interrupts
from .sweep_file import AXES, VARIANT_AXES, SweepFile, describe, lock_path, meta_path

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
#: Columns a sweep of the damped, actuated leg adds: after "retraction" (its three parameters,
#: the solved one among them), after "theta_dot_initial", and after "touchdown_angle".
VARIANT_COLUMNS = (
    ("retraction", VARIANT_AXES),
    ("theta_dot_initial", ("L_dot_initial",)),
    ("touchdown_angle", ("damping_ratio",)),
)


def _with_variant(columns: tuple[str, ...]) -> tuple[str, ...]:
    added = dict(VARIANT_COLUMNS)
    return tuple(c for column in columns for c in (column, *added.get(column, ())))


#: Default starts tried when a warm start fails (fewer than a single solve, for speed).
SWEEP_STARTS = 2
#: Trajectory sampling for the peak forces of a sweep row (s).
SWEEP_DT_OUT = 2e-3


@dataclass(frozen=True)
class Grid:
    """Axis values; the grid is their Cartesian product in ``axes`` order (last axis fastest)."""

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
    #: the damped, actuated leg: its axes, and the actuator solved for the speed
    #: ("hip-torque" or "push-off"; None: the paper's leg, the variant's axes at 0)
    damping: tuple[float, ...] = (0.0,)
    hip_torque: tuple[float, ...] = (0.0,)
    push_off: tuple[float, ...] = (0.0,)
    solve_for: str | None = None
    #: the phase integrator, "dop853" or "taylor" (solve/integration.py)
    integrator: str = "dop853"
    axes_values: tuple = field(init=False, repr=False)

    def __post_init__(self):
        self._check_variant()
        values = tuple(tuple(float(v) for v in getattr(self, a)) for a in self.axes)
        for axis, axis_values in zip(self.axes, values):
            if not axis_values:
                raise ParameterError(f"the {axis} axis needs at least one value")
            bad = [v for v in axis_values if not math.isfinite(v)]
            if bad:
                raise ParameterError(f"every {axis} value must be finite, got {bad[0]!r}")
        size = math.prod(len(v) for v in values)
        if size > MAX_POINTS:
            raise ParameterError(
                f"the grid has {size:,} points, more than the {MAX_POINTS:,} one sweep takes: "
                "split it into chunks (one --out each) or coarsen an axis"
            )
        varying = [(axis, len(v)) for axis, v in zip(self.axes, values) if len(v) > 1]
        if varying and varying[-1][1] > MAX_LINE_POINTS:
            axis, count = varying[-1]
            raise ParameterError(
                f"the {axis} axis has {count:,} values: one continuation line runs them in turn "
                f"on one core, and the longest one sweep takes is {MAX_LINE_POINTS:,}: split it "
                "into chunks (one --out each) or coarsen it"
            )
        if self.gait not in (*GAIT_NAMES, "any"):
            raise ParameterError(f"gait must be walk, run or any, got {self.gait!r}")
        check_rtol(self.rtol)
        check_integrator(self.integrator)
        object.__setattr__(self, "axes_values", values)
        for corner in itertools.product(*({min(x), max(x)} for x in values)):
            # validates the corners (the domain is a box), the speed's Froude bound too
            speed, params = self.speed_and_params(corner)
            check_speed(speed, params)

    def _check_variant(self):
        """The variant's axes are all 0 unless an actuator is solved, and the solved one is
        not an axis: one line naming the problem otherwise."""
        if self.solve_for is None:
            for axis in VARIANT_AXES:
                if any(float(v) != 0.0 for v in getattr(self, axis)):
                    raise ParameterError(
                        f"a {axis} axis makes the energy not conserved: say which actuator is "
                        "solved for the speed (solve_for 'hip-torque' or 'push-off')"
                    )
            return
        solved = solvable_field(self.solve_for)
        if tuple(getattr(self, solved)) != (0.0,):
            raise ParameterError(
                f"{solved} is solved for (solve_for={self.solve_for!r}): leave its axis unset"
            )

    @property
    def axes(self) -> tuple[str, ...]:
        """The grid's axes in index order: AXES, then the damped, actuated leg's given
        parameters when an actuator is solved."""
        if self.solve_for is None:
            return AXES
        solved = solvable_field(self.solve_for)
        return AXES + tuple(a for a in VARIANT_AXES if a != solved)

    @property
    def columns(self) -> tuple[str, ...]:
        """The columns of the grid's result rows, in file order."""
        return COLUMNS if self.solve_for is None else _with_variant(COLUMNS)

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(v) for v in self.axes_values)

    @property
    def size(self) -> int:
        return math.prod(self.shape)

    def params(self, radius, stiffness, angle, retraction=0.0, **variant) -> ModelParameters:
        """The model of one grid point; ``variant``: damping, hip_torque, push_off."""
        return ModelParameters(
            radius=radius,
            stiffness=stiffness,
            angle=angle,
            mass=self.mass,
            height=self.height,
            gravity=self.gravity,
            retraction=retraction,
            **variant,
        )

    def speed_and_params(self, point) -> tuple[float, ModelParameters]:
        """(speed, model) of the axis values ``point`` (in ``axes`` order)."""
        values = dict(zip(self.axes, point))
        return values.pop("speed"), self.params(**values)

    def values(self, axis: str) -> tuple[float, ...]:
        """The values of the axis named ``axis`` (one of ``axes``)."""
        return self.axes_values[self.axes.index(axis)]

    def point(self, index: int) -> tuple[float, ...]:
        """The axis values of grid point ``index``, in ``axes`` order."""
        multi = np.unravel_index(index, self.shape)
        return tuple(self.axes_values[a][i] for a, i in enumerate(multi))

    def lines(self) -> list[list[int]]:
        """Point indices grouped into continuation lines along the last varying axis."""
        varying = [a for a, n in enumerate(self.shape) if n > 1]
        axis = varying[-1] if varying else len(self.axes) - 1
        indices = np.arange(self.size).reshape(self.shape)
        moved = np.moveaxis(indices, axis, -1)
        return [list(map(int, line)) for line in moved.reshape(-1, self.shape[axis])]


def _row(grid, index, point, gait) -> dict:
    row = dict.fromkeys(grid.columns, "")
    row.update(dict(zip(grid.axes, point)))
    if grid.solve_for is not None:
        solved = solvable_field(grid.solve_for)
        row[solved] = getattr(gait.params, solved) if gait.converged else ""
        row["L_dot_initial"] = gait.initial_L_dot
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
        if grid.solve_for is not None:
            measures["damping_ratio"] = gait.damping_ratio
        row.update({k: float(v) for k, v in measures.items()}, stable=gait.stable)
        for k, z in enumerate(gait.multipliers):
            row[f"multiplier_{k}_re"], row[f"multiplier_{k}_im"] = float(z.real), float(z.imag)
        row["max_nontrivial_multiplier"] = gait.largest_multiplier
    return row


def _carry(grid: Grid, converged: bool, guess, kind: str):
    """What continuation carries to a line's next point: the guess of a converged neighbour
    (else None) and the kind to search for (a map of either kind follows its neighbour's).
    The guess is (L, theta_dot), or with an actuator solved (L, theta_dot, L_dot, actuator)."""
    if not converged:
        return None, grid.gait
    return tuple(guess), kind if grid.gait == "any" else grid.gait


def _guess_columns(grid: Grid) -> tuple[str, ...]:
    """The row columns a converged point's guess for its neighbour is read from."""
    if grid.solve_for is None:
        return ("L_initial", "theta_dot_initial")
    return ("L_initial", "theta_dot_initial", "L_dot_initial", solvable_field(grid.solve_for))


def line_rows(grid: Grid, line: list[int], start=None):
    """Solve one continuation line, yielding one row per index, in order.  ``start`` is what
    the point before ``line[0]`` carries (:func:`_carry`; None: the line's beginning)."""
    guess, kind = start or (None, grid.gait)
    options = dict(
        rtol=grid.rtol, dt_out=SWEEP_DT_OUT, solve_for=grid.solve_for, integrator=grid.integrator
    )
    for index in line:
        point = grid.point(index)
        speed, params = grid.speed_and_params(point)
        gait = None
        if guess is not None:
            gait = solve(params, speed, guess=guess, gait=kind, **options)
        if gait is None or not gait.converged:
            gait = solve(params, speed, max_starts=SWEEP_STARTS, coarse=True, gait=kind, **options)
        row = _row(grid, index, point, gait)
        guess, kind = _carry(
            grid, gait.converged, [row[c] for c in _guess_columns(grid)], gait.kind
        )
        yield row


def solve_line(grid: Grid, line: list[int], start=None) -> list[dict]:
    """The rows of :func:`line_rows` as a list."""
    return list(line_rows(grid, line, start))


#: Longest time (s) a worker holds solved rows before sending them to be written.
CHUNK_S = 0.5


def solve_line_csv(grid: Grid, task) -> Iterator[tuple[int, str]]:
    """Yield (number of rows, their CSV lines) for ``task`` = (line, start), each time CHUNK_S
    seconds have passed since the last and at the line's end: what a worker sends back, so
    that the process writing the file does no per-row work while the workers compute, and a
    long line reaches the disk as it goes."""
    text, count, since = io.StringIO(), 0, time.monotonic()
    # every row has every column: a plain writer skips DictWriter's per-row key check
    writer = csv.writer(text)
    columns = grid.columns
    for row in line_rows(grid, *task):
        writer.writerow([row[column] for column in columns])
        count += 1
        if time.monotonic() - since >= CHUNK_S:
            yield count, text.getvalue()
            text.seek(0)
            text.truncate()
            count, since = 0, time.monotonic()
    if count:
        yield count, text.getvalue()


def _solve_item(item) -> Iterator[tuple[object, int, str]]:
    """(tag, row count, CSV text) for each chunk of ``item`` = (tag, grid, task): the work of
    :func:`drive`, whose ``tag`` says where its rows go (a sweep has one table, an atlas one
    per plane)."""
    tag, grid, task = item
    for count, text in solve_line_csv(grid, task):
        yield tag, count, text


def _solve_item_remote(item) -> tuple[object, int, str]:
    """On a Dask worker: the whole of an item's line as one (tag, count, text)."""
    chunks = list(_solve_item(item))
    return item[0], sum(c[1] for c in chunks), "".join(c[2] for c in chunks)


def line_tasks(grid: Grid, out: Path, done: set[int]) -> list[tuple[list[int], tuple]]:
    """The runs of unsolved points of every line, each with what its line carries into it
    from the row before it in ``out`` (so a resumed line continues as an uninterrupted one
    would, to the bit)."""
    runs, before = [], []
    for line in grid.lines():
        previous, current = None, None
        for index in line:
            if index in done:
                previous, current = index, None
            elif current is None:
                current = [index]
                runs.append(current)
                before.append(previous)
            else:
                current.append(index)
    wanted = {str(i) for i in before if i is not None}
    carried = {}  # a converged row's index -> what it carries (others carry nothing)
    if wanted:
        with open(out, newline="") as handle:
            reader = csv.reader(handle)
            column = {name: k for k, name in enumerate(next(reader))}
            for fields in reader:
                if (
                    len(fields) == len(column)
                    and fields[0] in wanted
                    and fields[column["converged"]] == "True"
                ):
                    carried[int(fields[0])] = _carry(
                        grid,
                        True,
                        [float(fields[column[c]]) for c in _guess_columns(grid)],
                        fields[column["gait"]],
                    )
    return [(run, carried.get(i)) for run, i in zip(runs, before)]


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
    """Solve every grid point not already in ``out``, appending rows as they are solved.

    ``out`` is a CSV, or a ``.parquet`` file (needs pyarrow) written when the sweep is
    complete from the CSV streamed beside it (``OUT.partial.csv``, removed after).  Every
    argument, the output's writer and the Dask scheduler are checked before anything is
    written.  The file is a contract (:mod:`rollerwalk.solve.sweep_file`): a foreign file or a
    sweep of another grid is refused untouched, and so is a second writer.  SIGINT/SIGTERM
    stop the sweep within a second or two with every finished row written
    (:class:`SweepInterrupted`).
    """
    out = Path(out)
    check_workers(workers)
    parquet = out.suffix.lower() == ".parquet"
    if parquet and parquet_is_done(out, grid):
        return out
    table = out.with_suffix(".partial.csv") if parquet else out
    with cluster(scheduler) as client, SweepFile(table, grid, grid.columns) as target:
        tasks = line_tasks(grid, table, target.done)
        drive(
            [(None, grid, task) for task in tasks],
            lambda _tag, _count, text: target.write(text),
            workers=workers,
            client=client,
            total=grid.size,
            written=len(target.done),
            progress=progress,
            out=table,
        )
        if parquet:  # still under the lock: no other sweep writes the table meanwhile
            write_parquet(table, out, grid)
    return out


def check_workers(workers) -> None:
    """``workers`` is None (all cores) or an integer >= 1; a ParameterError otherwise."""
    if workers is not None and (
        isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1
    ):
        raise ParameterError(f"workers must be an integer >= 1, got {workers!r}")


@contextlib.contextmanager
def cluster(scheduler: str | None):
    """The Dask client of ``scheduler`` (checked before anything is written), closed after;
    None without a scheduler (forked processes)."""
    client = _connect(scheduler) if scheduler is not None else None
    try:
        yield client
    finally:
        if client is not None:
            client.close()


def drive(items, write, *, workers, client, total: int, written: int, progress: bool, out):
    """Solve ``items`` (tag, grid, task) on the ``client``'s cluster or on ``workers`` forked
    processes, handing each chunk to ``write(tag, count, text)`` as it arrives, with a
    progress bar of ``total`` gaits (``written`` already done).  A SIGINT / SIGTERM stops the
    work within a second or two, every chunk written, as :class:`SweepInterrupted` (naming
    ``out``)."""
    bar = _progress(total, written, progress)
    try:
        with interrupts() as caught:
            for tag, count, text in _execute(items, workers, client, caught):
                write(tag, count, text)
                written += count
                bar.update(count)
                if caught:
                    break
    finally:
        bar.close()
    if caught:
        raise SweepInterrupted(caught[0], written, total, out)


#: The key of a Parquet sweep's record (sweep_file.describe) in the file's schema metadata.
PARQUET_RECORD = b"rollerwalk sweep"


def pyarrow_or_refuse():
    """pyarrow (its ``parquet`` module), or a ParameterError saying how to install it."""
    try:
        import pyarrow.parquet as pq
    except ImportError:
        raise ParameterError(
            "writing Parquet needs pyarrow: pip install 'rollerwalk[parquet]' (or write a .csv)"
        ) from None
    return pq


def parquet_is_done(out: Path, grid: Grid) -> bool:
    """Before any work: pyarrow is there, and ``out`` is absent (False) or a finished sweep of
    this grid (True); anything else is refused untouched."""
    pq = pyarrow_or_refuse()
    import pyarrow as pa

    if not out.exists():
        return False
    if not out.is_file():
        raise ParameterError(f"{out} exists and is not a regular file; choose another --out")
    try:
        metadata = pq.read_schema(out).metadata or {}
    except (OSError, pa.ArrowException):
        metadata = {}
    record = metadata.get(PARQUET_RECORD)
    if record is None:
        raise ParameterError(
            f"{out} exists and is not a rollerwalk sweep; it was left untouched: choose another "
            "--out"
        )
    if json.loads(record) != describe(grid, grid.columns):
        raise ParameterError(
            f"{out} holds a finished sweep of another grid or parameters; it was left untouched: "
            "choose another --out"
        )
    return True


#: Column types of a Parquet table that are not float64 (every other column is), so that
#: every table of the same columns has one schema whatever its rows hold (an atlas's planes
#: are read as one dataset).
PARQUET_TYPES = {
    "index": "int64",
    "iterations": "int64",
    "converged": "bool",
    "stable": "bool",
    "failure": "string",
    "gait": "string",
}


def parquet_schema(columns):
    """The pyarrow schema of a Parquet table of ``columns``."""
    import pyarrow as pa

    return pa.schema([(c, pa.type_for_alias(PARQUET_TYPES.get(c, "float64"))) for c in columns])


def write_parquet(table: Path, out: Path, grid: Grid, index=None) -> None:
    """The finished CSV ``table`` as ``out`` in grid order, typed by :func:`parquet_schema`,
    with the sweep's record; then the CSV, its record and its lock go.  ``index`` (an array)
    maps each row's index to the one written (an atlas plane's rows get their atlas index)."""
    import pyarrow as pa
    import pyarrow.csv as pv
    import pyarrow.parquet as pq

    schema = parquet_schema(grid.columns)
    options = pv.ConvertOptions(
        column_types=schema,
        strings_can_be_null=True,
        true_values=["True"],
        false_values=["False"],
    )
    arrow = pv.read_csv(table, convert_options=options).sort_by("index")
    if index is not None:
        stored = pa.array(np.asarray(index)[arrow["index"].to_numpy()], pa.int64())
        arrow = arrow.set_column(0, "index", stored)
    record = json.dumps(describe(grid, grid.columns)).encode()
    arrow = arrow.replace_schema_metadata({PARQUET_RECORD: record})
    temporary = out.with_name(out.name + ".tmp")
    try:
        pq.write_table(arrow, temporary)
        os.replace(temporary, out)
    except OSError as error:
        temporary.unlink(missing_ok=True)
        raise ParameterError(
            f"cannot write {out}: {error.strerror}; the finished sweep is kept in {table}: "
            "run the same command again"
        ) from None
    for path in (table, meta_path(table), lock_path(table)):
        path.unlink(missing_ok=True)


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
#: Longest continuation line (the last varying axis) one sweep takes: its points are solved in
#: turn on one core (~1-2 ms each here, so ~2-4 min; a line of 10^6 would take ~20-40 min).
MAX_LINE_POINTS = 100_000
#: Dask: how long a scheduler may take to answer, and to be without workers, before the
#: sweep stops with a message (s).
SCHEDULER_TIMEOUT_S = 5.0
WORKERLESS_TIMEOUT_S = 30.0


def _execute(items, workers, client, caught):
    """Yield (tag, row count, CSV text) chunks of ``items`` as they are solved: on the Dask
    ``client`` if there is one, else on forked processes
    (:func:`rollerwalk.solve.processes.forked_map`).  Stops at once when ``caught``
    (signals) is non-empty."""
    if client is not None:
        yield from _run_on_cluster(items, client, caught)
        return
    yield from forked_map(_solve_item, items, workers, caught, "sweep", streams=True)


def _connect(scheduler: str):
    """A Dask client of the scheduler at ``scheduler``, checked before anything is written;
    distributed's own log records (its connection teardown, tracebacks included) are silenced,
    so that a lost cluster is reported in our one line."""
    if not isinstance(scheduler, str) or not re.fullmatch(
        r"(tcp|tls|inproc|ucx)://[^\s/:]+(:\d+)?", scheduler
    ):
        raise ParameterError(
            f"--scheduler {scheduler!r} is not a Dask scheduler address (e.g. tcp://host:8786)"
        )
    try:
        from dask.distributed import Client
    except ImportError:
        raise ParameterError(
            "--scheduler needs the dask extra: pip install 'rollerwalk[dask]'"
        ) from None
    # after the import, which sets the levels of distributed's loggers from its config: each
    # one (a child's own level would let its warnings through a quiet parent)
    for name in ["asyncio", "tornado", *logging.root.manager.loggerDict]:
        if name.split(".")[0] in ("asyncio", "tornado", "distributed"):
            logging.getLogger(name).setLevel(logging.CRITICAL)
    try:
        return Client(scheduler, timeout=SCHEDULER_TIMEOUT_S)
    except (OSError, TimeoutError) as error:
        raise ParameterError(f"no Dask scheduler answers at {scheduler}: {error}") from None


def _run_on_cluster(items, client, caught):
    scheduler = client.scheduler.address
    pending = list(client.map(_solve_item_remote, items, pure=False))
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
                reason = " ".join(str(error).split())  # one line, whatever distributed says
                raise ParameterError(
                    f"a line of the sweep failed on the Dask cluster ({reason}); the rows "
                    "finished so far are kept: run the same command to resume"
                ) from None
            yield result
