"""The atlas: the limit cycles of a grid over (R, K, Theta, v, omega), with their measures and
Floquet multipliers, kept as a folder of Parquet files, one per (K, Theta) plane.

A plane is the (stiffness, angle) grid at one (radius, speed, retraction): the explorer's map
and the paper's Fig. 5, so one plane is one file and loads alone.  The folder ``DIR`` holds

- ``atlas.json``: the record (the format, the grid and its parameters as a sweep records
  them, the planes' layout); a run takes an OS lock on ``DIR`` itself, so a second writer is
  refused and a killed run's lock goes with it;
- ``planes/NNNNN.parquet``: the finished plane number NNNNN (:func:`planes` says which
  values), every column of a sweep row, its ``index`` the point's index on the atlas grid,
  with the plane's own sweep record in the file's metadata;
- ``planes/NNNNN.partial.csv`` (and its ``.meta.json``): a plane being solved, a sweep table
  under the sweep's contract (:mod:`rollerwalk.solve.output_table`), removed when the plane's
  Parquet file is written.

The work is the sweep's (:func:`rollerwalk.solve.sweep.drive`): every unfinished plane's
continuation lines (along Theta) on forked processes or a Dask cluster at once, each row
streamed to its plane's table as it is solved.  A run stopped anyhow resumes with the same
command: a finished plane is kept, a plane in progress continues each line from its last row,
and every gait is in the atlas once.  A plane's rows are those of ``rollerwalk sweep`` over
that plane.
"""

from __future__ import annotations

import dataclasses
import fcntl
import itertools
import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..model.parameters import ParameterError
from .atlas_reader import (
    FORMAT,
    PARTITION_AXES,
    PLANE_AXES,
    PLANES_FOLDER,
    RECORD_NAME,
    plane_file,
)
from .output_table import check_record
from .sweep import (
    Grid,
    check_workers,
    cluster,
    drive,
    line_tasks,
    parquet_is_done,
    pyarrow_or_refuse,
    write_parquet,
)
from .sweep_file import AXES, SweepFile, describe

VERSION = 1
#: Most planes one atlas holds (one file each): put the long axes on K and Theta.
MAX_PLANES = 10_000


@dataclass(frozen=True)
class Plane:
    """Plane ``number`` of an atlas: its (radius, speed, retraction) and its sweep grid."""

    number: int
    values: tuple[float, float, float]
    grid: Grid

    def file(self, root: Path) -> Path:
        return plane_file(root, self.number)

    def partial(self, root: Path) -> Path:
        return plane_file(root, self.number).with_suffix(".partial.csv")


def _axis(grid: Grid, name: str) -> tuple[float, ...]:
    return grid.axes_values[AXES.index(name)]


def plane_count(grid: Grid) -> int:
    return int(np.prod([len(_axis(grid, a)) for a in PARTITION_AXES]))


def planes(grid: Grid) -> list[Plane]:
    """The planes of ``grid`` in file order (radius slowest, retraction fastest)."""
    combinations = itertools.product(*(_axis(grid, a) for a in PARTITION_AXES))
    return [
        Plane(
            number,
            values,
            dataclasses.replace(grid, **{a: (v,) for a, v in zip(PARTITION_AXES, values)}),
        )
        for number, values in enumerate(combinations)
    ]


def atlas_index(grid: Grid, number: int) -> np.ndarray:
    """The atlas grid index of each point of plane ``number``, by the plane's own index."""
    sizes = [len(_axis(grid, a)) for a in PARTITION_AXES]
    fixed = dict(zip(PARTITION_AXES, np.unravel_index(number, sizes)))
    k, theta = np.indices([len(_axis(grid, a)) for a in PLANE_AXES]).reshape(2, -1)
    multi = [dict(stiffness=k, angle=theta).get(a, np.full_like(k, fixed.get(a, 0))) for a in AXES]
    return np.ravel_multi_index(multi, grid.shape)


def record(grid: Grid) -> dict:
    """What ``atlas.json`` holds, as it reads back from JSON."""
    layout = dict(
        axes=list(PLANE_AXES),
        by=list(PARTITION_AXES),
        count=plane_count(grid),
        files=f"{PLANES_FOLDER}/NNNNN.parquet",
    )
    value = dict(format=FORMAT, version=VERSION, grid=describe(grid, grid.columns), planes=layout)
    return json.loads(json.dumps(value))


