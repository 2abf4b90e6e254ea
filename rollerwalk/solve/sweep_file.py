"""The sweep's output table (:mod:`rollerwalk.solve.output_table`, the contract it shares with
batch fits): its record holds the format version, the columns, every axis and parameter of the
grid (mass, height, gravity, rtol, gait kind), and a row's key is its grid index, an integer in
0 .. size - 1 that appears once."""

from __future__ import annotations

from pathlib import Path

from .output_table import OutputTable, meta_path

__all__ = [
    "AXES",
    "FORMAT_VERSION",
    "VARIANT_AXES",
    "SweepFile",
    "describe",
    "lock_path",
    "meta_path",
]

FORMAT_VERSION = 2
#: Grid axes, in index order (the last one varies fastest): the table's axis columns and its
#: record's ``axes``.
AXES = ("radius", "stiffness", "angle", "speed", "retraction")
#: The damped, actuated leg's parameters: axes after AXES in a sweep that solves an
#: actuator for the speed, except the actuator solved (a result column, not an axis).
VARIANT_AXES = ("damping", "hip_torque", "push_off")


def lock_path(out: Path) -> Path:
    """``OUT.lock``, where sweeps before the shared contract kept their lock (the table itself
    is locked now): a leftover one beside a finished sweep may be removed."""
    return out.with_name(out.name + ".lock")


def describe(grid, columns) -> dict:
    """The record a resume must match: format, columns, axes and parameters (the actuator
    solved for, in a sweep of the damped, actuated leg)."""
    parameters = dict(
        mass=grid.mass, height=grid.height, gravity=grid.gravity, rtol=grid.rtol, gait=grid.gait
    )
    if grid.solve_for is not None:
        parameters["solve_for"] = grid.solve_for
    if grid.integrator != "dop853":  # a sweep of before the Taylor integrator resumes
        parameters["integrator"] = grid.integrator
    return dict(
        format="rollerwalk sweep",
        version=FORMAT_VERSION,
        columns=list(columns),
        axes={axis: list(values) for axis, values in zip(grid.axes, grid.axes_values)},
        parameters=parameters,
    )


class SweepFile(OutputTable):
    """The table ``out`` of a sweep of ``grid``, with ``columns`` (the grid index first)."""

    what = "sweep"

    def __init__(self, out, grid, columns):
        super().__init__(out, describe(grid, columns), columns)
        self.size = grid.size

    def key(self, row: list[str]) -> int:
        try:
            index = int(row[0])
        except ValueError:
            raise ValueError(f"index {row[0]!r} is not an integer") from None
        if not 0 <= index < self.size:
            raise ValueError(f"index {index} is off the grid of {self.size} points")
        return index