class AtlasFolder:
    """The folder ``root`` of an atlas of ``grid``, opened for a run (a context manager): an
    OS lock on the folder, then its record checked (or written, for a new atlas); a folder that
    is not an atlas, or an atlas of another grid, is refused untouched (one line)."""

    def __init__(self, root: Path, grid: Grid):
        self.root, self.record = Path(root), record(grid)
        self._descriptor = None

    def _refuse(self, why: str, advice: str = "choose another --out"):
        raise ParameterError(f"{self.root} {why}; it was left untouched: {advice}")

    def __enter__(self):
        root = self.root
        if root.exists() and not root.is_dir():
            self._refuse("exists and is not a folder")
        path = root / RECORD_NAME
        if root.is_dir() and not path.exists() and any(root.iterdir()):
            self._refuse(f"is a folder with files but no {RECORD_NAME}: not a rollerwalk atlas")
        try:
            root.mkdir(exist_ok=True)
        except OSError as error:
            raise ParameterError(f"cannot create the atlas {root}: {error.strerror}") from None
        self._descriptor = os.open(root, os.O_RDONLY)
        try:
            try:
                fcntl.flock(self._descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                self._refuse(
                    "is being written by another atlas run right now",
                    "wait for it to finish or choose another --out",
                )
            self._check_or_write(path)
            (root / PLANES_FOLDER).mkdir(exist_ok=True)
        except BaseException:
            self.__exit__()
            raise
        return self

    def _check_or_write(self, path: Path) -> None:
        if not path.exists():
            temporary = path.with_name(path.name + ".tmp")
            temporary.write_text(json.dumps(self.record, indent=1) + "\n")
            os.replace(temporary, path)
            return
        check_record(path, self.record, "atlas", self._refuse)

    def __exit__(self, *exc):
        if self._descriptor is not None:
            os.close(self._descriptor)  # closing releases the flock
            self._descriptor = None
        return False


class _PlaneWriter:
    """Each plane's rows to its sweep table as they arrive, and its Parquet file when its last
    row is in (``todo``: (plane, rows already in its table)); :meth:`close` closes the
    tables of planes not finished."""

    def __init__(self, root: Path, grid: Grid, todo):
        self.root, self.grid = root, grid
        self.planes = {plane.number: plane for plane, _ in todo}
        self.missing = {plane.number: plane.grid.size - done for plane, done in todo}
        self.tables: dict[int, SweepFile] = {}

    def write(self, number: int, count: int, text: str) -> None:
        table = self.tables.get(number)
        if table is None:
            plane = self.planes[number]
            table = SweepFile(plane.partial(self.root), plane.grid, plane.grid.columns)
            self.tables[number] = table.__enter__()
        table.write(text)
        self.missing[number] -= count
        if not self.missing[number]:
            self.finish(number)

    def finish(self, number: int) -> None:
        """Plane ``number``'s Parquet file from its complete table."""
        table = self.tables.pop(number, None)
        if table is not None:
            table.__exit__(None, None, None)
        plane = self.planes[number]
        index = atlas_index(self.grid, number)
        write_parquet(plane.partial(self.root), plane.file(self.root), plane.grid, index)

    def close(self) -> None:
        for table in self.tables.values():
            table.__exit__(None, None, None)
        self.tables.clear()


def _unfinished(all_planes: list[Plane], root: Path) -> list[tuple[Plane, set[int]]]:
    """(plane, indices already in its table) for every plane without its Parquet file."""
    todo = []
    for plane in all_planes:
        if parquet_is_done(plane.file(root), plane.grid):
            continue
        done: set[int] = set()
        if plane.partial(root).exists():
            with SweepFile(plane.partial(root), plane.grid, plane.grid.columns) as table:
                done = table.done
        todo.append((plane, done))
    return todo


def run(
    grid: Grid,
    out: Path,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
) -> Path:
    """Solve every point of ``grid`` not already in the atlas folder ``out`` (created if
    missing), writing each plane's Parquet file when its last row is solved; returns ``out``.

    Every argument, pyarrow, the folder and the Dask ``scheduler`` are checked before
    anything is written.  SIGINT / SIGTERM stop the run within a second or two with every
    finished row kept (:class:`rollerwalk.solve.sweep.SweepInterrupted`): run it again to
    resume."""
    out = Path(out)
    check_workers(workers)
    if grid.solve_for is not None:
        raise ParameterError(
            "the atlas maps the paper's leg (and its retraction): map the damped, actuated "
            "leg with rollerwalk sweep"
        )
    count = plane_count(grid)
    if count > MAX_PLANES:
        raise ParameterError(
            f"the grid has {count:,} (radius, speed, retraction) planes, more than the "
            f"{MAX_PLANES:,} files one atlas keeps: put the long axes on stiffness and angle"
        )
    pyarrow_or_refuse()
    with cluster(scheduler) as client, AtlasFolder(out, grid):
        todo = _unfinished(planes(grid), out)
        items = [
            (plane.number, plane.grid, task)
            for plane, done in todo
            for task in line_tasks(plane.grid, plane.partial(out), done)
        ]
        writer = _PlaneWriter(out, grid, [(plane, len(done)) for plane, done in todo])
        try:
            for plane, done in todo:
                if len(done) == plane.grid.size:  # stopped between its last row and its file
                    writer.finish(plane.number)
            drive(
                items,
                writer.write,
                workers=workers,
                client=client,
                total=grid.size,
                written=grid.size - sum(writer.missing.values()),
                progress=progress,
                out=out,
            )
        finally:
            writer.close()
    return out
